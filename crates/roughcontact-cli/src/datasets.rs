//! The measured data sets read and evaluated (with a progress bar), for `validate` and the
//! figures that plot them.

use std::path::Path;

use roughcontact::micro::AsperityModel;
use roughcontact::study::held_out::{self, CalibrationValidation, HeldOutOptions};
use roughcontact::study::validation::{
    self, ConformingValidation, GasValidation, ThermalValidation,
};
use roughcontact::Solver;

use crate::case_input::read_text;
use crate::error::CliError;

/// Largest data file read, bytes.
pub use roughcontact::limits::MAX_DATA_FILE;

/// A progress bar on stderr when it is a terminal (a long file takes minutes).
fn progress(rows: usize) -> Option<indicatif::ProgressBar> {
    use std::io::IsTerminal;
    std::io::stderr().is_terminal().then(|| {
        let bar = indicatif::ProgressBar::new(rows as u64);
        bar.set_style(
            indicatif::ProgressStyle::with_template(
                "{bar:40} {pos}/{len} rows, {elapsed} elapsed, eta {eta}",
            )
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        bar
    })
}

/// Evaluates `rows` with `validate`, with a progress bar; errors name the file and row.
fn evaluate<R, T>(
    path: &Path,
    rows: Result<Vec<R>, roughcontact::case::data::DataError>,
    validate: impl FnOnce(&[R], &(dyn Fn() + Sync)) -> Result<T, validation::RowFailure>,
) -> Result<T, CliError> {
    let file = path.display().to_string();
    let rows = rows.map_err(|e| CliError::Input(format!("{file}: {e}")))?;
    let bar = progress(rows.len());
    let tick = || {
        if let Some(b) = &bar {
            b.inc(1);
        }
    };
    let out = validate(&rows, &tick);
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    out.map_err(|e| CliError::from(e).within(&file))
}

/// Reads and evaluates a thermal data file.
pub fn thermal_validation(
    path: &Path,
    solver: &Solver,
    law: AsperityModel,
) -> Result<ThermalValidation, CliError> {
    let text = read_text(path, MAX_DATA_FILE, "data file")?;
    evaluate(
        path,
        roughcontact::case::data::read_thermal_data(&text),
        |rows, tick| {
            validation::validate_thermal(rows, &path.display().to_string(), solver, law, tick)
        },
    )
}

/// Reads and evaluates a conforming data file.
pub fn conforming_validation(
    path: &Path,
    solver: &Solver,
    law: AsperityModel,
) -> Result<ConformingValidation, CliError> {
    let text = read_text(path, MAX_DATA_FILE, "data file")?;
    evaluate(
        path,
        roughcontact::case::data::read_conforming_data(&text),
        |rows, tick| {
            validation::validate_conforming(rows, &path.display().to_string(), solver, law, tick)
        },
    )
}

/// Reads a sphere-flat or flat-flat vacuum data file (told apart by its header) and runs
/// the held-out calibration on it.
pub fn calibration_validation(
    path: &Path,
    solver: &Solver,
    options: &HeldOutOptions,
) -> Result<CalibrationValidation, CliError> {
    let text = read_text(path, MAX_DATA_FILE, "data file")?;
    let file = path.display().to_string();
    let data = roughcontact::case::data::HeldOutData::read(&text)
        .map_err(|e| CliError::Input(format!("{file}: {e}")))?;
    held_out::validate_calibration(data.rows(), &file, options, solver, &|| {})
        .map_err(|e| CliError::from(e).within(&file))
}

/// Reads and evaluates a data file of joints in a gas.
pub fn gas_validation(path: &Path) -> Result<GasValidation, CliError> {
    let text = read_text(path, MAX_DATA_FILE, "data file")?;
    evaluate(
        path,
        roughcontact::case::data::read_gas_data(&text),
        |rows, tick| validation::validate_gas(rows, &path.display().to_string(), tick),
    )
}
