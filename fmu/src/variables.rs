//! The one variable table of each FMU: name, value reference, causality, variability,
//! initial, type, unit, start, min/max and description of every variable, and what it is
//! bound to in the simulation. `modelDescription.xml` is generated from it
//! ([`crate::model_description`]) and `fmi2Get*`/`fmi2Set*` dispatch on it.
//!
//! The state, control and output rows are derived from the core's `VarInfo` tables (names
//! and units declared once, in the core); only the FMU's parameters are listed here.
//! Value references are the row index (one numbering across all types).

use acsim::{EnvelopeLimit, VarInfo, VarKind};

/// FMI causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// Set before initialization, fixed afterwards.
    Parameter,
    /// Set by the master at any communication point.
    Input,
    /// Computed by the FMU.
    Output,
}

/// FMI variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    /// Fixed after initialization.
    Fixed,
    /// Changes only at communication points/events.
    Discrete,
    /// Continuous in time.
    Continuous,
}

/// The FMI type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarType {
    /// `fmi2Real`.
    Real,
    /// `fmi2Integer`.
    Integer,
    /// `fmi2Boolean`.
    Boolean,
    /// `fmi2String`.
    String,
}

/// Start value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Start {
    /// No start value (calculated outputs).
    None,
    /// A real start value.
    Real(f64),
    /// An integer start value.
    Integer(i32),
    /// A boolean start value.
    Boolean(bool),
    /// A string start value.
    String(&'static str),
}

/// The FMU's parameters (the same set for every aircraft; unused ones are not listed).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Param {
    /// c.g. position, fraction of c̄.
    Xcg,
    /// Initial true airspeed, ft/s.
    Vt,
    /// Initial altitude, ft.
    Alt,
    /// Initial heading, rad.
    Heading,
    /// Initial flight-path angle, rad.
    Gamma,
    /// Initial angle of attack when not trimming, rad.
    Alpha,
    /// Initial engine power when not trimming, %.
    Power,
    /// Trim at initialization.
    TrimAtStart,
    /// F-16 inertia form: 0 published rounded, 1 exact.
    InertiaForm,
    /// Transport configuration: 0 clean, 1 landing.
    Configuration,
    /// Integrator: 0 euler, 1 rk2, 2 rk4, 3 rk45.
    Integrator,
    /// Largest internal step, s.
    InternalStep,
    /// End the flight when leaving the data envelope.
    StopOnEnvelopeExit,
    /// Ground elevation, ft.
    GroundAlt,
    /// rerun recording path (empty: off).
    RecordingPath,
    /// Fly with the aircraft's servo actuators (the inputs become commands).
    Actuators,
    /// Dryden turbulence severity: 0 none, 1 light, 2 moderate, 3 severe.
    TurbulenceSeverity,
    /// Seed of the turbulence generator.
    TurbulenceSeed,
    /// Controller sample time, s.
    SampleTime,
    /// Real autopilot gain `i` of [`crate::autopilot::GAINS`].
    Gain(usize),
    /// Autopilot: schedule the surface gains with dynamic pressure.
    ScheduleQbar,
    /// Autopilot: back-calculation anti-windup.
    AntiWindup,
    /// Autopilot trim (feed-forward) condition: true airspeed, ft/s.
    TrimVt,
    /// Autopilot trim condition: altitude, ft.
    TrimAlt,
    /// Autopilot trim condition: c.g., fraction of c̄.
    TrimXcg,
    /// Autopilot trim condition: heading, rad.
    TrimHeading,
    /// Round Earth: initial geodetic latitude, deg.
    Lat,
    /// Round Earth: initial longitude, deg.
    Lon,
}

/// What a variable reads or writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Binding {
    /// A parameter.
    Param(Param),
    /// Control input `i` (the core's control vector).
    Control(usize),
    /// Steady wind input, component `i` of `[north, east, down]`, ft/s (DESIGN §4.3).
    Wind(usize),
    /// State `i`, in the core's unit.
    State(usize),
    /// State `i` (an angle in rad) converted to degrees.
    StateDeg(usize),
    /// Model output `i`.
    Output(usize),
    /// Trimmed control `i` (the start value of control `i` when trimming).
    TrimControl(usize),
    /// Control position `i` the aircraft sees (the actuator's state; the control itself
    /// without actuators).
    Surface(usize),
    /// Autopilot input `i` of [`crate::autopilot::INPUTS`] (measurements, then commands).
    ApInput(usize),
    /// Autopilot output `i` of [`crate::autopilot::OUTPUTS`] (throttle and surface commands).
    ApOutput(usize),
    /// Autopilot state `i` (`AutopilotState::NAMES` order).
    ApState(usize),
}

/// One row of the table.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    /// Structured name, e.g. `state.alpha_rad`.
    pub name: String,
    /// Value reference.
    pub vr: u32,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// Type.
    pub ty: VarType,
    /// Unit name (Real only; a key of [`UNITS`]).
    pub unit: Option<&'static str>,
    /// Start value.
    pub start: Start,
    /// Lower limit.
    pub min: Option<f64>,
    /// Upper limit.
    pub max: Option<f64>,
    /// Description.
    pub description: String,
    /// What it is bound to.
    pub binding: Binding,
    /// The inputs an output depends on directly (feedthrough), as indices among the
    /// model's input variables in table order (for an aircraft: the control indices).
    pub depends_on: Vec<usize>,
}

impl Variable {
    /// The `initial` attribute: exact for parameters, calculated for outputs, none for
    /// inputs.
    pub fn initial(&self) -> Option<&'static str> {
        match self.causality {
            Causality::Parameter => Some("exact"),
            Causality::Output => Some("calculated"),
            Causality::Input => None,
        }
    }
}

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

/// The units of the core's variables (the book's), with their SI base-unit factors.
pub const UNITS: [Unit; 16] = [
    Unit {
        name: "ft",
        exponents: [0, 1, 0, 0],
        factor: 0.3048,
        display: None,
    },
    Unit {
        name: "ft/s",
        exponents: [0, 1, -1, 0],
        factor: 0.3048,
        display: None,
    },
    Unit {
        name: "rad",
        exponents: [0, 0, 0, 1],
        factor: 1.0,
        display: Some(("deg", DEG_PER_RAD)),
    },
    Unit {
        name: "rad/s",
        exponents: [0, 0, -1, 1],
        factor: 1.0,
        display: Some(("deg/s", DEG_PER_RAD)),
    },
    Unit {
        name: "deg",
        exponents: [0, 0, 0, 1],
        factor: 1.0 / DEG_PER_RAD,
        display: None,
    },
    Unit {
        name: "deg/s",
        exponents: [0, 0, -1, 1],
        factor: 1.0 / DEG_PER_RAD,
        display: None,
    },
    Unit {
        name: "%",
        exponents: [0, 0, 0, 0],
        factor: 0.01,
        display: None,
    },
    // Load factor: specific force in units of the model's g (a ratio).
    Unit {
        name: "g",
        exponents: [0, 0, 0, 0],
        factor: 1.0,
        display: None,
    },
    Unit {
        name: "lbf",
        exponents: [1, 1, -2, 0],
        factor: 4.4482216152605,
        display: None,
    },
    Unit {
        name: "lbf/ft^2",
        exponents: [1, -1, -2, 0],
        factor: 4.4482216152605 / (0.3048 * 0.3048),
        display: None,
    },
    Unit {
        name: "s",
        exponents: [0, 0, 1, 0],
        factor: 1.0,
        display: None,
    },
    Unit {
        name: "1",
        exponents: [0, 0, 0, 0],
        factor: 1.0,
        display: None,
    },
    Unit {
        name: "1/s",
        exponents: [0, 0, -1, 0],
        factor: 1.0,
        display: None,
    },
    Unit {
        name: "1/s^2",
        exponents: [0, 0, -2, 0],
        factor: 1.0,
        display: None,
    },
    Unit {
        name: "s/ft",
        exponents: [0, -1, 1, 0],
        factor: 1.0 / 0.3048,
        display: None,
    },
    Unit {
        name: "1/ft",
        exponents: [0, -1, 0, 0],
        factor: 1.0 / 0.3048,
        display: None,
    },
];

/// The unit definition named `name`.
pub fn unit(name: &str) -> Option<&'static Unit> {
    UNITS.iter().find(|u| u.name == name)
}

/// The aircraft-specific content of a table: the core's variable lists, which parameters
/// apply, their defaults, and which outputs feed through from which controls.
#[derive(Debug, Clone)]
pub struct TableSpec {
    /// States.
    pub states: &'static [VarInfo],
    /// Controls.
    pub controls: &'static [VarInfo],
    /// Outputs.
    pub outputs: &'static [VarInfo],
    /// Start values of the controls when not trimming.
    pub control_starts: &'static [f64],
    /// Parameters with their start values.
    pub params: &'static [(Param, Start)],
    /// Per output: the controls it depends on directly.
    pub feedthrough: &'static [&'static [usize]],
}

/// A variable table under construction: value references are the row index.
#[derive(Debug, Default)]
pub struct Table(pub Vec<Variable>);

impl Table {
    /// Append a row.
    #[allow(clippy::too_many_arguments)]
    pub fn push(
        &mut self,
        name: String,
        causality: Causality,
        variability: Variability,
        ty: VarType,
        unit: Option<&'static str>,
        start: Start,
        min: Option<f64>,
        max: Option<f64>,
        description: String,
        binding: Binding,
        depends_on: Vec<usize>,
    ) {
        let vr = self.0.len() as u32;
        self.0.push(Variable {
            name,
            vr,
            causality,
            variability,
            ty,
            unit,
            start,
            min,
            max,
            description,
            binding,
            depends_on,
        });
    }
}

/// Name, type, unit, min, max and description of a parameter.
pub(crate) type ParamRow = (
    String,
    VarType,
    Option<&'static str>,
    Option<f64>,
    Option<f64>,
    &'static str,
);

pub(crate) fn param_row(p: Param) -> ParamRow {
    use Param::*;
    let r = VarType::Real;
    match p {
        Xcg => ("aircraft.xcg".into(), r, None, Some(0.0), Some(1.0), "c.g. position, fraction of the mean aerodynamic chord"),
        Vt => ("initial.vt_fps".into(), r, Some("ft/s"), Some(0.0), None, "initial (trimmed) true airspeed"),
        Alt => ("initial.alt_ft".into(), r, Some("ft"), None, None, "initial (trimmed) altitude, positive up"),
        Heading => ("initial.heading_rad".into(), r, Some("rad"), None, None, "initial heading (yaw angle)"),
        Gamma => ("initial.gamma_rad".into(), r, Some("rad"), None, None, "initial (trimmed) flight-path angle"),
        Alpha => ("initial.alpha_rad".into(), r, Some("rad"), None, None, "initial angle of attack when trim_at_start is off (pitch = gamma + alpha)"),
        Power => ("initial.power_pct".into(), r, Some("%"), Some(0.0), Some(100.0), "initial engine power when trim_at_start is off"),
        TrimAtStart => ("initial.trim_at_start".into(), VarType::Boolean, None, None, None, "trim wings-level at the initial condition during initialization; inputs not set by the master take the trimmed controls (also output as trim.*)"),
        InertiaForm => ("aircraft.inertia_form".into(), VarType::Integer, None, Some(0.0), Some(1.0), "moment-equation constants: 0 = the book's published rounded c1..c9, 1 = exact from the inertia matrix"),
        Configuration => ("aircraft.configuration".into(), VarType::Integer, None, Some(0.0), Some(1.0), "0 = clean, 1 = landing (gear and flaps down)"),
        Integrator => ("solver.integrator".into(), VarType::Integer, None, Some(0.0), Some(3.0), "integration method: 0 = Euler, 1 = RK2 (Heun), 2 = RK4, 3 = RK45 (Dormand-Prince, rtol 1e-8, atol 1e-10)"),
        InternalStep => ("solver.internal_step_s".into(), r, Some("s"), Some(0.0), None, "largest internal step; fmi2DoStep takes ceil(h / internal_step) equal sub-steps"),
        StopOnEnvelopeExit => ("solver.stop_on_envelope_exit".into(), VarType::Boolean, None, None, None, "end the flight (fmi2Discard, terminated) when the aircraft leaves the data envelope"),
        GroundAlt => ("solver.ground_alt_ft".into(), r, Some("ft"), None, None, "ground elevation: the flight ends (fmi2Discard, terminated) when the altitude falls below it"),
        RecordingPath => ("recording.path".into(), VarType::String, None, None, None, "rerun recording (.rrd) written at each communication point; empty = off"),
        Actuators => ("aircraft.actuators".into(), VarType::Boolean, None, None, None, "fly with the servo actuators (F-16: first-order lag 1/20.2 s; elevator +-25 deg, 60 deg/s; aileron +-21.5 deg, 80 deg/s; rudder +-30 deg, 120 deg/s; throttle direct): the inputs are then commands and surface.* the positions the aircraft sees"),
        TurbulenceSeverity => ("turbulence.severity".into(), VarType::Integer, None, Some(0.0), Some(3.0), "Dryden turbulence (MIL-F-8785C): 0 = none, 1 = light, 2 = moderate, 3 = severe; gusts advance once per internal step, seeded and deterministic, carried in saved states"),
        TurbulenceSeed => ("turbulence.seed".into(), VarType::Integer, None, None, None, "seed of the turbulence generator (the same seed gives the same gusts)"),
        SampleTime => ("sample_time_s".into(), r, Some("s"), Some(0.0), None, "controller sample time; fmi2DoStep must advance a whole number of samples"),
        Gain(i) => {
            let g = &crate::autopilot::GAINS[i];
            (format!("gain.{}", g.name), r, g.unit, None, None, g.description)
        }
        ScheduleQbar => ("gain.schedule_qbar".into(), VarType::Boolean, None, None, None, "scale the surface-loop gains by qbar_ref_psf / qbar (clamped to 0.4..2.5)"),
        AntiWindup => ("gain.anti_windup".into(), VarType::Boolean, None, None, None, "back-calculation anti-windup on the integrators"),
        TrimVt => ("trim.vt_fps".into(), r, Some("ft/s"), Some(0.0), None, "feed-forward: the F-16 is trimmed wings-level at this airspeed during initialization; its controls and alpha are the feed-forward"),
        TrimAlt => ("trim.alt_ft".into(), r, Some("ft"), None, None, "feed-forward trim altitude"),
        TrimXcg => ("trim.xcg".into(), r, None, Some(0.0), Some(1.0), "feed-forward trim c.g. position, fraction of the mean aerodynamic chord"),
        Lat => ("initial.lat_deg".into(), r, Some("deg"), Some(-90.0), Some(90.0), "initial geodetic latitude (WGS-84); the flat-Earth initial state is placed there"),
        Lon => ("initial.lon_deg".into(), r, Some("deg"), Some(-360.0), Some(360.0), "initial longitude"),
        TrimHeading => ("trim.heading_rad".into(), r, Some("rad"), None, None, "feed-forward trim heading (the trim does not depend on it; it sets the default heading command)"),
    }
}

/// Build the table for an aircraft whose data envelope is `envelope` (quoted in the
/// inputs' descriptions).
pub fn build(spec: &TableSpec, envelope: &[EnvelopeLimit]) -> Vec<Variable> {
    let mut t = Table::default();
    let mut push = |name,
                    causality,
                    variability,
                    ty,
                    unit,
                    start,
                    min,
                    max,
                    description,
                    binding,
                    depends_on| {
        t.push(
            name,
            causality,
            variability,
            ty,
            unit,
            start,
            min,
            max,
            description,
            binding,
            depends_on,
        )
    };
    let unit_of = |info: &VarInfo| Some(info.unit).filter(|u| *u != "1");
    for (i, c) in spec.controls.iter().enumerate() {
        let range = envelope
            .iter()
            .find(|l| l.var == VarKind::Control(i))
            .map(|l| {
                format!(
                    " (data envelope {} .. {}; beyond it the tables are extrapolated)",
                    l.min, l.max
                )
            })
            .unwrap_or_default();
        push(
            format!("input.{}", c.name),
            Causality::Input,
            Variability::Continuous,
            VarType::Real,
            unit_of(c),
            Start::Real(spec.control_starts[i]),
            None,
            None,
            format!("{}{range}", c.description),
            Binding::Control(i),
            vec![],
        );
    }
    for (i, (axis, what)) in [
        ("north", "towards north"),
        ("east", "towards east"),
        ("down", "downwards (a downdraft)"),
    ]
    .into_iter()
    .enumerate()
    {
        push(
            format!("input.wind_{axis}_fps"),
            Causality::Input,
            Variability::Continuous,
            VarType::Real,
            Some("ft/s"),
            Start::Real(0.0),
            None,
            None,
            format!(
                "steady wind, air-mass velocity {what}: moves the ground track, not the \
                 air-relative states"
            ),
            Binding::Wind(i),
            vec![],
        );
    }
    for &(p, start) in spec.params {
        let (name, ty, unit, min, max, desc) = param_row(p);
        push(
            name,
            Causality::Parameter,
            Variability::Fixed,
            ty,
            unit,
            start,
            min,
            max,
            desc.into(),
            Binding::Param(p),
            vec![],
        );
    }
    for (i, s) in spec.states.iter().enumerate() {
        push(
            format!("state.{}", s.name),
            Causality::Output,
            Variability::Continuous,
            VarType::Real,
            unit_of(s),
            Start::None,
            None,
            None,
            s.description.into(),
            Binding::State(i),
            vec![],
        );
    }
    for (i, s) in spec.states.iter().enumerate() {
        if let Some(stem) = s.name.strip_suffix("_rad") {
            push(
                format!("deg.{stem}_deg"),
                Causality::Output,
                Variability::Continuous,
                VarType::Real,
                Some("deg"),
                Start::None,
                None,
                None,
                format!("{} in degrees", s.description),
                Binding::StateDeg(i),
                vec![],
            );
        }
    }
    for (i, o) in spec.outputs.iter().enumerate() {
        push(
            format!("output.{}", o.name),
            Causality::Output,
            Variability::Continuous,
            VarType::Real,
            unit_of(o),
            Start::None,
            None,
            None,
            o.description.into(),
            Binding::Output(i),
            spec.feedthrough[i].to_vec(),
        );
    }
    for (i, c) in spec.controls.iter().enumerate() {
        push(format!("trim.{}", c.name), Causality::Output, Variability::Discrete, VarType::Real, unit_of(c),
            Start::None, None, None,
            format!("trimmed {} (the start value when trim_at_start is on; equals the input's start value otherwise)", c.description),
            Binding::TrimControl(i), vec![]);
    }
    for (i, c) in spec.controls.iter().enumerate() {
        push(
            format!("surface.{}", c.name),
            Causality::Output,
            Variability::Continuous,
            VarType::Real,
            unit_of(c),
            Start::None,
            None,
            None,
            format!(
                "{} as the aircraft sees it: the actuator's position when aircraft.actuators \
                 is on, else the input itself",
                c.description
            ),
            Binding::Surface(i),
            vec![i],
        );
    }
    t.0
}

/// The parameter rows.
pub fn push_params(t: &mut Table, params: &[(Param, Start)]) {
    for &(p, start) in params {
        let (name, ty, unit, min, max, desc) = param_row(p);
        t.push(
            name,
            Causality::Parameter,
            Variability::Fixed,
            ty,
            unit,
            start,
            min,
            max,
            desc.into(),
            Binding::Param(p),
            vec![],
        );
    }
}

/// The F-16's table spec.
pub fn f16_spec() -> TableSpec {
    use acsim::f16_model::{CONTROL_INFO, OUTPUT_INFO, STATE_INFO};
    TableSpec {
        states: &STATE_INFO,
        controls: &CONTROL_INFO,
        outputs: &OUTPUT_INFO,
        control_starts: &[0.0; 4],
        params: &[
            (Param::Xcg, Start::Real(0.3)),
            (Param::Vt, Start::Real(600.0)),
            (Param::Alt, Start::Real(10_000.0)),
            (Param::Heading, Start::Real(0.0)),
            (Param::Gamma, Start::Real(0.0)),
            (Param::Alpha, Start::Real(0.0)),
            (Param::Power, Start::Real(0.0)),
            (Param::TrimAtStart, Start::Boolean(true)),
            (Param::InertiaForm, Start::Integer(0)),
            (Param::Integrator, Start::Integer(2)),
            (Param::InternalStep, Start::Real(0.01)),
            (Param::StopOnEnvelopeExit, Start::Boolean(false)),
            (
                Param::GroundAlt,
                Start::Real(acsim::simulation::DEFAULT_GROUND_ALT_FT),
            ),
            (Param::RecordingPath, Start::String("")),
            (Param::Actuators, Start::Boolean(false)),
            (Param::TurbulenceSeverity, Start::Integer(0)),
            (Param::TurbulenceSeed, Start::Integer(1)),
        ],
        // AN: the elevator enters CZ; ALAT: aileron and rudder enter CY; Mach, q̄ and thrust
        // depend on states only; AN at the pilot: CZ and the pitch acceleration (CM) from the
        // elevator (tests/direct.rs checks this numerically, without actuators: with them no
        // output feeds through).
        feedthrough: &[&[1], &[2, 3], &[], &[], &[], &[1]],
    }
}

/// The round-Earth F-16's table spec (`F16Round.fmu`).
pub fn f16_round_spec() -> TableSpec {
    use acsim::round_earth::{OUTPUT_INFO, STATE_INFO};
    let mut params: Vec<(Param, Start)> = f16_spec().params.to_vec();
    let at = params
        .iter()
        .position(|(p, _)| *p == Param::Alt)
        .expect("the F-16 has an initial altitude")
        + 1;
    params.insert(at, (Param::Lat, Start::Real(37.0)));
    params.insert(at + 1, (Param::Lon, Start::Real(-122.0)));
    TableSpec {
        states: &STATE_INFO,
        controls: &acsim::f16_model::CONTROL_INFO,
        outputs: &OUTPUT_INFO,
        control_starts: &[0.0; 4],
        params: Vec::leak(params),
        // As the flat F-16 for its six load/air-data outputs; the kinematic outputs (VT, α,
        // β, position, NED velocity, Euler angles) depend on states only.
        feedthrough: &[
            &[1],
            &[2, 3],
            &[],
            &[],
            &[],
            &[1],
            &[],
            &[],
            &[],
            &[],
            &[],
            &[],
            &[],
            &[],
            &[],
            &[],
            &[],
            &[],
        ],
    }
}

/// The transport's table spec.
pub fn transport_spec() -> TableSpec {
    use acsim::transport::{CONTROL_INFO, OUTPUT_INFO, STATE_INFO};
    TableSpec {
        states: &STATE_INFO,
        controls: &CONTROL_INFO,
        outputs: &OUTPUT_INFO,
        control_starts: &[0.0; 2],
        params: &[
            (Param::Xcg, Start::Real(0.25)),
            (Param::Configuration, Start::Integer(0)),
            (Param::Vt, Start::Real(500.0)),
            (Param::Alt, Start::Real(0.0)),
            (Param::Gamma, Start::Real(0.0)),
            (Param::Alpha, Start::Real(0.0)),
            (Param::TrimAtStart, Start::Boolean(true)),
            (Param::Integrator, Start::Integer(2)),
            (Param::InternalStep, Start::Real(0.01)),
            (Param::StopOnEnvelopeExit, Start::Boolean(false)),
            (
                Param::GroundAlt,
                Start::Real(acsim::simulation::DEFAULT_GROUND_ALT_FT),
            ),
            (Param::RecordingPath, Start::String("")),
        ],
        // Thrust = f(VT)·throttle: direct feedthrough.
        feedthrough: &[&[], &[], &[0], &[]],
    }
}

/// The autopilot's table: the measurement and command inputs, the parameters (sample time,
/// gains, feed-forward trim condition), the throttle and surface commands and the
/// controller's states.
pub fn autopilot_table() -> Vec<Variable> {
    use crate::autopilot::{default_gain, GAINS, INPUTS, OUTPUTS};
    let mut t = Table::default();
    let starts = [
        600.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 10_000.0, 1.0, 10_000.0, 0.0, 600.0,
    ];
    for (i, inp) in INPUTS.iter().enumerate() {
        t.push(
            inp.name.into(),
            Causality::Input,
            Variability::Continuous,
            VarType::Real,
            inp.unit,
            Start::Real(starts[i]),
            None,
            None,
            format!(
                "{}; sampled at the communication points. Not set by the master: {}",
                inp.description,
                if i < crate::autopilot::FIRST_COMMAND {
                    "the trimmed F-16's value"
                } else {
                    "the trim condition (hold it)"
                }
            ),
            Binding::ApInput(i),
            vec![],
        );
    }
    let mut params: Vec<(Param, Start)> = vec![
        (Param::SampleTime, Start::Real(0.02)),
        (Param::TrimVt, Start::Real(600.0)),
        (Param::TrimAlt, Start::Real(10_000.0)),
        (Param::TrimXcg, Start::Real(0.3)),
        (Param::TrimHeading, Start::Real(0.0)),
    ];
    params.extend((0..GAINS.len()).map(|i| (Param::Gain(i), Start::Real(default_gain(i)))));
    params.push((Param::ScheduleQbar, Start::Boolean(true)));
    params.push((Param::AntiWindup, Start::Boolean(true)));
    push_params(&mut t, &params);
    for (i, o) in OUTPUTS.iter().enumerate() {
        t.push(
            o.name.into(),
            Causality::Output,
            Variability::Discrete,
            VarType::Real,
            o.unit,
            Start::None,
            None,
            None,
            format!(
                "{}: computed in fmi2DoStep(t_k) from the inputs at t_k and output from t_k+1 \
                 (one sample of delay, no direct feedthrough); before the first step the trim \
                 feed-forward",
                o.description
            ),
            Binding::ApOutput(i),
            vec![],
        );
    }
    let units = [Some("ft/s"), Some("deg"), None, Some("deg/s")];
    for (i, name) in acsim::autopilot::AutopilotState::NAMES.iter().enumerate() {
        t.push(
            format!("controller.{name}"),
            Causality::Output,
            Variability::Discrete,
            VarType::Real,
            units[i],
            Start::None,
            None,
            None,
            "controller state at the current sample (integrators, washout)".into(),
            Binding::ApState(i),
            vec![],
        );
    }
    t.0
}
