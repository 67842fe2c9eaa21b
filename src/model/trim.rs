//! The trim contract (Stevens & Lewis Sec. 3.6): the steady flight asked for
//! ([`TrimTarget`], [`TrimKind`]), how an aircraft maps the solver's unknowns to a state and
//! controls through the book's constraints ([`Trim`]), and why a trim fails ([`TrimError`]).
//! Each aircraft implements [`Trim`] beside its data; the generic solver is
//! [`crate::analysis::trim`].

use thiserror::Error;

use crate::error::ModelError;
use crate::model::aircraft::{Aircraft, EnvelopeLimit};

/// The kind of steady flight.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TrimKind {
    /// Steady wings-level flight (climbing with γ ≠ 0).
    WingsLevel,
    /// Steady coordinated turn at a turn rate ψ̇, rad/s.
    Turn {
        /// Turn rate (positive right), rad/s.
        turn_rate_rps: f64,
    },
    /// Steady (instantaneous) pull-up at body pitch rate q, rad/s.
    PullUp {
        /// Pitch rate, rad/s.
        pitch_rate_rps: f64,
    },
    /// Steady (instantaneous) body-axis roll at roll rate p, rad/s.
    Roll {
        /// Roll rate, rad/s.
        roll_rate_rps: f64,
    },
}

impl TrimKind {
    /// Short name (`wings_level`, `turn`, `pull_up`, `roll`).
    pub fn name(&self) -> &'static str {
        match self {
            TrimKind::WingsLevel => "wings_level",
            TrimKind::Turn { .. } => "turn",
            TrimKind::PullUp { .. } => "pull_up",
            TrimKind::Roll { .. } => "roll",
        }
    }
}

/// The flight condition to trim at.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrimTarget {
    /// True airspeed, ft/s.
    pub vt_fps: f64,
    /// Altitude, ft.
    pub alt_ft: f64,
    /// Flight-path angle, rad.
    pub gamma_rad: f64,
    /// Heading, rad (enters the state only).
    pub psi_rad: f64,
    /// Kind of steady flight.
    pub kind: TrimKind,
}

impl TrimTarget {
    /// Wings-level flight at `vt_fps`, `alt_ft`, level (γ = 0), heading north.
    pub fn level(vt_fps: f64, alt_ft: f64) -> TrimTarget {
        TrimTarget {
            vt_fps,
            alt_ft,
            gamma_rad: 0.0,
            psi_rad: 0.0,
            kind: TrimKind::WingsLevel,
        }
    }

    /// The same condition with another kind of steady flight.
    pub fn with_kind(mut self, kind: TrimKind) -> TrimTarget {
        self.kind = kind;
        self
    }

    /// The same condition with flight-path angle `gamma_rad`.
    pub fn with_gamma(mut self, gamma_rad: f64) -> TrimTarget {
        self.gamma_rad = gamma_rad;
        self
    }
}

/// Why a trim failed.
#[derive(Debug, Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum TrimError {
    /// The requested condition is not valid input.
    #[error("trim target: `{name}` = {value}: {problem}")]
    InvalidTarget {
        /// The target field.
        name: &'static str,
        /// Its value.
        value: f64,
        /// What is wrong.
        problem: &'static str,
    },
    /// The aircraft has no trim of this kind.
    #[error("the {aircraft} model has no {kind} trim")]
    Unsupported {
        /// Aircraft name.
        aircraft: &'static str,
        /// Trim kind.
        kind: &'static str,
    },
    /// No equilibrium was found (e.g. below the stall speed, or beyond the thrust available).
    #[error(
        "no trim found: best residual {residual:.3e} after {iterations} iterations \
         (no steady flight exists near this condition, e.g. below the stall speed)"
    )]
    NoTrim {
        /// Best residual norm reached.
        residual: f64,
        /// Iterations used.
        iterations: usize,
    },
    /// The equilibrium lies outside the data envelope, where the tables are extrapolated.
    #[error(
        "no trim inside the data envelope: the equilibrium found has {name} = {value:.6}, \
         outside [{min:.6}, {max:.6}]"
    )]
    OutsideEnvelope {
        /// Variable name.
        name: &'static str,
        /// Its trimmed value.
        value: f64,
        /// Lower limit.
        min: f64,
        /// Upper limit.
        max: f64,
    },
    /// The model could not be evaluated at the starting point.
    #[error("trim: {0}")]
    Model(#[from] ModelError),
}

/// How an aircraft is trimmed: the map from unknowns to state and controls through the
/// book's constraints, and the residual that must vanish.
pub trait Trim: Aircraft {
    /// Names of the unknowns for a target (e.g. `throttle, elevator_deg, alpha_rad, ...`).
    fn trim_unknown_names(&self) -> &'static [&'static str];
    /// Typical size of each unknown (sets finite-difference and simplex steps).
    fn trim_scales(&self) -> &'static [f64];
    /// A starting point for the unknowns.
    fn trim_guess(&self, target: &TrimTarget) -> Result<Vec<f64>, TrimError>;
    /// State and controls for unknowns `z`; `None` where the constraints have no solution.
    fn trim_compose(&self, target: &TrimTarget, z: &[f64])
        -> Option<(Self::State, Self::Controls)>;
    /// The weighted residual of the derivatives that must vanish.
    fn trim_residual(&self, state_dot: &Self::State) -> Vec<f64>;
    /// The limits a trim must satisfy (default: the data envelope).
    fn trim_limits(&self) -> Vec<EnvelopeLimit> {
        self.envelope().to_vec()
    }
    /// Check that the target is supported and valid for this aircraft.
    fn trim_check_target(&self, target: &TrimTarget) -> Result<(), TrimError>;
}
