//! `roughcontact compare`: one case with plastic asperities (the paper), elastic asperities
//! (Greenwood and Tripp) and no roughness (Hertz), side by side.

use std::path::PathBuf;

use clap::Args;
use roughcontact::case::Asperities;
use roughcontact::solver::Solution;
use serde_json::json;

use crate::case_input::{CaseArgs, SolverArgs};
use crate::commands::hertz::InputEcho;
use crate::commands::solve::{self, full_report_of, gt_groups};
use crate::error::CliError;
use crate::output::{self, Format, FormatArgs, Table};

/// Arguments of `roughcontact compare`.
#[derive(Debug, Args)]
pub struct CompareArgs {
    /// The case: needs the microhardness (plastic) and --summit-radius, --summit-density (elastic).
    #[command(flatten)]
    case: CaseArgs,
    #[command(flatten)]
    solver: SolverArgs,
    /// Write the three pressure profiles (and the separations) on a common radial grid as CSV.
    #[arg(long, value_name = "FILE.csv")]
    profile: Option<PathBuf>,
    #[command(flatten)]
    format: FormatArgs,
}

/// Linear interpolation of a profile column at `r` (0 beyond its last point).
fn at(s: &Solution, column: &[f64], r: f64) -> f64 {
    let rs = &s.profile.r;
    if r >= *rs.last().unwrap_or(&0.0) {
        return f64::NAN;
    }
    let k = rs.partition_point(|&x| x <= r).clamp(1, rs.len() - 1);
    let t = (r - rs[k - 1]) / (rs[k] - rs[k - 1]);
    column[k - 1] + t * (column[k] - column[k - 1])
}

/// Runs the command.
pub fn run(args: &CompareArgs) -> Result<(), CliError> {
    let spec = args.case.spec()?;
    // Each law sees only its own parameters.
    let mut plastic_spec = spec.clone();
    plastic_spec.summit_radius = None;
    plastic_spec.summit_density = None;
    let mut elastic_spec = spec.clone();
    elastic_spec.hardness = None;
    elastic_spec.vickers_c1 = None;
    elastic_spec.vickers_c2 = None;
    if spec.microhardness()?.is_none() {
        return Err(CliError::Input(
            "hardness is missing: compare needs the microhardness for the plastic model".into(),
        ));
    }
    let plastic_problem = plastic_spec.problem(Asperities::Plastic)?;
    let elastic_problem = elastic_spec.problem(Asperities::Elastic)?;
    let solver = args.solver.solver()?;
    let p = solver.solve(&plastic_problem)?;
    let e = solver.solve(&elastic_problem)?;
    let hz = *plastic_problem.hertz();
    let gt = gt_groups(&elastic_problem);
    if let Some(path) = &args.profile {
        let outer = p.convergence.domain_radius.min(e.convergence.domain_radius);
        let n = 201;
        let r: Vec<f64> = (0..n).map(|i| outer * i as f64 / (n - 1) as f64).collect();
        let col = |s: &Solution, c: &[f64]| r.iter().map(|&x| at(s, c, x)).collect::<Vec<f64>>();
        let (pp, ep) = (col(&p, &p.profile.pressure), col(&e, &e.profile.pressure));
        let (py, ey) = (
            col(&p, &p.profile.separation),
            col(&e, &e.profile.separation),
        );
        let hp: Vec<f64> = r.iter().map(|&x| hz.pressure(x)).collect();
        solve::write_profile_csv(
            path,
            &[
                ("r", "m", &r),
                ("hertz_pressure", "Pa", &hp),
                ("plastic_pressure", "Pa", &pp),
                ("elastic_pressure", "Pa", &ep),
                ("plastic_separation", "m", &py),
                ("elastic_separation", "m", &ey),
            ],
        )?;
    }
    match args.format.format {
        Format::Json => output::print_json(&json!({
            "command": "compare",
            "hertz": hz,
            "alpha": p.alpha,
            "tau": p.tau,
            "greenwood_tripp": gt.map(|g| json!({"alpha": g.alpha, "mu": g.mu})),
            "plastic": serde_json::to_value(full_report_of(
                InputEcho { load: plastic_problem.load(), contact: plastic_problem.contact().clone() },
                spec.microhardness()?, None, &p, Vec::new()))?,
            "elastic": serde_json::to_value(full_report_of(
                InputEcho { load: elastic_problem.load(), contact: elastic_problem.contact().clone() },
                None, gt, &e, Vec::new()))?,
            "relative_difference": {
                "max_pressure": e.max_pressure / p.max_pressure - 1.0,
                "macrocontact_radius": e.macrocontact_radius / p.macrocontact_radius - 1.0,
            },
        })),
        Format::Table => {
            let mut t = Table::new("Plastic (Bahrami et al. 2004) vs elastic (Greenwood-Tripp 1967) asperities vs Hertz");
            t.row(
                "alpha, tau",
                format!(
                    "{}, {}",
                    output::significant(p.alpha, 5),
                    output::significant(p.tau, 5)
                ),
            );
            if let Some(g) = gt {
                t.row("Greenwood-Tripp mu", output::significant(g.mu, 5));
            }
            t.gap()
                .row(
                    "",
                    format!(
                        "{:<15} {:<15} {:<15} {}",
                        "Hertz", "plastic", "elastic", "elastic/plastic - 1"
                    ),
                )
                .row(
                    "max pressure P0",
                    format!(
                        "{:<15} {:<15} {:<15} {:+.1} %",
                        output::pressure(hz.max_pressure),
                        output::pressure(p.max_pressure),
                        output::pressure(e.max_pressure),
                        100.0 * (e.max_pressure / p.max_pressure - 1.0)
                    ),
                )
                .row(
                    "macrocontact radius a_L",
                    format!(
                        "{:<15} {:<15} {:<15} {:+.1} %",
                        output::length(hz.contact_radius),
                        output::length(p.macrocontact_radius),
                        output::length(e.macrocontact_radius),
                        100.0 * (e.macrocontact_radius / p.macrocontact_radius - 1.0)
                    ),
                )
                .row(
                    "approach u0",
                    format!(
                        "{:<15} {:<15} {:<15}",
                        output::length(hz.approach),
                        output::length(p.approach),
                        output::length(e.approach)
                    ),
                )
                .row(
                    "real contact area",
                    format!(
                        "{:<15} {:<15} {:<15}",
                        output::area(std::f64::consts::PI * hz.contact_radius.powi(2)),
                        output::area(p.real_contact_area),
                        output::area(e.real_contact_area)
                    ),
                );
            print!("{}", t.render());
            Ok(())
        }
    }
}
