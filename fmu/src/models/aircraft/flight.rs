//! An aircraft as an FMU model: the core's `Simulation` flown from the variable table
//! (trim at start, actuators, wind, turbulence, stepping, recording, saved images).

use acsim::turbulence::{Dryden, Severity};
use acsim::{Derivatives, SimSnapshot, Simulation, StateVector, StepStatus};

use super::fmu_aircraft::FmuAircraft;
use super::table::{AircraftBinding, AircraftParam};
use crate::error::FmuError;
use crate::fmi2::ffi::Fmi2Status;
use crate::fmi2::logger::{Category, Logger};
use crate::model::{FmuModel, Params, Stepped};
use crate::model_description::Model;
use crate::serialize::{Image, Value};
use crate::variables::Variable;

/// The stored values of an aircraft FMU.
type P<'a> = Params<'a, AircraftBinding>;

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
                .position(|v| v.binding == AircraftBinding::Control(c))
                .expect("an input per control")
        })
        .collect()
}

fn store_wind(p: &P) -> [f64; 3] {
    let mut w = [0.0; 3];
    for (i, v) in p.model().variables.iter().enumerate() {
        if let AircraftBinding::Wind(k) = v.binding {
            let x = p.real_at(i);
            if x.is_finite() {
                w[k] = x;
            }
        }
    }
    w
}

fn store_controls<A: FmuAircraft>(p: &P, input_vr: &[usize]) -> A::Controls {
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
fn equip<A: FmuAircraft>(sim: &mut Simulation<A>, p: &P) -> Result<(), String> {
    if p.bool(AircraftParam::Actuators) {
        let act = sim.aircraft().actuators();
        sim.set_actuators(act).map_err(|e| e.to_string())?;
    }
    let severity = p.severity();
    if let (Some(span), true) = (sim.aircraft().span_ft(), severity != Severity::None) {
        let seed = p.int(AircraftParam::TurbulenceSeed) as u32 as u64;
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
    type Binding = AircraftBinding;

    fn model() -> &'static Model<AircraftBinding> {
        A::model()
    }

    /// Without the `rerun` feature, a recording path is refused when it is set.
    fn check_value(v: &Variable<AircraftBinding>, value: &Value) -> Result<(), String> {
        #[cfg(not(feature = "rerun"))]
        if let (AircraftBinding::Param(AircraftParam::RecordingPath), Value::String(s)) =
            (v.binding, value)
        {
            if !s.is_empty() {
                return Err(format!(
                    "`{}`: this FMU was built without rerun support (feature `rerun`)",
                    v.name
                ));
            }
        }
        #[cfg(feature = "rerun")]
        let _ = (v, value);
        Ok(())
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
        let (state, trim) = if p.bool(AircraftParam::TrimAtStart) {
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

    fn start(&mut self, p: &P, log: &Logger) -> Result<String, FmuError> {
        #[cfg(feature = "rerun")]
        {
            let path = p.string(AircraftParam::RecordingPath).to_owned();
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
        p: &P,
        changed: &[u32],
        function: &'static str,
    ) -> Result<(), FmuError> {
        let vars = &p.model().variables;
        let wind_changed = changed
            .iter()
            .any(|&r| matches!(vars[r as usize].binding, AircraftBinding::Wind(_)));
        let controls_changed = changed
            .iter()
            .any(|&r| matches!(vars[r as usize].binding, AircraftBinding::Control(_)));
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

    fn output(&mut self, v: &Variable<AircraftBinding>, _p: &P) -> Result<f64, FmuError> {
        Ok(match v.binding {
            AircraftBinding::State(i) => self.sim.state().as_slice()[i],
            AircraftBinding::StateDeg(i) => self.sim.state().as_slice()[i].to_degrees(),
            AircraftBinding::Output(i) => self.derivatives()?.outputs.as_slice()[i],
            AircraftBinding::TrimControl(i) => self.trim.as_slice()[i],
            AircraftBinding::Surface(i) => self.sim.surfaces().as_slice()[i],
            _ => f64::NAN,
        })
    }

    fn output_derivative(
        &mut self,
        v: &Variable<AircraftBinding>,
    ) -> Result<Option<f64>, FmuError> {
        Ok(match v.binding {
            AircraftBinding::State(i) => Some(self.derivatives()?.state_dot.as_slice()[i]),
            AircraftBinding::StateDeg(i) => {
                Some(self.derivatives()?.state_dot.as_slice()[i].to_degrees())
            }
            AircraftBinding::TrimControl(_) => Some(0.0),
            _ => None,
        })
    }

    fn step(&mut self, h_s: f64, _p: &P, log: &Logger) -> Result<Stepped, FmuError> {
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

    fn restore(p: &P, s: &Image) -> Result<Self, String> {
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
