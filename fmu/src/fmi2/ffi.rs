//! The FMI 2.0 C types, written by hand from `fmi2TypesPlatform.h` and `fmi2FunctionTypes.h`
//! (checked against the official headers' layout in `tests/ffi_layout.rs`).
//!
//! Incoming C enums (`fmi2Type`, `fmi2StatusKind`, `fmi2Boolean`) are taken as `c_int`: an
//! importer may pass any integer, and a Rust enum with an undeclared value is undefined
//! behaviour.

use core::ffi::{c_char, c_int, c_uint, c_void};

/// `fmi2Component`: the instance pointer handed to the importer.
pub type Fmi2Component = *mut c_void;
/// `fmi2ComponentEnvironment`: the importer's context pointer, passed back to its callbacks.
pub type Fmi2ComponentEnvironment = *mut c_void;
/// `fmi2FMUstate`: an opaque saved state.
pub type Fmi2FmuState = *mut c_void;
/// `fmi2ValueReference`.
pub type Fmi2ValueReference = c_uint;
/// `fmi2Real`.
pub type Fmi2Real = f64;
/// `fmi2Integer`.
pub type Fmi2Integer = c_int;
/// `fmi2Boolean` (`fmi2True` = 1, `fmi2False` = 0; any non-zero value is read as true).
pub type Fmi2Boolean = c_int;
/// `fmi2String`.
pub type Fmi2String = *const c_char;
/// `fmi2Byte`.
pub type Fmi2Byte = c_char;
/// `fmi2Type` as received (`fmi2ModelExchange` = 0, `fmi2CoSimulation` = 1).
pub type Fmi2Type = c_int;
/// `fmi2StatusKind` as received.
pub type Fmi2StatusKind = c_int;

/// `fmi2True`.
pub const FMI2_TRUE: Fmi2Boolean = 1;
/// `fmi2False`.
pub const FMI2_FALSE: Fmi2Boolean = 0;
/// `fmi2ModelExchange`.
pub const FMI2_MODEL_EXCHANGE: Fmi2Type = 0;
/// `fmi2CoSimulation`.
pub const FMI2_CO_SIMULATION: Fmi2Type = 1;
/// `fmi2DoStepStatus`.
pub const FMI2_DO_STEP_STATUS: Fmi2StatusKind = 0;
/// `fmi2PendingStatus`.
pub const FMI2_PENDING_STATUS: Fmi2StatusKind = 1;
/// `fmi2LastSuccessfulTime`.
pub const FMI2_LAST_SUCCESSFUL_TIME: Fmi2StatusKind = 2;
/// `fmi2Terminated`.
pub const FMI2_TERMINATED: Fmi2StatusKind = 3;

/// `fmi2Status`, only ever *returned* by this FMU (so a Rust enum is sound here).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Fmi2Status {
    /// `fmi2OK`.
    Ok = 0,
    /// `fmi2Warning`.
    Warning = 1,
    /// `fmi2Discard`.
    Discard = 2,
    /// `fmi2Error`.
    Error = 3,
    /// `fmi2Fatal`.
    Fatal = 4,
    /// `fmi2Pending` (never used: `fmi2DoStep` is synchronous).
    Pending = 5,
}

impl Fmi2Status {
    /// The status name as the standard spells it (`fmi2OK`, …).
    pub fn name(self) -> &'static str {
        match self {
            Fmi2Status::Ok => "fmi2OK",
            Fmi2Status::Warning => "fmi2Warning",
            Fmi2Status::Discard => "fmi2Discard",
            Fmi2Status::Error => "fmi2Error",
            Fmi2Status::Fatal => "fmi2Fatal",
            Fmi2Status::Pending => "fmi2Pending",
        }
    }
}

/// `fmi2CallbackLogger`: variadic; always called with the format `"%s"`.
pub type Fmi2CallbackLogger = Option<
    unsafe extern "C" fn(
        component_environment: Fmi2ComponentEnvironment,
        instance_name: Fmi2String,
        status: Fmi2Status,
        category: Fmi2String,
        message: Fmi2String,
        ...
    ),
>;
/// `fmi2CallbackAllocateMemory` (not used: `canNotUseMemoryManagementFunctions`).
pub type Fmi2CallbackAllocateMemory =
    Option<unsafe extern "C" fn(nobj: usize, size: usize) -> *mut c_void>;
/// `fmi2CallbackFreeMemory` (not used).
pub type Fmi2CallbackFreeMemory = Option<unsafe extern "C" fn(obj: *mut c_void)>;
/// `fmi2StepFinished` (not used: no asynchronous steps).
pub type Fmi2StepFinished =
    Option<unsafe extern "C" fn(component_environment: Fmi2ComponentEnvironment, status: c_int)>;

/// `fmi2CallbackFunctions`.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct Fmi2CallbackFunctions {
    /// The logger (may be NULL: messages are then dropped).
    pub logger: Fmi2CallbackLogger,
    /// Memory allocation (ignored).
    pub allocate_memory: Fmi2CallbackAllocateMemory,
    /// Memory release (ignored).
    pub free_memory: Fmi2CallbackFreeMemory,
    /// Asynchronous step notification (ignored).
    pub step_finished: Fmi2StepFinished,
    /// The importer's context, passed back to the logger.
    pub component_environment: Fmi2ComponentEnvironment,
}

/// `fmi2EventInfo` (filled by `fmi2NewDiscreteStates`).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fmi2EventInfo {
    /// `newDiscreteStatesNeeded`.
    pub new_discrete_states_needed: Fmi2Boolean,
    /// `terminateSimulation`.
    pub terminate_simulation: Fmi2Boolean,
    /// `nominalsOfContinuousStatesChanged`.
    pub nominals_of_continuous_states_changed: Fmi2Boolean,
    /// `valuesOfContinuousStatesChanged`.
    pub values_of_continuous_states_changed: Fmi2Boolean,
    /// `nextEventTimeDefined`.
    pub next_event_time_defined: Fmi2Boolean,
    /// `nextEventTime`.
    pub next_event_time: Fmi2Real,
}

/// `fmi2TypesPlatform`.
pub const TYPES_PLATFORM: &core::ffi::CStr = c"default";
/// `fmi2Version`.
pub const VERSION: &core::ffi::CStr = c"2.0";
