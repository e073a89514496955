//! `validate calibration`: calibration judged on measurements it did not see. For every
//! series of a data file with at least [`MIN_SERIES_POINTS`] points (a series is one
//! specimen: a `table` + `test` of the sphere-flat file, a specimen pair of Hegazy's
//! flat-flat file), `vickers_c1` is calibrated on the [`CALIBRATION_POINTS`] lowest loads
//! (pressures) and the rest are predicted; the predictions' errors are compared with the
//! uncalibrated model's on the same points, and the held-out measurements inside the 50 %
//! and 90 % predictive bands are counted.
//!
//! **The fitted input and its prior**: `vickers_c1` alone, uniform on a third to three
//! times the row's own value (a bound, not information: the posterior is the data's). It
//! is the input nobody measures directly and that scales R_s at every load alike.
//!
//! **The error model** (decided before any result was seen, not tuned): two points cannot
//! fit a scatter beside c1, so the relative error of each point is a given number `s`: the
//! pooled within-series standard deviation of `ln(measured / model)` of the uncalibrated
//! model over the *other* series of the file (each series' own mean removed, `n - 1`
//! degrees of freedom per series). Within-series, because calibrating c1 removes most of a
//! series' own offset; the other series, so that no held-out point sets the width of its
//! own band.
//!
//! The model is the case's (`thermal`'s default, the full model, for sphere-flat rows;
//! the flat-flat joint for Hegazy's). Nothing here is fitted to the held-out points.

use std::collections::BTreeMap;

use rayon::prelude::*;
use schemars::JsonSchema;
use serde::Serialize;

use crate::case::CaseSpec;
use crate::report::calibrate::{
    calibrate, CalibrationData, CalibrationOptions, CalibrationPoint, Measured,
};
use crate::report::validation::{ConformingDataRow, Stats, ThermalDataRow};
use roughcontact_core::error::SolveError;
use roughcontact_core::params::{FrontEnd, Param};
use roughcontact_model::solver::Solver;

/// Series shorter than this are not used (two to calibrate on, three at least to predict).
pub const MIN_SERIES_POINTS: usize = 5;
/// The points (lowest loads or pressures) each series is calibrated on.
pub const CALIBRATION_POINTS: usize = 2;

/// The rows of a data file a held-out validation runs on.
#[derive(Debug, Clone, Copy)]
pub enum HeldOutRows<'a> {
    /// Sphere-flat joints in a vacuum (R_j against load).
    SphereFlat(&'a [ThermalDataRow]),
    /// Flat-flat joints in a vacuum (h against pressure).
    FlatFlat(&'a [ConformingDataRow]),
}

/// How a held-out validation runs.
#[derive(Debug, Clone, PartialEq)]
pub struct HeldOutOptions {
    /// Sample the posterior (else the Laplace normal gives the bands).
    pub mcmc: bool,
    /// Seed of every series' sampler.
    pub seed: u64,
}

impl Default for HeldOutOptions {
    fn default() -> Self {
        Self {
            mcmc: true,
            seed: 0,
        }
    }
}

/// One held-out measurement and its predictions.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct HeldOutPoint {
    /// Point id.
    pub case_id: String,
    /// The load (N) or pressure (Pa).
    pub condition: f64,
    /// The measurement (R_j, K/W, or h, W/(m^2 K)).
    pub measured: f64,
    /// The uncalibrated model.
    pub uncalibrated: f64,
    /// The calibrated model at the MAP.
    pub calibrated: f64,
    /// The predictive band's 5, 25, 75 and 95 % quantiles.
    pub p05: f64,
    /// 25 %.
    pub p25: f64,
    /// 75 %.
    pub p75: f64,
    /// 95 %.
    pub p95: f64,
}

/// One series: what it was calibrated on, what came out, how its held-out points fared.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct HeldOutSeries {
    /// The series (table and test, or the specimen pair).
    pub series: String,
    /// Its points.
    pub points: usize,
    /// The relative error `s` given to each point (module docs).
    pub error: f64,
    /// The row's own c1, Pa.
    pub given_c1: f64,
    /// The calibrated c1 at the MAP, Pa.
    pub map_c1: f64,
    /// Its posterior (or Laplace) standard deviation, Pa.
    pub c1_std: Option<f64>,
    /// Whether the posterior came from converged chains (else the Laplace normal).
    pub sampled: bool,
    /// The held-out points.
    pub held_out: Vec<HeldOutPoint>,
}

/// A summary of held-out points.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, JsonSchema)]
pub struct HeldOutStats {
    /// Held-out points.
    pub points: usize,
    /// The uncalibrated model's errors on them.
    pub uncalibrated: Stats,
    /// The calibrated model's (MAP) errors on them.
    pub calibrated: Stats,
    /// The fraction inside the 50 % band.
    pub inside_50: f64,
    /// The fraction inside the 90 % band.
    pub inside_90: f64,
}

impl HeldOutStats {
    /// The statistics of one series' held-out points.
    pub fn of_series(s: &HeldOutSeries) -> Self {
        Self::of(s.held_out.iter())
    }

    fn of<'a>(points: impl Iterator<Item = &'a HeldOutPoint>) -> Self {
        let pts: Vec<&HeldOutPoint> = points.collect();
        let n = pts.len().max(1) as f64;
        let rel = |f: &dyn Fn(&HeldOutPoint) -> f64| {
            Stats::of(
                &pts.iter()
                    .map(|p| f(p) / p.measured - 1.0)
                    .collect::<Vec<_>>(),
            )
        };
        Self {
            points: pts.len(),
            uncalibrated: rel(&|p| p.uncalibrated),
            calibrated: rel(&|p| p.calibrated),
            inside_50: pts
                .iter()
                .filter(|p| p.p25 <= p.measured && p.measured <= p.p75)
                .count() as f64
                / n,
            inside_90: pts
                .iter()
                .filter(|p| p.p05 <= p.measured && p.measured <= p.p95)
                .count() as f64
                / n,
        }
    }
}

/// The result of `validate calibration`.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct CalibrationValidation {
    /// "validate calibration".
    pub command: &'static str,
    /// The data file.
    pub data: String,
    /// What the series measure.
    pub measured: Measured,
    /// The condition they vary (its key).
    pub condition: &'static str,
    /// The fitted input.
    pub fitted: &'static str,
    /// Points each series is calibrated on (the lowest conditions).
    pub calibrated_on: usize,
    /// Whether the bands come from sampled posteriors.
    pub sampled: bool,
    /// All held-out points.
    pub overall: HeldOutStats,
    /// Per series.
    pub series: Vec<HeldOutSeries>,
}

/// A point of a series: id, the row's case, the condition and the measurement.
struct Point {
    case_id: String,
    case: CaseSpec,
    condition: f64,
    measured: f64,
}

/// The series of `rows` in file order, each sorted by its condition; the measured kind
/// and the condition key.
fn series(rows: HeldOutRows<'_>) -> (Vec<(String, Vec<Point>)>, Measured, Param) {
    let mut order: Vec<String> = Vec::new();
    let mut by: BTreeMap<String, Vec<Point>> = BTreeMap::new();
    let mut push = |name: String, p: Point| {
        if !by.contains_key(&name) {
            order.push(name.clone());
        }
        by.entry(name).or_default().push(p);
    };
    let (measured, condition) = match rows {
        HeldOutRows::SphereFlat(rows) => {
            for r in rows {
                let table = r.case_id.rsplit_once('-').map_or("", |(t, _)| t);
                push(
                    format!("{table} {}", r.test),
                    Point {
                        case_id: r.case_id.clone(),
                        case: r.case.clone(),
                        condition: r.case.get(Param::Load).unwrap_or(f64::NAN),
                        measured: r.r_exp,
                    },
                );
            }
            (Measured::JointResistance, Param::Load)
        }
        HeldOutRows::FlatFlat(rows) => {
            for r in rows {
                push(
                    r.specimen(),
                    Point {
                        case_id: r.case_id.clone(),
                        case: r.case.clone(),
                        condition: r.pressure_mpa * 1e6,
                        measured: r.h_measured,
                    },
                );
            }
            (Measured::ContactConductance, Param::Pressure)
        }
    };
    let out = order
        .into_iter()
        .map(|name| {
            let mut pts = by.remove(&name).unwrap_or_default();
            pts.sort_by(|a, b| a.condition.total_cmp(&b.condition));
            (name, pts)
        })
        .collect();
    (out, measured, condition)
}

/// The pooled within-series standard deviation of `residuals` (per series) over every
/// series but `skip`.
fn within_series_sd(residuals: &[Vec<f64>], skip: usize) -> f64 {
    let (mut ss, mut dof) = (0.0, 0usize);
    for (i, r) in residuals.iter().enumerate() {
        if i == skip || r.len() < 2 {
            continue;
        }
        let mean = r.iter().sum::<f64>() / r.len() as f64;
        ss += r.iter().map(|x| (x - mean).powi(2)).sum::<f64>();
        dof += r.len() - 1;
    }
    (ss / dof.max(1) as f64).sqrt()
}

/// Runs the held-out validation on `rows` (module docs); `data` names the file in the
/// report; `progress` is called once per series calibrated.
pub fn validate_calibration(
    rows: HeldOutRows<'_>,
    data: &str,
    options: &HeldOutOptions,
    solver: &Solver,
    progress: &(dyn Fn() + Sync),
) -> Result<CalibrationValidation, SolveError> {
    let (all, measured, condition) = series(rows);
    // the uncalibrated model at every point
    let model: Vec<Vec<f64>> = all
        .iter()
        .map(|(_, pts)| {
            pts.par_iter()
                .map(|p| measured.evaluate(&p.case, solver))
                .collect::<Result<Vec<f64>, SolveError>>()
        })
        .collect::<Result<_, _>>()?;
    let residuals: Vec<Vec<f64>> = all
        .iter()
        .zip(&model)
        .map(|((_, pts), m)| {
            pts.iter()
                .zip(m)
                .map(|(p, f)| (p.measured / f).ln())
                .collect()
        })
        .collect();
    let mut out = Vec::new();
    for (i, (name, pts)) in all.iter().enumerate() {
        if pts.len() < MIN_SERIES_POINTS {
            continue;
        }
        let s = within_series_sd(&residuals, i);
        let case = &pts[0].case;
        let given_c1 = case.get(Param::VickersC1).unwrap_or(f64::NAN);
        let data = CalibrationData {
            condition,
            measured,
            points: pts[..CALIBRATION_POINTS]
                .iter()
                .map(|p| CalibrationPoint {
                    condition: p.condition,
                    measured: p.measured,
                    std: Some(s * p.measured),
                })
                .collect(),
        };
        let held = &pts[CALIBRATION_POINTS..];
        let fits = vec![(
            "vickers_c1".to_string(),
            format!("uniform:{:e}:{:e}", given_c1 / 3.0, given_c1 * 3.0),
        )];
        let calibration_options = CalibrationOptions {
            mcmc: options.mcmc,
            seed: options.seed,
            predict: held.iter().map(|p| p.condition).collect(),
            ..CalibrationOptions::default()
        };
        let r = calibrate(
            case,
            &data,
            &fits,
            FrontEnd::Toml,
            &calibration_options,
            solver,
        )?;
        let c1 = &r.inputs[0];
        let sampled = c1.posterior.is_some();
        let held_out = held
            .iter()
            .zip(&model[i][CALIBRATION_POINTS..])
            .zip(&r.prediction)
            .map(|((p, &uncalibrated), b)| HeldOutPoint {
                case_id: p.case_id.clone(),
                condition: p.condition,
                measured: p.measured,
                uncalibrated,
                calibrated: b.map,
                p05: b.p05,
                p25: b.p25,
                p75: b.p75,
                p95: b.p95,
            })
            .collect();
        out.push(HeldOutSeries {
            series: name.clone(),
            points: pts.len(),
            error: s,
            given_c1,
            map_c1: c1.map,
            c1_std: c1.posterior.map(|m| m.std).or(c1.laplace_std),
            sampled,
            held_out,
        });
        progress();
    }
    let overall = HeldOutStats::of(out.iter().flat_map(|s| s.held_out.iter()));
    Ok(CalibrationValidation {
        command: "validate calibration",
        data: data.to_string(),
        measured,
        condition: condition.info().name,
        fitted: "vickers_c1",
        calibrated_on: CALIBRATION_POINTS,
        sampled: out.iter().all(|s| s.sampled),
        overall,
        series: out,
    })
}
