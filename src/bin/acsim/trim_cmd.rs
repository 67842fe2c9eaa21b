//! `acsim trim`: steady-state trim at one condition, or a sweep over airspeed.

use acsim::trim::check_envelope;
use acsim::{
    trim, trim_from, Aircraft, StateVector, Trim, TrimError, TrimKind, TrimOptions, TrimPoint,
    TrimTarget,
};
use clap::Args;
use serde_json::{json, Map, Value};

use crate::choice::{AircraftArgs, WithAircraft};
use crate::error::CliError;

/// The flight condition to trim at (shared by `trim`, `linearize` and `simulate`).
#[derive(Debug, Clone, Args)]
pub struct TrimConditionArgs {
    /// True airspeed, ft/s.
    #[arg(long, default_value_t = 502.0, allow_hyphen_values = true)]
    pub vt_fps: f64,
    /// Altitude, ft.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub alt_ft: f64,
    /// Flight-path angle, deg.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub gamma_deg: f64,
    /// Heading, deg.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub psi_deg: f64,
    /// Steady coordinated turn at this turn rate, rad/s.
    #[arg(long, allow_hyphen_values = true, group = "trim_kind")]
    pub turn_rate_rps: Option<f64>,
    /// Steady pull-up at this pitch rate, rad/s.
    #[arg(long, allow_hyphen_values = true, group = "trim_kind")]
    pub pull_up_rate_rps: Option<f64>,
    /// Steady body-axis roll at this roll rate, rad/s.
    #[arg(long, allow_hyphen_values = true, group = "trim_kind")]
    pub roll_rate_rps: Option<f64>,
    /// Accept a trim outside the data envelope (the tables are then extrapolated).
    #[arg(long)]
    pub allow_extrapolation: bool,
}

impl TrimConditionArgs {
    /// The target at airspeed `vt_fps`.
    pub fn target(&self, vt_fps: f64) -> TrimTarget {
        let kind = if let Some(r) = self.turn_rate_rps {
            TrimKind::Turn { turn_rate_rps: r }
        } else if let Some(q) = self.pull_up_rate_rps {
            TrimKind::PullUp { pitch_rate_rps: q }
        } else if let Some(p) = self.roll_rate_rps {
            TrimKind::Roll { roll_rate_rps: p }
        } else {
            TrimKind::WingsLevel
        };
        TrimTarget {
            vt_fps,
            alt_ft: self.alt_ft,
            gamma_rad: self.gamma_deg.to_radians(),
            psi_rad: self.psi_deg.to_radians(),
            kind,
        }
    }

    /// Solver options.
    pub fn options(&self) -> TrimOptions {
        TrimOptions {
            check_envelope: !self.allow_extrapolation,
            ..TrimOptions::default()
        }
    }

    /// Trim `a` at the condition; errors name the argument that describes the condition.
    pub fn trim<A: Trim>(&self, a: &A) -> Result<TrimPoint<A>, CliError> {
        trim(a, &self.target(self.vt_fps), &self.options()).map_err(trim_error)
    }
}

/// A trim failure as a usage error, naming the CLI's flag that accepts an equilibrium
/// outside the data envelope.
pub fn trim_error(e: TrimError) -> CliError {
    let hint = match e {
        TrimError::OutsideEnvelope { .. } => " (use --allow-extrapolation to accept it)",
        _ => "",
    };
    CliError::usage("trim", format!("{e}{hint}"))
}

/// Trim the aircraft at a steady flight condition.
#[derive(Debug, Clone, Args)]
pub struct TrimArgs {
    #[command(flatten)]
    pub aircraft: AircraftArgs,
    #[command(flatten)]
    pub condition: TrimConditionArgs,
    /// Sweep the airspeed, `FROM:TO:STEP` in ft/s (warm-started), printing one row per point.
    /// Points outside the data envelope are kept and flagged (`in_envelope` = false).
    #[arg(long, value_name = "FROM:TO:STEP")]
    pub sweep_vt_fps: Option<String>,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
    /// Print the sweep as CSV.
    #[arg(long)]
    pub csv: bool,
}

fn named(info: &[acsim::VarInfo], v: &[f64]) -> Value {
    Value::Object(
        info.iter()
            .zip(v)
            .map(|(i, x)| (i.name.to_string(), json!(x)))
            .collect::<Map<String, Value>>(),
    )
}

/// The trim as the JSON object of the CLI contract (plus `aircraft`, `kind`, `outputs`).
pub fn trim_json<A: Aircraft>(a: &A, p: &TrimPoint<A>) -> Value {
    let outputs = a
        .derivatives(&p.state, &p.controls)
        .map(|d| named(a.output_info(), d.outputs.as_slice()))
        .unwrap_or(Value::Null);
    json!({
        "aircraft": a.name(),
        "kind": p.target.kind.name(),
        "state": named(a.state_info(), p.state.as_slice()),
        "controls": named(a.control_info(), p.controls.as_slice()),
        "outputs": outputs,
        "residual": p.residual,
        "iterations": p.iterations,
    })
}

fn parse_sweep(s: &str) -> Result<Vec<f64>, CliError> {
    let err = |m: &str| CliError::usage("--sweep-vt-fps", format!("`{s}`: {m}"));
    let parts: Vec<f64> = s
        .split(':')
        .map(|p| p.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|_| err("expected FROM:TO:STEP numbers"))?;
    let [from, to, step] = parts[..] else {
        return Err(err("expected FROM:TO:STEP"));
    };
    if !(from.is_finite()
        && to.is_finite()
        && step.is_finite()
        && step > 0.0
        && from > 0.0
        && to >= from)
    {
        return Err(err("need 0 < FROM <= TO and STEP > 0"));
    }
    let n = ((to - from) / step + 1e-9).floor() as usize;
    if n > 100_000 {
        return Err(err("more than 100 000 points"));
    }
    Ok((0..=n).map(|k| from + k as f64 * step).collect())
}

impl WithAircraft for &TrimArgs {
    type Output = String;

    fn run<A: Trim>(self, a: A) -> Result<String, CliError> {
        let Some(sweep) = &self.sweep_vt_fps else {
            let p = self.condition.trim(&a)?;
            if self.json {
                return Ok(trim_json(&a, &p).to_string());
            }
            return Ok(table(&a, &p));
        };
        let speeds = parse_sweep(sweep)?;
        let opts = TrimOptions {
            check_envelope: false,
            ..self.condition.options()
        };
        let mut prev: Option<TrimPoint<A>> = None;
        let mut rows = Vec::new();
        let mut failures = 0;
        for vt in speeds {
            let target = self.condition.target(vt);
            let r = match &prev {
                Some(p) => trim_from(&a, &target, p, &opts),
                None => trim(&a, &target, &opts),
            };
            match r {
                Ok(p) => {
                    rows.push((vt, Ok(p.clone())));
                    prev = Some(p);
                }
                Err(e) => {
                    failures += 1;
                    rows.push((vt, Err(e.to_string())));
                }
            }
        }
        let out = sweep_report(&a, &rows, self.json, self.csv);
        if failures > 0 {
            print!("{out}");
            return Err(CliError::Runtime(format!(
                "{failures} of {} sweep points did not trim",
                rows.len()
            )));
        }
        Ok(out)
    }
}

type SweepRow<A> = (f64, Result<TrimPoint<A>, String>);

fn sweep_report<A: Trim>(a: &A, rows: &[SweepRow<A>], json_out: bool, csv: bool) -> String {
    if json_out {
        let v: Vec<Value> = rows
            .iter()
            .map(|(vt, r)| match r {
                Ok(p) => {
                    let mut j = trim_json(a, p);
                    j["in_envelope"] = json!(check_envelope(a, &p.state, &p.controls).is_ok());
                    j
                }
                Err(e) => json!({"vt_fps": vt, "error": e}),
            })
            .collect();
        return Value::Array(v).to_string();
    }
    let cols: Vec<&str> = ["vt_fps"]
        .into_iter()
        .chain(a.state_info().iter().skip(1).map(|v| v.name))
        .chain(a.control_info().iter().map(|v| v.name))
        .chain(["residual", "iterations", "in_envelope"])
        .collect();
    let sep = if csv { "," } else { " " };
    let mut s = String::new();
    if csv {
        s += &cols.join(",");
    } else {
        s += &cols
            .iter()
            .map(|c| format!("{c:>13}"))
            .collect::<Vec<_>>()
            .join(" ");
    }
    s.push('\n');
    for (vt, r) in rows {
        match r {
            Ok(p) => {
                let vals: Vec<String> = p
                    .state
                    .as_slice()
                    .iter()
                    .chain(p.controls.as_slice())
                    .map(|v| {
                        if csv {
                            v.to_string()
                        } else {
                            format!("{v:>13.6}")
                        }
                    })
                    .chain([
                        if csv {
                            p.residual.to_string()
                        } else {
                            format!("{:>13.1e}", p.residual)
                        },
                        if csv {
                            p.iterations.to_string()
                        } else {
                            format!("{:>13}", p.iterations)
                        },
                        {
                            let ok = check_envelope(a, &p.state, &p.controls).is_ok();
                            if csv {
                                ok.to_string()
                            } else {
                                format!("{ok:>13}")
                            }
                        },
                    ])
                    .collect();
                s += &vals.join(sep);
            }
            Err(e) => s += &format!("{vt}{sep}error: {e}"),
        }
        s.push('\n');
    }
    s
}

fn table<A: Aircraft>(a: &A, p: &TrimPoint<A>) -> String {
    let mut s = format!(
        "{} trim ({}): residual {:.2e} after {} iterations\n",
        a.name(),
        p.target.kind.name(),
        p.residual,
        p.iterations
    );
    for (v, x) in a.state_info().iter().zip(p.state.as_slice()) {
        s += &format!("  {:<14} {:>16.8} {}\n", v.name, x, v.unit);
    }
    for (v, x) in a.control_info().iter().zip(p.controls.as_slice()) {
        s += &format!("  {:<14} {:>16.8} {}\n", v.name, x, v.unit);
    }
    s
}
