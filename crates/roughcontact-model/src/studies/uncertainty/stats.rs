//! Statistics of a sample and Sobol' indices from a Saltelli design.

use rand_core::{Rng, SeedableRng};

use super::dist::normal_quantile;

/// Mean, standard deviation (n - 1) and percentiles of `x` (finite values), with the
/// standard error of each estimate.
#[derive(Debug, Clone, PartialEq)]
pub struct Summary {
    /// Values summarised.
    pub count: usize,
    /// Mean.
    pub mean: f64,
    /// Standard deviation (n - 1).
    pub std: f64,
    /// Percentiles, in the order asked.
    pub percentiles: Vec<f64>,
    /// Standard error of the mean.
    pub mean_error: f64,
    /// Standard error of the standard deviation.
    pub std_error: f64,
    /// Standard errors of the percentiles.
    pub percentile_errors: Vec<f64>,
}

/// The p-th percentile (0-100) of sorted values, linear interpolation between order
/// statistics (numpy's default, `method="linear"`).
pub fn percentile(sorted: &[f64], p: f64) -> f64 {
    let n = sorted.len();
    if n == 0 {
        return f64::NAN;
    }
    let h = p / 100.0 * (n - 1) as f64;
    let i = (h.floor() as usize).min(n - 1);
    let j = (i + 1).min(n - 1);
    sorted[i] + (h - i as f64) * (sorted[j] - sorted[i])
}

/// The summary of `x`; `None` with fewer than two values.
///
/// The standard errors are the independent-sampling ones: the mean's `s / sqrt(n)`; the
/// standard deviation's `sqrt(m4 - s^4 (n - 3)/(n - 1)) / (2 s sqrt(n))` (its delta-method
/// form with the sample's fourth central moment, exact for any distribution to first
/// order); a percentile's the distribution-free one from the order statistics at ranks
/// `n p +- 1.96 sqrt(n p (1 - p))` (the half-width of that 95 % interval over 1.96).
/// Scrambled Sobol' points are stratified, so their true errors are smaller: these bound
/// them.
pub fn summary(values: &[f64], percentiles: &[f64]) -> Option<Summary> {
    let mut x: Vec<f64> = values.iter().copied().filter(|v| v.is_finite()).collect();
    let n = x.len();
    if n < 2 {
        return None;
    }
    x.sort_by(f64::total_cmp);
    let nf = n as f64;
    let mean = x.iter().sum::<f64>() / nf;
    let m2 = x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / nf;
    let m4 = x.iter().map(|v| (v - mean).powi(4)).sum::<f64>() / nf;
    let var = m2 * nf / (nf - 1.0);
    let std = var.sqrt();
    let std_error = if std > 0.0 {
        ((m4 - var * var * (nf - 3.0) / (nf - 1.0)).max(0.0) / nf).sqrt() / (2.0 * std)
    } else {
        0.0
    };
    let z = normal_quantile(0.975);
    let percentile_errors = percentiles
        .iter()
        .map(|&p| {
            let q = p / 100.0;
            let half = z * (nf * q * (1.0 - q)).sqrt();
            let lo = percentile(&x, 100.0 * ((nf * q - half) / nf).clamp(0.0, 1.0));
            let hi = percentile(&x, 100.0 * ((nf * q + half) / nf).clamp(0.0, 1.0));
            (hi - lo) / (2.0 * z)
        })
        .collect();
    Some(Summary {
        count: n,
        mean,
        std,
        percentiles: percentiles.iter().map(|&p| percentile(&x, p)).collect(),
        mean_error: std / nf.sqrt(),
        std_error,
        percentile_errors,
    })
}

/// First-order and total Sobol' indices of one input with 95 % confidence half-widths.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Indices {
    /// First-order index S_i.
    pub first_order: f64,
    /// Half-width of its 95 % confidence interval.
    pub first_order_conf: f64,
    /// Total index S_Ti.
    pub total: f64,
    /// Half-width of its 95 % confidence interval.
    pub total_conf: f64,
}

/// Bootstrap resamples of the confidence intervals.
pub const BOOTSTRAP_RESAMPLES: usize = 100;

/// Sobol' indices from a Saltelli design: `a[j]`, `b[j]` the outputs at the two base
/// points of group `j`, `ab[i][j]` at `A_j` with input `i` taken from `B_j`.
///
/// The outputs are first standardised by the mean and standard deviation of every value
/// (as SALib does: the first-order estimator is not shift-invariant); then, with
/// `V = var(A and B)`, first order `S_i = mean(B (AB_i - A)) / V` (Saltelli et al. 2010)
/// and total `S_Ti = mean((A - AB_i)^2) / (2 V)` (Jansen 1999). Confidence: 1.96 times
/// the standard deviation of the estimates over [`BOOTSTRAP_RESAMPLES`] resamples of the
/// groups (seeded: the same input gives the same intervals). `None` for a constant output
/// (its range below 1e-12 of its magnitude: rounding).
pub fn sobol_indices(a: &[f64], b: &[f64], ab: &[Vec<f64>], seed: u64) -> Option<Vec<Indices>> {
    let n = a.len();
    if n < 2 {
        return None;
    }
    let all: Vec<f64> = a
        .iter()
        .chain(b)
        .chain(ab.iter().flatten())
        .copied()
        .collect();
    // a constant output (to rounding) has no indices
    let (lo, hi) = all
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &v| {
            (l.min(v), h.max(v))
        });
    let spread = hi - lo;
    if spread.is_nan() || spread <= 1e-12 * hi.abs().max(lo.abs()) {
        return None;
    }
    let count = all.len() as f64;
    let mean = all.iter().sum::<f64>() / count;
    let sd = (all.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / count).sqrt();
    if !sd.is_finite() || sd <= 0.0 {
        return None;
    }
    let st = |v: &[f64]| -> Vec<f64> { v.iter().map(|x| (x - mean) / sd).collect() };
    let (a, b) = (st(a), st(b));
    let ab: Vec<Vec<f64>> = ab.iter().map(|v| st(v)).collect();
    let estimate = |rows: &[usize], abi: &[f64]| -> (f64, f64) {
        let m = rows.len() as f64;
        let ya: Vec<f64> = rows.iter().flat_map(|&j| [a[j], b[j]]).collect();
        let mu = ya.iter().sum::<f64>() / ya.len() as f64;
        let var = ya.iter().map(|v| (v - mu).powi(2)).sum::<f64>() / ya.len() as f64;
        if var.is_nan() || var <= f64::EPSILON {
            return (0.0, 0.0);
        }
        let first = rows.iter().map(|&j| b[j] * (abi[j] - a[j])).sum::<f64>() / m / var;
        let total = rows.iter().map(|&j| (a[j] - abi[j]).powi(2)).sum::<f64>() / m / 2.0 / var;
        (first, total)
    };
    let identity: Vec<usize> = (0..n).collect();
    let mut rng = rand_pcg::Pcg64::seed_from_u64(seed);
    let resamples: Vec<Vec<usize>> = (0..BOOTSTRAP_RESAMPLES)
        .map(|_| {
            (0..n)
                .map(|_| (rng.next_u64() % n as u64) as usize)
                .collect()
        })
        .collect();
    let z = normal_quantile(0.975);
    let sd_of = |v: &[f64]| {
        let m = v.iter().sum::<f64>() / v.len() as f64;
        (v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (v.len() - 1) as f64).sqrt()
    };
    Some(
        ab.iter()
            .map(|abi| {
                let (first, total) = estimate(&identity, abi);
                let (fs, ts): (Vec<f64>, Vec<f64>) =
                    resamples.iter().map(|r| estimate(r, abi)).unzip();
                Indices {
                    first_order: first,
                    first_order_conf: z * sd_of(&fs),
                    total,
                    total_conf: z * sd_of(&ts),
                }
            })
            .collect(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn percentiles_match_numpy_linear() {
        // numpy.percentile([1, 2, 3, 4], [5, 50, 95]) = [1.15, 2.5, 3.85]
        let x = [1.0, 2.0, 3.0, 4.0];
        for (p, want) in [
            (5.0, 1.15),
            (50.0, 2.5),
            (95.0, 3.85),
            (0.0, 1.0),
            (100.0, 4.0),
        ] {
            assert!((percentile(&x, p) - want).abs() < 1e-12, "{p}");
        }
    }

    #[test]
    fn summary_of_a_known_sample() {
        let x: Vec<f64> = (1..=5).map(f64::from).collect();
        let s = summary(&x, &[50.0]).unwrap();
        assert_eq!(s.count, 5);
        assert!((s.mean - 3.0).abs() < 1e-15);
        assert!((s.std - 2.5f64.sqrt()).abs() < 1e-15);
        assert!((s.mean_error - (2.5f64 / 5.0).sqrt()).abs() < 1e-15);
        assert!(summary(&[1.0], &[50.0]).is_none());
        assert!(summary(&[1.0, f64::NAN], &[50.0]).is_none());
    }
}
