//! `acsim gravity`: WGS-84 / J2 gravity at a geodetic latitude and altitude
//! (DESIGN §4.2, [`acsim::gravity::gravity_at`]).

use acsim::gravity::gravity_at;
use clap::Args;
use serde_json::json;

use crate::error::CliError;

/// Gravity of the oblate, rotating Earth (J2 model, WGS-84 constants) at one place.
#[derive(Debug, Clone, Args)]
pub struct GravityArgs {
    /// Required. Geodetic latitude (angle of the ellipsoid normal to the equator), deg, −90 … 90.
    #[arg(long, value_name = "DEG", allow_hyphen_values = true)]
    pub lat_deg: Option<String>,
    /// Required. Height above the WGS-84 ellipsoid, ft (≥ −a/2 = −10 462 825).
    #[arg(long, value_name = "FT", allow_hyphen_values = true)]
    pub alt_ft: Option<String>,
    /// Print one JSON object {g_fps2, g_prime_fps2, geocentric_lat_deg, sea_level_radius_ft}
    /// instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// A required number, parsed here rather than by clap so that every bad value gives the
/// CLI's one-line error.
fn number(arg: &str, v: &Option<String>) -> Result<f64, CliError> {
    let s = v
        .as_deref()
        .ok_or_else(|| CliError::usage(arg, "a value is required"))?;
    s.trim()
        .parse()
        .map_err(|_| CliError::usage(arg, format!("expected a number, got `{s}`")))
}

impl GravityArgs {
    /// Compute and format.
    pub fn run(&self) -> Result<String, CliError> {
        let lat_deg = number("--lat-deg", &self.lat_deg)?;
        let alt_ft = number("--alt-ft", &self.alt_ft)?;
        let g = gravity_at(lat_deg, alt_ft).map_err(|e| {
            let arg = match e.argument() {
                "lat_deg" => "--lat-deg",
                "alt_ft" => "--alt-ft",
                other => other,
            };
            CliError::usage(arg, e.to_string())
        })?;
        if self.json {
            return Ok(json!({
                "g_fps2": g.g_fps2,
                "g_prime_fps2": g.g_prime_fps2,
                "geocentric_lat_deg": g.geocentric_lat_deg,
                "sea_level_radius_ft": g.sea_level_radius_ft,
            })
            .to_string());
        }
        let rows = [
            ("geodetic latitude", lat_deg, "deg"),
            ("altitude", alt_ft, "ft"),
            ("gravitation g", g.g_fps2, "ft/s^2"),
            ("apparent gravity g'", g.g_prime_fps2, "ft/s^2"),
            ("geocentric latitude", g.geocentric_lat_deg, "deg"),
            ("sea-level radius", g.sea_level_radius_ft, "ft"),
        ];
        Ok(rows
            .iter()
            .map(|(name, v, unit)| format!("{name:<21} {v:>20.9}  {unit}\n"))
            .collect())
    }
}
