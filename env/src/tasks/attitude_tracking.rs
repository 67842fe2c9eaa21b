//! `acsim/F16AttitudeTracking-v0` (`env/python/acsim/envs/attitude_tracking.py`): track roll
//! and pitch commands that change every [`COMMAND_PERIOD_S`].

use core::f64::consts::{FRAC_PI_4, PI};

use acsim::rigid_body::idx;

use crate::config::{Reason, TaskError, MAX_TERMS, N_STATES};
use crate::tasks::contract::{
    obs_names, set_rows, wrap_pi, Goal, Layout, RewardTerm, Sampler, StepInfo, TaskDef,
};

/// Duration of one attitude command, s.
pub const COMMAND_PERIOD_S: f64 = 5.0;

/// The attitude-tracking task.
#[derive(Debug)]
pub struct AttitudeTracking;

/// Reward table: `alive + roll + pitch + sideslip + smoothness`, between 0 and 1.
pub const REWARDS: [RewardTerm; 5] = [
    RewardTerm::alive(1.0),
    RewardTerm::penalty("roll", 0.4, "|φ − φ_cmd|", FRAC_PI_4, "rad"),
    RewardTerm::penalty("pitch", 0.4, "|θ − θ_cmd|", 0.25, "rad"),
    RewardTerm::penalty("sideslip", 0.1, "|β|", 0.1, "rad"),
    RewardTerm::smoothness(0.1),
];

const TARGETS: &[&str] = &["phi_rad", "theta_rad"];

/// Observation entries, reward table and targets.
const LAYOUT: Layout = Layout {
    name: "attitude_tracking",
    obs_names: obs_names!("roll_error", "pitch_error", "roll_command", "pitch_command"),
    rewards: &REWARDS,
    target_names: TARGETS,
    settable_targets: TARGETS.len(),
};

impl TaskDef for AttitudeTracking {
    fn layout(&self) -> &'static Layout {
        &LAYOUT
    }
    fn sample(&self, _x: &[f64; N_STATES], trim: &[f64; N_STATES], s: &Sampler, goal: &mut Goal) {
        let deg = PI / 180.0;
        let theta0 = trim[idx::THETA];
        for (k, c) in goal.commands.iter_mut().enumerate() {
            c[0] = s.u(13 + 2 * k, 45.0 * deg);
            c[1] = theta0 + s.u(14 + 2 * k, 10.0 * deg);
        }
    }
    fn set_commands(&self, goal: &mut Goal, cs: &[[f64; 2]]) -> Result<(), TaskError> {
        goal.n_commands = set_rows(
            &mut goal.commands,
            cs,
            "commands",
            "(phi_rad, theta_rad) pairs",
        )?;
        Ok(())
    }
    fn update_target(&self, goal: &mut Goal, steps: u64, dt_s: f64) {
        let per = (COMMAND_PERIOD_S / dt_s).round().max(1.0) as u64;
        let c = goal.commands[((steps / per) as usize) % goal.n_commands];
        goal.target[0] = c[0];
        goal.target[1] = c[1];
    }
    fn errors(&self, st: &StepInfo, goal: &mut Goal, e: &mut [f64; MAX_TERMS]) -> Reason {
        e[1] = wrap_pi(st.x[idx::PHI] - goal.target[0]);
        e[2] = st.x[idx::THETA] - goal.target[1];
        e[3] = st.x[idx::BETA];
        e[4] = st.dact;
        st.reason
    }
    fn write_obs(&self, x: &[f64; N_STATES], goal: &Goal, v: &mut [f64]) {
        v[0] = wrap_pi(x[idx::PHI] - goal.target[0]);
        v[1] = (x[idx::THETA] - goal.target[1]) / 0.5;
        v[2] = goal.target[0];
        v[3] = goal.target[1] / 0.5;
    }
}
