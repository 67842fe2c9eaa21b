//! The ten FMI 2.0 Model Exchange functions, forwarded like the others (`export.rs`'s
//! `call`: instance check, `catch_unwind`, the state-machine check, one error path).
#![allow(clippy::missing_safety_doc)]

use crate::export::{call, out, slice, slice_mut};
use crate::fmi2::ffi::*;
use crate::fmi2::state_machine::Function as Fun;

/// `fmi2EnterEventMode`.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterEventMode(c: Fmi2Component) -> Fmi2Status {
    call(c, Fun::EnterEventMode, |s| s.enter_event_mode())
}

/// `fmi2NewDiscreteStates`.
#[no_mangle]
pub unsafe extern "C" fn fmi2NewDiscreteStates(
    c: Fmi2Component,
    info: *mut Fmi2EventInfo,
) -> Fmi2Status {
    const F: &str = "fmi2NewDiscreteStates";
    call(c, Fun::NewDiscreteStates, |s| {
        let dst = unsafe { out(info, F, "fmi2eventInfo") }?;
        let mut e = crate::instance::EventInfo::default();
        let status = s.new_discrete_states(&mut e)?;
        *dst = Fmi2EventInfo {
            new_discrete_states_needed: e.new_discrete_states_needed as Fmi2Boolean,
            terminate_simulation: e.terminate_simulation as Fmi2Boolean,
            nominals_of_continuous_states_changed: e.nominals_changed as Fmi2Boolean,
            values_of_continuous_states_changed: e.values_changed as Fmi2Boolean,
            next_event_time_defined: e.next_event_time_defined as Fmi2Boolean,
            next_event_time: e.next_event_time_s,
        };
        Ok(status)
    })
}

/// `fmi2EnterContinuousTimeMode`.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: Fmi2Component) -> Fmi2Status {
    call(c, Fun::EnterContinuousTimeMode, |s| {
        s.enter_continuous_time_mode()
    })
}

/// `fmi2CompletedIntegratorStep`.
#[no_mangle]
pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
    c: Fmi2Component,
    _no_set_fmu_state_prior: Fmi2Boolean,
    enter_event_mode: *mut Fmi2Boolean,
    terminate_simulation: *mut Fmi2Boolean,
) -> Fmi2Status {
    const F: &str = "fmi2CompletedIntegratorStep";
    call(c, Fun::CompletedIntegratorStep, |s| {
        let event = unsafe { out(enter_event_mode, F, "enterEventMode") }?;
        let terminate = unsafe { out(terminate_simulation, F, "terminateSimulation") }?;
        let (e, t) = s.completed_integrator_step()?;
        *event = e as Fmi2Boolean;
        *terminate = t as Fmi2Boolean;
        Ok(Fmi2Status::Ok)
    })
}

/// `fmi2SetTime`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetTime(c: Fmi2Component, time: Fmi2Real) -> Fmi2Status {
    call(c, Fun::SetTime, |s| s.set_time(time))
}

/// `fmi2SetContinuousStates`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetContinuousStates(
    c: Fmi2Component,
    x: *const Fmi2Real,
    nx: usize,
) -> Fmi2Status {
    const F: &str = "fmi2SetContinuousStates";
    call(c, Fun::SetContinuousStates, |s| {
        s.set_continuous_states(unsafe { slice(x, nx, F, "x") }?)
    })
}

/// `fmi2GetDerivatives`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDerivatives(
    c: Fmi2Component,
    dx: *mut Fmi2Real,
    nx: usize,
) -> Fmi2Status {
    const F: &str = "fmi2GetDerivatives";
    call(c, Fun::GetDerivatives, |s| {
        s.get_derivatives(unsafe { slice_mut(dx, nx, F, "derivatives") }?)
    })
}

/// `fmi2GetEventIndicators` (the models have none: `numberOfEventIndicators="0"`).
#[no_mangle]
pub unsafe extern "C" fn fmi2GetEventIndicators(
    c: Fmi2Component,
    z: *mut Fmi2Real,
    ni: usize,
) -> Fmi2Status {
    const F: &str = "fmi2GetEventIndicators";
    call(c, Fun::GetEventIndicators, |s| {
        s.get_event_indicators(unsafe { slice_mut(z, ni, F, "eventIndicators") }?)
    })
}

/// `fmi2GetContinuousStates`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetContinuousStates(
    c: Fmi2Component,
    x: *mut Fmi2Real,
    nx: usize,
) -> Fmi2Status {
    const F: &str = "fmi2GetContinuousStates";
    call(c, Fun::GetContinuousStates, |s| {
        s.get_continuous_states(unsafe { slice_mut(x, nx, F, "x") }?)
    })
}

/// `fmi2GetNominalsOfContinuousStates` (all 1: the states' own scales are left to the
/// solver's relative tolerance).
#[no_mangle]
pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
    c: Fmi2Component,
    x: *mut Fmi2Real,
    nx: usize,
) -> Fmi2Status {
    const F: &str = "fmi2GetNominalsOfContinuousStates";
    call(c, Fun::GetNominalsOfContinuousStates, |s| {
        s.get_nominals(unsafe { slice_mut(x, nx, F, "x_nominal") }?)
    })
}
