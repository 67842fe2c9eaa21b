//! Calls to the exported C functions as an importer makes them, for the integration tests
//! and benchmarks (the rlib exposes the same `extern "C"` functions the `.so` exports).
#![allow(dead_code)]

use std::ffi::{c_char, c_void, CStr, CString};
use std::sync::Mutex;

use acsim::trim::{trim, TrimOptions, TrimPoint, TrimTarget};
use acsim::{SimConfig, Simulation, VarInfo, F16};
use acsim_fmu::export::*;
use acsim_fmu::fmi2::ffi::*;
use acsim_fmu::Model;

/// The F-16's controls, in core control order, each behind `prefix`.
macro_rules! f16_controls {
    ($prefix:literal) => {
        [
            concat!($prefix, "throttle"),
            concat!($prefix, "elevator_deg"),
            concat!($prefix, "aileron_deg"),
            concat!($prefix, "rudder_deg"),
        ]
    };
}

/// The F-16 FMU's control inputs (core control order).
pub const INPUTS: [&str; 4] = f16_controls!("input.");
/// The trimmed controls the F-16 FMU outputs.
pub const TRIMS: [&str; 4] = f16_controls!("trim.");
/// The control positions the F-16 sees.
pub const SURFACES: [&str; 4] = f16_controls!("surface.");
/// The autopilot FMU's commands (F-16 control order).
pub const COMMANDS: [&str; 4] = f16_controls!("command.");

/// The F-16 at the FMU's default condition (xcg 0.3, trimmed level at 600 ft/s and
/// 10 000 ft), and its trim.
pub fn trimmed_f16() -> (F16, TrimPoint<F16>) {
    let a = F16::new().with_xcg(0.3).unwrap();
    let level = TrimTarget::level(600.0, 10_000.0);
    let t = trim(&a, &level, &TrimOptions::default()).unwrap();
    (a, t)
}

/// The core's flight the F-16 FMU flies with its defaults: [`trimmed_f16`] from t = 0.
pub fn native_f16() -> Simulation<F16> {
    let (a, t) = trimmed_f16();
    Simulation::new(a, t.state, t.controls, 0.0, SimConfig::default()).unwrap()
}

/// A message received by [`collect_logger`].
#[derive(Debug, Clone, PartialEq)]
pub struct Message {
    pub instance: String,
    pub status: Fmi2Status,
    pub category: String,
    pub format: String,
    pub text: String,
}

/// Messages of one instance.
pub type Messages = Mutex<Vec<Message>>;

/// A logger that stores what it receives in the `Messages` behind `env`. It is defined with
/// the five fixed arguments plus the one `"%s"` argument the FMU passes; on x86-64 and
/// AArch64 Linux that is call-compatible with the variadic `fmi2CallbackLogger`.
unsafe extern "C" fn collect(
    env: *mut c_void,
    name: *const c_char,
    status: Fmi2Status,
    category: *const c_char,
    format: *const c_char,
    text: *const c_char,
) {
    let s = |p: *const c_char| {
        if p.is_null() {
            "<NULL>".to_string()
        } else {
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    };
    let m = unsafe { &*(env as *const Messages) };
    m.lock().unwrap().push(Message {
        instance: s(name),
        status,
        category: s(category),
        format: s(format),
        text: s(text),
    });
}

/// The collecting logger as the FMI callback type.
pub fn collect_logger() -> Fmi2CallbackLogger {
    // SAFETY: see `collect` (same calling convention for these argument types on the
    // platforms the tests run on).
    Some(unsafe {
        core::mem::transmute::<
            unsafe extern "C" fn(
                *mut c_void,
                *const c_char,
                Fmi2Status,
                *const c_char,
                *const c_char,
                *const c_char,
            ),
            unsafe extern "C" fn(
                *mut c_void,
                *const c_char,
                Fmi2Status,
                *const c_char,
                *const c_char,
                ...
            ),
        >(collect)
    })
}

/// What the tests read of a model's variable table, whatever its binding type.
#[derive(Debug, Clone)]
pub struct Names {
    /// (name, value reference) of every variable.
    pub variables: Vec<(String, u32)>,
    /// The core's states.
    pub states: &'static [VarInfo],
}

impl Names {
    fn of<B>(m: &Model<B>) -> Names {
        Names {
            variables: m.variables.iter().map(|v| (v.name.clone(), v.vr)).collect(),
            states: m.states,
        }
    }
}

/// One instance, freed on drop.
pub struct Fmu {
    pub c: Fmi2Component,
    pub model: Names,
    pub messages: Box<Messages>,
    _callbacks: Box<Fmi2CallbackFunctions>,
}

// SAFETY: an instance may be used from any one thread at a time (FMI 2.0).
unsafe impl Send for Fmu {}

impl Fmu {
    /// Instantiate `model` (Co-Simulation) with the collecting logger.
    pub fn new<B>(model: &'static Model<B>, logging_on: bool) -> Fmu {
        Fmu::with_guid(model, &model.guid, logging_on).expect("fmi2Instantiate returned NULL")
    }

    /// Instantiate with an explicit GUID (NULL → None).
    pub fn with_guid<B>(model: &'static Model<B>, guid: &str, logging_on: bool) -> Option<Fmu> {
        Fmu::of_type(model, guid, FMI2_CO_SIMULATION, logging_on)
    }

    /// Instantiate as `fmu_type` (`fmi2ModelExchange` or `fmi2CoSimulation`) with an
    /// explicit GUID (NULL → None).
    pub fn of_type<B>(
        model: &'static Model<B>,
        guid: &str,
        fmu_type: Fmi2Type,
        logging_on: bool,
    ) -> Option<Fmu> {
        let messages: Box<Messages> = Box::default();
        let callbacks = Box::new(Fmi2CallbackFunctions {
            logger: collect_logger(),
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: &*messages as *const Messages as *mut c_void,
        });
        let name = CString::new("inst").unwrap();
        let guid = CString::new(guid).unwrap();
        let c = unsafe {
            fmi2Instantiate(
                name.as_ptr(),
                fmu_type,
                guid.as_ptr(),
                c"file:///tmp".as_ptr(),
                &*callbacks,
                FMI2_FALSE,
                logging_on as i32,
            )
        };
        (!c.is_null()).then_some(Fmu {
            c,
            model: Names::of(model),
            messages,
            _callbacks: callbacks,
        })
    }

    /// The value reference of `name`.
    pub fn vr(&self, name: &str) -> u32 {
        self.model
            .variables
            .iter()
            .find(|v| v.0 == name)
            .unwrap_or_else(|| panic!("no variable {name}"))
            .1
    }

    pub fn set_real(&self, names: &[&str], values: &[f64]) -> Fmi2Status {
        let vr: Vec<u32> = names.iter().map(|n| self.vr(n)).collect();
        unsafe { fmi2SetReal(self.c, vr.as_ptr(), vr.len(), values.as_ptr()) }
    }

    pub fn set_bool(&self, name: &str, value: bool) -> Fmi2Status {
        let vr = self.vr(name);
        unsafe { fmi2SetBoolean(self.c, &vr, 1, &(value as i32)) }
    }

    pub fn set_int(&self, name: &str, value: i32) -> Fmi2Status {
        let vr = self.vr(name);
        unsafe { fmi2SetInteger(self.c, &vr, 1, &value) }
    }

    pub fn get_real_vr(&self, vr: &[u32]) -> (Fmi2Status, Vec<f64>) {
        let mut out = vec![f64::NAN; vr.len()];
        let s = unsafe { fmi2GetReal(self.c, vr.as_ptr(), vr.len(), out.as_mut_ptr()) };
        (s, out)
    }

    pub fn get_real(&self, names: &[&str]) -> Vec<f64> {
        let vr: Vec<u32> = names.iter().map(|n| self.vr(n)).collect();
        let (s, v) = self.get_real_vr(&vr);
        assert_eq!(
            s,
            Fmi2Status::Ok,
            "fmi2GetReal {names:?}: {:?}",
            self.last_message()
        );
        v
    }

    /// Setup (t0 = 0), enter and exit initialization.
    pub fn init(&self) -> Fmi2Status {
        unsafe {
            let s = fmi2SetupExperiment(self.c, FMI2_FALSE, 0.0, 0.0, FMI2_FALSE, 0.0);
            assert_eq!(s, Fmi2Status::Ok);
            let s = fmi2EnterInitializationMode(self.c);
            assert_eq!(s, Fmi2Status::Ok);
            fmi2ExitInitializationMode(self.c)
        }
    }

    pub fn step(&self, t: f64, h: f64) -> Fmi2Status {
        unsafe { fmi2DoStep(self.c, t, h, FMI2_TRUE) }
    }

    pub fn last_message(&self) -> Option<Message> {
        self.messages.lock().unwrap().last().cloned()
    }

    pub fn take_messages(&self) -> Vec<Message> {
        std::mem::take(&mut *self.messages.lock().unwrap())
    }

    /// `fmi2GetFMUstate` (which must succeed).
    pub fn get_state(&self) -> Fmi2FmuState {
        let mut s: Fmi2FmuState = core::ptr::null_mut();
        assert_eq!(unsafe { fmi2GetFMUstate(self.c, &mut s) }, Fmi2Status::Ok);
        s
    }

    /// The bytes of saved state `s` (`fmi2SerializedFMUstateSize`, `fmi2SerializeFMUstate`,
    /// which must succeed).
    pub fn serialize(&self, s: Fmi2FmuState) -> Vec<u8> {
        let mut n = 0usize;
        assert_eq!(
            unsafe { fmi2SerializedFMUstateSize(self.c, s, &mut n) },
            Fmi2Status::Ok
        );
        let mut b = vec![0u8; n];
        assert_eq!(
            unsafe { fmi2SerializeFMUstate(self.c, s, b.as_mut_ptr() as *mut Fmi2Byte, n) },
            Fmi2Status::Ok
        );
        b
    }

    /// `fmi2DeSerializeFMUstate` of `b`: the status and the state.
    pub fn deserialize(&self, b: &[u8]) -> (Fmi2Status, Fmi2FmuState) {
        let mut s: Fmi2FmuState = core::ptr::null_mut();
        let st = unsafe {
            fmi2DeSerializeFMUstate(self.c, b.as_ptr() as *const Fmi2Byte, b.len(), &mut s)
        };
        (st, s)
    }

    pub fn state_names(&self) -> Vec<String> {
        self.model
            .states
            .iter()
            .map(|s| format!("state.{}", s.name))
            .collect()
    }

    pub fn states(&self) -> Vec<f64> {
        let names = self.state_names();
        let refs: Vec<&str> = names.iter().map(String::as_str).collect();
        self.get_real(&refs)
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) }
    }
}
