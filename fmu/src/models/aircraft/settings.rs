//! What the aircraft FMUs' parameters select: the simulation settings, the trim condition and
//! the turbulence severity.

use acsim::trim::{TrimKind, TrimTarget};
use acsim::turbulence::Severity;
use acsim::{EnvelopePolicy, Integrator, SimConfig};

use super::table::{AircraftBinding, AircraftParam};
use crate::model::Params;

impl Params<'_, AircraftBinding> {
    /// The simulation settings.
    pub fn sim_config(&self) -> SimConfig {
        SimConfig {
            integrator: match self.int(AircraftParam::Integrator) {
                0 => Integrator::Euler,
                1 => Integrator::Rk2,
                3 => Integrator::RK45_DEFAULT,
                _ => Integrator::Rk4,
            },
            max_step_s: self.real(AircraftParam::InternalStep),
            envelope_policy: if self.bool(AircraftParam::StopOnEnvelopeExit) {
                EnvelopePolicy::Stop
            } else {
                EnvelopePolicy::Report
            },
            ground_alt_ft: Some(self.real(AircraftParam::GroundAlt)),
        }
    }

    /// The trim condition.
    pub fn trim_target(&self) -> TrimTarget {
        TrimTarget {
            vt_fps: self.real(AircraftParam::Vt),
            alt_ft: self.real(AircraftParam::Alt),
            gamma_rad: self.real(AircraftParam::Gamma),
            psi_rad: self.real(AircraftParam::Heading),
            kind: TrimKind::WingsLevel,
        }
    }

    /// The turbulence severity parameter (0 none, 1 light, 2 moderate, 3 severe).
    pub fn severity(&self) -> Severity {
        match self.int(AircraftParam::TurbulenceSeverity) {
            1 => Severity::Light,
            2 => Severity::Moderate,
            3 => Severity::Severe,
            _ => Severity::None,
        }
    }
}
