//! A small discrete control library: plain-data blocks stepped by stateless functions.
//!
//! Each block is a `Copy` configuration (validated by its constructor) and a `Copy` state;
//! `step(&self, &state, input) -> (output, new_state)` has no hidden state, like the
//! integrators ([`crate::sim::integrators`]), so a controller can be saved, restored and
//! vectorized by copying its state.
//!
//! Blocks: first-order sections ([`FirstOrderLag`], [`LeadLag`], [`Washout`]) discretized at
//! a sample time `dt_s` by Tustin's bilinear map (optionally prewarped) or exactly under a
//! zero-order hold ([`Discretization`]); [`Pid`] with a filtered derivative, output limits and
//! anti-windup ([`AntiWindup`]); [`Saturation`] and [`RateLimiter`]. [`linear`] holds the
//! continuous-time helpers (closed-loop state matrix, loop frequency response) used to
//! justify a design (Stevens & Lewis 3rd ed., Ch. 4).

pub mod autopilot;
mod error;
mod filters;
mod limits;
pub mod linear;
mod pid;

pub use error::ControlError;
pub(crate) use error::{finite, positive};
pub use filters::{Discretization, FilterState, FirstOrderLag, LeadLag, Section, Washout};
pub use limits::{RateLimiter, RateLimiterState, Saturation};
pub use pid::{AntiWindup, Pid, PidState};
