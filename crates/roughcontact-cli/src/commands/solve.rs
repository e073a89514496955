//! `roughcontact solve`: the full numerical model for one case.

use std::io::Write;
use std::path::{Path, PathBuf};

use clap::{Args, ValueEnum};
use roughcontact::solver::{Convergence, Profile, Solution};
use roughcontact::{HertzContact, Microhardness};
use serde::Serialize;

use crate::case_input::{self, CaseArgs, SolverArgs};
use crate::commands::hertz::InputEcho;
use crate::error::CliError;
use crate::output::{self, Format, FormatArgs, Table};

/// Which model answers.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum, Default)]
pub enum Model {
    /// The full numerical model (Eqs. 6, 8, 10, 11, 14, 15).
    #[default]
    Full,
}

/// Arguments of `roughcontact solve`.
#[derive(Debug, Args)]
pub struct SolveArgs {
    #[command(flatten)]
    case: CaseArgs,
    /// Model to use.
    #[arg(long, value_enum, default_value_t = Model::Full)]
    model: Model,
    #[command(flatten)]
    solver: SolverArgs,
    /// Write the radial profiles as CSV (header names each column and its unit).
    #[arg(long, value_name = "FILE.csv")]
    profile: Option<PathBuf>,
    #[command(flatten)]
    format: FormatArgs,
}

#[derive(Serialize)]
struct SolveReport<'a> {
    command: &'static str,
    model: &'static str,
    asperity_model: &'static str,
    input: InputEcho,
    hardness: Option<Microhardness>,
    alpha: f64,
    tau: f64,
    hertz: HertzContact,
    max_pressure: f64,
    macrocontact_radius: f64,
    approach: f64,
    load: f64,
    real_contact_area: f64,
    microcontact_count: Option<f64>,
    max_pressure_ratio: f64,
    macrocontact_radius_ratio: f64,
    iterations: usize,
    residual: f64,
    load_error: f64,
    convergence: &'a Convergence,
    notes: &'a [String],
    profile: &'a Profile,
}

/// Runs the command.
pub fn run(args: &SolveArgs) -> Result<(), CliError> {
    let spec = args.case.spec()?;
    let problem = case_input::plastic_problem(&spec)?;
    let solver = args.solver.solver()?;
    let solution = solver.solve(&problem)?;
    if let Some(path) = &args.profile {
        write_profile_csv(path, &solution.profile)?;
    }
    let hardness = spec.microhardness()?;
    match args.format.format {
        Format::Json => output::print_json(&SolveReport {
            command: "solve",
            model: "full",
            asperity_model: "plastic",
            input: InputEcho {
                load: problem.load(),
                contact: problem.contact().clone(),
            },
            hardness,
            alpha: solution.alpha,
            tau: solution.tau,
            hertz: solution.hertz,
            max_pressure: solution.max_pressure,
            macrocontact_radius: solution.macrocontact_radius,
            approach: solution.approach,
            load: solution.load,
            real_contact_area: solution.real_contact_area,
            microcontact_count: solution.microcontact_count,
            max_pressure_ratio: solution.max_pressure_ratio,
            macrocontact_radius_ratio: solution.macrocontact_radius_ratio,
            iterations: solution.convergence.iterations,
            residual: solution.convergence.residual,
            load_error: solution.convergence.load_error,
            convergence: &solution.convergence,
            notes: &solution.notes,
            profile: &solution.profile,
        }),
        Format::Table => {
            print!("{}", summary_table(&problem, &solution).render());
            for n in &solution.notes {
                eprintln!("note: {n}");
            }
            Ok(())
        }
    }
}

/// The readable summary of a full-model solution.
pub fn summary_table(problem: &roughcontact::solver::Problem, s: &Solution) -> Table {
    let c = problem.contact();
    let mut t = Table::new("Rough sphere-flat contact, full model (Bahrami et al. 2004)");
    t.row("load F", output::force(problem.load()))
        .row("effective modulus E'", output::pressure(c.modulus()))
        .row("equivalent radius rho", output::length(c.radius()))
        .row("roughness sigma", output::length(c.roughness()))
        .row("slope m", output::significant(c.slope(), 4))
        .row(
            "alpha, tau (Eqs. 22, 23)",
            format!(
                "{}, {}",
                output::significant(s.alpha, 5),
                output::significant(s.tau, 5)
            ),
        )
        .gap()
        .row(
            "max pressure P0",
            format!(
                "{}   (P0/P0_Hz = {})",
                output::pressure(s.max_pressure),
                output::significant(s.max_pressure_ratio, 5)
            ),
        )
        .row(
            "macrocontact radius a_L",
            format!(
                "{}   (a_L/a_Hz = {})",
                output::length(s.macrocontact_radius),
                output::significant(s.macrocontact_radius_ratio, 5)
            ),
        )
        .row(
            "approach u0 (Eq. 7)",
            format!("{}   (from the mean plane)", output::length(s.approach)),
        )
        .row(
            "Hertz P0_Hz, a_Hz",
            format!(
                "{}, {}",
                output::pressure(s.hertz.max_pressure),
                output::length(s.hertz.contact_radius)
            ),
        );
    if let Some(count) = s.microcontact_count {
        t.row("real contact area", output::area(s.real_contact_area))
            .row("microcontacts", output::significant(count, 4));
    }
    t.gap()
        .row(
            "load recovered",
            format!(
                "{}   (relative error {:.1e})",
                output::force(s.load),
                s.convergence.load_error
            ),
        )
        .row(
            "iterations, residual",
            format!(
                "{} ({} factorisations), {:.1e}   ({} rings to {})",
                s.convergence.iterations,
                s.convergence.factorizations,
                s.convergence.residual,
                s.convergence.grid_points,
                output::length(s.convergence.domain_radius)
            ),
        );
    t
}

/// Writes the profiles as CSV: one column per quantity, header `name [unit]`.
pub fn write_profile_csv(path: &Path, profile: &Profile) -> Result<(), CliError> {
    let open = || std::fs::File::create(path);
    let file =
        open().map_err(|e| CliError::Other(format!("cannot write {}: {e}", path.display())))?;
    let mut w = std::io::BufWriter::new(file);
    let columns = profile.columns();
    let header: Vec<String> = columns
        .iter()
        .map(|(n, u, _)| format!("{n} [{u}]"))
        .collect();
    writeln!(w, "{}", header.join(","))?;
    for i in 0..profile.len() {
        let row: Vec<String> = columns
            .iter()
            .map(|(_, _, v)| {
                if v[i].is_finite() {
                    format!("{:e}", v[i])
                } else {
                    String::new()
                }
            })
            .collect();
        writeln!(w, "{}", row.join(","))?;
    }
    w.flush()?;
    Ok(())
}
