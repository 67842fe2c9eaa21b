//! Physics invariants of the flat-Earth equations with the force-free test body
//! (`acsim::free_body::FreeBody`, the F-16's exact inertia): torque-free motion keeps the
//! angular momentum magnitude |H| and the rotational energy (with and without the engine's
//! rotor momentum), and free fall follows the analytic parabola.

use acsim::free_body::{FreeBody, FreeBodyState};
use acsim::integrators::rk4_step;
use acsim::Aircraft;

/// Stevens & Lewis F-16 inertia (slug·ft²), J = [[Jx,0,-Jxz],[0,Jy,0],[-Jxz,0,Jz]].
const JX: f64 = 9496.0;
const JY: f64 = 55814.0;
const JZ: f64 = 63100.0;
const JXZ: f64 = 982.0;

/// |J ω + [hx, 0, 0]| and ½ ωᵀ J ω, computed here from the inertia matrix.
fn invariants(x: &FreeBodyState, hx: f64) -> (f64, f64) {
    let (p, q, r) = (x[6], x[7], x[8]);
    let jw = [JX * p - JXZ * r, JY * q, -JXZ * p + JZ * r];
    let h = [jw[0] + hx, jw[1], jw[2]];
    let h_mag = (h[0] * h[0] + h[1] * h[1] + h[2] * h[2]).sqrt();
    (h_mag, 0.5 * (p * jw[0] + q * jw[1] + r * jw[2]))
}

fn integrate(body: &FreeBody, x0: FreeBodyState, dt: f64, t_end: f64) -> Vec<FreeBodyState> {
    let f = |x: &FreeBodyState| body.derivatives(x, &[]).map(|d| d.state_dot);
    let n = (t_end / dt).round() as usize;
    let mut out = vec![x0];
    let mut x = x0;
    for _ in 0..n {
        x = rk4_step(f, &x, dt).expect("free body evaluates");
        out.push(x);
    }
    out
}

/// Tumbling initial conditions: spin near the minor (x) and major (z) axes with sizeable
/// off-axis rates, so all three rates vary; attitude starts level (theta stays well inside
/// ±90°, away from the Euler-angle singularity).
fn tumbling_cases() -> Vec<FreeBodyState> {
    let level = |p: f64, q: f64, r: f64| -> FreeBodyState {
        [
            300.0, 0.05, 0.02, 0.0, 0.0, 0.0, p, q, r, 0.0, 0.0, 10_000.0,
        ]
    };
    vec![
        level(2.0, 0.3, -0.4),
        level(0.3, 0.2, 1.5),
        level(-1.2, 0.25, 0.6),
    ]
}

#[test]
fn torque_free_motion_keeps_h_and_energy() {
    // Observed drift is ~1e-14 at dt = 1 ms; 1e-11 leaves a wide margin.
    const TOL: f64 = 1e-11;
    for hx in [0.0, 160.0] {
        let body = FreeBody::new(0.0, hx);
        for x0 in tumbling_cases() {
            let (h0, e0) = invariants(&x0, hx);
            // The model's outputs are the same invariants.
            let d0 = body.derivatives(&x0, &[]).unwrap();
            assert!((d0.outputs[0] - h0).abs() <= 1e-12 * h0);
            assert!((d0.outputs[1] - e0).abs() <= 1e-12 * e0);
            let traj = integrate(&body, x0, 1.0 / 1000.0, 10.0);
            let (mut dp, mut dq, mut dr) = (0.0f64, 0.0f64, 0.0f64);
            for x in &traj {
                let (h, e) = invariants(x, hx);
                assert!(
                    ((h - h0) / h0).abs() < TOL,
                    "hx {hx}, x0 {x0:?}: |H| drifted {:e}",
                    (h - h0) / h0
                );
                assert!(
                    ((e - e0) / e0).abs() < TOL,
                    "hx {hx}, x0 {x0:?}: energy drifted {:e}",
                    (e - e0) / e0
                );
                dp = dp.max((x[6] - x0[6]).abs());
                dq = dq.max((x[7] - x0[7]).abs());
                dr = dr.max((x[8] - x0[8]).abs());
                // Outputs agree along the way.
                let d = body.derivatives(x, &[]).unwrap();
                assert!((d.outputs[0] - h).abs() <= 1e-12 * h0);
                assert!((d.outputs[1] - e).abs() <= 1e-12 * e0);
            }
            // The motion is a real tumble: every rate changes.
            assert!(
                dp > 0.01 && dq > 0.01 && dr > 0.01,
                "rates barely moved: {dp} {dq} {dr}"
            );
        }
    }
}

#[test]
fn engine_momentum_couples_the_rates() {
    // The rotor's momentum enters the moment equations (eq. 2.5-19) through c4, c7, c9: a pure
    // pitch rate about the principal y axis is a steady spin without it, and turns the body
    // (p-dot = c4 hx q, r-dot = c9 hx q) with it.
    let x0: FreeBodyState = [
        300.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 1000.0,
    ];
    let without = integrate(&FreeBody::new(0.0, 0.0), x0, 1e-3, 1.0);
    let with = integrate(&FreeBody::new(0.0, 160.0), x0, 1e-3, 1.0);
    let last = without.last().unwrap();
    assert!(last[6].abs() < 1e-15 && last[8].abs() < 1e-15 && (last[7] - 0.5).abs() < 1e-15);
    // With the rotor, q x hx gives r-dot = c9 hx q (and p-dot = c4 hx q) at the start.
    let r1 = with[1][8];
    let c9 = JX / (JX * JZ - JXZ * JXZ);
    let want = c9 * 160.0 * 0.5 * 1e-3;
    assert!(
        (r1 - want).abs() <= 1e-3 * want,
        "r after 1 ms {r1:e}, want {want:e}"
    );
}

#[test]
fn free_fall_is_a_parabola() {
    const G: f64 = 32.17;
    const V0: f64 = 100.0;
    let body = FreeBody::new(G, 0.0);
    // Start at 0 ft (the free body has no ground) so the drop is read without cancellation.
    let h0 = 0.0;
    let x0: FreeBodyState = [V0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, h0];
    let dt = 1e-3;
    let traj = integrate(&body, x0, dt, 10.0);
    for (k, x) in traj.iter().enumerate().skip(1) {
        let t = k as f64 * dt;
        let rel = |got: f64, want: f64| ((got - want) / want).abs();
        let drop = h0 - x[11];
        assert!(
            rel(drop, 0.5 * G * t * t) < 1e-9,
            "t {t}: dropped {drop}, want {}",
            0.5 * G * t * t
        );
        assert!(rel(x[9], V0 * t) < 1e-9, "t {t}: north {}", x[9]);
        let vt = (V0 * V0 + (G * t) * (G * t)).sqrt();
        assert!(rel(x[0], vt) < 1e-9, "t {t}: VT {} want {vt}", x[0]);
        // The body does not rotate; the velocity turns down: alpha = atan(g t / V0).
        assert!(
            rel(x[1], (G * t / V0).atan()) < 1e-9,
            "t {t}: alpha {}",
            x[1]
        );
        for i in [2, 3, 4, 5, 6, 7, 8, 10] {
            assert_eq!(x[i], 0.0, "t {t}: state {i} = {}", x[i]);
        }
    }
}
