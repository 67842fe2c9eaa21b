//! The `acsim` command line: the JSON contracts, the book's numbers through the CLI, and
//! bad input (one-line error naming the argument, exit code 2).

mod common;

use common::{
    acsim, fails_with, floats, json_of, reference, rel_err, strings, succeeds, F16_CONTROLS,
    F16_STATES,
};

const CHECK_STATE: &str = "500,0.5,-0.2,-1,1,-1,0.7,-0.8,0.9,1000,900,10000,90";

/// The book's trim point (502 ft/s, sea level, xcg 0.35; Sec. 3.6), as JSON.
const BOOK_TRIM: &[&str] = &[
    "--vt-fps", "502", "--alt-ft", "0", "--xcg", "0.35", "--json",
];

/// `acsim derivatives` at the check case (xcg 0.4, controls 0.9, 20, −15, −20), as JSON.
const CHECK_ARGS: &[&str] = &[
    "derivatives",
    "--xcg",
    "0.4",
    "--state",
    CHECK_STATE,
    "--controls",
    "0.9,20,-15,-20",
    "--json",
];

#[test]
fn derivatives_json_reproduces_table_3_5_2() {
    let v = json_of(&acsim(&[CHECK_ARGS, &["--aircraft", "f16"]].concat()));
    assert_eq!(strings(&v["state_names"]), F16_STATES);
    let want = floats(&reference()["check_cases"]["table_3_5_2"]["xd_expected"]);
    let got = floats(&v["state_dot"]);
    for (i, (g, w)) in got.iter().zip(&want).enumerate() {
        assert!(rel_err(*g, *w) <= 1e-6, "state_dot[{i}] {g} vs {w}");
    }
    for k in ["an_g", "alat_g", "mach", "qbar_psf", "thrust_lbf"] {
        assert!(v["outputs"][k].as_f64().unwrap().is_finite(), "{k}");
    }
    // --inertia exact moves Pdot by ~2e-4 relative.
    let exact = json_of(&acsim(&[CHECK_ARGS, &["--inertia", "exact"]].concat()));
    let pdot = floats(&exact["state_dot"])[6];
    assert!((1.5e-4..2.5e-4).contains(&rel_err(pdot, want[6])));
}

#[test]
fn bad_input_is_a_one_line_error_with_exit_code_2() {
    let u = "0.9,20,-15,-20";
    fails_with(
        &["derivatives", "--state", "500,0.5", "--controls", u],
        "--state",
    );
    fails_with(
        &[
            "derivatives",
            "--state",
            "500,0.5,-0.2,-1,1,-1,0.7,-0.8,0.9,1000,900,10000,nan",
            "--controls",
            u,
        ],
        "--state",
    );
    for bad in ["0.9,inf,0,0", "0.9,x,0,0"] {
        let args = ["derivatives", "--state", CHECK_STATE, "--controls", bad];
        fails_with(&args, "--controls");
    }
    fails_with(
        &[
            "derivatives",
            "--state",
            "0,0.5,-0.2,-1,1,-1,0.7,-0.8,0.9,1000,900,10000,90",
            "--controls",
            u,
        ],
        "vt_fps",
    );
    for (flag, value) in [("--aircraft-file", "/nonexistent/f16.toml"), ("--xcg", "7")] {
        let args = [
            "derivatives",
            flag,
            value,
            "--state",
            CHECK_STATE,
            "--controls",
            u,
        ];
        fails_with(&args, flag);
    }
    fails_with(&["simulate", "--dt-s", "-0.01"], "--dt-s");
    fails_with(&["simulate", "--duration-s", "nan"], "--duration-s");
    fails_with(
        &["simulate", "--schedule", "/nonexistent/schedule.csv"],
        "--schedule",
    );
    fails_with(&["trim", "--vt-fps", "50"], "trim");
    fails_with(&["trim", "--sweep-vt-fps", "800:130:10"], "--sweep-vt-fps");
    // Unknown aircraft: clap's own error (several lines of usage help, but exit code 2).
    let out = acsim(&[
        "derivatives",
        "--aircraft",
        "b52",
        "--state",
        "1",
        "--controls",
        "1",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("b52"));
}

#[test]
fn trim_json_has_the_contract_fields_and_the_book_values() {
    let args = [
        &["trim", "--aircraft", "f16"],
        BOOK_TRIM,
        &["--gamma-deg", "0"],
    ]
    .concat();
    let v = json_of(&acsim(&args));
    let state = v["state"].as_object().unwrap();
    for k in F16_STATES {
        assert!(state[k].is_f64(), "state.{k}");
    }
    for k in F16_CONTROLS {
        assert!(v["controls"][k].is_f64(), "controls.{k}");
    }
    assert!(v["residual"].as_f64().unwrap() <= 1e-10);
    assert!(v["iterations"].as_u64().unwrap() > 0);
    let book = &reference()["check_cases"]["level_trim_nominal"]["case"];
    assert!((state["alpha_rad"].as_f64().unwrap() - book["alpha"].as_f64().unwrap()).abs() < 5e-6);
    assert!(
        (v["controls"]["throttle"].as_f64().unwrap() - book["thtl"].as_f64().unwrap()).abs() < 5e-5
    );
    assert!(
        (v["controls"]["elevator_deg"].as_f64().unwrap() - book["el"].as_f64().unwrap()).abs()
            < 5e-5
    );
    // Turn, pull-up and roll variants are accepted and converge.
    for extra in [
        ["--turn-rate-rps", "0.3"],
        ["--pull-up-rate-rps", "0.3"],
        ["--roll-rate-rps", "0.3"],
    ] {
        let mut args = vec!["trim", "--xcg", "0.3", "--json"];
        args.extend(extra);
        assert!(
            json_of(&acsim(&args))["residual"].as_f64().unwrap() <= 1e-10,
            "{extra:?}"
        );
    }
    // The kinds are mutually exclusive.
    assert_eq!(
        acsim(&["trim", "--turn-rate-rps", "0.3", "--roll-rate-rps", "0.3"])
            .status
            .code(),
        Some(2)
    );
}

#[test]
fn trim_sweep_prints_a_power_curve() {
    let out = succeeds(&["trim", "--sweep-vt-fps", "130:800:10", "--csv"]);
    let text = String::from_utf8(out.stdout).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let (ivt, ires) = (0, header.iter().position(|h| *h == "residual").unwrap());
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 68);
    for r in &rows {
        assert!(r[ires].parse::<f64>().unwrap() <= 1e-10, "{r:?}");
    }
    assert_eq!(rows[0][ivt], "130");
    assert_eq!(rows[67][ivt], "800");
}

#[test]
fn linearize_json_has_full_and_partitioned_models() {
    let v = json_of(&acsim(&[&["linearize"], BOOK_TRIM].concat()));
    let n = v["state_names"].as_array().unwrap().len();
    assert_eq!(n, 13);
    assert_eq!(v["a"].as_array().unwrap().len(), 13);
    assert_eq!(v["b"][0].as_array().unwrap().len(), 4);
    assert_eq!(
        v["c"].as_array().unwrap().len(),
        v["output_names"].as_array().unwrap().len()
    );
    assert!(v["output_names"]
        .as_array()
        .unwrap()
        .iter()
        .any(|s| s == "an_g"));
    let lon = &v["longitudinal"];
    assert_eq!(
        strings(&lon["state_names"]),
        ["vt_fps", "alpha_rad", "theta_rad", "q_rps", "power_pct"]
    );
    let lat = &v["lateral"];
    assert_eq!(
        strings(&lat["state_names"]),
        ["beta_rad", "phi_rad", "p_rps", "r_rps"]
    );
    let mode_names: Vec<&str> = lat["modes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m["name"].as_str().unwrap())
        .collect();
    for m in ["roll", "spiral", "dutch_roll"] {
        assert!(mode_names.contains(&m), "{mode_names:?}");
    }
    let dr = lat["modes"]
        .as_array()
        .unwrap()
        .iter()
        .find(|m| m["name"] == "dutch_roll")
        .unwrap();
    assert_eq!(dr["eigenvalues"].as_array().unwrap().len(), 2);
    assert!(dr["wn_rps"].as_f64().unwrap() > 0.0 && dr["zeta"].as_f64().unwrap() > 0.0);
    // Row "theta_rad" of A has a 1 in the "q_rps" column (theta-dot = q in level flight).
    assert!((lon["a"][2][3].as_f64().unwrap() - 1.0).abs() < 1e-9);
}

#[test]
fn simulate_writes_the_documented_csv_and_a_summary() {
    let dir = std::env::temp_dir().join(format!("acsim-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let sched = dir.join("doublet.csv");
    std::fs::write(&sched, "t_s,elevator_deg\n1,-2.7588\n2,1.2412\n3,-0.7588\n").unwrap();
    let csv = dir.join("flight.csv");
    let out = succeeds(&[
        "simulate",
        "--aircraft",
        "f16",
        "--duration-s",
        "10",
        "--dt-s",
        "0.01",
        "--integrator",
        "rk4",
        "--schedule",
        sched.to_str().unwrap(),
        "--out",
        csv.to_str().unwrap(),
    ]);
    let summary = String::from_utf8_lossy(&out.stdout);
    assert!(
        summary.contains("flew 10.000 s") && summary.contains("1001 rows"),
        "{summary}"
    );
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    let header = lines.next().unwrap();
    assert!(
        header.starts_with("t_s,vt_fps,alpha_rad,")
            && header.ends_with(",an_g,alat_g,mach,qbar_psf,thrust_lbf,an_pilot_g")
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|c| c.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 1001);
    assert_eq!(rows[1000][0], 10.0);
    // The doublet is applied: elevator column (index 15) follows the schedule.
    let el = |t: usize| rows[t][15];
    assert!(
        (el(50) - -0.7587798673842835).abs() < 1e-6
            && el(150) == -2.7588
            && el(250) == 1.2412
            && el(350) == -0.7588
    );
    // Stays within the envelope for a gentle doublet; the pitch response is real.
    let q_max = rows.iter().map(|r| r[8].abs()).fold(0.0, f64::max);
    assert!(
        q_max > 0.01,
        "doublet should excite pitch rate, max |q| = {q_max}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn linearize_transfer_function_poles_are_the_partition_modes() {
    let v = json_of(&acsim(&[
        "linearize",
        "--transfer",
        "elevator_deg:q_rps",
        "--json",
    ]));
    let tf = &v["transfer_functions"][0];
    assert_eq!(tf["model"], "longitudinal");
    let poles: Vec<(f64, f64)> = tf["poles"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| (p[0].as_f64().unwrap(), p[1].as_f64().unwrap()))
        .collect();
    let roots: Vec<(f64, f64)> = v["longitudinal"]["modes"]
        .as_array()
        .unwrap()
        .iter()
        .flat_map(|m| m["eigenvalues"].as_array().unwrap().clone())
        .map(|p| (p[0].as_f64().unwrap(), p[1].as_f64().unwrap()))
        .collect();
    assert_eq!(poles.len(), 5);
    for (re, im) in &poles {
        assert!(
            roots
                .iter()
                .any(|(r, i)| (r - re).abs() < 1e-9 && (i - im).abs() < 1e-9),
            "pole {re}+{im}j"
        );
    }
    // Monic denominator of degree 5; numerator of lower degree.
    assert_eq!(tf["denominator"].as_array().unwrap().len(), 6);
    assert_eq!(tf["denominator"][0].as_f64().unwrap(), 1.0);
    assert!(tf["numerator"].as_array().unwrap().len() <= 5);
    assert_eq!(
        acsim(&["linearize", "--transfer", "elevator_deg"])
            .status
            .code(),
        Some(2)
    );
    assert_eq!(
        acsim(&["linearize", "--transfer", "flaps:q_rps"])
            .status
            .code(),
        Some(2)
    );
}
