//! `acsim autopilot`: the closed loop of `docs/autopilot.md` through the demo's command
//! sequence reaches every command within the documented bands; bad schedules are usage
//! errors (exit code 2).

mod common;

use common::{acsim, csv_table, succeeds};
use std::path::PathBuf;

fn scratch(name: &str) -> PathBuf {
    common::scratch("cli-ap", name)
}

#[test]
fn the_demo_commands_are_flown_to_their_targets() {
    let root = PathBuf::from(common::manifest_dir());
    let commands = root.join("demo/autopilot_commands.csv");
    let csv = scratch("ap.csv");
    succeeds(&[
        "autopilot",
        "--commands",
        commands.to_str().unwrap(),
        "--out",
        csv.to_str().unwrap(),
    ]);
    let (header, rows) = csv_table(&std::fs::read_to_string(&csv).unwrap());
    assert_eq!(rows.len(), 8001, "160 s at 50 Hz plus the start");
    let col = |n: &str| common::col(&header, n);
    let last = rows.last().unwrap();
    // Settled on every command (docs/autopilot.md bands: ±20 ft, ±1°, ±2 ft/s).
    assert!((last[col("alt_ft")] - 12_000.0).abs() < 20.0);
    assert!((last[col("psi_rad")].to_degrees() - 90.0).abs() < 1.0);
    assert!((last[col("vt_fps")] - 700.0).abs() < 2.0);
    // The servos hold the surfaces inside the book's limits the whole way.
    for (name, limit) in [
        ("surface_elevator_deg", 25.0),
        ("surface_aileron_deg", 21.5),
        ("surface_rudder_deg", 30.0),
    ] {
        let worst = rows.iter().map(|r| r[col(name)].abs()).fold(0.0, f64::max);
        assert!(worst <= limit, "{name}: {worst}");
    }
    // Before the first command change (t = 5.01 s) the aircraft holds its trim.
    let k5 = 250;
    assert!((rows[k5][col("alt_ft")] - 10_000.0).abs() < 1e-3);
}

#[test]
fn bad_schedules_and_arguments_are_usage_errors() {
    let cases = [
        ("t_s,alt_ft\n0,1\n", "header"),
        (
            "t_s,alt_cmd_ft,heading_cmd_deg,vt_cmd_fps\n1,10000,0,600\n",
            "t_s = 0",
        ),
        (
            "t_s,alt_cmd_ft,heading_cmd_deg,vt_cmd_fps\n0,10000,0,600\n5,1,2,3\n4,1,2,3\n",
            "increase",
        ),
        (
            "t_s,alt_cmd_ft,heading_cmd_deg,vt_cmd_fps\n0,10000,nan,600\n",
            "finite",
        ),
    ];
    for (i, (text, needle)) in cases.iter().enumerate() {
        let p = scratch(&format!("bad{i}.csv"));
        std::fs::write(&p, text).unwrap();
        let out = acsim(&["autopilot", "--commands", p.to_str().unwrap()]);
        assert_eq!(out.status.code(), Some(2), "{text}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains("--commands") && err.contains(needle), "{err}");
    }
    let good = scratch("good.csv");
    std::fs::write(
        &good,
        "t_s,alt_cmd_ft,heading_cmd_deg,vt_cmd_fps\n0,10000,0,600\n",
    )
    .unwrap();
    for (flag, value) in [("--duration-s", "-1"), ("--dt-s", "0"), ("--xcg", "2")] {
        let out = acsim(&[
            "autopilot",
            "--commands",
            good.to_str().unwrap(),
            flag,
            value,
        ]);
        assert_eq!(out.status.code(), Some(2), "{flag} {value}");
        assert!(String::from_utf8_lossy(&out.stderr).contains(flag));
    }
}
