//! `roughcontact`: command-line interface to the rough sphere-flat contact models.
//!
//! Thin by design: parse arguments into typed options, call the library, print.
//! Exit codes: 0 success, 2 invalid input, 3 solver did not converge, 1 other errors.

mod case_input;
mod commands;
mod datasets;
mod error;
mod figures;
mod output;
mod ranges;
#[cfg(feature = "serve")]
mod serve;

use std::process::ExitCode;

use clap::{CommandFactory, Parser, Subcommand};

use crate::error::{CliError, EXIT_OTHER};

/// Contact mechanics and thermal contact resistance of rough sphere-flat contacts
/// (Bahrami, Culham, Yovanovich and Schneider 2004).
///
/// Numbers are SI or carry a unit: 25mm, 1.41um, 112.1GPa, 50N.
#[derive(Debug, Parser)]
#[command(name = "roughcontact", version = version(), about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

/// `roughcontact --version`: the release, the commit it was built from (build.rs), the
/// JSON outputs' schema version and the optional parts built in.
fn version() -> String {
    let mut parts = Vec::new();
    if cfg!(feature = "figures") {
        parts.push("figures");
    }
    if cfg!(feature = "serve") {
        parts.push("serve");
    }
    format!(
        "{} (commit {}, JSON schema_version {}, features: {})",
        env!("CARGO_PKG_VERSION"),
        env!("ROUGHCONTACT_COMMIT"),
        roughcontact::schema::SCHEMA_VERSION,
        if parts.is_empty() {
            "none".to_string()
        } else {
            parts.join(", ")
        }
    )
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Smooth (Hertz) contact: a_Hz, P0_Hz, approach, alpha and tau.
    Hertz(commands::hertz::HertzArgs),
    /// Rough contact: pressure, macrocontact radius, microcontacts (full model).
    Solve(commands::solve::SolveArgs),
    /// Plastic vs elastic-plastic (Jackson-Green) vs elastic (Greenwood-Tripp) asperities vs Hertz for one case.
    Compare(commands::compare::CompareArgs),
    /// Write the paper's figures (SVG, PNG and CSV) computed by this tool.
    Figures(commands::figures::FiguresArgs),
    /// Thermal joint resistance in a vacuum (micro + macro), one load or a load range.
    Thermal(commands::thermal::ThermalArgs),
    /// Parametric study: the full model over a grid of alpha, tau, E'/H_mic or of loads.
    Sweep(commands::sweep::SweepArgs),
    /// A gas's properties at a temperature (and mean free path at a pressure).
    Gas(commands::gas::GasArgs),
    /// The materials library: names for --material1/--material2 and their values' sources.
    Materials(commands::materials::MaterialsArgs),
    /// Roughness sigma and slope m of a measured profile (form removed, waviness filtered).
    Surface(commands::surface::SurfaceArgs),
    /// Error bars: statistics and Sobol' indices of thermal or solve over input distributions.
    Uncertainty(commands::uncertainty::UncertaintyArgs),
    /// The rough sphere on realised surfaces (boundary elements) beside the full model.
    Deterministic(commands::deterministic::DeterministicArgs),
    /// Fit inputs to your own measurements: MAP, posterior, predictions with bands.
    Calibrate(commands::calibrate::CalibrateArgs),
    /// Refit Eqs. (24), (26) and the improved correlation to a sweep.
    Fit(commands::fit::FitArgs),
    /// Check a model against measurements (validate thermal DATA.csv).
    Validate(commands::validate::ValidateArgs),
    /// A calculator in the browser and a JSON API on 127.0.0.1 (default port 8787).
    #[cfg(feature = "serve")]
    Serve(serve::ServeArgs),
    /// The JSON Schemas of the outputs (each with its schema_version).
    Schema(commands::schema::SchemaArgs),
    /// Shell completions: roughcontact completions bash|zsh|fish|powershell|elvish.
    Completions(commands::shell::CompletionsArgs),
    /// The man pages (roff), generated from the same definitions as the flags.
    Man(commands::shell::ManArgs),
}

fn run(cli: Cli) -> Result<(), CliError> {
    match cli.command {
        Command::Hertz(args) => commands::hertz::run(&args),
        Command::Solve(args) => commands::solve::run(&args),
        Command::Thermal(args) => commands::thermal::run(&args),
        Command::Compare(args) => commands::compare::run(&args),
        Command::Figures(args) => commands::figures::run(&args),
        Command::Validate(args) => commands::validate::run(&args),
        Command::Sweep(args) => commands::sweep::run(&args),
        Command::Fit(args) => commands::fit::run(&args),
        Command::Calibrate(args) => commands::calibrate::run(&args),
        Command::Gas(args) => commands::gas::run(&args),
        Command::Surface(args) => commands::surface::run(&args),
        Command::Materials(args) => commands::materials::run(&args),
        Command::Uncertainty(args) => commands::uncertainty::run(&args),
        Command::Deterministic(args) => commands::deterministic::run(&args),
        #[cfg(feature = "serve")]
        Command::Serve(args) => serve::run(&args),
        Command::Schema(args) => commands::schema::run(&args),
        Command::Completions(args) => commands::shell::completions(&args, Cli::command()),
        Command::Man(args) => commands::shell::man(&args, Cli::command()),
    }
}

fn main() -> ExitCode {
    // A bug must never print a stack trace at the user: say what happened, in one line.
    std::panic::set_hook(Box::new(|info| {
        output::stderr_line(&format!("internal error (please report): {info}"));
    }));
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        // help and version go to stdout: a failed write is an error, not a success
        Err(e)
            if matches!(
                e.kind(),
                clap::error::ErrorKind::DisplayHelp | clap::error::ErrorKind::DisplayVersion
            ) =>
        {
            use std::io::Write as _;
            let written = e.print().and_then(|()| std::io::stdout().flush());
            return match written {
                Ok(()) => ExitCode::SUCCESS,
                Err(err) if err.kind() == std::io::ErrorKind::BrokenPipe => {
                    ExitCode::from(CliError::Quiet.exit_code())
                }
                Err(err) => {
                    output::stderr_line(&format!("error: cannot write to stdout: {err}"));
                    ExitCode::from(EXIT_OTHER)
                }
            };
        }
        Err(e) => e.exit(),
    };
    // a closed stdout (`>&-`) loses every write without an error: say so before any work
    // (and before a file opened later could take its descriptor)
    if !output::file::stdout_is_open() {
        output::stderr_line(
            "error: stdout is closed, so the output would be lost: redirect it to a file \
             (or to /dev/null to discard it)",
        );
        return ExitCode::from(EXIT_OTHER);
    }
    match std::panic::catch_unwind(|| run(cli)) {
        Ok(Ok(())) => ExitCode::SUCCESS,
        // stdout went away (a closed pipe): nothing to say
        Ok(Err(CliError::Quiet)) => ExitCode::from(CliError::Quiet.exit_code()),
        Ok(Err(e)) => {
            output::stderr_line(&format!("error: {e}"));
            ExitCode::from(e.exit_code())
        }
        Err(_) => ExitCode::from(EXIT_OTHER),
    }
}
