//! How an agent's action flies the aircraft ([`ActionMode`]): normalized surfaces and
//! throttle, or commands to the core's classical autopilot ([`acsim::autopilot`]: pitch-rate
//! CAS, altitude, heading and airspeed hold), which then flies the surfaces — hierarchical
//! control, as in FlyCraft's guidance-law mode or LAG's low-level controller.
//!
//! Both modes end in the same place: the controls the aircraft receives and the normalized
//! surfaces action they are (the `prev_*` observation entries and the smoothness reward are
//! computed from it, so the observation and the reward mean the same in both modes).

use acsim::autopilot::{wrap_deg, Autopilot, AutopilotInputs, AutopilotState};
use acsim::f16_model::{ctrl, out};
use acsim::rigid_body::idx;
use acsim::trim::TrimPoint;
use acsim::F16;

use crate::config::{
    ActionMode, TaskError, ACTION_NAMES, AUTOPILOT_ACTION_NAMES, AUTOPILOT_COMMAND_RANGE,
    N_ACTIONS, N_CONTROLS, N_OUTPUTS, N_STATES,
};

/// Core control index of each surfaces action.
pub const ACTION_TO_CONTROL: [usize; N_ACTIONS] =
    [ctrl::ELEVATOR, ctrl::AILERON, ctrl::RUDDER, ctrl::THROTTLE];

/// The action mapping of a task: its mode, the surface ranges of the data envelope and, in
/// autopilot mode, the autopilot (sampled once per agent step). Plain data, shared by all
/// episodes.
#[derive(Debug, Clone)]
pub struct Actions {
    mode: ActionMode,
    /// Ranges of elevator, aileron, rudder (deg) and throttle, in action order.
    lo: [f64; N_ACTIONS],
    hi: [f64; N_ACTIONS],
    autopilot: Option<Autopilot>,
}

impl Actions {
    /// The mapping for `mode` with the surface ranges `lo..hi` (action order); the autopilot
    /// (autopilot mode) uses the trim `tp` as feed-forward and samples every `dt_s`.
    pub fn new(
        mode: ActionMode,
        lo: [f64; N_ACTIONS],
        hi: [f64; N_ACTIONS],
        tp: &TrimPoint<F16>,
        dt_s: f64,
    ) -> Result<Actions, TaskError> {
        let autopilot = match mode {
            ActionMode::Surfaces => None,
            ActionMode::Autopilot => Some(Autopilot::for_trim(tp, dt_s)?),
        };
        Ok(Actions {
            mode,
            lo,
            hi,
            autopilot,
        })
    }

    /// The mode.
    pub fn mode(&self) -> ActionMode {
        self.mode
    }

    /// Values per action: [`N_ACTIONS`] (surfaces) or 3 (autopilot).
    #[allow(clippy::len_without_is_empty)] // an action is never empty
    pub fn len(&self) -> usize {
        self.names().len()
    }

    /// Names of the action's entries, in order.
    pub fn names(&self) -> &'static [&'static str] {
        match self.mode {
            ActionMode::Surfaces => &ACTION_NAMES,
            ActionMode::Autopilot => &AUTOPILOT_ACTION_NAMES,
        }
    }

    /// Check one action: the mode's length, all finite. `row` names it in a batch.
    pub fn check(&self, action: &[f32], row: Option<usize>) -> Result<(), TaskError> {
        let names = self.names();
        if action.len() != names.len() {
            return Err(TaskError::Action(format!(
                "{}: expected {} values ({}), got {}",
                if row.is_some() {
                    "actions row"
                } else {
                    "action"
                },
                names.len(),
                names.join(", "),
                action.len()
            )));
        }
        if let Some(k) = action.iter().position(|v| !v.is_finite()) {
            let at = match row {
                Some(r) => format!("actions[{r}, {k}]"),
                None => format!("action[{k}]"),
            };
            return Err(TaskError::Action(format!(
                "{at} ({}) is {}: actions must be finite numbers in [-1, 1]",
                names[k], action[k]
            )));
        }
        Ok(())
    }

    /// Physical controls (core order) for a surfaces action (validated, clipped here).
    pub fn controls_for(&self, action: &[f32]) -> [f64; N_CONTROLS] {
        let mut u = [0.0; N_CONTROLS];
        for a in 0..N_ACTIONS {
            let v = f64::from(action[a].clamp(-1.0, 1.0));
            u[ACTION_TO_CONTROL[a]] = self.lo[a] + (v + 1.0) * 0.5 * (self.hi[a] - self.lo[a]);
        }
        u
    }

    /// The surfaces action that commands controls `u` (inverse of
    /// [`Actions::controls_for`], clipped to `[-1, 1]`).
    pub fn action_for(&self, u: &[f64; N_CONTROLS]) -> [f32; N_ACTIONS] {
        let mut a = [0.0f32; N_ACTIONS];
        for k in 0..N_ACTIONS {
            let (lo, hi) = (self.lo[k], self.hi[k]);
            a[k] = ((u[ACTION_TO_CONTROL[k]] - lo) / (hi - lo) * 2.0 - 1.0).clamp(-1.0, 1.0) as f32;
        }
        a
    }

    /// The autopilot's commands for an autopilot action at state `x`: altitude (ft),
    /// heading (deg) and airspeed (ft/s), each the current value plus the clipped action
    /// times [`AUTOPILOT_COMMAND_RANGE`].
    pub fn commands_for(action: &[f32], x: &[f64; N_STATES]) -> [f64; 3] {
        let a = |k: usize| f64::from(action[k].clamp(-1.0, 1.0)) * AUTOPILOT_COMMAND_RANGE[k];
        [
            x[idx::ALT] + a(0),
            wrap_deg(x[idx::PSI].to_degrees() + a(1)),
            x[idx::VT] + a(2),
        ]
    }

    /// This agent step's controls and the surfaces action they are, for a validated
    /// `action` at state `x` with outputs `y`. Surfaces mode: the action's controls.
    /// Autopilot mode: one autopilot sample (advancing `ap`), its commands held within the
    /// surface ranges. `None` if the autopilot cannot run there (non-finite outputs, VT ≤ 0):
    /// the step is then refused, `ap` unchanged.
    pub fn apply(
        &self,
        action: &[f32],
        x: &[f64; N_STATES],
        y: &[f64; N_OUTPUTS],
        ap: &mut AutopilotState,
    ) -> Option<([f64; N_CONTROLS], [f32; N_ACTIONS])> {
        let Some(autopilot) = &self.autopilot else {
            let mut applied = [0.0f32; N_ACTIONS];
            for (c, a) in applied.iter_mut().zip(action) {
                *c = a.clamp(-1.0, 1.0);
            }
            return Some((self.controls_for(action), applied));
        };
        let [alt, heading, vt] = Self::commands_for(action, x);
        let inputs = AutopilotInputs::from_f16_state(x, y[out::AN], alt, heading, vt);
        let (cmd, next) = autopilot.step(ap, &inputs).ok()?;
        *ap = next;
        let mut u = cmd.to_f16_controls();
        for (k, &c) in ACTION_TO_CONTROL.iter().enumerate() {
            u[c] = u[c].clamp(self.lo[k], self.hi[k]);
        }
        Some((u, self.action_for(&u)))
    }
}
