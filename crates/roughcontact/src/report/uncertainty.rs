//! `uncertainty`: a case's inputs drawn from distributions, `thermal` or `solve` evaluated
//! at every sample, statistics of every scalar result and Sobol' indices
//! ([`crate::uncertainty`] does the sampling and the statistics).

use std::collections::BTreeMap;
use std::ops::Range;
use std::sync::OnceLock;

use schemars::JsonSchema;
use serde::Serialize;

use super::Model;
use crate::case::CaseSpec;
use crate::diagnostics::Diagnostics;
use crate::error::{ParamError, SolveError};
use crate::gas::Gas;
use crate::params::{Command, FrontEnd, Group, Key, Kind, Name, Param};
use crate::solver::Solver;
use crate::uncertainty::{
    self, Distribution, Evaluate, Evaluation, Factor, Failure, Failures, IndexRecord, ModelError,
    OutputStats, Plan, Sample, Sampling, Sensitivity,
};
use crate::validation;

/// Subtrees and fields of a result that are not results: the inputs echoed, the hardness
/// given, the numerical convergence record, the profile arrays, the Newton counters, the
/// load the solution carries (a check: the input load to the solver's tolerance).
pub const NOT_RESULTS: [&str; 9] = [
    "load",
    "input",
    "hardness",
    "convergence",
    "profile",
    "iterations",
    "residual",
    "load_error",
    "diagnostics",
];

/// The scalar results of a serialised result: every number outside [`NOT_RESULTS`], by
/// its dotted path (`joint_resistance`, `mechanics.max_pressure`).
pub fn scalar_results(value: &serde_json::Value) -> BTreeMap<String, f64> {
    fn walk(v: &serde_json::Value, prefix: &str, out: &mut BTreeMap<String, f64>) {
        if let serde_json::Value::Object(m) = v {
            for (k, x) in m {
                if NOT_RESULTS.contains(&k.as_str()) {
                    continue;
                }
                let path = if prefix.is_empty() {
                    k.clone()
                } else {
                    format!("{prefix}.{k}")
                };
                match x {
                    serde_json::Value::Number(n) => {
                        if let Some(f) = n.as_f64() {
                            out.insert(path, f);
                        }
                    }
                    serde_json::Value::Object(_) => walk(x, &path, out),
                    _ => {}
                }
            }
        }
    }
    let mut out = BTreeMap::new();
    walk(value, "", &mut out);
    out
}

/// The warnings of a serialised result (every `diagnostics` record of level warning, at
/// any depth): `(code, message)`, each code once.
fn warnings_of(value: &serde_json::Value, out: &mut Vec<(String, String)>) {
    match value {
        serde_json::Value::Object(m) => {
            for (k, x) in m {
                if k == "diagnostics" {
                    for d in x.as_array().into_iter().flatten() {
                        let field = |f: &str| d.get(f).and_then(|v| v.as_str()).unwrap_or("");
                        if field("level") == "warning"
                            && !out.iter().any(|(c, _)| c == field("code"))
                        {
                            out.push((field("code").to_string(), field("message").to_string()));
                        }
                    }
                } else {
                    warnings_of(x, out);
                }
            }
        }
        serde_json::Value::Array(a) => a.iter().for_each(|x| warnings_of(x, out)),
        _ => {}
    }
}

/// The model's error against the 205 vacuum measurements: `ln(measured / model)` has mean
/// `bias` and standard deviation `scatter`; a sample's joint resistance is multiplied by
/// `exp(bias + scatter z)`, `z` standard normal (the factor [`uncertainty::MODEL_ERROR`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, JsonSchema)]
pub struct ModelErrorStats {
    /// Which thermal model the statistics are of (`full`: the full-model variant; `approx`:
    /// the compact model).
    pub model: Model,
    /// Points.
    pub points: usize,
    /// Mean of ln(measured / model).
    pub bias: f64,
    /// Standard deviation of ln(measured / model).
    pub scatter: f64,
}

/// The model error of `model` (full or approx), from `validate thermal` on the shipped
/// data with the default solver; computed once per process.
pub fn model_error_stats(model: Model) -> Result<ModelErrorStats, SolveError> {
    static FULL: OnceLock<Result<ModelErrorStats, SolveError>> = OnceLock::new();
    static APPROX: OnceLock<Result<ModelErrorStats, SolveError>> = OnceLock::new();
    let cell = match model {
        Model::Approx => &APPROX,
        _ => &FULL,
    };
    cell.get_or_init(|| {
        let rows = validation::read_thermal_data(validation::THERMAL_DATA).map_err(|e| {
            ParamError::Unreadable {
                param: Name::Other("model_error"),
                text: "the shipped thermal data".into(),
                why: e.to_string(),
            }
        })?;
        let v = validation::validate_thermal(&rows, "shipped", &Solver::default(), &|| {})
            .map_err(|f| f.error)?;
        let logs: Vec<f64> = v
            .points
            .iter()
            .filter_map(|p| {
                let m = match model {
                    Model::Approx => Some(p.compact),
                    _ => p.full,
                }?;
                Some((p.measured / m).ln())
            })
            .collect();
        let n = logs.len() as f64;
        let bias = logs.iter().sum::<f64>() / n;
        let scatter = (logs.iter().map(|x| (x - bias).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
        Ok(ModelErrorStats {
            model: if model == Model::Approx {
                Model::Approx
            } else {
                Model::Full
            },
            points: logs.len(),
            bias,
            scatter,
        })
    })
    .clone()
}

/// An input of an uncertainty run as reported.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct InputRecord {
    /// The key (or `model_error`).
    pub name: String,
    /// Its distribution, SI (before truncation).
    pub distribution: Distribution,
    /// The physical range it is truncated to, e.g. `(0, inf)`.
    pub support: String,
    /// Probability the truncation removed.
    pub truncated_mass: f64,
}

/// A correlation between two inputs (of their normal scores).
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct CorrelationRecord {
    /// The two inputs.
    pub inputs: [String; 2],
    /// The correlation coefficient.
    pub value: f64,
}

/// The result of `uncertainty`.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct UncertaintyReport {
    /// "uncertainty".
    pub command: &'static str,
    /// The command evaluated.
    pub evaluate: Evaluate,
    /// The sampling.
    pub sampling: Sampling,
    /// The seed.
    pub seed: u32,
    /// Base samples N (the statistics are over them).
    pub samples: usize,
    /// Model evaluations (N, or N (d + 2) with sensitivity).
    pub evaluations: usize,
    /// The varied inputs (and the model error).
    pub inputs: Vec<InputRecord>,
    /// Correlations between inputs.
    pub correlations: Vec<CorrelationRecord>,
    /// The model error added, if asked for.
    pub model_error: Option<ModelErrorStats>,
    /// Statistics of every scalar result, by its dotted name.
    pub outputs: BTreeMap<String, OutputStats>,
    /// Samples without an answer, by cause.
    pub failed: Failures,
    /// Sobol' indices by output then input (null for an output that does not vary).
    pub sensitivity: Option<BTreeMap<String, Option<BTreeMap<String, IndexRecord>>>>,
    /// Base points whose Saltelli group answered in full (the indices are over them).
    pub complete_groups: Option<usize>,
    /// Notes and warnings.
    #[serde(flatten)]
    pub diagnostics: Diagnostics,
}

/// A planned uncertainty run of a case: the case, the plan, the model error.
#[derive(Debug, Clone)]
pub struct UncertaintyRun {
    case: CaseSpec,
    plan: Plan,
    evaluate: Evaluate,
    correlations: Vec<CorrelationRecord>,
    model_error: Option<ModelErrorStats>,
}

/// Whether `key` can vary in an uncertainty run of `evaluate`: a number of the contact,
/// thermal or gas groups that the command takes.
pub fn can_vary(key: Key, evaluate: Evaluate) -> bool {
    let command = match evaluate {
        Evaluate::Thermal => Command::Thermal,
        Evaluate::Solve => Command::Solve,
    };
    matches!(key.param.info().kind, Kind::Quantity(_) | Kind::Curvature)
        && matches!(
            key.param.info().group,
            Group::Contact | Group::Thermal | Group::Gas
        )
        && command.takes(key)
}

/// The keys that can vary for `evaluate`, as `front_end` spells them.
pub fn varying_keys(evaluate: Evaluate, front_end: FrontEnd) -> Vec<String> {
    crate::params::all_keys()
        .into_iter()
        .filter(|k| can_vary(*k, evaluate))
        .map(|k| k.spelled(front_end))
        .collect()
}

/// The key a front end names for `vary` (its own spelling or the canonical one), checked
/// to be one that can vary.
pub fn vary_key(name: &str, evaluate: Evaluate, front_end: FrontEnd) -> Result<Key, ParamError> {
    let key =
        Key::parse(name.trim(), front_end).or_else(|| Key::parse(name.trim(), FrontEnd::Toml));
    match key {
        Some(k) if can_vary(k, evaluate) => Ok(k),
        _ => Err(ParamError::Unreadable {
            param: Name::Other(crate::case::VARY),
            text: name.to_string(),
            why: format!(
                "not a parameter that can vary in {evaluate}; these can: {}",
                varying_keys(evaluate, front_end).join(", ")
            ),
        }),
    }
}

/// The two keys of a correlation written `"KEY1,KEY2"` (as `front_end` spells keys).
pub fn correlation_keys(
    pair: &str,
    evaluate: Evaluate,
    front_end: FrontEnd,
) -> Result<(Key, Key), ParamError> {
    let (a, b) = pair.split_once(',').ok_or_else(|| ParamError::Unreadable {
        param: Name::Other(crate::case::INPUT_CORRELATION),
        text: pair.to_string(),
        why: "expected two names, KEY1,KEY2 (e.g. roughness,slope)".into(),
    })?;
    Ok((
        vary_key(a, evaluate, front_end)?,
        vary_key(b, evaluate, front_end)?,
    ))
}

/// The uncertainty study of a case file: its `[vary]` table (keys of the parameter table
/// in TOML spelling, `"body1.modulus"` quoted, to distributions as strings) and its
/// `[input_correlation]` table (`"roughness,slope" = 0.5`). `origin` names the file.
#[allow(clippy::type_complexity)]
pub fn study_from_toml(
    text: &str,
    origin: &str,
    evaluate: Evaluate,
) -> Result<(Vec<(Key, String)>, Vec<(Key, Key, f64)>), ParamError> {
    let unreadable = |what: &'static str, why: String| ParamError::Unreadable {
        param: Name::Other(what),
        text: origin.to_string(),
        why,
    };
    let table: toml::Table = text
        .parse()
        .map_err(|e: toml::de::Error| unreadable("case file", e.message().to_string()))?;
    let mut vary = Vec::new();
    if let Some(v) = table.get(crate::case::VARY) {
        let t = v.as_table().ok_or_else(|| {
            unreadable(
                crate::case::VARY,
                "must be a table of KEY = \"DIST\"".into(),
            )
        })?;
        for (k, d) in t {
            let key = vary_key(k, evaluate, FrontEnd::Toml)?;
            let d = d.as_str().ok_or_else(|| {
                unreadable(
                    crate::case::VARY,
                    format!("{k}: a distribution is a string, e.g. \"10%\""),
                )
            })?;
            vary.push((key, d.to_string()));
        }
    }
    let mut correlations = Vec::new();
    if let Some(c) = table.get(crate::case::INPUT_CORRELATION) {
        let t = c.as_table().ok_or_else(|| {
            unreadable(
                crate::case::INPUT_CORRELATION,
                "must be a table of \"KEY1,KEY2\" = RHO".into(),
            )
        })?;
        for (pair, rho) in t {
            let (a, b) = correlation_keys(pair, evaluate, FrontEnd::Toml)?;
            let rho = rho
                .as_float()
                .or_else(|| rho.as_integer().map(|i| i as f64))
                .ok_or_else(|| {
                    unreadable(
                        crate::case::INPUT_CORRELATION,
                        format!("{pair}: expected a number"),
                    )
                })?;
            correlations.push((a, b, rho));
        }
    }
    Ok((vary, correlations))
}

impl UncertaintyRun {
    /// Plans a run of `case` (its `evaluate`, `samples`, `sampling`, `seed`,
    /// `sensitivity`, `model_error` settings) varying `vary` (key, distribution text;
    /// relative spreads about the case's values) with `correlations` between varied keys.
    ///
    /// The case with every varied input at its distribution's mean is evaluated once
    /// first: an input error there is an error of the run (not 4096 failed samples).
    pub fn new(
        case: &CaseSpec,
        vary: &[(Key, String)],
        correlations: &[(Key, Key, f64)],
        solver: &Solver,
    ) -> Result<Self, SolveError> {
        let evaluate: Evaluate = case.choice(Param::Evaluate);
        // the inputs in table order: the order they are given in does not change the
        // samples (a file's [vary] table and the same flags in another order agree)
        let mut vary: Vec<&(Key, String)> = vary.iter().collect();
        vary.sort_by_key(|(k, _)| *k);
        let mut factors = Vec::new();
        for (key, text) in vary {
            if !can_vary(*key, evaluate) {
                return Err(vary_key(&key.name(), evaluate, FrontEnd::Toml)
                    .err()
                    .unwrap_or_else(|| ParamError::missing(Name::Key(*key), "cannot vary"))
                    .into());
            }
            if factors.iter().any(|f: &Factor| f.name == Name::Key(*key)) {
                return Err(ParamError::conflict(
                    crate::message::Message::text("")
                        .n(*key)
                        .t(" is varied twice"),
                )
                .into());
            }
            let base = case.get(*key).filter(|v| v.is_finite());
            let d = Distribution::parse(*key, text, base)?;
            factors.push(Factor::input(*key, d)?);
        }
        let index = |k: Key| {
            factors
                .iter()
                .position(|f| f.name == Name::Key(k))
                .ok_or_else(|| {
                    ParamError::missing(
                        Name::Key(k),
                        "is correlated but not varied: give it a distribution too",
                    )
                })
        };
        let pairs = correlations
            .iter()
            .map(|&(a, b, r)| Ok((index(a)?, index(b)?, r)))
            .collect::<Result<Vec<_>, ParamError>>()?;
        let model_error = match case.choice::<ModelError>(Param::ModelError) {
            ModelError::None => None,
            ModelError::Validation => {
                let refuse = |why: &str| -> SolveError {
                    ParamError::invalid(Param::ModelError, f64::NAN, why.to_string()).into()
                };
                if evaluate != Evaluate::Thermal {
                    return Err(refuse(
                        "the model error is of the thermal model: evaluate = thermal",
                    ));
                }
                if case.choice_given(Param::Gas) && case.choice::<Gas>(Param::Gas) != Gas::Vacuum {
                    return Err(refuse(
                        "the model error was measured on joints in a vacuum (the 205 points): \
                         not available with a gas",
                    ));
                }
                let model: Model = case.choice(Param::Model);
                if model == Model::Both {
                    return Err(refuse("choose model full or approx for the model error"));
                }
                factors.push(Factor::model_error());
                Some(model_error_stats(model)?)
            }
        };
        let plan = Plan::new(
            factors,
            &pairs,
            case.count(Param::Samples)
                .unwrap_or(uncertainty::DEFAULT_SAMPLES),
            case.choice(Param::Sampling),
            case.count(Param::Seed).unwrap_or(0),
            case.choice::<Sensitivity>(Param::Sensitivity),
        )?;
        let correlations = correlations
            .iter()
            .map(|(a, b, r)| CorrelationRecord {
                inputs: [a.name(), b.name()],
                value: *r,
            })
            .collect();
        let run = Self {
            case: case.clone(),
            plan,
            evaluate,
            correlations,
            model_error,
        };
        // the nominal case: the means, clamped into each range
        let nominal: Vec<f64> = run
            .plan
            .factors()
            .iter()
            .map(|f| f.distribution.value(0.5))
            .collect();
        if let Err(SolveError::Param(p)) = run.evaluate_at(&nominal, solver) {
            return Err(SolveError::Param(p));
        }
        Ok(run)
    }

    /// The plan.
    pub fn plan(&self) -> &Plan {
        &self.plan
    }

    /// The result of the command at factor values `values`.
    fn evaluate_at(
        &self,
        values: &[f64],
        solver: &Solver,
    ) -> Result<serde_json::Value, SolveError> {
        let mut over = CaseSpec::new();
        for (f, v) in self.plan.factors().iter().zip(values) {
            if let Name::Key(k) = f.name {
                over.set(k, *v)?;
            }
        }
        let mut spec = self.case.merged_with(&over);
        // a sampled temperature changes the library's k(T)
        spec.refresh_library_conductivities()?;
        let value = match self.evaluate {
            Evaluate::Thermal => super::thermal(&spec, solver).map(serde_json::to_value),
            Evaluate::Solve => super::solve(&spec, solver).map(serde_json::to_value),
        }?;
        value.map_err(|e| {
            ParamError::Unreadable {
                param: Name::Other("result"),
                text: String::new(),
                why: e.to_string(),
            }
            .into()
        })
    }

    /// The model at one sample: its scalar results (with the model error applied to the
    /// joint resistance and conductance) and warnings.
    fn model(&self, values: &[f64], solver: &Solver) -> Result<Evaluation, Failure> {
        let value = self.evaluate_at(values, solver).map_err(|e| Failure {
            cause: e.code().to_string(),
            message: e.to_string(),
        })?;
        let mut outputs = scalar_results(&value);
        if let (Some(me), Some(z)) = (&self.model_error, values.last()) {
            let factor = (me.bias + me.scatter * z).exp();
            for (name, v) in outputs.iter_mut() {
                let last = name.rsplit('.').next().unwrap_or(name);
                if last == "joint_resistance" {
                    *v *= factor;
                } else if last == "joint_conductance" {
                    *v /= factor;
                }
            }
        }
        let mut warnings = Vec::new();
        warnings_of(&value, &mut warnings);
        Ok(Evaluation { outputs, warnings })
    }

    /// Evaluates `rows` of the plan on all cores (cold solves: a row's answer does not
    /// depend on which other rows are evaluated, so chunks on other machines agree bit for
    /// bit); `progress` is called once per row.
    pub fn evaluate(
        &self,
        rows: Range<usize>,
        solver: &Solver,
        progress: &(dyn Fn(&Sample) + Sync),
    ) -> Vec<Sample> {
        let rows: Vec<usize> =
            (rows.start.min(self.plan.rows())..rows.end.min(self.plan.rows())).collect();
        self.evaluate_rows(&rows, solver, progress)
    }

    /// Evaluates the given rows (rows beyond the plan are skipped), as [`Self::evaluate`].
    pub fn evaluate_rows(
        &self,
        rows: &[usize],
        solver: &Solver,
        progress: &(dyn Fn(&Sample) + Sync),
    ) -> Vec<Sample> {
        let rows: Vec<usize> = rows
            .iter()
            .copied()
            .filter(|r| *r < self.plan.rows())
            .collect();
        uncertainty::evaluate(&self.plan, &rows, |x| self.model(x, solver), progress)
    }

    /// The report of every row's `samples`.
    pub fn report(
        &self,
        samples: &[Sample],
        percentiles: &[f64],
    ) -> Result<UncertaintyReport, ParamError> {
        let a = uncertainty::analyse(&self.plan, samples, percentiles)?;
        let inputs = self
            .plan
            .factors()
            .iter()
            .map(|f| InputRecord {
                name: f.name.name(),
                distribution: f.distribution.distribution,
                support: f.support.to_string(),
                truncated_mass: f.distribution.removed_mass(),
            })
            .collect();
        Ok(UncertaintyReport {
            command: "uncertainty",
            evaluate: self.evaluate,
            sampling: self.plan.sampling(),
            seed: self.plan.seed(),
            samples: self.plan.samples(),
            evaluations: self.plan.rows(),
            inputs,
            correlations: self.correlations.clone(),
            model_error: self.model_error,
            outputs: a.outputs,
            failed: a.failed,
            complete_groups: a.sensitivity.is_some().then_some(a.complete_groups),
            sensitivity: a.sensitivity,
            diagnostics: a.diagnostics,
        })
    }
}

/// Plans, evaluates every row and reports: [`UncertaintyRun`] in one call.
pub fn uncertainty(
    case: &CaseSpec,
    vary: &[(Key, String)],
    correlations: &[(Key, Key, f64)],
    percentiles: &[f64],
    solver: &Solver,
) -> Result<UncertaintyReport, SolveError> {
    uncertainty::check_percentiles(percentiles)?;
    let run = UncertaintyRun::new(case, vary, correlations, solver)?;
    let samples = run.evaluate(0..run.plan().rows(), solver, &|_| {});
    Ok(run.report(&samples, percentiles)?)
}
