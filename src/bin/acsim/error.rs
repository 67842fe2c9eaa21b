//! CLI errors: bad input (exit code 2, naming the argument) or a failed run (exit code 1).

use std::fmt;

/// An error that ends the program.
#[derive(Debug)]
pub enum CliError {
    /// Bad input: the argument it concerns and what is wrong.
    Usage {
        /// The argument, e.g. `--state`.
        arg: String,
        /// What is wrong.
        message: String,
    },
    /// The input was fine but the computation failed (e.g. numerical blow-up).
    Runtime(String),
}

impl CliError {
    /// A bad-input error for `arg`.
    pub fn usage(arg: &str, message: impl Into<String>) -> CliError {
        CliError::Usage {
            arg: arg.to_string(),
            message: message.into(),
        }
    }

    /// The process exit code.
    pub fn exit_code(&self) -> i32 {
        match self {
            CliError::Usage { .. } => 2,
            CliError::Runtime(_) => 1,
        }
    }
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CliError::Usage { arg, message } => write!(f, "{arg}: {message}"),
            CliError::Runtime(m) => write!(f, "{m}"),
        }
    }
}
