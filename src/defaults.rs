//! Defaults that more than one face (CLI, FMU, Python, Gym tasks) offers, named once so the
//! faces read them from here instead of repeating the numbers.

/// A statically stable F-16 c.g., fraction of c̄: at the book's 0.35 the open-loop F-16
/// diverges slowly in pitch, so the FMU and the Gym tasks start at 0.3.
pub const STABLE_XCG: f64 = 0.3;

/// Altitude of the faces' default trim (FMU, Gym tasks), ft.
pub const TRIM_ALT_FT: f64 = 10_000.0;

/// Seed of the turbulence when none is given (CLI, FMU, [`crate::flight::FlightSpec`]).
pub const TURBULENCE_SEED: u64 = 1;

/// Rate at which a Gym agent acts, Hz.
pub const AGENT_HZ: f64 = 10.0;

/// Rate of the Gym tasks' internal RK4 steps, Hz (sub-steps per agent step =
/// `SIM_HZ / AGENT_HZ`).
pub const SIM_HZ: f64 = 100.0;
