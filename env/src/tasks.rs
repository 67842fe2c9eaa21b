//! The four flight tasks of the Gymnasium envs — observation, reward, termination and reset
//! sampling — written once and shared by the single env and the native vector env.
//!
//! Pure Rust, no pyo3: the bindings (`single.rs`, `vector.rs`) only move numbers in and out.
//! Randomness stays at the edge: a reset takes [`N_RANDOM`] uniform numbers in `[0, 1)` drawn
//! by the caller (Python's `np_random`), so the same seed gives the same episode bit for bit,
//! whichever env, thread or batch position runs it.
//!
//! Units: the core's (ft, ft/s, rad, deg for surfaces); observations are normalized as
//! listed in [`TaskKind::obs_names`] and documented in each env's docstring.

use core::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

use acsim::actuator::f16_actuators;
use acsim::f16_model::{ctrl, POWER};
use acsim::rigid_body::idx;
use acsim::turbulence::{Dryden, Severity};
use acsim::{
    trim, Aircraft, EnvelopePolicy, Integrator, SimConfig, SimError, Simulation, StepStatus,
    TrimError, TrimOptions, TrimTarget, VarKind, F16,
};

/// Number of actions: elevator, aileron, rudder, throttle (in this order), each in `[-1, 1]`.
pub const N_ACTIONS: usize = 4;
/// Uniform random numbers in `[0, 1)` a reset consumes.
pub const N_RANDOM: usize = 32;
/// Observations are clipped to `[-OBS_CLIP, OBS_CLIP]` (the declared observation space).
pub const OBS_CLIP: f32 = 10.0;
/// Number of attitude commands per episode of the attitude task (cycled).
pub const N_COMMANDS: usize = 8;
/// Number of waypoints of the waypoint task.
pub const N_WAYPOINTS: usize = 4;
/// Horizontal distance at which a waypoint counts as reached, ft.
pub const WAYPOINT_RADIUS_FT: f64 = 1500.0;
/// Reward for reaching a waypoint (the `waypoint` term).
pub const WAYPOINT_BONUS: f64 = 10.0;
/// Duration of one attitude command, s.
pub const COMMAND_PERIOD_S: f64 = 5.0;
/// Task flight envelope: airspeed range, ft/s.
pub const VT_RANGE_FPS: [f64; 2] = [150.0, 1500.0];
/// Task flight envelope: altitude range, ft (below the floor is a crash).
pub const ALT_RANGE_FT: [f64; 2] = [0.0, 45_000.0];

const N_STATES: usize = 13;
const N_CONTROLS: usize = 4;
const N_OUTPUTS: usize = acsim::f16_model::OUTPUT_INFO.len();
const MAX_TARGET: usize = 4;
const MAX_TERMS: usize = 5;
/// The two reset uniforms (`rand[30]`, `rand[31]`, unused by the samplers) that make the
/// turbulence seed: the gusts follow from `reset(seed=...)` like everything else.
const TURBULENCE_SEED_RAND: [usize; 2] = [30, 31];

/// Offsets of the blocks of an info row (see [`Task::write_info`]).
pub mod info_layout {
    use super::{N_CONTROLS, N_OUTPUTS, N_STATES};
    /// Time, s.
    pub const T_S: usize = 0;
    /// State (13, core units).
    pub const STATE: usize = 1;
    /// Control commands (4).
    pub const CONTROLS: usize = STATE + N_STATES;
    /// Surface positions the aircraft sees (4): the actuator states, or the commands
    /// without actuators.
    pub const SURFACES: usize = CONTROLS + N_CONTROLS;
    /// Outputs (6, `acsim.OUTPUT_NAMES`).
    pub const OUTPUTS: usize = SURFACES + N_CONTROLS;
    /// Targets, then reward terms, then the termination reason.
    pub const TARGET: usize = OUTPUTS + N_OUTPUTS;
}

/// Why an episode ended (`info["termination_reason"]`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[repr(u8)]
pub enum Reason {
    /// Still flying.
    #[default]
    Running = 0,
    /// Altitude below the floor of [`ALT_RANGE_FT`].
    Crash = 1,
    /// Left the data envelope (α, β) or the task envelope (airspeed, altitude ceiling).
    Envelope = 2,
    /// The equations left their domain (e.g. |θ| → 90°) or the state became non-finite.
    Domain = 3,
    /// Task completed (all waypoints reached).
    Success = 4,
}

/// Names of [`Reason`] values, by code.
pub const REASON_NAMES: [&str; 5] = ["running", "crash", "envelope", "domain", "success"];

/// Which task.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TaskKind {
    /// Hold a target altitude (and the trim airspeed, wings level).
    AltitudeHold,
    /// Hold heading, altitude and airspeed targets.
    HeadingHold,
    /// Track roll and pitch commands that change every [`COMMAND_PERIOD_S`].
    AttitudeTracking,
    /// Fly through [`N_WAYPOINTS`] waypoints in order.
    Waypoints,
}

const COMMON_OBS: [&str; 15] = [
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

macro_rules! obs_names {
    ($($extra:literal),*) => {
        &[
            "vt_error", "alpha", "beta", "sin_phi", "cos_phi", "theta", "p", "q", "r", "h_dot",
            "power", "prev_elevator", "prev_aileron", "prev_rudder", "prev_throttle", $($extra),*
        ]
    };
}

impl TaskKind {
    /// All tasks, in registration order.
    pub const ALL: [TaskKind; 4] = [
        TaskKind::AltitudeHold,
        TaskKind::HeadingHold,
        TaskKind::AttitudeTracking,
        TaskKind::Waypoints,
    ];

    /// The task's name (`altitude_hold`, `heading_hold`, `attitude_tracking`, `waypoints`).
    pub fn name(self) -> &'static str {
        match self {
            TaskKind::AltitudeHold => "altitude_hold",
            TaskKind::HeadingHold => "heading_hold",
            TaskKind::AttitudeTracking => "attitude_tracking",
            TaskKind::Waypoints => "waypoints",
        }
    }

    /// The task of a name, if any.
    pub fn from_name(name: &str) -> Option<TaskKind> {
        TaskKind::ALL.into_iter().find(|k| k.name() == name)
    }

    /// Observation entries, index by index.
    pub fn obs_names(self) -> &'static [&'static str] {
        match self {
            TaskKind::AltitudeHold => obs_names!("alt_error"),
            TaskKind::HeadingHold => {
                obs_names!("alt_error", "sin_heading_error", "cos_heading_error")
            }
            TaskKind::AttitudeTracking => {
                obs_names!("roll_error", "pitch_error", "roll_command", "pitch_command")
            }
            TaskKind::Waypoints => obs_names!(
                "alt_error",
                "sin_bearing_error",
                "cos_bearing_error",
                "distance",
                "waypoints_left"
            ),
        }
    }

    /// Reward terms (`info["reward_<name>"]`); the reward is their sum.
    pub fn reward_terms(self) -> &'static [&'static str] {
        match self {
            TaskKind::AltitudeHold => &["alive", "altitude", "airspeed", "roll", "smoothness"],
            TaskKind::HeadingHold => &["alive", "heading", "altitude", "airspeed", "smoothness"],
            TaskKind::AttitudeTracking => &["alive", "roll", "pitch", "sideslip", "smoothness"],
            TaskKind::Waypoints => &["alive", "progress", "altitude", "smoothness", "waypoint"],
        }
    }

    /// The task's current targets (`info["target"]`), with units.
    pub fn target_names(self) -> &'static [&'static str] {
        match self {
            TaskKind::AltitudeHold => &["alt_ft", "vt_fps"],
            TaskKind::HeadingHold => &["psi_rad", "alt_ft", "vt_fps"],
            TaskKind::AttitudeTracking => &["phi_rad", "theta_rad"],
            TaskKind::Waypoints => &["north_ft", "east_ft", "alt_ft", "index"],
        }
    }

    /// Length of the observation vector.
    pub fn obs_len(self) -> usize {
        self.obs_names().len()
    }

    /// Length of one info row (see [`Task::write_info`]).
    pub fn info_len(self) -> usize {
        info_layout::TARGET + self.target_names().len() + self.reward_terms().len() + 1
    }
}

/// Settings of a task (the env constructors' arguments).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TaskConfig {
    /// Agent (action) rate, Hz.
    pub agent_hz: f64,
    /// Internal RK4 rate, Hz (sub-steps per agent step = `sim_hz / agent_hz`, rounded up).
    pub sim_hz: f64,
    /// c.g. position, fraction of c̄.
    pub xcg: f64,
    /// Airspeed of the trimmed starting condition, ft/s.
    pub trim_vt_fps: f64,
    /// Altitude of the trimmed starting condition, ft.
    pub trim_alt_ft: f64,
    /// Scale of the random perturbations at reset (0: start exactly at trim, targets fixed).
    pub reset_noise_scale: f64,
    /// Fly the book's surface actuators ([`f16_actuators`]: first-order lags 1/20.2 s with
    /// position and rate limits); off: the surfaces follow the actions instantly.
    pub actuators: bool,
}

impl Default for TaskConfig {
    fn default() -> Self {
        TaskConfig {
            agent_hz: 10.0,
            sim_hz: 100.0,
            // Statically stable: at the book's 0.35 the open-loop F-16 diverges slowly in pitch.
            xcg: 0.3,
            trim_vt_fps: 500.0,
            trim_alt_ft: 10_000.0,
            reset_noise_scale: 1.0,
            actuators: true,
        }
    }
}

/// Why a task could not be built, reset or stepped (all are bad input: Python `ValueError`).
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum TaskError {
    /// A setting is out of range.
    #[error("`{name}` = {value}: {problem}")]
    InvalidConfig {
        /// Setting name.
        name: &'static str,
        /// Its value.
        value: f64,
        /// What is wrong.
        problem: &'static str,
    },
    /// The starting condition cannot be trimmed.
    #[error("trimming the starting condition: {0}")]
    Trim(#[from] TrimError),
    /// An action array is malformed.
    #[error("{0}")]
    Action(String),
    /// A reset override is invalid.
    #[error("reset options: {0}")]
    Options(String),
    /// No task of that name.
    #[error(
        "unknown task `{0}` (expected altitude_hold, heading_hold, attitude_tracking or waypoints)"
    )]
    UnknownTask(String),
}

/// Overrides of a reset (from `reset(options=...)`), applied after sampling.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Overrides {
    /// Initial state entries, physical units (core state order).
    pub state: [Option<f64>; N_STATES],
    /// Initial controls, physical units (core control order).
    pub controls: [Option<f64>; N_CONTROLS],
    /// Targets in [`TaskKind::target_names`] order (altitude, heading, airspeed tasks).
    pub target: [Option<f64>; MAX_TARGET],
    /// Attitude commands `(phi_rad, theta_rad)`, cycled every [`COMMAND_PERIOD_S`].
    pub commands: Option<Vec<[f64; 2]>>,
    /// Waypoints `(north_ft, east_ft, alt_ft)`.
    pub waypoints: Option<Vec<[f64; 3]>>,
    /// Steady wind, NED, ft/s (the air mass's velocity; calm air when `None`).
    pub wind_ned_fps: Option<[f64; 3]>,
    /// Dryden turbulence severity (none when `None`); the seed comes from the reset's
    /// random numbers.
    pub turbulence: Option<Severity>,
}

impl Overrides {
    /// True when nothing is overridden.
    pub fn is_empty(&self) -> bool {
        *self == Overrides::default()
    }
}

/// One episode: the aircraft in flight and the task's bookkeeping. Plain data (`Clone`).
#[derive(Debug, Clone)]
pub struct Episode {
    sim: Simulation<F16>,
    target: [f64; MAX_TARGET],
    commands: [[f64; 2]; N_COMMANDS],
    n_commands: usize,
    waypoints: [[f64; 3]; N_WAYPOINTS],
    n_waypoints: usize,
    wp_index: usize,
    prev_dist_ft: f64,
    prev_action: [f32; N_ACTIONS],
    terms: [f64; MAX_TERMS],
    reason: Reason,
    steps: u64,
}

impl Episode {
    /// Agent steps since the reset.
    pub fn steps(&self) -> u64 {
        self.steps
    }
    /// Why the episode ended ([`Reason::Running`] while it goes on).
    pub fn reason(&self) -> Reason {
        self.reason
    }
    /// The simulation.
    pub fn sim(&self) -> &Simulation<F16> {
        &self.sim
    }
}

/// The result of one agent step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepOutcome {
    /// Reward (the sum of the reward terms).
    pub reward: f64,
    /// Crash, envelope exit, domain exit or success.
    pub terminated: bool,
}

/// A task: aircraft, settings and the trimmed starting condition. Immutable, shared by all
/// episodes (`Sync`).
#[derive(Debug, Clone)]
pub struct Task {
    kind: TaskKind,
    config: TaskConfig,
    aircraft: F16,
    sim_config: SimConfig,
    dt_s: f64,
    trim_state: [f64; N_STATES],
    trim_controls: [f64; N_CONTROLS],
    /// Half-ranges of elevator, aileron, rudder (deg) and the throttle range, from the data
    /// envelope, in action order.
    surface_lo: [f64; N_ACTIONS],
    surface_hi: [f64; N_ACTIONS],
    state_limits: Vec<(usize, f64, f64)>,
}

fn wrap_pi(a: f64) -> f64 {
    let r = (a + PI).rem_euclid(2.0 * PI) - PI;
    if r <= -PI {
        r + 2.0 * PI
    } else {
        r
    }
}

fn penalty(weight: f64, error: f64, scale: f64) -> f64 {
    -weight * (error.abs() / scale).min(1.0)
}

/// Core control index of each action.
const ACTION_TO_CONTROL: [usize; N_ACTIONS] =
    [ctrl::ELEVATOR, ctrl::AILERON, ctrl::RUDDER, ctrl::THROTTLE];
const ACTION_NAMES: [&str; N_ACTIONS] = ["elevator", "aileron", "rudder", "throttle"];

impl Task {
    /// Build a task: validates the settings and trims the starting condition (wings level).
    pub fn new(kind: TaskKind, config: TaskConfig) -> Result<Task, TaskError> {
        let bad = |name, value, problem| {
            Err(TaskError::InvalidConfig {
                name,
                value,
                problem,
            })
        };
        if !(config.agent_hz.is_finite() && config.agent_hz > 0.0 && config.agent_hz <= 1000.0) {
            return bad("agent_hz", config.agent_hz, "must be in (0, 1000] Hz");
        }
        if !(config.sim_hz.is_finite()
            && config.sim_hz >= config.agent_hz
            && config.sim_hz <= 10_000.0)
        {
            return bad(
                "sim_hz",
                config.sim_hz,
                "must be finite, >= agent_hz and <= 10000 Hz",
            );
        }
        if !(config.reset_noise_scale.is_finite() && config.reset_noise_scale >= 0.0) {
            return bad(
                "reset_noise_scale",
                config.reset_noise_scale,
                "must be finite and >= 0",
            );
        }
        if !(config.trim_alt_ft.is_finite()
            && config.trim_alt_ft > ALT_RANGE_FT[0]
            && config.trim_alt_ft < ALT_RANGE_FT[1])
        {
            return bad(
                "trim_alt_ft",
                config.trim_alt_ft,
                "must be within the task envelope (0, 45000) ft",
            );
        }
        if !(config.trim_vt_fps.is_finite()
            && config.trim_vt_fps > VT_RANGE_FPS[0]
            && config.trim_vt_fps < VT_RANGE_FPS[1])
        {
            return bad(
                "trim_vt_fps",
                config.trim_vt_fps,
                "must be within the task envelope (150, 1500) ft/s",
            );
        }
        let aircraft = F16::new()
            .with_xcg(config.xcg)
            .map_err(|_| TaskError::InvalidConfig {
                name: "xcg",
                value: config.xcg,
                problem: "must be a finite fraction of the mean chord in [0, 1]",
            })?;
        let point = trim(
            &aircraft,
            &TrimTarget::level(config.trim_vt_fps, config.trim_alt_ft),
            &TrimOptions::default(),
        )?;
        // Every reset draw must be a valid state (a vector env's autoreset cannot fail): check
        // the corners of the sampling box against the equations' domain.
        let s = config.reset_noise_scale;
        let x = point.state;
        let deg = PI / 180.0;
        if x[idx::VT] - 50.0 * s <= 0.0
            || x[idx::THETA].abs() + 3.0 * deg * s >= FRAC_PI_2
            || x[idx::BETA].abs() + deg * s >= FRAC_PI_2
            || x[idx::ALT] - 1000.0 * s <= acsim::f16_model::MIN_ALT_FT
            || x[idx::ALT] + 1000.0 * s >= acsim::atmosphere::MAX_ALT_FT
        {
            return bad(
                "reset_noise_scale",
                s,
                "too large for this trim: reset draws would leave the equations' domain",
            );
        }
        let mut surface_lo = [0.0; N_ACTIONS];
        let mut surface_hi = [0.0; N_ACTIONS];
        let mut state_limits = Vec::new();
        for lim in aircraft.envelope() {
            match lim.var {
                VarKind::Control(c) => {
                    let a = ACTION_TO_CONTROL.iter().position(|&k| k == c).unwrap_or(0);
                    surface_lo[a] = lim.min;
                    surface_hi[a] = lim.max;
                }
                VarKind::State(s) => state_limits.push((s, lim.min, lim.max)),
                // The F-16's envelope has no output limits; the task's own checks are above.
                VarKind::Output(_) => {}
            }
        }
        let sim_config = SimConfig {
            integrator: Integrator::Rk4,
            max_step_s: 1.0 / config.sim_hz,
            envelope_policy: EnvelopePolicy::Report,
            // The task checks the floor itself (a crash), so the simulation never stops.
            ground_alt_ft: None,
        };
        Ok(Task {
            kind,
            config,
            aircraft,
            sim_config,
            dt_s: 1.0 / config.agent_hz,
            trim_state: point.state,
            trim_controls: point.controls,
            surface_lo,
            surface_hi,
            state_limits,
        })
    }

    /// The task kind.
    pub fn kind(&self) -> TaskKind {
        self.kind
    }
    /// The settings.
    pub fn config(&self) -> &TaskConfig {
        &self.config
    }
    /// Agent step, s.
    pub fn dt_s(&self) -> f64 {
        self.dt_s
    }
    /// The trimmed starting state and controls.
    pub fn trim_point(&self) -> ([f64; N_STATES], [f64; N_CONTROLS]) {
        (self.trim_state, self.trim_controls)
    }

    /// Physical controls (core order) for an action (already validated, clipped here).
    pub fn controls_for(&self, action: &[f32]) -> [f64; N_CONTROLS] {
        let mut u = [0.0; N_CONTROLS];
        for a in 0..N_ACTIONS {
            let v = f64::from(action[a].clamp(-1.0, 1.0));
            let (lo, hi) = (self.surface_lo[a], self.surface_hi[a]);
            u[ACTION_TO_CONTROL[a]] = lo + (v + 1.0) * 0.5 * (hi - lo);
        }
        u
    }

    /// The action that commands controls `u` (inverse of [`Task::controls_for`]).
    pub fn action_for(&self, u: &[f64; N_CONTROLS]) -> [f32; N_ACTIONS] {
        let mut a = [0.0f32; N_ACTIONS];
        for k in 0..N_ACTIONS {
            let (lo, hi) = (self.surface_lo[k], self.surface_hi[k]);
            a[k] = ((u[ACTION_TO_CONTROL[k]] - lo) / (hi - lo) * 2.0 - 1.0).clamp(-1.0, 1.0) as f32;
        }
        a
    }

    /// Check one action: length [`N_ACTIONS`], all finite. `row` names it in a batch.
    pub fn check_action(action: &[f32], row: Option<usize>) -> Result<(), TaskError> {
        let at = |k: usize| match row {
            Some(r) => format!("actions[{r}, {k}]"),
            None => format!("action[{k}]"),
        };
        if action.len() != N_ACTIONS {
            return Err(TaskError::Action(format!(
                "{}: expected {N_ACTIONS} values (elevator, aileron, rudder, throttle), got {}",
                if row.is_some() {
                    "actions row"
                } else {
                    "action"
                },
                action.len()
            )));
        }
        if let Some(k) = action.iter().position(|v| !v.is_finite()) {
            return Err(TaskError::Action(format!(
                "{} ({}) is {}: actions must be finite numbers in [-1, 1]",
                at(k),
                ACTION_NAMES[k],
                action[k]
            )));
        }
        Ok(())
    }

    /// A new episode, reset with `rand` (at least [`N_RANDOM`] uniforms in `[0, 1)`).
    pub fn new_episode(&self, rand: &[f64], over: &Overrides) -> Result<Episode, TaskError> {
        let sim = Simulation::new(
            self.aircraft.clone(),
            self.trim_state,
            self.trim_controls,
            0.0,
            self.sim_config,
        )
        .map_err(|e| TaskError::Options(e.to_string()))?;
        let mut ep = Episode {
            sim,
            target: [0.0; MAX_TARGET],
            commands: [[0.0; 2]; N_COMMANDS],
            n_commands: N_COMMANDS,
            waypoints: [[0.0; 3]; N_WAYPOINTS],
            n_waypoints: N_WAYPOINTS,
            wp_index: 0,
            prev_dist_ft: 0.0,
            prev_action: [0.0; N_ACTIONS],
            terms: [0.0; MAX_TERMS],
            reason: Reason::Running,
            steps: 0,
        };
        self.reset(&mut ep, rand, over)?;
        Ok(ep)
    }

    /// Reset `ep` from `rand` (≥ [`N_RANDOM`] uniforms in `[0, 1)`) and the overrides. On
    /// error `ep` is left as it was.
    pub fn reset(&self, ep: &mut Episode, rand: &[f64], over: &Overrides) -> Result<(), TaskError> {
        if rand.len() < N_RANDOM {
            return Err(TaskError::Options(format!(
                "reset needs {N_RANDOM} random numbers, got {}",
                rand.len()
            )));
        }
        let s = self.config.reset_noise_scale;
        // Uniform in ±half·s around 0 from rand[i].
        let u = |i: usize, half: f64| (2.0 * rand[i] - 1.0) * half * s;
        let deg = PI / 180.0;
        let mut x = self.trim_state;
        x[idx::ALT] += u(0, 1000.0);
        x[idx::VT] += u(1, 50.0);
        x[idx::ALPHA] += u(2, 2.0 * deg);
        x[idx::THETA] += u(3, 3.0 * deg);
        x[idx::PHI] += u(4, 10.0 * deg);
        x[idx::PSI] = u(5, PI);
        x[idx::P] += u(6, 0.05);
        x[idx::Q] += u(7, 0.05);
        x[idx::R] += u(8, 0.05);
        x[idx::BETA] += u(9, 1.0 * deg);
        for (k, v) in over.state.iter().enumerate() {
            if let Some(v) = v {
                x[k] = *v;
            }
        }
        let mut uc = self.trim_controls;
        for (k, v) in over.controls.iter().enumerate() {
            if let Some(v) = v {
                uc[k] = *v;
            }
        }
        let sim = self.new_sim(x, uc, rand, over)?;

        let mut target = [0.0; MAX_TARGET];
        let mut commands = [[0.0; 2]; N_COMMANDS];
        let mut n_commands = N_COMMANDS;
        let mut waypoints = [[0.0; 3]; N_WAYPOINTS];
        let mut n_waypoints = N_WAYPOINTS;
        let trim_vt = self.trim_state[idx::VT];
        match self.kind {
            TaskKind::AltitudeHold => {
                // Relative to the start, so the error (≤ 1000 ft) never saturates the reward.
                target[0] = x[idx::ALT] + u(10, 1000.0);
                target[1] = trim_vt;
            }
            TaskKind::HeadingHold => {
                target[0] = wrap_pi(x[idx::PSI] + u(11, FRAC_PI_2));
                target[1] = x[idx::ALT] + u(10, 1000.0);
                target[2] = trim_vt + u(12, 50.0);
            }
            TaskKind::AttitudeTracking => {
                let theta0 = self.trim_state[idx::THETA];
                for (k, c) in commands.iter_mut().enumerate() {
                    c[0] = u(13 + 2 * k, 45.0 * deg);
                    c[1] = theta0 + u(14 + 2 * k, 10.0 * deg);
                }
            }
            TaskKind::Waypoints => {
                let mut bearing = x[idx::PSI];
                let (mut n, mut e, mut h) = (x[idx::NORTH], x[idx::EAST], x[idx::ALT]);
                for (k, w) in waypoints.iter_mut().enumerate() {
                    bearing += u(13 + 3 * k, 60.0 * deg);
                    let dist = 8000.0 + u(14 + 3 * k, 2000.0);
                    h += u(15 + 3 * k, 1000.0);
                    n += dist * bearing.cos();
                    e += dist * bearing.sin();
                    *w = [n, e, h];
                }
            }
        }
        for (k, v) in over.target.iter().enumerate() {
            if let Some(v) = v {
                if k >= self.kind.target_names().len() || self.kind == TaskKind::Waypoints {
                    return Err(TaskError::Options(format!(
                        "the {} task has no target #{k}",
                        self.kind.name()
                    )));
                }
                if !v.is_finite() {
                    return Err(TaskError::Options(format!(
                        "target `{}` = {v} is not finite",
                        self.kind.target_names()[k]
                    )));
                }
                target[k] = *v;
            }
        }
        let all_finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
        if let Some(cs) = &over.commands {
            if self.kind != TaskKind::AttitudeTracking {
                return Err(TaskError::Options(format!(
                    "the {} task takes no `commands`",
                    self.kind.name()
                )));
            }
            if cs.is_empty() || cs.len() > N_COMMANDS || !cs.iter().all(|c| all_finite(c)) {
                return Err(TaskError::Options(format!(
                    "`commands` must be 1 to {N_COMMANDS} finite (phi_rad, theta_rad) pairs"
                )));
            }
            commands[..cs.len()].copy_from_slice(cs);
            n_commands = cs.len();
        }
        if let Some(ws) = &over.waypoints {
            if self.kind != TaskKind::Waypoints {
                return Err(TaskError::Options(format!(
                    "the {} task takes no `waypoints`",
                    self.kind.name()
                )));
            }
            if ws.is_empty() || ws.len() > N_WAYPOINTS || !ws.iter().all(|w| all_finite(w)) {
                return Err(TaskError::Options(format!(
                    "`waypoints` must be 1 to {N_WAYPOINTS} finite (north_ft, east_ft, alt_ft) rows"
                )));
            }
            waypoints[..ws.len()].copy_from_slice(ws);
            n_waypoints = ws.len();
        }

        ep.sim = sim;
        ep.target = target;
        ep.commands = commands;
        ep.n_commands = n_commands;
        ep.waypoints = waypoints;
        ep.n_waypoints = n_waypoints;
        ep.wp_index = 0;
        ep.prev_action = self.action_for(&uc);
        ep.terms = [0.0; MAX_TERMS];
        ep.reason = Reason::Running;
        ep.steps = 0;
        self.update_target(ep);
        ep.prev_dist_ft = self.waypoint_geometry(ep).0;
        Ok(())
    }

    /// The simulation of a new episode: the aircraft in the episode's wind, with the
    /// actuators (if configured) and the turbulence (if asked for, seeded from `rand`).
    fn new_sim(
        &self,
        x: [f64; N_STATES],
        u: [f64; N_CONTROLS],
        rand: &[f64],
        over: &Overrides,
    ) -> Result<Simulation<F16>, TaskError> {
        let aircraft = match over.wind_ned_fps {
            Some(w) if w != [0.0; 3] => self
                .aircraft
                .clone()
                .with_wind_ned_fps(w)
                .map_err(|e| TaskError::Options(format!("wind_ned_fps: {e}")))?,
            _ => self.aircraft.clone(),
        };
        let mut sim = Simulation::new(aircraft, x, u, 0.0, self.sim_config)
            .map_err(|e| TaskError::Options(format!("initial state: {e}")))?;
        if self.config.actuators {
            sim.set_actuators(f16_actuators())
                .map_err(|e| TaskError::Options(format!("initial controls: {e}")))?;
        }
        if let Some(severity) = over.turbulence.filter(|s| *s != Severity::None) {
            let [a, b] = TURBULENCE_SEED_RAND.map(|i| (rand[i] * 4_294_967_296.0) as u64);
            let dryden = Dryden::new(
                severity,
                self.aircraft.data().constants.span_ft,
                a << 32 | b,
            )
            .map_err(|e| TaskError::Options(format!("turbulence: {e}")))?;
            sim.set_turbulence(Some(dryden))
                .map_err(|e| TaskError::Options(format!("turbulence: {e}")))?;
        }
        Ok(sim)
    }

    /// Refresh time-varying targets (attitude command, current waypoint) into `ep.target`.
    fn update_target(&self, ep: &mut Episode) {
        match self.kind {
            TaskKind::AttitudeTracking => {
                let per = (COMMAND_PERIOD_S / self.dt_s).round().max(1.0) as u64;
                let c = ep.commands[((ep.steps / per) as usize) % ep.n_commands];
                ep.target[0] = c[0];
                ep.target[1] = c[1];
            }
            TaskKind::Waypoints => {
                let k = ep.wp_index.min(ep.n_waypoints - 1);
                let w = ep.waypoints[k];
                ep.target = [w[0], w[1], w[2], k as f64];
            }
            _ => {}
        }
    }

    /// Horizontal distance (ft) to the current waypoint and the bearing error ψ − bearing.
    fn waypoint_geometry(&self, ep: &Episode) -> (f64, f64) {
        if self.kind != TaskKind::Waypoints {
            return (0.0, 0.0);
        }
        let x = ep.sim.state();
        let dn = ep.target[0] - x[idx::NORTH];
        let de = ep.target[1] - x[idx::EAST];
        (dn.hypot(de), wrap_pi(x[idx::PSI] - de.atan2(dn)))
    }

    /// One agent step with a validated action (see [`Task::check_action`]); never fails: a
    /// model error ends the episode ([`Reason::Domain`]) with the last valid state.
    pub fn step(&self, ep: &mut Episode, action: &[f32]) -> StepOutcome {
        let u = self.controls_for(action);
        let mut reason = Reason::Running;
        // Controls are finite and within the envelope by construction.
        if ep.sim.set_controls(u).is_err() {
            reason = Reason::Domain;
        } else {
            match ep.sim.step(self.dt_s) {
                Ok(StepStatus::Running) => {}
                Ok(StepStatus::Ended) | Err(SimError::Ended { .. }) => reason = Reason::Crash,
                Err(_) => reason = Reason::Domain,
            }
        }
        ep.steps += 1;
        let x = *ep.sim.state();
        if reason == Reason::Running {
            if x[idx::ALT] < ALT_RANGE_FT[0] {
                reason = Reason::Crash;
            } else if x[idx::ALT] > ALT_RANGE_FT[1]
                || !(VT_RANGE_FPS[0]..=VT_RANGE_FPS[1]).contains(&x[idx::VT])
                || self
                    .state_limits
                    .iter()
                    .any(|&(i, lo, hi)| !(lo..=hi).contains(&x[i]))
            {
                reason = Reason::Envelope;
            }
        }
        let mut clipped = [0.0f32; N_ACTIONS];
        for (c, a) in clipped.iter_mut().zip(action) {
            *c = a.clamp(-1.0, 1.0);
        }
        let dact: f64 = clipped
            .iter()
            .zip(&ep.prev_action)
            .map(|(a, b)| f64::from((a - b).abs()))
            .sum::<f64>()
            / N_ACTIONS as f64;
        ep.prev_action = clipped;

        let mut t = [0.0; MAX_TERMS];
        let vt_err = x[idx::VT] - self.vt_ref(ep);
        match self.kind {
            TaskKind::AltitudeHold => {
                t[0] = 1.0;
                t[1] = penalty(0.5, x[idx::ALT] - ep.target[0], 1000.0);
                t[2] = penalty(0.2, vt_err, 100.0);
                t[3] = penalty(0.2, wrap_pi(x[idx::PHI]), FRAC_PI_4);
                t[4] = penalty(0.1, dact, 0.25);
            }
            TaskKind::HeadingHold => {
                t[0] = 1.0;
                t[1] = penalty(0.4, wrap_pi(x[idx::PSI] - ep.target[0]), FRAC_PI_2);
                t[2] = penalty(0.3, x[idx::ALT] - ep.target[1], 1000.0);
                t[3] = penalty(0.2, vt_err, 100.0);
                t[4] = penalty(0.1, dact, 0.25);
            }
            TaskKind::AttitudeTracking => {
                t[0] = 1.0;
                t[1] = penalty(0.4, wrap_pi(x[idx::PHI] - ep.target[0]), FRAC_PI_4);
                t[2] = penalty(0.4, x[idx::THETA] - ep.target[1], 0.25);
                t[3] = penalty(0.1, x[idx::BETA], 0.1);
                t[4] = penalty(0.1, dact, 0.25);
            }
            TaskKind::Waypoints => {
                let (dist, _) = self.waypoint_geometry(ep);
                let per_step = self.trim_state[idx::VT] * self.dt_s;
                t[0] = 0.5;
                t[1] = 0.5 * ((ep.prev_dist_ft - dist) / per_step).clamp(-1.0, 1.0);
                t[2] = penalty(0.3, x[idx::ALT] - ep.target[2], 1000.0);
                t[3] = penalty(0.2, dact, 0.25);
                if reason == Reason::Running && dist < WAYPOINT_RADIUS_FT {
                    t[4] = WAYPOINT_BONUS;
                    ep.wp_index += 1;
                    if ep.wp_index >= ep.n_waypoints {
                        reason = Reason::Success;
                    }
                }
            }
        }
        if reason == Reason::Running || reason == Reason::Success {
            self.update_target(ep);
        }
        ep.prev_dist_ft = self.waypoint_geometry(ep).0;
        ep.terms = t;
        ep.reason = reason;
        let n = self.kind.reward_terms().len();
        StepOutcome {
            reward: t[..n].iter().sum(),
            terminated: reason != Reason::Running,
        }
    }

    fn vt_ref(&self, ep: &Episode) -> f64 {
        match self.kind {
            TaskKind::AltitudeHold => ep.target[1],
            TaskKind::HeadingHold => ep.target[2],
            _ => self.trim_state[idx::VT],
        }
    }

    /// Write the observation of `ep` into `obs` ([`TaskKind::obs_len`] values).
    pub fn write_obs(&self, ep: &Episode, obs: &mut [f32]) {
        let x = ep.sim.state();
        let (sa, ca) = x[idx::ALPHA].sin_cos();
        let (sb, cb) = x[idx::BETA].sin_cos();
        let (sp, cp) = x[idx::PHI].sin_cos();
        let (st, ct) = x[idx::THETA].sin_cos();
        // Climb rate, Stevens & Lewis eq. 2.4-... (flat-Earth navigation equation for h).
        let h_dot = x[idx::VT] * (ca * cb * st - sb * sp * ct - sa * cb * cp * ct);
        let mut v = [0.0f64; 20];
        v[0] = (x[idx::VT] - self.vt_ref(ep)) / 100.0;
        v[1] = x[idx::ALPHA] / 0.35;
        v[2] = x[idx::BETA] / 0.1;
        v[3] = sp;
        v[4] = cp;
        v[5] = x[idx::THETA] / 0.5;
        v[6] = x[idx::P];
        v[7] = x[idx::Q] / 0.5;
        v[8] = x[idx::R] / 0.5;
        v[9] = h_dot / 100.0;
        v[10] = x[POWER] / 100.0;
        for k in 0..N_ACTIONS {
            v[11 + k] = f64::from(ep.prev_action[k]);
        }
        let c = COMMON_OBS.len();
        match self.kind {
            TaskKind::AltitudeHold => v[c] = (x[idx::ALT] - ep.target[0]) / 1000.0,
            TaskKind::HeadingHold => {
                v[c] = (x[idx::ALT] - ep.target[1]) / 1000.0;
                let (s, co) = wrap_pi(x[idx::PSI] - ep.target[0]).sin_cos();
                v[c + 1] = s;
                v[c + 2] = co;
            }
            TaskKind::AttitudeTracking => {
                v[c] = wrap_pi(x[idx::PHI] - ep.target[0]);
                v[c + 1] = (x[idx::THETA] - ep.target[1]) / 0.5;
                v[c + 2] = ep.target[0];
                v[c + 3] = ep.target[1] / 0.5;
            }
            TaskKind::Waypoints => {
                let (dist, berr) = self.waypoint_geometry(ep);
                v[c] = (x[idx::ALT] - ep.target[2]) / 1000.0;
                let (s, co) = berr.sin_cos();
                v[c + 1] = s;
                v[c + 2] = co;
                v[c + 3] = dist / 10_000.0;
                v[c + 4] =
                    (ep.n_waypoints - ep.wp_index.min(ep.n_waypoints)) as f64 / N_WAYPOINTS as f64;
            }
        }
        for (o, val) in obs.iter_mut().zip(v) {
            *o = (val as f32).clamp(-OBS_CLIP, OBS_CLIP);
        }
    }

    /// Write the info row of `ep` into `row` ([`TaskKind::info_len`] values, offsets in
    /// [`info_layout`]): time (s), state (13, core units), controls (4), surfaces (4),
    /// outputs (6), targets, reward terms of the last step (zeros after a reset),
    /// termination reason code.
    pub fn write_info(&self, ep: &Episode, row: &mut [f64]) {
        let mut k = 0;
        let mut put = |v: f64| {
            row[k] = v;
            k += 1;
        };
        put(ep.sim.time_s());
        ep.sim.state().iter().for_each(|&v| put(v));
        ep.sim.controls().iter().for_each(|&v| put(v));
        ep.sim.surfaces().iter().for_each(|&v| put(v));
        let outputs = ep
            .sim
            .derivatives()
            .map(|d| d.outputs)
            .unwrap_or([f64::NAN; N_OUTPUTS]);
        outputs.iter().for_each(|&v| put(v));
        ep.target[..self.kind.target_names().len()]
            .iter()
            .for_each(|&v| put(v));
        ep.terms[..self.kind.reward_terms().len()]
            .iter()
            .for_each(|&v| put(v));
        put(f64::from(ep.reason as u8));
    }
}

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
    /// Envs that ended at the last step (they reset at the next).
    pub fn prev_done(&self) -> &[bool] {
        &self.prev_done
    }

    fn check_out(&self, out: &BatchOut<'_>) -> Result<(), TaskError> {
        let n = self.len();
        let k = self.task.kind;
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
        let (d, il) = (self.task.kind.obs_len(), self.task.kind.info_len());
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
        if actions.len() != n * N_ACTIONS {
            return Err(TaskError::Action(format!(
                "actions: expected shape ({n}, {N_ACTIONS}), got {} values",
                actions.len()
            )));
        }
        for (i, a) in actions.chunks_exact(N_ACTIONS).enumerate() {
            if !self.prev_done[i] {
                Task::check_action(a, Some(i))?;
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
        let (d, il) = (self.task.kind.obs_len(), self.task.kind.info_len());
        let threads = self.pool.current_num_threads();
        // A few chunks per thread balance episodes that end early; one chunk when small.
        let rows = if n < 32 || threads == 1 {
            n
        } else {
            n.div_ceil(threads * 4)
        };
        let task = &self.task;
        let max_steps = self.max_steps;
        let chunks = self
            .episodes
            .chunks_mut(rows)
            .zip(self.prev_done.chunks_mut(rows))
            .zip(actions.chunks(rows * N_ACTIONS))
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
            chunks.for_each(|c| c.run(task, max_steps, pre_reset));
        } else {
            self.pool.scope(|s| {
                for c in chunks {
                    s.spawn(move |_| c.run(task, max_steps, pre_reset));
                }
            });
        }
        Ok(())
    }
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
    /// already (`pre_reset`, see [`Batch::step`]).
    fn run(self, task: &Task, max_steps: Option<u64>, pre_reset: bool) {
        let (d, il) = (task.kind.obs_len(), task.kind.info_len());
        let o = self.out;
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
                o.reward[j] = 0.0;
                o.terminated[j] = false;
                o.truncated[j] = false;
            } else {
                let r = task.step(ep, &self.act[j * N_ACTIONS..(j + 1) * N_ACTIONS]);
                o.reward[j] = r.reward;
                o.terminated[j] = r.terminated;
                o.truncated[j] = max_steps.is_some_and(|m| ep.steps >= m);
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

    fn rand(seed: u64) -> Vec<f64> {
        // A small LCG: deterministic test numbers in [0, 1).
        let mut s = seed.wrapping_mul(6364136223846793005).wrapping_add(1);
        (0..N_RANDOM)
            .map(|_| {
                s = s
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                (s >> 11) as f64 / (1u64 << 53) as f64
            })
            .collect()
    }

    #[test]
    fn names_match_lengths() {
        for k in TaskKind::ALL {
            let task = Task::new(k, TaskConfig::default()).unwrap();
            let ep = task.new_episode(&rand(1), &Overrides::default()).unwrap();
            let mut obs = vec![0.0; k.obs_len()];
            task.write_obs(&ep, &mut obs);
            let mut info = vec![0.0; k.info_len()];
            task.write_info(&ep, &mut info);
            assert!(obs.iter().all(|v| v.is_finite()));
            assert!(info.iter().all(|v| v.is_finite()));
            assert!(k.reward_terms().len() <= MAX_TERMS && k.target_names().len() <= MAX_TARGET);
            // The macro's common block is the one `write_obs` fills first.
            assert_eq!(&k.obs_names()[..COMMON_OBS.len()], &COMMON_OBS);
            // The bindings' stack buffers (envs.rs) hold any task's rows.
            assert!(k.obs_len() <= 32 && k.info_len() <= 64);
            assert_eq!(TaskKind::from_name(k.name()), Some(k));
        }
    }

    #[test]
    fn trim_action_holds_level_flight() {
        let task = Task::new(
            TaskKind::AltitudeHold,
            TaskConfig {
                reset_noise_scale: 0.0,
                ..TaskConfig::default()
            },
        )
        .unwrap();
        let mut ep = task.new_episode(&rand(2), &Overrides::default()).unwrap();
        let (x0, u0) = task.trim_point();
        let a = task.action_for(&u0);
        for _ in 0..50 {
            let o = task.step(&mut ep, &a);
            assert!(!o.terminated);
            assert!(o.reward > 0.9, "reward {}", o.reward);
        }
        assert!((ep.sim().state()[idx::ALT] - x0[idx::ALT]).abs() < 5.0);
    }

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

    #[test]
    fn settings_are_validated() {
        let with = |c: TaskConfig| Task::new(TaskKind::AltitudeHold, c).map(|_| ());
        let d = TaskConfig::default();
        assert!(with(TaskConfig { agent_hz: 0.0, ..d }).is_err());
        assert!(with(TaskConfig { sim_hz: 5.0, ..d }).is_err());
        assert!(with(TaskConfig { xcg: f64::NAN, ..d }).is_err());
        // Reset draws that could leave the equations' domain are refused up front.
        assert!(with(TaskConfig {
            reset_noise_scale: 100.0,
            ..d
        })
        .is_err());
        assert!(with(TaskConfig {
            trim_vt_fps: 100.0,
            ..d
        })
        .is_err());
    }

    #[test]
    fn bad_actions_are_rejected() {
        assert!(Task::check_action(&[0.0, f32::NAN, 0.0, 0.0], None).is_err());
        assert!(Task::check_action(&[0.0; 3], None).is_err());
        assert!(Task::check_action(&[2.0, -5.0, 0.0, 1.0], None).is_ok());
    }
}
