//! What the binary reports and with which exit code. Library errors are typed; they are
//! phrased here for the command line (flags as `--vickers-c1`), with the flag or the case
//! file the offending value came from.

use std::fmt;

use roughcontact::case::{CaseSpec, Origin};
use roughcontact::params::{FrontEnd, Name};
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
    /// A parameter was rejected, with where its value came from: exit code 2.
    Param(ParamError, Option<Origin>),
    /// Other invalid input (a file's content, an option combination): exit code 2.
    Input(String),
    /// The solver did not produce an answer: exit code 3.
    Solve(String),
    /// Anything else (I/O): exit code 1.
    Other(String),
    /// Stdout was closed (a pipe): exit code 1 without a message.
    Quiet,
}

impl CliError {
    /// The process exit code.
    pub fn exit_code(&self) -> u8 {
        match self {
            CliError::Param(..) | CliError::Input(_) => EXIT_INPUT,
            CliError::Solve(_) => EXIT_SOLVE,
            CliError::Other(_) | CliError::Quiet => EXIT_OTHER,
        }
    }
}

/// A parameter error as the command line phrases it: the flag (or the case file) the
/// value came from, then the library's statement with flags in its text.
pub fn phrase(e: &ParamError, origin: Option<&Origin>) -> String {
    let source = |name: Name| match origin {
        Some(Origin::File(path)) => format!("{path}: "),
        _ => match name {
            Name::Key(_) => format!("{}: ", name.spelled(FrontEnd::Cli)),
            Name::Other(_) => String::new(),
        },
    };
    match e {
        ParamError::Invalid { param, .. } => {
            format!(
                "{}{}",
                source(*param),
                e.render_with(FrontEnd::Toml, FrontEnd::Cli)
            )
        }
        ParamError::Unreadable { .. } => match origin {
            Some(Origin::File(path)) => format!("{path}: {}", e.render(FrontEnd::Toml)),
            _ => e.render(FrontEnd::Cli),
        },
        ParamError::Missing { param, why } => format!(
            "{} is missing ({}): {}",
            param.spelled(FrontEnd::Toml),
            param.spelled(FrontEnd::Cli),
            why.render(FrontEnd::Cli)
        ),
        ParamError::Unknown { .. } => match origin {
            Some(Origin::File(path)) => format!("{path}: {}", e.render(FrontEnd::Toml)),
            _ => e.render(FrontEnd::Cli),
        },
        _ => e.render(FrontEnd::Cli),
    }
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CliError::Param(e, origin) => f.write_str(&phrase(e, origin.as_ref())),
            CliError::Input(m) | CliError::Solve(m) | CliError::Other(m) => f.write_str(m),
            CliError::Quiet => Ok(()),
        }
    }
}

impl From<ParamError> for CliError {
    fn from(e: ParamError) -> Self {
        CliError::Param(e, None)
    }
}

impl From<SolveError> for CliError {
    fn from(e: SolveError) -> Self {
        match e {
            SolveError::Param(p) => CliError::Param(p, None),
            other => CliError::Solve(other.render(FrontEnd::Cli)),
        }
    }
}

impl CliError {
    /// The same error with `context` before its message (e.g. the data file and row).
    pub fn within(self, context: &str) -> Self {
        match self {
            CliError::Param(p, origin) => {
                CliError::Input(format!("{context}: {}", phrase(&p, origin.as_ref())))
            }
            CliError::Input(m) => CliError::Input(format!("{context}: {m}")),
            CliError::Solve(m) => CliError::Solve(format!("{context}: {m}")),
            CliError::Other(m) => CliError::Other(format!("{context}: {m}")),
            CliError::Quiet => CliError::Quiet,
        }
    }
}

/// A data row the model could not evaluate: exit code 2 for a parameter, 3 for the solver.
impl From<roughcontact::study::validation::RowFailure> for CliError {
    fn from(e: roughcontact::study::validation::RowFailure) -> Self {
        CliError::from(e.error).within(&format!("case {}", e.case_id))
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

/// Attaches the origin of the offending value (from the case) to a library error.
pub trait AtCase<T> {
    /// The result with parameter errors located in `case`.
    fn at(self, case: &CaseSpec) -> Result<T, CliError>;
}

impl<T> AtCase<T> for Result<T, ParamError> {
    fn at(self, case: &CaseSpec) -> Result<T, CliError> {
        self.map_err(|e| {
            let origin = e.param().and_then(|n| case.origin(n)).cloned();
            CliError::Param(e, origin)
        })
    }
}

impl<T> AtCase<T> for Result<T, SolveError> {
    fn at(self, case: &CaseSpec) -> Result<T, CliError> {
        match self {
            Ok(v) => Ok(v),
            Err(SolveError::Param(p)) => Err(p).at(case),
            Err(e) => Err(e.into()),
        }
    }
}
