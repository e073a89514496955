//! `roughcontact solve`: the full numerical model, the approximate model, or both.

use std::io::Write;
use std::path::{Path, PathBuf};

use clap::{Args, ValueEnum};
use roughcontact::correlations::{self, ApproxSolution, RadiusCorrelation};
use roughcontact::solver::{Convergence, Problem, Profile, Solution};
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
    /// The approximate model: correlations and general profile (Eqs. 17-32).
    Approx,
    /// Both, side by side, with their relative differences.
    Both,
}

/// `--radius-correlation`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum, Default)]
pub enum RadiusCorrelationArg {
    /// Eq. (26): a_L'(alpha, tau) (default; used by the thermal model, Part 2).
    #[default]
    Eq26,
    /// Eq. (25): a_L'(P0') with P0' from Eq. (24).
    Eq25,
}

impl From<RadiusCorrelationArg> for RadiusCorrelation {
    fn from(a: RadiusCorrelationArg) -> Self {
        match a {
            RadiusCorrelationArg::Eq26 => RadiusCorrelation::Eq26,
            RadiusCorrelationArg::Eq25 => RadiusCorrelation::Eq25,
        }
    }
}

/// `--correlation`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum, Default)]
pub enum CorrelationArg {
    /// The paper's Eqs. (24)-(26) (default).
    #[default]
    Paper,
    /// The improved correlation in (alpha, H_mic/P0_Hz); needs the microhardness.
    Improved,
}

/// Options of the approximate model.
#[derive(Debug, Clone, Args)]
pub struct ApproxArgs {
    /// Correlation for the macrocontact radius with the paper's correlations.
    #[arg(long, value_enum, default_value_t = RadiusCorrelationArg::Eq26, help_heading = "Approximate model")]
    pub radius_correlation: RadiusCorrelationArg,
    /// Correlations for P0' and a_L'.
    #[arg(long, value_enum, default_value_t = CorrelationArg::Paper, help_heading = "Approximate model")]
    pub correlation: CorrelationArg,
}

impl ApproxArgs {
    /// The approximate model's options for a case.
    pub fn options(
        &self,
        spec: &roughcontact::case::CaseSpec,
    ) -> Result<correlations::ApproxOptions, CliError> {
        Ok(spec.approx_options(
            self.radius_correlation.into(),
            self.correlation == CorrelationArg::Improved,
        )?)
    }
}

/// Arguments of `roughcontact solve`.
#[derive(Debug, Args)]
pub struct SolveArgs {
    #[command(flatten)]
    case: CaseArgs,
    /// Model to use.
    #[arg(long, value_enum, default_value_t = Model::Full)]
    model: Model,
    /// Asperity model of the full model.
    #[arg(long, value_enum, default_value_t = case_input::AsperityArg::Plastic)]
    asperity_model: case_input::AsperityArg,
    #[command(flatten)]
    approx: ApproxArgs,
    #[command(flatten)]
    solver: SolverArgs,
    /// Write the radial profiles as CSV (header names each column and its unit).
    #[arg(long, value_name = "FILE.csv")]
    profile: Option<PathBuf>,
    /// Plot the pressure against Hertz, a_L marked (.svg or .png).
    #[arg(long, value_name = "FILE.svg|.png")]
    plot: Option<PathBuf>,
    #[command(flatten)]
    format: FormatArgs,
}

/// JSON of the full model.
#[derive(Serialize)]
pub struct FullReport<'a> {
    command: &'static str,
    model: &'static str,
    asperity_model: &'static str,
    input: InputEcho,
    hardness: Option<Microhardness>,
    /// Greenwood and Tripp's groups (elastic model).
    greenwood_tripp: Option<GreenwoodTripp>,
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
    warnings: Vec<String>,
    notes: &'a [String],
    profile: &'a Profile,
}

/// JSON of the approximate model: the full model's keys plus gamma, critical_load,
/// regime, warnings.
#[derive(Serialize)]
pub struct ApproxReport<'a> {
    command: &'static str,
    model: &'static str,
    input: InputEcho,
    alpha: f64,
    tau: f64,
    hertz: HertzContact,
    max_pressure: f64,
    macrocontact_radius: f64,
    /// The approximate model does not give the approach.
    approach: Option<f64>,
    load: f64,
    max_pressure_ratio: f64,
    macrocontact_radius_ratio: f64,
    gamma: f64,
    uniform_pressure: f64,
    radius_correlation: RadiusCorrelation,
    correlations: correlations::CorrelationSet,
    body_radius: Option<f64>,
    critical_load: Option<f64>,
    critical_load_eq29: Option<f64>,
    regime: correlations::Regime,
    flatness: Option<correlations::FlatnessCriterion>,
    warnings: Vec<String>,
    profile: &'a correlations::ApproxProfile,
}

/// Greenwood and Tripp's dimensionless groups.
#[derive(Serialize, Clone, Copy)]
pub struct GreenwoodTripp {
    /// Their alpha (the paper's, Eq. 22).
    pub alpha: f64,
    /// mu = (8/3) eta sigma sqrt(2 rho beta).
    pub mu: f64,
}

#[derive(Serialize)]
struct Differences {
    max_pressure: f64,
    macrocontact_radius: f64,
}

#[derive(Serialize)]
struct BothReport<'a> {
    command: &'static str,
    model: &'static str,
    full: FullReport<'a>,
    approx: ApproxReport<'a>,
    /// approx / full - 1.
    relative_difference: Differences,
}

/// Runs the command.
pub fn run(args: &SolveArgs) -> Result<(), CliError> {
    let spec = args.case.spec()?;
    let contact = spec.contact(true)?;
    let load = spec.load()?;
    let hardness = spec.microhardness()?;
    let body_radius = spec
        .body_radius
        .map(|b| roughcontact::check::positive("body_radius", b))
        .transpose()?;
    let input = || InputEcho {
        load,
        contact: contact.clone(),
    };
    let approx = || -> Result<ApproxSolution, CliError> {
        Ok(spec.approximate(&args.approx.options(&spec)?)?)
    };
    if args.asperity_model == case_input::AsperityArg::Elastic && args.model != Model::Full {
        return Err(CliError::Input(
            "the approximate model's correlations are for plastic asperities: use --model full with --asperity-model elastic".into(),
        ));
    }
    let full = || -> Result<(Problem, Solution), CliError> {
        let problem = spec.problem(args.asperity_model.into())?;
        let solution = args.solver.solver()?.solve(&problem)?;
        Ok((problem, solution))
    };
    match args.model {
        Model::Full => {
            let (problem, s) = full()?;
            if let Some(path) = &args.profile {
                write_profile_csv(path, &s.profile.columns())?;
            }
            if let Some(path) = &args.plot {
                crate::figures::chart::render(
                    &crate::figures::pressure_chart(&s, "Pressure distribution, full model"),
                    path,
                )?;
            }
            let warnings = full_warnings(&s, body_radius);
            let gt = gt_groups(&problem);
            match args.format.format {
                Format::Json => {
                    output::print_json(&full_report_of(input(), hardness, gt, &s, warnings))
                }
                Format::Table => {
                    let mut t = summary_table(&problem, &s);
                    if let Some(g) = gt {
                        t.row(
                            "asperities",
                            format!(
                                "elastic (Greenwood-Tripp), alpha = {}, mu = {}",
                                output::significant(g.alpha, 5),
                                output::significant(g.mu, 5)
                            ),
                        );
                    }
                    print!("{}", t.render());
                    emit(&s.notes, &warnings);
                    Ok(())
                }
            }
        }
        Model::Approx => {
            let s = approx()?;
            if let Some(path) = &args.profile {
                write_profile_csv(path, &approx_columns(&s))?;
            }
            if let Some(path) = &args.plot {
                crate::figures::chart::render(&crate::figures::approx_chart(&s), path)?;
            }
            match args.format.format {
                Format::Json => output::print_json(&approx_report(input(), &s)),
                Format::Table => {
                    print!("{}", approx_table(&s, load).render());
                    emit(&[], &s.warnings);
                    Ok(())
                }
            }
        }
        Model::Both => {
            let (problem, f) = full()?;
            let a = approx()?;
            if let Some(path) = &args.profile {
                write_profile_csv(path, &f.profile.columns())?;
            }
            if let Some(path) = &args.plot {
                let mut chart = crate::figures::pressure_chart(
                    &f,
                    "Pressure distribution: full and approximate models",
                );
                chart.series[0].label = "full model".into();
                let mut extra = crate::figures::approx_chart(&a).series.remove(0);
                extra.color = 2;
                chart.series.push(extra);
                crate::figures::chart::render(&chart, path)?;
            }
            let diff = Differences {
                max_pressure: a.max_pressure / f.max_pressure - 1.0,
                macrocontact_radius: a.macrocontact_radius / f.macrocontact_radius - 1.0,
            };
            let warnings = full_warnings(&f, body_radius);
            match args.format.format {
                Format::Json => output::print_json(&BothReport {
                    command: "solve",
                    model: "both",
                    full: full_report(input(), hardness, &f, warnings),
                    approx: approx_report(input(), &a),
                    relative_difference: diff,
                }),
                Format::Table => {
                    print!("{}", both_table(&problem, &f, &a).render());
                    emit(&f.notes, &warnings);
                    emit(&[], &a.warnings);
                    Ok(())
                }
            }
        }
    }
}

fn emit(notes: &[String], warnings: &[String]) {
    for n in notes {
        eprintln!("note: {n}");
    }
    for w in warnings {
        eprintln!("warning: {w}");
    }
}

/// Greenwood and Tripp's groups of an elastic problem.
pub fn gt_groups(problem: &Problem) -> Option<GreenwoodTripp> {
    problem.greenwood_tripp_mu().map(|mu| GreenwoodTripp {
        alpha: problem.alpha(),
        mu,
    })
}

/// Warnings of the full model: a macrocontact larger than the body.
pub fn full_warnings(s: &Solution, body_radius: Option<f64>) -> Vec<String> {
    let mut w = Vec::new();
    if let Some(b) = body_radius {
        if s.macrocontact_radius > b {
            w.push(format!(
                "the macrocontact radius ({}) exceeds the body radius ({}): the half-space \
                 model is outside its range; the approximate model handles this (Eq. 27, \
                 --model approx)",
                output::length(s.macrocontact_radius),
                output::length(b)
            ));
        }
    }
    w
}

pub fn full_report<'a>(
    input: InputEcho,
    hardness: Option<Microhardness>,
    s: &'a Solution,
    warnings: Vec<String>,
) -> FullReport<'a> {
    full_report_of(input, hardness, None, s, warnings)
}

/// [`full_report`] for either asperity model (`greenwood_tripp` set for the elastic one).
pub fn full_report_of<'a>(
    input: InputEcho,
    hardness: Option<Microhardness>,
    greenwood_tripp: Option<GreenwoodTripp>,
    s: &'a Solution,
    warnings: Vec<String>,
) -> FullReport<'a> {
    FullReport {
        command: "solve",
        model: "full",
        asperity_model: if greenwood_tripp.is_some() {
            "elastic"
        } else {
            "plastic"
        },
        input,
        hardness,
        greenwood_tripp,
        alpha: s.alpha,
        tau: s.tau,
        hertz: s.hertz,
        max_pressure: s.max_pressure,
        macrocontact_radius: s.macrocontact_radius,
        approach: s.approach,
        load: s.load,
        real_contact_area: s.real_contact_area,
        microcontact_count: s.microcontact_count,
        max_pressure_ratio: s.max_pressure_ratio,
        macrocontact_radius_ratio: s.macrocontact_radius_ratio,
        iterations: s.convergence.iterations,
        residual: s.convergence.residual,
        load_error: s.convergence.load_error,
        convergence: &s.convergence,
        warnings,
        notes: &s.notes,
        profile: &s.profile,
    }
}

pub fn approx_report(input: InputEcho, s: &ApproxSolution) -> ApproxReport<'_> {
    ApproxReport {
        command: "solve",
        model: "approx",
        load: input.load,
        input,
        alpha: s.alpha,
        tau: s.tau,
        hertz: s.hertz,
        max_pressure: s.max_pressure,
        macrocontact_radius: s.macrocontact_radius,
        approach: None,
        max_pressure_ratio: s.max_pressure_ratio,
        macrocontact_radius_ratio: s.macrocontact_radius_ratio,
        gamma: s.gamma,
        uniform_pressure: s.uniform_pressure,
        radius_correlation: s.radius_correlation,
        correlations: s.correlations,
        body_radius: s.body_radius,
        critical_load: s.critical_load,
        critical_load_eq29: s.critical_load_eq29,
        regime: s.regime,
        flatness: s.flatness,
        warnings: s.warnings.clone(),
        profile: &s.profile,
    }
}

fn approx_columns(s: &ApproxSolution) -> Vec<(&'static str, &'static str, &[f64])> {
    vec![
        ("r", "m", &s.profile.r),
        ("pressure", "Pa", &s.profile.pressure),
    ]
}

fn regime_name(r: correlations::Regime) -> &'static str {
    match r {
        correlations::Regime::HalfSpace => "half-space",
        correlations::Regime::BelowCriticalLoad => "below the critical load (a_L < b_L)",
        correlations::Regime::ElasticCompression => {
            "elastic compression (F >= F_c, a_L = b_L, Eq. 27)"
        }
    }
}

/// The readable summary of the approximate model.
pub fn approx_table(s: &ApproxSolution, load: f64) -> Table {
    let (pcorr, corr) = match (s.correlations, s.radius_correlation) {
        (correlations::CorrelationSet::Improved { .. }, _) => ("improved", "improved"),
        (_, RadiusCorrelation::Eq26) => ("Eq. 24", "Eq. 26"),
        (_, RadiusCorrelation::Eq25) => ("Eq. 24", "Eq. 25"),
    };
    let mut t = Table::new(
        "Rough sphere-flat contact, approximate model (Bahrami et al. 2004, Eqs. 17-32)",
    );
    t.row("load F", output::force(load))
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
            format!("max pressure P0 ({pcorr})"),
            format!(
                "{}   (P0/P0_Hz = {})",
                output::pressure(s.max_pressure),
                output::significant(s.max_pressure_ratio, 5)
            ),
        )
        .row(
            format!("macrocontact radius a_L ({corr})"),
            format!(
                "{}   (a_L/a_Hz = {})",
                output::length(s.macrocontact_radius),
                output::significant(s.macrocontact_radius_ratio, 5)
            ),
        )
        .row(
            "profile exponent gamma (Eq. 19)",
            output::significant(s.gamma, 5),
        )
        .row("regime", regime_name(s.regime));
    if let (Some(b), Some(fc), Some(f29)) = (s.body_radius, s.critical_load, s.critical_load_eq29) {
        t.row("body radius b_L", output::length(b))
            .row(
                format!("critical load F_c ({corr} reaches b_L)"),
                output::force(fc),
            )
            .row(
                "critical load F_c, Eq. 29",
                format!(
                    "{}   ({:+.1} %)",
                    output::force(f29),
                    100.0 * (f29 / fc - 1.0)
                ),
            );
        if s.uniform_pressure > 0.0 {
            t.row(
                "uniform part (F - F_c)/(pi b_L^2)",
                output::pressure(s.uniform_pressure),
            );
        }
    }
    if let Some(c) = s.flatness {
        t.row(
            "b_L^2/(sigma rho), delta/sigma (Eqs. 30, 32)",
            format!(
                "{}, {}   ({})",
                output::significant(c.body_radius_squared_over_sigma_rho, 4),
                output::significant(c.out_of_flatness_over_roughness, 4),
                if c.flat { "flat" } else { "curved" }
            ),
        );
    }
    t
}

/// Full and approximate model side by side.
fn both_table(problem: &Problem, f: &Solution, a: &ApproxSolution) -> Table {
    let mut t = Table::new("Full model vs approximate model (approx / full - 1)");
    let pct = |x: f64, y: f64| format!("{:+.1} %", 100.0 * (x / y - 1.0));
    t.row(
        "alpha, tau",
        format!(
            "{}, {}",
            output::significant(f.alpha, 5),
            output::significant(f.tau, 5)
        ),
    )
    .row("load F", output::force(problem.load()))
    .gap()
    .row("", "full            approx          difference")
    .row(
        "max pressure P0",
        format!(
            "{:<15} {:<15} {}",
            output::pressure(f.max_pressure),
            output::pressure(a.max_pressure),
            pct(a.max_pressure, f.max_pressure)
        ),
    )
    .row(
        "macrocontact radius a_L",
        format!(
            "{:<15} {:<15} {}",
            output::length(f.macrocontact_radius),
            output::length(a.macrocontact_radius),
            pct(a.macrocontact_radius, f.macrocontact_radius)
        ),
    )
    .row(
        "P0/P0_Hz",
        format!(
            "{:<15} {:<15}",
            output::significant(f.max_pressure_ratio, 5),
            output::significant(a.max_pressure_ratio, 5)
        ),
    )
    .row(
        "a_L/a_Hz",
        format!(
            "{:<15} {:<15}",
            output::significant(f.macrocontact_radius_ratio, 5),
            output::significant(a.macrocontact_radius_ratio, 5)
        ),
    );
    t
}

/// The readable summary of a full-model solution.
pub fn summary_table(problem: &Problem, s: &Solution) -> Table {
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

/// Writes columns `(name, unit, values)` as CSV with header `name [unit]`.
pub fn write_profile_csv(path: &Path, columns: &[(&str, &str, &[f64])]) -> Result<(), CliError> {
    let file = std::fs::File::create(path)
        .map_err(|e| CliError::Other(format!("cannot write {}: {e}", path.display())))?;
    let mut w = std::io::BufWriter::new(file);
    let header: Vec<String> = columns
        .iter()
        .map(|(n, u, _)| format!("{n} [{u}]"))
        .collect();
    writeln!(w, "{}", header.join(","))?;
    let rows = columns.first().map_or(0, |c| c.2.len());
    for i in 0..rows {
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
