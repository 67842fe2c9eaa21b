//! What an airframe hands the equations of motion: forces and moments ([`ForcesMoments`],
//! [`Loads`]) and mass properties with the book's inertia constants c1…c9 ([`MassProperties`],
//! [`InertiaConstants`], Stevens & Lewis eq. 2.5-19, Table 2.5-1), and the outputs every set of
//! equations of motion reports from them ([`LOADS_OUTPUT_INFO`]).

use crate::math::lane::Lane;
use crate::model::aircraft::{var, VarInfo};

/// The nine constants of the moment equations (Stevens & Lewis eq. 2.5-19 / Table 2.5-1):
/// `ṗ = (c1 r + c2 p + c4 h) q + c3 L + c4 N`, `q̇ = (c5 p − c7 h) r − c6 (p² − r²) + c7 M`,
/// `ṙ = (c8 p − c2 r + c9 h) q + c4 L + c9 N`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InertiaConstants {
    /// `c1 … c9` (index 0 = c1).
    pub c: [f64; 9],
}

impl InertiaConstants {
    /// The exact constants from the inertia matrix
    /// `J = [[Jx, 0, −Jxz], [0, Jy, 0], [−Jxz, 0, Jz]]`, with `Γ = Jx Jz − Jxz²`.
    pub fn from_inertia(jx: f64, jy: f64, jz: f64, jxz: f64) -> Self {
        let gam = jx * jz - jxz * jxz;
        InertiaConstants {
            c: [
                ((jy - jz) * jz - jxz * jxz) / gam,
                (jx - jy + jz) * jxz / gam,
                jz / gam,
                jxz / gam,
                (jz - jx) / jy,
                jxz / jy,
                1.0 / jy,
                (jx * (jx - jy) + jxz * jxz) / gam,
                jx / gam,
            ],
        }
    }
}

/// Mass properties and gravity for the flat-Earth equations.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MassProperties {
    /// 1 / mass, 1/slug.
    pub inv_mass_per_slug: f64,
    /// Gravitational acceleration, ft/s².
    pub g_fps2: f64,
    /// Moment-equation constants.
    pub inertia: InertiaConstants,
    /// Angular momentum of spinning rotors along body x, slug·ft²/s.
    pub hx_slug_ft2_ps: f64,
}

/// Forces (excluding gravity) and moments about the c.g., body axes (per lane for a block).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ForcesMoments<L = f64> {
    /// Body x force, lbf.
    pub fx_lbf: L,
    /// Body y force, lbf.
    pub fy_lbf: L,
    /// Body z force, lbf.
    pub fz_lbf: L,
    /// Rolling moment, ft·lbf.
    pub l_ftlbf: L,
    /// Pitching moment, ft·lbf.
    pub m_ftlbf: L,
    /// Yawing moment, ft·lbf.
    pub n_ftlbf: L,
}

/// Forces and moments at one air-relative condition, plus the engine's state rate and the
/// air data computed on the way (per lane for a block).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Loads<L = f64> {
    /// Aerodynamic + propulsive forces (no gravity) and moments about the c.g., body axes.
    pub fm: ForcesMoments<L>,
    /// Rate of the engine power state, %/s.
    pub power_dot_pct_ps: L,
    /// Mach number.
    pub mach: L,
    /// Dynamic pressure, lbf/ft².
    pub qbar_psf: L,
    /// Thrust, lbf.
    pub thrust_lbf: L,
}

impl<L: Lane> Loads<L> {
    /// The specific force (force per unit mass, gravity excluded) in body axes, ft/s²: what
    /// an accelerometer at the c.g. senses.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn specific_force_fps2(&self, mp: &MassProperties) -> [L; 3] {
        let rm = mp.inv_mass_per_slug;
        [
            self.fm.fx_lbf * rm,
            self.fm.fy_lbf * rm,
            self.fm.fz_lbf * rm,
        ]
    }

    /// The six outputs of [`LOADS_OUTPUT_INFO`]: AN = −a_z/g and ALAT = a_y/g from the
    /// specific force `a_fps2`, then Mach, q̄, thrust, and the pilot-station load factor.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn outputs(&self, a_fps2: [L; 3], g_fps2: f64, an_pilot_g: L) -> [L; 6] {
        [
            -a_fps2[2] / g_fps2,
            a_fps2[1] / g_fps2,
            self.mach,
            self.qbar_psf,
            self.thrust_lbf,
            an_pilot_g,
        ]
    }
}

/// The outputs every set of equations of motion reports for an airframe, in this order: the
/// book's five (AN, ALAT from the specific force; Mach, q̄, thrust from the [`Loads`]), then
/// the pilot-station load factor ([`crate::dynamics::sensors`]).
pub const LOADS_OUTPUT_INFO: [VarInfo; 6] = [
    var(
        "an_g",
        "g",
        "normal load factor -AZ/g at the c.g. (aero + thrust)",
    ),
    var("alat_g", "g", "lateral load factor AY/g at the c.g."),
    var("mach", "1", "Mach number"),
    var("qbar_psf", "lbf/ft^2", "dynamic pressure"),
    var("thrust_lbf", "lbf", "engine thrust"),
    var(
        "an_pilot_g",
        "g",
        "normal load factor at the pilot station (incl. angular-acceleration and centripetal terms)",
    ),
];

/// An output table of `N` rows: [`LOADS_OUTPUT_INFO`], then `rest` (the equations' own
/// outputs). Evaluated at compile time; `N` must be `6 + rest.len()`.
pub const fn loads_then<const N: usize>(rest: &[VarInfo]) -> [VarInfo; N] {
    assert!(
        N == LOADS_OUTPUT_INFO.len() + rest.len(),
        "N = 6 + rest.len()"
    );
    let mut out = [LOADS_OUTPUT_INFO[0]; N];
    let mut i = 0;
    while i < N {
        out[i] = if i < LOADS_OUTPUT_INFO.len() {
            LOADS_OUTPUT_INFO[i]
        } else {
            rest[i - LOADS_OUTPUT_INFO.len()]
        };
        i += 1;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_constants_match_reference_values() {
        // Stevens & Lewis F-16 inertia; reference values from the verified data set.
        let c = InertiaConstants::from_inertia(9496.0, 55814.0, 63100.0, 982.0).c;
        let reference = [
            -0.7701191867501533,
            0.027547655172561816,
            0.00010547724864439002,
            1.6415001294578605e-06,
            0.9604041996631669,
            0.01759415200487333,
            1.7916651736123554e-05,
            -0.7336124913252067,
            1.5873406547181105e-05,
        ];
        for (a, b) in c.iter().zip(reference) {
            assert!((a - b).abs() <= 1e-15 * b.abs(), "{a} vs {b}");
        }
    }
}
