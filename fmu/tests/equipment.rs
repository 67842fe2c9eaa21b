//! Issue 7 through the F-16 FMU: servo actuators (`aircraft.actuators`), Dryden turbulence
//! (`turbulence.severity`, `turbulence.seed`), the `surface.*` and `output.an_pilot_g`
//! outputs, and saved states that carry the actuator positions and the gust generator —
//! each equal to the core's `Simulation` bit for bit.

mod common;

use acsim::actuator::f16_actuators;
use acsim::turbulence::{Dryden, Severity};
use acsim::{SimConfig, Simulation, F16};
use acsim_fmu::export::*;
use acsim_fmu::fmi2::ffi::*;
use common::{trimmed_f16, Fmu, INPUTS, SURFACES, TRIMS};

const DT: f64 = 0.01;

fn native(actuators: bool, turbulence: Option<(Severity, u64)>) -> Simulation<F16> {
    let (a, t) = trimmed_f16();
    let span = a.data().constants.span_ft;
    let mut sim = Simulation::new(a, t.state, t.controls, 0.0, SimConfig::default()).unwrap();
    if actuators {
        sim.set_actuators(f16_actuators()).unwrap();
    }
    if let Some((s, seed)) = turbulence {
        sim.set_turbulence(Some(Dryden::new(s, span, seed).unwrap()))
            .unwrap();
    }
    sim
}

fn equipped(severity: i32, seed: i32) -> Fmu {
    let fmu = Fmu::new(acsim_fmu::f16(), false);
    assert_eq!(fmu.set_bool("aircraft.actuators", true), Fmi2Status::Ok);
    assert_eq!(fmu.set_int("turbulence.severity", severity), Fmi2Status::Ok);
    assert_eq!(fmu.set_int("turbulence.seed", seed), Fmi2Status::Ok);
    assert_eq!(fmu.init(), Fmi2Status::Ok);
    fmu
}

/// Elevator and aileron commands: steps large enough to hit the rate limits.
fn command(u0: &[f64; 4], t: f64) -> [f64; 4] {
    let mut u = *u0;
    if t >= 0.2 {
        u[1] += -10.0;
        u[2] += 15.0;
    }
    u
}

#[test]
fn actuators_and_turbulence_equal_the_core_bit_for_bit() {
    let fmu = equipped(2, 7);
    let mut sim = native(true, Some((Severity::Moderate, 7)));
    let u0 = *sim.controls();
    assert_eq!(fmu.get_real(&SURFACES), sim.surfaces().to_vec());
    let names = INPUTS;
    let mut max_rate = [0.0f64; 4];
    for k in 0..200u32 {
        let t = k as f64 * DT;
        let u = command(&u0, t);
        assert_eq!(fmu.set_real(&names, &u), Fmi2Status::Ok);
        sim.set_controls(u).unwrap();
        let before = fmu.get_real(&SURFACES);
        assert_eq!(fmu.step(t, DT), Fmi2Status::Ok);
        sim.step(DT).unwrap();
        assert_eq!(fmu.states(), sim.state().to_vec(), "t = {t}");
        let after = fmu.get_real(&SURFACES);
        assert_eq!(after, sim.surfaces().to_vec(), "t = {t}");
        for i in 0..4 {
            max_rate[i] = max_rate[i].max((after[i] - before[i]).abs() / DT);
        }
    }
    // The commands (inputs) and the positions differ while the servos move; the rate
    // limits (60 and 80 deg/s) are reached and respected.
    assert!((max_rate[1] - 60.0).abs() < 1e-9, "{max_rate:?}");
    assert!((max_rate[2] - 80.0).abs() < 1e-9, "{max_rate:?}");
    let d = sim.derivatives().unwrap();
    assert_eq!(fmu.get_real(&["output.an_pilot_g"]), vec![d.outputs[5]]);
    // The turbulence moves the aircraft: the same flight in calm air differs.
    let calm = equipped(0, 7);
    for k in 0..200u32 {
        let t = k as f64 * DT;
        calm.set_real(&names, &command(&u0, t));
        calm.step(t, DT);
    }
    let (a, b) = (
        calm.get_real(&["state.q_rps"]),
        fmu.get_real(&["state.q_rps"]),
    );
    assert!((a[0] - b[0]).abs() > 1e-6, "{a:?} vs {b:?}");
}

#[test]
fn without_actuators_the_surfaces_are_the_inputs() {
    let fmu = Fmu::new(acsim_fmu::f16(), false);
    fmu.init();
    fmu.set_real(&["input.elevator_deg"], &[-3.0]);
    assert_eq!(fmu.get_real(&["surface.elevator_deg"]), vec![-3.0]);
}

#[test]
fn saved_state_carries_the_servo_positions_and_the_gust_generator() {
    let fmu = equipped(3, 42);
    let u0: [f64; 4] = fmu.get_real(&TRIMS).try_into().unwrap();
    let names = INPUTS;
    let fly = |f: &Fmu, k0: u32, n: u32| -> Vec<Vec<f64>> {
        (k0..k0 + n)
            .map(|k| {
                let t = k as f64 * DT;
                f.set_real(&names, &command(&u0, t));
                assert_eq!(f.step(t, DT), Fmi2Status::Ok);
                let mut v = f.states();
                v.extend(f.get_real(&SURFACES));
                v
            })
            .collect()
    };
    fly(&fmu, 0, 25); // mid-slew: the surfaces lag the commands
    let s = fmu.get_state();
    let bytes = fmu.serialize(s);
    let n = bytes.len();
    let first = fly(&fmu, 25, 100);
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, s) }, Fmi2Status::Ok);
    assert_eq!(fly(&fmu, 25, 100), first);
    // A fresh instance (calm air, no actuators) takes the saved parameters and generator.
    let fresh = Fmu::new(acsim_fmu::f16(), false);
    let (st, p) = fresh.deserialize(&bytes);
    assert_eq!(st, Fmi2Status::Ok);
    assert_eq!(unsafe { fmi2SetFMUstate(fresh.c, p) }, Fmi2Status::Ok);
    assert_eq!(fly(&fresh, 25, 100), first);
    // A version-1 blob (the format before surfaces and gusts) is refused with a message.
    let mut old = bytes.clone();
    old[8..12].copy_from_slice(&1u32.to_le_bytes());
    let crc = acsim_fmu::serialize::crc32(&old[..n - 4]);
    old[n - 4..].copy_from_slice(&crc.to_le_bytes());
    let mut q: Fmi2FmuState = core::ptr::null_mut();
    assert_eq!(
        unsafe { fmi2DeSerializeFMUstate(fresh.c, old.as_ptr() as *const Fmi2Byte, n, &mut q) },
        Fmi2Status::Error
    );
    let msg = fresh.last_message().unwrap().text;
    assert!(
        msg.contains("format version 1, this FMU reads version 2"),
        "{msg}"
    );
    for mut x in [s, p] {
        assert_eq!(unsafe { fmi2FreeFMUstate(fmu.c, &mut x) }, Fmi2Status::Ok);
    }
}

#[test]
fn severity_outside_0_to_3_is_an_error() {
    let fmu = Fmu::new(acsim_fmu::f16(), true);
    assert_eq!(fmu.set_int("turbulence.severity", 4), Fmi2Status::Error);
    assert!(fmu
        .last_message()
        .unwrap()
        .text
        .contains("turbulence.severity"));
}

#[test]
fn round_earth_fmu_starts_at_the_given_place_and_flies_like_the_core() {
    use acsim::round_earth::RoundEarth;
    let fmu = Fmu::new(acsim_fmu::f16_round(), false);
    fmu.set_real(&["initial.lat_deg", "initial.lon_deg"], &[45.0, 10.0]);
    assert_eq!(fmu.set_bool("aircraft.actuators", true), Fmi2Status::Ok);
    assert_eq!(fmu.init(), Fmi2Status::Ok);
    let out = |f: &Fmu| {
        f.get_real(&[
            "output.lat_deg",
            "output.lon_deg",
            "output.alt_ft",
            "output.vt_fps",
            "output.psi_rad",
            "output.v_north_fps",
        ])
    };
    let o = out(&fmu);
    assert!(
        (o[0] - 45.0).abs() < 1e-9 && (o[1] - 10.0).abs() < 1e-9,
        "{o:?}"
    );
    assert!(
        (o[2] - 10_000.0).abs() < 1e-6 && (o[3] - 600.0).abs() < 1e-6,
        "{o:?}"
    );
    assert!(o[4].abs() < 1e-9 && (o[5] - 600.0).abs() < 1.0, "{o:?}");
    // The core: the flat trim placed at the same point, the same actuators.
    let (flat, t) = trimmed_f16();
    let round = RoundEarth::new(flat.with_wind_ned_fps([0.0; 3]).unwrap());
    let x0 = round.state_from_flat(&t.state, 45.0, 10.0, 0.0).unwrap();
    let mut sim = Simulation::new(round, x0, t.controls, 0.0, SimConfig::default())
        .unwrap()
        .with_actuators(f16_actuators())
        .unwrap();
    for k in 0..500u32 {
        assert_eq!(fmu.step(k as f64 * DT, DT), Fmi2Status::Ok);
        sim.step(DT).unwrap();
    }
    assert_eq!(fmu.states(), sim.state().to_vec());
    // 5 s north at 600 ft/s: about 3000 ft, i.e. 0.0082° of latitude; height nearly held
    // (the flat trim is not a round-Earth trim: Coriolis and curvature act).
    let o = out(&fmu);
    assert!((o[0] - 45.0 - 3000.0 / 364_000.0).abs() < 3e-4, "{o:?}");
    assert!((o[2] - 10_000.0).abs() < 20.0, "{o:?}");
}
