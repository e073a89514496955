//! The entry points: [`validate_calibration`] on a measured file, and the discrepancy a
//! `calibrate --model-error learned` carries ([`model_error_of`]).

use crate::case::data::{CalibrationData, HeldOutRows, Measured};
use crate::case::CaseSpec;
use crate::study::calibrate::{ErrorModel, LearnedError};
use roughcontact_core::choices::CalibrationError;
use roughcontact_core::error::{ParamError, SolveError};
use roughcontact_core::params::{Key, Name, Param};
use roughcontact_model::mechanics::solver::Solver;
use roughcontact_model::studies::discrepancy::series_bootstrap;

use super::results::*;
use super::study::*;

/// Runs the held-out validation on `rows` (module docs); `data` names the file in the
/// report; `progress` is called once per series calibration.
pub fn validate_calibration(
    rows: HeldOutRows<'_>,
    data: &str,
    options: &HeldOutOptions,
    solver: &Solver,
    progress: &(dyn Fn() + Sync),
) -> Result<CalibrationValidation, SolveError> {
    let study = Study::run(rows, options, solver, progress)?;
    let mut out = Vec::with_capacity(study.fitted.len());
    for (k, f) in study.fitted.iter().enumerate() {
        let (cal, unc) = study.learn(Some(k))?;
        let s = &study.all[f.index];
        let held_out: Vec<HeldOutPoint> = f
            .held
            .iter()
            .map(|&(r, u, sensitivity, uncalibrated, calibrated)| {
                let p = &s.points[r];
                HeldOutPoint {
                    case_id: p.case_id.clone(),
                    condition: p.condition,
                    u,
                    measured: p.measured,
                    sensitivity,
                    uncalibrated,
                    uncalibrated_band: Quantiles::of(unc.band(uncalibrated, u, 1.0)),
                    calibrated_map: calibrated,
                    calibrated_band: Quantiles::of(cal.band(calibrated, u, 1.0)),
                    calibration_helps: cal.spread(u) <= unc.spread(u),
                }
            })
            .collect();
        out.push(HeldOutSeries {
            series: s.name.clone(),
            programme: s.programme.clone(),
            material: s.material.clone(),
            points: s.points.len(),
            calibrated_on: f.calibrated_on.clone(),
            error: f.error,
            given_c1: f.given_c1,
            pooled_prior: f.pooled_prior,
            map_c1: f.map_c1,
            c1_std: f.c1_std,
            stats: HeldOutStats::of(held_out.iter()),
            held_out,
        });
    }
    let overall = HeldOutStats::of(out.iter().flat_map(|s| s.held_out.iter()));
    let stat = |pick: &[usize]| {
        let o = HeldOutStats::of(pick.iter().flat_map(|&i| out[i].held_out.iter()));
        vec![
            o.calibrated_band.inside_50,
            o.calibrated_band.inside_90,
            o.calibrated.rms_relative_error - o.uncalibrated.rms_relative_error,
            o.calibrated_band.interval_score_90 - o.uncalibrated_band.interval_score_90,
        ]
    };
    let b = series_bootstrap(out.len(), options.bootstrap, options.seed, &stat);
    let none = [f64::NAN; 2];
    let bootstrap = Bootstrap {
        draws: options.bootstrap,
        seed: options.seed,
        inside_50: b.first().copied().unwrap_or(none),
        inside_90: b.get(1).copied().unwrap_or(none),
        rms_difference: b.get(2).copied().unwrap_or(none),
        interval_score_90_difference: b.get(3).copied().unwrap_or(none),
    };
    let meets = |i: [f64; 2], (lo, hi): (f64, f64)| i[0] <= hi && i[1] >= lo;
    let rms_no_worse =
        overall.calibrated.rms_relative_error <= overall.uncalibrated.rms_relative_error;
    let interval_score_no_worse =
        overall.calibrated_band.interval_score_90 <= overall.uncalibrated_band.interval_score_90;
    let coverage_90_consistent = meets(bootstrap.inside_90, ACCEPTED_90);
    let coverage_50_consistent = meets(bootstrap.inside_50, ACCEPTED_50);
    let verdict = Verdict {
        rms_no_worse,
        interval_score_no_worse,
        coverage_90_consistent,
        coverage_50_consistent,
        earns_its_place: rms_no_worse
            && interval_score_no_worse
            && coverage_90_consistent
            && coverage_50_consistent,
    };
    let report = CalibrationValidation {
        command: "validate calibration",
        data: data.to_string(),
        measured: study.measured,
        condition: study.condition.info().name,
        fitted: FITTED.info().name,
        calibrate_on: options.calibrate_on,
        calibration_points: options.points,
        pooling: options.pooling,
        sensitivity_by_third: study.sensitivity_by_third,
        overall,
        bootstrap,
        verdict,
        learned: study.learned(data, options)?,
        series: out,
    };
    // every number of the result checked, as every report's
    crate::finite::check(&report)?;
    Ok(report)
}

/// The shipped file a calibration of `case` measuring `measured` against `condition`
/// learns its model error from: the flat-flat file for a flat joint, the sphere-flat file
/// otherwise; a quantity or condition the files do not vary is refused.
pub(super) fn shipped_file(
    case: &CaseSpec,
    measured: Measured,
    condition: Param,
) -> Result<bool, ParamError> {
    let flat = case.get(Param::Radius).is_some_and(|r| r == f64::INFINITY);
    let refuse = |why: String| {
        ParamError::invalid(
            Name::Key(Key::effective(Param::ModelError)),
            f64::NAN,
            format!("{}: {why}", CalibrationError::Learned),
        )
    };
    if !measured.is_thermal() {
        return Err(refuse(format!(
            "the shipped measurements are joint resistances and conductances, not {}",
            measured.name()
        )));
    }
    if !matches!(condition, Param::Load | Param::Pressure) {
        return Err(refuse(format!(
            "the shipped measurements vary the load (or pressure), not {}: the learned \
             error is a function of the load relative to the calibration's",
            condition.info().name
        )));
    }
    if case.get(Param::GasPressure).is_some_and(|p| p > 0.0) {
        return Err(refuse(
            "the shipped measurements are in a vacuum: their learned error says nothing of a \
             gas-filled gap"
                .to_string(),
        ));
    }
    Ok(flat)
}

/// The model error of a calibration of `case` on `data` for the choice `choice`: the
/// learned one from the shipped file of the case's kind (flat-flat or sphere-flat; learned
/// once per process, a few seconds), with `validate calibration`'s default procedure.
pub fn model_error_of(
    choice: CalibrationError,
    case: &CaseSpec,
    data: &CalibrationData,
) -> Result<ErrorModel, SolveError> {
    use std::sync::OnceLock;
    static FLAT: OnceLock<Result<LearnedError, SolveError>> = OnceLock::new();
    static SPHERE: OnceLock<Result<LearnedError, SolveError>> = OnceLock::new();
    match choice {
        CalibrationError::None => Ok(ErrorModel::None),
        CalibrationError::Validation => Ok(ErrorModel::Validation),
        CalibrationError::Learned => {
            let flat = shipped_file(case, data.measured, data.condition)?;
            let learn = |flat: bool| -> Result<LearnedError, SolveError> {
                let solver = Solver::default();
                let options = HeldOutOptions::default();
                let internal = |e: crate::case::data::DataError| SolveError::NonFinite {
                    quantity: if flat {
                        "shipped_flat_flat_data"
                    } else {
                        "shipped_sphere_flat_data"
                    },
                    value: e.line as f64,
                };
                if flat {
                    let rows =
                        crate::case::data::read_conforming_data(crate::case::data::CONFORMING_DATA)
                            .map_err(internal)?;
                    Study::run(HeldOutRows::FlatFlat(&rows), &options, &solver, &|| {})?
                        .learned("data/conforming-vacuum-hegazy1985.csv", &options)
                } else {
                    let rows =
                        crate::case::data::read_thermal_data(crate::case::data::THERMAL_DATA)
                            .map_err(internal)?;
                    Study::run(HeldOutRows::SphereFlat(&rows), &options, &solver, &|| {})?
                        .learned("data/nonconforming-vacuum-bahrami2004.csv", &options)
                }
            };
            let cell = if flat { &FLAT } else { &SPHERE };
            cell.get_or_init(|| learn(flat))
                .clone()
                .map(|l| ErrorModel::Learned(Box::new(l)))
        }
    }
}
