//! `acsim/F16AltitudeHold-v0` (`env/python/acsim/envs/altitude_hold.py`): hold a target
//! altitude up to ±1000 ft from the start, at the trim airspeed, wings level.

use core::f64::consts::FRAC_PI_4;

use acsim::rigid_body::idx;

use crate::config::{Reason, MAX_TERMS, N_STATES};
use crate::tasks::contract::{
    obs_names, wrap_pi, Goal, Layout, RewardTerm, Sampler, StepInfo, TaskDef,
};

/// The altitude-hold task.
#[derive(Debug)]
pub struct AltitudeHold;

/// Reward table: `alive + altitude + airspeed + roll + smoothness`, between 0 and 1.
pub const REWARDS: [RewardTerm; 5] = [
    RewardTerm::alive(1.0),
    RewardTerm::penalty("altitude", 0.5, "|h − h_target|", 1000.0, "ft"),
    RewardTerm::penalty("airspeed", 0.2, "|V − V_target|", 100.0, "ft/s"),
    RewardTerm::penalty("roll", 0.2, "|φ|", FRAC_PI_4, "rad"),
    RewardTerm::smoothness(0.1),
];

const TARGETS: &[&str] = &["alt_ft", "vt_fps"];

/// Observation entries, reward table and targets.
const LAYOUT: Layout = Layout {
    name: "altitude_hold",
    obs_names: obs_names!("alt_error"),
    rewards: &REWARDS,
    target_names: TARGETS,
    settable_targets: TARGETS.len(),
};

impl TaskDef for AltitudeHold {
    fn layout(&self) -> &'static Layout {
        &LAYOUT
    }
    fn sample(&self, x: &[f64; N_STATES], trim: &[f64; N_STATES], s: &Sampler, goal: &mut Goal) {
        // Relative to the start, so the error (≤ 1000 ft) never saturates the reward.
        goal.target[0] = x[idx::ALT] + s.u(10, 1000.0);
        goal.target[1] = trim[idx::VT];
    }
    fn vt_ref(&self, goal: &Goal, _trim_vt_fps: f64) -> f64 {
        goal.target[1]
    }
    fn errors(&self, st: &StepInfo, goal: &mut Goal, e: &mut [f64; MAX_TERMS]) -> Reason {
        e[1] = st.x[idx::ALT] - goal.target[0];
        e[2] = st.vt_err_fps;
        e[3] = wrap_pi(st.x[idx::PHI]);
        e[4] = st.dact;
        st.reason
    }
    fn write_obs(&self, x: &[f64; N_STATES], goal: &Goal, v: &mut [f64]) {
        v[0] = (x[idx::ALT] - goal.target[0]) / 1000.0;
    }
}
