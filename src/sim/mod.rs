//! Layer 6, time simulation: the integrators, the transactional [`simulation::Simulation`],
//! recorded trajectories and control schedules.

pub mod batch;
pub mod events;
pub mod integrators;
pub mod schedule;
pub mod simulation;
pub mod trajectory;
