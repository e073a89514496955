//! `roughcontact sweep`: the full model over a grid of dimensionless groups or of loads,
//! in parallel, rows written as cases finish; `--resume` continues an interrupted run.

use std::collections::HashSet;
use std::fs::OpenOptions;
use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

use clap::{Args, ValueEnum};
use roughcontact::solver::Problem;
use roughcontact::sweep::{self, SweepRow};
use roughcontact::{Key, Param, Solver};

use crate::case_input::SweepCase;
use crate::error::{AtCase, CliError};
use crate::output::csv::{Floats, RowWriter};
use crate::output::file;
use crate::ranges;

/// Output format of a sweep.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum, Default)]
pub enum SweepFormat {
    /// CSV with a header row.
    #[default]
    Csv,
    /// One JSON object per line.
    Jsonl,
}

/// Arguments of `roughcontact sweep`.
#[derive(Debug, Args)]
pub struct SweepArgs {
    /// Roughness parameters alpha: list (0.01,0.1,1) or range (0.01:100:log:21).
    #[arg(long, allow_hyphen_values = true, help_heading = "Dimensionless grid")]
    alpha: Option<String>,
    /// Geometric parameters tau.
    #[arg(long, allow_hyphen_values = true, help_heading = "Dimensionless grid")]
    tau: Option<String>,
    /// Microhardness parameters E'/H_mic (constant hardness).
    #[arg(long, allow_hyphen_values = true, help_heading = "Dimensionless grid")]
    modulus_to_hardness: Option<String>,
    #[command(flatten)]
    case: SweepCase,
    /// Write rows to this file (stdout without it).
    #[arg(long, short, value_name = "FILE")]
    output: Option<PathBuf>,
    /// Continue an interrupted sweep in --output: keep its complete rows, solve the rest.
    #[arg(long)]
    resume: bool,
    /// Replace an existing --output file.
    #[arg(long, conflicts_with = "resume")]
    overwrite: bool,
    /// Row format.
    #[arg(long, value_enum, default_value_t = SweepFormat::Csv)]
    format: SweepFormat,
}

/// One row as text: CSV (the planned groups exact, numbers in their shortest form) or a
/// JSON line.
fn line(row: &SweepRow, format: SweepFormat) -> Result<String, CliError> {
    match format {
        SweepFormat::Csv => {
            let mut w = RowWriter::new::<SweepRow>(Vec::new(), Floats::Shortest, false)?;
            w.row(row)?;
            Ok(String::from_utf8_lossy(&w.finish()?).into_owned())
        }
        SweepFormat::Jsonl => Ok(format!(
            "{}\n",
            serde_json::to_string(&roughcontact::schema::Versioned::new(row))?
        )),
    }
}

/// Reads an interrupted output and checks every complete row against the plan
/// ([`sweep::scan_output`]); a file that does not match is refused untouched. Then drops a
/// trailing partial row (the process was killed while writing it) and returns the cases
/// already there.
fn resume_state(
    path: &Path,
    format: SweepFormat,
    problems: &[Problem],
    planned: &[sweep::DimensionlessCase],
) -> Result<HashSet<usize>, CliError> {
    let text = crate::case_input::read_resumed(
        path,
        roughcontact::resume::MAX_RESUME_FILE,
        "the sweep output",
    )
    .map_err(|e| e.within("--resume"))?;
    // a file of blank lines holds no row of any sweep: started afresh, from its first byte
    // (not after the blanks)
    if !text.is_empty() && text.trim().is_empty() {
        OpenOptions::new().write(true).open(path)?.set_len(0)?;
        return Ok(HashSet::new());
    }
    let header = RowWriter::<Vec<u8>>::header_line::<SweepRow>();
    let format = match format {
        SweepFormat::Csv => sweep::RowFormat::Csv,
        SweepFormat::Jsonl => sweep::RowFormat::Jsonl,
    };
    let scan = sweep::scan_output(&text, format, &header, problems.len(), |i| {
        SweepRow::unsolved(i, &problems[i]).planned(planned.get(i))
    })
    .map_err(|e| {
        CliError::Input(format!(
            "--resume: {}: {}",
            path.display(),
            e.render(roughcontact::FrontEnd::Cli)
        ))
    })?;
    if scan.complete < text.len() {
        let file = OpenOptions::new().write(true).open(path)?;
        file.set_len(scan.complete as u64)?;
    }
    Ok(scan.done)
}

const LOAD: Key = Key::effective(Param::Load);

/// Refuses a sweep of more cases than the limit, before anything is allocated.
fn check_size(cases: Option<usize>) -> Result<(), CliError> {
    let limit = roughcontact::limits::max_sweep_cases();
    match cases {
        Some(n) if n as u64 <= limit => Ok(()),
        _ => Err(CliError::Input(format!(
            "the sweep has {} cases, more than the limit of {limit} (the environment variable {} raises it)",
            cases.map_or("too many".to_string(), |n| n.to_string()),
            roughcontact::limits::SWEEP_CASES_VAR
        ))),
    }
}

/// The cases: a dimensionless grid (with the planned groups, reported exactly), or the
/// case (file and flags) over a load range.
fn plan(args: &SweepArgs) -> Result<(Vec<Problem>, Vec<sweep::DimensionlessCase>), CliError> {
    let groups = [&args.alpha, &args.tau, &args.modulus_to_hardness];
    if groups.iter().any(|g| g.is_some()) {
        let (Some(a), Some(t), Some(e)) = (&args.alpha, &args.tau, &args.modulus_to_hardness)
        else {
            return Err(CliError::Input(
                "a dimensionless sweep needs --alpha, --tau and --modulus-to-hardness".into(),
            ));
        };
        if args.case.file.is_some() || args.case.given(LOAD).is_some() {
            return Err(CliError::Input("give either the dimensionless grid (--alpha, --tau, --modulus-to-hardness) or a case with a load range, not both".into()));
        }
        let (alphas, taus, ehs) = (
            ranges::parse("--alpha", None, a)?,
            ranges::parse("--tau", None, t)?,
            ranges::parse("--modulus-to-hardness", None, e)?,
        );
        check_size(
            alphas
                .len()
                .checked_mul(taus.len())
                .and_then(|n| n.checked_mul(ehs.len())),
        )?;
        let cases = sweep::grid(&alphas, &taus, &ehs)?;
        let problems = cases
            .iter()
            .map(|c| c.problem())
            .collect::<Result<_, _>>()?;
        return Ok((problems, cases));
    }
    let Some(load) = args.case.given(LOAD) else {
        return Err(CliError::Input("give a dimensionless grid (--alpha, --tau, --modulus-to-hardness) or a case with a load range (--load 10N:1kN:log:20)".into()));
    };
    let loads = ranges::parse("--load", Some(LOAD), load)?;
    check_size(Some(loads.len()))?;
    let base = args.case.spec_without(&[LOAD])?;
    let problems = loads
        .into_iter()
        .map(|f| {
            let mut spec = base.clone();
            spec.set(Param::Load, f).at(&spec)?;
            spec.problem().at(&spec)
        })
        .collect::<Result<_, _>>()?;
    Ok((problems, Vec::new()))
}

/// Runs the command.
pub fn run(args: &SweepArgs) -> Result<(), CliError> {
    let (problems, planned) = plan(args)?;
    let numerics = args.case.spec_without(&[LOAD])?;
    let solver = Solver::new(numerics.solver_config().at(&numerics)?);
    let header = match args.format {
        SweepFormat::Csv => Some(format!(
            "{}\n",
            RowWriter::<Vec<u8>>::header_line::<SweepRow>()
        )),
        SweepFormat::Jsonl => None,
    };
    let mut to_stdout = false;
    let (sink, done): (Box<dyn Write + Send>, HashSet<usize>) = match &args.output {
        Some(path) => {
            let done = if args.resume && file::is_regular(path) {
                resume_state(path, args.format, &problems, &planned)?
            } else {
                HashSet::new()
            };
            let stream = file::open_rows(
                path,
                args.resume,
                args.overwrite,
                "pass --resume to continue that sweep or --overwrite to start again",
                header.as_deref(),
            )?;
            (Box::new(stream.file), done)
        }
        None => {
            if args.resume {
                return Err(CliError::Input("--resume needs --output FILE".into()));
            }
            to_stdout = true;
            let mut out = std::io::stdout();
            if let Some(h) = &header {
                out.write_all(h.as_bytes())
                    .map_err(crate::output::stdout_error)?;
            }
            (Box::new(out), HashSet::new())
        }
    };
    let remaining = problems.len() - done.len();
    let progress = std::io::stderr().is_terminal().then(|| {
        let bar = indicatif::ProgressBar::new(remaining as u64);
        bar.set_style(
            indicatif::ProgressStyle::with_template(
                "{bar:40} {pos}/{len} cases, {elapsed} elapsed, eta {eta}",
            )
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        bar
    });
    let sink = Mutex::new(sink);
    let failures = Mutex::new((0usize, None::<CliError>));
    let write_error = |e: std::io::Error| match &args.output {
        Some(path) if !to_stdout => file::write_error(path, &e),
        _ => crate::output::stdout_error(e),
    };
    let format = args.format;
    sweep::run(
        &solver,
        &problems,
        |i| done.contains(&i),
        |i, result| {
            if result.is_err() {
                if let Ok(mut f) = failures.lock() {
                    f.0 += 1;
                }
            }
            let row = SweepRow::new(i, &problems[i], result).planned(planned.get(i));
            let line = line(&row, format);
            // One write per complete row, flushed at once: a kill leaves at most one partial
            // row, which --resume drops.
            let written = line.and_then(|l| {
                let mut s = sink
                    .lock()
                    .map_err(|_| CliError::Other("output lock poisoned".into()))?;
                s.write_all(l.as_bytes())
                    .and_then(|_| s.flush())
                    .map_err(&write_error)
            });
            if let Err(e) = written {
                if let Ok(mut f) = failures.lock() {
                    f.1.get_or_insert(e);
                }
            }
            if let Some(bar) = &progress {
                bar.inc(1);
            }
        },
    );
    if let Some(bar) = &progress {
        bar.finish_and_clear();
    }
    let (failed, io_error) = failures.into_inner().unwrap_or((0, None));
    if let Some(e) = io_error {
        return Err(e);
    }
    if failed > 0 {
        return Err(CliError::Solve(format!(
            "{failed} of {} cases have no answer (rows with solved = false and the reason)",
            problems.len()
        )));
    }
    Ok(())
}
