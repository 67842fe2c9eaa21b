//! The autopilot FMU's variable table: the measurement and command inputs, the parameters
//! (sample time, the real gains of `AutopilotGains`, the feed-forward trim condition), the
//! throttle and surface commands and the controller's states, and what each is bound to.

use std::sync::OnceLock;

use acsim::autopilot::AutopilotGains;

use crate::model_description::{Identity, Model};
use crate::variables::{Row, Start, Table, VarType, Variability, Variable};

/// One real gain: its name (the `AutopilotGains` field), unit and description.
#[derive(Debug, Clone, Copy)]
pub struct GainInfo {
    /// Field name.
    pub name: &'static str,
    /// Unit (a key of `units::UNITS`; `None` for ratios).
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

/// The autopilot FMU's parameters.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AutopilotParam {
    /// Controller sample time, s.
    SampleTime,
    /// Real gain `i` of [`GAINS`].
    Gain(usize),
    /// Schedule the surface gains with dynamic pressure.
    ScheduleQbar,
    /// Back-calculation anti-windup.
    AntiWindup,
    /// Trim (feed-forward) condition: true airspeed, ft/s.
    TrimVt,
    /// Trim condition: altitude, ft.
    TrimAlt,
    /// Trim condition: c.g., fraction of c̄.
    TrimXcg,
    /// Trim condition: heading, rad.
    TrimHeading,
}

/// What an autopilot FMU's variable reads or writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AutopilotBinding {
    /// A parameter.
    Param(AutopilotParam),
    /// Input `i` of [`INPUTS`] (measurements, then commands).
    Input(usize),
    /// Output `i` of [`OUTPUTS`] (throttle and surface commands).
    Output(usize),
    /// Controller state `i` (`AutopilotState::NAMES` order).
    State(usize),
}

impl From<AutopilotParam> for AutopilotBinding {
    fn from(p: AutopilotParam) -> AutopilotBinding {
        AutopilotBinding::Param(p)
    }
}

/// The row of parameter `p`.
fn param_row(p: AutopilotParam) -> Row {
    use AutopilotParam::*;
    let r = VarType::Real;
    #[rustfmt::skip]
    let row = match p {
        SampleTime => Row::parameter("sample_time_s", r, "controller sample time; fmi2DoStep must advance a whole number of samples").unit(Some("s")).range(Some(0.0), None).positive(),
        Gain(i) => {
            let g = &GAINS[i];
            Row::parameter(format!("gain.{}", g.name), r, g.description).unit(g.unit)
        }
        ScheduleQbar => Row::parameter("gain.schedule_qbar", VarType::Boolean, "scale the surface-loop gains by qbar_ref_psf / qbar (clamped to 0.4..2.5)"),
        AntiWindup => Row::parameter("gain.anti_windup", VarType::Boolean, "back-calculation anti-windup on the integrators"),
        TrimVt => Row::parameter("trim.vt_fps", r, "feed-forward: the F-16 is trimmed wings-level at this airspeed during initialization; its controls and alpha are the feed-forward").unit(Some("ft/s")).range(Some(0.0), None),
        TrimAlt => Row::parameter("trim.alt_ft", r, "feed-forward trim altitude").unit(Some("ft")),
        TrimXcg => Row::parameter("trim.xcg", r, "feed-forward trim c.g. position, fraction of the mean aerodynamic chord").range(Some(0.0), Some(1.0)),
        TrimHeading => Row::parameter("trim.heading_rad", r, "feed-forward trim heading (the trim does not depend on it; it sets the default heading command)").unit(Some("rad")),
    };
    row
}

/// The autopilot's table: the measurement and command inputs, the parameters (sample time,
/// gains, feed-forward trim condition), the throttle and surface commands and the
/// controller's states.
pub fn autopilot_table() -> Vec<Variable<AutopilotBinding>> {
    use AutopilotBinding as B;
    use AutopilotParam as P;
    let mut t = Table::default();
    let starts = [
        600.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 10_000.0, 1.0, 10_000.0, 0.0, 600.0,
    ];
    for (i, inp) in INPUTS.iter().enumerate() {
        let unset = if i < FIRST_COMMAND {
            "the trimmed F-16's value"
        } else {
            "the trim condition (hold it)"
        };
        let description = format!(
            "{}; sampled at the communication points. Not set by the master: {unset}",
            inp.description
        );
        let row = Row::input(inp.name, description).unit(inp.unit);
        t.push(row.start(Start::Real(starts[i])), B::Input(i));
    }
    let mut params: Vec<(AutopilotParam, Start)> = vec![
        (P::SampleTime, Start::Real(0.02)),
        (P::TrimVt, Start::Real(600.0)),
        (P::TrimAlt, Start::Real(10_000.0)),
        (P::TrimXcg, Start::Real(0.3)),
        (P::TrimHeading, Start::Real(0.0)),
    ];
    params.extend((0..GAINS.len()).map(|i| (P::Gain(i), Start::Real(default_gain(i)))));
    params.push((P::ScheduleQbar, Start::Boolean(true)));
    params.push((P::AntiWindup, Start::Boolean(true)));
    for (p, start) in params {
        t.push(param_row(p).start(start), B::Param(p));
    }
    for (i, o) in OUTPUTS.iter().enumerate() {
        let description = format!(
            "{}: computed in fmi2DoStep(t_k) from the inputs at t_k and output from t_k+1 \
             (one sample of delay, no direct feedthrough); before the first step the trim \
             feed-forward",
            o.description
        );
        let row = Row::output(o.name, Variability::Discrete, description);
        t.push(row.unit(o.unit), B::Output(i));
    }
    let units = [Some("ft/s"), Some("deg"), None, Some("deg/s")];
    for (i, name) in acsim::autopilot::AutopilotState::NAMES.iter().enumerate() {
        let description = "controller state at the current sample (integrators, washout)";
        let row = Row::output(
            format!("controller.{name}"),
            Variability::Discrete,
            description,
        );
        t.push(row.unit(units[i]), B::State(i));
    }
    t.0
}

const AUTOPILOT_ABOUT: &str = "A discrete controller sampled every <code>sample_time_s</code>. \
    fmi2DoStep(t_k, dt) samples the inputs as set at t_k and computes the commands, which are \
    output from t_k+1 (one sample of computational delay, no direct feedthrough; before the \
    first step the outputs are the trim feed-forward); a step of n samples holds the inputs. The feed-forward is the F-16 trimmed wings-level at <code>trim.*</code>; inputs the \
    master has not set take the trimmed values (measurements) and the trim condition (commands).";

/// The F-16 autopilot model.
pub fn autopilot() -> &'static Model<AutopilotBinding> {
    static M: OnceLock<Model<AutopilotBinding>> = OnceLock::new();
    M.get_or_init(|| {
        let id = Identity {
            identifier: "Autopilot",
            description: "Stevens & Lewis-style F-16 autopilot (acsim::autopilot): pitch-rate CAS with altitude hold, \
             heading/bank hold with yaw damper, auto-throttle; discrete, sampled every sample_time_s in \
             fmi2DoStep, its throttle and surface commands output one sample later",
            about: AUTOPILOT_ABOUT,
        };
        Model::new(id, autopilot_table(), (&[], &[]), 0.02)
    })
}
