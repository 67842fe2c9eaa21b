//! The aircraft FMUs' Jacobian and the dependencies `modelDescription.xml` declares from it.
//!
//! [`Jacobian::at`] is `∂(ẋ, x, y)/∂(x, u, w)` at one point: the core's linearization
//! (`acsim::linearize`, Stevens & Lewis Sec. 3.7: central differences of the one
//! `derivatives` function, the same A, B, C, D as `acsim linearize`) for the state and
//! control columns, and the same central differences in the steady wind `w` for its three
//! columns. `fmi2GetDirectionalDerivative` reads it (see `flight.rs`).
//!
//! [`pattern`] finds which unknowns depend on which knowns from the Jacobian at generic
//! flight conditions (every angle and rate non-zero, `FmuAircraft::generic_points`): an
//! entry is a dependence when the change its central difference measured is above the
//! unknown's rounding ([`NOISE`]). A function that does not read the variable differences to
//! 0 to the bit; one that depends on it only through terms that cancel analytically (the
//! round-Earth air data and the Earth angle: rotating the Earth moves the longitude and the
//! local frame together) differences to rounding noise — both are independences.
//! `fmi2GetDirectionalDerivative` gives exactly 0 for every pair declared independent.

use acsim::linearize::{linearize, DEFAULT_REL_STEP};
use acsim::{Aircraft, StateVector};

/// The same aircraft in another steady wind `[north, east, down]`, ft/s (`Err`: why not).
pub type WithWind<A> = fn(A, [f64; 3]) -> Result<A, String>;

/// A row of the Jacobian.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Of {
    /// The derivative of state `i`.
    StateDot(usize),
    /// State `i` (its row is the identity).
    State(usize),
    /// Model output `i`.
    Output(usize),
}

/// A column of the Jacobian.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum By {
    /// State `j`.
    State(usize),
    /// Control `j`.
    Control(usize),
    /// Steady-wind component `k` (`[north, east, down]`).
    Wind(usize),
}

/// `∂(ẋ, x, y)/∂(x, u, w)` of an aircraft at one point, row-major, with the scales that tell
/// an entry from rounding noise.
#[derive(Debug, Clone, PartialEq)]
pub struct Jacobian {
    n: usize,
    m: usize,
    data: Vec<f64>,
    /// Per row, `max(|value|, 1)` of the unknown at the point.
    row_scale: Vec<f64>,
    /// Per column, the central-difference step of the known.
    col_step: Vec<f64>,
}

/// The relative change (of `max(|unknown|, 1)`) a central-difference step must make for its
/// entry to count as a dependence: 10⁴ above rounding (2⁻⁵² ≈ 2·10⁻¹⁶ per operation), while a
/// real dependence on a variable with a relative sensitivity of 10⁻⁷ already makes 10⁻¹².
pub const NOISE: f64 = 1e-12;

impl Jacobian {
    /// The Jacobian of `aircraft` (flying in the steady wind `wind_ned_fps`, which
    /// `with_wind` changes) at state `x` and control positions `u`; `Err` if the model cannot
    /// be evaluated there.
    pub fn at<A: Aircraft>(
        aircraft: &A,
        x: &A::State,
        u: &A::Controls,
        wind_ned_fps: [f64; 3],
        with_wind: WithWind<A>,
    ) -> Result<Jacobian, String> {
        let (n, m, q) = (A::State::LEN, A::Controls::LEN, A::Outputs::LEN);
        let lin = linearize(aircraft, x, u, DEFAULT_REL_STEP).map_err(|e| e.to_string())?;
        let d = aircraft.derivatives(x, u).map_err(|e| e.to_string())?;
        let scale = |v: &f64| v.abs().max(1.0);
        let row_scale: Vec<f64> = [d.state_dot.as_slice(), x.as_slice(), d.outputs.as_slice()]
            .concat()
            .iter()
            .map(scale)
            .collect();
        let col_step: Vec<f64> = [x.as_slice(), u.as_slice(), &wind_ned_fps[..]]
            .concat()
            .iter()
            .map(|v| DEFAULT_REL_STEP * scale(v))
            .collect();
        let cols = n + m + 3;
        let mut data = vec![0.0; (2 * n + q) * cols];
        // linearize's outputs are the states, then the model outputs: rows n.. here.
        for r in 0..n + (n + q) {
            let (a_or_c, b_or_d, lr) = if r < n {
                (&lin.a, &lin.b, r)
            } else {
                (&lin.c, &lin.d, r - n)
            };
            for j in 0..n {
                data[r * cols + j] = a_or_c[(lr, j)];
            }
            for j in 0..m {
                data[r * cols + n + j] = b_or_d[(lr, j)];
            }
        }
        for k in 0..3 {
            let h = DEFAULT_REL_STEP * wind_ned_fps[k].abs().max(1.0);
            let eval = |dw: f64| -> Result<Vec<f64>, String> {
                let mut w = wind_ned_fps;
                w[k] += dw;
                let d = with_wind(aircraft.clone(), w)?
                    .derivatives(x, u)
                    .map_err(|e| e.to_string())?;
                Ok([d.state_dot.as_slice(), d.outputs.as_slice()].concat())
            };
            let (fp, fm) = (eval(h)?, eval(-h)?);
            for i in 0..n {
                data[i * cols + n + m + k] = (fp[i] - fm[i]) / (2.0 * h);
            }
            for i in 0..q {
                data[(2 * n + i) * cols + n + m + k] = (fp[n + i] - fm[n + i]) / (2.0 * h);
            }
        }
        Ok(Jacobian {
            n,
            m,
            data,
            row_scale,
            col_step,
        })
    }

    fn row(&self, of: Of) -> usize {
        match of {
            Of::StateDot(i) => i,
            Of::State(i) => self.n + i,
            Of::Output(i) => 2 * self.n + i,
        }
    }

    fn col(&self, by: By) -> usize {
        match by {
            By::State(j) => j,
            By::Control(j) => self.n + j,
            By::Wind(k) => self.n + self.m + k,
        }
    }

    /// The entry `∂of/∂by`.
    pub fn get(&self, of: Of, by: By) -> f64 {
        self.data[self.row(of) * (self.n + self.m + 3) + self.col(by)]
    }

    /// Whether the entry is above rounding noise ([`NOISE`]).
    fn significant(&self, r: usize, c: usize) -> bool {
        let change = self.data[r * (self.n + self.m + 3) + c].abs() * self.col_step[c];
        change > NOISE * self.row_scale[r]
    }
}

/// Which entries of the Jacobian are non-zero anywhere: the dependencies of each row
/// (a Jacobian whose entries are 1 or 0).
#[derive(Debug, Clone, PartialEq)]
pub struct Pattern(Jacobian);

impl Pattern {
    /// Whether `of` depends on `by`.
    pub fn depends(&self, of: Of, by: By) -> bool {
        self.0.get(of, by) != 0.0
    }
}

/// The dependency pattern of an aircraft: the union of the significant entries of its
/// Jacobian at the generic `points`, in a steady wind with every component non-zero.
///
/// # Panics
/// If the model cannot be evaluated at one of the points (a mistake in the aircraft's
/// generic points, which every test that builds the models finds).
pub fn pattern<A: Aircraft>(
    points: Vec<(A, A::State, A::Controls)>,
    with_wind: WithWind<A>,
) -> Pattern {
    let mut union: Option<Jacobian> = None;
    for (aircraft, x, u) in points {
        let j = with_wind(aircraft, GENERIC_WIND_NED_FPS)
            .and_then(|a| Jacobian::at(&a, &x, &u, GENERIC_WIND_NED_FPS, with_wind))
            .unwrap_or_else(|e| panic!("the Jacobian at a generic point: {e}"));
        let u = union.get_or_insert_with(|| Jacobian {
            data: vec![0.0; j.data.len()],
            ..j.clone()
        });
        let cols = j.n + j.m + 3;
        for (k, z) in u.data.iter_mut().enumerate() {
            if j.significant(k / cols, k % cols) {
                *z = 1.0;
            }
        }
    }
    Pattern(union.expect("an aircraft has generic points"))
}

/// The steady wind of the generic points, ft/s.
pub const GENERIC_WIND_NED_FPS: [f64; 3] = [12.0, -7.0, 1.5];
