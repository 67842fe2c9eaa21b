//! `acsim/F16Waypoints-v0` (`env/python/acsim/envs/waypoints.py`): fly through
//! [`N_WAYPOINTS`] waypoints in order.

use core::f64::consts::PI;

use acsim::rigid_body::idx;

use crate::config::{Reason, TaskError, MAX_TERMS, N_STATES};
use crate::tasks::contract::{
    obs_names, set_rows, wrap_pi, Goal, Layout, RewardKind, RewardTerm, Sampler, StepInfo, TaskDef,
    N_WAYPOINTS,
};

/// Horizontal distance at which a waypoint counts as reached, ft.
pub const WAYPOINT_RADIUS_FT: f64 = 1500.0;
/// Reward for reaching a waypoint (the `waypoint` term).
pub const WAYPOINT_BONUS: f64 = 10.0;

/// The waypoint task.
#[derive(Debug)]
pub struct Waypoints;

/// Reward table: `alive + progress + altitude + smoothness + waypoint`.
pub const REWARDS: [RewardTerm; 5] = [
    RewardTerm::alive(0.5),
    RewardTerm {
        name: "progress",
        kind: RewardKind::Progress,
        weight: 0.5,
        scale: f64::NAN,
        unit: "ft",
        error: "distance closed this step / (V_trim · dt)",
    },
    RewardTerm::penalty("altitude", 0.3, "|h − h_waypoint|", 1000.0, "ft"),
    RewardTerm::smoothness(0.2),
    RewardTerm {
        name: "waypoint",
        kind: RewardKind::Bonus,
        weight: WAYPOINT_BONUS,
        scale: f64::NAN,
        unit: "",
        error: "a waypoint is reached",
    },
];

/// Horizontal distance (ft) from `x` to the current waypoint and the bearing error
/// ψ − bearing.
fn geometry(x: &[f64; N_STATES], goal: &Goal) -> (f64, f64) {
    let dn = goal.target[0] - x[idx::NORTH];
    let de = goal.target[1] - x[idx::EAST];
    (dn.hypot(de), wrap_pi(x[idx::PSI] - de.atan2(dn)))
}

const TARGETS: &[&str] = &["north_ft", "east_ft", "alt_ft", "index"];

/// Observation entries, reward table and targets.
const LAYOUT: Layout = Layout {
    name: "waypoints",
    obs_names: obs_names!(
        "alt_error",
        "sin_bearing_error",
        "cos_bearing_error",
        "distance",
        "waypoints_left"
    ),
    rewards: &REWARDS,
    target_names: TARGETS,
    // The targets follow the waypoints: set those instead.
    settable_targets: 0,
};

impl TaskDef for Waypoints {
    fn layout(&self) -> &'static Layout {
        &LAYOUT
    }
    fn sample(&self, x: &[f64; N_STATES], _trim: &[f64; N_STATES], s: &Sampler, goal: &mut Goal) {
        let deg = PI / 180.0;
        let mut bearing = x[idx::PSI];
        let (mut n, mut e, mut h) = (x[idx::NORTH], x[idx::EAST], x[idx::ALT]);
        for (k, w) in goal.waypoints.iter_mut().enumerate() {
            bearing += s.u(13 + 3 * k, 60.0 * deg);
            let dist = 8000.0 + s.u(14 + 3 * k, 2000.0);
            h += s.u(15 + 3 * k, 1000.0);
            n += dist * bearing.cos();
            e += dist * bearing.sin();
            *w = [n, e, h];
        }
    }
    fn set_waypoints(&self, goal: &mut Goal, ws: &[[f64; 3]]) -> Result<(), TaskError> {
        goal.n_waypoints = set_rows(
            &mut goal.waypoints,
            ws,
            "waypoints",
            "(north_ft, east_ft, alt_ft) rows",
        )?;
        Ok(())
    }
    fn update_target(&self, goal: &mut Goal, _steps: u64, _dt_s: f64) {
        let k = goal.wp_index.min(goal.n_waypoints - 1);
        let w = goal.waypoints[k];
        goal.target = [w[0], w[1], w[2], k as f64];
    }
    fn track(&self, x: &[f64; N_STATES], goal: &mut Goal) {
        goal.prev_dist_ft = geometry(x, goal).0;
    }
    fn errors(&self, st: &StepInfo, goal: &mut Goal, e: &mut [f64; MAX_TERMS]) -> Reason {
        let (dist, _) = geometry(st.x, goal);
        e[1] = (goal.prev_dist_ft - dist) / (st.trim_vt_fps * st.dt_s);
        e[2] = st.x[idx::ALT] - goal.target[2];
        e[3] = st.dact;
        if st.reason == Reason::Running && dist < WAYPOINT_RADIUS_FT {
            e[4] = 1.0;
            goal.wp_index += 1;
            if goal.wp_index >= goal.n_waypoints {
                return Reason::Success;
            }
        }
        st.reason
    }
    fn write_obs(&self, x: &[f64; N_STATES], goal: &Goal, v: &mut [f64]) {
        let (dist, berr) = geometry(x, goal);
        v[0] = (x[idx::ALT] - goal.target[2]) / 1000.0;
        let (s, c) = berr.sin_cos();
        v[1] = s;
        v[2] = c;
        v[3] = dist / 10_000.0;
        v[4] = (goal.n_waypoints - goal.wp_index.min(goal.n_waypoints)) as f64 / N_WAYPOINTS as f64;
    }
}
