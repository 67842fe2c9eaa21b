//! Numerical linearization (Stevens & Lewis Sec. 3.7): `ẋ = A x + B u`, `y = C x + D u`
//! about any state/control point, by central differences of [`Aircraft::derivatives`].
//!
//! The outputs are all states followed by the aircraft's outputs (AN, ALAT, Mach, q̄, thrust
//! for the F-16). Every matrix carries the names and units of its rows and columns.

use nalgebra::DMatrix;

use crate::error::ModelError;
use crate::math::vector::StateVector;
use crate::model::aircraft::{Aircraft, VarInfo};

pub use crate::model::partition::Partition;
// The aircraft's own partitions, at the path the faces have always used.
pub use crate::aircraft::f16_model::F16_PARTITIONS;
pub use crate::aircraft::transport::TRANSPORT_PARTITIONS;

/// Central-difference step of variable `i`, relative to `max(|value|, 1)`.
pub const DEFAULT_REL_STEP: f64 = 1e-5;

/// Which named vector of a [`LinearModel`] a variable belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Role {
    /// A state (columns of A and C).
    State,
    /// An input (columns of B and D).
    Input,
    /// An output (rows of C and D).
    Output,
}

/// A linear model with named, unit-carrying rows and columns.
#[derive(Debug, Clone, PartialEq)]
pub struct LinearModel {
    /// State variables (columns of A and C, rows of A and B).
    pub states: Vec<VarInfo>,
    /// Inputs (columns of B and D).
    pub inputs: Vec<VarInfo>,
    /// Outputs (rows of C and D).
    pub outputs: Vec<VarInfo>,
    /// ∂ẋ/∂x.
    pub a: DMatrix<f64>,
    /// ∂ẋ/∂u.
    pub b: DMatrix<f64>,
    /// ∂y/∂x.
    pub c: DMatrix<f64>,
    /// ∂y/∂u.
    pub d: DMatrix<f64>,
}

/// Linearize `aircraft` about `(x, u)` with central differences, step
/// `rel_step · max(|value|, 1)` per variable.
pub fn linearize<A: Aircraft>(
    aircraft: &A,
    x: &A::State,
    u: &A::Controls,
    rel_step: f64,
) -> Result<LinearModel, ModelError> {
    let n = A::State::LEN;
    let m = A::Controls::LEN;
    let q = A::Outputs::LEN;
    let p = n + q;
    aircraft.derivatives(x, u)?;
    // f(x, u) -> (xdot, y) stacked as one vector of n + p.
    let eval = |x: &A::State, u: &A::Controls| -> Result<Vec<f64>, ModelError> {
        let d = aircraft.derivatives(x, u)?;
        let mut v = Vec::with_capacity(n + p);
        v.extend_from_slice(d.state_dot.as_slice());
        v.extend_from_slice(x.as_slice());
        v.extend_from_slice(d.outputs.as_slice());
        Ok(v)
    };
    let mut ax = DMatrix::zeros(n, n);
    let mut cx = DMatrix::zeros(p, n);
    for j in 0..n {
        let h = rel_step * x.as_slice()[j].abs().max(1.0);
        let (mut xp, mut xm) = (*x, *x);
        xp.as_mut_slice()[j] += h;
        xm.as_mut_slice()[j] -= h;
        let (fp, fm) = (eval(&xp, u)?, eval(&xm, u)?);
        for i in 0..n {
            ax[(i, j)] = (fp[i] - fm[i]) / (2.0 * h);
        }
        for i in 0..p {
            cx[(i, j)] = (fp[n + i] - fm[n + i]) / (2.0 * h);
        }
    }
    // The state outputs are exact identities, not differences.
    for i in 0..n {
        for j in 0..n {
            cx[(i, j)] = if i == j { 1.0 } else { 0.0 };
        }
    }
    let mut bu = DMatrix::zeros(n, m);
    let mut du = DMatrix::zeros(p, m);
    for j in 0..m {
        let h = rel_step * u.as_slice()[j].abs().max(1.0);
        let (mut up, mut um) = (*u, *u);
        up.as_mut_slice()[j] += h;
        um.as_mut_slice()[j] -= h;
        let (fp, fm) = (eval(x, &up)?, eval(x, &um)?);
        for i in 0..n {
            bu[(i, j)] = (fp[i] - fm[i]) / (2.0 * h);
        }
        for i in n..p {
            du[(i, j)] = (fp[n + i] - fm[n + i]) / (2.0 * h);
        }
    }
    Ok(LinearModel {
        states: aircraft.state_info().to_vec(),
        inputs: aircraft.control_info().to_vec(),
        outputs: aircraft
            .state_info()
            .iter()
            .chain(aircraft.output_info())
            .copied()
            .collect(),
        a: ax,
        b: bu,
        c: cx,
        d: du,
    })
}

/// Why a sub-model could not be extracted.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("linear model has no {kind} named `{name}`")]
pub struct UnknownVariable {
    /// "state", "input" or "output".
    pub kind: &'static str,
    /// The name asked for.
    pub name: String,
}

fn indices(
    info: &[VarInfo],
    names: &[&str],
    kind: &'static str,
) -> Result<Vec<usize>, UnknownVariable> {
    names
        .iter()
        .map(|n| {
            info.iter()
                .position(|v| v.name == *n)
                .ok_or_else(|| UnknownVariable {
                    kind,
                    name: n.to_string(),
                })
        })
        .collect()
}

impl LinearModel {
    /// The sub-model on the named states, inputs and outputs (rows/columns selected, in the
    /// given order).
    pub fn select(
        &self,
        states: &[&str],
        inputs: &[&str],
        outputs: &[&str],
    ) -> Result<LinearModel, UnknownVariable> {
        let si = indices(&self.states, states, "state")?;
        let ii = indices(&self.inputs, inputs, "input")?;
        let oi = indices(&self.outputs, outputs, "output")?;
        let pick = |m: &DMatrix<f64>, r: &[usize], c: &[usize]| {
            DMatrix::from_fn(r.len(), c.len(), |i, j| m[(r[i], c[j])])
        };
        Ok(LinearModel {
            states: si.iter().map(|&i| self.states[i]).collect(),
            inputs: ii.iter().map(|&i| self.inputs[i]).collect(),
            outputs: oi.iter().map(|&i| self.outputs[i]).collect(),
            a: pick(&self.a, &si, &si),
            b: pick(&self.b, &si, &ii),
            c: pick(&self.c, &oi, &si),
            d: pick(&self.d, &oi, &ii),
        })
    }

    /// The sub-model of a [`Partition`].
    pub fn partition(&self, p: &Partition) -> Result<LinearModel, UnknownVariable> {
        self.select(p.states, p.inputs, p.outputs)
    }

    /// Index of a state, input or output by name; `kind` is `state`, `input` or `output`
    /// (any other kind finds nothing). See [`LinearModel::index_of`].
    pub fn index(&self, kind: &str, name: &str) -> Option<usize> {
        let role = match kind {
            "state" => Role::State,
            "input" => Role::Input,
            "output" => Role::Output,
            _ => return None,
        };
        self.index_of(role, name)
    }

    /// Index of a variable of `role` by name.
    pub fn index_of(&self, role: Role, name: &str) -> Option<usize> {
        let info = match role {
            Role::State => &self.states,
            Role::Input => &self.inputs,
            Role::Output => &self.outputs,
        };
        info.iter().position(|v| v.name == name)
    }
}
