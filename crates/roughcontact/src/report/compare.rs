//! Plastic vs elastic asperities vs Hertz ([`compare`]), and the batch of many full-model
//! solves with their numeric columns ([`solve_batch`], [`numeric_columns`]).

use super::mechanics::*;
use super::types::*;
use crate::case::CaseSpec;
use crate::finite;
use roughcontact_core::choices::Model;
use roughcontact_core::error::SolveError;
use roughcontact_core::params::Param;
use roughcontact_model::mechanics::micro::AsperityModel;
use roughcontact_model::mechanics::solver::Solver;

/// Plastic asperities, elastic asperities and Hertz for one case (the case needs the
/// microhardness and the summit parameters; each law sees only its own).
///
/// Every number of the result is finite (checked before it is returned).
pub fn compare(case: &CaseSpec, solver: &Solver) -> Result<CompareReport, SolveError> {
    let report = compare_unchecked(case, solver)?;
    finite::check(&report)?;
    Ok(report)
}

pub(super) fn compare_unchecked(
    case: &CaseSpec,
    solver: &Solver,
) -> Result<CompareReport, SolveError> {
    let mut plastic = case.clone();
    plastic.remove(Param::SummitRadius);
    plastic.remove(Param::SummitDensity);
    plastic.remove(Param::YieldStrength);
    plastic.set_choice(Param::AsperityModel, AsperityModel::Plastic)?;
    let mut elastic = case.clone();
    for p in [
        Param::Hardness,
        Param::VickersC1,
        Param::VickersC2,
        Param::YieldStrength,
    ] {
        elastic.remove(p);
    }
    elastic.set_choice(Param::AsperityModel, AsperityModel::Elastic)?;
    let mut elastoplastic = case.clone();
    elastoplastic.set_choice(Param::AsperityModel, AsperityModel::Elastoplastic)?;
    if case.microhardness()?.is_none() {
        return Err(SolveError::Param(roughcontact_core::ParamError::missing(
            Param::Hardness,
            "compare needs the microhardness for the plastic model",
        )));
    }
    let p = solve_full(&plastic, solver)?;
    let e = solve_full(&elastic, solver)?;
    let ep = solve_full(&elastoplastic, solver)?;
    Ok(CompareReport {
        command: "compare",
        hertz: p.contact.hertz,
        alpha: p.contact.alpha,
        tau: p.contact.tau,
        greenwood_tripp: e.greenwood_tripp,
        relative_difference: Differences::of(&e.contact, &p.contact),
        plastic: p,
        elastic: e,
        elastoplastic: ep,
    })
}

/// The numeric fields of rows of `T` as columns, in the type's field order (from its
/// schema): `NaN` where a row is missing or a field is null. Whole numbers become `f64`.
pub fn numeric_columns<T: serde::Serialize + schemars::JsonSchema>(
    rows: &[Option<T>],
) -> Vec<(String, Vec<f64>)> {
    let schema = schemars::schema_for!(T);
    let numeric: Vec<String> = schema
        .get("properties")
        .and_then(|p| p.as_object())
        .map(|p| {
            p.iter()
                .filter(|(_, v)| {
                    let t = v.get("type");
                    let is = |name: &str| {
                        t.and_then(|t| t.as_str()) == Some(name)
                            || t.and_then(|t| t.as_array())
                                .is_some_and(|a| a.iter().any(|x| x.as_str() == Some(name)))
                    };
                    is("number") || is("integer")
                })
                .map(|(k, _)| k.clone())
                .collect()
        })
        .unwrap_or_default();
    let values: Vec<Option<serde_json::Value>> = rows
        .iter()
        .map(|r| r.as_ref().and_then(|r| serde_json::to_value(r).ok()))
        .collect();
    numeric
        .into_iter()
        .map(|name| {
            let col = values
                .iter()
                .map(|v| {
                    v.as_ref()
                        .and_then(|v| v.get(&name))
                        .and_then(|x| x.as_f64())
                        .unwrap_or(f64::NAN)
                })
                .collect();
            (name, col)
        })
        .collect()
}

/// One case of a batch of full-model solves ([`solve_batch`]): the scalar results (the
/// macrocontact's fields as in `solve`, flattened; its `hertz` object is not a column).
#[derive(Debug, Clone, PartialEq, serde::Serialize, schemars::JsonSchema)]
pub struct BatchRecord {
    /// P0, a_L, their ratios, alpha, tau, gamma.
    #[serde(flatten)]
    pub contact: Macrocontact,
    /// Approach u0, m.
    #[schemars(extend("x-unit" = "m"))]
    pub approach: f64,
    /// Load recovered, N.
    #[schemars(extend("x-unit" = "N"))]
    pub load: f64,
    /// Real contact area, m^2.
    #[schemars(extend("x-unit" = "m^2"))]
    pub real_contact_area: f64,
    /// Rings of the final grid.
    pub grid_points: usize,
    /// Estimated relative error of P0 and a_L (null for a fixed grid).
    pub error_estimate: Option<f64>,
}

impl BatchRecord {
    /// The record of a solution.
    pub fn of(s: &roughcontact_model::mechanics::solver::Solution) -> Self {
        Self {
            contact: Macrocontact::of(s),
            approach: s.approach,
            load: s.load,
            real_contact_area: s.real_contact_area,
            grid_points: s.convergence.grid_points,
            error_estimate: s.convergence.error_estimate,
        }
    }
}

/// The full model for many variations of one case: `base` with, for case `i`, each
/// `(key, values)` of `arrays` set to `values[i]` (SI; all arrays of one length). Input
/// errors are refused before anything is solved, with the element they are in (`None`:
/// the base case or the arrays' lengths); the solves run on all cores
/// ([`Solver::solve_many`], neighbours warm-starting each other), and each case's solve
/// error is its own entry.
#[allow(clippy::type_complexity)]
pub fn solve_batch(
    base: &CaseSpec,
    arrays: &[(roughcontact_core::params::Key, Vec<f64>)],
    solver: &Solver,
) -> Result<Vec<Result<BatchRecord, SolveError>>, (Option<usize>, roughcontact_core::ParamError)> {
    let n = arrays.first().map_or(1, |(_, v)| v.len());
    // held to the sweep-size limit, as a range of values is, before any case is built
    if n as u64 > roughcontact_core::limits::max_sweep_cases() {
        let key = arrays[0].0;
        return Err((
            None,
            roughcontact_core::ParamError::conflict(
                roughcontact_core::message::Message::default()
                    .n(key)
                    .t(format!(
                        " has {n} values: a batch has at most {}",
                        roughcontact_core::limits::sweep_limit_text()
                    )),
            ),
        ));
    }
    if let Some((key, v)) = arrays.iter().find(|(_, v)| v.len() != n) {
        return Err((
            None,
            roughcontact_core::ParamError::conflict(
                roughcontact_core::message::Message::text(
                    "every array of a batch has the same length: ",
                )
                .n(*key)
                .t(format!(" has {}, the first {n}", v.len())),
            ),
        ));
    }
    if base.choice_given(Param::Model) && base.choice::<Model>(Param::Model) != Model::Full {
        return Err((
            None,
            roughcontact_core::ParamError::invalid(
                Param::Model,
                f64::NAN,
                "a batch is solved by the full model only: leave model out (or give \"full\"); \
                 the approximate model is a closed form, cheap case by case",
            ),
        ));
    }
    let solver = base
        .solver_config()
        .map(|c| solver.with_config(c))
        .map_err(|e| (None, e))?;
    let mut problems = Vec::with_capacity(n);
    for i in 0..n {
        let mut case = base.clone();
        for (key, values) in arrays {
            case.set(*key, values[i]).map_err(|e| (Some(i), e))?;
        }
        problems.push(case.problem().map_err(|e| (Some(i), e))?);
    }
    Ok(solver
        .solve_many(&problems)
        .into_iter()
        .map(|r| {
            let record = BatchRecord::of(&r?);
            finite::check(&record)?;
            Ok(record)
        })
        .collect())
}
