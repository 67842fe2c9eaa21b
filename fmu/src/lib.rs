//! FMI 2.0 Co-Simulation FMU of the acsim aircraft models (see `issues show 5` and
//! DESIGN.md §6).
//!
//! One library serves two models, told apart by the GUID passed to `fmi2Instantiate`: the
//! F-16 (`F16.fmu`) and the transport (`Transport.fmu`). Layers, outside in:
//!
//! - [`export`]: the 34 `extern "C"` functions, each a one-line forward through one guard
//!   (`catch_unwind`, state machine, error logging);
//! - [`state_machine`]: the allowed-states table;
//! - [`instance`]: the safe instance (variables, trim at start, stepping, saved states);
//! - [`variables`] → [`model_description`]: the one variable table and the XML made from it;
//! - [`serialize`]: the portable saved-state format; [`logger`]; [`ffi`]: the C types.
#![warn(missing_docs)]

pub mod error;
pub mod export;
pub mod ffi;
pub mod instance;
pub mod logger;
pub mod model_description;
pub mod package;
pub mod serialize;
pub mod state_machine;
pub mod variables;

pub use error::FmuError;
pub use instance::{FmuAircraft, Instance, Slave};
pub use model_description::{f16, transport, Model};
