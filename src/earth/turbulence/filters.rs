//! The forming filters, discretized exactly for white noise (Van Loan's method for the
//! third-order channels, the closed form for the first-order ones), cached on a log grid.

use nalgebra::SMatrix;

/// Exact discretization of one first-order unit-variance channel `ẋ = −a x + √(2a) n`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct FirstOrder {
    pub(super) phi: f64,
    pub(super) gain: f64,
}

impl FirstOrder {
    pub(super) fn new(rate_per_s: f64, dt_s: f64) -> Self {
        let theta = rate_per_s * dt_s;
        FirstOrder {
            phi: (-theta).exp(),
            gain: (-(-2.0 * theta).exp_m1()).sqrt(),
        }
    }
}

/// Exact discretization of a three-state channel: the Dryden v/w shape filter (two states)
/// followed by the lag of the angular gust (`q_g` or `r_g`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct ThirdOrder {
    pub(super) phi: [[f64; 3]; 3],
    /// Lower-triangular factor of the discrete noise covariance.
    pub(super) chol: [[f64; 3]; 3],
}

pub(super) const SQRT3: f64 = 1.732_050_807_568_877_2;

/// Output row of the normalized Dryden v/w filter: `y = √3 z₁ + (1 − √3) z₂`, unit variance.
pub(super) fn dryden_shape(x: &[f64; 3]) -> f64 {
    SQRT3 * x[0] + (1.0 - SQRT3) * x[1]
}

impl ThirdOrder {
    /// `a = V/L` (Dryden corner), `c = 1/T` of the angular lag (`πV/4b` or `πV/3b`).
    ///
    /// States: `ż₁ = −a z₁ + √a n`, `ż₂ = a (z₁ − z₂)`, `ξ̇ = c (y − ξ)` with
    /// `y = √3 z₁ + (1 − √3) z₂`; then `y` has the one-sided Dryden spectrum
    /// `(1/(πa)) (1 + 3ω²/a²)/(1 + ω²/a²)²` (unit variance), and `z` has the stationary
    /// covariance `[[1/2, 1/4], [1/4, 1/4]]` whatever `a`.
    pub(super) fn new(a_per_s: f64, c_per_s: f64, dt_s: f64) -> Self {
        let (a, c) = (a_per_s, c_per_s);
        #[rustfmt::skip]
        let a_mat = SMatrix::<f64, 3, 3>::new(
            -a, 0.0, 0.0,
            a, -a, 0.0,
            c * SQRT3, c * (1.0 - SQRT3), -c,
        );
        let mut q = SMatrix::<f64, 3, 3>::zeros();
        q[(0, 0)] = a;
        // Van Loan (1978): exp([[−A, Q], [0, Aᵀ]] dt) = [[·, F12], [0, F22]],
        // Φ = F22ᵀ, Q_d = Φ F12.
        let mut m = SMatrix::<f64, 6, 6>::zeros();
        m.fixed_view_mut::<3, 3>(0, 0).copy_from(&(-a_mat * dt_s));
        m.fixed_view_mut::<3, 3>(0, 3).copy_from(&(q * dt_s));
        m.fixed_view_mut::<3, 3>(3, 3)
            .copy_from(&(a_mat.transpose() * dt_s));
        let e = m.exp();
        let phi = e.fixed_view::<3, 3>(3, 3).transpose();
        let qd = phi * e.fixed_view::<3, 3>(0, 3);
        let qd = (qd + qd.transpose()) * 0.5;
        ThirdOrder {
            phi: to_array(&phi),
            chol: cholesky_clamped(&to_array(&qd)),
        }
    }

    pub(super) fn step(&self, x: &[f64; 3], e: &[f64; 3]) -> [f64; 3] {
        let mut out = [0.0; 3];
        for (i, o) in out.iter_mut().enumerate() {
            let mut s = 0.0;
            for j in 0..3 {
                s += self.phi[i][j] * x[j] + self.chol[i][j] * e[j];
            }
            *o = s;
        }
        out
    }
}

pub(super) fn to_array(m: &SMatrix<f64, 3, 3>) -> [[f64; 3]; 3] {
    let mut out = [[0.0; 3]; 3];
    for (i, row) in out.iter_mut().enumerate() {
        for (j, v) in row.iter_mut().enumerate() {
            *v = m[(i, j)];
        }
    }
    out
}

/// Cholesky factor of a symmetric positive semi-definite 3×3 matrix; pivots that round-off
/// makes slightly negative (a nearly singular `Q_d` at tiny `dt`) are taken as zero.
pub(super) fn cholesky_clamped(q: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    let mut l = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..=i {
            let s = q[i][j] - (0..j).map(|k| l[i][k] * l[j][k]).sum::<f64>();
            if i == j {
                l[i][i] = s.max(0.0).sqrt();
            } else if l[j][j] > 0.0 {
                l[i][j] = s / l[j][j];
            }
        }
    }
    l
}

/// Relative spacing of the logarithmic grid that `V` and the scale lengths are snapped to
/// for the cached discretization (see the module docs).
pub const FILTER_GRID: f64 = 1e-3;

/// `x` snapped to the logarithmic grid, and its grid index (the cache key).
pub(super) fn snap(x: f64) -> (f64, i64) {
    let k = (x.ln() / FILTER_GRID).round();
    ((k * FILTER_GRID).exp(), k as i64)
}

/// The discrete filters for one `(dt, V, L_u, L_v, L_w)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Discrete {
    pub(super) key: (u64, [i64; 4]),
    pub(super) u: FirstOrder,
    pub(super) p: FirstOrder,
    pub(super) v: ThirdOrder,
    pub(super) w: ThirdOrder,
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::SVector;

    #[test]
    fn third_order_stationary_covariance_is_normalized() {
        // Iterate P ← Φ P Φᵀ + Q_d to its fixed point; the Dryden output y must have unit
        // variance and z the covariance [[1/2, 1/4], [1/4, 1/4]].
        let d = ThirdOrder::new(0.5, 20.0, 0.05);
        let phi = SMatrix::<f64, 3, 3>::from_fn(|i, j| d.phi[i][j]);
        let l = SMatrix::<f64, 3, 3>::from_fn(|i, j| d.chol[i][j]);
        let qd = l * l.transpose();
        let mut p = SMatrix::<f64, 3, 3>::zeros();
        for _ in 0..20_000 {
            p = phi * p * phi.transpose() + qd;
        }
        assert!((p[(0, 0)] - 0.5).abs() < 1e-9);
        assert!((p[(0, 1)] - 0.25).abs() < 1e-9);
        assert!((p[(1, 1)] - 0.25).abs() < 1e-9);
        let c = SVector::<f64, 3>::new(SQRT3, 1.0 - SQRT3, 0.0);
        assert!(((c.transpose() * p * c)[(0, 0)] - 1.0).abs() < 1e-9);
    }

    #[test]
    fn first_order_discretization_at_tiny_steps_keeps_precision() {
        let d = FirstOrder::new(1e-3, 1e-6);
        assert!((d.gain * d.gain / 2e-9 - 1.0).abs() < 1e-6);
    }

    #[test]
    fn cholesky_of_a_known_matrix() {
        let q = [[4.0, 2.0, 0.0], [2.0, 5.0, 1.0], [0.0, 1.0, 2.0]];
        let l = cholesky_clamped(&q);
        for i in 0..3 {
            for j in 0..3 {
                let s: f64 = (0..3).map(|k| l[i][k] * l[j][k]).sum();
                assert!((s - q[i][j]).abs() < 1e-14);
            }
        }
    }
}
