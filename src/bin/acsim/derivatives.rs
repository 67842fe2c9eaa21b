//! `acsim derivatives`: one evaluation of the model's state derivative and outputs.

use acsim::StateVector;
use clap::Args;
use serde_json::{json, Map, Value};

use crate::choice::{parse_vector, AircraftArgs, WithAircraft};
use crate::error::CliError;

/// Evaluate the state derivative at a state and controls.
#[derive(Debug, Clone, Args)]
pub struct DerivativesArgs {
    #[command(flatten)]
    pub aircraft: AircraftArgs,
    /// State vector, comma-separated, in the aircraft's state order.
    #[arg(long, allow_hyphen_values = true)]
    pub state: String,
    /// Controls, comma-separated (F-16: throttle,elevator_deg,aileron_deg,rudder_deg).
    #[arg(long, allow_hyphen_values = true)]
    pub controls: String,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    pub json: bool,
}

impl WithAircraft for &DerivativesArgs {
    type Output = String;

    fn run<A: acsim::Trim>(self, a: A) -> Result<String, CliError> {
        let x: A::State = parse_vector("--state", &self.state, a.state_info())?;
        let u: A::Controls = parse_vector("--controls", &self.controls, a.control_info())?;
        let d = a
            .derivatives(&x, &u)
            .map_err(|e| CliError::usage("--state/--controls", e.to_string()))?;
        if self.json {
            let outputs: Map<String, Value> = a
                .output_info()
                .iter()
                .zip(d.outputs.as_slice())
                .map(|(v, y)| (v.name.to_string(), json!(y)))
                .collect();
            let names: Vec<&str> = a.state_info().iter().map(|v| v.name).collect();
            return Ok(json!({
                "state_names": names,
                "state_dot": d.state_dot.as_slice(),
                "outputs": outputs,
            })
            .to_string());
        }
        let mut s = format!(
            "{:<14} {:>16} {:>18}  unit of derivative\n",
            "state", "value", "derivative"
        );
        for ((v, xi), xd) in a
            .state_info()
            .iter()
            .zip(x.as_slice())
            .zip(d.state_dot.as_slice())
        {
            s += &format!("{:<14} {:>16.7} {:>18.7}  {}/s\n", v.name, xi, xd, v.unit);
        }
        s += "\noutputs\n";
        for (v, y) in a.output_info().iter().zip(d.outputs.as_slice()) {
            s += &format!("{:<14} {:>16.7}  {}\n", v.name, y, v.unit);
        }
        Ok(s)
    }
}
