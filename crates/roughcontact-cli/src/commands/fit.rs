//! `roughcontact fit SWEEP.csv`: refit the paper's Eq. (24) and Eq. (26) forms and the
//! improved correlation to a sweep, next to the paper's coefficients on the same data.

use std::path::PathBuf;

use clap::Args;
use roughcontact::correlations::{self, improved::ImprovedCorrelation, RadiusCorrelation};
use roughcontact::fit::{self, ErrorSummary, FitResult, StudyPoint};
use serde::Serialize;
use serde_json::{json, Map, Value};

use crate::error::CliError;
use crate::output::{self, Format, FormatArgs};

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

fn read_points(path: &PathBuf) -> Result<Vec<StudyPoint>, CliError> {
    let mut reader = csv::Reader::from_path(path)
        .map_err(|e| CliError::Input(format!("cannot read {}: {e}", path.display())))?;
    let headers = reader
        .headers()
        .map_err(|e| CliError::Input(format!("{}: {e}", path.display())))?
        .clone();
    let col = |name: &str| {
        headers.iter().position(|h| h == name).ok_or_else(|| {
            CliError::Input(format!(
                "{}: no column '{name}' (is it a `roughcontact sweep` CSV?)",
                path.display()
            ))
        })
    };
    let (ia, it, ie, ip, il) = (
        col("alpha")?,
        col("tau")?,
        col("hardness_to_hertz_pressure")?,
        col("max_pressure_ratio")?,
        col("macrocontact_radius_ratio")?,
    );
    let solved = headers.iter().position(|h| h == "solved");
    let mut points = Vec::new();
    for (n, record) in reader.records().enumerate() {
        let r = record
            .map_err(|e| CliError::Input(format!("{}: row {}: {e}", path.display(), n + 2)))?;
        if solved.is_some_and(|s| &r[s] != "true") {
            continue;
        }
        let num = |i: usize| {
            r[i].parse::<f64>().map_err(|_| {
                CliError::Input(format!(
                    "{}: row {}: '{}' is not a number",
                    path.display(),
                    n + 2,
                    &r[i]
                ))
            })
        };
        points.push(StudyPoint {
            alpha: num(ia)?,
            tau: num(it)?,
            eta: num(ie)?,
            max_pressure_ratio: num(ip)?,
            macrocontact_radius_ratio: num(il)?,
        });
    }
    if points.is_empty() {
        return Err(CliError::Input(format!(
            "{}: no solved rows",
            path.display()
        )));
    }
    Ok(points)
}

#[derive(Serialize)]
struct PaperErrors {
    coefficients: Map<String, Value>,
    rms_relative_error: f64,
    max_relative_error: f64,
}

fn named(names: &[&str], values: &[f64]) -> Map<String, Value> {
    names
        .iter()
        .zip(values)
        .map(|(n, v)| (n.to_string(), json!(v)))
        .collect()
}

fn block(names: &[&str], f: &FitResult, paper_coefficients: &[f64], paper: ErrorSummary) -> Value {
    json!({
        "coefficients": named(names, &f.coefficients),
        "uncertainties": named(names, &f.uncertainties),
        "rms_relative_error": f.errors.rms_relative_error,
        "max_relative_error": f.errors.max_relative_error,
        "iterations": f.iterations,
        "paper": PaperErrors {
            coefficients: named(names, paper_coefficients),
            rms_relative_error: paper.rms_relative_error,
            max_relative_error: paper.max_relative_error,
        },
    })
}

/// Runs the command.
pub fn run(args: &FitArgs) -> Result<(), CliError> {
    let points = read_points(&args.sweep)?;
    let p_actual: Vec<f64> = points.iter().map(|p| p.max_pressure_ratio).collect();
    let a_actual: Vec<f64> = points.iter().map(|p| p.macrocontact_radius_ratio).collect();
    let paper24 = ErrorSummary::of(
        &points
            .iter()
            .map(|p| correlations::max_pressure_ratio(p.alpha, p.tau))
            .collect::<Vec<_>>(),
        &p_actual,
    );
    let paper26 = ErrorSummary::of(
        &points
            .iter()
            .map(|p| RadiusCorrelation::Eq26.radius_ratio(p.alpha, p.tau))
            .collect::<Vec<_>>(),
        &a_actual,
    );
    let eq24 = fit::fit_eq24(&points)?;
    let eq26 = fit::fit_eq26(&points)?;
    let builtin = ImprovedCorrelation::builtin();
    let builtin_p = ErrorSummary::of(
        &points
            .iter()
            .map(|p| builtin.max_pressure_ratio(p.alpha, p.eta))
            .collect::<Vec<_>>(),
        &p_actual,
    );
    let builtin_a = ErrorSummary::of(
        &points
            .iter()
            .map(|p| builtin.macrocontact_radius_ratio(p.alpha, p.eta))
            .collect::<Vec<_>>(),
        &a_actual,
    );
    let (ip, ia) = fit::fit_improved(&points, &builtin)?;
    let report = json!({
        "command": "fit",
        "points": points.len(),
        "eq24": block(&["c", "d"], &eq24, &[1.37, -0.075], paper24),
        "eq26": block(&["c0", "e"], &eq26, &[1.80, 0.028], paper26),
        "improved": {
            "max_pressure_ratio": {
                "coefficients": ip.coefficients, "rms_relative_error": ip.errors.rms_relative_error,
                "max_relative_error": ip.errors.max_relative_error,
                "builtin": {"rms_relative_error": builtin_p.rms_relative_error, "max_relative_error": builtin_p.max_relative_error},
            },
            "macrocontact_radius_ratio": {
                "coefficients": ia.coefficients, "rms_relative_error": ia.errors.rms_relative_error,
                "max_relative_error": ia.errors.max_relative_error,
                "builtin": {"rms_relative_error": builtin_a.rms_relative_error, "max_relative_error": builtin_a.max_relative_error},
            },
        },
    });
    if args.emit_rust {
        let fmt = |c: &[f64]| {
            c.iter()
                .map(|x| format!("{x:e}"))
                .collect::<Vec<_>>()
                .join(",\n    ")
        };
        eprintln!(
            "const BUILTIN_PRESSURE: [f64; 3 + basis_len()] = [\n    {},\n];",
            fmt(&ip.coefficients)
        );
        eprintln!(
            "const BUILTIN_RADIUS: [f64; 3 + basis_len()] = [\n    {},\n];",
            fmt(&ia.coefficients)
        );
    }
    match args.format.format {
        Format::Json => output::print_json(&report),
        Format::Table => {
            let pct = |x: f64| format!("{:.2} %", 100.0 * x);
            println!(
                "Fits to {} solved cases of {}",
                points.len(),
                args.sweep.display()
            );
            println!("relative errors (value / full model - 1): RMS, max\n");
            let line = |name: &str, coef: String, e: ErrorSummary, paper: ErrorSummary| {
                println!("{name}");
                println!("  refitted: {coef}");
                println!(
                    "            RMS {}, max {}",
                    pct(e.rms_relative_error),
                    pct(e.max_relative_error)
                );
                println!(
                    "  paper's:  RMS {}, max {}\n",
                    pct(paper.rms_relative_error),
                    pct(paper.max_relative_error)
                );
            };
            let pm = |v: f64, u: f64| {
                format!(
                    "{} +- {}",
                    output::significant(v, 5),
                    output::significant(u, 2)
                )
            };
            line(
                "Eq. (24)  P0' = 1/(1 + c alpha tau^d)",
                format!(
                    "c = {}, d = {}",
                    pm(eq24.coefficients[0], eq24.uncertainties[0]),
                    pm(eq24.coefficients[1], eq24.uncertainties[1])
                ),
                eq24.errors,
                paper24,
            );
            line(
                "Eq. (26)  a_L' = c0 sqrt(alpha + c0^-2 tau^2e) / tau^e",
                format!(
                    "c0 = {}, e = {}",
                    pm(eq26.coefficients[0], eq26.uncertainties[0]),
                    pm(eq26.coefficients[1], eq26.uncertainties[1])
                ),
                eq26.errors,
                paper26,
            );
            println!(
                "Improved correlation in (alpha, H_mic/P0_Hz) ({} coefficients each)",
                ip.coefficients.len()
            );
            println!(
                "  P0':  refitted RMS {}, max {};  builtin RMS {}, max {}",
                pct(ip.errors.rms_relative_error),
                pct(ip.errors.max_relative_error),
                pct(builtin_p.rms_relative_error),
                pct(builtin_p.max_relative_error)
            );
            println!(
                "  a_L': refitted RMS {}, max {};  builtin RMS {}, max {}",
                pct(ia.errors.rms_relative_error),
                pct(ia.errors.max_relative_error),
                pct(builtin_a.rms_relative_error),
                pct(builtin_a.max_relative_error)
            );
            Ok(())
        }
    }
}
