//! Exporters: one per output format. A command builds the library's result and hands it
//! to [`emit`], which writes it as JSON (serde, the result type's own field names) or as its
//! readable summary (the library's [`Summarise`], rendered); row streams go through [`csv`].

pub mod csv;
pub mod file;

use std::io::Write as _;

use clap::{Args, ValueEnum};
use roughcontact::diagnostics::{Diagnostics, Level};
use roughcontact::params::FrontEnd;
use roughcontact::schema::Versioned;
use schemars::JsonSchema;
use serde::Serialize;

use crate::error::CliError;

/// Output format of a command.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum, Default)]
pub enum Format {
    /// A readable summary with units.
    #[default]
    Table,
    /// One JSON object, SI units, snake_case keys, its schema_version first.
    Json,
}

/// `--format` flag shared by every command.
#[derive(Debug, Clone, Args)]
pub struct FormatArgs {
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
}

pub use roughcontact::summary::{significant, Summarise, Summary};

/// Writes `text` to stdout; a closed pipe ends the program quietly, other write errors
/// are reported.
pub fn write_stdout(text: &str) -> Result<(), CliError> {
    let mut out = std::io::stdout().lock();
    out.write_all(text.as_bytes())
        .and_then(|_| out.flush())
        .map_err(stdout_error)
}

/// The error for a failed write to stdout.
pub fn stdout_error(e: std::io::Error) -> CliError {
    if e.kind() == std::io::ErrorKind::BrokenPipe {
        CliError::Quiet
    } else {
        CliError::Other(format!("cannot write to stdout: {e}"))
    }
}

/// Writes one line on stderr. A stderr that cannot be written (closed, a full disk) loses
/// the line but never stops the run (`eprintln!` would panic).
pub fn stderr_line(line: &str) {
    use std::io::Write as _;
    let mut err = std::io::stderr().lock();
    let _ = writeln!(err, "{line}");
}

/// Prints `value` as pretty JSON on stdout, its schema version first
/// ([`roughcontact::schema`]).
pub fn print_json<T: Serialize>(value: &T) -> Result<(), CliError> {
    let mut text = serde_json::to_string_pretty(&Versioned::new(value))?;
    text.push('\n');
    write_stdout(&text)
}

/// Prints notes and warnings on stderr (`note: ...`, `warning: ...`), each line once.
pub fn print_diagnostics(diagnostics: &[&Diagnostics]) {
    let mut printed = std::collections::HashSet::new();
    for d in diagnostics {
        for (level, message) in d.rendered(FrontEnd::Cli) {
            let tag = match level {
                Level::Note => "note",
                Level::Warning => "warning",
            };
            let line = format!("{tag}: {message}");
            if printed.insert(line.clone()) {
                stderr_line(&line);
            }
        }
    }
}

/// Writes a result in `format`: JSON, or the summary with its diagnostics on stderr.
pub fn emit<R: Summarise + Serialize + JsonSchema>(
    report: &R,
    format: Format,
) -> Result<(), CliError> {
    match format {
        Format::Json => print_json(report),
        Format::Table => {
            write_stdout(&report.summary().render(FrontEnd::Cli))?;
            print_diagnostics(&report.diagnostics());
            Ok(())
        }
    }
}
