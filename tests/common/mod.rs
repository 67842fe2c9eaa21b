//! Shared helpers for the integration tests: the reference data set as an oracle.
#![allow(dead_code)]

use serde_json::Value;

/// The verified reference data (a copy of the team's shared/f16/f16_model.json), parsed.
pub fn reference() -> Value {
    let text = include_str!("../data/f16_model.json");
    serde_json::from_str(text).expect("reference JSON parses")
}

/// A JSON array of numbers as `Vec<f64>`.
pub fn floats(v: &Value) -> Vec<f64> {
    v.as_array()
        .expect("array")
        .iter()
        .map(|x| x.as_f64().expect("number"))
        .collect()
}

/// Relative difference with an absolute floor for values near zero.
pub fn rel_err(got: f64, want: f64) -> f64 {
    (got - want).abs() / want.abs().max(1e-12)
}
