//! Linear analysis of the autopilot at a trim (Stevens & Lewis 3rd ed. Sec. 4.5–4.6): the
//! F-16 linearized by [`crate::analysis::linearize`], the actuators 20.2/(s + 20.2) on each surface,
//! and the controller's continuous equivalent (integrators as 1/s, washout τs/(τs + 1),
//! `atan`/`asin` guidance laws linearized about level flight). Gives the closed-loop poles
//! and the margins of each loop broken at its actuator input with the other loops closed.
//!
//! The 50 Hz sampling is not modelled here: its zero-order hold adds a delay of about
//! `dt_s/2` (≈ 3° of phase at 5 rad/s); the simulation tests cover it.

use nalgebra::{Complex, DMatrix};

use super::{Autopilot, G_FPS2};
use crate::aircraft::f16_model::F16;
use crate::analysis::linearize::{linearize, DEFAULT_REL_STEP};
use crate::analysis::modes::eigenvalues;
use crate::analysis::trim::TrimPoint;
use crate::control::linear::{loop_margins, LoopMargins, StateSpace};
use crate::dynamics::rigid_body::idx;
use crate::earth::atmosphere::{air_data, RHO0_SLUG_PER_FT3};
use crate::error::ModelError;
use crate::model::aircraft::Aircraft;

/// The actuator bandwidth of the book's F-16 surfaces, rad/s (20.2/(s + 20.2), Sec. 4.5).
pub const ACTUATOR_BANDWIDTH_RPS: f64 = 20.2;

/// Closed-loop poles and loop margins at one trim.
#[derive(Debug, Clone, PartialEq)]
pub struct Analysis {
    /// Open-loop poles of the longitudinal model (VT, α, θ, q, power).
    pub open_loop_longitudinal: Vec<Complex<f64>>,
    /// Poles of the pitch-rate CAS alone (q_cmd = 0, throttle fixed): plant, elevator
    /// actuator, CAS integrator.
    pub cas: Vec<Complex<f64>>,
    /// Poles with all longitudinal loops closed (altitude, flight path, CAS, auto-throttle).
    pub longitudinal: Vec<Complex<f64>>,
    /// Poles with all lateral-directional loops closed (heading, bank, yaw damper).
    pub lateral: Vec<Complex<f64>>,
    /// The elevator loop broken at the actuator input, the other longitudinal loops closed.
    pub elevator: Option<LoopMargins>,
    /// The throttle loop broken at the throttle, the other longitudinal loops closed.
    pub throttle: Option<LoopMargins>,
    /// The aileron loop broken at the actuator input, the rudder loop closed.
    pub aileron: Option<LoopMargins>,
    /// The rudder loop broken at the actuator input, the aileron loop closed.
    pub rudder: Option<LoopMargins>,
}

fn select(a: &DMatrix<f64>, rows: &[usize], cols: &[usize]) -> DMatrix<f64> {
    DMatrix::from_fn(rows.len(), cols.len(), |i, j| a[(rows[i], cols[j])])
}

/// Plant states `xs` of the full model with actuators on the inputs `us` (the first `lags`
/// of them get an actuator; the rest drive the plant directly), outputs `c` (rows over the
/// plant states, zero on the actuator states).
fn augmented(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    xs: &[usize],
    us: &[(usize, bool)],
    c: DMatrix<f64>,
) -> StateSpace {
    let n = xs.len();
    let lags: Vec<usize> = (0..us.len()).filter(|&k| us[k].1).collect();
    let na = n + lags.len();
    let mut aa = DMatrix::zeros(na, na);
    aa.view_mut((0, 0), (n, n)).copy_from(&select(a, xs, xs));
    let mut bb = DMatrix::zeros(na, us.len());
    for (k, &(u, lagged)) in us.iter().enumerate() {
        let col = select(b, xs, &[u]);
        if lagged {
            let s = n + lags.iter().position(|&l| l == k).unwrap_or(0);
            aa.view_mut((0, s), (n, 1)).copy_from(&col);
            aa[(s, s)] = -ACTUATOR_BANDWIDTH_RPS;
            bb[(s, k)] = ACTUATOR_BANDWIDTH_RPS;
        } else {
            bb.view_mut((0, k), (n, 1)).copy_from(&col);
        }
    }
    let mut cc = DMatrix::zeros(c.nrows(), na);
    cc.view_mut((0, 0), (c.nrows(), n)).copy_from(&c);
    let p = c.nrows();
    StateSpace {
        a: aa,
        b: bb,
        c: cc,
        d: DMatrix::zeros(p, us.len()),
    }
}

/// Unit row `scale·e_k` of length n.
fn unit(n: usize, k: usize, scale: f64) -> Vec<f64> {
    let mut r = vec![0.0; n];
    r[k] = scale;
    r
}

fn rows(r: &[Vec<f64>]) -> DMatrix<f64> {
    DMatrix::from_fn(r.len(), r[0].len(), |i, j| r[i][j])
}

/// Drop the controller states that nothing drives (an integrator whose gain is zero: its
/// row of A and B is zero, it stays at zero and would only add a spurious root at 0).
fn prune(c: StateSpace) -> StateSpace {
    let keep: Vec<usize> = (0..c.n())
        .filter(|&i| {
            c.a.row(i)
                .iter()
                .chain(c.b.row(i).iter())
                .any(|v| *v != 0.0)
        })
        .collect();
    let all_in: Vec<usize> = (0..c.b.ncols()).collect();
    let all_out: Vec<usize> = (0..c.c.nrows()).collect();
    StateSpace {
        a: select(&c.a, &keep, &keep),
        b: select(&c.b, &keep, &all_in),
        c: select(&c.c, &all_out, &keep),
        d: c.d,
    }
}

fn close(plant: &StateSpace, ctrl: &StateSpace) -> StateSpace {
    let s = ctrl.after(plant);
    let m = s.b.ncols();
    s.feedback(&DMatrix::identity(m, m))
        .expect("no algebraic loop: the plant is strictly proper")
}

fn broken(plant: &StateSpace, ctrl: &StateSpace, which: usize) -> Option<LoopMargins> {
    let s = ctrl.after(plant);
    let m = s.b.ncols();
    let k = DMatrix::from_fn(m, m, |i, j| if i == j && i != which { 1.0 } else { 0.0 });
    let cl = s.feedback(&k)?;
    let t = StateSpace {
        a: cl.a.clone(),
        b: cl.b.columns(which, 1).into_owned(),
        c: cl.c.rows(which, 1).into_owned(),
        d: cl.d.view((which, which), (1, 1)).into_owned(),
    };
    loop_margins(&t)
}

/// Analyse `ap` on `f16` linearized at the trim `tp`.
pub fn analyze(f16: &F16, tp: &TrimPoint<F16>, ap: &Autopilot) -> Result<Analysis, ModelError> {
    let lm = linearize(f16, &tp.state, &tp.controls, DEFAULT_REL_STEP)?;
    let (a, b) = (&lm.a, &lm.b);
    let g = &ap.gains;
    let vt0 = tp.state[idx::VT];
    let qbar = air_data(vt0, tp.state[idx::ALT], RHO0_SLUG_PER_FT3).qbar_psf;
    let k = ap.surface_scale(qbar);
    let rtod = 180.0 / core::f64::consts::PI;
    let pos = |name: &str| f16.state_info().iter().position(|v| v.name == name);
    let ix = |name: &str| pos(name).expect("F-16 state name");
    let (thr, el, ail, rud) = (0, 1, 2, 3);

    // Longitudinal. Plant states VT, α, θ, q, power, h (+ elevator actuator).
    let xs = [
        ix("vt_fps"),
        ix("alpha_rad"),
        ix("theta_rad"),
        ix("q_rps"),
        ix("power_pct"),
        ix("alt_ft"),
    ];
    let open = select(a, &xs[..5], &xs[..5]);
    let n = xs.len();
    // y = [vt, α_deg, q_dps, h, ḣ]; ḣ is the altitude row of A (B's row is zero).
    let hdot_row: Vec<f64> = xs.iter().map(|&j| a[(ix("alt_ft"), j)]).collect();
    let y = rows(&[
        unit(n, 0, 1.0),
        unit(n, 1, rtod),
        unit(n, 3, rtod),
        unit(n, 5, 1.0),
        hdot_row,
    ]);
    let plant = augmented(a, b, &xs, &[(thr, false), (el, true)], y);
    // e_q = q_dps − c·(ḣ_cmd − ḣ), ḣ_cmd = −kp_h·h + z_h, c = RTOD·k_γ/VT.
    let c = rtod * g.k_gamma_ps / vt0;
    let eq = [0.0, 0.0, 1.0, c * g.kp_alt_ps, c];
    let (kq, kiq) = (k * g.kp_q_s, k * g.ki_q);
    let ctrl = prune(StateSpace {
        a: rows(&[vec![0.0; 3], vec![-kiq * c, 0.0, 0.0], vec![0.0; 3]]),
        b: rows(&[
            vec![0.0, 0.0, 0.0, -g.ki_alt_ps2, 0.0],
            eq.iter().map(|v| kiq * v).collect(),
            vec![-g.ki_vt_per_ft, 0.0, 0.0, 0.0, 0.0],
        ]),
        c: rows(&[vec![0.0, 0.0, 1.0], vec![-kq * c, 1.0, 0.0]]),
        d: rows(&[
            vec![-g.kp_vt_per_fps, 0.0, 0.0, 0.0, 0.0],
            (0..5)
                .map(|j| kq * eq[j] + if j == 1 { k * g.k_alpha } else { 0.0 })
                .collect(),
        ]),
    });
    let longitudinal = eigenvalues(&close(&plant, &ctrl).a);
    let elevator = broken(&plant, &ctrl, 1);
    let throttle = broken(&plant, &ctrl, 0);

    // The CAS alone: plant VT, α, θ, q, power + actuator; y = [α_deg, q_dps].
    let n5 = 5;
    let cas_plant = augmented(
        a,
        b,
        &xs[..5],
        &[(el, true)],
        rows(&[unit(n5, 1, rtod), unit(n5, 3, rtod)]),
    );
    let cas_ctrl = prune(StateSpace {
        a: DMatrix::zeros(1, 1),
        b: rows(&[vec![0.0, kiq]]),
        c: rows(&[vec![1.0]]),
        d: rows(&[vec![k * g.k_alpha, kq]]),
    });
    let cas = eigenvalues(&close(&cas_plant, &cas_ctrl).a);

    // Lateral. States β, φ, p, r, ψ (+ aileron, rudder actuators); y = [β, φ, p, r] in
    // deg and deg/s, and ψ in rad.
    let ls = [
        ix("beta_rad"),
        ix("phi_rad"),
        ix("p_rps"),
        ix("r_rps"),
        ix("psi_rad"),
    ];
    let ln = ls.len();
    let lat_plant = augmented(
        a,
        b,
        &ls,
        &[(ail, true), (rud, true)],
        rows(&[
            unit(ln, 0, rtod),
            unit(ln, 1, rtod),
            unit(ln, 2, rtod),
            unit(ln, 3, rtod),
            unit(ln, 4, 1.0),
        ]),
    );
    let tau = g.washout_tau_s;
    // φ_cmd_deg = −RTOD·k_ψ·VT/g·ψ (atan linearized), washout state ξ: ξ̇ = (r − ξ)/τ.
    let kpsi = rtod * g.k_heading_ps * vt0 / G_FPS2;
    let lat_ctrl = StateSpace {
        a: rows(&[vec![-1.0 / tau]]),
        b: rows(&[vec![0.0, 0.0, 0.0, 1.0 / tau, 0.0]]),
        c: rows(&[vec![0.0], vec![-k * g.k_r_s]]),
        d: rows(&[
            vec![0.0, k * g.k_phi, k * g.k_p_s, 0.0, k * g.k_phi * kpsi],
            vec![k * g.k_beta, 0.0, 0.0, k * g.k_r_s, 0.0],
        ]),
    };
    let lateral = eigenvalues(&close(&lat_plant, &lat_ctrl).a);
    Ok(Analysis {
        open_loop_longitudinal: eigenvalues(&open),
        cas,
        longitudinal,
        lateral,
        elevator,
        throttle,
        aileron: broken(&lat_plant, &lat_ctrl, 0),
        rudder: broken(&lat_plant, &lat_ctrl, 1),
    })
}
