//! Core benchmarks: F-16 derivative evaluation, one RK4 step at 100 Hz, a 60 s flight at
//! 100 Hz. Targets on the 2-core reference machine: derivative ≤ 150 ns, RK4 step ≤ 600 ns.
//!
//! Besides criterion's own report, the run prints ratios against baselines measured in the
//! same run: RK4 step / (4 × derivative) is the integrator's overhead over its four model
//! evaluations, and the 60 s flight / (6000 × RK4 step) the simulation loop's overhead.
//!
//! Run: `cargo bench --bench core`.

use std::hint::black_box;

use acsim::integrators::rk4_step;
use acsim::{Aircraft, SimConfig, Simulation, F16};
use criterion::{criterion_group, Criterion};

mod support;
use support::median_ns;

/// Near the book's nominal trim (502 ft/s, sea level), slightly perturbed so every
/// table lookup and trig term is exercised.
const X0: [f64; 13] = [
    502.0, 0.03691, 0.01, 0.02, 0.03691, 0.1, 0.05, 0.02, -0.01, 0.0, 0.0, 10000.0, 9.0,
];
const U0: [f64; 4] = [0.1385, -0.7588, 0.5, -0.3];

fn bench(c: &mut Criterion) {
    let f16 = F16::new();
    c.bench_function("f16_derivatives", |b| {
        b.iter(|| f16.derivatives(black_box(&X0), black_box(&U0)).unwrap())
    });
    c.bench_function("f16_rk4_step_100hz", |b| {
        b.iter(|| {
            rk4_step(
                |x: &[f64; 13]| f16.derivatives(x, &U0).map(|d| d.state_dot),
                black_box(&X0),
                0.01,
            )
            .unwrap()
        })
    });
    let mut g = c.benchmark_group("flight");
    g.sample_size(20);
    g.bench_function("f16_60s_flight_100hz", |b| {
        b.iter(|| {
            let mut sim = Simulation::new(f16.clone(), X0, U0, 0.0, SimConfig::default()).unwrap();
            for _ in 0..6000 {
                sim.step(0.01).unwrap();
            }
            *sim.state()
        })
    });
    g.finish();
}

fn ratios() {
    let f16 = F16::new();
    let deriv = median_ns(31, 20_000, || {
        black_box(f16.derivatives(black_box(&X0), black_box(&U0)).unwrap());
    });
    let step = median_ns(31, 5_000, || {
        black_box(
            rk4_step(
                |x: &[f64; 13]| f16.derivatives(x, &U0).map(|d| d.state_dot),
                black_box(&X0),
                0.01,
            )
            .unwrap(),
        );
    });
    let flight = median_ns(7, 1, || {
        let mut sim = Simulation::new(f16.clone(), X0, U0, 0.0, SimConfig::default()).unwrap();
        for _ in 0..6000 {
            sim.step(0.01).unwrap();
        }
        black_box(sim.state());
    });
    println!("\nratios (same run):");
    println!("  derivative            {deriv:9.1} ns   (target <= 150 ns)");
    println!("  rk4 step              {step:9.1} ns   (target <= 600 ns)");
    println!("  rk4 step / (4 x deriv) = {:.3}", step / (4.0 * deriv));
    println!("  60 s flight           {:9.3} ms", flight / 1e6);
    println!(
        "  60 s flight / (6000 x rk4 step) = {:.3}",
        flight / (6000.0 * step)
    );
    println!("  60 s flight vs real time: {:.0}x faster", 60e9 / flight);
}

criterion_group!(benches, bench);

fn main() {
    benches();
    Criterion::default().configure_from_args().final_summary();
    ratios();
}
