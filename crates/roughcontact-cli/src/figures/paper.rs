//! The paper's figure studies (and ours), computed by the tool's own solvers: each a
//! [`Figure`] of [`FIGURES`], written by [`write_figures`] as SVG and PNG with its data as
//! CSV beside it.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use roughcontact::correlations::{self, RadiusCorrelation};
use roughcontact::report::{self, Mechanics, Model, ThermalOutcome};
use roughcontact::solver::{Problem, Solution, Solver};
use roughcontact::sweep::{self, DimensionlessCase};
use roughcontact::thermal::MicroResistance;
use roughcontact::{CaseSpec, Param};
use roughcontact::{EquivalentContact, Microhardness};

use super::chart::{write_all, MM, MPA, UM};
use super::chart::{Chart, Kind, Legend, Series};
use super::results::{hertz_series, profile_series, solution_chart};
use crate::error::CliError;

/// A named figure: file stem and how to compute it.
pub struct Figure {
    /// File stem, e.g. "fig05-pressure".
    pub name: &'static str,
    /// What it shows.
    pub about: &'static str,
    build: fn(&Context) -> Result<Chart, CliError>,
}

/// Shared inputs of the figures.
pub struct Context {
    solver: Solver,
    /// For profiles: to [`FIGURE_ACCURACY`], enough rings for smooth curves.
    fine: Solver,
    table1: Solution,
    data: Option<PathBuf>,
    /// Full model over alpha at each tau of [`TAUS`] (E'/H = 30), shared by Figs. 12, 13.
    tau_sweeps: OnceLock<Vec<(f64, Vec<sweep::Record>)>>,
}

fn table1_contact() -> EquivalentContact {
    roughcontact::reference::table1::contact()
}

/// The accuracy target of the figures' full-model solves.
const FIGURE_ACCURACY: f64 = 1e-6;

fn table1_hardness() -> Microhardness {
    roughcontact::reference::table1::hardness()
}

impl Context {
    /// Solves the Table 1 case; `data` is the thermal data file for the validation figure.
    /// Profiles are solved to 1e-6 (rather than the default 1e-4) so that they have enough
    /// rings to draw smooth curves (256 for Table 1); scalars to the default.
    pub fn new(data: Option<PathBuf>) -> Result<Self, CliError> {
        let solver = Solver::default();
        let fine = solver.with_config(
            roughcontact::solver::SolverConfig::default()
                .accuracy(FIGURE_ACCURACY)
                .expect("a valid accuracy"),
        );
        let table1 = fine.solve(&Problem::plastic(
            table1_contact(),
            50.0,
            table1_hardness(),
        )?)?;
        Ok(Self {
            solver,
            fine,
            table1,
            data,
            tau_sweeps: OnceLock::new(),
        })
    }

    fn tau_sweeps(&self) -> Result<&[(f64, Vec<sweep::Record>)], CliError> {
        if let Some(s) = self.tau_sweeps.get() {
            return Ok(s);
        }
        let alphas = sweep_alphas();
        let sweeps = TAUS
            .iter()
            .map(|&tau| alpha_sweep(self, &alphas, tau, 30.0).map(|r| (tau, r)))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(self.tau_sweeps.get_or_init(|| sweeps))
    }
}

fn fig05(c: &Context) -> Result<Chart, CliError> {
    Ok(solution_chart(
        &c.table1,
        "Fig. 5  Pressure distribution, Table 1 case",
    ))
}

/// One profile of the Table 1 solution inside the macrocontact; a_L dashed (named in the
/// title: a single curve needs no legend).
fn microcontact_chart(
    c: &Context,
    title: &str,
    y_label: &str,
    column: &[f64],
    scale: f64,
    label: &str,
) -> Chart {
    let s = &c.table1;
    Chart {
        title: format!(
            "{title}; dashed: a_L = {:.3} mm",
            s.macrocontact_radius * MM
        ),
        x_label: "r (mm)".into(),
        y_label: y_label.into(),
        series: vec![profile_series(
            &s.profile,
            column,
            scale,
            label,
            0,
            s.macrocontact_radius,
        )],
        vlines: vec![(s.macrocontact_radius * MM, String::new())],
        x_range: Some((0.0, 1.05 * s.macrocontact_radius * MM)),
        ..Default::default()
    }
}

fn fig06(c: &Context) -> Result<Chart, CliError> {
    let s = &c.table1;
    Ok(microcontact_chart(
        c,
        "Fig. 6  Mean microcontact radius (Eq. 11)",
        "a_s (um)",
        &s.profile
            .microcontact_radius
            .iter()
            .flatten()
            .map(|a| a.unwrap_or(f64::NAN))
            .collect::<Vec<_>>(),
        UM,
        "",
    ))
}

fn fig07(c: &Context) -> Result<Chart, CliError> {
    let s = &c.table1;
    Ok(microcontact_chart(
        c,
        "Fig. 7  Density of microcontacts (Eq. 2)",
        "n_s (1/mm^2)",
        s.profile
            .microcontact_density
            .as_deref()
            .unwrap_or_default(),
        1e-6,
        "",
    ))
}

fn fig08(c: &Context) -> Result<Chart, CliError> {
    let s = &c.table1;
    Ok(microcontact_chart(
        c,
        "Fig. 8  Microhardness (Eq. 10)",
        "H_mic (GPa)",
        s.profile.microhardness.as_deref().unwrap_or_default(),
        1e-9,
        "",
    ))
}

fn fig09(c: &Context) -> Result<Chart, CliError> {
    let sigmas = [0.02e-6, 0.2e-6, 1.41e-6, 4e-6, 14.4e-6];
    let problems = sigmas
        .iter()
        .map(|&s| Problem::plastic(table1_contact().with_roughness(s)?, 50.0, table1_hardness()))
        .collect::<Result<Vec<_>, _>>()?;
    let upto = 1.0e-3;
    let mut series = Vec::new();
    for (k, (p, sigma)) in problems.iter().zip(sigmas).enumerate() {
        let s = c.fine.solve(p)?;
        let label = format!("sigma = {} um", crate::output::significant(sigma * UM, 3));
        series.push(profile_series(
            &s.profile,
            &s.profile.pressure,
            MPA,
            &label,
            k,
            upto,
        ));
    }
    let hz = c.table1.hertz;
    let r: Vec<f64> = (0..=200).map(|i| upto * i as f64 / 200.0).collect();
    series.push(Series::new(
        "Hertz",
        r.iter().map(|x| x * MM).collect(),
        r.iter().map(|&x| hz.pressure(x) * MPA).collect(),
        Kind::Dashed,
        7,
    ));
    Ok(Chart {
        title: "Fig. 9  Effect of roughness on the pressure (Table 1, sigma varied)".into(),
        x_label: "r (mm)".into(),
        y_label: "P (MPa)".into(),
        series,
        ..Default::default()
    })
}

fn fig10(c: &Context) -> Result<Chart, CliError> {
    // Full-model profiles P/P0 vs xi = r/a_L at several P0', with the general profile
    // (Eq. 17, gamma by Eq. 19) dashed.
    let mut series = Vec::new();
    for (k, alpha) in [0.05, 0.3, 1.0, 3.0, 20.0].iter().enumerate() {
        let s = c
            .fine
            .solve(&DimensionlessCase::new(*alpha, 1000.0, 30.0)?.problem()?)?;
        let keep: Vec<usize> = (0..s.profile.len())
            .filter(|&i| s.profile.r[i] <= 1.3 * s.macrocontact_radius)
            .collect();
        series.push(Series::new(
            format!("P0' = {:.2}", s.max_pressure_ratio),
            keep.iter()
                .map(|&i| s.profile.r[i] / s.macrocontact_radius)
                .collect(),
            keep.iter()
                .map(|&i| s.profile.pressure[i] / s.max_pressure)
                .collect(),
            Kind::Line,
            k,
        ));
        let gamma =
            correlations::profile_exponent(s.max_pressure_ratio, s.macrocontact_radius_ratio);
        let xi: Vec<f64> = (0..=100).map(|i| i as f64 / 100.0).collect();
        series.push(Series::new(
            "",
            xi.clone(),
            xi.iter()
                .map(|&x| correlations::general_pressure(x, 1.0, gamma))
                .collect(),
            Kind::Dashed,
            k,
        ));
    }
    Ok(Chart {
        title: "Fig. 10  Dimensionless pressure (solid: full model; dashed: Eq. 17)".into(),
        x_label: "xi = r / a_L".into(),
        y_label: "P / P0".into(),
        series,
        x_range: Some((0.0, 1.3)),
        y_range: Some((0.0, 1.05)),
        legend: Legend::LowerLeft,
        ..Default::default()
    })
}

fn log_range(a: f64, b: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| (a.ln() + (b.ln() - a.ln()) * i as f64 / (n - 1) as f64).exp())
        .collect()
}

/// Full model P0' and a_L' over alpha for one (tau, E'/H).
fn alpha_sweep(
    c: &Context,
    alphas: &[f64],
    tau: f64,
    eh: f64,
) -> Result<Vec<sweep::Record>, CliError> {
    let problems = alphas
        .iter()
        .map(|&a| DimensionlessCase::new(a, tau, eh)?.problem())
        .collect::<Result<Vec<_>, _>>()?;
    sweep::run_collect(&c.solver, &problems)
        .into_iter()
        .map(|r| r.map_err(CliError::from))
        .collect()
}

fn fig11(c: &Context) -> Result<Chart, CliError> {
    let alphas = log_range(0.01, 100.0, 17);
    let mut series = Vec::new();
    for (k, eh) in [10.0, 30.0, 100.0, 300.0].iter().enumerate() {
        let rec = alpha_sweep(c, &alphas, 1000.0, *eh)?;
        series.push(Series::new(
            format!("E'/H_mic = {eh}"),
            alphas.clone(),
            rec.iter().map(|r| r.max_pressure_ratio).collect(),
            Kind::Line,
            k,
        ));
    }
    let fine = log_range(0.01, 100.0, 100);
    series.push(Series::new(
        "Eq. 24",
        fine.clone(),
        fine.iter()
            .map(|&a| correlations::max_pressure_ratio(a, 1000.0))
            .collect(),
        Kind::Dashed,
        7,
    ));
    Ok(Chart {
        title: "Fig. 11  Effect of microhardness on P0' (tau = 1000)".into(),
        x_label: "alpha".into(),
        y_label: "P0 / P0_Hz".into(),
        x_log: true,
        series,
        legend: Legend::LowerLeft,
        ..Default::default()
    })
}

/// The alphas of the shared tau sweep (the planned values, exactly).
fn sweep_alphas() -> Vec<f64> {
    log_range(0.01, 100.0, 13)
}

const TAUS: [f64; 4] = [50.0, 500.0, 5000.0, 80_000.0];

/// Full model (points, from the shared tau sweep) against a correlation (lines), for
/// several tau: the frame of Figs. 12 and 13.
fn model_vs_correlation(
    c: &Context,
    title: &str,
    y_label: &str,
    model: fn(&sweep::Record) -> f64,
    correlation: fn(f64, f64) -> f64,
    legend: Legend,
) -> Result<Chart, CliError> {
    let fine = log_range(0.01, 100.0, 100);
    let mut series = Vec::new();
    for (k, (tau, records)) in c.tau_sweeps()?.iter().enumerate() {
        series.push(Series::new(
            format!("model, tau = {tau}"),
            sweep_alphas(),
            records.iter().map(model).collect(),
            Kind::Points,
            k,
        ));
        series.push(Series::new(
            "",
            fine.clone(),
            fine.iter().map(|&a| correlation(a, *tau)).collect(),
            Kind::Line,
            k,
        ));
    }
    Ok(Chart {
        title: title.into(),
        x_label: "alpha".into(),
        y_label: y_label.into(),
        x_log: true,
        y_log: true,
        series,
        legend,
        ..Default::default()
    })
}

fn fig12(c: &Context) -> Result<Chart, CliError> {
    model_vs_correlation(
        c,
        "Fig. 12  P0' (points: full model, E'/H = 30; lines: Eq. 24)",
        "P0 / P0_Hz",
        |r| r.max_pressure_ratio,
        correlations::max_pressure_ratio,
        Legend::LowerLeft,
    )
}

fn fig13(c: &Context) -> Result<Chart, CliError> {
    model_vs_correlation(
        c,
        "Fig. 13  a_L' (points: full model, E'/H = 30; lines: Eq. 26)",
        "a_L / a_Hz",
        |r| r.macrocontact_radius_ratio,
        correlations::macrocontact_radius_ratio,
        Legend::UpperLeft,
    )
}

fn fig16(_: &Context) -> Result<Chart, CliError> {
    // rho = 10 m, E' = 112 GPa, sigma = 2 um, b_L = 12 mm (the paper's Fig. 16 case).
    let contact = EquivalentContact::new(112e9, 10.0, 2e-6, None)?;
    let b = 0.012;
    let fc = correlations::critical_load(&contact, b, RadiusCorrelation::Eq26)?;
    let mut series = Vec::new();
    for (k, f) in [0.3 * fc, fc, 2.0 * fc, 4.0 * fc].iter().enumerate() {
        let s = correlations::approximate(&contact, *f, Some(b), RadiusCorrelation::Eq26)?;
        let r: Vec<f64> = (0..=300).map(|i| 1.1 * b * i as f64 / 300.0).collect();
        let label = if (*f - fc).abs() < 1e-9 * fc {
            format!("F = F_c = {:.1} kN", f / 1e3)
        } else {
            format!("F = {:.1} kN", f / 1e3)
        };
        series.push(Series::new(
            label,
            r.iter().map(|x| x * MM).collect(),
            r.iter().map(|&x| s.pressure(x) * MPA).collect(),
            Kind::Line,
            k,
        ));
    }
    Ok(Chart {
        title: "Fig. 16  Pressure above the critical load (Eq. 27; rho = 10 m, b_L = 12 mm)".into(),
        x_label: "r (mm)".into(),
        y_label: "P (MPa)".into(),
        series,
        vlines: vec![(b * MM, "b_L".into())],
        x_range: Some((0.0, 13.2)),
        y_range: Some((0.0, 230.0)),
        legend: Legend::UpperMiddle,
        ..Default::default()
    })
}

fn greenwood_tripp(c: &Context) -> Result<Chart, CliError> {
    let contact = EquivalentContact::new(112e9, 0.01, 1e-6, Some(0.1))?;
    let (beta, sigma) = (20e-6, 1e-6);
    let plastic = c.fine.solve(&Problem::plastic(
        contact.clone(),
        50.0,
        Microhardness::constant(3e9)?,
    )?)?;
    let elastic = c.fine.solve(&Problem::elastic(
        contact,
        50.0,
        beta,
        0.04 / (beta * sigma),
    )?)?;
    let upto = 1.6 * elastic.macrocontact_radius;
    Ok(Chart {
        title: "Plastic vs elastic (Greenwood-Tripp) asperities; rho = 10 mm, sigma = 1 um".into(),
        x_label: "r (mm)".into(),
        y_label: "P (MPa)".into(),
        series: vec![
            profile_series(
                &plastic.profile,
                &plastic.profile.pressure,
                MPA,
                "plastic, H_mic = 3 GPa",
                0,
                upto,
            ),
            profile_series(
                &elastic.profile,
                &elastic.profile.pressure,
                MPA,
                "elastic, beta = 20 um, eta beta sigma = 0.04",
                2,
                upto,
            ),
            hertz_series(&plastic.hertz, upto),
        ],
        ..Default::default()
    })
}

pub use roughcontact::case::data::THERMAL_DATA;
/// Hegazy's conforming data shipped in the binary (data/conforming-vacuum-hegazy1985.csv).
pub const CONFORMING_DATA: &str = include_str!("../../../../data/conforming-vacuum-hegazy1985.csv");

/// The line model = measured and the +-20 % band of a predicted-vs-measured chart on
/// `[lo, hi]`.
fn agreement_band(lo: f64, hi: f64) -> Vec<Series> {
    let line = log_range(lo, hi, 2);
    vec![
        Series::new(
            "model = measured",
            line.clone(),
            line.clone(),
            Kind::Line,
            7,
        ),
        Series::new(
            "+20 % and -20 %",
            line.clone(),
            line.iter().map(|x| 1.2 * x).collect(),
            Kind::Dashed,
            7,
        ),
        Series::new(
            "",
            line.clone(),
            line.iter().map(|x| 0.8 * x).collect(),
            Kind::Dashed,
            7,
        ),
    ]
}

fn thermal_validation(c: &Context) -> Result<Chart, CliError> {
    let points = match &c.data {
        Some(path) => {
            crate::datasets::thermal_validation(
                path,
                &c.solver,
                roughcontact::micro::AsperityModel::Plastic,
            )?
            .points
        }
        None => {
            let rows = roughcontact::case::data::read_thermal_data(THERMAL_DATA)
                .map_err(|e| CliError::Other(format!("the shipped data: {e}")))?;
            roughcontact::study::validation::validate_thermal(
                &rows,
                "shipped",
                &c.solver,
                roughcontact::micro::AsperityModel::Plastic,
                &|| {},
            )?
            .points
        }
    };
    let measured: Vec<f64> = points.iter().map(|p| p.measured).collect();
    let compact: Vec<f64> = points.iter().map(|p| p.compact).collect();
    let (measured_full, full): (Vec<f64>, Vec<f64>) = points
        .iter()
        .filter_map(|p| p.full.map(|f| (p.measured, f)))
        .unzip();
    Ok(Chart {
        title: format!(
            "Thermal joint resistance: model vs {} measurements (vacuum)",
            measured.len()
        ),
        x_label: "measured R_j (K/W)".into(),
        y_label: "model R_j (K/W)".into(),
        x_log: true,
        y_log: true,
        series: vec![
            Series::new("compact model (thesis)", measured, compact, Kind::Points, 0),
            Series::new("full mechanics", measured_full, full, Kind::Points, 1),
        ]
        .into_iter()
        .chain(agreement_band(0.01, 1000.0))
        .collect(),
        x_range: Some((0.01, 1000.0)),
        y_range: Some((0.01, 1000.0)),
        ..Default::default()
    })
}

/// The flat-joint case of the flat-limit figure: the Table 1 surface at 50 N on bodies of
/// b_L = 12.5 mm, k_s = 16.6 W/(m K), radius `rho`.
fn flat_limit_case(rho: f64, model: Model, micro: MicroResistance) -> Result<CaseSpec, CliError> {
    let mut c = CaseSpec::new();
    for (p, v) in [
        (Param::Load, 50.0),
        (Param::Roughness, 1.41e-6),
        (Param::Slope, 0.107),
        (Param::Modulus, 112.1e9),
        (Param::VickersC1, 6.27e9),
        (Param::VickersC2, -0.15),
        (Param::BodyRadius, 0.0125),
        (Param::Conductivity, 16.6),
        (Param::Radius, rho),
    ] {
        c.set(p, v)?;
    }
    c.set_choice(Param::Model, model)?;
    c.set_choice(Param::MicroResistance, micro)?;
    Ok(c)
}

fn joint_resistance(c: &Context, case: &CaseSpec) -> Result<Option<f64>, CliError> {
    Ok(match report::thermal(case, &c.solver)? {
        ThermalOutcome::One(r) => {
            // The half-space full model is outside its range once a_L exceeds b_L.
            let outside = match &r.mechanics {
                Mechanics::Full(f) => f.contact.macrocontact_radius > 0.0125,
                _ => false,
            };
            r.resistance
                .filter(|_| !outside)
                .map(|x| x.joint_resistance)
        }
        ThermalOutcome::Both(_) => None,
    })
}

fn flat_limit(c: &Context) -> Result<Chart, CliError> {
    let rhos = log_range(0.01, 100.0, 81);
    let flat = joint_resistance(
        c,
        &flat_limit_case(f64::INFINITY, Model::Full, MicroResistance::Compact)?,
    )?
    .unwrap_or(f64::NAN);
    let mut series = Vec::new();
    for (label, model, micro, kind, color, every) in [
        (
            "approximate model, R_s integrated (continuous)",
            Model::Approx,
            MicroResistance::Integrated,
            Kind::Line,
            0,
            1,
        ),
        (
            "approximate model, compact R_s (thesis)",
            Model::Approx,
            MicroResistance::Compact,
            Kind::Dashed,
            1,
            1,
        ),
        (
            "full model (while a_L < b_L)",
            Model::Full,
            MicroResistance::Compact,
            Kind::Points,
            2,
            4,
        ),
    ] {
        let mut x = Vec::new();
        let mut y = Vec::new();
        for &rho in rhos.iter().step_by(every) {
            if let Some(r) = joint_resistance(c, &flat_limit_case(rho, model, micro)?)? {
                x.push(rho);
                y.push(r);
            }
        }
        series.push(Series::new(label, x, y, kind, color));
    }
    series.push(Series::new(
        "flat-flat joint (conforming)",
        vec![0.01, 100.0],
        vec![flat, flat],
        Kind::Dashed,
        7,
    ));
    let criterion = 0.0125f64.powi(2) / (correlations::FLAT_LIMIT * 1.41e-6);
    Ok(Chart {
        title: "Flat limit: R_j against rho (Table 1 surface, F = 50 N, b_L = 12.5 mm)".into(),
        x_label: "rho (m)".into(),
        y_label: "R_j (K/W)".into(),
        x_log: true,
        y_log: true,
        series,
        vlines: vec![(
            criterion,
            format!("Eq. 30: flat beyond rho = {criterion:.1} m"),
        )],
        legend: Legend::UpperRight,
        ..Default::default()
    })
}

fn conforming_validation(c: &Context) -> Result<Chart, CliError> {
    let rows = roughcontact::case::data::read_conforming_data(CONFORMING_DATA)
        .map_err(|e| CliError::Other(format!("the shipped data: {e}")))?;
    let v = roughcontact::study::validation::validate_conforming(
        &rows,
        "shipped",
        &c.solver,
        roughcontact::micro::AsperityModel::Plastic,
        &|| {},
    )?;
    let measured: Vec<f64> = v.points.iter().map(|p| p.measured).collect();
    Ok(Chart {
        title: format!(
            "Flat-flat joints: model vs {} measurements (Hegazy 1985, vacuum)",
            measured.len()
        ),
        x_label: "measured h_c (W/m^2K)".into(),
        y_label: "model h_c (W/m^2K)".into(),
        x_log: true,
        y_log: true,
        series: vec![
            Series::new(
                "explicit microhardness (Song and Yovanovich)",
                measured.clone(),
                v.points.iter().map(|p| p.explicit).collect(),
                Kind::Points,
                1,
            ),
            Series::new(
                "implicit (Eqs. 3, 10, 11; default)",
                measured,
                v.points.iter().map(|p| p.implicit).collect(),
                Kind::Points,
                0,
            ),
        ]
        .into_iter()
        .chain(agreement_band(1e2, 1e5))
        .collect(),
        x_range: Some((1e2, 1e5)),
        y_range: Some((1e2, 1e5)),
        legend: Legend::UpperLeft,
        ..Default::default()
    })
}

/// Every figure, in order.
pub const FIGURES: &[Figure] = &[
    Figure {
        name: "fig05-pressure",
        about: "pressure vs Hertz, a_L marked (Table 1)",
        build: fig05,
    },
    Figure {
        name: "fig06-microcontact-radius",
        about: "mean microcontact radius a_s(r)",
        build: fig06,
    },
    Figure {
        name: "fig07-microcontact-density",
        about: "microcontact density n_s(r)",
        build: fig07,
    },
    Figure {
        name: "fig08-microhardness",
        about: "local microhardness H_mic(r)",
        build: fig08,
    },
    Figure {
        name: "fig09-roughness",
        about: "effect of roughness, sigma 0.02-14.4 um",
        build: fig09,
    },
    Figure {
        name: "fig10-dimensionless-profiles",
        about: "P/P0 vs r/a_L for several P0' with Eq. 17",
        build: fig10,
    },
    Figure {
        name: "fig11-hardness-effect",
        about: "effect of E'/H_mic on P0'",
        build: fig11,
    },
    Figure {
        name: "fig12-max-pressure",
        about: "P0' vs alpha for several tau, model and Eq. 24",
        build: fig12,
    },
    Figure {
        name: "fig13-macrocontact-radius",
        about: "a_L' vs alpha for several tau, model and Eq. 26",
        build: fig13,
    },
    Figure {
        name: "fig16-critical-load",
        about: "pressure above the critical load (Eq. 27)",
        build: fig16,
    },
    Figure {
        name: "greenwood-tripp",
        about: "plastic vs elastic (Greenwood-Tripp) asperities",
        build: greenwood_tripp,
    },
    Figure {
        name: "thermal-validation",
        about: "predicted vs measured R_j, log-log, +-20 % band",
        build: thermal_validation,
    },
    Figure {
        name: "flat-limit",
        about: "R_j against rho from 10 mm to 100 m, tending to the flat-flat joint",
        build: flat_limit,
    },
    Figure {
        name: "conforming-validation",
        about: "flat-flat joints: predicted vs measured h_c, +-20 % band",
        build: conforming_validation,
    },
    Figure {
        name: "gas-pressure",
        about: "h_j against gas pressure in He, Ar and N2 (Table 1 joint, 300 K), vacuum asymptote",
        build: gas_pressure,
    },
];

/// h_j of the Table 1 joint (b_L = 12.5 mm, k_s = 16.6 W/(m K), full model) against gas
/// pressure at 300 K, with the measured accommodation coefficients of Song and Yovanovich.
fn gas_pressure(c: &Context) -> Result<Chart, CliError> {
    let base = flat_limit_case(0.025, Model::Full, MicroResistance::Compact)?;
    let h = |case: &CaseSpec| -> Result<f64, CliError> {
        match report::thermal(case, &c.solver)? {
            ThermalOutcome::One(r) => r
                .resistance
                .map(|x| x.joint_conductance)
                .ok_or_else(|| CliError::Other("no resistance".into())),
            ThermalOutcome::Both(_) => Err(CliError::Other("one model".into())),
        }
    };
    let vacuum = h(&base)?;
    let pressures = log_range(1e-2, 1e6, 57);
    let mut series = Vec::new();
    for (i, gas) in [
        roughcontact::gas::Gas::Helium,
        roughcontact::gas::Gas::Argon,
        roughcontact::gas::Gas::Nitrogen,
    ]
    .into_iter()
    .enumerate()
    {
        let mut case = base.clone();
        case.set_choice(Param::Gas, gas)?;
        case.set(Param::Temperature, 300.0)?;
        case.set_choice(
            Param::AccommodationModel,
            roughcontact::gas::AccommodationModel::Measured,
        )?;
        let mut y = Vec::with_capacity(pressures.len());
        for &p in &pressures {
            case.set(Param::GasPressure, p)?;
            y.push(h(&case)?);
        }
        let label = roughcontact::params::Choice::name(gas).to_string();
        series.push(Series::new(&label, pressures.clone(), y, Kind::Line, i));
    }
    series.push(Series::new(
        "vacuum",
        vec![1e-2, 1e6],
        vec![vacuum, vacuum],
        Kind::Dashed,
        7,
    ));
    Ok(Chart {
        title: "Joint conductance against gas pressure (Table 1 joint, b_L = 12.5 mm, 300 K)"
            .into(),
        x_label: "gas pressure (Pa)".into(),
        y_label: "h_j (W/(m^2 K))".into(),
        x_log: true,
        y_log: false,
        series,
        legend: Legend::UpperLeft,
        ..Default::default()
    })
}

/// Builds and writes the figures whose names start with one of `only` (all if empty).
pub fn write_figures(
    dir: &Path,
    only: &[String],
    data: Option<PathBuf>,
) -> Result<Vec<PathBuf>, CliError> {
    // every refusal before the directory is made: a refused run leaves nothing behind
    let unknown: Vec<String> = only
        .iter()
        .filter(|o| !FIGURES.iter().any(|f| f.name.starts_with(o.as_str())))
        .map(|o| format!("{o:?}"))
        .collect();
    if !unknown.is_empty() {
        let names: Vec<&str> = FIGURES.iter().map(|f| f.name).collect();
        return Err(CliError::Input(format!(
            "--only: unknown figure {}; figures: {}",
            unknown.join(", "),
            names.join(", ")
        )));
    }
    let ctx = Context::new(data)?;
    std::fs::create_dir_all(dir)
        .map_err(|e| CliError::Other(format!("cannot create {}: {e}", dir.display())))?;
    let mut written = Vec::new();
    for f in FIGURES
        .iter()
        .filter(|f| only.is_empty() || only.iter().any(|o| f.name.starts_with(o.as_str())))
    {
        let chart = (f.build)(&ctx)?;
        written.extend(write_all(&chart, dir, f.name)?);
    }
    Ok(written)
}
