//! `roughcontact solve`: the full numerical model, the approximate model, or both.

use std::path::PathBuf;

use clap::Args;
use roughcontact::report;
use roughcontact::Solver;

use crate::case_input::SolveCase;
use crate::error::{AtCase, CliError};
use crate::figures;
use crate::output::{self, csv, FormatArgs};

/// Arguments of `roughcontact solve`.
#[derive(Debug, Args)]
pub struct SolveArgs {
    #[command(flatten)]
    case: SolveCase,
    /// Write the radial profiles as CSV (header names each column and its unit).
    #[arg(long, value_name = "FILE.csv")]
    profile: Option<PathBuf>,
    /// Plot the pressure against Hertz, a_L marked (.svg or .png).
    #[arg(long, value_name = "FILE.svg|.png")]
    plot: Option<PathBuf>,
    #[command(flatten)]
    format: FormatArgs,
}

/// Runs the command.
pub fn run(args: &SolveArgs) -> Result<(), CliError> {
    let case = args.case.spec()?;
    let r = report::solve(&case, &Solver::default()).at(&case)?;
    if let Some(path) = &args.profile {
        let bytes = csv::profile_csv(&r).ok_or_else(|| flat_has_no_profile("--profile"))??;
        output::file::write_whole(path, &bytes)?;
    }
    if let Some(path) = &args.plot {
        let chart = figures::solve_chart(&r).ok_or_else(|| flat_has_no_profile("--plot"))?;
        figures::chart::render(&chart, path)?;
    }
    output::emit(&r, args.format.format)
}

fn flat_has_no_profile(flag: &str) -> CliError {
    CliError::Input(format!(
        "{flag}: a flat-flat joint has no radial profile (its pressure is uniform)"
    ))
}
