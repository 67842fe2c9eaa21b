//! The variable table of an FMU, whatever the model: each row's name, value reference,
//! causality, variability, type, unit, start, min/max, description, direct dependencies and
//! what it is bound to in the model (`B`, each model's own binding type).
//! `modelDescription.xml` is generated from it ([`crate::model_description`]) and
//! `fmi2Get*`/`fmi2Set*` dispatch on it. Value references are the row index (one numbering
//! across all types). The tables themselves are the models' (`crate::models`).

/// FMI causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// Set before initialization, fixed afterwards.
    Parameter,
    /// Set by the master at any communication point.
    Input,
    /// Computed by the FMU.
    Output,
    /// Computed by the FMU and not an output (the state derivatives `der(…)`).
    Local,
}

impl Causality {
    /// The XML attribute value (`parameter`, `input`, `output`).
    pub fn name(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
        }
    }

    /// Whether the FMU computes the value (an output or a local), so that the importer
    /// cannot set it and no value is stored for it.
    pub fn computed(self) -> bool {
        matches!(self, Causality::Output | Causality::Local)
    }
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

impl Variability {
    /// The XML attribute value (`fixed`, `discrete`, `continuous`).
    pub fn name(self) -> &'static str {
        match self {
            Variability::Fixed => "fixed",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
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

impl VarType {
    /// The name of the type (`Real`, …), as in the XML element and in error messages.
    pub fn name(self) -> &'static str {
        match self {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
        }
    }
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

/// One row of a table, bound to `B` in the model.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable<B> {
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
    /// Unit name (Real only; a key of [`crate::units::UNITS`]).
    pub unit: Option<&'static str>,
    /// Start value.
    pub start: Start,
    /// Lower limit.
    pub min: Option<f64>,
    /// Upper limit.
    pub max: Option<f64>,
    /// The value must be strictly positive (a zero step or sample time is meaningless);
    /// not part of the XML, checked by `fmi2Set*`.
    pub positive: bool,
    /// Description.
    pub description: String,
    /// What it is bound to.
    pub binding: B,
    /// The knowns an output or a state derivative depends on (the inputs and, for Model
    /// Exchange, the continuous states), by value reference: `ModelStructure`'s
    /// `dependencies`.
    pub depends_on: Vec<u32>,
    /// For a state derivative `der(x)`: the value reference of the state `x` (the XML's
    /// `derivative` attribute).
    pub derivative_of: Option<u32>,
}

impl<B> Variable<B> {
    /// The `initial` attribute: exact for parameters, calculated for outputs, none for
    /// inputs.
    pub fn initial(&self) -> Option<&'static str> {
        match self.causality {
            Causality::Parameter => Some("exact"),
            Causality::Output | Causality::Local => Some("calculated"),
            Causality::Input => None,
        }
    }
}

/// What a row declares besides its binding and value reference: the builder's input.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    name: String,
    causality: Causality,
    variability: Variability,
    ty: VarType,
    unit: Option<&'static str>,
    start: Start,
    min: Option<f64>,
    max: Option<f64>,
    positive: bool,
    description: String,
    depends_on: Vec<u32>,
    derivative_of: Option<u32>,
}

impl Row {
    /// A row with no unit, start, limits or dependencies.
    pub fn new(
        name: impl Into<String>,
        causality: Causality,
        variability: Variability,
        ty: VarType,
        description: impl Into<String>,
    ) -> Row {
        Row {
            name: name.into(),
            causality,
            variability,
            ty,
            unit: None,
            start: Start::None,
            min: None,
            max: None,
            positive: false,
            description: description.into(),
            depends_on: Vec::new(),
            derivative_of: None,
        }
    }
    /// A continuous Real input.
    pub fn input(name: impl Into<String>, description: impl Into<String>) -> Row {
        Row::new(
            name,
            Causality::Input,
            Variability::Continuous,
            VarType::Real,
            description,
        )
    }
    /// A Real output.
    pub fn output(
        name: impl Into<String>,
        variability: Variability,
        description: impl Into<String>,
    ) -> Row {
        Row::new(
            name,
            Causality::Output,
            variability,
            VarType::Real,
            description,
        )
    }
    /// A fixed parameter of type `ty`.
    pub fn parameter(name: impl Into<String>, ty: VarType, description: impl Into<String>) -> Row {
        Row::new(
            name,
            Causality::Parameter,
            Variability::Fixed,
            ty,
            description,
        )
    }
    /// With unit `unit` (`None`: a ratio).
    pub fn unit(self, unit: Option<&'static str>) -> Row {
        Row { unit, ..self }
    }
    /// With start value `start`.
    pub fn start(self, start: Start) -> Row {
        Row { start, ..self }
    }
    /// With limits `min`, `max`.
    pub fn range(self, min: Option<f64>, max: Option<f64>) -> Row {
        Row { min, max, ..self }
    }
    /// Strictly positive.
    pub fn positive(self) -> Row {
        Row {
            positive: true,
            ..self
        }
    }
    /// Depending on the knowns with value references `depends_on`.
    pub fn depends_on(self, depends_on: Vec<u32>) -> Row {
        Row { depends_on, ..self }
    }
    /// A continuous state derivative `der(x)`: a calculated local Real, the time
    /// derivative of the state with value reference `state_vr`.
    pub fn derivative(
        name: impl Into<String>,
        state_vr: u32,
        description: impl Into<String>,
    ) -> Row {
        Row {
            derivative_of: Some(state_vr),
            ..Row::new(
                name,
                Causality::Local,
                Variability::Continuous,
                VarType::Real,
                description,
            )
        }
    }
}

/// `impl From<$param> for $binding`: a model's parameter is bound as `$binding::Param`, so
/// the parameter names its variable wherever a binding is asked for (`Params`).
macro_rules! bound_params {
    ($param:ident => $binding:ident) => {
        impl From<$param> for $binding {
            fn from(p: $param) -> $binding {
                $binding::Param(p)
            }
        }
    };
}
pub(crate) use bound_params;

/// A variable table under construction: value references are the row index.
#[derive(Debug)]
pub struct Table<B>(pub Vec<Variable<B>>);

impl<B> Default for Table<B> {
    fn default() -> Self {
        Table(Vec::new())
    }
}

impl<B> Table<B> {
    /// The value reference the next row will get.
    pub fn next_vr(&self) -> u32 {
        self.0.len() as u32
    }

    /// Append `row`, bound to `binding`.
    pub fn push(&mut self, row: Row, binding: B) {
        let vr = self.0.len() as u32;
        self.0.push(Variable {
            name: row.name,
            vr,
            causality: row.causality,
            variability: row.variability,
            ty: row.ty,
            unit: row.unit,
            start: row.start,
            min: row.min,
            max: row.max,
            positive: row.positive,
            description: row.description,
            binding,
            depends_on: row.depends_on,
            derivative_of: row.derivative_of,
        });
    }
}
