//! PI/PID with a filtered derivative, output limits and anti-windup.
//!
//! `v = feedforward + kp·e + I + D`, `u = clamp(v, out_min, out_max)`; the integral term `I`
//! (in output units) advances by forward Euler, `I' = I + dt·(ki·e + kt·(u − v))`; the
//! derivative `D = kd·s/(τ_d s + 1)·e` uses the backward difference `s → (1 − z⁻¹)/T`
//! (Åström & Hägglund): a positive real pole `τ_d/(τ_d + T)`, so no Tustin ringing when `τ_d`
//! is near the sample time, and the exact gain `kd` on a ramp.

use super::error::{finite, limits, non_negative, positive, ControlError};
use super::filters::{FilterState, Section};

/// How the integrator is kept from winding up while the output is limited.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum AntiWindup {
    /// None: the integrator keeps integrating the error (for comparison only).
    None,
    /// Back-calculation (Åström & Hägglund): the saturation excess `u − v` is fed back into
    /// the integrator with gain `tracking_gain_rps` = 1/T_t.
    BackCalculation {
        /// Tracking gain 1/T_t, 1/s (> 0); T_t ≈ the integral time is a common choice.
        tracking_gain_rps: f64,
    },
    /// Conditional integration (clamping): the integrator stops while the output is
    /// saturated and the error would drive it further into the limit.
    Conditional,
}

/// PID configuration (plain data; gains in output units per error unit).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pid {
    /// Proportional gain.
    pub kp: f64,
    /// Integral gain, per s.
    pub ki_ps: f64,
    /// Derivative gain, s.
    pub kd_s: f64,
    /// Derivative filter time constant, s.
    pub deriv_tau_s: f64,
    /// Sample time, s.
    pub dt_s: f64,
    /// Lower output limit.
    pub out_min: f64,
    /// Upper output limit.
    pub out_max: f64,
    /// Anti-windup scheme.
    pub anti_windup: AntiWindup,
    deriv: Section,
}

/// PID state: the integral term (in output units) and the derivative filter.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PidState {
    /// The integral term I, output units.
    pub integral: f64,
    /// The derivative filter's state.
    pub deriv: FilterState,
}

impl Pid {
    /// A PI controller (no derivative) with output limits.
    pub fn pi(
        kp: f64,
        ki_ps: f64,
        dt_s: f64,
        out_min: f64,
        out_max: f64,
        anti_windup: AntiWindup,
    ) -> Result<Pid, ControlError> {
        Pid::new(kp, ki_ps, 0.0, 1.0, dt_s, out_min, out_max, anti_windup)
    }

    /// A PID controller. `deriv_tau_s` > 0 filters the derivative (ignored when `kd_s` = 0).
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        kp: f64,
        ki_ps: f64,
        kd_s: f64,
        deriv_tau_s: f64,
        dt_s: f64,
        out_min: f64,
        out_max: f64,
        anti_windup: AntiWindup,
    ) -> Result<Pid, ControlError> {
        let kp = finite("kp", kp)?;
        let ki = finite("ki_ps", ki_ps)?;
        let kd = finite("kd_s", kd_s)?;
        let tau = positive("deriv_tau_s", deriv_tau_s)?;
        let dt = positive("dt_s", dt_s)?;
        let (lo, hi) = limits("pid output", out_min, out_max)?;
        if let AntiWindup::BackCalculation { tracking_gain_rps } = anti_windup {
            non_negative("tracking_gain_rps", tracking_gain_rps)?;
        }
        Ok(Pid {
            kp,
            ki_ps: ki,
            kd_s: kd,
            deriv_tau_s: tau,
            dt_s: dt,
            out_min: lo,
            out_max: hi,
            anti_windup,
            deriv: Section {
                n0: kd / (tau + dt),
                n1: -kd / (tau + dt),
                m1: -tau / (tau + dt),
            },
        })
    }

    /// One sample with error `error` and an additive `feedforward` (inside the limits, e.g.
    /// a trim value): the limited output and the next state.
    #[inline]
    pub fn step(&self, state: &PidState, error: f64, feedforward: f64) -> (f64, PidState) {
        let (d, deriv) = if self.kd_s == 0.0 {
            (0.0, state.deriv)
        } else {
            self.deriv.step(&state.deriv, error)
        };
        let v = feedforward + self.kp * error + state.integral + d;
        let u = v.clamp(self.out_min, self.out_max);
        let rate = self.ki_ps * error;
        let di = match self.anti_windup {
            // Without integral action there is no integrator to keep from winding up (and
            // back-calculation alone would build an offset that nothing removes).
            _ if self.ki_ps == 0.0 => 0.0,
            AntiWindup::None => rate,
            AntiWindup::BackCalculation { tracking_gain_rps } => rate + tracking_gain_rps * (u - v),
            AntiWindup::Conditional => {
                let pushing_out =
                    (v > self.out_max && rate > 0.0) || (v < self.out_min && rate < 0.0);
                if pushing_out {
                    0.0
                } else {
                    rate
                }
            }
        };
        (
            u,
            PidState {
                integral: state.integral + self.dt_s * di,
                deriv,
            },
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Integrate `ẏ = u − y·0` (a pure integrator plant, gain 1) under PI control with the
    /// given anti-windup; return the peak overshoot past `target` after the limit releases.
    fn overshoot(aw: AntiWindup) -> f64 {
        let dt = 0.01;
        let pid = Pid::pi(2.0, 1.0, dt, -0.5, 0.5, aw).unwrap();
        let (mut y, mut s, mut peak) = (0.0, PidState::default(), f64::MIN);
        for _ in 0..6000 {
            let (u, s2) = pid.step(&s, 10.0 - y, 0.0);
            s = s2;
            y += dt * u;
            peak = peak.max(y);
        }
        peak - 10.0
    }

    #[test]
    fn anti_windup_limits_overshoot_after_saturation() {
        let none = overshoot(AntiWindup::None);
        let back = overshoot(AntiWindup::BackCalculation {
            tracking_gain_rps: 2.0,
        });
        let cond = overshoot(AntiWindup::Conditional);
        assert!(none > 5.0, "windup gives a large overshoot: {none}");
        assert!(back < 0.5 && cond < 0.5, "back {back}, conditional {cond}");
    }

    #[test]
    fn pi_matches_its_difference_equation_and_limits() {
        let pid = Pid::pi(2.0, 3.0, 0.1, -10.0, 10.0, AntiWindup::Conditional).unwrap();
        let (u0, s1) = pid.step(&PidState::default(), 1.0, 0.5);
        assert_eq!(u0, 0.5 + 2.0);
        assert!((s1.integral - 0.3).abs() < 1e-15);
        let (u1, _) = pid.step(&s1, 1.0, 0.5);
        assert!((u1 - 2.8).abs() < 1e-15);
        let (u, _) = pid.step(&s1, 100.0, 0.0);
        assert_eq!(u, 10.0);
    }

    #[test]
    fn filtered_derivative_of_a_ramp_tends_to_kd_times_slope() {
        let pid = Pid::new(0.0, 0.0, 0.5, 0.05, 0.01, -1e9, 1e9, AntiWindup::None).unwrap();
        let mut s = PidState::default();
        let mut u = 0.0;
        for n in 0..200 {
            (u, s) = pid.step(&s, 2.0 * n as f64 * 0.01, 0.0);
        }
        assert!((u - 1.0).abs() < 1e-6, "{u}");
    }

    #[test]
    fn proportional_only_keeps_no_integral() {
        let back = AntiWindup::BackCalculation {
            tracking_gain_rps: 1.0,
        };
        let p = Pid::pi(1.0, 0.0, 0.1, -1.0, 1.0, back).unwrap();
        let (u, s) = p.step(&PidState::default(), 5.0, 0.0);
        assert_eq!((u, s.integral), (1.0, 0.0));
    }

    #[test]
    fn rejects_bad_configuration() {
        assert!(Pid::pi(1.0, 1.0, 0.0, -1.0, 1.0, AntiWindup::None).is_err());
        assert!(Pid::pi(1.0, 1.0, 0.01, 1.0, -1.0, AntiWindup::None).is_err());
        assert!(Pid::pi(f64::NAN, 1.0, 0.01, -1.0, 1.0, AntiWindup::None).is_err());
        let bad = AntiWindup::BackCalculation {
            tracking_gain_rps: f64::NAN,
        };
        assert!(Pid::pi(1.0, 1.0, 0.01, -1.0, 1.0, bad).is_err());
    }
}
