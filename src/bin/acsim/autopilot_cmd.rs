//! `acsim autopilot`: fly the F-16 under the classical autopilot (`docs/autopilot.md`) through
//! a command schedule — the core closed loop that `F16Autopilot.fmu` reproduces under fmpy.

use std::path::PathBuf;

use acsim::autopilot::closed_loop::{ClosedLoop, CommandSchedule, Sample};
use acsim::autopilot::Autopilot;
use acsim::f16_model::{CONTROL_INFO, STATE_INFO};
use acsim::{trim, SimConfig, TrimOptions, TrimTarget, F16};
use clap::Args;

use crate::error::CliError;

/// Fly the closed loop and write its trajectory.
#[derive(Debug, Clone, Args)]
pub struct AutopilotArgs {
    /// Command schedule: CSV `t_s,alt_cmd_ft,heading_cmd_deg,vt_cmd_fps`, first row at t = 0
    /// (e.g. demo/autopilot_commands.csv).
    #[arg(long, value_name = "CSV")]
    pub commands: PathBuf,
    /// Flight duration, s.
    #[arg(long, default_value_t = 160.0, allow_hyphen_values = true)]
    pub duration_s: f64,
    /// Initial trimmed airspeed, ft/s (also the autopilot's feed-forward trim).
    #[arg(long, default_value_t = 600.0, allow_hyphen_values = true)]
    pub vt_fps: f64,
    /// Initial trimmed altitude, ft.
    #[arg(long, default_value_t = 10_000.0, allow_hyphen_values = true)]
    pub alt_ft: f64,
    /// c.g. position, fraction of the mean chord.
    #[arg(long, default_value_t = 0.3, allow_hyphen_values = true)]
    pub xcg: f64,
    /// Autopilot sample time, s (the surfaces lag the measurements by one sample).
    #[arg(long, default_value_t = 0.02, allow_hyphen_values = true)]
    pub dt_s: f64,
    /// Fly without the book's servo actuators.
    #[arg(long)]
    pub no_actuators: bool,
    /// Write the trajectory (t_s, states, surfaces, surface commands, an_g, commands) here.
    #[arg(long, value_name = "CSV")]
    pub out: Option<PathBuf>,
}

impl AutopilotArgs {
    /// Fly and report.
    pub fn run(&self) -> Result<String, CliError> {
        let text = std::fs::read_to_string(&self.commands).map_err(|e| {
            CliError::usage(
                "--commands",
                format!("cannot read {}: {e}", self.commands.display()),
            )
        })?;
        let schedule = CommandSchedule::parse_csv(&text)
            .map_err(|e| CliError::usage("--commands", e.to_string()))?;
        let f16 = F16::new()
            .with_xcg(self.xcg)
            .map_err(|e| CliError::usage("--xcg", e.to_string()))?;
        let tp = trim(
            &f16,
            &TrimTarget::level(self.vt_fps, self.alt_ft),
            &TrimOptions::default(),
        )
        .map_err(|e| CliError::usage("--vt-fps/--alt-ft", e.to_string()))?;
        let autopilot = Autopilot::for_trim(&tp, self.dt_s)
            .map_err(|e| CliError::usage("--dt-s", e.to_string()))?;
        let out_file = match &self.out {
            None => None,
            Some(p) => Some(std::fs::File::create(p).map_err(|e| {
                CliError::usage("--out", format!("cannot create {}: {e}", p.display()))
            })?),
        };
        let run = ClosedLoop {
            aircraft: f16,
            initial_state: tp.state,
            autopilot,
            config: SimConfig::default(),
            actuators: !self.no_actuators,
        }
        .fly(&schedule, self.duration_s)
        .map_err(|e| match e {
            acsim::autopilot::closed_loop::ClosedLoopError::Duration(_) => {
                CliError::usage("--duration-s", e.to_string())
            }
            e => CliError::Runtime(format!("closed loop stopped: {e}")),
        })?;
        let mut said = String::new();
        if let (Some(f), Some(p)) = (out_file, &self.out) {
            use std::io::Write;
            let mut w = std::io::BufWriter::new(f);
            write_csv(&mut w, &run)
                .and_then(|()| w.flush())
                .map_err(|e| CliError::Runtime(format!("--out: writing {}: {e}", p.display())))?;
            said = format!("wrote {} ({} rows)\n", p.display(), run.len());
        }
        let last = run.last().expect("at least the initial sample");
        let c = last.commands;
        Ok(format!(
            "flew {:.2} s under the autopilot (sample time {} s, actuators {})\n\
             final: alt_ft = {:.1} (command {}), heading_deg = {:.2} (command {}), \
             vt_fps = {:.2} (command {})\n{said}",
            last.t_s,
            self.dt_s,
            if self.no_actuators { "off" } else { "on" },
            last.state[11],
            c.alt_cmd_ft,
            last.state[5].to_degrees().rem_euclid(360.0),
            c.heading_cmd_deg,
            last.state[0],
            c.vt_cmd_fps
        ))
    }
}

fn write_csv(w: &mut impl std::io::Write, run: &[Sample]) -> std::io::Result<()> {
    let mut header = vec!["t_s".to_string()];
    header.extend(STATE_INFO.iter().map(|v| v.name.to_string()));
    header.extend(CONTROL_INFO.iter().map(|v| format!("surface_{}", v.name)));
    header.extend(CONTROL_INFO.iter().map(|v| v.name.to_string()));
    header.push("an_g".into());
    header.extend(["alt_cmd_ft", "heading_cmd_deg", "vt_cmd_fps"].map(String::from));
    writeln!(w, "{}", header.join(","))?;
    for s in run {
        let cells: Vec<String> = s.row().iter().map(f64::to_string).collect();
        writeln!(w, "{}", cells.join(","))?;
    }
    Ok(())
}
