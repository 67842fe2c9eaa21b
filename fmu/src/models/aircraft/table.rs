//! The variable tables of the aircraft FMUs (`F16`, `Transport`, `F16Round`): the state,
//! control and output rows derived from the core's `VarInfo` tables (names and units declared
//! once, in the core), the steady-wind inputs, the FMU's parameters and what each row is bound
//! to in the flight.

use acsim::names::Named;
use acsim::simulation::DEFAULT_GROUND_ALT_FT;
use acsim::turbulence::Severity;
use acsim::{defaults, EnvelopeLimit, EnvelopePolicy, SimConfig};
use acsim::{VarInfo, VarKind};

use super::jacobian::{By, Of, Pattern};
use crate::variables::{bound_params, Row, Start, Table, VarType, Variability, Variable};

/// The aircraft FMUs' parameters (the same set for every aircraft; unused ones are not
/// listed).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AircraftParam {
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
    /// Integrator, by its code in `Integrator::TABLE`.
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
    /// Dryden turbulence severity, by its code in `Severity::TABLE`.
    TurbulenceSeverity,
    /// Seed of the turbulence generator.
    TurbulenceSeed,
    /// Round Earth: initial geodetic latitude, deg.
    Lat,
    /// Round Earth: initial longitude, deg.
    Lon,
}

/// What an aircraft FMU's variable reads or writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AircraftBinding {
    /// A parameter.
    Param(AircraftParam),
    /// Control input `i` (the core's control vector).
    Control(usize),
    /// Steady wind input, component `i` of `[north, east, down]`, ft/s (the air mass's
    /// velocity over the ground, as the core's `with_wind_ned_fps` takes it).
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
    /// The time derivative of state `i` (Model Exchange's `der(…)`).
    StateDot(usize),
}

use AircraftParam as P;

bound_params!(AircraftParam => AircraftBinding);

/// The row of parameter `p`: name, type, unit, limits and description.
fn param_row(p: AircraftParam) -> Row {
    use AircraftParam::*;
    let r = VarType::Real;
    #[rustfmt::skip]
    let (name, ty, unit, min, max, description) = match p {
            Xcg => ("aircraft.xcg", r, None, Some(0.0), Some(1.0), "c.g. position, fraction of the mean aerodynamic chord"),
            Vt => ("initial.vt_fps", r, Some("ft/s"), Some(0.0), None, "initial (trimmed) true airspeed"),
            Alt => ("initial.alt_ft", r, Some("ft"), None, None, "initial (trimmed) altitude, positive up"),
            Heading => ("initial.heading_rad", r, Some("rad"), None, None, "initial heading (yaw angle)"),
            Gamma => ("initial.gamma_rad", r, Some("rad"), None, None, "initial (trimmed) flight-path angle"),
            Alpha => ("initial.alpha_rad", r, Some("rad"), None, None, "initial angle of attack when trim_at_start is off (pitch = gamma + alpha)"),
            Power => ("initial.power_pct", r, Some("%"), Some(0.0), Some(100.0), "initial engine power when trim_at_start is off"),
            TrimAtStart => ("initial.trim_at_start", VarType::Boolean, None, None, None, "trim wings-level at the initial condition during initialization; inputs not set by the master take the trimmed controls (also output as trim.*)"),
            InertiaForm => ("aircraft.inertia_form", VarType::Integer, None, Some(0.0), Some(1.0), "moment-equation constants: 0 = the book's published rounded c1..c9, 1 = exact from the inertia matrix"),
            Configuration => ("aircraft.configuration", VarType::Integer, None, Some(0.0), Some(1.0), "0 = clean, 1 = landing (gear and flaps down)"),
            Integrator => ("solver.integrator", VarType::Integer, None, None, None, "integration method"),
            InternalStep => ("solver.internal_step_s", r, Some("s"), Some(0.0), None, "largest internal step; fmi2DoStep takes ceil(h / internal_step) equal sub-steps"),
            StopOnEnvelopeExit => ("solver.stop_on_envelope_exit", VarType::Boolean, None, None, None, "end the flight (fmi2Discard, terminated) when the aircraft leaves the data envelope"),
            GroundAlt => ("solver.ground_alt_ft", r, Some("ft"), None, None, "ground elevation: the flight ends (fmi2Discard, terminated) when the altitude falls below it"),
            RecordingPath => ("recording.path", VarType::String, None, None, None, "rerun recording (.rrd) written at each communication point; empty = off"),
            Actuators => ("aircraft.actuators", VarType::Boolean, None, None, None, "fly with the servo actuators (F-16: first-order lag 1/20.2 s; elevator +-25 deg, 60 deg/s; aileron +-21.5 deg, 80 deg/s; rudder +-30 deg, 120 deg/s; throttle direct): the inputs are then commands and surface.* the positions the aircraft sees"),
            TurbulenceSeverity => ("turbulence.severity", VarType::Integer, None, None, None, "Dryden turbulence (MIL-F-8785C)"),
            TurbulenceSeed => ("turbulence.seed", VarType::Integer, None, None, None, "seed of the turbulence generator (the same seed gives the same gusts)"),
            Lat => ("initial.lat_deg", r, Some("deg"), Some(-90.0), Some(90.0), "initial geodetic latitude (WGS-84); the flat-Earth initial state is placed there"),
            Lon => ("initial.lon_deg", r, Some("deg"), Some(-360.0), Some(360.0), "initial longitude"),
        };
    let row = match p {
        Integrator => choice(name, description, &acsim::Integrator::TABLE, ""),
        TurbulenceSeverity => choice(name, description, &Severity::TABLE, TURBULENCE_NOTE),
        _ => Row::parameter(name, ty, description).range(min, max),
    };
    let row = row.unit(unit);
    if p == InternalStep {
        row.positive()
    } else {
        row
    }
}

/// How the turbulence runs, after its severities in `turbulence.severity`'s description.
const TURBULENCE_NOTE: &str =
    "; gusts advance once per internal step, seeded and deterministic, carried in saved states";

/// An Integer parameter choosing a row of `table` by its code: the codes are its range, and
/// its description lists them (`what: 0 = euler: forward Euler (1st order); 1 = …`), then
/// `note`.
fn choice<T>(name: &'static str, what: &str, table: &[Named<T>], note: &str) -> Row {
    let codes: Vec<String> = table
        .iter()
        .map(|r| format!("{} = {}: {}", r.code, r.name, r.description))
        .collect();
    let code = |r: Option<&Named<T>>| r.map(|r| r.code as f64);
    Row::parameter(
        name,
        VarType::Integer,
        format!("{what}: {}{note}", codes.join("; ")),
    )
    .range(code(table.first()), code(table.last()))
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
    pub params: Vec<(AircraftParam, Start)>,
    /// The outputs that depend directly on controls, each by name with the names of its
    /// controls (every other output depends on states only).
    pub feedthrough: &'static [(&'static str, &'static [&'static str])],
}

impl TableSpec {
    /// The indices of the controls output `name` depends on directly.
    ///
    /// # Panics
    /// If the feedthrough names an output or control the aircraft does not have (a mistake
    /// in the table, which every test that builds the models finds).
    fn feedthrough_of(&self, output: &str) -> Vec<usize> {
        for (o, _) in self.feedthrough {
            assert!(
                self.outputs.iter().any(|v| v.name == *o),
                "feedthrough names the unknown output `{o}`"
            );
        }
        let controls = self.feedthrough.iter().find(|(o, _)| *o == output);
        controls
            .map_or(&[][..], |(_, c)| c)
            .iter()
            .map(|c| {
                self.controls
                    .iter()
                    .position(|v| v.name == *c)
                    .unwrap_or_else(|| {
                        panic!("feedthrough of `{output}` names the unknown control `{c}`")
                    })
            })
            .collect()
    }
}

/// The F-16's outputs that feed through: AN, the elevator entering CZ; ALAT, aileron and
/// rudder entering CY; AN at the pilot, CZ and the pitch acceleration (CM) from the
/// elevator. Mach, q̄ and thrust depend on states only. (`tests/direct.rs` checks this
/// numerically, without actuators: with them no output feeds through.) The round-Earth
/// F-16's outputs of the same names too; its kinematic outputs depend on states only.
const F16_FEEDTHROUGH: &[(&str, &[&str])] = &[
    ("an_g", &["elevator_deg"]),
    ("alat_g", &["aileron_deg", "rudder_deg"]),
    ("an_pilot_g", &["elevator_deg"]),
];

/// The table for an aircraft whose data envelope is `envelope` (quoted in the inputs'
/// descriptions) and whose Jacobian has the non-zero entries `pattern`: each output's and
/// state derivative's dependencies on the inputs and the continuous states are read from it.
///
/// # Panics
/// If the pattern's dependencies of an output on the controls are not the spec's
/// `feedthrough` (the documented direct feedthrough and the numbers disagree).
pub fn build(
    spec: &TableSpec,
    envelope: &[EnvelopeLimit],
    pattern: &Pattern,
) -> Vec<Variable<AircraftBinding>> {
    use AircraftBinding as B;
    let mut t = Table::default();
    let unit_of = |info: &VarInfo| Some(info.unit).filter(|u| *u != "1");
    let control_vr = t.next_vr();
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
        let row = Row::input(
            format!("input.{}", c.name),
            format!("{}{range}", c.description),
        );
        t.push(
            row.unit(unit_of(c))
                .start(Start::Real(spec.control_starts[i])),
            B::Control(i),
        );
    }
    let wind_vr = t.next_vr();
    for (i, (axis, what)) in [
        ("north", "towards north"),
        ("east", "towards east"),
        ("down", "downwards (a downdraft)"),
    ]
    .into_iter()
    .enumerate()
    {
        let description = format!(
            "steady wind, air-mass velocity {what}: moves the ground track, not the \
             air-relative states"
        );
        let row = Row::input(format!("input.wind_{axis}_fps"), description);
        t.push(row.unit(Some("ft/s")).start(Start::Real(0.0)), B::Wind(i));
    }
    for &(p, start) in &spec.params {
        t.push(param_row(p).start(start), B::Param(p));
    }
    let state_vr = t.next_vr();
    let (n, m) = (spec.states.len(), spec.controls.len());
    // The knowns `of` depends on, by value reference, ascending.
    let deps = |of: Of| -> Vec<u32> {
        let states = (0..n).filter(move |&j| pattern.depends(of, By::State(j)));
        let controls = (0..m).filter(move |&j| pattern.depends(of, By::Control(j)));
        let wind = (0..3).filter(move |&k| pattern.depends(of, By::Wind(k)));
        let mut vr: Vec<u32> = states
            .map(|j| state_vr + j as u32)
            .chain(controls.map(|j| control_vr + j as u32))
            .chain(wind.map(|k| wind_vr + k as u32))
            .collect();
        vr.sort_unstable();
        vr
    };
    let continuous =
        |name: String, description: String| Row::output(name, Variability::Continuous, description);
    for (i, s) in spec.states.iter().enumerate() {
        let row = continuous(format!("state.{}", s.name), s.description.into());
        t.push(
            row.unit(unit_of(s)).depends_on(deps(Of::State(i))),
            B::State(i),
        );
    }
    for (i, s) in spec.states.iter().enumerate() {
        if let Some(stem) = s.name.strip_suffix("_rad") {
            let description = format!("{} in degrees", s.description);
            let row = continuous(format!("deg.{stem}_deg"), description);
            t.push(
                row.unit(Some("deg")).depends_on(deps(Of::State(i))),
                B::StateDeg(i),
            );
        }
    }
    for (i, o) in spec.outputs.iter().enumerate() {
        let through: Vec<usize> = (0..m)
            .filter(|&j| pattern.depends(Of::Output(i), By::Control(j)))
            .collect();
        assert_eq!(
            through,
            spec.feedthrough_of(o.name),
            "the direct feedthrough of output `{}`: the Jacobian's (left) and the table's",
            o.name
        );
        let row = continuous(format!("output.{}", o.name), o.description.into());
        t.push(
            row.unit(unit_of(o)).depends_on(deps(Of::Output(i))),
            B::Output(i),
        );
    }
    for (i, c) in spec.controls.iter().enumerate() {
        let description = format!(
            "trimmed {} (the start value when trim_at_start is on; equals the input's start \
             value otherwise)",
            c.description
        );
        let row = Row::output(
            format!("trim.{}", c.name),
            Variability::Discrete,
            description,
        );
        t.push(row.unit(unit_of(c)), B::TrimControl(i));
    }
    for (i, c) in spec.controls.iter().enumerate() {
        let description = format!(
            "{} as the aircraft sees it: the actuator's position when aircraft.actuators \
             is on, else the input itself",
            c.description
        );
        let row = continuous(format!("surface.{}", c.name), description);
        t.push(
            row.unit(unit_of(c)).depends_on(vec![control_vr + i as u32]),
            B::Surface(i),
        );
    }
    // The continuous states' derivatives (Model Exchange), last so that the value
    // references above are those of the Co-Simulation-only FMUs before them.
    for (i, s) in spec.states.iter().enumerate() {
        let row = Row::derivative(
            format!("der(state.{})", s.name),
            state_vr + i as u32,
            format!("time derivative of the {}", s.description),
        );
        t.push(row.depends_on(deps(Of::StateDot(i))), B::StateDot(i));
    }
    t.0
}

/// The solver and recording parameters, the same for every aircraft (the simulation's
/// default settings).
fn solver_params() -> [(AircraftParam, Start); 5] {
    let d = SimConfig::default();
    let stop = d.envelope_policy == EnvelopePolicy::Stop;
    [
        (
            P::Integrator,
            Start::Integer(d.integrator.row().code as i32),
        ),
        (P::InternalStep, Start::Real(d.max_step_s)),
        (P::StopOnEnvelopeExit, Start::Boolean(stop)),
        (P::GroundAlt, Start::Real(DEFAULT_GROUND_ALT_FT)),
        (P::RecordingPath, Start::String("")),
    ]
}

/// The F-16's table spec.
pub fn f16_spec() -> TableSpec {
    use acsim::f16_model::{CONTROL_INFO, OUTPUT_INFO, STATE_INFO};
    let severity = Severity::TABLE[Severity::None as usize].code as i32;
    let own = [
        (P::Xcg, Start::Real(defaults::STABLE_XCG)),
        (P::Vt, Start::Real(600.0)),
        (P::Alt, Start::Real(defaults::TRIM_ALT_FT)),
        (P::Heading, Start::Real(0.0)),
        (P::Gamma, Start::Real(0.0)),
        (P::Alpha, Start::Real(0.0)),
        (P::Power, Start::Real(0.0)),
        (P::TrimAtStart, Start::Boolean(true)),
        (P::InertiaForm, Start::Integer(0)),
    ];
    let equipment = [
        (P::Actuators, Start::Boolean(false)),
        (P::TurbulenceSeverity, Start::Integer(severity)),
        (
            P::TurbulenceSeed,
            Start::Integer(defaults::TURBULENCE_SEED as i32),
        ),
    ];
    TableSpec {
        states: &STATE_INFO,
        controls: &CONTROL_INFO,
        outputs: &OUTPUT_INFO,
        control_starts: &[0.0; 4],
        params: [&own[..], &solver_params(), &equipment].concat(),
        feedthrough: F16_FEEDTHROUGH,
    }
}

/// The round-Earth F-16's table spec (`F16Round.fmu`).
pub fn f16_round_spec() -> TableSpec {
    use acsim::round_earth::{OUTPUT_INFO, STATE_INFO};
    let mut params = f16_spec().params;
    let at = params
        .iter()
        .position(|(p, _)| *p == AircraftParam::Alt)
        .expect("the F-16 has an initial altitude")
        + 1;
    params.insert(at, (AircraftParam::Lat, Start::Real(37.0)));
    params.insert(at + 1, (AircraftParam::Lon, Start::Real(-122.0)));
    TableSpec {
        states: &STATE_INFO,
        controls: &acsim::f16_model::CONTROL_INFO,
        outputs: &OUTPUT_INFO,
        control_starts: &[0.0; 4],
        params,
        feedthrough: F16_FEEDTHROUGH,
    }
}

/// The transport's table spec.
pub fn transport_spec() -> TableSpec {
    use acsim::transport::{CONTROL_INFO, OUTPUT_INFO, STATE_INFO};
    let own = [
        (P::Xcg, Start::Real(0.25)),
        (P::Configuration, Start::Integer(0)),
        (P::Vt, Start::Real(500.0)),
        (P::Alt, Start::Real(0.0)),
        (P::Gamma, Start::Real(0.0)),
        (P::Alpha, Start::Real(0.0)),
        (P::TrimAtStart, Start::Boolean(true)),
    ];
    TableSpec {
        states: &STATE_INFO,
        controls: &CONTROL_INFO,
        outputs: &OUTPUT_INFO,
        control_starts: &[0.0; 2],
        params: [&own[..], &solver_params()].concat(),
        // Thrust = f(VT)·throttle: direct feedthrough.
        feedthrough: &[("thrust_lbf", &["throttle"])],
    }
}
