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
use roughcontact::params::FrontEnd;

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

/// The subcommands: one per registered command ([`roughcontact::registry::COMMANDS`]),
/// each with its help from there; `tests` below holds the two lists equal.
#[derive(Debug, Subcommand)]
enum Command {
    #[command(about = roughcontact::registry::help("hertz", FrontEnd::Cli))]
    Hertz(commands::hertz::HertzArgs),
    #[command(about = roughcontact::registry::help("solve", FrontEnd::Cli))]
    Solve(commands::solve::SolveArgs),
    #[command(about = roughcontact::registry::help("compare", FrontEnd::Cli))]
    Compare(commands::compare::CompareArgs),
    #[command(about = roughcontact::registry::help("figures", FrontEnd::Cli))]
    Figures(commands::figures::FiguresArgs),
    #[command(about = roughcontact::registry::help("thermal", FrontEnd::Cli))]
    Thermal(commands::thermal::ThermalArgs),
    #[command(about = roughcontact::registry::help("export", FrontEnd::Cli))]
    Export(commands::export::ExportArgs),
    #[command(about = roughcontact::registry::help("sweep", FrontEnd::Cli))]
    Sweep(commands::sweep::SweepArgs),
    #[command(about = roughcontact::registry::help("gas", FrontEnd::Cli))]
    Gas(commands::gas::GasArgs),
    #[command(about = roughcontact::registry::help("materials", FrontEnd::Cli))]
    Materials(commands::materials::MaterialsArgs),
    #[command(about = roughcontact::registry::help("surface", FrontEnd::Cli))]
    Surface(commands::surface::SurfaceArgs),
    #[command(about = roughcontact::registry::help("uncertainty", FrontEnd::Cli))]
    Uncertainty(commands::uncertainty::UncertaintyArgs),
    #[command(about = roughcontact::registry::help("deterministic", FrontEnd::Cli))]
    Deterministic(commands::deterministic::DeterministicArgs),
    #[command(about = roughcontact::registry::help("persson", FrontEnd::Cli))]
    Persson(commands::persson::PerssonArgs),
    #[command(about = roughcontact::registry::help("calibrate", FrontEnd::Cli))]
    Calibrate(commands::calibrate::CalibrateArgs),
    #[command(about = roughcontact::registry::help("fit", FrontEnd::Cli))]
    Fit(commands::fit::FitArgs),
    #[command(about = roughcontact::registry::help("validate", FrontEnd::Cli))]
    Validate(commands::validate::ValidateArgs),
    #[cfg(feature = "serve")]
    #[command(about = roughcontact::registry::help("serve", FrontEnd::Cli))]
    Serve(serve::ServeArgs),
    #[command(about = roughcontact::registry::help("schema", FrontEnd::Cli))]
    Schema(commands::schema::SchemaArgs),
    #[command(about = roughcontact::registry::help("completions", FrontEnd::Cli))]
    Completions(commands::shell::CompletionsArgs),
    #[command(about = roughcontact::registry::help("man", FrontEnd::Cli))]
    Man(commands::shell::ManArgs),
}

fn run(cli: Cli) -> Result<(), CliError> {
    match cli.command {
        Command::Hertz(args) => commands::hertz::run(&args),
        Command::Solve(args) => commands::solve::run(&args),
        Command::Thermal(args) => commands::thermal::run(&args),
        Command::Export(args) => commands::export::run(&args),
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
        Command::Persson(args) => commands::persson::run(&args),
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

#[cfg(test)]
mod tests {
    use super::*;

    /// The CLI has exactly the registered commands (`serve` only in a build with it), in
    /// the registry's order, each with the registry's help line.
    #[test]
    fn the_subcommands_are_the_registry() {
        let cli = Cli::command();
        let got: Vec<(String, String)> = cli
            .get_subcommands()
            .map(|c| {
                let about = c.get_about().map(|a| a.to_string()).unwrap_or_default();
                (c.get_name().to_string(), about)
            })
            .collect();
        let want: Vec<(String, String)> = roughcontact::registry::COMMANDS
            .iter()
            .filter(|e| cfg!(feature = "serve") || e.name != "serve")
            .map(|e| (e.name.to_string(), (e.help)().render(FrontEnd::Cli)))
            .collect();
        assert_eq!(got, want);
    }
}
