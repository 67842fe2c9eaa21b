//! What a simulation reports as it flies: envelope exits and re-entries and ground contact,
//! each with its time ([`crate::Simulation::events`]).

use core::fmt;

/// What happened.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum EventKind {
    /// A variable left its data-envelope range.
    EnvelopeExit {
        /// Variable name.
        name: &'static str,
        /// Its value.
        value: f64,
        /// Range lower limit.
        min: f64,
        /// Range upper limit.
        max: f64,
    },
    /// A variable came back inside its range.
    EnvelopeReentry {
        /// Variable name.
        name: &'static str,
        /// Its value.
        value: f64,
    },
    /// The altitude fell below the ground elevation.
    GroundContact {
        /// Altitude at the end of the step, ft.
        alt_ft: f64,
    },
}

/// An event with its time.
#[derive(Debug, Clone, PartialEq)]
pub struct Event {
    /// Simulation time at the end of the step in which it happened, s.
    pub t_s: f64,
    /// What happened.
    pub kind: EventKind,
}

impl fmt::Display for Event {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.kind {
            EventKind::EnvelopeExit {
                name,
                value,
                min,
                max,
            } => write!(
                f,
                "t = {:.3} s: left the data envelope: {name} = {value:.6} outside [{min:.6}, {max:.6}]",
                self.t_s
            ),
            EventKind::EnvelopeReentry { name, value } => write!(
                f,
                "t = {:.3} s: back inside the data envelope: {name} = {value:.6}",
                self.t_s
            ),
            EventKind::GroundContact { alt_ft } => {
                write!(f, "t = {:.3} s: ground contact (alt_ft = {alt_ft:.3})", self.t_s)
            }
        }
    }
}
