//! The engineers' API: the F-16 model, trim, linearization, simulation and trajectories.
//!
//! Each method extracts its arguments, calls the core with the GIL released and converts the
//! result; errors go through [`crate::errors`].

use acsim::f16_model::{CONTROL_INFO, OUTPUT_INFO, STATE_INFO};
use acsim::flat_quaternion::{FlatQuaternion, QuatState};
use acsim::linearize;
use acsim::round_earth::{RoundEarth, RoundState};
use acsim::turbulence::{Dryden, Severity};
use acsim::{
    Aircraft, Integrator, SimConfig, StateVector, TrimKind, TrimOptions, TrimPoint, TrimTarget,
    VarInfo, F16,
};
use numpy::{PyArray1, PyArray2, PyReadonlyArray1};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::errors::{value, Result};

type Array1<'py> = Bound<'py, PyArray1<f64>>;

/// Copy a 1-D float64 array of exactly `N` values into a fixed array, naming the argument.
pub fn fixed<const N: usize>(what: &str, a: &PyReadonlyArray1<'_, f64>) -> Result<[f64; N]> {
    let s = a.as_slice()?;
    s.try_into()
        .map_err(|_| value(format!("{what}: expected {N} values, got {}", s.len())))
}

fn names(info: &[VarInfo]) -> Vec<&'static str> {
    info.iter().map(|v| v.name).collect()
}

fn matrix<'py>(py: Python<'py>, m: &nalgebra::DMatrix<f64>) -> Bound<'py, PyArray2<f64>> {
    let rows: Vec<Vec<f64>> = (0..m.nrows())
        .map(|i| (0..m.ncols()).map(|j| m[(i, j)]).collect())
        .collect();
    if rows.is_empty() {
        return PyArray2::zeros(py, [0, m.ncols()], false);
    }
    PyArray2::from_vec2(py, &rows).expect("rows of equal length")
}

/// The Stevens & Lewis nonlinear F-16 (13 states, 4 controls, 6 outputs).
#[pyclass(module = "acsim._core", name = "F16", frozen)]
#[derive(Debug, Clone)]
pub struct PyF16 {
    pub(crate) inner: F16,
}

#[pymethods]
impl PyF16 {
    #[new]
    #[pyo3(signature = (xcg = 0.35))]
    fn new(xcg: f64) -> Result<Self> {
        Ok(PyF16 {
            inner: F16::new().with_xcg(xcg)?,
        })
    }

    /// c.g. position, fraction of the mean chord.
    #[getter]
    fn xcg(&self) -> f64 {
        self.inner.xcg()
    }

    /// State names, in state-vector order.
    #[classattr]
    fn state_names() -> Vec<&'static str> {
        names(&STATE_INFO)
    }

    /// Control names, in control-vector order.
    #[classattr]
    fn control_names() -> Vec<&'static str> {
        names(&CONTROL_INFO)
    }

    /// Output names, in output-vector order.
    #[classattr]
    fn output_names() -> Vec<&'static str> {
        names(&OUTPUT_INFO)
    }

    /// State derivative (13) and outputs (6) at `(state, controls)`.
    fn derivatives<'py>(
        &self,
        py: Python<'py>,
        state: PyReadonlyArray1<'py, f64>,
        controls: PyReadonlyArray1<'py, f64>,
    ) -> Result<(Array1<'py>, Array1<'py>)> {
        let x: [f64; 13] = fixed("state", &state)?;
        let u: [f64; 4] = fixed("controls", &controls)?;
        let d = py.detach(|| self.inner.derivatives(&x, &u))?;
        Ok((
            PyArray1::from_slice(py, &d.state_dot),
            PyArray1::from_slice(py, &d.outputs),
        ))
    }

    /// Trim at a steady flight condition (see `acsim trim`): wings level by default, or a
    /// coordinated turn / pull-up / roll at the given rate (at most one).
    #[pyo3(signature = (vt_fps = 502.0, alt_ft = 0.0, gamma_rad = 0.0, psi_rad = 0.0, *,
        turn_rate_rps = None, pull_up_rate_rps = None, roll_rate_rps = None,
        allow_extrapolation = false))]
    #[allow(clippy::too_many_arguments)]
    fn trim(
        &self,
        py: Python<'_>,
        vt_fps: f64,
        alt_ft: f64,
        gamma_rad: f64,
        psi_rad: f64,
        turn_rate_rps: Option<f64>,
        pull_up_rate_rps: Option<f64>,
        roll_rate_rps: Option<f64>,
        allow_extrapolation: bool,
    ) -> Result<PyTrimResult> {
        let kind = match (turn_rate_rps, pull_up_rate_rps, roll_rate_rps) {
            (None, None, None) => TrimKind::WingsLevel,
            (Some(r), None, None) => TrimKind::Turn { turn_rate_rps: r },
            (None, Some(q), None) => TrimKind::PullUp { pitch_rate_rps: q },
            (None, None, Some(p)) => TrimKind::Roll { roll_rate_rps: p },
            _ => {
                return Err(value(
                    "give at most one of turn_rate_rps, pull_up_rate_rps, roll_rate_rps",
                ))
            }
        };
        let target = TrimTarget {
            vt_fps,
            alt_ft,
            gamma_rad,
            psi_rad,
            kind,
        };
        let opts = TrimOptions {
            check_envelope: !allow_extrapolation,
            ..TrimOptions::default()
        };
        let p: TrimPoint<F16> = py.detach(|| acsim::trim(&self.inner, &target, &opts))?;
        let outputs = self.inner.derivatives(&p.state, &p.controls)?.outputs;
        Ok(PyTrimResult {
            state: p.state,
            controls: p.controls,
            outputs,
            residual: p.residual,
            iterations: p.iterations,
            kind: kind.name(),
        })
    }

    /// Linear model about `(state, controls)` by central differences (see `acsim linearize`);
    /// the default step is the core's `DEFAULT_REL_STEP` (a literal here so Python shows it).
    #[pyo3(signature = (state, controls, rel_step = 1e-5))]
    fn linearize(
        &self,
        py: Python<'_>,
        state: PyReadonlyArray1<'_, f64>,
        controls: PyReadonlyArray1<'_, f64>,
        rel_step: f64,
    ) -> Result<PyLinearModel> {
        if !(rel_step.is_finite() && rel_step > 0.0 && rel_step < 0.1) {
            return Err(value(format!(
                "rel_step must be in (0, 0.1), got {rel_step}"
            )));
        }
        let x: [f64; 13] = fixed("state", &state)?;
        let u: [f64; 4] = fixed("controls", &controls)?;
        let lm = py.detach(|| linearize::linearize(&self.inner, &x, &u, rel_step))?;
        Ok(PyLinearModel { inner: lm })
    }

    fn __repr__(&self) -> String {
        format!("F16(xcg={})", self.inner.xcg())
    }
}

/// A trimmed flight condition.
#[pyclass(module = "acsim._core", name = "TrimResult", frozen)]
#[derive(Debug, Clone)]
pub struct PyTrimResult {
    state: [f64; 13],
    controls: [f64; 4],
    outputs: [f64; 6],
    /// Residual norm at the trim.
    #[pyo3(get)]
    residual: f64,
    /// Solver iterations used.
    #[pyo3(get)]
    iterations: usize,
    /// Kind of steady flight (`wings_level`, `turn`, `pull_up`, `roll`).
    #[pyo3(get)]
    kind: &'static str,
}

#[pymethods]
impl PyTrimResult {
    /// Trimmed state (13, core units).
    #[getter]
    fn state<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.state)
    }
    /// Trimmed controls (throttle, elevator_deg, aileron_deg, rudder_deg).
    #[getter]
    fn controls<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.controls)
    }
    /// Outputs at the trim (an_g, alat_g, mach, qbar_psf, thrust_lbf, an_pilot_g).
    #[getter]
    fn outputs<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.outputs)
    }
    fn __repr__(&self) -> String {
        format!(
            "TrimResult(kind={:?}, residual={:.3e}, iterations={})",
            self.kind, self.residual, self.iterations
        )
    }
}

/// A linear model ẋ = A x + B u, y = C x + D u with named states, inputs and outputs.
#[pyclass(module = "acsim._core", name = "LinearModel", frozen)]
#[derive(Debug, Clone)]
pub struct PyLinearModel {
    inner: linearize::LinearModel,
}

#[pymethods]
impl PyLinearModel {
    /// A (n × n).
    #[getter]
    fn a<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        matrix(py, &self.inner.a)
    }
    /// B (n × m).
    #[getter]
    fn b<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        matrix(py, &self.inner.b)
    }
    /// C (p × n).
    #[getter]
    fn c<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        matrix(py, &self.inner.c)
    }
    /// D (p × m).
    #[getter]
    fn d<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        matrix(py, &self.inner.d)
    }
    /// State names.
    #[getter]
    fn state_names(&self) -> Vec<&'static str> {
        names(&self.inner.states)
    }
    /// Input names.
    #[getter]
    fn input_names(&self) -> Vec<&'static str> {
        names(&self.inner.inputs)
    }
    /// Output names.
    #[getter]
    fn output_names(&self) -> Vec<&'static str> {
        names(&self.inner.outputs)
    }
    /// Names of the aircraft's decoupled sub-models (`longitudinal`, `lateral`).
    #[classattr]
    fn partition_names() -> Vec<&'static str> {
        acsim::linearize::F16_PARTITIONS
            .iter()
            .map(|p| p.name)
            .collect()
    }
    /// The sub-model of a partition (`longitudinal` or `lateral`).
    fn partition(&self, name: &str) -> Result<PyLinearModel> {
        let p = acsim::linearize::F16_PARTITIONS
            .iter()
            .find(|p| p.name == name)
            .ok_or_else(|| {
                value(format!(
                    "unknown partition `{name}` (expected one of {:?})",
                    Self::partition_names()
                ))
            })?;
        Ok(PyLinearModel {
            inner: self.inner.partition(p)?,
        })
    }
    /// The sub-model on the named states, inputs and outputs.
    fn select(
        &self,
        states: Vec<String>,
        inputs: Vec<String>,
        outputs: Vec<String>,
    ) -> Result<PyLinearModel> {
        fn r(v: &[String]) -> Vec<&str> {
            v.iter().map(String::as_str).collect()
        }
        Ok(PyLinearModel {
            inner: self.inner.select(&r(&states), &r(&inputs), &r(&outputs))?,
        })
    }
    fn __repr__(&self) -> String {
        format!(
            "LinearModel(states={}, inputs={}, outputs={})",
            self.inner.states.len(),
            self.inner.inputs.len(),
            self.inner.outputs.len()
        )
    }
}

/// The equations of motion a [`PySimulation`] flies.
#[derive(Debug, Clone)]
enum Sim {
    /// Flat Earth, Euler angles (the book's 13 states).
    Flat(acsim::Simulation<F16>),
    /// Flat Earth, quaternion attitude (14 states).
    Quaternion(acsim::Simulation<FlatQuaternion<F16>>),
    /// Round, rotating WGS-84 Earth (15 states).
    Round(acsim::Simulation<RoundEarth<F16>>),
}

/// Evaluate `$body` with `$s` bound to the simulation, whatever its equations.
macro_rules! on_sim {
    ($sim:expr, $s:ident => $body:expr) => {
        match $sim {
            Sim::Flat($s) => $body,
            Sim::Quaternion($s) => $body,
            Sim::Round($s) => $body,
        }
    };
}

/// A state of `A` from `v` (exactly its length), naming the argument.
fn state_of<S: StateVector>(what: &str, v: &[f64]) -> Result<S> {
    S::from_slice(v).ok_or_else(|| {
        value(format!(
            "{what}: expected {} values, got {}",
            S::LEN,
            v.len()
        ))
    })
}

/// The Dryden generator for a severity name (None or "none": calm air).
fn dryden(aircraft: &F16, turbulence: Option<&str>, seed: u64) -> Result<Option<Dryden>> {
    let Some(name) = turbulence else {
        return Ok(None);
    };
    let severity = Severity::from_name(name).map_err(|e| value(e.to_string()))?;
    if severity == Severity::None {
        return Ok(None);
    }
    let d = Dryden::new(severity, aircraft.data().constants.span_ft, seed)
        .map_err(|e| value(e.to_string()))?;
    Ok(Some(d))
}

/// A time simulation of the F-16 with fixed-step (or adaptive RK45) integration, over a
/// flat Earth (Euler-angle or quaternion attitude) or the round, rotating Earth, with
/// optional surface actuators, steady wind and Dryden turbulence.
#[pyclass(module = "acsim._core", name = "Simulation")]
#[derive(Debug, Clone)]
pub struct PySimulation {
    inner: Sim,
}

#[pymethods]
impl PySimulation {
    #[new]
    #[pyo3(signature = (aircraft, state, controls, *, t0_s = 0.0, integrator = "rk4",
        max_step_s = 0.01, actuators = false, turbulence = None, seed = 0,
        wind_ned_fps = None, earth = "flat", attitude = None, lat_deg = None, lon_deg = None))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        aircraft: &PyF16,
        state: PyReadonlyArray1<'_, f64>,
        controls: PyReadonlyArray1<'_, f64>,
        t0_s: f64,
        integrator: &str,
        max_step_s: f64,
        actuators: bool,
        turbulence: Option<&str>,
        seed: u64,
        wind_ned_fps: Option<[f64; 3]>,
        earth: &str,
        attitude: Option<&str>,
        lat_deg: Option<f64>,
        lon_deg: Option<f64>,
    ) -> Result<Self> {
        let integrator = Integrator::from_name(integrator).ok_or_else(|| {
            value(format!(
                "unknown integrator `{integrator}` (expected euler, rk2, rk4 or rk45)"
            ))
        })?;
        let x = state.as_slice()?;
        let u: [f64; 4] = fixed("controls", &controls)?;
        let config = SimConfig {
            integrator,
            max_step_s,
            ..SimConfig::default()
        };
        let mut ac = aircraft.inner.clone();
        if let Some(w) = wind_ned_fps {
            ac = ac
                .with_wind_ned_fps(w)
                .map_err(|e| value(format!("wind_ned_fps: {e}")))?;
        }
        let turb = dryden(&ac, turbulence, seed)?;
        let acts = if actuators {
            acsim::actuator::f16_actuators()
        } else {
            Vec::new()
        };
        let round = match earth {
            "flat" => false,
            "round" => true,
            other => {
                return Err(value(format!(
                    "unknown earth `{other}` (expected flat or round)"
                )))
            }
        };
        let quaternion = match (attitude, round) {
            (None | Some("euler"), false) => false,
            (Some("quaternion"), false) | (None | Some("quaternion"), true) => true,
            (Some("euler"), true) => {
                return Err(value(
                    "the round-Earth equations use quaternion attitude: leave `attitude` out \
                     or pass attitude=\"quaternion\"",
                ))
            }
            (Some(other), _) => {
                return Err(value(format!(
                    "unknown attitude `{other}` (expected euler or quaternion)"
                )))
            }
        };
        if !round && (lat_deg.is_some() || lon_deg.is_some()) {
            return Err(value("lat_deg and lon_deg need earth=\"round\""));
        }
        let inner = py.detach(|| -> Result<Sim> {
            Ok(if round {
                let model = RoundEarth::new(ac);
                let x0: RoundState = if x.len() == 13 {
                    let flat: [f64; 13] = x.try_into().expect("13 values");
                    model
                        .state_from_flat(&flat, lat_deg.unwrap_or(0.0), lon_deg.unwrap_or(0.0), 0.0)
                        .map_err(|e| value(e.to_string()))?
                } else {
                    state_of("state (13 flat-Earth or 15 round-Earth values)", x)?
                };
                let sim = acsim::Simulation::new(model, x0, u, t0_s, config)?
                    .with_actuators(acts)?
                    .with_turbulence(turb)?;
                Sim::Round(sim)
            } else if quaternion {
                let x0: QuatState = if x.len() == 13 {
                    FlatQuaternion::<F16>::from_euler_state(&x.try_into().expect("13 values"))
                } else {
                    state_of("state (13 Euler or 14 quaternion values)", x)?
                };
                let sim = acsim::Simulation::new(FlatQuaternion::new(ac), x0, u, t0_s, config)?
                    .with_actuators(acts)?
                    .with_turbulence(turb)?;
                Sim::Quaternion(sim)
            } else {
                let x0: [f64; 13] = state_of("state", x)?;
                let sim = acsim::Simulation::new(ac, x0, u, t0_s, config)?
                    .with_actuators(acts)?
                    .with_turbulence(turb)?;
                Sim::Flat(sim)
            })
        })?;
        Ok(PySimulation { inner })
    }

    /// Simulation time, s.
    #[getter]
    fn time_s(&self) -> f64 {
        on_sim!(&self.inner, s => s.time_s())
    }

    /// True once the simulation has ended (ground contact).
    #[getter]
    fn ended(&self) -> bool {
        on_sim!(&self.inner, s => s.end_event().is_some())
    }

    /// Events so far (envelope exits and re-entries, ground contact), as text.
    #[getter]
    fn events(&self) -> Vec<String> {
        on_sim!(&self.inner, s => s.events().iter().map(|e| e.to_string()).collect())
    }

    /// The equations of motion: `flat` or `round`.
    #[getter]
    fn earth(&self) -> &'static str {
        match self.inner {
            Sim::Round(_) => "round",
            _ => "flat",
        }
    }

    /// The attitude representation: `euler` or `quaternion`.
    #[getter]
    fn attitude(&self) -> &'static str {
        match self.inner {
            Sim::Flat(_) => "euler",
            _ => "quaternion",
        }
    }

    /// True when the surfaces are driven through the F-16 actuators.
    #[getter]
    fn actuators(&self) -> bool {
        on_sim!(&self.inner, s => !s.actuators().is_empty())
    }

    /// Turbulence severity (`light`, `moderate`, `severe`), or None in calm air.
    #[getter]
    fn turbulence(&self) -> Option<&'static str> {
        on_sim!(&self.inner, s => s.turbulence().map(|t| t.severity().name()))
    }

    /// Steady wind, NED, ft/s.
    #[getter]
    fn wind_ned_fps(&self) -> [f64; 3] {
        match &self.inner {
            Sim::Flat(s) => s.aircraft().wind_ned_fps(),
            Sim::Quaternion(s) => s.aircraft().airframe().wind_ned_fps(),
            Sim::Round(s) => s.aircraft().airframe().wind_ned_fps(),
        }
    }

    /// State names of these equations, in state-vector order.
    #[getter]
    fn state_names(&self) -> Vec<&'static str> {
        on_sim!(&self.inner, s => names(s.aircraft().state_info()))
    }

    /// Output names of these equations, in output-vector order.
    #[getter]
    fn output_names(&self) -> Vec<&'static str> {
        on_sim!(&self.inner, s => names(s.aircraft().output_info()))
    }

    /// The current state (core units; `state_names`).
    fn get_state<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        on_sim!(&self.inner, s => PyArray1::from_slice(py, s.state().as_slice()))
    }

    /// Replace the state (this model's length; validated; clears the end and envelope flags).
    fn set_state(&mut self, state: PyReadonlyArray1<'_, f64>) -> Result<()> {
        let x = state.as_slice()?;
        on_sim!(&mut self.inner, s => Ok(s.set_state(state_of("state", x)?)?))
    }

    /// The current control commands.
    fn get_controls<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        on_sim!(&self.inner, s => PyArray1::from_slice(py, s.controls()))
    }

    /// The control positions the aircraft sees: the actuator states (equal to the commands
    /// without actuators), in control order.
    #[getter]
    fn surfaces<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        on_sim!(&self.inner, s => PyArray1::from_slice(py, s.surfaces()))
    }

    /// Outputs at the current state and surfaces (`output_names`).
    fn get_outputs<'py>(&self, py: Python<'py>) -> Result<Bound<'py, PyArray1<f64>>> {
        on_sim!(&self.inner, s => {
            let d = s.derivatives()?;
            Ok(PyArray1::from_slice(py, d.outputs.as_slice()))
        })
    }

    /// Replace the controls (held until the next call).
    fn set_controls(&mut self, controls: PyReadonlyArray1<'_, f64>) -> Result<()> {
        let u: [f64; 4] = fixed("controls", &controls)?;
        on_sim!(&mut self.inner, s => Ok(s.set_controls(u)?))
    }

    /// Advance by `dt_s` with the controls held; returns True while running, False once
    /// ended (ground contact).
    fn step(&mut self, py: Python<'_>, dt_s: f64) -> Result<bool> {
        let sim = &mut self.inner;
        let status = py.detach(|| on_sim!(sim, s => s.step(dt_s)))?;
        Ok(status == acsim::StepStatus::Running)
    }

    /// Fly `duration_s` in steps of `dt_s` with the controls held (or set first to
    /// `controls`), recording every step; returns the trajectory (initial sample included).
    #[pyo3(signature = (duration_s, dt_s, controls = None))]
    fn run(
        &mut self,
        py: Python<'_>,
        duration_s: f64,
        dt_s: f64,
        controls: Option<PyReadonlyArray1<'_, f64>>,
    ) -> Result<PyTrajectory> {
        if let Some(c) = controls {
            let u: [f64; 4] = fixed("controls", &c)?;
            on_sim!(&mut self.inner, s => s.set_controls(u))?;
        }
        let sim = &mut self.inner;
        let traj = py.detach(|| on_sim!(sim, s => run_recorded(s, duration_s, dt_s)))?;
        Ok(PyTrajectory { inner: traj })
    }

    fn __repr__(&self) -> String {
        format!(
            "Simulation(t_s={}, earth={:?}, attitude={:?}, actuators={}, turbulence={:?})",
            self.time_s(),
            self.earth(),
            self.attitude(),
            self.actuators(),
            self.turbulence()
        )
    }
}

/// Fly with the controls held, recording every step.
fn run_recorded<A: Aircraft>(
    sim: &mut acsim::Simulation<A>,
    duration_s: f64,
    dt_s: f64,
) -> Result<acsim::Trajectory> {
    let mut traj = acsim::Trajectory::new(sim.aircraft());
    let mut err = None;
    let u = *sim.controls();
    sim.run(
        duration_s,
        dt_s,
        |_, _| u,
        |s| {
            if err.is_none() {
                if let Err(e) = traj.record(s) {
                    err = Some(e);
                }
            }
        },
    )?;
    if let Some(e) = err {
        return Err(e.into());
    }
    Ok(traj)
}

/// Gravity at geodetic latitude `lat_deg` and height `alt_ft` (WGS-84, J2; see `acsim
/// gravity`): `g_fps2` (mass attraction), `g_prime_fps2` (apparent, with the centripetal
/// term), `geocentric_lat_deg`, `sea_level_radius_ft`.
#[pyfunction]
pub fn gravity<'py>(py: Python<'py>, lat_deg: f64, alt_ft: f64) -> Result<Bound<'py, PyDict>> {
    let g = acsim::gravity::gravity_at(lat_deg, alt_ft).map_err(|e| value(e.to_string()))?;
    let d = PyDict::new(py);
    let set = |k: &str, v: f64| d.set_item(k, v).map_err(|e| value(e.to_string()));
    set("g_fps2", g.g_fps2)?;
    set("g_prime_fps2", g.g_prime_fps2)?;
    set("geocentric_lat_deg", g.geocentric_lat_deg)?;
    set("sea_level_radius_ft", g.sea_level_radius_ft)?;
    Ok(d)
}

/// A recorded flight: time, states, controls and outputs per sample.
#[pyclass(module = "acsim._core", name = "Trajectory", frozen)]
#[derive(Debug, Clone)]
pub struct PyTrajectory {
    inner: acsim::Trajectory,
}

fn rows<'py>(py: Python<'py>, data: &[f64], width: usize) -> Bound<'py, PyArray2<f64>> {
    let v: Vec<Vec<f64>> = data.chunks_exact(width).map(<[f64]>::to_vec).collect();
    if v.is_empty() {
        return PyArray2::zeros(py, [0, width], false);
    }
    PyArray2::from_vec2(py, &v).expect("rows of equal length")
}

#[pymethods]
impl PyTrajectory {
    fn __len__(&self) -> usize {
        self.inner.len()
    }
    /// Sample times, s.
    #[getter]
    fn t_s<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.inner.t_s)
    }
    /// States, one row per sample.
    #[getter]
    fn states<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        rows(py, &self.inner.states, self.inner.state_info.len())
    }
    /// Controls, one row per sample.
    #[getter]
    fn controls<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        rows(py, &self.inner.controls, self.inner.control_info.len())
    }
    /// Outputs, one row per sample.
    #[getter]
    fn outputs<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        rows(py, &self.inner.outputs, self.inner.output_info.len())
    }
    /// Column names in CSV order: `t_s`, states, controls, outputs.
    #[getter]
    fn column_names(&self) -> Vec<&'static str> {
        self.inner.column_names()
    }
    /// One column by name.
    fn column<'py>(&self, py: Python<'py>, name: &str) -> Result<Bound<'py, PyArray1<f64>>> {
        let c = self
            .inner
            .column(name)
            .ok_or_else(|| value(format!("no column `{name}` in the trajectory")))?;
        Ok(PyArray1::from_vec(py, c))
    }
    /// Events during the flight, as text.
    #[getter]
    fn events(&self) -> Vec<String> {
        self.inner.events.iter().map(|e| e.to_string()).collect()
    }
    /// Write the trajectory as CSV text.
    fn to_csv(&self) -> Result<String> {
        let mut buf = Vec::new();
        self.inner
            .write_csv(&mut buf)
            .map_err(|e| crate::errors::Error::Io(e.to_string()))?;
        String::from_utf8(buf).map_err(|e| value(e.to_string()))
    }
    /// Write the trajectory to a rerun `.rrd` file (open with `rerun path.rrd`).
    #[pyo3(signature = (path, application_id = "acsim"))]
    fn save_rrd(
        &self,
        py: Python<'_>,
        path: std::path::PathBuf,
        application_id: &str,
    ) -> Result<()> {
        crate::recorder::save_trajectory(py, &path, &self.inner, application_id)
    }
    fn __repr__(&self) -> String {
        format!("Trajectory(samples={})", self.inner.len())
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn python_default_rel_step_is_the_cores() {
        assert_eq!(acsim::linearize::DEFAULT_REL_STEP, 1e-5);
    }
}
