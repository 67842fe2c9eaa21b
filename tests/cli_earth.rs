//! `acsim simulate` with the issue-7 options: round Earth, quaternion attitude, actuators,
//! turbulence and wind; bad combinations give one-line errors with exit code 2.

mod common;

use common::{acsim, col, csv_table, succeeds};
use std::path::PathBuf;

fn scratch(name: &str) -> PathBuf {
    common::scratch("cli-earth", name)
}

/// Fly 5 s trimmed at 600 ft/s, 10 000 ft, xcg 0.3 with extra flags; (header, rows).
fn fly(name: &str, extra: &[&str]) -> (Vec<String>, Vec<Vec<f64>>) {
    let csv = scratch(name);
    let mut args = vec![
        "simulate",
        "--xcg",
        "0.3",
        "--vt-fps",
        "600",
        "--alt-ft",
        "10000",
        "--duration-s",
        "5",
        "--quiet",
        "--out",
        csv.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    succeeds(&args);
    csv_table(&std::fs::read_to_string(&csv).unwrap())
}

#[test]
fn round_earth_and_quaternion_runs_track_the_flat_euler_run() {
    let (hf, flat) = fly("flat.csv", &[]);
    let (hq, quat) = fly("quat.csv", &["--attitude", "quaternion"]);
    let (hr, round) = fly("round.csv", &["--earth", "round", "--lat-deg", "45"]);
    assert_eq!(flat.len(), 501);
    assert_eq!((quat.len(), round.len()), (501, 501));
    // Quaternion form: the same flight to rounding.
    for name in ["vt_fps", "alpha_rad", "alt_ft", "north_ft"] {
        let (a, b) = (flat[500][col(&hf, name)], quat[500][col(&hq, name)]);
        assert!(
            (a - b).abs() < 1e-9 * a.abs().max(1.0),
            "{name}: {a} vs {b}"
        );
    }
    assert!(hq.contains(&"quat0".to_string()) && hq.contains(&"theta_rad".to_string()));
    // Round Earth: geodetic outputs; 5 s of trimmed flight stays within the Coriolis and
    // curvature terms of the flat run (see tests/earth_models.rs): well under a foot here.
    for name in [
        "lat_deg",
        "lon_deg",
        "v_north_fps",
        "x_eci_ft",
        "earth_angle_rad",
    ] {
        col(&hr, name);
    }
    let (h_flat, h_round) = (
        flat[500][col(&hf, "alt_ft")],
        round[500][col(&hr, "alt_ft")],
    );
    assert!((h_flat - h_round).abs() < 1.0, "{h_flat} vs {h_round}");
    let vt = round[500][col(&hr, "vt_fps")];
    assert!((vt - flat[500][col(&hf, "vt_fps")]).abs() < 0.1);
    assert!((round[0][col(&hr, "lat_deg")] - 45.0).abs() < 1e-9);
}

#[test]
fn actuators_add_surface_columns_that_lag_the_commands() {
    let sched = scratch("doublet.csv");
    std::fs::write(
        &sched,
        "t_s,throttle,elevator_deg,aileron_deg,rudder_deg\n0,0,0,0,0\n1,0,-5,0,0\n",
    )
    .unwrap();
    let (h, rows) = fly(
        "act.csv",
        &[
            "--actuators",
            "--schedule",
            sched.to_str().unwrap(),
            "--schedule-relative",
        ],
    );
    let (cmd, pos) = (col(&h, "elevator_deg"), col(&h, "surface_elevator_deg"));
    assert_eq!(h.last().unwrap(), "surface_rudder_deg");
    // At t = 1.05 s the command has jumped 5° 0.05 s ago. The error (5°) exceeds the rate
    // limit's knee R·τ = 60/20.2 = 2.97°, so the surface first ramps at 60°/s until the
    // error is 2.97°, then closes it exponentially with τ = 1/20.2 s.
    let k = 105;
    let jump = rows[k][cmd] - rows[0][cmd];
    let moved = rows[k][pos] - rows[0][pos];
    assert!((jump + 5.0).abs() < 1e-12);
    let knee = 60.0 / 20.2;
    let t_ramp = (5.0 - knee) / 60.0;
    let expected = -(5.0 - knee * (-(0.05 - t_ramp) * 20.2f64).exp());
    assert!((moved - expected).abs() < 1e-9, "{moved} vs {expected}");
    // Before the jump the surface sat at the trim.
    assert_eq!(rows[100][pos], rows[0][pos]);
}

#[test]
fn turbulence_is_reproducible_from_the_seed() {
    let (_, a) = fly("t1.csv", &["--turbulence", "moderate", "--seed", "3"]);
    let (_, b) = fly("t2.csv", &["--turbulence", "moderate", "--seed", "3"]);
    let (_, c) = fly("t3.csv", &["--turbulence", "moderate", "--seed", "4"]);
    assert_eq!(a, b);
    assert_ne!(a, c);
}

#[test]
fn wind_drifts_the_ground_track() {
    let (h, calm) = fly("calm.csv", &[]);
    let (_, windy) = fly("windy.csv", &["--wind-ned-fps", "0,30,0"]);
    let e = col(&h, "east_ft");
    assert!((windy[500][e] - calm[500][e] - 150.0).abs() < 1e-6);
    assert!((windy[500][col(&h, "vt_fps")] - calm[500][col(&h, "vt_fps")]).abs() < 1e-9);
}

#[test]
fn bad_combinations_are_usage_errors() {
    for (args, needle) in [
        (
            &["simulate", "--aircraft", "transport", "--earth", "round"][..],
            "--earth",
        ),
        (
            &["simulate", "--aircraft", "transport", "--actuators"][..],
            "--actuators",
        ),
        (
            &[
                "simulate",
                "--aircraft",
                "transport",
                "--turbulence",
                "light",
            ][..],
            "--turbulence",
        ),
        (
            &["simulate", "--wind-ned-fps", "1,nan,0"][..],
            "--wind-ned-fps",
        ),
        (
            &["simulate", "--earth", "round", "--lat-deg", "91"][..],
            "--lat-deg",
        ),
        (&["simulate", "--turbulence", "gale"][..], "--turbulence"),
    ] {
        let out = acsim(args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(needle), "{args:?}: {err}");
    }
}
