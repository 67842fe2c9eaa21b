//! Gravity of the oblate Earth with the J2 term (Stevens & Lewis 3rd ed., Sec. 1.7;
//! DESIGN §4.2), WGS-84 constants in US units ([`crate::earth::geodesy`]).
//!
//! The gravitation (mass attraction) of the J2 potential
//! `U = −(GM/r) [1 − J2 (a/r)² (3 sin²λ − 1)/2]` is, with λ the geocentric latitude and
//! `r = ‖p‖`,
//!
//! ```text
//! g = −(GM/r²) [ (1 + 1.5 J2 (a/r)² (1 − 5 sin²λ)) x/r,
//!                (1 + 1.5 J2 (a/r)² (1 − 5 sin²λ)) y/r,
//!                (1 + 1.5 J2 (a/r)² (3 − 5 sin²λ)) z/r ].
//! ```
//!
//! It is symmetric about the spin axis, so the same function gives ECEF components from an
//! ECEF position and ECI components from an ECI position. The apparent gravity
//! `g′ = g − ω_E × (ω_E × p)` adds the centrifugal term of the rotating frame; it is what a
//! plumb line shows and, at sea level, is nearly normal to the ellipsoid.
//!
//! Truncating the field at J2 leaves out J4 ≈ −2.37e-6 and higher terms: against the WGS-84
//! normal gravity (Somigliana's closed form, exact for the level ellipsoid) the sea-level g′
//! here is low by 5.6e-6 relative at the equator and 1.31e-5 at the poles, and its direction
//! is within 6.4e-6 rad (1.3″) of the ellipsoid normal (tested in `tests/geodesy.rs`).

use crate::earth::geodesy::{
    check_range, geocentric_latitude_rad, geodetic_to_ecef, sea_level_radius_ft, GeodesyError,
    EARTH_RATE_RPS, EQUATORIAL_RADIUS_FT, GM_FT3PS2, J2,
};

/// Gravitational acceleration (mass attraction with J2), ft/s², at position `p_ft`
/// (ECEF → ECEF components, or ECI → ECI). `p_ft` must not be the origin.
#[inline]
pub fn gravitation_ecef_fps2(p_ft: [f64; 3]) -> [f64; 3] {
    let [x, y, z] = p_ft;
    let r2 = x * x + y * y + z * z;
    let r = r2.sqrt();
    let sin2_lat = z * z / r2;
    let k = 1.5 * J2 * EQUATORIAL_RADIUS_FT * EQUATORIAL_RADIUS_FT / r2;
    let gm_r3 = GM_FT3PS2 / (r2 * r);
    let eq = -gm_r3 * (1.0 + k * (1.0 - 5.0 * sin2_lat));
    let polar = -gm_r3 * (1.0 + k * (3.0 - 5.0 * sin2_lat));
    [eq * x, eq * y, polar * z]
}

/// Apparent gravity `g′ = g − ω_E × (ω_E × p)`, ft/s², ECEF components at ECEF position
/// `p_ft`: the gravitation plus the centrifugal acceleration `ω_E² (x, y, 0)`.
#[inline]
pub fn apparent_gravity_ecef_fps2(p_ft: [f64; 3]) -> [f64; 3] {
    let g = gravitation_ecef_fps2(p_ft);
    let w2 = EARTH_RATE_RPS * EARTH_RATE_RPS;
    [g[0] + w2 * p_ft[0], g[1] + w2 * p_ft[1], g[2]]
}

/// Gravity at one place, as [`gravity_at`] reports it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GravitySummary {
    /// Magnitude of the gravitation `g` (mass attraction with J2), ft/s².
    pub g_fps2: f64,
    /// Magnitude of the apparent gravity `g′ = g − ω_E × (ω_E × p)`, ft/s².
    pub g_prime_fps2: f64,
    /// Geocentric latitude of the point, deg.
    pub geocentric_lat_deg: f64,
    /// Ellipsoid ("sea-level") radius at that geocentric latitude, ft.
    pub sea_level_radius_ft: f64,
}

/// Lowest altitude accepted by [`gravity_at`], ft: −a/2, half-way to the Earth's centre
/// (the model still holds, but no vehicle is there).
pub const MIN_ALT_FT: f64 = -0.5 * EQUATORIAL_RADIUS_FT;

/// Gravity at geodetic latitude `lat_deg` (−90 … 90) and height `alt_ft` above the
/// ellipsoid (≥ [`MIN_ALT_FT`], finite); longitude does not matter (axial symmetry).
///
/// # Errors
/// [`GeodesyError`] naming `lat_deg` or `alt_ft` when it is not finite or out of range.
pub fn gravity_at(lat_deg: f64, alt_ft: f64) -> Result<GravitySummary, GeodesyError> {
    let lat_deg = check_range("lat_deg", lat_deg, -90.0, 90.0)?;
    let alt_ft = check_range("alt_ft", alt_ft, MIN_ALT_FT, f64::INFINITY)?;
    let lat_rad = lat_deg.to_radians();
    let p = geodetic_to_ecef(lat_rad, 0.0, alt_ft);
    let lat_c = geocentric_latitude_rad(lat_rad, alt_ft);
    Ok(GravitySummary {
        g_fps2: norm(gravitation_ecef_fps2(p)),
        g_prime_fps2: norm(apparent_gravity_ecef_fps2(p)),
        geocentric_lat_deg: lat_c.to_degrees(),
        sea_level_radius_ft: sea_level_radius_ft(lat_c),
    })
}

#[inline]
fn norm(v: [f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn equator_closed_form() {
        let a = EQUATORIAL_RADIUS_FT;
        let g = gravitation_ecef_fps2([a, 0.0, 0.0]);
        let want = GM_FT3PS2 / (a * a) * (1.0 + 1.5 * J2);
        assert!((g[0] + want).abs() < 1e-12 * want && g[1] == 0.0 && g[2] == 0.0);
    }

    #[test]
    fn bad_inputs_are_typed_errors() {
        assert_eq!(gravity_at(95.0, 0.0).unwrap_err().argument(), "lat_deg");
        assert_eq!(gravity_at(f64::NAN, 0.0).unwrap_err().argument(), "lat_deg");
        assert_eq!(
            gravity_at(0.0, f64::INFINITY).unwrap_err().argument(),
            "alt_ft"
        );
        assert_eq!(gravity_at(0.0, -1.1e7).unwrap_err().argument(), "alt_ft");
        assert!(gravity_at(-90.0, 0.0).is_ok());
    }
}
