//! The Stevens & Lewis nonlinear F-16 (Sec. 3.5 and App. A; aero data from NASA TP-1538).
//!
//! Data flow of one evaluation: state + controls → air data ([`crate::earth::atmosphere`]) →
//! engine ([`engine`]) and aerodynamic coefficients ([`aero`]) → body forces and moments →
//! flat-Earth equations of motion ([`crate::dynamics::rigid_body`]).

pub mod actuators;
pub mod aero;
pub mod data;
pub mod engine;
pub mod kernel;
mod trim;

use std::sync::Arc;

use crate::dynamics::rigid_body::{
    self, idx, RIGID_BODY_STATES, STATE_INFO as RIGID_BODY_STATE_INFO,
};
use crate::earth::air::{body_velocity_fps, AirRelative, Gust};
use crate::earth::atmosphere::MAX_ALT_FT;
use crate::error::{DataError, ModelError};
use crate::model::actuator::Actuator;
use crate::model::aircraft::{
    check_finite, check_open_domain, var, Aircraft, Derivatives, EnvelopeLimit, VarInfo, VarKind,
};
use crate::model::airframe::Airframe;
use crate::model::loads::Loads;
use crate::model::loads::{InertiaConstants, MassProperties, LOADS_OUTPUT_INFO};
use crate::model::partition::Partition;
use crate::model::pose::PoseSource;
pub use data::{DataVariant, F16Data};

/// Degrees per radian as the book's listing writes it (RTOD = 57.29578).
pub const RTOD: f64 = 57.29578;

/// F-16 state vector (13): [`STATE_INFO`] order.
pub type F16State = [f64; 13];
/// F-16 controls (4): throttle, elevator, aileron, rudder.
pub type F16Controls = [f64; 4];
/// F-16 outputs (6): [`OUTPUT_INFO`] order.
pub type F16Outputs = [f64; 6];

/// Index of the engine power state (%), after the 12 rigid-body states.
pub const POWER: usize = 12;

/// Control indices.
pub mod ctrl {
    /// Throttle, 0..1.
    pub const THROTTLE: usize = 0;
    /// Elevator, deg.
    pub const ELEVATOR: usize = 1;
    /// Aileron, deg.
    pub const AILERON: usize = 2;
    /// Rudder, deg.
    pub const RUDDER: usize = 3;
}

/// Output indices.
pub mod out {
    /// Normal load factor AN = −AZ/g, g.
    pub const AN: usize = 0;
    /// Lateral load factor ALAT = AY/g, g.
    pub const ALAT: usize = 1;
    /// Mach number.
    pub const MACH: usize = 2;
    /// Dynamic pressure, lbf/ft².
    pub const QBAR: usize = 3;
    /// Thrust, lbf.
    pub const THRUST: usize = 4;
    /// Normal load factor at the pilot station, g.
    pub const AN_PILOT: usize = 5;
}

/// The F-16 state variables (the book's X(1)..X(13)).
pub const STATE_INFO: [VarInfo; 13] = {
    let mut t = [var("power_pct", "%", "engine power (lag state, 0..100)"); 13];
    let mut i = 0;
    while i < RIGID_BODY_STATES {
        t[i] = RIGID_BODY_STATE_INFO[i];
        i += 1;
    }
    t
};

/// The F-16 controls.
pub const CONTROL_INFO: [VarInfo; 4] = [
    var("throttle", "1", "throttle position, 0..1"),
    var("elevator_deg", "deg", "elevator deflection"),
    var("aileron_deg", "deg", "aileron deflection"),
    var("rudder_deg", "deg", "rudder deflection"),
];

/// The F-16 outputs: the book's five, then the pilot-station load factor.
pub const OUTPUT_INFO: [VarInfo; 6] = LOADS_OUTPUT_INFO;

/// Default pilot station, ft from the c.g. (x forward, y right, z down): about 15 ft ahead
/// of the c.g. — an approximate F-16 cockpit position, not part of the verified data set;
/// set your own with [`F16::with_pilot_station_ft`].
pub const PILOT_STATION_FT: [f64; 3] = [15.0, 0.0, 0.0];

/// Lowest altitude the model accepts, ft: at and below it the book's thrust-table index
/// would leave its array (the book has no lower clamp). Between this and 0 ft the thrust
/// tables are extrapolated linearly, as the book's code does.
pub const MIN_ALT_FT: f64 = -10_000.0;

/// Which moment-equation constants to use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum InertiaForm {
    /// The listing's rounded c1..c9 — what the book's published results were computed with.
    #[default]
    PublishedRounded,
    /// The exact constants computed from the inertia matrix.
    Exact,
}

/// The nonlinear F-16: data, c.g. position and inertia form. Cheap to clone (the data are
/// shared, immutable).
#[derive(Debug, Clone)]
pub struct F16 {
    data: Arc<F16Data>,
    xcg: f64,
    inertia_form: InertiaForm,
    wind_ned_fps: [f64; 3],
    gust: Gust,
    /// `gust` is not exactly zero (the derivative's fast path tests this one flag).
    gusty: bool,
    pilot_station_ft: [f64; 3],
    mass: MassProperties,
    envelope: [EnvelopeLimit; 6],
}

impl Default for F16 {
    fn default() -> Self {
        F16::new()
    }
}

impl F16 {
    /// The book's F-16 at the reference c.g. (0.35 c̄) with the published inertia constants.
    pub fn new() -> F16 {
        F16::from_data(F16Data::embedded())
    }

    /// An F-16 from a validated data set (e.g. a user's aircraft file).
    pub fn from_data(data: Arc<F16Data>) -> F16 {
        F16 {
            mass: mass_properties(&data, InertiaForm::PublishedRounded),
            envelope: envelope(&data),
            xcg: data.constants.xcg_ref,
            inertia_form: InertiaForm::PublishedRounded,
            wind_ned_fps: [0.0; 3],
            gust: Gust::ZERO,
            gusty: false,
            pilot_station_ft: PILOT_STATION_FT,
            data,
        }
    }

    /// The same aircraft with the c.g. at `xcg` (fraction of c̄; must be finite and within
    /// the chord, 0..1).
    pub fn with_xcg(mut self, xcg: f64) -> Result<F16, DataError> {
        self.xcg = crate::model::aircraft::check_xcg(xcg)?;
        Ok(self)
    }

    /// The same aircraft in a steady wind `[north, east, down]`, ft/s (each finite).
    ///
    /// The wind is the velocity of the air mass: VT, α, β and the body rates stay
    /// air-relative (so a steady wind does not change a trim), and the navigation equations
    /// add the wind to the ground track (DESIGN §4.3). Changing the wind between steps moves
    /// the air mass with the aircraft in it. Turbulence rides on top of the wind as a
    /// [`Gust`] ([`F16::with_gust`], or Dryden gusts through
    /// [`crate::Simulation::set_turbulence`]).
    pub fn with_wind_ned_fps(mut self, wind_ned_fps: [f64; 3]) -> Result<F16, DataError> {
        self.wind_ned_fps = crate::earth::air::check_wind(wind_ned_fps)?;
        Ok(self)
    }

    /// The steady wind `[north, east, down]`, ft/s.
    pub fn wind_ned_fps(&self) -> [f64; 3] {
        self.wind_ned_fps
    }

    /// The same aircraft with the given moment-equation constants.
    pub fn with_inertia(mut self, form: InertiaForm) -> F16 {
        self.inertia_form = form;
        self.mass = mass_properties(&self.data, form);
        self
    }

    /// The same aircraft with a documented data variant applied.
    pub fn with_variant(self, variant: DataVariant) -> F16 {
        let data = Arc::new(self.data.with_variant(variant));
        let mut f = F16::from_data(data)
            .with_inertia(self.inertia_form)
            .with_xcg(self.xcg)
            .expect("xcg was already validated");
        f.wind_ned_fps = self.wind_ned_fps;
        f.gust = self.gust;
        f.gusty = self.gusty;
        f.pilot_station_ft = self.pilot_station_ft;
        f
    }

    /// The same aircraft with its pilot station (where `an_pilot_g` is sensed) at body
    /// position `r_ft` from the c.g. (each component finite).
    pub fn with_pilot_station_ft(mut self, r_ft: [f64; 3]) -> Result<F16, DataError> {
        DataError::finite_inputs(&["pilot_x_ft", "pilot_y_ft", "pilot_z_ft"], &r_ft)?;
        self.pilot_station_ft = r_ft;
        Ok(self)
    }

    /// The same aircraft in a gust (body axes, on top of the steady wind).
    pub fn with_gust(mut self, gust: Gust) -> Result<F16, DataError> {
        Aircraft::set_gust(&mut self, gust)?;
        Ok(self)
    }

    /// c.g. position, fraction of c̄.
    pub fn xcg(&self) -> f64 {
        self.xcg
    }

    /// The inertia form in use.
    pub fn inertia_form(&self) -> InertiaForm {
        self.inertia_form
    }

    /// The data set.
    pub fn data(&self) -> &F16Data {
        &self.data
    }

    /// Mass properties used by the equations of motion.
    pub fn mass_properties(&self) -> &MassProperties {
        &self.mass
    }
}

fn mass_properties(d: &F16Data, form: InertiaForm) -> MassProperties {
    let k = &d.constants;
    let inertia = match form {
        InertiaForm::PublishedRounded => InertiaConstants {
            c: k.c_published_rounded,
        },
        InertiaForm::Exact => InertiaConstants::from_inertia(
            k.jx_slug_ft2,
            k.jy_slug_ft2,
            k.jz_slug_ft2,
            k.jxz_slug_ft2,
        ),
    };
    MassProperties {
        inv_mass_per_slug: k.inv_mass_per_slug,
        g_fps2: k.g_fps2,
        inertia,
        hx_slug_ft2_ps: k.engine_momentum_slug_ft2_ps,
    }
}

fn envelope(d: &F16Data) -> [EnvelopeLimit; 6] {
    let e = &d.envelope;
    let rad = 1.0 / RTOD;
    // The file gives the angles in degrees; the limits are on the states, in radians.
    let state = |i: usize, r: [f64; 2]| EnvelopeLimit {
        var: VarKind::State(i),
        name: STATE_INFO[i].name,
        min: r[0] * rad,
        max: r[1] * rad,
    };
    let control = |i: usize, r: [f64; 2]| EnvelopeLimit {
        var: VarKind::Control(i),
        name: CONTROL_INFO[i].name,
        min: r[0],
        max: r[1],
    };
    [
        state(idx::ALPHA, e.alpha_deg),
        state(idx::BETA, e.beta_deg),
        control(ctrl::THROTTLE, e.throttle),
        control(ctrl::ELEVATOR, e.elevator_deg),
        control(ctrl::AILERON, e.aileron_deg),
        control(ctrl::RUDDER, e.rudder_deg),
    ]
}

impl Aircraft for F16 {
    type State = F16State;
    type Controls = F16Controls;
    type Outputs = F16Outputs;

    fn name(&self) -> &'static str {
        Airframe::name(self)
    }
    fn state_info(&self) -> &'static [VarInfo] {
        &STATE_INFO
    }
    fn control_info(&self) -> &'static [VarInfo] {
        Airframe::control_info(self)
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
        &F16_PARTITIONS
    }

    fn gust_span_ft(&self) -> Option<f64> {
        Airframe::gust_span_ft(self)
    }
    fn set_gust(&mut self, gust: Gust) -> Result<(), DataError> {
        Airframe::set_gust(self, gust)
    }
    fn default_actuators(&self) -> Vec<Option<Actuator>> {
        Airframe::default_actuators(self)
    }
    fn pose(&self) -> Option<PoseSource> {
        Some(rigid_body::POSE)
    }

    /// Subroutine F of the book, in the order of its listing: air data, engine, aero
    /// ([`Airframe::loads`]), then the flat-Earth equations of motion.
    fn derivatives(
        &self,
        x: &F16State,
        u: &F16Controls,
    ) -> Result<Derivatives<F16State, F16Outputs>, ModelError> {
        check_finite("state", x, &STATE_INFO)?;
        check_finite("control", u, &CONTROL_INFO)?;
        let half_pi = core::f64::consts::FRAC_PI_2;
        check_open_domain("vt_fps", x[idx::VT], 0.0, f64::INFINITY)?;
        check_open_domain("beta_rad", x[idx::BETA], -half_pi, half_pi)?;
        check_open_domain("theta_rad", x[idx::THETA], -half_pi, half_pi)?;

        // The state's velocity and rates are relative to the steady air mass; a gust moves
        // the local air on top of it.
        let air = if !self.gusty {
            kernel::calm_air(x)
        } else {
            AirRelative::in_gust(
                body_velocity_fps(x[idx::VT], x[idx::ALPHA], x[idx::BETA]),
                [x[idx::P], x[idx::Q], x[idx::R]],
                &self.gust,
                x[idx::ALT],
                x[POWER],
            )
        };
        check_open_domain("alt_ft", x[idx::ALT], MIN_ALT_FT, MAX_ALT_FT)?;
        if self.gusty {
            check_open_domain("vt_fps", air.vt_fps, 0.0, f64::INFINITY)?;
        }
        let loads = self.loads_lanes(&air, u, self.xcg);
        let (xd, outputs) = self.rates_lanes(x, &loads, self.wind_ned_fps);
        Ok(Derivatives {
            state_dot: xd,
            outputs,
        })
    }
}

impl Airframe for F16 {
    type Controls = F16Controls;

    fn name(&self) -> &'static str {
        "f16"
    }
    fn control_info(&self) -> &'static [VarInfo] {
        &CONTROL_INFO
    }
    fn gust_span_ft(&self) -> Option<f64> {
        Some(self.data.constants.span_ft)
    }
    fn set_gust(&mut self, gust: Gust) -> Result<(), DataError> {
        self.gust = gust.checked()?;
        self.gusty = !gust.is_zero();
        Ok(())
    }
    /// The aircraft file's surface servos (`[actuators]`; the embedded file's are the book's,
    /// [`actuators::f16_actuators`]).
    fn default_actuators(&self) -> Vec<Option<Actuator>> {
        self.data().actuators.clone()
    }
    fn air_envelope(&self) -> &[EnvelopeLimit] {
        &self.envelope
    }
    fn mass_properties(&self) -> &MassProperties {
        &self.mass
    }
    fn pilot_station_ft(&self) -> [f64; 3] {
        self.pilot_station_ft
    }
    fn wind_ned_fps(&self) -> [f64; 3] {
        self.wind_ned_fps
    }
    fn gust(&self) -> Gust {
        self.gust
    }
    /// Air data, engine and aerodynamic coefficients of subroutine F, dimensionalized.
    fn loads(&self, a: &AirRelative, u: &F16Controls) -> Result<Loads, ModelError> {
        check_open_domain("vt_fps", a.vt_fps, 0.0, f64::INFINITY)?;
        check_open_domain("alt_ft", a.alt_ft, MIN_ALT_FT, MAX_ALT_FT)?;
        Ok(self.loads_lanes(a, u, self.xcg))
    }
}

/// The F-16's longitudinal and lateral-directional partitions (book Sec. 3.7/3.8).
pub const F16_PARTITIONS: [Partition; 2] = [
    Partition {
        name: "longitudinal",
        states: &["vt_fps", "alpha_rad", "theta_rad", "q_rps", "power_pct"],
        inputs: &["throttle", "elevator_deg"],
        outputs: &[
            "vt_fps",
            "alpha_rad",
            "theta_rad",
            "q_rps",
            "power_pct",
            "an_g",
        ],
    },
    Partition {
        name: "lateral",
        states: &["beta_rad", "phi_rad", "p_rps", "r_rps"],
        inputs: &["aileron_deg", "rudder_deg"],
        outputs: &["beta_rad", "phi_rad", "p_rps", "r_rps", "alat_g"],
    },
];
