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
};
use acsim::f16_model::out;
use acsim::trim::{TrimKind, TrimOptions, TrimTarget};
use acsim::{Aircraft, F16};

use crate::error::FmuError;
use crate::logger::Logger;
use crate::model::{FmuModel, Params, Stepped};
use crate::model_description::{self, Model};
use crate::serialize::{Image, Value};
use crate::variables::{Binding, Param, Variable};

/// One real gain: its name (the `AutopilotGains` field), unit and description.
#[derive(Debug, Clone, Copy)]
pub struct GainInfo {
    /// Field name.
    pub name: &'static str,
    /// Unit (a key of `variables::UNITS`; `None` for ratios).
    pub unit: Option<&'static str>,
    /// Description.
    pub description: &'static str,
}

const fn gain(
    name: &'static str,
    unit: Option<&'static str>,
    description: &'static str,
) -> GainInfo {
    GainInfo {
        name,
        unit,
        description,
    }
}

/// The real fields of `AutopilotGains`, each an FMU parameter `gain.<name>`.
pub const GAINS: [GainInfo; 18] = [
    gain(
        "k_alpha",
        None,
        "elevator per alpha deviation from trim, deg/deg",
    ),
    gain(
        "kp_q_s",
        Some("s"),
        "elevator per pitch-rate error, deg per deg/s",
    ),
    gain(
        "ki_q",
        None,
        "elevator per integrated pitch-rate error, deg per deg",
    ),
    gain(
        "k_gamma_ps",
        Some("1/s"),
        "pitch-rate command per flight-path error",
    ),
    gain(
        "dn_max_g",
        Some("g"),
        "limit on the incremental load factor the pitch-rate command may ask for",
    ),
    gain(
        "kp_alt_ps",
        Some("1/s"),
        "climb-rate command per altitude error",
    ),
    gain(
        "ki_alt_ps2",
        Some("1/s^2"),
        "climb-rate command per integrated altitude error",
    ),
    gain("hdot_max_fps", Some("ft/s"), "climb-rate command limit"),
    gain(
        "k_heading_ps",
        Some("1/s"),
        "turn rate commanded per heading error",
    ),
    gain("bank_max_deg", Some("deg"), "bank-command limit"),
    gain("k_phi", None, "aileron per bank-angle error, deg/deg"),
    gain("k_p_s", Some("s"), "aileron per roll rate, deg per deg/s"),
    gain(
        "k_r_s",
        Some("s"),
        "rudder per washed-out yaw rate, deg per deg/s",
    ),
    gain(
        "washout_tau_s",
        Some("s"),
        "yaw-damper washout time constant",
    ),
    gain("k_beta", None, "rudder per sideslip, deg/deg"),
    gain("kp_vt_per_fps", Some("s/ft"), "throttle per airspeed error"),
    gain(
        "ki_vt_per_ft",
        Some("1/ft"),
        "throttle per integrated airspeed error",
    ),
    gain(
        "qbar_ref_psf",
        Some("lbf/ft^2"),
        "dynamic pressure at which the gains were designed",
    ),
];

/// The field of `g` that gain `i` names.
pub fn gain_mut(g: &mut AutopilotGains, i: usize) -> &mut f64 {
    let fields: [&mut f64; 18] = [
        &mut g.k_alpha,
        &mut g.kp_q_s,
        &mut g.ki_q,
        &mut g.k_gamma_ps,
        &mut g.dn_max_g,
        &mut g.kp_alt_ps,
        &mut g.ki_alt_ps2,
        &mut g.hdot_max_fps,
        &mut g.k_heading_ps,
        &mut g.bank_max_deg,
        &mut g.k_phi,
        &mut g.k_p_s,
        &mut g.k_r_s,
        &mut g.washout_tau_s,
        &mut g.k_beta,
        &mut g.kp_vt_per_fps,
        &mut g.ki_vt_per_ft,
        &mut g.qbar_ref_psf,
    ];
    fields.into_iter().nth(i).expect("gain index below 18")
}

/// The default value of gain `i`.
pub fn default_gain(i: usize) -> f64 {
    *gain_mut(&mut AutopilotGains::default(), i)
}

/// One input: its FMU name, unit and description.
#[derive(Debug, Clone, Copy)]
pub struct InputInfo {
    /// FMU variable name. The measurements are `measured.<x>` where the F-16 FMU outputs
    /// `state.<x>` (or `output.an_g`): connect `state.vt_fps → measured.vt_fps`, ….
    pub name: &'static str,
    /// Unit.
    pub unit: Option<&'static str>,
    /// Description.
    pub description: &'static str,
}

const fn input(
    name: &'static str,
    unit: Option<&'static str>,
    description: &'static str,
) -> InputInfo {
    InputInfo {
        name,
        unit,
        description,
    }
}

/// Index of the first command among [`INPUTS`].
pub const FIRST_COMMAND: usize = 11;

/// The inputs, in `AutopilotInputs` field order: 11 measurements, then 3 commands.
pub const INPUTS: [InputInfo; 14] = [
    input(
        "measured.vt_fps",
        Some("ft/s"),
        "true airspeed (F-16 FMU: state.vt_fps)",
    ),
    input(
        "measured.alpha_rad",
        Some("rad"),
        "angle of attack (state.alpha_rad)",
    ),
    input(
        "measured.beta_rad",
        Some("rad"),
        "sideslip (state.beta_rad)",
    ),
    input(
        "measured.phi_rad",
        Some("rad"),
        "roll angle (state.phi_rad)",
    ),
    input(
        "measured.theta_rad",
        Some("rad"),
        "pitch angle (state.theta_rad)",
    ),
    input("measured.psi_rad", Some("rad"), "heading (state.psi_rad)"),
    input("measured.p_rps", Some("rad/s"), "roll rate (state.p_rps)"),
    input("measured.q_rps", Some("rad/s"), "pitch rate (state.q_rps)"),
    input("measured.r_rps", Some("rad/s"), "yaw rate (state.r_rps)"),
    input("measured.alt_ft", Some("ft"), "altitude (state.alt_ft)"),
    input(
        "measured.an_g",
        Some("g"),
        "normal load factor, monitored only (output.an_g)",
    ),
    input("alt_cmd_ft", Some("ft"), "commanded altitude"),
    input(
        "heading_cmd_deg",
        Some("deg"),
        "commanded heading (any value: the error is wrapped to +-180 deg)",
    ),
    input("vt_cmd_fps", Some("ft/s"), "commanded true airspeed"),
];

/// The outputs, in `AutopilotOutputs` field order; named after the F-16 FMU's inputs
/// (`command.throttle → input.throttle`, …).
pub const OUTPUTS: [InputInfo; 4] = [
    input(
        "command.throttle",
        None,
        "throttle command, 0..1 (F-16 FMU: input.throttle)",
    ),
    input(
        "command.elevator_deg",
        Some("deg"),
        "elevator command, +-25 deg (input.elevator_deg)",
    ),
    input(
        "command.aileron_deg",
        Some("deg"),
        "aileron command, +-21.5 deg (input.aileron_deg)",
    ),
    input(
        "command.rudder_deg",
        Some("deg"),
        "rudder command, +-30 deg (input.rudder_deg)",
    ),
];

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
pub fn gains(p: &Params) -> AutopilotGains {
    let mut g = AutopilotGains::default();
    for i in 0..GAINS.len() {
        *gain_mut(&mut g, i) = p.real(Param::Gain(i));
    }
    g.schedule_qbar = p.bool(Param::ScheduleQbar);
    g.anti_windup = p.bool(Param::AntiWindup);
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
    let m = model_description::autopilot();
    core::array::from_fn(|i| {
        m.variables
            .iter()
            .position(|v| v.binding == Binding::ApInput(i))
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

    fn inputs(&self, p: &Params) -> AutopilotInputs {
        let u: [f64; 14] = core::array::from_fn(|i| p.real_at(self.input_vr[i]));
        AutopilotInputs {
            vt_fps: u[0],
            alpha_rad: u[1],
            beta_rad: u[2],
            phi_rad: u[3],
            theta_rad: u[4],
            psi_rad: u[5],
            p_rps: u[6],
            q_rps: u[7],
            r_rps: u[8],
            alt_ft: u[9],
            an_g: u[10],
            alt_cmd_ft: u[11],
            heading_cmd_deg: u[12],
            vt_cmd_fps: u[13],
        }
    }
}

impl FmuModel for Controller {
    fn model() -> &'static Model {
        model_description::autopilot()
    }

    fn initialize(
        store: &mut [Option<Value>],
        set_by_master: &[bool],
        start_time_s: f64,
    ) -> Result<Self, FmuError> {
        let init = FmuError::Initialization;
        let p = Params::new(Self::model(), store);
        let f16 = F16::new()
            .with_xcg(p.real(Param::TrimXcg))
            .map_err(|e| init(e.to_string()))?;
        let target = TrimTarget {
            vt_fps: p.real(Param::TrimVt),
            alt_ft: p.real(Param::TrimAlt),
            gamma_rad: 0.0,
            psi_rad: p.real(Param::TrimHeading),
            kind: TrimKind::WingsLevel,
        };
        let tp = acsim::trim(&f16, &target, &TrimOptions::default())
            .map_err(|e| init(format!("trim for the feed-forward failed: {e}")))?;
        let ff = TrimFeedForward::from_trim(&tp);
        let ap = Autopilot::new(p.real(Param::SampleTime), gains(&p), ff)
            .map_err(|e| init(e.to_string()))?;
        let an_g = f16
            .derivatives(&tp.state, &tp.controls)
            .map_err(|e| init(e.to_string()))?
            .outputs[out::AN];
        let trimmed = AutopilotInputs::from_f16_state(
            &tp.state,
            an_g,
            target.alt_ft,
            target.psi_rad.to_degrees(),
            target.vt_fps,
        );
        let t = trimmed;
        let held = [
            t.vt_fps,
            t.alpha_rad,
            t.beta_rad,
            t.phi_rad,
            t.theta_rad,
            t.psi_rad,
            t.p_rps,
            t.q_rps,
            t.r_rps,
            t.alt_ft,
            t.an_g,
            t.alt_cmd_ft,
            t.heading_cmd_deg,
            t.vt_cmd_fps,
        ];
        let input_vr = input_vrs();
        for (i, &vr) in input_vr.iter().enumerate() {
            if !set_by_master[vr] {
                store[vr] = Some(Value::Real(held[i]));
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

    fn start(&mut self, _p: &Params, _log: &Logger) -> Result<String, FmuError> {
        let o = self.outputs;
        Ok(format!(
            "autopilot initialized at t = {} s, sample time {} s; commands = [{}, {}, {}, {}]",
            self.t0_s, self.ap.dt_s, o.throttle, o.elevator_deg, o.aileron_deg, o.rudder_deg
        ))
    }

    fn time_s(&self) -> f64 {
        self.t0_s + self.samples as f64 * self.ap.dt_s
    }

    fn set_inputs(
        &mut self,
        _p: &Params,
        _changed: &[u32],
        _f: &'static str,
    ) -> Result<(), FmuError> {
        // Inputs are sampled in the next fmi2DoStep.
        Ok(())
    }

    fn output(&mut self, v: &Variable, _p: &Params) -> Result<f64, FmuError> {
        Ok(match v.binding {
            Binding::ApOutput(i) => outputs_array(&self.outputs)[i],
            Binding::ApState(i) => self.state.to_array()[i],
            _ => f64::NAN,
        })
    }

    fn output_derivative(&mut self, v: &Variable) -> Result<Option<f64>, FmuError> {
        // The outputs are piecewise constant between samples.
        Ok(matches!(v.binding, Binding::ApOutput(_) | Binding::ApState(_)).then_some(0.0))
    }

    fn step(&mut self, h_s: f64, p: &Params, _log: &Logger) -> Result<Stepped, FmuError> {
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
            state: self.state.to_array().to_vec(),
            controls: outputs_array(&self.outputs).to_vec(),
            t0_s: self.t0_s,
            base_t_s: self.t0_s,
            base_steps: self.samples,
            last_dt_s: self.ap.dt_s,
            ..Image::default()
        }
    }

    fn restore(p: &Params, image: &Image) -> Result<Self, String> {
        let ff: [f64; 5] = image
            .trim
            .as_slice()
            .try_into()
            .map_err(|_| format!("feed-forward has {} values, not 5", image.trim.len()))?;
        let st: [f64; AutopilotState::LEN] = image.state.as_slice().try_into().map_err(|_| {
            format!(
                "controller state has {} values, not {}",
                image.state.len(),
                AutopilotState::LEN
            )
        })?;
        let y: [f64; 4] = image.controls.as_slice().try_into().map_err(|_| {
            format!(
                "controller outputs have {} values, not 4",
                image.controls.len()
            )
        })?;
        if let Some(x) = ff.iter().chain(&st).chain(&y).find(|x| !x.is_finite()) {
            return Err(format!("non-finite value {x} in the controller state"));
        }
        let ap = Autopilot::new(
            p.real(Param::SampleTime),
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
            t0_s: image.t0_s,
            samples: image.base_steps,
        })
    }

    fn event_name(_name: &str) -> Option<&'static str> {
        None
    }
}
