//! The learned discrepancy of a prediction procedure: the error that a fixed way of
//! predicting (the model alone, or the model calibrated on a few points of a series)
//! makes on measurements it did not see, learned from its own held-out errors on other
//! series, as a function of `u`, the condition relative to the calibration conditions
//! (docs/calibration.md, "The procedure, frozen before any held-out result").
//!
//! Numerics only: the weighted least-squares mean `a + b u` and variance `v0 + v1 u^2` of
//! the errors (in `ln y`), the Student-t predictive with Kish's effective number of
//! series, the interval score of Gneiting and Raftery (2007), DerSimonian and Laird's
//! random-effects pool (partial pooling of a fitted input across series), and the series
//! bootstrap.

use rand_core::{Rng, SeedableRng};
use schemars::JsonSchema;
use serde::Serialize;

use crate::studies::uncertainty::dist::student_t_quantile;
use crate::studies::uncertainty::stats::percentile;

/// The quantiles of a predictive band, fractions: 5, 25, 50, 75 and 95 %.
pub const BAND_QUANTILES: [f64; 5] = [0.05, 0.25, 0.5, 0.75, 0.95];

/// One held-out error the discrepancy learns from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// The condition relative to the calibration conditions, `ln(x / x_c)`.
    pub u: f64,
    /// The error, `ln(measured / predicted)`.
    pub error: f64,
    /// The point's weight (its series' weight shared among the series' points).
    pub weight: f64,
    /// The series it belongs to (an index).
    pub series: usize,
}

/// A learned discrepancy: the mean and variance of the errors against `u`, and the
/// Student-t predictive they give.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, JsonSchema)]
pub struct Discrepancy {
    /// The mean error `a + b u`: `[a, b]` (ln).
    pub bias: [f64; 2],
    /// The error variance about the mean, `v0 + v1 u^2`: `[v0, v1]` (ln^2), scaled by
    /// `n_eff / (n_eff - 2)` for the two mean coefficients.
    pub variance: [f64; 2],
    /// Kish's effective number of series, `(sum W)^2 / sum W^2` of the series' weights.
    pub effective_series: f64,
    /// The Student-t degrees of freedom, `n_eff - 2`.
    pub degrees_of_freedom: f64,
    /// The range of `u` the errors span: a prediction outside it extrapolates the fit.
    pub u_range: [f64; 2],
    /// Errors learned from.
    pub points: usize,
    /// Series they came from.
    pub series: usize,
}

/// Weighted sums of a straight-line fit `y = c0 + c1 x`.
fn line(points: impl Iterator<Item = (f64, f64, f64)>) -> Option<[f64; 2]> {
    let (mut w, mut sx, mut sxx, mut sy, mut sxy) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for (x, y, wt) in points {
        w += wt;
        sx += wt * x;
        sxx += wt * x * x;
        sy += wt * y;
        sxy += wt * x * y;
    }
    if w.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
        return None;
    }
    let det = w * sxx - sx * sx;
    // all x alike (to roundoff): the mean alone
    if det.partial_cmp(&(1e-12 * w * sxx.max(f64::MIN_POSITIVE)))
        != Some(std::cmp::Ordering::Greater)
    {
        return Some([sy / w, 0.0]);
    }
    let c1 = (w * sxy - sx * sy) / det;
    Some([(sy - c1 * sx) / w, c1])
}

impl Discrepancy {
    /// The discrepancy of `samples`; none with fewer than three effective series (no
    /// degree of freedom left for the spread) or no weight.
    pub fn learn(samples: &[Sample]) -> Option<Self> {
        let kept: Vec<&Sample> = samples
            .iter()
            .filter(|s| s.weight > 0.0 && s.u.is_finite() && s.error.is_finite())
            .collect();
        if kept.is_empty() {
            return None;
        }
        let mut by_series: std::collections::BTreeMap<usize, f64> = Default::default();
        for s in &kept {
            *by_series.entry(s.series).or_default() += s.weight;
        }
        let total: f64 = by_series.values().sum();
        let squares: f64 = by_series.values().map(|w| w * w).sum();
        let n_eff = total * total / squares;
        if n_eff.is_nan() || n_eff <= 2.0 {
            return None;
        }
        let bias = line(kept.iter().map(|s| (s.u, s.error, s.weight)))?;
        let r2: Vec<(f64, f64, f64)> = kept
            .iter()
            .map(|s| {
                let r = s.error - bias[0] - bias[1] * s.u;
                (s.u * s.u, r * r, s.weight)
            })
            .collect();
        let mut v = line(r2.iter().copied())?;
        if v[1] < 0.0 {
            // no growth with |u|: the weighted mean square
            v = [r2.iter().map(|(_, r, w)| r * w).sum::<f64>() / total, 0.0];
        } else if v[0] < 0.0 {
            // growth alone: through the origin
            let num: f64 = r2.iter().map(|(x, r, w)| w * x * r).sum();
            let den: f64 = r2.iter().map(|(x, _, w)| w * x * x).sum();
            v = [0.0, if den > 0.0 { num / den } else { 0.0 }];
        }
        let scale = n_eff / (n_eff - 2.0);
        let (lo, hi) = kept
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), s| {
                (a.min(s.u), b.max(s.u))
            });
        Some(Self {
            bias,
            variance: [v[0] * scale, v[1] * scale],
            effective_series: n_eff,
            degrees_of_freedom: n_eff - 2.0,
            u_range: [lo, hi],
            points: kept.len(),
            series: by_series.len(),
        })
    }

    /// The mean error at `u` (ln): the bias correction.
    pub fn mean(&self, u: f64) -> f64 {
        self.bias[0] + self.bias[1] * u
    }

    /// The predictive standard deviation at `u` (ln): the variance there, widened by the
    /// mean's own uncertainty (`1 + 1/n_eff`).
    pub fn spread(&self, u: f64) -> f64 {
        ((self.variance[0] + self.variance[1] * u * u) * (1.0 + 1.0 / self.effective_series)).sqrt()
    }

    /// The `p` quantile of the error at `u` (ln): `mean + t_nu(p) spread`.
    pub fn quantile(&self, u: f64, p: f64) -> f64 {
        self.mean(u) + student_t_quantile(p, self.degrees_of_freedom) * self.spread(u)
    }

    /// The [`BAND_QUANTILES`] of a quantity predicted as `f` at `u` with this error in its
    /// logarithm, or (`sign` negative) in its reciprocal's (a resistance against a
    /// conductance): `f exp(+-q(u, p))`.
    pub fn band(&self, f: f64, u: f64, sign: f64) -> [f64; 5] {
        BAND_QUANTILES.map(|p| {
            let e = if sign > 0.0 {
                self.quantile(u, p)
            } else {
                -self.quantile(u, 1.0 - p)
            };
            f * e.exp()
        })
    }

    /// Whether `u` lies inside the range the errors were learned on.
    pub fn covers(&self, u: f64) -> bool {
        u >= self.u_range[0] && u <= self.u_range[1]
    }
}

/// The interval score of the central `1 - alpha` interval `[lower, upper]` for the
/// outcome `y` (Gneiting and Raftery 2007, Eq. 43): its width plus `2/alpha` times the
/// distance by which `y` falls outside it. Lower is better; a wider band pays for its
/// width, a narrower one for its misses.
pub fn interval_score(lower: f64, upper: f64, y: f64, alpha: f64) -> f64 {
    (upper - lower) + (2.0 / alpha) * (lower - y).max(0.0) + (2.0 / alpha) * (y - upper).max(0.0)
}

/// DerSimonian and Laird's (1986) random-effects estimate from per-series estimates and
/// their variances: the mean, the between-series variance `tau^2` (moment estimate, at
/// least 0) and the mean's variance.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, JsonSchema)]
pub struct RandomEffects {
    /// The pooled mean.
    pub mean: f64,
    /// The between-series variance.
    pub tau2: f64,
    /// The pooled mean's variance.
    pub mean_variance: f64,
    /// Estimates pooled.
    pub series: usize,
}

impl RandomEffects {
    /// The pool of `(estimate, variance)` pairs; none with fewer than two or a variance
    /// that is not finite and positive.
    pub fn of(estimates: &[(f64, f64)]) -> Option<Self> {
        let m = estimates.len();
        if m < 2
            || estimates
                .iter()
                .any(|(x, v)| !(x.is_finite() && v.is_finite() && *v > 0.0))
        {
            return None;
        }
        let w: Vec<f64> = estimates.iter().map(|(_, v)| 1.0 / v).collect();
        let sw: f64 = w.iter().sum();
        let sw2: f64 = w.iter().map(|w| w * w).sum();
        let fixed = estimates
            .iter()
            .zip(&w)
            .map(|((x, _), w)| w * x)
            .sum::<f64>()
            / sw;
        let q: f64 = estimates
            .iter()
            .zip(&w)
            .map(|((x, _), w)| w * (x - fixed).powi(2))
            .sum();
        let tau2 = ((q - (m as f64 - 1.0)) / (sw - sw2 / sw)).max(0.0);
        let ws: Vec<f64> = estimates.iter().map(|(_, v)| 1.0 / (v + tau2)).collect();
        let sws: f64 = ws.iter().sum();
        Some(Self {
            mean: estimates
                .iter()
                .zip(&ws)
                .map(|((x, _), w)| w * x)
                .sum::<f64>()
                / sws,
            tau2,
            mean_variance: 1.0 / sws,
            series: m,
        })
    }

    /// The predictive variance of a new series' value: `tau^2` plus the mean's variance.
    pub fn predictive_variance(&self) -> f64 {
        self.tau2 + self.mean_variance
    }
}

/// The 5-95 % interval of each statistic `stat` over `draws` bootstrap resamples of
/// `series` series (drawn with replacement, seeded): `stat` gets the indices of one
/// resample and returns its statistics.
pub fn series_bootstrap(
    series: usize,
    draws: usize,
    seed: u64,
    stat: &(dyn Fn(&[usize]) -> Vec<f64> + Sync),
) -> Vec<[f64; 2]> {
    use rayon::prelude::*;
    if series == 0 || draws == 0 {
        return Vec::new();
    }
    // each resample from a stream of its own: the same intervals on any number of threads
    let values: Vec<Vec<f64>> = (0..draws)
        .into_par_iter()
        .map(|d| {
            let mut rng = rand_pcg::Pcg64::seed_from_u64(
                seed ^ (d as u64).wrapping_mul(0x9e37_79b9_7f4a_7c15) ^ 0x2545_f491_4f6c_dd1d,
            );
            let pick: Vec<usize> = (0..series)
                .map(|_| (rng.next_u64() % series as u64) as usize)
                .collect();
            stat(&pick)
        })
        .collect();
    let dims = values.first().map_or(0, Vec::len);
    (0..dims)
        .map(|k| {
            let mut v: Vec<f64> = values
                .iter()
                .map(|s| s[k])
                .filter(|x| x.is_finite())
                .collect();
            v.sort_by(f64::total_cmp);
            if v.is_empty() {
                [f64::NAN, f64::NAN]
            } else {
                [percentile(&v, 5.0), percentile(&v, 95.0)]
            }
        })
        .collect()
}

#[cfg(test)]
#[allow(clippy::float_cmp)] // exact: counts, a maximum of zero, sums of exact binary fractions
mod tests {
    use super::*;

    fn samples(points: &[(f64, f64)], per_series: usize) -> Vec<Sample> {
        points
            .iter()
            .enumerate()
            .map(|(i, &(u, e))| Sample {
                u,
                error: e,
                weight: 1.0 / per_series as f64,
                series: i / per_series,
            })
            .collect()
    }

    #[test]
    fn a_straight_line_of_errors_is_its_own_bias_with_no_spread() {
        let pts: Vec<(f64, f64)> = (0..12)
            .map(|i| {
                let u = -1.0 + 0.2 * i as f64;
                (u, 0.1 - 0.3 * u)
            })
            .collect();
        let d = Discrepancy::learn(&samples(&pts, 3)).unwrap();
        assert!((d.bias[0] - 0.1).abs() < 1e-12 && (d.bias[1] + 0.3).abs() < 1e-12);
        assert!(d.variance[0].abs() < 1e-20 && d.variance[1].abs() < 1e-20);
        // four series of equal weight: n_eff 4, nu 2
        assert!((d.effective_series - 4.0).abs() < 1e-12);
        assert_eq!(d.degrees_of_freedom, 2.0);
        assert_eq!(d.series, 4);
        assert_eq!(d.u_range, [-1.0, -1.0 + 0.2 * 11.0]); // the same products as above
    }

    #[test]
    fn constant_errors_about_their_mean_give_the_unbiased_variance() {
        // errors +-0.1 alternately, no trend: the mean 0, the mean square 0.01 scaled by
        // n_eff / (n_eff - 2) = 10 / 8
        let pts: Vec<(f64, f64)> = (0..20)
            .map(|i| {
                let u = if i % 4 < 2 { -0.5 } else { 0.5 };
                (u, if i % 2 == 0 { 0.1 } else { -0.1 })
            })
            .collect();
        let d = Discrepancy::learn(&samples(&pts, 2)).unwrap();
        assert!(d.bias[0].abs() < 1e-12 && d.bias[1].abs() < 1e-12, "{d:?}");
        assert!((d.variance[0] - 0.01 * 10.0 / 8.0).abs() < 1e-12, "{d:?}");
        assert!(d.variance[1].abs() < 1e-12, "{d:?}");
        // the predictive: t with 8 degrees of freedom, the spread widened by 1 + 1/10
        let sd = (0.01 * 10.0 / 8.0 * 1.1_f64).sqrt();
        let t = student_t_quantile(0.95, 8.0);
        assert!((d.quantile(0.3, 0.95) - t * sd).abs() < 1e-12);
    }

    #[test]
    fn errors_that_grow_with_u_give_a_growing_variance() {
        // |error| = 0.2 |u|, signs alternating: v0 = 0, v1 = 0.04 (before the dof scale)
        let pts: Vec<(f64, f64)> = (0..24)
            .map(|i| {
                let u = 0.25 * ((i % 6) as f64 + 1.0);
                (u, if i % 2 == 0 { 0.2 * u } else { -0.2 * u })
            })
            .collect();
        let d = Discrepancy::learn(&samples(&pts, 6)).unwrap();
        assert!(d.variance[1] > 0.0);
        assert!(d.spread(1.5) > 2.0 * d.spread(0.25), "{d:?}");
    }

    #[test]
    fn two_series_are_too_few() {
        let pts = [(0.0, 0.1), (1.0, 0.2), (0.0, 0.0), (1.0, 0.3)];
        assert!(Discrepancy::learn(&samples(&pts, 2)).is_none());
        assert!(Discrepancy::learn(&[]).is_none());
    }

    #[test]
    fn the_interval_score_charges_width_and_misses() {
        assert_eq!(interval_score(-1.0, 1.0, 0.0, 0.1), 2.0);
        // 0.5 outside a 90 % interval costs 2 / 0.1 * 0.5 = 10 beyond the width
        assert!((interval_score(-1.0, 1.0, 1.5, 0.1) - 12.0).abs() < 1e-12);
        assert!((interval_score(-1.0, 1.0, -1.5, 0.5) - 4.0).abs() < 1e-12);
    }

    #[test]
    fn random_effects_reproduce_a_worked_example() {
        // equal variances 0.01: tau^2 = var(x) - 0.01 when positive; the mean the plain one
        let x = [0.0, 0.2, 0.4, -0.2];
        let est: Vec<(f64, f64)> = x.iter().map(|&x| (x, 0.01)).collect();
        let r = RandomEffects::of(&est).unwrap();
        let mean = 0.1;
        let var = x.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / 3.0;
        assert!((r.mean - mean).abs() < 1e-12);
        assert!((r.tau2 - (var - 0.01)).abs() < 1e-12, "{r:?}");
        assert!((r.mean_variance - (var) / 4.0).abs() < 1e-12);
        // estimates closer than their errors: tau^2 = 0, the fixed-effect pool
        let close = [(0.0, 1.0), (0.01, 1.0), (-0.01, 1.0)];
        let r = RandomEffects::of(&close).unwrap();
        assert_eq!(r.tau2, 0.0);
        assert!((r.predictive_variance() - 1.0 / 3.0).abs() < 1e-12);
        assert!(RandomEffects::of(&[(0.0, 1.0)]).is_none());
        assert!(RandomEffects::of(&[(0.0, 1.0), (1.0, 0.0)]).is_none());
    }

    #[test]
    fn the_series_bootstrap_is_seeded_and_brackets_the_statistic() {
        let values = [0.1, 0.5, 0.9, 0.3, 0.7];
        let mean =
            |pick: &[usize]| vec![pick.iter().map(|&i| values[i]).sum::<f64>() / pick.len() as f64];
        let a = series_bootstrap(5, 2000, 0, &mean);
        let b = series_bootstrap(5, 2000, 0, &mean);
        assert_eq!(a, b);
        assert!(a[0][0] < 0.5 && a[0][1] > 0.5, "{a:?}");
        // the bootstrap's standard error of the mean is sqrt(var / n) with the population
        // variance (0.08 / 5): the 5-95 % interval is about +-1.645 of it (within a third,
        // 5 values make a lumpy distribution)
        let se = (values.iter().map(|v| (v - 0.5f64).powi(2)).sum::<f64>() / 5.0 / 5.0).sqrt();
        let half = 0.5 * (a[0][1] - a[0][0]);
        assert!((half / (1.645 * se) - 1.0).abs() < 0.35, "{half} vs {se}");
    }
}
