//! `closed-loop-reference`: fly the core closed loop (`acsim::autopilot::closed_loop`) that
//! the `F16Autopilot` system model must reproduce, and write its trajectory as CSV.
//!
//! Usage: `closed-loop-reference --commands FILE.csv --duration-s S --out FILE.csv
//! [--xcg X] [--vt-fps V] [--alt-ft H] [--dt-s DT] [--no-actuators]`.

use std::process::ExitCode;

use acsim_fmu::models::system::{parse_commands, reference_loop, trajectory_csv, SystemParams};

fn run() -> Result<(), String> {
    let mut p = SystemParams::default();
    let (mut commands, mut out, mut duration) = (None, None, 60.0);
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut num = |name: &str| -> Result<f64, String> {
            args.next()
                .ok_or(format!("{name} needs a value"))?
                .parse::<f64>()
                .map_err(|e| format!("{name}: {e}"))
        };
        match a.as_str() {
            "--commands" => commands = args.next(),
            "--out" => out = args.next(),
            "--duration-s" => duration = num("--duration-s")?,
            "--xcg" => p.xcg = num("--xcg")?,
            "--vt-fps" => p.vt_fps = num("--vt-fps")?,
            "--alt-ft" => p.alt_ft = num("--alt-ft")?,
            "--dt-s" => p.dt_s = num("--dt-s")?,
            "--no-actuators" => p.actuators = false,
            other => return Err(format!("unknown argument `{other}`")),
        }
    }
    let commands = commands.ok_or("--commands FILE is required")?;
    let out = out.ok_or("--out FILE is required")?;
    let text = std::fs::read_to_string(&commands).map_err(|e| format!("{commands}: {e}"))?;
    let schedule = parse_commands(&text)?;
    let run = reference_loop(&p)?
        .fly(&schedule, duration)
        .map_err(|e| e.to_string())?;
    std::fs::write(&out, trajectory_csv(&run)).map_err(|e| format!("{out}: {e}"))?;
    println!("wrote {out} ({} samples)", run.len());
    Ok(())
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("closed-loop-reference: {e}");
            ExitCode::FAILURE
        }
    }
}
