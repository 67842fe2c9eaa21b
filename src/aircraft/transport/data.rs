//! Transport-aircraft data: file format (TOML, serde), validation, embedded data set.

use std::sync::{Arc, OnceLock};

use serde::Deserialize;

use crate::error::DataError;

/// The embedded data file (`data/transport.toml`).
pub const EMBEDDED_TRANSPORT_TOML: &str = include_str!("../../../data/transport.toml");

/// Constants of TRANSP (book units).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TransportConstants {
    /// Wing area, ft².
    pub wing_area_ft2: f64,
    /// Mean chord, ft.
    pub mean_chord_ft: f64,
    /// Mass, slug.
    pub mass_slug: f64,
    /// Pitch inertia, slug·ft².
    pub iyy_slug_ft2: f64,
    /// Static thrust at full throttle, lbf.
    pub static_thrust_lbf: f64,
    /// Thrust change with airspeed, lbf per ft/s.
    pub dthrust_dv_lbf_per_fps: f64,
    /// Thrust line offset below the c.g. (pitching moment arm), ft.
    pub thrust_offset_ft: f64,
    /// Induced-drag factor (CD = CD0 + CDCLS·CL²).
    pub cdcls: f64,
    /// Lift-curve slope, 1/deg.
    pub cla_per_deg: f64,
    /// Pitch stiffness, 1/deg.
    pub cma_per_deg: f64,
    /// Elevator power, 1/deg.
    pub cmde_per_deg: f64,
    /// Pitch damping, 1/rad.
    pub cmq_per_rad: f64,
    /// α-dot damping, 1/rad.
    pub cmadot_per_rad: f64,
    /// α-dot lift, 1/rad.
    pub cladot_per_rad: f64,
    /// Gravity, ft/s².
    pub g_fps2: f64,
}

/// Configuration-dependent coefficients (clean or landing).
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TransportConfigData {
    /// Lift at zero α.
    pub cl0: f64,
    /// Zero-lift drag.
    pub cd0: f64,
    /// Pitching moment at zero α.
    pub cm0: f64,
    /// Gear drag increment.
    pub dcdg: f64,
    /// Gear pitching-moment increment.
    pub dcmg: f64,
}

/// Envelope limits `[min, max]`.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TransportEnvelopeData {
    /// Angle of attack, deg.
    pub alpha_deg: [f64; 2],
    /// Throttle, 0..1.
    pub throttle: [f64; 2],
    /// Elevator, deg.
    pub elevator_deg: [f64; 2],
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Meta {
    #[allow(dead_code)]
    name: String,
    #[allow(dead_code)]
    source: Option<String>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Atmosphere {
    rho0_slug_per_ft3: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Configs {
    clean: TransportConfigData,
    landing: TransportConfigData,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct TransportFile {
    #[allow(dead_code)]
    meta: Meta,
    constants: TransportConstants,
    atmosphere: Atmosphere,
    configs: Configs,
    envelope: TransportEnvelopeData,
}

/// The validated transport data set.
#[derive(Debug, Clone, PartialEq)]
pub struct TransportData {
    /// Constants.
    pub constants: TransportConstants,
    /// Sea-level density, slug/ft³.
    pub rho0_slug_per_ft3: f64,
    /// Clean configuration.
    pub clean: TransportConfigData,
    /// Landing configuration.
    pub landing: TransportConfigData,
    /// Data envelope.
    pub envelope: TransportEnvelopeData,
}

impl TransportData {
    /// The embedded data (parsed once per process).
    pub fn embedded() -> Arc<TransportData> {
        static DATA: OnceLock<Arc<TransportData>> = OnceLock::new();
        DATA.get_or_init(|| {
            Arc::new(
                TransportData::from_toml_str(EMBEDDED_TRANSPORT_TOML)
                    .expect("the embedded transport data is validated by the test suite"),
            )
        })
        .clone()
    }

    /// Parse and validate data in the format of `data/transport.toml`.
    pub fn from_toml_str(text: &str) -> Result<TransportData, DataError> {
        let f: TransportFile = crate::error::parse_toml(text)?;
        let c = &f.constants;
        let named = [
            ("wing_area_ft2", c.wing_area_ft2, true),
            ("mean_chord_ft", c.mean_chord_ft, true),
            ("mass_slug", c.mass_slug, true),
            ("iyy_slug_ft2", c.iyy_slug_ft2, true),
            ("g_fps2", c.g_fps2, true),
            ("static_thrust_lbf", c.static_thrust_lbf, false),
            ("dthrust_dv_lbf_per_fps", c.dthrust_dv_lbf_per_fps, false),
            ("thrust_offset_ft", c.thrust_offset_ft, false),
            ("cdcls", c.cdcls, false),
            ("cla_per_deg", c.cla_per_deg, false),
            ("cma_per_deg", c.cma_per_deg, false),
            ("cmde_per_deg", c.cmde_per_deg, false),
            ("cmq_per_rad", c.cmq_per_rad, false),
            ("cmadot_per_rad", c.cmadot_per_rad, false),
            ("cladot_per_rad", c.cladot_per_rad, false),
            ("rho0_slug_per_ft3", f.atmosphere.rho0_slug_per_ft3, true),
        ];
        for (name, value, must_be_positive) in named {
            if !value.is_finite() {
                return Err(DataError::NonFinite {
                    location: format!("constants.{name}"),
                    value,
                });
            }
            if must_be_positive && value <= 0.0 {
                return Err(DataError::InvalidConstant {
                    name: name.into(),
                    value,
                    problem: "must be positive".into(),
                });
            }
        }
        for (name, cfg) in [("clean", &f.configs.clean), ("landing", &f.configs.landing)] {
            for (k, v) in [
                ("cl0", cfg.cl0),
                ("cd0", cfg.cd0),
                ("cm0", cfg.cm0),
                ("dcdg", cfg.dcdg),
                ("dcmg", cfg.dcmg),
            ] {
                if !v.is_finite() {
                    return Err(DataError::NonFinite {
                        location: format!("configs.{name}.{k}"),
                        value: v,
                    });
                }
            }
        }
        Ok(TransportData {
            constants: f.constants,
            rho0_slug_per_ft3: f.atmosphere.rho0_slug_per_ft3,
            clean: f.configs.clean,
            landing: f.configs.landing,
            envelope: f.envelope,
        })
    }
}
