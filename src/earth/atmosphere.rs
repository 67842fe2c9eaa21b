//! The book's air-data computer (subroutine ADC, Stevens & Lewis Sec. 3.5 / App. A).
//!
//! A linear-lapse troposphere, temperature frozen at 390 °R from 35 000 ft (the density keeps
//! the tropospheric law above — the book's simplification, kept so published numbers match).

use crate::math::elementary::powf;
use crate::math::lane::Lane;

/// Altitude at and above which the temperature is frozen, ft.
pub const TROPOPAUSE_FT: f64 = 35_000.0;
/// Temperature lapse factor per ft in `TFAC = 1 - 0.703e-5 h`.
const LAPSE_PER_FT: f64 = 0.703e-5;
/// Sea-level temperature, °R.
const T0_RANKINE: f64 = 519.0;
/// Temperature at and above the tropopause, °R.
const T_TROPOPAUSE_RANKINE: f64 = 390.0;
/// Sea-level density of the book's atmosphere, slug/ft³ (RO in subroutine ADC, Stevens &
/// Lewis Table 3.5-1 listing); the F-16 data file carries its own copy for the model.
pub const RHO0_SLUG_PER_FT3: f64 = 2.377e-3;
/// Gas constant of air used by the book, ft·lbf/(slug·°R).
pub const GAS_CONSTANT: f64 = 1716.3;
/// Ratio of specific heats times the gas constant used by the book, ft²/(s²·°R).
const GAMMA_R: f64 = 1.4 * GAS_CONSTANT;
/// Density exponent in `rho = rho0 * TFAC^4.14`.
const DENSITY_EXPONENT: f64 = 4.14;

/// Highest altitude at which the formula gives a positive density (`TFAC > 0`), ft.
pub const MAX_ALT_FT: f64 = 1.0 / LAPSE_PER_FT;

/// Air data at one flight condition (or one per lane of a block).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AirData<L = f64> {
    /// Mach number.
    pub mach: L,
    /// Dynamic pressure, lbf/ft².
    pub qbar_psf: L,
    /// Density, slug/ft³.
    pub rho_slug_per_ft3: L,
    /// Static temperature, °R.
    pub temperature_rankine: L,
}

/// The book's ADC: Mach and dynamic pressure from true airspeed and altitude, for one
/// condition or a block of lanes ([`Lane`]).
///
/// `rho0_slug_per_ft3` is the sea-level density (0.002377 in the book). Valid for
/// `alt_ft < MAX_ALT_FT`; the caller checks the domain.
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn air_data<L: Lane>(vt_fps: L, alt_ft: L, rho0_slug_per_ft3: f64) -> AirData<L> {
    let tfac = L::splat(1.0) - alt_ft * LAPSE_PER_FT;
    let t = L::select(
        alt_ft.ge(L::splat(TROPOPAUSE_FT)),
        L::splat(T_TROPOPAUSE_RANKINE),
        tfac * T0_RANKINE,
    );
    // TFAC^4.14 as exp(4.14 ln TFAC), from the lane-exact elementary functions.
    let rho = powf(tfac, DENSITY_EXPONENT) * rho0_slug_per_ft3;
    AirData {
        mach: vt_fps / (t * GAMMA_R).sqrt(),
        qbar_psf: rho * 0.5 * vt_fps * vt_fps,
        rho_slug_per_ft3: rho,
        temperature_rankine: t,
    }
}

/// What an air-data system measures at one flight condition, in the same atmosphere.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AirDataSensors {
    /// Static pressure p = ρ R T, lbf/ft².
    pub static_pressure_psf: f64,
    /// Impact pressure q_c = p_t − p (pitot total minus static), lbf/ft²: isentropic below
    /// Mach 1, Rayleigh's pitot formula above.
    pub impact_pressure_psf: f64,
    /// Calibrated airspeed: the speed that gives this q_c at sea level, ft/s.
    pub vcas_fps: f64,
    /// Equivalent airspeed VT √(ρ/ρ0), ft/s.
    pub veas_fps: f64,
    /// Mach number.
    pub mach: f64,
}

/// Impact pressure over static pressure at Mach `m` (isentropic subsonic; Rayleigh pitot
/// supersonic — the normal shock in front of the probe).
fn impact_ratio(m: f64) -> f64 {
    if m <= 1.0 {
        (1.0 + 0.2 * m * m).powf(3.5) - 1.0
    } else {
        166.921_58 * m.powi(7) / (7.0 * m * m - 1.0).powf(2.5) - 1.0
    }
}

/// Air-data sensors (pitot-static system) from true airspeed and altitude, in the book's
/// atmosphere: static and impact pressure, calibrated and equivalent airspeed, Mach.
pub fn air_data_sensors(vt_fps: f64, alt_ft: f64, rho0_slug_per_ft3: f64) -> AirDataSensors {
    let a = air_data(vt_fps, alt_ft, rho0_slug_per_ft3);
    let p = a.rho_slug_per_ft3 * GAS_CONSTANT * a.temperature_rankine;
    let qc = p * impact_ratio(a.mach);
    // Calibrated airspeed: the sea-level Mach with the same q_c/p0 (bisection on the
    // monotone impact ratio, then a sea-level speed of sound).
    let p0 = rho0_slug_per_ft3 * GAS_CONSTANT * T0_RANKINE;
    let target = qc / p0;
    let (mut lo, mut hi) = (0.0f64, 1.0f64);
    while impact_ratio(hi) < target {
        hi *= 2.0;
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if impact_ratio(mid) < target {
            lo = mid;
        } else {
            hi = mid;
        }
        if hi - lo <= 1e-15 * hi {
            break;
        }
    }
    let a0 = (GAMMA_R * T0_RANKINE).sqrt();
    AirDataSensors {
        static_pressure_psf: p,
        impact_pressure_psf: qc,
        vcas_fps: 0.5 * (lo + hi) * a0,
        veas_fps: vt_fps * (a.rho_slug_per_ft3 / rho0_slug_per_ft3).sqrt(),
        mach: a.mach,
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

    #[test]
    fn calibrated_airspeed_is_true_airspeed_at_sea_level() {
        // By definition, at sea level in the standard day CAS = TAS (sub- and supersonic).
        for vt in [100.0, 500.0, 1000.0, 1500.0, 2500.0] {
            let s = air_data_sensors(vt, 0.0, 0.002377);
            assert!((s.vcas_fps - vt).abs() < 1e-9 * vt, "{vt}: {}", s.vcas_fps);
            assert!((s.veas_fps - vt).abs() < 1e-12 * vt);
        }
        // p0 = ρ0 R T0 = 2117 lbf/ft² (the standard 2116.2 to the book's rounding).
        let s = air_data_sensors(100.0, 0.0, 0.002377);
        assert!((s.static_pressure_psf - 2117.2).abs() < 0.5);
        // The impact pressure is continuous through Mach 1 (the shock is weak there).
        let a = (1.4f64 * 1716.3 * 519.0).sqrt();
        let below = air_data_sensors(a * (1.0 - 1e-9), 0.0, 0.002377);
        let above = air_data_sensors(a * (1.0 + 1e-9), 0.0, 0.002377);
        assert!((below.impact_pressure_psf - above.impact_pressure_psf).abs() < 1e-3);
    }

    #[test]
    fn aloft_cas_lies_between_eas_and_tas() {
        // Subsonic aloft: EAS < CAS (compressibility) < TAS; at low Mach CAS → EAS.
        let s = air_data_sensors(600.0, 20_000.0, 0.002377);
        assert!(s.veas_fps < s.vcas_fps && s.vcas_fps < 600.0, "{s:?}");
        let slow = air_data_sensors(150.0, 20_000.0, 0.002377);
        assert!(
            (slow.vcas_fps - slow.veas_fps) / slow.veas_fps < 2e-3,
            "{slow:?}"
        );
    }
}
