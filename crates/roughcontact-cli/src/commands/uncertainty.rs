//! `roughcontact uncertainty`: a case's inputs from distributions, `thermal` or `solve` at
//! every sample, statistics of every result, Sobol' indices, a tornado chart and a
//! histogram. `--samples-output` keeps every evaluated row; `--resume` continues there.

use std::collections::HashSet;
use std::fs::OpenOptions;
use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

use clap::Args;
use roughcontact::case::CaseSpec;
use roughcontact::params::{FrontEnd, Key, Param};
use roughcontact::study;
use roughcontact::study::{UncertaintyReport, UncertaintyRun};
use roughcontact::uncertainty::{self, Evaluate, Sample};
use roughcontact::Solver;

use crate::case_input::UncertaintyCase;
use crate::error::{AtCase, CliError};
use crate::figures::chart::{self, Chart};
use crate::output::file;
use crate::output::{self, FormatArgs, Summarise, Summary};

/// Arguments of `roughcontact uncertainty`.
#[derive(Debug, Args)]
pub struct UncertaintyArgs {
    #[command(flatten)]
    case: UncertaintyCase,
    /// An input and its distribution: KEY=10% (normal, 10 % of the case's value),
    /// KEY=normal:MEAN:STD, lognormal:MEAN:STD, uniform:LOWER:UPPER,
    /// triangular:LOWER:MODE:UPPER, or DIST:P% about the case's value; units as in the
    /// flags (vickers_c1=uniform:5GPa:7GPa). Repeat for more inputs. The case file's
    /// [vary] table gives more (a flag replaces its entry of the same key).
    #[arg(long = "vary", value_name = "KEY=DIST", help_heading = "Uncertainty")]
    vary: Vec<String>,
    /// Correlation of two varied inputs (of their normal scores): KEY1,KEY2=RHO.
    #[arg(
        long = "input-correlation",
        value_name = "KEY1,KEY2=RHO",
        help_heading = "Uncertainty"
    )]
    input_correlation: Vec<String>,
    /// Percentiles reported, comma-separated.
    #[arg(
        long,
        value_name = "P,P,...",
        default_value = "5,50,95",
        help_heading = "Uncertainty"
    )]
    percentiles: String,
    /// Write every evaluated sample as a JSON line (inputs, outputs, failure) here.
    #[arg(long, value_name = "FILE.jsonl", help_heading = "Uncertainty")]
    samples_output: Option<PathBuf>,
    /// Continue an interrupted run in --samples-output: keep its rows, evaluate the rest.
    #[arg(long, help_heading = "Uncertainty")]
    resume: bool,
    /// Replace an existing --samples-output file.
    #[arg(long, conflicts_with = "resume", help_heading = "Uncertainty")]
    overwrite: bool,
    /// The result the charts show (default: joint_resistance for thermal, max_pressure
    /// for solve).
    #[arg(long, value_name = "RESULT", help_heading = "Uncertainty")]
    result: Option<String>,
    /// Tornado chart of the Sobol' indices of --result (.svg, .png or .csv; needs
    /// --sensitivity sobol).
    #[arg(long, value_name = "FILE", help_heading = "Uncertainty")]
    tornado: Option<PathBuf>,
    /// Histogram of --result with its percentiles (.svg, .png or .csv).
    #[arg(long, value_name = "FILE", help_heading = "Uncertainty")]
    histogram: Option<PathBuf>,
    #[command(flatten)]
    format: FormatArgs,
}

/// `KEY=DIST` pairs of `--vary`.
fn vary(args: &UncertaintyArgs, evaluate: Evaluate) -> Result<Vec<(Key, String)>, CliError> {
    args.vary
        .iter()
        .map(|v| {
            let (k, d) = v.split_once('=').ok_or_else(|| {
                CliError::Input(format!("--vary {v}: expected KEY=DIST, e.g. roughness=10%"))
            })?;
            // the library's message names --vary itself
            let key = study::vary_key(k, evaluate, FrontEnd::Cli).map_err(CliError::from)?;
            Ok((key, d.to_string()))
        })
        .collect()
}

/// `KEY1,KEY2=RHO` triples of `--input-correlation`.
fn correlations(
    args: &UncertaintyArgs,
    evaluate: Evaluate,
) -> Result<Vec<(Key, Key, f64)>, CliError> {
    args.input_correlation
        .iter()
        .map(|c| {
            let bad = || {
                CliError::Input(format!(
                    "--input-correlation {c}: expected KEY1,KEY2=RHO, e.g. roughness,slope=0.5"
                ))
            };
            let (pair, rho) = c.split_once('=').ok_or_else(bad)?;
            let (a, b) =
                study::correlation_keys(pair, evaluate, FrontEnd::Cli).map_err(CliError::from)?;
            let rho: f64 = rho.trim().parse().map_err(|_| bad())?;
            Ok((a, b, rho))
        })
        .collect()
}

fn percentiles(text: &str) -> Result<Vec<f64>, CliError> {
    let p = text
        .split(',')
        .map(|t| {
            t.trim().parse::<f64>().map_err(|_| {
                CliError::Input(format!(
                    "--percentiles: cannot read {t:?}: expected numbers"
                ))
            })
        })
        .collect::<Result<Vec<_>, _>>()?;
    uncertainty::check_percentiles(&p).map_err(CliError::from)?;
    Ok(p)
}

/// The rows already in an interrupted samples file, checked against this run by the
/// library ([`UncertaintyRun::read_samples`]: the header names the whole case and plan, each
/// row its inputs); a trailing row cut off by a kill is dropped. A file that does not
/// match is refused untouched.
fn resume_state(path: &Path, run: &UncertaintyRun) -> Result<Vec<Sample>, CliError> {
    let text = crate::case_input::read_resumed(
        path,
        roughcontact::resume::MAX_RESUME_FILE,
        "the samples file",
    )
    .map_err(|e| e.within("--resume"))?;
    let (samples, complete) = run.read_samples(&text).map_err(|e| {
        CliError::Input(format!(
            "--resume: {}: {}",
            path.display(),
            e.render(FrontEnd::Cli)
        ))
    })?;
    if complete < text.len() {
        let file = OpenOptions::new()
            .write(true)
            .open(path)
            .map_err(|e| file::write_error(path, &e))?;
        file.set_len(complete as u64)
            .map_err(|e| file::write_error(path, &e))?;
    }
    Ok(samples)
}

/// Runs the command.
pub fn run(args: &UncertaintyArgs) -> Result<(), CliError> {
    let case: CaseSpec = args.case.spec()?;
    let evaluate: Evaluate = case.choice(Param::Evaluate);
    let percentiles = percentiles(&args.percentiles)?;
    // the case file's [vary] and [input_correlation] tables, then the flags (a flag replaces
    // the file's entry of the same key or pair)
    let (mut vary_list, mut correlation_list) = match &args.case.file {
        Some(path) => {
            let text =
                crate::case_input::read_text(path, crate::case_input::MAX_CASE_FILE, "case file")?;
            let origin = path.display().to_string();
            study::study_from_toml(&text, &origin, evaluate)
                .map_err(|e| CliError::Param(e, Some(roughcontact::case::Origin::File(origin))))?
        }
        None => (Vec::new(), Vec::new()),
    };
    let flags = vary(args, evaluate)?;
    vary_list.retain(|(f, _)| !flags.iter().any(|(k, _)| k == f));
    vary_list.extend(flags);
    for (a, b, r) in correlations(args, evaluate)? {
        correlation_list.retain(|(x, y, _)| !((*x == a && *y == b) || (*x == b && *y == a)));
        correlation_list.push((a, b, r));
    }
    let (vary, correlations) = (vary_list, correlation_list);
    let solver = Solver::new(case.solver_config().at(&case)?);
    // an error about a varied key is about its distribution (a flag or the [vary] table),
    // not the case's value of the key
    let varied = |p: &roughcontact::ParamError| {
        p.param()
            .and_then(|n| n.key())
            .is_some_and(|k| vary.iter().any(|(v, _)| *v == k))
    };
    let run = match UncertaintyRun::new(&case, &vary, &correlations, &solver) {
        Err(roughcontact::SolveError::Param(p)) if varied(&p) => {
            return Err(CliError::Param(p, None).within("the distribution of a varied input"))
        }
        other => other.at(&case)?,
    };
    let rows = run.plan().rows();

    let mut done: Vec<Sample> = Vec::new();
    let sink: Option<Mutex<std::fs::File>> = match &args.samples_output {
        Some(path) => {
            if args.resume && file::is_regular(path) {
                done = resume_state(path, &run)?;
            }
            // a new (or emptied) file starts with the run's header
            let stream = file::open_rows(
                path,
                args.resume,
                args.overwrite,
                "pass --resume to continue that run or --overwrite to start again",
                Some(&format!("{}\n", run.header())),
            )?;
            Some(Mutex::new(stream.file))
        }
        None if args.resume => {
            return Err(CliError::Input(
                "--resume needs --samples-output FILE".into(),
            ))
        }
        None => None,
    };
    let have: HashSet<usize> = done.iter().map(|s| s.row).collect();
    let todo: Vec<usize> = (0..rows).filter(|r| !have.contains(r)).collect();
    let progress = std::io::stderr().is_terminal().then(|| {
        let bar = indicatif::ProgressBar::new(todo.len() as u64);
        bar.set_style(
            indicatif::ProgressStyle::with_template(
                "{bar:40} {pos}/{len} samples, {elapsed} elapsed, eta {eta}",
            )
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        bar
    });
    let io_error = Mutex::new(None::<CliError>);
    let fresh = run.evaluate_rows(&todo, &solver, &|s| {
        if let Some(sink) = &sink {
            // one write per complete row, flushed: a kill leaves at most one partial row
            let written = serde_json::to_string(s)
                .map_err(CliError::from)
                .and_then(|line| {
                    let mut f = sink
                        .lock()
                        .map_err(|_| CliError::Other("output lock poisoned".into()))?;
                    f.write_all(format!("{line}\n").as_bytes())
                        .and_then(|_| f.flush())
                        .map_err(|e| match &args.samples_output {
                            Some(path) => file::write_error(path, &e),
                            None => CliError::from(e),
                        })
                });
            if let Err(e) = written {
                if let Ok(mut slot) = io_error.lock() {
                    slot.get_or_insert(e);
                }
            }
        }
        if let Some(bar) = &progress {
            bar.inc(1);
        }
    });
    if let Some(bar) = &progress {
        bar.finish_and_clear();
    }
    if let Some(e) = io_error.into_inner().unwrap_or(None) {
        return Err(e);
    }
    done.extend(fresh);
    let report = run.report(&done, &percentiles).at(&case)?;
    let result = args.result.clone().unwrap_or_else(|| {
        match evaluate {
            Evaluate::Thermal => "joint_resistance",
            Evaluate::Solve => "max_pressure",
        }
        .to_string()
    });
    let charted = args.tornado.is_some() || args.histogram.is_some();
    if charted && !report.outputs.contains_key(&result) {
        return Err(CliError::Input(format!(
            "--result {result}: not a result of this run; these are: {}",
            report
                .outputs
                .keys()
                .cloned()
                .collect::<Vec<_>>()
                .join(", ")
        )));
    }
    if let Some(path) = &args.tornado {
        let chart = crate::figures::tornado(&report, &result).ok_or_else(|| {
            CliError::Input(
                "--tornado needs Sobol' indices: add --sensitivity sobol (and a result that varies)"
                    .into(),
            )
        })?;
        write_chart(&chart, path)?;
    }
    if let Some(path) = &args.histogram {
        let values: Vec<f64> = done
            .iter()
            .filter(|s| run.plan().role(s.row).1 == uncertainty::Role::A)
            .filter_map(|s| s.outputs.get(&result).copied())
            .collect();
        write_chart(&crate::figures::histogram(&report, &result, &values), path)?;
    }
    output::emit(
        &Shown {
            report: &report,
            result: &result,
        },
        args.format.format,
    )
}

fn write_chart(chart: &Chart, path: &Path) -> Result<(), CliError> {
    match path.extension().and_then(|e| e.to_str()) {
        Some("csv") => chart::write_csv(chart, path),
        _ => chart::render(chart, path),
    }
}

/// The report as shown: the statistics of the main results, the indices of `result`.
struct Shown<'a> {
    report: &'a UncertaintyReport,
    result: &'a str,
}

impl serde::Serialize for Shown<'_> {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        self.report.serialize(s)
    }
}

impl schemars::JsonSchema for Shown<'_> {
    fn schema_name() -> std::borrow::Cow<'static, str> {
        UncertaintyReport::schema_name()
    }
    fn json_schema(generator: &mut schemars::SchemaGenerator) -> schemars::Schema {
        UncertaintyReport::json_schema(generator)
    }
}

impl Summarise for Shown<'_> {
    fn summary(&self) -> Summary {
        roughcontact::summary::uncertainty(self.report, self.result)
    }

    fn diagnostics(&self) -> Vec<&roughcontact::diagnostics::Diagnostics> {
        vec![&self.report.diagnostics]
    }
}
