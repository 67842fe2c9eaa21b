//! [`Partition`]: a decoupled sub-model (states, inputs, outputs by name) of an aircraft's
//! linear model, e.g. the longitudinal and lateral-directional dynamics of Stevens & Lewis
//! Sec. 3.7/3.8. Each aircraft declares its own ([`crate::Aircraft::partitions`]).

/// A subset of states and inputs (and outputs) forming a decoupled sub-model.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Partition {
    /// Name (`longitudinal`, `lateral`).
    pub name: &'static str,
    /// State names, in order.
    pub states: &'static [&'static str],
    /// Input names.
    pub inputs: &'static [&'static str],
    /// Output names (states or aircraft outputs).
    pub outputs: &'static [&'static str],
}
