//! The safe FMU instance: variables, initialization (trim), stepping, saved states. It sees
//! no C pointer; `export.rs` converts the C arguments and forwards each call here.

use core::ffi::{c_char, c_int};
use std::ffi::CString;

use acsim::trim::{Trim, TrimKind, TrimOptions, TrimTarget};
use acsim::{
    Derivatives, EnvelopePolicy, InertiaForm, Integrator, SimConfig, SimSnapshot, Simulation,
    StateVector, StepStatus, Transport, TransportConfig, F16,
};

use crate::error::FmuError;
use crate::ffi::{
    Fmi2Status, FMI2_DO_STEP_STATUS, FMI2_LAST_SUCCESSFUL_TIME, FMI2_PENDING_STATUS,
    FMI2_TERMINATED,
};
use crate::logger::{Category, Logger};
use crate::model_description::{self, Model};
use crate::serialize::{SavedState, Value};
use crate::state_machine::State;
use crate::variables::{Binding, Causality, Param, Start, VarType, Variable};

/// Relative tolerance within which a step size equals the previous one (masters jitter the
/// step by a few ulps; reusing the exact previous value keeps time = t0 + i·dt).
pub const STEP_JITTER_REL: f64 = 1e-12;
/// Relative tolerance on the master's communication point.
pub const TIME_TOL_REL: f64 = 1e-9;

/// Read-only view of parameter values.
#[derive(Debug, Clone, Copy)]
pub struct Params<'a> {
    model: &'static Model,
    store: &'a [Option<Value>],
}

impl Params<'_> {
    fn value(&self, p: Param) -> Option<&Value> {
        let i = self
            .model
            .variables
            .iter()
            .position(|v| v.binding == Binding::Param(p))?;
        self.store[i].as_ref()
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
    pub fn string(&self, p: Param) -> &str {
        match self.value(p) {
            Some(Value::String(s)) => s,
            _ => "",
        }
    }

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
}

/// An aircraft the FMU can fly: its model, and how parameters make the aircraft and its
/// untrimmed initial state.
pub trait FmuAircraft: Trim + 'static {
    /// The model (variable table, GUID, description).
    fn model() -> &'static Model;
    /// The aircraft for the parameters.
    fn from_params(p: &Params) -> Result<Self, String>;
    /// The initial state when not trimming.
    fn untrimmed_state(p: &Params) -> Self::State;
    /// The same aircraft in a steady wind `[north, east, down]`, ft/s.
    fn with_wind(self, wind_ned_fps: [f64; 3]) -> Result<Self, String>;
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
    fn untrimmed_state(p: &Params) -> [f64; 13] {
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
    fn untrimmed_state(p: &Params) -> [f64; 6] {
        let alpha = p.real(Param::Alpha);
        [
            p.real(Param::Vt),
            alpha,
            p.real(Param::Gamma) + alpha,
            0.0,
            p.real(Param::Alt),
            0.0,
        ]
    }
}

/// What `export.rs` calls: the FMI 2.0 CS functions on safe arguments. Every method assumes
/// the state machine has already allowed the call.
pub trait Slave: Send {
    /// The model.
    fn model(&self) -> &'static Model;
    /// The state-machine state.
    fn machine(&self) -> State;
    /// The logger.
    fn logger(&self) -> &Logger;
    /// Enter the *Error* state (after a caught panic).
    fn poison(&mut self);
    /// `fmi2SetDebugLogging`.
    fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Result<Fmi2Status, FmuError>;
    /// `fmi2SetupExperiment`.
    fn setup_experiment(
        &mut self,
        start_time_s: f64,
        stop_time_s: Option<f64>,
    ) -> Result<Fmi2Status, FmuError>;
    /// `fmi2EnterInitializationMode`.
    fn enter_initialization_mode(&mut self) -> Result<Fmi2Status, FmuError>;
    /// `fmi2ExitInitializationMode`.
    fn exit_initialization_mode(&mut self) -> Result<Fmi2Status, FmuError>;
    /// `fmi2Terminate`.
    fn terminate(&mut self) -> Result<Fmi2Status, FmuError>;
    /// `fmi2Reset`.
    fn reset(&mut self) -> Result<Fmi2Status, FmuError>;
    /// `fmi2GetReal`.
    fn get_real(&mut self, vr: &[u32], out: &mut [f64]) -> Result<Fmi2Status, FmuError>;
    /// `fmi2GetInteger`.
    fn get_integer(&mut self, vr: &[u32], out: &mut [c_int]) -> Result<Fmi2Status, FmuError>;
    /// `fmi2GetBoolean`.
    fn get_boolean(&mut self, vr: &[u32], out: &mut [c_int]) -> Result<Fmi2Status, FmuError>;
    /// `fmi2GetString`: the pointers stay valid until the next call on this instance.
    fn get_string(&mut self, vr: &[u32], out: &mut [*const c_char])
        -> Result<Fmi2Status, FmuError>;
    /// `fmi2SetReal`.
    fn set_real(&mut self, vr: &[u32], values: &[f64]) -> Result<Fmi2Status, FmuError>;
    /// `fmi2SetInteger`.
    fn set_integer(&mut self, vr: &[u32], values: &[c_int]) -> Result<Fmi2Status, FmuError>;
    /// `fmi2SetBoolean`.
    fn set_boolean(&mut self, vr: &[u32], values: &[c_int]) -> Result<Fmi2Status, FmuError>;
    /// `fmi2SetString`.
    fn set_string(&mut self, vr: &[u32], values: &[String]) -> Result<Fmi2Status, FmuError>;
    /// `fmi2GetFMUstate`.
    fn get_state(&mut self) -> Result<SavedState, FmuError>;
    /// `fmi2SetFMUstate`.
    fn set_state(&mut self, s: &SavedState) -> Result<Fmi2Status, FmuError>;
    /// `fmi2DeSerializeFMUstate` (decoding only).
    fn decode_state(&self, bytes: &[u8]) -> Result<SavedState, FmuError>;
    /// `fmi2GetRealOutputDerivatives`.
    fn get_real_output_derivatives(
        &mut self,
        vr: &[u32],
        order: &[c_int],
        out: &mut [f64],
    ) -> Result<Fmi2Status, FmuError>;
    /// `fmi2DoStep`.
    fn do_step(&mut self, t_s: f64, h_s: f64) -> Result<Fmi2Status, FmuError>;
    /// `fmi2GetStatus`.
    fn get_status(&self, kind: c_int) -> Result<Fmi2Status, FmuError>;
    /// `fmi2GetRealStatus`.
    fn get_real_status(&self, kind: c_int) -> Result<f64, FmuError>;
    /// `fmi2GetBooleanStatus`.
    fn get_boolean_status(&self, kind: c_int) -> Result<bool, FmuError>;
}

/// One instance of the FMU flying aircraft `A`.
pub struct Instance<A: FmuAircraft> {
    model: &'static Model,
    log: Logger,
    machine: State,
    store: Vec<Option<Value>>,
    set_by_master: Vec<bool>,
    input_vr: Vec<usize>,
    start_time_s: f64,
    trim: A::Controls,
    sim: Option<Simulation<A>>,
    dirty: bool,
    cache: Option<Derivatives<A::State, A::Outputs>>,
    last_h_s: f64,
    last_status: Fmi2Status,
    last_successful_time_s: f64,
    terminated: bool,
    strings: Vec<CString>,
    #[cfg(feature = "rerun")]
    recorder: Option<acsim::recording::LiveRecorder>,
}

impl<A: FmuAircraft> core::fmt::Debug for Instance<A> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("Instance")
            .field("model", &self.model.identifier)
            .field("name", &self.log.instance_name())
            .field("machine", &self.machine)
            .field("time_s", &self.sim.as_ref().map(|s| s.time_s()))
            .finish()
    }
}

fn start_store(model: &Model) -> Vec<Option<Value>> {
    model
        .variables
        .iter()
        .map(|v| match (v.causality, v.start) {
            (Causality::Output, _) | (_, Start::None) => None,
            (_, Start::Real(x)) => Some(Value::Real(x)),
            (_, Start::Integer(x)) => Some(Value::Integer(x)),
            (_, Start::Boolean(x)) => Some(Value::Boolean(x)),
            (_, Start::String(x)) => Some(Value::String(x.into())),
        })
        .collect()
}

fn type_name(t: VarType) -> &'static str {
    match t {
        VarType::Real => "Real",
        VarType::Integer => "Integer",
        VarType::Boolean => "Boolean",
        VarType::String => "String",
    }
}

impl<A: FmuAircraft> Instance<A> {
    /// A new instance in state *Instantiated*, logging through `log`.
    pub fn new(log: Logger) -> Instance<A> {
        let model = A::model();
        let input_vr = (0..A::Controls::LEN)
            .map(|c| {
                model
                    .variables
                    .iter()
                    .position(|v| v.binding == Binding::Control(c))
                    .expect("an input per control")
            })
            .collect();
        Instance {
            model,
            log,
            machine: State::Instantiated,
            store: start_store(model),
            set_by_master: vec![false; model.variables.len()],
            input_vr,
            start_time_s: 0.0,
            trim: A::Controls::zeros(),
            sim: None,
            dirty: true,
            cache: None,
            last_h_s: 0.0,
            last_status: Fmi2Status::Ok,
            last_successful_time_s: 0.0,
            terminated: false,
            strings: Vec::new(),
            #[cfg(feature = "rerun")]
            recorder: None,
        }
    }

    /// The simulation, once initialized.
    pub fn simulation(&self) -> Option<&Simulation<A>> {
        self.sim.as_ref()
    }

    fn params(&self) -> Params<'_> {
        Params {
            model: self.model,
            store: &self.store,
        }
    }

    /// The wind inputs as stored (0 until the master sets them).
    fn store_wind(&self) -> [f64; 3] {
        let mut w = [0.0; 3];
        for (i, v) in self.model.variables.iter().enumerate() {
            if let (Binding::Wind(k), Some(Value::Real(x))) = (v.binding, &self.store[i]) {
                let x = *x;
                w[k] = x;
            }
        }
        w
    }

    fn store_controls(&self) -> A::Controls {
        let mut u = A::Controls::zeros();
        for (c, &vr) in self.input_vr.iter().enumerate() {
            if let Some(Value::Real(x)) = self.store[vr] {
                u.as_mut_slice()[c] = x;
            }
        }
        u
    }

    fn lookup(
        &self,
        function: &'static str,
        vr: u32,
        ty: VarType,
    ) -> Result<&'static Variable, FmuError> {
        let model = self.model;
        let v = model.variable(vr).ok_or(FmuError::UnknownValueReference {
            function,
            vr,
            last: model.variables.len() as u32 - 1,
        })?;
        if v.ty != ty {
            return Err(FmuError::WrongType {
                function,
                vr,
                name: v.name.clone(),
                actual: type_name(v.ty),
                requested: type_name(ty),
            });
        }
        Ok(v)
    }

    fn check_settable(&self, function: &'static str, v: &Variable) -> Result<(), FmuError> {
        let why = match v.causality {
            Causality::Output => Some("it is an output"),
            Causality::Parameter
                if !matches!(
                    self.machine,
                    State::Instantiated | State::InitializationMode
                ) =>
            {
                Some("it is a fixed parameter, settable only before fmi2ExitInitializationMode")
            }
            _ => None,
        };
        match why {
            Some(why) => Err(FmuError::NotSettable {
                function,
                vr: v.vr,
                name: v.name.clone(),
                why,
            }),
            None => Ok(()),
        }
    }

    /// Validate every (vr, value) pair, then apply them all: a failed call changes nothing.
    fn set_values(
        &mut self,
        function: &'static str,
        ty: VarType,
        vr: &[u32],
        values: Vec<Value>,
    ) -> Result<Fmi2Status, FmuError> {
        for (&r, val) in vr.iter().zip(&values) {
            let v = self.lookup(function, r, ty)?;
            self.check_settable(function, v)?;
            let x = match val {
                Value::Real(x) => *x,
                Value::Integer(i) => *i as f64,
                _ => continue,
            };
            if !x.is_finite() {
                return Err(FmuError::NonFinite {
                    function,
                    vr: r,
                    name: v.name.clone(),
                    value: x,
                });
            }
            let (min, max) = (
                v.min.unwrap_or(f64::NEG_INFINITY),
                v.max.unwrap_or(f64::INFINITY),
            );
            if x < min || x > max {
                return Err(FmuError::OutOfRange {
                    function,
                    vr: r,
                    name: v.name.clone(),
                    value: x,
                    min,
                    max,
                });
            }
            if v.binding == Binding::Param(Param::InternalStep) && x <= 0.0 {
                return Err(FmuError::OutOfRange {
                    function,
                    vr: r,
                    name: v.name.clone(),
                    value: x,
                    min: f64::MIN_POSITIVE,
                    max,
                });
            }
            #[cfg(not(feature = "rerun"))]
            if v.binding == Binding::Param(Param::RecordingPath) {
                if let Value::String(s) = val {
                    if !s.is_empty() {
                        return Err(FmuError::InvalidArgument {
                            function,
                            problem: format!(
                                "`{}`: this FMU was built without rerun support (feature `rerun`)",
                                v.name
                            ),
                        });
                    }
                }
            }
        }
        let mut inputs_changed = false;
        let mut wind_changed = false;
        for (&r, val) in vr.iter().zip(values) {
            let i = r as usize;
            inputs_changed |= self.model.variables[i].causality == Causality::Input;
            wind_changed |= matches!(self.model.variables[i].binding, Binding::Wind(_));
            self.set_by_master[i] = true;
            self.store[i] = Some(val);
        }
        let u = self.store_controls();
        let wind = self.store_wind();
        match (&mut self.sim, self.machine) {
            (Some(sim), State::StepComplete) => {
                if wind_changed {
                    let moved = sim
                        .aircraft()
                        .clone()
                        .with_wind(wind)
                        .map_err(|problem| FmuError::InvalidArgument { function, problem })?;
                    sim.set_aircraft(moved)
                        .map_err(|e| FmuError::InvalidArgument {
                            function,
                            problem: e.to_string(),
                        })?;
                    self.cache = None;
                }
                if inputs_changed {
                    sim.set_controls(u).map_err(|e| FmuError::InvalidArgument {
                        function,
                        problem: e.to_string(),
                    })?;
                    self.cache = None;
                }
            }
            _ => self.dirty = true,
        }
        Ok(Fmi2Status::Ok)
    }

    /// Build the simulation from the parameters (trimming if asked). Inputs the master has
    /// not set take the trimmed controls.
    fn initialize(&mut self) -> Result<(), FmuError> {
        let p = self.params();
        let init = |e: String| FmuError::Initialization(e);
        let aircraft = A::from_params(&p)
            .and_then(|a| a.with_wind(self.store_wind()))
            .map_err(init)?;
        let config = p.sim_config();
        let (state, trim) = if p.bool(Param::TrimAtStart) {
            let t = acsim::trim(&aircraft, &p.trim_target(), &TrimOptions::default())
                .map_err(|e| init(format!("trim at the initial condition failed: {e}")))?;
            (t.state, t.controls)
        } else {
            (A::untrimmed_state(&p), self.store_controls())
        };
        let mut controls = trim;
        for (c, &vr) in self.input_vr.iter().enumerate() {
            if self.set_by_master[vr] {
                if let Some(Value::Real(x)) = self.store[vr] {
                    controls.as_mut_slice()[c] = x;
                }
            }
        }
        let sim = Simulation::new(aircraft, state, controls, self.start_time_s, config)
            .map_err(|e| init(format!("initial state: {e}")))?;
        for (c, &vr) in self.input_vr.iter().enumerate() {
            self.store[vr] = Some(Value::Real(controls.as_slice()[c]));
        }
        self.trim = trim;
        self.sim = Some(sim);
        self.cache = None;
        self.dirty = false;
        self.last_h_s = 0.0;
        Ok(())
    }

    fn ensure_sim(&mut self) -> Result<&Simulation<A>, FmuError> {
        if self.machine == State::InitializationMode && (self.dirty || self.sim.is_none()) {
            self.initialize()?;
        }
        self.sim.as_ref().ok_or(FmuError::Initialization(
            "there is no simulation: initialization did not complete".into(),
        ))
    }

    fn derivatives(&mut self) -> Result<&Derivatives<A::State, A::Outputs>, FmuError> {
        if self.cache.is_none() {
            let sim = self.ensure_sim()?;
            let d = sim.derivatives().map_err(|e| {
                FmuError::Step(acsim::SimError::Model {
                    t_s: sim.time_s(),
                    source: e,
                })
            })?;
            self.cache = Some(d);
        }
        Ok(self.cache.as_ref().expect("just computed"))
    }

    fn real_value(&mut self, v: &Variable) -> Result<f64, FmuError> {
        Ok(match v.binding {
            Binding::Param(_) | Binding::Control(_) | Binding::Wind(_) => {
                if v.causality == Causality::Input && self.machine == State::InitializationMode {
                    self.ensure_sim()?;
                }
                match self.store[v.vr as usize] {
                    Some(Value::Real(x)) => x,
                    _ => f64::NAN,
                }
            }
            Binding::State(i) => self.ensure_sim()?.state().as_slice()[i],
            Binding::StateDeg(i) => self.ensure_sim()?.state().as_slice()[i].to_degrees(),
            Binding::Output(i) => self.derivatives()?.outputs.as_slice()[i],
            Binding::TrimControl(i) => {
                self.ensure_sim()?;
                self.trim.as_slice()[i]
            }
        })
    }

    fn record(&mut self) -> Result<(), FmuError> {
        #[cfg(feature = "rerun")]
        if let (Some(r), Some(sim)) = (&mut self.recorder, &self.sim) {
            r.record(sim)
                .map_err(|e| FmuError::Recording(e.to_string()))?;
        }
        Ok(())
    }

    fn finish_recording(&mut self) -> Result<(), FmuError> {
        #[cfg(feature = "rerun")]
        if let Some(r) = self.recorder.take() {
            r.finish().map_err(|e| FmuError::Recording(e.to_string()))?;
        }
        Ok(())
    }

    fn start_recording(&mut self) -> Result<(), FmuError> {
        #[cfg(feature = "rerun")]
        {
            let path = self.params().string(Param::RecordingPath).to_owned();
            if !path.is_empty() {
                use acsim::recording::{save, LiveRecorder, RecordOptions};
                let sim = self.sim.as_ref().expect("initialized");
                let rec = save(&path, "acsim-fmu")
                    .map_err(|e| FmuError::Recording(format!("{path}: {e}")))?;
                let r = LiveRecorder::for_aircraft(rec, sim.aircraft(), &RecordOptions::default())
                    .map_err(|e| FmuError::Recording(e.to_string()))?;
                self.recorder = Some(r);
                self.record()?;
            }
        }
        Ok(())
    }

    fn log_events_since(&self, n: usize) {
        if let Some(sim) = &self.sim {
            for e in &sim.events()[n.min(sim.events().len())..] {
                self.log
                    .log(Fmi2Status::Ok, Category::Events, &e.to_string());
            }
        }
    }
}

impl<A: FmuAircraft> Slave for Instance<A> {
    fn model(&self) -> &'static Model {
        self.model
    }
    fn machine(&self) -> State {
        self.machine
    }
    fn logger(&self) -> &Logger {
        &self.log
    }
    fn poison(&mut self) {
        self.machine = State::Error;
    }

    fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Result<Fmi2Status, FmuError> {
        self.log
            .set(on, categories)
            .map_err(|problem| FmuError::InvalidArgument {
                function: "fmi2SetDebugLogging",
                problem,
            })?;
        Ok(Fmi2Status::Ok)
    }

    fn setup_experiment(
        &mut self,
        start_time_s: f64,
        _stop_time_s: Option<f64>,
    ) -> Result<Fmi2Status, FmuError> {
        if !start_time_s.is_finite() {
            return Err(FmuError::InvalidArgument {
                function: "fmi2SetupExperiment",
                problem: format!("startTime = {start_time_s} is not finite"),
            });
        }
        self.start_time_s = start_time_s;
        self.dirty = true;
        Ok(Fmi2Status::Ok)
    }

    fn enter_initialization_mode(&mut self) -> Result<Fmi2Status, FmuError> {
        self.machine = State::InitializationMode;
        self.dirty = true;
        Ok(Fmi2Status::Ok)
    }

    fn exit_initialization_mode(&mut self) -> Result<Fmi2Status, FmuError> {
        let result = self
            .ensure_sim()
            .map(|_| ())
            .and_then(|_| self.start_recording());
        if let Err(e) = result {
            self.machine = State::Error;
            return Err(e);
        }
        if let Some(sim) = &self.sim {
            let u: Vec<String> = sim
                .controls()
                .as_slice()
                .iter()
                .map(|x| format!("{x}"))
                .collect();
            let msg = format!(
                "initialized at t = {} s; controls = [{}]",
                sim.time_s(),
                u.join(", ")
            );
            self.log.log(Fmi2Status::Ok, Category::Events, &msg);
        }
        self.log_events_since(0);
        self.machine = State::StepComplete;
        self.last_successful_time_s = self.start_time_s;
        Ok(Fmi2Status::Ok)
    }

    fn terminate(&mut self) -> Result<Fmi2Status, FmuError> {
        self.machine = State::Terminated;
        self.finish_recording()?;
        Ok(Fmi2Status::Ok)
    }

    fn reset(&mut self) -> Result<Fmi2Status, FmuError> {
        let finished = self.finish_recording();
        let log = core::mem::replace(&mut self.log, Logger::silent(""));
        *self = Instance::new(log);
        finished?;
        Ok(Fmi2Status::Ok)
    }

    fn get_real(&mut self, vr: &[u32], out: &mut [f64]) -> Result<Fmi2Status, FmuError> {
        for (r, o) in vr.iter().zip(out) {
            let v = self.lookup("fmi2GetReal", *r, VarType::Real)?;
            *o = self.real_value(v)?;
        }
        Ok(Fmi2Status::Ok)
    }

    fn get_integer(&mut self, vr: &[u32], out: &mut [c_int]) -> Result<Fmi2Status, FmuError> {
        for (r, o) in vr.iter().zip(out) {
            let v = self.lookup("fmi2GetInteger", *r, VarType::Integer)?;
            *o = match self.store[v.vr as usize] {
                Some(Value::Integer(x)) => x,
                _ => 0,
            };
        }
        Ok(Fmi2Status::Ok)
    }

    fn get_boolean(&mut self, vr: &[u32], out: &mut [c_int]) -> Result<Fmi2Status, FmuError> {
        for (r, o) in vr.iter().zip(out) {
            let v = self.lookup("fmi2GetBoolean", *r, VarType::Boolean)?;
            *o = matches!(self.store[v.vr as usize], Some(Value::Boolean(true))) as c_int;
        }
        Ok(Fmi2Status::Ok)
    }

    fn get_string(
        &mut self,
        vr: &[u32],
        out: &mut [*const c_char],
    ) -> Result<Fmi2Status, FmuError> {
        let mut strings = Vec::with_capacity(vr.len());
        for r in vr {
            let v = self.lookup("fmi2GetString", *r, VarType::String)?;
            let s = match &self.store[v.vr as usize] {
                Some(Value::String(s)) => s.as_str(),
                _ => "",
            };
            strings.push(CString::new(s.replace('\0', "")).expect("NULs removed"));
        }
        for (o, s) in out.iter_mut().zip(&strings) {
            *o = s.as_ptr();
        }
        self.strings = strings;
        Ok(Fmi2Status::Ok)
    }

    fn set_real(&mut self, vr: &[u32], values: &[f64]) -> Result<Fmi2Status, FmuError> {
        self.set_values(
            "fmi2SetReal",
            VarType::Real,
            vr,
            values.iter().map(|x| Value::Real(*x)).collect(),
        )
    }

    fn set_integer(&mut self, vr: &[u32], values: &[c_int]) -> Result<Fmi2Status, FmuError> {
        self.set_values(
            "fmi2SetInteger",
            VarType::Integer,
            vr,
            values.iter().map(|x| Value::Integer(*x)).collect(),
        )
    }

    fn set_boolean(&mut self, vr: &[u32], values: &[c_int]) -> Result<Fmi2Status, FmuError> {
        self.set_values(
            "fmi2SetBoolean",
            VarType::Boolean,
            vr,
            values.iter().map(|x| Value::Boolean(*x != 0)).collect(),
        )
    }

    fn set_string(&mut self, vr: &[u32], values: &[String]) -> Result<Fmi2Status, FmuError> {
        self.set_values(
            "fmi2SetString",
            VarType::String,
            vr,
            values.iter().map(|x| Value::String(x.clone())).collect(),
        )
    }

    fn get_state(&mut self) -> Result<SavedState, FmuError> {
        self.ensure_sim()?;
        let sim = self.sim.as_ref().expect("ensured");
        let snap = sim.snapshot();
        Ok(SavedState {
            guid: self.model.guid.clone(),
            machine: self.machine,
            store: self.store.clone(),
            trim: self.trim.as_slice().to_vec(),
            state: snap.state.as_slice().to_vec(),
            controls: snap.controls.as_slice().to_vec(),
            t0_s: snap.t0_s,
            base_t_s: snap.base_t_s,
            base_steps: snap.base_steps,
            last_dt_s: snap.last_dt_s,
            outside_mask: snap.outside_mask,
            end: snap.end,
            rk45_h_s: snap.rk45_h_s,
            events: snap.events,
        })
    }

    fn set_state(&mut self, s: &SavedState) -> Result<Fmi2Status, FmuError> {
        const F: &str = "fmi2SetFMUstate";
        let bad = |problem: String| FmuError::InvalidArgument {
            function: F,
            problem,
        };
        if s.guid != self.model.guid {
            return Err(bad(format!(
                "the state belongs to the model with GUID {}, this is {}",
                s.guid, self.model.guid
            )));
        }
        if s.store.len() != self.model.variables.len() {
            return Err(bad(format!(
                "the state has {} variables, the model {}",
                s.store.len(),
                self.model.variables.len()
            )));
        }
        for (v, val) in self.model.variables.iter().zip(&s.store) {
            let ok = match (v.causality, val) {
                (Causality::Output, None) => true,
                (Causality::Output, Some(_)) | (_, None) => false,
                (_, Some(x)) => matches!(
                    (v.ty, x),
                    (VarType::Real, Value::Real(_))
                        | (VarType::Integer, Value::Integer(_))
                        | (VarType::Boolean, Value::Boolean(_))
                        | (VarType::String, Value::String(_))
                ),
            };
            if !ok {
                return Err(bad(format!("the value of `{}` has the wrong type", v.name)));
            }
        }
        if !matches!(
            s.machine,
            State::InitializationMode | State::StepComplete | State::StepFailed | State::Terminated
        ) {
            return Err(bad(format!(
                "cannot restore an instance to state {}",
                s.machine.name()
            )));
        }
        let vec = |v: &[f64], what| bad(format!("{what} has {} values", v.len()));
        let state = A::State::from_slice(&s.state).ok_or_else(|| vec(&s.state, "state"))?;
        let controls =
            A::Controls::from_slice(&s.controls).ok_or_else(|| vec(&s.controls, "controls"))?;
        let trim = A::Controls::from_slice(&s.trim).ok_or_else(|| vec(&s.trim, "trim"))?;
        let p = Params {
            model: self.model,
            store: &s.store,
        };
        let aircraft = A::from_params(&p).map_err(bad)?;
        let mut sim = Simulation::new(aircraft, state, controls, s.t0_s, p.sim_config())
            .map_err(|e| bad(e.to_string()))?;
        let snap = SimSnapshot {
            state,
            controls,
            surfaces: controls,
            t0_s: s.t0_s,
            base_t_s: s.base_t_s,
            base_steps: s.base_steps,
            last_dt_s: s.last_dt_s,
            outside_mask: s.outside_mask,
            end: s.end.clone(),
            rk45_h_s: s.rk45_h_s,
            events: s.events.clone(),
            turbulence_words: None,
        };
        sim.restore(&snap).map_err(|e| bad(e.to_string()))?;
        self.store = s.store.clone();
        self.trim = trim;
        self.machine = s.machine;
        self.terminated = s.end.is_some();
        self.last_successful_time_s = sim.time_s();
        self.last_h_s = s.last_dt_s;
        self.start_time_s = s.t0_s;
        self.sim = Some(sim);
        self.cache = None;
        self.dirty = false;
        self.last_status = if self.terminated {
            Fmi2Status::Discard
        } else {
            Fmi2Status::Ok
        };
        Ok(Fmi2Status::Ok)
    }

    fn decode_state(&self, bytes: &[u8]) -> Result<SavedState, FmuError> {
        let m = self.model;
        let name_of = |n: &str| m.var_name(n);
        SavedState::from_bytes(bytes, &m.guid, &name_of).map_err(|source| FmuError::State {
            function: "fmi2DeSerializeFMUstate",
            source,
        })
    }

    fn get_real_output_derivatives(
        &mut self,
        vr: &[u32],
        order: &[c_int],
        out: &mut [f64],
    ) -> Result<Fmi2Status, FmuError> {
        const F: &str = "fmi2GetRealOutputDerivatives";
        for ((r, k), o) in vr.iter().zip(order).zip(out) {
            let v = self.lookup(F, *r, VarType::Real)?;
            if *k != 1 {
                return Err(FmuError::InvalidArgument {
                    function: F,
                    problem: format!("order {k} for `{}`: maxOutputDerivativeOrder is 1", v.name),
                });
            }
            let d = self.derivatives()?;
            *o = match v.binding {
                Binding::State(i) => d.state_dot.as_slice()[i],
                Binding::StateDeg(i) => d.state_dot.as_slice()[i].to_degrees(),
                Binding::TrimControl(_) => 0.0,
                _ => {
                    return Err(FmuError::InvalidArgument {
                        function: F,
                        problem: format!(
                        "`{}` has no time derivative output (only state.*, deg.* and trim.* have)",
                        v.name
                    ),
                    })
                }
            };
        }
        Ok(Fmi2Status::Ok)
    }

    fn do_step(&mut self, t_s: f64, h_s: f64) -> Result<Fmi2Status, FmuError> {
        const F: &str = "fmi2DoStep";
        if !(h_s.is_finite() && h_s > 0.0) {
            return Err(FmuError::InvalidArgument {
                function: F,
                problem: format!("communicationStepSize = {h_s} must be positive and finite"),
            });
        }
        let Some(sim) = self.sim.as_mut() else {
            return Err(FmuError::Initialization("there is no simulation".into()));
        };
        let now = sim.time_s();
        if !t_s.is_finite() || (t_s - now).abs() > TIME_TOL_REL * now.abs().max(h_s).max(1.0) {
            return Err(FmuError::CommunicationPoint {
                t_s,
                expected_s: now,
            });
        }
        let h = if self.last_h_s > 0.0
            && (h_s - self.last_h_s).abs() <= STEP_JITTER_REL * self.last_h_s
        {
            self.last_h_s
        } else {
            h_s
        };
        let n_events = sim.events().len();
        let status = match sim.step(h) {
            Ok(s) => s,
            Err(e) => {
                self.machine = State::Error;
                self.last_status = Fmi2Status::Error;
                return Err(FmuError::Step(e));
            }
        };
        self.last_h_s = h;
        self.cache = None;
        self.log_events_since(n_events);
        let recorded = self.record();
        if status == StepStatus::Ended {
            let sim = self.sim.as_ref().expect("stepped");
            self.terminated = true;
            self.last_successful_time_s = sim.time_s();
            self.machine = State::StepFailed;
            self.last_status = Fmi2Status::Discard;
            let why = sim.end_event().map(|e| e.to_string()).unwrap_or_default();
            self.log.log(
                Fmi2Status::Discard,
                Category::StatusDiscard,
                &format!("fmi2DoStep: end of flight: {why}; fmi2Terminated is true, fmi2LastSuccessfulTime = {} s", self.last_successful_time_s),
            );
            let _ = self.finish_recording();
            return Ok(Fmi2Status::Discard);
        }
        recorded?;
        self.last_successful_time_s = self.sim.as_ref().expect("stepped").time_s();
        self.last_status = Fmi2Status::Ok;
        Ok(Fmi2Status::Ok)
    }

    fn get_status(&self, kind: c_int) -> Result<Fmi2Status, FmuError> {
        match kind {
            FMI2_DO_STEP_STATUS => Ok(self.last_status),
            _ => Err(status_kind_err("fmi2GetStatus", kind, "fmi2DoStepStatus")),
        }
    }

    fn get_real_status(&self, kind: c_int) -> Result<f64, FmuError> {
        match kind {
            FMI2_LAST_SUCCESSFUL_TIME => Ok(self.last_successful_time_s),
            _ => Err(status_kind_err(
                "fmi2GetRealStatus",
                kind,
                "fmi2LastSuccessfulTime",
            )),
        }
    }

    fn get_boolean_status(&self, kind: c_int) -> Result<bool, FmuError> {
        match kind {
            FMI2_TERMINATED => Ok(self.terminated),
            _ => Err(status_kind_err(
                "fmi2GetBooleanStatus",
                kind,
                "fmi2Terminated",
            )),
        }
    }
}

fn status_kind_err(function: &'static str, kind: c_int, supported: &str) -> FmuError {
    let why = if kind == FMI2_PENDING_STATUS {
        " (steps are never pending)"
    } else {
        ""
    };
    FmuError::InvalidArgument {
        function,
        problem: format!(
            "status kind {kind} not available{why}; this function supports {supported}"
        ),
    }
}
