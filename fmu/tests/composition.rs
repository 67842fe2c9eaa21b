//! `F16.fmu` (with actuators) and `Autopilot.fmu` composed in-process the way fmpy's
//! container FMU composes them (a Jacobi master: at each communication point every
//! connection is copied, then every instance steps), compared with the core's closed-loop
//! reference `acsim::autopilot::closed_loop`: equal bit for bit. The autopilot FMU on its
//! own: outputs, errors, saved states.

mod common;

use acsim::autopilot::closed_loop::{ClosedLoop, CommandSchedule, Commands};
use acsim::autopilot::{Autopilot, AutopilotInputs, AutopilotState};
use acsim::Aircraft;
use acsim_fmu::export::*;
use acsim_fmu::fmi2::ffi::*;
use common::{trimmed_f16, Fmu, COMMANDS, SURFACES};

const DT: f64 = 0.02;

use acsim_fmu::models::system::{reference_loop, SystemParams, CONNECTIONS};

fn update_connections(f16: &Fmu, ap: &Fmu, reversed: bool) {
    let mut order: Vec<_> = CONNECTIONS.to_vec();
    if reversed {
        order.reverse();
    }
    for (src, dst) in order {
        let (from, to) = if src.starts_with("command.") {
            (ap, f16)
        } else {
            (f16, ap)
        };
        let v = from.get_real(&[src]);
        assert_eq!(to.set_real(&[dst], &v), Fmi2Status::Ok, "{dst}");
    }
}

fn schedule() -> CommandSchedule {
    let hold = Commands {
        alt_cmd_ft: 10_000.0,
        heading_cmd_deg: 0.0,
        vt_cmd_fps: 600.0,
    };
    let climb = Commands {
        alt_cmd_ft: 12_000.0,
        ..hold
    };
    let turn = Commands {
        heading_cmd_deg: 90.0,
        ..climb
    };
    let fast = Commands {
        vt_cmd_fps: 700.0,
        ..turn
    };
    CommandSchedule {
        initial: hold,
        changes: vec![(2.01, climb), (10.01, turn), (20.01, fast)],
    }
}

fn reference() -> ClosedLoop {
    reference_loop(&SystemParams::default()).unwrap()
}

fn compose(duration_s: f64, reversed: bool) -> Vec<(Vec<f64>, Vec<f64>)> {
    let f16 = Fmu::new(acsim_fmu::f16(), false);
    let ap = Fmu::new(acsim_fmu::autopilot_model(), false);
    assert_eq!(f16.set_bool("aircraft.actuators", true), Fmi2Status::Ok);
    unsafe {
        for f in [&f16, &ap] {
            assert_eq!(
                fmi2SetupExperiment(f.c, FMI2_FALSE, 0.0, 0.0, FMI2_FALSE, 0.0),
                Fmi2Status::Ok
            );
            assert_eq!(fmi2EnterInitializationMode(f.c), Fmi2Status::Ok);
        }
        update_connections(&f16, &ap, reversed);
        for f in [&f16, &ap] {
            assert_eq!(fmi2ExitInitializationMode(f.c), Fmi2Status::Ok);
        }
    }
    let sched = schedule();
    let n = (duration_s / DT).round() as usize;
    let mut out = Vec::new();
    let mut t = 0.0;
    for k in 0..=n {
        let c = sched.at(k as f64 * DT);
        ap.set_real(
            &["alt_cmd_ft", "heading_cmd_deg", "vt_cmd_fps"],
            &[c.alt_cmd_ft, c.heading_cmd_deg, c.vt_cmd_fps],
        );
        let mut x = f16.states();
        x.extend(f16.get_real(&SURFACES));
        let y = ap.get_real(&COMMANDS);
        out.push((x, y));
        if k == n {
            break;
        }
        // The container accumulates its time (t += h); the FMUs accept it within 1e-9.
        assert_eq!(f16.step(t, DT), Fmi2Status::Ok);
        assert_eq!(ap.step(t, DT), Fmi2Status::Ok);
        t += DT;
        update_connections(&f16, &ap, reversed);
    }
    out
}

#[test]
fn jacobi_composition_equals_the_core_closed_loop_bit_for_bit_in_any_connection_order() {
    let run = reference().fly(&schedule(), 30.0).unwrap();
    let fmus = compose(30.0, false);
    assert_eq!(run.len(), fmus.len());
    for (k, (s, (x, y))) in run.iter().zip(&fmus).enumerate() {
        let mut want = s.state.to_vec();
        want.extend(s.surfaces);
        assert_eq!(x, &want, "sample {k}");
        // The autopilot's output at t_k is what the aircraft flies over [t_k, t_k+1).
        assert_eq!(y, &s.controls.to_vec(), "sample {k}");
    }
    // No output feeds through, so the order of the connections does not matter.
    assert_eq!(compose(30.0, true), fmus);
    // And the loop did fly the commands: climbing, turning right.
    let last = run.last().unwrap();
    assert!(
        last.state[11] > 11_000.0 && last.state[5] > 0.4,
        "{:?}",
        last.state
    );
}

#[test]
fn unconnected_autopilot_outputs_the_trim_and_steps_like_the_core() {
    let ap = Fmu::new(acsim_fmu::autopilot_model(), false);
    assert_eq!(ap.init(), Fmi2Status::Ok);
    let (f16, tp) = trimmed_f16();
    let y = ap.get_real(&COMMANDS);
    assert_eq!(y, tp.controls.to_vec());
    assert_eq!(ap.get_real(&["measured.alpha_rad"]), vec![tp.state[1]]);
    // A step samples the inputs; the outputs are the core's step from them.
    ap.set_real(&["measured.q_rps", "alt_cmd_ft"], &[0.01, 10_500.0]);
    assert_eq!(ap.step(0.0, DT), Fmi2Status::Ok);
    let core = Autopilot::for_trim(&tp, DT).unwrap();
    let an = f16.derivatives(&tp.state, &tp.controls).unwrap().outputs[0];
    let mut u = AutopilotInputs::from_f16_state(&tp.state, an, 10_500.0, 0.0, 600.0);
    u.q_rps = 0.01;
    let (o, s) = core.step(&AutopilotState::default(), &u).unwrap();
    assert_eq!(
        ap.get_real(&["command.elevator_deg", "command.throttle"]),
        vec![o.elevator_deg, o.throttle]
    );
    assert_eq!(
        ap.get_real(&[
            "controller.alt_integral_fps",
            "controller.q_integral_deg",
            "controller.vt_integral",
            "controller.washout_dps"
        ]),
        s.to_array().to_vec()
    );
}

#[test]
fn autopilot_errors_are_typed_and_change_nothing() {
    let ap = Fmu::new(acsim_fmu::autopilot_model(), true);
    // Wrong call order.
    assert_eq!(ap.step(0.0, DT), Fmi2Status::Error);
    assert!(ap.last_message().unwrap().text.contains("fmi2DoStep"));
    assert_eq!(ap.init(), Fmi2Status::Ok);
    let before = ap.get_real(&["measured.vt_fps"]);
    assert_eq!(
        ap.set_real(&["measured.vt_fps"], &[f64::NAN]),
        Fmi2Status::Error
    );
    assert!(ap.last_message().unwrap().text.contains("not finite"));
    assert_eq!(ap.get_real(&["measured.vt_fps"]), before);
    // Not a whole number of samples.
    assert_eq!(ap.step(0.0, 0.015), Fmi2Status::Error);
    assert!(ap
        .last_message()
        .unwrap()
        .text
        .contains("not a whole number of controller samples"));
    // Fixed parameters after initialization.
    assert_eq!(ap.set_real(&["gain.kp_q_s"], &[1.0]), Fmi2Status::Error);
    // A non-positive airspeed is the controller's typed error; the state is unchanged.
    ap.set_real(&["measured.vt_fps"], &[0.0]);
    assert_eq!(ap.step(0.0, DT), Fmi2Status::Error);
    assert!(ap.last_message().unwrap().text.contains("autopilot"));
    ap.set_real(&["measured.vt_fps"], &before);
    assert_eq!(ap.step(0.0, DT), Fmi2Status::Ok);
    // Two samples in one step.
    assert_eq!(ap.step(DT, 2.0 * DT), Fmi2Status::Ok);
}

#[test]
fn autopilot_saved_state_replays() {
    let ap = Fmu::new(acsim_fmu::autopilot_model(), false);
    ap.init();
    ap.set_real(&["alt_cmd_ft"], &[11_000.0]);
    for k in 0..10 {
        ap.step(k as f64 * DT, DT);
    }
    let s = ap.get_state();
    let run = |f: &Fmu| -> Vec<f64> {
        (10..20)
            .flat_map(|k| {
                f.step(k as f64 * DT, DT);
                f.get_real(&["command.elevator_deg", "controller.alt_integral_fps"])
            })
            .collect()
    };
    let first = run(&ap);
    assert_eq!(unsafe { fmi2SetFMUstate(ap.c, s) }, Fmi2Status::Ok);
    assert_eq!(run(&ap), first);
    let b = ap.serialize(s);
    let fresh = Fmu::new(acsim_fmu::autopilot_model(), false);
    let (st, p) = fresh.deserialize(&b);
    assert_eq!(st, Fmi2Status::Ok);
    assert_eq!(unsafe { fmi2SetFMUstate(fresh.c, p) }, Fmi2Status::Ok);
    assert_eq!(run(&fresh), first);
    for mut x in [s, p] {
        unsafe { fmi2FreeFMUstate(ap.c, &mut x) };
    }
}
