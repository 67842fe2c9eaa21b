//! The four flight tasks of the Gymnasium envs, one file each (paired one-to-one with
//! `env/python/acsim/envs/*.py`) behind one trait ([`contract::TaskDef`]): observation
//! entries, reward table, targets and reset sampling. [`TaskKind::def`] is the one place
//! that branches on the kind; the episode engine ([`crate::episode`]) and the batch engine
//! ([`crate::batch`]) are the same for every task.

pub mod altitude_hold;
pub mod attitude_tracking;
pub mod contract;
pub mod heading_hold;
pub mod waypoints;

use contract::{RewardTerm, TaskDef};

use crate::config::info_layout;

/// Which task.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TaskKind {
    /// Hold a target altitude (and the trim airspeed, wings level).
    AltitudeHold,
    /// Hold heading, altitude and airspeed targets.
    HeadingHold,
    /// Track roll and pitch commands that change every
    /// [`attitude_tracking::COMMAND_PERIOD_S`].
    AttitudeTracking,
    /// Fly through [`contract::N_WAYPOINTS`] waypoints in order.
    Waypoints,
}

impl TaskKind {
    /// All tasks, in registration order.
    pub const ALL: [TaskKind; 4] = [
        TaskKind::AltitudeHold,
        TaskKind::HeadingHold,
        TaskKind::AttitudeTracking,
        TaskKind::Waypoints,
    ];

    /// The task's definition (the one dispatch on the kind).
    pub fn def(self) -> &'static dyn TaskDef {
        match self {
            TaskKind::AltitudeHold => &altitude_hold::AltitudeHold,
            TaskKind::HeadingHold => &heading_hold::HeadingHold,
            TaskKind::AttitudeTracking => &attitude_tracking::AttitudeTracking,
            TaskKind::Waypoints => &waypoints::Waypoints,
        }
    }

    /// The task's name (`altitude_hold`, `heading_hold`, `attitude_tracking`, `waypoints`).
    pub fn name(self) -> &'static str {
        self.def().name()
    }

    /// The task of a name, if any.
    pub fn from_name(name: &str) -> Option<TaskKind> {
        TaskKind::ALL.into_iter().find(|k| k.name() == name)
    }

    /// Observation entries, index by index.
    pub fn obs_names(self) -> &'static [&'static str] {
        self.def().obs_names()
    }

    /// The reward table (`info["reward_<name>"]`); the reward is the sum of the terms.
    pub fn rewards(self) -> &'static [RewardTerm] {
        self.def().rewards()
    }

    /// The task's current targets (`info["target"]`), with units.
    pub fn target_names(self) -> &'static [&'static str] {
        self.def().target_names()
    }

    /// Length of the observation vector.
    pub fn obs_len(self) -> usize {
        self.obs_names().len()
    }

    /// Length of one info row (see [`crate::episode::Task::write_info`]).
    pub fn info_len(self) -> usize {
        info_layout::TARGET + self.target_names().len() + self.rewards().len() + 1
    }
}
