//! Calibration numerics: inputs inferred from measurements. Given priors on a few inputs
//! and a log-likelihood of the data, this module finds the maximum a posteriori (MAP)
//! point with its Laplace covariance, and samples the posterior with an affine-invariant
//! ensemble sampler, with the convergence diagnostics that decide whether the chains are
//! a result. The forward model and the likelihood are the caller's (a closure); nothing
//! here knows of contacts.
//!
//! **Coordinates.** Each fitted input `x_i` has a prior truncated to its key's physical
//! range ([`Truncated`]). The samplers work in unbounded coordinates `z_i`: `x_i =
//! T_i(u_i)` with `u_i = 1 / (1 + exp(-z_i))` and `T_i` the prior's inverse CDF, so that
//! the prior density in `z` is `u (1 - u)` whatever the prior's shape or truncation, and
//! the posterior density in `z` is `L(x(z)) u (1 - u)` (no prior density to code per
//! shape). The MAP is of the density in `x` (the physical inputs), found by maximising
//! `ln L(x(z)) + ln p(x(z))` over `z` (a change of variables moves no optimum of a
//! function, only of a density).
//!
//! **MAP** by Nelder-Mead in `z` (2 to 6 parameters; no gradients of the forward model,
//! whose solver's answers are smooth to its tolerance only), restarted once from its best
//! vertex. **Laplace**: the Hessian of `-ln L - ln p` in `x` at the MAP by central
//! differences, inverted by Cholesky (refused when not positive definite: a MAP on a
//! prior's bound, or an unidentified direction).
//!
//! **Posterior** by an affine-invariant ensemble: each half-step moves one half of the
//! walkers with the other half fixed (as emcee does), by the differential-evolution move
//! (ter Braak 2006; Nelson et al. 2014: `x + gamma (x_j - x_k)`, `gamma = 2.38 / sqrt(2
//! d)` jittered by 10 %, a symmetric proposal) in 80 % of the half-steps and Goodman and
//! Weare's (2010) stretch move (`a = 2`) in the rest: in two to six dimensions the
//! mixture's autocorrelation times are about a third of the stretch move's alone
//! (measured in the tests). The random numbers of a half-step are drawn in order before
//! its proposals are evaluated in parallel, so a seed gives the same chains on any number
//! of threads. The first quarter of the steps is warm-up. Converged when, on the rest,
//! for every parameter: split R-hat (Gelman et al.; each walker a chain, split in
//! two) below [`RHAT_MAX`] (1.05, and why), the effective sample size `walkers x steps / tau` at least
//! [`MIN_ESS`] with `tau` the integrated autocorrelation time (Sokal's automatic window,
//! `c = 5`, on the walkers' mean autocorrelation, as emcee's `integrated_time`), and the
//! steps at least [`MIN_STEPS_PER_TAU`] `tau`. A run that reaches its step limit first
//! is reported as not converged, with its diagnostics.

use rand_core::{Rng, SeedableRng};
use rayon::prelude::*;
use schemars::JsonSchema;
use serde::Serialize;

use crate::studies::uncertainty::dist::{normal_quantile, Truncated};

/// Split R-hat below which a parameter's chains are taken as mixed. Each walker is a
/// chain here, and `R-hat - 1` falls as one over a walker's own effective samples (`N /
/// (2 tau)` per half): Vehtari et al.'s (2021) 1.01 for four independent chains would ask
/// for a hundred autocorrelation times per walker, where emcee's own criterion for an
/// ensemble is fifty ([`MIN_STEPS_PER_TAU`]); 1.05 (the earlier practice they cite) is
/// the check that no walker is stuck elsewhere.
pub const RHAT_MAX: f64 = 1.05;
/// Effective samples a parameter needs (Vehtari et al. 2021: 100 per chain of 4).
pub const MIN_ESS: f64 = 400.0;
/// Steps (after warm-up) per autocorrelation time (emcee's advice: 50).
pub const MIN_STEPS_PER_TAU: f64 = 50.0;
/// One over the share of the steps discarded as warm-up: the first quarter, at least
/// `MIN_STEPS_PER_TAU / 3` autocorrelation times when the rest is converged (emcee's advice
/// is a few), from walkers that start from the Laplace normal.
const WARMUP_SHARE: usize = 4;
/// Sokal's window constant.
const SOKAL_C: f64 = 5.0;
/// The stretch move's scale.
const STRETCH: f64 = 2.0;
/// The share of half-steps that take the differential-evolution move (the rest stretch).
pub const DE_SHARE: f64 = 0.8;
/// The relative jitter of the differential-evolution move's scale.
const DE_JITTER: f64 = 0.1;

/// The fitted inputs' priors and the map between their values and the samplers' unbounded
/// coordinates (module docs).
#[derive(Debug, Clone)]
pub struct Coordinates {
    priors: Vec<Truncated>,
}

fn sigmoid(z: f64) -> f64 {
    if z >= 0.0 {
        1.0 / (1.0 + (-z).exp())
    } else {
        let e = z.exp();
        e / (1.0 + e)
    }
}

/// `ln(1 + e^t)` without overflow.
fn softplus(t: f64) -> f64 {
    t.max(0.0) + (-t.abs()).exp().ln_1p()
}

impl Coordinates {
    /// The priors of the fitted inputs, in order.
    pub fn new(priors: Vec<Truncated>) -> Self {
        Self { priors }
    }

    /// How many inputs are fitted.
    pub fn dim(&self) -> usize {
        self.priors.len()
    }

    /// The priors.
    pub fn priors(&self) -> &[Truncated] {
        &self.priors
    }

    /// The inputs at coordinates `z`.
    pub fn values(&self, z: &[f64]) -> Vec<f64> {
        self.priors
            .iter()
            .zip(z)
            .map(|(p, &z)| p.value(sigmoid(z)))
            .collect()
    }

    /// The coordinates of inputs `x` (inside their supports).
    pub fn coordinates(&self, x: &[f64]) -> Vec<f64> {
        self.priors
            .iter()
            .zip(x)
            .map(|(p, &x)| {
                let u = p.unit(x).clamp(1e-12, 1.0 - 1e-12);
                (u / (1.0 - u)).ln()
            })
            .collect()
    }

    /// The prior's log-density in `z`: `sum ln u (1 - u)`.
    pub fn log_prior_z(&self, z: &[f64]) -> f64 {
        z.iter().map(|&z| -softplus(-z) - softplus(z)).sum()
    }

    /// The prior's log-density in `x` (`-inf` outside a support).
    pub fn log_prior(&self, x: &[f64]) -> f64 {
        self.priors.iter().zip(x).map(|(p, &x)| p.ln_pdf(x)).sum()
    }

    /// A scale of each input for finite differences: the prior's standard deviation
    /// (before truncation), else the value's size.
    fn scales(&self, x: &[f64]) -> Vec<f64> {
        self.priors
            .iter()
            .zip(x)
            .map(|(p, &x)| {
                let s = p.distribution.variance().sqrt();
                if s.is_finite() && s > 0.0 {
                    s
                } else {
                    x.abs().max(1.0)
                }
            })
            .collect()
    }
}

/// The result of a maximisation.
#[derive(Debug, Clone, PartialEq)]
pub struct Optimum {
    /// The coordinates of the best point.
    pub z: Vec<f64>,
    /// The function there.
    pub value: f64,
    /// Function evaluations.
    pub evaluations: usize,
    /// Whether the simplex shrank to the tolerance before the evaluation limit.
    pub converged: bool,
}

/// Nelder-Mead maximisation of `f` from `start` (initial simplex: `step` along each
/// axis), until the simplex's values agree within `tol` (absolute, in `f`) and its
/// vertices within `tol` in every coordinate, or `max_evaluations`. Standard coefficients
/// (reflection 1, expansion 2, contraction 1/2, shrink 1/2).
pub fn nelder_mead(
    f: &dyn Fn(&[f64]) -> f64,
    start: &[f64],
    step: f64,
    tol: f64,
    max_evaluations: usize,
) -> Optimum {
    let n = start.len();
    let evaluations = std::cell::Cell::new(0usize);
    let eval = |x: &[f64]| {
        evaluations.set(evaluations.get() + 1);
        let v = f(x);
        // minimise -f; a NaN or -inf is the worst value
        if v.is_nan() {
            f64::INFINITY
        } else {
            -v
        }
    };
    let mut simplex: Vec<(Vec<f64>, f64)> = Vec::with_capacity(n + 1);
    let v0 = eval(start);
    simplex.push((start.to_vec(), v0));
    for i in 0..n {
        let mut x = start.to_vec();
        x[i] += step;
        let v = eval(&x);
        simplex.push((x, v));
    }
    let mut converged = false;
    while evaluations.get() < max_evaluations {
        simplex.sort_by(|a, b| a.1.total_cmp(&b.1));
        let best = simplex[0].1;
        let worst = simplex[n].1;
        let spread = (0..n)
            .map(|j| {
                let (lo, hi) = simplex
                    .iter()
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |m, v| {
                        (m.0.min(v.0[j]), m.1.max(v.0[j]))
                    });
                hi - lo
            })
            .fold(0.0, f64::max);
        if (worst - best).abs() <= tol && spread <= tol {
            converged = true;
            break;
        }
        let centroid: Vec<f64> = (0..n)
            .map(|j| simplex[..n].iter().map(|v| v.0[j]).sum::<f64>() / n as f64)
            .collect();
        let along = |t: f64| -> Vec<f64> {
            centroid
                .iter()
                .zip(&simplex[n].0)
                .map(|(c, w)| c + t * (c - w))
                .collect()
        };
        let xr = along(1.0);
        let vr = eval(&xr);
        if vr < simplex[0].1 {
            let xe = along(2.0);
            let ve = eval(&xe);
            simplex[n] = if ve < vr { (xe, ve) } else { (xr, vr) };
        } else if vr < simplex[n - 1].1 {
            simplex[n] = (xr, vr);
        } else {
            let (xc, vc) = if vr < simplex[n].1 {
                let x = along(0.5);
                let v = eval(&x);
                (x, v)
            } else {
                let x = along(-0.5);
                let v = eval(&x);
                (x, v)
            };
            if vc < vr.min(simplex[n].1) {
                simplex[n] = (xc, vc);
            } else {
                let b = simplex[0].0.clone();
                for v in simplex.iter_mut().skip(1) {
                    let x: Vec<f64> = v.0.iter().zip(&b).map(|(x, b)| b + 0.5 * (x - b)).collect();
                    let fx = eval(&x);
                    *v = (x, fx);
                }
            }
        }
    }
    simplex.sort_by(|a, b| a.1.total_cmp(&b.1));
    Optimum {
        z: simplex[0].0.clone(),
        value: -simplex[0].1,
        evaluations: evaluations.get(),
        converged,
    }
}

/// The MAP of `ln L(x) + ln p(x)` (`log_likelihood` of the inputs' values): Nelder-Mead
/// in `z` from the priors' medians (`z = 0`), restarted from its best point with a
/// smaller simplex.
pub fn map_point(
    coordinates: &Coordinates,
    log_likelihood: &(dyn Fn(&[f64]) -> f64 + Sync),
    max_evaluations: usize,
) -> Optimum {
    let f = |z: &[f64]| {
        let x = coordinates.values(z);
        let lp = coordinates.log_prior(&x);
        if lp == f64::NEG_INFINITY {
            return f64::NEG_INFINITY;
        }
        log_likelihood(&x) + lp
    };
    let start = vec![0.0; coordinates.dim()];
    // tolerances in ln p: 1e-4 then 1e-5 put the MAP within about 1 % of a posterior
    // standard deviation (ln p falls by 1/2 at one), far below any band's width
    let first = nelder_mead(&f, &start, 1.0, 1e-4, max_evaluations / 2);
    let second = nelder_mead(&f, &first.z, 0.1, 1e-5, max_evaluations / 2);
    let evaluations = first.evaluations + second.evaluations;
    let best = if second.value >= first.value {
        second
    } else {
        first
    };
    Optimum {
        evaluations,
        ..best
    }
}

/// The Laplace covariance of the posterior at `x` (the MAP's inputs): the inverse of the
/// Hessian of `-ln L - ln p` by central differences (steps `1e-3` of each prior's
/// standard deviation, kept inside the supports). `None` when the Hessian is not positive
/// definite or a step leaves a support.
pub fn laplace_covariance(
    coordinates: &Coordinates,
    log_likelihood: &(dyn Fn(&[f64]) -> f64 + Sync),
    x: &[f64],
) -> Option<Vec<Vec<f64>>> {
    let n = x.len();
    let h: Vec<f64> = coordinates.scales(x).iter().map(|s| 1e-3 * s).collect();
    let g = |p: &[f64]| -(log_likelihood(p) + coordinates.log_prior(p));
    let at = |d: &[(usize, f64)]| {
        let mut p = x.to_vec();
        for &(i, s) in d {
            p[i] += s * h[i];
        }
        g(&p)
    };
    let g0 = g(x);
    let mut hess = vec![vec![0.0; n]; n];
    for i in 0..n {
        hess[i][i] = (at(&[(i, 1.0)]) - 2.0 * g0 + at(&[(i, -1.0)])) / (h[i] * h[i]);
        for j in 0..i {
            let v = (at(&[(i, 1.0), (j, 1.0)])
                - at(&[(i, 1.0), (j, -1.0)])
                - at(&[(i, -1.0), (j, 1.0)])
                + at(&[(i, -1.0), (j, -1.0)]))
                / (4.0 * h[i] * h[j]);
            hess[i][j] = v;
            hess[j][i] = v;
        }
    }
    if hess.iter().flatten().any(|v| !v.is_finite()) {
        return None;
    }
    invert_spd(&hess)
}

/// The inverse of a symmetric positive-definite matrix by Cholesky; `None` otherwise, or
/// when a pivot is below `1e-10` of its diagonal entry (a direction the matrix hardly
/// constrains: its inverse would be the roundoff's).
pub fn invert_spd(a: &[Vec<f64>]) -> Option<Vec<Vec<f64>>> {
    let n = a.len();
    let l = factor(a, 1e-10)?;
    // inverse of L (lower triangular), then L^-T L^-1
    let mut li = vec![vec![0.0; n]; n];
    for i in 0..n {
        let row: Vec<f64> = (0..i)
            .map(|j| -(j..i).map(|k| l[i][k] * li[k][j]).sum::<f64>() / l[i][i])
            .collect();
        li[i][..i].copy_from_slice(&row);
        li[i][i] = 1.0 / l[i][i];
    }
    let mut inv = vec![vec![0.0; n]; n];
    for (i, row) in inv.iter_mut().enumerate() {
        for (j, x) in row.iter_mut().enumerate() {
            *x = (i.max(j)..n).map(|k| li[k][i] * li[k][j]).sum();
        }
    }
    Some(inv)
}

/// The lower Cholesky factor of a symmetric positive-definite matrix (`None` otherwise).
pub fn cholesky(a: &[Vec<f64>]) -> Option<Vec<Vec<f64>>> {
    factor(a, 0.0)
}

/// The lower Cholesky factor, `None` when a pivot is not above `rel` times its diagonal
/// entry (or is NaN).
fn factor(a: &[Vec<f64>], rel: f64) -> Option<Vec<Vec<f64>>> {
    let n = a.len();
    let mut l = vec![vec![0.0; n]; n];
    for i in 0..n {
        for j in 0..=i {
            let s: f64 = (0..j).map(|k| l[i][k] * l[j][k]).sum();
            if i == j {
                let d = a[i][i] - s;
                let floor = rel * a[i][i].abs();
                if d.partial_cmp(&floor) != Some(std::cmp::Ordering::Greater) {
                    return None;
                }
                l[i][i] = d.sqrt();
            } else {
                l[i][j] = (a[i][j] - s) / l[j][j];
            }
        }
    }
    Some(l)
}

/// `count` draws of the normal of mean `mean` and covariance `cov` that `keep` accepts
/// (a support), from `seed` (at most `100 count` tries; fewer draws if the rest fall
/// outside).
pub fn normal_draws(
    mean: &[f64],
    cov: &[Vec<f64>],
    count: usize,
    seed: u64,
    keep: &dyn Fn(&[f64]) -> bool,
) -> Vec<Vec<f64>> {
    let Some(l) = cholesky(cov) else {
        return vec![mean.to_vec()];
    };
    let mut rng = rand_pcg::Pcg64::seed_from_u64(seed ^ 0x5851_f42d_4c95_7f2d);
    let mut out = Vec::with_capacity(count);
    for _ in 0..100 * count {
        if out.len() == count {
            break;
        }
        let e: Vec<f64> = (0..mean.len())
            .map(|_| normal_quantile(unit(&mut rng)))
            .collect();
        let x: Vec<f64> = (0..mean.len())
            .map(|i| mean[i] + (0..=i).map(|k| l[i][k] * e[k]).sum::<f64>())
            .collect();
        if keep(&x) {
            out.push(x);
        }
    }
    if out.is_empty() {
        out.push(mean.to_vec());
    }
    out
}

/// How the ensemble sampler runs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SamplerConfig {
    /// Walkers (even, at least twice the dimension plus two).
    pub walkers: usize,
    /// Steps between convergence checks.
    pub batch: usize,
    /// Most steps.
    pub max_steps: usize,
    /// Seed.
    pub seed: u64,
    /// The share of half-steps that take the differential-evolution move
    /// ([`DE_SHARE`] by default; 0 for the stretch move alone).
    pub de_share: f64,
}

/// The chains: `steps x walkers` positions in `z` (each `dim` long), their log
/// densities, and the accepted proposals.
#[derive(Debug, Clone, PartialEq)]
pub struct Chains {
    /// Walkers.
    pub walkers: usize,
    /// Parameters.
    pub dim: usize,
    /// `z[(step * walkers + walker) * dim + i]`.
    pub z: Vec<f64>,
    /// `log_p[step * walkers + walker]`.
    pub log_p: Vec<f64>,
    /// Accepted proposals.
    pub accepted: usize,
    /// `moved[step * walkers + walker]`: whether that step's proposal was accepted.
    pub moved: Vec<bool>,
    /// Proposals.
    pub proposed: usize,
}

impl Chains {
    /// Steps held.
    pub fn steps(&self) -> usize {
        self.log_p.len() / self.walkers.max(1)
    }

    /// Parameter `i` of `walker` from step `from` on.
    pub fn trace(&self, walker: usize, i: usize, from: usize) -> Vec<f64> {
        (from..self.steps())
            .map(|s| self.z[(s * self.walkers + walker) * self.dim + i])
            .collect()
    }
}

/// The convergence diagnostics of the chains after warm-up.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct Diagnostics {
    /// Steps run.
    pub steps: usize,
    /// Steps discarded as warm-up (the first quarter).
    pub warmup: usize,
    /// Walkers.
    pub walkers: usize,
    /// Split R-hat per parameter.
    pub rhat: Vec<f64>,
    /// Integrated autocorrelation time per parameter, steps.
    pub autocorrelation_time: Vec<f64>,
    /// Effective sample size per parameter.
    pub effective_samples: Vec<f64>,
    /// Fraction of proposals accepted.
    pub acceptance: f64,
    /// Whether every criterion holds (module docs).
    pub converged: bool,
}

/// Split R-hat of `chains` (equal lengths), each split in two halves.
pub fn split_rhat(chains: &[Vec<f64>]) -> f64 {
    let halves: Vec<&[f64]> = chains
        .iter()
        .flat_map(|c| {
            let h = c.len() / 2;
            [&c[..h], &c[h..2 * h]]
        })
        .collect();
    let m = halves.len() as f64;
    let n = halves.first().map_or(0, |h| h.len()) as f64;
    if n < 2.0 || m < 2.0 {
        return f64::INFINITY;
    }
    let means: Vec<f64> = halves.iter().map(|h| h.iter().sum::<f64>() / n).collect();
    let grand = means.iter().sum::<f64>() / m;
    let b = n / (m - 1.0) * means.iter().map(|x| (x - grand).powi(2)).sum::<f64>();
    let w = halves
        .iter()
        .zip(&means)
        .map(|(h, mu)| h.iter().map(|x| (x - mu).powi(2)).sum::<f64>() / (n - 1.0))
        .sum::<f64>()
        / m;
    if w <= 0.0 {
        return if b <= 0.0 { 1.0 } else { f64::INFINITY };
    }
    (((n - 1.0) / n * w + b / n) / w).sqrt()
}

/// The integrated autocorrelation time of `chains` (equal lengths): the walkers' mean
/// normalised autocorrelation `rho(t)`, `tau(M) = 1 + 2 sum_{t=1}^{M} rho(t)` at the
/// smallest window `M >= 5 tau(M)` (Sokal), direct sums to half the length.
pub fn autocorrelation_time(chains: &[Vec<f64>]) -> f64 {
    let n = chains.first().map_or(0, |c| c.len());
    if n < 4 {
        return f64::INFINITY;
    }
    // the walkers' centred traces and variances; lags computed only until the window
    // closes (a few tau, not n / 2)
    let centred: Vec<(Vec<f64>, f64)> = chains
        .iter()
        .filter_map(|c| {
            let mean = c.iter().sum::<f64>() / n as f64;
            let d: Vec<f64> = c.iter().map(|x| x - mean).collect();
            let c0 = d.iter().map(|x| x * x).sum::<f64>() / n as f64;
            (c0 > 0.0).then_some((d, c0))
        })
        .collect();
    let rho = |t: usize| -> f64 {
        centred
            .iter()
            .map(|(d, c0)| {
                d[..n - t]
                    .iter()
                    .zip(&d[t..])
                    .map(|(a, b)| a * b)
                    .sum::<f64>()
                    / n as f64
                    / c0
            })
            .sum::<f64>()
            / chains.len() as f64
    };
    let mut tau = 1.0;
    for m in 1..=n / 2 {
        tau += 2.0 * rho(m);
        if m as f64 >= SOKAL_C * tau {
            return tau.max(1.0);
        }
    }
    // the window never closed: the chains are too short to say
    f64::INFINITY
}

/// Diagnostics of `chains` with the first quarter as warm-up.
pub fn diagnose(chains: &Chains) -> Diagnostics {
    let steps = chains.steps();
    let warmup = steps / WARMUP_SHARE;
    let kept = steps - warmup;
    let mut rhat = Vec::new();
    let mut tau = Vec::new();
    let mut ess = Vec::new();
    for i in 0..chains.dim {
        let traces: Vec<Vec<f64>> = (0..chains.walkers)
            .map(|w| chains.trace(w, i, warmup))
            .collect();
        let t = autocorrelation_time(&traces);
        rhat.push(split_rhat(&traces));
        tau.push(t);
        ess.push(chains.walkers as f64 * kept as f64 / t);
    }
    let converged = rhat.iter().all(|r| *r < RHAT_MAX)
        && ess.iter().all(|e| *e >= MIN_ESS)
        && tau.iter().all(|t| kept as f64 >= MIN_STEPS_PER_TAU * t);
    Diagnostics {
        steps,
        warmup,
        walkers: chains.walkers,
        rhat,
        autocorrelation_time: tau,
        effective_samples: ess,
        acceptance: chains.accepted as f64 / chains.proposed.max(1) as f64,
        converged,
    }
}

/// The random numbers of one walker's proposal: the complementary walkers `j` and `k`,
/// the move's factor (the stretch `z`, or the differential-evolution scale) and the log
/// of the acceptance draw.
struct Draw {
    j: usize,
    k: usize,
    factor: f64,
    ln_u: f64,
}

/// The differential-evolution scale's numerator (ter Braak 2006: `2.38 / sqrt(2 d)`, the
/// optimal random-walk scale for a Gaussian target).
const DE_GAMMA: f64 = 2.38;

/// A uniform number in (0, 1) from `rng`.
fn unit(rng: &mut impl Rng) -> f64 {
    ((rng.next_u64() >> 11) as f64 + 0.5) * (1.0 / (1u64 << 53) as f64)
}

/// Samples `log_p` (a log density in `z`) from the walkers' starting points `start` (each
/// `dim` long; their number is the ensemble's) until the diagnostics say converged or
/// `config.max_steps`; `stop()` true ends it early (cancellation). Returns the chains and
/// their diagnostics.
pub fn sample(
    log_p: &(dyn Fn(&[f64]) -> f64 + Sync),
    start: &[Vec<f64>],
    config: &SamplerConfig,
    stop: &(dyn Fn() -> bool + Sync),
) -> (Chains, Diagnostics) {
    sample_from(log_p, start, None, config, stop, &mut |_, _| {})
}

/// The random numbers of step `step`'s half-step `side`: a stream of its own, from the
/// seed and the step, so that a run continued from its first `step` steps draws what the
/// whole run would have drawn (resumption gives the same chains).
fn half_step_rng(seed: u64, step: usize, side: usize) -> rand_pcg::Pcg64 {
    let index = (step as u64).wrapping_mul(2).wrapping_add(side as u64);
    rand_pcg::Pcg64::seed_from_u64(
        seed ^ index
            .wrapping_add(1)
            .wrapping_mul(0x9e37_79b9_7f4a_7c15)
            .rotate_left(29),
    )
}

/// [`sample`], continuing `previous` (the chains of an interrupted run of the same
/// density, seed and walkers: the walkers restart where its last step left them, and the
/// steps drawn are the ones the uninterrupted run would have drawn); `batch_done` is
/// given the chains after every batch and the first step it added (to write them as they
/// come).
pub fn sample_from(
    log_p: &(dyn Fn(&[f64]) -> f64 + Sync),
    start: &[Vec<f64>],
    previous: Option<Chains>,
    config: &SamplerConfig,
    stop: &(dyn Fn() -> bool + Sync),
    batch_done: &mut dyn FnMut(&Chains, usize),
) -> (Chains, Diagnostics) {
    let walkers = start.len();
    let dim = start.first().map_or(0, |s| s.len());
    let (mut chains, mut pos, mut lp) = match previous {
        Some(c) if c.walkers == walkers && c.dim == dim && c.steps() > 0 => {
            let last = c.steps() - 1;
            let pos: Vec<Vec<f64>> = (0..walkers)
                .map(|w| {
                    let k = (last * walkers + w) * dim;
                    c.z[k..k + dim].to_vec()
                })
                .collect();
            let lp = c.log_p[last * walkers..].to_vec();
            (c, pos, lp)
        }
        _ => {
            let pos: Vec<Vec<f64>> = start.to_vec();
            let lp: Vec<f64> = pos.par_iter().map(|z| log_p(z)).collect();
            let chains = Chains {
                walkers,
                dim,
                z: Vec::new(),
                log_p: Vec::new(),
                accepted: 0,
                proposed: 0,
                moved: Vec::new(),
            };
            (chains, pos, lp)
        }
    };
    let half = walkers / 2;
    let mut diagnostics = diagnose(&chains);
    // a run that ended converged, at a batch's end as every check is: nothing to add (a
    // cut mid-batch goes on to the batch's end, as the whole run did)
    if diagnostics.converged && chains.steps() % config.batch.max(1) == 0 {
        return (chains, diagnostics);
    }
    while chains.steps() < config.max_steps && !stop() {
        let first = chains.steps();
        // the batches of the whole run, wherever it was cut: each ends at a multiple
        let until = ((first / config.batch.max(1)) + 1) * config.batch.max(1);
        for step in first..until.min(config.max_steps) {
            let mut moved = vec![false; walkers];
            for side in 0..2 {
                let mut rng = half_step_rng(config.seed, step, side);
                let (active, other) = if side == 0 {
                    (0..half, half..walkers)
                } else {
                    (half..walkers, 0..half)
                };
                // every random number of the half-step first, in order
                let de = unit(&mut rng) < config.de_share;
                let draws: Vec<Draw> = active
                    .clone()
                    .map(|_| {
                        let mut pick =
                            || other.start + (rng.next_u64() % other.len() as u64) as usize;
                        let j = pick();
                        let mut k = pick();
                        while k == j && other.len() > 1 {
                            k = pick();
                        }
                        let u = unit(&mut rng);
                        let factor = if de {
                            DE_GAMMA / (2.0 * dim as f64).sqrt()
                                * (1.0 + DE_JITTER * normal_quantile(u))
                        } else {
                            ((STRETCH - 1.0) * u + 1.0).powi(2) / STRETCH
                        };
                        Draw {
                            j,
                            k,
                            factor,
                            ln_u: unit(&mut rng).ln(),
                        }
                    })
                    .collect();
                let proposals: Vec<(Vec<f64>, f64)> = active
                    .clone()
                    .zip(&draws)
                    .collect::<Vec<_>>()
                    .par_iter()
                    .map(|(w, d)| {
                        let y: Vec<f64> = if de {
                            // x + gamma (x_j - x_k): a symmetric proposal
                            (0..dim)
                                .map(|i| pos[*w][i] + d.factor * (pos[d.j][i] - pos[d.k][i]))
                                .collect()
                        } else {
                            // x_j + z (x - x_j)
                            pos[d.j]
                                .iter()
                                .zip(&pos[*w])
                                .map(|(a, b)| a + d.factor * (b - a))
                                .collect()
                        };
                        let l = log_p(&y);
                        (y, l)
                    })
                    .collect();
                for ((w, d), (y, l)) in active.zip(&draws).zip(proposals) {
                    chains.proposed += 1;
                    moved[w] = false;
                    let ratio = if de {
                        l - lp[w]
                    } else {
                        (dim as f64 - 1.0) * d.factor.ln() + l - lp[w]
                    };
                    if l.is_finite() && d.ln_u < ratio {
                        pos[w] = y;
                        lp[w] = l;
                        chains.accepted += 1;
                        moved[w] = true;
                    }
                }
            }
            for w in 0..walkers {
                chains.z.extend_from_slice(&pos[w]);
                chains.log_p.push(lp[w]);
                chains.moved.push(moved[w]);
            }
        }
        batch_done(&chains, first);
        diagnostics = diagnose(&chains);
        if diagnostics.converged {
            break;
        }
    }
    (chains, diagnostics)
}

/// Starting points for `walkers` walkers around `centre` (in `z`): a Gaussian ball of
/// standard deviation `spread` in each coordinate, from `seed`.
pub fn ball(centre: &[f64], spread: &[f64], walkers: usize, seed: u64) -> Vec<Vec<f64>> {
    let mut rng = rand_pcg::Pcg64::seed_from_u64(seed ^ 0x9e37_79b9_7f4a_7c15);
    (0..walkers)
        .map(|_| {
            centre
                .iter()
                .zip(spread)
                .map(|(c, s)| c + s * normal_quantile(unit(&mut rng)))
                .collect()
        })
        .collect()
}

/// Mean, standard deviation and the 5, 50 and 95 % quantiles of `values`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, JsonSchema)]
pub struct Marginal {
    /// Mean.
    pub mean: f64,
    /// Standard deviation.
    pub std: f64,
    /// 5 % quantile.
    pub p05: f64,
    /// Median.
    pub p50: f64,
    /// 95 % quantile.
    pub p95: f64,
}

impl Marginal {
    /// Of `values` (not empty).
    pub fn of(values: &[f64]) -> Self {
        let n = values.len() as f64;
        let mean = values.iter().sum::<f64>() / n;
        let std =
            (values.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0).max(1.0)).sqrt();
        let mut s = values.to_vec();
        s.sort_by(f64::total_cmp);
        let q = |p: f64| crate::studies::uncertainty::stats::percentile(&s, p);
        Self {
            mean,
            std,
            p05: q(5.0),
            p50: q(50.0),
            p95: q(95.0),
        }
    }
}

/// The correlation matrix of the columns of `samples` (`samples[k][i]`).
pub fn correlation(samples: &[Vec<f64>]) -> Vec<Vec<f64>> {
    let d = samples.first().map_or(0, |s| s.len());
    let n = samples.len() as f64;
    let mean: Vec<f64> = (0..d)
        .map(|i| samples.iter().map(|s| s[i]).sum::<f64>() / n)
        .collect();
    let cov = |i: usize, j: usize| {
        samples
            .iter()
            .map(|s| (s[i] - mean[i]) * (s[j] - mean[j]))
            .sum::<f64>()
            / (n - 1.0)
    };
    (0..d)
        .map(|i| {
            (0..d)
                .map(|j| cov(i, j) / (cov(i, i) * cov(j, j)).sqrt())
                .collect()
        })
        .collect()
}

#[cfg(test)]
mod tests;
