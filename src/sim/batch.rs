//! Many F-16 simulations stepped together: calm-air RK4 flights go through the lane kernel
//! ([`F16::derivatives_lanes`]) in blocks of [`BLOCK`] aircraft stored as structure of
//! arrays, at the CPU's vector level ([`SimdLevel`]); every other flight (turbulence, another
//! integrator, a failing step) takes [`Simulation::step`]. Either way each simulation ends
//! exactly where its own `step` would have taken it, bit for bit: the lanes run the scalar
//! model's arithmetic ([`crate::math::lane`]).

use crate::aircraft::f16_model::kernel::LaneParams;
use crate::aircraft::f16_model::F16;
use crate::error::SimError;
use crate::math::cpu::SimdLevel;
use crate::math::lane::{Lane, Lanes, Mask, MaskN};
use crate::sim::integrators::{rk4_lanes, Integrator};
use crate::sim::simulation::{Simulation, StepStatus};

/// Aircraft per block: the widest level's lanes (AVX-512 runs a block as one vector of 8,
/// AVX2 as two of 4, the baseline as four of 2).
pub const BLOCK: usize = 8;

/// One block's numbers, structure of arrays (`[quantity][lane]`).
struct Block {
    x: [[f64; BLOCK]; 13],
    xcg: [f64; BLOCK],
    wind: [[f64; BLOCK]; 3],
    /// The surfaces at each stage time of the step (`2 n + 1` of them: each sub-step's
    /// start and midpoint, then the end), `[time][channel][lane]`.
    surfaces: Vec<[[f64; BLOCK]; 4]>,
}

/// Step every simulation by `dt_s` — the same results as calling [`Simulation::step`] on
/// each, bit for bit — calling `done(i, result)` for `sims[i]`. Calm-air RK4 flights run in
/// blocks at `level` (capped at what the CPU supports), grouped by their sub-steps and
/// aircraft data; the rest take their own step. Returns how many were stepped in lanes.
pub fn step_all(
    sims: &mut [&mut Simulation<F16>],
    dt_s: f64,
    level: SimdLevel,
    mut done: impl FnMut(usize, Result<StepStatus, SimError>),
) -> usize {
    let level = if level.is_supported() {
        level
    } else {
        SimdLevel::Baseline
    };
    let mut waiting: Vec<usize> = Vec::with_capacity(sims.len());
    for (i, sim) in sims.iter_mut().enumerate() {
        if lane_ready(sim, dt_s) {
            waiting.push(i);
        } else {
            done(i, sim.step(dt_s));
        }
    }
    let mut in_lane_steps = 0;
    let mut group = Vec::with_capacity(waiting.len());
    let mut block: Option<Block> = None;
    while let Some(&first) = waiting.first() {
        // The flights that can share blocks with the first one still waiting.
        let sub = sims[first].sub_steps(dt_s);
        group.clear();
        waiting.retain(|&i| {
            let joins = i == first
                || (sims[i].sub_steps(dt_s) == sub
                    && sims[first].aircraft().same_kernel(sims[i].aircraft()));
            if joins {
                group.push(i);
            }
            !joins
        });
        let (n, h) = sub;
        let b = block.get_or_insert_with(|| Block::new(n));
        b.surfaces.resize(2 * n as usize + 1, [[0.0; BLOCK]; 4]);
        let ac = sims[first].aircraft().clone();
        for rows in group.chunks(BLOCK) {
            in_lane_steps += step_block(sims, rows, b, &ac, dt_s, (n, h), level, &mut done);
        }
    }
    in_lane_steps
}

impl Block {
    fn new(n: u64) -> Block {
        Block {
            x: [[0.0; BLOCK]; 13],
            xcg: [0.0; BLOCK],
            wind: [[0.0; BLOCK]; 3],
            surfaces: vec![[[0.0; BLOCK]; 4]; 2 * n as usize + 1],
        }
    }
}

/// Step the flights `rows` (at most [`BLOCK`]) as one block; the number committed from the
/// lanes (a lane that failed takes its own step, which fails the same way).
#[allow(clippy::too_many_arguments)]
fn step_block(
    sims: &mut [&mut Simulation<F16>],
    rows: &[usize],
    block: &mut Block,
    ac: &F16,
    dt_s: f64,
    (n, h): (u64, f64),
    level: SimdLevel,
    done: &mut impl FnMut(usize, Result<StepStatus, SimError>),
) -> usize {
    // A short block repeats its first row in the spare lanes (their results unused).
    for lane in 0..BLOCK {
        let row = if lane < rows.len() {
            rows[lane]
        } else {
            rows[0]
        };
        load_lane(block, lane, sims[row], h);
    }
    let ok = integrate(level, ac, block, n, h);
    let mut committed = 0;
    for (lane, &i) in rows.iter().enumerate() {
        let sim = &mut *sims[i];
        if !ok[lane] {
            done(i, sim.step(dt_s));
            continue;
        }
        let t_s = sim.time_s();
        let state: [f64; 13] = core::array::from_fn(|k| block.x[k][lane]);
        let end_surfaces =
            (!sim.actuators().is_empty()).then(|| sim.surfaces_after(sim.surfaces(), dt_s));
        done(i, Ok(sim.finish_step(t_s, dt_s, state, end_surfaces)));
        committed += 1;
    }
    committed
}

/// The flight can take the lane path: RK4, calm air, a valid step and not ended.
fn lane_ready(sim: &Simulation<F16>, dt_s: f64) -> bool {
    sim.config().integrator == Integrator::Rk4
        && sim.turbulence().is_none()
        && sim.aircraft().is_calm()
        && sim.check_can_step(dt_s).is_ok()
}

/// Copy one simulation into lane `lane` of the block, with its surfaces at every stage time
/// (the times [`Simulation::step`] evaluates them at).
fn load_lane(b: &mut Block, lane: usize, sim: &Simulation<F16>, h: f64) {
    for (k, v) in sim.state().iter().enumerate() {
        b.x[k][lane] = *v;
    }
    let p: LaneParams<f64> = sim.aircraft().lane_params();
    b.xcg[lane] = p.xcg;
    for k in 0..3 {
        b.wind[k][lane] = p.wind_ned_fps[k];
    }
    let start = *sim.surfaces();
    let direct = sim.actuators().is_empty();
    for (j, s) in b.surfaces.iter_mut().enumerate() {
        // Stage j of sub-step k = j / 2: its start (k h), midpoint (k h + h/2), or the
        // step's end ((k + 1) h, as the next sub-step's start).
        let k = (j / 2) as f64;
        let tau = if j % 2 == 0 { k * h } else { k * h + 0.5 * h };
        let u = if direct {
            start
        } else {
            sim.surfaces_after(&start, tau)
        };
        for c in 0..4 {
            s[c][lane] = u[c];
        }
    }
}

/// Integrate the block's `n` sub-steps of `h` at `level`; the lanes whose every stage was in
/// the model's domain and whose state stayed finite.
fn integrate(level: SimdLevel, ac: &F16, b: &mut Block, n: u64, h: f64) -> [bool; BLOCK] {
    match level {
        #[cfg(target_arch = "x86_64")]
        // SAFETY: `step_all` chose the level only if the CPU supports it.
        SimdLevel::Avx512 => unsafe { integrate_avx512(ac, b, n, h) },
        #[cfg(target_arch = "x86_64")]
        // SAFETY: as above.
        SimdLevel::Avx2 => unsafe { integrate_avx2(ac, b, n, h) },
        _ => integrate_lanes::<2>(ac, b, n, h),
    }
}

/// [`integrate_lanes`] compiled for AVX-512, one block as one 8-lane vector.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx512dq,avx512vl,avx2,avx")]
unsafe fn integrate_avx512(ac: &F16, b: &mut Block, n: u64, h: f64) -> [bool; BLOCK] {
    integrate_lanes::<8>(ac, b, n, h)
}

/// [`integrate_lanes`] compiled for AVX2, one block as two 4-lane vectors.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,avx")]
unsafe fn integrate_avx2(ac: &F16, b: &mut Block, n: u64, h: f64) -> [bool; BLOCK] {
    integrate_lanes::<4>(ac, b, n, h)
}

/// The block as `BLOCK / W` groups of `W` lanes, each through `n` RK4 sub-steps of the lane
/// kernel. Inlined into each dispatch clone, so the whole kernel is compiled for its level.
#[inline(always)]
fn integrate_lanes<const W: usize>(ac: &F16, b: &mut Block, n: u64, h: f64) -> [bool; BLOCK] {
    let mut ok = [false; BLOCK];
    for g in 0..BLOCK / W {
        let lanes = |v: &[f64; BLOCK]| Lanes::<W>(core::array::from_fn(|i| v[g * W + i]));
        let p = LaneParams {
            xcg: lanes(&b.xcg),
            wind_ned_fps: core::array::from_fn(|k| lanes(&b.wind[k])),
        };
        let mut x: [Lanes<W>; 13] = core::array::from_fn(|k| lanes(&b.x[k]));
        let mut valid = MaskN([true; W]);
        let surfaces = &b.surfaces;
        for k in 0..n as usize {
            x = rk4_lanes(
                |stage, xs: &[Lanes<W>; 13]| {
                    let u: [Lanes<W>; 4] =
                        core::array::from_fn(|c| lanes(&surfaces[2 * k + stage][c]));
                    let (xd, _, m) = ac.derivatives_lanes(xs, &u, &p);
                    valid = valid.and(m);
                    xd
                },
                &x,
                h,
            );
            for v in &x {
                valid = valid.and(v.is_finite());
            }
        }
        for (k, v) in x.iter().enumerate() {
            b.x[k][g * W..(g + 1) * W].copy_from_slice(&v.0);
        }
        ok[g * W..(g + 1) * W].copy_from_slice(&valid.0);
    }
    ok
}
