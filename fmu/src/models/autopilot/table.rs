//! The autopilot FMU's variable table: the measurement and command inputs, the parameters
//! (sample time, the real gains of `AutopilotGains`, the feed-forward trim condition), the
//! throttle and surface commands and the controller's states, and what each is bound to.

use std::sync::OnceLock;

use acsim::autopilot::{AutopilotInputs, GainInfo, GAINS};
use acsim::defaults;

use crate::model_description::{Identity, Model};
use crate::variables::{bound_params, Row, Start, Table, VarType, Variability, Variable};

/// The FMU unit of gain `g` (a key of `units::UNITS`): the core's unit, written in the
/// units the XML declares; `None` for a ratio of like units (deg/deg).
pub fn gain_unit(g: &GainInfo) -> Option<&'static str> {
    match g.unit {
        "deg/deg" => None,
        "deg/(deg/s)" => Some("s"),
        "1/(ft/s)" => Some("s/ft"),
        u => Some(u),
    }
}

/// The description of gain `g`'s parameter: the core's, with the core's unit where the
/// declared unit does not show it.
fn gain_description(g: &GainInfo) -> String {
    if gain_unit(g) == Some(g.unit) {
        g.description.to_string()
    } else {
        format!("{}, {}", g.description, g.unit)
    }
}

/// One input: its FMU name, unit, start value, description and the `AutopilotInputs` field.
#[derive(Debug, Clone, Copy)]
pub struct InputInfo {
    /// FMU variable name. The measurements are `measured.<x>` where the F-16 FMU outputs
    /// `state.<x>` (or `output.an_g`): connect `state.vt_fps → measured.vt_fps`, ….
    pub name: &'static str,
    /// Unit.
    pub unit: Option<&'static str>,
    /// The start value (the trim the defaults of `trim.*` give, roughly).
    pub start: f64,
    /// Description.
    pub description: &'static str,
    /// The field of `AutopilotInputs` it sets.
    pub field: fn(&mut AutopilotInputs) -> &mut f64,
}

/// Index of the first command among [`INPUTS`].
pub const FIRST_COMMAND: usize = 11;

/// The inputs: 11 measurements, then 3 commands.
#[rustfmt::skip]
pub const INPUTS: [InputInfo; 14] = [
    InputInfo { name: "measured.vt_fps", unit: Some("ft/s"), start: 600.0, description: "true airspeed (F-16 FMU: state.vt_fps)", field: |u| &mut u.vt_fps },
    InputInfo { name: "measured.alpha_rad", unit: Some("rad"), start: 0.0, description: "angle of attack (state.alpha_rad)", field: |u| &mut u.alpha_rad },
    InputInfo { name: "measured.beta_rad", unit: Some("rad"), start: 0.0, description: "sideslip (state.beta_rad)", field: |u| &mut u.beta_rad },
    InputInfo { name: "measured.phi_rad", unit: Some("rad"), start: 0.0, description: "roll angle (state.phi_rad)", field: |u| &mut u.phi_rad },
    InputInfo { name: "measured.theta_rad", unit: Some("rad"), start: 0.0, description: "pitch angle (state.theta_rad)", field: |u| &mut u.theta_rad },
    InputInfo { name: "measured.psi_rad", unit: Some("rad"), start: 0.0, description: "heading (state.psi_rad)", field: |u| &mut u.psi_rad },
    InputInfo { name: "measured.p_rps", unit: Some("rad/s"), start: 0.0, description: "roll rate (state.p_rps)", field: |u| &mut u.p_rps },
    InputInfo { name: "measured.q_rps", unit: Some("rad/s"), start: 0.0, description: "pitch rate (state.q_rps)", field: |u| &mut u.q_rps },
    InputInfo { name: "measured.r_rps", unit: Some("rad/s"), start: 0.0, description: "yaw rate (state.r_rps)", field: |u| &mut u.r_rps },
    InputInfo { name: "measured.alt_ft", unit: Some("ft"), start: defaults::TRIM_ALT_FT, description: "altitude (state.alt_ft)", field: |u| &mut u.alt_ft },
    InputInfo { name: "measured.an_g", unit: Some("g"), start: 1.0, description: "normal load factor, monitored only (output.an_g)", field: |u| &mut u.an_g },
    InputInfo { name: "alt_cmd_ft", unit: Some("ft"), start: defaults::TRIM_ALT_FT, description: "commanded altitude", field: |u| &mut u.alt_cmd_ft },
    InputInfo { name: "heading_cmd_deg", unit: Some("deg"), start: 0.0, description: "commanded heading (any value: the error is wrapped to +-180 deg)", field: |u| &mut u.heading_cmd_deg },
    InputInfo { name: "vt_cmd_fps", unit: Some("ft/s"), start: 600.0, description: "commanded true airspeed", field: |u| &mut u.vt_cmd_fps },
];

/// Inputs with every field 0: the template the stored inputs overwrite field by field.
pub fn zero_inputs() -> AutopilotInputs {
    AutopilotInputs::from_f16_state(&[0.0; 13], 0.0, 0.0, 0.0, 0.0)
}

/// One output: its FMU name, unit and description.
#[derive(Debug, Clone, Copy)]
pub struct OutputInfo {
    /// FMU variable name.
    pub name: &'static str,
    /// Unit.
    pub unit: Option<&'static str>,
    /// Description.
    pub description: &'static str,
}

/// The outputs, in `AutopilotOutputs` field order; named after the F-16 FMU's inputs
/// (`command.throttle → input.throttle`, …).
#[rustfmt::skip]
pub const OUTPUTS: [OutputInfo; 4] = [
    OutputInfo { name: "command.throttle", unit: None, description: "throttle command, 0..1 (F-16 FMU: input.throttle)" },
    OutputInfo { name: "command.elevator_deg", unit: Some("deg"), description: "elevator command, +-25 deg (input.elevator_deg)" },
    OutputInfo { name: "command.aileron_deg", unit: Some("deg"), description: "aileron command, +-21.5 deg (input.aileron_deg)" },
    OutputInfo { name: "command.rudder_deg", unit: Some("deg"), description: "rudder command, +-30 deg (input.rudder_deg)" },
];

/// The autopilot FMU's parameters.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AutopilotParam {
    /// Controller sample time, s.
    SampleTime,
    /// Real gain `i` of the core's `GAINS`.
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

bound_params!(AutopilotParam => AutopilotBinding);

/// The row of parameter `p`.
fn param_row(p: AutopilotParam) -> Row {
    use AutopilotParam::*;
    let r = VarType::Real;
    #[rustfmt::skip]
    return match p {
        SampleTime => Row::parameter("sample_time_s", r, "controller sample time; fmi2DoStep must advance a whole number of samples").unit(Some("s")).range(Some(0.0), None).positive(),
        Gain(i) => {
            let g = &GAINS[i];
            Row::parameter(format!("gain.{}", g.name), r, gain_description(g)).unit(gain_unit(g))
        }
        ScheduleQbar => Row::parameter("gain.schedule_qbar", VarType::Boolean, "scale the surface-loop gains by qbar_ref_psf / qbar (clamped to 0.4..2.5)"),
        AntiWindup => Row::parameter("gain.anti_windup", VarType::Boolean, "back-calculation anti-windup on the integrators"),
        TrimVt => Row::parameter("trim.vt_fps", r, "feed-forward: the F-16 is trimmed wings-level at this airspeed during initialization; its controls and alpha are the feed-forward").unit(Some("ft/s")).range(Some(0.0), None),
        TrimAlt => Row::parameter("trim.alt_ft", r, "feed-forward trim altitude").unit(Some("ft")),
        TrimXcg => Row::parameter("trim.xcg", r, "feed-forward trim c.g. position, fraction of the mean aerodynamic chord").range(Some(0.0), Some(1.0)),
        TrimHeading => Row::parameter("trim.heading_rad", r, "feed-forward trim heading (the trim does not depend on it; it sets the default heading command)").unit(Some("rad")),
    };
}

/// The autopilot's table: the measurement and command inputs, the parameters (sample time,
/// gains, feed-forward trim condition), the throttle and surface commands and the
/// controller's states.
pub fn autopilot_table() -> Vec<Variable<AutopilotBinding>> {
    use AutopilotBinding as B;
    use AutopilotParam as P;
    let mut t = Table::default();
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
        t.push(row.start(Start::Real(inp.start)), B::Input(i));
    }
    let mut params: Vec<(AutopilotParam, Start)> = vec![
        (P::SampleTime, Start::Real(0.02)),
        (P::TrimVt, Start::Real(600.0)),
        (P::TrimAlt, Start::Real(defaults::TRIM_ALT_FT)),
        (P::TrimXcg, Start::Real(defaults::STABLE_XCG)),
        (P::TrimHeading, Start::Real(0.0)),
    ];
    params.extend((0..GAINS.len()).map(|i| (P::Gain(i), Start::Real(GAINS[i].default))));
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
            model_exchange: false,
        };
        Model::new(id, autopilot_table(), (&[], &[]), 0.02)
    })
}
