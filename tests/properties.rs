//! Property tests (proptest) of the models' contract (DESIGN.md §1, §3): derivatives are
//! finite everywhere in the data envelope (F-16: α −10…45°, β ±30°, surfaces within their
//! limits; transport: its envelope, both configurations); a NaN or infinite input is a typed
//! `ModelError::NonFinite` naming the variable, never a panic or a silent NaN; inputs outside
//! the equations' domain are `ModelError::OutOfDomain`.

use acsim::f16_model::{F16Controls, F16State};
use acsim::free_body::FreeBody;
use acsim::transport::{TransportControls, TransportState};
use acsim::{Aircraft, ModelError, StateVector, Transport, TransportConfig, F16};
use proptest::prelude::*;

mod common;
use common::{F16_CONTROLS, F16_STATES, TRANSPORT_CONTROLS, TRANSPORT_STATES};

const PI: f64 = std::f64::consts::PI;

fn rad(deg: f64) -> f64 {
    deg.to_radians()
}

/// A state anywhere in the F-16's data envelope.
fn f16_state() -> impl Strategy<Value = F16State> {
    (
        (100.0..1000.0f64, -10.0..45.0f64, -30.0..30.0f64),
        (-PI..PI, -79.9..79.9f64, -PI..PI),
        (-2.0..2.0f64, -2.0..2.0f64, -2.0..2.0f64),
        (-1e6..1e6f64, -1e6..1e6f64, 0.0..40_000.0f64, 0.0..100.0f64),
    )
        .prop_map(|((vt, a, b), (phi, th, psi), (p, q, r), (n, e, h, pow))| {
            [vt, rad(a), rad(b), phi, rad(th), psi, p, q, r, n, e, h, pow]
        })
}

/// Controls within the F-16's limits (throttle 0..1, elevator ±25, aileron ±21.5, rudder ±30).
fn f16_controls() -> impl Strategy<Value = F16Controls> {
    (
        0.0..=1.0f64,
        -25.0..=25.0f64,
        -21.5..=21.5f64,
        -30.0..=30.0f64,
    )
        .prop_map(|(t, e, a, r)| [t, e, a, r])
}

fn transport_state() -> impl Strategy<Value = TransportState> {
    (
        150.0..900.0f64,
        -5.0..20.0f64,
        -30.0..30.0f64,
        -1.0..1.0f64,
        0.0..40_000.0f64,
        -1e6..1e6f64,
    )
        .prop_map(|(vt, a, th, q, h, x)| [vt, rad(a), rad(th), q, h, x])
}

fn transport_controls() -> impl Strategy<Value = TransportControls> {
    (0.0..=1.0f64, -25.0..=25.0f64).prop_map(|(t, e)| [t, e])
}

fn non_finite() -> impl Strategy<Value = f64> {
    prop_oneof![Just(f64::NAN), Just(f64::INFINITY), Just(f64::NEG_INFINITY)]
}

fn all_finite(v: &[f64]) -> bool {
    v.iter().all(|x| x.is_finite())
}

/// `r` is `NonFinite` for `kind` and `name`.
fn is_non_finite<T>(r: &Result<T, ModelError>, kind: &str, name: &str) -> bool {
    matches!(r, Err(ModelError::NonFinite { kind: k, name: n, value })
        if *k == kind && *n == name && !value.is_finite())
}

/// The derivative at `(x, u)` evaluates, and its state derivative and outputs are finite.
fn finite_derivatives<A: Aircraft>(ac: &A, x: &A::State, u: &A::Controls) -> Result<(), String> {
    let d = ac
        .derivatives(x, u)
        .map_err(|e| format!("{e:?} at x = {x:?}, u = {u:?}"))?;
    if !all_finite(d.state_dot.as_slice()) {
        return Err(format!("state_dot {:?}", d.state_dot));
    }
    if !all_finite(d.outputs.as_slice()) {
        return Err(format!("outputs {:?}", d.outputs));
    }
    Ok(())
}

/// Set F-16 state `i` to `v` and check the derivative is `ModelError::OutOfDomain` naming
/// that state and value.
fn out_of_domain(mut x: F16State, u: F16Controls, i: usize, v: f64) -> Result<(), String> {
    x[i] = v;
    match F16::new().derivatives(&x, &u) {
        Err(ModelError::OutOfDomain { name, value, .. }) if name == F16_STATES[i] && value == v => {
            Ok(())
        }
        r => Err(format!("{} = {v}: {:?}", F16_STATES[i], r.map(|_| ()))),
    }
}

/// Put `bad` into variable `i` of the concatenated (state, controls) and check the derivative
/// is `ModelError::NonFinite` naming that variable (`states`/`controls` are the documented
/// names).
fn poisoned<A: Aircraft>(
    ac: &A,
    mut x: A::State,
    mut u: A::Controls,
    i: usize,
    bad: f64,
    states: &[&str],
    controls: &[&str],
) -> Result<(), String> {
    let n = states.len();
    let (kind, name) = if i < n {
        x.as_mut_slice()[i] = bad;
        ("state", states[i])
    } else {
        u.as_mut_slice()[i - n] = bad;
        ("control", controls[i - n])
    };
    let r = ac.derivatives(&x, &u);
    if is_non_finite(&r, kind, name) {
        Ok(())
    } else {
        Err(format!("{kind} {name} = {bad}: {:?}", r.map(|_| ())))
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn f16_derivatives_are_finite_in_the_envelope(
        x in f16_state(),
        u in f16_controls(),
        xcg in 0.2..0.45f64,
    ) {
        let ac = F16::new().with_xcg(xcg).unwrap();
        let r = finite_derivatives(&ac, &x, &u);
        prop_assert!(r.is_ok(), "{}", r.unwrap_err());
    }

    #[test]
    fn transport_derivatives_are_finite_in_the_envelope(
        x in transport_state(),
        u in transport_controls(),
        xcg in 0.1..0.4f64,
        landing in any::<bool>(),
    ) {
        let config = if landing { TransportConfig::Landing } else { TransportConfig::Clean };
        let ac = Transport::new().with_config(config).with_xcg(xcg).unwrap();
        let r = finite_derivatives(&ac, &x, &u);
        prop_assert!(r.is_ok(), "{}", r.unwrap_err());
    }

    /// Both aircraft: `i` picks one of the F-16's 17 inputs and one of the transport's 8.
    #[test]
    fn a_non_finite_input_is_a_typed_error_naming_it(
        (xf, uf) in (f16_state(), f16_controls()),
        (xt, ut) in (transport_state(), transport_controls()),
        i in 0usize..(17 * 8),
        bad in non_finite(),
    ) {
        let f16 = poisoned(&F16::new(), xf, uf, i % 17, bad, &F16_STATES, &F16_CONTROLS);
        prop_assert!(f16.is_ok(), "F-16: {}", f16.unwrap_err());
        let tr = poisoned(&Transport::new(), xt, ut, i / 17, bad, &TRANSPORT_STATES, &TRANSPORT_CONTROLS);
        prop_assert!(tr.is_ok(), "transport: {}", tr.unwrap_err());
    }

    /// VT ≤ 0 (the wind-axis equations divide by it) and altitude ≤ −10 000 ft (the book's
    /// thrust-table index would leave its array, `MIN_ALT_FT`) are outside the domain.
    #[test]
    fn f16_outside_the_equations_domain_is_out_of_domain(
        x in f16_state(),
        u in f16_controls(),
        (i, v) in prop_oneof![
            (Just(0usize), prop_oneof![Just(0.0), Just(-0.0), -1000.0..0.0f64]),
            (Just(11usize), prop_oneof![Just(-10_000.0), -1e7..-10_000.0f64]),
        ],
    ) {
        let r = out_of_domain(x, u, i, v);
        prop_assert!(r.is_ok(), "{}", r.unwrap_err());
    }

    #[test]
    fn f16_between_minus_10000_and_0_ft_extrapolates_the_thrust_table(
        x in f16_state(),
        u in f16_controls(),
        alt in -9_999.0..0.0f64,
    ) {
        let mut x = x;
        x[11] = alt;
        let d = F16::new().derivatives(&x, &u);
        prop_assert!(d.is_ok(), "alt {alt}: {:?}", d);
        let d = d.unwrap();
        prop_assert!(all_finite(&d.state_dot) && all_finite(&d.outputs));
    }

    #[test]
    fn transport_nonpositive_airspeed_is_out_of_domain(
        x in transport_state(),
        u in transport_controls(),
        vt in prop_oneof![Just(0.0), -1000.0..0.0f64],
    ) {
        let mut x = x;
        x[0] = vt;
        let r = Transport::new().derivatives(&x, &u);
        prop_assert!(
            matches!(r, Err(ModelError::OutOfDomain { name: "vt_fps", .. })),
            "vt {vt}: {:?}", r
        );
    }
}

#[test]
fn every_f16_variable_is_named_when_non_finite() {
    // Deterministic sweep: each of the 17 inputs, each non-finite value, at the check case.
    let x0: F16State = [
        500.0, 0.5, -0.2, -1.0, 1.0, -1.0, 0.7, -0.8, 0.9, 1000.0, 900.0, 10000.0, 90.0,
    ];
    let u0: F16Controls = [0.9, 20.0, -15.0, -20.0];
    let ac = F16::new();
    assert!(ac.derivatives(&x0, &u0).is_ok());
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        for (i, name) in F16_STATES.iter().enumerate() {
            let mut x = x0;
            x[i] = bad;
            let r = ac.derivatives(&x, &u0);
            assert!(is_non_finite(&r, "state", name), "{name} = {bad}: {r:?}");
            // The message names the variable.
            let msg = r.unwrap_err().to_string();
            assert!(msg.contains(name), "{msg}");
        }
        for (i, name) in F16_CONTROLS.iter().enumerate() {
            let mut u = u0;
            u[i] = bad;
            let r = ac.derivatives(&x0, &u);
            assert!(is_non_finite(&r, "control", name), "{name} = {bad}: {r:?}");
        }
    }
    // The state and control tables the model declares are the documented names.
    let declared: Vec<&str> = ac.state_info().iter().map(|v| v.name).collect();
    assert_eq!(declared, F16_STATES);
    let declared: Vec<&str> = ac.control_info().iter().map(|v| v.name).collect();
    assert_eq!(declared, F16_CONTROLS);
}

#[test]
fn domain_edges() {
    let x0: F16State = [
        500.0, 0.1, 0.0, 0.0, 0.1, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1000.0, 50.0,
    ];
    let u0: F16Controls = [0.5, 0.0, 0.0, 0.0];
    let ac = F16::new();
    let out_of_domain = |x: &F16State, var: &str| matches!(ac.derivatives(x, &u0), Err(ModelError::OutOfDomain { name, .. }) if name == var);
    // theta = ±90 deg is the Euler-angle singularity; |beta| = 90 deg makes u = w = 0.
    for (i, v, var) in [
        (4, PI / 2.0, "theta_rad"),
        (4, -PI / 2.0, "theta_rad"),
        (2, PI / 2.0, "beta_rad"),
        (2, -PI / 2.0, "beta_rad"),
        (11, 1.0 / 0.703e-5, "alt_ft"),
        (11, 2e5, "alt_ft"),
    ] {
        let mut x = x0;
        x[i] = v;
        assert!(
            out_of_domain(&x, var),
            "{var} = {v}: {:?}",
            ac.derivatives(&x, &u0)
        );
    }
    // The free body has the same airspeed domain.
    let body = FreeBody::new(32.17, 0.0);
    let mut xb = [0.0; 12];
    xb[0] = 0.0;
    assert!(matches!(
        body.derivatives(&xb, &[]),
        Err(ModelError::OutOfDomain { name: "vt_fps", .. })
    ));
    xb[0] = f64::NAN;
    assert!(matches!(
        body.derivatives(&xb, &[]),
        Err(ModelError::NonFinite { name: "vt_fps", .. })
    ));
}
