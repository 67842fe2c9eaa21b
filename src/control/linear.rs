//! Continuous-time linear helpers for justifying a controller design (Stevens & Lewis 3rd
//! ed. Sec. 4.5–4.6): series connection, the closed-loop state matrix of a plant under a
//! linear controller, frequency responses, and SISO loop margins.
//!
//! A loop is *broken* at one signal (e.g. the elevator command at the actuator input): the
//! broken-loop system `T(s)` maps the signal injected there to the signal that comes back,
//! and the loop is closed by `u = y`. The return ratio is `L = −T`; margins follow the
//! classical negative-feedback convention on `L`.

use nalgebra::{Complex, DMatrix};

use crate::analysis::modes::eigenvalues;

/// `ẋ = A x + B u`, `y = C x + D u`.
#[derive(Debug, Clone, PartialEq)]
pub struct StateSpace {
    /// State matrix (n × n).
    pub a: DMatrix<f64>,
    /// Input matrix (n × m).
    pub b: DMatrix<f64>,
    /// Output matrix (p × n).
    pub c: DMatrix<f64>,
    /// Feed-through (p × m).
    pub d: DMatrix<f64>,
}

impl StateSpace {
    /// A static gain matrix (no states).
    pub fn gain(d: DMatrix<f64>) -> StateSpace {
        StateSpace {
            a: DMatrix::zeros(0, 0),
            b: DMatrix::zeros(0, d.ncols()),
            c: DMatrix::zeros(d.nrows(), 0),
            d,
        }
    }

    /// Number of states.
    pub fn n(&self) -> usize {
        self.a.nrows()
    }

    /// `first` then `self`: the outputs of `first` drive the inputs of `self`.
    pub fn after(&self, first: &StateSpace) -> StateSpace {
        let (n1, n2) = (first.n(), self.n());
        let mut a = DMatrix::zeros(n1 + n2, n1 + n2);
        a.view_mut((0, 0), (n1, n1)).copy_from(&first.a);
        a.view_mut((n1, 0), (n2, n1))
            .copy_from(&(&self.b * &first.c));
        a.view_mut((n1, n1), (n2, n2)).copy_from(&self.a);
        let mut b = DMatrix::zeros(n1 + n2, first.b.ncols());
        b.view_mut((0, 0), (n1, first.b.ncols()))
            .copy_from(&first.b);
        b.view_mut((n1, 0), (n2, first.b.ncols()))
            .copy_from(&(&self.b * &first.d));
        let mut c = DMatrix::zeros(self.c.nrows(), n1 + n2);
        c.view_mut((0, 0), (self.c.nrows(), n1))
            .copy_from(&(&self.d * &first.c));
        c.view_mut((0, n1), (self.c.nrows(), n2)).copy_from(&self.c);
        StateSpace {
            a,
            b,
            c,
            d: &self.d * &first.d,
        }
    }

    /// The system with its outputs fed back to its inputs, `u = K y + r` (same sizes): the
    /// closed-loop system from `r` to `y`. `None` when `I − K D` is singular.
    pub fn feedback(&self, k: &DMatrix<f64>) -> Option<StateSpace> {
        let m = self.b.ncols();
        // u = (I − K D)⁻¹ (K C x + r)
        let e = (DMatrix::identity(m, m) - k * &self.d).try_inverse()?;
        let bu = &self.b * &e;
        Some(StateSpace {
            a: &self.a + &bu * k * &self.c,
            b: bu.clone(),
            c: &self.c + &self.d * &e * k * &self.c,
            d: &self.d * &e,
        })
    }

    /// `G(jω)` for input `j`, output `i`.
    pub fn frequency_response(&self, i: usize, j: usize, freq_rps: f64) -> Complex<f64> {
        let n = self.n();
        let s = Complex::new(0.0, freq_rps);
        let m = DMatrix::from_fn(n, n, |r, c| {
            let v = Complex::new(-self.a[(r, c)], 0.0);
            if r == c {
                v + s
            } else {
                v
            }
        });
        let b = DMatrix::from_fn(n, 1, |r, _| Complex::new(self.b[(r, j)], 0.0));
        let x = m.lu().solve(&b).unwrap_or_else(|| DMatrix::zeros(n, 1));
        let y: Complex<f64> = (0..n).map(|r| x[(r, 0)] * self.c[(i, r)]).sum();
        y + self.d[(i, j)]
    }
}

/// The largest real part of the eigenvalues of `a` (−∞ for an empty matrix).
pub fn spectral_abscissa(a: &DMatrix<f64>) -> f64 {
    eigenvalues(a)
        .iter()
        .map(|l| l.re)
        .fold(f64::NEG_INFINITY, f64::max)
}

/// Stability margins of a SISO broken loop.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoopMargins {
    /// Factor by which the loop gain may grow before the closed loop goes unstable, dB
    /// (∞ if it never does up to 10⁴).
    pub gain_margin_upper_db: f64,
    /// Factor by which the loop gain may shrink before instability, dB (negative; −∞ if the
    /// loop stays stable down to 10⁻⁴ — e.g. with a stable open loop).
    pub gain_margin_lower_db: f64,
    /// Phase margin at the gain crossover with the least margin, deg.
    pub phase_margin_deg: f64,
    /// That gain-crossover frequency, rad/s.
    pub crossover_rps: f64,
}

/// Margins of the SISO broken loop `t` (closed by `u = y`, return ratio `L = −T`).
///
/// Gain margins are found exactly from the closed-loop eigenvalues of `u = k y` (valid for
/// open-loop-unstable plants like the relaxed-stability F-16, where a Bode reading would
/// mislead); the phase margin from `L(jω)` on a log grid 10⁻³…10³ rad/s, refined by bisection
/// on `|L| = 1`. Returns `None` if the nominal loop (k = 1) is unstable.
pub fn loop_margins(t: &StateSpace) -> Option<LoopMargins> {
    let stable = |k: f64| -> bool {
        let kk = DMatrix::from_element(1, 1, k);
        t.feedback(&kk)
            .is_some_and(|cl| spectral_abscissa(&cl.a) < 0.0)
    };
    if !stable(1.0) {
        return None;
    }
    let edge = |up: bool| -> f64 {
        let f: f64 = if up { 1.05 } else { 1.0 / 1.05 };
        let (mut good, mut k) = (1.0, f);
        while stable(k) {
            good = k;
            k *= f;
            if !(1e-4..=1e4).contains(&k) {
                return if up { f64::INFINITY } else { 0.0 };
            }
        }
        let mut bad = k;
        for _ in 0..60 {
            let mid = (good * bad).sqrt();
            if stable(mid) {
                good = mid;
            } else {
                bad = mid;
            }
        }
        good
    };
    let db = |k: f64| 20.0 * k.log10();
    let l = |w: f64| -t.frequency_response(0, 0, w);
    let (mut pm, mut wc) = (f64::INFINITY, f64::NAN);
    let grid: Vec<f64> = (0..=3000)
        .map(|i| 10f64.powf(-3.0 + 6.0 * i as f64 / 3000.0))
        .collect();
    for w in grid.windows(2) {
        let (g0, g1) = (l(w[0]).norm() - 1.0, l(w[1]).norm() - 1.0);
        if g0.signum() != g1.signum() {
            let (mut lo, mut hi) = (w[0], w[1]);
            for _ in 0..50 {
                let mid = (lo * hi).sqrt();
                if (l(mid).norm() - 1.0).signum() == g0.signum() {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            // Distance of the phase from ±180° (arg in (−180°, 180°]).
            let p = 180.0 - l(lo).arg().to_degrees().abs();
            if p < pm {
                pm = p;
                wc = lo;
            }
        }
    }
    Some(LoopMargins {
        gain_margin_upper_db: db(edge(true)),
        gain_margin_lower_db: db(edge(false)),
        phase_margin_deg: pm,
        crossover_rps: wc,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn siso(a: &[f64], b: &[f64], c: &[f64], d: f64) -> StateSpace {
        let n = b.len();
        StateSpace {
            a: DMatrix::from_row_slice(n, n, a),
            b: DMatrix::from_column_slice(n, 1, b),
            c: DMatrix::from_row_slice(1, n, c),
            d: DMatrix::from_element(1, 1, d),
        }
    }

    #[test]
    fn margins_of_k_over_s_plus_1_cubed() {
        // L = 4/(s+1)³: phase crossover at ω = √3 where |L| = 4/8 → GM = 2 (6.02 dB);
        // gain crossover |L| = 1 at ω = √(4^(2/3) − 1), PM = 180 − 3·atan(ω).
        let one = siso(&[-1.0], &[1.0], &[1.0], 0.0);
        let l = one.after(&one).after(&one);
        let t = StateSpace {
            c: -4.0 * &l.c,
            ..l
        };
        let m = loop_margins(&t).unwrap();
        assert!(
            (m.gain_margin_upper_db - 20.0 * 2f64.log10()).abs() < 1e-6,
            "{m:?}"
        );
        let wc = (4f64.powf(2.0 / 3.0) - 1.0).sqrt();
        assert!((m.crossover_rps - wc).abs() < 1e-6);
        assert!((m.phase_margin_deg - (180.0 - 3.0 * wc.atan().to_degrees())).abs() < 1e-4);
        assert_eq!(m.gain_margin_lower_db, f64::NEG_INFINITY);
    }

    #[test]
    fn feedback_of_an_integrator() {
        // ẋ = u, y = x, u = −2 y + r  →  ẋ = −2 x + r.
        let s = siso(&[0.0], &[1.0], &[1.0], 0.0);
        let cl = s.feedback(&DMatrix::from_element(1, 1, -2.0)).unwrap();
        assert_eq!(cl.a[(0, 0)], -2.0);
    }
}
