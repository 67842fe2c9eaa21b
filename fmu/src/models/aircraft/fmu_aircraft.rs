//! The aircraft an FMU can fly ([`FmuAircraft`]): the F-16, the transport and the F-16 over
//! the round Earth, each with its model (its table and dependency pattern, made once) and how
//! the parameters make it, trim it and start it.

use acsim::dynamics::Equations;
use acsim::round_earth::RoundEarth;
use acsim::trim::{Trim, TrimOptions};
use acsim::{Aircraft, InertiaForm, Transport, TransportConfig, F16};

use std::sync::OnceLock;

use acsim::EnvelopeLimit;

use super::jacobian::{self, Pattern};
use super::table::{build, f16_round_spec, f16_spec, transport_spec, TableSpec};
use super::table::{AircraftBinding, AircraftParam};
use crate::model::Params;
use crate::model_description::{Identity, Model, DEFAULT_STEP_SIZE_S};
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

/// The dependency pattern of `A` at its generic points.
fn pattern<A: FmuAircraft>() -> Pattern {
    jacobian::pattern(A::generic_points(), A::with_wind)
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
    /// Flight conditions at which no partial derivative vanishes by accident (every angle,
    /// rate and control off zero, away from the tables' breakpoints): where the model
    /// description's dependencies are found (`jacobian::pattern`).
    fn generic_points() -> Vec<(Self, Self::State, Self::Controls)>;
}

/// Two generic F-16 flat-Earth states and controls (see [`FmuAircraft::generic_points`]),
/// flown with the c.g. off the reference position (at x_cg = x_cgr the CZ term of CM, and
/// with it ∂q̇/∂β, vanishes).
const F16_GENERIC: [([f64; 13], [f64; 4]); 2] = [
    (
        [
            500.0, 0.12, 0.05, 0.3, 0.15, 0.7, 0.1, 0.05, -0.03, 1000.0, 2000.0, 10000.0, 45.0,
        ],
        [0.4, -2.5, 1.2, -0.8],
    ),
    (
        [
            700.0, 0.05, -0.03, -0.5, 0.02, -1.2, -0.2, 0.1, 0.05, -500.0, 300.0, 25000.0, 70.0,
        ],
        [0.8, 1.0, -2.0, 3.0],
    ),
];

impl FmuAircraft for F16 {
    const EQUATIONS: Equations = Equations::FlatEuler;
    fn model() -> &'static Model<AircraftBinding> {
        f16()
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
    fn generic_points() -> Vec<(F16, [f64; 13], [f64; 4])> {
        F16_GENERIC
            .iter()
            .zip(GENERIC_XCG)
            .map(|((x, u), xcg)| (generic_f16(xcg), *x, *u))
            .collect()
    }
}

/// The c.g. positions of the generic F-16 points.
const GENERIC_XCG: [f64; 2] = [0.3, 0.32];

fn generic_f16(xcg: f64) -> F16 {
    F16::new()
        .with_xcg(xcg)
        .expect("a generic c.g. inside the data")
}

impl FmuAircraft for Transport {
    const EQUATIONS: Equations = Equations::FlatEuler;
    fn model() -> &'static Model<AircraftBinding> {
        transport()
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
    fn generic_points() -> Vec<(Transport, [f64; 6], [f64; 2])> {
        vec![
            (
                Transport::new(),
                [500.0, 0.08, 0.1, 0.02, 5000.0, 100.0],
                [0.3, -3.0],
            ),
            (
                Transport::new().with_config(TransportConfig::Landing),
                [350.0, 0.15, 0.05, -0.01, 1000.0, -50.0],
                [0.6, -6.0],
            ),
        ]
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
        f16_round()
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
    fn generic_points() -> Vec<(Self, [f64; 15], [f64; 4])> {
        let places = [(37.0, -122.0), (-20.0, 45.0)];
        F16_GENERIC
            .iter()
            .zip(places)
            .map(|((x, u), (lat, lon))| {
                let a = RoundEarth::new(generic_f16(0.3));
                let x = a
                    .state_from_flat(x, lat, lon, 0.0)
                    .expect("a generic point is a valid flat state");
                (a, x, *u)
            })
            .collect()
    }
}

// ---- the three models: each table with its dependency pattern ----

const AIRCRAFT_ABOUT: &str =
    "Values are in the book's units (declared in modelDescription.xml with their SI \
    factors); angles in rad are displayed in degrees. With <code>initial.trim_at_start</code> \
    on (the default) the aircraft is trimmed wings-level at the initial condition during \
    initialization; inputs the master has not set take the trimmed controls, which are \
    also output as <code>trim.*</code>. The flight ends (fmi2DoStep returns fmi2Discard, \
    fmi2Terminated is true, fmi2LastSuccessfulTime the end time) on ground contact and, if \
    <code>solver.stop_on_envelope_exit</code> is on, on leaving the data envelope.";

/// The model `identifier` described by `description`, its table built from the spec and the
/// data envelope `table` gives, made once in `cell`. (A lazily computed constant: immutable once
/// built, shared by all instances; there is no mutable global state.)
fn aircraft_model(
    cell: &'static OnceLock<Model<AircraftBinding>>,
    identifier: &'static str,
    description: &'static str,
    table: impl FnOnce() -> (TableSpec, Vec<EnvelopeLimit>, Pattern),
) -> &'static Model<AircraftBinding> {
    cell.get_or_init(|| {
        let id = Identity {
            identifier,
            description,
            about: AIRCRAFT_ABOUT,
            model_exchange: true,
        };
        let (spec, envelope, pattern) = table();
        let names = (spec.states, spec.controls);
        let variables = build(&spec, &envelope, &pattern);
        Model::new(id, variables, names, DEFAULT_STEP_SIZE_S)
    })
}

/// The F-16 model.
pub fn f16() -> &'static Model<AircraftBinding> {
    static M: OnceLock<Model<AircraftBinding>> = OnceLock::new();
    let about = "Stevens & Lewis nonlinear F-16 (NASA TP-1538 aerodynamics), flat Earth, 6-DOF + \
        engine lag; units of the book (ft, lbf, slug, rad; surfaces in deg) declared with SI factors";
    let envelope = || F16::new().envelope().to_vec();
    aircraft_model(&M, "F16", about, || {
        (f16_spec(), envelope(), pattern::<F16>())
    })
}

/// The transport model.
pub fn transport() -> &'static Model<AircraftBinding> {
    static M: OnceLock<Model<AircraftBinding>> = OnceLock::new();
    let about = "Stevens & Lewis generic transport aircraft, longitudinal 3-DOF with analytic \
        aerodynamics; units of the book (ft, lbf, rad; elevator in deg) declared with SI factors";
    let envelope = || Transport::new().envelope().to_vec();
    aircraft_model(&M, "Transport", about, || {
        (transport_spec(), envelope(), pattern::<Transport>())
    })
}

/// The F-16 over the round, rotating Earth.
pub fn f16_round() -> &'static Model<AircraftBinding> {
    static M: OnceLock<Model<AircraftBinding>> = OnceLock::new();
    let about =
        "Stevens & Lewis nonlinear F-16 over the round, rotating WGS-84 Earth (J2 gravity; \
        ECI position, body velocity relative to the Earth, attitude quaternion); same aerodynamics \
        and engine as F16; outputs geodetic latitude, longitude, height, NED velocity and Euler \
        angles";
    let envelope = || {
        acsim::round_earth::RoundEarth::new(F16::new())
            .envelope()
            .to_vec()
    };
    aircraft_model(&M, "F16Round", about, || {
        let pattern = pattern::<acsim::round_earth::RoundEarth<F16>>();
        (f16_round_spec(), envelope(), pattern)
    })
}
