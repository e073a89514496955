//! `roughcontact surface TRACE.csv`: the roughness and slope of a measured profile (the
//! sigma and m a case needs), after form removal and, with a cutoff, the Gaussian filter.

use std::ffi::OsString;
use std::path::PathBuf;

use clap::{ArgMatches, Args, FromArgMatches};
use roughcontact::case::{CaseSpec, Input, Origin};
use roughcontact::params::{Command, FrontEnd};
use roughcontact::report;

use crate::case_input::{flag, read_text};
use crate::error::CliError;
use crate::output::{self, FormatArgs};
use roughcontact::limits::MAX_TRACE_FILE;

/// The flags of `surface`, from the parameter table, as text.
#[derive(Debug, Clone, Default)]
pub struct SurfaceFlags(Vec<(roughcontact::params::Key, String)>);

impl FromArgMatches for SurfaceFlags {
    fn from_arg_matches(m: &ArgMatches) -> Result<Self, clap::Error> {
        let mut flags = Vec::new();
        for key in Command::Surface.keys() {
            if let Some(os) = m.get_one::<OsString>(&key.name()) {
                let text = os.to_str().map(str::to_string).ok_or_else(|| {
                    clap::Error::raw(
                        clap::error::ErrorKind::InvalidUtf8,
                        format!(
                            "{}: the value is not valid UTF-8\n",
                            key.spelled(FrontEnd::Cli)
                        ),
                    )
                })?;
                flags.push((key, text));
            }
        }
        Ok(Self(flags))
    }
    fn update_from_arg_matches(&mut self, m: &ArgMatches) -> Result<(), clap::Error> {
        *self = Self::from_arg_matches(m)?;
        Ok(())
    }
}

impl Args for SurfaceFlags {
    fn augment_args(mut cmd: clap::Command) -> clap::Command {
        for key in Command::Surface.keys() {
            cmd = cmd.arg(flag(key));
        }
        cmd
    }
    fn augment_args_for_update(cmd: clap::Command) -> clap::Command {
        Self::augment_args(cmd)
    }
}

/// Arguments of `roughcontact surface`.
#[derive(Debug, Args)]
pub struct SurfaceArgs {
    /// The trace: CSV with a header and columns x, z (the first two, or those named x
    /// and z); units in the header (`x [mm]`, `z [um]`) or by --x-unit, --z-unit. With
    /// --pixel, a height map: a matrix of heights, one row per line (units --z-unit).
    #[arg(value_name = "TRACE.csv|MAP.csv")]
    trace: PathBuf,
    #[command(flatten)]
    flags: SurfaceFlags,
    /// Write the surface's spectrum (a height map's radially averaged periodogram, or a
    /// trace's by Abel's inversion of its own; q in rad/m, C in m^4, Persson's
    /// convention) as CSV, what `persson --spectrum` reads.
    #[arg(long, value_name = "FILE.csv")]
    psd: Option<PathBuf>,
    /// Plot the surface's spectrum, log-log, with the fitted power law (.svg, .png, or .csv
    /// for the data).
    #[arg(long, value_name = "FILE")]
    plot: Option<PathBuf>,
    #[command(flatten)]
    format: FormatArgs,
}

/// Runs the command.
pub fn run(args: &SurfaceArgs) -> Result<(), CliError> {
    let mut case = CaseSpec::default();
    for (key, text) in &args.flags.0 {
        case.set_input(*key, Input::Text(text), Origin::Flag)
            .map_err(|e| CliError::Param(e, Some(Origin::Flag)))?;
    }
    let text = read_text(&args.trace, MAX_TRACE_FILE, "trace")?;
    let file = args.trace.display().to_string();
    let fail = |e: Result<roughcontact::ParamError, roughcontact::trace::TraceError>| match e {
        Ok(p) => CliError::Param(p, Some(Origin::Flag)),
        Err(t) => CliError::Input(format!("{file}: {}", t.render(FrontEnd::Cli))),
    };
    // a pixel size: the file is a height map
    if case.contains(roughcontact::Param::Pixel) {
        let r = report::surface_map_report(&case, &text).map_err(fail)?;
        let title = format!(
            "Spectrum of a {} x {} height map (h_rms {:.4} um)",
            r.map.rows,
            r.map.columns,
            r.spectrum.height_rms * 1e6
        );
        spectrum_files(args, &r.psd, &r.spectrum, &title)?;
        return output::emit(&r, args.format.format);
    }
    let r = report::surface_trace_report(&case, &text).map_err(fail)?;
    let title = format!(
        "The surface's spectrum from a trace of {} points (Abel's inversion; h_rms {:.4} um)",
        r.trace.points,
        r.spectrum.height_rms * 1e6
    );
    spectrum_files(args, &r.psd, &r.spectrum, &title)?;
    output::emit(&r, args.format.format)
}

/// `--psd` (the 2-D spectrum as CSV, what `persson --spectrum` reads) and `--plot`.
fn spectrum_files(
    args: &SurfaceArgs,
    psd: &roughcontact::spectrum::Spectrum,
    statistics: &roughcontact::spectrum::SpectrumStatistics,
    title: &str,
) -> Result<(), CliError> {
    if let Some(path) = &args.psd {
        let mut csv = String::from("q [rad/m],C [m^4]\n");
        for (q, c) in psd.q.iter().zip(&psd.c) {
            csv.push_str(&format!("{q:e},{c:e}\n"));
        }
        output::file::write_whole(path, csv.as_bytes())?;
    }
    if let Some(path) = &args.plot {
        let c = crate::figures::spectrum_chart(psd, statistics, title);
        match path.extension().and_then(|e| e.to_str()) {
            Some("csv") => crate::figures::chart::write_csv(&c, path)?,
            _ => crate::figures::chart::render(&c, path)?,
        }
    }
    Ok(())
}
