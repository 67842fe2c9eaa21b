//! 10 000 instantiate/initialize/step/free cycles keep the resident memory flat (issue 16,
//! item 4). A test binary of its own, so that no other test allocates in the process while
//! it measures; the figures are printed: `cargo test -p acsim-fmu --test memory --
//! --nocapture`.

mod common;

use acsim_fmu::fmi2::ffi::*;
use common::Fmu;

/// Resident set size, KiB (`/proc/self/statm`).
fn rss_kib() -> u64 {
    let statm = std::fs::read_to_string("/proc/self/statm").expect("/proc/self/statm");
    let pages: u64 = statm
        .split_whitespace()
        .nth(1)
        .and_then(|p| p.parse().ok())
        .expect("statm's resident field");
    pages * 4
}

#[test]
fn ten_thousand_instantiate_step_free_cycles_keep_memory_flat() {
    let cycle = || {
        let fmu = Fmu::new(acsim_fmu::f16(), false);
        assert_eq!(fmu.init(), Fmi2Status::Ok);
        assert_eq!(fmu.step(0.0, 0.01), Fmi2Status::Ok);
        drop(fmu); // fmi2FreeInstance
    };
    for _ in 0..200 {
        cycle();
    }
    let before = rss_kib();
    for _ in 0..10_000 {
        cycle();
    }
    let after = rss_kib();
    eprintln!(
        "RSS before 10 000 cycles {before} KiB, after {after} KiB ({:+} KiB)",
        after as i64 - before as i64
    );
    assert!(
        after < before + 1024,
        "RSS grew from {before} KiB to {after} KiB over 10 000 cycles"
    );
}
