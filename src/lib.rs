//! # acsim — the aircraft models of Stevens & Lewis, *Aircraft Control and Simulation*
//!
//! A pure-Rust core: the nonlinear F-16 with its lookup-table aerodynamics, engine and
//! atmosphere ([`f16_model`]), the book's transport aircraft ([`transport`]), flat-Earth
//! equations of motion ([`rigid_body`], with quaternion attitude in [`flat_quaternion`]), the
//! round, rotating Earth ([`round_earth`], [`geodesy`], [`gravity`]), wind and Dryden
//! turbulence ([`turbulence`]), actuators ([`actuator`]) and sensors ([`sensors`]),
//! integrators ([`integrators`]), a time [`simulation::Simulation`], trim, linearization,
//! and classical control ([`control`], [`autopilot`]). Every face (CLI, FMU, Python) calls
//! the same [`Aircraft::derivatives`].
//!
//! Units are the book's: ft, slug, lbf, s, rad (state angles), deg (control surfaces).
//! Every dimensional name carries its unit (`vt_fps`, `alpha_rad`, `elevator_deg`).
//!
//! ```
//! use acsim::{Aircraft, F16};
//!
//! // The book's check case (Stevens & Lewis Table 3.5-2): xcg = 0.4.
//! let f16 = F16::new().with_xcg(0.4).unwrap();
//! let x = [500.0, 0.5, -0.2, -1.0, 1.0, -1.0, 0.7, -0.8, 0.9, 1000.0, 900.0, 10000.0, 90.0];
//! let u = [0.9, 20.0, -15.0, -20.0];
//! let d = f16.derivatives(&x, &u).unwrap();
//! assert!((d.state_dot[0] - -75.23724).abs() < 1e-4); // VT-dot, ft/s²
//! ```
#![warn(missing_docs)]

pub mod actuator;
pub mod aircraft;
pub mod airframe;
pub mod atmosphere;
pub mod autopilot;
pub mod control;
pub mod error;
pub mod f16_model;
pub mod flat_quaternion;
pub mod free_body;
pub mod geodesy;
pub mod gravity;
pub mod integrators;
pub mod linearize;
pub mod modes;
pub mod quaternion;
#[cfg(feature = "rerun")]
pub mod recording;
pub mod rigid_body;
pub mod round_earth;
pub mod schedule;
pub mod sensors;
pub mod simulation;
pub mod solve;
pub mod table;
pub mod trajectory;
pub mod transfer;
pub mod transport;
pub mod trim;
pub mod turbulence;
pub mod vec3;
pub mod vector;

pub use actuator::Actuator;
pub use aircraft::{Aircraft, Derivatives, EnvelopeLimit, VarInfo, VarKind};
pub use airframe::{AirRelative, Airframe, Gust, Loads};
pub use error::{DataError, ModelError, SimError};
pub use f16_model::{DataVariant, F16Data, InertiaForm, F16};
pub use integrators::Integrator;
pub use quaternion::Quaternion;
pub use simulation::{
    EnvelopePolicy, Event, EventKind, SimConfig, SimSnapshot, Simulation, StepStatus,
};
pub use trajectory::Trajectory;
pub use transport::{Transport, TransportConfig};
pub use trim::{trim, trim_from, Trim, TrimError, TrimKind, TrimOptions, TrimPoint, TrimTarget};
pub use vector::StateVector;

/// The README's Rust example, compiled and run as a doctest.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
