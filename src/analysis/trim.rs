//! Steady-state trim (Stevens & Lewis Sec. 3.6): controls and free states such that the
//! chosen state derivatives vanish, solved to machine precision.
//!
//! Each aircraft maps a vector of unknowns to a full state and controls through the book's
//! constraints ([`Trim`], the contract in [`crate::model::trim`], implemented beside each
//! aircraft's data); the solver here is generic: Levenberg–Marquardt on the residual vector
//! (the book used a simplex, kept here as the fallback), converged to a residual norm
//! ≤ 1e-10 by default. Warm starts ([`trim_from`]) make sweeps fast.

pub use crate::dynamics::trim_constraints as constraints;
pub use crate::model::trim::{Trim, TrimError, TrimKind, TrimTarget};

use crate::math::solve::{levenberg_marquardt, nelder_mead, Solution, SolveOptions};
use crate::math::vector::StateVector;
use crate::model::aircraft::Aircraft;

/// Solver settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrimOptions {
    /// Required residual norm (the book's weighted cost, square-rooted).
    pub tolerance: f64,
    /// Iteration limit for Levenberg–Marquardt.
    pub max_iterations: usize,
    /// Try the simplex when Levenberg–Marquardt does not converge.
    pub simplex_fallback: bool,
    /// Reject trims outside the data envelope.
    pub check_envelope: bool,
}

impl Default for TrimOptions {
    fn default() -> Self {
        TrimOptions {
            tolerance: 1e-10,
            max_iterations: 100,
            simplex_fallback: true,
            check_envelope: true,
        }
    }
}

/// A trimmed flight condition.
#[derive(Debug, Clone, PartialEq)]
pub struct TrimPoint<A: Aircraft> {
    /// The full trimmed state.
    pub state: A::State,
    /// The trimmed controls.
    pub controls: A::Controls,
    /// Residual norm at the trim.
    pub residual: f64,
    /// Solver iterations used.
    pub iterations: usize,
    /// The target it was trimmed for.
    pub target: TrimTarget,
    /// The solver's unknowns (used to warm-start the next trim).
    pub unknowns: Vec<f64>,
}

/// Trim `aircraft` at `target`, starting from the aircraft's own guess.
pub fn trim<A: Trim>(
    aircraft: &A,
    target: &TrimTarget,
    opts: &TrimOptions,
) -> Result<TrimPoint<A>, TrimError> {
    validate(aircraft, target)?;
    let z0 = aircraft.trim_guess(target)?;
    solve(aircraft, target, &z0, opts)
}

/// Trim `aircraft` at `target`, warm-started from a nearby trim (e.g. the previous point of
/// a sweep).
pub fn trim_from<A: Trim>(
    aircraft: &A,
    target: &TrimTarget,
    start: &TrimPoint<A>,
    opts: &TrimOptions,
) -> Result<TrimPoint<A>, TrimError> {
    validate(aircraft, target)?;
    match solve(aircraft, target, &start.unknowns, opts) {
        Ok(p) => Ok(p),
        // A poor warm start is no reason to fail: fall back to a cold start.
        Err(TrimError::NoTrim { .. }) => trim(aircraft, target, opts),
        Err(e) => Err(e),
    }
}

fn validate<A: Trim>(aircraft: &A, t: &TrimTarget) -> Result<(), TrimError> {
    let bad = |name, value, problem| {
        Err(TrimError::InvalidTarget {
            name,
            value,
            problem,
        })
    };
    if !(t.vt_fps.is_finite() && t.vt_fps > 0.0) {
        return bad("vt_fps", t.vt_fps, "must be a positive finite airspeed");
    }
    if !t.alt_ft.is_finite() {
        return bad("alt_ft", t.alt_ft, "must be finite");
    }
    if !(t.gamma_rad.is_finite() && t.gamma_rad.abs() < core::f64::consts::FRAC_PI_2) {
        return bad("gamma_rad", t.gamma_rad, "must be finite and within ±90°");
    }
    if !t.psi_rad.is_finite() {
        return bad("psi_rad", t.psi_rad, "must be finite");
    }
    let rate = match t.kind {
        TrimKind::WingsLevel => 0.0,
        TrimKind::Turn { turn_rate_rps: r }
        | TrimKind::PullUp { pitch_rate_rps: r }
        | TrimKind::Roll { roll_rate_rps: r } => r,
    };
    if !rate.is_finite() {
        return bad("rate_rps", rate, "must be finite");
    }
    aircraft.trim_check_target(t)
}

/// Check a trimmed point against [`Trim::trim_limits`]: the first violated limit, as a
/// [`TrimError::OutsideEnvelope`].
pub fn check_envelope<A: Trim>(
    a: &A,
    state: &A::State,
    controls: &A::Controls,
) -> Result<(), TrimError> {
    for lim in a.trim_limits() {
        let value = lim.value(state, controls);
        if !lim.contains(value) {
            return Err(TrimError::OutsideEnvelope {
                name: lim.name,
                value,
                min: lim.min,
                max: lim.max,
            });
        }
    }
    Ok(())
}

fn residual_at<A: Trim>(a: &A, t: &TrimTarget, z: &[f64]) -> Result<Vec<f64>, ()> {
    let (x, u) = a.trim_compose(t, z).ok_or(())?;
    let d = a.derivatives(&x, &u).map_err(|_| ())?;
    Ok(a.trim_residual(&d.state_dot))
}

fn solve<A: Trim>(
    a: &A,
    t: &TrimTarget,
    z0: &[f64],
    opts: &TrimOptions,
) -> Result<TrimPoint<A>, TrimError> {
    let scales = a.trim_scales();
    let so = SolveOptions {
        tolerance: opts.tolerance,
        max_iterations: opts.max_iterations,
        ..SolveOptions::default()
    };
    let f = |z: &[f64]| residual_at(a, t, z);
    // The model must be evaluable at the start, or the target itself is the problem.
    if let Some((x, u)) = a.trim_compose(t, z0) {
        a.derivatives(&x, &u)?;
    }
    let lm = levenberg_marquardt(f, z0, scales, &so);
    let mut best: Option<Solution> = lm;
    let mut used = best.as_ref().map_or(0, |s| s.iterations);
    if opts.simplex_fallback && !best.as_ref().is_some_and(|s| s.converged) {
        if let Some(s) = nelder_mead(f, z0, scales, 4000) {
            used += s.iterations;
            if let Some(p) = levenberg_marquardt(f, &s.z, scales, &so) {
                used += p.iterations;
                if best.as_ref().is_none_or(|b| p.residual < b.residual) {
                    best = Some(p);
                }
            }
        }
    }
    let best = best.ok_or(TrimError::NoTrim {
        residual: f64::INFINITY,
        iterations: used,
    })?;
    if !best.converged {
        return Err(TrimError::NoTrim {
            residual: best.residual,
            iterations: used,
        });
    }
    let (state, controls) = a.trim_compose(t, &best.z).ok_or(TrimError::NoTrim {
        residual: best.residual,
        iterations: used,
    })?;
    if opts.check_envelope {
        check_envelope(a, &state, &controls)?;
    }
    debug_assert!(state.first_non_finite().is_none());
    Ok(TrimPoint {
        state,
        controls,
        residual: best.residual,
        iterations: used,
        target: *t,
        unknowns: best.z,
    })
}
