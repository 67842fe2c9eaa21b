//! Shared helpers for the integration tests: the reference data set as an oracle, and the
//! `acsim` binary run as a user would.
#![allow(dead_code)]

use std::path::PathBuf;
use std::process::{Command, Output};

use acsim::{trim, Trim, TrimOptions, TrimPoint, TrimTarget};
use serde_json::Value;

/// The package's directory: the run-time `CARGO_MANIFEST_DIR` (cargo sets it when it runs a
/// test), else the compile-time one — which can name an old checkout, since cargo does not
/// rebuild a test when its workspace moves (a shared build cache across clones).
pub fn manifest_dir() -> String {
    std::env::var("CARGO_MANIFEST_DIR").unwrap_or_else(|_| env!("CARGO_MANIFEST_DIR").into())
}

/// `aircraft` trimmed wings level at `vt_fps` and `alt_ft` with the default solver options.
pub fn level_trim<A: Trim>(aircraft: &A, vt_fps: f64, alt_ft: f64) -> TrimPoint<A> {
    trim(
        aircraft,
        &TrimTarget::level(vt_fps, alt_ft),
        &TrimOptions::default(),
    )
    .expect("level trim")
}

/// The documented variable names, in vector order (DESIGN.md §3).
pub const F16_STATES: [&str; 13] = [
    "vt_fps",
    "alpha_rad",
    "beta_rad",
    "phi_rad",
    "theta_rad",
    "psi_rad",
    "p_rps",
    "q_rps",
    "r_rps",
    "north_ft",
    "east_ft",
    "alt_ft",
    "power_pct",
];
pub const F16_CONTROLS: [&str; 4] = ["throttle", "elevator_deg", "aileron_deg", "rudder_deg"];
pub const TRANSPORT_STATES: [&str; 6] = [
    "vt_fps",
    "alpha_rad",
    "theta_rad",
    "q_rps",
    "alt_ft",
    "range_ft",
];
pub const TRANSPORT_CONTROLS: [&str; 2] = ["throttle", "elevator_deg"];

/// The verified reference data (a copy of the team's shared/f16/f16_model.json), parsed.
pub fn reference() -> Value {
    let text = include_str!("../data/f16_model.json");
    serde_json::from_str(text).expect("reference JSON parses")
}

/// A JSON array of numbers as `Vec<f64>`.
pub fn floats(v: &Value) -> Vec<f64> {
    v.as_array()
        .expect("array")
        .iter()
        .map(|x| x.as_f64().expect("number"))
        .collect()
}

/// Relative difference with an absolute floor for values near zero.
pub fn rel_err(got: f64, want: f64) -> f64 {
    (got - want).abs() / want.abs().max(1e-12)
}

/// Run the `acsim` binary with `args`.
pub fn acsim(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_acsim"))
        .args(args)
        .output()
        .expect("run acsim")
}

/// Run `acsim` with `args` and check it succeeded (the failure shows its stderr).
pub fn succeeds(args: &[&str]) -> Output {
    let out = acsim(args);
    assert!(
        out.status.success(),
        "acsim {args:?}: stderr {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

/// Check `out` succeeded and parse its stdout as one JSON object.
pub fn json_of(out: &Output) -> Value {
    assert!(
        out.status.success(),
        "stderr: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("stdout is one JSON object")
}

/// A JSON array of strings.
pub fn strings(v: &Value) -> Vec<&str> {
    v.as_array()
        .expect("array")
        .iter()
        .map(|s| s.as_str().expect("string"))
        .collect()
}

/// A numeric CSV with a header line: the column names and the rows.
pub fn csv_table(text: &str) -> (Vec<String>, Vec<Vec<f64>>) {
    let mut lines = text.lines();
    let header = lines
        .next()
        .expect("a header line")
        .split(',')
        .map(String::from)
        .collect();
    let rows = lines
        .map(|l| l.split(',').map(|c| c.parse().expect("a number")).collect())
        .collect();
    (header, rows)
}

/// The index of column `name` in `header`.
pub fn col(header: &[String], name: &str) -> usize {
    header
        .iter()
        .position(|h| h == name)
        .unwrap_or_else(|| panic!("no column {name}"))
}

/// A scratch file `name` in a directory of this test process, tagged `tag`.
pub fn scratch(tag: &str, name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("acsim-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d.join(name)
}

/// Run `acsim` with `args` and check it fails as bad input: exit code 2 and a one-line
/// error naming `arg`. Returns the output for further checks.
pub fn fails_with(args: &[&str], arg: &str) -> Output {
    let out = acsim(args);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "args {args:?}: stderr {err}");
    assert!(err.contains(arg), "error should name `{arg}`: {err}");
    assert_eq!(
        err.trim().lines().count(),
        1,
        "one-line error expected: {err}"
    );
    out
}
