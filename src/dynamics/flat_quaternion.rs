//! Flat-Earth equations of motion with quaternion attitude: the book's subroutine F with
//! the Euler-angle kinematics (eq. 1.4-4, singular at θ = ±90°) replaced by
//! `q̇ = ½ q ⊗ (0, ω)` (Sec. 1.8), so the aircraft can fly through the vertical.
//!
//! Everything else — wind-axis velocity VT, α, β relative to the steady air mass, the moment
//! equations with c1…c9 and the engine's momentum, NED navigation plus the wind — is the
//! flat-Earth model of [`crate::dynamics::rigid_body`], driven by the same [`Airframe`] loads.
//! The quaternion (NED → body) is normalized after every integration step
//! ([`Aircraft::project_state`]); Euler angles are outputs.

use crate::dynamics::rigid_body::{angular_acceleration, idx as euler_idx, wind_axis_rates};
use crate::dynamics::sensors::normal_load_factor_at_g;
use crate::earth::air::{body_velocity_fps, AirRelative};
use crate::error::ModelError;
use crate::math::quaternion::Quaternion;
use crate::model::aircraft::{
    check_finite, check_open_domain, var, Aircraft, Derivatives, VarInfo, VarKind,
};
use crate::model::airframe::Airframe;
use crate::model::loads::loads_then;
use crate::model::pose::PoseSource;

/// State indices of [`FlatQuaternion`]: the Euler form's ([`euler_idx`]) with the four
/// quaternion components in place of φ, θ, ψ, so everything after the attitude sits one
/// place later.
pub mod idx {
    use super::euler_idx as e;
    pub use e::{ALPHA, BETA, VT};
    /// Attitude quaternion NED → body, scalar part (the book's q0); q1..q3 follow.
    pub const Q0: usize = e::PHI;
    /// Body roll rate, rad/s.
    pub const P: usize = e::P + 1;
    /// Body pitch rate, rad/s.
    pub const Q: usize = e::Q + 1;
    /// Body yaw rate, rad/s.
    pub const R: usize = e::R + 1;
    /// North position, ft.
    pub const NORTH: usize = e::NORTH + 1;
    /// East position, ft.
    pub const EAST: usize = e::EAST + 1;
    /// Altitude (positive up), ft.
    pub const ALT: usize = e::ALT + 1;
    /// Engine power state, % (after the 13 rigid-body states).
    pub const POWER: usize = 13;
}

/// Indices of the Euler-angle outputs (after the airframe's six).
pub mod out {
    /// Roll angle, rad.
    pub const PHI: usize = 6;
    /// Pitch angle, rad.
    pub const THETA: usize = 7;
    /// Yaw angle, rad.
    pub const PSI: usize = 8;
}

/// State vector (14): [`STATE_INFO`] order.
pub type QuatState = [f64; 14];
/// Outputs (9): [`OUTPUT_INFO`] order.
pub type QuatOutputs = [f64; 9];

/// The state variables.
pub const STATE_INFO: [VarInfo; 14] = [
    var("vt_fps", "ft/s", "true airspeed"),
    var("alpha_rad", "rad", "angle of attack"),
    var("beta_rad", "rad", "sideslip angle"),
    var("quat0", "1", "attitude quaternion NED->body, scalar part"),
    var("quat1", "1", "attitude quaternion, i component"),
    var("quat2", "1", "attitude quaternion, j component"),
    var("quat3", "1", "attitude quaternion, k component"),
    var("p_rps", "rad/s", "body roll rate"),
    var("q_rps", "rad/s", "body pitch rate"),
    var("r_rps", "rad/s", "body yaw rate"),
    var("north_ft", "ft", "north position"),
    var("east_ft", "ft", "east position"),
    var("alt_ft", "ft", "altitude (positive up)"),
    var("power_pct", "%", "engine power (lag state, 0..100)"),
];

/// The outputs: the airframe's six ([`LOADS_OUTPUT_INFO`](crate::model::loads::LOADS_OUTPUT_INFO)), then the Euler angles.
pub const OUTPUT_INFO: [VarInfo; 9] = loads_then(&[
    var("phi_rad", "rad", "roll angle (Euler, from the quaternion)"),
    var(
        "theta_rad",
        "rad",
        "pitch angle (Euler, from the quaternion)",
    ),
    var("psi_rad", "rad", "yaw angle (Euler, from the quaternion)"),
]);

/// An [`Airframe`] flown by the flat-Earth equations with quaternion attitude.
#[derive(Debug, Clone)]
pub struct FlatQuaternion<A> {
    airframe: A,
}

impl<A: Airframe> FlatQuaternion<A> {
    /// The airframe under quaternion flat-Earth equations.
    pub fn new(airframe: A) -> Self {
        FlatQuaternion { airframe }
    }

    /// The airframe.
    pub fn airframe(&self) -> &A {
        &self.airframe
    }

    /// The state equal to a state of the book's 13-state Euler form (12 rigid-body states,
    /// then the power state).
    pub fn from_euler_state(x: &[f64; 13]) -> QuatState {
        use euler_idx as e;
        let q = Quaternion::from_euler_rad(x[e::PHI], x[e::THETA], x[e::PSI]);
        let mut out = [0.0; 14];
        out[..3].copy_from_slice(&x[..3]);
        out[idx::Q0..idx::Q0 + 4].copy_from_slice(&q.to_array());
        out[idx::P..=idx::POWER].copy_from_slice(&x[e::P..13]);
        out
    }

    /// The book's 13-state Euler form of a state (θ is ±90° exactly only at the vertical,
    /// where φ and ψ are not unique).
    pub fn to_euler_state(x: &QuatState) -> [f64; 13] {
        use euler_idx as e;
        let (phi, theta, psi) = quaternion(x).normalized().to_euler_rad();
        let mut out = [0.0; 13];
        out[..3].copy_from_slice(&x[..3]);
        out[e::PHI] = phi;
        out[e::THETA] = theta;
        out[e::PSI] = psi;
        out[e::P..13].copy_from_slice(&x[idx::P..=idx::POWER]);
        out
    }
}

fn quaternion(x: &QuatState) -> Quaternion {
    quaternion_at(x, idx::Q0)
}

/// The quaternion stored in `x[q0..q0 + 4]` (scalar first).
pub(crate) fn quaternion_at(x: &[f64], q0: usize) -> Quaternion {
    Quaternion::new(x[q0], x[q0 + 1], x[q0 + 2], x[q0 + 3])
}

/// Normalize the quaternion stored in `x[q0..q0 + 4]` ([`Aircraft::project_state`]).
pub(crate) fn normalize_quaternion_at(x: &mut [f64], q0: usize) {
    let q = quaternion_at(x, q0).normalized();
    x[q0..q0 + 4].copy_from_slice(&q.to_array());
}

/// Reject a quaternion far from unit norm (the state is normalized every step; a norm
/// outside (0.5, 2) means it was set by hand, wrongly).
pub(crate) fn check_quaternion(q: Quaternion) -> Result<Quaternion, ModelError> {
    check_open_domain("quaternion_norm", q.norm(), 0.5, 2.0)?;
    Ok(q.normalized())
}

impl<A: Airframe> Aircraft for FlatQuaternion<A> {
    type State = QuatState;
    type Controls = A::Controls;
    type Outputs = QuatOutputs;
    crate::model::airframe::airframe_forwards!();

    fn state_info(&self) -> &'static [VarInfo] {
        &STATE_INFO
    }
    fn output_info(&self) -> &'static [VarInfo] {
        &OUTPUT_INFO
    }
    fn envelope(&self) -> &[crate::model::aircraft::EnvelopeLimit] {
        // VT, α, β are states 0..2 here as in the Euler form; the rest are controls.
        self.airframe.air_envelope()
    }
    fn altitude_index(&self) -> Option<usize> {
        Some(idx::ALT)
    }
    /// Position from the state, attitude from the Euler-angle outputs.
    fn pose(&self) -> Option<PoseSource> {
        Some(PoseSource::Flat {
            north_ft: Some(VarKind::State(idx::NORTH)),
            east_ft: Some(VarKind::State(idx::EAST)),
            alt_ft: Some(VarKind::State(idx::ALT)),
            euler_rad: [
                Some(VarKind::Output(out::PHI)),
                Some(VarKind::Output(out::THETA)),
                Some(VarKind::Output(out::PSI)),
            ],
        })
    }
    fn project_state(&self, x: &mut QuatState) {
        normalize_quaternion_at(x, idx::Q0);
    }

    fn derivatives(
        &self,
        x: &QuatState,
        u: &A::Controls,
    ) -> Result<Derivatives<QuatState, QuatOutputs>, ModelError> {
        check_finite("state", x, &STATE_INFO)?;
        check_finite("control", u, self.airframe.control_info())?;
        let half_pi = core::f64::consts::FRAC_PI_2;
        check_open_domain("vt_fps", x[idx::VT], 0.0, f64::INFINITY)?;
        check_open_domain("beta_rad", x[idx::BETA], -half_pi, half_pi)?;
        let q = check_quaternion(quaternion(x))?;
        let b = q.to_dcm();

        let (vt, alpha, beta) = (x[idx::VT], x[idx::ALPHA], x[idx::BETA]);
        let uvw = body_velocity_fps(vt, alpha, beta);
        let pqr = [x[idx::P], x[idx::Q], x[idx::R]];
        let gust = self.airframe.gust();
        let (alt, power) = (x[idx::ALT], x[idx::POWER]);
        let air = if gust.is_zero() {
            AirRelative {
                vt_fps: vt,
                alpha_rad: alpha,
                beta_rad: beta,
                p_rps: pqr[0],
                q_rps: pqr[1],
                r_rps: pqr[2],
                alt_ft: alt,
                power_pct: power,
            }
        } else {
            AirRelative::in_gust(uvw, pqr, &gust, alt, power)
        };
        let loads = self.airframe.loads(&air, u)?;
        let mp = self.airframe.mass_properties();
        let g = mp.g_fps2;
        let f = loads.specific_force_fps2(mp);
        // Gravity in body axes: B · [0, 0, g] (third column of B).
        let gb = [g * b[0][2], g * b[1][2], g * b[2][2]];
        let [p, qr, r] = pqr;
        let [uu, vv, ww] = uvw;
        let uvw_dot = [
            r * vv - qr * ww + gb[0] + f[0],
            p * ww - r * uu + gb[1] + f[1],
            qr * uu - p * vv + gb[2] + f[2],
        ];
        let mut xd = [0.0; 14];
        let [vt_dot, alpha_dot, beta_dot] = wind_axis_rates(vt, beta.cos(), uvw, uvw_dot);
        xd[idx::VT] = vt_dot;
        xd[idx::ALPHA] = alpha_dot;
        xd[idx::BETA] = beta_dot;
        xd[idx::Q0..idx::Q0 + 4].copy_from_slice(&quaternion(x).derivative(pqr));
        let omega_dot = angular_acceleration(pqr, &loads.fm, mp);
        xd[idx::P..=idx::R].copy_from_slice(&omega_dot);
        let ned = q.rotate_inverse(uvw);
        let [wn, we, wd] = self.airframe.wind_ned_fps();
        xd[idx::NORTH] = ned[0] + wn;
        xd[idx::EAST] = ned[1] + we;
        xd[idx::ALT] = -(ned[2] + wd);
        xd[idx::POWER] = loads.power_dot_pct_ps;

        let an_pilot =
            normal_load_factor_at_g(f[2], pqr, omega_dot, self.airframe.pilot_station_ft(), g);
        let (phi, theta, psi) = q.to_euler_rad();
        let mut outputs = [0.0; 9];
        outputs[..6].copy_from_slice(&loads.outputs(f, g, an_pilot));
        outputs[out::PHI..].copy_from_slice(&[phi, theta, psi]);
        Ok(Derivatives {
            state_dot: xd,
            outputs,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_indices_name_the_state_table() {
        let at = |i: usize| STATE_INFO[i].name;
        let named = [
            (idx::VT, "vt_fps"),
            (idx::ALPHA, "alpha_rad"),
            (idx::BETA, "beta_rad"),
            (idx::Q0, "quat0"),
            (idx::P, "p_rps"),
            (idx::Q, "q_rps"),
            (idx::R, "r_rps"),
            (idx::NORTH, "north_ft"),
            (idx::EAST, "east_ft"),
            (idx::ALT, "alt_ft"),
            (idx::POWER, "power_pct"),
        ];
        for (i, name) in named {
            assert_eq!(at(i), name);
        }
    }
}
