//! Layer 4, equations of motion and equipment: the book's flat-Earth Euler-angle rigid body,
//! flat Earth with a quaternion, the round rotating Earth, the force-free test body, sensors.
//! Generic over the [`crate::model`] contracts; knows no aircraft.

pub mod flat_quaternion;
pub mod free_body;
pub mod rigid_body;
pub mod round_earth;
pub mod sensors;
pub mod trim_constraints;

use crate::names::{self, Named, UnknownName};

/// Which equations of motion fly an airframe.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Equations {
    /// The book's flat, non-rotating Earth with Euler angles ([`rigid_body`]).
    FlatEuler,
    /// Flat Earth with a quaternion attitude ([`flat_quaternion`]).
    FlatQuaternion,
    /// The round, rotating WGS-84 Earth with J2 gravity ([`round_earth`]).
    RoundEarth,
}

impl Equations {
    /// The equations by name and code: the one table the faces parse from.
    pub const TABLE: [Named<Equations>; 3] = [
        Named {
            name: "flat_euler",
            code: 0,
            value: Equations::FlatEuler,
            description: "the book's flat, non-rotating Earth, Euler angles",
        },
        Named {
            name: "flat_quaternion",
            code: 1,
            value: Equations::FlatQuaternion,
            description: "flat Earth, quaternion attitude (all attitudes)",
        },
        Named {
            name: "round_earth",
            code: 2,
            value: Equations::RoundEarth,
            description: "round, rotating WGS-84 Earth with J2 gravity, quaternion attitude",
        },
    ];

    /// The name in [`Equations::TABLE`].
    pub fn name(self) -> &'static str {
        Self::TABLE[self as usize].name
    }

    /// The equations an Earth (`flat`, `round`) and an attitude form (`euler`,
    /// `quaternion`) choose: the round Earth always carries a quaternion.
    pub fn from_earth_attitude(round_earth: bool, quaternion: bool) -> Equations {
        match (round_earth, quaternion) {
            (true, _) => Equations::RoundEarth,
            (false, true) => Equations::FlatQuaternion,
            (false, false) => Equations::FlatEuler,
        }
    }
}

impl core::str::FromStr for Equations {
    type Err = UnknownName;

    fn from_str(name: &str) -> Result<Equations, UnknownName> {
        names::by_name(&Self::TABLE, "equations of motion", name).map(|r| r.value)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::earth::turbulence::Severity;
    use crate::sim::integrators::Integrator;

    #[test]
    fn choice_tables_are_in_declaration_order_and_round_trip() {
        for (i, r) in Equations::TABLE.iter().enumerate() {
            assert_eq!(r.value as usize, i);
            assert_eq!(r.name.parse::<Equations>().unwrap(), r.value);
        }
        for (i, r) in Severity::TABLE.iter().enumerate() {
            assert_eq!(r.value as usize, i);
            assert_eq!(Severity::from_code(r.code).unwrap(), r.value);
            assert_eq!(r.value.name(), r.name);
        }
        for r in &Integrator::TABLE {
            assert_eq!(r.value.name(), r.name);
            assert_eq!(Integrator::from_code(r.code).unwrap(), r.value);
            assert_eq!(Integrator::from_name(r.name), Some(r.value));
        }
        assert_eq!(Integrator::from_name("RK4"), None);
        assert_eq!(Severity::from_name("Severe").unwrap(), Severity::Severe);
    }
}
