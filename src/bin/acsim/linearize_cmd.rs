//! `acsim linearize`: A, B, C, D about a trim (or a given point), with modes.

use acsim::linearize::{linearize, LinearModel, DEFAULT_REL_STEP};
use acsim::modes::{label_from_partitions, modes, Mode};
use acsim::transfer::{transfer_function, TransferFunction};
use acsim::Trim;
use clap::Args;
use serde_json::{json, Value};

use crate::choice::{parse_vector, AircraftArgs, WithAircraft};
use crate::error::CliError;
use crate::trim_cmd::{trim_json, TrimConditionArgs};

/// Linearize about a trim (default) or a given state and controls.
#[derive(Debug, Clone, Args)]
pub struct LinearizeArgs {
    #[command(flatten)]
    pub aircraft: AircraftArgs,
    #[command(flatten)]
    pub condition: TrimConditionArgs,
    /// Linearize about this state instead of a trim (needs --controls).
    #[arg(long, allow_hyphen_values = true, requires = "controls")]
    pub state: Option<String>,
    /// Controls for --state.
    #[arg(long, allow_hyphen_values = true, requires = "state")]
    pub controls: Option<String>,
    /// Central-difference step relative to max(|value|, 1).
    #[arg(long, default_value_t = DEFAULT_REL_STEP, allow_hyphen_values = true)]
    pub rel_step: f64,
    /// Transfer function INPUT:OUTPUT (e.g. `elevator_deg:q_rps`), repeatable; taken from the
    /// partition holding both, else from the full model.
    #[arg(long = "transfer", value_name = "INPUT:OUTPUT")]
    pub transfer: Vec<String>,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
}

fn complex_list(v: &[nalgebra::Complex<f64>]) -> Value {
    json!(v.iter().map(|l| [l.re, l.im]).collect::<Vec<_>>())
}

/// The requested transfer functions, each from the smallest model that holds the pair.
fn transfer_functions(
    specs: &[String],
    full: &LinearModel,
    parts: &[(&str, LinearModel, Vec<Mode>)],
) -> Result<Vec<(String, TransferFunction)>, CliError> {
    let mut out = Vec::new();
    for spec in specs {
        let Some((input, output)) = spec.split_once(':') else {
            return Err(CliError::usage(
                "--transfer",
                format!("`{spec}`: expected INPUT:OUTPUT"),
            ));
        };
        let (model_name, model) = parts
            .iter()
            .find(|(_, m, _)| {
                m.index("input", input).is_some() && m.index("output", output).is_some()
            })
            .map(|(n, m, _)| (n.to_string(), m))
            .unwrap_or(("full".to_string(), full));
        let tf = transfer_function(model, input, output)
            .map_err(|e| CliError::usage("--transfer", e.to_string()))?;
        out.push((model_name, tf));
    }
    Ok(out)
}

fn tf_json(model: &str, tf: &TransferFunction) -> Value {
    json!({
        "input": tf.input,
        "output": tf.output,
        "model": model,
        "numerator": tf.numerator,
        "denominator": tf.denominator,
        "zeros": complex_list(&tf.zeros),
        "poles": complex_list(&tf.poles),
    })
}

fn matrix(m: &nalgebra::DMatrix<f64>) -> Value {
    Value::Array(
        (0..m.nrows())
            .map(|i| json!((0..m.ncols()).map(|j| m[(i, j)]).collect::<Vec<_>>()))
            .collect(),
    )
}

fn mode_json(m: &Mode) -> Value {
    let finite = |v: Option<f64>| v.filter(|x| x.is_finite());
    json!({
        "name": m.name.as_str(),
        "eigenvalues": complex_list(&m.eigenvalues),
        "wn_rps": m.wn_rps,
        "zeta": m.zeta,
        "time_constant_s": finite(m.time_constant_s),
        "period_s": m.period_s,
    })
}

fn model_json(lm: &LinearModel, modes: &[Mode]) -> Value {
    let names = |v: &[acsim::VarInfo]| v.iter().map(|i| i.name).collect::<Vec<_>>();
    json!({
        "state_names": names(&lm.states),
        "input_names": names(&lm.inputs),
        "output_names": names(&lm.outputs),
        "a": matrix(&lm.a),
        "b": matrix(&lm.b),
        "c": matrix(&lm.c),
        "d": matrix(&lm.d),
        "modes": modes.iter().map(mode_json).collect::<Vec<_>>(),
    })
}

impl WithAircraft for &LinearizeArgs {
    type Output = String;

    fn run<A: Trim>(self, a: A) -> Result<String, CliError> {
        if !(self.rel_step.is_finite() && self.rel_step > 0.0 && self.rel_step < 0.1) {
            return Err(CliError::usage(
                "--rel-step",
                format!("must be in (0, 0.1), got {}", self.rel_step),
            ));
        }
        let (x, u, trim) = match (&self.state, &self.controls) {
            (Some(s), Some(c)) => (
                parse_vector("--state", s, a.state_info())?,
                parse_vector("--controls", c, a.control_info())?,
                Value::Null,
            ),
            _ => {
                let p = self.condition.trim(&a)?;
                let j = trim_json(&a, &p);
                (p.state, p.controls, j)
            }
        };
        let full = linearize(&a, &x, &u, self.rel_step)
            .map_err(|e| CliError::usage("--state", e.to_string()))?;
        let mut out = serde_json::Map::new();
        let mut part_modes = Vec::new();
        let mut parts = Vec::new();
        for p in a.partitions() {
            let sub = full
                .partition(p)
                .map_err(|e| CliError::Runtime(e.to_string()))?;
            let m = modes(&sub, p.name);
            part_modes.extend(m.iter().cloned());
            parts.push((p.name, sub, m));
        }
        // Full-model roots match the partitions' up to the couplings the partitions drop
        // (altitude through density and thrust): a 10 % tolerance identifies them.
        let full_modes = label_from_partitions(&full, &part_modes, 0.1);
        let tfs = transfer_functions(&self.transfer, &full, &parts)?;
        if !self.json {
            let mut s = text_report(&full, &full_modes, &parts);
            for (model, tf) in &tfs {
                s += &format!(
                    "transfer {} -> {} ({model}):\n  numerator   {:?}\n  denominator {:?}\n  zeros {:?}\n  poles {:?}\n",
                    tf.input, tf.output, tf.numerator, tf.denominator, tf.zeros, tf.poles
                );
            }
            return Ok(s);
        }
        if let Value::Object(m) = model_json(&full, &full_modes) {
            out.extend(m);
        }
        for (name, sub, m) in &parts {
            out.insert(name.to_string(), model_json(sub, m));
        }
        out.insert("trim".into(), trim);
        if !tfs.is_empty() {
            out.insert(
                "transfer_functions".into(),
                Value::Array(tfs.iter().map(|(m, tf)| tf_json(m, tf)).collect()),
            );
        }
        Ok(Value::Object(out).to_string())
    }
}

fn text_report(
    full: &LinearModel,
    full_modes: &[Mode],
    parts: &[(&str, LinearModel, Vec<Mode>)],
) -> String {
    let mut s = String::new();
    let mut show = |title: &str, lm: &LinearModel, ms: &[Mode]| {
        s += &format!(
            "{title}: states {}\n",
            lm.states
                .iter()
                .map(|v| v.name)
                .collect::<Vec<_>>()
                .join(", ")
        );
        for i in 0..lm.a.nrows() {
            let row: Vec<String> = (0..lm.a.ncols())
                .map(|j| format!("{:>11.5}", lm.a[(i, j)]))
                .collect();
            s += &format!("  A {:<12}{}\n", lm.states[i].name, row.join(""));
        }
        for m in ms {
            let l = m.eigenvalues[0];
            let root = if m.is_oscillatory() {
                format!("{:.5} ± {:.5}j", l.re, l.im.abs())
            } else {
                format!("{:.5}", l.re)
            };
            s += &format!(
                "  mode {:<13} {:<26} wn {:.4} rad/s  zeta {:.4}\n",
                m.name.as_str(),
                root,
                m.wn_rps,
                m.zeta
            );
        }
    };
    for (name, sub, m) in parts {
        show(name, sub, m);
    }
    if parts.is_empty() {
        show("full", full, full_modes);
    }
    s
}
