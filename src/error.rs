//! Typed errors of the core: aircraft data, model evaluation and simulation.
//!
//! Every variant says *what* went wrong and *where* (table, variable, time), so that the
//! faces (CLI, FMU, Python) can show the message as it is.

use thiserror::Error;

/// A problem with aircraft data (an embedded data set or a user's aircraft file), or with a
/// value given at run time ([`DataError::InvalidInput`]).
#[derive(Debug, Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum DataError {
    /// The file is not valid TOML or does not have the expected fields.
    #[error("aircraft data: cannot parse: {message}")]
    Parse {
        /// The parser's message (with line and column).
        message: String,
    },
    /// A file could not be read.
    #[error("aircraft data: cannot read {path}: {message}")]
    Io {
        /// The path that was asked for.
        path: String,
        /// The operating system's message.
        message: String,
    },
    /// A table is missing from the data.
    #[error("aircraft data: table `{table}` is missing")]
    MissingTable {
        /// The table's key.
        table: String,
    },
    /// A table's values do not have the shape its axes imply.
    #[error("aircraft data: table `{table}`: {problem}")]
    Shape {
        /// The table's key.
        table: String,
        /// What is wrong, e.g. "row 3 has 11 values, the `alpha_deg` axis has 12 breakpoints".
        problem: String,
    },
    /// Breakpoints of an axis are not strictly increasing (or too few).
    #[error("aircraft data: table `{table}`, axis `{axis}`: {problem}")]
    Axis {
        /// The table's key.
        table: String,
        /// The axis name.
        axis: String,
        /// What is wrong.
        problem: String,
    },
    /// A value is NaN or infinite.
    #[error("aircraft data: `{location}` is not finite ({value})")]
    NonFinite {
        /// Where: a table cell (`cx[2][5]`) or a constant (`constants.span_ft`).
        location: String,
        /// The offending value.
        value: f64,
    },
    /// A constant is outside the range in which the model makes sense.
    #[error("aircraft data: `{name}` = {value} is invalid: {problem}")]
    InvalidConstant {
        /// The constant's name.
        name: String,
        /// Its value.
        value: f64,
        /// Why it is rejected.
        problem: String,
    },
    /// A value given at run time (c.g., wind, gust, start position, pilot station) is
    /// outside its range or not finite: the caller's input, not the aircraft data.
    #[error("`{name}` = {value} is invalid: {problem}")]
    InvalidInput {
        /// The input's name (`xcg`, `wind_north_fps`, `lat_deg`, ...).
        name: String,
        /// Its value.
        value: f64,
        /// Why it is rejected.
        problem: String,
    },
    /// The model does not offer a feature (e.g. gusts on the transport).
    #[error("the {model} model does not support {feature}")]
    Unsupported {
        /// The model's name.
        model: &'static str,
        /// The feature asked for.
        feature: &'static str,
    },
}

/// Parse an aircraft file's TOML into its serde type; the parser's message (with line and
/// column) is kept on one line.
pub(crate) fn parse_toml<T: serde::de::DeserializeOwned>(text: &str) -> Result<T, DataError> {
    toml::from_str(text).map_err(|e| DataError::Parse {
        message: e.to_string().trim_end().replace('\n', " | "),
    })
}

/// A model cannot be evaluated at the given state and controls.
#[derive(Debug, Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum ModelError {
    /// An input (state or control) is NaN or infinite.
    #[error("{kind} `{name}` is not finite ({value})")]
    NonFinite {
        /// "state" or "control".
        kind: &'static str,
        /// The variable's name.
        name: &'static str,
        /// The offending value.
        value: f64,
    },
    /// A variable is outside the domain where the model's equations are defined
    /// (not the data envelope: outside this domain the equations divide by zero or read
    /// beyond any sensible extrapolation).
    #[error("`{name}` = {value} is outside the model's domain [{min}, {max}]")]
    OutOfDomain {
        /// The variable's name.
        name: &'static str,
        /// Its value.
        value: f64,
        /// Lower limit of the domain.
        min: f64,
        /// Upper limit of the domain.
        max: f64,
    },
}

/// A simulation step failed; the simulation's state is left as it was before the step.
#[derive(Debug, Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum SimError {
    /// Turbulence could not be advanced or restored, or the model takes no gusts.
    #[error("at t = {t_s} s: turbulence: {source}")]
    Turbulence {
        /// Simulation time, s.
        t_s: f64,
        /// What went wrong.
        #[source]
        source: TurbulenceCause,
    },
    /// The actuator list does not have one entry per control.
    #[error("actuators: expected one entry per control ({expected}), got {got}")]
    ActuatorCount {
        /// Number of controls.
        expected: usize,
        /// Entries given.
        got: usize,
    },
    /// The model could not be evaluated during the step.
    #[error("at t = {t_s} s: {source}")]
    Model {
        /// Simulation time at the start of the failed step.
        t_s: f64,
        /// What the model reported.
        source: ModelError,
    },
    /// The integrated state became NaN or infinite (numerical blow-up).
    #[error("at t = {t_s} s: state `{name}` became non-finite; step rejected")]
    NonFiniteState {
        /// Simulation time at the start of the failed step.
        t_s: f64,
        /// The first non-finite state variable.
        name: &'static str,
    },
    /// A step size or duration is not a positive finite number.
    #[error("`{name}` = {value} must be a positive finite number")]
    InvalidStep {
        /// The argument's name (`dt_s`, `duration_s`, ...).
        name: &'static str,
        /// Its value.
        value: f64,
    },
    /// The adaptive integrator could not meet its tolerance.
    #[error("at t = {t_s} s: adaptive step size fell to {h_s} s without meeting the tolerance")]
    StepSizeTooSmall {
        /// Time at which the step size collapsed.
        t_s: f64,
        /// The step size reached.
        h_s: f64,
    },
    /// The simulation already ended (ground contact, or envelope exit with the stop policy).
    #[error("the flight ended at t = {t_s} s ({reason}); reset the simulation to fly again")]
    Ended {
        /// When it ended.
        t_s: f64,
        /// Why it ended.
        reason: String,
    },
}

/// Why the turbulence of a simulation failed (the source of [`SimError::Turbulence`]).
#[derive(Debug, Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum TurbulenceCause {
    /// The aircraft refused the gust (e.g. it takes none).
    #[error("{0}")]
    Gust(#[from] DataError),
    /// The Dryden generator failed (bad input, corrupt saved state).
    #[error("{0}")]
    Generator(#[from] TurbulenceError),
    /// A snapshot and the simulation disagree on whether there is turbulence.
    #[error("{0}")]
    Snapshot(&'static str),
}

/// A problem with turbulence inputs or a saved turbulence state.
#[derive(Debug, Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum TurbulenceError {
    /// A severity name that is not one of `none`, `light`, `moderate`, `severe`.
    #[error("turbulence: unknown severity `{name}` (expected none, light, moderate or severe)")]
    UnknownSeverity {
        /// The name that was given.
        name: String,
    },
    /// An input (span, step, airspeed, altitude) is NaN, infinite or out of range.
    #[error("turbulence: `{name}` = {value} is invalid: {problem}")]
    InvalidInput {
        /// The input's name, with its unit (`dt_s`, `vt_fps`, …).
        name: &'static str,
        /// Its value.
        value: f64,
        /// Why it is rejected.
        problem: &'static str,
    },
    /// A saved state has the wrong number of words.
    #[error("turbulence state: {found} words, expected {expected}")]
    StateLength {
        /// The length of a Dryden state.
        expected: usize,
        /// The length given.
        found: usize,
    },
    /// A saved state does not start with the Dryden state tag (wrong data or version).
    #[error(
        "turbulence state: word 0 is {found:#018x}, not the Dryden state tag {expected:#018x}"
    )]
    StateTag {
        /// The tag of this format.
        expected: u64,
        /// The word found.
        found: u64,
    },
    /// A saved filter state, cached normal or output is NaN or infinite.
    #[error("turbulence state: word {index} (`{name}`) is not finite ({value})")]
    NonFiniteState {
        /// Index of the word.
        index: usize,
        /// What the word holds.
        name: &'static str,
        /// Its value as f64.
        value: f64,
    },
    /// A saved state is otherwise inconsistent (all-zero generator, bad flag).
    #[error("turbulence state: {problem}")]
    InvalidState {
        /// What is wrong.
        problem: &'static str,
    },
}

impl DataError {
    /// [`DataError::InvalidInput`] for the run-time input `name`.
    pub fn input(name: &str, value: f64, problem: impl Into<String>) -> DataError {
        DataError::InvalidInput {
            name: name.into(),
            value,
            problem: problem.into(),
        }
    }

    /// The first non-finite of the run-time inputs `values` (named by `names`, in order) as
    /// [`DataError::InvalidInput`]; `Ok` when all are finite.
    pub fn finite_inputs(names: &[&str], values: &[f64]) -> Result<(), DataError> {
        match values.iter().position(|v| !v.is_finite()) {
            None => Ok(()),
            Some(i) => Err(DataError::input(names[i], values[i], "must be finite")),
        }
    }
}
