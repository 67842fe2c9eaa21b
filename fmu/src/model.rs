//! What a model must provide to become an FMU: the [`FmuModel`] trait. The ABI layer
//! (`export.rs`), the state machine, the logger, the variable store and the saved-state
//! format are shared; a model brings its variable table ([`crate::Model`]) and the few
//! operations below, and never sees an FMI type or a C pointer.
//!
//! Two kinds of model implement it: an aircraft flown by the core's `Simulation`
//! ([`crate::aircraft::Flight`]) and the discrete autopilot ([`crate::autopilot`]).

use crate::error::FmuError;
use crate::logger::Logger;
use crate::model_description::Model;
use crate::serialize::{Image, Value};
use crate::variables::{Binding, Param, Variable};

/// Read-only view of the stored parameter and input values.
#[derive(Debug, Clone, Copy)]
pub struct Params<'a> {
    pub(crate) model: &'static Model,
    pub(crate) store: &'a [Option<Value>],
}

impl<'a> Params<'a> {
    /// A view of `store` (by value reference) for `model`.
    pub fn new(model: &'static Model, store: &'a [Option<Value>]) -> Params<'a> {
        Params { model, store }
    }

    fn value(&self, p: Param) -> Option<&Value> {
        let i = self
            .model
            .variables
            .iter()
            .position(|v| v.binding == Binding::Param(p))?;
        self.store[i].as_ref()
    }
    /// Whether the model has the parameter.
    pub fn has(&self, p: Param) -> bool {
        self.value(p).is_some()
    }
    /// A real parameter (0 when the model has none).
    pub fn real(&self, p: Param) -> f64 {
        match self.value(p) {
            Some(Value::Real(x)) => *x,
            _ => 0.0,
        }
    }
    /// An integer parameter (0 when absent).
    pub fn int(&self, p: Param) -> i32 {
        match self.value(p) {
            Some(Value::Integer(x)) => *x,
            _ => 0,
        }
    }
    /// A boolean parameter (false when absent).
    pub fn bool(&self, p: Param) -> bool {
        matches!(self.value(p), Some(Value::Boolean(true)))
    }
    /// A string parameter (empty when absent).
    pub fn string(&self, p: Param) -> &'a str {
        let i = self
            .model
            .variables
            .iter()
            .position(|v| v.binding == Binding::Param(p));
        match i.and_then(|i| self.store[i].as_ref()) {
            Some(Value::String(s)) => s,
            _ => "",
        }
    }
    /// The stored real value of the variable with value reference `vr` (NaN if none).
    pub fn real_at(&self, vr: usize) -> f64 {
        match self.store.get(vr) {
            Some(Some(Value::Real(x))) => *x,
            _ => f64::NAN,
        }
    }
}

/// How a step ended.
#[derive(Debug, Clone, PartialEq)]
pub enum Stepped {
    /// The model continues.
    Running,
    /// The model ended in this step (end of flight): `fmi2Discard`, `fmi2Terminated`.
    Ended {
        /// The time it ended, s.
        t_s: f64,
        /// Why.
        why: String,
    },
}

/// A model the shared FMU machinery can run. Every method is called only when the state
/// machine allows it; values passed in have been checked against the variable table (type,
/// causality, finiteness, min/max).
pub trait FmuModel: Send + Sized + 'static {
    /// The model (variable table, GUID, description).
    fn model() -> &'static Model;

    /// Build the running model from the parameters and inputs at initialization.
    /// `store` may be updated (e.g. inputs the master did not set take trimmed values);
    /// `set_by_master[vr]` tells which values the master set.
    fn initialize(
        store: &mut [Option<Value>],
        set_by_master: &[bool],
        start_time_s: f64,
    ) -> Result<Self, FmuError>;

    /// Called once when initialization ends (e.g. to open a recording); returns a line for
    /// the event log.
    fn start(&mut self, p: &Params, log: &Logger) -> Result<String, FmuError>;

    /// The model's time, s.
    fn time_s(&self) -> f64;

    /// Inputs with value references `changed` were set at a communication point; `p`
    /// already holds the new values. On error the caller restores the old values.
    fn set_inputs(
        &mut self,
        p: &Params,
        changed: &[u32],
        function: &'static str,
    ) -> Result<(), FmuError>;

    /// A real value not held in the store (an output).
    fn output(&mut self, v: &Variable, p: &Params) -> Result<f64, FmuError>;

    /// The first time derivative of an output, or `None` if it has none.
    fn output_derivative(&mut self, v: &Variable) -> Result<Option<f64>, FmuError>;

    /// Advance exactly `h_s` (positive, finite, jitter already removed). On error the model
    /// must be unchanged.
    fn step(&mut self, h_s: f64, p: &Params, log: &Logger) -> Result<Stepped, FmuError>;

    /// The numeric image for `fmi2GetFMUstate`.
    fn save(&self) -> Image;

    /// Rebuild from parameters `p` and an image made by [`FmuModel::save`].
    fn restore(p: &Params, image: &Image) -> Result<Self, String>;

    /// Close anything open (recordings) at terminate, reset or end of the model.
    fn finish(&mut self) -> Result<(), FmuError> {
        Ok(())
    }

    /// The static name of a variable in a saved event (`None`: unknown).
    fn event_name(name: &str) -> Option<&'static str> {
        Self::model().var_name(name)
    }
}
