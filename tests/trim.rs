//! Trim against the book (Stevens & Lewis Table 3.6-3, first column, from the reference
//! data set) and against the physics of each steady flight.

mod common;

use acsim::f16_model::{ctrl, out};
use acsim::rigid_body::idx;
use acsim::{
    trim, trim_from, Aircraft, SimConfig, Simulation, Transport, TransportConfig, TrimError,
    TrimKind, TrimOptions, TrimTarget, F16,
};
use common::{level_trim, reference};

/// `x` rounded to `digits` significant digits equals `printed`.
fn matches_printed(x: f64, printed: f64, digits: i32) -> bool {
    let mag = printed.abs().log10().floor() as i32;
    let q = 10f64.powi(digits - 1 - mag);
    (x * q).round() / q == printed
}

#[test]
fn level_trim_matches_table_3_6_3_first_column() {
    let r = reference();
    let c = &r["check_cases"]["level_trim_nominal"]["case"];
    let f16 = F16::new().with_xcg(c["xcg"].as_f64().unwrap()).unwrap();
    let p = level_trim(&f16, 502.0, 0.0);
    assert!(p.residual <= 1e-10, "residual {}", p.residual);
    // Printed to 4 significant digits in the book.
    for (got, key) in [
        (p.state[idx::ALPHA], "alpha"),
        (p.state[idx::THETA], "theta"),
        (p.controls[ctrl::THROTTLE], "thtl"),
        (p.controls[ctrl::ELEVATOR], "el"),
    ] {
        let printed = c[key].as_f64().unwrap();
        assert!(
            matches_printed(got, printed, 4),
            "{key}: {got} vs book {printed}"
        );
    }
    // The exact symmetric trim: the book's tiny aileron/rudder/beta are trimmer residue.
    assert!(p.controls[ctrl::AILERON].abs() < 1e-9);
    assert!(p.controls[ctrl::RUDDER].abs() < 1e-9);
    assert!(p.state[idx::BETA].abs() < 1e-9);
    assert_eq!(p.state[idx::PHI], 0.0);
}

fn fly<A: Aircraft>(a: &A, x: A::State, u: A::Controls, seconds: f64) -> Simulation<A> {
    let mut sim = Simulation::new(a.clone(), x, u, 0.0, SimConfig::default()).unwrap();
    sim.run(seconds, 0.01, |_, s| *s.controls(), |_| {})
        .unwrap();
    sim
}

#[test]
fn every_trim_kind_zeroes_its_derivatives() {
    let f16 = F16::new().with_xcg(0.3).unwrap();
    let base = TrimTarget::level(502.0, 0.0);
    for kind in [
        TrimKind::WingsLevel,
        TrimKind::Turn { turn_rate_rps: 0.3 },
        TrimKind::PullUp {
            pitch_rate_rps: 0.3,
        },
        TrimKind::Roll { roll_rate_rps: 0.3 },
    ] {
        let p = trim(&f16, &base.with_kind(kind), &TrimOptions::default()).unwrap();
        assert!(p.residual <= 1e-10, "{kind:?}: residual {}", p.residual);
        let d = f16.derivatives(&p.state, &p.controls).unwrap().state_dot;
        for i in [
            idx::VT,
            idx::ALPHA,
            idx::BETA,
            idx::P,
            idx::Q,
            idx::R,
            acsim::f16_model::POWER,
        ] {
            assert!(d[i].abs() <= 1e-9, "{kind:?}: xd[{i}] = {:e}", d[i]);
        }
        // Level (gamma = 0): no altitude rate at the trim instant.
        assert!(
            d[idx::ALT].abs() <= 1e-9,
            "{kind:?}: alt rate {:e}",
            d[idx::ALT]
        );
        match kind {
            TrimKind::Turn { turn_rate_rps } => {
                assert!(
                    (d[idx::PSI] - turn_rate_rps).abs() < 1e-12,
                    "psi rate {}",
                    d[idx::PSI]
                );
            }
            TrimKind::PullUp { pitch_rate_rps } => {
                assert!((d[idx::THETA] - pitch_rate_rps).abs() < 1e-12);
            }
            TrimKind::Roll { roll_rate_rps } => {
                assert!((d[idx::PHI] - roll_rate_rps).abs() < 1e-12);
            }
            TrimKind::WingsLevel => {}
        }
    }
}

#[test]
fn steady_trims_stay_put_for_10_s() {
    // Wings-level at xcg = 0.3 (stable) and the coordinated turn are true equilibria: the
    // airspeed, incidence and rates stay at the trim over 10 s of RK4 flight.
    for (xcg, kind, tol) in [
        (0.3, TrimKind::WingsLevel, 1e-8),
        (0.3, TrimKind::Turn { turn_rate_rps: 0.3 }, 1e-8),
        // At xcg = 0.35 the pitch divergence (+0.098 /s) grows round-off by e^1 over 10 s.
        (0.35, TrimKind::WingsLevel, 1e-8),
    ] {
        let f16 = F16::new().with_xcg(xcg).unwrap();
        let p = trim(
            &f16,
            &TrimTarget::level(502.0, 0.0).with_kind(kind),
            &TrimOptions::default(),
        )
        .unwrap();
        let sim = fly(&f16, p.state, p.controls, 10.0);
        for i in [
            idx::VT,
            idx::ALPHA,
            idx::BETA,
            idx::PHI,
            idx::THETA,
            idx::P,
            idx::Q,
            idx::R,
            idx::ALT,
        ] {
            let drift = (sim.state()[i] - p.state[i]).abs();
            assert!(
                drift < tol * p.state[idx::VT].max(1.0),
                "{kind:?} xcg {xcg}: state {i} drifted {drift:e}"
            );
        }
        if let TrimKind::Turn { turn_rate_rps } = kind {
            let psi = sim.state()[idx::PSI];
            assert!(
                (psi - 10.0 * turn_rate_rps).abs() < 1e-8,
                "heading after 10 s: {psi}"
            );
        }
    }
}

#[test]
fn power_curve_sweep_converges_from_130_to_800_fps() {
    let f16 = F16::new();
    let opts = TrimOptions {
        check_envelope: false,
        ..TrimOptions::default()
    };
    let mut prev = None;
    let mut throttle = Vec::new();
    for k in 0..=67 {
        let vt = 130.0 + 10.0 * k as f64;
        let t = TrimTarget::level(vt, 0.0);
        let p = match &prev {
            Some(p) => trim_from(&f16, &t, p, &opts),
            None => trim(&f16, &t, &opts),
        }
        .unwrap_or_else(|e| panic!("{vt} ft/s: {e}"));
        assert!(p.residual <= 1e-10, "{vt} ft/s: residual {}", p.residual);
        throttle.push(p.controls[ctrl::THROTTLE]);
        prev = Some(p);
    }
    // The power curve's "bucket": throttle falls from the back side, has a minimum, rises.
    let (imin, tmin) = throttle
        .iter()
        .enumerate()
        .min_by(|a, b| a.1.total_cmp(b.1))
        .map(|(i, t)| (i, *t))
        .unwrap();
    let vmin = 130.0 + 10.0 * imin as f64;
    assert!(
        (300.0..450.0).contains(&vmin),
        "minimum power at {vmin} ft/s"
    );
    assert!(throttle[0] > 3.0 * tmin && throttle[throttle.len() - 1] > 2.0 * tmin);
}

#[test]
fn warm_started_sweep_takes_fewer_iterations_than_cold_trims() {
    let f16 = F16::new();
    let o = TrimOptions::default();
    let (mut warm_total, mut cold_total) = (0, 0);
    let mut prev = trim(&f16, &TrimTarget::level(200.0, 0.0), &o).unwrap();
    for k in 1..=60 {
        let t = TrimTarget::level(200.0 + 10.0 * k as f64, 0.0);
        let cold = trim(&f16, &t, &o).unwrap();
        let warm = trim_from(&f16, &t, &prev, &o).unwrap();
        assert!((warm.controls[0] - cold.controls[0]).abs() < 1e-9);
        warm_total += warm.iterations;
        cold_total += cold.iterations;
        prev = warm;
    }
    assert!(
        warm_total < cold_total,
        "warm {warm_total} vs cold {cold_total} iterations"
    );
}

#[test]
fn infeasible_requests_fail_with_typed_errors() {
    let f16 = F16::new();
    let o = TrimOptions::default();
    // 50 ft/s: far below the stall speed; the only equilibrium is far beyond the data.
    match trim(&f16, &TrimTarget::level(50.0, 0.0), &o) {
        Err(TrimError::OutsideEnvelope { name, .. }) => assert_eq!(name, "alpha_rad"),
        Err(TrimError::NoTrim { .. }) => {}
        other => panic!("expected a typed failure, got {other:?}"),
    }
    for bad in [f64::NAN, -100.0, 0.0] {
        assert!(matches!(
            trim(&f16, &TrimTarget::level(bad, 0.0), &o),
            Err(TrimError::InvalidTarget { name: "vt_fps", .. })
        ));
    }
    assert!(matches!(
        trim(&f16, &TrimTarget::level(500.0, -20_000.0), &o),
        Err(TrimError::InvalidTarget { name: "alt_ft", .. })
    ));
    // A turn at 2 rad/s and 200 ft/s needs 12.5 g: no trim in the data.
    let tight = TrimTarget::level(200.0, 0.0).with_kind(TrimKind::Turn { turn_rate_rps: 2.0 });
    assert!(trim(&f16, &tight, &o).is_err());
    assert!(matches!(
        trim(
            &Transport::new(),
            &TrimTarget::level(500.0, 0.0).with_kind(TrimKind::Roll { roll_rate_rps: 0.1 }),
            &o
        ),
        Err(TrimError::Unsupported { .. })
    ));
}

#[test]
fn climbing_trim_has_the_requested_flight_path_angle() {
    let f16 = F16::new();
    let gamma = 5f64.to_radians();
    let p = trim(
        &f16,
        &TrimTarget::level(600.0, 10_000.0).with_gamma(gamma),
        &TrimOptions::default(),
    )
    .unwrap();
    let d = f16.derivatives(&p.state, &p.controls).unwrap();
    // Climb rate = VT sin(gamma).
    assert!((d.state_dot[idx::ALT] - 600.0 * gamma.sin()).abs() < 1e-8);
    assert!(d.outputs[out::THRUST] > 0.0);
}

#[test]
fn transport_trims_clean_and_landing() {
    for (config, vt, alt) in [
        (TransportConfig::Clean, 500.0, 0.0),
        (TransportConfig::Landing, 250.0, 0.0),
    ] {
        let tr = Transport::new().with_config(config);
        let p = trim(&tr, &TrimTarget::level(vt, alt), &TrimOptions::default()).unwrap();
        assert!(p.residual <= 1e-10, "{config:?}: residual {}", p.residual);
        let d = tr.derivatives(&p.state, &p.controls).unwrap();
        for i in 0..4 {
            assert!(
                d.state_dot[i].abs() <= 1e-9,
                "{config:?}: xd[{i}] = {:e}",
                d.state_dot[i]
            );
        }
        // Vertical force balance of level flight: L + T sin(alpha) = W, with
        // L = qbar S (CL0 + CLA alpha_deg) from the data set.
        let k = &tr.data().constants;
        let cfg = match config {
            TransportConfig::Clean => tr.data().clean,
            TransportConfig::Landing => tr.data().landing,
        };
        let alpha = p.state[1];
        let qs = d.outputs[1] * k.wing_area_ft2;
        // alpha in degrees with the listing's RTOD = 57.29578.
        let lift = qs * (cfg.cl0 + k.cla_per_deg * alpha * 57.29578);
        let thrust = d.outputs[2];
        let w = k.mass_slug * k.g_fps2;
        assert!(
            ((lift + thrust * alpha.sin()) - w).abs() < 1e-6 * w,
            "{config:?}"
        );
        // Landing configuration needs more throttle at half the speed? It needs a positive one.
        assert!(p.controls[0] > 0.0 && p.controls[0] < 1.0);
    }
}
