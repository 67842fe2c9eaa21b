//! The F-16 autopilot (`acsim::autopilot`) as an FMU model: a discrete controller sampled
//! every `sample_time_s`, computed in `fmi2DoStep` (no direct feedthrough).
//!
//! # Semantics (exact)
//!
//! The controller's state `s_k` lives at the sample times `t_k = t0 + k·dt`.
//! `fmi2DoStep(t_k, dt)` samples the inputs `u_k` as set at `t_k` and computes
//! `(y_k, s_{k+1}) = step(s_k, u_k)`; the outputs are `y_k` from `t_{k+1}` until the next
//! step (one sample of computational delay, as in a digital flight computer). Before the
//! first step the outputs are the trim feed-forward. A step of `n·dt` runs `n` samples with
//! the inputs held and outputs the last `y`; a step that is not a whole number of samples is
//! an error.
//!
//! Because no output depends on an input at the same instant, any master that exchanges
//! values at the communication points — Jacobi (fmpy's container FMU) or Gauss-Seidel —
//! computes the same loop, whatever the order of its connections. The core's
//! `acsim::autopilot::closed_loop` flies exactly this loop.
//!
//! # Initialization
//!
//! The feed-forward is the F-16 trimmed wings-level at `trim.vt_fps`, `trim.alt_ft`,
//! `trim.xcg`, `trim.heading_rad` (the same trim the F-16 FMU makes at start). Inputs the
//! master has not set take the trimmed values: the measurements the trimmed state, the
//! commands the trim condition — so an unconnected autopilot holds the trim.

use acsim::autopilot::{
    Autopilot, AutopilotGains, AutopilotInputs, AutopilotOutputs, AutopilotState, TrimFeedForward,
    GAINS,
};
use acsim::f16_model::out;
use acsim::trim::{TrimKind, TrimOptions, TrimTarget};
use acsim::{Aircraft, F16};

use super::table::{autopilot, zero_inputs, AutopilotBinding, AutopilotParam, INPUTS};
use crate::error::FmuError;
use crate::fmi2::logger::Logger;
use crate::model::{FmuModel, Params, Stepped};
use crate::model_description::Model;
use crate::models::trim_failure::trim_failed;
use crate::serialize::{Image, Snapshot, Value};
use crate::variables::Variable;

/// The stored values of the autopilot FMU.
type P<'a> = Params<'a, AutopilotBinding>;

/// What moves the feed-forward trim.
const TRIM_REMEDY: &str = "choose another trim.vt_fps, trim.alt_ft or trim.xcg";

fn outputs_array(o: &AutopilotOutputs) -> [f64; 4] {
    [o.throttle, o.elevator_deg, o.aileron_deg, o.rudder_deg]
}

/// The outputs before the first sample: the trim feed-forward.
pub fn feed_forward_outputs(ff: &TrimFeedForward) -> AutopilotOutputs {
    AutopilotOutputs {
        throttle: ff.throttle,
        elevator_deg: ff.elevator_deg,
        aileron_deg: ff.aileron_deg,
        rudder_deg: ff.rudder_deg,
    }
}

/// The gains the parameters select.
pub fn gains(p: &P) -> AutopilotGains {
    let mut g = AutopilotGains::default();
    for (i, gain) in GAINS.iter().enumerate() {
        (gain.set)(&mut g, p.real(AutopilotParam::Gain(i)));
    }
    g.schedule_qbar = p.bool(AutopilotParam::ScheduleQbar);
    g.anti_windup = p.bool(AutopilotParam::AntiWindup);
    g
}

/// The running controller.
#[derive(Debug, Clone)]
pub struct Controller {
    ap: Autopilot,
    input_vr: [usize; 14],
    state: AutopilotState,
    outputs: AutopilotOutputs,
    t0_s: f64,
    samples: u64,
}

fn input_vrs() -> [usize; 14] {
    let m = autopilot();
    core::array::from_fn(|i| {
        m.variables
            .iter()
            .position(|v| v.binding == AutopilotBinding::Input(i))
            .expect("a variable per autopilot input")
    })
}

fn controller_err(function: &'static str, e: acsim::control::ControlError) -> FmuError {
    FmuError::Controller {
        function,
        source: e,
    }
}

impl Controller {
    /// The autopilot (gains, sample time, feed-forward).
    pub fn autopilot(&self) -> &Autopilot {
        &self.ap
    }

    /// The controller state.
    pub fn state(&self) -> &AutopilotState {
        &self.state
    }

    /// The outputs held since the last sample.
    pub fn outputs(&self) -> &AutopilotOutputs {
        &self.outputs
    }

    fn inputs(&self, p: &P) -> AutopilotInputs {
        let mut u = zero_inputs();
        for (inp, &vr) in INPUTS.iter().zip(&self.input_vr) {
            *(inp.field)(&mut u) = p.real_at(vr);
        }
        u
    }
}

impl FmuModel for Controller {
    type Binding = AutopilotBinding;

    fn model() -> &'static Model<AutopilotBinding> {
        autopilot()
    }

    fn initialize(
        store: &mut [Option<Value>],
        set_by_master: &[bool],
        start_time_s: f64,
    ) -> Result<Self, FmuError> {
        let init = FmuError::Initialization;
        let p = Params::new(Self::model(), store);
        let f16 = F16::new()
            .with_xcg(p.real(AutopilotParam::TrimXcg))
            .map_err(|e| init(e.to_string()))?;
        let target = TrimTarget {
            vt_fps: p.real(AutopilotParam::TrimVt),
            alt_ft: p.real(AutopilotParam::TrimAlt),
            gamma_rad: 0.0,
            psi_rad: p.real(AutopilotParam::TrimHeading),
            kind: TrimKind::WingsLevel,
        };
        let tp = acsim::trim(&f16, &target, &TrimOptions::default())
            .map_err(|e| init(trim_failed("trim for the feed-forward", &e, TRIM_REMEDY)))?;
        let ff = TrimFeedForward::from_trim(&tp);
        let ap = Autopilot::new(p.real(AutopilotParam::SampleTime), gains(&p), ff)
            .map_err(|e| init(e.to_string()))?;
        let an_g = f16
            .derivatives(&tp.state, &tp.controls)
            .map_err(|e| init(e.to_string()))?
            .outputs[out::AN];
        let mut trimmed = AutopilotInputs::from_f16_state(
            &tp.state,
            an_g,
            target.alt_ft,
            target.psi_rad.to_degrees(),
            target.vt_fps,
        );
        let input_vr = input_vrs();
        for (inp, &vr) in INPUTS.iter().zip(&input_vr) {
            if !set_by_master[vr] {
                store[vr] = Some(Value::Real(*(inp.field)(&mut trimmed)));
            }
        }
        Ok(Controller {
            ap,
            input_vr,
            state: AutopilotState::default(),
            outputs: feed_forward_outputs(&ff),
            t0_s: start_time_s,
            samples: 0,
        })
    }

    fn start(&mut self, _p: &P, _log: &Logger) -> Result<String, FmuError> {
        let o = self.outputs;
        Ok(format!(
            "autopilot initialized at t = {} s, sample time {} s; commands = [{}, {}, {}, {}]",
            self.t0_s, self.ap.dt_s, o.throttle, o.elevator_deg, o.aileron_deg, o.rudder_deg
        ))
    }

    fn time_s(&self) -> f64 {
        self.t0_s + self.samples as f64 * self.ap.dt_s
    }

    fn set_inputs(&mut self, _p: &P, _changed: &[u32], _f: &'static str) -> Result<(), FmuError> {
        // Inputs are sampled in the next fmi2DoStep.
        Ok(())
    }

    fn output(&mut self, v: &Variable<AutopilotBinding>, _p: &P) -> Result<f64, FmuError> {
        Ok(match v.binding {
            AutopilotBinding::Output(i) => outputs_array(&self.outputs)[i],
            AutopilotBinding::State(i) => self.state.to_array()[i],
            _ => f64::NAN,
        })
    }

    fn output_derivative(
        &mut self,
        v: &Variable<AutopilotBinding>,
    ) -> Result<Option<f64>, FmuError> {
        // The outputs are piecewise constant between samples.
        Ok(matches!(
            v.binding,
            AutopilotBinding::Output(_) | AutopilotBinding::State(_)
        )
        .then_some(0.0))
    }

    fn step(&mut self, h_s: f64, p: &P, _log: &Logger) -> Result<Stepped, FmuError> {
        const F: &str = "fmi2DoStep";
        let dt = self.ap.dt_s;
        let n = (h_s / dt).round();
        if n < 1.0 || (n * dt - h_s).abs() > 1e-9 * h_s {
            return Err(FmuError::InvalidArgument {
                function: F,
                problem: format!(
                    "communicationStepSize = {h_s} s is not a whole number of controller samples (sample_time_s = {dt} s)"
                ),
            });
        }
        let u = self.inputs(p);
        let (mut y, mut s) = (self.outputs, self.state);
        for _ in 0..n as u64 {
            (y, s) = self.ap.step(&s, &u).map_err(|e| controller_err(F, e))?;
        }
        self.state = s;
        self.outputs = y;
        self.samples += n as u64;
        Ok(Stepped::Running)
    }

    fn save(&self) -> Image {
        let ff = self.ap.trim;
        Image {
            trim: vec![
                ff.throttle,
                ff.elevator_deg,
                ff.aileron_deg,
                ff.rudder_deg,
                ff.alpha_rad,
            ],
            sim: Snapshot {
                state: self.state.to_array().to_vec(),
                controls: outputs_array(&self.outputs).to_vec(),
                t0_s: self.t0_s,
                base_t_s: self.t0_s,
                base_steps: self.samples,
                last_dt_s: self.ap.dt_s,
                ..Snapshot::default()
            },
        }
    }

    fn restore(p: &P, image: &Image) -> Result<Self, String> {
        let ff: [f64; 5] = image
            .trim
            .as_slice()
            .try_into()
            .map_err(|_| format!("feed-forward has {} values, not 5", image.trim.len()))?;
        let st: [f64; AutopilotState::LEN] =
            image.sim.state.as_slice().try_into().map_err(|_| {
                format!(
                    "controller state has {} values, not {}",
                    image.sim.state.len(),
                    AutopilotState::LEN
                )
            })?;
        let y: [f64; 4] = image.sim.controls.as_slice().try_into().map_err(|_| {
            format!(
                "controller outputs have {} values, not 4",
                image.sim.controls.len()
            )
        })?;
        if let Some(x) = ff.iter().chain(&st).chain(&y).find(|x| !x.is_finite()) {
            return Err(format!("non-finite value {x} in the controller state"));
        }
        let ap = Autopilot::new(
            p.real(AutopilotParam::SampleTime),
            gains(p),
            TrimFeedForward {
                throttle: ff[0],
                elevator_deg: ff[1],
                aileron_deg: ff[2],
                rudder_deg: ff[3],
                alpha_rad: ff[4],
            },
        )
        .map_err(|e| e.to_string())?;
        Ok(Controller {
            ap,
            input_vr: input_vrs(),
            state: AutopilotState::from_array(st),
            outputs: AutopilotOutputs {
                throttle: y[0],
                elevator_deg: y[1],
                aileron_deg: y[2],
                rudder_deg: y[3],
            },
            t0_s: image.sim.t0_s,
            samples: image.sim.base_steps,
        })
    }

    fn event_name(_name: &str) -> Option<&'static str> {
        None
    }
}
