//! Explicit Runge–Kutta integrators: Euler, RK2 (Heun), RK4 and adaptive Dormand–Prince
//! RK4(5). Stateless and allocation-free: every stage is a stack value.
//!
//! The right-hand side is `f(x) -> Result<ẋ, E>` with the controls held over the step
//! (zero-order hold), as the book's simulation programs do.

use std::str::FromStr;

use crate::math::lane::Lane;
use crate::math::vector::StateVector;
use crate::names::{self, Named, UnknownName};

/// Integration method.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum Integrator {
    /// Forward Euler, first order.
    Euler,
    /// Heun's method (explicit trapezoid), second order.
    Rk2,
    /// Classical fourth-order Runge–Kutta.
    Rk4,
    /// Dormand–Prince 5(4) with step-size control to the given tolerances.
    Rk45 {
        /// Relative tolerance.
        rtol: f64,
        /// Absolute tolerance (in state units).
        atol: f64,
    },
}

impl Integrator {
    /// RK45 with the default tolerances (rtol 1e-8, atol 1e-10).
    pub const RK45_DEFAULT: Integrator = Integrator::Rk45 {
        rtol: 1e-8,
        atol: 1e-10,
    };

    /// The methods by name and FMU code (`solver.integrator`), RK45 with its default
    /// tolerances: the one table the CLI, the FMU and Python parse from.
    pub const TABLE: [Named<Integrator>; 4] = [
        Named {
            name: "euler",
            code: 0,
            value: Integrator::Euler,
            description: "forward Euler (1st order)",
        },
        Named {
            name: "rk2",
            code: 1,
            value: Integrator::Rk2,
            description: "Heun (2nd order)",
        },
        Named {
            name: "rk4",
            code: 2,
            value: Integrator::Rk4,
            description: "classical Runge-Kutta (4th order)",
        },
        Named {
            name: "rk45",
            code: 3,
            value: Integrator::RK45_DEFAULT,
            description: "adaptive Dormand-Prince 5(4), rtol 1e-8, atol 1e-10",
        },
    ];

    /// Parse a method name: `euler`, `rk2`, `rk4`, `rk45` ([`Integrator::TABLE`]).
    pub fn from_name(name: &str) -> Option<Integrator> {
        name.parse().ok()
    }

    /// The method's row in [`Integrator::TABLE`].
    pub fn row(&self) -> &'static Named<Integrator> {
        let i = match self {
            Integrator::Euler => 0,
            Integrator::Rk2 => 1,
            Integrator::Rk4 => 2,
            Integrator::Rk45 { .. } => 3,
        };
        &Self::TABLE[i]
    }

    /// The method's name.
    pub fn name(&self) -> &'static str {
        self.row().name
    }

    /// The method with FMU code `code` ([`Integrator::TABLE`]).
    pub fn from_code(code: i64) -> Result<Integrator, UnknownName> {
        names::by_code(&Self::TABLE, "integrator", code).map(|r| r.value)
    }
}

impl FromStr for Integrator {
    type Err = UnknownName;

    fn from_str(name: &str) -> Result<Integrator, UnknownName> {
        names::by_name(&Self::TABLE, "integrator", name).map(|r| r.value)
    }
}

/// A time-varying right-hand side `f(τ, x)`, τ the offset into the step, s; an error
/// stops the step.
pub trait Rhs<V, E>: FnMut(f64, &V) -> Result<V, E> {}
impl<V, E, F: FnMut(f64, &V) -> Result<V, E>> Rhs<V, E> for F {}

/// The autonomous form `name(f(x), x, ...)` of a time-varying integrator `at(f(τ, x), x, ...)`:
/// the offset τ ignored.
macro_rules! autonomous {
    ($(#[$doc:meta])* $name:ident => $at:ident($x:ident $(, $arg:ident: $ty:ty)*) -> $ret:ty) => {
        $(#[$doc])*
        #[inline]
        pub fn $name<V: StateVector, E>(
            mut f: impl FnMut(&V) -> Result<V, E>,
            $x: &V,
            $($arg: $ty),*
        ) -> $ret {
            $at(|_, x| f(x), $x $(, $arg)*)
        }
    };
}

autonomous!(
    /// One forward-Euler step.
    euler_step => euler_step_at(x, h: f64) -> Result<V, E>
);
autonomous!(
    /// One Heun (RK2) step.
    rk2_step => rk2_step_at(x, h: f64) -> Result<V, E>
);
autonomous!(
    /// One classical RK4 step.
    rk4_step => rk4_step_at(x, h: f64) -> Result<V, E>
);
autonomous!(
    /// One Dormand–Prince step: the 5th-order solution and the scaled error norm
    /// (RMS of `err_i / (atol + rtol·max(|x_i|, |x_new_i|))`; ≤ 1 means accepted).
    dopri5_step => dopri5_step_at(x, h: f64, rtol: f64, atol: f64) -> Result<(V, f64), E>
);
autonomous!(
    /// Integrate over `duration` with Dormand–Prince, landing exactly on the end, starting
    /// with step `h0` (clipped to the interval). Standard controller: safety 0.9, growth
    /// within [0.2, 5], exponent 1/5.
    rk45_integrate => rk45_integrate_at(
        x0, duration: f64, h0: f64, rtol: f64, atol: f64
    ) -> Result<AdaptiveOutcome<V>, AdaptiveError<E>>
);

/// One forward-Euler step of a time-varying right-hand side `f(τ, x)`, τ the offset into
/// the step (here 0).
#[inline]
pub fn euler_step_at<V: StateVector, E>(mut f: impl Rhs<V, E>, x: &V, h: f64) -> Result<V, E> {
    Ok(x.add_scaled(h, &f(0.0, x)?))
}

/// One Heun (RK2) step of `f(τ, x)` (stages at τ = 0 and h).
#[inline]
pub fn rk2_step_at<V: StateVector, E>(mut f: impl Rhs<V, E>, x: &V, h: f64) -> Result<V, E> {
    let k1 = f(0.0, x)?;
    let k2 = f(h, &x.add_scaled(h, &k1))?;
    let mut out = *x;
    for ((o, a), b) in out
        .as_mut_slice()
        .iter_mut()
        .zip(k1.as_slice())
        .zip(k2.as_slice())
    {
        *o += 0.5 * h * (a + b);
    }
    Ok(out)
}

/// One classical RK4 step of `f(τ, x)` (stages at τ = 0, h/2, h/2, h): what a simulation
/// uses when an input moves within the step (an actuator's exact response to a held
/// command).
#[inline]
pub fn rk4_step_at<V: StateVector, E>(mut f: impl Rhs<V, E>, x: &V, h: f64) -> Result<V, E> {
    let k1 = f(0.0, x)?;
    let k2 = f(0.5 * h, &x.add_scaled(0.5 * h, &k1))?;
    let k3 = f(0.5 * h, &x.add_scaled(0.5 * h, &k2))?;
    let k4 = f(h, &x.add_scaled(h, &k3))?;
    let mut out = *x;
    let h6 = h / 6.0;
    for (i, o) in out.as_mut_slice().iter_mut().enumerate() {
        let k = [
            k1.as_slice()[i],
            k2.as_slice()[i],
            k3.as_slice()[i],
            k4.as_slice()[i],
        ];
        *o = rk4_combine(*o, k, h6);
    }
    Ok(out)
}

/// RK4's update of one state element, `x + h/6 (k1 + 2 (k2 + k3) + k4)` (`h6` = h/6): the
/// arithmetic [`rk4_step_at`] and [`rk4_lanes`] share.
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn rk4_combine<L: Lane>(x: L, k: [L; 4], h6: f64) -> L {
    x + (k[0] + (k[1] + k[2]) * 2.0 + k[3]) * h6
}

/// The right-hand side of [`rk4_lanes`]: the state rates at a stage — 0 (start), 1
/// (midpoint, twice) or 2 (end) — of the step. A trait rather than a closure: the method is
/// `#[inline(always)]` into the caller, so it is compiled with the caller's vector
/// instructions ([`crate::math::cpu`]).
pub trait LaneRhs<L, const N: usize> {
    /// The rates at `stage` and state `x`.
    fn rates(&mut self, stage: usize, x: &[L; N]) -> [L; N];
}

/// One RK4 step of `N` states over lanes ([`Lane`]): the arithmetic of [`rk4_step_at`].
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn rk4_lanes<L: Lane, const N: usize>(
    f: &mut impl LaneRhs<L, N>,
    x: &[L; N],
    h: f64,
) -> [L; N] {
    let k1 = f.rates(0, x);
    let k2 = f.rates(1, &add_scaled_lanes(x, &k1, 0.5 * h));
    let k3 = f.rates(1, &add_scaled_lanes(x, &k2, 0.5 * h));
    let k4 = f.rates(2, &add_scaled_lanes(x, &k3, h));
    let h6 = h / 6.0;
    let mut out = *x;
    for i in 0..N {
        out[i] = rk4_combine(x[i], [k1[i], k2[i], k3[i], k4[i]], h6);
    }
    out
}

/// `x + c k`, element-wise, as [`StateVector::add_scaled`] computes it.
#[cfg_attr(not(debug_assertions), inline(always))]
fn add_scaled_lanes<L: Lane, const N: usize>(x: &[L; N], k: &[L; N], c: f64) -> [L; N] {
    let mut out = *x;
    for i in 0..N {
        out[i] = x[i] + k[i] * c;
    }
    out
}

// Dormand–Prince 5(4) tableau (Hairer, Nørsett & Wanner, Table 5.2): row `Ai` holds
// a_i1..a_i(i-1); `B` the 5th-order weights of k1, k3..k6 (b2 = 0); `E` the error weights
// b - b* of k1, k3..k7.
const A2: [f64; 1] = [1.0 / 5.0];
const A3: [f64; 2] = [3.0 / 40.0, 9.0 / 40.0];
const A4: [f64; 3] = [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0];
const A5: [f64; 4] = [
    19372.0 / 6561.0,
    -25360.0 / 2187.0,
    64448.0 / 6561.0,
    -212.0 / 729.0,
];
const A6: [f64; 5] = [
    9017.0 / 3168.0,
    -355.0 / 33.0,
    46732.0 / 5247.0,
    49.0 / 176.0,
    -5103.0 / 18656.0,
];
const B: [f64; 5] = [
    35.0 / 384.0,
    500.0 / 1113.0,
    125.0 / 192.0,
    -2187.0 / 6784.0,
    11.0 / 84.0,
];
const E: [f64; 6] = [
    71.0 / 57600.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];

fn combo<V: StateVector>(x: &V, h: f64, terms: &[(f64, &V)]) -> V {
    let mut out = *x;
    for (i, o) in out.as_mut_slice().iter_mut().enumerate() {
        let s: f64 = terms.iter().map(|(c, k)| c * k.as_slice()[i]).sum();
        *o += h * s;
    }
    out
}

/// [`dopri5_step`] of a time-varying right-hand side `f(τ, x)`, τ the offset into the step
/// (the tableau's nodes c = 0, 1/5, 3/10, 4/5, 8/9, 1, 1).
#[inline]
pub fn dopri5_step_at<V: StateVector, E>(
    mut f: impl Rhs<V, E>,
    x: &V,
    h: f64,
    rtol: f64,
    atol: f64,
) -> Result<(V, f64), E> {
    let k1 = f(0.0, x)?;
    let k2 = f(h / 5.0, &combo(x, h, &[(A2[0], &k1)]))?;
    let k3 = f(0.3 * h, &combo(x, h, &[(A3[0], &k1), (A3[1], &k2)]))?;
    let k4 = f(
        0.8 * h,
        &combo(x, h, &[(A4[0], &k1), (A4[1], &k2), (A4[2], &k3)]),
    )?;
    let k5 = f(
        h * 8.0 / 9.0,
        &combo(
            x,
            h,
            &[(A5[0], &k1), (A5[1], &k2), (A5[2], &k3), (A5[3], &k4)],
        ),
    )?;
    let k6 = f(
        h,
        &combo(
            x,
            h,
            &[
                (A6[0], &k1),
                (A6[1], &k2),
                (A6[2], &k3),
                (A6[3], &k4),
                (A6[4], &k5),
            ],
        ),
    )?;
    let x_new = combo(
        x,
        h,
        &[
            (B[0], &k1),
            (B[1], &k3),
            (B[2], &k4),
            (B[3], &k5),
            (B[4], &k6),
        ],
    );
    let k7 = f(h, &x_new)?;
    let mut sum = 0.0;
    for i in 0..V::LEN {
        let err = h
            * (E[0] * k1.as_slice()[i]
                + E[1] * k3.as_slice()[i]
                + E[2] * k4.as_slice()[i]
                + E[3] * k5.as_slice()[i]
                + E[4] * k6.as_slice()[i]
                + E[5] * k7.as_slice()[i]);
        let scale = atol + rtol * x.as_slice()[i].abs().max(x_new.as_slice()[i].abs());
        sum += (err / scale) * (err / scale);
    }
    let norm = if V::LEN == 0 {
        0.0
    } else {
        (sum / V::LEN as f64).sqrt()
    };
    Ok((x_new, norm))
}

/// Result of an adaptive integration over an interval.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AdaptiveOutcome<V> {
    /// State at the end of the interval.
    pub x: V,
    /// Suggested first step for the next interval, s.
    pub next_h_s: f64,
    /// Accepted steps.
    pub accepted: u32,
    /// Rejected steps.
    pub rejected: u32,
}

/// Why an adaptive integration failed.
#[derive(Debug, Clone, PartialEq)]
pub enum AdaptiveError<E> {
    /// The right-hand side failed.
    Rhs(E),
    /// The step size fell below `1e-12 · duration` (stiffness or a singularity).
    StepSizeTooSmall {
        /// Offset into the interval where it happened, s.
        t_s: f64,
        /// The step size reached, s.
        h_s: f64,
    },
}

/// [`rk45_integrate`] of a time-varying right-hand side `f(τ, x)`, τ the offset into the
/// interval.
pub fn rk45_integrate_at<V: StateVector, E>(
    mut f: impl Rhs<V, E>,
    x0: &V,
    duration: f64,
    h0: f64,
    rtol: f64,
    atol: f64,
) -> Result<AdaptiveOutcome<V>, AdaptiveError<E>> {
    let mut x = *x0;
    let mut t = 0.0;
    // A non-positive or non-finite first step would never advance: start with the interval.
    let mut h = if h0.is_finite() && h0 > 0.0 {
        h0.min(duration)
    } else {
        duration
    };
    let (mut accepted, mut rejected) = (0, 0);
    let h_min = 1e-12 * duration.max(1e-300);
    let mut next_h = h;
    while t < duration {
        let last = t + h >= duration * (1.0 - 1e-14);
        let h_try = if last { duration - t } else { h };
        let t_start = t;
        let (x_new, err) = dopri5_step_at(|tau, x| f(t_start + tau, x), &x, h_try, rtol, atol)
            .map_err(AdaptiveError::Rhs)?;
        let factor = if !err.is_finite() {
            0.2
        } else if err == 0.0 {
            5.0
        } else {
            (0.9 * err.powf(-0.2)).clamp(0.2, 5.0)
        };
        if err <= 1.0 && x_new.first_non_finite().is_none() {
            x = x_new;
            accepted += 1;
            if last {
                t = duration;
                // The last step was clipped to the interval: keep the controller's step.
                next_h = h.max(h_try * factor);
            } else {
                t += h_try;
                h = h_try * factor;
            }
        } else {
            rejected += 1;
            h = h_try * factor.min(1.0);
            if h < h_min {
                return Err(AdaptiveError::StepSizeTooSmall { t_s: t, h_s: h });
            }
        }
    }
    Ok(AdaptiveOutcome {
        x,
        next_h_s: next_h,
        accepted,
        rejected,
    })
}
