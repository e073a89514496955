//! Studies: many cases run for one answer, each on the one-case reports of
//! [`crate::report`] (never the other way round).
//!
//! * [`uncertainty()`] -> [`UncertaintyReport`] (statistics and Sobol' indices of `thermal`
//!   or `solve` over distributions of the inputs; [`UncertaintyRun`] in chunks)
//! * [`deterministic()`] -> [`DeterministicReport`] (boundary elements on realised
//!   surfaces against the statistical model); [`deterministic_flat()`] ->
//!   [`DeterministicFlatReport`] (the flat contact against Persson and the flat-flat model)
//! * [`validation`]: the model against the shipped measurements (`validate thermal`,
//!   `conforming`, `gas`)
//! * [`calibrate`]: a case's inputs inferred from a user's measurements, with posteriors
//!   and predictive bands
//! * [`held_out`]: calibration judged on held-out measurements (`validate calibration`)
//!
//! The data files these read are parsed with the case resolution ([`crate::case::data`]).

pub mod calibrate;
mod deterministic;
mod deterministic_flat;
pub mod held_out;
mod uncertainty;
pub mod validation;

pub use deterministic::{
    deterministic, deterministic_observed, deterministic_with, DeterministicProfile,
    DeterministicReport, Estimate, FullModelValues, RealisedSurface, DEFAULT_SEEDS,
};
pub use deterministic_flat::{
    deterministic_flat, DeterministicFlatReport, FlatContactRow, FlatModelValues, PerssonValues,
};
pub use uncertainty::{
    can_vary, correlation_keys, model_error_stats, scalar_results, study_from_toml, uncertainty,
    units_of, vary_key, varying_keys, CorrelationRecord, InputRecord, ModelErrorStats,
    UncertaintyReport, UncertaintyRun, NOT_RESULTS, SAMPLES_FORMAT, SAMPLES_VERSION,
};

/// The `deterministic` command's answer: the rough sphere's, or the flat contact's.
#[derive(Debug, Clone, PartialEq, serde::Serialize, schemars::JsonSchema)]
#[serde(untagged)]
pub enum DeterministicOutcome {
    /// A sphere (a radius and the load).
    Sphere(Box<DeterministicReport>),
    /// A flat (`radius = "flat"` and nominal pressures).
    Flat(Box<DeterministicFlatReport>),
}

/// The `deterministic` command: the flat contact ([`deterministic_flat`]) when the case is
/// flat (`radius = "flat"`, or a pressure without a radius) or `pressures` are given, else
/// the sphere ([`deterministic_observed`]); `seed_done` is called as each seed ends.
pub fn deterministic_run(
    case: &crate::case::CaseSpec,
    map: Option<&roughcontact_model::surfaces::heightmap::HeightMap>,
    pressures: Option<&[f64]>,
    solver: &roughcontact_model::mechanics::solver::Solver,
    seed_done: &(dyn Fn() + Sync),
) -> Result<DeterministicOutcome, roughcontact_core::error::SolveError> {
    let flat = pressures.is_some()
        || case
            .geometry()
            .is_ok_and(|g| g == crate::case::Geometry::Flat);
    Ok(if flat {
        DeterministicOutcome::Flat(Box::new(deterministic_flat(
            case, map, pressures, solver, seed_done,
        )?))
    } else {
        DeterministicOutcome::Sphere(Box::new(deterministic_observed(
            case, map, solver, seed_done,
        )?))
    })
}
