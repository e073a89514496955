//! What a held-out validation is asked ([`HeldOutOptions`], the rule of the calibration
//! points) and what it answers ([`CalibrationValidation`]: points, scores, bootstrap, verdict).

use schemars::JsonSchema;
use serde::Serialize;

use crate::case::data::Measured;
use crate::study::calibrate::LearnedError;
use crate::study::validation::Stats;
use roughcontact_core::choices::{CalibrateOn, Pooling};
use roughcontact_core::error::ParamError;
use roughcontact_core::params::{Name, Param};
use roughcontact_model::studies::discrepancy::interval_score;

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
    pub(super) fn of(q: [f64; 5]) -> Self {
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
