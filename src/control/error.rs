//! The control library's error type and the parameter checks every block shares.

use thiserror::Error;

/// A control block was configured or driven with invalid numbers.
#[derive(Debug, Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum ControlError {
    /// A parameter is NaN, infinite or outside its allowed range.
    #[error("control parameter `{name}` = {value}: {problem}")]
    InvalidParameter {
        /// The parameter's name (with its unit suffix).
        name: &'static str,
        /// Its value.
        value: f64,
        /// What is wrong.
        problem: &'static str,
    },
    /// A lower limit is not below its upper limit.
    #[error("limits of `{name}`: min {min} must be below max {max}")]
    InvalidLimits {
        /// What the limits bound.
        name: &'static str,
        /// Lower limit.
        min: f64,
        /// Upper limit.
        max: f64,
    },
    /// An input to a step is NaN or infinite; the state was left unchanged.
    #[error("input `{name}` is not finite ({value}); state unchanged")]
    NonFiniteInput {
        /// The input's name.
        name: &'static str,
        /// Its value.
        value: f64,
    },
}

/// `Ok(v)` when `v` is finite, else [`ControlError::InvalidParameter`].
pub(crate) fn finite(name: &'static str, v: f64) -> Result<f64, ControlError> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(ControlError::InvalidParameter {
            name,
            value: v,
            problem: "must be finite",
        })
    }
}

/// `Ok(v)` when `v` is finite and > 0.
pub(crate) fn positive(name: &'static str, v: f64) -> Result<f64, ControlError> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(ControlError::InvalidParameter {
            name,
            value: v,
            problem: "must be a positive finite number",
        })
    }
}

/// `Ok(v)` when `v` is finite and ≥ 0.
pub(crate) fn non_negative(name: &'static str, v: f64) -> Result<f64, ControlError> {
    if v.is_finite() && v >= 0.0 {
        Ok(v)
    } else {
        Err(ControlError::InvalidParameter {
            name,
            value: v,
            problem: "must be a non-negative finite number",
        })
    }
}

/// `Ok((min, max))` when both are non-NaN and `min < max` (infinite limits are allowed).
pub(crate) fn limits(name: &'static str, min: f64, max: f64) -> Result<(f64, f64), ControlError> {
    if min < max {
        Ok((min, max))
    } else {
        Err(ControlError::InvalidLimits { name, min, max })
    }
}
