//! `roughcontact compare`: one case with plastic asperities (the paper), elastic asperities
//! (Greenwood and Tripp) and no roughness (Hertz), side by side.

use std::path::PathBuf;

use clap::Args;
use roughcontact::{report, Solver};

use crate::case_input::CompareCase;
use crate::error::{AtCase, CliError};
use crate::output::{self, csv, FormatArgs};

/// Arguments of `roughcontact compare`.
#[derive(Debug, Args)]
pub struct CompareArgs {
    /// The case: needs the microhardness (plastic) and --summit-radius, --summit-density (elastic).
    #[command(flatten)]
    case: CompareCase,
    /// Write the three pressure profiles (and the separations) on a common radial grid as CSV.
    #[arg(long, value_name = "FILE.csv")]
    profile: Option<PathBuf>,
    #[command(flatten)]
    format: FormatArgs,
}

/// Points of the common grid of `--profile`.
const PROFILE_POINTS: usize = 201;

/// Runs the command.
pub fn run(args: &CompareArgs) -> Result<(), CliError> {
    let case = args.case.spec()?;
    let r = report::compare(&case, &Solver::default()).at(&case)?;
    if let Some(path) = &args.profile {
        output::file::write_whole(path, &csv::columnar(&r.profiles(PROFILE_POINTS))?)?;
    }
    output::emit(&r, args.format.format)
}
