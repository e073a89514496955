//! `roughcontact export`: a flat-flat joint's conductance against the contact pressure, as
//! a table a finite-element code reads (CalculiX/Abaqus `*GAP CONDUCTANCE`, or CSV).

use std::path::PathBuf;

use clap::{Args, ValueEnum};
use roughcontact::report;
use roughcontact::units::{self, Quantity};

use crate::case_input::ThermalCase;
use crate::error::{AtCase, CliError};
use crate::output::{self, FormatArgs};

/// The forms of a table for an FE code.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum FeFormat {
    /// CalculiX and Abaqus: a `*GAP CONDUCTANCE` card (conductance, pressure[, temperature]).
    Calculix,
    /// CSV with the units in the header.
    Csv,
}

/// Arguments of `roughcontact export`.
#[derive(Debug, Args)]
pub struct ExportArgs {
    #[command(flatten)]
    case: ThermalCase,
    /// The table's contact pressures, FROM:TO (e.g. 0.1MPa:100MPa); the rows between are
    /// chosen by the tolerance.
    #[arg(long, value_name = "FROM:TO", allow_hyphen_values = true)]
    pressure_range: String,
    /// Linear interpolation between rows within this of the model (e.g. 0.5% or 0.005).
    #[arg(long, value_name = "FRACTION", default_value = "0.5%")]
    table_tolerance: String,
    /// Write the table in an FE code's form instead of the result (json or table).
    #[arg(long, value_enum)]
    fe: Option<FeFormat>,
    /// With --fe: write the table here instead of stdout.
    #[arg(long, short, value_name = "FILE")]
    output: Option<PathBuf>,
    /// Replace an existing --output file.
    #[arg(long)]
    overwrite: bool,
    #[command(flatten)]
    format: FormatArgs,
}

/// A fraction written as `0.5%` or `0.005`.
fn fraction(flag: &str, text: &str) -> Result<f64, CliError> {
    units::parse_fraction(text)
        .ok()
        .filter(|v| v.is_finite())
        .ok_or_else(|| {
            CliError::Input(format!(
                "{flag}: {text:?} is not a fraction (0.5% or 0.005)"
            ))
        })
}

/// The pressures of `FROM:TO`.
fn pressure_range(text: &str) -> Result<(f64, f64), CliError> {
    let flag = "--pressure-range";
    let Some((a, b)) = text.split_once(':') else {
        return Err(CliError::Input(format!(
            "{flag}: {text:?} is not a range FROM:TO (e.g. 0.1MPa:100MPa)"
        )));
    };
    let value = |t: &str| {
        units::parse(t.trim(), Quantity::Pressure)
            .map_err(|e| CliError::Input(format!("{flag}: {t:?}: {e}")))
    };
    Ok((value(a)?, value(b)?))
}

/// Runs the command.
pub fn run(args: &ExportArgs) -> Result<(), CliError> {
    if args.output.is_some() && args.fe.is_none() {
        return Err(CliError::Input(
            "--output: writes an FE code's table: give its form (--fe calculix or --fe csv)".into(),
        ));
    }
    output::file::refuse_existing(args.output.as_deref(), args.overwrite)?;
    let (from, to) = pressure_range(&args.pressure_range)?;
    let tolerance = fraction("--table-tolerance", &args.table_tolerance)?;
    let case = args.case.spec()?;
    let table = report::conductance_table(&case, from, to, tolerance).at(&case)?;
    let Some(fe) = args.fe else {
        return output::emit(&table, args.format.format);
    };
    let text = match fe {
        FeFormat::Calculix => report::calculix(&table),
        FeFormat::Csv => report::csv(&table),
    };
    match &args.output {
        Some(path) => output::file::write_whole(path, text.as_bytes()),
        None => output::write_stdout(&text),
    }
}
