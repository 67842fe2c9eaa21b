//! Cost of one `fmi2DoStep` at 100 Hz (one RK4 sub-step) called through the exported C
//! function, next to the native `Simulation::step` it forwards to; also a full master cycle
//! (set 4 inputs, step, get 13 states). Prints the FMU/native ratios measured in this run.
//!
//! `cargo bench -p acsim-fmu --bench do_step`

#[path = "../tests/common/mod.rs"]
mod common;

use std::hint::black_box;
use std::time::{Duration, Instant};

use acsim::{Simulation, F16};
use acsim_fmu::export::{fmi2DoStep, fmi2GetReal, fmi2SetReal};
use acsim_fmu::fmi2::ffi::{Fmi2Status, FMI2_TRUE};
use common::Fmu;
use criterion::{criterion_group, Criterion};

const DT: f64 = 0.01;

fn native() -> Simulation<F16> {
    common::native_f16()
}

fn fmu() -> Fmu {
    let f = Fmu::new(acsim_fmu::f16(), false);
    assert_eq!(f.init(), Fmi2Status::Ok);
    f
}

struct Cycle {
    f: Fmu,
    k: u64,
    inputs: [u32; 4],
    states: Vec<u32>,
    u: [f64; 4],
    x: Vec<f64>,
}

impl Cycle {
    fn new() -> Cycle {
        let f = fmu();
        let inputs = common::INPUTS.map(|n| f.vr(n));
        let states: Vec<u32> = f.state_names().iter().map(|n| f.vr(n)).collect();
        let u: Vec<f64> = f.get_real(&common::TRIMS);
        Cycle {
            f,
            k: 0,
            inputs,
            x: vec![0.0; states.len()],
            states,
            u: u.try_into().unwrap(),
        }
    }
    #[inline]
    fn step(&mut self) {
        let s = unsafe { fmi2DoStep(self.f.c, self.k as f64 * DT, DT, FMI2_TRUE) };
        debug_assert_eq!(s, Fmi2Status::Ok);
        self.k += 1;
        black_box(s);
    }
    #[inline]
    fn full(&mut self) {
        unsafe { fmi2SetReal(self.f.c, self.inputs.as_ptr(), 4, self.u.as_ptr()) };
        self.step();
        unsafe {
            fmi2GetReal(
                self.f.c,
                self.states.as_ptr(),
                self.states.len(),
                self.x.as_mut_ptr(),
            )
        };
        black_box(&self.x);
    }
}

fn benches(c: &mut Criterion) {
    let mut g = c.benchmark_group("step_100hz_rk4");
    let mut sim = native();
    g.bench_function("native Simulation::step", |b| {
        b.iter(|| black_box(sim.step(black_box(DT)).unwrap()))
    });
    let mut cy = Cycle::new();
    g.bench_function("fmi2DoStep", |b| b.iter(|| cy.step()));
    let mut cy = Cycle::new();
    g.bench_function("fmi2SetReal(4) + fmi2DoStep + fmi2GetReal(13)", |b| {
        b.iter(|| cy.full())
    });
    g.finish();
}

criterion_group! {
    name = group;
    config = Criterion::default().warm_up_time(Duration::from_millis(500)).measurement_time(Duration::from_secs(2));
    targets = benches
}

/// ns per call of `f`, best of 5 runs of `n` calls.
fn ns_per(n: u32, mut f: impl FnMut()) -> f64 {
    (0..5)
        .map(|_| {
            let t = Instant::now();
            for _ in 0..n {
                f();
            }
            t.elapsed().as_secs_f64() * 1e9 / n as f64
        })
        .fold(f64::INFINITY, f64::min)
}

fn main() {
    group();
    Criterion::default().configure_from_args().final_summary();
    let n = 100_000;
    let mut sim = native();
    let native_ns = ns_per(n, || {
        black_box(sim.step(DT).unwrap());
    });
    let mut cy = Cycle::new();
    let step_ns = ns_per(n, || cy.step());
    let mut cy = Cycle::new();
    let full_ns = ns_per(n, || cy.full());
    println!("\nratios (best of 5 x {n} steps, this run):");
    println!("  native Simulation::step            {native_ns:8.1} ns  1.00");
    println!(
        "  fmi2DoStep                         {step_ns:8.1} ns  {:.2} x native",
        step_ns / native_ns
    );
    println!(
        "  set 4 + fmi2DoStep + get 13        {full_ns:8.1} ns  {:.2} x native",
        full_ns / native_ns
    );
    println!(
        "  target: fmi2DoStep <= 1000 ns: {}",
        if step_ns <= 1000.0 { "met" } else { "NOT met" }
    );
}
