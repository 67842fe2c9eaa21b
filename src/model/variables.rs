//! Variable tables: the name, unit and meaning of every state, control and output, declared
//! once per model ([`VarInfo`]), and which vector a variable lives in ([`VarKind`]).

/// Name, unit and meaning of one state, control or output variable.
///
/// Each aircraft declares its variables once, in a table of these; CSV headers, JSON keys,
/// linear-model labels and (later) FMU variables and plot paths are derived from it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct VarInfo {
    /// Name with unit suffix, e.g. `alpha_rad`.
    pub name: &'static str,
    /// Unit symbol as written in documents, e.g. `rad`, `ft/s`, `1` for dimensionless.
    pub unit: &'static str,
    /// One-line description.
    pub description: &'static str,
}

/// A [`VarInfo`] in a `const` table.
pub(crate) const fn var(
    name: &'static str,
    unit: &'static str,
    description: &'static str,
) -> VarInfo {
    VarInfo {
        name,
        unit,
        description,
    }
}

/// Which vector a variable lives in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarKind {
    /// A state variable, by index.
    State(usize),
    /// A control input, by index.
    Control(usize),
    /// A model output, by index (e.g. α on the round Earth, whose state is u, v, w).
    Output(usize),
}
