//! An aircraft as an FMU model: the core's `Simulation` flown from the variable table
//! (trim at start, actuators, wind, turbulence, stepping, recording, saved images).

use acsim::actuator::Actuator;
use acsim::round_earth::RoundEarth;
use acsim::trim::{Trim, TrimKind, TrimOptions, TrimTarget};
use acsim::turbulence::{Dryden, Severity};
use acsim::{
    Aircraft, Derivatives, EnvelopePolicy, InertiaForm, Integrator, SimConfig, SimSnapshot,
    Simulation, StateVector, StepStatus, Transport, TransportConfig, F16,
};

use crate::error::FmuError;
use crate::ffi::Fmi2Status;
use crate::logger::{Category, Logger};
use crate::model::{FmuModel, Params, Stepped};
use crate::model_description::{self, Model};
use crate::serialize::{Image, Value};
use crate::variables::{Binding, Param, Variable};

impl Params<'_> {
    /// The simulation settings.
    pub fn sim_config(&self) -> SimConfig {
        SimConfig {
            integrator: match self.int(Param::Integrator) {
                0 => Integrator::Euler,
                1 => Integrator::Rk2,
                3 => Integrator::RK45_DEFAULT,
                _ => Integrator::Rk4,
            },
            max_step_s: self.real(Param::InternalStep),
            envelope_policy: if self.bool(Param::StopOnEnvelopeExit) {
                EnvelopePolicy::Stop
            } else {
                EnvelopePolicy::Report
            },
            ground_alt_ft: Some(self.real(Param::GroundAlt)),
        }
    }

    /// The trim condition.
    pub fn trim_target(&self) -> TrimTarget {
        TrimTarget {
            vt_fps: self.real(Param::Vt),
            alt_ft: self.real(Param::Alt),
            gamma_rad: self.real(Param::Gamma),
            psi_rad: self.real(Param::Heading),
            kind: TrimKind::WingsLevel,
        }
    }

    /// The turbulence severity parameter (0 none, 1 light, 2 moderate, 3 severe).
    pub fn severity(&self) -> Severity {
        match self.int(Param::TurbulenceSeverity) {
            1 => Severity::Light,
            2 => Severity::Moderate,
            3 => Severity::Severe,
            _ => Severity::None,
        }
    }
}

/// Trim a flat-Earth aircraft at the parameters' condition.
fn trim_at<A: Trim>(a: &A, p: &Params) -> Result<(A::State, A::Controls), String> {
    let t = acsim::trim(a, &p.trim_target(), &TrimOptions::default())
        .map_err(|e| format!("trim at the initial condition failed: {e}"))?;
    Ok((t.state, t.controls))
}

/// An aircraft the FMU can fly: its model, and how parameters make the aircraft, its trim
/// and its untrimmed initial state.
pub trait FmuAircraft: Aircraft + 'static {
    /// The model (variable table, GUID, description).
    fn model() -> &'static Model;
    /// The aircraft for the parameters.
    fn from_params(p: &Params) -> Result<Self, String>;
    /// The initial state when not trimming.
    fn untrimmed_state(p: &Params) -> Result<Self::State, String>;
    /// The trimmed state and controls at the parameters' initial condition.
    fn trimmed(&self, p: &Params) -> Result<(Self::State, Self::Controls), String>;
    /// The same aircraft in a steady wind `[north, east, down]`, ft/s.
    fn with_wind(self, wind_ned_fps: [f64; 3]) -> Result<Self, String>;
    /// The actuators selected by the `aircraft.actuators` parameter (none if it has none).
    fn actuators(&self) -> Vec<Option<Actuator>> {
        Vec::new()
    }
    /// The wingspan the Dryden angular gusts use, ft (`None`: no turbulence parameters).
    fn span_ft(&self) -> Option<f64> {
        None
    }
}

impl FmuAircraft for F16 {
    fn model() -> &'static Model {
        model_description::f16()
    }
    fn from_params(p: &Params) -> Result<F16, String> {
        let form = if p.int(Param::InertiaForm) == 1 {
            InertiaForm::Exact
        } else {
            InertiaForm::PublishedRounded
        };
        Ok(F16::new()
            .with_xcg(p.real(Param::Xcg))
            .map_err(|e| e.to_string())?
            .with_inertia(form))
    }
    fn with_wind(self, wind_ned_fps: [f64; 3]) -> Result<F16, String> {
        self.with_wind_ned_fps(wind_ned_fps)
            .map_err(|e| e.to_string())
    }
    fn untrimmed_state(p: &Params) -> Result<[f64; 13], String> {
        Ok(flat_untrimmed(p))
    }
    fn trimmed(&self, p: &Params) -> Result<([f64; 13], [f64; 4]), String> {
        trim_at(self, p)
    }
    fn actuators(&self) -> Vec<Option<Actuator>> {
        acsim::actuator::f16_actuators()
    }
    fn span_ft(&self) -> Option<f64> {
        Some(self.data().constants.span_ft)
    }
}

impl FmuAircraft for Transport {
    fn model() -> &'static Model {
        model_description::transport()
    }
    fn from_params(p: &Params) -> Result<Transport, String> {
        let config = if p.int(Param::Configuration) == 1 {
            TransportConfig::Landing
        } else {
            TransportConfig::Clean
        };
        Ok(Transport::new()
            .with_xcg(p.real(Param::Xcg))
            .map_err(|e| e.to_string())?
            .with_config(config))
    }
    fn with_wind(self, wind_ned_fps: [f64; 3]) -> Result<Transport, String> {
        self.with_wind_ned_fps(wind_ned_fps)
            .map_err(|e| e.to_string())
    }
    fn untrimmed_state(p: &Params) -> Result<[f64; 6], String> {
        let alpha = p.real(Param::Alpha);
        Ok([
            p.real(Param::Vt),
            alpha,
            p.real(Param::Gamma) + alpha,
            0.0,
            p.real(Param::Alt),
            0.0,
        ])
    }
    fn trimmed(&self, p: &Params) -> Result<([f64; 6], [f64; 2]), String> {
        trim_at(self, p)
    }
}

/// The F-16's 13-state flat-Earth initial state when not trimming.
fn flat_untrimmed(p: &Params) -> [f64; 13] {
    let alpha = p.real(Param::Alpha);
    let mut x = [0.0; 13];
    x[0] = p.real(Param::Vt);
    x[1] = alpha;
    x[4] = p.real(Param::Gamma) + alpha;
    x[5] = p.real(Param::Heading);
    x[11] = p.real(Param::Alt);
    x[12] = p.real(Param::Power);
    x
}

/// The F-16 over the round, rotating Earth (`F16Round.fmu`). Initialization places the
/// flat-Earth state (trimmed or not) at `initial.lat_deg`, `initial.lon_deg` with
/// `RoundEarth::state_from_flat` (Earth angle 0): the flat trim is a trim relative to the
/// local air, so the round-Earth flight starts close to, not exactly at, equilibrium (the
/// Coriolis and curvature terms are not trimmed out).
impl FmuAircraft for RoundEarth<F16> {
    fn model() -> &'static Model {
        model_description::f16_round()
    }
    fn from_params(p: &Params) -> Result<Self, String> {
        Ok(RoundEarth::new(<F16 as FmuAircraft>::from_params(p)?))
    }
    fn with_wind(self, wind_ned_fps: [f64; 3]) -> Result<Self, String> {
        let terms = self.terms();
        let f16 = self.airframe().clone().with_wind(wind_ned_fps)?;
        Ok(RoundEarth::with_terms(f16, terms))
    }
    fn untrimmed_state(p: &Params) -> Result<[f64; 15], String> {
        let f16 = <F16 as FmuAircraft>::from_params(p)?;
        RoundEarth::new(f16)
            .state_from_flat(
                &flat_untrimmed(p),
                p.real(Param::Lat),
                p.real(Param::Lon),
                0.0,
            )
            .map_err(|e| e.to_string())
    }
    fn trimmed(&self, p: &Params) -> Result<([f64; 15], [f64; 4]), String> {
        let (x, u) = trim_at(self.airframe(), p)?;
        let x = self
            .state_from_flat(&x, p.real(Param::Lat), p.real(Param::Lon), 0.0)
            .map_err(|e| e.to_string())?;
        Ok((x, u))
    }
    fn actuators(&self) -> Vec<Option<Actuator>> {
        acsim::actuator::f16_actuators()
    }
    fn span_ft(&self) -> Option<f64> {
        Some(self.airframe().data().constants.span_ft)
    }
}

/// A flight of aircraft `A`: the simulation, the trimmed controls and the recorder.
pub struct Flight<A: FmuAircraft> {
    input_vr: Vec<usize>,
    trim: A::Controls,
    sim: Simulation<A>,
    cache: Option<Derivatives<A::State, A::Outputs>>,
    #[cfg(feature = "rerun")]
    recorder: Option<acsim::recording::LiveRecorder>,
}

impl<A: FmuAircraft> core::fmt::Debug for Flight<A> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("Flight")
            .field("time_s", &self.sim.time_s())
            .finish()
    }
}

fn input_vrs<A: FmuAircraft>() -> Vec<usize> {
    let model = A::model();
    (0..A::Controls::LEN)
        .map(|c| {
            model
                .variables
                .iter()
                .position(|v| v.binding == Binding::Control(c))
                .expect("an input per control")
        })
        .collect()
}

fn store_wind(p: &Params) -> [f64; 3] {
    let mut w = [0.0; 3];
    for (i, v) in p.model.variables.iter().enumerate() {
        if let Binding::Wind(k) = v.binding {
            let x = p.real_at(i);
            if x.is_finite() {
                w[k] = x;
            }
        }
    }
    w
}

fn store_controls<A: FmuAircraft>(p: &Params, input_vr: &[usize]) -> A::Controls {
    let mut u = A::Controls::zeros();
    for (c, &vr) in input_vr.iter().enumerate() {
        let x = p.real_at(vr);
        if x.is_finite() {
            u.as_mut_slice()[c] = x;
        }
    }
    u
}

/// Put the parameter-selected actuators and turbulence on a new simulation.
fn equip<A: FmuAircraft>(sim: &mut Simulation<A>, p: &Params) -> Result<(), String> {
    if p.bool(Param::Actuators) {
        let act = sim.aircraft().actuators();
        sim.set_actuators(act).map_err(|e| e.to_string())?;
    }
    let severity = p.severity();
    if let (Some(span), true) = (sim.aircraft().span_ft(), severity != Severity::None) {
        let seed = p.int(Param::TurbulenceSeed) as u32 as u64;
        let d = Dryden::new(severity, span, seed).map_err(|e| e.to_string())?;
        sim.set_turbulence(Some(d)).map_err(|e| e.to_string())?;
    }
    Ok(())
}

impl<A: FmuAircraft> Flight<A> {
    /// The simulation.
    pub fn simulation(&self) -> &Simulation<A> {
        &self.sim
    }

    fn derivatives(&mut self) -> Result<&Derivatives<A::State, A::Outputs>, FmuError> {
        if self.cache.is_none() {
            let d = self.sim.derivatives().map_err(|e| {
                FmuError::Step(acsim::SimError::Model {
                    t_s: self.sim.time_s(),
                    source: e,
                })
            })?;
            self.cache = Some(d);
        }
        Ok(self.cache.as_ref().expect("just computed"))
    }

    fn record(&mut self) -> Result<(), FmuError> {
        #[cfg(feature = "rerun")]
        if let Some(r) = &mut self.recorder {
            r.record(&self.sim)
                .map_err(|e| FmuError::Recording(e.to_string()))?;
        }
        Ok(())
    }

    fn log_events_since(&self, n: usize, log: &Logger) {
        let ev = self.sim.events();
        for e in &ev[n.min(ev.len())..] {
            log.log(Fmi2Status::Ok, Category::Events, &e.to_string());
        }
    }
}

impl<A: FmuAircraft> FmuModel for Flight<A> {
    fn model() -> &'static Model {
        A::model()
    }

    /// Build the simulation from the parameters (trimming if asked). Inputs the master has
    /// not set take the trimmed controls.
    fn initialize(
        store: &mut [Option<Value>],
        set_by_master: &[bool],
        start_time_s: f64,
    ) -> Result<Self, FmuError> {
        let input_vr = input_vrs::<A>();
        let p = Params::new(A::model(), store);
        let init = FmuError::Initialization;
        let aircraft = A::from_params(&p)
            .and_then(|a| a.with_wind(store_wind(&p)))
            .map_err(init)?;
        let config = p.sim_config();
        let (state, trim) = if p.bool(Param::TrimAtStart) {
            aircraft.trimmed(&p).map_err(init)?
        } else {
            (
                A::untrimmed_state(&p).map_err(init)?,
                store_controls::<A>(&p, &input_vr),
            )
        };
        let mut controls = trim;
        for (c, &vr) in input_vr.iter().enumerate() {
            if set_by_master[vr] {
                controls.as_mut_slice()[c] = p.real_at(vr);
            }
        }
        let mut sim = Simulation::new(aircraft, state, controls, start_time_s, config)
            .map_err(|e| init(format!("initial state: {e}")))?;
        equip(&mut sim, &p).map_err(init)?;
        for (c, &vr) in input_vr.iter().enumerate() {
            store[vr] = Some(Value::Real(controls.as_slice()[c]));
        }
        Ok(Flight {
            input_vr,
            trim,
            sim,
            cache: None,
            #[cfg(feature = "rerun")]
            recorder: None,
        })
    }

    fn start(&mut self, p: &Params, log: &Logger) -> Result<String, FmuError> {
        #[cfg(feature = "rerun")]
        {
            let path = p.string(Param::RecordingPath).to_owned();
            if !path.is_empty() {
                use acsim::recording::{save, LiveRecorder, RecordOptions};
                let rec = save(&path, "acsim-fmu")
                    .map_err(|e| FmuError::Recording(format!("{path}: {e}")))?;
                let r =
                    LiveRecorder::for_aircraft(rec, self.sim.aircraft(), &RecordOptions::default())
                        .map_err(|e| FmuError::Recording(e.to_string()))?;
                self.recorder = Some(r);
                self.record()?;
            }
        }
        #[cfg(not(feature = "rerun"))]
        let _ = p;
        self.log_events_since(0, log);
        let u: Vec<String> = self
            .sim
            .controls()
            .as_slice()
            .iter()
            .map(|x| format!("{x}"))
            .collect();
        Ok(format!(
            "initialized at t = {} s; controls = [{}]",
            self.sim.time_s(),
            u.join(", ")
        ))
    }

    fn time_s(&self) -> f64 {
        self.sim.time_s()
    }

    fn set_inputs(
        &mut self,
        p: &Params,
        changed: &[u32],
        function: &'static str,
    ) -> Result<(), FmuError> {
        let vars = &p.model.variables;
        let wind_changed = changed
            .iter()
            .any(|&r| matches!(vars[r as usize].binding, Binding::Wind(_)));
        let controls_changed = changed
            .iter()
            .any(|&r| matches!(vars[r as usize].binding, Binding::Control(_)));
        let bad = |problem: String| FmuError::InvalidArgument { function, problem };
        if wind_changed {
            let moved = self
                .sim
                .aircraft()
                .clone()
                .with_wind(store_wind(p))
                .map_err(bad)?;
            self.sim
                .set_aircraft(moved)
                .map_err(|e| bad(e.to_string()))?;
            self.cache = None;
        }
        if controls_changed {
            self.sim
                .set_controls(store_controls::<A>(p, &self.input_vr))
                .map_err(|e| bad(e.to_string()))?;
            self.cache = None;
        }
        Ok(())
    }

    fn output(&mut self, v: &Variable, _p: &Params) -> Result<f64, FmuError> {
        Ok(match v.binding {
            Binding::State(i) => self.sim.state().as_slice()[i],
            Binding::StateDeg(i) => self.sim.state().as_slice()[i].to_degrees(),
            Binding::Output(i) => self.derivatives()?.outputs.as_slice()[i],
            Binding::TrimControl(i) => self.trim.as_slice()[i],
            Binding::Surface(i) => self.sim.surfaces().as_slice()[i],
            _ => f64::NAN,
        })
    }

    fn output_derivative(&mut self, v: &Variable) -> Result<Option<f64>, FmuError> {
        Ok(match v.binding {
            Binding::State(i) => Some(self.derivatives()?.state_dot.as_slice()[i]),
            Binding::StateDeg(i) => Some(self.derivatives()?.state_dot.as_slice()[i].to_degrees()),
            Binding::TrimControl(_) => Some(0.0),
            _ => None,
        })
    }

    fn step(&mut self, h_s: f64, _p: &Params, log: &Logger) -> Result<Stepped, FmuError> {
        let n_events = self.sim.events().len();
        let status = self.sim.step(h_s).map_err(FmuError::Step)?;
        self.cache = None;
        self.log_events_since(n_events, log);
        let recorded = self.record();
        if status == StepStatus::Ended {
            let why = self
                .sim
                .end_event()
                .map(|e| e.to_string())
                .unwrap_or_default();
            let _ = self.finish();
            return Ok(Stepped::Ended {
                t_s: self.sim.time_s(),
                why,
            });
        }
        recorded?;
        Ok(Stepped::Running)
    }

    fn save(&self) -> Image {
        let snap = self.sim.snapshot();
        Image {
            trim: self.trim.as_slice().to_vec(),
            state: snap.state.as_slice().to_vec(),
            controls: snap.controls.as_slice().to_vec(),
            surfaces: snap.surfaces.as_slice().to_vec(),
            t0_s: snap.t0_s,
            base_t_s: snap.base_t_s,
            base_steps: snap.base_steps,
            last_dt_s: snap.last_dt_s,
            outside_mask: snap.outside_mask,
            end: snap.end,
            rk45_h_s: snap.rk45_h_s,
            events: snap.events,
            turbulence_words: snap.turbulence_words,
        }
    }

    fn restore(p: &Params, s: &Image) -> Result<Self, String> {
        let vec = |v: &[f64], what| format!("{what} has {} values", v.len());
        let state = A::State::from_slice(&s.state).ok_or_else(|| vec(&s.state, "state"))?;
        let controls =
            A::Controls::from_slice(&s.controls).ok_or_else(|| vec(&s.controls, "controls"))?;
        let surfaces =
            A::Controls::from_slice(&s.surfaces).ok_or_else(|| vec(&s.surfaces, "surfaces"))?;
        let trim = A::Controls::from_slice(&s.trim).ok_or_else(|| vec(&s.trim, "trim"))?;
        let aircraft = A::from_params(p).and_then(|a| a.with_wind(store_wind(p)))?;
        let mut sim = Simulation::new(aircraft, state, controls, s.t0_s, p.sim_config())
            .map_err(|e| e.to_string())?;
        equip(&mut sim, p)?;
        let snap = SimSnapshot {
            state,
            controls,
            surfaces,
            t0_s: s.t0_s,
            base_t_s: s.base_t_s,
            base_steps: s.base_steps,
            last_dt_s: s.last_dt_s,
            outside_mask: s.outside_mask,
            end: s.end.clone(),
            rk45_h_s: s.rk45_h_s,
            events: s.events.clone(),
            turbulence_words: s.turbulence_words.clone(),
        };
        sim.restore(&snap).map_err(|e| e.to_string())?;
        Ok(Flight {
            input_vr: input_vrs::<A>(),
            trim,
            sim,
            cache: None,
            #[cfg(feature = "rerun")]
            recorder: None,
        })
    }

    fn finish(&mut self) -> Result<(), FmuError> {
        #[cfg(feature = "rerun")]
        if let Some(r) = self.recorder.take() {
            r.finish().map_err(|e| FmuError::Recording(e.to_string()))?;
        }
        Ok(())
    }
}
