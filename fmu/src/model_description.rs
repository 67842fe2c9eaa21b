//! The models this library serves (F-16 and transport), each with its variable table, and
//! `modelDescription.xml` generated from it. The GUID is an FNV-1a 128-bit hash of the
//! description rendered with an empty GUID, so any change to the table changes it.

use std::fmt::Write as _;
use std::sync::OnceLock;

use acsim::{Aircraft, Transport, VarInfo, F16};

use crate::variables::{self, Causality, Start, TableSpec, VarType, Variability, Variable, UNITS};

/// Log categories declared in the model description (name, description).
pub const LOG_CATEGORIES: [(&str, &str); 6] = [
    ("logEvents", "flight events: trim result, envelope exits and re-entries, ground contact"),
    ("logStatusWarning", "calls that return fmi2Warning"),
    ("logStatusDiscard", "calls that return fmi2Discard (end of flight)"),
    ("logStatusError", "calls that return fmi2Error (wrong call order, bad value reference, bad value, failed step)"),
    ("logStatusFatal", "calls that return fmi2Fatal (an internal error was caught)"),
    ("logAll", "all of the above"),
];

/// Default experiment: stop time and communication step, s.
pub const DEFAULT_STOP_TIME_S: f64 = 10.0;
/// Default communication step, s.
pub const DEFAULT_STEP_SIZE_S: f64 = 0.01;

/// Which aircraft a model flies.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// The nonlinear F-16.
    F16,
    /// The longitudinal transport aircraft.
    Transport,
    /// The F-16 autopilot (a discrete controller, no aircraft).
    Autopilot,
    /// The nonlinear F-16 over the round, rotating WGS-84 Earth.
    F16Round,
}

/// One FMU model: identity, variable table and generated description.
#[derive(Debug)]
pub struct Model {
    /// Which aircraft.
    pub kind: Kind,
    /// `modelName` and `modelIdentifier` (the library file's stem).
    pub identifier: &'static str,
    /// Description.
    pub description: &'static str,
    /// The variable table.
    pub variables: Vec<Variable>,
    /// The core's state variables.
    pub states: &'static [VarInfo],
    /// The core's controls.
    pub controls: &'static [VarInfo],
    /// `DefaultExperiment` step size, s.
    pub step_size_s: f64,
    /// GUID derived from the content.
    pub guid: String,
    /// The complete `modelDescription.xml`.
    pub xml: String,
}

impl Model {
    fn new(
        kind: Kind,
        identifier: &'static str,
        description: &'static str,
        spec: &TableSpec,
        envelope: &[acsim::EnvelopeLimit],
    ) -> Model {
        Model::from_table(
            kind,
            identifier,
            description,
            variables::build(spec, envelope),
            (spec.states, spec.controls),
            DEFAULT_STEP_SIZE_S,
        )
    }

    /// A model from its variable table; `names` are the core's states and controls (the
    /// names saved events may refer to).
    pub fn from_table(
        kind: Kind,
        identifier: &'static str,
        description: &'static str,
        variables: Vec<Variable>,
        names: (&'static [VarInfo], &'static [VarInfo]),
        step_size_s: f64,
    ) -> Model {
        let mut m = Model {
            kind,
            identifier,
            description,
            variables,
            states: names.0,
            controls: names.1,
            step_size_s,
            guid: String::new(),
            xml: String::new(),
        };
        let unhashed = render(&m);
        m.guid = guid_of(&unhashed);
        m.xml = render(&m);
        m
    }

    /// The static name of the state or control called `name` (for decoding saved events).
    pub fn var_name(&self, name: &str) -> Option<&'static str> {
        self.states
            .iter()
            .chain(self.controls)
            .map(|v| v.name)
            .find(|n| *n == name)
    }

    /// The variable with value reference `vr`.
    pub fn variable(&self, vr: u32) -> Option<&Variable> {
        self.variables.get(vr as usize)
    }
}

/// The F-16 model. (A lazily computed constant: immutable once built, shared by all
/// instances; there is no mutable global state.)
pub fn f16() -> &'static Model {
    static M: OnceLock<Model> = OnceLock::new();
    M.get_or_init(|| {
        Model::new(
            Kind::F16,
            "F16",
            "Stevens & Lewis nonlinear F-16 (NASA TP-1538 aerodynamics), flat Earth, 6-DOF + engine lag; \
             units of the book (ft, lbf, slug, rad; surfaces in deg) declared with SI factors",
            &variables::f16_spec(),
            F16::new().envelope(),
        )
    })
}

/// The transport model.
pub fn transport() -> &'static Model {
    static M: OnceLock<Model> = OnceLock::new();
    M.get_or_init(|| {
        Model::new(
            Kind::Transport,
            "Transport",
            "Stevens & Lewis generic transport aircraft, longitudinal 3-DOF with analytic aerodynamics; \
             units of the book (ft, lbf, rad; elevator in deg) declared with SI factors",
            &variables::transport_spec(),
            Transport::new().envelope(),
        )
    })
}

/// The F-16 over the round, rotating Earth.
pub fn f16_round() -> &'static Model {
    static M: OnceLock<Model> = OnceLock::new();
    M.get_or_init(|| {
        Model::new(
            Kind::F16Round,
            "F16Round",
            "Stevens & Lewis nonlinear F-16 over the round, rotating WGS-84 Earth (J2 gravity; ECI position, \
             body velocity relative to the Earth, attitude quaternion); same aerodynamics and engine as F16; \
             outputs geodetic latitude, longitude, height, NED velocity and Euler angles",
            &variables::f16_round_spec(),
            acsim::round_earth::RoundEarth::new(F16::new()).envelope(),
        )
    })
}

/// The F-16 autopilot model.
pub fn autopilot() -> &'static Model {
    static M: OnceLock<Model> = OnceLock::new();
    M.get_or_init(|| {
        Model::from_table(
            Kind::Autopilot,
            "Autopilot",
            "Stevens & Lewis-style F-16 autopilot (acsim::autopilot): pitch-rate CAS with altitude hold, \
             heading/bank hold with yaw damper, auto-throttle; discrete, sampled every sample_time_s in \
             fmi2DoStep, its throttle and surface commands output one sample later",
            variables::autopilot_table(),
            (&[], &[]),
            0.02,
        )
    })
}

/// All models, for GUID lookup in `fmi2Instantiate`.
pub fn all() -> [&'static Model; 4] {
    [f16(), transport(), autopilot(), f16_round()]
}

/// FNV-1a, 128 bit, formatted as a registry-style GUID.
pub fn guid_of(text: &str) -> String {
    let mut h: u128 = 0x6c62272e07bb014262b821756295c58d;
    for b in text.bytes() {
        h ^= b as u128;
        h = h.wrapping_mul(0x0000000001000000000000000000013B);
    }
    let x = format!("{h:032x}");
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &x[..8],
        &x[8..12],
        &x[12..16],
        &x[16..20],
        &x[20..]
    )
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

fn num(x: f64) -> String {
    // Rust's shortest round-trip form is a valid xs:double.
    format!("{x}")
}

fn render(m: &Model) -> String {
    let mut s = String::new();
    let w = &mut s;
    let _ = writeln!(w, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(w, "<!-- Generated by acsim-fmu from its variable table (fmu/src/variables.rs); do not edit. -->");
    let _ = writeln!(
        w,
        r#"<fmiModelDescription fmiVersion="2.0" modelName="{}" guid="{}" description="{}" generationTool="acsim-fmu {}" variableNamingConvention="structured" numberOfEventIndicators="0">"#,
        m.identifier,
        m.guid,
        esc(m.description),
        env!("CARGO_PKG_VERSION")
    );
    let _ = writeln!(
        w,
        r#"  <CoSimulation modelIdentifier="{}" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>"#,
        m.identifier
    );
    let used: Vec<&str> = m.variables.iter().filter_map(|v| v.unit).collect();
    let _ = writeln!(w, "  <UnitDefinitions>");
    for u in UNITS.iter().filter(|u| used.contains(&u.name)) {
        let _ = write!(w, r#"    <Unit name="{}"><BaseUnit"#, esc(u.name));
        for (name, e) in ["kg", "m", "s", "rad"].iter().zip(u.exponents) {
            if e != 0 {
                let _ = write!(w, r#" {name}="{e}""#);
            }
        }
        if u.factor != 1.0 {
            let _ = write!(w, r#" factor="{}""#, num(u.factor));
        }
        let _ = write!(w, "/>");
        if let Some((d, f)) = u.display {
            let _ = write!(w, r#"<DisplayUnit name="{}" factor="{}"/>"#, esc(d), num(f));
        }
        let _ = writeln!(w, "</Unit>");
    }
    let _ = writeln!(w, "  </UnitDefinitions>");
    let _ = writeln!(w, "  <LogCategories>");
    for (name, d) in LOG_CATEGORIES {
        let _ = writeln!(
            w,
            r#"    <Category name="{name}" description="{}"/>"#,
            esc(d)
        );
    }
    let _ = writeln!(w, "  </LogCategories>");
    let _ = writeln!(
        w,
        r#"  <DefaultExperiment startTime="0" stopTime="{}" stepSize="{}"/>"#,
        num(DEFAULT_STOP_TIME_S),
        num(m.step_size_s)
    );
    let _ = writeln!(w, "  <ModelVariables>");
    for (i, v) in m.variables.iter().enumerate() {
        let causality = match v.causality {
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
        };
        let variability = match v.variability {
            Variability::Fixed => "fixed",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        };
        let _ = write!(
            w,
            r#"    <!-- {} --><ScalarVariable name="{}" valueReference="{}" causality="{causality}" variability="{variability}""#,
            i + 1,
            esc(&v.name),
            v.vr
        );
        if let Some(init) = v.initial() {
            let _ = write!(w, r#" initial="{init}""#);
        }
        let _ = write!(w, r#" description="{}">"#, esc(&v.description));
        let tag = match v.ty {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
        };
        let _ = write!(w, "<{tag}");
        if let Some(u) = v.unit {
            let _ = write!(w, r#" unit="{}""#, esc(u));
            if let Some((d, _)) = variables::unit(u).and_then(|u| u.display) {
                let _ = write!(w, r#" displayUnit="{}""#, esc(d));
            }
        }
        let fmt_lim = |x: f64| match v.ty {
            VarType::Integer => format!("{}", x as i64),
            _ => num(x),
        };
        if let Some(x) = v.min {
            let _ = write!(w, r#" min="{}""#, fmt_lim(x));
        }
        if let Some(x) = v.max {
            let _ = write!(w, r#" max="{}""#, fmt_lim(x));
        }
        match v.start {
            Start::None => {}
            Start::Real(x) => {
                let _ = write!(w, r#" start="{}""#, num(x));
            }
            Start::Integer(x) => {
                let _ = write!(w, r#" start="{x}""#);
            }
            Start::Boolean(x) => {
                let _ = write!(w, r#" start="{x}""#);
            }
            Start::String(x) => {
                let _ = write!(w, r#" start="{}""#, esc(x));
            }
        }
        let _ = writeln!(w, "/></ScalarVariable>");
    }
    let _ = writeln!(w, "  </ModelVariables>");
    let _ = writeln!(w, "  <ModelStructure>");
    let _ = writeln!(w, "    <Outputs>");
    let input_index = |c: usize| {
        m.variables
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality == Causality::Input)
            .nth(c)
            .map(|(i, _)| i + 1)
            .expect("dependencies name inputs")
    };
    for (i, v) in m.variables.iter().enumerate() {
        if v.causality == Causality::Output {
            let deps: Vec<String> = v
                .depends_on
                .iter()
                .map(|c| input_index(*c).to_string())
                .collect();
            let kinds: Vec<&str> = v.depends_on.iter().map(|_| "dependent").collect();
            let _ = writeln!(
                w,
                r#"      <Unknown index="{}" dependencies="{}" dependenciesKind="{}"/>"#,
                i + 1,
                deps.join(" "),
                kinds.join(" ")
            );
        }
    }
    let _ = writeln!(w, "    </Outputs>");
    let _ = writeln!(w, "    <InitialUnknowns>");
    for (i, v) in m.variables.iter().enumerate() {
        if v.causality == Causality::Output {
            let _ = writeln!(w, r#"      <Unknown index="{}"/>"#, i + 1);
        }
    }
    let _ = writeln!(w, "    </InitialUnknowns>");
    let _ = writeln!(w, "  </ModelStructure>");
    let _ = writeln!(w, "</fmiModelDescription>");
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn guid_is_derived_from_content_and_value_references_are_unique() {
        for m in all() {
            assert!(m.xml.contains(&format!(r#"guid="{}""#, m.guid)));
            assert_eq!(m.guid.len(), 38);
            let mut names: Vec<&str> = m.variables.iter().map(|v| v.name.as_str()).collect();
            names.sort();
            names.dedup();
            assert_eq!(
                names.len(),
                m.variables.len(),
                "{}: duplicate names",
                m.identifier
            );
            for (i, v) in m.variables.iter().enumerate() {
                assert_eq!(v.vr as usize, i);
                if let Some(u) = v.unit {
                    assert!(
                        variables::unit(u).is_some(),
                        "{}: unit {u} undeclared",
                        v.name
                    );
                }
            }
        }
        assert_ne!(f16().guid, transport().guid);
        assert_ne!(f16().guid, autopilot().guid);
    }
}
