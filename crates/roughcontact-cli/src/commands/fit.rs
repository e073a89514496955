//! `roughcontact fit SWEEP.csv`: refit the paper's Eq. (24) and Eq. (26) forms and the
//! improved correlation to a sweep, next to the paper's coefficients on the same data.

use std::path::PathBuf;

use clap::Args;
use roughcontact::fit::{self, FitReport, StudyPoint};
use serde::Serialize;

use crate::case_input::read_text;
use crate::error::CliError;
use crate::output::{self, FormatArgs, Summarise, Summary};
use roughcontact::resume::MAX_RESUME_FILE;

/// Arguments of `roughcontact fit`.
#[derive(Debug, Args)]
pub struct FitArgs {
    /// A CSV written by `roughcontact sweep` (rows with solved = false are skipped).
    #[arg(value_name = "SWEEP.csv")]
    sweep: PathBuf,
    /// Also print the improved correlation's coefficients as Rust constants (for the library).
    #[arg(long)]
    emit_rust: bool,
    #[command(flatten)]
    format: FormatArgs,
}

fn read_points(path: &std::path::Path) -> Result<Vec<StudyPoint>, CliError> {
    let text = read_text(path, MAX_RESUME_FILE, "the sweep")?;
    fit::read_study(&text).map_err(|e| CliError::Input(format!("{}: {e}", path.display())))
}

/// Runs the command.
pub fn run(args: &FitArgs) -> Result<(), CliError> {
    let points = read_points(&args.sweep)?;
    let report = fit::fit_study(&points)?;
    if args.emit_rust {
        let fmt = |c: &[f64]| {
            c.iter()
                .map(|x| format!("{x:e}"))
                .collect::<Vec<_>>()
                .join(",\n    ")
        };
        output::stderr_line(&format!(
            "const BUILTIN_PRESSURE: [f64; 3 + basis_len()] = [\n    {},\n];",
            fmt(&report.improved.max_pressure_ratio.coefficients)
        ));
        output::stderr_line(&format!(
            "const BUILTIN_RADIUS: [f64; 3 + basis_len()] = [\n    {},\n];",
            fmt(&report.improved.macrocontact_radius_ratio.coefficients)
        ));
    }
    output::emit(&Study(&report, &args.sweep), args.format.format)
}

/// The fit with the study's file name, for the summary.
#[derive(Serialize)]
#[serde(transparent)]
struct Study<'a>(&'a FitReport, #[serde(skip)] &'a PathBuf);

impl schemars::JsonSchema for Study<'_> {
    fn schema_name() -> std::borrow::Cow<'static, str> {
        FitReport::schema_name()
    }
    fn json_schema(generator: &mut schemars::SchemaGenerator) -> schemars::Schema {
        FitReport::json_schema(generator)
    }
}

impl Summarise for Study<'_> {
    fn diagnostics(&self) -> Vec<&roughcontact::diagnostics::Diagnostics> {
        Vec::new()
    }
    fn summary(&self) -> Summary {
        roughcontact::summary::fit(self.0, &self.1.display().to_string())
    }
}
