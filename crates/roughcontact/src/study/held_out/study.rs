//! The study itself: every series calibrated alone and pooled, the discrepancy learned
//! leaving each series out, the held-out points predicted and scored.

use std::collections::BTreeMap;

use rayon::prelude::*;

use crate::case::data::{HeldOutRows, Measured};
use crate::study::calibrate::{self, LearnedError};
use roughcontact_core::choices::Pooling;
use roughcontact_core::error::{ParamError, SolveError};
use roughcontact_core::params::{Name, Param};
use roughcontact_model::mechanics::solver::Solver;
use roughcontact_model::studies::discrepancy::{Discrepancy, RandomEffects, Sample};

use super::results::*;
use super::series::*;

/// Everything up to the held-out errors: the file's series, which are used, their
/// calibrations (with pooling), and the model at their held-out points.
pub(super) struct Study {
    pub(super) all: Vec<Series>,
    pub(super) measured: Measured,
    pub(super) condition: Param,
    pub(super) fitted: Vec<Fitted>,
    pub(super) within_all: f64,
    pub(super) sensitivity_by_third: [f64; 3],
}

impl Study {
    pub(super) fn run(
        rows: HeldOutRows<'_>,
        options: &HeldOutOptions,
        solver: &Solver,
        progress: &(dyn Fn() + Sync),
    ) -> Result<Self, SolveError> {
        options.checked()?;
        let (all, measured, condition) = series(rows);
        let least = options.min_series_points();
        let used: Vec<usize> = (0..all.len())
            .filter(|&i| all[i].points.len() >= least)
            .collect();
        if used.len() < 4 {
            return Err(ParamError::invalid(
                Name::Other("data"),
                used.len() as f64,
                format!(
                    "series of at least {least} points are too few ({} of {} series): a \
                     held-out calibration needs four at least (each series' error is learned \
                     from three others at least)",
                    used.len(),
                    all.len()
                ),
            )
            .into());
        }
        // the uncalibrated model at every point, and its sensitivity to c1 at the used
        let model: Vec<Vec<f64>> = all
            .iter()
            .map(|s| {
                s.points
                    .par_iter()
                    .map(|p| calibrate::evaluate(measured, &p.case, solver))
                    .collect::<Result<Vec<f64>, SolveError>>()
            })
            .collect::<Result<_, _>>()?;
        let residuals: Vec<Vec<f64>> = all
            .iter()
            .zip(&model)
            .map(|(s, m)| {
                s.points
                    .iter()
                    .zip(m)
                    .map(|(p, f)| (p.measured / f).ln())
                    .collect()
            })
            .collect();
        let at_c1 = |p: &Point, c1: f64, condition_value: f64| -> Result<f64, SolveError> {
            let mut c = p.case.clone();
            c.set(FITTED, c1)?;
            c.set(condition, condition_value)?;
            calibrate::evaluate(measured, &c, solver)
        };
        let sensitivity: Vec<Vec<f64>> = used
            .iter()
            .map(|&i| {
                all[i]
                    .points
                    .par_iter()
                    .map(|p| {
                        let c1 = p.case.get(FITTED).unwrap_or(f64::NAN);
                        let up = at_c1(p, c1 * SENSITIVITY_STEP.exp(), p.condition)?;
                        let down = at_c1(p, c1 * (-SENSITIVITY_STEP).exp(), p.condition)?;
                        Ok((up / down).ln() / (2.0 * SENSITIVITY_STEP))
                    })
                    .collect::<Result<Vec<f64>, SolveError>>()
            })
            .collect::<Result<_, _>>()?;
        let mut thirds = [(0.0, 0usize); 3];
        for s in &sensitivity {
            for (k, v) in s.iter().enumerate() {
                let t = (3 * k / s.len()).min(2);
                thirds[t].0 += v;
                thirds[t].1 += 1;
            }
        }
        let sensitivity_by_third = thirds.map(|(s, n)| s / n.max(1) as f64);
        // stage 1: each used series alone, uniform prior
        let ranks: Vec<Vec<usize>> = used
            .iter()
            .map(|&i| calibration_ranks(options.calibrate_on, options.points, all[i].points.len()))
            .collect();
        let errors: Vec<f64> = used
            .iter()
            .map(|&i| within_series_sd(&residuals, Some(i)))
            .collect();
        let given: Vec<f64> = used
            .iter()
            .map(|&i| all[i].points[0].case.get(FITTED).unwrap_or(f64::NAN))
            .collect();
        let stage1: Vec<(f64, Option<f64>)> = used
            .iter()
            .enumerate()
            .map(|(k, &i)| {
                let prior = format!("uniform:{:e}:{:e}", given[k] / 3.0, given[k] * 3.0);
                let r = calibrate_series(
                    &all[i].points,
                    &ranks[k],
                    &prior,
                    errors[k],
                    measured,
                    condition,
                    solver,
                );
                progress();
                r
            })
            .collect::<Result<_, _>>()?;
        // ln(c1 / c1_row) and its variance, where the Laplace covariance exists
        let pool_input: Vec<Option<(f64, f64)>> = stage1
            .iter()
            .zip(&given)
            .map(|(&(map, sd), &g)| sd.map(|sd| ((map / g).ln(), (sd / map).powi(2))))
            .collect();
        // stage 2: each series with a prior pooled from the others of its material
        let mut fitted = Vec::with_capacity(used.len());
        for (k, &i) in used.iter().enumerate() {
            let (mut map, mut sd) = stage1[k];
            let mut pooled_prior = None;
            if options.pooling == Pooling::Material {
                let others = |same: bool| -> Vec<(f64, f64)> {
                    used.iter()
                        .enumerate()
                        .filter(|&(m, &j)| m != k && (!same || all[j].material == all[i].material))
                        .filter_map(|(m, _)| pool_input[m])
                        .collect()
                };
                let mut pool = others(true);
                if pool.len() < 2 {
                    pool = others(false);
                }
                if let Some(re) = RandomEffects::of(&pool) {
                    let m = given[k].ln() + re.mean;
                    let s = re.predictive_variance().sqrt();
                    pooled_prior = Some([m.exp(), s.exp()]);
                    (map, sd) = calibrate_series(
                        &all[i].points,
                        &ranks[k],
                        &lognormal_prior(m, s),
                        errors[k],
                        measured,
                        condition,
                        solver,
                    )?;
                }
            }
            let pts = &all[i].points;
            let x_c = (ranks[k].iter().map(|&r| pts[r].condition.ln()).sum::<f64>()
                / ranks[k].len() as f64)
                .exp();
            let held_ranks: Vec<usize> = (0..pts.len()).filter(|r| !ranks[k].contains(r)).collect();
            let held = held_ranks
                .par_iter()
                .map(|&r| {
                    let p = &pts[r];
                    let cal = at_c1(p, map, p.condition)?;
                    Ok((
                        r,
                        (p.condition / x_c).ln(),
                        sensitivity[k][r],
                        model[i][r],
                        cal,
                    ))
                })
                .collect::<Result<Vec<_>, SolveError>>()?;
            fitted.push(Fitted {
                index: i,
                error: errors[k],
                given_c1: given[k],
                calibrated_on: ranks[k].iter().map(|&r| pts[r].condition).collect(),
                pooled_prior,
                map_c1: map,
                c1_std: sd,
                held,
            });
            progress();
        }
        Ok(Self {
            within_all: within_series_sd(&residuals, None),
            all,
            measured,
            condition,
            fitted,
            sensitivity_by_third,
        })
    }

    /// The held-out errors of every used series but `skip`, calibrated and uncalibrated,
    /// each programme weighted once, each series' points sharing its weight.
    pub(super) fn samples(&self, skip: Option<usize>) -> (Vec<Sample>, Vec<Sample>) {
        let mut per_programme: BTreeMap<&str, usize> = BTreeMap::new();
        for (k, f) in self.fitted.iter().enumerate() {
            if Some(k) != skip {
                *per_programme
                    .entry(self.all[f.index].programme.as_str())
                    .or_default() += 1;
            }
        }
        let (mut cal, mut unc) = (Vec::new(), Vec::new());
        for (k, f) in self.fitted.iter().enumerate() {
            if Some(k) == skip || f.held.is_empty() {
                continue;
            }
            let siblings = per_programme[self.all[f.index].programme.as_str()] as f64;
            let w = 1.0 / siblings / f.held.len() as f64;
            for &(r, u, _, uncalibrated, calibrated) in &f.held {
                let y = self.all[f.index].points[r].measured;
                cal.push(Sample {
                    u,
                    error: (y / calibrated).ln(),
                    weight: w,
                    series: k,
                });
                unc.push(Sample {
                    u,
                    error: (y / uncalibrated).ln(),
                    weight: w,
                    series: k,
                });
            }
        }
        (cal, unc)
    }

    /// The calibrated and uncalibrated discrepancies learned from every used series but
    /// `skip`.
    pub(super) fn learn(
        &self,
        skip: Option<usize>,
    ) -> Result<(Discrepancy, Discrepancy), SolveError> {
        let (cal, unc) = self.samples(skip);
        match (Discrepancy::learn(&cal), Discrepancy::learn(&unc)) {
            (Some(c), Some(u)) => Ok((c, u)),
            _ => Err(ParamError::invalid(
                Name::Other("data"),
                self.fitted.len() as f64,
                "series are too few to learn the error from: the other series weigh less than \
                 three independent ones (each programme counts once)"
                    .to_string(),
            )
            .into()),
        }
    }

    /// The learned error of every used series, for a calibration of a case of this kind.
    pub(super) fn learned(
        &self,
        data: &str,
        options: &HeldOutOptions,
    ) -> Result<LearnedError, SolveError> {
        let (calibrated, uncalibrated) = self.learn(None)?;
        Ok(LearnedError {
            data: data.to_string(),
            measured: self.measured,
            series: self.fitted.len(),
            fitted: FITTED.info().name,
            calibrate_on: options.calibrate_on,
            calibration_points: options.points,
            within_series: self.within_all,
            calibrated,
            uncalibrated,
        })
    }
}
