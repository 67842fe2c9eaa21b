//! Linearization, modes and transfer functions, checked against exact linear systems,
//! independent finite differences and direct evaluation of C (sI − A)⁻¹ B + D.

// Matrix checks index rows and columns by number, like the equations they mirror.
#![allow(clippy::needless_range_loop)]

use acsim::linearize::{linearize, DEFAULT_REL_STEP, F16_PARTITIONS};
use acsim::modes::{eigenvalues, label_from_partitions, modes, ModeName};
use acsim::transfer::transfer_function;
use acsim::{Aircraft, ModelError, F16};
use acsim::{Derivatives, EnvelopeLimit, VarInfo};
use nalgebra::{Complex, DMatrix};

mod common;
use common::level_trim;

/// A linear test system ẋ = A x + B u, y = C x + D u with known matrices.
#[derive(Debug, Clone)]
struct Linear;

const A: [[f64; 3]; 3] = [[-1.0, 2.0, 0.5], [0.0, -3.0, 1.0], [0.25, 0.0, -0.5]];
const B: [[f64; 2]; 3] = [[1.0, 0.0], [0.5, -2.0], [0.0, 3.0]];
const C: [[f64; 3]; 1] = [[1.0, -1.0, 2.0]];
const D: [[f64; 2]; 1] = [[0.0, 0.75]];

const S: [VarInfo; 3] = [
    VarInfo {
        name: "x1",
        unit: "1",
        description: "",
    },
    VarInfo {
        name: "x2",
        unit: "1",
        description: "",
    },
    VarInfo {
        name: "x3",
        unit: "1",
        description: "",
    },
];
const U: [VarInfo; 2] = [
    VarInfo {
        name: "u1",
        unit: "1",
        description: "",
    },
    VarInfo {
        name: "u2",
        unit: "1",
        description: "",
    },
];
const Y: [VarInfo; 1] = [VarInfo {
    name: "y",
    unit: "1",
    description: "",
}];

impl Aircraft for Linear {
    type State = [f64; 3];
    type Controls = [f64; 2];
    type Outputs = [f64; 1];
    fn name(&self) -> &'static str {
        "linear"
    }
    fn state_info(&self) -> &'static [VarInfo] {
        &S
    }
    fn control_info(&self) -> &'static [VarInfo] {
        &U
    }
    fn output_info(&self) -> &'static [VarInfo] {
        &Y
    }
    fn envelope(&self) -> &[EnvelopeLimit] {
        &[]
    }
    fn altitude_index(&self) -> Option<usize> {
        Some(0)
    }
    fn derivatives(
        &self,
        x: &[f64; 3],
        u: &[f64; 2],
    ) -> Result<Derivatives<[f64; 3], [f64; 1]>, ModelError> {
        let mut xd = [0.0; 3];
        for i in 0..3 {
            xd[i] = (0..3).map(|j| A[i][j] * x[j]).sum::<f64>()
                + (0..2).map(|j| B[i][j] * u[j]).sum::<f64>();
        }
        let y = (0..3).map(|j| C[0][j] * x[j]).sum::<f64>()
            + (0..2).map(|j| D[0][j] * u[j]).sum::<f64>();
        Ok(Derivatives {
            state_dot: xd,
            outputs: [y],
        })
    }
}

#[test]
fn exact_on_a_linear_system() {
    let lm = linearize(&Linear, &[0.3, -2.0, 5.0], &[1.0, -0.5], DEFAULT_REL_STEP).unwrap();
    for i in 0..3 {
        for j in 0..3 {
            assert!((lm.a[(i, j)] - A[i][j]).abs() < 1e-9);
        }
        for j in 0..2 {
            assert!((lm.b[(i, j)] - B[i][j]).abs() < 1e-9);
        }
    }
    // Outputs: the three states, then y.
    assert_eq!(
        lm.outputs.iter().map(|v| v.name).collect::<Vec<_>>(),
        ["x1", "x2", "x3", "y"]
    );
    for j in 0..3 {
        assert!((lm.c[(3, j)] - C[0][j]).abs() < 1e-9);
        assert_eq!(lm.c[(j, j)], 1.0);
    }
    assert!((lm.d[(3, 1)] - D[0][1]).abs() < 1e-9 && lm.d[(0, 0)] == 0.0);
}

fn nominal() -> (F16, [f64; 13], [f64; 4]) {
    let f16 = F16::new();
    let p = level_trim(&f16, 502.0, 0.0);
    (f16, p.state, p.controls)
}

#[test]
fn a_matches_independent_finite_differences() {
    let (f16, x, u) = nominal();
    let lm = linearize(&f16, &x, &u, DEFAULT_REL_STEP).unwrap();
    // Central differences with a 10x larger step: agreement to the O(h²) truncation error.
    for j in 0..13 {
        let h = 1e-4 * x[j].abs().max(1.0);
        let (mut xp, mut xm) = (x, x);
        xp[j] += h;
        xm[j] -= h;
        let f0 = f16.derivatives(&xm, &u).unwrap().state_dot;
        let f1 = f16.derivatives(&xp, &u).unwrap().state_dot;
        for i in 0..13 {
            let fd = (f1[i] - f0[i]) / (2.0 * h);
            let tol = 1e-6 * lm.a[(i, j)].abs().max(1e-2);
            assert!(
                (lm.a[(i, j)] - fd).abs() <= tol,
                "A[{i}][{j}] = {} vs fd {fd}",
                lm.a[(i, j)]
            );
        }
    }
    // Known structure of the flat-Earth equations: theta-dot = q at wings level.
    assert!((lm.a[(4, 7)] - 1.0).abs() < 1e-9);
    // g enters VT-dot through theta: dVT/dtheta = -g cos(gamma) = -32.17 in level flight.
    assert!((lm.a[(0, 4)] + 32.17).abs() < 1e-6);
}

#[test]
fn partition_eigenvalues_agree_with_the_full_model() {
    // Without heading, position and altitude (the partitions leave them out), a symmetric
    // trim decouples longitudinal and lateral motion except through the engine's angular
    // momentum (ṙ gets c9·HX·q, q̇ gets −c7·HX·r). With HX = 0 the 9-state roots are the
    // union of the partitions' to round-off; with the book's HX = 160 within 1e-6.
    let text = acsim::f16_model::data::EMBEDDED_F16_TOML.replace(
        "engine_momentum_slug_ft2_ps = 160.0",
        "engine_momentum_slug_ft2_ps = 0.0",
    );
    let no_hx = F16::from_data(std::sync::Arc::new(
        acsim::F16Data::from_toml_str(&text).unwrap(),
    ));
    let (f16, _, _) = nominal();
    for (aircraft, tol) in [(no_hx, 1e-9), (f16, 1e-6)] {
        let p = level_trim(&aircraft, 502.0, 0.0);
        nine_state_roots_match(&aircraft, &p.state, &p.controls, tol);
    }
    let (f16, x, u) = nominal();
    let full = linearize(&f16, &x, &u, DEFAULT_REL_STEP).unwrap();
    // The full 13-state model (with altitude couplings) has the same roots within 10 %.
    let mut pm = Vec::new();
    for p in &F16_PARTITIONS {
        pm.extend(modes(&full.partition(p).unwrap(), p.name));
    }
    let fm = label_from_partitions(&full, &pm, 0.1);
    for name in [
        ModeName::Roll,
        ModeName::DutchRoll,
        ModeName::Spiral,
        ModeName::Phugoid,
        ModeName::Engine,
    ] {
        assert!(
            fm.iter().any(|m| m.name == name),
            "{name:?} not identified in the full model"
        );
    }
}

fn nine_state_roots_match(f16: &F16, x: &[f64; 13], u: &[f64; 4], tol: f64) {
    let full = linearize(f16, x, u, DEFAULT_REL_STEP).unwrap();
    let nine = full
        .select(
            &[
                "vt_fps",
                "alpha_rad",
                "beta_rad",
                "phi_rad",
                "theta_rad",
                "p_rps",
                "q_rps",
                "r_rps",
                "power_pct",
            ],
            &["throttle", "elevator_deg", "aileron_deg", "rudder_deg"],
            &["an_g"],
        )
        .unwrap();
    let mut union = Vec::new();
    for p in &F16_PARTITIONS {
        union.extend(eigenvalues(&full.partition(p).unwrap().a));
    }
    let all = eigenvalues(&nine.a);
    assert_eq!(all.len(), union.len());
    for l in &all {
        let d = union
            .iter()
            .map(|m| (m - l).norm())
            .fold(f64::INFINITY, f64::min);
        assert!(
            d < tol * l.norm().max(1.0),
            "root {l} not in the partitions (distance {d:e})"
        );
    }
}

#[test]
fn modes_are_labelled_with_consistent_frequency_and_damping() {
    let (f16, x, u) = nominal();
    let full = linearize(&f16, &x, &u, DEFAULT_REL_STEP).unwrap();
    let lat = modes(&full.partition(&F16_PARTITIONS[1]).unwrap(), "lateral");
    let names: Vec<_> = lat.iter().map(|m| m.name).collect();
    assert!(
        names.contains(&ModeName::Roll)
            && names.contains(&ModeName::Spiral)
            && names.contains(&ModeName::DutchRoll)
    );
    for m in &lat {
        let l = m.eigenvalues[0];
        assert!((m.wn_rps - l.norm()).abs() < 1e-12 && (m.zeta + l.re / l.norm()).abs() < 1e-12);
    }
    let roll = lat.iter().find(|m| m.name == ModeName::Roll).unwrap();
    let spiral = lat.iter().find(|m| m.name == ModeName::Spiral).unwrap();
    assert!(roll.wn_rps > 10.0 * spiral.wn_rps);
    // The engine lag at low power: RTAU(dp <= 25) = 1 /s, exactly -1.
    let lon = modes(&full.partition(&F16_PARTITIONS[0]).unwrap(), "longitudinal");
    let eng = lon.iter().find(|m| m.name == ModeName::Engine).unwrap();
    assert!((eng.eigenvalues[0].re + 1.0).abs() < 1e-9);
    // At xcg = 0.3 the F-16 is statically stable: two oscillatory longitudinal pairs.
    let f16s = F16::new().with_xcg(0.3).unwrap();
    let p = level_trim(&f16s, 502.0, 0.0);
    let lm = linearize(&f16s, &p.state, &p.controls, DEFAULT_REL_STEP).unwrap();
    let lon = modes(&lm.partition(&F16_PARTITIONS[0]).unwrap(), "longitudinal");
    let sp = lon
        .iter()
        .find(|m| m.name == ModeName::ShortPeriod)
        .expect("short period");
    let ph = lon
        .iter()
        .find(|m| m.name == ModeName::Phugoid)
        .expect("phugoid");
    assert!(sp.is_oscillatory() && ph.is_oscillatory() && sp.wn_rps > 5.0 * ph.wn_rps);
}

#[test]
fn transfer_function_poles_are_the_eigenvalues_and_values_match_direct_evaluation() {
    let (f16, x, u) = nominal();
    let full = linearize(&f16, &x, &u, DEFAULT_REL_STEP).unwrap();
    let lon = full.partition(&F16_PARTITIONS[0]).unwrap();
    for (input, output) in [
        ("elevator_deg", "q_rps"),
        ("elevator_deg", "an_g"),
        ("throttle", "vt_fps"),
    ] {
        let tf = transfer_function(&lon, input, output).unwrap();
        let ev = eigenvalues(&lon.a);
        for (p, e) in tf.poles.iter().zip(&ev) {
            assert!((p - e).norm() < 1e-12);
        }
        // G(s) = c (sI - A)^-1 b + d at a few frequencies, by a direct linear solve.
        let (j, i) = (
            lon.index("input", input).unwrap(),
            lon.index("output", output).unwrap(),
        );
        for s in [
            Complex::new(0.0, 0.5),
            Complex::new(0.3, 2.0),
            Complex::new(-0.2, 7.0),
        ] {
            let n = lon.a.nrows();
            let m = DMatrix::<Complex<f64>>::from_fn(n, n, |r, c| {
                (if r == c { s } else { Complex::new(0.0, 0.0) }) - Complex::new(lon.a[(r, c)], 0.0)
            });
            let b = DMatrix::<Complex<f64>>::from_fn(n, 1, |r, _| Complex::new(lon.b[(r, j)], 0.0));
            let xs = m.lu().solve(&b).unwrap();
            let direct: Complex<f64> = (0..n).map(|k| xs[k] * lon.c[(i, k)]).sum::<Complex<f64>>()
                + Complex::new(lon.d[(i, j)], 0.0);
            let g = tf.eval(s);
            assert!(
                (g - direct).norm() <= 1e-7 * direct.norm().max(1e-6),
                "{input}->{output} at {s}: {g} vs {direct}"
            );
        }
    }
    assert!(transfer_function(&lon, "flaps", "q_rps").is_err());
}
