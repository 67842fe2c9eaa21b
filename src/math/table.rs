//! Lookup tables: piecewise-linear interpolation with linear extrapolation on every axis.
//!
//! This is the book's table rule (Stevens & Lewis, App. A, functions CX, CM, CL, ..., THRUST):
//! locate the segment that holds the argument, clamping the segment index to the end
//! segments, and interpolate linearly within it — so beyond the end breakpoints the end
//! segment is extended linearly (the book's `|DA|` may exceed 1). One [`Table`] type serves
//! 1-D and 2-D data. Breakpoints may be non-uniform; uniformly spaced axes (all of the
//! book's) take a division instead of a search.

use crate::error::DataError;
use crate::math::lane::Lane;

/// One interpolation axis: strictly increasing breakpoints.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    breakpoints: Vec<f64>,
    /// `Some(1/step)` when the breakpoints are uniformly spaced (within round-off).
    uniform_inv_step: Option<f64>,
}

/// Where an argument falls on an [`Axis`]: the segment `[i, i+1]` and the fraction `f`
/// along it (`f < 0` or `f > 1` when extrapolating); per lane for a block of lanes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Position<L: Lane = f64> {
    /// Index of the segment's lower breakpoint, `0 ..= len-2`.
    pub index: L::Index,
    /// Fraction along the segment.
    pub frac: L,
}

impl Axis {
    /// An axis from breakpoints; they must be finite, strictly increasing, at least two.
    pub fn new(breakpoints: Vec<f64>) -> Result<Self, String> {
        if breakpoints.len() < 2 {
            return Err(format!(
                "needs at least 2 breakpoints, has {}",
                breakpoints.len()
            ));
        }
        if let Some(i) = breakpoints.iter().position(|b| !b.is_finite()) {
            return Err(format!("breakpoint {i} is not finite ({})", breakpoints[i]));
        }
        if let Some(i) = breakpoints.windows(2).position(|w| w[1] <= w[0]) {
            return Err(format!(
                "breakpoints must be strictly increasing: [{i}] = {} is followed by {}",
                breakpoints[i],
                breakpoints[i + 1]
            ));
        }
        // Uniform within round-off of the written decimals (0.2·3 ≠ 0.6 in binary): the
        // division then finds the segment, off by one only within an ulp of a breakpoint,
        // where the neighbouring segment gives the same value to the ulp; the fraction is
        // always taken from the actual breakpoints.
        let step = breakpoints[1] - breakpoints[0];
        let uniform = breakpoints
            .iter()
            .enumerate()
            .all(|(i, b)| (*b - (breakpoints[0] + step * i as f64)).abs() <= 1e-9 * step);
        Ok(Axis {
            uniform_inv_step: uniform.then_some(1.0 / step),
            breakpoints,
        })
    }

    /// The breakpoints.
    pub fn breakpoints(&self) -> &[f64] {
        &self.breakpoints
    }

    /// Number of breakpoints.
    pub fn len(&self) -> usize {
        self.breakpoints.len()
    }

    /// Always false: an axis has at least two breakpoints.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// Segment index of `x` on a non-uniform axis (binary search), clamped to the ends.
    #[inline(never)]
    fn search(&self, x: f64) -> usize {
        let last = self.breakpoints.len() - 2;
        self.breakpoints[1..=last].partition_point(|b| *b <= x)
    }

    /// Locate `x` (one value or a block of lanes): segment index clamped to the end
    /// segments, fraction unclamped.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn locate<L: Lane>(&self, x: L) -> Position<L> {
        let bp = &self.breakpoints;
        let last = bp.len() - 2;
        let index = match self.uniform_inv_step {
            None => x.index_with(|v| self.search(v)),
            // The multiplication may land one segment off within an ulp of a breakpoint;
            // the fraction below then comes out as exactly 0 or 1 of the neighbouring
            // segment, which gives the same value ([`Lane::segment`] truncates and clamps).
            Some(inv_step) => L::segment((x - bp[0]) * inv_step, last),
        };
        let (lo, hi) = (L::gather(bp, index), L::gather(bp, index + 1));
        let frac = (x - lo) / (hi - lo);
        Position { index, frac }
    }
}

/// A 1-D or 2-D table of values over [`Axis`] breakpoints.
///
/// A 2-D table's values are row-major: `value(row, col)` with rows along the first axis.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    rows: Option<Axis>,
    cols: Axis,
    values: Vec<f64>,
}

impl Table {
    /// A 1-D table over `cols`.
    pub fn new_1d(cols: Axis, values: Vec<f64>) -> Result<Self, String> {
        if values.len() != cols.len() {
            return Err(format!(
                "has {} values, its axis has {} breakpoints",
                values.len(),
                cols.len()
            ));
        }
        check_finite(&values, None)?;
        Ok(Table {
            rows: None,
            cols,
            values,
        })
    }

    /// A 2-D table: `values[i][j]` at `rows[i]`, `cols[j]`.
    pub fn new_2d(rows: Axis, cols: Axis, values: &[Vec<f64>]) -> Result<Self, String> {
        if values.len() != rows.len() {
            return Err(format!(
                "has {} rows, its row axis has {} breakpoints",
                values.len(),
                rows.len()
            ));
        }
        if let Some((i, r)) = values
            .iter()
            .enumerate()
            .find(|(_, r)| r.len() != cols.len())
        {
            return Err(format!(
                "row {i} has {} values, its column axis has {} breakpoints",
                r.len(),
                cols.len()
            ));
        }
        let flat: Vec<f64> = values.iter().flatten().copied().collect();
        check_finite(&flat, Some(cols.len()))?;
        Ok(Table {
            rows: Some(rows),
            cols,
            values: flat,
        })
    }

    /// The row axis (2-D tables only).
    pub fn rows(&self) -> Option<&Axis> {
        self.rows.as_ref()
    }

    /// The column axis (the only axis of a 1-D table).
    pub fn cols(&self) -> &Axis {
        &self.cols
    }

    /// The stored value at grid point `(row, col)` (`row` = 0 for 1-D tables).
    pub fn value(&self, row: usize, col: usize) -> f64 {
        self.values[row * self.cols.len() + col]
    }

    /// Mutable access to a stored value (used to apply documented data corrections).
    pub(crate) fn value_mut(&mut self, row: usize, col: usize) -> Option<&mut f64> {
        let n = self.cols.len();
        if col >= n {
            return None;
        }
        self.values.get_mut(row * n + col)
    }

    /// Interpolate a 1-D table at `x`.
    #[inline]
    pub fn eval_1d(&self, x: f64) -> f64 {
        self.at_1d(self.cols.locate(x))
    }

    /// Interpolate a 2-D table at `(row_x, col_x)`.
    #[inline]
    pub fn eval_2d(&self, row_x: f64, col_x: f64) -> f64 {
        let rows = self.rows.as_ref().expect("eval_2d on a 1-D table");
        self.at_2d(rows.locate(row_x), self.cols.locate(col_x))
    }

    /// Interpolate a 1-D table at a position located on an axis equal to its own.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn at_1d<L: Lane>(&self, c: Position<L>) -> L {
        let v = &self.values;
        lerp(L::gather(v, c.index), L::gather(v, c.index + 1), c.frac)
    }

    /// Interpolate a 2-D table at positions located on axes equal to its own.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn at_2d<L: Lane>(&self, r: Position<L>, c: Position<L>) -> L {
        let n = self.cols.len();
        let v = &self.values;
        let lo = r.index * n + c.index;
        let v0 = lerp(L::gather(v, lo), L::gather(v, lo + 1), c.frac);
        let v1 = lerp(L::gather(v, lo + n), L::gather(v, lo + n + 1), c.frac);
        lerp(v0, v1, r.frac)
    }
}

/// Linear interpolation `(1 − f) a + f b`, exact at both ends: the last breakpoint of an
/// axis is reached with `f = 1`, where the form `a + f (b − a)` can miss `b` by an ulp.
#[cfg_attr(not(debug_assertions), inline(always))]
fn lerp<L: Lane>(a: L, b: L, f: L) -> L {
    (L::splat(1.0) - f) * a + f * b
}

fn check_finite(values: &[f64], ncols: Option<usize>) -> Result<(), String> {
    match values.iter().position(|v| !v.is_finite()) {
        None => Ok(()),
        Some(k) => Err(match ncols {
            Some(n) => format!("value [{}][{}] is not finite ({})", k / n, k % n, values[k]),
            None => format!("value [{k}] is not finite ({})", values[k]),
        }),
    }
}

/// Convert a table-construction message into a [`DataError`] naming the table.
pub(crate) fn table_error(table: &str, problem: String) -> DataError {
    DataError::Shape {
        table: table.to_string(),
        problem,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn axis(b: &[f64]) -> Axis {
        Axis::new(b.to_vec()).unwrap()
    }

    #[test]
    fn division_and_search_give_the_same_values() {
        // Near-uniform decimals (0.2·3 ≠ 0.6 in binary) take the division path.
        let u = axis(&[0.0, 0.2, 0.4, 0.6, 0.8, 1.0]);
        let n = axis(&[0.0, 0.2, 0.4, 0.6, 0.8, 1.001]);
        assert!(u.uniform_inv_step.is_some() && n.uniform_inv_step.is_none());
        let t = Table::new_1d(u.clone(), vec![3.0, -1.0, 2.5, 7.0, 0.125, -4.0]).unwrap();
        let at_search = |x: f64| {
            let index = u.search(x);
            let frac =
                (x - u.breakpoints[index]) / (u.breakpoints[index + 1] - u.breakpoints[index]);
            t.at_1d(Position { index, frac })
        };
        for k in -50..=150 {
            let x = k as f64 * 0.01;
            let (a, b) = (t.eval_1d(x), at_search(x));
            assert!(
                (a - b).abs() <= 1e-14 * a.abs().max(1.0),
                "x = {x}: {a} vs {b}"
            );
        }
        // Grid points are exact on both paths.
        for (i, bp) in u.breakpoints().iter().enumerate() {
            assert_eq!(t.eval_1d(*bp), t.value(0, i));
        }
        assert_eq!(n.locate(-1.0).index, 0);
        assert_eq!(n.locate(5.0).index, 4);
    }

    #[test]
    fn rejects_bad_axes_and_shapes() {
        assert!(Axis::new(vec![1.0]).is_err());
        assert!(Axis::new(vec![0.0, 1.0, 1.0])
            .unwrap_err()
            .contains("strictly"));
        assert!(Axis::new(vec![0.0, f64::NAN]).is_err());
        let a = axis(&[0.0, 1.0]);
        assert!(Table::new_1d(a.clone(), vec![1.0]).is_err());
        let e = Table::new_2d(
            a.clone(),
            a.clone(),
            &[vec![1.0, 2.0], vec![3.0, f64::INFINITY]],
        )
        .unwrap_err();
        assert!(e.contains("[1][1]"), "{e}");
    }
}
