//! Control-surface actuators: first-order servo lags with position and rate limits (Stevens
//! & Lewis Sec. 4.5: the F-16's surfaces as 20.2/(s + 20.2) with deflection and rate
//! limits). Each aircraft declares its own channels ([`crate::Aircraft::default_actuators`]).
//!
//! The model of one channel is `ẋ = sat_R((sat_P(c) − x)/τ)`: the command `c` clipped to the
//! position limits P, the lag's rate clipped to ±R. For a command held over an interval the
//! response has a closed form — a ramp at the rate limit while the error exceeds Rτ, then
//! the exponential — so [`Actuator::position_after`] is *exact*: a simulation evaluates the
//! surface at each integrator stage's time and the only error left is the integrator's.

use crate::error::DataError;

/// One actuator channel, in the units of the control it drives (deg for surfaces).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Actuator {
    /// Time constant τ, s.
    pub tau_s: f64,
    /// Rate limit R (> 0), control units per second.
    pub rate_limit_per_s: f64,
    /// Lower position limit.
    pub min: f64,
    /// Upper position limit.
    pub max: f64,
}

impl Actuator {
    /// A validated channel: τ > 0, R > 0, min < max, all finite.
    pub fn new(tau_s: f64, rate_limit_per_s: f64, min: f64, max: f64) -> Result<Self, DataError> {
        let bad = |name: &str, value: f64, problem: &str| DataError::InvalidConstant {
            name: name.into(),
            value,
            problem: problem.into(),
        };
        if !(tau_s.is_finite() && tau_s > 0.0) {
            return Err(bad("tau_s", tau_s, "must be finite and > 0"));
        }
        if rate_limit_per_s.is_nan() || rate_limit_per_s <= 0.0 {
            return Err(bad("rate_limit_per_s", rate_limit_per_s, "must be > 0"));
        }
        if !(min.is_finite() && max.is_finite() && min < max) {
            return Err(bad(
                "min",
                min,
                "position limits must be finite with min < max",
            ));
        }
        Ok(Actuator {
            tau_s,
            rate_limit_per_s,
            min,
            max,
        })
    }

    /// Clip a position to the limits.
    #[inline]
    pub fn clamp(&self, x: f64) -> f64 {
        x.clamp(self.min, self.max)
    }

    /// Position `t_s` ≥ 0 after starting at `x0` (within the limits) with `command` held:
    /// the exact solution of the rate-limited lag.
    #[inline]
    pub fn position_after(&self, x0: f64, command: f64, t_s: f64) -> f64 {
        self.position_after_with(x0, command, t_s, || (-t_s / self.tau_s).exp())
    }

    /// [`Actuator::position_after`] with the lag's decay `exp(−t_s/τ)` supplied (called
    /// only when needed), so that channels with the same τ share one exponential.
    #[inline]
    pub fn position_after_with(
        &self,
        x0: f64,
        command: f64,
        t_s: f64,
        decay: impl FnOnce() -> f64,
    ) -> f64 {
        let c = self.clamp(command);
        let e0 = c - x0;
        let knee = self.rate_limit_per_s * self.tau_s; // |error| where the rate limit ends
        let mag = e0.abs();
        let sign = e0.signum();
        if mag > knee {
            let t_ramp = (mag - knee) / self.rate_limit_per_s;
            if t_s <= t_ramp {
                return x0 + sign * self.rate_limit_per_s * t_s;
            }
            let e = knee * (-(t_s - t_ramp) / self.tau_s).exp();
            return c - sign * e;
        }
        c - e0 * decay()
    }

    /// Rate at position `x` under `command`, control units per second.
    #[inline]
    pub fn rate(&self, x: f64, command: f64) -> f64 {
        ((self.clamp(command) - x) / self.tau_s)
            .clamp(-self.rate_limit_per_s, self.rate_limit_per_s)
    }
}
