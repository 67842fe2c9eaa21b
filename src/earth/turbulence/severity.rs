//! Turbulence severity (MIL-F-8785C §3.7.2) and the input check the turbulence models share.

use crate::error::TurbulenceError;
use crate::names::{self, Named, UnknownName};

/// One knot in ft/s: 1852 m per hour, 0.3048 m per ft (both exact by definition).
pub(crate) const FPS_PER_KT: f64 = 1852.0 / 0.3048 / 3600.0;

/// Altitude breakpoints of the MIL-F-8785C Fig. 7 intensity chart, ft.
///
/// The curve values below are those tabulated from the chart in JSBSim's
/// `src/models/atmosphere/FGWinds.cpp` (`POE_Table`, "Figure 7 from p. 49 of MIL-F-8785C"); the
/// same curves are used by MATLAB's Dryden block. Outside 500–80 000 ft the end values hold.
pub const HIGH_ALTITUDE_ALT_FT: [f64; 12] = [
    500.0, 1750.0, 3750.0, 7500.0, 15000.0, 25000.0, 35000.0, 45000.0, 55000.0, 65000.0, 75000.0,
    80000.0,
];
/// RMS intensity (ft/s) on the 10⁻² probability-of-exceedance curve ("light").
pub const HIGH_ALTITUDE_LIGHT_FPS: [f64; 12] =
    [6.6, 6.9, 7.4, 6.7, 4.6, 2.7, 0.4, 0.0, 0.0, 0.0, 0.0, 0.0];
/// RMS intensity (ft/s) on the 10⁻³ probability-of-exceedance curve ("moderate").
pub const HIGH_ALTITUDE_MODERATE_FPS: [f64; 12] =
    [8.6, 9.6, 10.6, 10.1, 8.0, 6.6, 5.0, 4.2, 2.7, 0.0, 0.0, 0.0];
/// RMS intensity (ft/s) on the 10⁻⁵ probability-of-exceedance curve ("severe").
pub const HIGH_ALTITUDE_SEVERE_FPS: [f64; 12] = [
    15.6, 17.6, 23.0, 23.6, 22.1, 20.0, 16.0, 15.1, 12.1, 7.9, 6.2, 5.1,
];

pub(super) fn check(
    name: &'static str,
    value: f64,
    ok: bool,
    problem: &'static str,
) -> Result<(), TurbulenceError> {
    if ok {
        Ok(())
    } else {
        Err(TurbulenceError::InvalidInput {
            name,
            value,
            problem,
        })
    }
}

/// Turbulence severity: the low-altitude wind at 20 ft and the high-altitude
/// probability-of-exceedance curve (MIL-F-8785C §3.7.2, Fig. 7).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Severity {
    /// No turbulence: gusts are zero and the state does not advance.
    None,
    /// W20 = 15 kt; 10⁻² exceedance curve.
    Light,
    /// W20 = 30 kt; 10⁻³ exceedance curve.
    Moderate,
    /// W20 = 45 kt; 10⁻⁵ exceedance curve.
    Severe,
}

impl Severity {
    /// The severities by name and FMU code (`turbulence.severity`): the one table the CLI,
    /// the FMU and Python parse from.
    pub const TABLE: [Named<Severity>; 4] = [
        Named {
            name: "none",
            code: 0,
            value: Severity::None,
            description: "calm air",
        },
        Named {
            name: "light",
            code: 1,
            value: Severity::Light,
            description: "light (W20 = 15 kt; 1e-2 exceedance aloft)",
        },
        Named {
            name: "moderate",
            code: 2,
            value: Severity::Moderate,
            description: "moderate (W20 = 30 kt; 1e-3)",
        },
        Named {
            name: "severe",
            code: 3,
            value: Severity::Severe,
            description: "severe (W20 = 45 kt; 1e-5)",
        },
    ];

    /// Parse `none`, `light`, `moderate` or `severe` (ASCII case-insensitive).
    pub fn from_name(name: &str) -> Result<Self, TurbulenceError> {
        names::by_name(&Self::TABLE, "severity", &name.to_ascii_lowercase())
            .map(|r| r.value)
            .map_err(|_| TurbulenceError::UnknownSeverity {
                name: name.to_string(),
            })
    }

    /// The severity with FMU code `code` ([`Severity::TABLE`]).
    pub fn from_code(code: i64) -> Result<Self, UnknownName> {
        names::by_code(&Self::TABLE, "turbulence severity", code).map(|r| r.value)
    }

    /// The lower-case name accepted by [`Severity::from_name`].
    pub fn name(self) -> &'static str {
        Self::TABLE[self as usize].name
    }

    /// Wind speed at 20 ft, W20, ft/s (MIL-F-8785C: 15, 30, 45 kt).
    pub fn wind_at_20ft_fps(self) -> f64 {
        let kt = match self {
            Severity::None => 0.0,
            Severity::Light => 15.0,
            Severity::Moderate => 30.0,
            Severity::Severe => 45.0,
        };
        kt * FPS_PER_KT
    }

    /// High-altitude RMS intensity σ (all three components), ft/s, from the Fig. 7 curve
    /// (linear in altitude between the tabulated points, end values held outside).
    pub fn high_altitude_sigma_fps(self, alt_ft: f64) -> f64 {
        let curve = match self {
            Severity::None => return 0.0,
            Severity::Light => &HIGH_ALTITUDE_LIGHT_FPS,
            Severity::Moderate => &HIGH_ALTITUDE_MODERATE_FPS,
            Severity::Severe => &HIGH_ALTITUDE_SEVERE_FPS,
        };
        let x = &HIGH_ALTITUDE_ALT_FT;
        if alt_ft <= x[0] {
            return curve[0];
        }
        for i in 1..x.len() {
            if alt_ft <= x[i] {
                let f = (alt_ft - x[i - 1]) / (x[i] - x[i - 1]);
                return curve[i - 1] + f * (curve[i] - curve[i - 1]);
            }
        }
        curve[x.len() - 1]
    }
}

impl core::str::FromStr for Severity {
    type Err = TurbulenceError;

    fn from_str(name: &str) -> Result<Severity, TurbulenceError> {
        Severity::from_name(name)
    }
}
