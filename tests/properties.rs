//! Property tests (proptest) of the models' contract (DESIGN.md §1, §3): derivatives are
//! finite everywhere in the data envelope (F-16: α −10…45°, β ±30°, surfaces within their
//! limits; transport: its envelope, both configurations); a NaN or infinite input is a typed
//! `ModelError::NonFinite` naming the variable, never a panic or a silent NaN; inputs outside
//! the equations' domain are `ModelError::OutOfDomain`.

use acsim::f16_model::{F16Controls, F16State};
use acsim::free_body::FreeBody;
use acsim::transport::{TransportControls, TransportState};
use acsim::{Aircraft, ModelError, Transport, TransportConfig, F16};
use proptest::prelude::*;

/// The documented variable names, in vector order (DESIGN.md §3).
const F16_STATES: [&str; 13] = [
    "vt_fps",
    "alpha_rad",
    "beta_rad",
    "phi_rad",
    "theta_rad",
    "psi_rad",
    "p_rps",
    "q_rps",
    "r_rps",
    "north_ft",
    "east_ft",
    "alt_ft",
    "power_pct",
];
const F16_CONTROLS: [&str; 4] = ["throttle", "elevator_deg", "aileron_deg", "rudder_deg"];
const TRANSPORT_STATES: [&str; 6] = [
    "vt_fps",
    "alpha_rad",
    "theta_rad",
    "q_rps",
    "alt_ft",
    "range_ft",
];
const TRANSPORT_CONTROLS: [&str; 2] = ["throttle", "elevator_deg"];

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

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn f16_derivatives_are_finite_in_the_envelope(
        x in f16_state(),
        u in f16_controls(),
        xcg in 0.2..0.45f64,
    ) {
        let ac = F16::new().with_xcg(xcg).unwrap();
        let d = ac.derivatives(&x, &u);
        prop_assert!(d.is_ok(), "{:?} at x = {:?}, u = {:?}", d, x, u);
        let d = d.unwrap();
        prop_assert!(all_finite(&d.state_dot), "state_dot {:?}", d.state_dot);
        prop_assert!(all_finite(&d.outputs), "outputs {:?}", d.outputs);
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
        let d = ac.derivatives(&x, &u);
        prop_assert!(d.is_ok(), "{:?} at x = {:?}, u = {:?}", d, x, u);
        let d = d.unwrap();
        prop_assert!(all_finite(&d.state_dot), "state_dot {:?}", d.state_dot);
        prop_assert!(all_finite(&d.outputs), "outputs {:?}", d.outputs);
    }

    #[test]
    fn f16_non_finite_input_is_a_typed_error_naming_it(
        x in f16_state(),
        u in f16_controls(),
        i in 0usize..17,
        bad in non_finite(),
    ) {
        let ac = F16::new();
        let (mut x, mut u) = (x, u);
        let (kind, name) = if i < 13 {
            x[i] = bad;
            ("state", F16_STATES[i])
        } else {
            u[i - 13] = bad;
            ("control", F16_CONTROLS[i - 13])
        };
        let r = ac.derivatives(&x, &u);
        prop_assert!(is_non_finite(&r, kind, name), "{kind} {name} = {bad}: {:?}", r);
    }

    #[test]
    fn transport_non_finite_input_is_a_typed_error_naming_it(
        x in transport_state(),
        u in transport_controls(),
        i in 0usize..8,
        bad in non_finite(),
    ) {
        let ac = Transport::new();
        let (mut x, mut u) = (x, u);
        let (kind, name) = if i < 6 {
            x[i] = bad;
            ("state", TRANSPORT_STATES[i])
        } else {
            u[i - 6] = bad;
            ("control", TRANSPORT_CONTROLS[i - 6])
        };
        let r = ac.derivatives(&x, &u);
        prop_assert!(is_non_finite(&r, kind, name), "{kind} {name} = {bad}: {:?}", r);
    }

    #[test]
    fn f16_nonpositive_airspeed_is_out_of_domain(
        x in f16_state(),
        u in f16_controls(),
        vt in prop_oneof![Just(0.0), Just(-0.0), -1000.0..0.0f64],
    ) {
        let mut x = x;
        x[0] = vt;
        let r = F16::new().derivatives(&x, &u);
        prop_assert!(
            matches!(r, Err(ModelError::OutOfDomain { name: "vt_fps", value, .. }) if value == vt),
            "vt {vt}: {:?}", r
        );
    }

    #[test]
    fn f16_altitude_at_or_below_minus_10000_ft_is_out_of_domain(
        x in f16_state(),
        u in f16_controls(),
        alt in prop_oneof![Just(-10_000.0), -1e7..-10_000.0f64],
    ) {
        let mut x = x;
        x[11] = alt;
        let r = F16::new().derivatives(&x, &u);
        prop_assert!(
            matches!(r, Err(ModelError::OutOfDomain { name: "alt_ft", value, .. }) if value == alt),
            "alt {alt}: {:?}", r
        );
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
