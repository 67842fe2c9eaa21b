//! Dryden intensities and scale lengths by altitude and severity (MIL-F-8785C §3.7.2, Figs.
//! 7, 10, 11) and the spectra they define.

use super::severity::{check, Severity};
use crate::error::TurbulenceError;

/// Below this altitude the low-altitude formulas are used.
pub const LOW_ALTITUDE_LIMIT_FT: f64 = 1000.0;
/// Above this altitude the high-altitude model is used.
pub const HIGH_ALTITUDE_LIMIT_FT: f64 = 2000.0;
/// The low-altitude formulas are evaluated at no less than this height (they are singular at
/// h = 0).
pub const MIN_ALTITUDE_FT: f64 = 10.0;
/// Scale length of all three components above 2000 ft (MIL-F-8785C §3.7.2.1).
pub const HIGH_ALTITUDE_LENGTH_FT: f64 = 1750.0;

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

pub(super) fn low_altitude_scales(severity: Severity, alt_ft: f64) -> DrydenScales {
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

pub(super) fn high_altitude_scales(severity: Severity, alt_ft: f64) -> DrydenScales {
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
