//! Transfer functions of a linear model (Stevens & Lewis Sec. 3.9):
//! `G(s) = c (sI − A)⁻¹ b + d` for one input/output pair, as numerator and denominator
//! polynomials with their zeros and poles.
//!
//! Uses `det(sI − A + b c) = det(sI − A)(1 + c (sI − A)⁻¹ b)`, so the numerator is
//! `det(sI − A + b c) − det(sI − A) + d·det(sI − A)`; characteristic polynomials are built
//! from eigenvalues (real Schur form), roots of the numerator from its companion matrix.

use nalgebra::{Complex, DMatrix};

use crate::analysis::linearize::{LinearModel, Role, UnknownVariable};
use crate::analysis::modes::eigenvalues;

/// A SISO transfer function.
#[derive(Debug, Clone, PartialEq)]
pub struct TransferFunction {
    /// Input name.
    pub input: &'static str,
    /// Output name.
    pub output: &'static str,
    /// Numerator coefficients, highest power first.
    pub numerator: Vec<f64>,
    /// Denominator coefficients, highest power first (monic).
    pub denominator: Vec<f64>,
    /// Roots of the numerator.
    pub zeros: Vec<Complex<f64>>,
    /// Roots of the denominator (the eigenvalues of A).
    pub poles: Vec<Complex<f64>>,
}

/// Monic polynomial with the given roots (conjugate pairs give real coefficients).
pub fn poly_from_roots(roots: &[Complex<f64>]) -> Vec<f64> {
    let mut c = vec![Complex::new(1.0, 0.0)];
    for r in roots {
        let mut next = vec![Complex::new(0.0, 0.0); c.len() + 1];
        for (i, ci) in c.iter().enumerate() {
            next[i] += ci;
            next[i + 1] -= ci * r;
        }
        c = next;
    }
    c.iter().map(|z| z.re).collect()
}

/// Roots of a polynomial (highest power first) via its companion matrix.
pub fn roots(p: &[f64]) -> Vec<Complex<f64>> {
    let first = p.iter().position(|c| *c != 0.0);
    let Some(first) = first else {
        return Vec::new();
    };
    let p = &p[first..];
    let n = p.len() - 1;
    if n == 0 {
        return Vec::new();
    }
    let comp = DMatrix::from_fn(n, n, |i, j| {
        if i == 0 {
            -p[j + 1] / p[0]
        } else if i == j + 1 {
            1.0
        } else {
            0.0
        }
    });
    eigenvalues(&comp)
}

/// The transfer function from `input` to `output` of `model`.
pub fn transfer_function(
    model: &LinearModel,
    input: &str,
    output: &str,
) -> Result<TransferFunction, UnknownVariable> {
    let unknown = |kind, name: &str| UnknownVariable {
        kind,
        name: name.to_string(),
    };
    let j = model
        .index_of(Role::Input, input)
        .ok_or_else(|| unknown("input", input))?;
    let i = model
        .index_of(Role::Output, output)
        .ok_or_else(|| unknown("output", output))?;
    let b = model.b.column(j).into_owned();
    let c = model.c.row(i).into_owned();
    let d = model.d[(i, j)];
    let poles = eigenvalues(&model.a);
    let den = poly_from_roots(&poles);
    let abc = &model.a - &b * &c;
    let with_bc = poly_from_roots(&eigenvalues(&abc));
    let mut num: Vec<f64> = with_bc
        .iter()
        .zip(&den)
        .map(|(x, y)| x - y + d * y)
        .collect();
    // Drop leading coefficients that are round-off of the cancelled s^n terms.
    let scale = num
        .iter()
        .fold(0.0f64, |m, v| m.max(v.abs()))
        .max(f64::MIN_POSITIVE);
    while num.len() > 1 && num[0].abs() <= 1e-10 * scale {
        num.remove(0);
    }
    let zeros = roots(&num);
    Ok(TransferFunction {
        input: model.inputs[j].name,
        output: model.outputs[i].name,
        numerator: num,
        denominator: den,
        zeros,
        poles,
    })
}

impl TransferFunction {
    /// Evaluate `G(s)` at a complex frequency.
    pub fn eval(&self, s: Complex<f64>) -> Complex<f64> {
        let horner = |p: &[f64]| p.iter().fold(Complex::new(0.0, 0.0), |acc, c| acc * s + c);
        horner(&self.numerator) / horner(&self.denominator)
    }
}
