//! The book's generic transport aircraft (Stevens & Lewis 3rd ed. p. 180, subroutine TRANSP):
//! a longitudinal 3-DOF model with analytic aerodynamics, clean and landing configurations.
//!
//! The book passes the c.g. position and the configuration switch as "controls" U(3), U(4);
//! here they are parameters of the aircraft value ([`Transport::with_xcg`],
//! [`Transport::with_config`]) and the controls are throttle and elevator only.

pub mod data;
mod trim;

use crate::model::partition::Partition;
use crate::model::pose::PoseSource;

use std::sync::Arc;

use crate::earth::atmosphere::{air_data, MAX_ALT_FT};
use crate::error::{DataError, ModelError};
use crate::model::aircraft::{
    check_finite, check_open_domain, var, Aircraft, Derivatives, EnvelopeLimit, VarInfo, VarKind,
};
pub use data::{TransportConfigData, TransportData};

/// Degrees per radian as the book's listing writes it.
const RTOD: f64 = 57.29578;

/// Transport state (6): [`STATE_INFO`] order.
pub type TransportState = [f64; 6];
/// Transport controls (2): throttle, elevator.
pub type TransportControls = [f64; 2];
/// Transport outputs (4): [`OUTPUT_INFO`] order.
pub type TransportOutputs = [f64; 4];

/// State indices.
pub mod idx {
    /// True airspeed, ft/s.
    pub const VT: usize = 0;
    /// Angle of attack, rad.
    pub const ALPHA: usize = 1;
    /// Pitch angle, rad.
    pub const THETA: usize = 2;
    /// Pitch rate, rad/s.
    pub const Q: usize = 3;
    /// Altitude, ft.
    pub const ALT: usize = 4;
    /// Horizontal range, ft.
    pub const RANGE: usize = 5;
}

/// The transport's state variables (the book's X(1)..X(6)).
pub const STATE_INFO: [VarInfo; 6] = [
    var("vt_fps", "ft/s", "true airspeed"),
    var("alpha_rad", "rad", "angle of attack"),
    var("theta_rad", "rad", "pitch angle"),
    var("q_rps", "rad/s", "pitch rate"),
    var("alt_ft", "ft", "altitude (positive up)"),
    var("range_ft", "ft", "horizontal range"),
];

/// The transport's controls.
pub const CONTROL_INFO: [VarInfo; 2] = [
    var("throttle", "1", "throttle position, 0..1"),
    var("elevator_deg", "deg", "elevator deflection"),
];

/// The transport's outputs.
pub const OUTPUT_INFO: [VarInfo; 4] = [
    var("mach", "1", "Mach number"),
    var("qbar_psf", "lbf/ft^2", "dynamic pressure"),
    var("thrust_lbf", "lbf", "engine thrust"),
    var("gamma_rad", "rad", "flight-path angle theta - alpha"),
];

/// Configuration switch of TRANSP (the book's LAND).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum TransportConfig {
    /// Gear and flaps up (LAND = 0).
    #[default]
    Clean,
    /// Gear down, flaps extended (LAND = 1).
    Landing,
}

/// The transport aircraft at a c.g. position and configuration.
#[derive(Debug, Clone)]
pub struct Transport {
    data: Arc<TransportData>,
    xcg: f64,
    config: TransportConfig,
    wind_ned_fps: [f64; 3],
    envelope: [EnvelopeLimit; 3],
}

impl Default for Transport {
    fn default() -> Self {
        Transport::new()
    }
}

impl Transport {
    /// The book's transport, clean, c.g. at 0.25 c̄ (where CM has no CL transfer term).
    pub fn new() -> Transport {
        let data = TransportData::embedded();
        let e = &data.envelope;
        let envelope = [
            EnvelopeLimit {
                var: VarKind::State(idx::ALPHA),
                name: "alpha_rad",
                min: e.alpha_deg[0] / RTOD,
                max: e.alpha_deg[1] / RTOD,
            },
            EnvelopeLimit {
                var: VarKind::Control(0),
                name: "throttle",
                min: e.throttle[0],
                max: e.throttle[1],
            },
            EnvelopeLimit {
                var: VarKind::Control(1),
                name: "elevator_deg",
                min: e.elevator_deg[0],
                max: e.elevator_deg[1],
            },
        ];
        Transport {
            data,
            xcg: 0.25,
            config: TransportConfig::Clean,
            wind_ned_fps: [0.0; 3],
            envelope,
        }
    }

    /// The same aircraft with the c.g. at `xcg` (finite fraction of c̄ in [0, 1]).
    pub fn with_xcg(mut self, xcg: f64) -> Result<Transport, DataError> {
        self.xcg = crate::model::aircraft::check_xcg(xcg)?;
        Ok(self)
    }

    /// The same aircraft in a steady wind `[north, east, down]`, ft/s (each finite). The
    /// longitudinal model flies north: the north component adds to the range rate, the
    /// down component to the sink rate; the east component does not enter its 2-D track.
    pub fn with_wind_ned_fps(mut self, wind_ned_fps: [f64; 3]) -> Result<Transport, DataError> {
        self.wind_ned_fps = crate::earth::air::check_wind(wind_ned_fps)?;
        Ok(self)
    }

    /// The same aircraft in another configuration.
    pub fn with_config(mut self, config: TransportConfig) -> Transport {
        self.config = config;
        self
    }

    /// c.g. position, fraction of c̄.
    pub fn xcg(&self) -> f64 {
        self.xcg
    }

    /// Configuration.
    pub fn config(&self) -> TransportConfig {
        self.config
    }

    /// The data set.
    pub fn data(&self) -> &TransportData {
        &self.data
    }
}

impl Aircraft for Transport {
    type State = TransportState;
    type Controls = TransportControls;
    type Outputs = TransportOutputs;

    fn name(&self) -> &'static str {
        "transport"
    }
    fn state_info(&self) -> &'static [VarInfo] {
        &STATE_INFO
    }
    fn control_info(&self) -> &'static [VarInfo] {
        &CONTROL_INFO
    }
    fn output_info(&self) -> &'static [VarInfo] {
        &OUTPUT_INFO
    }
    fn envelope(&self) -> &[EnvelopeLimit] {
        &self.envelope
    }
    fn altitude_index(&self) -> Option<usize> {
        Some(idx::ALT)
    }
    fn partitions(&self) -> &'static [Partition] {
        &TRANSPORT_PARTITIONS
    }
    /// The longitudinal transport flies along its range (drawn as north) at pitch θ.
    fn pose(&self) -> Option<PoseSource> {
        Some(PoseSource::Flat {
            north_ft: Some(VarKind::State(idx::RANGE)),
            east_ft: None,
            alt_ft: Some(VarKind::State(idx::ALT)),
            euler_rad: [None, Some(VarKind::State(idx::THETA)), None],
        })
    }

    /// Subroutine TRANSP of the book, line by line.
    fn derivatives(
        &self,
        x: &TransportState,
        u: &TransportControls,
    ) -> Result<Derivatives<TransportState, TransportOutputs>, ModelError> {
        check_finite("state", x, &STATE_INFO)?;
        check_finite("control", u, &CONTROL_INFO)?;
        check_open_domain("vt_fps", x[idx::VT], 0.0, f64::INFINITY)?;
        check_open_domain("alt_ft", x[idx::ALT], f64::NEG_INFINITY, MAX_ALT_FT)?;
        let k = &self.data.constants;
        let cfg = match self.config {
            TransportConfig::Clean => &self.data.clean,
            TransportConfig::Landing => &self.data.landing,
        };
        let (vt, alpha, theta, q) = (x[idx::VT], x[idx::ALPHA], x[idx::THETA], x[idx::Q]);
        let air = air_data(vt, x[idx::ALT], self.data.rho0_slug_per_ft3);
        let qs = air.qbar_psf * k.wing_area_ft2;
        let alpha_deg = RTOD * alpha;
        let gam = theta - alpha;
        let (sa, ca) = alpha.sin_cos();
        let (sg, cg) = gam.sin_cos();

        let thr = (k.static_thrust_lbf + vt * k.dthrust_dv_lbf_per_fps) * u[0].max(0.0);
        let cl = cfg.cl0 + k.cla_per_deg * alpha_deg;
        let cm = cfg.dcmg
            + cfg.cm0
            + k.cma_per_deg * alpha_deg
            + k.cmde_per_deg * u[1]
            + cl * (self.xcg - 0.25);
        let cd = cfg.dcdg + cfg.cd0 + k.cdcls * cl * cl;
        let m = k.mass_slug;
        let g = k.g_fps2;

        let mut xd = [0.0; 6];
        xd[idx::VT] = (thr * ca - qs * cd) / m - g * sg;
        xd[idx::ALPHA] =
            (-thr * sa - qs * cl + m * (vt * q + g * cg)) / (m * vt + qs * k.cladot_per_rad);
        xd[idx::THETA] = q;
        let damping =
            0.5 * k.mean_chord_ft * (k.cmq_per_rad * q + k.cmadot_per_rad * xd[idx::ALPHA]) / vt;
        xd[idx::Q] =
            (qs * k.mean_chord_ft * (cm + damping) + thr * k.thrust_offset_ft) / k.iyy_slug_ft2;
        xd[idx::ALT] = vt * sg - self.wind_ned_fps[2];
        xd[idx::RANGE] = vt * cg + self.wind_ned_fps[0];
        Ok(Derivatives {
            state_dot: xd,
            outputs: [air.mach, air.qbar_psf, thr, gam],
        })
    }
}

/// The transport's longitudinal partition (its whole dynamics less altitude and range).
pub const TRANSPORT_PARTITIONS: [Partition; 1] = [Partition {
    name: "longitudinal",
    states: &["vt_fps", "alpha_rad", "theta_rad", "q_rps"],
    inputs: &["throttle", "elevator_deg"],
    outputs: &["vt_fps", "alpha_rad", "theta_rad", "q_rps"],
}];
