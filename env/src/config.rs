//! The tasks' plain-data vocabulary: settings and their defaults, reset overrides, errors,
//! termination reasons, the sizes of actions and observations, and the layout of an info row.
//! Shared by the task definitions ([`crate::tasks`]), the episode engine
//! ([`crate::episode`]), the batch engine ([`crate::batch`]) and the bindings.

use acsim::turbulence::Severity;
use acsim::TrimError;

/// Number of actions: elevator, aileron, rudder, throttle (in this order), each in `[-1, 1]`.
pub const N_ACTIONS: usize = 4;
/// Names of the actions, in action order.
pub const ACTION_NAMES: [&str; N_ACTIONS] = ["elevator", "aileron", "rudder", "throttle"];
/// Values per action in the autopilot action mode: altitude, heading and airspeed commands.
pub const N_AUTOPILOT_ACTIONS: usize = 3;
/// Names of the autopilot-mode actions, in action order.
pub const AUTOPILOT_ACTION_NAMES: [&str; N_AUTOPILOT_ACTIONS] =
    ["alt_cmd", "heading_cmd", "vt_cmd"];
/// Full-scale offsets of the autopilot-mode commands from the current state (action ±1):
/// altitude ft, heading deg, true airspeed ft/s.
pub const AUTOPILOT_COMMAND_RANGE: [f64; N_AUTOPILOT_ACTIONS] = [1000.0, 90.0, 100.0];

/// How an action flies the aircraft (the envs' `action_mode`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ActionMode {
    /// `"surfaces"`: [`N_ACTIONS`] values, elevator, aileron, rudder and throttle, each in
    /// `[-1, 1]` over its range in the data envelope.
    #[default]
    Surfaces,
    /// `"autopilot"`: [`N_AUTOPILOT_ACTIONS`] values in `[-1, 1]`, the offsets of the
    /// commanded altitude, heading and airspeed from their current values
    /// ([`AUTOPILOT_COMMAND_RANGE`] at ±1); the classical autopilot ([`acsim::autopilot`],
    /// sampled once per agent step) flies the surfaces.
    Autopilot,
}

impl ActionMode {
    /// The mode's name in [`ACTION_MODES`] (`"surfaces"`, `"autopilot"`).
    pub fn name(self) -> &'static str {
        ACTION_MODES
            .iter()
            .find(|r| r.value == self)
            .map_or("surfaces", |r| r.name)
    }
}

/// The action modes by name (`action_mode=`).
pub const ACTION_MODES: [acsim::names::Named<ActionMode>; 2] = [
    acsim::names::Named {
        name: "surfaces",
        code: 0,
        value: ActionMode::Surfaces,
        description: "normalized elevator, aileron, rudder and throttle",
    },
    acsim::names::Named {
        name: "autopilot",
        code: 1,
        value: ActionMode::Autopilot,
        description: "altitude, heading and airspeed commands to the classical autopilot",
    },
];

/// Uniform random numbers in `[0, 1)` a reset consumes.
pub const N_RANDOM: usize = 32;
/// Observations are clipped to `[-OBS_CLIP, OBS_CLIP]` (the declared observation space).
pub const OBS_CLIP: f32 = 10.0;
/// Task flight envelope: airspeed range, ft/s.
pub const VT_RANGE_FPS: [f64; 2] = [150.0, 1500.0];
/// Task flight envelope: altitude range, ft (below the floor is a crash).
pub const ALT_RANGE_FT: [f64; 2] = [0.0, 45_000.0];

/// States of the F-16 (the core's flat-Earth Euler model).
pub const N_STATES: usize = 13;
/// Controls of the F-16.
pub const N_CONTROLS: usize = 4;
/// Outputs of the F-16 (`acsim.OUTPUT_NAMES`).
pub const N_OUTPUTS: usize = acsim::f16_model::OUTPUT_INFO.len();
/// Most targets any task has.
pub const MAX_TARGET: usize = 4;
/// Most reward terms any task has.
pub const MAX_TERMS: usize = 5;

/// Default agent (action) rate, Hz ([`acsim::defaults::AGENT_HZ`]).
pub const DEFAULT_AGENT_HZ: f64 = acsim::defaults::AGENT_HZ;
/// Default internal RK4 rate, Hz ([`acsim::defaults::SIM_HZ`]).
pub const DEFAULT_SIM_HZ: f64 = acsim::defaults::SIM_HZ;
/// Default c.g. position, fraction of c̄: statically stable (at the book's 0.35 the open-loop
/// F-16 diverges slowly in pitch; [`acsim::defaults::STABLE_XCG`]).
pub const DEFAULT_XCG: f64 = acsim::defaults::STABLE_XCG;
/// Default airspeed of the trimmed starting condition, ft/s.
pub const DEFAULT_TRIM_VT_FPS: f64 = 500.0;
/// Default altitude of the trimmed starting condition, ft ([`acsim::defaults::TRIM_ALT_FT`]).
pub const DEFAULT_TRIM_ALT_FT: f64 = acsim::defaults::TRIM_ALT_FT;
/// Default scale of the reset perturbations.
pub const DEFAULT_RESET_NOISE_SCALE: f64 = 1.0;
/// Surface actuators on by default.
pub const DEFAULT_ACTUATORS: bool = true;

/// Offsets of the blocks of an info row (see [`crate::episode::Task::write_info`]).
pub mod info_layout {
    use crate::config::{N_CONTROLS, N_OUTPUTS, N_STATES};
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
    /// Fly the book's surface actuators ([`acsim::actuator::f16_actuators`]: first-order lags
    /// 1/20.2 s with position and rate limits); off: the surfaces follow the actions
    /// instantly.
    pub actuators: bool,
    /// How an action flies the aircraft.
    pub action_mode: ActionMode,
}

impl Default for TaskConfig {
    fn default() -> Self {
        TaskConfig {
            agent_hz: DEFAULT_AGENT_HZ,
            sim_hz: DEFAULT_SIM_HZ,
            xcg: DEFAULT_XCG,
            trim_vt_fps: DEFAULT_TRIM_VT_FPS,
            trim_alt_ft: DEFAULT_TRIM_ALT_FT,
            reset_noise_scale: DEFAULT_RESET_NOISE_SCALE,
            actuators: DEFAULT_ACTUATORS,
            action_mode: ActionMode::Surfaces,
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
    /// The autopilot of the autopilot action mode cannot be built (its sample time).
    #[error("action_mode=\"autopilot\": {0}")]
    Autopilot(#[from] acsim::control::ControlError),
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
    /// Targets in the task's target order (altitude, heading, airspeed tasks).
    pub target: [Option<f64>; MAX_TARGET],
    /// Attitude commands `(phi_rad, theta_rad)` (attitude task).
    pub commands: Option<Vec<[f64; 2]>>,
    /// Waypoints `(north_ft, east_ft, alt_ft)` (waypoint task).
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
