//! Exporters: one per output format. A command builds the library's result and hands it
//! to [`emit`], which writes it as JSON (serde, the result type's own field names) or as a
//! readable summary ([`Summary`], in [`tables`]); row streams go through [`csv`].

pub mod csv;
pub mod file;
pub mod tables;

use std::fmt::Write as _;
use std::io::Write as _;

use clap::{Args, ValueEnum};
use roughcontact::diagnostics::{Diagnostics, Level};
use roughcontact::params::FrontEnd;
use serde::Serialize;

use crate::error::CliError;

/// Output format of a command.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum, Default)]
pub enum Format {
    /// A readable summary with units.
    #[default]
    Table,
    /// One JSON object, SI units, snake_case keys.
    Json,
}

/// `--format` flag shared by every command.
#[derive(Debug, Clone, Args)]
pub struct FormatArgs {
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
}

/// A result that has a readable summary and diagnostics.
pub trait Summary: Serialize {
    /// The readable summary (ends with a newline).
    fn summary(&self) -> String;
    /// The summary's tables as data (the web page shows them without reading text back);
    /// none for a result the page does not show.
    fn tables(&self) -> Vec<Table> {
        Vec::new()
    }
    /// The notes and warnings to show on stderr with the summary.
    fn diagnostics(&self) -> Vec<&Diagnostics>;
}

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

/// Prints `value` as pretty JSON on stdout.
pub fn print_json<T: Serialize>(value: &T) -> Result<(), CliError> {
    let mut text = serde_json::to_string_pretty(value)?;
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
pub fn emit<R: Summary>(report: &R, format: Format) -> Result<(), CliError> {
    match format {
        Format::Json => print_json(report),
        Format::Table => {
            write_stdout(&report.summary())?;
            print_diagnostics(&report.diagnostics());
            Ok(())
        }
    }
}

fn scaled(value: f64, units: &[(&str, f64)]) -> String {
    if !value.is_finite() {
        return format!("{value}");
    }
    if value == 0.0 {
        return format!("0 {}", units[0].0);
    }
    let unit = units
        .iter()
        .find(|(_, f)| value.abs() >= *f * 0.999_999_5)
        .unwrap_or(&units[units.len() - 1]);
    format!("{} {}", significant(value / unit.1, 5), unit.0)
}

/// A number with `digits` significant digits, without trailing zeros.
pub fn significant(value: f64, digits: usize) -> String {
    if value == 0.0 || !value.is_finite() {
        return format!("{value}");
    }
    let magnitude = value.abs().log10().floor() as i32;
    if !(-4..=6).contains(&magnitude) {
        return format!("{:.*e}", digits.saturating_sub(1), value);
    }
    let decimals = (digits as i32 - 1 - magnitude).max(0) as usize;
    let s = format!("{value:.decimals$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// A length in m, mm, um or nm.
pub fn length(m: f64) -> String {
    scaled(m, &[("m", 1.0), ("mm", 1e-3), ("um", 1e-6), ("nm", 1e-9)])
}

/// A pressure in GPa, MPa, kPa or Pa.
pub fn pressure(pa: f64) -> String {
    scaled(pa, &[("GPa", 1e9), ("MPa", 1e6), ("kPa", 1e3), ("Pa", 1.0)])
}

/// A force in MN, kN, N or mN.
pub fn force(n: f64) -> String {
    scaled(n, &[("MN", 1e6), ("kN", 1e3), ("N", 1.0), ("mN", 1e-3)])
}

/// An area in m^2, mm^2 or um^2.
pub fn area(m2: f64) -> String {
    scaled(m2, &[("m^2", 1.0), ("mm^2", 1e-6), ("um^2", 1e-12)])
}

/// A two-column table with a title.
#[derive(Debug, Default)]
pub struct Table {
    title: String,
    rows: Vec<(String, String)>,
}

impl Table {
    /// A table titled `title`.
    pub fn new(title: impl Into<String>) -> Self {
        Self {
            title: title.into(),
            rows: Vec::new(),
        }
    }

    /// Adds a row.
    pub fn row(&mut self, label: impl Into<String>, value: impl Into<String>) -> &mut Self {
        self.rows.push((label.into(), value.into()));
        self
    }

    /// Adds a blank separator row.
    pub fn gap(&mut self) -> &mut Self {
        self.rows.push((String::new(), String::new()));
        self
    }

    /// The title (as given: a leading newline spaces it from the table before).
    pub fn title(&self) -> &str {
        &self.title
    }

    /// The rows, `(label, value with unit)`; a gap is an empty pair.
    pub fn rows(&self) -> &[(String, String)] {
        &self.rows
    }

    /// The table as text.
    pub fn render(&self) -> String {
        let width = self
            .rows
            .iter()
            .map(|(l, _)| l.chars().count())
            .max()
            .unwrap_or(0);
        let mut out = String::new();
        let _ = writeln!(out, "{}", self.title);
        for (label, value) in &self.rows {
            if label.is_empty() && value.is_empty() {
                out.push('\n');
            } else {
                let _ = writeln!(out, "  {label:<width$}  {value}");
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn engineering_units() {
        assert_eq!(length(0.202_980_9e-3), "202.98 um");
        assert_eq!(length(0.025), "25 mm");
        assert_eq!(pressure(579.43e6), "579.43 MPa");
        assert_eq!(pressure(112.1e9), "112.1 GPa");
        assert_eq!(force(50.0), "50 N");
        assert_eq!(significant(123.164_28, 5), "123.16");
        assert_eq!(significant(1.2e-7, 3), "1.20e-7");
    }
}
