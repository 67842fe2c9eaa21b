//! Dryden continuous random turbulence (MIL-F-8785C §3.7.2, MIL-HDBK-1797 forming filters),
//! seeded, deterministic, with a plain-data state.
//!
//! # Model
//!
//! Turbulence is a frozen random field flown through at the true airspeed `V` (Taylor's
//! hypothesis), so a spatial frequency Ω (rad/ft) is felt at ω = ΩV (rad/s). The Dryden
//! spectra of MIL-F-8785C, written in ω, *one-sided* (σ² = ∫₀^∞ Φ(ω) dω):
//!
//! - `Φ_u(ω) = σ_u² (2 L_u / (π V)) / (1 + (L_u ω / V)²)` ([`dryden_psd_u`]),
//! - `Φ_v(ω) = σ_v² (L_v / (π V)) (1 + 3 (L_v ω / V)²) / (1 + (L_v ω / V)²)²` ([`dryden_psd_v`]),
//! - `Φ_w(ω)` as `Φ_v` with `L_w`, `σ_w` ([`dryden_psd_w`]).
//!
//! The angular gusts follow the MIL-HDBK-1797 forming filters (also MATLAB's Dryden block):
//! `H_p(s) = σ_w √(0.8/V) (π/4b)^{1/6} / (L_w^{1/3} (1 + 4b s/(πV)))`,
//! `H_q(s) = (s/V) / (1 + 4b s/(πV)) · H_w(s)` and `H_r(s) = −(s/V) / (1 + 3b s/(πV)) · H_v(s)`
//! (the MIL-F-8785C signs, `q_g = ∂w_g/∂x`, `r_g = −∂v_g/∂x`), with `b` the wingspan.
//!
//! # Intensities and scale lengths (MIL-F-8785C §3.7.2; Figs. 7, 10, 11)
//!
//! - Low altitude, `h ≤ 1000 ft` (Figs. 10, 11): `L_w = h`, `L_u = L_v = h / (0.177 + 0.000823 h)^1.2`,
//!   `σ_w = 0.1 W20` with the wind at 20 ft `W20` = 15, 30, 45 kt (light, moderate, severe),
//!   `σ_u = σ_v = σ_w / (0.177 + 0.000823 h)^0.4`. These formulas are singular at the ground,
//!   so `h` is clamped to ≥ 10 ft (as JSBSim and MATLAB do).
//! - High altitude, `h ≥ 2000 ft`: `L_u = L_v = L_w = 1750 ft` and `σ_u = σ_v = σ_w` read from the
//!   probability-of-exceedance chart (MIL-F-8785C Fig. 7) on the curves 10⁻² (light), 10⁻³
//!   (moderate) and 10⁻⁵ (severe); see [`HIGH_ALTITUDE_ALT_FT`].
//! - In between, each σ and L is interpolated linearly in `h` from its low-altitude value at
//!   1000 ft to its high-altitude value at 2000 ft. (At 1000 ft the low-altitude model has
//!   `σ_u = σ_w` and `L_u = L_w = 1000 ft`, since 0.177 + 0.823 = 1.) MATLAB interpolates the
//!   outputs of two filter sets instead; interpolating the parameters keeps one set of states
//!   and is continuous at both ends.
//!
//! MIL-F-8785C states the low-altitude components along the mean-wind axes; the mean wind is
//! not an input here, so all components are taken along body axes (u along x, v along y, w
//! along z, the usual simplification when the airspeed vector is near body x).
//!
//! # Discretization
//!
//! Each forming filter is realized in state space `ẋ = A x + G n` (n unit white noise) with
//! states scaled so that the gust is `σ · (C x)` and the stationary state covariance does not
//! depend on `V` or `L`. Over a step `dt` the filter is discretized *exactly* for continuous
//! white noise: `x_{k+1} = Φ x_k + L_d ε_k`, `Φ = e^{A dt}`,
//! `L_d L_dᵀ = Q_d = ∫₀^dt e^{Aτ} G Gᵀ e^{Aᵀτ} dτ` (Van Loan's matrix-exponential method for the
//! three-state vertical and lateral channels, the closed form for the first-order ones), with
//! `ε_k` independent standard normals. The samples then have exactly the autocovariance of the
//! continuous process at lags `k dt`, so the sampled spectrum is the continuous PSD folded at
//! Nyquist (no Euler or Tustin warping, any `dt` stable). `V` and `h` may change every step:
//! σ and L are recomputed from the current values. The discrete matrices (two 6×6 matrix
//! exponentials, ≈ 2 µs) are computed for `V` and the three L snapped to a logarithmic grid
//! of 0.1 % ([`FILTER_GRID`]) and cached: in flight `V` changes a little every step, and
//! without the grid every step would pay for them. The snap moves each filter's corner
//! frequency by at most 0.05 %, far below the spectra's statistical scatter; it is a function
//! of the current inputs only, so replays from a saved state stay bit-exact.
//!
//! # Randomness and state
//!
//! The normals come from a xoshiro256++ generator seeded through SplitMix64 (Blackman & Vigna),
//! with Marsaglia's polar method; its second normal is cached in the state. Everything that
//! evolves — filter states, generator words, the cached normal and the last output — is the
//! plain-data [`DrydenState`], which round-trips bit-exactly through [`DrydenState::to_words`]
//! and [`DrydenState::from_words`].
//!
//! Sources: MIL-F-8785C (1980) §3.7; MIL-HDBK-1797 (1997); J. Yeager, *Implementation
//! and Testing of Turbulence Models for the F18-HARV Simulation*, NASA CR-1998-206937.

mod dryden;
mod filters;
mod scales;
mod state;

use crate::names::{self, Named, UnknownName};

pub use dryden::Dryden;
pub use filters::FILTER_GRID;
use scales::FPS_PER_KT;
pub use scales::{
    dryden_psd_u, dryden_psd_v, dryden_psd_w, dryden_scales, dryden_sigma_p_rps, DrydenScales,
    HIGH_ALTITUDE_ALT_FT, HIGH_ALTITUDE_LENGTH_FT, HIGH_ALTITUDE_LIGHT_FPS, HIGH_ALTITUDE_LIMIT_FT,
    HIGH_ALTITUDE_MODERATE_FPS, HIGH_ALTITUDE_SEVERE_FPS, LOW_ALTITUDE_LIMIT_FT, MIN_ALTITUDE_FT,
};
pub use state::{DrydenState, STATE_TAG, STATE_WORDS};

/// Gust velocities and angular rates along body axes (the type every model takes).
pub use crate::earth::air::Gust;

pub use crate::error::TurbulenceError;

fn check(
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
