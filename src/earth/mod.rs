//! Layer 2, the Earth and its air: the book's atmosphere (air data), WGS-84 geodesy, J2
//! gravity, the air-relative motion of a body in wind and gusts, and Dryden turbulence.
//! Imports only [`crate::math`] and [`crate::error`].

pub mod air;
pub mod atmosphere;
pub mod geodesy;
pub mod gravity;
pub mod turbulence;
