//! `acsim.Simulation`: the F-16 over flat (Euler or quaternion attitude) or round Earth, with
//! optional actuators, steady wind and Dryden turbulence. The keyword arguments are plain
//! data ([`SimOptions`]) built into a simulation by one function ([`SimOptions::build`]).

use acsim::flat_quaternion::{FlatQuaternion, QuatState};
use acsim::round_earth::{RoundEarth, RoundState};
use acsim::turbulence::{Dryden, Severity};
use acsim::{Aircraft, Integrator, SimConfig, StateVector, F16};
use numpy::{PyArray1, PyReadonlyArray1};
use pyo3::prelude::*;

use crate::errors::{value, Result};
use crate::model::{fixed, fixed_slice, names, PyF16, PyTrajectory};

/// The equations of motion a [`PySimulation`] flies.
#[derive(Debug, Clone)]
pub enum Sim {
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

/// The options of `acsim.Simulation(...)` (its keyword arguments) as plain data, built into a
/// simulation by [`SimOptions::build`]; the defaults are the Python signature's.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SimOptions<'a> {
    /// Start time, s.
    pub t0_s: f64,
    /// Integrator name (`euler`, `rk2`, `rk4`, `rk45`).
    pub integrator: &'a str,
    /// Largest integration step, s.
    pub max_step_s: f64,
    /// Fly the F-16's surface actuators.
    pub actuators: bool,
    /// Dryden turbulence severity name (`None` or `"none"`: calm air).
    pub turbulence: Option<&'a str>,
    /// Turbulence seed.
    pub seed: u64,
    /// Steady wind, NED, ft/s.
    pub wind_ned_fps: Option<[f64; 3]>,
    /// Equations of motion: `flat` or `round`.
    pub earth: &'a str,
    /// Attitude representation: `euler` or `quaternion` (`None`: the equations' own).
    pub attitude: Option<&'a str>,
    /// Round Earth: geodetic latitude of a 13-value flat start, deg.
    pub lat_deg: Option<f64>,
    /// Round Earth: longitude of a 13-value flat start, deg.
    pub lon_deg: Option<f64>,
}

impl Default for SimOptions<'_> {
    fn default() -> Self {
        SimOptions {
            t0_s: 0.0,
            integrator: "rk4",
            max_step_s: 0.01,
            actuators: false,
            turbulence: None,
            seed: 0,
            wind_ned_fps: None,
            earth: "flat",
            attitude: None,
            lat_deg: None,
            lon_deg: None,
        }
    }
}

impl SimOptions<'_> {
    /// The simulation of `aircraft` from state `x` (13 values, or the chosen equations' own
    /// length) and controls `u` with these options; errors name the option.
    pub fn build(&self, aircraft: &F16, x: &[f64], controls: &[f64]) -> Result<Sim> {
        let integrator = Integrator::from_name(self.integrator).ok_or_else(|| {
            value(format!(
                "unknown integrator `{}` (expected euler, rk2, rk4 or rk45)",
                self.integrator
            ))
        })?;
        let u: [f64; 4] = fixed_slice("controls", controls)?;
        let config = SimConfig {
            integrator,
            max_step_s: self.max_step_s,
            ..SimConfig::default()
        };
        let mut ac = aircraft.clone();
        if let Some(w) = self.wind_ned_fps {
            ac = ac
                .with_wind_ned_fps(w)
                .map_err(|e| value(format!("wind_ned_fps: {e}")))?;
        }
        let turb = dryden(&ac, self.turbulence, self.seed)?;
        let acts = if self.actuators {
            acsim::actuator::f16_actuators()
        } else {
            Vec::new()
        };
        let round = match self.earth {
            "flat" => false,
            "round" => true,
            other => {
                return Err(value(format!(
                    "unknown earth `{other}` (expected flat or round)"
                )))
            }
        };
        let quaternion = match (self.attitude, round) {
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
        if !round && (self.lat_deg.is_some() || self.lon_deg.is_some()) {
            return Err(value("lat_deg and lon_deg need earth=\"round\""));
        }
        Ok(if round {
            let model = RoundEarth::new(ac);
            let x0: RoundState = if x.len() == 13 {
                let flat: [f64; 13] = x.try_into().expect("13 values");
                model
                    .state_from_flat(
                        &flat,
                        self.lat_deg.unwrap_or(0.0),
                        self.lon_deg.unwrap_or(0.0),
                        0.0,
                    )
                    .map_err(|e| value(e.to_string()))?
            } else {
                state_of("state (13 flat-Earth or 15 round-Earth values)", x)?
            };
            let sim = acsim::Simulation::new(model, x0, u, self.t0_s, config)?
                .with_actuators(acts)?
                .with_turbulence(turb)?;
            Sim::Round(sim)
        } else if quaternion {
            let x0: QuatState = if x.len() == 13 {
                FlatQuaternion::<F16>::from_euler_state(&x.try_into().expect("13 values"))
            } else {
                state_of("state (13 Euler or 14 quaternion values)", x)?
            };
            let sim = acsim::Simulation::new(FlatQuaternion::new(ac), x0, u, self.t0_s, config)?
                .with_actuators(acts)?
                .with_turbulence(turb)?;
            Sim::Quaternion(sim)
        } else {
            let x0: [f64; 13] = state_of("state", x)?;
            let sim = acsim::Simulation::new(ac, x0, u, self.t0_s, config)?
                .with_actuators(acts)?
                .with_turbulence(turb)?;
            Sim::Flat(sim)
        })
    }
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
        let options = SimOptions {
            t0_s,
            integrator,
            max_step_s,
            actuators,
            turbulence,
            seed,
            wind_ned_fps,
            earth,
            attitude,
            lat_deg,
            lon_deg,
        };
        let (x, u) = (state.as_slice()?, controls.as_slice()?);
        let inner = py.detach(|| options.build(&aircraft.inner, x, u))?;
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

#[cfg(test)]
mod tests {
    use super::*;

    fn level() -> ([f64; 13], [f64; 4]) {
        let f16 = F16::new();
        let p = acsim::trim(
            &f16,
            &acsim::TrimTarget::level(500.0, 10_000.0),
            &acsim::TrimOptions::default(),
        )
        .unwrap();
        (p.state, p.controls)
    }

    #[test]
    fn options_choose_the_equations() {
        let (x, u) = level();
        let f16 = F16::new();
        let build = |o: SimOptions| o.build(&f16, &x, &u);
        assert!(matches!(build(SimOptions::default()), Ok(Sim::Flat(_))));
        let round = SimOptions {
            earth: "round",
            lat_deg: Some(45.0),
            ..SimOptions::default()
        };
        assert!(matches!(build(round), Ok(Sim::Round(_))));
        let quat = SimOptions {
            attitude: Some("quaternion"),
            ..SimOptions::default()
        };
        assert!(matches!(build(quat), Ok(Sim::Quaternion(_))));
        for bad in [
            SimOptions {
                integrator: "rk9",
                ..SimOptions::default()
            },
            SimOptions {
                lat_deg: Some(1.0),
                ..SimOptions::default()
            },
            SimOptions {
                earth: "round",
                attitude: Some("euler"),
                ..SimOptions::default()
            },
            SimOptions {
                turbulence: Some("extreme"),
                ..SimOptions::default()
            },
        ] {
            assert!(build(bad).is_err(), "{bad:?}");
        }
        assert!(SimOptions::default().build(&f16, &x, &u[..3]).is_err());
    }
}
