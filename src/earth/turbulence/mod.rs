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
mod severity;
mod state;

pub use dryden::Dryden;
pub use filters::FILTER_GRID;
pub use scales::{
    dryden_psd_u, dryden_psd_v, dryden_psd_w, dryden_scales, dryden_sigma_p_rps, DrydenScales,
    HIGH_ALTITUDE_LENGTH_FT, HIGH_ALTITUDE_LIMIT_FT, LOW_ALTITUDE_LIMIT_FT, MIN_ALTITUDE_FT,
};
pub use severity::{
    Severity, HIGH_ALTITUDE_ALT_FT, HIGH_ALTITUDE_LIGHT_FPS, HIGH_ALTITUDE_MODERATE_FPS,
    HIGH_ALTITUDE_SEVERE_FPS,
};
pub use state::{DrydenState, STATE_TAG, STATE_WORDS};

/// Gust velocities and angular rates along body axes (the type every model takes).
pub use crate::earth::air::Gust;

pub use crate::error::TurbulenceError;
