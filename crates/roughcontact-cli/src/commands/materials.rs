//! `roughcontact materials`: the materials library (names for `--material1/2`).

use clap::Args;

use crate::error::CliError;
use crate::output::{self, FormatArgs};

/// Arguments of `roughcontact materials`.
#[derive(Debug, Args)]
pub struct MaterialsArgs {
    #[command(flatten)]
    format: FormatArgs,
}

/// Runs the command.
pub fn run(args: &MaterialsArgs) -> Result<(), CliError> {
    output::emit(&roughcontact::materials::report(), args.format.format)
}
