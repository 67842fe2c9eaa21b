//! The closed-loop reference: the F-16 `Simulation` (optionally with its servo actuators)
//! flown by the [`Autopilot`] sampled every `dt`, with exactly the semantics of
//! `Autopilot.fmu` + `F16.fmu` under a master that exchanges values at the communication
//! points `t_k = k·dt` (fmpy's container FMU, a Jacobi master, with communication step `dt`).
//!
//! # The loop
//!
//! At `t_k` the autopilot samples the aircraft (`x_k`, AN at `x_k`) and the commands in
//! force at `t_k`, and computes `(y_k, s_{k+1}) = step(s_k, u_k)`. The aircraft flies
//! `y_{k−1}` over `[t_k, t_{k+1})` — the autopilot FMU outputs `y_k` only after its step, so
//! the surface commands lag the measurements by one sample, as in a digital flight computer —
//! with `y_{−1}` the trim feed-forward. The aircraft integrates each interval with its own
//! `SimConfig` (the FMU's internal sub-steps), time kept as `k·dt`.
//!
//! The FMU composition (`fmu/`, `tests/python/test_fmu_system.py`) is compared to this
//! function's trajectory; an in-process composition of the two FMUs in
//! `fmu/tests/composition.rs` equals it bit for bit.

use thiserror::Error;

use super::{Autopilot, AutopilotInputs, AutopilotOutputs, AutopilotState};
use crate::aircraft::f16_model::{out, F16Controls, F16State, F16};
use crate::control::ControlError;
use crate::error::{ModelError, SimError};
use crate::model::aircraft::Aircraft;
use crate::sim::schedule::{ScheduleError, TimeTable};
use crate::sim::simulation::{SimConfig, Simulation};

/// The pilot's commands to the autopilot.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Commands {
    /// Commanded altitude, ft.
    pub alt_cmd_ft: f64,
    /// Commanded heading, deg.
    pub heading_cmd_deg: f64,
    /// Commanded true airspeed, ft/s.
    pub vt_cmd_fps: f64,
}

/// Commands that change at given times: `initial` until the first entry, then each entry's
/// commands from its time on (entries in increasing time).
#[derive(Debug, Clone, PartialEq)]
pub struct CommandSchedule {
    /// The commands before the first change.
    pub initial: Commands,
    /// `(t_s, commands)`: in force from `t_s` on.
    pub changes: Vec<(f64, Commands)>,
}

impl CommandSchedule {
    /// The commands in force at `t_s` (a change at exactly `t_s` is in force).
    pub fn at(&self, t_s: f64) -> Commands {
        self.changes
            .iter()
            .rev()
            .find(|(t, _)| *t <= t_s)
            .map_or(self.initial, |(_, c)| *c)
    }
}

/// One sample of the closed loop, at `t_s`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Time, s.
    pub t_s: f64,
    /// Aircraft state.
    pub state: F16State,
    /// Control positions the aircraft sees (the actuator states).
    pub surfaces: F16Controls,
    /// Controls commanded to the aircraft over `[t_s, t_s + dt)`: the previous sample's
    /// autopilot outputs.
    pub controls: F16Controls,
    /// Normal load factor AN at this state, g.
    pub an_g: f64,
    /// The pilot's commands in force.
    pub commands: Commands,
    /// The autopilot's outputs computed at this sample (flown from the next one).
    pub autopilot: AutopilotOutputs,
    /// The autopilot state at this sample (before the update).
    pub autopilot_state: AutopilotState,
}

impl Sample {
    /// The sample as one row of numbers, the order a trajectory file's columns take: time,
    /// state, surfaces, controls, AN, then the altitude, heading and airspeed commands.
    pub fn row(&self) -> Vec<f64> {
        let mut row = vec![self.t_s];
        row.extend(self.state);
        row.extend(self.surfaces);
        row.extend(self.controls);
        row.push(self.an_g);
        let c = &self.commands;
        row.extend([c.alt_cmd_ft, c.heading_cmd_deg, c.vt_cmd_fps]);
        row
    }
}

/// Why the closed loop could not be flown.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum ClosedLoopError {
    /// The simulation rejected a step or the initial point.
    #[error(transparent)]
    Sim(#[from] SimError),
    /// The model could not be evaluated.
    #[error(transparent)]
    Model(#[from] ModelError),
    /// The autopilot rejected its inputs.
    #[error("autopilot at t = {t_s} s: {source}")]
    Control {
        /// Time, s.
        t_s: f64,
        /// Cause.
        source: ControlError,
    },
    /// A bad duration.
    #[error("duration_s = {0} must be finite and non-negative")]
    Duration(f64),
    /// A malformed command schedule.
    #[error(transparent)]
    Commands(#[from] ScheduleError),
}

/// The header of a command-schedule CSV ([`CommandSchedule::parse_csv`]).
pub const COMMANDS_HEADER: &str = "t_s,alt_cmd_ft,heading_cmd_deg,vt_cmd_fps";

impl CommandSchedule {
    /// Parse a command schedule: a CSV with header [`COMMANDS_HEADER`] (`#` lines are
    /// comments); the first row, at t = 0, holds the initial commands, each later row is in
    /// force from its time on.
    pub fn parse_csv(text: &str) -> Result<CommandSchedule, ClosedLoopError> {
        const WHAT: &str = "command schedule";
        let t = TimeTable::parse_csv(text, WHAT)?;
        let err = |line: usize, message: String| ScheduleError {
            what: WHAT,
            line,
            message,
        };
        let expected = &COMMANDS_HEADER.split(',').collect::<Vec<_>>()[1..];
        if t.names != expected {
            return Err(err(
                t.header_line,
                format!(
                    "header `t_s,{}`: expected {COMMANDS_HEADER}",
                    t.names.join(",")
                ),
            )
            .into());
        }
        if t.times_s[0] != 0.0 {
            return Err(err(t.header_line + 1, "the first row must be at t_s = 0".into()).into());
        }
        let commands = |k: usize| {
            let v = t.row(k);
            Commands {
                alt_cmd_ft: v[0],
                heading_cmd_deg: v[1],
                vt_cmd_fps: v[2],
            }
        };
        Ok(CommandSchedule {
            initial: commands(0),
            changes: (1..t.times_s.len())
                .map(|k| (t.times_s[k], commands(k)))
                .collect(),
        })
    }
}

/// The autopilot's outputs before its first sample: the trim feed-forward.
pub fn feed_forward(ap: &Autopilot) -> AutopilotOutputs {
    AutopilotOutputs {
        throttle: ap.trim.throttle,
        elevator_deg: ap.trim.elevator_deg,
        aileron_deg: ap.trim.aileron_deg,
        rudder_deg: ap.trim.rudder_deg,
    }
}

/// The closed loop's parts.
#[derive(Debug, Clone)]
pub struct ClosedLoop {
    /// The aircraft.
    pub aircraft: F16,
    /// Its initial state (usually its trim).
    pub initial_state: F16State,
    /// The autopilot; its sample time is the loop's communication step.
    pub autopilot: Autopilot,
    /// The aircraft's simulation settings (integrator, internal step).
    pub config: SimConfig,
    /// Fly with the book's F-16 servo actuators.
    pub actuators: bool,
}

impl ClosedLoop {
    /// Fly `duration_s` (rounded to whole samples) under `schedule`; the trajectory has
    /// one [`Sample`] per sample time, `t = 0, dt, …`.
    pub fn fly(
        &self,
        schedule: &CommandSchedule,
        duration_s: f64,
    ) -> Result<Vec<Sample>, ClosedLoopError> {
        if !(duration_s.is_finite() && duration_s >= 0.0) {
            return Err(ClosedLoopError::Duration(duration_s));
        }
        let ap = &self.autopilot;
        let dt = ap.dt_s;
        let y_ff = feed_forward(ap);
        let mut sim = Simulation::new(
            self.aircraft.clone(),
            self.initial_state,
            y_ff.to_f16_controls(),
            0.0,
            self.config,
        )?;
        if self.actuators {
            let servos = sim.aircraft().default_actuators();
            sim.set_actuators(servos)?;
        }
        let n = (duration_s / dt).round() as usize;
        let mut s = AutopilotState::default();
        let mut out_run = Vec::with_capacity(n + 1);
        for k in 0..=n {
            let t_s = k as f64 * dt;
            let x = *sim.state();
            let an_g = sim.derivatives()?.outputs[out::AN];
            let c = schedule.at(t_s);
            let u = AutopilotInputs::from_f16_state(
                &x,
                an_g,
                c.alt_cmd_ft,
                c.heading_cmd_deg,
                c.vt_cmd_fps,
            );
            let (y, s_next) = ap
                .step(&s, &u)
                .map_err(|source| ClosedLoopError::Control { t_s, source })?;
            out_run.push(Sample {
                t_s,
                state: x,
                surfaces: *sim.surfaces(),
                controls: *sim.controls(),
                an_g,
                commands: c,
                autopilot: y,
                autopilot_state: s,
            });
            if k == n {
                break;
            }
            sim.step(dt)?;
            sim.set_controls(y.to_f16_controls())?;
            s = s_next;
        }
        Ok(out_run)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::trim::{trim, TrimOptions, TrimTarget};

    fn loop_at(vt: f64, alt: f64) -> (ClosedLoop, Commands) {
        let f16 = F16::new().with_xcg(0.3).unwrap();
        let tp = trim(&f16, &TrimTarget::level(vt, alt), &TrimOptions::default()).unwrap();
        let cl = ClosedLoop {
            aircraft: f16,
            initial_state: tp.state,
            autopilot: Autopilot::for_trim(&tp, 0.02).unwrap(),
            config: SimConfig::default(),
            actuators: true,
        };
        let hold = Commands {
            alt_cmd_ft: alt,
            heading_cmd_deg: 0.0,
            vt_cmd_fps: vt,
        };
        (cl, hold)
    }

    #[test]
    fn the_trim_is_held_and_the_first_interval_flies_the_feed_forward() {
        let (cl, hold) = loop_at(600.0, 10_000.0);
        let run = cl
            .fly(
                &CommandSchedule {
                    initial: hold,
                    changes: vec![],
                },
                10.0,
            )
            .unwrap();
        assert_eq!(run.len(), 501);
        assert_eq!(
            run[0].controls,
            feed_forward(&cl.autopilot).to_f16_controls()
        );
        assert_eq!(run[1].controls, run[0].autopilot.to_f16_controls());
        let last = run.last().unwrap();
        assert!(
            (last.state[11] - 10_000.0).abs() < 0.5,
            "{}",
            last.state[11]
        );
        assert!((last.state[0] - 600.0).abs() < 0.1, "{}", last.state[0]);
    }

    #[test]
    fn commanded_climb_turn_and_speed_are_reached_with_actuators_and_a_sample_delay() {
        let (cl, hold) = loop_at(600.0, 10_000.0);
        let sched = CommandSchedule {
            initial: hold,
            changes: vec![
                (
                    1.01,
                    Commands {
                        alt_cmd_ft: 12_000.0,
                        ..hold
                    },
                ),
                (
                    30.01,
                    Commands {
                        alt_cmd_ft: 12_000.0,
                        heading_cmd_deg: 90.0,
                        vt_cmd_fps: 600.0,
                    },
                ),
            ],
        };
        // At 600 ft/s the 30° bank limit turns 1.8°/s: 90° takes about 50 s.
        let run = cl.fly(&sched, 100.0).unwrap();
        let at = |t: f64| &run[(t / 0.02).round() as usize];
        assert_eq!(at(1.0).commands.alt_cmd_ft, 10_000.0);
        assert_eq!(at(1.02).commands.alt_cmd_ft, 12_000.0);
        let alt = at(30.0).state[11];
        assert!((alt - 12_000.0).abs() < 30.0, "altitude {alt}");
        let psi = at(100.0).state[5].to_degrees();
        assert!((psi - 90.0).abs() < 2.0, "heading {psi}");
        for smp in &run {
            assert!(smp.surfaces[1].abs() <= 25.0 && smp.surfaces[2].abs() <= 21.5);
        }
    }
}
