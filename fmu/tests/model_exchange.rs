//! Model Exchange through the C functions, in-process: the continuous states are the core's
//! state, `fmi2GetDerivatives` is the core's `derivatives` bit for bit (at the trim and at a
//! point the importer sets), an importer's own integrator (explicit Euler here) reproduces
//! the core's Euler flight exactly, and the directional derivatives are the core's
//! `linearize` entries. (fmpy's CVode and the dependency checks are in
//! `tests/python/test_fmu_me.py`.)

mod common;

use acsim::linearize::{linearize, DEFAULT_REL_STEP};
use acsim::{Aircraft, Integrator, SimConfig, Simulation};
use acsim_fmu::export::*;
use acsim_fmu::export_me::*;
use acsim_fmu::fmi2::ffi::*;
use common::{trimmed_f16, Fmu};

/// A Model Exchange F-16 instance after initialization, in continuous-time mode.
fn me_f16() -> Fmu {
    let m = acsim_fmu::f16();
    let fmu = Fmu::of_type(m, &m.guid, FMI2_MODEL_EXCHANGE, false).expect("instantiated");
    assert_eq!(fmu.init(), Fmi2Status::Ok);
    let mut info = Fmi2EventInfo {
        new_discrete_states_needed: 1,
        terminate_simulation: 1,
        nominals_of_continuous_states_changed: 1,
        values_of_continuous_states_changed: 1,
        next_event_time_defined: 1,
        next_event_time: 1.0,
    };
    assert_eq!(
        unsafe { fmi2NewDiscreteStates(fmu.c, &mut info) },
        Fmi2Status::Ok
    );
    assert_eq!(info.new_discrete_states_needed, FMI2_FALSE);
    assert_eq!(info.terminate_simulation, FMI2_FALSE);
    assert_eq!(info.next_event_time_defined, FMI2_FALSE);
    assert_eq!(
        unsafe { fmi2EnterContinuousTimeMode(fmu.c) },
        Fmi2Status::Ok
    );
    fmu
}

fn states(fmu: &Fmu) -> Vec<f64> {
    let mut x = vec![0.0; 13];
    assert_eq!(
        unsafe { fmi2GetContinuousStates(fmu.c, x.as_mut_ptr(), 13) },
        Fmi2Status::Ok
    );
    x
}

fn derivatives(fmu: &Fmu) -> Vec<f64> {
    let mut dx = vec![0.0; 13];
    assert_eq!(
        unsafe { fmi2GetDerivatives(fmu.c, dx.as_mut_ptr(), 13) },
        Fmi2Status::Ok
    );
    dx
}

fn set_states(fmu: &Fmu, x: &[f64]) -> Fmi2Status {
    unsafe { fmi2SetContinuousStates(fmu.c, x.as_ptr(), x.len()) }
}

#[test]
fn the_states_and_derivatives_are_the_cores_bit_for_bit() {
    let fmu = me_f16();
    let (f16, t) = trimmed_f16();
    assert_eq!(states(&fmu), t.state.to_vec());
    let d = f16.derivatives(&t.state, &t.controls).unwrap();
    assert_eq!(derivatives(&fmu), d.state_dot.to_vec());
    // At a point the importer sets (banked, yawing, off trim).
    let mut x = t.state;
    x[2] = 0.03;
    x[3] = 0.4;
    x[6] = 0.05;
    x[8] = -0.02;
    assert_eq!(set_states(&fmu, &x), Fmi2Status::Ok);
    assert_eq!(states(&fmu), x.to_vec());
    let d = f16.derivatives(&x, &t.controls).unwrap();
    assert_eq!(derivatives(&fmu), d.state_dot.to_vec());
    let der: Vec<String> = fmu
        .state_names()
        .iter()
        .map(|s| format!("der({s})"))
        .collect();
    let der: Vec<&str> = der.iter().map(String::as_str).collect();
    assert_eq!(fmu.get_real(&der), d.state_dot.to_vec());
    assert_eq!(
        fmu.get_real(&["output.an_g", "output.mach"]),
        vec![d.outputs[0], d.outputs[2]]
    );
}

#[test]
fn an_importers_euler_integration_reproduces_the_cores_euler_flight() {
    let fmu = me_f16();
    let (f16, t) = trimmed_f16();
    let config = SimConfig {
        integrator: Integrator::Euler,
        max_step_s: 0.01,
        ..SimConfig::default()
    };
    let mut sim = Simulation::new(f16, t.state, t.controls, 0.0, config).unwrap();
    let mut u = t.controls;
    u[1] -= 1.0;
    sim.set_controls(u).unwrap();
    assert_eq!(
        fmu.set_real(&["input.elevator_deg"], &[u[1]]),
        Fmi2Status::Ok
    );
    let h = 0.01;
    for k in 0..500 {
        let x = states(&fmu);
        let dx = derivatives(&fmu);
        let next: Vec<f64> = x.iter().zip(&dx).map(|(x, d)| x + h * d).collect();
        assert_eq!(
            unsafe { fmi2SetTime(fmu.c, (k + 1) as f64 * h) },
            Fmi2Status::Ok
        );
        assert_eq!(set_states(&fmu, &next), Fmi2Status::Ok);
        let (mut event, mut terminate) = (1, 1);
        assert_eq!(
            unsafe { fmi2CompletedIntegratorStep(fmu.c, FMI2_TRUE, &mut event, &mut terminate) },
            Fmi2Status::Ok
        );
        assert_eq!((event, terminate), (FMI2_FALSE, FMI2_FALSE));
        sim.step(h).unwrap();
        assert_eq!(states(&fmu), sim.state().to_vec(), "step {k}");
    }
    // The elevator step really pitched the aircraft.
    assert!((sim.state()[4] - t.state[4]).abs() > 1e-3);
}

#[test]
fn directional_derivatives_are_the_cores_linearization() {
    let fmu = me_f16();
    let (f16, t) = trimmed_f16();
    let lm = linearize(&f16, &t.state, &t.controls, DEFAULT_REL_STEP).unwrap();
    let names = fmu.state_names();
    let der_q = fmu.vr("der(state.q_rps)");
    let alpha = fmu.vr("state.alpha_rad");
    let de = fmu.vr("input.elevator_deg");
    let mut out = [0.0];
    let jac = |unknown: u32, known: u32, out: &mut [f64; 1]| unsafe {
        fmi2GetDirectionalDerivative(fmu.c, &unknown, 1, &known, 1, &1.0, out.as_mut_ptr())
    };
    assert_eq!(jac(der_q, alpha, &mut out), Fmi2Status::Ok);
    let (q, a) = (
        names.iter().position(|n| n == "state.q_rps").unwrap(),
        names.iter().position(|n| n == "state.alpha_rad").unwrap(),
    );
    assert_eq!(out[0], lm.a[(q, a)]);
    assert_eq!(jac(der_q, de, &mut out), Fmi2Status::Ok);
    assert_eq!(out[0], lm.b[(q, 1)]);
    // M_alpha of the statically stable F-16 is negative, M_de too (Stevens & Lewis Table 3.9-1's signs).
    assert!(lm.a[(q, a)] < 0.0 && lm.b[(q, 1)] < 0.0);
    // A known that is a parameter is an error; the instance stays usable.
    let xcg = fmu.vr("aircraft.xcg");
    assert_eq!(jac(der_q, xcg, &mut out), Fmi2Status::Error);
    assert!(fmu.last_message().unwrap().text.contains("is not a known"));
    assert_eq!(jac(der_q, de, &mut out), Fmi2Status::Ok);
}

#[test]
fn bad_state_vectors_are_errors_and_change_nothing() {
    let fmu = me_f16();
    let x0 = states(&fmu);
    let mut x = x0.clone();
    x[0] = f64::NAN;
    assert_eq!(set_states(&fmu, &x), Fmi2Status::Error);
    assert!(fmu.last_message().unwrap().text.contains("`state.vt_fps`"));
    assert_eq!(set_states(&fmu, &x0[..12]), Fmi2Status::Error);
    assert!(fmu
        .last_message()
        .unwrap()
        .text
        .contains("nx = 12, but this model has 13"));
    // A state the model cannot be evaluated at (negative airspeed) is refused too.
    let mut x = x0.clone();
    x[0] = -10.0;
    assert_eq!(set_states(&fmu, &x), Fmi2Status::Error);
    assert_eq!(states(&fmu), x0);
    // fmi2DoStep is not a Model Exchange function.
    assert_eq!(
        unsafe { fmi2DoStep(fmu.c, 0.0, 0.01, FMI2_TRUE) },
        Fmi2Status::Error
    );
    assert_eq!(states(&fmu), x0);
}
