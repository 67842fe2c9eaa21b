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

use nalgebra::SMatrix;
use thiserror::Error;

/// One knot in ft/s: 1852 m per hour, 0.3048 m per ft (both exact by definition).
const FPS_PER_KT: f64 = 1852.0 / 0.3048 / 3600.0;

/// Below this altitude the low-altitude formulas are used.
pub const LOW_ALTITUDE_LIMIT_FT: f64 = 1000.0;
/// Above this altitude the high-altitude model is used.
pub const HIGH_ALTITUDE_LIMIT_FT: f64 = 2000.0;
/// The low-altitude formulas are evaluated at no less than this height (they are singular at
/// h = 0).
pub const MIN_ALTITUDE_FT: f64 = 10.0;
/// Scale length of all three components above 2000 ft (MIL-F-8785C §3.7.2.1).
pub const HIGH_ALTITUDE_LENGTH_FT: f64 = 1750.0;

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

/// A problem with turbulence inputs or a saved turbulence state.
#[derive(Debug, Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum TurbulenceError {
    /// A severity name that is not one of `none`, `light`, `moderate`, `severe`.
    #[error("turbulence: unknown severity `{name}` (expected none, light, moderate or severe)")]
    UnknownSeverity {
        /// The name that was given.
        name: String,
    },
    /// An input (span, step, airspeed, altitude) is NaN, infinite or out of range.
    #[error("turbulence: `{name}` = {value} is invalid: {problem}")]
    InvalidInput {
        /// The input's name, with its unit (`dt_s`, `vt_fps`, …).
        name: &'static str,
        /// Its value.
        value: f64,
        /// Why it is rejected.
        problem: &'static str,
    },
    /// A saved state has the wrong number of words.
    #[error("turbulence state: {found} words, expected {expected}")]
    StateLength {
        /// The length of a Dryden state.
        expected: usize,
        /// The length given.
        found: usize,
    },
    /// A saved state does not start with the Dryden state tag (wrong data or version).
    #[error(
        "turbulence state: word 0 is {found:#018x}, not the Dryden state tag {expected:#018x}"
    )]
    StateTag {
        /// The tag of this format.
        expected: u64,
        /// The word found.
        found: u64,
    },
    /// A saved filter state, cached normal or output is NaN or infinite.
    #[error("turbulence state: word {index} (`{name}`) is not finite ({value})")]
    NonFiniteState {
        /// Index of the word.
        index: usize,
        /// What the word holds.
        name: &'static str,
        /// Its value as f64.
        value: f64,
    },
    /// A saved state is otherwise inconsistent (all-zero generator, bad flag).
    #[error("turbulence state: {problem}")]
    InvalidState {
        /// What is wrong.
        problem: &'static str,
    },
}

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
    /// Parse `none`, `light`, `moderate` or `severe` (ASCII case-insensitive).
    pub fn from_name(name: &str) -> Result<Self, TurbulenceError> {
        match name.to_ascii_lowercase().as_str() {
            "none" => Ok(Severity::None),
            "light" => Ok(Severity::Light),
            "moderate" => Ok(Severity::Moderate),
            "severe" => Ok(Severity::Severe),
            _ => Err(TurbulenceError::UnknownSeverity {
                name: name.to_string(),
            }),
        }
    }

    /// The lower-case name accepted by [`Severity::from_name`].
    pub fn name(self) -> &'static str {
        match self {
            Severity::None => "none",
            Severity::Light => "light",
            Severity::Moderate => "moderate",
            Severity::Severe => "severe",
        }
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

/// Dryden intensities and scale lengths at one altitude.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DrydenScales {
    /// RMS longitudinal gust σ_u, ft/s.
    pub sigma_u_fps: f64,
    /// RMS lateral gust σ_v, ft/s.
    pub sigma_v_fps: f64,
    /// RMS vertical gust σ_w, ft/s.
    pub sigma_w_fps: f64,
    /// Longitudinal scale length L_u, ft.
    pub length_u_ft: f64,
    /// Lateral scale length L_v, ft.
    pub length_v_ft: f64,
    /// Vertical scale length L_w, ft.
    pub length_w_ft: f64,
}

fn low_altitude_scales(severity: Severity, alt_ft: f64) -> DrydenScales {
    let h = alt_ft.max(MIN_ALTITUDE_FT);
    let k = 0.177 + 0.000823 * h;
    let sigma_w = 0.1 * severity.wind_at_20ft_fps();
    let sigma_uv = sigma_w / k.powf(0.4);
    let length_uv = h / k.powf(1.2);
    DrydenScales {
        sigma_u_fps: sigma_uv,
        sigma_v_fps: sigma_uv,
        sigma_w_fps: sigma_w,
        length_u_ft: length_uv,
        length_v_ft: length_uv,
        length_w_ft: h,
    }
}

fn high_altitude_scales(severity: Severity, alt_ft: f64) -> DrydenScales {
    let sigma = severity.high_altitude_sigma_fps(alt_ft);
    DrydenScales {
        sigma_u_fps: sigma,
        sigma_v_fps: sigma,
        sigma_w_fps: sigma,
        length_u_ft: HIGH_ALTITUDE_LENGTH_FT,
        length_v_ft: HIGH_ALTITUDE_LENGTH_FT,
        length_w_ft: HIGH_ALTITUDE_LENGTH_FT,
    }
}

/// MIL-F-8785C intensities and scale lengths at altitude `alt_ft` (see the module docs for
/// the three altitude bands). Error if `alt_ft` is not finite.
pub fn dryden_scales(severity: Severity, alt_ft: f64) -> Result<DrydenScales, TurbulenceError> {
    check("alt_ft", alt_ft, alt_ft.is_finite(), "must be finite")?;
    Ok(if alt_ft <= LOW_ALTITUDE_LIMIT_FT {
        low_altitude_scales(severity, alt_ft)
    } else if alt_ft >= HIGH_ALTITUDE_LIMIT_FT {
        high_altitude_scales(severity, alt_ft)
    } else {
        let lo = low_altitude_scales(severity, LOW_ALTITUDE_LIMIT_FT);
        let hi = high_altitude_scales(severity, HIGH_ALTITUDE_LIMIT_FT);
        let f = (alt_ft - LOW_ALTITUDE_LIMIT_FT) / (HIGH_ALTITUDE_LIMIT_FT - LOW_ALTITUDE_LIMIT_FT);
        let mix = |a: f64, b: f64| a + f * (b - a);
        DrydenScales {
            sigma_u_fps: mix(lo.sigma_u_fps, hi.sigma_u_fps),
            sigma_v_fps: mix(lo.sigma_v_fps, hi.sigma_v_fps),
            sigma_w_fps: mix(lo.sigma_w_fps, hi.sigma_w_fps),
            length_u_ft: mix(lo.length_u_ft, hi.length_u_ft),
            length_v_ft: mix(lo.length_v_ft, hi.length_v_ft),
            length_w_ft: mix(lo.length_w_ft, hi.length_w_ft),
        }
    })
}

/// One-sided Dryden PSD of the longitudinal gust, (ft/s)² per rad/s:
/// `Φ_u(ω) = σ² (2L/(πV)) / (1 + (Lω/V)²)`, so that `∫₀^∞ Φ_u dω = σ²`.
pub fn dryden_psd_u(omega_rps: f64, vt_fps: f64, length_ft: f64, sigma_fps: f64) -> f64 {
    let x = length_ft * omega_rps / vt_fps;
    sigma_fps * sigma_fps * 2.0 * length_ft / (std::f64::consts::PI * vt_fps) / (1.0 + x * x)
}

/// One-sided Dryden PSD of the lateral gust, (ft/s)² per rad/s:
/// `Φ_v(ω) = σ² (L/(πV)) (1 + 3(Lω/V)²) / (1 + (Lω/V)²)²` (MIL-F-8785C, `L = L_v`).
pub fn dryden_psd_v(omega_rps: f64, vt_fps: f64, length_ft: f64, sigma_fps: f64) -> f64 {
    let x2 = (length_ft * omega_rps / vt_fps).powi(2);
    sigma_fps * sigma_fps * length_ft / (std::f64::consts::PI * vt_fps) * (1.0 + 3.0 * x2)
        / ((1.0 + x2) * (1.0 + x2))
}

/// One-sided Dryden PSD of the vertical gust, (ft/s)² per rad/s: the form of
/// [`dryden_psd_v`] with `L = L_w`, `σ = σ_w`.
pub fn dryden_psd_w(omega_rps: f64, vt_fps: f64, length_ft: f64, sigma_fps: f64) -> f64 {
    dryden_psd_v(omega_rps, vt_fps, length_ft, sigma_fps)
}

/// RMS roll gust σ_p, rad/s: the integral of the MIL-HDBK-1797 `p_g` spectrum,
/// `σ_p² = σ_w² · 0.1 π² (π L_w/(4b))^{1/3} / (b L_w)`.
pub fn dryden_sigma_p_rps(sigma_w_fps: f64, length_w_ft: f64, span_ft: f64) -> f64 {
    let pi = std::f64::consts::PI;
    sigma_w_fps
        * (0.1 * pi * pi * (pi * length_w_ft / (4.0 * span_ft)).cbrt() / (span_ft * length_w_ft))
            .sqrt()
}

/// Gust velocities and angular rates along body axes (the type every model takes).
pub use crate::airframe::Gust;

/// SplitMix64 step (Steele, Lea & Flood 2014), used only to expand a seed.
fn splitmix64(x: &mut u64) -> u64 {
    *x = x.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *x;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// xoshiro256++ (Blackman & Vigna 2018).
fn xoshiro_next(s: &mut [u64; 4]) -> u64 {
    let result = s[0].wrapping_add(s[3]).rotate_left(23).wrapping_add(s[0]);
    let t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = s[3].rotate_left(45);
    result
}

/// Number of `u64` words of a saved [`DrydenState`].
pub const STATE_WORDS: usize = 21;
/// First word of a saved state ("DRYDEN" + format version 1).
pub const STATE_TAG: u64 = 0x4452_5944_454E_0001;

/// Names of the f64 words from index 6 on, for error messages.
const F64_WORD_NAMES: [&str; 15] = [
    "cached_normal",
    "u_state",
    "p_state",
    "v_state[0]",
    "v_state[1]",
    "v_state[2]",
    "w_state[0]",
    "w_state[1]",
    "w_state[2]",
    "u_g_fps",
    "v_g_fps",
    "w_g_fps",
    "p_g_rps",
    "q_g_rps",
    "r_g_rps",
];

/// Everything of a [`Dryden`] generator that evolves: the normalized filter states, the
/// random generator and the last output. Plain data; see [`DrydenState::to_words`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DrydenState {
    rng: [u64; 4],
    cached_normal: Option<f64>,
    /// Longitudinal shape state (unit variance).
    u: f64,
    /// Roll shape state (unit variance).
    p: f64,
    /// Lateral channel: two Dryden states and the `r_g` lag.
    v: [f64; 3],
    /// Vertical channel: two Dryden states and the `q_g` lag.
    w: [f64; 3],
    gust: Gust,
}

impl DrydenState {
    /// The state at rest, with the generator seeded from `seed` through SplitMix64.
    pub fn seeded(seed: u64) -> Self {
        let mut x = seed;
        let rng = [
            splitmix64(&mut x),
            splitmix64(&mut x),
            splitmix64(&mut x),
            splitmix64(&mut x),
        ];
        DrydenState {
            rng,
            cached_normal: None,
            u: 0.0,
            p: 0.0,
            v: [0.0; 3],
            w: [0.0; 3],
            gust: Gust::ZERO,
        }
    }

    /// The state as [`STATE_WORDS`] words, f64 values as their IEEE bits:
    /// `[tag, rng0..rng3, has_cached_normal (0|1), cached_normal, u, p, v0..v2, w0..w2,
    /// u_g, v_g, w_g, p_g, q_g, r_g]`.
    pub fn to_words(&self) -> Vec<u64> {
        let mut words = Vec::with_capacity(STATE_WORDS);
        words.push(STATE_TAG);
        words.extend_from_slice(&self.rng);
        words.push(u64::from(self.cached_normal.is_some()));
        let f = [
            self.cached_normal.unwrap_or(0.0),
            self.u,
            self.p,
            self.v[0],
            self.v[1],
            self.v[2],
            self.w[0],
            self.w[1],
            self.w[2],
            self.gust.velocity_body_fps[0],
            self.gust.velocity_body_fps[1],
            self.gust.velocity_body_fps[2],
            self.gust.rate_body_rps[0],
            self.gust.rate_body_rps[1],
            self.gust.rate_body_rps[2],
        ];
        words.extend(f.iter().map(|x| x.to_bits()));
        words
    }

    /// Restore a state saved by [`DrydenState::to_words`], bit for bit. Errors: wrong length,
    /// wrong tag, an all-zero generator, a flag other than 0/1, a non-finite value.
    pub fn from_words(words: &[u64]) -> Result<Self, TurbulenceError> {
        if words.len() != STATE_WORDS {
            return Err(TurbulenceError::StateLength {
                expected: STATE_WORDS,
                found: words.len(),
            });
        }
        if words[0] != STATE_TAG {
            return Err(TurbulenceError::StateTag {
                expected: STATE_TAG,
                found: words[0],
            });
        }
        let rng = [words[1], words[2], words[3], words[4]];
        if rng == [0; 4] {
            return Err(TurbulenceError::InvalidState {
                problem: "the xoshiro256++ words are all zero",
            });
        }
        let has_cached = match words[5] {
            0 => false,
            1 => true,
            _ => {
                return Err(TurbulenceError::InvalidState {
                    problem: "word 5 (has_cached_normal) must be 0 or 1",
                })
            }
        };
        let mut f = [0.0; 15];
        for (i, x) in f.iter_mut().enumerate() {
            *x = f64::from_bits(words[6 + i]);
            if !x.is_finite() {
                return Err(TurbulenceError::NonFiniteState {
                    index: 6 + i,
                    name: F64_WORD_NAMES[i],
                    value: *x,
                });
            }
        }
        Ok(DrydenState {
            rng,
            cached_normal: has_cached.then_some(f[0]),
            u: f[1],
            p: f[2],
            v: [f[3], f[4], f[5]],
            w: [f[6], f[7], f[8]],
            gust: Gust {
                velocity_body_fps: [f[9], f[10], f[11]],
                rate_body_rps: [f[12], f[13], f[14]],
            },
        })
    }

    /// The last output.
    pub fn gust(&self) -> Gust {
        self.gust
    }

    /// A standard normal by Marsaglia's polar method; the pair's second value is cached.
    fn normal(&mut self) -> f64 {
        if let Some(z) = self.cached_normal.take() {
            return z;
        }
        loop {
            let a = uniform_pm1(xoshiro_next(&mut self.rng));
            let b = uniform_pm1(xoshiro_next(&mut self.rng));
            let s = a * a + b * b;
            if s > 0.0 && s < 1.0 {
                let m = (-2.0 * s.ln() / s).sqrt();
                self.cached_normal = Some(b * m);
                return a * m;
            }
        }
    }
}

/// Uniform on [−1, 1) from the top 53 bits.
fn uniform_pm1(x: u64) -> f64 {
    ((x >> 11) as f64) * (2.0 / (1u64 << 53) as f64) - 1.0
}

/// Exact discretization of one first-order unit-variance channel `ẋ = −a x + √(2a) n`.
#[derive(Debug, Clone, Copy, PartialEq)]
struct FirstOrder {
    phi: f64,
    gain: f64,
}

impl FirstOrder {
    fn new(rate_per_s: f64, dt_s: f64) -> Self {
        let theta = rate_per_s * dt_s;
        FirstOrder {
            phi: (-theta).exp(),
            gain: (-(-2.0 * theta).exp_m1()).sqrt(),
        }
    }
}

/// Exact discretization of a three-state channel: the Dryden v/w shape filter (two states)
/// followed by the lag of the angular gust (`q_g` or `r_g`).
#[derive(Debug, Clone, Copy, PartialEq)]
struct ThirdOrder {
    phi: [[f64; 3]; 3],
    /// Lower-triangular factor of the discrete noise covariance.
    chol: [[f64; 3]; 3],
}

const SQRT3: f64 = 1.732_050_807_568_877_2;

/// Output row of the normalized Dryden v/w filter: `y = √3 z₁ + (1 − √3) z₂`, unit variance.
fn dryden_shape(x: &[f64; 3]) -> f64 {
    SQRT3 * x[0] + (1.0 - SQRT3) * x[1]
}

impl ThirdOrder {
    /// `a = V/L` (Dryden corner), `c = 1/T` of the angular lag (`πV/4b` or `πV/3b`).
    ///
    /// States: `ż₁ = −a z₁ + √a n`, `ż₂ = a (z₁ − z₂)`, `ξ̇ = c (y − ξ)` with
    /// `y = √3 z₁ + (1 − √3) z₂`; then `y` has the one-sided Dryden spectrum
    /// `(1/(πa)) (1 + 3ω²/a²)/(1 + ω²/a²)²` (unit variance), and `z` has the stationary
    /// covariance `[[1/2, 1/4], [1/4, 1/4]]` whatever `a`.
    fn new(a_per_s: f64, c_per_s: f64, dt_s: f64) -> Self {
        let (a, c) = (a_per_s, c_per_s);
        #[rustfmt::skip]
        let a_mat = SMatrix::<f64, 3, 3>::new(
            -a, 0.0, 0.0,
            a, -a, 0.0,
            c * SQRT3, c * (1.0 - SQRT3), -c,
        );
        let mut q = SMatrix::<f64, 3, 3>::zeros();
        q[(0, 0)] = a;
        // Van Loan (1978): exp([[−A, Q], [0, Aᵀ]] dt) = [[·, F12], [0, F22]],
        // Φ = F22ᵀ, Q_d = Φ F12.
        let mut m = SMatrix::<f64, 6, 6>::zeros();
        m.fixed_view_mut::<3, 3>(0, 0).copy_from(&(-a_mat * dt_s));
        m.fixed_view_mut::<3, 3>(0, 3).copy_from(&(q * dt_s));
        m.fixed_view_mut::<3, 3>(3, 3)
            .copy_from(&(a_mat.transpose() * dt_s));
        let e = m.exp();
        let phi = e.fixed_view::<3, 3>(3, 3).transpose();
        let qd = phi * e.fixed_view::<3, 3>(0, 3);
        let qd = (qd + qd.transpose()) * 0.5;
        ThirdOrder {
            phi: to_array(&phi),
            chol: cholesky_clamped(&to_array(&qd)),
        }
    }

    fn step(&self, x: &[f64; 3], e: &[f64; 3]) -> [f64; 3] {
        let mut out = [0.0; 3];
        for (i, o) in out.iter_mut().enumerate() {
            let mut s = 0.0;
            for j in 0..3 {
                s += self.phi[i][j] * x[j] + self.chol[i][j] * e[j];
            }
            *o = s;
        }
        out
    }
}

fn to_array(m: &SMatrix<f64, 3, 3>) -> [[f64; 3]; 3] {
    let mut out = [[0.0; 3]; 3];
    for (i, row) in out.iter_mut().enumerate() {
        for (j, v) in row.iter_mut().enumerate() {
            *v = m[(i, j)];
        }
    }
    out
}

/// Cholesky factor of a symmetric positive semi-definite 3×3 matrix; pivots that round-off
/// makes slightly negative (a nearly singular `Q_d` at tiny `dt`) are taken as zero.
fn cholesky_clamped(q: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    let mut l = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..=i {
            let s = q[i][j] - (0..j).map(|k| l[i][k] * l[j][k]).sum::<f64>();
            if i == j {
                l[i][i] = s.max(0.0).sqrt();
            } else if l[j][j] > 0.0 {
                l[i][j] = s / l[j][j];
            }
        }
    }
    l
}

/// Relative spacing of the logarithmic grid that `V` and the scale lengths are snapped to
/// for the cached discretization (see the module docs).
pub const FILTER_GRID: f64 = 1e-3;

/// `x` snapped to the logarithmic grid, and its grid index (the cache key).
fn snap(x: f64) -> (f64, i64) {
    let k = (x.ln() / FILTER_GRID).round();
    ((k * FILTER_GRID).exp(), k as i64)
}

/// The discrete filters for one `(dt, V, L_u, L_v, L_w)`.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Discrete {
    key: (u64, [i64; 4]),
    u: FirstOrder,
    p: FirstOrder,
    v: ThirdOrder,
    w: ThirdOrder,
}

/// A Dryden turbulence generator for one aircraft (wingspan) and one seed.
///
/// ```
/// use acsim::turbulence::{Dryden, Severity};
///
/// let mut a = Dryden::new(Severity::Moderate, 30.0, 7).unwrap();
/// let mut b = a;
/// for _ in 0..100 {
///     let g = a.step(0.01, 600.0, 10_000.0).unwrap();
///     assert_eq!(g, b.step(0.01, 600.0, 10_000.0).unwrap());
/// }
/// assert!(a.gust().velocity_body_fps[2].abs() > 0.0);
/// ```
#[derive(Debug, Clone, Copy)]
pub struct Dryden {
    severity: Severity,
    span_ft: f64,
    seed: u64,
    state: DrydenState,
    /// Derived from the last step's inputs; not part of the state.
    cache: Option<Discrete>,
}

impl PartialEq for Dryden {
    /// Configuration and state; the cached discretization is derived data and is ignored.
    fn eq(&self, other: &Self) -> bool {
        self.severity == other.severity
            && self.span_ft.to_bits() == other.span_ft.to_bits()
            && self.seed == other.seed
            && self.state == other.state
    }
}

impl Dryden {
    /// A generator at rest (zero filter states). `span_ft` is the wingspan b (F-16: 30 ft);
    /// error if it is not finite and positive.
    pub fn new(severity: Severity, span_ft: f64, seed: u64) -> Result<Self, TurbulenceError> {
        check(
            "span_ft",
            span_ft,
            span_ft.is_finite() && span_ft > 0.0,
            "the wingspan must be finite and positive",
        )?;
        Ok(Dryden {
            severity,
            span_ft,
            seed,
            state: DrydenState::seeded(seed),
            cache: None,
        })
    }

    /// The severity.
    pub fn severity(&self) -> Severity {
        self.severity
    }

    /// The wingspan b, ft.
    pub fn span_ft(&self) -> f64 {
        self.span_ft
    }

    /// The seed given to [`Dryden::new`].
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// Back to the state of [`Dryden::new`].
    pub fn reset(&mut self) {
        self.state = DrydenState::seeded(self.seed);
    }

    /// The last output ([`Gust::ZERO`] before the first step).
    pub fn gust(&self) -> Gust {
        self.state.gust
    }

    /// The evolving state (plain data).
    pub fn state(&self) -> DrydenState {
        self.state
    }

    /// Replace the evolving state (e.g. one saved from another generator).
    pub fn set_state(&mut self, state: DrydenState) {
        self.state = state;
    }

    /// [`DrydenState::to_words`] of the current state.
    pub fn to_words(&self) -> Vec<u64> {
        self.state.to_words()
    }

    /// Restore a state from [`Dryden::to_words`]; on error the generator is unchanged.
    pub fn restore_words(&mut self, words: &[u64]) -> Result<(), TurbulenceError> {
        self.state = DrydenState::from_words(words)?;
        Ok(())
    }

    /// Advance one step of `dt_s` seconds flying at true airspeed `vt_fps` at altitude `alt_ft`
    /// and return the new gust. The intensities and scale lengths are those at `alt_ft`.
    ///
    /// Errors (the state is then unchanged): `dt_s` or `vt_fps` not finite and positive,
    /// `alt_ft` not finite. With [`Severity::None`] the gust is zero and the state does not
    /// advance.
    pub fn step(&mut self, dt_s: f64, vt_fps: f64, alt_ft: f64) -> Result<Gust, TurbulenceError> {
        check(
            "dt_s",
            dt_s,
            dt_s.is_finite() && dt_s > 0.0,
            "the step must be finite and positive",
        )?;
        check(
            "vt_fps",
            vt_fps,
            vt_fps.is_finite() && vt_fps > 0.0,
            "the frozen-field model needs a finite, positive airspeed",
        )?;
        let scales = dryden_scales(self.severity, alt_ft)?;
        if self.severity == Severity::None {
            return Ok(Gust::ZERO);
        }
        let b = self.span_ft;
        let pi = std::f64::consts::PI;
        let (v, kv) = snap(vt_fps);
        let (lu, ku) = snap(scales.length_u_ft);
        let (lv, klv) = snap(scales.length_v_ft);
        let (lw, klw) = snap(scales.length_w_ft);
        let key = (dt_s.to_bits(), [kv, ku, klv, klw]);
        let d = match self.cache {
            Some(d) if d.key == key => d,
            _ => {
                let d = Discrete {
                    key,
                    u: FirstOrder::new(v / lu, dt_s),
                    p: FirstOrder::new(pi * v / (4.0 * b), dt_s),
                    v: ThirdOrder::new(v / lv, pi * v / (3.0 * b), dt_s),
                    w: ThirdOrder::new(v / lw, pi * v / (4.0 * b), dt_s),
                };
                self.cache = Some(d);
                d
            }
        };
        let s = &mut self.state;
        let e_u = s.normal();
        let e_v = [s.normal(), s.normal(), s.normal()];
        let e_w = [s.normal(), s.normal(), s.normal()];
        let e_p = s.normal();
        s.u = d.u.phi * s.u + d.u.gain * e_u;
        s.p = d.p.phi * s.p + d.p.gain * e_p;
        s.v = d.v.step(&s.v, &e_v);
        s.w = d.w.step(&s.w, &e_w);
        let yv = dryden_shape(&s.v);
        let yw = dryden_shape(&s.w);
        let sigma_p = dryden_sigma_p_rps(scales.sigma_w_fps, scales.length_w_ft, b);
        // q_g = (1/(V T_q)) (w − w/(1 + T_q s)), V T_q = 4b/π; r_g likewise with 3b/π.
        s.gust = Gust {
            velocity_body_fps: [
                scales.sigma_u_fps * s.u,
                scales.sigma_v_fps * yv,
                scales.sigma_w_fps * yw,
            ],
            rate_body_rps: [
                sigma_p * s.p,
                scales.sigma_w_fps * pi / (4.0 * b) * (yw - s.w[2]),
                -scales.sigma_v_fps * pi / (3.0 * b) * (yv - s.v[2]),
            ],
        };
        Ok(s.gust)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::SVector;

    #[test]
    fn xoshiro256pp_matches_the_reference_sequence() {
        // From the recurrence by hand with s = [1, 2, 3, 4]: rotl(5, 23) + 1, then
        // rotl(7 + 6·2⁴⁵, 23) + 7 = 7·2²³ + 6·2⁴ + 7.
        let mut s = [1, 2, 3, 4];
        assert_eq!(xoshiro_next(&mut s), 41_943_041);
        assert_eq!(xoshiro_next(&mut s), 58_720_359);
    }

    #[test]
    fn splitmix64_matches_the_reference_value() {
        let mut x = 0;
        assert_eq!(splitmix64(&mut x), 0xE220_A839_7B1D_CDAF);
    }

    #[test]
    fn third_order_stationary_covariance_is_normalized() {
        // Iterate P ← Φ P Φᵀ + Q_d to its fixed point; the Dryden output y must have unit
        // variance and z the covariance [[1/2, 1/4], [1/4, 1/4]].
        let d = ThirdOrder::new(0.5, 20.0, 0.05);
        let phi = SMatrix::<f64, 3, 3>::from_fn(|i, j| d.phi[i][j]);
        let l = SMatrix::<f64, 3, 3>::from_fn(|i, j| d.chol[i][j]);
        let qd = l * l.transpose();
        let mut p = SMatrix::<f64, 3, 3>::zeros();
        for _ in 0..20_000 {
            p = phi * p * phi.transpose() + qd;
        }
        assert!((p[(0, 0)] - 0.5).abs() < 1e-9);
        assert!((p[(0, 1)] - 0.25).abs() < 1e-9);
        assert!((p[(1, 1)] - 0.25).abs() < 1e-9);
        let c = SVector::<f64, 3>::new(SQRT3, 1.0 - SQRT3, 0.0);
        assert!(((c.transpose() * p * c)[(0, 0)] - 1.0).abs() < 1e-9);
    }

    #[test]
    fn first_order_discretization_at_tiny_steps_keeps_precision() {
        let d = FirstOrder::new(1e-3, 1e-6);
        assert!((d.gain * d.gain / 2e-9 - 1.0).abs() < 1e-6);
    }

    #[test]
    fn cholesky_of_a_known_matrix() {
        let q = [[4.0, 2.0, 0.0], [2.0, 5.0, 1.0], [0.0, 1.0, 2.0]];
        let l = cholesky_clamped(&q);
        for i in 0..3 {
            for j in 0..3 {
                let s: f64 = (0..3).map(|k| l[i][k] * l[j][k]).sum();
                assert!((s - q[i][j]).abs() < 1e-14);
            }
        }
    }
}
