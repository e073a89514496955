//! The measured series as the study uses them, and one series calibrated on its points.

use std::collections::BTreeMap;

use crate::case::data::{CalibrationData, CalibrationPoint, HeldOutRows, Measured};
use crate::case::CaseSpec;
use crate::study::calibrate::{calibrate, CalibrationOptions, ErrorModel};
use roughcontact_core::error::SolveError;
use roughcontact_core::params::{FrontEnd, Key, Param};
use roughcontact_model::mechanics::solver::Solver;

use super::results::*;

/// The relative step of the sensitivity's central difference in ln c1.
pub(super) const SENSITIVITY_STEP: f64 = 0.05;

/// A point of a series: id, the row's case, the condition and the measurement.
pub(super) struct Point {
    pub(super) case_id: String,
    pub(super) case: CaseSpec,
    pub(super) condition: f64,
    pub(super) measured: f64,
}

/// A series of a file.
pub(super) struct Series {
    pub(super) name: String,
    pub(super) programme: String,
    pub(super) material: String,
    pub(super) points: Vec<Point>,
}

/// The series of `rows` in file order, each sorted by its condition; the measured kind
/// and the condition key.
pub(super) fn series(rows: HeldOutRows<'_>) -> (Vec<Series>, Measured, Param) {
    let mut order: Vec<Series> = Vec::new();
    let mut index: BTreeMap<String, usize> = BTreeMap::new();
    let mut push = |name: String, programme: String, material: String, p: Point| {
        let i = *index.entry(name.clone()).or_insert_with(|| {
            order.push(Series {
                name,
                programme,
                material,
                points: Vec::new(),
            });
            order.len() - 1
        });
        order[i].points.push(p);
    };
    let (measured, condition) = match rows {
        HeldOutRows::SphereFlat(rows) => {
            for r in rows {
                let table = r.case_id.rsplit_once('-').map_or("", |(t, _)| t);
                push(
                    format!("{table} {}", r.test),
                    r.programme(),
                    r.text.get("material").cloned().unwrap_or_default(),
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
                    r.programme.clone().unwrap_or_default(),
                    r.material.clone().unwrap_or_default(),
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
    for s in &mut order {
        s.points.sort_by(|a, b| a.condition.total_cmp(&b.condition));
    }
    (order, measured, condition)
}

/// The pooled within-series standard deviation of `residuals` (per series) over every
/// series but `skip` (none: all).
pub(super) fn within_series_sd(residuals: &[Vec<f64>], skip: Option<usize>) -> f64 {
    let (mut ss, mut dof) = (0.0, 0usize);
    for (i, r) in residuals.iter().enumerate() {
        if Some(i) == skip || r.len() < 2 {
            continue;
        }
        let mean = r.iter().sum::<f64>() / r.len() as f64;
        ss += r.iter().map(|x| (x - mean).powi(2)).sum::<f64>();
        dof += r.len() - 1;
    }
    (ss / dof.max(1) as f64).sqrt()
}

/// A used series after its calibration: everything the scores and the learned
/// discrepancy need.
pub(super) struct Fitted {
    /// Its index in the file's series.
    pub(super) index: usize,
    pub(super) error: f64,
    pub(super) given_c1: f64,
    pub(super) calibrated_on: Vec<f64>,
    pub(super) pooled_prior: Option<[f64; 2]>,
    pub(super) map_c1: f64,
    pub(super) c1_std: Option<f64>,
    /// Per held-out point: (u, sensitivity, uncalibrated, calibrated at the MAP).
    pub(super) held: Vec<(usize, f64, f64, f64, f64)>,
}

/// The calibration of one series' points `on` with the c1 prior `prior` (text) and each
/// point's error `s`: the MAP c1 and its Laplace standard deviation.
pub(super) fn calibrate_series(
    pts: &[Point],
    on: &[usize],
    prior: &str,
    s: f64,
    measured: Measured,
    condition: Param,
    solver: &Solver,
) -> Result<(f64, Option<f64>), SolveError> {
    let data = CalibrationData {
        condition,
        measured,
        points: on
            .iter()
            .map(|&i| CalibrationPoint {
                condition: pts[i].condition,
                measured: pts[i].measured,
                std: Some(s * pts[i].measured),
            })
            .collect(),
    };
    let fits = vec![(
        Key::effective(FITTED).spelled(FrontEnd::Toml),
        prior.to_string(),
    )];
    let options = CalibrationOptions {
        mcmc: false,
        bands: false,
        model_error: ErrorModel::None,
        ..CalibrationOptions::default()
    };
    let r = calibrate(&pts[0].case, &data, &fits, FrontEnd::Toml, &options, solver)?;
    let c1 = &r.inputs[0];
    Ok((c1.map, c1.laplace_std))
}

/// The lognormal prior text of c1 whose logarithm is normal with mean `m` and standard
/// deviation `sd` (the parser takes a lognormal's own mean and standard deviation).
pub(super) fn lognormal_prior(m: f64, sd: f64) -> String {
    let mean = (m + 0.5 * sd * sd).exp();
    let std = mean * (sd * sd).exp_m1().sqrt();
    format!("lognormal:{mean:e}:{std:e}")
}
