//! `roughcontact calibrate CASE.toml --data MEASURED.csv --fit KEY=PRIOR ...`: the inputs a
//! user's measurements imply (MAP, Laplace, posterior by an ensemble sampler), and the
//! measured quantity predicted where it was not measured, with bands.

use std::path::PathBuf;

use clap::Args;
use roughcontact::choices::CalibrationError;
use roughcontact::params::FrontEnd;
use roughcontact::study::calibrate::{self, CalibrationOptions};
use roughcontact::Solver;

use crate::case_input::{read_resumed, read_text, ThermalCase};
use crate::datasets::MAX_DATA_FILE;
use crate::error::{AtCase, CliError};
use crate::output::{self, FormatArgs};
use crate::ranges;

/// Arguments of `roughcontact calibrate`.
#[derive(Debug, Args)]
pub struct CalibrateArgs {
    #[command(flatten)]
    case: ThermalCase,
    /// The measurements: a CSV with a condition column (load [N], pressure [MPa],
    /// gas_pressure [torr] or temperature [K]), a measurement column (joint_resistance
    /// [K/W], contact_conductance [W/(m^2 K)], macrocontact_radius [um], max_pressure
    /// [MPa]) and optionally std [the measurement's unit].
    #[arg(long, value_name = "MEASURED.csv", help_heading = "Calibration")]
    data: PathBuf,
    /// An input to fit and its prior, in the --vary syntax: vickers_c1=uniform:1GPa:10GPa,
    /// slope=lognormal:0.1:0.03; scatter=uniform:0.01:0.3 for the relative scatter (fitted
    /// when the data have no std column). Repeat for more inputs.
    #[arg(
        long = "fit",
        value_name = "KEY=PRIOR",
        required = true,
        help_heading = "Calibration"
    )]
    fit: Vec<String>,
    /// Predict the measured quantity over a range of the data's condition, e.g.
    /// load=10N:1kN:log:30.
    #[arg(long, value_name = "KEY=RANGE", help_heading = "Calibration")]
    predict: Option<String>,
    /// The model's own error: none; validation (its scatter against the 205 sphere-flat
    /// measurements, as `uncertainty --model-error` adds it); learned (the discrepancy of
    /// calibrated predictions learned from the shipped measurements of the case's kind,
    /// flat-flat or sphere-flat: bias corrected, Student-t bands; see validate calibration).
    #[arg(
        long,
        value_name = "CHOICE",
        default_value = "none",
        help_heading = "Calibration"
    )]
    model_error: CalibrationError,
    /// The MAP and its Laplace covariance only (no sampling).
    #[arg(long, help_heading = "Calibration")]
    map_only: bool,
    /// Most steps of the sampler.
    #[arg(
        long,
        value_name = "N",
        default_value_t = 20_000,
        help_heading = "Calibration"
    )]
    max_steps: usize,
    /// Sample with the model itself at every step instead of its Chebyshev surrogate
    /// (whose error is checked against the model and reported).
    #[arg(long, help_heading = "Calibration")]
    no_surrogate: bool,
    /// Walkers of the sampler (default: the larger of 16 and four per parameter).
    #[arg(long, value_name = "N", help_heading = "Calibration")]
    walkers: Option<usize>,
    /// Seed of the sampler.
    #[arg(
        long,
        value_name = "N",
        default_value_t = 0,
        help_heading = "Calibration"
    )]
    seed: u64,
    /// Write every step of every walker (warm-up included) to this CSV as the sampler
    /// goes: step, walker, the fitted inputs (SI), their sampler coordinates z_*,
    /// log_posterior, accepted (1 or 0); after a first line naming the run.
    #[arg(long, value_name = "FILE.csv", help_heading = "Calibration")]
    chains: Option<PathBuf>,
    /// Continue an interrupted run from its --chains file (the same chains as one run).
    #[arg(long, requires = "chains", help_heading = "Calibration")]
    resume: bool,
    /// Replace an existing --chains file.
    #[arg(long, conflicts_with = "resume", help_heading = "Calibration")]
    overwrite: bool,
    /// Draw the data, the model at the MAP and the 50 % and 90 % bands against the
    /// condition (.svg or .png).
    #[arg(long, value_name = "FILE.svg", help_heading = "Calibration")]
    plot: Option<PathBuf>,
    /// Draw the posterior's corner plot: each input's histogram, each pair's samples
    /// (.svg or .png; converged chains only).
    #[arg(long, value_name = "FILE.svg", help_heading = "Calibration")]
    corner: Option<PathBuf>,
    #[command(flatten)]
    format: FormatArgs,
}

/// Runs the command.
pub fn run(args: &CalibrateArgs) -> Result<(), CliError> {
    for (flag, given) in [
        ("--chains", args.chains.is_some()),
        ("--corner", args.corner.is_some()),
    ] {
        if args.map_only && given {
            return Err(CliError::Input(format!(
                "{flag}: --map-only samples no chains (drop one of the two)"
            )));
        }
    }
    // a file name the renderers cannot write is refused before any work
    for (flag, path) in [("--plot", &args.plot), ("--corner", &args.corner)] {
        if let Some(p) = path {
            crate::figures::chart::wants_png(p).map_err(|e| e.within(flag))?;
            output::file::check_writable(p).map_err(|e| e.within(flag))?;
        }
    }
    let case = args.case.spec()?;
    let file = args.data.display().to_string();
    let text = read_text(&args.data, MAX_DATA_FILE, "data file")?;
    let data = roughcontact::case::data::read_calibration_data(&text)
        .map_err(|e| CliError::Input(format!("{file}: {e}")))?;
    let fits = args
        .fit
        .iter()
        .map(|f| {
            f.split_once('=')
                .map(|(k, p)| (k.trim().to_string(), p.trim().to_string()))
                .ok_or_else(|| {
                    CliError::Input(format!(
                        "--fit {f:?}: expected KEY=PRIOR (e.g. vickers_c1=uniform:1GPa:10GPa)"
                    ))
                })
        })
        .collect::<Result<Vec<_>, _>>()?;
    let predict = match &args.predict {
        None => Vec::new(),
        Some(p) => {
            let (k, range) = p.split_once('=').ok_or_else(|| {
                CliError::Input(format!(
                    "--predict {p:?}: expected KEY=RANGE (load=10N:1kN:log:30)"
                ))
            })?;
            let key = roughcontact::params::Key::parse(k.trim(), FrontEnd::Cli)
                .or_else(|| roughcontact::params::Key::parse(k.trim(), FrontEnd::Toml))
                .filter(|key| key.param == data.condition)
                .ok_or_else(|| {
                    CliError::Input(format!(
                        "--predict {p:?}: the data vary {}: predict over it",
                        data.condition.info().name
                    ))
                })?;
            ranges::parse("--predict", Some(key), range.trim())?
        }
    };
    let model_error = roughcontact::study::held_out::model_error_of(args.model_error, &case, &data)
        .map_err(CliError::from)?;
    let options = CalibrationOptions {
        model_error,
        mcmc: !args.map_only,
        walkers: args.walkers,
        max_steps: args.max_steps,
        seed: args.seed,
        predict,
        surrogate: !args.no_surrogate,
        ..CalibrationOptions::default()
    };
    // the chains file: continued (--resume), or started; rows written batch by batch
    let fingerprint = calibrate::chains_fingerprint(&case, &data, &fits, &options);
    let mut previous = None;
    let mut header_kept = false;
    let mut cut: Option<u64> = None;
    let mut sink = None;
    if let Some(path) = &args.chains {
        if args.resume && output::file::is_regular(path) {
            let text = read_resumed(
                path,
                roughcontact::resume::MAX_RESUME_FILE,
                "the chains file",
            )
            .map_err(|e| e.within("--resume"))?;
            let (_, walkers) = calibrate::sampler_shape(&data, &fits, &options);
            let names = calibrate::chain_names(&case, &data, &fits, FrontEnd::Cli, &options)
                .map_err(|e| CliError::from(roughcontact::SolveError::Param(e)))?;
            let (rows, keep) = calibrate::read_chains(&text, &fingerprint, &names, walkers)
                .map_err(|e| {
                    CliError::Input(format!(
                        "--resume: {}: {}",
                        path.display(),
                        e.render(FrontEnd::Cli)
                    ))
                })?;
            // a step cut off by the interruption is dropped before appending: when the
            // library has checked the rows and writes its first batch (a file the check
            // refuses stays as it is)
            cut = Some(keep as u64);
            // the column line is kept only when the file had it whole
            header_kept = keep > calibrate::CHAINS_MAGIC.len() + fingerprint.len() + 1;
            previous = Some(rows);
        }
        let header = format!("{}{fingerprint}\n", calibrate::CHAINS_MAGIC);
        let stream = output::file::open_rows(
            path,
            args.resume,
            args.overwrite,
            "pass --resume to continue that run or --overwrite to start again",
            Some(&header),
        )?;
        sink = Some((stream, previous.is_some()));
    }
    let mut write_error = None;
    let mut columns_written = header_kept;
    let r = calibrate::calibrate_with(
        &case,
        &data,
        &fits,
        FrontEnd::Cli,
        &options,
        &Solver::default(),
        previous.as_deref(),
        &mut |names, rows| {
            use std::io::Write as _;
            let Some((stream, _)) = sink.as_mut() else {
                return;
            };
            if write_error.is_some() {
                return;
            }
            if let Some(k) = cut.take() {
                if let Err(e) = stream.file.set_len(k) {
                    write_error = Some(e);
                    return;
                }
            }
            let mut text = String::new();
            if !columns_written {
                text.push_str(&calibrate::chains_columns(names));
                columns_written = true;
            }
            text.push_str(&calibrate::chains_rows(rows));
            if let Err(e) = stream
                .file
                .write_all(text.as_bytes())
                .and_then(|_| stream.file.flush())
            {
                write_error = Some(e);
            }
        },
    )
    .at(&case)?;
    // a resumed run with nothing left to sample still drops the cut step
    if let (Some(k), Some((stream, _))) = (cut, sink.as_mut()) {
        if let Err(e) = stream.file.set_len(k) {
            write_error = Some(e);
        }
    }
    if let (Some(e), Some(path)) = (write_error, &args.chains) {
        return Err(output::file::write_error(path, &e));
    }
    if let Some(path) = &args.plot {
        let chart = crate::figures::calibration_chart(&r);
        crate::figures::chart::render(&chart, path)?;
    }
    let corner = match (&args.corner, &r.chains) {
        (Some(path), Some(table)) if r.inputs.iter().all(|i| i.posterior.is_some()) => {
            let kept: Vec<Vec<f64>> = table
                .rows
                .iter()
                .filter(|row| row.step >= table.warmup)
                .map(|row| row.x.clone())
                .collect();
            let units: Vec<Option<&str>> = r.inputs.iter().map(|i| i.unit).collect();
            crate::figures::corner::write_corner(path, &table.names, &units, &kept)?;
            Ok(())
        }
        (Some(_), _) => Err(CliError::Solve(
            "--corner: the chains did not converge: there is no posterior to draw".into(),
        )),
        (None, _) => Ok(()),
    };
    output::emit(&r, args.format.format)?;
    corner
}
