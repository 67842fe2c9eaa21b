//! `acsim` — command-line interface to the Stevens & Lewis aircraft models.
//!
//! Every subcommand prints its result on stdout; bad input gives a one-line error naming
//! the argument and exit code 2; a failed computation gives exit code 1.

mod autopilot_cmd;
mod choice;
mod derivatives;
mod error;
mod gravity;
mod linearize_cmd;
mod record;
mod simulate;
mod trim_cmd;

use clap::{Parser, Subcommand};

use crate::error::CliError;

/// Aircraft models of Stevens & Lewis, Aircraft Control and Simulation.
#[derive(Debug, Parser)]
#[command(name = "acsim", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Evaluate the state derivative and outputs at one state and control point.
    Derivatives(derivatives::DerivativesArgs),
    /// Fly a time simulation and write the trajectory as CSV.
    Simulate(simulate::SimulateArgs),
    /// Trim the aircraft at a steady flight condition (or sweep the airspeed).
    Trim(trim_cmd::TrimArgs),
    /// Linearize about a trim (or a given point): A, B, C, D and modes.
    Linearize(linearize_cmd::LinearizeArgs),
    /// Fly the F-16 under the autopilot through a schedule of altitude, heading and
    /// airspeed commands.
    Autopilot(autopilot_cmd::AutopilotArgs),
    /// Gravity of the oblate, rotating Earth (J2, WGS-84) at a geodetic latitude and altitude.
    Gravity(gravity::GravityArgs),
}

fn run(cli: Cli) -> Result<String, CliError> {
    match &cli.command {
        Command::Derivatives(a) => a.aircraft.build()?.dispatch(a),
        Command::Simulate(a) => simulate::run(a),
        Command::Trim(a) => a.aircraft.build()?.dispatch(a),
        Command::Linearize(a) => a.aircraft.build()?.dispatch(a),
        Command::Autopilot(a) => a.run(),
        Command::Gravity(a) => a.run(),
    }
}

fn main() {
    let cli = Cli::parse();
    match run(cli) {
        Ok(out) => print!("{out}{}", if out.ends_with('\n') { "" } else { "\n" }),
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(e.exit_code());
        }
    }
}
