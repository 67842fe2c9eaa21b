//! Layer 3, the model contracts: the [`aircraft::Aircraft`] trait (state → derivative), the
//! [`airframe::Airframe`] trait (air-relative motion → forces and moments), the variable tables,
//! the partitions of a linear analysis, the trim contract, and the data envelope. Imports [`crate::math`] and
//! [`crate::earth`] only.

pub mod actuator;
pub mod aircraft;
pub mod airframe;
pub mod loads;
pub mod partition;
pub mod pose;
pub mod trim;
pub mod variables;
