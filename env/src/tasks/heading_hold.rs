//! `acsim/F16HeadingHold-v0` (`env/python/acsim/envs/heading_hold.py`): turn to a heading up
//! to ±90° away and hold it with an altitude and an airspeed target.

use core::f64::consts::FRAC_PI_2;

use acsim::rigid_body::idx;

use crate::config::{Reason, MAX_TERMS, N_STATES};
use crate::tasks::contract::{
    obs_names, wrap_pi, Goal, Layout, RewardTerm, Sampler, StepInfo, TaskDef,
};

/// The heading-hold task.
#[derive(Debug)]
pub struct HeadingHold;

/// Reward table: `alive + heading + altitude + airspeed + smoothness`, between 0 and 1.
pub const REWARDS: [RewardTerm; 5] = [
    RewardTerm::alive(1.0),
    RewardTerm::penalty("heading", 0.4, "|ψ − ψ_target| (wrapped)", FRAC_PI_2, "rad"),
    RewardTerm::penalty("altitude", 0.3, "|h − h_target|", 1000.0, "ft"),
    RewardTerm::penalty("airspeed", 0.2, "|V − V_target|", 100.0, "ft/s"),
    RewardTerm::smoothness(0.1),
];

const TARGETS: &[&str] = &["psi_rad", "alt_ft", "vt_fps"];

/// Observation entries, reward table and targets.
const LAYOUT: Layout = Layout {
    name: "heading_hold",
    obs_names: obs_names!("alt_error", "sin_heading_error", "cos_heading_error"),
    rewards: &REWARDS,
    target_names: TARGETS,
    settable_targets: TARGETS.len(),
};

impl TaskDef for HeadingHold {
    fn layout(&self) -> &'static Layout {
        &LAYOUT
    }
    fn sample(&self, x: &[f64; N_STATES], trim: &[f64; N_STATES], s: &Sampler, goal: &mut Goal) {
        goal.target[0] = wrap_pi(x[idx::PSI] + s.u(11, FRAC_PI_2));
        goal.target[1] = x[idx::ALT] + s.u(10, 1000.0);
        goal.target[2] = trim[idx::VT] + s.u(12, 50.0);
    }
    fn vt_ref(&self, goal: &Goal, _trim_vt_fps: f64) -> f64 {
        goal.target[2]
    }
    fn errors(&self, st: &StepInfo, goal: &mut Goal, e: &mut [f64; MAX_TERMS]) -> Reason {
        e[1] = wrap_pi(st.x[idx::PSI] - goal.target[0]);
        e[2] = st.x[idx::ALT] - goal.target[1];
        e[3] = st.vt_err_fps;
        e[4] = st.dact;
        st.reason
    }
    fn write_obs(&self, x: &[f64; N_STATES], goal: &Goal, v: &mut [f64]) {
        v[0] = (x[idx::ALT] - goal.target[1]) / 1000.0;
        let (s, c) = wrap_pi(x[idx::PSI] - goal.target[0]).sin_cos();
        v[1] = s;
        v[2] = c;
    }
}
