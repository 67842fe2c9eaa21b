//! The hand-written C types (`src/ffi.rs`) against the official FMI 2.0 headers, as bindgen
//! reads them in the `fmi-sys` crate: sizes, alignments, field offsets and enum values.

use core::mem::{align_of, offset_of, size_of};

use acsim_fmu::fmi2::ffi::*;
use fmi::fmi2::binding as h;

#[test]
fn scalar_types_match_the_header() {
    assert_eq!(
        size_of::<Fmi2ValueReference>(),
        size_of::<h::fmi2ValueReference>()
    );
    assert_eq!(size_of::<Fmi2Real>(), size_of::<h::fmi2Real>());
    assert_eq!(size_of::<Fmi2Integer>(), size_of::<h::fmi2Integer>());
    assert_eq!(size_of::<Fmi2Boolean>(), size_of::<h::fmi2Boolean>());
    assert_eq!(size_of::<Fmi2Byte>(), size_of::<h::fmi2Byte>());
    assert_eq!(size_of::<Fmi2String>(), size_of::<h::fmi2String>());
    assert_eq!(size_of::<Fmi2Component>(), size_of::<h::fmi2Component>());
    assert_eq!(size_of::<Fmi2FmuState>(), size_of::<h::fmi2FMUstate>());
    // Enums: the header's are C enums (int-sized); we receive them as c_int, return Fmi2Status.
    assert_eq!(size_of::<Fmi2Status>(), size_of::<h::fmi2Status>());
    assert_eq!(size_of::<Fmi2Type>(), size_of::<h::fmi2Type>());
    assert_eq!(size_of::<Fmi2StatusKind>(), size_of::<h::fmi2StatusKind>());
    assert_eq!(FMI2_TRUE as u32, h::fmi2True);
    assert_eq!(FMI2_FALSE as u32, h::fmi2False);
}

#[test]
fn enum_values_match_the_header() {
    // Each of our values equal to the header's.
    macro_rules! same_values {
        ($($ours:expr => $theirs:expr,)*) => {$(
            assert_eq!($ours as u32, $theirs, stringify!($ours));
        )*};
    }
    same_values!(
        Fmi2Status::Ok => h::fmi2Status_fmi2OK,
        Fmi2Status::Warning => h::fmi2Status_fmi2Warning,
        Fmi2Status::Discard => h::fmi2Status_fmi2Discard,
        Fmi2Status::Error => h::fmi2Status_fmi2Error,
        Fmi2Status::Fatal => h::fmi2Status_fmi2Fatal,
        Fmi2Status::Pending => h::fmi2Status_fmi2Pending,
        FMI2_CO_SIMULATION => h::fmi2Type_fmi2CoSimulation,
        FMI2_DO_STEP_STATUS => h::fmi2StatusKind_fmi2DoStepStatus,
        FMI2_PENDING_STATUS => h::fmi2StatusKind_fmi2PendingStatus,
        FMI2_LAST_SUCCESSFUL_TIME => h::fmi2StatusKind_fmi2LastSuccessfulTime,
        FMI2_TERMINATED => h::fmi2StatusKind_fmi2Terminated,
    );
}

#[test]
fn callback_struct_layout_matches_the_header() {
    type Ours = Fmi2CallbackFunctions;
    type Theirs = h::fmi2CallbackFunctions;
    assert_eq!(size_of::<Ours>(), size_of::<Theirs>());
    assert_eq!(align_of::<Ours>(), align_of::<Theirs>());
    // Each field of ours at the offset of the header's field of that name.
    macro_rules! same_offsets {
        ($($ours:ident = $theirs:ident),*) => {$(
            assert_eq!(offset_of!(Ours, $ours), offset_of!(Theirs, $theirs), stringify!($ours));
        )*};
    }
    same_offsets!(
        logger = logger,
        allocate_memory = allocateMemory,
        free_memory = freeMemory,
        step_finished = stepFinished,
        component_environment = componentEnvironment
    );
}

#[test]
fn version_strings_match_the_header() {
    assert_eq!(TYPES_PLATFORM.to_bytes(), b"default");
    assert_eq!(VERSION.to_bytes(), b"2.0");
}
