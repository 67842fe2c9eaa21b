//! First-order sections `(b1 s + b0) / (a1 s + a0)` at a sample time: lag, lead-lag, washout.
//!
//! Every section is realized as one scalar state in transposed direct form II,
//! `y = n0 u + x`, `x' = n1 u − m1 y`, i.e. `H(z) = (n0 + n1 z⁻¹) / (1 + m1 z⁻¹)`.

use super::error::{finite, positive, ControlError};

/// How a continuous first-order section is mapped to discrete time.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum Discretization {
    /// Tustin (bilinear): `s = (2/T)(z − 1)/(z + 1)`. Keeps stability and DC gain; the
    /// frequency axis is warped, `ω_c = (2/T) tan(ω_d T/2)`.
    #[default]
    Tustin,
    /// Tustin prewarped so that the discrete response equals the continuous one exactly at
    /// `freq_rps`: `s = (ω / tan(ω T/2)) (z − 1)/(z + 1)`. Needs `0 < ω T/2 < π/2`.
    TustinPrewarp {
        /// The match frequency, rad/s.
        freq_rps: f64,
    },
    /// Exact zero-order-hold equivalent: the step response equals the continuous one at the
    /// sample times (`Φ = e^{−p T}`).
    Zoh,
}

/// A discrete first-order section: the coefficients of `(n0 + n1 z⁻¹)/(1 + m1 z⁻¹)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Section {
    /// Direct feed-through.
    pub n0: f64,
    /// Numerator coefficient of z⁻¹.
    pub n1: f64,
    /// Denominator coefficient of z⁻¹.
    pub m1: f64,
}

/// The state of a first-order section (one number: plain data).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FilterState {
    /// The transposed-direct-form-II state.
    pub x: f64,
}

impl Section {
    /// Discretize `(b1 s + b0)/(a1 s + a0)` at `dt_s` (`a1 > 0`, `a0 ≥ 0`; finite numbers).
    pub fn new(
        b1: f64,
        b0: f64,
        a1: f64,
        a0: f64,
        dt_s: f64,
        method: Discretization,
    ) -> Result<Section, ControlError> {
        let (b1, b0) = (finite("b1", b1)?, finite("b0", b0)?);
        let a1 = positive("a1", a1)?;
        let a0 = super::error::non_negative("a0", a0)?;
        let dt = positive("dt_s", dt_s)?;
        let tustin = |w: f64| {
            let den = a1 * w + a0;
            Section {
                n0: (b1 * w + b0) / den,
                n1: (b0 - b1 * w) / den,
                m1: (a0 - a1 * w) / den,
            }
        };
        Ok(match method {
            Discretization::Tustin => tustin(2.0 / dt),
            Discretization::TustinPrewarp { freq_rps } => {
                let half = positive("freq_rps", freq_rps)? * dt / 2.0;
                if half >= core::f64::consts::FRAC_PI_2 {
                    return Err(ControlError::InvalidParameter {
                        name: "freq_rps",
                        value: freq_rps,
                        problem: "prewarp frequency must be below the Nyquist frequency π/dt_s",
                    });
                }
                tustin(freq_rps / half.tan())
            }
            Discretization::Zoh => {
                // H = d + c/(s + p): ẋ = −p x + u, y = c x + d u.
                let p = a0 / a1;
                let d = b1 / a1;
                let c = (b0 - b1 * p) / a1;
                let phi = (-p * dt).exp();
                let gamma = if p == 0.0 { dt } else { (1.0 - phi) / p };
                Section {
                    n0: d,
                    n1: c * gamma - d * phi,
                    m1: -phi,
                }
            }
        })
    }

    /// One sample: output and next state.
    #[inline]
    pub fn step(&self, state: &FilterState, u: f64) -> (f64, FilterState) {
        let y = self.n0 * u + state.x;
        (
            y,
            FilterState {
                x: self.n1 * u - self.m1 * y,
            },
        )
    }

    /// The state in which a constant input `u` gives a constant output (e.g. to start a
    /// filter at a trim). For a pure integrator (`m1 = −1`) the state is zero.
    pub fn steady_state(&self, u: f64) -> FilterState {
        // y = n0 u + x and x = n1 u − m1 y  ⇒  y = (n0 + n1) u / (1 + m1).
        if (1.0 + self.m1).abs() < 1e-300 {
            return FilterState::default();
        }
        let y = (self.n0 + self.n1) * u / (1.0 + self.m1);
        FilterState { x: y - self.n0 * u }
    }

    /// `H(z)` at `z = e^{jωT}`: magnitude and phase (rad) at `freq_rps`.
    pub fn frequency_response(&self, freq_rps: f64, dt_s: f64) -> (f64, f64) {
        let zi = nalgebra::Complex::from_polar(1.0, -freq_rps * dt_s);
        let h = (zi * self.n1 + self.n0) / (zi * self.m1 + 1.0);
        (h.norm(), h.arg())
    }

    /// The DC gain `H(1)`.
    pub fn dc_gain(&self) -> f64 {
        (self.n0 + self.n1) / (1.0 + self.m1)
    }
}

macro_rules! section_block {
    ($name:ident) => {
        impl $name {
            /// One sample: output and next state.
            #[inline]
            pub fn step(&self, state: &FilterState, u: f64) -> (f64, FilterState) {
                self.section.step(state, u)
            }

            /// The state that holds the output steady for a constant input `u`.
            pub fn steady_state(&self, u: f64) -> FilterState {
                self.section.steady_state(u)
            }

            /// The discrete section.
            pub fn section(&self) -> &Section {
                &self.section
            }
        }
    };
}

/// First-order lag `K / (τ s + 1)` (e.g. the actuator 20.2/(s + 20.2), Stevens & Lewis
/// Sec. 4.5: `K = 1`, `τ = 1/20.2 s`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FirstOrderLag {
    /// DC gain.
    pub gain: f64,
    /// Time constant, s.
    pub tau_s: f64,
    section: Section,
}

impl FirstOrderLag {
    /// A lag with DC gain `gain` and time constant `tau_s` (> 0) at sample time `dt_s`.
    pub fn new(
        gain: f64,
        tau_s: f64,
        dt_s: f64,
        method: Discretization,
    ) -> Result<FirstOrderLag, ControlError> {
        let tau = positive("tau_s", tau_s)?;
        Ok(FirstOrderLag {
            gain,
            tau_s: tau,
            section: Section::new(0.0, finite("gain", gain)?, tau, 1.0, dt_s, method)?,
        })
    }
}
section_block!(FirstOrderLag);

/// Lead-lag `K (τ_lead s + 1) / (τ_lag s + 1)`: phase lead when `τ_lead > τ_lag`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LeadLag {
    /// DC gain.
    pub gain: f64,
    /// Numerator time constant, s (≥ 0).
    pub tau_lead_s: f64,
    /// Denominator time constant, s (> 0).
    pub tau_lag_s: f64,
    section: Section,
}

impl LeadLag {
    /// A lead-lag at sample time `dt_s`.
    pub fn new(
        gain: f64,
        tau_lead_s: f64,
        tau_lag_s: f64,
        dt_s: f64,
        method: Discretization,
    ) -> Result<LeadLag, ControlError> {
        let gain = finite("gain", gain)?;
        let lead = super::error::non_negative("tau_lead_s", tau_lead_s)?;
        let lag = positive("tau_lag_s", tau_lag_s)?;
        Ok(LeadLag {
            gain,
            tau_lead_s: lead,
            tau_lag_s: lag,
            section: Section::new(gain * lead, gain, lag, 1.0, dt_s, method)?,
        })
    }
}
section_block!(LeadLag);

/// Washout (high-pass) `τ s / (τ s + 1)`: passes transients, removes the steady part (the
/// yaw damper's washed-out yaw rate, Stevens & Lewis Sec. 4.7, so the damper does not fight
/// a steady turn).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Washout {
    /// Time constant, s.
    pub tau_s: f64,
    section: Section,
}

impl Washout {
    /// A washout with time constant `tau_s` (> 0) at sample time `dt_s`.
    pub fn new(tau_s: f64, dt_s: f64, method: Discretization) -> Result<Washout, ControlError> {
        let tau = positive("tau_s", tau_s)?;
        Ok(Washout {
            tau_s: tau,
            section: Section::new(tau, 0.0, tau, 1.0, dt_s, method)?,
        })
    }
}
section_block!(Washout);

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Complex;

    #[test]
    fn zoh_lag_step_response_is_exact_at_sample_times() {
        let (k, tau, dt) = (2.0, 0.3, 0.02);
        let lag = FirstOrderLag::new(k, tau, dt, Discretization::Zoh).unwrap();
        let mut s = FilterState::default();
        // ZOH: y[n] is the continuous response at t = n·dt to a step applied at t = 0, with
        // the output read before the state update (strictly proper: y[0] = 0).
        for n in 0..100 {
            let (y, s2) = lag.step(&s, 1.0);
            let want = k * (1.0 - (-(n as f64) * dt / tau).exp());
            assert!((y - want).abs() < 1e-12, "n = {n}: {y} vs {want}");
            s = s2;
        }
    }

    #[test]
    fn tustin_lag_step_response_is_close_to_the_continuous_one() {
        let (k, tau, dt) = (1.0, 1.0 / 20.2, 0.01);
        let lag = FirstOrderLag::new(k, tau, dt, Discretization::Tustin).unwrap();
        let mut s = FilterState::default();
        let mut worst: f64 = 0.0;
        for n in 0..100 {
            let (y, s2) = lag.step(&s, 1.0);
            s = s2;
            // Tustin treats the step as a trapezoid: it matches the response to a step at
            // t = −dt/2 (first sample averages 0 and 1), with an O((dt/τ)²) error.
            let t = (n as f64 + 0.5) * dt;
            worst = worst.max((y - k * (1.0 - (-t / tau).exp())).abs());
        }
        assert!(worst < 0.01, "max error {worst}");
    }

    #[test]
    fn washout_has_zero_dc_gain_and_unit_hf_gain() {
        let w = Washout::new(1.0, 0.02, Discretization::Tustin).unwrap();
        assert!(w.section().dc_gain().abs() < 1e-15);
        let mut s = FilterState::default();
        let mut y = 0.0;
        for _ in 0..2000 {
            (y, s) = w.step(&s, 3.0);
        }
        assert!(y.abs() < 1e-9, "washed out: {y}");
        // Nyquist (z = −1) maps to s = ∞ under Tustin: gain 1.
        let (mag, _) = w
            .section()
            .frequency_response(core::f64::consts::PI / 0.02, 0.02);
        assert!((mag - 1.0).abs() < 1e-9);
    }

    #[test]
    fn lead_lag_dc_gain_and_steady_state() {
        for m in [Discretization::Tustin, Discretization::Zoh] {
            let ll = LeadLag::new(2.5, 0.5, 0.1, 0.02, m).unwrap();
            assert!((ll.section().dc_gain() - 2.5).abs() < 1e-12);
            let s = ll.steady_state(4.0);
            let (y, s2) = ll.step(&s, 4.0);
            assert!((y - 10.0).abs() < 1e-12 && (s2.x - s.x).abs() < 1e-12);
        }
    }

    #[test]
    fn tustin_frequency_response_matches_the_bilinear_map() {
        // H_d(e^{jωT}) = H_c(j (2/T) tan(ωT/2)); prewarped: H_d = H_c(jω) at ω.
        let (dt, w) = (0.05, 10.0);
        let hc = |s: Complex<f64>| (s * 0.5 + 1.0) * 2.0 / (s * 0.1 + 1.0);
        let ll = LeadLag::new(2.0, 0.5, 0.1, dt, Discretization::Tustin).unwrap();
        let (mag, ph) = ll.section().frequency_response(w, dt);
        let want = hc(Complex::new(0.0, 2.0 / dt * (w * dt / 2.0).tan()));
        assert!((mag - want.norm()).abs() < 1e-12 && (ph - want.arg()).abs() < 1e-12);
        let pw = LeadLag::new(
            2.0,
            0.5,
            0.1,
            dt,
            Discretization::TustinPrewarp { freq_rps: w },
        )
        .unwrap();
        let (mag, ph) = pw.section().frequency_response(w, dt);
        let want = hc(Complex::new(0.0, w));
        assert!((mag - want.norm()).abs() < 1e-12 && (ph - want.arg()).abs() < 1e-12);
    }

    #[test]
    fn constructors_reject_bad_numbers() {
        assert!(FirstOrderLag::new(1.0, 0.0, 0.01, Discretization::Tustin).is_err());
        assert!(FirstOrderLag::new(f64::NAN, 1.0, 0.01, Discretization::Tustin).is_err());
        assert!(Washout::new(1.0, -0.01, Discretization::Tustin).is_err());
        assert!(LeadLag::new(1.0, 1.0, 1.0, f64::NAN, Discretization::Zoh).is_err());
        let nyquist = Discretization::TustinPrewarp { freq_rps: 200.0 };
        assert!(FirstOrderLag::new(1.0, 1.0, 0.02, nyquist).is_err());
    }
}
