//! Flat-Earth rigid-body equations of motion (Stevens & Lewis Sec. 2.5 and the F-16
//! subroutine F of Sec. 3.5 / App. A).
//!
//! Body-axis 6-DOF over a flat, non-rotating Earth taken as inertial; Euler angles
//! (ψ, θ, φ from NED to body); velocity in wind-axis form (VT, α, β); NED position with
//! altitude positive up; constant gravity. The force and moment inputs exclude gravity,
//! which is added here. This module knows nothing about aerodynamics: any aircraft (or the
//! force-free test body) supplies forces and moments.

/// Indices of the 12 rigid-body states, shared by every flat-Earth aircraft.
pub mod idx {
    /// True airspeed, ft/s.
    pub const VT: usize = 0;
    /// Angle of attack, rad.
    pub const ALPHA: usize = 1;
    /// Sideslip, rad.
    pub const BETA: usize = 2;
    /// Roll angle, rad.
    pub const PHI: usize = 3;
    /// Pitch angle, rad.
    pub const THETA: usize = 4;
    /// Yaw angle, rad.
    pub const PSI: usize = 5;
    /// Body roll rate, rad/s.
    pub const P: usize = 6;
    /// Body pitch rate, rad/s.
    pub const Q: usize = 7;
    /// Body yaw rate, rad/s.
    pub const R: usize = 8;
    /// North position, ft.
    pub const NORTH: usize = 9;
    /// East position, ft.
    pub const EAST: usize = 10;
    /// Altitude (positive up), ft.
    pub const ALT: usize = 11;
}

/// Number of rigid-body states.
pub const RIGID_BODY_STATES: usize = 12;

/// Where the pose lies in the 12 rigid-body states ([`crate::Aircraft::pose`]).
pub const POSE: PoseSource = PoseSource::Flat {
    north_ft: Some(VarKind::State(idx::NORTH)),
    east_ft: Some(VarKind::State(idx::EAST)),
    alt_ft: Some(VarKind::State(idx::ALT)),
    euler_rad: [
        Some(VarKind::State(idx::PHI)),
        Some(VarKind::State(idx::THETA)),
        Some(VarKind::State(idx::PSI)),
    ],
};

/// The 12 rigid-body states, in [`idx`] order: the first 12 of every flat-Earth Euler model.
pub const STATE_INFO: [VarInfo; RIGID_BODY_STATES] = [
    var("vt_fps", "ft/s", "true airspeed"),
    var("alpha_rad", "rad", "angle of attack"),
    var("beta_rad", "rad", "sideslip angle"),
    var("phi_rad", "rad", "roll angle (Euler)"),
    var("theta_rad", "rad", "pitch angle (Euler)"),
    var("psi_rad", "rad", "yaw angle (Euler)"),
    var("p_rps", "rad/s", "body roll rate"),
    var("q_rps", "rad/s", "body pitch rate"),
    var("r_rps", "rad/s", "body yaw rate"),
    var("north_ft", "ft", "north position"),
    var("east_ft", "ft", "east position"),
    var("alt_ft", "ft", "altitude (positive up)"),
];

use crate::math::elementary::sin_cos;
use crate::math::lane::Lane;
use crate::model::aircraft::{var, VarInfo, VarKind};
use crate::model::loads::{ForcesMoments, MassProperties};
use crate::model::pose::PoseSource;

/// Rates of the rigid-body states plus the specific force (what an accelerometer at the
/// c.g. measures), body axes, ft/s² — per lane for a block of lanes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigidBodyRates<L = f64> {
    /// Derivatives of the 12 rigid-body states, in [`idx`] order.
    pub xdot: [L; RIGID_BODY_STATES],
    /// Specific force along body x, ft/s².
    pub ax_fps2: L,
    /// Specific force along body y, ft/s².
    pub ay_fps2: L,
    /// Specific force along body z, ft/s².
    pub az_fps2: L,
}

/// The flat-Earth equations of motion, transcribed from the book's subroutine F
/// (force equations in body axes, converted to VT, α, β rates; Euler kinematics;
/// navigation with altitude positive up), for one aircraft or a block of lanes.
///
/// `x` holds at least the 12 rigid-body states in [`idx`] order. The caller guarantees
/// `VT > 0`, `|β| < 90°` and `|θ| < 90°`.
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn flat_earth<L: Lane>(
    x: &[L],
    fm: &ForcesMoments<L>,
    mp: &MassProperties,
) -> RigidBodyRates<L> {
    let vt = x[idx::VT];
    // One argument reduction serves each angle's sine and cosine.
    let (sa, ca) = sin_cos(x[idx::ALPHA]);
    let (sb, cbta) = sin_cos(x[idx::BETA]);
    let (sph, cph) = sin_cos(x[idx::PHI]);
    let (sth, cth) = sin_cos(x[idx::THETA]);
    let (spsi, cpsi) = sin_cos(x[idx::PSI]);
    let (p, q, r) = (x[idx::P], x[idx::Q], x[idx::R]);
    let g = mp.g_fps2;
    let rm = mp.inv_mass_per_slug;

    let u = vt * ca * cbta;
    let v = vt * sb;
    let w = vt * sa * cbta;

    let ax = fm.fx_lbf * rm;
    let ay = fm.fy_lbf * rm;
    let az = fm.fz_lbf * rm;
    let gcth = cth * g;
    let qsph = q * sph;
    let udot = r * v - q * w - sth * g + ax;
    let vdot = p * w - r * u + gcth * sph + ay;
    let wdot = q * u - p * v + gcth * cph + az;
    let mut xd = [L::splat(0.0); RIGID_BODY_STATES];
    let [vt_dot, alpha_dot, beta_dot] = wind_axis_rates(vt, cbta, [u, v, w], [udot, vdot, wdot]);
    xd[idx::VT] = vt_dot;
    xd[idx::ALPHA] = alpha_dot;
    xd[idx::BETA] = beta_dot;
    let inv_cth = L::splat(1.0) / cth;

    // Euler-angle kinematics (eq. 1.4-4).
    xd[idx::PHI] = p + (sth * inv_cth) * (qsph + r * cph);
    xd[idx::THETA] = q * cph - r * sph;
    xd[idx::PSI] = (qsph + r * cph) * inv_cth;

    let [pdot, qdot, rdot] = angular_acceleration([p, q, r], fm, mp);
    xd[idx::P] = pdot;
    xd[idx::Q] = qdot;
    xd[idx::R] = rdot;

    // Navigation: body velocity rotated to NED; altitude rate positive up.
    let t1 = sph * cpsi;
    let t2 = cph * sth;
    let t3 = sph * spsi;
    let s1 = cth * cpsi;
    let s2 = cth * spsi;
    let s3 = t1 * sth - cph * spsi;
    let s4 = t3 * sth + cph * cpsi;
    let s5 = sph * cth;
    let s6 = t2 * cpsi + t3;
    let s7 = t2 * spsi - t1;
    let s8 = cph * cth;
    xd[idx::NORTH] = u * s1 + v * s3 + w * s6;
    xd[idx::EAST] = u * s2 + v * s4 + w * s7;
    xd[idx::ALT] = u * sth - v * s5 - w * s8;

    RigidBodyRates {
        xdot: xd,
        ax_fps2: ax,
        ay_fps2: ay,
        az_fps2: az,
    }
}

/// Rates of VT, α and β from the body velocity `[u, v, w]` and its rate (book eq. 2.3-6
/// differentiated, as in subroutine F); `cos_beta` = cos β.
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn wind_axis_rates<L: Lane>(vt: L, cos_beta: L, uvw: [L; 3], uvw_dot: [L; 3]) -> [L; 3] {
    let [u, v, w] = uvw;
    let [udot, vdot, wdot] = uvw_dot;
    // Each divisor once (divisions dominate this function's latency).
    let inv_dum = L::splat(1.0) / (u * u + w * w);
    let vt_dot = (u * udot + v * vdot + w * wdot) / vt;
    [
        vt_dot,
        (u * wdot - w * udot) * inv_dum,
        (vt * vdot - v * vt_dot) * cos_beta * inv_dum,
    ]
}

/// Body angular acceleration `[ṗ, q̇, ṙ]` from the moment equations with the c1..c9
/// constants (eq. 2.5-19) and the rotor momentum hx along body x.
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn angular_acceleration<L: Lane>(
    pqr: [L; 3],
    fm: &ForcesMoments<L>,
    mp: &MassProperties,
) -> [L; 3] {
    let [p, q, r] = pqr;
    let c = &mp.inertia.c;
    let hx = mp.hx_slug_ft2_ps;
    [
        (p * c[1] + r * c[0] + c[3] * hx) * q + fm.l_ftlbf * c[2] + fm.n_ftlbf * c[3],
        (p * c[4] - c[6] * hx) * r + (r * r - p * p) * c[5] + fm.m_ftlbf * c[6],
        (p * c[7] - r * c[1] + c[8] * hx) * q + fm.l_ftlbf * c[3] + fm.n_ftlbf * c[8],
    ]
}
