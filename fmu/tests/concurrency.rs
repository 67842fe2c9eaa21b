//! Many instances on many threads (issue 16, item 4): `canBeInstantiatedOnlyOncePerProcess`
//! is false, so 64 instances stepped concurrently from 2 and 4 threads must equal 64
//! sequential runs bit for bit (the memory check is `tests/memory.rs`, a process of its own).
//! The library has no mutable global state: the model tables are built once (`OnceLock`) and
//! never change; everything else lives in an instance. The wall times are printed:
//! `cargo test -p acsim-fmu --test concurrency -- --nocapture`.

mod common;

use std::time::Instant;

use acsim_fmu::fmi2::ffi::*;
use common::Fmu;

const DT: f64 = 0.01;
const STEPS: u32 = 200;
const INSTANCES: usize = 64;

/// Instance `i`'s own flight: its c.g. and elevator offset differ from the others'.
fn setup(i: usize) -> Fmu {
    let fmu = Fmu::new(acsim_fmu::f16(), false);
    fmu.set_real(&["aircraft.xcg"], &[0.25 + 0.002 * i as f64]);
    assert_eq!(fmu.init(), Fmi2Status::Ok);
    let de = fmu.get_real(&["trim.elevator_deg"])[0] + 0.02 * (i % 7) as f64 - 0.06;
    fmu.set_real(&["input.elevator_deg"], &[de]);
    fmu
}

/// One step of `fmu` from step `k`; its states after it.
fn step(fmu: &Fmu, k: u32) -> Vec<f64> {
    assert_eq!(fmu.step(k as f64 * DT, DT), Fmi2Status::Ok);
    fmu.states()
}

fn sequential() -> Vec<Vec<Vec<f64>>> {
    (0..INSTANCES)
        .map(|i| {
            let fmu = setup(i);
            (0..STEPS).map(|k| step(&fmu, k)).collect()
        })
        .collect()
}

/// All instances made first, then stepped round-robin on `threads` threads (instance `i`
/// on thread `i % threads`), every thread interleaving its instances step by step.
fn concurrent(threads: usize) -> Vec<Vec<Vec<f64>>> {
    let mut shares: Vec<Vec<(usize, Fmu)>> = (0..threads).map(|_| Vec::new()).collect();
    for i in 0..INSTANCES {
        shares[i % threads].push((i, setup(i)));
    }
    let handles: Vec<_> = shares
        .into_iter()
        .map(|share| {
            std::thread::spawn(move || {
                let mut out: Vec<(usize, Vec<Vec<f64>>)> =
                    share.iter().map(|(i, _)| (*i, Vec::new())).collect();
                for k in 0..STEPS {
                    for ((_, fmu), (_, rows)) in share.iter().zip(out.iter_mut()) {
                        rows.push(step(fmu, k));
                    }
                }
                out
            })
        })
        .collect();
    let mut all: Vec<(usize, Vec<Vec<f64>>)> = handles
        .into_iter()
        .flat_map(|h| h.join().expect("a stepping thread panicked"))
        .collect();
    all.sort_by_key(|(i, _)| *i);
    all.into_iter().map(|(_, rows)| rows).collect()
}

#[test]
fn sixty_four_instances_on_two_and_four_threads_equal_sequential_runs() {
    let t = Instant::now();
    let serial = sequential();
    let t_serial = t.elapsed().as_secs_f64();
    // The flights differ (the comparison is not of 64 copies of one run).
    assert_ne!(serial[0].last(), serial[1].last());
    assert_ne!(serial[0].last(), serial[7].last());
    for threads in [2, 4] {
        let t = Instant::now();
        let parallel = concurrent(threads);
        let t_parallel = t.elapsed().as_secs_f64();
        assert_eq!(parallel.len(), INSTANCES);
        for (i, (p, s)) in parallel.iter().zip(&serial).enumerate() {
            assert_eq!(p, s, "instance {i} on {threads} threads");
        }
        eprintln!(
            "{INSTANCES} instances x {STEPS} steps: sequential {t_serial:.3} s, \
             {threads} threads {t_parallel:.3} s ({:.2}x)",
            t_serial / t_parallel
        );
    }
}
