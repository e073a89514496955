//! `roughcontact deterministic`: the rough sphere simulated on realised surfaces by the
//! boundary-element method, averaged over seeds, beside the full model.

use std::path::PathBuf;

use std::io::IsTerminal as _;

use clap::Args;
use roughcontact::study;
use roughcontact::Solver;
use roughcontact::{Key, Param};

use crate::case_input::DeterministicCase;
use crate::error::{AtCase, CliError};
use crate::figures::chart::{self};
use crate::output::{self, csv, FormatArgs};

/// Arguments of `roughcontact deterministic`.
#[derive(Debug, Args)]
pub struct DeterministicArgs {
    #[command(flatten)]
    case: DeterministicCase,
    /// Plot the averaged pressure (with its standard error) against the full model and
    /// Hertz; the flat contact: A/A0 and u/h_rms against the pressure by the three routes
    /// (.svg, .png, or .csv for the data).
    #[arg(long, value_name = "FILE")]
    plot: Option<PathBuf>,
    /// Write the radial profiles as CSV.
    #[arg(long, value_name = "FILE.csv")]
    profile: Option<PathBuf>,
    /// A measured height map instead of generated surfaces: a matrix of heights, one row
    /// per line, with --pixel (and --z-unit); its Sq and slope replace the case's, its
    /// central square is the grid and the window.
    #[arg(long, value_name = "MAP.csv")]
    height_map: Option<PathBuf>,
    #[command(flatten)]
    format: FormatArgs,
}

/// Runs the command.
pub fn run(args: &DeterministicArgs) -> Result<(), CliError> {
    // a range of nominal pressures is run here, not read by the case
    let (case, pressures) = args.case.spec_with_range(Key::effective(Param::Pressure))?;
    let map = args
        .height_map
        .as_deref()
        .map(|p| crate::case_input::read_height_map(p, &case, "--height-map"))
        .transpose()?;
    // a bar over the seeds that ticks (elapsed time) while a large grid's seed solves
    let seeds = if map.is_some() {
        1
    } else {
        case.count(roughcontact::Param::Seeds)
            .unwrap_or(study::DEFAULT_SEEDS)
    };
    let progress = std::io::stderr().is_terminal().then(|| {
        let bar = indicatif::ProgressBar::new(seeds);
        bar.set_style(
            indicatif::ProgressStyle::with_template(
                "{spinner} {bar:40} {pos}/{len} seeds, {elapsed} elapsed, eta {eta}",
            )
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        bar.enable_steady_tick(std::time::Duration::from_millis(200));
        bar
    });
    let tick = || {
        if let Some(bar) = &progress {
            bar.inc(1);
        }
    };
    let r = study::deterministic_run(
        &case,
        map.as_ref(),
        pressures.as_deref(),
        &Solver::default(),
        &tick,
    );
    if let Some(bar) = &progress {
        bar.finish_and_clear();
    }
    let r = match r.at(&case)? {
        study::DeterministicOutcome::Sphere(r) => *r,
        study::DeterministicOutcome::Flat(f) => {
            if args.profile.is_some() {
                return Err(CliError::Input(
                    "--profile: the sphere's radial profiles; the flat contact has none (its \
                     rows are the table and the JSON)"
                        .into(),
                ));
            }
            if let Some(path) = &args.plot {
                let c = crate::figures::deterministic_flat_chart(&f).ok_or_else(|| {
                    CliError::Input(
                        "--plot: the flat contact plots a range of pressures \
                         (--pressure 1MPa:100MPa:log:5)"
                            .into(),
                    )
                })?;
                match path.extension().and_then(|e| e.to_str()) {
                    Some("csv") => chart::write_csv(&c, path)?,
                    _ => chart::render(&c, path)?,
                }
            }
            return output::emit(&*f, args.format.format);
        }
    };
    if let Some(path) = &args.plot {
        let c = crate::figures::deterministic_chart(&r);
        match path.extension().and_then(|e| e.to_str()) {
            Some("csv") => chart::write_csv(&c, path)?,
            _ => chart::render(&c, path)?,
        }
    }
    if let Some(path) = &args.profile {
        output::file::write_whole(path, &csv::columnar(&r.profile)?)?;
    }
    output::emit(&r, args.format.format)
}
