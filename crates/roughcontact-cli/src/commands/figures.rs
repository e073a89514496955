//! `roughcontact figures --out DIR`: every figure of the paper that shows computed results,
//! plus the Greenwood-Tripp comparison and the thermal validation, as SVG, PNG and CSV.

use std::path::PathBuf;

use clap::Args;

use crate::error::CliError;
use crate::figures;

/// Arguments of `roughcontact figures`.
#[derive(Debug, Args)]
pub struct FiguresArgs {
    /// Output directory (created if needed; required unless --list).
    #[arg(long, value_name = "DIR", required_unless_present = "list")]
    out: Option<PathBuf>,
    /// Only these figures (name prefixes, e.g. fig05,fig12); all by default.
    #[arg(long, value_delimiter = ',')]
    only: Vec<String>,
    /// Thermal data file for the validation figure (default: the 205 points shipped in
    /// the binary, data/nonconforming-vacuum-bahrami2004.csv).
    #[arg(long, value_name = "DATA.csv")]
    data: Option<PathBuf>,
    /// List the figures and exit.
    #[arg(long)]
    list: bool,
}

/// Runs the command.
pub fn run(args: &FiguresArgs) -> Result<(), CliError> {
    if args.list {
        let text: String = figures::FIGURES
            .iter()
            .map(|f| format!("{:<30} {}\n", f.name, f.about))
            .collect();
        return crate::output::write_stdout(&text);
    }
    crate::figures::chart::require_renderer("figures")?;
    if let Some(empty) = args.only.iter().find(|o| o.trim().is_empty()) {
        return Err(CliError::Input(format!(
            "--only: {empty:?} names no figure (give names or prefixes such as fig05,fig12; --list lists them)"
        )));
    }
    let out = args
        .out
        .as_ref()
        .ok_or_else(|| CliError::Input("--out is required".into()))?;
    let written = figures::write_figures(out, &args.only, args.data.clone())?;
    let text: String = written
        .iter()
        .map(|p| format!("{}\n", p.display()))
        .collect();
    crate::output::write_stdout(&text)
}
