//! The autopilot FMU (`Autopilot`): its variable table ([`table`]) and the discrete controller
//! sampled in `fmi2DoStep` ([`controller`]).

pub mod controller;
pub mod table;

pub use controller::Controller;
pub use table::{autopilot, AutopilotBinding, AutopilotParam};
