//! `roughcontact validate thermal DATA.csv`: the thermal model against measured joint
//! resistances, per experimental programme and overall, for the compact model and the
//! full-model variant, and against the thesis' own model columns.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use clap::{Args, Subcommand};
use roughcontact::correlations::RadiusCorrelation;
use roughcontact::solver::{Problem, Solver};
use roughcontact::thermal::{self, ConductanceLaw};
use roughcontact::{EquivalentContact, Microhardness};
use serde::{Deserialize, Serialize};

use crate::error::CliError;
use crate::output::{self, Format, FormatArgs, Table};

/// `roughcontact validate ...`.
#[derive(Debug, Args)]
pub struct ValidateArgs {
    #[command(subcommand)]
    what: ValidateWhat,
}

#[derive(Debug, Subcommand)]
enum ValidateWhat {
    /// Thermal joint resistance against measurements (e.g. data/nonconforming-vacuum-bahrami2004.csv).
    Thermal(ThermalValidateArgs),
}

/// Arguments of `validate thermal`.
#[derive(Debug, Args)]
pub struct ThermalValidateArgs {
    /// The data file (columns as in data/README.md).
    #[arg(value_name = "DATA.csv")]
    data: PathBuf,
    #[command(flatten)]
    format: FormatArgs,
}

#[derive(Debug, Deserialize)]
struct Row {
    case_id: String,
    test: String,
    #[serde(rename = "E_eff_GPa")]
    modulus_gpa: f64,
    sigma_eff_um: f64,
    slope_eff: f64,
    rho_m: f64,
    #[serde(rename = "c1_GPa")]
    c1_gpa: f64,
    c2: f64,
    #[serde(rename = "k_s_W_mK")]
    k_s: f64,
    #[serde(rename = "b_L_mm")]
    b_l_mm: f64,
    #[serde(rename = "force_N")]
    force: f64,
    #[serde(rename = "R_exp_K_W")]
    r_exp: f64,
    #[serde(rename = "thesis_R_s_K_W")]
    thesis_rs: f64,
    #[serde(rename = "thesis_R_L_K_W")]
    thesis_rl: f64,
    #[serde(rename = "thesis_R_j_K_W")]
    thesis_rj: f64,
}

/// The experimental programme of a row, from the first word of its test label.
fn programme(test: &str) -> String {
    let first = test.split_whitespace().next().unwrap_or("");
    match first {
        "CC" => "Clausing and Chao",
        "FG" => "Fletcher and Gyorog",
        "McM&M" => "McMillan and Mikic",
        "M&R" => "Mikic and Rohsenow",
        "S&G" => "Smuda and Gyorog",
        other => other,
    }
    .to_string()
}

/// RMS and mean of relative errors.
#[derive(Debug, Default, Clone, Serialize)]
struct Stats {
    points: usize,
    rms_relative_error: f64,
    mean_relative_error: f64,
}

impl Stats {
    fn of(errors: &[f64]) -> Self {
        let n = errors.len();
        if n == 0 {
            return Self::default();
        }
        Self {
            points: n,
            rms_relative_error: (errors.iter().map(|e| e * e).sum::<f64>() / n as f64).sqrt(),
            mean_relative_error: errors.iter().sum::<f64>() / n as f64,
        }
    }
}

#[derive(Debug, Serialize)]
struct Group {
    programme: String,
    compact: Stats,
    full: Stats,
}

#[derive(Debug, Serialize)]
struct ThesisAgreement {
    micro_resistance: Stats,
    macro_resistance: Stats,
    joint_resistance: Stats,
}

/// One data row evaluated: measured and modelled joint resistances, K/W.
#[derive(Debug, Serialize)]
pub struct PointResult {
    case_id: String,
    programme: String,
    /// Measured R_j.
    pub measured: f64,
    /// Compact model's R_j.
    pub compact: f64,
    /// Full-model variant's R_j, if the full model solved the case.
    pub full: Option<f64>,
    full_error: Option<String>,
}

/// Every row of a thermal data file evaluated, with the compact model's relative
/// differences from the thesis columns (R_s, R_L, R_j; rows where they are 0 left out).
pub struct ThermalEvaluation {
    /// One per row, in file order.
    pub points: Vec<PointResult>,
    thesis: [Vec<f64>; 3],
}

/// Reads `path` (columns as in data/README.md) and evaluates every row with the compact
/// model (Eq. 26) and the full-model variant (CMY correlation) on `solver`.
pub fn evaluate_thermal_data(path: &Path, solver: &Solver) -> Result<ThermalEvaluation, CliError> {
    let mut reader = csv::Reader::from_path(path)
        .map_err(|e| CliError::Input(format!("cannot read {}: {e}", path.display())))?;
    let mut points = Vec::new();
    let (mut thesis_rs, mut thesis_rl, mut thesis_rj) = (Vec::new(), Vec::new(), Vec::new());
    for (line, record) in reader.deserialize::<Row>().enumerate() {
        let row = record
            .map_err(|e| CliError::Input(format!("{}: row {}: {e}", path.display(), line + 2)))?;
        let context = |e: roughcontact::ParamError| {
            CliError::Input(format!("{}: {}: {e}", path.display(), row.case_id))
        };
        let contact = EquivalentContact::new(
            row.modulus_gpa * 1e9,
            row.rho_m,
            row.sigma_eff_um * 1e-6,
            Some(row.slope_eff),
        )
        .map_err(context)?;
        let hardness = Microhardness::vickers(row.c1_gpa * 1e9, row.c2).map_err(context)?;
        let b = Some(row.b_l_mm * 1e-3);
        let compact = thermal::compact(
            &contact,
            row.force,
            &hardness,
            row.k_s,
            b,
            RadiusCorrelation::Eq26,
        )
        .map_err(context)?;
        let problem = Problem::plastic(contact.clone(), row.force, hardness).map_err(context)?;
        let (full, full_error) = match solver.solve(&problem) {
            Ok(s) => (
                Some(
                    thermal::full(&s, &contact, row.k_s, b, ConductanceLaw::Correlation)
                        .map_err(context)?
                        .joint_resistance,
                ),
                None,
            ),
            Err(e) => (None, Some(e.to_string())),
        };
        let rel = |ours: f64, theirs: f64| (theirs != 0.0).then(|| ours / theirs - 1.0);
        thesis_rs.extend(rel(compact.micro_resistance, row.thesis_rs));
        thesis_rl.extend(rel(compact.macro_resistance, row.thesis_rl));
        thesis_rj.extend(rel(compact.joint_resistance, row.thesis_rj));
        points.push(PointResult {
            case_id: row.case_id.clone(),
            programme: programme(&row.test),
            measured: row.r_exp,
            compact: compact.joint_resistance,
            full,
            full_error,
        });
    }
    Ok(ThermalEvaluation {
        points,
        thesis: [thesis_rs, thesis_rl, thesis_rj],
    })
}

#[derive(Debug, Serialize)]
struct Report {
    command: &'static str,
    data: String,
    overall: Group,
    programmes: Vec<Group>,
    /// Compact model vs the thesis' tabulated model (rounded to about two decimals).
    thesis_agreement: ThesisAgreement,
    points: Vec<PointResult>,
}

/// Runs the command.
pub fn run(args: &ValidateArgs) -> Result<(), CliError> {
    match &args.what {
        ValidateWhat::Thermal(a) => thermal_validation(a),
    }
}

fn thermal_validation(args: &ThermalValidateArgs) -> Result<(), CliError> {
    let ThermalEvaluation {
        points,
        thesis: [thesis_rs, thesis_rl, thesis_rj],
    } = evaluate_thermal_data(&args.data, &Solver::default())?;
    if points.is_empty() {
        return Err(CliError::Input(format!(
            "{}: no data rows",
            args.data.display()
        )));
    }
    let group = |name: &str, pts: &[&PointResult]| Group {
        programme: name.to_string(),
        compact: Stats::of(
            &pts.iter()
                .map(|p| p.compact / p.measured - 1.0)
                .collect::<Vec<_>>(),
        ),
        full: Stats::of(
            &pts.iter()
                .filter_map(|p| p.full.map(|f| f / p.measured - 1.0))
                .collect::<Vec<_>>(),
        ),
    };
    let mut by: BTreeMap<String, Vec<&PointResult>> = BTreeMap::new();
    for p in &points {
        by.entry(p.programme.clone()).or_default().push(p);
    }
    let programmes: Vec<Group> = by.iter().map(|(name, pts)| group(name, pts)).collect();
    let all: Vec<&PointResult> = points.iter().collect();
    let report = Report {
        command: "validate thermal",
        data: args.data.display().to_string(),
        overall: group("all", &all),
        programmes,
        thesis_agreement: ThesisAgreement {
            micro_resistance: Stats::of(&thesis_rs),
            macro_resistance: Stats::of(&thesis_rl),
            joint_resistance: Stats::of(&thesis_rj),
        },
        points,
    };
    match args.format.format {
        Format::Json => output::print_json(&report),
        Format::Table => {
            println!(
                "Thermal joint resistance vs measurements ({} points, {})",
                report.overall.compact.points, report.data
            );
            println!("relative error = model / measured - 1; compact = thesis model (Eq. 26, compact R_s); full = full mechanics, R_s integrated (CMY correlation)\n");
            println!(
                "  {:<22} {:>6} {:>14} {:>14} {:>14} {:>14}",
                "programme", "points", "compact RMS", "compact mean", "full RMS", "full mean"
            );
            let pct = |x: f64| format!("{:.1} %", 100.0 * x);
            let line = |g: &Group| {
                println!(
                    "  {:<22} {:>6} {:>14} {:>14} {:>14} {:>14}",
                    g.programme,
                    g.compact.points,
                    pct(g.compact.rms_relative_error),
                    pct(g.compact.mean_relative_error),
                    pct(g.full.rms_relative_error),
                    pct(g.full.mean_relative_error)
                );
            };
            report.programmes.iter().for_each(line);
            line(&report.overall);
            let failed: Vec<&PointResult> =
                report.points.iter().filter(|p| p.full.is_none()).collect();
            if !failed.is_empty() {
                println!("\n  full model not solved for {} points:", failed.len());
                for p in failed {
                    println!(
                        "    {}: {}",
                        p.case_id,
                        p.full_error.as_deref().unwrap_or("")
                    );
                }
            }
            let mut t = Table::new("\nCompact model vs the thesis' own model columns (RMS relative difference; the columns are\nrounded to about two decimals, and every row agrees within that rounding, see the tests)");
            let a = &report.thesis_agreement;
            t.row("R_s", pct(a.micro_resistance.rms_relative_error))
                .row("R_L", pct(a.macro_resistance.rms_relative_error))
                .row("R_j", pct(a.joint_resistance.rms_relative_error));
            print!("{}", t.render());
            Ok(())
        }
    }
}
