//! One name/code table per choice the faces offer (integrator, turbulence severity, equations
//! of motion): each row a name (CLI, Python), an integer code (FMU parameters), the value and
//! a one-line description. Parsing, printing and the faces' help texts all read the table, so
//! a choice is declared once.

use thiserror::Error;

/// One row of a choice table.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Named<T: 'static> {
    /// The name the CLI and Python accept and print (`rk4`, `moderate`, `round_earth`).
    pub name: &'static str,
    /// The integer code of an FMU parameter.
    pub code: i64,
    /// The value.
    pub value: T,
    /// One-line description (help text).
    pub description: &'static str,
}

/// A name or code that is not in its table.
#[derive(Debug, Error, Clone, PartialEq, Eq)]
#[error("unknown {kind} `{given}` (expected {expected})")]
pub struct UnknownName {
    /// What was being chosen (`integrator`, `severity`, `equations of motion`).
    pub kind: &'static str,
    /// What was given.
    pub given: String,
    /// The names of the table, as a list (`euler, rk2, rk4 or rk45`).
    pub expected: String,
}

/// `a, b, c or d` from the names of `table`.
pub fn name_list<T>(table: &[Named<T>]) -> String {
    let names: Vec<&str> = table.iter().map(|r| r.name).collect();
    match names.split_last() {
        None => String::new(),
        Some((last, [])) => (*last).to_string(),
        Some((last, rest)) => format!("{} or {last}", rest.join(", ")),
    }
}

/// The row of `table` named exactly `name`.
pub fn by_name<T>(
    table: &'static [Named<T>],
    kind: &'static str,
    name: &str,
) -> Result<&'static Named<T>, UnknownName> {
    find(table, kind, |r| r.name == name, || name.to_string())
}

/// The row of `table` with `code`.
pub fn by_code<T>(
    table: &'static [Named<T>],
    kind: &'static str,
    code: i64,
) -> Result<&'static Named<T>, UnknownName> {
    find(table, kind, |r| r.code == code, || code.to_string())
}

/// The first row of `table` that `is` accepts, or the error naming what was `given`.
fn find<T>(
    table: &'static [Named<T>],
    kind: &'static str,
    is: impl Fn(&Named<T>) -> bool,
    given: impl FnOnce() -> String,
) -> Result<&'static Named<T>, UnknownName> {
    table.iter().find(|r| is(r)).ok_or_else(|| UnknownName {
        kind,
        given: given(),
        expected: name_list(table),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const T: [Named<u8>; 3] = [
        Named {
            name: "a",
            code: 0,
            value: 10,
            description: "",
        },
        Named {
            name: "b",
            code: 1,
            value: 11,
            description: "",
        },
        Named {
            name: "c",
            code: 5,
            value: 12,
            description: "",
        },
    ];

    #[test]
    fn lookups_and_the_error_list_the_table() {
        assert_eq!(by_name(&T, "letter", "b").unwrap().value, 11);
        assert_eq!(by_code(&T, "letter", 5).unwrap().value, 12);
        let e = by_name(&T, "letter", "z").unwrap_err();
        assert_eq!(e.to_string(), "unknown letter `z` (expected a, b or c)");
        assert_eq!(name_list(&T[..1]), "a");
    }
}
