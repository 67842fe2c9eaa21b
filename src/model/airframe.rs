//! The [`Airframe`] trait: an aircraft's forces and moments, separated from the equations
//! of motion that integrate them.
//!
//! The book's F-16 subroutine fuses the two; acsim splits them so that one aerodynamic and
//! engine model drives every set of equations of motion — the book's flat-Earth Euler-angle
//! form ([`crate::F16`] itself), flat Earth with a quaternion
//! ([`crate::dynamics::flat_quaternion::FlatQuaternion`]) and the round, rotating Earth
//! ([`crate::dynamics::round_earth::RoundEarth`]) — with the same numbers.
//!
//! The air the airframe flies through moves: a steady wind (NED, the velocity of the air
//! mass) and a [`Gust`] (body axes, e.g. Dryden turbulence) on top of it. The equations of
//! motion form the velocity and body rates *relative to the local air* ([`AirRelative`],
//! [`crate::earth::air`]) and pass them here.

use crate::earth::air::{AirRelative, Gust};
use crate::error::{DataError, ModelError};
use crate::math::vector::StateVector;
use crate::model::actuator::Actuator;
use crate::model::aircraft::{EnvelopeLimit, VarInfo};
use crate::model::loads::{Loads, MassProperties};

/// An aircraft's force-and-moment model: aerodynamics and engine as functions of the
/// air-relative motion and the controls, with the mass properties the equations of motion
/// need. The equations of motion ([`crate::dynamics`]) turn an airframe into an
/// [`Aircraft`](crate::Aircraft); [`crate::F16`] is both, its own [`Aircraft`](crate::Aircraft) impl being the book's
/// flat-Earth Euler-angle form over these loads.
pub trait Airframe: Clone + Send + Sync + core::fmt::Debug {
    /// Control vector.
    type Controls: StateVector;

    /// Short identifier (`f16`), which the aircraft built on it reports.
    fn name(&self) -> &'static str;
    /// The control inputs, in control-vector order.
    fn control_info(&self) -> &'static [VarInfo];
    /// Data-envelope limits on VT (state 0), α (state 1), β (state 2) and the controls.
    fn air_envelope(&self) -> &[EnvelopeLimit];
    /// Mass, inertia, gravity constant and rotor momentum.
    fn mass_properties(&self) -> &MassProperties;
    /// Body position of the pilot station from the c.g., ft (x forward, y right, z down):
    /// where the pilot's load factor is sensed ([`crate::sensors`]).
    fn pilot_station_ft(&self) -> [f64; 3];
    /// The steady wind `[north, east, down]`, ft/s: the velocity of the air mass.
    fn wind_ned_fps(&self) -> [f64; 3];
    /// The current gust.
    fn gust(&self) -> Gust;
    /// The wing span that scales rotational gusts, ft, when the airframe takes gusts;
    /// `None` when it does not.
    fn gust_span_ft(&self) -> Option<f64> {
        None
    }
    /// Set the turbulent gust the aerodynamics see (body axes). The default rejects it.
    fn set_gust(&mut self, gust: Gust) -> Result<(), DataError> {
        let _ = gust;
        Err(DataError::Unsupported {
            model: self.name(),
            feature: "gusts",
        })
    }
    /// The airframe's own control actuators ([`Aircraft::default_actuators`](crate::Aircraft::default_actuators)).
    fn default_actuators(&self) -> Vec<Option<Actuator>> {
        Vec::new()
    }
    /// Forces, moments and engine rate at an air-relative condition. Errors outside the
    /// model's domain (e.g. VT ≤ 0, altitude outside the atmosphere).
    fn loads(&self, air: &AirRelative, u: &Self::Controls) -> Result<Loads, ModelError>;
}

/// The [`Aircraft`](crate::Aircraft) methods that a set of equations of motion takes from
/// the airframe it flies (its `airframe` field): name, controls, gusts and actuators.
macro_rules! airframe_forwards {
    () => {
        fn name(&self) -> &'static str {
            self.airframe.name()
        }
        fn control_info(&self) -> &'static [$crate::model::aircraft::VarInfo] {
            self.airframe.control_info()
        }
        fn gust_span_ft(&self) -> Option<f64> {
            self.airframe.gust_span_ft()
        }
        fn set_gust(
            &mut self,
            gust: $crate::earth::air::Gust,
        ) -> Result<(), $crate::error::DataError> {
            self.airframe.set_gust(gust)
        }
        fn default_actuators(&self) -> Vec<Option<$crate::model::actuator::Actuator>> {
            self.airframe.default_actuators()
        }
    };
}
pub(crate) use airframe_forwards;
