//! The models this library serves, each owning its variable table and binding type: the
//! aircraft flown by the core's `Simulation` ([`aircraft`]: `F16`, `Transport`, `F16Round`),
//! the discrete autopilot ([`autopilot`]: `Autopilot`) and the system model's connections
//! ([`system`]: `F16Autopilot`, packaged by `fmu/system.py`). [`all`] lists them for
//! `fmi2Instantiate` (found by GUID) and for packaging.

pub mod aircraft;
pub mod autopilot;
pub mod system;
pub mod trim_failure;

use acsim::round_earth::RoundEarth;
use acsim::{Transport, F16};

use crate::fmi2::logger::Logger;
use crate::instance::{Instance, Interface, Slave};
use crate::model::FmuModel;
use crate::package::Packaged;
use aircraft::Flight;
use autopilot::Controller;

/// One model this library serves: its description and how to make an instance of it.
#[derive(Clone, Copy)]
pub struct Served {
    /// What goes into its `.fmu` (identifier, GUID, model description, documentation).
    pub model: &'static dyn Packaged,
    /// Whether it offers Model Exchange besides Co-Simulation.
    pub model_exchange: bool,
    make: fn(Logger, Interface) -> Box<dyn Slave>,
}

impl core::fmt::Debug for Served {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("Served")
            .field("identifier", &self.model.identifier())
            .field("guid", &self.model.guid())
            .finish()
    }
}

impl Served {
    /// Whether the model offers `interface`.
    pub fn offers(&self, interface: Interface) -> bool {
        interface == Interface::CoSimulation || self.model_exchange
    }

    /// A new instance of `interface` (which the model offers, [`Served::offers`]) in state
    /// *Instantiated*, logging through `log`.
    pub fn instantiate(&self, log: Logger, interface: Interface) -> Box<dyn Slave> {
        (self.make)(log, interface)
    }
}

fn make<M: FmuModel>(log: Logger, interface: Interface) -> Box<dyn Slave> {
    Box::new(Instance::<M>::for_interface(log, interface))
}

fn served<M: FmuModel>() -> Served {
    Served {
        model: M::model(),
        model_exchange: M::MODEL_EXCHANGE,
        make: make::<M>,
    }
}

/// All models, in packaging order.
pub fn all() -> [Served; 4] {
    [
        served::<Flight<F16>>(),
        served::<Flight<Transport>>(),
        served::<Controller>(),
        served::<Flight<RoundEarth<F16>>>(),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model_description::Model;
    use crate::units::unit;

    fn check<B>(m: &Model<B>) {
        assert!(m.xml.contains(&format!(r#"guid="{}""#, m.guid)));
        assert_eq!(m.guid.len(), 38);
        let mut names: Vec<&str> = m.variables.iter().map(|v| v.name.as_str()).collect();
        names.sort();
        names.dedup();
        assert_eq!(
            names.len(),
            m.variables.len(),
            "{}: duplicate names",
            m.identifier
        );
        for (i, v) in m.variables.iter().enumerate() {
            assert_eq!(v.vr as usize, i);
            if let Some(u) = v.unit {
                assert!(unit(u).is_some(), "{}: unit {u} undeclared", v.name);
            }
        }
    }

    #[test]
    fn guid_is_derived_from_content_and_value_references_are_unique() {
        check(aircraft::f16());
        check(aircraft::transport());
        check(aircraft::f16_round());
        check(autopilot::autopilot());
        let guids: Vec<&str> = all().iter().map(|s| s.model.guid()).collect();
        for (i, g) in guids.iter().enumerate() {
            assert!(!guids[..i].contains(g), "GUID {g} twice");
        }
        assert_ne!(aircraft::f16().guid, aircraft::transport().guid);
        assert_ne!(aircraft::f16().guid, autopilot::autopilot().guid);
    }
}
