//! Uncertainty propagation and sensitivity: inputs of the parameter table drawn from
//! distributions, a model evaluated at every sample, statistics of every scalar result and
//! Sobol' indices.
//!
//! A [`Plan`] fixes the factors (the varied inputs and, optionally, the model's own
//! error), their distributions truncated to each parameter's physical range
//! ([`roughcontact_core::params::Support`]), an optional correlation between inputs (a Gaussian
//! copula), the number of samples, the sampling ([`Sampling`]: scrambled Sobol' points or
//! independent random ones) and the seed. Every row of the plan is a pure function of
//! `(seed, row)`: rows can be evaluated in any order, in chunks, on other machines, and
//! give the same values ([`Plan::values`]). With [`Sensitivity::Sobol`] the rows are a
//! Saltelli design laid out as SALib lays it out: for each of the `N` base points, the
//! rows `A_j`, `AB_1j` .. `AB_dj`, `B_j`, `N (d + 2)` in all; the statistics use the `A`
//! rows, which are the points a run without sensitivity evaluates.
//!
//! [`evaluate`] runs a model over a range of rows on all cores; [`analyse`] turns the
//! evaluated rows into statistics ([`stats::summary`]) and indices
//! ([`stats::sobol_indices`]). No I/O, no knowledge of the contact model here: the
//! command-level entry points are in the report's `uncertainty*` functions.

pub mod dist;
pub mod stats;

use std::collections::BTreeMap;

use rand_core::{Rng, SeedableRng};
use rayon::prelude::*;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

pub use dist::{Distribution, Shape, Truncated};

use roughcontact_core::diagnostics::{Diagnostic, Diagnostics};
use roughcontact_core::error::ParamError;
use roughcontact_core::params::{Key, Name, Support};

pub use roughcontact_core::choices::Sampling;

pub use roughcontact_core::choices::Sensitivity;

pub use roughcontact_core::choices::ModelError;

pub use roughcontact_core::choices::Evaluate;

pub use roughcontact_core::limits::{MAX_SAMPLES, MIN_SAMPLES};
/// Most Sobol' samples (the sequence's length in `sobol_burley`).
pub const MAX_SOBOL_SAMPLES: u64 = 1 << 16;
/// Samples when none are asked for.
pub const DEFAULT_SAMPLES: u64 = roughcontact_core::params::Param::Samples.table_default() as u64;
/// Most model evaluations of one plan (samples, times inputs + 2 with sensitivity): the
/// statistics need every evaluated row with its results (a few kB each), so this bounds
/// the memory to a few GB.
pub const MAX_EVALUATIONS: u64 = 1 << 20;
/// Percentiles reported when none are asked for.
pub const DEFAULT_PERCENTILES: [f64; 3] = [5.0, 50.0, 95.0];
/// Name of the model-error factor.
pub const MODEL_ERROR: &str = "model_error";
/// Truncation that removes more than this probability is reported.
pub const TRUNCATION_NOTE: f64 = 1e-3;

/// One sampled variable: a varied input (a key of the table) or the model error.
#[derive(Debug, Clone, PartialEq)]
pub struct Factor {
    /// Its name: the key, or [`MODEL_ERROR`].
    pub name: Name,
    /// Its distribution, truncated to its support.
    pub distribution: Truncated,
    /// The support it is truncated to.
    pub support: Support,
}

impl Factor {
    /// A varied input: `distribution` truncated to the key's physical range.
    pub fn input(key: Key, distribution: Distribution) -> Result<Self, ParamError> {
        let support = key.param.support().ok_or_else(|| {
            ParamError::invalid(Name::Key(key), f64::NAN, "is not a number and cannot vary")
        })?;
        Ok(Self {
            name: Name::Key(key),
            distribution: Truncated::new(Name::Key(key), distribution, support)?,
            support,
        })
    }

    /// The model-error factor: a standard normal variable.
    pub fn model_error() -> Self {
        let support = Support::between(f64::NEG_INFINITY, false, f64::INFINITY, false);
        Self {
            name: MODEL_ERROR.into(),
            distribution: Truncated::standard_normal(),
            support,
        }
    }
}

/// The role of a row in a Saltelli design.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Role {
    /// Base point `A_j`.
    A,
    /// `A_j` with factor `i` from `B_j`.
    Ab(usize),
    /// Base point `B_j`.
    B,
}

/// A sampling plan: see the module docs.
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    factors: Vec<Factor>,
    /// Lower-triangular Cholesky factor of the inputs' correlation (normal scores).
    cholesky: Option<Vec<Vec<f64>>>,
    samples: usize,
    sampling: Sampling,
    seed: u32,
    sensitivity: bool,
    diagnostics: Vec<Diagnostic>,
}

impl Plan {
    /// A plan over `factors` with correlations `(i, j, rho)` between factors (indices into
    /// `factors`), `samples` base samples (Sobol': rounded up to a power of two, with a
    /// note), `sampling`, `seed` and, with `sensitivity`, a Saltelli design.
    pub fn new(
        factors: Vec<Factor>,
        correlations: &[(usize, usize, f64)],
        samples: u64,
        sampling: Sampling,
        seed: u64,
        sensitivity: Sensitivity,
    ) -> Result<Self, ParamError> {
        let samples_name = Name::Key(Key::effective(roughcontact_core::params::Param::Samples));
        if factors.is_empty() {
            return Err(ParamError::missing(
                Name::Other(roughcontact_core::params::VARY),
                "an uncertainty run needs at least one input to vary (e.g. roughness=10%)",
            ));
        }
        roughcontact_core::check::by_rule(
            roughcontact_core::params::Param::Samples,
            samples as f64,
        )?;
        roughcontact_core::check::by_rule(roughcontact_core::params::Param::Seed, seed as f64)?;
        let seed = seed as u32; // in range: checked above
        let mut diagnostics = Vec::new();
        let samples = match sampling {
            Sampling::Random => samples,
            Sampling::Sobol => {
                let rounded = samples.next_power_of_two();
                if rounded > MAX_SOBOL_SAMPLES {
                    return Err(ParamError::invalid(
                        samples_name,
                        samples as f64,
                        format!(
                            "Sobol' sampling takes at most {MAX_SOBOL_SAMPLES} samples: give \
                             fewer, or sampling = random"
                        ),
                    ));
                }
                if rounded != samples {
                    diagnostics.push(Diagnostic::SamplesRounded {
                        given: samples,
                        used: rounded,
                    });
                }
                rounded
            }
        };
        let sensitivity = sensitivity == Sensitivity::Sobol;
        let d = factors.len();
        let evaluations = if sensitivity {
            samples.saturating_mul(d as u64 + 2)
        } else {
            samples
        };
        if evaluations > MAX_EVALUATIONS {
            return Err(ParamError::invalid(
                samples_name,
                samples as f64,
                format!(
                    "gives {evaluations} model evaluations ({d} inputs), more than the \
                     {MAX_EVALUATIONS} whose results one run can keep in memory for its \
                     statistics: give fewer samples (or fewer inputs with sensitivity)"
                ),
            ));
        }
        if sampling == Sampling::Sobol && 2 * d > sobol_burley::NUM_DIMENSIONS as usize {
            return Err(ParamError::invalid(
                Name::Other(roughcontact_core::params::VARY),
                d as f64,
                format!(
                    "Sobol' sampling takes at most {} varied inputs",
                    sobol_burley::NUM_DIMENSIONS / 2
                ),
            ));
        }
        for f in &factors {
            let removed = f.distribution.removed_mass();
            if removed > TRUNCATION_NOTE {
                diagnostics.push(Diagnostic::Truncated {
                    name: f.name.name(),
                    removed,
                    support: f.support.to_string(),
                });
            }
        }
        let cholesky = if correlations.is_empty() {
            None
        } else {
            if sensitivity {
                return Err(ParamError::conflict(
                    "Sobol' indices assume independent inputs: give either correlations or \
                     sensitivity = sobol, not both"
                        .into(),
                ));
            }
            Some(cholesky(&factors, correlations)?)
        };
        Ok(Self {
            factors,
            cholesky,
            samples: samples as usize,
            sampling,
            seed,
            sensitivity,
            diagnostics,
        })
    }

    /// The factors.
    pub fn factors(&self) -> &[Factor] {
        &self.factors
    }

    /// Base samples N.
    pub fn samples(&self) -> usize {
        self.samples
    }

    /// The sampling.
    pub fn sampling(&self) -> Sampling {
        self.sampling
    }

    /// The seed.
    pub fn seed(&self) -> u32 {
        self.seed
    }

    /// Whether the rows are a Saltelli design.
    pub fn sensitivity(&self) -> bool {
        self.sensitivity
    }

    /// Notes about the plan (samples rounded, truncation).
    pub fn diagnostics(&self) -> &[Diagnostic] {
        &self.diagnostics
    }

    /// Rows to evaluate: N, or N (d + 2) with sensitivity.
    pub fn rows(&self) -> usize {
        if self.sensitivity {
            self.samples * (self.factors.len() + 2)
        } else {
            self.samples
        }
    }

    /// The base point and role of `row`.
    pub fn role(&self, row: usize) -> (usize, Role) {
        if !self.sensitivity {
            return (row, Role::A);
        }
        let step = self.factors.len() + 2;
        let (j, k) = (row / step, row % step);
        let role = match k {
            0 => Role::A,
            k if k == step - 1 => Role::B,
            k => Role::Ab(k - 1),
        };
        (j, role)
    }

    /// The unit coordinates of base point `j` in `2d` (sensitivity) or `d` dimensions.
    fn unit_point(&self, j: usize) -> Vec<f64> {
        let dims = if self.sensitivity { 2 } else { 1 } * self.factors.len();
        match self.sampling {
            Sampling::Sobol => (0..dims)
                .map(|k| f64::from(sobol_burley::sample(j as u32, k as u32, self.seed)))
                .collect(),
            Sampling::Random => {
                let mut rng =
                    rand_pcg::Pcg64::seed_from_u64((u64::from(self.seed) << 32) ^ j as u64);
                (0..dims)
                    .map(|_| ((rng.next_u64() >> 11) as f64 + 0.5) * (1.0 / (1u64 << 53) as f64))
                    .collect()
            }
        }
    }

    /// The values of every factor at `row` (SI; the model error as a standard normal).
    pub fn values(&self, row: usize) -> Vec<f64> {
        let (j, role) = self.role(row);
        let u = self.unit_point(j);
        let d = self.factors.len();
        let mut unit: Vec<f64> = match role {
            Role::A => u[..d].to_vec(),
            Role::B => u[d..].to_vec(),
            Role::Ab(i) => {
                let mut a = u[..d].to_vec();
                a[i] = u[d + i];
                a
            }
        };
        if let Some(l) = &self.cholesky {
            let z: Vec<f64> = unit
                .iter()
                .map(|&v| dist::normal_quantile(v.clamp(1e-12, 1.0 - 1e-12)))
                .collect();
            unit = (0..d)
                .map(|i| dist::normal_cdf((0..=i).map(|k| l[i][k] * z[k]).sum()))
                .collect();
        }
        self.factors
            .iter()
            .zip(unit)
            .map(|(f, u)| f.distribution.value(u))
            .collect()
    }
}

/// The Cholesky factor of the correlation matrix with ones on the diagonal and `rho` at
/// `(i, j)` and `(j, i)`.
fn cholesky(
    factors: &[Factor],
    correlations: &[(usize, usize, f64)],
) -> Result<Vec<Vec<f64>>, ParamError> {
    let d = factors.len();
    let mut c = vec![vec![0.0; d]; d];
    for (i, row) in c.iter_mut().enumerate() {
        row[i] = 1.0;
    }
    for &(i, j, rho) in correlations {
        let pair = |k: usize| factors.get(k).map(|f| f.name);
        let (Some(a), Some(b)) = (pair(i), pair(j)) else {
            return Err(ParamError::missing(
                Name::Other(roughcontact_core::params::INPUT_CORRELATION),
                "a correlation names inputs that are not varied",
            ));
        };
        if i == j || !(rho.is_finite() && rho > -1.0 && rho < 1.0) {
            return Err(ParamError::invalid(
                Name::Other(roughcontact_core::params::INPUT_CORRELATION),
                rho,
                format!(
                    "the correlation of {a} and {b} must be between two different inputs and \
                     in (-1, 1)"
                ),
            ));
        }
        if c[i][j] != 0.0 {
            return Err(ParamError::conflict(
                format!("the correlation of {a} and {b} is given twice").into(),
            ));
        }
        c[i][j] = rho;
        c[j][i] = rho;
    }
    let mut l = vec![vec![0.0; d]; d];
    for i in 0..d {
        for k in 0..=i {
            let s: f64 = (0..k).map(|m| l[i][m] * l[k][m]).sum();
            if i == k {
                let v = c[i][i] - s;
                if v <= 1e-12 {
                    return Err(ParamError::conflict(
                        "the correlations given are not a valid correlation matrix (not \
                         positive definite): they contradict each other"
                            .into(),
                    ));
                }
                l[i][i] = v.sqrt();
            } else {
                l[i][k] = (c[i][k] - s) / l[k][k];
            }
        }
    }
    Ok(l)
}

/// Why a sample has no answer: a stable cause (the error's code) and the message.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
pub struct Failure {
    /// `invalid_input`, `not_converged`, `non_finite`, `hardness_law_exceeded`.
    pub cause: String,
    /// The message.
    pub message: String,
}

/// A model's answer at one sample: its scalar results by name and the codes (and
/// messages) of its warnings.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Evaluation {
    /// Scalar results.
    pub outputs: BTreeMap<String, f64>,
    /// Warnings: `(code, message)`.
    pub warnings: Vec<(String, String)>,
}

/// One evaluated row.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct Sample {
    /// Row of the plan.
    pub row: usize,
    /// The factors' values, by name.
    pub inputs: BTreeMap<String, f64>,
    /// The scalar results (empty when it failed).
    pub outputs: BTreeMap<String, f64>,
    /// Why it failed.
    pub failure: Option<Failure>,
    /// Codes of its warnings.
    pub warnings: Vec<String>,
    /// One message per code of `warnings`, in the same order.
    pub warning_messages: Vec<String>,
}

/// Evaluates `model` at every row of `rows`, on all cores, in the order given. `model` gets the
/// factors' values (in [`Plan::factors`] order) and returns its answer or why not;
/// `progress` is called once per row.
pub fn evaluate<F>(
    plan: &Plan,
    rows: &[usize],
    model: F,
    progress: &(dyn Fn(&Sample) + Sync),
) -> Vec<Sample>
where
    F: Fn(&[f64]) -> Result<Evaluation, Failure> + Sync,
{
    rows.par_iter()
        .map(|&row| {
            let values = plan.values(row);
            let inputs = plan
                .factors
                .iter()
                .zip(&values)
                .map(|(f, v)| (f.name.name(), *v))
                .collect();
            let sample = match model(&values) {
                Ok(e) => {
                    let (warnings, warning_messages) = e.warnings.into_iter().unzip();
                    Sample {
                        row,
                        inputs,
                        outputs: e.outputs,
                        failure: None,
                        warnings,
                        warning_messages,
                    }
                }
                Err(failure) => Sample {
                    row,
                    inputs,
                    outputs: BTreeMap::new(),
                    failure: Some(failure),
                    warnings: Vec::new(),
                    warning_messages: Vec::new(),
                },
            };
            progress(&sample);
            sample
        })
        .collect()
}

/// Monte Carlo errors of the estimates of one output.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct Errors {
    /// Of the mean.
    pub mean: f64,
    /// Of the standard deviation.
    pub std: f64,
    /// Of each percentile (`p05`, `p50`, ...).
    #[serde(flatten)]
    pub percentiles: BTreeMap<String, f64>,
}

/// Statistics of one output over the successful samples.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct OutputStats {
    /// Samples with a value.
    pub count: usize,
    /// Mean.
    pub mean: f64,
    /// Standard deviation (n - 1).
    pub std: f64,
    /// Percentiles (`p05`, `p50`, `p95` by default).
    #[serde(flatten)]
    pub percentiles: BTreeMap<String, f64>,
    /// Standard error of each estimate (independent-sampling formulas, see
    /// [`stats::summary`]).
    pub mc_error: Errors,
}

/// Samples without an answer, by cause.
#[derive(Debug, Clone, PartialEq, Default, Serialize, JsonSchema)]
pub struct Failures {
    /// Failed rows.
    pub count: usize,
    /// By cause: how many and the first message.
    pub causes: Vec<FailureCause>,
}

/// One cause of failure.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct FailureCause {
    /// The cause's code.
    pub cause: String,
    /// Rows that failed so.
    pub count: usize,
    /// The message of the first of them.
    pub example: String,
}

/// Sobol' indices of one output to one factor, with 95 % confidence half-widths.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, JsonSchema)]
pub struct IndexRecord {
    /// First-order index.
    pub first_order: f64,
    /// Its 95 % confidence half-width (bootstrap).
    pub first_order_conf: f64,
    /// Total index.
    pub total: f64,
    /// Its 95 % confidence half-width (bootstrap).
    pub total_conf: f64,
}

/// The analysis of an evaluated plan.
#[derive(Debug, Clone, PartialEq)]
pub struct Analysis {
    /// Statistics by output name.
    pub outputs: BTreeMap<String, OutputStats>,
    /// Failed rows by cause.
    pub failed: Failures,
    /// Indices by output, then factor (with sensitivity); `None` for a constant output.
    pub sensitivity: Option<BTreeMap<String, Option<BTreeMap<String, IndexRecord>>>>,
    /// Base points whose Saltelli group was complete (all `d + 2` rows answered).
    pub complete_groups: usize,
    /// Notes and warnings: the plan's, failures, the samples' warnings by code.
    pub diagnostics: Diagnostics,
}

/// The key of percentile `p` (`p05`, `p50`, `p95`, `p2.5`).
pub fn percentile_key(p: f64) -> String {
    if p.fract() == 0.0 {
        format!("p{:02}", p as u64)
    } else {
        format!("p{p}")
    }
}

/// Checks the percentiles asked for: each in (0, 100), no two alike.
pub fn check_percentiles(percentiles: &[f64]) -> Result<(), ParamError> {
    let name = Name::Other("percentiles");
    if percentiles.is_empty() {
        return Err(ParamError::missing(name, "give at least one percentile"));
    }
    for (i, &p) in percentiles.iter().enumerate() {
        if !(p > 0.0 && p < 100.0) {
            return Err(ParamError::invalid(name, p, "each must be in (0, 100)"));
        }
        if percentiles[..i]
            .iter()
            .any(|q| percentile_key(*q) == percentile_key(p))
        {
            return Err(ParamError::invalid(name, p, "is given twice"));
        }
    }
    Ok(())
}

/// The analysis of `samples` (every row of `plan` exactly once, in any order).
pub fn analyse(
    plan: &Plan,
    samples: &[Sample],
    percentiles: &[f64],
) -> Result<Analysis, ParamError> {
    check_percentiles(percentiles)?;
    let rows = plan.rows();
    let mut by_row: Vec<Option<&Sample>> = vec![None; rows];
    for s in samples {
        let slot = by_row.get_mut(s.row).ok_or_else(|| {
            ParamError::invalid(
                Name::Other("samples"),
                s.row as f64,
                format!("is not a row of this plan (it has {rows})"),
            )
        })?;
        if slot.replace(s).is_some() {
            return Err(ParamError::invalid(
                Name::Other("samples"),
                s.row as f64,
                "is a row given twice",
            ));
        }
    }
    if let Some(missing) = by_row.iter().position(Option::is_none) {
        return Err(ParamError::invalid(
            Name::Other("samples"),
            missing as f64,
            format!("is a row missing: the samples must cover all {rows} rows of the plan once"),
        ));
    }
    let by_row: Vec<&Sample> = by_row.into_iter().flatten().collect();
    let mut diagnostics: Diagnostics = plan.diagnostics.iter().cloned().collect();

    // failures, over every evaluated row
    let mut failed = Failures::default();
    for s in &by_row {
        if let Some(f) = &s.failure {
            failed.count += 1;
            match failed.causes.iter_mut().find(|c| c.cause == f.cause) {
                Some(c) => c.count += 1,
                None => failed.causes.push(FailureCause {
                    cause: f.cause.clone(),
                    count: 1,
                    example: f.message.clone(),
                }),
            }
        }
    }
    if failed.count > 0 {
        diagnostics.push(Diagnostic::SamplesFailed {
            failed: failed.count,
            rows,
        });
    }

    // statistics over the A rows (the plain design)
    let base: Vec<&Sample> = by_row
        .iter()
        .copied()
        .filter(|s| plan.role(s.row).1 == Role::A)
        .collect();
    let mut names: Vec<&String> = by_row.iter().flat_map(|s| s.outputs.keys()).collect();
    names.sort();
    names.dedup();
    let mut outputs = BTreeMap::new();
    for name in &names {
        let values: Vec<f64> = base
            .iter()
            .filter_map(|s| s.outputs.get(*name).copied())
            .collect();
        if let Some(sm) = stats::summary(&values, percentiles) {
            let keyed = |v: &[f64]| -> BTreeMap<String, f64> {
                percentiles
                    .iter()
                    .zip(v)
                    .map(|(p, x)| (percentile_key(*p), *x))
                    .collect()
            };
            outputs.insert(
                (*name).clone(),
                OutputStats {
                    count: sm.count,
                    mean: sm.mean,
                    std: sm.std,
                    percentiles: keyed(&sm.percentiles),
                    mc_error: Errors {
                        mean: sm.mean_error,
                        std: sm.std_error,
                        percentiles: keyed(&sm.percentile_errors),
                    },
                },
            );
        }
    }

    // the samples' warnings, by code
    let mut warned: Vec<(String, usize, String)> = Vec::new();
    for s in &base {
        for (code, message) in s.warnings.iter().zip(&s.warning_messages) {
            match warned.iter_mut().find(|w| &w.0 == code) {
                Some(w) => w.1 += 1,
                None => warned.push((code.clone(), 1, message.clone())),
            }
        }
    }
    for (code, count, example) in warned {
        diagnostics.push(Diagnostic::SampleWarnings {
            code,
            count,
            samples: base.len(),
            example,
        });
    }

    // Sobol' indices over complete groups
    let mut complete_groups = 0;
    let sensitivity = plan.sensitivity.then(|| {
        let step = plan.factors.len() + 2;
        let d = plan.factors.len();
        let mut out = BTreeMap::new();
        for name in &names {
            let value = |s: &Sample| {
                s.outputs
                    .get(*name)
                    .copied()
                    .filter(|v| v.is_finite() && s.failure.is_none())
            };
            let (mut a, mut b) = (Vec::new(), Vec::new());
            let mut ab = vec![Vec::new(); d];
            for group in by_row.chunks(step) {
                let vals: Option<Vec<f64>> = group.iter().map(|s| value(s)).collect();
                if let Some(v) = vals {
                    a.push(v[0]);
                    b.push(v[step - 1]);
                    for (i, abi) in ab.iter_mut().enumerate() {
                        abi.push(v[i + 1]);
                    }
                }
            }
            complete_groups = complete_groups.max(a.len());
            let indices = stats::sobol_indices(&a, &b, &ab, u64::from(plan.seed)).map(|ix| {
                plan.factors
                    .iter()
                    .zip(ix)
                    .map(|(f, i)| {
                        (
                            f.name.name(),
                            IndexRecord {
                                first_order: i.first_order,
                                first_order_conf: i.first_order_conf,
                                total: i.total,
                                total_conf: i.total_conf,
                            },
                        )
                    })
                    .collect()
            });
            out.insert((*name).clone(), indices);
        }
        out
    });
    Ok(Analysis {
        outputs,
        failed,
        sensitivity,
        complete_groups,
        diagnostics,
    })
}

#[cfg(test)]
mod tests;
