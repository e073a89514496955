//! `roughcontact thermal`: joint resistance (micro + macro), for one load or a load sweep.

use std::io::Write;
use std::path::PathBuf;

use clap::{Args, ValueEnum};
use roughcontact::case::CaseSpec;
use roughcontact::correlations;
use roughcontact::thermal::{self, ConductanceLaw, ThermalResistance};
use serde::Serialize;

use crate::case_input::{self, CaseArgs, SolverArgs};
use crate::commands::hertz::InputEcho;
use crate::commands::solve::{self, ApproxArgs};
use crate::error::CliError;
use crate::output::{self, Format, FormatArgs, Table};
use crate::ranges;

/// Mechanics under the thermal model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum, Default)]
pub enum ThermalModelArg {
    /// Full numerical model; R_s integrated over its pressure and separation profiles.
    #[default]
    Full,
    /// The thesis' compact model: R_s = 0.565 H* (sigma/m) / (k_s F), a_L by Eq. 26.
    Approx,
}

/// `--conductance-law`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum, Default)]
pub enum LawArg {
    /// h_s = 1.25 k_s (m/sigma) (P/H_mic)^0.95 (CMY correlation; default).
    #[default]
    Correlation,
    /// The exact CMY expression in the local separation.
    Exact,
}

/// Arguments of `roughcontact thermal`.
#[derive(Debug, Args)]
pub struct ThermalArgs {
    #[command(flatten)]
    case: CaseArgs,
    /// Mechanics to use.
    #[arg(long, value_enum, default_value_t = ThermalModelArg::Full)]
    model: ThermalModelArg,
    /// Local microcontact conductance law for the full model.
    #[arg(long, value_enum, default_value_t = LawArg::Correlation)]
    conductance_law: LawArg,
    #[command(flatten)]
    approx: ApproxArgs,
    #[command(flatten)]
    solver: SolverArgs,
    /// With a load range (--load 10N:10kN:log:30): write the CSV here instead of stdout.
    #[arg(long, short, value_name = "FILE.csv")]
    output: Option<PathBuf>,
    #[command(flatten)]
    format: FormatArgs,
}

#[derive(Serialize)]
struct ThermalReport {
    command: &'static str,
    model: &'static str,
    micro_resistance: f64,
    macro_resistance: f64,
    joint_resistance: f64,
    #[serde(flatten)]
    detail: ThermalResistance,
    mechanics: serde_json::Value,
}

/// One evaluation: the resistances and the mechanics report underneath.
fn evaluate(
    args: &ThermalArgs,
    spec: &CaseSpec,
    solver: &roughcontact::solver::Solver,
) -> Result<(ThermalResistance, serde_json::Value, Option<Table>), CliError> {
    let k_s = spec.effective_conductivity()?;
    let b = spec.body_radius()?;
    let load = spec.load()?;
    let contact = spec.contact(true)?;
    let hardness = spec.required_microhardness()?;
    let input = InputEcho {
        load,
        contact: contact.clone(),
    };
    match args.model {
        ThermalModelArg::Approx => {
            let options = args.approx.options(spec)?;
            let a = correlations::approximate_with(&contact, load, b, &options)?;
            let r = thermal::compact_from(&a, &contact, load, &hardness, k_s)?;
            let json = serde_json::to_value(solve::approx_report(input, &a))?;
            Ok((r, json, Some(solve::approx_table(&a, load))))
        }
        ThermalModelArg::Full => {
            let problem = case_input::plastic_problem(spec)?;
            let s = solver.solve(&problem)?;
            let law = match args.conductance_law {
                LawArg::Correlation => ConductanceLaw::Correlation,
                LawArg::Exact => ConductanceLaw::Exact,
            };
            let r = thermal::full(&s, &contact, k_s, b, law)?;
            let warnings = solve::full_warnings(&s, b);
            let json =
                serde_json::to_value(solve::full_report(input, Some(hardness), &s, warnings))?;
            Ok((r, json, Some(solve::summary_table(&problem, &s))))
        }
    }
}

/// Runs the command.
pub fn run(args: &ThermalArgs) -> Result<(), CliError> {
    let solver = args.solver.solver()?;
    let loads = match args.case.load.as_deref() {
        Some(text) if ranges::is_range(text) => Some(ranges::parse("--load", Some("load"), text)?),
        _ => None,
    };
    let Some(loads) = loads else {
        let spec = args.case.spec()?;
        let (r, mechanics, table) = evaluate(args, &spec, &solver)?;
        return match args.format.format {
            Format::Json => output::print_json(&ThermalReport {
                command: "thermal",
                model: model_name(args.model),
                micro_resistance: r.micro_resistance,
                macro_resistance: r.macro_resistance,
                joint_resistance: r.joint_resistance,
                detail: r,
                mechanics,
            }),
            Format::Table => {
                if let Some(t) = table {
                    print!("{}", t.render());
                }
                print!("{}", resistance_table(&r, args.model).render());
                Ok(())
            }
        };
    };
    // Load sweep: R_j(F) as CSV.
    let mut case = args.case.clone();
    case.load = None;
    let base = case.spec()?;
    let mut out: Box<dyn Write> = match &args.output {
        Some(path) => Box::new(std::io::BufWriter::new(
            std::fs::File::create(path)
                .map_err(|e| CliError::Other(format!("cannot write {}: {e}", path.display())))?,
        )),
        None => Box::new(std::io::BufWriter::new(std::io::stdout().lock())),
    };
    writeln!(out, "load [N],micro_resistance [K/W],macro_resistance [K/W],joint_resistance [K/W],macrocontact_radius [m],joint_conductance [W/m^2K],error")?;
    let mut failed = 0;
    for load in loads {
        let mut spec = base.clone();
        spec.load = Some(load);
        match evaluate(args, &spec, &solver) {
            Ok((r, _, _)) => writeln!(
                out,
                "{load:e},{:e},{:e},{:e},{:e},{:e},",
                r.micro_resistance,
                r.macro_resistance,
                r.joint_resistance,
                r.macrocontact_radius,
                r.joint_conductance
            )?,
            // Invalid input is the same at every load: stop.
            Err(e @ CliError::Input(_)) => return Err(e),
            // A point the model cannot answer: no numbers, the reason in its row.
            Err(e) => {
                failed += 1;
                eprintln!("warning: load {}: {e}", output::force(load));
                writeln!(out, "{load:e},,,,,,\"{}\"", e.to_string().replace('"', "'"))?;
            }
        }
    }
    out.flush()?;
    if failed > 0 {
        return Err(CliError::Solve(format!(
            "{failed} load(s) of the sweep have no answer (rows with an error column)"
        )));
    }
    Ok(())
}

fn model_name(m: ThermalModelArg) -> &'static str {
    match m {
        ThermalModelArg::Full => "full",
        ThermalModelArg::Approx => "approx",
    }
}

fn resistance_table(r: &ThermalResistance, model: ThermalModelArg) -> Table {
    let title = match model {
        ThermalModelArg::Full => {
            "Thermal joint resistance (vacuum), R_s from the full model's profiles"
        }
        ThermalModelArg::Approx => {
            "Thermal joint resistance (vacuum), compact model (Bahrami et al. 2004, Part 2)"
        }
    };
    let mut t = Table::new(format!("\n{title}"));
    t.row(
        "conductivity k_s",
        format!("{} W/(m K)", output::significant(r.conductivity, 5)),
    );
    if let Some(h) = r.effective_microhardness {
        t.row("effective microhardness H*", output::pressure(h));
    }
    t.row(
        "microcontact resistance R_s",
        format!("{} K/W", output::significant(r.micro_resistance, 5)),
    )
    .row(
        "macrocontact resistance R_L",
        format!("{} K/W", output::significant(r.macro_resistance, 5)),
    )
    .row(
        "joint resistance R_j",
        format!("{} K/W", output::significant(r.joint_resistance, 5)),
    )
    .row(
        "joint conductance h_j",
        format!(
            "{} W/(m^2 K)   (on A = {})",
            output::significant(r.joint_conductance, 5),
            output::area(r.conductance_area)
        ),
    );
    t
}
