//! Layer 1, mathematics: fixed-size vectors, 3-vectors and matrices, attitude quaternions,
//! lookup tables and the nonlinear solvers. Imports nothing of acsim but [`crate::error`].

pub mod cpu;
pub mod elementary;
pub mod lane;
pub mod quaternion;
#[cfg(target_arch = "x86_64")]
pub(crate) mod simd_x86;
pub mod solve;
pub mod table;
pub mod vec3;
pub mod vector;
