//! FMI 2.0 Co-Simulation FMU of the acsim aircraft models (see `issues show 5` and
//! DESIGN.md §6).
//!
//! One library serves four models, told apart by the GUID passed to `fmi2Instantiate`: the
//! F-16 (`F16.fmu`), the transport (`Transport.fmu`), the F-16 autopilot (`Autopilot.fmu`)
//! and the F-16 over the round, rotating Earth (`F16Round.fmu`). Layers, outside in:
//!
//! - [`export`]: the 34 `extern "C"` functions, each a one-line forward through one guard
//!   (`catch_unwind`, state machine, error logging);
//! - [`state_machine`]: the allowed-states table;
//! - [`instance`]: the generic safe instance (variable store and its checks, state machine
//!   transitions, stepping, saved states) over any [`FmuModel`] ([`model`]);
//! - the models: [`aircraft`] (an aircraft flown by the core's `Simulation`: trim at start,
//!   actuators, wind, turbulence, recording) and [`autopilot`] (the discrete controller);
//! - [`variables`] → [`model_description`]: the one variable table and the XML made from it;
//! - [`serialize`]: the portable saved-state format; [`logger`]; [`ffi`]: the C types.
#![warn(missing_docs)]

pub mod aircraft;
pub mod autopilot;
pub mod error;
pub mod export;
pub mod ffi;
pub mod instance;
pub mod logger;
pub mod model;
pub mod model_description;
pub mod package;
pub mod serialize;
pub mod state_machine;
pub mod system;
pub mod variables;

pub use aircraft::{Flight, FmuAircraft};
pub use error::FmuError;
pub use instance::{Instance, Slave};
pub use model::{FmuModel, Params};
pub use model_description::{autopilot as autopilot_model, f16, f16_round, transport, Model};
