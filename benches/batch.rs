//! The lane kernel (issue 17): per-aircraft cost of the F-16 derivative and of one RK4 step
//! (100 Hz, one sub-step, no actuators) in the batch at 1, 8 and 1024 aircraft for every
//! SIMD level this CPU has, against the scalar path (`Aircraft::derivatives`;
//! `Simulation::step` + `Simulation::derivatives`, since a batch step also returns the
//! derivative at the step's end) measured in the same run.
//!
//! Targets (2-core AVX-512 reference machine): batch RK4 ≤ 200 ns per aircraft on one thread;
//! scalar derivative ≤ 127 ns and RK4 ≤ 520 ns.
//!
//! Run: `cargo bench --bench batch` (criterion's report, then the same-run ratios).

use std::hint::black_box;

use acsim::math::cpu::SimdLevel;
use acsim::sim::batch::{derivatives_all, step_all};
use acsim::{Aircraft, SimConfig, Simulation, F16};
use criterion::{criterion_group, Criterion};

mod support;
use support::median_ns;

/// Near the book's nominal trim, perturbed per aircraft so lanes differ.
fn state(i: usize) -> [f64; 13] {
    let d = i as f64 * 1e-3;
    [
        502.0 + d,
        0.03691 + 0.1 * d,
        0.01,
        0.02,
        0.03691,
        0.1,
        0.05,
        0.02,
        -0.01,
        0.0,
        0.0,
        10000.0,
        9.0 + d,
    ]
}
const U0: [f64; 4] = [0.1385, -0.7588, 0.5, -0.3];

fn fleet(n: usize) -> Vec<Simulation<F16>> {
    (0..n)
        .map(|i| Simulation::new(F16::new(), state(i), U0, 0.0, SimConfig::default()).unwrap())
        .collect()
}

/// ns per aircraft of one batch RK4 step of `n` aircraft at `level`.
fn batch_step_ns(n: usize, level: SimdLevel, rounds: usize) -> f64 {
    let start = fleet(n);
    let mut sims = start.clone();
    let reps = (20_000 / n).max(1) as u32;
    median_ns(rounds, reps, || {
        let mut refs: Vec<&mut Simulation<F16>> = sims.iter_mut().collect();
        step_all(&mut refs, 0.01, level, |_, r, _| {
            black_box(r).unwrap();
        });
        // Back to the start before the flights leave the envelope.
        if sims[0].time_s() > 5.0 {
            sims.clone_from(&start);
        }
    }) / n as f64
}

/// ns per aircraft of the derivative of `n` aircraft at `level`.
fn batch_deriv_ns(n: usize, level: SimdLevel, rounds: usize) -> f64 {
    let f16 = F16::new();
    let x: Vec<[f64; 13]> = (0..n).map(state).collect();
    let u = vec![U0; n];
    let mut out = vec![([0.0; 13], [0.0; 6]); n];
    let reps = (50_000 / n).max(1) as u32;
    median_ns(rounds, reps, || {
        derivatives_all(&f16, black_box(&x), &u, level, &mut out).unwrap();
    }) / n as f64
}

fn bench(c: &mut Criterion) {
    let levels: Vec<SimdLevel> = SimdLevel::ALL
        .into_iter()
        .filter(|l| l.is_supported())
        .collect();
    let mut g = c.benchmark_group("batch_rk4_step");
    for &level in &levels {
        for n in [8usize, 1024] {
            let start = fleet(n);
            let mut sims = start.clone();
            g.bench_function(format!("{level}/{n}"), |b| {
                b.iter(|| {
                    let mut refs: Vec<&mut Simulation<F16>> = sims.iter_mut().collect();
                    step_all(&mut refs, 0.01, level, |_, r, _| {
                        black_box(r).unwrap();
                    });
                    if sims[0].time_s() > 5.0 {
                        sims.clone_from(&start);
                    }
                })
            });
        }
    }
    g.finish();
    let mut g = c.benchmark_group("batch_derivative");
    let f16 = F16::new();
    for &level in &levels {
        for n in [8usize, 1024] {
            let x: Vec<[f64; 13]> = (0..n).map(state).collect();
            let u = vec![U0; n];
            let mut out = vec![([0.0; 13], [0.0; 6]); n];
            g.bench_function(format!("{level}/{n}"), |b| {
                b.iter(|| derivatives_all(&f16, black_box(&x), &u, level, &mut out).unwrap())
            });
        }
    }
    g.finish();
}

fn ratios() {
    let f16 = F16::new();
    let x0 = state(0);
    let deriv = median_ns(31, 20_000, || {
        black_box(f16.derivatives(black_box(&x0), black_box(&U0)).unwrap());
    });
    let mut sim = fleet(1).remove(0);
    let snapshot = sim.clone();
    // The batch step also hands back the derivative at the step's end (what the env needs
    // for its outputs), so the scalar baseline is the step plus that derivative.
    let step = median_ns(31, 2_000, || {
        black_box(sim.step(0.01).unwrap());
        black_box(sim.derivatives().unwrap());
        if sim.time_s() > 10.0 {
            sim = snapshot.clone();
        }
    });
    println!("\nratios (same run; per aircraft):");
    println!("  scalar derivative {deriv:8.1} ns (target <= 127 ns)");
    println!("  scalar RK4 step + end derivative {step:8.1} ns (step target <= 520 ns)");
    println!(
        "  {:>9} {:>6} {:>12} {:>10} {:>12} {:>10}",
        "level", "N", "deriv ns", "vs scalar", "RK4 ns", "vs scalar"
    );
    for level in SimdLevel::ALL {
        if !level.is_supported() {
            println!("  {level:>9}  skipped: this CPU lacks it");
            continue;
        }
        for n in [1usize, 8, 1024] {
            let d = batch_deriv_ns(n, level, 15);
            let s = batch_step_ns(n, level, 15);
            println!(
                "  {:>9} {n:6} {d:12.1} {:9.2}x {s:12.1} {:9.2}x",
                level.name(),
                deriv / d,
                step / s
            );
        }
    }
    println!("(batch RK4 target: <= 200 ns per aircraft with AVX-512 on one thread)");
}

criterion_group!(benches, bench);

fn main() {
    benches();
    Criterion::default().configure_from_args().final_summary();
    ratios();
}
