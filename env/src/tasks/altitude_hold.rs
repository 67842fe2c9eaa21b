//! `acsim/F16AltitudeHold-v0` (`env/python/acsim/envs/altitude_hold.py`): hold a target
//! altitude up to ±1000 ft from the start, at the trim airspeed, wings level.

use core::f64::consts::FRAC_PI_4;

use acsim::rigid_body::idx;

use crate::config::{Reason, MAX_TERMS, N_STATES};
use crate::tasks::contract::{obs_names, wrap_pi, Goal, RewardTerm, Sampler, StepInfo, TaskDef};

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

impl TaskDef for AltitudeHold {
    fn name(&self) -> &'static str {
        "altitude_hold"
    }
    fn obs_names(&self) -> &'static [&'static str] {
        obs_names!("alt_error")
    }
    fn rewards(&self) -> &'static [RewardTerm] {
        &REWARDS
    }
    fn target_names(&self) -> &'static [&'static str] {
        &["alt_ft", "vt_fps"]
    }
    fn sample(&self, x: &[f64; N_STATES], trim: &[f64; N_STATES], s: &Sampler, goal: &mut Goal) {
        // Relative to the start, so the error (≤ 1000 ft) never saturates the reward.
        goal.target[0] = x[idx::ALT] + s.u(10, 1000.0);
        goal.target[1] = trim[idx::VT];
    }
    fn vt_ref(&self, goal: &Goal, _trim_vt_fps: f64) -> f64 {
        goal.target[1]
    }
    fn score(
        &self,
        st: &StepInfo,
        reason: Reason,
        goal: &mut Goal,
        t: &mut [f64; MAX_TERMS],
    ) -> Reason {
        let x = st.x;
        t[0] = REWARDS[0].weight;
        t[1] = REWARDS[1].penalize(x[idx::ALT] - goal.target[0]);
        t[2] = REWARDS[2].penalize(st.vt_err_fps);
        t[3] = REWARDS[3].penalize(wrap_pi(x[idx::PHI]));
        t[4] = REWARDS[4].penalize(st.dact);
        reason
    }
    fn write_obs(&self, x: &[f64; N_STATES], goal: &Goal, v: &mut [f64]) {
        v[0] = (x[idx::ALT] - goal.target[0]) / 1000.0;
    }
}
