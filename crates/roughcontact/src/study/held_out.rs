//! `validate calibration`: calibration judged on measurements it did not see, and the
//! discrepancy a calibrated prediction carries, learned from them (`calibrate
//! --model-error learned`). The procedure, each decision with its reason, is
//! docs/calibration.md's "The procedure, frozen before any held-out result"; in brief:
//!
//! 1. every series with at least `max(5, N + 2)` points: `vickers_c1` calibrated on `N`
//!    of its points chosen by a rule ([`CalibrateOn`], default spread 3), the rest
//!    predicted;
//! 2. each series calibrated first alone (uniform prior, a third to three times the row's
//!    c1), then with a lognormal prior on `c1 / c1_row` pooled from the other series of
//!    its material ([`Pooling`], DerSimonian-Laird);
//! 3. each point's error in the likelihood: the other series' pooled within-series
//!    standard deviation of `ln(measured / model)`;
//! 4. the calibrated prediction's error learned from the other series' held-out points
//!    (leave one series out, each programme weighted once): bias `a + b u`, variance
//!    `v0 + v1 u^2`, Student-t with Kish's effective number of series less 2, `u = ln(x /
//!    x_c)` against the calibration conditions' geometric mean; the uncalibrated model's
//!    band likewise;
//! 5. scored: RMS errors, coverage of the 50 % and 90 % bands, interval scores (ln), a
//!    series bootstrap, and the verdict ([`Verdict`]).
//!
//! Nothing is fitted to the held-out points of the series being predicted.

use std::collections::BTreeMap;

use rayon::prelude::*;
use schemars::JsonSchema;
use serde::Serialize;

use crate::case::data::{CalibrationData, CalibrationPoint, HeldOutRows, Measured};
use crate::case::CaseSpec;
use crate::study::calibrate::{self, calibrate, CalibrationOptions, ErrorModel, LearnedError};
use crate::study::validation::Stats;
use roughcontact_core::choices::{CalibrateOn, CalibrationError, Pooling};
use roughcontact_core::error::{ParamError, SolveError};
use roughcontact_core::params::{FrontEnd, Key, Name, Param};
use roughcontact_model::mechanics::solver::Solver;
use roughcontact_model::studies::discrepancy::{
    interval_score, series_bootstrap, Discrepancy, RandomEffects, Sample,
};

/// Series shorter than this are not used.
pub const MIN_SERIES_POINTS: usize = 5;
/// Points each series must keep to predict, beyond its calibration points.
pub const MIN_HELD_OUT: usize = 2;
/// The calibration points of the default rule.
pub const CALIBRATION_POINTS: usize = 3;
/// The 90 % band's coverage the verdict accepts (docs/calibration.md, decision 9).
pub const ACCEPTED_90: (f64, f64) = (0.80, 0.97);
/// The 50 % band's.
pub const ACCEPTED_50: (f64, f64) = (0.38, 0.62);
/// The fitted input.
pub const FITTED: Param = Param::VickersC1;
/// The fewest resamples of the series bootstrap.
pub const MIN_BOOTSTRAP: usize = 100;
/// The relative step of the sensitivity's central difference in ln c1.
const SENSITIVITY_STEP: f64 = 0.05;

/// How a held-out validation runs.
#[derive(Debug, Clone, PartialEq)]
pub struct HeldOutOptions {
    /// Which points of each series are calibrated on.
    pub calibrate_on: CalibrateOn,
    /// How many.
    pub points: usize,
    /// The prior of each series' c1.
    pub pooling: Pooling,
    /// Resamples of the series bootstrap.
    pub bootstrap: usize,
    /// Its seed.
    pub seed: u64,
}

impl Default for HeldOutOptions {
    fn default() -> Self {
        Self {
            calibrate_on: CalibrateOn::Spread,
            points: CALIBRATION_POINTS,
            pooling: Pooling::None,
            bootstrap: 2000,
            seed: 0,
        }
    }
}

impl HeldOutOptions {
    /// The options checked: points at least 1 (2 for spread and ends), at most what the
    /// shortest used series leaves; resamples at most a million.
    pub fn checked(&self) -> Result<(), ParamError> {
        let least = match self.calibrate_on {
            CalibrateOn::Lowest => 1,
            CalibrateOn::Spread | CalibrateOn::Ends => 2,
        };
        if self.points < least || self.points > 1000 {
            return Err(ParamError::invalid(
                Name::Other("calibration_points"),
                self.points as f64,
                format!(
                    "must be at least {least} for {} and at most 1000",
                    self.calibrate_on
                ),
            ));
        }
        // a 5-95 % interval needs resamples beyond its tails: with fewer than 100 it is
        // the resamples' own noise (none at all with 0, and the verdict would say no)
        if !(MIN_BOOTSTRAP..=1_000_000).contains(&self.bootstrap) {
            return Err(ParamError::invalid(
                Name::Other("bootstrap"),
                self.bootstrap as f64,
                format!("must be from {MIN_BOOTSTRAP} to 1000000 resamples"),
            ));
        }
        Ok(())
    }

    /// The fewest points a series needs to be used.
    pub fn min_series_points(&self) -> usize {
        MIN_SERIES_POINTS.max(self.points + MIN_HELD_OUT)
    }
}

/// The ranks (indices in condition order) of a series of `n` points that `rule` calibrates
/// on with `k` points (`k < n`).
pub fn calibration_ranks(rule: CalibrateOn, k: usize, n: usize) -> Vec<usize> {
    match rule {
        CalibrateOn::Lowest => (0..k).collect(),
        CalibrateOn::Ends => {
            let low = k.div_ceil(2);
            (0..low).chain(n - (k - low)..n).collect()
        }
        CalibrateOn::Spread => {
            let mut r: Vec<usize> = (0..k)
                .map(|i| {
                    let x = i as f64 * (n - 1) as f64 / (k - 1).max(1) as f64;
                    (x + 0.5).floor() as usize
                })
                .collect();
            r.dedup();
            r
        }
    }
}

/// A band's quantiles, SI.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, JsonSchema)]
pub struct Quantiles {
    /// 5 %.
    pub p05: f64,
    /// 25 %.
    pub p25: f64,
    /// 50 % (the point prediction).
    pub p50: f64,
    /// 75 %.
    pub p75: f64,
    /// 95 %.
    pub p95: f64,
}

impl Quantiles {
    fn of(q: [f64; 5]) -> Self {
        Self {
            p05: q[0],
            p25: q[1],
            p50: q[2],
            p75: q[3],
            p95: q[4],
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
    /// `ln(condition / x_c)`, `x_c` the series' calibration conditions' geometric mean.
    pub u: f64,
    /// The measurement (R_j, K/W, or h, W/(m^2 K)).
    pub measured: f64,
    /// `d ln y / d ln c1` of the uncalibrated model here.
    pub sensitivity: f64,
    /// The uncalibrated model.
    pub uncalibrated: f64,
    /// The uncalibrated model's learned band (its median the model with the learned bias).
    pub uncalibrated_band: Quantiles,
    /// The calibrated model at the MAP.
    pub calibrated_map: f64,
    /// The calibrated prediction's learned band (its median the prediction).
    pub calibrated_band: Quantiles,
    /// Whether calibrating is expected to help here (the calibrated band's learned spread
    /// no wider than the uncalibrated model's).
    pub calibration_helps: bool,
}

/// How a set of bands fared.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, JsonSchema)]
pub struct BandScores {
    /// The fraction of measurements inside the 50 % band.
    pub inside_50: f64,
    /// Inside the 90 % band.
    pub inside_90: f64,
    /// The mean interval score of the 50 % band, in ln (Gneiting and Raftery 2007).
    pub interval_score_50: f64,
    /// Of the 90 % band.
    pub interval_score_90: f64,
}

/// A summary of held-out points.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, JsonSchema)]
pub struct HeldOutStats {
    /// Held-out points.
    pub points: usize,
    /// The uncalibrated model's errors (`model / measured - 1`).
    pub uncalibrated: Stats,
    /// The uncalibrated model with its learned bias.
    pub uncalibrated_with_bias: Stats,
    /// The calibrated model at the MAP, without the learned bias.
    pub calibrated_map: Stats,
    /// The calibrated prediction (the MAP with the learned bias: the band's median).
    pub calibrated: Stats,
    /// The uncalibrated model's learned bands.
    pub uncalibrated_band: BandScores,
    /// The calibrated predictions' bands.
    pub calibrated_band: BandScores,
    /// Points where calibrating is expected not to help.
    pub calibration_not_helping: usize,
}

impl HeldOutStats {
    /// The statistics of some held-out points.
    pub fn of<'a>(points: impl Iterator<Item = &'a HeldOutPoint>) -> Self {
        let pts: Vec<&HeldOutPoint> = points.collect();
        let n = pts.len().max(1) as f64;
        let rel = |f: &dyn Fn(&HeldOutPoint) -> f64| {
            Stats::of(
                &pts.iter()
                    .map(|p| f(p) / p.measured - 1.0)
                    .collect::<Vec<_>>(),
            )
        };
        let scores = |b: &dyn Fn(&HeldOutPoint) -> Quantiles| {
            let inside = |lo: f64, hi: f64, y: f64| lo <= y && y <= hi;
            let (mut i50, mut i90, mut s50, mut s90) = (0.0, 0.0, 0.0, 0.0);
            for p in &pts {
                let q = b(p);
                i50 += f64::from(u8::from(inside(q.p25, q.p75, p.measured)));
                i90 += f64::from(u8::from(inside(q.p05, q.p95, p.measured)));
                let y = p.measured.ln();
                s50 += interval_score(q.p25.ln(), q.p75.ln(), y, 0.5);
                s90 += interval_score(q.p05.ln(), q.p95.ln(), y, 0.1);
            }
            BandScores {
                inside_50: i50 / n,
                inside_90: i90 / n,
                interval_score_50: s50 / n,
                interval_score_90: s90 / n,
            }
        };
        Self {
            points: pts.len(),
            uncalibrated: rel(&|p| p.uncalibrated),
            uncalibrated_with_bias: rel(&|p| p.uncalibrated_band.p50),
            calibrated_map: rel(&|p| p.calibrated_map),
            calibrated: rel(&|p| p.calibrated_band.p50),
            uncalibrated_band: scores(&|p| p.uncalibrated_band),
            calibrated_band: scores(&|p| p.calibrated_band),
            calibration_not_helping: pts.iter().filter(|p| !p.calibration_helps).count(),
        }
    }
}

/// One series: what it was calibrated on, what came out, how its held-out points fared.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct HeldOutSeries {
    /// The series (table and test, or the specimen pair).
    pub series: String,
    /// Its experimental programme.
    pub programme: String,
    /// Its material (the pooling's group).
    pub material: String,
    /// Its points.
    pub points: usize,
    /// The conditions calibrated on, SI.
    pub calibrated_on: Vec<f64>,
    /// The relative error `s` given to each calibration point (the other series'
    /// within-series standard deviation, ln).
    pub error: f64,
    /// The row's own c1, Pa.
    pub given_c1: f64,
    /// The pooled prior's median of c1, Pa, and its geometric standard deviation (none
    /// without pooling, or with too few other series).
    pub pooled_prior: Option<[f64; 2]>,
    /// The calibrated c1 at the MAP, Pa.
    pub map_c1: f64,
    /// Its Laplace standard deviation, Pa (none where the Hessian is not positive
    /// definite).
    pub c1_std: Option<f64>,
    /// Its held-out points' statistics.
    pub stats: HeldOutStats,
    /// The held-out points.
    pub held_out: Vec<HeldOutPoint>,
}

/// The 5-95 % intervals of a series bootstrap of the overall statistics.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, JsonSchema)]
pub struct Bootstrap {
    /// Resamples.
    pub draws: usize,
    /// Seed.
    pub seed: u64,
    /// Inside the calibrated 50 % band.
    pub inside_50: [f64; 2],
    /// Inside the calibrated 90 % band.
    pub inside_90: [f64; 2],
    /// The calibrated RMS error less the uncalibrated model's.
    pub rms_difference: [f64; 2],
    /// The calibrated 90 % interval score less the uncalibrated band's.
    pub interval_score_90_difference: [f64; 2],
}

/// Whether calibration earns its place on the file (docs/calibration.md, decision 9).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, JsonSchema)]
pub struct Verdict {
    /// The calibrated RMS error no higher than the uncalibrated model's.
    pub rms_no_worse: bool,
    /// The calibrated 90 % interval score no higher than the uncalibrated band's.
    pub interval_score_no_worse: bool,
    /// The bootstrap interval of the 90 % coverage meets [`ACCEPTED_90`].
    pub coverage_90_consistent: bool,
    /// The bootstrap interval of the 50 % coverage meets [`ACCEPTED_50`].
    pub coverage_50_consistent: bool,
    /// All four.
    pub earns_its_place: bool,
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
    /// The fitted input (its key).
    pub fitted: &'static str,
    /// Which points each series is calibrated on.
    pub calibrate_on: CalibrateOn,
    /// How many.
    pub calibration_points: usize,
    /// The prior of each series' c1.
    pub pooling: Pooling,
    /// The mean sensitivity `d ln y / d ln c1` of the used series' points by thirds of
    /// each series' range (lowest, middle, highest conditions): where c1 is identified.
    pub sensitivity_by_third: [f64; 3],
    /// All held-out points.
    pub overall: HeldOutStats,
    /// The series bootstrap of `overall`.
    pub bootstrap: Bootstrap,
    /// The verdict.
    pub verdict: Verdict,
    /// The discrepancy learned from every series (what `calibrate --model-error learned`
    /// uses for a case of this kind).
    pub learned: LearnedError,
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

/// A series of a file.
struct Series {
    name: String,
    programme: String,
    material: String,
    points: Vec<Point>,
}

/// The series of `rows` in file order, each sorted by its condition; the measured kind
/// and the condition key.
fn series(rows: HeldOutRows<'_>) -> (Vec<Series>, Measured, Param) {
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
fn within_series_sd(residuals: &[Vec<f64>], skip: Option<usize>) -> f64 {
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
struct Fitted {
    /// Its index in the file's series.
    index: usize,
    error: f64,
    given_c1: f64,
    calibrated_on: Vec<f64>,
    pooled_prior: Option<[f64; 2]>,
    map_c1: f64,
    c1_std: Option<f64>,
    /// Per held-out point: (u, sensitivity, uncalibrated, calibrated at the MAP).
    held: Vec<(usize, f64, f64, f64, f64)>,
}

/// The calibration of one series' points `on` with the c1 prior `prior` (text) and each
/// point's error `s`: the MAP c1 and its Laplace standard deviation.
fn calibrate_series(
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
fn lognormal_prior(m: f64, sd: f64) -> String {
    let mean = (m + 0.5 * sd * sd).exp();
    let std = mean * (sd * sd).exp_m1().sqrt();
    format!("lognormal:{mean:e}:{std:e}")
}

/// Everything up to the held-out errors: the file's series, which are used, their
/// calibrations (with pooling), and the model at their held-out points.
struct Study {
    all: Vec<Series>,
    measured: Measured,
    condition: Param,
    fitted: Vec<Fitted>,
    within_all: f64,
    sensitivity_by_third: [f64; 3],
}

impl Study {
    fn run(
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
    fn samples(&self, skip: Option<usize>) -> (Vec<Sample>, Vec<Sample>) {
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
    fn learn(&self, skip: Option<usize>) -> Result<(Discrepancy, Discrepancy), SolveError> {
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
    fn learned(&self, data: &str, options: &HeldOutOptions) -> Result<LearnedError, SolveError> {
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

/// Runs the held-out validation on `rows` (module docs); `data` names the file in the
/// report; `progress` is called once per series calibration.
pub fn validate_calibration(
    rows: HeldOutRows<'_>,
    data: &str,
    options: &HeldOutOptions,
    solver: &Solver,
    progress: &(dyn Fn() + Sync),
) -> Result<CalibrationValidation, SolveError> {
    let study = Study::run(rows, options, solver, progress)?;
    let mut out = Vec::with_capacity(study.fitted.len());
    for (k, f) in study.fitted.iter().enumerate() {
        let (cal, unc) = study.learn(Some(k))?;
        let s = &study.all[f.index];
        let held_out: Vec<HeldOutPoint> = f
            .held
            .iter()
            .map(|&(r, u, sensitivity, uncalibrated, calibrated)| {
                let p = &s.points[r];
                HeldOutPoint {
                    case_id: p.case_id.clone(),
                    condition: p.condition,
                    u,
                    measured: p.measured,
                    sensitivity,
                    uncalibrated,
                    uncalibrated_band: Quantiles::of(unc.band(uncalibrated, u, 1.0)),
                    calibrated_map: calibrated,
                    calibrated_band: Quantiles::of(cal.band(calibrated, u, 1.0)),
                    calibration_helps: cal.spread(u) <= unc.spread(u),
                }
            })
            .collect();
        out.push(HeldOutSeries {
            series: s.name.clone(),
            programme: s.programme.clone(),
            material: s.material.clone(),
            points: s.points.len(),
            calibrated_on: f.calibrated_on.clone(),
            error: f.error,
            given_c1: f.given_c1,
            pooled_prior: f.pooled_prior,
            map_c1: f.map_c1,
            c1_std: f.c1_std,
            stats: HeldOutStats::of(held_out.iter()),
            held_out,
        });
    }
    let overall = HeldOutStats::of(out.iter().flat_map(|s| s.held_out.iter()));
    let stat = |pick: &[usize]| {
        let o = HeldOutStats::of(pick.iter().flat_map(|&i| out[i].held_out.iter()));
        vec![
            o.calibrated_band.inside_50,
            o.calibrated_band.inside_90,
            o.calibrated.rms_relative_error - o.uncalibrated.rms_relative_error,
            o.calibrated_band.interval_score_90 - o.uncalibrated_band.interval_score_90,
        ]
    };
    let b = series_bootstrap(out.len(), options.bootstrap, options.seed, &stat);
    let none = [f64::NAN; 2];
    let bootstrap = Bootstrap {
        draws: options.bootstrap,
        seed: options.seed,
        inside_50: b.first().copied().unwrap_or(none),
        inside_90: b.get(1).copied().unwrap_or(none),
        rms_difference: b.get(2).copied().unwrap_or(none),
        interval_score_90_difference: b.get(3).copied().unwrap_or(none),
    };
    let meets = |i: [f64; 2], (lo, hi): (f64, f64)| i[0] <= hi && i[1] >= lo;
    let rms_no_worse =
        overall.calibrated.rms_relative_error <= overall.uncalibrated.rms_relative_error;
    let interval_score_no_worse =
        overall.calibrated_band.interval_score_90 <= overall.uncalibrated_band.interval_score_90;
    let coverage_90_consistent = meets(bootstrap.inside_90, ACCEPTED_90);
    let coverage_50_consistent = meets(bootstrap.inside_50, ACCEPTED_50);
    let verdict = Verdict {
        rms_no_worse,
        interval_score_no_worse,
        coverage_90_consistent,
        coverage_50_consistent,
        earns_its_place: rms_no_worse
            && interval_score_no_worse
            && coverage_90_consistent
            && coverage_50_consistent,
    };
    let report = CalibrationValidation {
        command: "validate calibration",
        data: data.to_string(),
        measured: study.measured,
        condition: study.condition.info().name,
        fitted: FITTED.info().name,
        calibrate_on: options.calibrate_on,
        calibration_points: options.points,
        pooling: options.pooling,
        sensitivity_by_third: study.sensitivity_by_third,
        overall,
        bootstrap,
        verdict,
        learned: study.learned(data, options)?,
        series: out,
    };
    // every number of the result checked, as every report's
    crate::finite::check(&report)?;
    Ok(report)
}

/// The shipped file a calibration of `case` measuring `measured` against `condition`
/// learns its model error from: the flat-flat file for a flat joint, the sphere-flat file
/// otherwise; a quantity or condition the files do not vary is refused.
fn shipped_file(case: &CaseSpec, measured: Measured, condition: Param) -> Result<bool, ParamError> {
    let flat = case.get(Param::Radius).is_some_and(|r| r == f64::INFINITY);
    let refuse = |why: String| {
        ParamError::invalid(
            Name::Key(Key::effective(Param::ModelError)),
            f64::NAN,
            format!("{}: {why}", CalibrationError::Learned),
        )
    };
    if !measured.is_thermal() {
        return Err(refuse(format!(
            "the shipped measurements are joint resistances and conductances, not {}",
            measured.name()
        )));
    }
    if !matches!(condition, Param::Load | Param::Pressure) {
        return Err(refuse(format!(
            "the shipped measurements vary the load (or pressure), not {}: the learned \
             error is a function of the load relative to the calibration's",
            condition.info().name
        )));
    }
    if case.get(Param::GasPressure).is_some_and(|p| p > 0.0) {
        return Err(refuse(
            "the shipped measurements are in a vacuum: their learned error says nothing of a \
             gas-filled gap"
                .to_string(),
        ));
    }
    Ok(flat)
}

/// The model error of a calibration of `case` on `data` for the choice `choice`: the
/// learned one from the shipped file of the case's kind (flat-flat or sphere-flat; learned
/// once per process, a few seconds), with `validate calibration`'s default procedure.
pub fn model_error_of(
    choice: CalibrationError,
    case: &CaseSpec,
    data: &CalibrationData,
) -> Result<ErrorModel, SolveError> {
    use std::sync::OnceLock;
    static FLAT: OnceLock<Result<LearnedError, SolveError>> = OnceLock::new();
    static SPHERE: OnceLock<Result<LearnedError, SolveError>> = OnceLock::new();
    match choice {
        CalibrationError::None => Ok(ErrorModel::None),
        CalibrationError::Validation => Ok(ErrorModel::Validation),
        CalibrationError::Learned => {
            let flat = shipped_file(case, data.measured, data.condition)?;
            let learn = |flat: bool| -> Result<LearnedError, SolveError> {
                let solver = Solver::default();
                let options = HeldOutOptions::default();
                let internal = |e: crate::case::data::DataError| SolveError::NonFinite {
                    quantity: if flat {
                        "shipped_flat_flat_data"
                    } else {
                        "shipped_sphere_flat_data"
                    },
                    value: e.line as f64,
                };
                if flat {
                    let rows =
                        crate::case::data::read_conforming_data(crate::case::data::CONFORMING_DATA)
                            .map_err(internal)?;
                    Study::run(HeldOutRows::FlatFlat(&rows), &options, &solver, &|| {})?
                        .learned("data/conforming-vacuum-hegazy1985.csv", &options)
                } else {
                    let rows =
                        crate::case::data::read_thermal_data(crate::case::data::THERMAL_DATA)
                            .map_err(internal)?;
                    Study::run(HeldOutRows::SphereFlat(&rows), &options, &solver, &|| {})?
                        .learned("data/nonconforming-vacuum-bahrami2004.csv", &options)
                }
            };
            let cell = if flat { &FLAT } else { &SPHERE };
            cell.get_or_init(|| learn(flat))
                .clone()
                .map(|l| ErrorModel::Learned(Box::new(l)))
        }
    }
}
