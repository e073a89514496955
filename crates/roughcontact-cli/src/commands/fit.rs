//! `roughcontact fit SWEEP.csv`: refit the paper's Eq. (24) and Eq. (26) forms and the
//! improved correlation to a sweep, next to the paper's coefficients on the same data.

use std::path::PathBuf;

use clap::Args;
use roughcontact::fit::{self, FitReport, FormFit, StudyPoint};
use serde::Serialize;

use crate::case_input::read_text;
use crate::error::CliError;
use crate::output::{self, FormatArgs, Summary};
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

impl Summary for Study<'_> {
    fn diagnostics(&self) -> Vec<&roughcontact::diagnostics::Diagnostics> {
        Vec::new()
    }
    fn summary(&self) -> String {
        use std::fmt::Write as _;
        let (r, path) = (self.0, self.1);
        let mut out = String::new();
        let pct = |x: f64| format!("{:.2} %", 100.0 * x);
        let _ = writeln!(
            out,
            "Fits to {} solved cases of {}",
            r.points,
            path.display()
        );
        let _ = writeln!(out, "relative errors (value / full model - 1): RMS, max\n");
        let pm = |f: &FormFit, name: &str| {
            format!(
                "{name} = {} +- {}",
                output::significant(f.coefficients[name], 5),
                output::significant(f.uncertainties[name], 2)
            )
        };
        for (title, f, names) in [
            ("Eq. (24)  P0' = 1/(1 + c alpha tau^d)", &r.eq24, ["c", "d"]),
            (
                "Eq. (26)  a_L' = c0 sqrt(alpha + c0^-2 tau^2e) / tau^e",
                &r.eq26,
                ["c0", "e"],
            ),
        ] {
            let _ = writeln!(out, "{title}");
            let _ = writeln!(out, "  refitted: {}, {}", pm(f, names[0]), pm(f, names[1]));
            let _ = writeln!(
                out,
                "            RMS {}, max {}",
                pct(f.rms_relative_error),
                pct(f.max_relative_error)
            );
            let _ = writeln!(
                out,
                "  paper's:  RMS {}, max {}\n",
                pct(f.paper.rms_relative_error),
                pct(f.paper.max_relative_error)
            );
        }
        let (ip, ia) = (
            &r.improved.max_pressure_ratio,
            &r.improved.macrocontact_radius_ratio,
        );
        let _ = writeln!(
            out,
            "Improved correlation in (alpha, H_mic/P0_Hz) ({} coefficients each)",
            ip.coefficients.len()
        );
        for (name, f) in [("P0': ", ip), ("a_L':", ia)] {
            let _ = writeln!(
                out,
                "  {name} refitted RMS {}, max {};  builtin RMS {}, max {}",
                pct(f.rms_relative_error),
                pct(f.max_relative_error),
                pct(f.builtin.rms_relative_error),
                pct(f.builtin.max_relative_error)
            );
        }
        out
    }
}
