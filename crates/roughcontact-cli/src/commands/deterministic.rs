//! `roughcontact deterministic`: the rough sphere simulated on realised surfaces by the
//! boundary-element method, averaged over seeds, beside the full model.

use std::path::PathBuf;

use std::io::IsTerminal as _;

use clap::Args;
use roughcontact::report::{self, DeterministicReport, Estimate};
use roughcontact::Solver;

use crate::case_input::DeterministicCase;
use crate::error::{AtCase, CliError};
use crate::figures::chart::{self, Chart, Kind, Series};
use crate::output::{self, csv, length, pressure, significant, FormatArgs, Summary, Table};

/// Arguments of `roughcontact deterministic`.
#[derive(Debug, Args)]
pub struct DeterministicArgs {
    #[command(flatten)]
    case: DeterministicCase,
    /// Plot the averaged pressure (with its standard error) against the full model and
    /// Hertz (.svg, .png, or .csv for the data).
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

/// The comparison chart: the ensemble's annulus-averaged pressure +- its standard error,
/// the full model, Hertz.
pub fn chart(r: &DeterministicReport) -> Chart {
    let (mm, mpa) = (1e3, 1e-6);
    let p = &r.profile;
    let upto = (1.6 * r.full_model.macrocontact_radius).min(p.r.last().copied().unwrap_or(0.0));
    let keep: Vec<usize> = (0..p.r.len()).filter(|&k| p.r[k] <= upto).collect();
    let x: Vec<f64> = keep.iter().map(|&k| p.r[k] * mm).collect();
    let series = |label: &str, v: &dyn Fn(usize) -> f64, kind, color| {
        Series::new(
            label,
            x.clone(),
            keep.iter().map(|&k| v(k) * mpa).collect(),
            kind,
            color,
        )
    };
    Chart {
        title: format!(
            "Deterministic ({} seeds, {}^2 pixels of {:.2} um) vs the full model",
            r.seeds,
            r.grid,
            r.pixel * 1e6
        ),
        x_label: "r (mm)".into(),
        y_label: "P (MPa)".into(),
        series: vec![
            series("boundary elements, mean", &|k| p.pressure[k], Kind::Line, 0),
            series(
                "+- standard error",
                &|k| p.pressure[k] + p.std_error[k],
                Kind::Dashed,
                7,
            ),
            series(
                "",
                &|k| (p.pressure[k] - p.std_error[k]).max(0.0),
                Kind::Dashed,
                7,
            ),
            series("full model", &|k| p.full_model[k], Kind::Line, 1),
            series("Hertz", &|k| p.hertz[k], Kind::Dashed, 2),
        ],
        vlines: vec![
            (
                r.macrocontact_radius.mean * mm,
                format!(
                    "a_L = {:.3} mm (simulated)",
                    r.macrocontact_radius.mean * mm
                ),
            ),
            (
                r.full_model.macrocontact_radius * mm,
                format!(
                    "a_L = {:.3} mm (full model)",
                    r.full_model.macrocontact_radius * mm
                ),
            ),
        ],
        ..Default::default()
    }
}

/// Runs the command.
pub fn run(args: &DeterministicArgs) -> Result<(), CliError> {
    let case = args.case.spec()?;
    let map = match &args.height_map {
        None => None,
        Some(path) => {
            let pixel = case.number(roughcontact::Param::Pixel).ok_or_else(|| {
                CliError::Input("--height-map needs --pixel (the map's pixel size)".into())
            })?;
            let unit = case.number(roughcontact::Param::ZUnit).unwrap_or(1.0);
            // streamed and counted as it is read: a map beyond the limits is refused
            // before it is held
            let file = roughcontact::limits::open_bounded(path, roughcontact::limits::MAX_MAP_FILE)
                .map_err(|e| {
                    CliError::Other(format!("cannot read height map {}: {e}", path.display()))
                })?;
            use roughcontact::heightmap::{HeightMap, MapReadError};
            Some(
                HeightMap::from_reader(file, pixel, unit).map_err(|e| match e {
                    MapReadError::Map(e) => CliError::Input(format!(
                        "{}: {}",
                        path.display(),
                        e.render(roughcontact::FrontEnd::Cli)
                    )),
                    MapReadError::Io(e) => {
                        CliError::Other(format!("cannot read height map {}: {e}", path.display()))
                    }
                })?,
            )
        }
    };
    // a bar over the seeds that ticks (elapsed time) while a large grid's seed solves
    let seeds = if map.is_some() {
        1
    } else {
        case.count(roughcontact::Param::Seeds)
            .unwrap_or(report::DEFAULT_SEEDS)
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
    let r = report::deterministic_observed(&case, map.as_ref(), &Solver::default(), &tick);
    if let Some(bar) = &progress {
        bar.finish_and_clear();
    }
    let r = r.at(&case)?;
    if let Some(path) = &args.plot {
        let c = chart(&r);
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

fn estimate(e: &Estimate, f: fn(f64) -> String) -> String {
    match e.std_error {
        Some(s) => format!("{} +- {}", f(e.mean), f(s)),
        None => f(e.mean),
    }
}

impl Summary for DeterministicReport {
    fn summary(&self) -> String {
        let mut t = Table::new(format!(
            "Rough sphere on realised surfaces: {} seeds, {}^2 pixels of {} (window {})",
            self.seeds,
            self.grid,
            length(self.pixel),
            length(self.window)
        ));
        t.row(
            "surface slope m (realised)",
            estimate(&self.surface.slope, |x| significant(x, 4)),
        )
        .row(
            "areal gradient (sqrt 2 m)",
            estimate(&self.surface.gradient, |x| significant(x, 4)),
        )
        .row(
            "surface",
            match (
                self.surface.hurst,
                self.surface.rolloff,
                self.surface.cutoff,
            ) {
                (Some(h), Some(r), Some(c)) => format!(
                    "generated: Hurst {h}, roll-off {}, cutoff {}",
                    length(r),
                    length(c)
                ),
                _ => "the height map given".to_string(),
            },
        )
        .gap()
        .row(
            "P0 (mean over r < a_Hz/4)",
            format!(
                "{}   full model {}   ratio {}",
                estimate(&self.max_pressure, pressure),
                pressure(self.full_model.max_pressure),
                significant(self.max_pressure_ratio, 4)
            ),
        )
        .row(
            "a_L (1 % of P0)",
            format!(
                "{}   full model {}   ratio {}",
                estimate(&self.macrocontact_radius, length),
                length(self.full_model.macrocontact_radius),
                significant(self.macrocontact_radius_ratio, 4)
            ),
        )
        .row(
            "a_L / a_Hz",
            format!(
                "{}   full model {}",
                significant(self.macrocontact_radius.mean / self.hertz.contact_radius, 4),
                significant(
                    self.full_model.macrocontact_radius / self.hertz.contact_radius,
                    4
                )
            ),
        )
        .row(
            "A_r H / F",
            format!(
                "{}   full model {}",
                estimate(&self.real_area_hardness_to_load, |x| significant(x, 4)),
                significant(self.full_model.real_area_hardness_to_load, 4)
            ),
        )
        .row(
            "contact pixels at the hardness",
            estimate(&self.plastic_fraction, |x| significant(x, 3)),
        );
        t.render()
    }

    fn diagnostics(&self) -> Vec<&roughcontact::diagnostics::Diagnostics> {
        vec![&self.diagnostics]
    }
}
