//! The FMU's typed errors: every failed call is one of these, logged with its message and
//! mapped to an `fmi2Status` in one place ([`FmuError::status`]).

use thiserror::Error;

use crate::fmi2::ffi::Fmi2Status;
use crate::fmi2::state_machine::IllegalCall;
use crate::serialize::SerializeError;

/// Why an FMI call failed.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum FmuError {
    /// Called in a state that does not allow it.
    #[error(transparent)]
    IllegalCall(#[from] IllegalCall),
    /// A required pointer argument is NULL.
    #[error("{function}: argument `{arg}` is NULL")]
    NullPointer {
        /// Function.
        function: &'static str,
        /// Argument name.
        arg: &'static str,
    },
    /// No variable has this value reference.
    #[error("{function}: unknown value reference {vr} (this FMU has value references 0..={last})")]
    UnknownValueReference {
        /// Function.
        function: &'static str,
        /// The value reference.
        vr: u32,
        /// The largest valid one.
        last: u32,
    },
    /// The variable has another type.
    #[error("{function}: value reference {vr} is `{name}`, a {actual}, not a {requested}")]
    WrongType {
        /// Function.
        function: &'static str,
        /// Value reference.
        vr: u32,
        /// Variable name.
        name: String,
        /// Its type.
        actual: &'static str,
        /// The type of the call.
        requested: &'static str,
    },
    /// The variable cannot be set now.
    #[error("{function}: `{name}` (value reference {vr}) cannot be set: {why}")]
    NotSettable {
        /// Function.
        function: &'static str,
        /// Value reference.
        vr: u32,
        /// Variable name.
        name: String,
        /// Why not.
        why: &'static str,
    },
    /// A NaN or infinite value.
    #[error("{function}: `{name}` (value reference {vr}) = {value} is not finite; the old value is kept")]
    NonFinite {
        /// Function.
        function: &'static str,
        /// Value reference.
        vr: u32,
        /// Variable name.
        name: String,
        /// The value.
        value: f64,
    },
    /// A value outside the variable's declared min/max.
    #[error("{function}: `{name}` (value reference {vr}) = {value} is outside [{min}, {max}]; the old value is kept")]
    OutOfRange {
        /// Function.
        function: &'static str,
        /// Value reference.
        vr: u32,
        /// Variable name.
        name: String,
        /// The value.
        value: f64,
        /// Lower limit.
        min: f64,
        /// Upper limit.
        max: f64,
    },
    /// An argument has an invalid value.
    #[error("{function}: {problem}")]
    InvalidArgument {
        /// Function.
        function: &'static str,
        /// What is wrong.
        problem: String,
    },
    /// The master's communication point is not the FMU's time.
    #[error(
        "fmi2DoStep: currentCommunicationPoint = {t_s} s, but the FMU is at t = {expected_s} s"
    )]
    CommunicationPoint {
        /// The master's time.
        t_s: f64,
        /// The FMU's time.
        expected_s: f64,
    },
    /// The simulation rejected a step (the state is unchanged).
    #[error("fmi2DoStep: {0}; the state is restored to the start of the step")]
    Step(acsim::SimError),
    /// Initialization failed (aircraft data, trim, initial state).
    #[error("fmi2ExitInitializationMode: {0}")]
    Initialization(String),
    /// A bad FMU state or serialized bytes.
    #[error("{function}: {source}")]
    State {
        /// Function.
        function: &'static str,
        /// Cause.
        source: SerializeError,
    },
    /// An optional function this FMU does not implement.
    #[error("{function} is not supported by this FMU ({reason})")]
    Unsupported {
        /// Function.
        function: &'static str,
        /// Why, and what the modelDescription declares.
        reason: &'static str,
    },
    /// The controller rejected its inputs or parameters (the state is unchanged).
    #[error("{function}: autopilot: {source}")]
    Controller {
        /// Function.
        function: &'static str,
        /// Cause.
        source: acsim::control::ControlError,
    },
    /// The rerun recording failed.
    #[error("rerun recording: {0}")]
    Recording(String),
}

impl FmuError {
    /// The status the call returns.
    pub fn status(&self) -> Fmi2Status {
        Fmi2Status::Error
    }
}
