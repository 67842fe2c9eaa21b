//! The book's air-data computer (subroutine ADC, Stevens & Lewis Sec. 3.5 / App. A).
//!
//! A linear-lapse troposphere, temperature frozen at 390 °R from 35 000 ft (the density keeps
//! the tropospheric law above — the book's simplification, kept so published numbers match).

/// Altitude at and above which the temperature is frozen, ft.
pub const TROPOPAUSE_FT: f64 = 35_000.0;
/// Temperature lapse factor per ft in `TFAC = 1 - 0.703e-5 h`.
const LAPSE_PER_FT: f64 = 0.703e-5;
/// Sea-level temperature, °R.
const T0_RANKINE: f64 = 519.0;
/// Temperature at and above the tropopause, °R.
const T_TROPOPAUSE_RANKINE: f64 = 390.0;
/// Ratio of specific heats times the gas constant used by the book, ft²/(s²·°R).
const GAMMA_R: f64 = 1.4 * 1716.3;
/// Density exponent in `rho = rho0 * TFAC^4.14`.
const DENSITY_EXPONENT: f64 = 4.14;

/// Highest altitude at which the formula gives a positive density (`TFAC > 0`), ft.
pub const MAX_ALT_FT: f64 = 1.0 / LAPSE_PER_FT;

/// Air data at one flight condition.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AirData {
    /// Mach number.
    pub mach: f64,
    /// Dynamic pressure, lbf/ft².
    pub qbar_psf: f64,
    /// Density, slug/ft³.
    pub rho_slug_per_ft3: f64,
    /// Static temperature, °R.
    pub temperature_rankine: f64,
}

/// The book's ADC: Mach and dynamic pressure from true airspeed and altitude.
///
/// `rho0_slug_per_ft3` is the sea-level density (0.002377 in the book). Valid for
/// `alt_ft < MAX_ALT_FT`; the caller checks the domain.
#[inline]
pub fn air_data(vt_fps: f64, alt_ft: f64, rho0_slug_per_ft3: f64) -> AirData {
    let tfac = 1.0 - LAPSE_PER_FT * alt_ft;
    let t = if alt_ft >= TROPOPAUSE_FT {
        T_TROPOPAUSE_RANKINE
    } else {
        T0_RANKINE * tfac
    };
    // TFAC^4.14 as exp(4.14 ln TFAC): the same function, ~10 % cheaper than powf here,
    // and accurate to a few ulps for TFAC in (0, 1.1).
    let rho = rho0_slug_per_ft3 * (DENSITY_EXPONENT * tfac.ln()).exp();
    AirData {
        mach: vt_fps / (GAMMA_R * t).sqrt(),
        qbar_psf: 0.5 * rho * vt_fps * vt_fps,
        rho_slug_per_ft3: rho,
        temperature_rankine: t,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sea_level_and_tropopause() {
        let a = air_data(500.0, 0.0, 0.002377);
        assert_eq!(a.temperature_rankine, 519.0);
        assert!((a.qbar_psf - 0.5 * 0.002377 * 250_000.0).abs() < 1e-12);
        assert!((a.mach - 500.0 / (1.4f64 * 1716.3 * 519.0).sqrt()).abs() < 1e-15);
        let hi = air_data(500.0, 40_000.0, 0.002377);
        assert_eq!(hi.temperature_rankine, 390.0);
        assert!(hi.rho_slug_per_ft3 < a.rho_slug_per_ft3 / 3.0);
    }
}
