//! The aircraft an FMU can fly ([`FmuAircraft`]): the F-16, the transport and the F-16 over
//! the round Earth, each with its model and how the parameters make it, trim it and start it.

use acsim::dynamics::Equations;
use acsim::round_earth::RoundEarth;
use acsim::trim::{Trim, TrimOptions};
use acsim::{Aircraft, InertiaForm, Transport, TransportConfig, F16};

use super::table::{self, AircraftBinding, AircraftParam};
use crate::model::Params;
use crate::model_description::Model;
use crate::models::trim_failure::trim_failed;

/// What moves an aircraft FMU's trim, or replaces it.
const TRIM_REMEDY: &str = "choose another initial.vt_fps, initial.alt_ft, initial.gamma_rad or \
     aircraft.xcg, or set initial.trim_at_start = false and start from the initial.* values";

/// A core error in the FMU's words (its message).
fn text(e: impl core::fmt::Display) -> String {
    e.to_string()
}

/// Trim a flat-Earth aircraft at the parameters' condition.
fn trim_at<A: Trim>(a: &A, p: &Params<AircraftBinding>) -> Result<(A::State, A::Controls), String> {
    let t = acsim::trim(a, &p.trim_target(), &TrimOptions::default())
        .map_err(|e| trim_failed("trim at the initial condition", &e, TRIM_REMEDY))?;
    Ok((t.state, t.controls))
}

/// An aircraft the FMU can fly: its model, and how parameters make the aircraft, its trim
/// and its untrimmed initial state.
pub trait FmuAircraft: Aircraft + 'static {
    /// The equations of motion it flies.
    const EQUATIONS: Equations;
    /// The model (variable table, GUID, description).
    fn model() -> &'static Model<AircraftBinding>;
    /// The aircraft for the parameters.
    fn from_params(p: &Params<AircraftBinding>) -> Result<Self, String>;
    /// The initial state when not trimming.
    fn untrimmed_state(p: &Params<AircraftBinding>) -> Result<Self::State, String>;
    /// The trimmed state and controls at the parameters' initial condition.
    fn trimmed(&self, p: &Params<AircraftBinding>)
        -> Result<(Self::State, Self::Controls), String>;
    /// The same aircraft in a steady wind `[north, east, down]`, ft/s.
    fn with_wind(self, wind_ned_fps: [f64; 3]) -> Result<Self, String>;
}

impl FmuAircraft for F16 {
    const EQUATIONS: Equations = Equations::FlatEuler;
    fn model() -> &'static Model<AircraftBinding> {
        table::f16()
    }
    fn from_params(p: &Params<AircraftBinding>) -> Result<F16, String> {
        let form = match p.int(AircraftParam::InertiaForm) {
            1 => InertiaForm::Exact,
            _ => InertiaForm::PublishedRounded,
        };
        let f16 = F16::new()
            .with_xcg(p.real(AircraftParam::Xcg))
            .map_err(text)?;
        Ok(f16.with_inertia(form))
    }
    fn with_wind(self, wind_ned_fps: [f64; 3]) -> Result<F16, String> {
        self.with_wind_ned_fps(wind_ned_fps).map_err(text)
    }
    fn untrimmed_state(p: &Params<AircraftBinding>) -> Result<[f64; 13], String> {
        Ok(flat_untrimmed(p))
    }
    fn trimmed(&self, p: &Params<AircraftBinding>) -> Result<([f64; 13], [f64; 4]), String> {
        trim_at(self, p)
    }
}

impl FmuAircraft for Transport {
    const EQUATIONS: Equations = Equations::FlatEuler;
    fn model() -> &'static Model<AircraftBinding> {
        table::transport()
    }
    fn from_params(p: &Params<AircraftBinding>) -> Result<Transport, String> {
        let config = match p.int(AircraftParam::Configuration) {
            1 => TransportConfig::Landing,
            _ => TransportConfig::Clean,
        };
        let transport = Transport::new()
            .with_xcg(p.real(AircraftParam::Xcg))
            .map_err(text)?;
        Ok(transport.with_config(config))
    }
    fn with_wind(self, wind_ned_fps: [f64; 3]) -> Result<Transport, String> {
        self.with_wind_ned_fps(wind_ned_fps).map_err(text)
    }
    fn untrimmed_state(p: &Params<AircraftBinding>) -> Result<[f64; 6], String> {
        let alpha = p.real(AircraftParam::Alpha);
        Ok([
            p.real(AircraftParam::Vt),
            alpha,
            p.real(AircraftParam::Gamma) + alpha,
            0.0,
            p.real(AircraftParam::Alt),
            0.0,
        ])
    }
    fn trimmed(&self, p: &Params<AircraftBinding>) -> Result<([f64; 6], [f64; 2]), String> {
        trim_at(self, p)
    }
}

/// The F-16's 13-state flat-Earth initial state when not trimming.
fn flat_untrimmed(p: &Params<AircraftBinding>) -> [f64; 13] {
    let alpha = p.real(AircraftParam::Alpha);
    let mut x = [0.0; 13];
    x[0] = p.real(AircraftParam::Vt);
    x[1] = alpha;
    x[4] = p.real(AircraftParam::Gamma) + alpha;
    x[5] = p.real(AircraftParam::Heading);
    x[11] = p.real(AircraftParam::Alt);
    x[12] = p.real(AircraftParam::Power);
    x
}

/// The F-16 over the round, rotating Earth (`F16Round.fmu`). Initialization places the
/// flat-Earth state (trimmed or not) at `initial.lat_deg`, `initial.lon_deg` with
/// `RoundEarth::state_from_flat` (Earth angle 0): the flat trim is a trim relative to the
/// local air, so the round-Earth flight starts close to, not exactly at, equilibrium (the
/// Coriolis and curvature terms are not trimmed out).
impl FmuAircraft for RoundEarth<F16> {
    const EQUATIONS: Equations = Equations::RoundEarth;
    fn model() -> &'static Model<AircraftBinding> {
        table::f16_round()
    }
    fn from_params(p: &Params<AircraftBinding>) -> Result<Self, String> {
        Ok(RoundEarth::new(<F16 as FmuAircraft>::from_params(p)?))
    }
    fn with_wind(self, wind_ned_fps: [f64; 3]) -> Result<Self, String> {
        let terms = self.terms();
        let f16 = self.airframe().clone().with_wind(wind_ned_fps)?;
        Ok(RoundEarth::with_terms(f16, terms))
    }
    fn untrimmed_state(p: &Params<AircraftBinding>) -> Result<[f64; 15], String> {
        let f16 = <F16 as FmuAircraft>::from_params(p)?;
        RoundEarth::new(f16)
            .state_from_flat(
                &flat_untrimmed(p),
                p.real(AircraftParam::Lat),
                p.real(AircraftParam::Lon),
                0.0,
            )
            .map_err(text)
    }
    fn trimmed(&self, p: &Params<AircraftBinding>) -> Result<([f64; 15], [f64; 4]), String> {
        let (x, u) = trim_at(self.airframe(), p)?;
        let x = self
            .state_from_flat(
                &x,
                p.real(AircraftParam::Lat),
                p.real(AircraftParam::Lon),
                0.0,
            )
            .map_err(text)?;
        Ok((x, u))
    }
}
