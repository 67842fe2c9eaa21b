//! Attitude quaternions (Stevens & Lewis 3rd ed., Sec. 1.8).
//!
//! A [`Quaternion`] `q = w + x i + y j + z k` is stored **scalar first** and, as attitude,
//! always means the rotation **from a reference frame to the body frame** (NED → body in the
//! flat-Earth model, ECI → body in the round-Earth model of DESIGN §4.2). Its direction-cosine
//! matrix [`Quaternion::to_dcm`] is the book's `B` with `v_body = B v_ref`; the 3-2-1 Euler
//! angles (yaw ψ, then pitch θ, then roll φ) describe the same rotation.
//!
//! Multiplication is the Hamilton product (`i j = k`). With the convention above it composes
//! frames left to right: if `q_ab` takes frame a to frame b and `q_bc` takes b to c, then
//! `q_ac = q_ab ⊗ q_bc` and `B(q_ac) = B(q_bc) B(q_ab)`.
//!
//! The kinematics `q̇ = ½ Ω(ω) q = ½ q ⊗ (0, ω)` ([`Quaternion::derivative`]) are regular at
//! every attitude. The Euler-angle rates `φ̇ = p + tanθ (q sinφ + r cosφ)`,
//! `θ̇ = q cosφ − r sinφ`, `ψ̇ = (q sinφ + r cosφ)/cosθ` (book eq. 1.4-4) divide by `cosθ`
//! and are singular at θ = ±90°; that is why the round-Earth state carries a quaternion and
//! gives Euler angles only as outputs ([`Quaternion::to_euler_rad`]).
//!
//! Everything here is `Copy`, allocation-free and `#[inline]`.

use std::ops::Mul;

use crate::math::vec3::cross;

/// A quaternion `w + x i + y j + z k`, scalar part first.
///
/// As an attitude it is the rotation from a reference frame to the body frame (see the
/// module documentation); only unit quaternions are rotations, and `q` and `−q` are the same
/// rotation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Quaternion {
    /// Scalar part (the book's q0).
    pub w: f64,
    /// i component (q1).
    pub x: f64,
    /// j component (q2).
    pub y: f64,
    /// k component (q3).
    pub z: f64,
}

/// A direction-cosine matrix, row-major: `m[i][j]` is row i, column j.
pub type Dcm = [[f64; 3]; 3];

impl Quaternion {
    /// The identity rotation (body frame aligned with the reference frame).
    pub const IDENTITY: Quaternion = Quaternion {
        w: 1.0,
        x: 0.0,
        y: 0.0,
        z: 0.0,
    };

    /// A quaternion from its four components, scalar first.
    #[inline]
    pub const fn new(w: f64, x: f64, y: f64, z: f64) -> Self {
        Quaternion { w, x, y, z }
    }

    /// From `[w, x, y, z]` (the layout of a state vector's four quaternion states).
    #[inline]
    pub const fn from_array(q: [f64; 4]) -> Self {
        Quaternion::new(q[0], q[1], q[2], q[3])
    }

    /// As `[w, x, y, z]`.
    #[inline]
    pub const fn to_array(self) -> [f64; 4] {
        [self.w, self.x, self.y, self.z]
    }

    /// The rotation of the *frame* by `angle_rad` about the unit vector `axis` (right-hand
    /// rule): `q = (cos(angle/2), sin(angle/2) axis)`. `axis` must be a unit vector.
    #[inline]
    pub fn from_axis_angle_rad(axis: [f64; 3], angle_rad: f64) -> Self {
        let (s, c) = (0.5 * angle_rad).sin_cos();
        Quaternion::new(c, s * axis[0], s * axis[1], s * axis[2])
    }

    /// From 3-2-1 Euler angles (roll φ, pitch θ, yaw ψ; reference → body: first ψ about z,
    /// then θ about the new y, then φ about the new x). Book Sec. 1.8:
    ///
    /// `q0 = cφ cθ cψ + sφ sθ sψ`, `q1 = sφ cθ cψ − cφ sθ sψ`,
    /// `q2 = cφ sθ cψ + sφ cθ sψ`, `q3 = cφ cθ sψ − sφ sθ cψ` (half angles).
    #[inline]
    pub fn from_euler_rad(phi_rad: f64, theta_rad: f64, psi_rad: f64) -> Self {
        let (sp, cp) = (0.5 * phi_rad).sin_cos();
        let (st, ct) = (0.5 * theta_rad).sin_cos();
        let (ss, cs) = (0.5 * psi_rad).sin_cos();
        Quaternion::new(
            cp * ct * cs + sp * st * ss,
            sp * ct * cs - cp * st * ss,
            cp * st * cs + sp * ct * ss,
            cp * ct * ss - sp * st * cs,
        )
    }

    /// The 3-2-1 Euler angles `(φ, θ, ψ)` of a unit quaternion, with φ, ψ ∈ (−π, π] and
    /// θ ∈ [−π/2, π/2].
    ///
    /// θ is computed as `atan2(−B13, √(B11² + B12²))` rather than `asin(−B13)`: the argument
    /// cannot leave [−1, 1] and θ stays accurate to ~1e-16 rad right up to ±90°. At gimbal
    /// lock (`cos θ < 1e-12`) only φ − ψ (θ = 90°) or φ + ψ (θ = −90°) is defined; there φ is
    /// set to 0 and ψ carries the whole rotation about the vertical.
    #[inline]
    pub fn to_euler_rad(self) -> (f64, f64, f64) {
        let m = self.to_dcm();
        let cos_theta = m[0][0].hypot(m[0][1]);
        let theta = (-m[0][2]).atan2(cos_theta);
        if cos_theta < 1e-12 {
            // B21 = ∓sin(ψ ∓ φ), B22 = cos(ψ ∓ φ) with φ = 0.
            let psi = (-m[1][0]).atan2(m[1][1]);
            return (0.0, theta, psi);
        }
        let phi = m[1][2].atan2(m[2][2]);
        let psi = m[0][1].atan2(m[0][0]);
        (phi, theta, psi)
    }

    /// The reference → body direction-cosine matrix `B` (`v_body = B v_ref`) of a unit
    /// quaternion (book Sec. 1.8):
    ///
    /// ```text
    /// B = | q0²+q1²−q2²−q3²   2(q1q2+q0q3)     2(q1q3−q0q2)    |
    ///     | 2(q1q2−q0q3)     q0²−q1²+q2²−q3²   2(q2q3+q0q1)    |
    ///     | 2(q1q3+q0q2)     2(q2q3−q0q1)     q0²−q1²−q2²+q3² |
    /// ```
    ///
    /// For the quaternion of Euler angles (φ, θ, ψ) it equals the 3-2-1 product
    /// `R_x(φ) R_y(θ) R_z(ψ)` of the book's eq. 1.3-20.
    #[inline]
    pub fn to_dcm(self) -> Dcm {
        let Quaternion { w, x, y, z } = self;
        let (ww, xx, yy, zz) = (w * w, x * x, y * y, z * z);
        let (xy, xz, yz) = (x * y, x * z, y * z);
        let (wx, wy, wz) = (w * x, w * y, w * z);
        [
            [ww + xx - yy - zz, 2.0 * (xy + wz), 2.0 * (xz - wy)],
            [2.0 * (xy - wz), ww - xx + yy - zz, 2.0 * (yz + wx)],
            [2.0 * (xz + wy), 2.0 * (yz - wx), ww - xx - yy + zz],
        ]
    }

    /// The unit quaternion of a reference → body direction-cosine matrix (the inverse of
    /// [`Quaternion::to_dcm`]), by Shepperd's method: of `4q0² = 1 + tr B` and
    /// `4qi² = 1 + 2Bii − tr B`, the largest is used for the square root and the others follow
    /// from the off-diagonal sums and differences, so no division by a small number occurs.
    /// The result is normalized and has `w ≥ 0`. `m` should be orthonormal (a rotation).
    #[inline]
    pub fn from_dcm(m: &Dcm) -> Self {
        let tr = m[0][0] + m[1][1] + m[2][2];
        let cands = [
            1.0 + tr,
            1.0 + 2.0 * m[0][0] - tr,
            1.0 + 2.0 * m[1][1] - tr,
            1.0 + 2.0 * m[2][2] - tr,
        ];
        let mut k = 0;
        for i in 1..4 {
            if cands[i] > cands[k] {
                k = i;
            }
        }
        // 4 q_k² = cands[k]; the rest from 4 q_k q_j.
        let s = cands[k].sqrt(); // = 2 |q_k|
        let f = 0.5 / s; // 1/(4 q_k) · ... with q_k = s/2
        let d23 = m[1][2] - m[2][1]; // 4 q0 q1
        let d31 = m[2][0] - m[0][2]; // 4 q0 q2
        let d12 = m[0][1] - m[1][0]; // 4 q0 q3
        let s12 = m[0][1] + m[1][0]; // 4 q1 q2
        let s13 = m[0][2] + m[2][0]; // 4 q1 q3
        let s23 = m[1][2] + m[2][1]; // 4 q2 q3
        let q = match k {
            0 => Quaternion::new(0.5 * s, d23 * f, d31 * f, d12 * f),
            1 => Quaternion::new(d23 * f, 0.5 * s, s12 * f, s13 * f),
            2 => Quaternion::new(d31 * f, s12 * f, 0.5 * s, s23 * f),
            _ => Quaternion::new(d12 * f, s13 * f, s23 * f, 0.5 * s),
        };
        let q = q.normalized();
        if q.w < 0.0 {
            -q
        } else {
            q
        }
    }

    /// The conjugate `(w, −x, −y, −z)`; for a unit quaternion the inverse rotation
    /// (body → reference).
    #[inline]
    pub fn conjugate(self) -> Self {
        Quaternion::new(self.w, -self.x, -self.y, -self.z)
    }

    /// The Euclidean norm `√(w² + x² + y² + z²)`.
    #[inline]
    pub fn norm(self) -> f64 {
        (self.w * self.w + self.x * self.x + self.y * self.y + self.z * self.z).sqrt()
    }

    /// The quaternion divided by its norm (after integration steps: DESIGN §4.2 keeps
    /// ‖q‖ = 1 by normalization). A zero quaternion gives NaN components.
    #[inline]
    pub fn normalized(self) -> Self {
        let k = 1.0 / self.norm();
        Quaternion::new(self.w * k, self.x * k, self.y * k, self.z * k)
    }

    /// The Hamilton product `self ⊗ rhs` (also the `*` operator). For attitudes,
    /// `q_ab ⊗ q_bc = q_ac` (a → b, then b → c).
    // `Mul` is implemented too (forwarding here); the inherent method works without
    // importing the trait.
    #[allow(clippy::should_implement_trait)]
    #[inline]
    pub fn mul(self, rhs: Quaternion) -> Self {
        let (a, b) = (self, rhs);
        Quaternion::new(
            a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
            a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
            a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
            a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w,
        )
    }

    /// A reference-frame vector's body-frame components: `B v` (= `q* ⊗ (0, v) ⊗ q` for a
    /// unit quaternion).
    #[inline]
    pub fn rotate(self, v: [f64; 3]) -> [f64; 3] {
        // B v = v + 2 u × (u × v) − 2 w (u × v) with u = (x, y, z) (unit q).
        let u = [self.x, self.y, self.z];
        let t = cross(u, v);
        let t2 = cross(u, t);
        [
            v[0] + 2.0 * (t2[0] - self.w * t[0]),
            v[1] + 2.0 * (t2[1] - self.w * t[1]),
            v[2] + 2.0 * (t2[2] - self.w * t[2]),
        ]
    }

    /// A body-frame vector's reference-frame components: `Bᵀ v` (= `q ⊗ (0, v) ⊗ q*`).
    #[inline]
    pub fn rotate_inverse(self, v: [f64; 3]) -> [f64; 3] {
        self.conjugate().rotate(v)
    }

    /// The kinematics `q̇ = ½ Ω(ω) q` (book Sec. 1.8) for this reference → body quaternion
    /// and the body-axis angular rate of the body relative to the reference frame
    /// `ω = (p, q, r)` in rad/s, with
    ///
    /// ```text
    /// Ω(ω) = | 0  −p  −q  −r |
    ///        | p   0   r  −q |
    ///        | q  −r   0   p |
    ///        | r   q  −p   0 |
    /// ```
    ///
    /// Returned as `[ẇ, ẋ, ẏ, ż]` in 1/s. It equals `½ q ⊗ (0, ω)`.
    #[inline]
    pub fn derivative(self, omega_body_rps: [f64; 3]) -> [f64; 4] {
        let [p, q, r] = omega_body_rps;
        let Quaternion { w, x, y, z } = self;
        [
            0.5 * (-p * x - q * y - r * z),
            0.5 * (p * w + r * y - q * z),
            0.5 * (q * w - r * x + p * z),
            0.5 * (r * w + q * x - p * y),
        ]
    }
}

impl Mul for Quaternion {
    type Output = Quaternion;

    /// The Hamilton product; see [`Quaternion::mul`].
    #[inline]
    fn mul(self, rhs: Quaternion) -> Quaternion {
        Quaternion::mul(self, rhs)
    }
}

impl std::ops::Neg for Quaternion {
    type Output = Quaternion;

    /// All four components negated (the same rotation).
    #[inline]
    fn neg(self) -> Quaternion {
        Quaternion::new(-self.w, -self.x, -self.y, -self.z)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn identity_and_axis_rotation() {
        assert_eq!(Quaternion::IDENTITY.to_dcm()[1][1], 1.0);
        // Frame yawed +90°: the reference north axis (x) is body −y.
        let q = Quaternion::from_axis_angle_rad([0.0, 0.0, 1.0], std::f64::consts::FRAC_PI_2);
        let v = q.rotate([1.0, 0.0, 0.0]);
        assert!((v[0]).abs() < 1e-15 && (v[1] + 1.0).abs() < 1e-15 && v[2].abs() < 1e-15);
        let back = q.rotate_inverse(v);
        assert!((back[0] - 1.0).abs() < 1e-15);
    }

    #[test]
    fn rotate_matches_dcm() {
        let q = Quaternion::from_euler_rad(0.3, -0.7, 2.1);
        let m = q.to_dcm();
        let v = [1.5, -2.0, 0.25];
        let r = q.rotate(v);
        for i in 0..3 {
            let want: f64 = (0..3).map(|j| m[i][j] * v[j]).sum();
            assert!((r[i] - want).abs() < 1e-14);
        }
    }

    #[test]
    fn gimbal_lock_keeps_the_rotation() {
        for theta in [std::f64::consts::FRAC_PI_2, -std::f64::consts::FRAC_PI_2] {
            let q = Quaternion::from_euler_rad(0.4, theta, -1.1);
            let (phi, th, psi) = q.to_euler_rad();
            let q2 = Quaternion::from_euler_rad(phi, th, psi);
            let a = q.to_dcm();
            let b = q2.to_dcm();
            for i in 0..3 {
                for j in 0..3 {
                    assert!((a[i][j] - b[i][j]).abs() < 1e-12, "θ = {theta}");
                }
            }
        }
    }
}
