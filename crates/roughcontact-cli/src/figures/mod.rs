//! The paper's figures (and ours), computed by the tool's own solvers. Each is written as
//! SVG and PNG with its data as CSV beside it.
//!
//! Three jobs, three modules: [`results`] draws a one-case command's result (a pressure
//! profile, R_j against load) for `solve --plot`, `thermal --plot` and the web page;
//! [`studies`] a study's (`uncertainty --plot`, `deterministic --plot`, `calibrate
//! --plot`); [`paper`] computes the paper's figure studies for the `figures` command. All
//! draw with [`chart`].

pub mod chart;
pub mod corner;
mod paper;
mod results;
mod studies;

use std::path::{Path, PathBuf};

pub use paper::{write_figures, FIGURES};
pub use results::{resistance_chart, solve_chart};
pub use studies::{calibration_chart, deterministic_chart, histogram, tornado};

use crate::error::CliError;
use chart::Chart;

pub(crate) const MM: f64 = 1e3;
pub(crate) const UM: f64 = 1e6;
pub(crate) const MPA: f64 = 1e-6;

/// Writes `name.svg`, `name.png` and `name.csv` of a chart into `dir`.
pub fn write_all(chart: &Chart, dir: &Path, name: &str) -> Result<Vec<PathBuf>, CliError> {
    let mut written = Vec::new();
    for ext in ["svg", "png"] {
        let path = dir.join(format!("{name}.{ext}"));
        chart::render(chart, &path)?;
        written.push(path);
    }
    let csv = dir.join(format!("{name}.csv"));
    chart::write_csv(chart, &csv)?;
    written.push(csv);
    Ok(written)
}
