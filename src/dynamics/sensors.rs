//! Sensor models: what an accelerometer at a body position measures (DESIGN §4.3: the
//! specific force at a point displaced from the c.g.).
//!
//! A rigid body's acceleration at body position **r** from the c.g. is
//! a_c.g. + ω̇ × r + ω × (ω × r); an accelerometer senses the non-gravitational part
//! (the *specific force*), so at **r** it reads
//! `f(r) = F/m + ω̇ × r + ω × (ω × r)`, F the aerodynamic and propulsive force.

use crate::math::lane::Lane;
use crate::math::vec3::cross;

/// Specific force sensed by an accelerometer at body position `r_ft` (from the c.g.; x
/// forward, y right, z down), body axes, ft/s².
///
/// `specific_force_cg_fps2` is F/m at the c.g.; `omega_rps` and `omega_dot_rps2` the body
/// angular rate and acceleration (relative to inertial space).
#[inline]
pub fn accelerometer_fps2(
    specific_force_cg_fps2: [f64; 3],
    omega_rps: [f64; 3],
    omega_dot_rps2: [f64; 3],
    r_ft: [f64; 3],
) -> [f64; 3] {
    let tangential = cross(omega_dot_rps2, r_ft);
    let centripetal = cross(omega_rps, cross(omega_rps, r_ft));
    [
        specific_force_cg_fps2[0] + tangential[0] + centripetal[0],
        specific_force_cg_fps2[1] + tangential[1] + centripetal[1],
        specific_force_cg_fps2[2] + tangential[2] + centripetal[2],
    ]
}

/// Normal load factor (g, positive for a pull-up) from a specific force: −f_z / g.
#[inline]
pub fn normal_load_factor_g(specific_force_fps2: [f64; 3], g_fps2: f64) -> f64 {
    -specific_force_fps2[2] / g_fps2
}

/// Normal load factor (g) sensed at body position `r_ft`: the z row of
/// [`accelerometer_fps2`] alone, with ω × (ω × r) = ω (ω·r) − r |ω|² — what a model
/// evaluated millions of times per second needs of it.
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn normal_load_factor_at_g<L: Lane>(
    specific_force_z_fps2: L,
    omega_rps: [L; 3],
    omega_dot_rps2: [L; 3],
    r_ft: [f64; 3],
    g_fps2: f64,
) -> L {
    let [wx, wy, wz] = omega_rps;
    let tangential_z = omega_dot_rps2[0] * r_ft[1] - omega_dot_rps2[1] * r_ft[0];
    let w_dot_r = wx * r_ft[0] + wy * r_ft[1] + wz * r_ft[2];
    let centripetal_z = wz * w_dot_r - (wx * wx + wy * wy + wz * wz) * r_ft[2];
    -(specific_force_z_fps2 + tangential_z + centripetal_z) / g_fps2
}
