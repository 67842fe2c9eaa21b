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
}

impl Causality {
    /// The XML attribute value (`parameter`, `input`, `output`).
    pub fn name(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
        }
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
    /// The inputs an output depends on directly (feedthrough), as indices among the
    /// model's input variables in table order.
    pub depends_on: Vec<usize>,
}

impl<B> Variable<B> {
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
    depends_on: Vec<usize>,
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
    /// Depending directly on the inputs `depends_on` (indices among the inputs).
    pub fn depends_on(self, depends_on: Vec<usize>) -> Row {
        Row { depends_on, ..self }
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
        });
    }
}
