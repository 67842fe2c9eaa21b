//! The units of the core's variables (the book's: ft, lbf, slug, rad, with surfaces in deg),
//! each with its SI base-unit exponents and factor, as `modelDescription.xml` declares them.

/// A unit definition: name, SI base-unit exponents (kg, m, s, rad), factor to SI, and an
/// optional display unit (name, factor from the unit).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Unit {
    /// Name as used in the variables.
    pub name: &'static str,
    /// Exponents of kg, m, s, rad.
    pub exponents: [i32; 4],
    /// value_SI = factor · value.
    pub factor: f64,
    /// Display unit: name and factor (display = factor · value).
    pub display: Option<(&'static str, f64)>,
}

const DEG_PER_RAD: f64 = 180.0 / core::f64::consts::PI;
/// International foot, m (exact).
const M_PER_FT: f64 = 0.3048;
/// Pound-force, N (exact: 0.45359237 kg · 9.80665 m/s²).
const N_PER_LBF: f64 = 4.4482216152605;

/// A unit without a display unit.
const fn unit_of(name: &'static str, exponents: [i32; 4], factor: f64) -> Unit {
    Unit {
        name,
        exponents,
        factor,
        display: None,
    }
}

/// An angle unit in rad, displayed in deg.
const fn in_rad(name: &'static str, exponents: [i32; 4], display: &'static str) -> Unit {
    Unit {
        display: Some((display, DEG_PER_RAD)),
        ..unit_of(name, exponents, 1.0)
    }
}

/// The units of the core's variables (the book's), with their SI base-unit factors.
pub const UNITS: [Unit; 16] = [
    unit_of("ft", [0, 1, 0, 0], M_PER_FT),
    unit_of("ft/s", [0, 1, -1, 0], M_PER_FT),
    in_rad("rad", [0, 0, 0, 1], "deg"),
    in_rad("rad/s", [0, 0, -1, 1], "deg/s"),
    unit_of("deg", [0, 0, 0, 1], 1.0 / DEG_PER_RAD),
    unit_of("deg/s", [0, 0, -1, 1], 1.0 / DEG_PER_RAD),
    unit_of("%", [0, 0, 0, 0], 0.01),
    // Load factor: specific force in units of the model's g (a ratio).
    unit_of("g", [0, 0, 0, 0], 1.0),
    unit_of("lbf", [1, 1, -2, 0], N_PER_LBF),
    unit_of(
        "lbf/ft^2",
        [1, -1, -2, 0],
        N_PER_LBF / (M_PER_FT * M_PER_FT),
    ),
    unit_of("s", [0, 0, 1, 0], 1.0),
    unit_of("1", [0, 0, 0, 0], 1.0),
    unit_of("1/s", [0, 0, -1, 0], 1.0),
    unit_of("1/s^2", [0, 0, -2, 0], 1.0),
    unit_of("s/ft", [0, -1, 1, 0], 1.0 / M_PER_FT),
    unit_of("1/ft", [0, -1, 0, 0], 1.0 / M_PER_FT),
];

/// The unit definition named `name`.
pub fn unit(name: &str) -> Option<&'static Unit> {
    UNITS.iter().find(|u| u.name == name)
}
