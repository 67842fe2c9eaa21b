//! Every F-16 lookup table against the verified reference data set (tests/data/f16_model.json):
//! stored values and breakpoints bit for bit, exact values at the grid points, independent
//! bilinear interpolation between them, linear extrapolation of the end segments far outside,
//! the book's own index formula (App. A functions CX and DLDA) as a second oracle, the odd
//! symmetry of CL and CN in β, the NASA damping-correction variant, and the transport data.

mod common;

use acsim::f16_model::aero::{coefficients, AeroInput};
use acsim::table::Table;
use acsim::transport::TransportData;
use acsim::{DataVariant, F16Data};
use common::{floats, reference};
use serde_json::Value;

/// The JSON view of one crate table: its values as rows (one row for a 1-D table) and axes.
struct RefTable {
    key: &'static str,
    rows_bp: Option<Vec<f64>>,
    cols_bp: Vec<f64>,
    values: Vec<Vec<f64>>,
}

fn matrix(v: &Value) -> Vec<Vec<f64>> {
    v.as_array().expect("rows").iter().map(floats).collect()
}

/// The reference table for a crate table key (cx -> CX, cz0 -> CZ, cxq..cnp -> DAMP rows, ...).
fn ref_table(r: &Value, key: &'static str) -> RefTable {
    let t = &r["tables"];
    let two_d = |name: &str| RefTable {
        key,
        rows_bp: Some(floats(&t[name]["rows_axis"]["breakpoints"])),
        cols_bp: floats(&t[name]["cols_axis"]["breakpoints"]),
        values: matrix(&t[name]["values"]),
    };
    let damping = [
        "cxq", "cyr", "cyp", "czq", "clr", "clp", "cmq", "cnr", "cnp",
    ];
    match key {
        "cx" => two_d("CX"),
        "cm" => two_d("CM"),
        "cl" => two_d("CL"),
        "cn" => two_d("CN"),
        "dlda" => two_d("DLDA"),
        "dldr" => two_d("DLDR"),
        "dnda" => two_d("DNDA"),
        "dndr" => two_d("DNDR"),
        "thrust_idle" => two_d("THRUST_IDLE"),
        "thrust_mil" => two_d("THRUST_MIL"),
        "thrust_max" => two_d("THRUST_MAX"),
        "cz0" => RefTable {
            key,
            rows_bp: None,
            cols_bp: floats(&t["CZ"]["axis"]["breakpoints"]),
            values: vec![floats(&t["CZ"]["values"])],
        },
        k => {
            let row = damping
                .iter()
                .position(|d| *d == k)
                .unwrap_or_else(|| panic!("unexpected table key {k}"));
            // The JSON lists the DAMP rows by name; check the order is the book's D(1)..D(9).
            let names: Vec<&str> = t["DAMP"]["rows"]
                .as_array()
                .unwrap()
                .iter()
                .map(|n| n.as_str().unwrap())
                .collect();
            assert_eq!(names[row].to_lowercase(), k, "DAMP row {row}");
            RefTable {
                key,
                rows_bp: None,
                cols_bp: floats(&t["DAMP"]["cols_axis"]["breakpoints"]),
                values: vec![matrix(&t["DAMP"]["values"])[row].clone()],
            }
        }
    }
}

/// The crate table evaluated at (row, col); `row` is ignored for a 1-D table.
fn eval(t: &Table, row: f64, col: f64) -> f64 {
    if t.rows().is_some() {
        t.eval_2d(row, col)
    } else {
        t.eval_1d(col)
    }
}

/// Segment index (clamped to the end segments) and fraction along it, by linear search.
fn segment(bp: &[f64], x: f64) -> (usize, f64) {
    let n = bp.len();
    let mut i = 0;
    while i + 2 < n && x >= bp[i + 1] {
        i += 1;
    }
    (i, (x - bp[i]) / (bp[i + 1] - bp[i]))
}

/// Independent bilinear interpolation (linear extrapolation) on the reference data.
fn bilinear(rt: &RefTable, row: f64, col: f64) -> f64 {
    let (j, fc) = segment(&rt.cols_bp, col);
    let lerp = |v: &[f64]| v[j] + fc * (v[j + 1] - v[j]);
    match &rt.rows_bp {
        None => lerp(&rt.values[0]),
        Some(rbp) => {
            let (i, fr) = segment(rbp, row);
            let (v0, v1) = (lerp(&rt.values[i]), lerp(&rt.values[i + 1]));
            v0 + fr * (v1 - v0)
        }
    }
}

/// Largest magnitude among the table's values (scale for round-off tolerances).
fn scale(rt: &RefTable) -> f64 {
    rt.values
        .iter()
        .flatten()
        .fold(0.0f64, |m, v| m.max(v.abs()))
        .max(1.0)
}

fn all_tables() -> (Vec<RefTable>, std::sync::Arc<F16Data>) {
    let r = reference();
    let data = F16Data::embedded();
    let refs = data
        .tables()
        .iter()
        .map(|(k, _)| ref_table(&r, k))
        .collect();
    (refs, data)
}

#[test]
fn lists_all_21_tables() {
    let data = F16Data::embedded();
    let keys: Vec<&str> = data.tables().iter().map(|(k, _)| *k).collect();
    let want = [
        "cx",
        "cz0",
        "cm",
        "cl",
        "cn",
        "dlda",
        "dldr",
        "dnda",
        "dndr",
        "cxq",
        "cyr",
        "cyp",
        "czq",
        "clr",
        "clp",
        "cmq",
        "cnr",
        "cnp",
        "thrust_idle",
        "thrust_mil",
        "thrust_max",
    ];
    assert_eq!(keys, want);
}

#[test]
fn values_and_breakpoints_equal_the_reference_bit_for_bit() {
    let (refs, data) = all_tables();
    for ((key, t), rt) in data.tables().iter().zip(&refs) {
        assert_eq!(*key, rt.key);
        assert_eq!(t.cols().breakpoints(), &rt.cols_bp[..], "{key} columns");
        match (&rt.rows_bp, t.rows()) {
            (Some(want), Some(got)) => assert_eq!(got.breakpoints(), &want[..], "{key} rows"),
            (None, None) => {}
            _ => panic!("{key}: dimension differs from the reference"),
        }
        assert_eq!(t.rows().map_or(1, |a| a.len()), rt.values.len(), "{key}");
        for (i, row) in rt.values.iter().enumerate() {
            assert_eq!(row.len(), t.cols().len(), "{key} row {i}");
            for (j, want) in row.iter().enumerate() {
                let got = t.value(i, j);
                assert!(
                    got.to_bits() == want.to_bits(),
                    "{key}[{i}][{j}] = {got}, reference {want}"
                );
            }
        }
    }
}

#[test]
fn grid_points_return_the_stored_value_exactly() {
    let (refs, data) = all_tables();
    let mut wrong = Vec::new();
    let mut checked = 0;
    for ((key, t), rt) in data.tables().iter().zip(&refs) {
        let rows = rt.rows_bp.clone().unwrap_or_else(|| vec![0.0]);
        for (i, r) in rows.iter().enumerate() {
            for (j, c) in rt.cols_bp.iter().enumerate() {
                let got = eval(t, *r, *c);
                let want = rt.values[i][j];
                checked += 1;
                if got != want {
                    wrong.push(format!(
                        "{key} at ({r}, {c}) = {got:e}, stored value [{i}][{j}] = {want:e}"
                    ));
                }
            }
        }
    }
    assert!(
        wrong.is_empty(),
        "{} of {checked} grid points differ from the stored value:\n{}",
        wrong.len(),
        wrong.join("\n")
    );
}

/// Points inside every cell: the segment fractions 0.1, 0.25, 0.5, 0.77, 0.93.
fn interior_points(bp: &[f64]) -> Vec<f64> {
    let mut v = Vec::new();
    for w in bp.windows(2) {
        for f in [0.1, 0.25, 0.5, 0.77, 0.93] {
            v.push(w[0] + f * (w[1] - w[0]));
        }
    }
    v
}

#[test]
fn between_breakpoints_equals_independent_bilinear_interpolation() {
    let (refs, data) = all_tables();
    for ((key, t), rt) in data.tables().iter().zip(&refs) {
        let tol = 1e-15 * scale(rt);
        let rows = rt
            .rows_bp
            .as_ref()
            .map_or_else(|| vec![0.0], |b| interior_points(b));
        for r in &rows {
            for c in interior_points(&rt.cols_bp) {
                let got = eval(t, *r, c);
                let want = bilinear(rt, *r, c);
                assert!(
                    (got - want).abs() <= tol,
                    "{key} at ({r}, {c}) = {got:e}, bilinear {want:e}"
                );
            }
        }
    }
}

/// Linear extrapolation of the end segment written as end value + slope · distance (a form
/// independent of the table's interpolation formula).
fn extrapolate_1d(bp: &[f64], v: &[f64], x: f64) -> f64 {
    let n = bp.len();
    if x < bp[0] {
        v[0] + (x - bp[0]) * (v[1] - v[0]) / (bp[1] - bp[0])
    } else if x > bp[n - 1] {
        v[n - 1] + (x - bp[n - 1]) * (v[n - 1] - v[n - 2]) / (bp[n - 1] - bp[n - 2])
    } else {
        let (j, f) = segment(bp, x);
        v[j] + f * (v[j + 1] - v[j])
    }
}

/// Far-outside arguments for an axis, as the brief's "corners" (α −20/60°, elevator ±40°,
/// β ±45°, and similar distances for |β|, Mach and altitude).
fn far_outside(bp: &[f64]) -> [f64; 2] {
    let (lo, hi) = (bp[0], bp[bp.len() - 1]);
    let span = hi - lo;
    // alpha [-10, 45] -> -20, 60; elevator [-24, 24] -> -40, 40; beta [-30, 30] -> -45, 45.
    match (lo, hi) {
        (l, h) if l == -10.0 && h == 45.0 => [-20.0, 60.0],
        (l, h) if l == -24.0 && h == 24.0 => [-40.0, 40.0],
        (l, h) if l == -30.0 && h == 30.0 => [-45.0, 45.0],
        _ => [lo - 0.3 * span, hi + 0.5 * span],
    }
}

#[test]
fn beyond_the_ends_extrapolates_the_end_segments_linearly() {
    let (refs, data) = all_tables();
    for ((key, t), rt) in data.tables().iter().zip(&refs) {
        let cols = far_outside(&rt.cols_bp);
        match &rt.rows_bp {
            None => {
                for c in cols {
                    let want = extrapolate_1d(&rt.cols_bp, &rt.values[0], c);
                    let got = t.eval_1d(c);
                    let tol = 1e-14 * scale(rt) * (1.0 + want.abs());
                    assert!(
                        (got - want).abs() <= tol,
                        "{key} at {c}: {got:e}, extrapolated {want:e}"
                    );
                }
            }
            Some(rbp) => {
                // All four far corners, and far outside on one axis at every breakpoint of
                // the other.
                let rows = far_outside(rbp);
                let mut points: Vec<(f64, f64)> = Vec::new();
                for r in rows {
                    for c in cols {
                        points.push((r, c));
                    }
                    for c in &rt.cols_bp {
                        points.push((r, *c));
                    }
                }
                for c in cols {
                    for r in rbp {
                        points.push((*r, c));
                    }
                }
                for (r, c) in points {
                    // Extrapolate along columns in every row, then along rows.
                    let col_vals: Vec<f64> = rt
                        .values
                        .iter()
                        .map(|row| extrapolate_1d(&rt.cols_bp, row, c))
                        .collect();
                    let want = extrapolate_1d(rbp, &col_vals, r);
                    let got = t.eval_2d(r, c);
                    let tol = 1e-13 * scale(rt).max(want.abs());
                    assert!(
                        (got - want).abs() <= tol,
                        "{key} at ({r}, {c}): {got:e}, extrapolated {want:e}"
                    );
                }
            }
        }
    }
}

#[test]
fn cx_far_corners_by_hand() {
    // CX at (elevator, alpha) far outside both axes, written out from the reference cells:
    // the end segments' slopes extended on both axes. E.g. elevator 40, alpha 60:
    // rows 12 and 24 deg (3, 4), columns 40 and 45 deg (10, 11).
    let r = reference();
    let a = matrix(&r["tables"]["CX"]["values"]);
    let data = F16Data::embedded();
    let corner = |i0: usize, i1: usize, fr: f64, j0: usize, j1: usize, fc: f64| {
        let at = |i: usize| a[i][j0] + fc * (a[i][j1] - a[i][j0]);
        at(i0) + fr * (at(i1) - at(i0))
    };
    // elevator 40 = 24 + (40-24)/12 of the (12, 24) segment beyond 24: fraction 28/12.
    let cases = [
        (40.0, 60.0, corner(3, 4, 28.0 / 12.0, 10, 11, 4.0)),
        (40.0, -20.0, corner(3, 4, 28.0 / 12.0, 0, 1, -2.0)),
        (-40.0, 60.0, corner(0, 1, -16.0 / 12.0, 10, 11, 4.0)),
        (-40.0, -20.0, corner(0, 1, -16.0 / 12.0, 0, 1, -2.0)),
    ];
    for (el, al, want) in cases {
        let got = data.cx.eval_2d(el, al);
        assert!(
            (got - want).abs() <= 1e-14,
            "CX(el {el}, alpha {al}) = {got}, want {want}"
        );
    }
}

// ----- the book's index formula (Stevens & Lewis App. A) as an independent oracle -----

/// Fortran INT: truncation toward zero.
fn trunc(x: f64) -> i64 {
    x.trunc() as i64
}

/// Fortran SIGN(1.1, x): +1.1 for x >= 0, else -1.1.
fn sign11(x: f64) -> f64 {
    if x >= 0.0 {
        1.1
    } else {
        -1.1
    }
}

/// The listing's index rule for a scaled input S: K = INT(S), clamped by
/// `IF (K .LE. lo) K = lo + 1` and `IF (K .GE. hi) K = hi - 1`; DA = S - K;
/// L = K + INT(SIGN(1.1, DA)). Returns (K, L, DA).
fn book_index(s: f64, lo: i64, hi: i64) -> (i64, i64, f64) {
    let mut k = trunc(s);
    if k <= lo {
        k = lo + 1;
    }
    if k >= hi {
        k = hi - 1;
    }
    let d = s - k as f64;
    (k, k + trunc(sign11(d)), d)
}

/// The alpha index rule: S = 0.2*ALPHA, K clamped to -1..8.
fn book_alpha(alpha: f64) -> (i64, i64, f64) {
    book_index(0.2 * alpha, -2, 9)
}

/// The book's two-way interpolation V=T+|DA|*(A(L,M)-T) ..., with A(k, m) = values[m][k]
/// after shifting the book indices to 0-based (`k0`, `m0`).
fn book_2d(
    a: &[Vec<f64>],
    (k, l, da): (i64, i64, f64),
    (m, n, dm): (i64, i64, f64),
    k0: i64,
    m0: i64,
) -> f64 {
    let at = |kk: i64, mm: i64| a[(mm + m0) as usize][(kk + k0) as usize];
    let t = at(k, m);
    let u = at(k, n);
    let v = t + da.abs() * (at(l, m) - t);
    let w = u + da.abs() * (at(l, n) - u);
    v + (w - v) * dm.abs()
}

/// Function CX(ALPHA, EL) of the listing: S = EL/12, M clamped to -1..1.
fn book_cx(a: &[Vec<f64>], alpha: f64, el: f64) -> f64 {
    book_2d(a, book_alpha(alpha), book_index(el / 12.0, -2, 2), 2, 2)
}

/// Function DLDA(ALPHA, BETA) of the listing (with the `<=` clamp the reference data set
/// documents): S = 0.1*BETA, M clamped to -2..2.
fn book_dlda(a: &[Vec<f64>], alpha: f64, beta: f64) -> f64 {
    book_2d(a, book_alpha(alpha), book_index(0.1 * beta, -3, 3), 2, 3)
}

/// A dense grid from `lo` to `hi` (both included) that also hits every multiple of `step`.
fn dense(lo: f64, hi: f64, step: f64, exact_step: f64) -> Vec<f64> {
    let mut v = Vec::new();
    let mut x = lo;
    while x <= hi {
        v.push(x);
        x += step;
    }
    let mut b = (lo / exact_step).ceil() * exact_step;
    while b <= hi {
        v.push(b);
        b += exact_step;
    }
    v
}

/// `got` equals the book's index formula `want` to 1e-12 at over 50 000 points of a dense
/// grid in α (−25…62°, step 0.173°) and a second input `other` = (lo, hi, step, breakpoint
/// spacing), each grid also holding every breakpoint.
fn agrees_on_a_dense_grid(
    name: &str,
    other: (f64, f64, f64, f64),
    want: impl Fn(f64, f64) -> f64,
    got: impl Fn(f64, f64) -> f64,
) {
    let mut n = 0;
    for alpha in dense(-25.0, 62.0, 0.173, 5.0) {
        for y in dense(other.0, other.1, other.2, other.3) {
            let (w, g) = (want(alpha, y), got(alpha, y));
            assert!(
                (g - w).abs() <= 1e-12,
                "{name}(alpha {alpha}, {y}) = {g}, book formula {w}"
            );
            n += 1;
        }
    }
    assert!(n > 50_000, "{n} points");
}

#[test]
fn cx_equals_the_books_index_formula_on_a_dense_grid() {
    let a = matrix(&reference()["tables"]["CX"]["values"]);
    let data = F16Data::embedded();
    agrees_on_a_dense_grid(
        "CX (alpha, elevator)",
        (-45.0, 45.0, 0.611, 12.0),
        |alpha, el| book_cx(&a, alpha, el),
        |alpha, el| data.cx.eval_2d(el, alpha),
    );
}

#[test]
fn dlda_equals_the_books_index_formula_on_a_dense_grid() {
    let a = matrix(&reference()["tables"]["DLDA"]["values"]);
    let data = F16Data::embedded();
    agrees_on_a_dense_grid(
        "DLDA (alpha, beta)",
        (-55.0, 55.0, 0.457, 10.0),
        |alpha, beta| book_dlda(&a, alpha, beta),
        |alpha, beta| data.dlda.eval_2d(beta, alpha),
    );
}

// ----- through the model -----

fn aero_at(data: &F16Data, alpha_deg: f64, beta_deg: f64, xcg: f64) -> (f64, f64) {
    let c = coefficients(
        data,
        &AeroInput {
            vt_fps: 500.0,
            alpha_deg,
            beta_deg,
            p_rps: 0.0,
            q_rps: 0.0,
            r_rps: 0.0,
            elevator_deg: -3.0,
            aileron_deg: 0.0,
            rudder_deg: 0.0,
            xcg,
        },
    );
    (c.cl, c.cn)
}

#[test]
fn cl_and_cn_are_odd_in_beta() {
    let data = F16Data::embedded();
    let mut nonzero = 0;
    for xcg in [0.35, 0.25, 0.42] {
        for alpha in [-12.0, -10.0, -3.3, 0.0, 2.11, 7.5, 20.0, 33.3, 45.0, 52.0] {
            for beta in [0.01, 1.0, 4.9, 5.0, 12.7, 25.0, 30.0, 38.0] {
                let (clp, cnp) = aero_at(&data, alpha, beta, xcg);
                let (clm, cnm) = aero_at(&data, alpha, -beta, xcg);
                assert_eq!(clm, -clp, "cl at alpha {alpha}, beta ±{beta}, xcg {xcg}");
                assert_eq!(cnm, -cnp, "cn at alpha {alpha}, beta ±{beta}, xcg {xcg}");
                if clp != 0.0 && cnp != 0.0 {
                    nonzero += 1;
                }
            }
        }
    }
    // The check is not vacuous: the moments are non-zero away from beta = 0.
    assert!(nonzero > 200, "{nonzero}");
}

#[test]
fn cl_through_the_model_is_sign_beta_times_the_abs_beta_table() {
    // At xcg = xcg_ref and zero rates and lateral controls, CLT = sign(beta) * CL(|beta|, alpha)
    // with CL interpolated from the reference cells.
    let r = reference();
    let cl = ref_table(&r, "cl");
    let data = F16Data::embedded();
    for (alpha, beta) in [(7.5, 12.7), (7.5, -12.7), (33.3, -2.5), (-3.3, 27.0)] {
        let (got, _) = aero_at(&data, alpha, beta, 0.35);
        let want = beta.signum() * bilinear(&cl, beta.abs(), alpha);
        assert!(
            (got - want).abs() <= 1e-15,
            "cl({alpha}, {beta}) = {got}, want {want}"
        );
    }
}

// ----- the NASA damping corrections -----

#[test]
fn nasa_variant_changes_exactly_the_two_damping_cells() {
    let r = reference();
    let book = F16Data::embedded();
    let nasa = book.with_variant(DataVariant::NasaDampingCorrections);
    // The reference data set's variants for DAMP: row 6 (Cmq) col 1 -> -5.4, row 2 (CYp)
    // col 11 -> -0.227.
    let variants = r["tables"]["DAMP"]["variants"].as_array().unwrap();
    let find = |row: u64, col: u64| {
        variants
            .iter()
            .find(|v| v["row"].as_u64() == Some(row) && v["col"].as_u64() == Some(col))
            .and_then(|v| v["value"].as_f64())
            .unwrap_or_else(|| panic!("no DAMP variant at [{row}][{col}]"))
    };
    let expected = [("cmq", 1usize, find(6, 1)), ("cyp", 11usize, find(2, 11))];
    assert_eq!(expected[0].2, -5.4);
    assert_eq!(expected[1].2, -0.227);

    let mut changed = Vec::new();
    for ((key, tb), (key2, tn)) in book.tables().iter().zip(nasa.tables().iter()) {
        assert_eq!(key, key2);
        assert_eq!(tb.rows(), tn.rows(), "{key} rows axis");
        assert_eq!(tb.cols(), tn.cols(), "{key} cols axis");
        let nrows = tb.rows().map_or(1, |a| a.len());
        for i in 0..nrows {
            for j in 0..tb.cols().len() {
                let (a, b) = (tb.value(i, j), tn.value(i, j));
                if a.to_bits() != b.to_bits() {
                    changed.push((*key, j, b));
                }
            }
        }
    }
    changed.sort_by(|a, b| a.0.cmp(b.0));
    let mut want = expected.to_vec();
    want.sort_by(|a, b| a.0.cmp(b.0));
    assert_eq!(changed, want);
    // The book values there are the reference data's defaults.
    let damp = matrix(&r["tables"]["DAMP"]["values"]);
    assert_eq!(book.damping[6].value(0, 1), damp[6][1]);
    assert_eq!(book.damping[2].value(0, 11), damp[2][11]);
    // Nothing else moves.
    assert_eq!(nasa.constants, book.constants);
    assert_eq!(nasa.envelope, book.envelope);
    assert_eq!(nasa.name, book.name);
    // The book variant is the default data.
    assert_eq!(book.with_variant(DataVariant::Book), *book);
    // And the correction shows in the model: Cmq at alpha = -5 deg.
    assert_eq!(nasa.damping[6].eval_1d(-5.0), -5.4);
}

// ----- constants -----

#[test]
fn f16_constants_equal_the_reference() {
    let r = reference();
    let c = &r["constants"];
    let f = |k: &str| c[k].as_f64().unwrap_or_else(|| panic!("constants.{k}"));
    let d = F16Data::embedded();
    let k = &d.constants;
    assert_eq!(k.wing_area_ft2, f("S_ft2"));
    assert_eq!(k.span_ft, f("B_ft"));
    assert_eq!(k.mean_chord_ft, f("CBAR_ft"));
    assert_eq!(k.xcg_ref, f("XCGR_frac_cbar"));
    assert_eq!(k.engine_momentum_slug_ft2_ps, f("HX_slug_ft2_per_s"));
    assert_eq!(k.g_fps2, f("GD_ft_per_s2"));
    assert_eq!(k.inv_mass_per_slug, f("RM_per_slug"));
    assert_eq!(k.jx_slug_ft2, f("Jx_slug_ft2"));
    assert_eq!(k.jy_slug_ft2, f("Jy_slug_ft2"));
    assert_eq!(k.jz_slug_ft2, f("Jz_slug_ft2"));
    assert_eq!(k.jxz_slug_ft2, f("Jxz_slug_ft2"));
    assert_eq!(
        k.rho0_slug_per_ft3,
        c["ADC"]["R0_slug_per_ft3"].as_f64().unwrap()
    );
    for (i, v) in k.c_published_rounded.iter().enumerate() {
        let want = c["C_inertia_published_rounded"][format!("c{}", i + 1)]
            .as_f64()
            .unwrap();
        assert_eq!(*v, want, "c{}", i + 1);
    }
    // Envelope: the ranges quoted in the routine headers.
    let lim = &c["control_limits_informative"];
    let pair = |k: &str| -> [f64; 2] { floats(&lim[k]).try_into().unwrap() };
    assert_eq!(d.envelope.throttle, pair("THTL"));
    assert_eq!(d.envelope.elevator_deg, pair("EL_deg"));
    assert_eq!(d.envelope.aileron_deg, pair("AIL_deg"));
    assert_eq!(d.envelope.rudder_deg, pair("RDR_deg"));
    assert_eq!(d.envelope.alpha_deg, [-10.0, 45.0]);
    assert_eq!(d.envelope.beta_deg, [-30.0, 30.0]);
}

#[test]
fn transport_data_equals_the_reference() {
    let r = reference();
    let t = &r["transport_aircraft"];
    let c = &t["constants"];
    let f = |k: &str| c[k].as_f64().unwrap_or_else(|| panic!("constants.{k}"));
    let d = TransportData::embedded();
    let k = &d.constants;
    assert_eq!(k.wing_area_ft2, f("S_ft2"));
    assert_eq!(k.mean_chord_ft, f("CBAR_ft"));
    assert_eq!(k.mass_slug, f("MASS_slug"));
    assert_eq!(k.iyy_slug_ft2, f("IYY_slug_ft2"));
    assert_eq!(k.static_thrust_lbf, f("TSTAT_lbf"));
    assert_eq!(k.dthrust_dv_lbf_per_fps, f("DTDV_lbf_per_ft_s"));
    assert_eq!(k.thrust_offset_ft, f("ZE_ft"));
    assert_eq!(k.cdcls, f("CDCLS"));
    assert_eq!(k.cla_per_deg, f("CLA_per_deg"));
    assert_eq!(k.cma_per_deg, f("CMA_per_deg"));
    assert_eq!(k.cmde_per_deg, f("CMDE_per_deg"));
    assert_eq!(k.cmq_per_rad, f("CMQ_per_rad"));
    assert_eq!(k.cmadot_per_rad, f("CMADOT_per_rad"));
    assert_eq!(k.cladot_per_rad, f("CLADOT_per_rad"));
    assert_eq!(k.g_fps2, f("GD"));
    // "same ADC as F-16"
    assert_eq!(
        d.rho0_slug_per_ft3,
        r["constants"]["ADC"]["R0_slug_per_ft3"].as_f64().unwrap()
    );
    for (key, cfg) in [
        ("clean (LAND=0)", &d.clean),
        ("landing (LAND=1)", &d.landing),
    ] {
        let j = &t["configs"][key];
        let g = |k: &str| j[k].as_f64().unwrap_or_else(|| panic!("{key}.{k}"));
        assert_eq!(cfg.cl0, g("CL0"), "{key}");
        assert_eq!(cfg.cd0, g("CD0"), "{key}");
        assert_eq!(cfg.cm0, g("CM0"), "{key}");
        assert_eq!(cfg.dcdg, g("DCDG"), "{key}");
        assert_eq!(cfg.dcmg, g("DCMG"), "{key}");
    }
}
