//! The book's check case (Stevens & Lewis Table 3.5-2) through `F16::derivatives`.

mod common;

use acsim::f16_model::{out, F16Controls, F16State};
use acsim::{Aircraft, InertiaForm, F16};
use common::{floats, reference, rel_err};

fn check_case() -> (f64, F16State, F16Controls, Vec<f64>) {
    let r = reference();
    let c = &r["check_cases"]["table_3_5_2"];
    let x: F16State = floats(&c["x"]).try_into().unwrap();
    let u: F16Controls = floats(&c["u"]).try_into().unwrap();
    (c["xcg"].as_f64().unwrap(), x, u, floats(&c["xd_expected"]))
}

#[test]
fn all_13_derivatives_within_1e6_relative() {
    let (xcg, x, u, want) = check_case();
    let f16 = F16::new().with_xcg(xcg).unwrap();
    let d = f16.derivatives(&x, &u).unwrap();
    for (i, (g, w)) in d.state_dot.iter().zip(&want).enumerate() {
        let e = rel_err(*g, *w);
        assert!(
            e <= 1e-6,
            "xd[{i}] ({}) = {g}, book {w}, rel err {e:.2e}",
            acsim::f16_model::STATE_INFO[i].name
        );
    }
}

#[test]
fn intermediate_outputs_of_the_check_case() {
    // Independent recomputation of the air data and outputs from the book's formulas.
    let (xcg, x, u, want) = check_case();
    let f16 = F16::new().with_xcg(xcg).unwrap();
    let d = f16.derivatives(&x, &u).unwrap();
    let tfac = 1.0 - 0.703e-5 * 10_000.0;
    let t = 519.0 * tfac;
    let rho = 0.002377 * f64::powf(tfac, 4.14);
    let mach = 500.0 / (1.4 * 1716.3 * t).sqrt();
    let qbar = 0.5 * rho * 500.0 * 500.0;
    assert!(rel_err(d.outputs[out::MACH], mach) < 1e-14);
    assert!(rel_err(d.outputs[out::QBAR], qbar) < 1e-14);
    // Thrust at 90 % power: MIL + (MAX - MIL)*(90 - 50)*0.02, both tables interpolated
    // bilinearly at (Mach, 10 000 ft) from the reference data.
    let r = reference();
    let tab = |k: &str| -> Vec<Vec<f64>> {
        r["tables"][k]["values"]
            .as_array()
            .unwrap()
            .iter()
            .map(floats)
            .collect()
    };
    let (tmil, tmax) = (tab("THRUST_MIL"), tab("THRUST_MAX"));
    let fm = (mach - 0.4) / 0.2; // between the Mach 0.4 and 0.6 rows; alt column 1 = 10 000 ft
    let at = |t: &Vec<Vec<f64>>| t[2][1] + fm * (t[3][1] - t[2][1]);
    let want_thrust = at(&tmil) + (at(&tmax) - at(&tmil)) * 40.0 * 0.02;
    assert!(rel_err(d.outputs[out::THRUST], want_thrust) < 1e-12);
    // The check case's power-lag derivative: commanded 217.38*0.9 - 117.38 = 78.262 %,
    // both above 50 %: PDOT = 5*(78.262 - 90).
    assert!(rel_err(d.state_dot[12], 5.0 * (217.38 * 0.9 - 117.38 - 90.0)) < 1e-12);
    assert!(rel_err(d.state_dot[12], want[12]) < 1e-6);
    // AN = -AZ/g and ALAT = AY/g: recover AZ, AY from the force equations of subroutine F,
    // WDOT = Q*U - P*V + g*cos(theta)*cos(phi) + AZ (and VDOT likewise), evaluated from the
    // book's published derivatives. VDOT and WDOT follow from VT, alpha, beta rates.
    let (vt, al, be) = (x[0], x[1], x[2]);
    let (p, q, rr) = (x[6], x[7], x[8]);
    let (ph, th) = (x[3], x[4]);
    let (uu, vv, ww) = (
        vt * al.cos() * be.cos(),
        vt * be.sin(),
        vt * al.sin() * be.cos(),
    );
    // d/dt of u, v, w from (VT, alpha, beta) and their published rates.
    let (vtd, ald, bed) = (want[0], want[1], want[2]);
    let vdot = vtd * be.sin() + vt * be.cos() * bed;
    let wdot =
        vtd * al.sin() * be.cos() + vt * al.cos() * be.cos() * ald - vt * al.sin() * be.sin() * bed;
    let g = 32.17;
    let az = wdot - (q * uu - p * vv + g * th.cos() * ph.cos());
    let ay = vdot - (p * ww - rr * uu + g * th.cos() * ph.sin());
    assert!(
        (d.outputs[out::AN] - (-az / g)).abs() < 1e-5,
        "AN {} vs {}",
        d.outputs[out::AN],
        -az / g
    );
    assert!(
        (d.outputs[out::ALAT] - ay / g).abs() < 1e-5,
        "ALAT {} vs {}",
        d.outputs[out::ALAT],
        ay / g
    );
}

#[test]
fn exact_inertia_form_moves_pdot_by_about_2e4() {
    let (xcg, x, u, want) = check_case();
    let f16 = F16::new()
        .with_xcg(xcg)
        .unwrap()
        .with_inertia(InertiaForm::Exact);
    let d = f16.derivatives(&x, &u).unwrap();
    let ep = rel_err(d.state_dot[6], want[6]);
    let eq = rel_err(d.state_dot[7], want[7]);
    let er = rel_err(d.state_dot[8], want[8]);
    // Reference guidance: Pdot 2.0e-4, Qdot 6.5e-5, Rdot 1.0e-4 relative.
    assert!((1.5e-4..2.5e-4).contains(&ep), "Pdot rel err {ep:.3e}");
    assert!((4e-5..9e-5).contains(&eq), "Qdot rel err {eq:.3e}");
    assert!((0.7e-4..1.3e-4).contains(&er), "Rdot rel err {er:.3e}");
    // The force equations do not depend on the inertia form.
    let d0 = F16::new()
        .with_xcg(xcg)
        .unwrap()
        .derivatives(&x, &u)
        .unwrap();
    assert_eq!(d.state_dot[0], d0.state_dot[0]);
}
