//! Studies: many cases run for one answer, each on the one-case reports of
//! [`crate::report`] (never the other way round).
//!
//! * [`uncertainty()`] -> [`UncertaintyReport`] (statistics and Sobol' indices of `thermal`
//!   or `solve` over distributions of the inputs; [`UncertaintyRun`] in chunks)
//! * [`deterministic()`] -> [`DeterministicReport`] (boundary elements on realised
//!   surfaces against the statistical model)
//! * [`validation`]: the model against the shipped measurements (`validate thermal`,
//!   `conforming`, `gas`)
//! * [`calibrate`]: a case's inputs inferred from a user's measurements, with posteriors
//!   and predictive bands
//! * [`held_out`]: calibration judged on held-out measurements (`validate calibration`)
//!
//! The data files these read are parsed with the case resolution ([`crate::case::data`]).

pub mod calibrate;
mod deterministic;
pub mod held_out;
mod uncertainty;
pub mod validation;

pub use deterministic::{
    deterministic, deterministic_observed, deterministic_with, DeterministicProfile,
    DeterministicReport, Estimate, FullModelValues, RealisedSurface, DEFAULT_SEEDS,
};
pub use uncertainty::{
    can_vary, correlation_keys, model_error_stats, scalar_results, study_from_toml, uncertainty,
    units_of, vary_key, varying_keys, CorrelationRecord, InputRecord, ModelErrorStats,
    UncertaintyReport, UncertaintyRun, NOT_RESULTS, SAMPLES_FORMAT, SAMPLES_VERSION,
};
