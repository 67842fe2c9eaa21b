//! The aircraft FMUs (`F16`, `Transport`, `F16Round`): their variable tables ([`table`]), what
//! their parameters select ([`settings`]), the aircraft they fly ([`fmu_aircraft`]), their
//! Jacobian and declared dependencies ([`jacobian`]) and the flight over the core's
//! `Simulation` ([`flight`]).

pub mod flight;
pub mod fmu_aircraft;
pub mod jacobian;
pub mod settings;
pub mod table;

pub use flight::Flight;
pub use fmu_aircraft::{f16, f16_round, transport, FmuAircraft};
pub use table::{AircraftBinding, AircraftParam};
