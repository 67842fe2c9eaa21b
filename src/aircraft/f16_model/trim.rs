//! F-16 trim parametrization (Stevens & Lewis Sec. 3.6).
//!
//! Unknowns: throttle, elevator, α, aileron, rudder, β. φ and θ follow from the book's
//! constraints: wings level, pull-up and roll take φ = 0 and θ = α + asin(sin γ / cos β);
//! a coordinated turn takes φ from the turn-coordination constraint (eq. 3.6-5) and θ from
//! the rate-of-climb constraint (eq. 3.6-3), with P = −ψ̇ sin θ, Q = ψ̇ cos θ sin φ,
//! R = ψ̇ cos θ cos φ. The engine sits at its equilibrium power, POW = TGEAR(throttle).
//! The residual is the book's cost `VṪ² + 100(α̇² + β̇²) + 10(ṗ² + q̇² + ṙ²)`, as a vector.

use super::engine::commanded_power_pct;
use super::{ctrl, F16Controls, F16State, F16, MIN_ALT_FT, POWER};
use crate::dynamics::rigid_body::idx;
use crate::dynamics::trim_constraints::{bank_for_turn, pitch_for_climb};
use crate::model::aircraft::{Aircraft, EnvelopeLimit};
use crate::model::trim::{Trim, TrimError, TrimKind, TrimTarget};

const UNKNOWNS: [&str; 6] = [
    "throttle",
    "elevator_deg",
    "alpha_rad",
    "aileron_deg",
    "rudder_deg",
    "beta_rad",
];
const SCALES: [f64; 6] = [0.1, 1.0, 0.05, 1.0, 1.0, 0.05];

impl Trim for F16 {
    fn trim_unknown_names(&self) -> &'static [&'static str] {
        &UNKNOWNS
    }

    fn trim_scales(&self) -> &'static [f64] {
        &SCALES
    }

    fn trim_check_target(&self, t: &TrimTarget) -> Result<(), TrimError> {
        if !(t.alt_ft > MIN_ALT_FT && t.alt_ft < crate::earth::atmosphere::MAX_ALT_FT) {
            return Err(TrimError::InvalidTarget {
                name: "alt_ft",
                value: t.alt_ft,
                problem: "outside the model's altitude domain (-10 000 ft, 142 247 ft)",
            });
        }
        Ok(())
    }

    fn trim_guess(&self, t: &TrimTarget) -> Result<Vec<f64>, TrimError> {
        // Lift balance with the CZ0 slope near zero alpha (≈ -0.063 per deg), load factor
        // from the turn rate; clamped to the data range.
        let d = self.data();
        let air =
            crate::earth::atmosphere::air_data(t.vt_fps, t.alt_ft, d.constants.rho0_slug_per_ft3);
        let k = &d.constants;
        let weight = k.g_fps2 / k.inv_mass_per_slug;
        let n = match t.kind {
            TrimKind::Turn { turn_rate_rps } => {
                let gg = turn_rate_rps * t.vt_fps / k.g_fps2;
                (1.0 + gg * gg).sqrt()
            }
            TrimKind::PullUp { pitch_rate_rps } => 1.0 + pitch_rate_rps * t.vt_fps / k.g_fps2,
            _ => 1.0,
        };
        let cl = n * weight * t.gamma_rad.cos() / (air.qbar_psf * k.wing_area_ft2);
        let alpha_deg = ((cl - 0.1) / 0.063).clamp(-5.0, 35.0);
        Ok(vec![0.3, -1.0, alpha_deg.to_radians(), 0.0, 0.0, 0.0])
    }

    fn trim_compose(&self, t: &TrimTarget, z: &[f64]) -> Option<(F16State, F16Controls)> {
        let (throttle, el, alpha, ail, rdr, beta) = (z[0], z[1], z[2], z[3], z[4], z[5]);
        let g = self.data().constants.g_fps2;
        let (phi, theta, p, q, r) = match t.kind {
            TrimKind::Turn { turn_rate_rps: w } => {
                let phi = bank_for_turn(w, t.vt_fps, alpha, beta, t.gamma_rad, g)?;
                let theta = pitch_for_climb(alpha, beta, phi, t.gamma_rad)?;
                let (st, ct) = theta.sin_cos();
                let (sp, cp) = phi.sin_cos();
                (phi, theta, -w * st, w * ct * sp, w * ct * cp)
            }
            kind => {
                let s = t.gamma_rad.sin() / beta.cos();
                if s.abs() > 1.0 {
                    return None;
                }
                let theta = alpha + s.asin();
                let (p, q) = match kind {
                    TrimKind::PullUp { pitch_rate_rps } => (0.0, pitch_rate_rps),
                    TrimKind::Roll { roll_rate_rps } => (roll_rate_rps, 0.0),
                    _ => (0.0, 0.0),
                };
                (0.0, theta, p, q, 0.0)
            }
        };
        let mut x = [0.0; 13];
        x[idx::VT] = t.vt_fps;
        x[idx::ALPHA] = alpha;
        x[idx::BETA] = beta;
        x[idx::PHI] = phi;
        x[idx::THETA] = theta;
        x[idx::PSI] = t.psi_rad;
        x[idx::P] = p;
        x[idx::Q] = q;
        x[idx::R] = r;
        x[idx::ALT] = t.alt_ft;
        x[POWER] = commanded_power_pct(throttle);
        let mut u = [0.0; 4];
        u[ctrl::THROTTLE] = throttle;
        u[ctrl::ELEVATOR] = el;
        u[ctrl::AILERON] = ail;
        u[ctrl::RUDDER] = rdr;
        Some((x, u))
    }

    fn trim_residual(&self, xd: &F16State) -> Vec<f64> {
        let w = 10f64.sqrt();
        vec![
            xd[idx::VT],
            10.0 * xd[idx::ALPHA],
            10.0 * xd[idx::BETA],
            w * xd[idx::P],
            w * xd[idx::Q],
            w * xd[idx::R],
        ]
    }

    /// The data envelope, except the throttle's upper limit: subroutine F does not clip the
    /// throttle, and the book's own pull-up trim (Table 3.6-3) needs 1.023.
    fn trim_limits(&self) -> Vec<EnvelopeLimit> {
        self.envelope()
            .iter()
            .map(|l| {
                let mut l = *l;
                if l.name == "throttle" {
                    l.max = f64::INFINITY;
                }
                l
            })
            .collect()
    }
}
