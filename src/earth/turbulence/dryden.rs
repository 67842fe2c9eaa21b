//! [`Dryden`]: the turbulence generator — severity, span and seed, stepped along a flight.

use super::filters::{dryden_shape, snap, Discrete, FirstOrder, ThirdOrder};
use super::scales::{dryden_scales, dryden_sigma_p_rps};
use super::severity::{check, Severity};
use super::state::DrydenState;
use crate::earth::air::Gust;
use crate::error::TurbulenceError;

/// A Dryden turbulence generator for one aircraft (wingspan) and one seed.
///
/// ```
/// use acsim::turbulence::{Dryden, Severity};
///
/// let mut a = Dryden::new(Severity::Moderate, 30.0, 7).unwrap();
/// let mut b = a;
/// for _ in 0..100 {
///     let g = a.step(0.01, 600.0, 10_000.0).unwrap();
///     assert_eq!(g, b.step(0.01, 600.0, 10_000.0).unwrap());
/// }
/// assert!(a.gust().velocity_body_fps[2].abs() > 0.0);
/// ```
#[derive(Debug, Clone, Copy)]
pub struct Dryden {
    severity: Severity,
    span_ft: f64,
    seed: u64,
    state: DrydenState,
    /// Derived from the last step's inputs; not part of the state.
    cache: Option<Discrete>,
}

impl PartialEq for Dryden {
    /// Configuration and state; the cached discretization is derived data and is ignored.
    fn eq(&self, other: &Self) -> bool {
        self.severity == other.severity
            && self.span_ft.to_bits() == other.span_ft.to_bits()
            && self.seed == other.seed
            && self.state == other.state
    }
}

impl Dryden {
    /// A generator at rest (zero filter states). `span_ft` is the wingspan b (F-16: 30 ft);
    /// error if it is not finite and positive.
    pub fn new(severity: Severity, span_ft: f64, seed: u64) -> Result<Self, TurbulenceError> {
        check(
            "span_ft",
            span_ft,
            span_ft.is_finite() && span_ft > 0.0,
            "the wingspan must be finite and positive",
        )?;
        Ok(Dryden {
            severity,
            span_ft,
            seed,
            state: DrydenState::seeded(seed),
            cache: None,
        })
    }

    /// The severity.
    pub fn severity(&self) -> Severity {
        self.severity
    }

    /// The wingspan b, ft.
    pub fn span_ft(&self) -> f64 {
        self.span_ft
    }

    /// The seed given to [`Dryden::new`].
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// Back to the state of [`Dryden::new`].
    pub fn reset(&mut self) {
        self.state = DrydenState::seeded(self.seed);
    }

    /// The last output ([`Gust::ZERO`] before the first step).
    pub fn gust(&self) -> Gust {
        self.state.gust
    }

    /// The evolving state (plain data).
    pub fn state(&self) -> DrydenState {
        self.state
    }

    /// Replace the evolving state (e.g. one saved from another generator).
    pub fn set_state(&mut self, state: DrydenState) {
        self.state = state;
    }

    /// [`DrydenState::to_words`] of the current state.
    pub fn to_words(&self) -> Vec<u64> {
        self.state.to_words()
    }

    /// Restore a state from [`Dryden::to_words`]; on error the generator is unchanged.
    pub fn restore_words(&mut self, words: &[u64]) -> Result<(), TurbulenceError> {
        self.state = DrydenState::from_words(words)?;
        Ok(())
    }

    /// Advance one step of `dt_s` seconds flying at true airspeed `vt_fps` at altitude `alt_ft`
    /// and return the new gust. The intensities and scale lengths are those at `alt_ft`.
    ///
    /// Errors (the state is then unchanged): `dt_s` or `vt_fps` not finite and positive,
    /// `alt_ft` not finite. With [`Severity::None`] the gust is zero and the state does not
    /// advance.
    pub fn step(&mut self, dt_s: f64, vt_fps: f64, alt_ft: f64) -> Result<Gust, TurbulenceError> {
        check(
            "dt_s",
            dt_s,
            dt_s.is_finite() && dt_s > 0.0,
            "the step must be finite and positive",
        )?;
        check(
            "vt_fps",
            vt_fps,
            vt_fps.is_finite() && vt_fps > 0.0,
            "the frozen-field model needs a finite, positive airspeed",
        )?;
        let scales = dryden_scales(self.severity, alt_ft)?;
        if self.severity == Severity::None {
            return Ok(Gust::ZERO);
        }
        let b = self.span_ft;
        let pi = std::f64::consts::PI;
        let (v, kv) = snap(vt_fps);
        let (lu, ku) = snap(scales.length_u_ft);
        let (lv, klv) = snap(scales.length_v_ft);
        let (lw, klw) = snap(scales.length_w_ft);
        let key = (dt_s.to_bits(), [kv, ku, klv, klw]);
        let d = match self.cache {
            Some(d) if d.key == key => d,
            _ => {
                let d = Discrete {
                    key,
                    u: FirstOrder::new(v / lu, dt_s),
                    p: FirstOrder::new(pi * v / (4.0 * b), dt_s),
                    v: ThirdOrder::new(v / lv, pi * v / (3.0 * b), dt_s),
                    w: ThirdOrder::new(v / lw, pi * v / (4.0 * b), dt_s),
                };
                self.cache = Some(d);
                d
            }
        };
        let s = &mut self.state;
        let e_u = s.normal();
        let e_v = [s.normal(), s.normal(), s.normal()];
        let e_w = [s.normal(), s.normal(), s.normal()];
        let e_p = s.normal();
        s.u = d.u.phi * s.u + d.u.gain * e_u;
        s.p = d.p.phi * s.p + d.p.gain * e_p;
        s.v = d.v.step(&s.v, &e_v);
        s.w = d.w.step(&s.w, &e_w);
        let yv = dryden_shape(&s.v);
        let yw = dryden_shape(&s.w);
        let sigma_p = dryden_sigma_p_rps(scales.sigma_w_fps, scales.length_w_ft, b);
        // q_g = (1/(V T_q)) (w − w/(1 + T_q s)), V T_q = 4b/π; r_g likewise with 3b/π.
        s.gust = Gust {
            velocity_body_fps: [
                scales.sigma_u_fps * s.u,
                scales.sigma_v_fps * yv,
                scales.sigma_w_fps * yw,
            ],
            rate_body_rps: [
                sigma_p * s.p,
                scales.sigma_w_fps * pi / (4.0 * b) * (yw - s.w[2]),
                -scales.sigma_v_fps * pi / (3.0 * b) * (yv - s.v[2]),
            ],
        };
        Ok(s.gust)
    }
}
