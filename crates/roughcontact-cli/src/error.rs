//! What the binary reports and with which exit code.

use std::fmt;

use roughcontact::{ParamError, SolveError};

/// Exit code for invalid input (as clap uses for bad usage).
pub const EXIT_INPUT: u8 = 2;
/// Exit code for a solver that did not converge or a model that cannot carry the load.
pub const EXIT_SOLVE: u8 = 3;
/// Exit code for other failures (files, internal errors).
pub const EXIT_OTHER: u8 = 1;

/// An error shown to the user.
#[derive(Debug)]
pub enum CliError {
    /// Invalid input: exit code 2.
    Input(String),
    /// The solver did not produce an answer: exit code 3.
    Solve(String),
    /// Anything else (I/O): exit code 1.
    Other(String),
}

impl CliError {
    /// The process exit code.
    pub fn exit_code(&self) -> u8 {
        match self {
            CliError::Input(_) => EXIT_INPUT,
            CliError::Solve(_) => EXIT_SOLVE,
            CliError::Other(_) => EXIT_OTHER,
        }
    }
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CliError::Input(m) | CliError::Solve(m) | CliError::Other(m) => f.write_str(m),
        }
    }
}

impl From<ParamError> for CliError {
    fn from(e: ParamError) -> Self {
        CliError::Input(e.to_string())
    }
}

impl From<SolveError> for CliError {
    fn from(e: SolveError) -> Self {
        match e {
            SolveError::Param(p) => CliError::Input(p.to_string()),
            other => CliError::Solve(other.to_string()),
        }
    }
}

impl From<std::io::Error> for CliError {
    fn from(e: std::io::Error) -> Self {
        CliError::Other(e.to_string())
    }
}

impl From<serde_json::Error> for CliError {
    fn from(e: serde_json::Error) -> Self {
        CliError::Other(e.to_string())
    }
}
