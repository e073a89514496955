//! `uncertainty`: a case's inputs drawn from distributions, `thermal` or `solve` evaluated
//! at every sample, statistics of every scalar result and Sobol' indices
//! ([`roughcontact_model::studies::uncertainty`] does the sampling and the statistics).

use std::collections::BTreeMap;
use std::ops::Range;
use std::sync::OnceLock;

use schemars::JsonSchema;
use serde::Serialize;

use crate::case::uncertainty::UncertaintyInputs;
pub use crate::case::uncertainty::{
    can_vary, correlation_keys, study_from_toml, vary_key, varying_keys,
};
use crate::case::CaseSpec;
use crate::report::Model;
use crate::study::validation;
use roughcontact_core::diagnostics::Diagnostics;
use roughcontact_core::error::{ParamError, SolveError};
use roughcontact_core::params::{FrontEnd, Key, Kind, Name, Param};
use roughcontact_core::resume::{Mismatch, ResumeError};
use roughcontact_model::mechanics::solver::Solver;
use roughcontact_model::studies::uncertainty::{
    self, Distribution, Evaluate, Evaluation, Failure, Failures, IndexRecord, OutputStats, Plan,
    Sample, Sampling,
};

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
        let rows =
            crate::case::data::read_thermal_data(crate::case::data::THERMAL_DATA).map_err(|e| {
                ParamError::Unreadable {
                    param: Name::Other("model_error"),
                    text: "the shipped thermal data".into(),
                    why: e.to_string(),
                }
            })?;
        let v = validation::validate_thermal(
            &rows,
            "shipped",
            &Solver::default(),
            roughcontact_model::mechanics::micro::AsperityModel::Plastic,
            &|| {},
        )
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
    /// The unit of each output that has one (as the result's schema gives it: `K/W`,
    /// `Pa`), by the output's name.
    pub units: BTreeMap<String, String>,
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
        let UncertaintyInputs {
            evaluate,
            plan,
            model_error,
        } = case.uncertainty_inputs(vary, correlations)?;
        let model_error = model_error.map(model_error_stats).transpose()?;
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
            Evaluate::Thermal => crate::report::thermal(&spec, solver).map(serde_json::to_value),
            Evaluate::Solve => crate::report::solve(&spec, solver).map(serde_json::to_value),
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
        // a cancelled run skips the rest of its rows at once
        if solver
            .cancel_token()
            .is_some_and(roughcontact_core::budget::Cancel::is_cancelled)
        {
            let e = SolveError::Cancelled;
            return Err(Failure {
                cause: e.code().to_string(),
                message: e.to_string(),
            });
        }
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

    /// The first line of a samples file or chunk (JSON, without the newline): the format's
    /// name and version ([`SAMPLES_FORMAT`], [`SAMPLES_VERSION`]) and the whole run its
    /// rows belong to: the command evaluated, the plan (seed, samples, sampling,
    /// sensitivity, rows), the varied inputs' distributions, their correlations, the model
    /// error, and every input of the case as the run uses it (varied or not, values from
    /// the materials library and from measured surfaces included), SI.
    pub fn header(&self) -> String {
        let value = self.header_value();
        serde_json::to_string(&value).unwrap_or_default()
    }

    fn header_value(&self) -> serde_json::Value {
        use serde_json::{json, Map, Value};
        let mut case = Map::new();
        // the plan's settings are recorded as the plan has them (a default seed and a
        // seed of 0 are the same run)
        let planned = [
            Param::Evaluate,
            Param::Seed,
            Param::Samples,
            Param::Sampling,
            Param::Sensitivity,
            Param::ModelError,
        ];
        for (key, entry) in self
            .case
            .entries()
            .filter(|(k, _)| !planned.contains(&k.param))
        {
            let v = match &entry.value {
                crate::case::Value::Number(x) if x.is_infinite() => json!("flat"),
                crate::case::Value::Number(x) => json!(x),
                crate::case::Value::Count(n) => json!(n),
                crate::case::Value::Choice(c) => json!(c),
                crate::case::Value::Text(t) => json!(t),
            };
            case.insert(key.name(), v);
        }
        let inputs: Vec<Value> = self
            .plan
            .factors()
            .iter()
            .map(|f| {
                json!({
                    "name": f.name.name(),
                    "distribution": f.distribution.distribution,
                    "support": f.support.to_string(),
                })
            })
            .collect();
        json!({
            SAMPLES_FORMAT: SAMPLES_VERSION,
            "evaluate": self.evaluate,
            "seed": self.plan.seed(),
            "samples": self.plan.samples(),
            "sampling": self.plan.sampling(),
            "sensitivity": self.plan.sensitivity(),
            "rows": self.plan.rows(),
            "vary": inputs,
            "input_correlation": self.correlations,
            "model_error": self.model_error,
            "case": case,
        })
    }

    /// Reads a samples text (a file to resume, or a chunk computed elsewhere), changing
    /// nothing: its first line must be this run's [`UncertaintyRun::header`] (the first
    /// difference is named: an input, varied or not, the seed, the plan); every row must
    /// be a row of the plan with the plan's inputs at it, bit for bit, and no row may come
    /// twice. A row cut off by a kill at the end is left out
    /// ([`roughcontact_core::resume::complete_lines`]); anything else there is an error. Returns the
    /// samples and the length of the complete part (an empty text has neither).
    pub fn read_samples(&self, text: &str) -> Result<(Vec<Sample>, usize), ResumeError> {
        use serde_json::Value;
        let header = self.header();
        let complete = roughcontact_core::resume::complete_lines(text, |f| {
            if text.contains('\n') {
                roughcontact_core::resume::begins_as(f, "{\"row\":")
            } else {
                // cut in its first line: the header being written
                header.starts_with(f)
            }
        })?;
        let mut lines = text[..complete].lines().enumerate();
        let Some((_, first)) = lines.next() else {
            return Ok((Vec::new(), 0));
        };
        let theirs: Value = match serde_json::from_str::<Value>(first) {
            Ok(v @ Value::Object(_)) if v.get(SAMPLES_FORMAT).is_some() => v,
            _ => {
                return Err(ResumeError::at(
                    1,
                    "not a samples file of this tool: its first line is not the header an \
                     uncertainty run writes (files of earlier releases have none: start \
                     that run again)",
                ))
            }
        };
        if theirs.get(SAMPLES_FORMAT) != Some(&Value::from(SAMPLES_VERSION)) {
            return Err(ResumeError::at(
                1,
                format!(
                    "written in samples format {}, this tool writes {SAMPLES_VERSION}",
                    theirs.get(SAMPLES_FORMAT).unwrap_or(&Value::Null)
                ),
            ));
        }
        if let Some(m) = header_mismatch(&theirs, &self.header_value()) {
            return Err(ResumeError {
                line: 1,
                message: "a file of another run is never mixed into this one: give this \
                          run another file, or the inputs it was written with"
                    .into(),
                mismatch: Some(m),
            });
        }
        let plan = &self.plan;
        let mut seen = std::collections::HashSet::new();
        let mut samples = Vec::new();
        for (n, line) in lines {
            let fail = |m: String| ResumeError::at(n + 1, m);
            if line.trim().is_empty() {
                continue;
            }
            let s: Sample = serde_json::from_str(line).map_err(|e| fail(e.to_string()))?;
            if s.row >= plan.rows() {
                return Err(fail(format!(
                    "row {}, but this run has {} rows",
                    s.row,
                    plan.rows()
                )));
            }
            let want = plan.values(s.row);
            let same = plan.factors().len() == s.inputs.len()
                && plan.factors().iter().zip(&want).all(|(f, v)| {
                    s.inputs
                        .get(&f.name.name())
                        .is_some_and(|x| x.to_bits() == v.to_bits())
                });
            if !same {
                return Err(fail(format!(
                    "row {} has other inputs than this run plans at it",
                    s.row
                )));
            }
            if !seen.insert(s.row) {
                return Err(fail(format!("row {} twice", s.row)));
            }
            samples.push(s);
        }
        Ok((samples, complete))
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
            units: {
                let all = match self.evaluate {
                    Evaluate::Thermal => units_of::<crate::report::ThermalOutcome>(),
                    Evaluate::Solve => units_of::<crate::report::SolveReport>(),
                };
                a.outputs
                    .keys()
                    .filter_map(|k| all.get(k).map(|u| (k.clone(), u.clone())))
                    .collect()
            },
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
    if solver
        .cancel_token()
        .is_some_and(roughcontact_core::budget::Cancel::is_cancelled)
    {
        return Err(SolveError::Cancelled);
    }
    Ok(run.report(&samples, percentiles)?)
}

/// The name of a samples file's format: the key of its header line.
pub const SAMPLES_FORMAT: &str = "roughcontact_samples";
/// The version of the samples format (1: a header line, then one row per line).
pub const SAMPLES_VERSION: u64 = 1;

/// The first difference between a file's header and this run's: the evaluated command,
/// the plan's settings, then every case key (a key in one and not the other differs),
/// then the distributions, correlations and model error.
fn header_mismatch(theirs: &serde_json::Value, ours: &serde_json::Value) -> Option<Mismatch> {
    use serde_json::Value;
    let shown = |name: Name, v: Option<&Value>| -> String {
        match v {
            None | Some(Value::Null) => "not given".into(),
            Some(Value::Number(n)) => {
                let x = n.as_f64().unwrap_or(f64::NAN);
                let n = if x == 0.0 || (1e-3..1e6).contains(&x.abs()) {
                    format!("{x}")
                } else {
                    format!("{x:e}")
                };
                let unit = name
                    .key()
                    .and_then(|k| match k.param.info().kind {
                        Kind::Quantity(q) => q.units().first().map(|u| u.0),
                        Kind::Curvature => Some("m"),
                        _ => None,
                    })
                    .filter(|u| !u.is_empty());
                match unit {
                    Some(u) => format!("{n} {u}"),
                    None => n.to_string(),
                }
            }
            Some(Value::String(s)) => s.clone(),
            Some(other) => other.to_string(),
        }
    };
    let setting = |field: &str, name: Name| -> Option<Mismatch> {
        let (a, b) = (theirs.get(field), ours.get(field));
        (a != b).then(|| Mismatch {
            name,
            file: shown(name, a),
            run: shown(name, b),
        })
    };
    let key = |p: Param| Name::Key(Key::effective(p));
    if let Some(m) = setting("evaluate", key(Param::Evaluate)) {
        return Some(m);
    }
    let empty = serde_json::Map::new();
    let (a, b) = (
        theirs
            .get("case")
            .and_then(Value::as_object)
            .unwrap_or(&empty),
        ours.get("case")
            .and_then(Value::as_object)
            .unwrap_or(&empty),
    );
    let names: std::collections::BTreeSet<&String> = a.keys().chain(b.keys()).collect();
    for k in names {
        if a.get(k) != b.get(k) {
            let name = Key::parse(k, FrontEnd::Toml).map_or(Name::Other("case"), Name::Key);
            return Some(Mismatch {
                name,
                file: shown(name, a.get(k)),
                run: shown(name, b.get(k)),
            });
        }
    }
    [
        ("seed", key(Param::Seed)),
        ("samples", key(Param::Samples)),
        ("sampling", key(Param::Sampling)),
        ("sensitivity", key(Param::Sensitivity)),
        ("rows", Name::Other("rows")),
        ("vary", Name::Other("vary")),
        ("input_correlation", Name::Other("input_correlation")),
        ("model_error", key(Param::ModelError)),
    ]
    .into_iter()
    .find_map(|(field, name)| setting(field, name))
}

/// The unit (`x-unit` of the schema) of every field of `T` that has one, by its dotted
/// path (`joint_resistance`, `mechanics.max_pressure`), through references, flattened
/// fields and the variants of enums (a path in several variants with one unit keeps it).
pub fn units_of<T: JsonSchema>() -> BTreeMap<String, String> {
    use serde_json::Value;
    let root = serde_json::to_value(schemars::schema_for!(T)).unwrap_or(Value::Null);
    let defs = root.get("$defs").cloned().unwrap_or(Value::Null);
    fn walk(
        node: &Value,
        prefix: &str,
        defs: &Value,
        depth: usize,
        out: &mut BTreeMap<String, String>,
    ) {
        if depth > 24 {
            return;
        }
        if let Some(r) = node.get("$ref").and_then(Value::as_str) {
            let name = r.rsplit('/').next().unwrap_or(r);
            if let Some(d) = defs.get(name) {
                walk(d, prefix, defs, depth + 1, out);
            }
        }
        for key in ["anyOf", "oneOf", "allOf"] {
            for v in node
                .get(key)
                .and_then(Value::as_array)
                .into_iter()
                .flatten()
            {
                walk(v, prefix, defs, depth + 1, out);
            }
        }
        if let Some(props) = node.get("properties").and_then(Value::as_object) {
            for (name, p) in props {
                let path = if prefix.is_empty() {
                    name.clone()
                } else {
                    format!("{prefix}.{name}")
                };
                if let Some(u) = p.get("x-unit").and_then(Value::as_str) {
                    if u != "-" {
                        out.entry(path.clone()).or_insert_with(|| u.to_string());
                    }
                }
                walk(p, &path, defs, depth + 1, out);
            }
        }
    }
    let mut out = BTreeMap::new();
    walk(&root, "", &defs, 0, &mut out);
    out
}
