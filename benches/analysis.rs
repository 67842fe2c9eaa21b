//! Analysis benchmarks: F-16 trim (cold and warm-started) and linearization.
//! Target on the 2-core reference machine: ≤ 2 ms per trim.
//!
//! Besides criterion's report, the run prints the warm/cold trim ratio and the
//! linearization's cost in derivative evaluations (2 × (13 + 4) central differences),
//! all measured in the same run. Run: `cargo bench --bench analysis`.

use std::hint::black_box;

use acsim::linearize::{linearize, DEFAULT_REL_STEP};
use acsim::{trim, trim_from, Aircraft, TrimKind, TrimOptions, TrimTarget, F16};
use criterion::{criterion_group, Criterion};

mod support;
use support::median_ns;

fn bench(c: &mut Criterion) {
    let f16 = F16::new();
    let o = TrimOptions::default();
    let level = TrimTarget::level(502.0, 0.0);
    let turn = level.with_kind(TrimKind::Turn { turn_rate_rps: 0.3 });
    let near = trim(&f16, &TrimTarget::level(492.0, 0.0), &o).unwrap();
    c.bench_function("trim_level_cold", |b| {
        b.iter(|| trim(&f16, black_box(&level), &o).unwrap())
    });
    c.bench_function("trim_level_warm", |b| {
        b.iter(|| trim_from(&f16, black_box(&level), &near, &o).unwrap())
    });
    c.bench_function("trim_turn_cold", |b| {
        b.iter(|| trim(&f16, black_box(&turn), &o).unwrap())
    });
    let p = trim(&f16, &level, &o).unwrap();
    c.bench_function("linearize_13_states", |b| {
        b.iter(|| linearize(&f16, black_box(&p.state), &p.controls, DEFAULT_REL_STEP).unwrap())
    });
}

fn ratios() {
    let f16 = F16::new();
    let o = TrimOptions::default();
    let level = TrimTarget::level(502.0, 0.0);
    let near = trim(&f16, &TrimTarget::level(492.0, 0.0), &o).unwrap();
    let p = trim(&f16, &level, &o).unwrap();
    let cold = median_ns(21, 200, || {
        black_box(trim(&f16, &level, &o).unwrap());
    });
    let warm = median_ns(21, 200, || {
        black_box(trim_from(&f16, &level, &near, &o).unwrap());
    });
    let lin = median_ns(21, 200, || {
        black_box(linearize(&f16, &p.state, &p.controls, DEFAULT_REL_STEP).unwrap());
    });
    let deriv = median_ns(21, 20_000, || {
        black_box(f16.derivatives(black_box(&p.state), &p.controls).unwrap());
    });
    println!("\nratios (same run):");
    println!("  trim cold   {:9.1} us   (target <= 2000 us)", cold / 1e3);
    println!(
        "  trim warm   {:9.1} us   warm/cold = {:.3}",
        warm / 1e3,
        warm / cold
    );
    println!(
        "  linearize   {:9.1} us   = {:.1} derivative evaluations (34 needed)",
        lin / 1e3,
        lin / deriv
    );
}

criterion_group!(benches, bench);

fn main() {
    benches();
    Criterion::default().configure_from_args().final_summary();
    ratios();
}
