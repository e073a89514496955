//! `roughcontact persson`: Persson's theory on a surface's spectrum (the case's
//! self-affine model, measured height maps or a PSD file) at a nominal pressure or a range
//! (`--pressure 1kPa:10MPa:log:31`): A/A0, the mean separation, the stiffness and, with a
//! conductivity, the conductance.

use std::path::PathBuf;

use clap::Args;
use roughcontact::report;
use roughcontact::{Key, Param};

use crate::case_input::{self, PerssonCase};
use crate::error::{AtCase, CliError};
use crate::figures;
use crate::output::{self, FormatArgs};

/// Arguments of `roughcontact persson`.
#[derive(Debug, Args)]
pub struct PerssonArgs {
    #[command(flatten)]
    case: PerssonCase,
    /// A measured height map instead of the self-affine model: a matrix of heights, one
    /// row per line, with --pixel (and --z-unit); given twice, the two bodies' maps (the
    /// sum surface's spectrum is the sum of theirs).
    #[arg(long, value_name = "MAP.csv", action = clap::ArgAction::Append)]
    height_map: Vec<PathBuf>,
    /// A spectrum instead: a CSV of q (rad/m) and C(q) (m^4, Persson's isotropic 2-D
    /// PSD), one sample a line, increasing q (a header line is skipped).
    #[arg(long, value_name = "PSD.csv", conflicts_with = "height_map")]
    spectrum: Option<PathBuf>,
    /// Plot A/A0 and u/h_rms against the pressure, log-log (.svg, .png, or .csv for the
    /// data).
    #[arg(long, value_name = "FILE")]
    plot: Option<PathBuf>,
    #[command(flatten)]
    format: FormatArgs,
}

/// Most bytes of a spectrum file.
const MAX_SPECTRUM_FILE: u64 = 64 << 20;

/// The samples of a spectrum file: `q, C` a line, a first line that is not numbers
/// skipped.
fn read_spectrum(path: &std::path::Path) -> Result<roughcontact::spectrum::Spectrum, CliError> {
    let text = case_input::read_resumed(path, MAX_SPECTRUM_FILE, "spectrum")?;
    let (mut q, mut c) = (Vec::new(), Vec::new());
    for (i, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let cells: Vec<&str> = line
            .split([',', ';', '\t', ' '])
            .filter(|s| !s.is_empty())
            .collect();
        let numbers: Option<Vec<f64>> = cells.iter().map(|s| s.parse::<f64>().ok()).collect();
        match numbers {
            Some(v) if v.len() == 2 => {
                q.push(v[0]);
                c.push(v[1]);
            }
            None if q.is_empty() && i == 0 => continue,
            _ => {
                return Err(CliError::Input(format!(
                    "{}: line {}: expected two numbers, q (rad/m) and C (m^4), got {line:?}",
                    path.display(),
                    i + 1
                )))
            }
        }
    }
    roughcontact::spectrum::Spectrum::new(q, c).map_err(|e| {
        CliError::Input(format!(
            "{}: {}",
            path.display(),
            e.render(roughcontact::FrontEnd::Cli)
        ))
    })
}

/// Runs the command.
pub fn run(args: &PerssonArgs) -> Result<(), CliError> {
    // a range of nominal pressures is run here, not read by the case
    let (case, pressures) = args.case.spec_with_range(Key::effective(Param::Pressure))?;
    let maps = args
        .height_map
        .iter()
        .map(|p| case_input::read_height_map(p, &case, "--height-map"))
        .collect::<Result<Vec<_>, _>>()?;
    let samples = args.spectrum.as_deref().map(read_spectrum).transpose()?;
    let refs: Vec<&roughcontact::heightmap::HeightMap> = maps.iter().collect();
    let r = report::persson(&case, pressures.as_deref(), &refs, samples).at(&case)?;
    if let Some(path) = &args.plot {
        let c = figures::persson_chart(&r).ok_or_else(|| {
            CliError::Input(
                "--plot: plots a range of pressures (--pressure 1kPa:10MPa:log:31)".into(),
            )
        })?;
        match path.extension().and_then(|e| e.to_str()) {
            Some("csv") => figures::chart::write_csv(&c, path)?,
            _ => figures::chart::render(&c, path)?,
        }
    }
    output::emit(&r, args.format.format)
}
