//! The FMU through its C functions, called in-process as an importer calls them: results
//! equal the core's `Simulation` bit for bit; the state machine, bad value references, bad
//! values, saved and serialized states, end of flight, threads and the logger behave as
//! FMI 2.0 requires (and `fmu/README.md` describes).

mod common;

use acsim::trim::{trim, TrimOptions, TrimTarget};
use acsim::{Aircraft, SimConfig, Simulation, Transport};
use acsim_fmu::export::*;
use acsim_fmu::fmi2::ffi::*;
use acsim_fmu::fmi2::logger::LOG_CATEGORIES;
use common::{native_f16, Fmu, INPUTS, TRIMS};

const DT: f64 = 0.01;

/// Elevator increment of the doublet at time t (deg).
fn doublet(t: f64) -> f64 {
    if (1.0..1.5).contains(&t) {
        -2.0
    } else if (1.5..2.0).contains(&t) {
        2.0
    } else {
        0.0
    }
}

#[test]
fn trimmed_flight_with_an_input_signal_equals_the_core_bit_for_bit() {
    let fmu = Fmu::new(acsim_fmu::f16(), false);
    assert_eq!(fmu.init(), Fmi2Status::Ok);
    let mut sim = native_f16();
    let u0 = *sim.controls();
    // The trimmed controls are the inputs' values and the trim.* outputs.
    assert_eq!(fmu.get_real(&INPUTS), u0.to_vec());
    assert_eq!(fmu.get_real(&TRIMS), u0.to_vec());
    assert_eq!(fmu.states(), sim.state().to_vec());
    for k in 0..300u32 {
        let t = k as f64 * DT;
        let de = u0[1] + doublet(t);
        assert_eq!(fmu.set_real(&["input.elevator_deg"], &[de]), Fmi2Status::Ok);
        let mut u = u0;
        u[1] = de;
        sim.set_controls(u).unwrap();
        assert_eq!(fmu.step(t, DT), Fmi2Status::Ok);
        sim.step(DT).unwrap();
        assert_eq!(fmu.states(), sim.state().to_vec(), "t = {t}");
    }
    let d = sim.derivatives().unwrap();
    assert_eq!(
        fmu.get_real(&[
            "output.an_g",
            "output.alat_g",
            "output.mach",
            "output.qbar_psf",
            "output.thrust_lbf",
            "output.an_pilot_g"
        ]),
        d.outputs.to_vec()
    );
    assert_eq!(
        fmu.get_real(&["deg.alpha_deg"])[0],
        sim.state()[1].to_degrees()
    );
    // The doublet really moved the aircraft.
    assert!((sim.state()[7]).abs() > 1e-3, "q = {}", sim.state()[7]);
    // Output derivatives are the state derivative.
    let vr: Vec<u32> = fmu.state_names().iter().map(|n| fmu.vr(n)).collect();
    let order = vec![1; vr.len()];
    let mut dx = vec![0.0; vr.len()];
    let s = unsafe {
        fmi2GetRealOutputDerivatives(
            fmu.c,
            vr.as_ptr(),
            vr.len(),
            order.as_ptr(),
            dx.as_mut_ptr(),
        )
    };
    assert_eq!(s, Fmi2Status::Ok);
    assert_eq!(dx, d.state_dot.to_vec());
}

#[test]
fn ulp_jitter_in_the_step_is_absorbed_and_time_stays_on_the_grid() {
    let fmu = Fmu::new(acsim_fmu::f16(), false);
    fmu.init();
    let mut sim = native_f16();
    let mut t = 0.0;
    for k in 1..=200u32 {
        // A master that accumulates time and jitters h by a few ulps.
        let next = k as f64 * DT;
        let h = next - t;
        assert_eq!(fmu.step(t, h), Fmi2Status::Ok, "{:?}", fmu.last_message());
        sim.step(DT).unwrap();
        t += h;
    }
    assert_eq!(fmu.states(), sim.state().to_vec());
    let mut lst = 0.0;
    unsafe { fmi2GetRealStatus(fmu.c, FMI2_LAST_SUCCESSFUL_TIME, &mut lst) };
    assert_eq!(lst, sim.time_s());
    // A variable step size is fine.
    assert_eq!(fmu.step(sim.time_s(), 0.025), Fmi2Status::Ok);
}

#[test]
fn wrong_call_order_is_an_error_with_a_message() {
    let fmu = Fmu::new(acsim_fmu::f16(), false);
    assert_eq!(fmu.step(0.0, DT), Fmi2Status::Error);
    let m = fmu.last_message().unwrap();
    assert_eq!(m.status, Fmi2Status::Error);
    assert_eq!(m.category, "logStatusError");
    assert_eq!(m.format, "%s");
    assert_eq!(m.text, "fmi2DoStep: illegal call sequence: not allowed in state Instantiated (allowed in: StepComplete)");
    let (s, _) = fmu.get_real_vr(&[fmu.vr("state.vt_fps")]);
    assert_eq!(s, Fmi2Status::Error);
    assert_eq!(
        unsafe { fmi2ExitInitializationMode(fmu.c) },
        Fmi2Status::Error
    );
    assert_eq!(unsafe { fmi2Terminate(fmu.c) }, Fmi2Status::Error);
    assert_eq!(fmu.init(), Fmi2Status::Ok);
    assert_eq!(
        unsafe { fmi2EnterInitializationMode(fmu.c) },
        Fmi2Status::Error
    );
    // Parameters are fixed after initialization; outputs are never settable.
    assert_eq!(fmu.set_real(&["aircraft.xcg"], &[0.35]), Fmi2Status::Error);
    assert!(fmu.last_message().unwrap().text.contains("fixed parameter"));
    assert_eq!(fmu.set_real(&["state.vt_fps"], &[1.0]), Fmi2Status::Error);
    assert_eq!(unsafe { fmi2CancelStep(fmu.c) }, Fmi2Status::Error);
    assert_eq!(fmu.step(0.0, DT), Fmi2Status::Ok);
    assert_eq!(unsafe { fmi2Terminate(fmu.c) }, Fmi2Status::Ok);
    assert_eq!(fmu.step(DT, DT), Fmi2Status::Error);
    // Reset goes back to Instantiated, with the start values.
    assert_eq!(unsafe { fmi2Reset(fmu.c) }, Fmi2Status::Ok);
    assert_eq!(fmu.init(), Fmi2Status::Ok);
    assert_eq!(fmu.states(), native_f16().state().to_vec());
}

#[test]
fn wrong_value_references_and_types_are_errors() {
    let fmu = Fmu::new(acsim_fmu::f16(), false);
    fmu.init();
    let n = fmu.model.variables.len() as u32;
    let (s, _) = fmu.get_real_vr(&[0, n]);
    assert_eq!(s, Fmi2Status::Error);
    assert_eq!(
        fmu.last_message().unwrap().text,
        format!(
            "fmi2GetReal: unknown value reference {n} (this FMU has value references 0..={})",
            n - 1
        )
    );
    let vr = fmu.vr("aircraft.xcg");
    let mut i = 0;
    assert_eq!(
        unsafe { fmi2GetInteger(fmu.c, &vr, 1, &mut i) },
        Fmi2Status::Error
    );
    assert!(fmu
        .last_message()
        .unwrap()
        .text
        .contains("`aircraft.xcg`, a Real, not a Integer"));
    assert_eq!(
        unsafe { fmi2GetReal(fmu.c, core::ptr::null(), 1, &mut 0.0) },
        Fmi2Status::Error
    );
    assert_eq!(
        fmu.last_message().unwrap().text,
        "fmi2GetReal: argument `vr` is NULL"
    );
    assert_eq!(
        unsafe { fmi2GetReal(core::ptr::null_mut(), &vr, 1, &mut 0.0) },
        Fmi2Status::Error
    );
    // A failing SetReal changes nothing, not even its valid elements.
    let before = fmu.get_real(&["input.aileron_deg"]);
    let vrs = [fmu.vr("input.aileron_deg"), n + 5];
    assert_eq!(
        unsafe { fmi2SetReal(fmu.c, vrs.as_ptr(), 2, [3.0, 1.0].as_ptr()) },
        Fmi2Status::Error
    );
    assert_eq!(fmu.get_real(&["input.aileron_deg"]), before);
}

#[test]
fn nan_and_inf_inputs_are_rejected_and_the_old_value_kept() {
    let fmu = Fmu::new(acsim_fmu::f16(), false);
    fmu.init();
    let old = fmu.get_real(&["input.elevator_deg"])[0];
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert_eq!(
            fmu.set_real(&["input.elevator_deg"], &[bad]),
            Fmi2Status::Error
        );
        let m = fmu.last_message().unwrap();
        assert!(
            m.text.contains("is not finite; the old value is kept"),
            "{}",
            m.text
        );
        assert_eq!(fmu.get_real(&["input.elevator_deg"])[0], old);
    }
    // Parameters outside their declared range too.
    let fresh = Fmu::new(acsim_fmu::f16(), false);
    assert_eq!(fresh.set_real(&["aircraft.xcg"], &[1.5]), Fmi2Status::Error);
    assert_eq!(
        fresh.set_real(&["solver.internal_step_s"], &[0.0]),
        Fmi2Status::Error
    );
    assert_eq!(fresh.set_int("solver.integrator", 7), Fmi2Status::Error);
    // The instance flies on.
    assert_eq!(fmu.step(0.0, DT), Fmi2Status::Ok);
    let mut sim = native_f16();
    sim.step(DT).unwrap();
    assert_eq!(fmu.states(), sim.state().to_vec());
}

#[test]
fn bad_communication_points_and_steps_are_errors_and_change_nothing() {
    let fmu = Fmu::new(acsim_fmu::f16(), false);
    fmu.init();
    assert_eq!(fmu.step(0.0, DT), Fmi2Status::Ok);
    let x = fmu.states();
    assert_eq!(fmu.step(0.5, DT), Fmi2Status::Error);
    assert_eq!(
        fmu.last_message().unwrap().text,
        "fmi2DoStep: currentCommunicationPoint = 0.5 s, but the FMU is at t = 0.01 s"
    );
    for h in [-DT, 0.0, f64::NAN] {
        assert_eq!(fmu.step(DT, h), Fmi2Status::Error);
    }
    assert_eq!(fmu.states(), x);
    assert_eq!(fmu.step(DT, DT), Fmi2Status::Ok);
}

struct SavedPtr(Fmi2FmuState);

fn get_state(fmu: &Fmu) -> SavedPtr {
    SavedPtr(fmu.get_state())
}

fn serialize(fmu: &Fmu, s: &SavedPtr) -> Vec<u8> {
    fmu.serialize(s.0)
}

fn deserialize(fmu: &Fmu, b: &[u8]) -> (Fmi2Status, SavedPtr) {
    let (st, s) = fmu.deserialize(b);
    (st, SavedPtr(s))
}

fn fly(fmu: &Fmu, t0: f64, n: u32) -> Vec<Vec<f64>> {
    (0..n)
        .map(|k| {
            let t = t0 + k as f64 * DT;
            let de = fmu.get_real(&["trim.elevator_deg"])[0] + doublet(t);
            fmu.set_real(&["input.elevator_deg"], &[de]);
            assert_eq!(fmu.step(t, DT), Fmi2Status::Ok);
            fmu.states()
        })
        .collect()
}

#[test]
fn saved_and_serialized_states_replay_bit_identically_also_in_a_fresh_instance() {
    let fmu = Fmu::new(acsim_fmu::f16(), false);
    fmu.init();
    fly(&fmu, 0.0, 90);
    let t_save = 90.0 * DT;
    let saved = get_state(&fmu);
    let bytes = serialize(&fmu, &saved);
    let first = fly(&fmu, t_save, 120);
    // Same instance, in-memory state.
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, saved.0) }, Fmi2Status::Ok);
    assert_eq!(fly(&fmu, t_save, 120), first);
    // A fresh instance with other parameters, from bytes: it takes the saved ones.
    let other = Fmu::new(acsim_fmu::f16(), false);
    other.set_real(&["aircraft.xcg"], &[0.35]);
    other.init();
    let (s, restored) = deserialize(&other, &bytes);
    assert_eq!(s, Fmi2Status::Ok);
    assert_eq!(
        unsafe { fmi2SetFMUstate(other.c, restored.0) },
        Fmi2Status::Ok
    );
    assert_eq!(other.get_real(&["aircraft.xcg"]), vec![0.3]);
    assert_eq!(fly(&other, t_save, 120), first);
    // An instance that was never initialized continues from the bytes too.
    let fresh = Fmu::new(acsim_fmu::f16(), false);
    let (s, p) = deserialize(&fresh, &bytes);
    assert_eq!(s, Fmi2Status::Ok);
    assert_eq!(unsafe { fmi2SetFMUstate(fresh.c, p.0) }, Fmi2Status::Ok);
    assert_eq!(fly(&fresh, t_save, 120), first);
    let mut q = p.0;
    assert_eq!(unsafe { fmi2FreeFMUstate(fresh.c, &mut q) }, Fmi2Status::Ok);
    // Re-serializing gives the same bytes (the format is canonical).
    let again = get_state(&other);
    assert_eq!(
        unsafe { fmi2SetFMUstate(other.c, restored.0) },
        Fmi2Status::Ok
    );
    let again2 = get_state(&other);
    assert_eq!(serialize(&other, &again2), bytes);
    for p in [saved, restored, again, again2] {
        let mut q = p.0;
        assert_eq!(unsafe { fmi2FreeFMUstate(fmu.c, &mut q) }, Fmi2Status::Ok);
        assert!(q.is_null());
    }
}

#[test]
fn garbage_serialized_bytes_are_errors() {
    let fmu = Fmu::new(acsim_fmu::f16(), false);
    fmu.init();
    let saved = get_state(&fmu);
    let bytes = serialize(&fmu, &saved);
    let mut flipped = bytes.clone();
    flipped[bytes.len() / 2] ^= 1;
    let cases: [(&[u8], &str); 4] = [
        (b"", "truncated"),
        (b"hello world, this is not a state", "bad magic"),
        (&bytes[..bytes.len() - 1], "payload length"),
        (&flipped, "CRC-32"),
    ];
    for (b, want) in cases {
        let (s, p) = deserialize(&fmu, b);
        assert_eq!(s, Fmi2Status::Error, "{want}");
        assert!(p.0.is_null());
        let m = fmu.last_message().unwrap().text;
        assert!(m.contains(want), "{m}");
    }
    // A transport state is not an F-16 state.
    let tr = Fmu::new(acsim_fmu::transport(), false);
    tr.init();
    let ts = get_state(&tr);
    let (s, _) = deserialize(&fmu, &serialize(&tr, &ts));
    assert_eq!(s, Fmi2Status::Error);
    assert!(fmu
        .last_message()
        .unwrap()
        .text
        .contains("belongs to the model with GUID"));
    assert_eq!(
        unsafe { fmi2SetFMUstate(fmu.c, core::ptr::null_mut()) },
        Fmi2Status::Error
    );
}

fn end_of_flight(fmu: &Fmu) -> (u32, f64) {
    let mut k = 0u32;
    loop {
        let s = fmu.step(k as f64 * DT, DT);
        if s != Fmi2Status::Ok {
            assert_eq!(s, Fmi2Status::Discard, "{:?}", fmu.last_message());
            break;
        }
        k += 1;
        assert!(k < 10_000, "no end of flight");
    }
    let (mut term, mut lst) = (0, 0.0);
    assert_eq!(
        unsafe { fmi2GetBooleanStatus(fmu.c, FMI2_TERMINATED, &mut term) },
        Fmi2Status::Ok
    );
    assert_eq!(
        unsafe { fmi2GetRealStatus(fmu.c, FMI2_LAST_SUCCESSFUL_TIME, &mut lst) },
        Fmi2Status::Ok
    );
    assert_eq!(term, FMI2_TRUE);
    (k, lst)
}

#[test]
fn ground_contact_ends_the_flight_with_discard_terminated_and_last_successful_time() {
    let fmu = Fmu::new(acsim_fmu::f16(), true);
    fmu.set_real(&["initial.alt_ft", "solver.ground_alt_ft"], &[300.0, 0.0]);
    fmu.init();
    // Nose down (positive elevator pitches down).
    fmu.set_real(&["input.elevator_deg"], &[10.0]);
    let (k, lst) = end_of_flight(&fmu);
    assert_eq!(lst, (k + 1) as f64 * DT);
    assert!(fmu.get_real(&["state.alt_ft"])[0] < 0.0);
    let m = fmu.take_messages();
    let discard = m
        .iter()
        .find(|m| m.status == Fmi2Status::Discard)
        .expect("a discard message");
    assert_eq!(discard.category, "logStatusDiscard");
    assert!(discard.text.contains("ground contact"), "{}", discard.text);
    // The flight is over: no more steps, but outputs and Terminate work.
    assert_eq!(fmu.step(lst, DT), Fmi2Status::Error);
    assert_eq!(fmu.get_real(&["state.vt_fps"]).len(), 1);
    assert_eq!(unsafe { fmi2Terminate(fmu.c) }, Fmi2Status::Ok);
}

#[test]
fn leaving_the_envelope_ends_the_flight_only_when_asked() {
    for stop in [false, true] {
        let fmu = Fmu::new(acsim_fmu::f16(), false);
        fmu.set_bool("solver.stop_on_envelope_exit", stop);
        fmu.init();
        fmu.set_real(&["input.rudder_deg"], &[35.0]);
        assert_eq!(
            fmu.step(0.0, DT),
            if stop {
                Fmi2Status::Discard
            } else {
                Fmi2Status::Ok
            }
        );
    }
}

#[test]
fn trim_failure_bad_guid_and_fmu_types_are_reported() {
    let fmu = Fmu::new(acsim_fmu::f16(), false);
    fmu.set_real(&["initial.vt_fps"], &[80.0]);
    assert_eq!(fmu.init(), Fmi2Status::Error);
    assert!(fmu
        .last_message()
        .unwrap()
        .text
        .contains("trim at the initial condition failed"));
    assert!(Fmu::with_guid(
        acsim_fmu::f16(),
        "{00000000-0000-0000-0000-000000000000}",
        false
    )
    .is_none());
    // Model Exchange: the aircraft offer it, the autopilot does not; other types are refused.
    let f16 = acsim_fmu::f16();
    let ap = acsim_fmu::autopilot_model();
    assert!(Fmu::of_type(f16, &f16.guid, FMI2_MODEL_EXCHANGE, false).is_some());
    assert!(Fmu::of_type(ap, &ap.guid, FMI2_MODEL_EXCHANGE, false).is_none());
    assert!(Fmu::of_type(f16, &f16.guid, 7, false).is_none());
}

#[test]
fn untrimmed_start_uses_the_initial_parameters_and_input_starts() {
    let fmu = Fmu::new(acsim_fmu::f16(), false);
    fmu.set_bool("initial.trim_at_start", false);
    fmu.set_real(
        &["initial.alpha_rad", "initial.power_pct", "input.throttle"],
        &[0.05, 20.0, 0.3],
    );
    assert_eq!(fmu.init(), Fmi2Status::Ok);
    let x = fmu.states();
    assert_eq!(
        (x[0], x[1], x[4], x[11], x[12]),
        (600.0, 0.05, 0.05, 10_000.0, 20.0)
    );
    assert_eq!(
        fmu.get_real(&["trim.throttle", "input.throttle"]),
        vec![0.3, 0.3]
    );
}

#[test]
fn inputs_set_before_initialization_override_the_trim() {
    let fmu = Fmu::new(acsim_fmu::f16(), false);
    fmu.set_real(&["input.aileron_deg"], &[1.5]);
    fmu.init();
    let trimmed = native_f16();
    assert_eq!(
        fmu.get_real(&["input.aileron_deg", "trim.aileron_deg"]),
        vec![1.5, trimmed.controls()[2]]
    );
    assert_eq!(
        fmu.get_real(&["input.elevator_deg"]),
        vec![trimmed.controls()[1]]
    );
}

#[test]
fn declared_feedthrough_matches_the_model() {
    // An output may change with an input without a step only if it declares the dependency.
    for model in [
        acsim_fmu::f16(),
        acsim_fmu::transport(),
        acsim_fmu::f16_round(),
    ] {
        let fmu = Fmu::new(model, false);
        fmu.init();
        let outputs: Vec<_> = model
            .variables
            .iter()
            .filter(|v| v.causality == acsim_fmu::variables::Causality::Output)
            .collect();
        let vr: Vec<u32> = outputs.iter().map(|v| v.vr).collect();
        let base = fmu.get_real_vr(&vr).1;
        for info in model.controls {
            let name = format!("input.{}", info.name);
            let c = model.named(&name).expect("an input per control").vr;
            let u = fmu.get_real(&[&name])[0];
            fmu.set_real(&[&name], &[u + 0.1]);
            let moved = fmu.get_real_vr(&vr).1;
            fmu.set_real(&[&name], &[u]);
            for ((v, a), b) in outputs.iter().zip(&base).zip(&moved) {
                assert_eq!(a != b, v.depends_on.contains(&c), "{} vs {name}", v.name);
            }
        }
    }
}

#[test]
fn four_instances_on_four_threads_equal_serial_runs() {
    let run = |xcg: f64| {
        let fmu = Fmu::new(acsim_fmu::f16(), false);
        fmu.set_real(&["aircraft.xcg"], &[xcg]);
        fmu.init();
        fly(&fmu, 0.0, 150)
    };
    let xcgs = [0.25, 0.3, 0.35, 0.3];
    let serial: Vec<_> = xcgs.iter().map(|x| run(*x)).collect();
    let threads: Vec<_> = xcgs
        .iter()
        .map(|x| {
            let x = *x;
            std::thread::spawn(move || run(x))
        })
        .collect();
    let parallel: Vec<_> = threads.into_iter().map(|h| h.join().unwrap()).collect();
    assert_eq!(parallel, serial);
    assert_ne!(serial[0], serial[1]);
}

#[test]
fn the_logger_gets_percent_signs_verbatim_and_only_declared_categories() {
    let fmu = Fmu::new(acsim_fmu::f16(), true);
    let cats = [c"%s%s%n%d".as_ptr()];
    assert_eq!(
        unsafe { fmi2SetDebugLogging(fmu.c, FMI2_TRUE, 1, cats.as_ptr()) },
        Fmi2Status::Error
    );
    let m = fmu.last_message().unwrap();
    assert_eq!(m.format, "%s");
    assert!(
        m.text.contains("unknown log category `%s%s%n%d`"),
        "{}",
        m.text
    );
    let ok = [c"logEvents".as_ptr()];
    assert_eq!(
        unsafe { fmi2SetDebugLogging(fmu.c, FMI2_TRUE, 1, ok.as_ptr()) },
        Fmi2Status::Ok
    );
    fmu.init();
    fmu.set_real(&["input.rudder_deg"], &[35.0]);
    fmu.step(0.0, DT);
    let all = fmu.take_messages();
    assert!(
        all.iter().any(|m| m.status == Fmi2Status::Ok
            && m.category == "logEvents"
            && m.text.contains("left the data envelope: rudder_deg")),
        "{all:?}"
    );
    let declared: Vec<&str> = LOG_CATEGORIES.iter().map(|c| c.0).collect();
    for m in &all {
        assert!(declared.contains(&m.category.as_str()), "{m:?}");
        assert_eq!(m.instance, "inst");
        assert_eq!(m.format, "%s");
    }
    // Debug logging off: events are dropped, errors still reported.
    assert_eq!(
        unsafe { fmi2SetDebugLogging(fmu.c, FMI2_FALSE, 0, core::ptr::null()) },
        Fmi2Status::Ok
    );
    fmu.set_real(&["input.rudder_deg"], &[0.0]);
    fmu.step(DT, DT);
    assert!(fmu.take_messages().is_empty());
    fmu.step(5.0, DT);
    assert_eq!(fmu.take_messages().len(), 1);
}

#[test]
fn the_transport_fmu_equals_the_core() {
    let fmu = Fmu::new(acsim_fmu::transport(), false);
    assert_eq!(fmu.init(), Fmi2Status::Ok);
    let a = Transport::new();
    let t = trim(&a, &TrimTarget::level(500.0, 0.0), &TrimOptions::default()).unwrap();
    let mut sim = Simulation::new(a, t.state, t.controls, 0.0, SimConfig::default()).unwrap();
    for k in 0..200u32 {
        let de = t.controls[1] + doublet(k as f64 * DT);
        fmu.set_real(&["input.elevator_deg"], &[de]);
        sim.set_controls([t.controls[0], de]).unwrap();
        assert_eq!(fmu.step(k as f64 * DT, DT), Fmi2Status::Ok);
        sim.step(DT).unwrap();
    }
    assert_eq!(fmu.states(), sim.state().to_vec());
    assert_eq!(sim.aircraft().name(), "transport");
}

#[test]
fn version_platform_and_status_queries() {
    let v = unsafe { std::ffi::CStr::from_ptr(fmi2GetVersion()) };
    assert_eq!(v.to_str().unwrap(), "2.0");
    let p = unsafe { std::ffi::CStr::from_ptr(fmi2GetTypesPlatform()) };
    assert_eq!(p.to_str().unwrap(), "default");
    let fmu = Fmu::new(acsim_fmu::f16(), false);
    fmu.init();
    let mut st = Fmi2Status::Fatal;
    assert_eq!(
        unsafe { fmi2GetStatus(fmu.c, FMI2_DO_STEP_STATUS, &mut st) },
        Fmi2Status::Ok
    );
    assert_eq!(st, Fmi2Status::Ok);
    let mut x = 0.0;
    assert_eq!(
        unsafe { fmi2GetRealStatus(fmu.c, FMI2_PENDING_STATUS, &mut x) },
        Fmi2Status::Error
    );
    // Directional derivatives: nothing asked is fine; NULL arrays of non-zero length are an
    // error.
    let dd = |n: usize| unsafe {
        fmi2GetDirectionalDerivative(
            fmu.c,
            core::ptr::null(),
            n,
            core::ptr::null(),
            n,
            core::ptr::null(),
            core::ptr::null_mut(),
        )
    };
    assert_eq!(dd(0), Fmi2Status::Ok);
    assert_eq!(dd(1), Fmi2Status::Error);
    assert!(fmu.last_message().unwrap().text.contains("is NULL"));
}
