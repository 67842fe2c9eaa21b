//! WGS-84 geodesy in US units (Stevens & Lewis 3rd ed., Sec. 1.6; DESIGN §4.2).
//!
//! Frames: **ECEF** is Earth-fixed with z on the spin axis (north), x through the equator at
//! the Greenwich meridian, y completing the right-handed set (the WGS-84 convention; *not* the
//! book's Sec. 1.6 choice of x on the spin axis). **ECI** coincides with ECEF at
//! `earth_angle_rad = 0` and does not rotate; ECEF turns about z by `ω_E t` relative to it.
//! **NED** is the local-level frame at a geodetic latitude and longitude (north, east,
//! down along the ellipsoid normal).
//!
//! Latitudes: *geodetic* latitude φ is the angle of the ellipsoid normal to the equatorial
//! plane (what maps and `lat_rad` arguments mean); *geocentric* latitude λ_c is the angle of
//! the position vector. Heights are above the ellipsoid along the normal.
//!
//! All functions are pure and allocation-free. Functions taking an ECEF position assume it
//! is more than ~1.5e5 ft from the Earth's centre (outside the evolute of the meridian
//! ellipse, where the nearest ellipsoid point is unique); every altitude down to −a/2 is.

use crate::math::vec3::{add, cross, sub};
use thiserror::Error;

/// Gravitational constant times the Earth's mass, GM, ft³/s² (WGS-84, DESIGN §4.2).
pub const GM_FT3PS2: f64 = 1.4076431e16;
/// Second zonal harmonic J2 (oblateness), dimensionless (WGS-84).
pub const J2: f64 = 1.08263e-3;
/// Equatorial radius (semi-major axis) a, ft (WGS-84 6 378 137 m).
pub const EQUATORIAL_RADIUS_FT: f64 = 2.092565e7;
/// Flattening f = (a − b)/a, dimensionless (WGS-84 1/298.257).
pub const FLATTENING: f64 = 1.0 / 298.257;
/// Earth rotation rate ω_E, rad/s (WGS-84).
pub const EARTH_RATE_RPS: f64 = 7.292115e-5;
/// First eccentricity squared e² = 2f − f², dimensionless.
pub const ECCENTRICITY_SQ: f64 = 2.0 * FLATTENING - FLATTENING * FLATTENING;
/// Polar radius (semi-minor axis) b = a(1 − f), ft.
pub const POLAR_RADIUS_FT: f64 = EQUATORIAL_RADIUS_FT * (1.0 - FLATTENING);

/// The Earth rotation vector in ECEF (and ECI) components, rad/s.
pub const EARTH_RATE_VECTOR_RPS: [f64; 3] = [0.0, 0.0, EARTH_RATE_RPS];

/// A geodetic or gravity input outside the domain of the model.
#[derive(Debug, Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum GeodesyError {
    /// An argument is NaN or infinite.
    #[error("`{name}` is not finite ({value})")]
    NonFinite {
        /// The argument's name (`lat_deg`, `alt_ft`, ...).
        name: &'static str,
        /// Its value.
        value: f64,
    },
    /// An argument is outside the range where the model is defined.
    #[error("`{name}` = {value} is outside [{min}, {max}]")]
    OutOfRange {
        /// The argument's name.
        name: &'static str,
        /// Its value.
        value: f64,
        /// Lower limit.
        min: f64,
        /// Upper limit.
        max: f64,
    },
}

impl GeodesyError {
    /// The name of the offending argument.
    pub fn argument(&self) -> &'static str {
        match self {
            GeodesyError::NonFinite { name, .. } | GeodesyError::OutOfRange { name, .. } => name,
        }
    }
}

/// Check that `value` is finite and in `[min, max]`, naming it in the error.
pub fn check_range(
    name: &'static str,
    value: f64,
    min: f64,
    max: f64,
) -> Result<f64, GeodesyError> {
    if !value.is_finite() {
        return Err(GeodesyError::NonFinite { name, value });
    }
    if !(min..=max).contains(&value) {
        return Err(GeodesyError::OutOfRange {
            name,
            value,
            min,
            max,
        });
    }
    Ok(value)
}

/// Prime-vertical radius of curvature `N = a / √(1 − e² sin²φ)`, ft, at geodetic latitude φ
/// (book Sec. 1.6; the distance from the surface to the spin axis along the normal).
#[inline]
pub fn prime_vertical_radius_ft(lat_rad: f64) -> f64 {
    let s = lat_rad.sin();
    EQUATORIAL_RADIUS_FT / (1.0 - ECCENTRICITY_SQ * s * s).sqrt()
}

/// Meridian radius of curvature `M = a (1 − e²) / (1 − e² sin²φ)^{3/2}`, ft, at geodetic
/// latitude φ (book Sec. 1.6): north velocity `v_N = (M + h) φ̇`.
#[inline]
pub fn meridian_radius_ft(lat_rad: f64) -> f64 {
    let s = lat_rad.sin();
    let d = 1.0 - ECCENTRICITY_SQ * s * s;
    EQUATORIAL_RADIUS_FT * (1.0 - ECCENTRICITY_SQ) / (d * d.sqrt())
}

/// ECEF position, ft, of a geodetic latitude, longitude and height above the ellipsoid
/// (book Sec. 1.6): `x = (N + h) cosφ cosλ`, `y = (N + h) cosφ sinλ`,
/// `z = (N (1 − e²) + h) sinφ`.
#[inline]
pub fn geodetic_to_ecef(lat_rad: f64, lon_rad: f64, h_ft: f64) -> [f64; 3] {
    let (sl, cl) = lat_rad.sin_cos();
    let (so, co) = lon_rad.sin_cos();
    let n = EQUATORIAL_RADIUS_FT / (1.0 - ECCENTRICITY_SQ * sl * sl).sqrt();
    let rp = (n + h_ft) * cl;
    [rp * co, rp * so, (n * (1.0 - ECCENTRICITY_SQ) + h_ft) * sl]
}

/// Geodetic `(lat_rad, lon_rad, h_ft)` of an ECEF position, ft.
///
/// Newton's method on the reduced (parametric) latitude β of the foot point
/// `(a cosβ, b sinβ)` in the meridian plane, where the offset to the point is along the
/// normal: `f(β) = a ρ sinβ − b z cosβ − (a² − b²) sinβ cosβ = 0` (ρ = √(x² + y²)), started
/// at the point's own direction `β₀ = atan2(a z, b ρ)` and iterated to machine precision
/// (at most three steps from r = a/2 to r = 100 a). Then
/// `tanφ = (a/b) tanβ` and `h = ρ cosφ + z sinφ − a √(1 − e² sin²φ)`, a form whose error does
/// not grow with the latitude error (evaluated as offsets from the foot point). Poles and
/// the equator are exact
/// (longitude 0 on the axis). Accuracy: a few 1e-9 ft in height and ~1e-16 rad in latitude
/// (the rounding of the inputs).
pub fn ecef_to_geodetic(p_ft: [f64; 3]) -> (f64, f64, f64) {
    let [x, y, z] = p_ft;
    let a = EQUATORIAL_RADIUS_FT;
    let b = POLAR_RADIUS_FT;
    let rho = x.hypot(y);
    let za = z.abs();
    let c = a * a - b * b;
    let mut beta = (a * za).atan2(b * rho);
    for _ in 0..10 {
        let (sb, cb) = beta.sin_cos();
        let f = a * rho * sb - b * za * cb - c * sb * cb;
        let df = a * rho * cb + b * za * sb - c * (cb * cb - sb * sb);
        let step = f / df;
        beta -= step;
        // Quadratic convergence with |f''/2f'| < 0.02: after a step below 1e-9 the error
        // left is below 1e-19 rad.
        if step.abs() < 1e-9 {
            break;
        }
    }
    let (sb, cb) = beta.sin_cos();
    let lat_abs = (a * sb).atan2(b * cb);
    let (sl, cl) = lat_abs.sin_cos();
    // h = ρ cosφ + z sinφ − a √(1 − e² sin²φ), written as the two offsets from the foot
    // point projected on the normal: the differences are small, so the rounding of the
    // ~2e7 ft products enters about once (≈ 1 ulp) instead of three times.
    let n = a / (1.0 - ECCENTRICITY_SQ * sl * sl).sqrt();
    let h = (rho - n * cl) * cl + (za - n * (1.0 - ECCENTRICITY_SQ) * sl) * sl;
    let lon = y.atan2(x);
    (lat_abs.copysign(z), lon, h)
}

/// The ECEF → ECI rotation angle (Earth rotation angle) `ω_E t`, rad, `t_s` seconds after
/// the frames coincided.
#[inline]
pub fn earth_angle_rad(t_s: f64) -> f64 {
    EARTH_RATE_RPS * t_s
}

/// ECI components of an ECEF vector (position or any vector): rotation about z by
/// `+earth_angle_rad`.
#[inline]
pub fn ecef_to_eci(p_ecef: [f64; 3], earth_angle_rad: f64) -> [f64; 3] {
    let (s, c) = earth_angle_rad.sin_cos();
    [
        c * p_ecef[0] - s * p_ecef[1],
        s * p_ecef[0] + c * p_ecef[1],
        p_ecef[2],
    ]
}

/// ECEF components of an ECI vector: rotation about z by `−earth_angle_rad`.
#[inline]
pub fn eci_to_ecef(p_eci: [f64; 3], earth_angle_rad: f64) -> [f64; 3] {
    let (s, c) = earth_angle_rad.sin_cos();
    [
        c * p_eci[0] + s * p_eci[1],
        -s * p_eci[0] + c * p_eci[1],
        p_eci[2],
    ]
}

/// Inertial velocity, ECI components, ft/s, of a point at ECEF position `p_ecef_ft` moving
/// with Earth-relative velocity `v_ecef_fps` (ECEF components):
/// `v_I = C (v_E + ω_E × p_E)` with C the ECEF → ECI rotation.
#[inline]
pub fn ecef_to_eci_velocity(
    p_ecef_ft: [f64; 3],
    v_ecef_fps: [f64; 3],
    earth_angle_rad: f64,
) -> [f64; 3] {
    let w = cross(EARTH_RATE_VECTOR_RPS, p_ecef_ft);
    ecef_to_eci(add(v_ecef_fps, w), earth_angle_rad)
}

/// Earth-relative velocity, ECEF components, ft/s, of a point at ECI position `p_eci_ft`
/// with inertial velocity `v_eci_fps`: `v_E = Cᵀ (v_I − ω_E × p_I)` (the inverse of
/// [`ecef_to_eci_velocity`]; DESIGN §4.2's `ṗ = Bᵀ v_B + ω_E × p` read backwards).
#[inline]
pub fn eci_to_ecef_velocity(
    p_eci_ft: [f64; 3],
    v_eci_fps: [f64; 3],
    earth_angle_rad: f64,
) -> [f64; 3] {
    let w = cross(EARTH_RATE_VECTOR_RPS, p_eci_ft);
    eci_to_ecef(sub(v_eci_fps, w), earth_angle_rad)
}

/// Geocentric latitude λ_c, rad, of the point at geodetic latitude φ and height h:
/// `atan2(z, ρ)` of its ECEF position; on the ellipsoid `tan λ_c = (1 − e²) tanφ`
/// (book Sec. 1.6).
#[inline]
pub fn geocentric_latitude_rad(lat_geodetic_rad: f64, h_ft: f64) -> f64 {
    let (sl, cl) = lat_geodetic_rad.sin_cos();
    let n = EQUATORIAL_RADIUS_FT / (1.0 - ECCENTRICITY_SQ * sl * sl).sqrt();
    ((n * (1.0 - ECCENTRICITY_SQ) + h_ft) * sl).atan2((n + h_ft) * cl)
}

/// Distance from the Earth's centre to the ellipsoid ("sea level") at geocentric latitude
/// λ_c, ft: `r_s = a(1 − f) / √(1 − (2f − f²) cos²λ_c)` (DESIGN §4.2, book Sec. 1.6).
#[inline]
pub fn sea_level_radius_ft(geocentric_lat_rad: f64) -> f64 {
    let c = geocentric_lat_rad.cos();
    POLAR_RADIUS_FT / (1.0 - ECCENTRICITY_SQ * c * c).sqrt()
}

/// The NED → ECEF direction-cosine matrix `C` at geodetic latitude φ and longitude λ:
/// `v_ecef = C v_ned`. Its columns are the north, east and down unit vectors in ECEF:
/// `n = (−sφ cλ, −sφ sλ, cφ)`, `e = (−sλ, cλ, 0)`, `d = (−cφ cλ, −cφ sλ, −sφ)`.
#[inline]
pub fn ned_to_ecef_dcm(lat_rad: f64, lon_rad: f64) -> [[f64; 3]; 3] {
    let (sl, cl) = lat_rad.sin_cos();
    let (so, co) = lon_rad.sin_cos();
    [
        [-sl * co, -so, -cl * co],
        [-sl * so, co, -cl * so],
        [cl, 0.0, -sl],
    ]
}

/// The ECEF → NED direction-cosine matrix (`v_ned = Cᵀ v_ecef`), the transpose of
/// [`ned_to_ecef_dcm`].
#[inline]
pub fn ecef_to_ned_dcm(lat_rad: f64, lon_rad: f64) -> [[f64; 3]; 3] {
    let c = ned_to_ecef_dcm(lat_rad, lon_rad);
    [
        [c[0][0], c[1][0], c[2][0]],
        [c[0][1], c[1][1], c[2][1]],
        [c[0][2], c[1][2], c[2][2]],
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derived_constants() {
        assert!((ECCENTRICITY_SQ - 6.694_38e-3).abs() < 1e-7);
        // b = 6 356 752.3 m.
        assert!((POLAR_RADIUS_FT * 0.3048 - 6_356_752.3).abs() < 2.0);
    }

    #[test]
    fn poles_and_equator_are_exact() {
        let (lat, lon, h) = ecef_to_geodetic([0.0, 0.0, POLAR_RADIUS_FT + 100.0]);
        assert_eq!((lat, lon), (std::f64::consts::FRAC_PI_2, 0.0));
        assert!((h - 100.0).abs() < 1e-8);
        let (lat, _, h) = ecef_to_geodetic([EQUATORIAL_RADIUS_FT - 5.0, 0.0, 0.0]);
        assert_eq!(lat, 0.0);
        assert!((h + 5.0).abs() < 1e-8);
    }

    #[test]
    fn errors_name_the_argument() {
        let e = check_range("lat_deg", 95.0, -90.0, 90.0).unwrap_err();
        assert_eq!(e.argument(), "lat_deg");
        assert!(e.to_string().contains("lat_deg") && e.to_string().contains("95"));
        let e = check_range("alt_ft", f64::NAN, 0.0, 1.0).unwrap_err();
        assert!(matches!(e, GeodesyError::NonFinite { name: "alt_ft", .. }));
    }
}
