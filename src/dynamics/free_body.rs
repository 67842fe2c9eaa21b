//! A force-free (optionally gravity-only) rigid body on the flat-Earth equations: the test
//! model for the equations of motion and the integrators, shared by tests, benches and docs.
//!
//! Its outputs are the invariants of torque-free motion: the magnitude of the angular
//! momentum `|H| = |Jω + h|` and the rotational kinetic energy `½ ωᵀJω`.

use crate::dynamics::rigid_body::{flat_earth, idx, STATE_INFO as RIGID_BODY_STATE_INFO};
use crate::error::ModelError;
use crate::model::aircraft::{
    check_finite, check_open_domain, Aircraft, Derivatives, EnvelopeLimit, VarInfo,
};
use crate::model::loads::{ForcesMoments, InertiaConstants, MassProperties};

/// State: the 12 flat-Earth rigid-body states (same names as the F-16's first 12).
pub type FreeBodyState = [f64; 12];

/// The two invariants.
pub const OUTPUT_INFO: [VarInfo; 2] = [
    VarInfo {
        name: "h_mag_slug_ft2_ps",
        unit: "slug*ft^2/s",
        description: "magnitude of the body's angular momentum",
    },
    VarInfo {
        name: "rot_energy_ftlbf",
        unit: "ft*lbf",
        description: "rotational kinetic energy",
    },
];

/// A rigid body with no aerodynamic or thrust forces.
#[derive(Debug, Clone, PartialEq)]
pub struct FreeBody {
    /// Inertia [Jx, Jy, Jz, Jxz] (book convention), slug·ft².
    pub inertia_slug_ft2: [f64; 4],
    /// Mass properties derived from the inertia (exact constants) and gravity.
    mass: MassProperties,
}

impl FreeBody {
    /// A body with the F-16's inertia and rotor momentum `hx`; `g_fps2 = 0` removes gravity.
    pub fn new(g_fps2: f64, hx_slug_ft2_ps: f64) -> FreeBody {
        let j = [9496.0, 55814.0, 63100.0, 982.0];
        FreeBody {
            inertia_slug_ft2: j,
            mass: MassProperties {
                inv_mass_per_slug: 1.57e-3,
                g_fps2,
                inertia: InertiaConstants::from_inertia(j[0], j[1], j[2], j[3]),
                hx_slug_ft2_ps,
            },
        }
    }
}

impl Aircraft for FreeBody {
    type State = FreeBodyState;
    type Controls = [f64; 0];
    type Outputs = [f64; 2];

    fn name(&self) -> &'static str {
        "free_body"
    }
    fn pose(&self) -> Option<crate::model::pose::PoseSource> {
        Some(crate::dynamics::rigid_body::POSE)
    }
    fn state_info(&self) -> &'static [VarInfo] {
        &RIGID_BODY_STATE_INFO
    }
    fn control_info(&self) -> &'static [VarInfo] {
        &[]
    }
    fn output_info(&self) -> &'static [VarInfo] {
        &OUTPUT_INFO
    }
    fn envelope(&self) -> &[EnvelopeLimit] {
        &[]
    }
    fn altitude_index(&self) -> Option<usize> {
        Some(idx::ALT)
    }

    fn derivatives(
        &self,
        x: &FreeBodyState,
        _u: &[f64; 0],
    ) -> Result<Derivatives<FreeBodyState, [f64; 2]>, ModelError> {
        check_finite("state", x, &RIGID_BODY_STATE_INFO)?;
        check_open_domain("vt_fps", x[idx::VT], 0.0, f64::INFINITY)?;
        let rb = flat_earth(x, &ForcesMoments::default(), &self.mass);
        let [jx, jy, jz, jxz] = self.inertia_slug_ft2;
        let (p, q, r) = (x[idx::P], x[idx::Q], x[idx::R]);
        // H = J ω + [hx, 0, 0] with J = [[Jx,0,-Jxz],[0,Jy,0],[-Jxz,0,Jz]].
        let jw = [jx * p - jxz * r, jy * q, -jxz * p + jz * r];
        let energy = 0.5 * (p * jw[0] + q * jw[1] + r * jw[2]);
        let h = [jw[0] + self.mass.hx_slug_ft2_ps, jw[1], jw[2]];
        let h_mag = (h[0] * h[0] + h[1] * h[1] + h[2] * h[2]).sqrt();
        Ok(Derivatives {
            state_dot: rb.xdot,
            outputs: [h_mag, energy],
        })
    }
}

/// The free body as an airframe: no aerodynamic or propulsive loads, so that the round-Earth
/// and quaternion equations can be checked against their invariants with it.
impl crate::model::airframe::Airframe for FreeBody {
    type Controls = [f64; 0];

    fn name(&self) -> &'static str {
        Aircraft::name(self)
    }
    fn control_info(&self) -> &'static [VarInfo] {
        &[]
    }
    fn air_envelope(&self) -> &[EnvelopeLimit] {
        &[]
    }
    fn mass_properties(&self) -> &MassProperties {
        &self.mass
    }
    fn pilot_station_ft(&self) -> [f64; 3] {
        [0.0; 3]
    }
    fn wind_ned_fps(&self) -> [f64; 3] {
        [0.0; 3]
    }
    fn gust(&self) -> crate::earth::air::Gust {
        crate::earth::air::Gust::ZERO
    }
    fn loads(
        &self,
        _air: &crate::earth::air::AirRelative,
        _u: &[f64; 0],
    ) -> Result<crate::model::loads::Loads, ModelError> {
        Ok(crate::model::loads::Loads {
            fm: ForcesMoments::default(),
            power_dot_pct_ps: 0.0,
            mach: 0.0,
            qbar_psf: 0.0,
            thrust_lbf: 0.0,
        })
    }
}
