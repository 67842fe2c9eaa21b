//! One flight setup for every face (CLI, FMU, Python, Gym tasks): a plain-data
//! [`FlightSpec`] — equations of motion, wind, actuators, turbulence and seed, integrator and
//! step, initial trim or state — built into a [`Simulation`] by one function, [`fly`].
//!
//! A face parses its own inputs into a spec and the aircraft it names (with the aircraft's
//! own options: data file, c.g., inertia form), then hands both to [`fly`]; the simulation,
//! whose type depends on the equations of motion, goes to the face's [`FlightVisitor`].
//! The aircraft supplies its default equipment ([`Aircraft::default_actuators`],
//! [`Aircraft::gust_span_ft`]): no face decides by the aircraft's name.

use thiserror::Error;

use crate::aircraft::f16_model::F16;
use crate::aircraft::transport::Transport;
use crate::analysis::trim::{trim, Trim, TrimError, TrimOptions, TrimPoint, TrimTarget};
use crate::dynamics::flat_quaternion::FlatQuaternion;
use crate::dynamics::round_earth::RoundEarth;
use crate::dynamics::Equations;
use crate::earth::turbulence::{Dryden, Severity, TurbulenceError};
use crate::error::{DataError, SimError};
use crate::math::vector::StateVector;
use crate::model::aircraft::Aircraft;
use crate::sim::simulation::{SimConfig, Simulation};

/// How a flight starts, in the aircraft's own (flat-Earth, Euler-angle) state form; the
/// other equations of motion convert it.
#[derive(Debug, Clone, PartialEq)]
pub enum Start {
    /// Trim at `target`; `controls`, when given, replace the trim's.
    Trim {
        /// The steady flight condition.
        target: TrimTarget,
        /// Solver options.
        options: TrimOptions,
        /// Controls to fly instead of the trim's, in control order.
        controls: Option<Vec<f64>>,
    },
    /// A given state and controls, in the aircraft's state and control order.
    State {
        /// The initial state.
        state: Vec<f64>,
        /// The initial controls.
        controls: Vec<f64>,
    },
}

/// Everything that sets up a flight besides the aircraft itself: plain data.
#[derive(Debug, Clone, PartialEq)]
pub struct FlightSpec {
    /// The equations of motion.
    pub equations: Equations,
    /// A steady wind `[north, east, down]`, ft/s, replacing the aircraft's; `None` keeps it.
    pub wind_ned_fps: Option<[f64; 3]>,
    /// Fly through the aircraft's own actuators ([`Aircraft::default_actuators`]).
    pub actuators: bool,
    /// Dryden turbulence ([`Severity::None`]: calm air).
    pub turbulence: Severity,
    /// Seed of the turbulence.
    pub seed: u64,
    /// Integrator, largest step, envelope and ground policy.
    pub config: SimConfig,
    /// The initial condition.
    pub start: Start,
    /// Geodetic latitude of the start on the round Earth, deg.
    pub lat_deg: f64,
    /// Longitude of the start on the round Earth, deg.
    pub lon_deg: f64,
    /// Start time, s.
    pub t0_s: f64,
}

impl FlightSpec {
    /// A flight from `start` on the book's flat Earth, in still, calm air, without
    /// actuators, with the default simulation settings, at 45° N 0° E should it be placed
    /// on the round Earth.
    pub fn new(start: Start) -> FlightSpec {
        FlightSpec {
            equations: Equations::FlatEuler,
            wind_ned_fps: None,
            actuators: false,
            turbulence: Severity::None,
            seed: crate::defaults::TURBULENCE_SEED,
            config: SimConfig::default(),
            start,
            lat_deg: 45.0,
            lon_deg: 0.0,
            t0_s: 0.0,
        }
    }
}

/// Why a flight could not be set up. Each variant names the part of the spec at fault, so a
/// face can point at its own option.
#[derive(Debug, Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum FlightError {
    /// The wind is not finite.
    #[error("wind: {0}")]
    Wind(#[source] DataError),
    /// The trim failed.
    #[error(transparent)]
    Trim(#[from] TrimError),
    /// A given state or control vector has the wrong length.
    #[error("initial {what}: expected {expected} values, got {got}")]
    StartLength {
        /// `state` or `controls`.
        what: &'static str,
        /// The aircraft's length.
        expected: usize,
        /// The length given.
        got: usize,
    },
    /// The aircraft cannot fly these equations of motion.
    #[error("the {model} model cannot fly the {equations} equations of motion")]
    Equations {
        /// The aircraft.
        model: &'static str,
        /// The equations' name.
        equations: &'static str,
    },
    /// The start could not be placed on the round Earth (latitude or longitude).
    #[error("placing the start on the round Earth: {0}")]
    Placement(#[source] DataError),
    /// Actuators were asked for and the aircraft has none.
    #[error("the {model} model has no actuator data")]
    NoActuators {
        /// The aircraft.
        model: &'static str,
    },
    /// Turbulence was asked for and the aircraft does not take gusts.
    #[error("the {model} model does not take gusts")]
    NoGusts {
        /// The aircraft.
        model: &'static str,
    },
    /// The turbulence could not be set up.
    #[error(transparent)]
    Turbulence(#[from] TurbulenceError),
    /// The simulation rejected its initial point, configuration or equipment.
    #[error(transparent)]
    Sim(#[from] SimError),
}

/// What [`fly`] did before the simulation starts: the trim, when it trimmed.
#[derive(Debug, Clone, PartialEq)]
pub struct Started<A: Aircraft> {
    /// The trim point (flat-Earth form), for [`Start::Trim`].
    pub trim: Option<TrimPoint<A>>,
}

/// A face's use of a flight: receives the simulation, whatever its equations of motion.
pub trait FlightVisitor<A: Aircraft> {
    /// What the face makes of the flight.
    type Output;
    /// Take the set-up simulation (`started` tells how it started). `B` is `'static` (the
    /// aircraft is plain data), so a face may recover its concrete type (`core::any::Any`).
    fn visit<B: Aircraft + 'static>(self, sim: Simulation<B>, started: &Started<A>)
        -> Self::Output;
}

/// An aircraft [`fly`] can set up: it knows which equations of motion it flies.
pub trait Flyable: Trim {
    /// The aircraft with a steady wind (ft/s, NED).
    fn with_wind(self, wind_ned_fps: [f64; 3]) -> Result<Self, DataError>;
    /// True when the aircraft can fly `equations`.
    fn flies(&self, equations: Equations) -> bool;
    /// The simulation of the aircraft under `spec.equations` from the flat-Earth start
    /// `(x, u)`, equipped per `spec`, handed to `visitor`.
    fn fly_from<V: FlightVisitor<Self>>(
        self,
        spec: &FlightSpec,
        x: Self::State,
        u: Self::Controls,
        started: &Started<Self>,
        visitor: V,
    ) -> Result<V::Output, FlightError>;
}

/// Set up the flight `spec` describes with `aircraft` and hand the simulation to `visitor`:
/// the wind, then the start (trim or given state), then the equations of motion, then the
/// equipment (actuators, turbulence).
pub fn fly<A: Flyable, V: FlightVisitor<A>>(
    aircraft: A,
    spec: &FlightSpec,
    visitor: V,
) -> Result<V::Output, FlightError> {
    if !aircraft.flies(spec.equations) {
        return Err(FlightError::Equations {
            model: aircraft.name(),
            equations: spec.equations.name(),
        });
    }
    let a = match spec.wind_ned_fps {
        Some(w) => aircraft.with_wind(w).map_err(FlightError::Wind)?,
        None => aircraft,
    };
    let (x, u, started) = match &spec.start {
        Start::Trim {
            target,
            options,
            controls,
        } => {
            let p = trim(&a, target, options)?;
            let u = match controls {
                Some(c) => vector("controls", c)?,
                None => p.controls,
            };
            (p.state, u, Started { trim: Some(p) })
        }
        Start::State { state, controls } => (
            vector("state", state)?,
            vector("controls", controls)?,
            Started { trim: None },
        ),
    };
    a.fly_from(spec, x, u, &started, visitor)
}

/// A fixed-size vector from a slice of the right length.
fn vector<V: StateVector>(what: &'static str, v: &[f64]) -> Result<V, FlightError> {
    if v.len() != V::LEN {
        return Err(FlightError::StartLength {
            what,
            expected: V::LEN,
            got: v.len(),
        });
    }
    let mut out = V::zeros();
    out.as_mut_slice().copy_from_slice(v);
    Ok(out)
}

/// The simulation of `b` from `(x, u)`, with the actuators and turbulence `spec` asks for.
pub fn equip<B: Aircraft>(
    b: B,
    x: B::State,
    u: B::Controls,
    spec: &FlightSpec,
) -> Result<Simulation<B>, FlightError> {
    let actuators = if spec.actuators {
        let acts = b.default_actuators();
        if acts.is_empty() {
            return Err(FlightError::NoActuators { model: b.name() });
        }
        acts
    } else {
        Vec::new()
    };
    let turbulence = match spec.turbulence {
        Severity::None => None,
        severity => {
            let span = b
                .gust_span_ft()
                .ok_or(FlightError::NoGusts { model: b.name() })?;
            Some(Dryden::new(severity, span, spec.seed)?)
        }
    };
    let mut sim = Simulation::new(b, x, u, spec.t0_s, spec.config)?;
    if !actuators.is_empty() {
        sim.set_actuators(actuators)?;
    }
    if turbulence.is_some() {
        sim.set_turbulence(turbulence)?;
    }
    Ok(sim)
}

impl Flyable for F16 {
    fn with_wind(self, wind_ned_fps: [f64; 3]) -> Result<F16, DataError> {
        self.with_wind_ned_fps(wind_ned_fps)
    }
    fn flies(&self, _equations: Equations) -> bool {
        true
    }
    fn fly_from<V: FlightVisitor<F16>>(
        self,
        spec: &FlightSpec,
        x: [f64; 13],
        u: [f64; 4],
        started: &Started<F16>,
        visitor: V,
    ) -> Result<V::Output, FlightError> {
        Ok(match spec.equations {
            Equations::FlatEuler => visitor.visit(equip(self, x, u, spec)?, started),
            Equations::FlatQuaternion => {
                let xq = FlatQuaternion::<F16>::from_euler_state(&x);
                visitor.visit(equip(FlatQuaternion::new(self), xq, u, spec)?, started)
            }
            Equations::RoundEarth => {
                let round = RoundEarth::new(self);
                let xr = round
                    .state_from_flat(&x, spec.lat_deg, spec.lon_deg, 0.0)
                    .map_err(FlightError::Placement)?;
                visitor.visit(equip(round, xr, u, spec)?, started)
            }
        })
    }
}

impl Flyable for Transport {
    fn with_wind(self, wind_ned_fps: [f64; 3]) -> Result<Transport, DataError> {
        self.with_wind_ned_fps(wind_ned_fps)
    }
    /// The book's transport has longitudinal flat-Earth equations only.
    fn flies(&self, equations: Equations) -> bool {
        equations == Equations::FlatEuler
    }
    fn fly_from<V: FlightVisitor<Transport>>(
        self,
        spec: &FlightSpec,
        x: Self::State,
        u: Self::Controls,
        started: &Started<Transport>,
        visitor: V,
    ) -> Result<V::Output, FlightError> {
        match spec.equations {
            Equations::FlatEuler => Ok(visitor.visit(equip(self, x, u, spec)?, started)),
            other => Err(FlightError::Equations {
                model: "transport",
                equations: other.name(),
            }),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::integrators::Integrator;

    /// A visitor that flies one second and returns the final state as a Vec.
    struct OneSecond;
    impl<A: Aircraft> FlightVisitor<A> for OneSecond {
        type Output = (usize, Vec<f64>, bool, bool);
        fn visit<B: Aircraft>(self, mut sim: Simulation<B>, started: &Started<A>) -> Self::Output {
            let u = *sim.controls();
            sim.run(1.0, 0.05, |_, _| u, |_| {}).unwrap();
            (
                B::State::LEN,
                sim.state().as_slice().to_vec(),
                !sim.actuators().is_empty() && sim.turbulence().is_some(),
                started.trim.is_some(),
            )
        }
    }

    fn level() -> Start {
        Start::Trim {
            target: TrimTarget::level(500.0, 10000.0),
            options: TrimOptions::default(),
            controls: None,
        }
    }

    #[test]
    fn the_spec_builds_the_same_simulation_as_by_hand() {
        let f16 = F16::new().with_xcg(0.3).unwrap();
        let mut spec = FlightSpec::new(level());
        spec.config.integrator = Integrator::Rk4;
        let (n, x, equipped, trimmed) = fly(f16.clone(), &spec, OneSecond).unwrap();
        assert_eq!((n, equipped, trimmed), (13, false, true));
        let p = trim(
            &f16,
            &TrimTarget::level(500.0, 10000.0),
            &TrimOptions::default(),
        )
        .unwrap();
        let mut sim = Simulation::new(f16.clone(), p.state, p.controls, 0.0, spec.config).unwrap();
        let u = p.controls;
        sim.run(1.0, 0.05, |_, _| u, |_| {}).unwrap();
        assert_eq!(x, sim.state().to_vec(), "bit for bit");

        spec.actuators = true;
        spec.turbulence = Severity::Light;
        spec.equations = Equations::RoundEarth;
        let (n, _, equipped, _) = fly(f16.clone(), &spec, OneSecond).unwrap();
        assert_eq!((n, equipped), (15, true));
        spec.equations = Equations::FlatQuaternion;
        assert_eq!(fly(f16, &spec, OneSecond).unwrap().0, 14);
    }

    #[test]
    fn what_the_aircraft_cannot_do_is_a_typed_error() {
        let t = Transport::new();
        let mut spec = FlightSpec::new(Start::State {
            state: vec![250.0, 0.1, 0.1, 0.0, 0.0, 0.0],
            controls: vec![0.2, -10.0],
        });
        spec.actuators = true;
        assert_eq!(
            fly(t.clone(), &spec, OneSecond).unwrap_err(),
            FlightError::NoActuators { model: "transport" }
        );
        spec.actuators = false;
        spec.turbulence = Severity::Severe;
        assert_eq!(
            fly(t.clone(), &spec, OneSecond).unwrap_err(),
            FlightError::NoGusts { model: "transport" }
        );
        spec.equations = Equations::RoundEarth;
        assert!(matches!(
            fly(t, &spec, OneSecond).unwrap_err(),
            FlightError::Equations { .. }
        ));
        let spec = FlightSpec::new(Start::State {
            state: vec![500.0; 12],
            controls: vec![0.0; 4],
        });
        assert_eq!(
            fly(F16::new(), &spec, OneSecond).unwrap_err(),
            FlightError::StartLength {
                what: "state",
                expected: 13,
                got: 12
            }
        );
    }
}
