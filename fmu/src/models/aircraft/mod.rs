//! The aircraft FMUs (`F16`, `Transport`, `F16Round`): their variable tables ([`table`]), what
//! their parameters select ([`settings`]), the aircraft they fly ([`fmu_aircraft`]) and the
//! flight over the core's `Simulation` ([`flight`]).

pub mod flight;
pub mod fmu_aircraft;
pub mod settings;
pub mod table;

pub use flight::Flight;
pub use fmu_aircraft::FmuAircraft;
pub use table::{f16, f16_round, transport, AircraftBinding, AircraftParam};
