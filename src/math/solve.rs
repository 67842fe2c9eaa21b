//! Nonlinear least squares for trim: Levenberg–Marquardt on a residual vector, with a
//! Nelder–Mead simplex (the book's trim method) as a fallback for poor starting points.

use nalgebra::{DMatrix, DVector};

/// Solver settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolveOptions {
    /// Converged when the residual's Euclidean norm is at or below this.
    pub tolerance: f64,
    /// Iteration limit for Levenberg–Marquardt.
    pub max_iterations: usize,
    /// Finite-difference step for the Jacobian, relative to each unknown's scale.
    pub fd_step: f64,
}

impl Default for SolveOptions {
    fn default() -> Self {
        SolveOptions {
            tolerance: 1e-10,
            max_iterations: 200,
            fd_step: 1e-6,
        }
    }
}

/// A solution (converged or the best point found).
#[derive(Debug, Clone, PartialEq)]
pub struct Solution {
    /// Unknowns.
    pub z: Vec<f64>,
    /// Residual norm at `z`.
    pub residual: f64,
    /// Iterations used (LM iterations, plus simplex iterations if it ran).
    pub iterations: usize,
    /// True when `residual <= tolerance`.
    pub converged: bool,
}

fn norm(r: &[f64]) -> f64 {
    r.iter().map(|v| v * v).sum::<f64>().sqrt()
}

/// Evaluate, mapping model failures and non-finite residuals to `None`.
fn eval<E>(f: &mut impl FnMut(&[f64]) -> Result<Vec<f64>, E>, z: &[f64]) -> Option<Vec<f64>> {
    match f(z) {
        Ok(r) if r.iter().all(|v| v.is_finite()) => Some(r),
        _ => None,
    }
}

/// Levenberg–Marquardt with Marquardt's diagonal scaling and a central-difference Jacobian.
///
/// `scale[i]` is the typical size of unknown `i` (sets the finite-difference step). Returns
/// the best point found; `converged` says whether it meets the tolerance. `None` only when
/// the residual cannot be evaluated at `z0`.
pub fn levenberg_marquardt<E>(
    mut f: impl FnMut(&[f64]) -> Result<Vec<f64>, E>,
    z0: &[f64],
    scale: &[f64],
    opts: &SolveOptions,
) -> Option<Solution> {
    let n = z0.len();
    let mut z = z0.to_vec();
    let mut r = eval(&mut f, &z)?;
    let m = r.len();
    let mut rn = norm(&r);
    // Start close to Gauss–Newton (quadratic convergence near a solution); the damping grows
    // only when a step fails to reduce the residual.
    let mut lambda = 1e-9;
    let mut iterations = 0;
    while rn > opts.tolerance && iterations < opts.max_iterations {
        iterations += 1;
        // Central-difference Jacobian.
        let mut jac = DMatrix::<f64>::zeros(m, n);
        let mut ok = true;
        for j in 0..n {
            let h = opts.fd_step * scale[j].max(z[j].abs());
            let mut zp = z.clone();
            let mut zm = z.clone();
            zp[j] += h;
            zm[j] -= h;
            match (eval(&mut f, &zp), eval(&mut f, &zm)) {
                (Some(rp), Some(rm)) => {
                    for i in 0..m {
                        jac[(i, j)] = (rp[i] - rm[i]) / (2.0 * h);
                    }
                }
                _ => {
                    ok = false;
                    break;
                }
            }
        }
        if !ok {
            break;
        }
        let jt = jac.transpose();
        let jtj = &jt * &jac;
        let g = &jt * DVector::from_column_slice(&r);
        let mut improved = false;
        for _ in 0..30 {
            let mut a = jtj.clone();
            for i in 0..n {
                a[(i, i)] += lambda * jtj[(i, i)].max(1e-12);
            }
            let Some(delta) = a.lu().solve(&(-&g)) else {
                lambda *= 10.0;
                continue;
            };
            let z_new: Vec<f64> = z.iter().zip(delta.iter()).map(|(a, b)| a + b).collect();
            if let Some(r_new) = eval(&mut f, &z_new) {
                let rn_new = norm(&r_new);
                if rn_new < rn {
                    z = z_new;
                    r = r_new;
                    rn = rn_new;
                    lambda = (lambda / 5.0).max(1e-15);
                    improved = true;
                    break;
                }
            }
            lambda *= 4.0;
            if lambda > 1e16 {
                break;
            }
        }
        if !improved {
            break;
        }
    }
    Some(Solution {
        converged: rn <= opts.tolerance,
        z,
        residual: rn,
        iterations,
    })
}

/// Nelder–Mead simplex minimization of `‖f(z)‖²` (the book's trim routine), starting from a
/// simplex of steps `scale` around `z0`. Returns the best vertex.
pub fn nelder_mead<E>(
    mut f: impl FnMut(&[f64]) -> Result<Vec<f64>, E>,
    z0: &[f64],
    scale: &[f64],
    max_iterations: usize,
) -> Option<Solution> {
    let n = z0.len();
    let mut cost = |z: &[f64]| eval(&mut f, z).map(|r| norm(&r)).unwrap_or(f64::INFINITY);
    let mut pts: Vec<Vec<f64>> = vec![z0.to_vec()];
    for j in 0..n {
        let mut p = z0.to_vec();
        p[j] += scale[j];
        pts.push(p);
    }
    let mut vals: Vec<f64> = pts.iter().map(|p| cost(p)).collect();
    if !vals[0].is_finite() {
        return None;
    }
    let mut it = 0;
    while it < max_iterations {
        it += 1;
        let mut order: Vec<usize> = (0..=n).collect();
        order.sort_by(|a, b| vals[*a].total_cmp(&vals[*b]));
        pts = order.iter().map(|&i| pts[i].clone()).collect();
        vals = order.iter().map(|&i| vals[i]).collect();
        if vals[n] - vals[0] <= 1e-15 * (1.0 + vals[0]) && vals[0].is_finite() {
            break;
        }
        let centroid: Vec<f64> = (0..n)
            .map(|j| pts[..n].iter().map(|p| p[j]).sum::<f64>() / n as f64)
            .collect();
        let along = |t: f64| -> Vec<f64> {
            (0..n)
                .map(|j| centroid[j] + t * (pts[n][j] - centroid[j]))
                .collect()
        };
        let xr = along(-1.0);
        let fr = cost(&xr);
        if fr < vals[0] {
            let xe = along(-2.0);
            let fe = cost(&xe);
            if fe < fr {
                pts[n] = xe;
                vals[n] = fe;
            } else {
                pts[n] = xr;
                vals[n] = fr;
            }
        } else if fr < vals[n - 1] {
            pts[n] = xr;
            vals[n] = fr;
        } else {
            let (xc, fc) = if fr < vals[n] {
                let x = along(-0.5);
                let v = cost(&x);
                (x, v)
            } else {
                let x = along(0.5);
                let v = cost(&x);
                (x, v)
            };
            if fc < vals[n].min(fr) {
                pts[n] = xc;
                vals[n] = fc;
            } else {
                // Shrink every vertex halfway towards the best one.
                let (best, rest) = pts.split_first_mut().expect("n + 1 vertices");
                for (p, v) in rest.iter_mut().zip(&mut vals[1..]) {
                    for (pj, bj) in p.iter_mut().zip(best.iter()) {
                        *pj = bj + 0.5 * (*pj - bj);
                    }
                    *v = cost(p);
                }
            }
        }
    }
    let best = (0..=n).min_by(|a, b| vals[*a].total_cmp(&vals[*b]))?;
    Some(Solution {
        z: pts[best].clone(),
        residual: vals[best],
        iterations: it,
        converged: false,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lm_solves_a_nonlinear_system_to_machine_precision() {
        // x² + y² = 4, x·y = 1 — a root near (1.93, 0.52).
        let f = |z: &[f64]| -> Result<Vec<f64>, ()> {
            Ok(vec![z[0] * z[0] + z[1] * z[1] - 4.0, z[0] * z[1] - 1.0])
        };
        let s = levenberg_marquardt(f, &[2.0, 0.3], &[1.0, 1.0], &SolveOptions::default()).unwrap();
        assert!(s.converged && s.residual <= 1e-10, "{s:?}");
        let x = ((4.0 + 12f64.sqrt()) / 2.0).sqrt();
        assert!((s.z[0] - x).abs() < 1e-12 && (s.z[1] - 1.0 / x).abs() < 1e-12);
    }

    #[test]
    fn simplex_finds_the_rosenbrock_minimum() {
        let f = |z: &[f64]| -> Result<Vec<f64>, ()> {
            Ok(vec![10.0 * (z[1] - z[0] * z[0]), 1.0 - z[0]])
        };
        let s = nelder_mead(f, &[-1.2, 1.0], &[0.5, 0.5], 5000).unwrap();
        assert!(
            (s.z[0] - 1.0).abs() < 1e-4 && (s.z[1] - 1.0).abs() < 1e-4,
            "{s:?}"
        );
    }
}
