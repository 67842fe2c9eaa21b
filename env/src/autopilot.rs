//! The core's F-16 autopilot (`acsim::autopilot`, Stevens & Lewis Ch. 4 style: pitch-rate
//! CAS, altitude/heading/airspeed hold around the trim) as `acsim.Autopilot`: one sampled
//! controller with its state kept here. The envs' baseline policy (`acsim.AutopilotPolicy`)
//! drives it; nothing of the control law is re-implemented in Python.

use acsim::autopilot::{
    Autopilot, AutopilotGains, AutopilotInputs, AutopilotState, TrimFeedForward, GAINS,
};
use acsim::f16_model::ctrl;
use acsim::rigid_body::idx;
use numpy::{PyArray1, PyReadonlyArray1};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::errors::{value, Result};
use crate::model::fixed;

/// The F-16 autopilot with the default (book-condition) gains and a trim as feed-forward.
#[pyclass(module = "acsim._core", name = "Autopilot")]
#[derive(Debug, Clone)]
pub struct PyAutopilot {
    ap: Autopilot,
    state: AutopilotState,
}

#[pymethods]
impl PyAutopilot {
    /// An autopilot sampled every `dt_s` with the trim (`trim_state`, 13 core units;
    /// `trim_controls`, 4) as feed-forward.
    #[new]
    fn new(
        trim_state: PyReadonlyArray1<'_, f64>,
        trim_controls: PyReadonlyArray1<'_, f64>,
        dt_s: f64,
    ) -> Result<Self> {
        let x: [f64; 13] = fixed("trim_state", &trim_state)?;
        let u: [f64; 4] = fixed("trim_controls", &trim_controls)?;
        let trim = TrimFeedForward {
            throttle: u[ctrl::THROTTLE],
            elevator_deg: u[ctrl::ELEVATOR],
            aileron_deg: u[ctrl::AILERON],
            rudder_deg: u[ctrl::RUDDER],
            alpha_rad: x[idx::ALPHA],
        };
        Ok(PyAutopilot {
            ap: Autopilot::new(dt_s, AutopilotGains::default(), trim)?,
            state: AutopilotState::default(),
        })
    }

    /// One sample: the control commands (4: throttle, elevator_deg, aileron_deg,
    /// rudder_deg; clamped to the F-16 limits) for the aircraft `state` (13, core units)
    /// with normal load factor `an_g`, and the commands. Advances the controller's state;
    /// on error (non-finite input, VT ≤ 0) the state is unchanged.
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        state: PyReadonlyArray1<'py, f64>,
        an_g: f64,
        alt_cmd_ft: f64,
        heading_cmd_deg: f64,
        vt_cmd_fps: f64,
    ) -> Result<Bound<'py, PyArray1<f64>>> {
        let x: [f64; 13] = fixed("state", &state)?;
        let inputs =
            AutopilotInputs::from_f16_state(&x, an_g, alt_cmd_ft, heading_cmd_deg, vt_cmd_fps);
        let (out, next) = self.ap.step(&self.state, &inputs)?;
        self.state = next;
        Ok(PyArray1::from_slice(py, &out.to_f16_controls()))
    }

    /// Zero the controller's state (integrators, washout): the state at the trim.
    fn reset(&mut self) {
        self.state = AutopilotState::default();
    }

    /// The controller's state (`state_names` order).
    #[getter]
    fn get_state<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.state.to_array())
    }

    /// Replace the controller's state (4 finite values).
    #[setter]
    fn set_state(&mut self, state: PyReadonlyArray1<'_, f64>) -> Result<()> {
        let a: [f64; 4] = fixed("state", &state)?;
        if let Some(k) = a.iter().position(|v| !v.is_finite()) {
            return Err(value(format!(
                "state[{k}] ({}) = {} is not finite",
                AutopilotState::NAMES[k],
                a[k]
            )));
        }
        self.state = AutopilotState::from_array(a);
        Ok(())
    }

    /// Names of the controller's state values.
    #[classattr]
    fn state_names() -> Vec<&'static str> {
        AutopilotState::NAMES.to_vec()
    }

    /// Sample time, s.
    #[getter]
    fn dt_s(&self) -> f64 {
        self.ap.dt_s
    }

    /// The gains (name → value, in the order of the core's table `acsim::autopilot::GAINS`;
    /// see `docs/autopilot.md`).
    #[getter]
    fn gains<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for gain in &GAINS {
            d.set_item(gain.name, (gain.get)(&self.ap.gains))?;
        }
        Ok(d)
    }

    fn __repr__(&self) -> String {
        format!("Autopilot(dt_s={})", self.ap.dt_s)
    }
}
