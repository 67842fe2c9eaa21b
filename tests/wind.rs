//! Steady wind (DESIGN §4.3): the air mass moves, so a steady wind changes the ground track
//! by exactly wind × time and leaves the trimmed airspeed and attitude alone.

use acsim::rigid_body::idx;
use acsim::{trim, DataError, SimConfig, Simulation, Transport, TrimOptions, TrimTarget, F16};

mod common;
use common::level_trim;

fn fly(f16: F16, seconds: usize) -> [f64; 13] {
    let base = F16::new().with_xcg(0.3).unwrap();
    let p = level_trim(&base, 600.0, 10_000.0);
    let mut sim = Simulation::new(f16, p.state, p.controls, 0.0, SimConfig::default()).unwrap();
    for _ in 0..seconds * 100 {
        sim.step(0.01).unwrap();
    }
    *sim.state()
}

#[test]
fn steady_wind_shifts_the_ground_track_not_the_airspeed() {
    let calm = fly(F16::new().with_xcg(0.3).unwrap(), 10);
    let wind = [40.0, -25.0, 0.0];
    let windy = fly(
        F16::new()
            .with_xcg(0.3)
            .unwrap()
            .with_wind_ned_fps(wind)
            .unwrap(),
        10,
    );
    // Air-relative motion is identical: airspeed, incidence, attitude, rates, power, height.
    for i in [
        idx::VT,
        idx::ALPHA,
        idx::BETA,
        idx::PHI,
        idx::THETA,
        idx::PSI,
        idx::P,
        idx::Q,
        idx::R,
        idx::ALT,
        12,
    ] {
        assert_eq!(calm[i], windy[i], "state {i}");
    }
    // Ground track: displaced by wind × 10 s.
    assert!((windy[idx::NORTH] - calm[idx::NORTH] - 400.0).abs() < 1e-8);
    assert!((windy[idx::EAST] - calm[idx::EAST] + 250.0).abs() < 1e-8);
}

#[test]
fn a_downdraft_lowers_the_flight_by_its_speed_times_time() {
    let calm = fly(F16::new().with_xcg(0.3).unwrap(), 10);
    let sink = fly(
        F16::new()
            .with_xcg(0.3)
            .unwrap()
            .with_wind_ned_fps([0.0, 0.0, 5.0])
            .unwrap(),
        10,
    );
    // 5 ft/s × 10 s = 50 ft lower; the denser air down there changes the airspeed and climb
    // rate slightly: +0.15 % density gives a little extra lift and the aircraft starts a slow
    // climb back (0.6 ft of the 50 ft in these 10 s).
    let drop = calm[idx::ALT] - sink[idx::ALT];
    assert!(drop < 50.0 && drop > 49.0, "dropped {drop} ft");
    assert!((sink[idx::VT] - calm[idx::VT]).abs() < 0.1);
}

#[test]
fn wind_does_not_change_the_trim_and_is_validated() {
    let o = TrimOptions::default();
    let t = TrimTarget::level(502.0, 0.0);
    let calm = trim(&F16::new(), &t, &o).unwrap();
    let windy = trim(
        &F16::new().with_wind_ned_fps([30.0, 30.0, 0.0]).unwrap(),
        &t,
        &o,
    )
    .unwrap();
    assert_eq!(calm.controls, windy.controls);
    assert!(matches!(
        F16::new().with_wind_ned_fps([0.0, f64::NAN, 0.0]),
        Err(DataError::InvalidInput { ref name, .. }) if name == "wind_east_fps"
    ));
    // The transport: the north component adds to the range rate.
    let tr = Transport::new()
        .with_wind_ned_fps([20.0, 0.0, 0.0])
        .unwrap();
    let p = trim(&Transport::new(), &TrimTarget::level(500.0, 0.0), &o).unwrap();
    let mut sim = Simulation::new(tr, p.state, p.controls, 0.0, SimConfig::default()).unwrap();
    sim.run(10.0, 0.01, |_, s| *s.controls(), |_| {}).unwrap();
    let mut calm = Simulation::new(
        Transport::new(),
        p.state,
        p.controls,
        0.0,
        SimConfig::default(),
    )
    .unwrap();
    calm.run(10.0, 0.01, |_, s| *s.controls(), |_| {}).unwrap();
    assert!((sim.state()[5] - calm.state()[5] - 200.0).abs() < 1e-8);
}

#[test]
fn set_aircraft_changes_the_wind_between_steps() {
    let f16 = F16::new().with_xcg(0.3).unwrap();
    let p = level_trim(&f16, 600.0, 10_000.0);
    let mut sim =
        Simulation::new(f16.clone(), p.state, p.controls, 0.0, SimConfig::default()).unwrap();
    sim.step(1.0).unwrap();
    let north0 = sim.state()[idx::NORTH];
    sim.set_aircraft(f16.with_wind_ned_fps([100.0, 0.0, 0.0]).unwrap())
        .unwrap();
    sim.step(1.0).unwrap();
    let calm_leg = north0; // the first second, calm
    assert!((sim.state()[idx::NORTH] - north0 - calm_leg - 100.0).abs() < 1e-6);
}
