//! The batch engine: many episodes of one task stepped on worker threads into the caller's
//! arrays, with Gymnasium's `NEXT_STEP` autoreset. Each row runs the episode engine
//! ([`crate::episode`]) exactly as the single env does, so a batch equals single envs bit
//! for bit.

use acsim::math::cpu::SimdLevel;
use acsim::sim::batch::{step_all, EndDerivatives, BLOCK};
use acsim::{SimError, Simulation, StepStatus, F16};

use crate::config::{Overrides, TaskError, N_RANDOM};
use crate::episode::{Episode, Task};

/// Outputs of a batch call, row-major, one row per env.
pub struct BatchOut<'a> {
    /// Observations, `n × obs_len`.
    pub obs: &'a mut [f32],
    /// Rewards, `n`.
    pub reward: &'a mut [f64],
    /// Terminated flags, `n`.
    pub terminated: &'a mut [bool],
    /// Truncated flags, `n`.
    pub truncated: &'a mut [bool],
    /// Info rows, `n × info_len`.
    pub info: &'a mut [f64],
}

/// Many episodes of one task, stepped in parallel with `NEXT_STEP` autoreset semantics
/// (Gymnasium's `SyncVectorEnv`: an env that ended at step t is reset at step t + 1, with
/// reward 0 and both flags false).
#[derive(Debug)]
pub struct Batch {
    task: Task,
    episodes: Vec<Episode>,
    prev_done: Vec<bool>,
    max_steps: Option<u64>,
    pool: rayon::ThreadPool,
    /// The vector level of the flights' lanes ([`SimdLevel::active`] unless set).
    simd: SimdLevel,
}

impl Batch {
    /// `n` episodes of `task`, reset from `rand` (`n × N_RANDOM`), with a time limit of
    /// `max_steps` agent steps (truncation) and `threads` worker threads.
    pub fn new(
        task: Task,
        n: usize,
        rand: &[f64],
        max_steps: Option<u64>,
        threads: usize,
    ) -> Result<Batch, TaskError> {
        if n == 0 {
            return Err(TaskError::InvalidConfig {
                name: "num_envs",
                value: 0.0,
                problem: "must be at least 1",
            });
        }
        Self::check_rand(rand, n)?;
        let episodes = (0..n)
            .map(|i| {
                task.new_episode(
                    &rand[i * N_RANDOM..(i + 1) * N_RANDOM],
                    &Overrides::default(),
                )
            })
            .collect::<Result<Vec<_>, _>>()?;
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads.max(1))
            .build()
            .map_err(|_| TaskError::InvalidConfig {
                name: "num_threads",
                value: threads as f64,
                problem: "cannot start the worker threads",
            })?;
        Ok(Batch {
            task,
            episodes,
            prev_done: vec![false; n],
            max_steps,
            pool,
            simd: SimdLevel::active(),
        })
    }

    fn check_rand(rand: &[f64], n: usize) -> Result<(), TaskError> {
        if rand.len() != n * N_RANDOM {
            return Err(TaskError::Options(format!(
                "expected {n} × {N_RANDOM} random numbers, got {}",
                rand.len()
            )));
        }
        Ok(())
    }

    /// Number of envs.
    pub fn len(&self) -> usize {
        self.episodes.len()
    }
    /// Always false (a batch has at least one env).
    pub fn is_empty(&self) -> bool {
        self.episodes.is_empty()
    }
    /// The task.
    pub fn task(&self) -> &Task {
        &self.task
    }
    /// The episodes.
    pub fn episodes(&self) -> &[Episode] {
        &self.episodes
    }
    /// The vector level the flights are stepped at.
    pub fn simd(&self) -> SimdLevel {
        self.simd
    }
    /// Step the flights at `level` instead (capped at what the CPU supports; every level
    /// gives the same results).
    pub fn set_simd(&mut self, level: SimdLevel) {
        self.simd = if level.is_supported() {
            level
        } else {
            SimdLevel::detected()
        };
    }
    /// Envs that ended at the last step (they reset at the next).
    pub fn prev_done(&self) -> &[bool] {
        &self.prev_done
    }

    fn check_out(&self, out: &BatchOut<'_>) -> Result<(), TaskError> {
        let n = self.len();
        let k = self.task.kind();
        if out.obs.len() != n * k.obs_len()
            || out.reward.len() != n
            || out.terminated.len() != n
            || out.truncated.len() != n
            || out.info.len() != n * k.info_len()
        {
            return Err(TaskError::Options(
                "output arrays have the wrong size".into(),
            ));
        }
        Ok(())
    }

    /// The overrides of row `i` from a list of none (defaults), one (shared) or `n` (one
    /// per row).
    fn row_overrides(over: &[Overrides], i: usize) -> &Overrides {
        static DEFAULT: std::sync::OnceLock<Overrides> = std::sync::OnceLock::new();
        match over.len() {
            0 => DEFAULT.get_or_init(Overrides::default),
            1 => &over[0],
            _ => &over[i],
        }
    }

    fn check_overrides(over: &[Overrides], n: usize) -> Result<(), TaskError> {
        if over.len() > 1 && over.len() != n {
            return Err(TaskError::Options(format!(
                "expected none, one or {n} sets of reset options, got {}",
                over.len()
            )));
        }
        Ok(())
    }

    /// Reset the envs where `mask` is true (all when `None`) from `rand` (`n × N_RANDOM`,
    /// rows of other envs ignored) and the overrides (none, one shared or one per row),
    /// writing their info rows and every env's observation. Validates everything first: on
    /// error nothing changed.
    pub fn reset(
        &mut self,
        mask: Option<&[bool]>,
        rand: &[f64],
        over: &[Overrides],
        obs: &mut [f32],
        info: &mut [f64],
    ) -> Result<(), TaskError> {
        let n = self.len();
        Self::check_rand(rand, n)?;
        Self::check_overrides(over, n)?;
        let (d, il) = (self.task.kind().obs_len(), self.task.kind().info_len());
        if mask.is_some_and(|m| m.len() != n) || obs.len() != n * d || info.len() != n * il {
            return Err(TaskError::Options(
                "reset mask or output arrays have the wrong size".into(),
            ));
        }
        let selected = |i: usize| mask.is_none_or(|m| m[i]);
        let mut fresh = Vec::new();
        for i in (0..n).filter(|&i| selected(i)) {
            let mut ep = self.episodes[i].clone();
            self.task.reset(
                &mut ep,
                &rand[i * N_RANDOM..(i + 1) * N_RANDOM],
                Self::row_overrides(over, i),
            )?;
            fresh.push((i, ep));
        }
        for (i, ep) in fresh {
            self.task.write_info(&ep, &mut info[i * il..(i + 1) * il]);
            self.episodes[i] = ep;
            self.prev_done[i] = false;
        }
        // Every row: the observation is a function of the episode, reset or not.
        for (ep, o) in self.episodes.iter().zip(obs.chunks_exact_mut(d)) {
            self.task.write_obs(ep, o);
        }
        Ok(())
    }

    /// One step of every env (`actions`: `n × N_ACTIONS`): envs that ended at the previous
    /// step are reset from their row of `rand` and their overrides (`over`: none, or one
    /// per row; e.g. a domain randomization's draw) instead (reward 0, flags false). Actions
    /// and overrides are validated first: on error nothing changed.
    pub fn step(
        &mut self,
        actions: &[f32],
        rand: &[f64],
        over: &[Overrides],
        out: BatchOut<'_>,
    ) -> Result<(), TaskError> {
        let n = self.len();
        let na = self.task.actions().len();
        if actions.len() != n * na {
            return Err(TaskError::Action(format!(
                "actions: expected shape ({n}, {na}), got {} values",
                actions.len()
            )));
        }
        for (i, a) in actions.chunks_exact(na).enumerate() {
            if !self.prev_done[i] {
                self.task.check_action(a, Some(i))?;
            }
        }
        Self::check_rand(rand, n)?;
        self.check_out(&out)?;
        // Overridden autoresets can fail (bad options): do them first, all or nothing; the
        // rows then only write their outputs. Without overrides they cannot fail and run on
        // the worker threads.
        let pre_reset = !over.is_empty();
        if pre_reset {
            if over.len() != n {
                return Err(TaskError::Options(format!(
                    "expected {n} sets of autoreset options, got {}",
                    over.len()
                )));
            }
            let mut fresh = Vec::new();
            for i in (0..n).filter(|&i| self.prev_done[i]) {
                let mut ep = self.episodes[i].clone();
                self.task
                    .reset(&mut ep, &rand[i * N_RANDOM..(i + 1) * N_RANDOM], &over[i])?;
                fresh.push((i, ep));
            }
            for (i, ep) in fresh {
                self.episodes[i] = ep;
            }
        }
        let (d, il) = (self.task.kind().obs_len(), self.task.kind().info_len());
        let rows = chunk_rows(n, self.pool.current_num_threads());
        let simd = self.simd;
        let task = &self.task;
        let max_steps = self.max_steps;
        let chunks = self
            .episodes
            .chunks_mut(rows)
            .zip(self.prev_done.chunks_mut(rows))
            .zip(actions.chunks(rows * na))
            .zip(rand.chunks(rows * N_RANDOM))
            .zip(out.obs.chunks_mut(rows * d))
            .zip(out.reward.chunks_mut(rows))
            .zip(out.terminated.chunks_mut(rows))
            .zip(out.truncated.chunks_mut(rows))
            .zip(out.info.chunks_mut(rows * il))
            .map(
                |((((((((eps, done), act), rnd), obs), rew), term), trunc), info)| Rows {
                    eps,
                    done,
                    act,
                    rnd,
                    out: BatchOut {
                        obs,
                        reward: rew,
                        terminated: term,
                        truncated: trunc,
                        info,
                    },
                },
            );
        if rows >= n {
            chunks.for_each(|c| c.run(task, max_steps, pre_reset, simd));
        } else {
            self.pool.scope(|s| {
                for c in chunks {
                    s.spawn(move |_| c.run(task, max_steps, pre_reset, simd));
                }
            });
        }
        Ok(())
    }
}

/// Fewest envs per thread worth a thread: below it the hand-off to the pool costs more than
/// the thread saves (measured with `env/bench.py`, see the README).
pub const MIN_ROWS_PER_THREAD: usize = 64;

/// Rows per chunk of a step of `n` envs on `threads` threads: one chunk (the caller's thread)
/// while a second thread does not pay, else two chunks per thread (to balance envs that end
/// early), each a whole number of lane blocks.
fn chunk_rows(n: usize, threads: usize) -> usize {
    if threads <= 1 || n < 2 * MIN_ROWS_PER_THREAD {
        return n;
    }
    let chunks = (threads * 2).min(n / MIN_ROWS_PER_THREAD);
    n.div_ceil(chunks).div_ceil(BLOCK) * BLOCK
}

/// One thread's share of a batch step.
struct Rows<'a> {
    eps: &'a mut [Episode],
    done: &'a mut [bool],
    act: &'a [f32],
    rnd: &'a [f64],
    out: BatchOut<'a>,
}

impl Rows<'_> {
    /// Step the rows; rows that ended at the last step are reset here, or were reset
    /// already (`pre_reset`, see [`Batch::step`]). The flights of the rows that step fly
    /// together through the core's batch ([`step_all`]: blocks of lanes at `simd`).
    fn run(self, task: &Task, max_steps: Option<u64>, pre_reset: bool, simd: SimdLevel) {
        let (d, il) = (task.kind().obs_len(), task.kind().info_len());
        let o = self.out;
        let na = task.actions().len();
        let act = |j: usize| &self.act[j * na..(j + 1) * na];
        let mut stepping = Vec::with_capacity(self.eps.len());
        let mut steps_now = vec![false; self.eps.len()];
        for (j, ep) in self.eps.iter_mut().enumerate() {
            if self.done[j] {
                if !pre_reset {
                    // Validated random numbers, no overrides and a sampling box checked in
                    // `Task::new`: this reset cannot fail.
                    let res = task.reset(
                        ep,
                        &self.rnd[j * N_RANDOM..(j + 1) * N_RANDOM],
                        &Overrides::default(),
                    );
                    debug_assert!(res.is_ok(), "autoreset failed: {res:?}");
                }
            } else if task.begin_step(ep, act(j)) {
                stepping.push(j);
                steps_now[j] = true;
            }
        }
        let mut flown: Vec<Option<Result<StepStatus, SimError>>> = vec![None; self.eps.len()];
        let mut ends: Vec<Option<EndDerivatives>> = vec![None; self.eps.len()];
        {
            let mut sims: Vec<&mut Simulation<F16>> = self
                .eps
                .iter_mut()
                .enumerate()
                .filter(|(j, _)| steps_now[*j])
                .map(|(_, ep)| ep.sim_mut())
                .collect();
            step_all(&mut sims, task.dt_s(), simd, |k, r, end| {
                flown[stepping[k]] = Some(r);
                ends[stepping[k]] = end;
            });
        }
        for (j, ep) in self.eps.iter_mut().enumerate() {
            if self.done[j] {
                o.reward[j] = 0.0;
                o.terminated[j] = false;
                o.truncated[j] = false;
            } else {
                let r = task.end_step_with(ep, flown[j].take(), ends[j].take());
                o.reward[j] = r.reward;
                o.terminated[j] = r.terminated;
                o.truncated[j] = max_steps.is_some_and(|m| ep.steps() >= m);
            }
            self.done[j] = o.terminated[j] || o.truncated[j];
            task.write_obs(ep, &mut o.obs[j * d..(j + 1) * d]);
            task.write_info(ep, &mut o.info[j * il..(j + 1) * il]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::TaskConfig;
    use crate::config::N_ACTIONS;
    use crate::episode::test_rand as rand;
    use crate::tasks::TaskKind;

    #[test]
    fn batch_equals_single_episodes() {
        let task = Task::new(TaskKind::HeadingHold, TaskConfig::default()).unwrap();
        let n = 40;
        let r: Vec<f64> = (0..n).flat_map(|i| rand(i as u64)).collect();
        let mut batch = Batch::new(task.clone(), n, &r, Some(7), 2).unwrap();
        let mut singles: Vec<Episode> = (0..n)
            .map(|i| {
                task.new_episode(&rand(i as u64), &Overrides::default())
                    .unwrap()
            })
            .collect();
        let (d, il) = (task.kind().obs_len(), task.kind().info_len());
        let actions: Vec<f32> = (0..n * N_ACTIONS)
            .map(|k| ((k % 7) as f32 - 3.0) / 3.0)
            .collect();
        for _ in 0..10 {
            let (mut obs, mut rew, mut te, mut tr, mut info) = (
                vec![0.0; n * d],
                vec![0.0; n],
                vec![false; n],
                vec![false; n],
                vec![0.0; n * il],
            );
            let prev = batch.prev_done().to_vec();
            batch
                .step(
                    &actions,
                    &r,
                    &[],
                    BatchOut {
                        obs: &mut obs,
                        reward: &mut rew,
                        terminated: &mut te,
                        truncated: &mut tr,
                        info: &mut info,
                    },
                )
                .unwrap();
            for i in 0..n {
                let mut o = vec![0.0; d];
                let reward = if prev[i] {
                    task.reset(&mut singles[i], &rand(i as u64), &Overrides::default())
                        .unwrap();
                    0.0
                } else {
                    task.step(&mut singles[i], &actions[i * 4..i * 4 + 4])
                        .reward
                };
                task.write_obs(&singles[i], &mut o);
                assert_eq!(o, obs[i * d..(i + 1) * d]);
                assert_eq!(reward.to_bits(), rew[i].to_bits());
            }
        }
    }
}
