//! What a task provides to the episode engine: the [`TaskDef`] trait, the task's bookkeeping
//! of an episode ([`Goal`]), its reward table ([`RewardTerm`]) and the pieces every task
//! shares (the common observation block, angle wrapping, the reset sampler).

use core::f64::consts::PI;

use crate::config::{Reason, TaskError, MAX_TARGET, MAX_TERMS, N_STATES};

/// Number of attitude commands per episode of the attitude task (cycled).
pub const N_COMMANDS: usize = 8;
/// Number of waypoints of the waypoint task.
pub const N_WAYPOINTS: usize = 4;

/// The observation entries every task starts with, filled by the engine.
pub const COMMON_OBS: [&str; 15] = [
    "vt_error",
    "alpha",
    "beta",
    "sin_phi",
    "cos_phi",
    "theta",
    "p",
    "q",
    "r",
    "h_dot",
    "power",
    "prev_elevator",
    "prev_aileron",
    "prev_rudder",
    "prev_throttle",
];

/// A task's observation names: [`COMMON_OBS`] followed by the task's own entries.
macro_rules! obs_names {
    ($($extra:literal),*) => {
        &[
            "vt_error", "alpha", "beta", "sin_phi", "cos_phi", "theta", "p", "q", "r", "h_dot",
            "power", "prev_elevator", "prev_aileron", "prev_rudder", "prev_throttle", $($extra),*
        ]
    };
}
pub(crate) use obs_names;

/// How a reward term is computed from its error.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RewardKind {
    /// `+weight` every step.
    Alive,
    /// `−weight · min(|error| / scale, 1)`.
    Penalty,
    /// `+weight · clip(error / scale, −1, 1)` with a scale known only in flight.
    Progress,
    /// `+weight` when an event happens.
    Bonus,
}

impl RewardKind {
    /// The kind's name (`alive`, `penalty`, `progress`, `bonus`).
    pub fn name(self) -> &'static str {
        match self {
            RewardKind::Alive => "alive",
            RewardKind::Penalty => "penalty",
            RewardKind::Progress => "progress",
            RewardKind::Bonus => "bonus",
        }
    }
}

/// One row of a task's reward table: the reward is the sum of the terms, each in
/// `info["reward_<name>"]`. The docstrings render from these rows.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RewardTerm {
    /// Term name.
    pub name: &'static str,
    /// How it is computed.
    pub kind: RewardKind,
    /// Weight (the term's largest magnitude).
    pub weight: f64,
    /// Error at which a penalty saturates, in [`RewardTerm::unit`] (rad for angles; NaN
    /// when the term has no fixed scale).
    pub scale: f64,
    /// Unit of the error and the scale (`""` for a ratio).
    pub unit: &'static str,
    /// The error the term measures, as the docstring writes it.
    pub error: &'static str,
}

impl RewardTerm {
    /// The `alive` term: `weight` every step.
    pub const fn alive(weight: f64) -> RewardTerm {
        RewardTerm {
            name: "alive",
            kind: RewardKind::Alive,
            weight,
            scale: f64::NAN,
            unit: "",
            error: "",
        }
    }

    /// A penalty term saturating at `scale` (`unit`).
    pub const fn penalty(
        name: &'static str,
        weight: f64,
        error: &'static str,
        scale: f64,
        unit: &'static str,
    ) -> RewardTerm {
        RewardTerm {
            name,
            kind: RewardKind::Penalty,
            weight,
            scale,
            unit,
            error,
        }
    }

    /// The `smoothness` term every task has: the mean absolute action change per step,
    /// saturating at 0.25.
    pub const fn smoothness(weight: f64) -> RewardTerm {
        RewardTerm::penalty("smoothness", weight, "mean |a − a_prev|", 0.25, "")
    }

    /// The term's value at `error` (ignored by [`RewardKind::Alive`]; 1 or 0 for a
    /// [`RewardKind::Bonus`]).
    #[inline]
    pub fn value(&self, error: f64) -> f64 {
        match self.kind {
            RewardKind::Alive => self.weight,
            RewardKind::Penalty => -self.weight * (error.abs() / self.scale).min(1.0),
            RewardKind::Progress => self.weight * error.clamp(-1.0, 1.0),
            RewardKind::Bonus => self.weight * error,
        }
    }
}

/// A task's declared layout: observation entries, reward table and targets.
#[derive(Debug, Clone, Copy)]
pub struct Layout {
    /// The task's name (`altitude_hold`, ...).
    pub name: &'static str,
    /// Observation entries, index by index ([`COMMON_OBS`] first).
    pub obs_names: &'static [&'static str],
    /// The reward table; the reward is the sum of its terms.
    pub rewards: &'static [RewardTerm],
    /// The task's current targets (`info["target"]`), with units.
    pub target_names: &'static [&'static str],
    /// How many targets `reset(options={"target": ...})` may set (the first ones).
    pub settable_targets: usize,
}

/// The task's bookkeeping of one episode: targets, and the command or waypoint sequence.
/// Plain data; tasks use the parts they need.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Goal {
    /// The current targets (`info["target"]`), in the task's target order.
    pub target: [f64; MAX_TARGET],
    /// Attitude commands `(phi_rad, theta_rad)`.
    pub commands: [[f64; 2]; N_COMMANDS],
    /// Commands in use.
    pub n_commands: usize,
    /// Waypoints `(north_ft, east_ft, alt_ft)`.
    pub waypoints: [[f64; 3]; N_WAYPOINTS],
    /// Waypoints in use.
    pub n_waypoints: usize,
    /// Waypoints reached so far.
    pub wp_index: usize,
    /// Horizontal distance to the current waypoint at the last step, ft.
    pub prev_dist_ft: f64,
}

impl Default for Goal {
    fn default() -> Self {
        Goal {
            target: [0.0; MAX_TARGET],
            commands: [[0.0; 2]; N_COMMANDS],
            n_commands: N_COMMANDS,
            waypoints: [[0.0; 3]; N_WAYPOINTS],
            n_waypoints: N_WAYPOINTS,
            wp_index: 0,
            prev_dist_ft: 0.0,
        }
    }
}

/// Uniform perturbations of a reset: `(2·rand[i] − 1) · half · scale`.
#[derive(Debug, Clone, Copy)]
pub struct Sampler<'a> {
    /// The reset's uniforms in `[0, 1)`.
    pub rand: &'a [f64],
    /// `reset_noise_scale`.
    pub scale: f64,
}

impl Sampler<'_> {
    /// Uniform in `±half · scale` around 0 from `rand[i]`.
    #[inline]
    pub fn u(&self, i: usize, half: f64) -> f64 {
        (2.0 * self.rand[i] - 1.0) * half * self.scale
    }
}

/// What the engine knows of a step when it asks the task for its reward errors.
#[derive(Debug, Clone, Copy)]
pub struct StepInfo<'a> {
    /// Why the step ended the episode, as far as the engine knows ([`Reason::Running`]: it
    /// did not).
    pub reason: Reason,
    /// State after the step (13, core units).
    pub x: &'a [f64; N_STATES],
    /// Mean absolute change of the (clipped) actions.
    pub dact: f64,
    /// Airspeed error against [`TaskDef::vt_ref`], ft/s.
    pub vt_err_fps: f64,
    /// Trim airspeed, ft/s.
    pub trim_vt_fps: f64,
    /// Agent step, s.
    pub dt_s: f64,
}

/// One flight task: its layout, reset sampling, targets, reward and task observations. The
/// engine ([`crate::episode`]) does everything else, the same for every task.
pub trait TaskDef: Sync + Send + core::fmt::Debug {
    /// The task's declared layout.
    fn layout(&self) -> &'static Layout;
    /// The task's name.
    fn name(&self) -> &'static str {
        self.layout().name
    }
    /// Observation entries.
    fn obs_names(&self) -> &'static [&'static str] {
        self.layout().obs_names
    }
    /// The reward table.
    fn rewards(&self) -> &'static [RewardTerm] {
        self.layout().rewards
    }
    /// The targets.
    fn target_names(&self) -> &'static [&'static str] {
        self.layout().target_names
    }
    /// How many targets `reset(options={"target": ...})` may set.
    fn settable_targets(&self) -> usize {
        self.layout().settable_targets
    }
    /// Draw the goal of a new episode starting at `x` (entries 10.. of the sampler's
    /// uniforms are the task's).
    fn sample(&self, x: &[f64; N_STATES], trim: &[f64; N_STATES], s: &Sampler, goal: &mut Goal);
    /// Set the attitude commands from `reset(options={"commands": ...})`.
    fn set_commands(&self, _goal: &mut Goal, _commands: &[[f64; 2]]) -> Result<(), TaskError> {
        Err(TaskError::Options(format!(
            "the {} task takes no `commands`",
            self.name()
        )))
    }
    /// Set the waypoints from `reset(options={"waypoints": ...})`.
    fn set_waypoints(&self, _goal: &mut Goal, _waypoints: &[[f64; 3]]) -> Result<(), TaskError> {
        Err(TaskError::Options(format!(
            "the {} task takes no `waypoints`",
            self.name()
        )))
    }
    /// Refresh time-varying targets after `steps` agent steps of `dt_s`.
    fn update_target(&self, _goal: &mut Goal, _steps: u64, _dt_s: f64) {}
    /// Refresh the bookkeeping that follows the state (after a reset and every step).
    fn track(&self, _x: &[f64; N_STATES], _goal: &mut Goal) {}
    /// The airspeed the first observation and the airspeed terms measure against, ft/s.
    fn vt_ref(&self, _goal: &Goal, trim_vt_fps: f64) -> f64 {
        trim_vt_fps
    }
    /// The errors of a step's reward terms (`errors`, in [`TaskDef::rewards`] order; the
    /// engine applies the table's weights and scales); returns the termination reason,
    /// `step.reason` unless the task ends the episode itself.
    fn errors(&self, step: &StepInfo, goal: &mut Goal, errors: &mut [f64; MAX_TERMS]) -> Reason;
    /// Write the task's observation entries (after [`COMMON_OBS`]), unclipped.
    fn write_obs(&self, x: &[f64; N_STATES], goal: &Goal, v: &mut [f64]);
}

/// `a` wrapped to `(−π, π]`.
pub fn wrap_pi(a: f64) -> f64 {
    let r = (a + PI).rem_euclid(2.0 * PI) - PI;
    if r <= -PI {
        r + 2.0 * PI
    } else {
        r
    }
}

/// All entries finite.
pub fn all_finite(v: &[f64]) -> bool {
    v.iter().all(|x| x.is_finite())
}

/// Replace the first rows of `dst` with `rows` (1 to `N` finite rows) and return how many
/// are in use; otherwise the error says `` `{what}` must be 1 to N finite {row}``.
pub fn set_rows<const K: usize, const N: usize>(
    dst: &mut [[f64; K]; N],
    rows: &[[f64; K]],
    what: &str,
    row: &str,
) -> Result<usize, TaskError> {
    if rows.is_empty() || rows.len() > N || !rows.iter().all(|r| all_finite(r)) {
        return Err(TaskError::Options(format!(
            "`{what}` must be 1 to {N} finite {row}"
        )));
    }
    dst[..rows.len()].copy_from_slice(rows);
    Ok(rows.len())
}
