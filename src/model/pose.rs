//! Where an aircraft's pose lies in a sample: each aircraft declares it ([`PoseSource`],
//! [`crate::Aircraft::pose`]) so that a viewer ([`crate::recording`]) draws it without
//! guessing from variable names.

use crate::model::variables::VarKind;

/// The variables of a sample (state and outputs) that give the aircraft's position and
/// attitude. A `None` entry reads as zero (e.g. the longitudinal transport has no east
/// position, roll or yaw).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PoseSource {
    /// Flat Earth: north, east (ft) and altitude (ft, positive up), and the 3-2-1 Euler
    /// angles φ, θ, ψ (rad) of the body relative to NED.
    Flat {
        /// North position, ft.
        north_ft: Option<VarKind>,
        /// East position, ft.
        east_ft: Option<VarKind>,
        /// Altitude (positive up), ft.
        alt_ft: Option<VarKind>,
        /// Euler angles `[φ, θ, ψ]`, rad.
        euler_rad: [Option<VarKind>; 3],
    },
    /// Round Earth: geodetic latitude and longitude (deg) and height (ft) on the WGS-84
    /// ellipsoid, and the Euler angles (rad) relative to the local NED frame.
    Geodetic {
        /// Geodetic latitude, deg.
        lat_deg: VarKind,
        /// Longitude, deg.
        lon_deg: VarKind,
        /// Geodetic height, ft.
        h_ft: VarKind,
        /// Euler angles `[φ, θ, ψ]` relative to the local NED frame, rad.
        euler_rad: [VarKind; 3],
    },
}

impl PoseSource {
    /// The value of `var` in a sample (state `x`, outputs `y`); a control reads as NaN.
    #[inline]
    pub fn read(var: VarKind, x: &[f64], y: &[f64]) -> f64 {
        match var {
            VarKind::State(i) => x[i],
            VarKind::Output(i) => y[i],
            VarKind::Control(_) => f64::NAN,
        }
    }
}
