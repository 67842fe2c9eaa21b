//! Issue-7 benchmarks: the quaternion flat-Earth and round-Earth derivatives against the
//! book's Euler form, and a simulated second with actuators and turbulence against a plain
//! one — each printed as a ratio to its baseline measured in the same run.
//!
//! Run: `cargo bench --bench earth`.

use std::hint::black_box;

use acsim::actuator::f16_actuators;
use acsim::flat_quaternion::FlatQuaternion;
use acsim::round_earth::RoundEarth;
use acsim::turbulence::{Dryden, Severity};
use acsim::{Aircraft, SimConfig, Simulation, F16};
use criterion::{criterion_group, Criterion};

mod support;
use support::median_ns;

const X0: [f64; 13] = [
    502.0, 0.03691, 0.01, 0.02, 0.03691, 0.1, 0.05, 0.02, -0.01, 0.0, 0.0, 10000.0, 9.0,
];
const U0: [f64; 4] = [0.1385, -0.7588, 0.5, -0.3];

fn models() -> (
    F16,
    FlatQuaternion<F16>,
    [f64; 14],
    RoundEarth<F16>,
    [f64; 15],
) {
    let f16 = F16::new();
    let fq = FlatQuaternion::new(f16.clone());
    let xq = FlatQuaternion::<F16>::from_euler_state(&X0);
    let re = RoundEarth::new(f16.clone());
    let xr = re.state_from_flat(&X0, 45.0, 10.0, 0.0).unwrap();
    (f16, fq, xq, re, xr)
}

fn one_second(actuators: bool, turbulence: bool) -> [f64; 13] {
    let mut sim = Simulation::new(F16::new(), X0, U0, 0.0, SimConfig::default()).unwrap();
    if actuators {
        sim.set_actuators(f16_actuators()).unwrap();
    }
    if turbulence {
        let d = Dryden::new(Severity::Moderate, 30.0, 1).unwrap();
        sim.set_turbulence(Some(d)).unwrap();
    }
    for _ in 0..100 {
        sim.step(0.01).unwrap();
    }
    *sim.state()
}

fn bench(c: &mut Criterion) {
    let (f16, fq, xq, re, xr) = models();
    c.bench_function("f16_euler_derivatives", |b| {
        b.iter(|| f16.derivatives(black_box(&X0), black_box(&U0)).unwrap())
    });
    c.bench_function("f16_quaternion_derivatives", |b| {
        b.iter(|| fq.derivatives(black_box(&xq), black_box(&U0)).unwrap())
    });
    c.bench_function("f16_round_earth_derivatives", |b| {
        b.iter(|| re.derivatives(black_box(&xr), black_box(&U0)).unwrap())
    });
    let mut g = c.benchmark_group("one_second_100hz");
    g.bench_function("plain", |b| b.iter(|| one_second(false, false)));
    g.bench_function("actuators", |b| b.iter(|| one_second(true, false)));
    g.bench_function("actuators_turbulence", |b| {
        b.iter(|| one_second(true, true))
    });
    g.finish();
}

fn ratios() {
    let (f16, fq, xq, re, xr) = models();
    let euler = median_ns(31, 20_000, || {
        black_box(f16.derivatives(black_box(&X0), black_box(&U0)).unwrap());
    });
    let quat = median_ns(31, 20_000, || {
        black_box(fq.derivatives(black_box(&xq), black_box(&U0)).unwrap());
    });
    let round = median_ns(31, 10_000, || {
        black_box(re.derivatives(black_box(&xr), black_box(&U0)).unwrap());
    });
    let plain = median_ns(11, 20, || {
        black_box(one_second(false, false));
    });
    let act = median_ns(11, 20, || {
        black_box(one_second(true, false));
    });
    let turb = median_ns(11, 20, || {
        black_box(one_second(true, true));
    });
    println!("\nratios (same run):");
    println!("  derivative, Euler (book)    {euler:8.1} ns");
    println!(
        "  derivative, quaternion      {quat:8.1} ns   ({:.2}x Euler)",
        quat / euler
    );
    println!(
        "  derivative, round Earth     {round:8.1} ns   ({:.2}x Euler)",
        round / euler
    );
    println!("  1 s at 100 Hz, plain        {:8.1} us", plain / 1e3);
    println!(
        "  1 s, actuators              {:8.1} us   ({:.2}x plain)",
        act / 1e3,
        act / plain
    );
    println!(
        "  1 s, actuators + turbulence {:8.1} us   ({:.2}x plain)",
        turb / 1e3,
        turb / plain
    );
}

criterion_group!(benches, bench);

fn main() {
    benches();
    Criterion::default().configure_from_args().final_summary();
    ratios();
}
