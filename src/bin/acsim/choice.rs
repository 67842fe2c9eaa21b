//! Aircraft selection shared by every subcommand, and typed dispatch to generic commands.

use std::path::PathBuf;
use std::sync::Arc;

use acsim::{DataVariant, F16Data, InertiaForm, Transport, TransportConfig, Trim, F16};
use clap::{Args, ValueEnum};

use crate::error::CliError;

/// Which aircraft model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum AircraftKind {
    /// The nonlinear F-16 (13 states, 4 controls).
    F16,
    /// The generic transport aircraft (6 longitudinal states, 2 controls).
    Transport,
}

/// Moment-equation constants.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum InertiaArg {
    /// The listing's rounded c1..c9 (reproduces the published results).
    Published,
    /// Exact constants from the inertia matrix.
    Exact,
}

/// Transport configuration.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ConfigArg {
    /// Gear and flaps up.
    Clean,
    /// Gear down, flaps extended.
    Landing,
}

/// Options that select and parametrize the aircraft.
#[derive(Debug, Clone, Args)]
pub struct AircraftArgs {
    /// Aircraft model.
    #[arg(long, value_enum, default_value = "f16")]
    pub aircraft: AircraftKind,
    /// Load F-16 data from this TOML file (format of data/f16.toml) instead of the book's.
    #[arg(long, value_name = "PATH")]
    pub aircraft_file: Option<PathBuf>,
    /// c.g. position, fraction of the mean chord (F-16 default 0.35, transport 0.25).
    #[arg(long, allow_hyphen_values = true)]
    pub xcg: Option<f64>,
    /// Moment-equation constants (F-16).
    #[arg(long, value_enum, default_value = "published")]
    pub inertia: InertiaArg,
    /// Apply NASA's corrections of two damping cells (F-16; not the book's default).
    #[arg(long)]
    pub nasa_damping: bool,
    /// Configuration (transport).
    #[arg(long, value_enum, default_value = "clean")]
    pub config: ConfigArg,
    /// Steady wind `north,east,down`, ft/s: the velocity of the air mass (airspeed, α and β
    /// stay air-relative; the ground track drifts with it).
    #[arg(long, value_name = "N,E,D", allow_hyphen_values = true)]
    pub wind_ned_fps: Option<String>,
}

/// A generic command body, called with the concrete aircraft type.
pub trait WithAircraft {
    /// The command's result.
    type Output;
    /// Run with aircraft `a`.
    fn run<A: Trim>(self, a: A) -> Result<Self::Output, CliError>;
}

/// The built aircraft, one variant per model.
#[derive(Debug, Clone)]
pub enum AnyAircraft {
    /// F-16.
    F16(Box<F16>),
    /// Transport.
    Transport(Transport),
}

impl AnyAircraft {
    /// Call `cmd` with the concrete aircraft.
    pub fn dispatch<C: WithAircraft>(self, cmd: C) -> Result<C::Output, CliError> {
        match self {
            AnyAircraft::F16(a) => cmd.run(*a),
            AnyAircraft::Transport(a) => cmd.run(a),
        }
    }
}

impl AircraftArgs {
    /// Build the aircraft the options describe.
    pub fn build(&self) -> Result<AnyAircraft, CliError> {
        let xcg_err = |e: acsim::DataError| CliError::usage("--xcg", e.to_string());
        let wind_err = |e: acsim::DataError| CliError::usage("--wind-ned-fps", e.to_string());
        match self.aircraft {
            AircraftKind::F16 => {
                let data = match &self.aircraft_file {
                    Some(p) => Arc::new(
                        F16Data::from_file(p)
                            .map_err(|e| CliError::usage("--aircraft-file", e.to_string()))?,
                    ),
                    None => F16Data::embedded(),
                };
                let mut a = F16::from_data(data).with_inertia(match self.inertia {
                    InertiaArg::Published => InertiaForm::PublishedRounded,
                    InertiaArg::Exact => InertiaForm::Exact,
                });
                if self.nasa_damping {
                    a = a.with_variant(DataVariant::NasaDampingCorrections);
                }
                if let Some(x) = self.xcg {
                    a = a.with_xcg(x).map_err(xcg_err)?;
                }
                if let Some(w) = self.wind()? {
                    a = a.with_wind_ned_fps(w).map_err(wind_err)?;
                }
                Ok(AnyAircraft::F16(Box::new(a)))
            }
            AircraftKind::Transport => {
                if self.aircraft_file.is_some() {
                    return Err(CliError::usage(
                        "--aircraft-file",
                        "aircraft files are supported for the F-16 only",
                    ));
                }
                let mut a = Transport::new().with_config(match self.config {
                    ConfigArg::Clean => TransportConfig::Clean,
                    ConfigArg::Landing => TransportConfig::Landing,
                });
                if let Some(x) = self.xcg {
                    a = a.with_xcg(x).map_err(xcg_err)?;
                }
                if let Some(w) = self.wind()? {
                    a = a.with_wind_ned_fps(w).map_err(wind_err)?;
                }
                Ok(AnyAircraft::Transport(a))
            }
        }
    }
}

impl AircraftArgs {
    fn wind(&self) -> Result<Option<[f64; 3]>, CliError> {
        const WIND: [acsim::VarInfo; 3] = [
            acsim::VarInfo {
                name: "wind_north_fps",
                unit: "ft/s",
                description: "",
            },
            acsim::VarInfo {
                name: "wind_east_fps",
                unit: "ft/s",
                description: "",
            },
            acsim::VarInfo {
                name: "wind_down_fps",
                unit: "ft/s",
                description: "",
            },
        ];
        self.wind_ned_fps
            .as_deref()
            .map(|w| parse_vector("--wind-ned-fps", w, &WIND))
            .transpose()
    }
}

/// Parse a comma-separated vector for `arg`, checking count and finiteness.
pub fn parse_vector<V: acsim::StateVector>(
    arg: &str,
    text: &str,
    info: &[acsim::VarInfo],
) -> Result<V, CliError> {
    let names: Vec<&str> = info.iter().map(|v| v.name).collect();
    let mut values = Vec::with_capacity(info.len());
    for (i, cell) in text.split(',').enumerate() {
        let cell = cell.trim();
        let v: f64 = cell.parse().map_err(|_| {
            CliError::usage(arg, format!("value {} (`{cell}`) is not a number", i + 1))
        })?;
        if !v.is_finite() {
            let name = names.get(i).copied().unwrap_or("extra value");
            return Err(CliError::usage(
                arg,
                format!("value {} ({name}) is not finite: {v}", i + 1),
            ));
        }
        values.push(v);
    }
    V::from_slice(&values).ok_or_else(|| {
        CliError::usage(
            arg,
            format!(
                "expected {} comma-separated values ({}), got {}",
                V::LEN,
                names.join(","),
                values.len()
            ),
        )
    })
}

/// A clap value parser over one of the core's choice tables ([`acsim::names::Named`]): the
/// table's names are the possible values, its descriptions their help.
pub fn table_parser<T: Clone + Send + Sync + 'static>(
    table: &'static [acsim::names::Named<T>],
) -> impl clap::builder::TypedValueParser<Value = T> {
    use clap::builder::{PossibleValue, PossibleValuesParser, TypedValueParser};
    PossibleValuesParser::new(
        table
            .iter()
            .map(|r| PossibleValue::new(r.name).help(r.description)),
    )
    .map(move |name: String| {
        table
            .iter()
            .find(|r| r.name == name)
            .map(|r| r.value.clone())
            .expect("clap accepts only the table's names")
    })
}
