//! Transport-aircraft trim (Stevens & Lewis Sec. 3.6, the TRANSP examples).
//!
//! Unknowns: throttle, elevator, α. θ = α + γ; q = 0 (or the pull-up rate). The residual is
//! `[VṪ, 10 α̇, √10 q̇]`, the book's weighting.

use super::{idx, Transport, TransportControls, TransportState};
use crate::model::trim::{Trim, TrimError, TrimKind, TrimTarget};

const UNKNOWNS: [&str; 3] = ["throttle", "elevator_deg", "alpha_rad"];
const SCALES: [f64; 3] = [0.1, 1.0, 0.05];

impl Trim for Transport {
    fn trim_unknown_names(&self) -> &'static [&'static str] {
        &UNKNOWNS
    }

    fn trim_scales(&self) -> &'static [f64] {
        &SCALES
    }

    fn trim_check_target(&self, t: &TrimTarget) -> Result<(), TrimError> {
        match t.kind {
            TrimKind::WingsLevel | TrimKind::PullUp { .. } => Ok(()),
            k => Err(TrimError::Unsupported {
                aircraft: "transport (longitudinal)",
                kind: k.name(),
            }),
        }
    }

    fn trim_guess(&self, t: &TrimTarget) -> Result<Vec<f64>, TrimError> {
        let d = self.data();
        let k = &d.constants;
        let cfg = match self.config() {
            crate::aircraft::transport::TransportConfig::Clean => &d.clean,
            crate::aircraft::transport::TransportConfig::Landing => &d.landing,
        };
        let air = crate::earth::atmosphere::air_data(t.vt_fps, t.alt_ft, d.rho0_slug_per_ft3);
        let cl = k.mass_slug * k.g_fps2 / (air.qbar_psf * k.wing_area_ft2);
        let alpha_deg = ((cl - cfg.cl0) / k.cla_per_deg).clamp(-5.0, 20.0);
        let cm = cfg.dcmg + cfg.cm0 + k.cma_per_deg * alpha_deg + cl * (self.xcg() - 0.25);
        Ok(vec![0.3, -cm / k.cmde_per_deg, alpha_deg.to_radians()])
    }

    fn trim_compose(
        &self,
        t: &TrimTarget,
        z: &[f64],
    ) -> Option<(TransportState, TransportControls)> {
        let q = match t.kind {
            TrimKind::PullUp { pitch_rate_rps } => pitch_rate_rps,
            _ => 0.0,
        };
        let mut x = [0.0; 6];
        x[idx::VT] = t.vt_fps;
        x[idx::ALPHA] = z[2];
        x[idx::THETA] = z[2] + t.gamma_rad;
        x[idx::Q] = q;
        x[idx::ALT] = t.alt_ft;
        Some((x, [z[0], z[1]]))
    }

    fn trim_residual(&self, xd: &TransportState) -> Vec<f64> {
        vec![
            xd[idx::VT],
            10.0 * xd[idx::ALPHA],
            10f64.sqrt() * xd[idx::Q],
        ]
    }
}
