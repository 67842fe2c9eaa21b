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
use crate::math::lane::{Lane, Mask};
use crate::model::aircraft::Derivatives;
use crate::sim::integrators::{rk4_lanes, Integrator, LaneRhs};
use crate::sim::simulation::{Simulation, StepStatus};

/// Aircraft per block: the widest level's lanes (AVX-512 runs a block as one vector of 8,
/// AVX2 as two of 4, the baseline as four of 2).
pub const BLOCK: usize = 8;

/// One block's numbers, structure of arrays (`[quantity][lane]`).
struct Block {
    x: [[f64; BLOCK]; 13],
    /// The derivative and outputs at the step's end (state and surfaces), per lane.
    end_xd: [[f64; BLOCK]; 13],
    end_y: [[f64; BLOCK]; 6],
    /// The lanes whose end derivative is defined.
    end_ok: [bool; BLOCK],
    xcg: [f64; BLOCK],
    wind: [[f64; BLOCK]; 3],
    /// The surfaces at each stage time of the step (`2 n + 1` of them: each sub-step's
    /// start and midpoint, then the end), then those committed at the step's end (`dt`,
    /// which `n h` may miss by an ulp), `[time][channel][lane]`.
    surfaces: Vec<[[f64; BLOCK]; 4]>,
}

/// The derivative and outputs of a flight at the end of its step.
pub type EndDerivatives = Derivatives<[f64; 13], [f64; 6]>;

/// Step every simulation by `dt_s` — the same results as calling [`Simulation::step`] on
/// each, bit for bit — calling `done(i, result, end)` for `sims[i]`, where `end` is
/// [`Simulation::derivatives`] after the step when the lanes computed it (a flight that took
/// its own step gets `None`). Calm-air RK4 flights run in blocks at `level` (capped at what
/// the CPU supports), grouped by their sub-steps and aircraft data; the rest take their own
/// step. Returns how many were stepped in lanes.
pub fn step_all(
    sims: &mut [&mut Simulation<F16>],
    dt_s: f64,
    level: SimdLevel,
    mut done: impl FnMut(usize, Result<StepStatus, SimError>, Option<EndDerivatives>),
) -> usize {
    let level = supported(level);
    let mut waiting: Vec<usize> = Vec::with_capacity(sims.len());
    for (i, sim) in sims.iter_mut().enumerate() {
        if lane_ready(sim, dt_s) {
            waiting.push(i);
        } else {
            done(i, sim.step(dt_s), None);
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
        b.surfaces.resize(2 * n as usize + 2, [[0.0; BLOCK]; 4]);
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
            end_xd: [[0.0; BLOCK]; 13],
            end_y: [[0.0; BLOCK]; 6],
            end_ok: [false; BLOCK],
            xcg: [0.0; BLOCK],
            wind: [[0.0; BLOCK]; 3],
            surfaces: vec![[[0.0; BLOCK]; 4]; 2 * n as usize + 2],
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
    done: &mut impl FnMut(usize, Result<StepStatus, SimError>, Option<EndDerivatives>),
) -> usize {
    if rows.len() == 1 {
        // One flight gains nothing from the lanes: its own step is the same arithmetic.
        done(rows[0], sims[rows[0]].step(dt_s), None);
        return 0;
    }
    // A short block repeats its first row in the spare lanes (their results unused).
    for lane in 0..BLOCK {
        let row = if lane < rows.len() {
            rows[lane]
        } else {
            rows[0]
        };
        load_lane(block, lane, sims[row], h, dt_s);
    }
    let ok = integrate(level, ac, block, n, h);
    let mut committed = 0;
    for (lane, &i) in rows.iter().enumerate() {
        let sim = &mut *sims[i];
        if !ok[lane] {
            done(i, sim.step(dt_s), None);
            continue;
        }
        let t_s = sim.time_s();
        let state: [f64; 13] = core::array::from_fn(|k| block.x[k][lane]);
        // The committed surfaces: the block's last row, surfaces_after(start, dt) already.
        let end = &block.surfaces[block.surfaces.len() - 1];
        let end_surfaces =
            (!sim.actuators().is_empty()).then(|| core::array::from_fn(|c| end[c][lane]));
        let status = sim.finish_step(t_s, dt_s, state, end_surfaces);
        let end = block.end_ok[lane].then(|| Derivatives {
            state_dot: core::array::from_fn(|k| block.end_xd[k][lane]),
            outputs: core::array::from_fn(|k| block.end_y[k][lane]),
        });
        done(i, Ok(status), end);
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
fn load_lane(b: &mut Block, lane: usize, sim: &Simulation<F16>, h: f64, dt_s: f64) {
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
    let last = b.surfaces.len() - 1;
    for (j, s) in b.surfaces.iter_mut().enumerate() {
        // Stage j of sub-step k = j / 2: its start (k h), midpoint (k h + h/2), or the
        // step's end ((k + 1) h, as the next sub-step's start); the last row is the end as
        // committed (dt).
        let k = (j / 2) as f64;
        let tau = if j == last {
            dt_s
        } else if j % 2 == 0 {
            k * h
        } else {
            k * h + 0.5 * h
        };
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

/// `fn $name(level, args…)`: the generic `$lanes::<L>(args…)` compiled three times — for
/// AVX-512 (8 lanes), AVX2 (4) and baseline x86-64 (SSE2, 2) — and the clone for `level`
/// called. The generic code is `#[inline(always)]` down to the lane operations
/// ([`crate::math::simd_x86`]), so each clone's whole kernel is compiled for its instructions.
macro_rules! dispatch {
    ($(#[$doc:meta])* fn $name:ident => $lanes:ident($($a:ident: $t:ty),*) -> $r:ty) => {
        $(#[$doc])*
        fn $name(level: SimdLevel, $($a: $t),*) -> $r {
            #[cfg(target_arch = "x86_64")]
            {
                use crate::math::simd_x86::{F64x2, F64x4, F64x8};
                #[target_feature(enable = "avx512f,avx512dq,avx512vl,avx2,avx")]
                fn avx512($($a: $t),*) -> $r {
                    $lanes::<F64x8>($($a),*)
                }
                #[target_feature(enable = "avx2,avx")]
                fn avx2($($a: $t),*) -> $r {
                    $lanes::<F64x4>($($a),*)
                }
                match level {
                    // SAFETY: the callers pass a level only if the CPU supports it.
                    SimdLevel::Avx512 => unsafe { avx512($($a),*) },
                    // SAFETY: as above.
                    SimdLevel::Avx2 => unsafe { avx2($($a),*) },
                    SimdLevel::Baseline => $lanes::<F64x2>($($a),*),
                }
            }
            #[cfg(not(target_arch = "x86_64"))]
            {
                let _ = level;
                $lanes::<crate::math::lane::Lanes<2>>($($a),*)
            }
        }
    };
}

dispatch! {
    /// Integrate the block's `n` sub-steps of `h` at `level`; the lanes whose every stage
    /// was in the model's domain and whose state stayed finite.
    fn integrate => integrate_lanes(ac: &F16, b: &mut Block, n: u64, h: f64) -> [bool; BLOCK]
}

dispatch! {
    /// The derivative and outputs of the block's states under its first stage's surfaces
    /// at `level`, into `xd` and `y`; the lanes where it is defined.
    fn derive => derive_lanes(
        ac: &F16,
        b: &Block,
        xd: &mut [[f64; BLOCK]; 13],
        y: &mut [[f64; BLOCK]; 6]
    ) -> [bool; BLOCK]
}

/// Group `g` (of [`Lane::LANES`] lanes) of every row of `rows`.
#[cfg_attr(not(debug_assertions), inline(always))]
fn groups<L: Lane, const R: usize>(rows: &[[f64; BLOCK]; R], g: usize) -> [L; R] {
    let w = L::LANES;
    let mut r = [L::splat(0.0); R];
    for (k, v) in r.iter_mut().enumerate() {
        *v = L::load(&rows[k][g * w..]);
    }
    r
}

/// Write `v` to group `g` of every row of `rows`.
#[cfg_attr(not(debug_assertions), inline(always))]
fn put_groups<L: Lane, const R: usize>(rows: &mut [[f64; BLOCK]; R], g: usize, v: &[L; R]) {
    let w = L::LANES;
    for (row, x) in rows.iter_mut().zip(v) {
        x.store(&mut row[g * w..]);
    }
}

/// The block's lane parameters of group `g`.
#[cfg_attr(not(debug_assertions), inline(always))]
fn params<L: Lane>(b: &Block, g: usize) -> LaneParams<L> {
    LaneParams {
        xcg: L::load(&b.xcg[g * L::LANES..]),
        wind_ned_fps: groups(&b.wind, g),
    }
}

/// The block's derivative, `BLOCK / LANES` groups of lanes.
#[cfg_attr(not(debug_assertions), inline(always))]
fn derive_lanes<L: Lane>(
    ac: &F16,
    b: &Block,
    xd: &mut [[f64; BLOCK]; 13],
    y: &mut [[f64; BLOCK]; 6],
) -> [bool; BLOCK] {
    let mut ok = [false; BLOCK];
    for g in 0..BLOCK / L::LANES {
        let x: [L; 13] = groups(&b.x, g);
        let u: [L; 4] = groups(&b.surfaces[0], g);
        let (d, o, m) = ac.derivatives_lanes(&x, &u, &params(b, g));
        put_groups(xd, g, &d);
        put_groups(y, g, &o);
        m.write(&mut ok[g * L::LANES..]);
    }
    ok
}

/// The lane kernel's rates at a stage of a block group's sub-step, the surfaces taken from
/// the block, and the lanes' validity gathered on the way.
struct BlockRhs<'a, L: Lane> {
    ac: &'a F16,
    p: LaneParams<L>,
    surfaces: &'a [[[f64; BLOCK]; 4]],
    group: usize,
    sub_step: usize,
    valid: L::Mask,
}

impl<L: Lane> LaneRhs<L, 13> for BlockRhs<'_, L> {
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn rates(&mut self, stage: usize, x: &[L; 13]) -> [L; 13] {
        let u = groups(&self.surfaces[2 * self.sub_step + stage], self.group);
        let (xd, _, m) = self.ac.derivatives_lanes(x, &u, &self.p);
        self.valid = self.valid.and(m);
        xd
    }
}

/// The block as `BLOCK / LANES` groups of lanes, each through `n` RK4 sub-steps of the lane
/// kernel. Inlined into each dispatch clone, so the whole kernel is compiled for its level.
#[cfg_attr(not(debug_assertions), inline(always))]
fn integrate_lanes<L: Lane>(ac: &F16, b: &mut Block, n: u64, h: f64) -> [bool; BLOCK] {
    let mut ok = [false; BLOCK];
    for g in 0..BLOCK / L::LANES {
        let mut x: [L; 13] = groups(&b.x, g);
        let all = L::splat(0.0).ge(L::splat(0.0));
        let mut rhs = BlockRhs {
            ac,
            p: params(b, g),
            surfaces: &b.surfaces,
            group: g,
            sub_step: 0,
            valid: all,
        };
        for k in 0..n as usize {
            rhs.sub_step = k;
            x = rk4_lanes(&mut rhs, &x, h);
            for v in &x {
                rhs.valid = rhs.valid.and(v.is_finite());
            }
        }
        put_groups(&mut b.x, g, &x);
        rhs.valid.write(&mut ok[g * L::LANES..]);
        // The derivative at the step's end, for the caller's outputs: what
        // `Simulation::derivatives` gives after the commit.
        let u: [L; 4] = groups(&b.surfaces[b.surfaces.len() - 1], g);
        let (d, y, m) = ac.derivatives_lanes(&x, &u, &rhs.p);
        put_groups(&mut b.end_xd, g, &d);
        put_groups(&mut b.end_y, g, &y);
        m.write(&mut b.end_ok[g * L::LANES..]);
    }
    ok
}

/// A batch call's inputs do not fit together, or a row is outside the model's domain.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum BatchError {
    /// An input or output slice has the wrong length.
    #[error("{what}: expected {expected} rows, got {got}")]
    Length {
        /// Which slice.
        what: &'static str,
        /// Rows expected (the states' count).
        expected: usize,
        /// Rows given.
        got: usize,
    },
    /// The model is not defined at a row (the first such row).
    #[error("row {row}: {source}")]
    Model {
        /// The row.
        row: usize,
        /// Why.
        #[source]
        source: crate::error::ModelError,
    },
}

/// The derivative and outputs of `ac` at each row `(x[i], u[i])` into `out[i]` — what
/// [`crate::Aircraft::derivatives`] gives, bit for bit — in blocks of lanes at `level`
/// (capped at what the CPU supports). On error `out` may be partly written.
pub fn derivatives_all(
    ac: &F16,
    x: &[[f64; 13]],
    u: &[[f64; 4]],
    level: SimdLevel,
    out: &mut [([f64; 13], [f64; 6])],
) -> Result<(), BatchError> {
    use crate::model::aircraft::Aircraft;
    for (what, got) in [("controls", u.len()), ("out", out.len())] {
        if got != x.len() {
            return Err(BatchError::Length {
                what,
                expected: x.len(),
                got,
            });
        }
    }
    let scalar = |i: usize| {
        ac.derivatives(&x[i], &u[i])
            .map(|d| (d.state_dot, d.outputs))
            .map_err(|source| BatchError::Model { row: i, source })
    };
    if !ac.is_calm() {
        for (i, o) in out.iter_mut().enumerate() {
            *o = scalar(i)?;
        }
        return Ok(());
    }
    let level = supported(level);
    let mut b = Block::new(0);
    let p = ac.lane_params();
    b.xcg = [p.xcg; BLOCK];
    for k in 0..3 {
        b.wind[k] = [p.wind_ned_fps[k]; BLOCK];
    }
    let (mut xd, mut y) = ([[0.0; BLOCK]; 13], [[0.0; BLOCK]; 6]);
    for start in (0..x.len()).step_by(BLOCK) {
        let rows = start..(start + BLOCK).min(x.len());
        if rows.len() == 1 {
            // One row gains nothing from the lanes: the scalar is the same arithmetic.
            out[start] = scalar(start)?;
            continue;
        }
        for lane in 0..BLOCK {
            let i = if start + lane < rows.end {
                start + lane
            } else {
                start
            };
            for (row, v) in b.x.iter_mut().zip(&x[i]) {
                row[lane] = *v;
            }
            for (row, v) in b.surfaces[0].iter_mut().zip(&u[i]) {
                row[lane] = *v;
            }
        }
        let ok = derive(level, ac, &b, &mut xd, &mut y);
        for (lane, i) in rows.enumerate() {
            out[i] = if ok[lane] {
                (
                    core::array::from_fn(|k| xd[k][lane]),
                    core::array::from_fn(|k| y[k][lane]),
                )
            } else {
                // The scalar derivative fails where a lane does, and says why.
                scalar(i)?
            };
        }
    }
    Ok(())
}

/// `level` if the CPU supports it, else the baseline.
fn supported(level: SimdLevel) -> SimdLevel {
    if level.is_supported() {
        level
    } else {
        SimdLevel::Baseline
    }
}
