//! Parametric studies: many cases of the full model, in parallel, with the paper's (and the
//! improved) correlations beside each result.
//!
//! A case is given by the dimensionless groups of the constant-hardness problem (alpha,
//! tau, E'/H_mic; [`DimensionlessCase`]) or by any [`Problem`]. [`run`] solves them on all
//! cores (rayon) and hands each result to a callback as soon as it is ready, so a caller can
//! write rows while the sweep runs and resume it later. No I/O here.

use crate::mechanics::correlations::RadiusRatio as _;
use rayon::prelude::*;
use schemars::JsonSchema;
use serde::Serialize;

use crate::mechanics::correlations::{self, improved, RadiusCorrelation};
use crate::mechanics::hardness::Microhardness;
use crate::mechanics::nondim;
use crate::mechanics::solver::{Problem, Solution, Solver};
use crate::surfaces::surface::EquivalentContact;
use roughcontact_core::error::{ParamError, SolveError};

/// Roughness (m), modulus (Pa) and slope used to realise a dimensionless case. With constant
/// hardness the results in P0' and a_L' depend only on alpha and H_mic/P0_Hz (see
/// [`crate::mechanics::nondim`]); these values only fix the units.
pub const REFERENCE_ROUGHNESS: f64 = 1e-6;
/// See [`REFERENCE_ROUGHNESS`].
pub const REFERENCE_MODULUS: f64 = 100e9;
/// See [`REFERENCE_ROUGHNESS`].
pub const REFERENCE_SLOPE: f64 = 0.1;

/// A constant-hardness case by its dimensionless groups.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, JsonSchema)]
pub struct DimensionlessCase {
    /// Roughness parameter alpha, Eq. (22), > 0.
    pub alpha: f64,
    /// Geometric parameter tau, Eq. (23), > 0.
    pub tau: f64,
    /// Microhardness parameter E'/H_mic, > 0.
    pub modulus_to_hardness: f64,
}

impl DimensionlessCase {
    /// The case, checked.
    pub fn new(alpha: f64, tau: f64, modulus_to_hardness: f64) -> Result<Self, ParamError> {
        Ok(Self {
            alpha: roughcontact_core::check::positive("alpha", alpha)?,
            tau: roughcontact_core::check::positive("tau", tau)?,
            modulus_to_hardness: roughcontact_core::check::positive(
                "modulus_to_hardness",
                modulus_to_hardness,
            )?,
        })
    }

    /// H_mic / P0_Hz = (pi/2) tau H_mic / E'.
    pub fn hardness_to_hertz_pressure(&self) -> f64 {
        nondim::hardness_to_hertz_pressure(self.tau, self.modulus_to_hardness)
    }

    /// A dimensional problem with these groups ([`REFERENCE_ROUGHNESS`] etc.).
    pub fn problem(&self) -> Result<Problem, ParamError> {
        let (load, rho) =
            nondim::dimensional_case(self.alpha, self.tau, REFERENCE_ROUGHNESS, REFERENCE_MODULUS);
        let contact = EquivalentContact::new(
            REFERENCE_MODULUS,
            rho,
            REFERENCE_ROUGHNESS,
            Some(REFERENCE_SLOPE),
        )?;
        Problem::plastic(
            contact,
            load,
            Microhardness::constant(REFERENCE_MODULUS / self.modulus_to_hardness)?,
        )
    }
}

/// The grid of all combinations (alpha fastest, then tau, then E'/H).
pub fn grid(
    alphas: &[f64],
    taus: &[f64],
    moduli_to_hardness: &[f64],
) -> Result<Vec<DimensionlessCase>, ParamError> {
    let mut out = Vec::with_capacity(alphas.len() * taus.len() * moduli_to_hardness.len());
    for &eh in moduli_to_hardness {
        for &tau in taus {
            for &alpha in alphas {
                out.push(DimensionlessCase::new(alpha, tau, eh)?);
            }
        }
    }
    Ok(out)
}

/// One solved case with the correlations beside it. Errors are `value / full - 1`.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct Record {
    /// Roughness parameter alpha.
    pub alpha: f64,
    /// Geometric parameter tau.
    pub tau: f64,
    /// E'/H_mic (constant, or the Vickers law's value at lambda = 0).
    pub modulus_to_hardness: f64,
    /// H_mic / P0_Hz.
    pub hardness_to_hertz_pressure: f64,
    /// Load, N.
    #[schemars(extend("x-unit" = "N"))]
    pub load: f64,
    /// P0 / P0_Hz of the full model.
    pub max_pressure_ratio: f64,
    /// a_L / a_Hz of the full model.
    pub macrocontact_radius_ratio: f64,
    /// Effective profile exponent of the full model, Eq. (19): 1.5 P0' a_L'^2 - 1.
    pub gamma: f64,
    /// Newton iterations (none for an unsolved case).
    pub iterations: Option<usize>,
    /// Eq. (24).
    pub eq24_max_pressure_ratio: f64,
    /// Relative error of Eq. (24).
    pub eq24_error: f64,
    /// Eq. (26).
    pub eq26_macrocontact_radius_ratio: f64,
    /// Relative error of Eq. (26).
    pub eq26_error: f64,
    /// Eq. (25) with Eq. (24).
    pub eq25_macrocontact_radius_ratio: f64,
    /// Relative error of Eq. (25).
    pub eq25_error: f64,
    /// Improved correlation for P0' ([`improved`]).
    pub improved_max_pressure_ratio: f64,
    /// Its relative error.
    pub improved_max_pressure_error: f64,
    /// Improved correlation for a_L'.
    pub improved_macrocontact_radius_ratio: f64,
    /// Its relative error.
    pub improved_macrocontact_radius_error: f64,
}

impl Record {
    /// The record of a case the full model did not solve: its inputs (the groups and the
    /// load), NaN for every result.
    pub fn unsolved(problem: &Problem) -> Self {
        let c = problem.contact();
        let hardness = problem
            .law()
            .and_then(|l| l.representative_hardness())
            .unwrap_or(f64::INFINITY);
        let eh = c.modulus() / hardness;
        let nan = f64::NAN;
        Self {
            alpha: problem.alpha(),
            tau: problem.tau(),
            modulus_to_hardness: eh,
            hardness_to_hertz_pressure: nondim::hardness_to_hertz_pressure(problem.tau(), eh),
            load: problem.load(),
            max_pressure_ratio: nan,
            macrocontact_radius_ratio: nan,
            gamma: nan,
            iterations: None,
            eq24_max_pressure_ratio: nan,
            eq24_error: nan,
            eq26_macrocontact_radius_ratio: nan,
            eq26_error: nan,
            eq25_macrocontact_radius_ratio: nan,
            eq25_error: nan,
            improved_max_pressure_ratio: nan,
            improved_max_pressure_error: nan,
            improved_macrocontact_radius_ratio: nan,
            improved_macrocontact_radius_error: nan,
        }
    }

    /// The record of `solution` (of `problem`).
    pub fn new(problem: &Problem, solution: &Solution) -> Self {
        let c = problem.contact();
        // Elastic asperities have no hardness: the correlations' E'/H is then undefined.
        let hardness = problem
            .law()
            .and_then(|l| l.representative_hardness())
            .unwrap_or(f64::INFINITY);
        let eh = c.modulus() / hardness;
        let (alpha, tau) = (solution.alpha, solution.tau);
        let eta = nondim::hardness_to_hertz_pressure(tau, eh);
        let (p, a) = (
            solution.max_pressure_ratio,
            solution.macrocontact_radius_ratio,
        );
        let eq24 = correlations::max_pressure_ratio(alpha, tau);
        let eq26 = RadiusCorrelation::Eq26.radius_ratio(alpha, tau);
        let eq25 = RadiusCorrelation::Eq25.radius_ratio(alpha, tau);
        let ip = improved::max_pressure_ratio(alpha, eta);
        let ia = improved::macrocontact_radius_ratio(alpha, eta);
        Self {
            alpha,
            tau,
            modulus_to_hardness: eh,
            hardness_to_hertz_pressure: eta,
            load: problem.load(),
            max_pressure_ratio: p,
            macrocontact_radius_ratio: a,
            gamma: correlations::profile_exponent(p, a),
            iterations: Some(solution.convergence.iterations),
            eq24_max_pressure_ratio: eq24,
            eq24_error: eq24 / p - 1.0,
            eq26_macrocontact_radius_ratio: eq26,
            eq26_error: eq26 / a - 1.0,
            eq25_macrocontact_radius_ratio: eq25,
            eq25_error: eq25 / a - 1.0,
            improved_max_pressure_ratio: ip,
            improved_max_pressure_error: ip / p - 1.0,
            improved_macrocontact_radius_ratio: ia,
            improved_macrocontact_radius_error: ia / a - 1.0,
        }
    }
}

/// One row of a sweep's output: the case index, its record (the inputs always; the
/// results if it was solved, null otherwise), whether it was solved and why not.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct SweepRow {
    /// Index of the case in the planned sweep.
    pub case: usize,
    /// The inputs and results.
    #[serde(flatten)]
    pub record: Record,
    /// Whether the case was solved.
    pub solved: bool,
    /// Why not.
    pub error: Option<String>,
}

impl SweepRow {
    /// The row of case `case` (`problem`) and its result.
    pub fn new(case: usize, problem: &Problem, result: Result<Record, SolveError>) -> Self {
        match result {
            Ok(record) => Self {
                case,
                record,
                solved: true,
                error: None,
            },
            Err(e) => Self {
                case,
                record: Record::unsolved(problem),
                solved: false,
                error: Some(e.to_string()),
            },
        }
    }
}

/// Solves `problems[i]` for every `i` with `!skip(i)`, in parallel, calling
/// `done(i, result)` from the worker thread as each finishes (in completion order).
pub fn run<F>(solver: &Solver, problems: &[Problem], skip: impl Fn(usize) -> bool + Sync, done: F)
where
    F: Fn(usize, Result<Record, SolveError>) + Sync,
{
    // cold solves: a resumed sweep's rows equal an uninterrupted one's byte for byte,
    // which warm starts (whose path, and so last bits, depend on which neighbour was
    // solved in this run) would break
    problems
        .par_iter()
        .enumerate()
        .filter(|(i, _)| !skip(*i))
        .for_each(|(i, p)| done(i, solver.solve(p).map(|s| Record::new(p, &s))));
}

/// Solves all `problems` in parallel and returns the results in input order; cold, as
/// [`run`], so that each record equals the case solved alone (a sweep is data: the same
/// case gives the same bits whatever else is in it; batches warm-start,
/// [`Solver::solve_many`]).
pub fn run_collect(solver: &Solver, problems: &[Problem]) -> Vec<Result<Record, SolveError>> {
    problems
        .par_iter()
        .map(|p| solver.solve(p).map(|s| Record::new(p, &s)))
        .collect()
}

impl SweepRow {
    /// The row of case `case` (`problem`) before it is solved: its inputs only.
    pub fn unsolved(case: usize, problem: &Problem) -> Self {
        Self {
            case,
            record: Record::unsolved(problem),
            solved: false,
            error: None,
        }
    }

    /// The row with the planned dimensionless groups written exactly (the realised ones
    /// differ in the last digits).
    pub fn planned(mut self, planned: Option<&DimensionlessCase>) -> Self {
        if let Some(c) = planned {
            self.record.alpha = c.alpha;
            self.record.tau = c.tau;
            self.record.modulus_to_hardness = c.modulus_to_hardness;
            self.record.hardness_to_hertz_pressure = c.hardness_to_hertz_pressure();
        }
        self
    }
}

/// How the rows of a sweep's output are written.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RowFormat {
    /// CSV with a header line (column names may carry a unit: `load [N]`).
    Csv,
    /// One JSON object per line.
    Jsonl,
}

/// What an interrupted output holds: the cases with a complete row, and the length in
/// bytes of the complete part (a trailing row without its newline was cut by a kill).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Resumable {
    /// Cases already written.
    pub done: std::collections::HashSet<usize>,
    /// Bytes of the text up to and including the last newline.
    pub complete: usize,
}

pub use roughcontact_core::resume::ResumeError;

/// Checks the text of an interrupted sweep output against the sweep planned now, without
/// changing anything: every complete row must be a row of this tool (`csv_header` is the
/// header line a CSV output starts with) for a planned case, repeat all of that case's
/// inputs (the fields that an unsolved row of the case, `unsolved(case)`, carries as
/// numbers), say whether it was solved and, if so, carry every result as a finite number;
/// no case twice. The field names come from [`SweepRow`] itself, so the check follows any
/// change of the row.
pub fn scan_output(
    text: &str,
    format: RowFormat,
    csv_header: &str,
    cases: usize,
    unsolved: impl Fn(usize) -> SweepRow,
) -> Result<Resumable, ResumeError> {
    use serde_json::Value;
    // a trailing fragment must be a row cut off by a kill: a CSV row begins with its case
    // number, a JSON line with its `schema_version` (then `case`, the row's first field),
    // and a file cut in its first line with the header
    let complete = roughcontact_core::resume::complete_lines(text, |f| match format {
        RowFormat::Csv if !text.contains('\n') => {
            roughcontact_core::resume::begins_as(f, csv_header)
        }
        RowFormat::Csv => {
            let first = f.split(',').next().unwrap_or("");
            !first.is_empty() && first.bytes().all(|b| b.is_ascii_digit())
        }
        RowFormat::Jsonl => roughcontact_core::resume::begins_as(
            f,
            &format!("{{\"{}\":", roughcontact_core::SCHEMA_VERSION_KEY),
        ),
    })?;
    let columns: Vec<&str> = csv_header
        .split(',')
        .map(|h| h.split(" [").next().unwrap_or(h))
        .collect();
    let mut done = std::collections::HashSet::new();
    for (n, line) in text[..complete].lines().enumerate() {
        let fail = |message: String| ResumeError::at(n + 1, message);
        if line.is_empty() {
            continue;
        }
        if format == RowFormat::Csv && n == 0 {
            if line != csv_header {
                return Err(fail("its header is not this tool's sweep header".into()));
            }
            continue;
        }
        let fields = match format {
            RowFormat::Csv => csv_fields(line, &columns),
            RowFormat::Jsonl => match serde_json::from_str::<Value>(line) {
                Ok(Value::Object(m))
                    if m.get(roughcontact_core::SCHEMA_VERSION_KEY)
                        != Some(&Value::from(roughcontact_core::SCHEMA_VERSION)) =>
                {
                    Err(format!(
                        "written with schema_version {}, this tool writes {}: start the \
                         sweep again with another output",
                        m.get(roughcontact_core::SCHEMA_VERSION_KEY)
                            .unwrap_or(&Value::Null),
                        roughcontact_core::SCHEMA_VERSION
                    ))
                }
                Ok(Value::Object(m)) => Ok(m),
                Ok(_) => Err("not a JSON object".into()),
                Err(e) => Err(e.to_string()),
            },
        }
        .map_err(&fail)?;
        let case = fields
            .get("case")
            .and_then(Value::as_u64)
            .ok_or_else(|| fail("no case number: was it written for another sweep?".into()))?;
        let case = usize::try_from(case).unwrap_or(usize::MAX);
        if case >= cases {
            return Err(fail(format!(
                "case {case}, but this sweep has {cases} cases: was it written for another sweep?"
            )));
        }
        // the record's fields: the inputs are numbers before the case is solved, the
        // results are null
        let expected = match serde_json::to_value(unsolved(case).record) {
            Ok(Value::Object(m)) => m,
            _ => return Err(fail("internal: a record that is not an object".into())),
        };
        let solved = match fields.get("solved") {
            Some(Value::Bool(b)) => *b,
            Some(Value::String(s)) if s == "true" || s == "false" => s == "true",
            other => {
                let shown = other.map_or("missing".to_string(), Value::to_string);
                return Err(fail(format!(
                    "case {case}: solved is {shown}, not true or false"
                )));
            }
        };
        for (name, want) in &expected {
            let got = fields.get(name).and_then(Value::as_f64);
            let wrong = match want.as_f64() {
                Some(w) => (!got.is_some_and(|g| (g - w).abs() <= 1e-12 * w.abs())).then(|| {
                    let shown = got.map_or("not a number".to_string(), |g| g.to_string());
                    format!(
                        "case {case} has {name} = {shown}, this sweep plans {w}: was it \
                         written for another sweep?"
                    )
                }),
                None => (solved && !got.is_some_and(f64::is_finite))
                    .then(|| format!("case {case} is marked solved but {name} is not a number")),
            };
            if let Some(message) = wrong {
                return Err(fail(message));
            }
        }
        if !done.insert(case) {
            return Err(fail(format!("case {case} twice")));
        }
    }
    Ok(Resumable { done, complete })
}

/// The fields of one CSV row by column name; integers stay integers.
fn csv_fields(
    line: &str,
    columns: &[&str],
) -> Result<serde_json::Map<String, serde_json::Value>, String> {
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .from_reader(line.as_bytes());
    let record = reader
        .records()
        .next()
        .ok_or("an empty row")?
        .map_err(|e| e.to_string())?;
    if record.len() != columns.len() {
        return Err(format!(
            "{} fields where the header has {}",
            record.len(),
            columns.len()
        ));
    }
    Ok(columns
        .iter()
        .zip(record.iter())
        .map(|(name, v)| {
            let value = if v.is_empty() {
                serde_json::Value::Null
            } else if let Ok(u) = v.parse::<u64>() {
                serde_json::json!(u)
            } else if let Ok(f) = v.parse::<f64>() {
                serde_json::json!(f)
            } else {
                serde_json::Value::String(v.to_string())
            };
            (name.to_string(), value)
        })
        .collect())
}
