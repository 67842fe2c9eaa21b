//! Control-surface actuators: first-order servo lags with position and rate limits
//! (Stevens & Lewis Sec. 3.x/4.x: the F-16's surface actuators are modelled as
//! 20.2/(s + 20.2) with deflection and rate limits).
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

/// The book's F-16 actuator time constant, s (the lag 20.2/(s + 20.2)).
pub const F16_TAU_S: f64 = 1.0 / 20.2;

/// F-16 elevator: ±25°, 60°/s.
pub const F16_ELEVATOR: Actuator = Actuator {
    tau_s: F16_TAU_S,
    rate_limit_per_s: 60.0,
    min: -25.0,
    max: 25.0,
};
/// F-16 aileron: ±21.5°, 80°/s.
pub const F16_AILERON: Actuator = Actuator {
    tau_s: F16_TAU_S,
    rate_limit_per_s: 80.0,
    min: -21.5,
    max: 21.5,
};
/// F-16 rudder: ±30°, 120°/s.
pub const F16_RUDDER: Actuator = Actuator {
    tau_s: F16_TAU_S,
    rate_limit_per_s: 120.0,
    min: -30.0,
    max: 30.0,
};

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

/// The F-16's channels in control order (throttle, elevator, aileron, rudder): the
/// throttle has no servo (the engine's own lag is a state of the model).
pub fn f16_actuators() -> Vec<Option<Actuator>> {
    vec![
        None,
        Some(F16_ELEVATOR),
        Some(F16_AILERON),
        Some(F16_RUDDER),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn small_steps_follow_the_exponential_and_large_ones_ramp_first() {
        let a = F16_ELEVATOR;
        // 1° step: below the knee (60 · 0.0495 = 2.97°): pure exponential.
        let x = a.position_after(0.0, 1.0, a.tau_s);
        assert!((x - (1.0 - (-1.0f64).exp())).abs() < 1e-15);
        // 20° step: ramps at 60°/s for (20 − 2.97)/60 s, then decays.
        let t_ramp = (20.0 - 60.0 * a.tau_s) / 60.0;
        assert!((a.position_after(0.0, 20.0, 0.5 * t_ramp) - 30.0 * t_ramp).abs() < 1e-12);
        let x_knee = a.position_after(0.0, 20.0, t_ramp);
        assert!((x_knee - (20.0 - 60.0 * a.tau_s)).abs() < 1e-12);
        // Continuous in time at the knee, and the command is clipped to the limit.
        let eps = 1e-9;
        assert!((a.position_after(0.0, 20.0, t_ramp + eps) - x_knee).abs() < 1e-6);
        assert!(a.position_after(0.0, 90.0, 10.0) <= 25.0);
        assert!((a.position_after(0.0, 90.0, 10.0) - 25.0).abs() < 1e-12);
    }

    #[test]
    fn closed_form_matches_integrating_the_ode() {
        let a = F16_AILERON;
        let (x0, c) = (-5.0, 18.0);
        let n = 200_000;
        let t_end = 0.4;
        let h = t_end / n as f64;
        let mut x = x0;
        for _ in 0..n {
            // Midpoint rule on ẋ = sat((c − x)/τ).
            let k1 = a.rate(x, c);
            let k2 = a.rate(x + 0.5 * h * k1, c);
            x += h * k2;
        }
        assert!((x - a.position_after(x0, c, t_end)).abs() < 1e-6);
    }
}
