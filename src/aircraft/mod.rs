//! Layer 5, the aircraft of the book, each with its own data, partitions and default
//! equipment: the F-16 (Stevens & Lewis Sec. 3.5, App. A) and the transport aircraft
//! (Sec. 3.6, subroutine TRANSP).

pub mod f16_model;
pub mod transport;
