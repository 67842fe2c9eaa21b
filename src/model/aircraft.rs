//! The [`Aircraft`] trait: what trim, linearization and simulation need from a model.

use crate::error::ModelError;
use crate::math::vector::StateVector;
pub(crate) use crate::model::variables::var;
pub use crate::model::variables::{VarInfo, VarKind};

/// One limit of an aircraft's data envelope: the range in which its data are valid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EnvelopeLimit {
    /// The variable the limit applies to.
    pub var: VarKind,
    /// Variable name (as in the aircraft's [`VarInfo`] table).
    pub name: &'static str,
    /// Lower limit, in the variable's own unit.
    pub min: f64,
    /// Upper limit, in the variable's own unit.
    pub max: f64,
}

impl EnvelopeLimit {
    /// The value this limit checks, read from a state and control vector (NaN for an
    /// output limit: use [`EnvelopeLimit::value_with`]).
    pub fn value<S: StateVector, C: StateVector>(&self, x: &S, u: &C) -> f64 {
        match self.var {
            VarKind::State(i) => x.as_slice()[i],
            VarKind::Control(i) => u.as_slice()[i],
            VarKind::Output(_) => f64::NAN,
        }
    }

    /// The value this limit checks, from state, controls and (for output limits) outputs.
    pub fn value_with<S: StateVector, C: StateVector, O: StateVector>(
        &self,
        x: &S,
        u: &C,
        outputs: Option<&O>,
    ) -> f64 {
        match self.var {
            VarKind::Output(i) => outputs.map_or(f64::NAN, |y| y.as_slice()[i]),
            _ => self.value(x, u),
        }
    }

    /// True when `value` lies within `[min, max]`.
    pub fn contains(&self, value: f64) -> bool {
        value >= self.min && value <= self.max
    }
}

/// The result of one model evaluation: state derivative and the model's outputs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Derivatives<S, O> {
    /// Time derivative of the state vector, in state units per second.
    pub state_dot: S,
    /// The model's outputs (see [`Aircraft::output_info`]).
    pub outputs: O,
}

/// An aircraft model: a pure function from state and controls to state derivative.
///
/// Implementations are plain data (`Clone`, `Send`, `Sync`): a simulation, an FMU instance or
/// a vector-env slot owns one by value.
pub trait Aircraft: Clone + Send + Sync + core::fmt::Debug {
    /// State vector, e.g. `[f64; 13]` for the F-16.
    type State: StateVector;
    /// Control vector.
    type Controls: StateVector;
    /// Output vector.
    type Outputs: StateVector;

    /// Short identifier (`f16`, `transport`).
    fn name(&self) -> &'static str;
    /// The state variables, in state-vector order.
    fn state_info(&self) -> &'static [VarInfo];
    /// The control inputs, in control-vector order.
    fn control_info(&self) -> &'static [VarInfo];
    /// The outputs, in output-vector order.
    fn output_info(&self) -> &'static [VarInfo];
    /// The data envelope: leaving it is reported by the simulation, never clipped.
    fn envelope(&self) -> &[EnvelopeLimit];
    /// Index of the altitude state (positive up, ft), if the model has one; models without
    /// (round Earth) override [`Aircraft::altitude_ft`].
    fn altitude_index(&self) -> Option<usize>;
    /// Decoupled sub-models for linear analysis (e.g. longitudinal and lateral).
    fn partitions(&self) -> &'static [crate::model::partition::Partition] {
        &[]
    }

    /// Altitude (positive up, ft) at state `x`, for ground contact and air data. The default
    /// reads [`Aircraft::altitude_index`]; round-Earth models compute the geodetic height.
    fn altitude_ft(&self, x: &Self::State) -> f64 {
        self.altitude_index().map_or(f64::NAN, |i| x.as_slice()[i])
    }
    /// Airspeed (ft/s) at state `x`, e.g. for turbulence scale lengths. The default reads
    /// state 0 (VT in every wind-axis model).
    fn airspeed_fps(&self, x: &Self::State) -> f64 {
        x.as_slice()[0]
    }
    /// The wing span that scales rotational gusts, ft, when the model takes gusts
    /// ([`Aircraft::set_gust`]); `None` when it does not.
    fn gust_span_ft(&self) -> Option<f64> {
        None
    }
    /// Set the turbulent gust the aerodynamics see (body axes). The default rejects it.
    fn set_gust(&mut self, gust: crate::earth::air::Gust) -> Result<(), crate::error::DataError> {
        let _ = gust;
        Err(crate::error::DataError::Unsupported {
            model: self.name(),
            feature: "gusts",
        })
    }
    /// The aircraft's own control actuators, one entry per control in control order (`None`
    /// for a channel without a servo, e.g. a throttle whose engine lag is a state). Empty
    /// when the aircraft has no actuator model. A simulation flies them only when asked to.
    fn default_actuators(&self) -> Vec<Option<crate::model::actuator::Actuator>> {
        Vec::new()
    }
    /// Where the aircraft's position and attitude lie in a sample, for a viewer; `None` when
    /// the model has no pose.
    fn pose(&self) -> Option<crate::model::pose::PoseSource> {
        None
    }
    /// Project a state back onto its manifold after an integration step (e.g. normalize an
    /// attitude quaternion). The default does nothing.
    fn project_state(&self, x: &mut Self::State) {
        let _ = x;
    }

    /// State derivative and outputs at `(x, u)`: the one function that trim, linearization,
    /// simulation and every face call.
    ///
    /// Errors on non-finite inputs and outside the equations' domain; never returns NaN.
    fn derivatives(
        &self,
        x: &Self::State,
        u: &Self::Controls,
    ) -> Result<Derivatives<Self::State, Self::Outputs>, ModelError>;
}

/// Reject non-finite entries of `v`, naming the variable from `info`.
pub(crate) fn check_finite<V: StateVector>(
    kind: &'static str,
    v: &V,
    info: &'static [VarInfo],
) -> Result<(), ModelError> {
    match v.first_non_finite() {
        None => Ok(()),
        Some(i) => Err(ModelError::NonFinite {
            kind,
            name: info[i].name,
            value: v.as_slice()[i],
        }),
    }
}

/// Reject `value` outside `(min, max)` (open interval: the ends are singular).
pub(crate) fn check_open_domain(
    name: &'static str,
    value: f64,
    min: f64,
    max: f64,
) -> Result<(), ModelError> {
    if value > min && value < max {
        Ok(())
    } else {
        Err(ModelError::OutOfDomain {
            name,
            value,
            min,
            max,
        })
    }
}

/// Validate a c.g. position `xcg`, a fraction of the mean aerodynamic chord: finite, in
/// [0, 1].
pub(crate) fn check_xcg(xcg: f64) -> Result<f64, crate::error::DataError> {
    if xcg.is_finite() && (0.0..=1.0).contains(&xcg) {
        Ok(xcg)
    } else {
        Err(crate::error::DataError::input(
            "xcg",
            xcg,
            "must be a finite fraction of the mean chord in [0, 1]",
        ))
    }
}
