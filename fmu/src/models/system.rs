//! The system model `F16Autopilot`: `F16.fmu` (with actuators) flown by `Autopilot.fmu`.
//! The connections, the core closed-loop reference with the FMUs' parameter handling, the
//! command-schedule CSV and the trajectory CSV the Python test compares fmpy's container
//! run with (`fmu/system.py` builds the container from the same connections).

use std::fmt::Write as _;

use acsim::autopilot::closed_loop::{ClosedLoop, CommandSchedule, Sample};
use acsim::autopilot::{Autopilot, AutopilotGains, TrimFeedForward};
use acsim::trim::{trim, TrimKind, TrimOptions, TrimTarget};
use acsim::{InertiaForm, SimConfig, F16};

/// `(source, destination)`: F-16 outputs → autopilot inputs, then autopilot outputs →
/// F-16 inputs. No autopilot output feeds through, so the order does not matter.
pub const CONNECTIONS: [(&str, &str); 15] = [
    ("state.vt_fps", "measured.vt_fps"),
    ("state.alpha_rad", "measured.alpha_rad"),
    ("state.beta_rad", "measured.beta_rad"),
    ("state.phi_rad", "measured.phi_rad"),
    ("state.theta_rad", "measured.theta_rad"),
    ("state.psi_rad", "measured.psi_rad"),
    ("state.p_rps", "measured.p_rps"),
    ("state.q_rps", "measured.q_rps"),
    ("state.r_rps", "measured.r_rps"),
    ("state.alt_ft", "measured.alt_ft"),
    ("output.an_g", "measured.an_g"),
    ("command.throttle", "input.throttle"),
    ("command.elevator_deg", "input.elevator_deg"),
    ("command.aileron_deg", "input.aileron_deg"),
    ("command.rudder_deg", "input.rudder_deg"),
];

/// The system's parameters (the F-16 FMU's `aircraft.xcg`, `initial.*` and the autopilot
/// FMU's `trim.*` set to the same values; everything else at the FMUs' defaults).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SystemParams {
    /// c.g., fraction of c̄.
    pub xcg: f64,
    /// Initial (trimmed) airspeed, ft/s.
    pub vt_fps: f64,
    /// Initial altitude, ft.
    pub alt_ft: f64,
    /// Initial heading, rad.
    pub heading_rad: f64,
    /// Autopilot sample time = the master's communication step, s.
    pub dt_s: f64,
    /// Servo actuators on.
    pub actuators: bool,
}

impl Default for SystemParams {
    fn default() -> Self {
        SystemParams {
            xcg: acsim::defaults::STABLE_XCG,
            vt_fps: 600.0,
            alt_ft: acsim::defaults::TRIM_ALT_FT,
            heading_rad: 0.0,
            dt_s: 0.02,
            actuators: true,
        }
    }
}

/// The core closed loop the composition must reproduce: the F-16 FMU's aircraft and trim
/// (as `initialize` builds them), the autopilot FMU's feed-forward trim and gains.
pub fn reference_loop(p: &SystemParams) -> Result<ClosedLoop, String> {
    let e = |e: &dyn std::fmt::Display| e.to_string();
    let aircraft = F16::new()
        .with_xcg(p.xcg)
        .map_err(|x| e(&x))?
        .with_inertia(InertiaForm::PublishedRounded)
        .with_wind_ned_fps([0.0; 3])
        .map_err(|x| e(&x))?;
    let target = TrimTarget {
        vt_fps: p.vt_fps,
        alt_ft: p.alt_ft,
        gamma_rad: 0.0,
        psi_rad: p.heading_rad,
        kind: TrimKind::WingsLevel,
    };
    let tp = trim(&aircraft, &target, &TrimOptions::default()).map_err(|x| e(&x))?;
    let ff_aircraft = F16::new().with_xcg(p.xcg).map_err(|x| e(&x))?;
    let ff = trim(&ff_aircraft, &target, &TrimOptions::default()).map_err(|x| e(&x))?;
    let autopilot = Autopilot::new(
        p.dt_s,
        AutopilotGains::default(),
        TrimFeedForward::from_trim(&ff),
    )
    .map_err(|x| e(&x))?;
    Ok(ClosedLoop {
        aircraft,
        initial_state: tp.state,
        autopilot,
        config: SimConfig::default(),
        actuators: p.actuators,
    })
}

/// Parse a command schedule ([`CommandSchedule::parse_csv`], the core's format).
pub fn parse_commands(text: &str) -> Result<CommandSchedule, String> {
    CommandSchedule::parse_csv(text).map_err(|e| e.to_string())
}

/// The columns of [`trajectory_csv`], named as the container FMU's outputs.
pub fn trajectory_columns() -> Vec<String> {
    let mut c = vec!["time".to_string()];
    c.extend(
        acsim::f16_model::STATE_INFO
            .iter()
            .map(|v| format!("f16.state.{}", v.name)),
    );
    for v in acsim::f16_model::CONTROL_INFO {
        c.push(format!("f16.surface.{}", v.name));
    }
    for v in acsim::f16_model::CONTROL_INFO {
        c.push(format!("autopilot.command.{}", v.name));
    }
    c.push("f16.output.an_g".into());
    for n in ["alt_cmd_ft", "heading_cmd_deg", "vt_cmd_fps"] {
        c.push(format!("autopilot.{n}"));
    }
    c
}

/// The trajectory as CSV (full precision; the columns of `Sample::row`). `autopilot.command.*` at `t_k` is what the
/// autopilot FMU outputs then: the commands the aircraft flies over `[t_k, t_k+1)`.
pub fn trajectory_csv(run: &[Sample]) -> String {
    let mut s = trajectory_columns().join(",");
    s.push('\n');
    for smp in run {
        let cells: Vec<String> = smp.row().iter().map(|x| format!("{x:e}")).collect();
        let _ = writeln!(s, "{}", cells.join(","));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn schedule_parses_and_bad_ones_are_errors() {
        let s = parse_commands(
            "t_s,alt_cmd_ft,heading_cmd_deg,vt_cmd_fps\n0,10000,0,600\n5.01,12000,0,600\n",
        )
        .unwrap();
        assert_eq!(s.at(5.0).alt_cmd_ft, 10_000.0);
        assert_eq!(s.at(5.02).alt_cmd_ft, 12_000.0);
        assert!(parse_commands("t_s,alt_cmd_ft,heading_cmd_deg,vt_cmd_fps\n1,0,0,0\n").is_err());
        assert!(parse_commands("a,b\n").is_err());
        assert!(parse_commands("t_s,alt_cmd_ft,heading_cmd_deg,vt_cmd_fps\n0,x,0,0\n").is_err());
    }
}
