//! Integrator order and tolerance on a smooth 5 s F-16 flight, against a reference solution
//! (RK4 at dt = 1/3200 s): halving dt divides the error by 2 (Euler), 4 (RK2), 16 (RK4);
//! adaptive RK45 meets its tolerance. RK45 is also checked on ODEs with known solutions
//! (harmonic oscillator, exponential decay), and `Simulation` against the bare steppers.

use std::sync::OnceLock;

use acsim::f16_model::{F16Controls, F16State};
use acsim::integrators::{euler_step, rk2_step, rk45_integrate, rk4_step};
use acsim::{Aircraft, Integrator, ModelError, SimConfig, Simulation, F16};

/// Near the book's level trim at 502 ft/s, sea level, xcg 0.35 (Table 3.6-3: alpha = theta =
/// 0.03691 rad, throttle 0.1385, elevator -0.7588 deg), perturbed by p = 0.1 rad/s,
/// q = 0.05 rad/s, beta = 0.02 rad. Over 5 s alpha stays between 2.1 and 3.2 deg, inside one
/// table segment, so the right-hand side is smooth along the trajectory (CL, CN are linear
/// through beta = 0 because their |beta| = 0 rows are zero).
const X0: F16State = [
    502.0, 0.03691, 0.02, 0.0, 0.03691, 0.0, 0.1, 0.05, 0.0, 0.0, 0.0, 0.0, 9.0,
];
const U: F16Controls = [0.1385, -0.7588, 0.0, 0.0];
const T_END: f64 = 5.0;

fn f16() -> F16 {
    F16::new().with_xcg(0.35).unwrap()
}

#[derive(Debug, Clone, Copy)]
enum Method {
    Euler,
    Rk2,
    Rk4,
}

/// Fly X0 for T_END seconds with fixed steps `dt` (T_END / dt steps).
fn fly(method: Method, dt: f64) -> F16State {
    let ac = f16();
    let f = |x: &F16State| ac.derivatives(x, &U).map(|d| d.state_dot);
    let n = (T_END / dt).round() as usize;
    assert!(
        (n as f64 * dt - T_END).abs() < 1e-12,
        "dt must divide T_END"
    );
    let mut x = X0;
    for _ in 0..n {
        x = match method {
            Method::Euler => euler_step(f, &x, dt),
            Method::Rk2 => rk2_step(f, &x, dt),
            Method::Rk4 => rk4_step(f, &x, dt),
        }
        .expect("model evaluates along the trajectory");
    }
    x
}

fn reference() -> &'static F16State {
    static REF: OnceLock<F16State> = OnceLock::new();
    REF.get_or_init(|| fly(Method::Rk4, 1.0 / 3200.0))
}

/// Largest component error, each scaled by (1 + |reference|) so that feet, ft/s and radians
/// weigh alike.
fn error(x: &F16State) -> f64 {
    x.iter()
        .zip(reference())
        .map(|(a, b)| (a - b).abs() / (1.0 + b.abs()))
        .fold(0.0, f64::max)
}

fn ratios(method: Method, dts: &[f64]) -> Vec<f64> {
    let errs: Vec<f64> = dts.iter().map(|&dt| error(&fly(method, dt))).collect();
    errs.windows(2).map(|w| w[0] / w[1]).collect()
}

#[test]
fn the_flight_is_nontrivial_and_stays_in_one_alpha_segment() {
    let x = reference();
    // The perturbation moves the aircraft: speed, attitude and position all change.
    assert!((x[0] - X0[0]).abs() > 1.0, "VT {}", x[0]);
    assert!((x[4] - X0[4]).abs() > 0.01, "theta {}", x[4]);
    assert!(x[9] > 2000.0, "north {}", x[9]);
    assert!(x[3].abs() > 0.005, "phi {}", x[3]);
    // Along the flight alpha stays in (0, 5) deg.
    let ac = f16();
    let f = |x: &F16State| ac.derivatives(x, &U).map(|d| d.state_dot);
    let mut y = X0;
    for _ in 0..500 {
        y = rk4_step(f, &y, 0.01).unwrap();
        let a = y[1].to_degrees();
        assert!(a > 0.0 && a < 5.0, "alpha {a} deg");
    }
}

/// Halving the step divides a method's global error by 2^order: 16 for RK4, 4 for RK2
/// (Heun), 2 for Euler, each over steps small enough to be in the asymptotic range.
#[test]
fn fixed_step_error_falls_by_two_to_the_order_when_dt_halves() {
    let cases = [
        (Method::Rk4, [0.04, 0.02, 0.01], 12.0..=20.0),
        (Method::Rk2, [0.02, 0.01, 0.005], 3.4..=4.6),
        (Method::Euler, [0.005, 0.0025, 0.00125], 1.7..=2.3),
    ];
    for (method, dts, range) in cases {
        for r in ratios(method, &dts) {
            assert!(range.contains(&r), "{method:?} error ratio {r}");
        }
    }
}

#[test]
fn rk45_meets_its_tolerance_and_error_shrinks_with_it() {
    let ac = f16();
    let f = |x: &F16State| ac.derivatives(x, &U).map(|d| d.state_dot);
    let xr = reference();
    let mut prev = f64::INFINITY;
    for tol in [1e-5, 1e-7, 1e-9, 1e-11] {
        let out = rk45_integrate(f, &X0, T_END, 0.01, tol, tol).unwrap();
        // Each component within 100 x (atol + rtol |x|).
        for (i, (a, b)) in out.x.iter().zip(xr).enumerate() {
            let e = (a - b).abs();
            assert!(
                e <= 100.0 * tol * (1.0 + b.abs()),
                "tol {tol:e}: state {i} error {e:e}"
            );
        }
        let err = error(&out.x);
        assert!(
            err < prev / 10.0,
            "tol {tol:e}: error {err:e} not 10x below {prev:e}"
        );
        prev = err;
        assert!(out.accepted > 0 && out.next_h_s > 0.0);
    }
}

#[test]
fn simulation_rk45_follows_the_reference() {
    let tol = 1e-9;
    let config = SimConfig {
        integrator: Integrator::Rk45 {
            rtol: tol,
            atol: tol,
        },
        max_step_s: 0.05,
        ..SimConfig::default()
    };
    let mut sim = Simulation::new(f16(), X0, U, 0.0, config).unwrap();
    for _ in 0..50 {
        sim.step(0.1).unwrap();
    }
    assert_eq!(sim.time_s(), 0.0 + 50.0 * 0.1);
    for (i, (a, b)) in sim.state().iter().zip(reference()).enumerate() {
        let e = (a - b).abs();
        assert!(e <= 100.0 * tol * (1.0 + b.abs()), "state {i} error {e:e}");
    }
}

#[test]
fn simulation_substeps_match_the_bare_steppers() {
    // step(0.1) with max_step_s 0.02 takes five RK4 (or Euler, RK2) steps of 0.02 s.
    for (integrator, method) in [
        (Integrator::Rk4, Method::Rk4),
        (Integrator::Rk2, Method::Rk2),
        (Integrator::Euler, Method::Euler),
    ] {
        let config = SimConfig {
            integrator,
            max_step_s: 0.02,
            ..SimConfig::default()
        };
        let mut sim = Simulation::new(f16(), X0, U, 0.0, config).unwrap();
        for _ in 0..50 {
            sim.step(0.1).unwrap();
        }
        let want = fly(method, 0.02);
        for (i, (a, b)) in sim.state().iter().zip(&want).enumerate() {
            assert!(
                (a - b).abs() <= 1e-9 * (1.0 + b.abs()),
                "{}: state {i}: {a} vs {b}",
                integrator.name()
            );
        }
    }
}

// ----- ODEs with known solutions -----

/// Harmonic oscillator x'' = -x with time as a third state: x = cos t, v = -sin t.
fn oscillator(y: &[f64; 3]) -> Result<[f64; 3], ModelError> {
    Ok([y[1], -y[0], 1.0])
}

#[test]
fn rk45_on_the_harmonic_oscillator_lands_on_the_end_and_meets_tolerance() {
    for (duration, h0) in [
        (10.3, 0.1),
        (7.0, 0.5),
        (0.37, 1.0),
        (2.0 * std::f64::consts::PI, 0.01),
    ] {
        let mut prev = f64::INFINITY;
        for (rtol, atol) in [(1e-6, 1e-8), (1e-8, 1e-10), (1e-10, 1e-12)] {
            let out =
                rk45_integrate(oscillator, &[1.0, 0.0, 0.0], duration, h0, rtol, atol).unwrap();
            // The time state integrates exactly 1: it ends on the requested end time.
            assert!(
                (out.x[2] - duration).abs() <= 1e-13 * duration,
                "duration {duration}: ended at t = {}",
                out.x[2]
            );
            let ex = out.x[0] - duration.cos();
            let ev = out.x[1] + duration.sin();
            let err = ex.abs().max(ev.abs());
            assert!(
                err <= 100.0 * (atol + rtol),
                "duration {duration}, rtol {rtol:e}: error {err:e}"
            );
            // Energy x^2 + v^2 = 1 likewise.
            let energy = out.x[0] * out.x[0] + out.x[1] * out.x[1];
            assert!((energy - 1.0).abs() <= 200.0 * (atol + rtol));
            assert!(err < prev, "error must shrink with the tolerance");
            prev = err;
        }
    }
}

#[test]
fn rk45_on_exponential_decay() {
    let f = |y: &[f64; 1]| -> Result<[f64; 1], ModelError> { Ok([-y[0]]) };
    for rtol in [1e-6, 1e-9, 1e-12] {
        let out = rk45_integrate(f, &[1.0], 3.0, 0.1, rtol, rtol * 1e-3).unwrap();
        let want = (-3.0f64).exp();
        let e = (out.x[0] - want).abs() / want;
        assert!(e <= 100.0 * rtol, "rtol {rtol:e}: relative error {e:e}");
    }
}

#[test]
fn rk45_reports_a_failing_right_hand_side() {
    // x' = 1 with the right-hand side failing beyond x = 0.5: the error comes back, no panic.
    let f = |y: &[f64; 1]| -> Result<[f64; 1], &'static str> {
        if y[0] > 0.5 {
            Err("beyond 0.5")
        } else {
            Ok([1.0])
        }
    };
    let r = rk45_integrate(f, &[0.0], 1.0, 0.1, 1e-8, 1e-10);
    assert!(matches!(
        r,
        Err(acsim::integrators::AdaptiveError::Rhs("beyond 0.5"))
    ));
}

#[test]
fn rk45_with_a_non_positive_first_step_returns_promptly() {
    // A public function must not hang or integrate backwards on a bad first-step guess: it
    // either chooses a step itself (and reaches exp(-1)) or reports an error inside the
    // interval. Run in a thread so a hang fails the test instead of stalling the suite.
    for h0 in [0.0, -0.1] {
        let (tx, rx) = std::sync::mpsc::channel();
        std::thread::spawn(move || {
            let f = |y: &[f64; 1]| -> Result<[f64; 1], ModelError> { Ok([-y[0]]) };
            tx.send(rk45_integrate(f, &[1.0], 1.0, h0, 1e-8, 1e-10))
                .ok();
        });
        match rx.recv_timeout(std::time::Duration::from_secs(10)) {
            Err(_) => panic!("rk45_integrate with h0 = {h0} did not return within 10 s"),
            Ok(Ok(out)) => {
                let e = (out.x[0] - (-1.0f64).exp()).abs();
                assert!(e < 1e-6, "h0 = {h0}: x(1) = {}", out.x[0]);
            }
            Ok(Err(acsim::integrators::AdaptiveError::StepSizeTooSmall { t_s, h_s })) => {
                assert!(
                    (0.0..=1.0).contains(&t_s) && h_s >= 0.0,
                    "h0 = {h0}: error at t = {t_s} with h = {h_s}, outside the interval [0, 1]"
                );
            }
            Ok(Err(e)) => panic!("h0 = {h0}: unexpected {e:?}"),
        }
    }
}
