//! Shared by the benchmarks: a same-run median timer for the printed ratios.

use std::time::Instant;

/// Median time per call of `f` in ns, over `rounds` rounds of `n` calls.
pub fn median_ns(rounds: usize, n: u32, mut f: impl FnMut()) -> f64 {
    let mut v: Vec<f64> = (0..rounds)
        .map(|_| {
            let t = Instant::now();
            for _ in 0..n {
                f();
            }
            t.elapsed().as_nanos() as f64 / n as f64
        })
        .collect();
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}
