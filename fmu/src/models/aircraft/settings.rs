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
            // A code outside the declared range (only a crafted saved state holds one) flies
            // RK4, the default.
            integrator: Integrator::from_code(self.int(AircraftParam::Integrator).into())
                .unwrap_or(Integrator::Rk4),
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

    /// The turbulence severity parameter, by its code in `Severity::TABLE` (a code outside
    /// the declared range, which only a crafted saved state holds: calm air).
    pub fn severity(&self) -> Severity {
        Severity::from_code(self.int(AircraftParam::TurbulenceSeverity).into())
            .unwrap_or(Severity::None)
    }
}
