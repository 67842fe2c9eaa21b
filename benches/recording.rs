//! Cost of recording a flight: a 60 s F-16 flight at 100 Hz alone, with its `Trajectory`
//! recorded, and with that trajectory written to an `.rrd` file (column-wise), measured in
//! the same run and printed as ratios to the bare flight.
//!
//! Run: `cargo bench --features rerun --bench recording`.

use std::hint::black_box;
use std::time::Instant;

use acsim::{recording, SimConfig, Simulation, Trajectory, F16};

const X0: [f64; 13] = [
    600.0, 0.0361, 0.0, 0.0, 0.0361, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 10000.0, 14.05,
];
const U0: [f64; 4] = [0.2165, -1.86, 0.0, 0.0];

fn fly(record: bool) -> Trajectory {
    let f16 = F16::new().with_xcg(0.3).unwrap();
    let mut sim = Simulation::new(f16.clone(), X0, U0, 0.0, SimConfig::default()).unwrap();
    let mut traj = Trajectory::new(&f16);
    for k in 0..6000 {
        let mut u = U0;
        u[2] = if (1500..1650).contains(&k) { -3.0 } else { 0.0 };
        sim.set_controls(u).unwrap();
        sim.step(0.01).unwrap();
        if record {
            traj.record(&sim).unwrap();
        }
    }
    black_box(traj)
}

fn median_ms(rounds: usize, mut f: impl FnMut()) -> f64 {
    let mut v: Vec<f64> = (0..rounds)
        .map(|_| {
            let t = Instant::now();
            f();
            t.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let dir = std::env::temp_dir().join(format!("acsim-bench-rrd-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("flight.rrd");
    let bare = median_ms(11, || {
        fly(false);
    });
    let with_traj = median_ms(11, || {
        fly(true);
    });
    let traj = fly(true);
    let write = median_ms(11, || {
        recording::save_trajectory(&path, &traj, "acsim-bench").unwrap();
    });
    let size = std::fs::metadata(&path).map(|m| m.len()).unwrap_or(0);
    println!("60 s F-16 flight at 100 Hz (6000 steps), medians of 11 runs:");
    println!("  flight alone                 {bare:8.2} ms");
    println!(
        "  flight + Trajectory::record  {with_traj:8.2} ms   ratio {:.2}",
        with_traj / bare
    );
    println!(
        "  save_trajectory (.rrd)       {write:8.2} ms   ratio to flight {:.2}",
        write / bare
    );
    println!(
        "  flight + record + .rrd       {:8.2} ms   ratio {:.2}   ({:.1} us per sample, file {:.1} MB)",
        with_traj + write,
        (with_traj + write) / bare,
        write * 1e3 / 6000.0,
        size as f64 / 1e6
    );
    let _ = std::fs::remove_dir_all(&dir);
}
