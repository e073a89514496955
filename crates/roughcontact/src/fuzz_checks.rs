//! The checks the fuzz targets (`fuzz/`) run on one input, here so that the targets and
//! the regression test (`tests/fuzz_regressions.rs`, which re-runs every saved crash
//! input in CI) run the same code. Each panics on a violated property (that is what a fuzzer
//! reports) and returns quietly otherwise.

use crate::case::CaseSpec;
use crate::report::{self, first_non_finite, Model};
use roughcontact_core::units::{parse, Quantity};
use roughcontact_core::Param;
use roughcontact_model::mechanics::solver::Solver;
use roughcontact_model::studies::fit;
use roughcontact_model::studies::sweep::{self, DimensionlessCase, RowFormat, SweepRow};

/// The unit parser on any bytes (as text): never panics; a unit-less reading equals the
/// standard float parser's reading of the trimmed text.
pub fn units(data: &[u8]) {
    let text = String::from_utf8_lossy(data);
    for kind in [
        Quantity::Length,
        Quantity::Force,
        Quantity::Pressure,
        Quantity::Conductivity,
        Quantity::Density,
        Quantity::Dimensionless,
    ] {
        if let (Ok(v), Quantity::Dimensionless) = (parse(&text, kind), kind) {
            let direct: f64 = text
                .trim()
                .to_ascii_lowercase()
                .parse()
                .expect("a unit-less reading is a float");
            assert!(v.to_bits() == direct.to_bits() || (v.is_nan() && direct.is_nan()));
        }
    }
}

/// The TOML case reader on any text, then the cheap commands on what it accepts: an
/// answer has only finite numbers, and the case written back reads to the same case.
pub fn case_toml(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    // the web API's JSON reader on the same text: a refusal or a case that writes and
    // reads back
    if let Ok(case) = CaseSpec::from_json(text, "fuzz") {
        let again = CaseSpec::from_toml(&case.to_toml(), "again").expect("a written case reads");
        assert_eq!(again.to_toml(), case.to_toml());
    }
    let Ok(mut case) = CaseSpec::from_toml(text, "fuzz") else {
        return;
    };
    // the bodies' materials (no files: a surface key stays unmeasured and is refused)
    if case.apply_materials().is_err() {
        return;
    }
    if let Ok(r) = report::hertz(&case) {
        assert!(first_non_finite(&r).is_none());
    }
    let mut approx = case.clone();
    if approx.set_choice(Param::Model, Model::Approx).is_ok() {
        if let Ok(r) = report::solve(&approx, &Solver::default()) {
            assert!(first_non_finite(&r).is_none());
        }
    }
    let again = CaseSpec::from_toml(&case.to_toml(), "again").expect("a written case reads");
    assert_eq!(again.to_toml(), case.to_toml());
}

/// The data-file readers on any text: every row they accept has positive, finite
/// measured values.
pub fn data_readers(data: &[u8]) {
    let text = String::from_utf8_lossy(data);
    if let Ok(rows) = crate::case::data::read_thermal_data(&text) {
        assert!(rows.iter().all(|r| r.r_exp.is_finite() && r.r_exp > 0.0));
    }
    if let Ok(rows) = crate::case::data::read_conforming_data(&text) {
        assert!(rows
            .iter()
            .all(|r| r.h_measured.is_finite() && r.h_measured > 0.0));
    }
    if let Ok(trace) = roughcontact_model::surfaces::trace::Trace::from_csv(&text, None, None) {
        // every accepted trace gives a report of finite numbers or a refusal, never a panic
        for (form, cutoff) in [
            (roughcontact_model::surfaces::trace::Form::Line, None),
            (roughcontact_model::surfaces::trace::Form::Circle, None),
            (
                roughcontact_model::surfaces::trace::Form::Polynomial,
                Some(trace.spacing() * 20.0),
            ),
        ] {
            if let Ok(r) = roughcontact_model::surfaces::trace::analyse(&trace, form, 3, cutoff) {
                crate::finite::check(&r).expect("a surface report is finite");
            }
        }
    }
    if let Ok(map) =
        roughcontact_model::surfaces::heightmap::HeightMap::from_text(&text, 1e-6, 1e-6)
    {
        // an accepted height map has parameters of finite numbers, or is refused as flat
        if let Ok(p) = map.parameters() {
            assert!(p.roughness > 0.0);
            crate::finite::check(&p).expect("a height map's parameters are finite");
        }
    }
    if let Ok(points) = fit::read_study(&text) {
        assert!(points
            .iter()
            .all(|p| p.alpha > 0.0 && p.tau.is_finite() && p.max_pressure_ratio.is_finite()));
    }
}

/// The header of [`sweep_resume`]'s plan: the header `roughcontact sweep` writes (the
/// CLI derives it from [`SweepRow`]'s schema; a copy here, as a fixture: if the row changes,
/// the target only refuses more).
pub const SWEEP_HEADER: &str =
    "case,alpha,tau,modulus_to_hardness,hardness_to_hertz_pressure,load [N],\
    max_pressure_ratio,macrocontact_radius_ratio,gamma,iterations,\
    eq24_max_pressure_ratio,eq24_error,eq26_macrocontact_radius_ratio,\
    eq26_error,eq25_macrocontact_radius_ratio,eq25_error,\
    improved_max_pressure_ratio,improved_max_pressure_error,\
    improved_macrocontact_radius_ratio,improved_macrocontact_radius_error,\
    solved,error";

/// The sweep-resume reader on any text, against a plan of three cases, in both formats:
/// what it keeps is within the plan and ends at a newline.
pub fn sweep_resume(data: &[u8]) {
    let text = String::from_utf8_lossy(data);
    let plan: Vec<DimensionlessCase> = [0.1, 1.0, 10.0]
        .iter()
        .filter_map(|&a| DimensionlessCase::new(a, 100.0, 30.0).ok())
        .collect();
    let problems: Vec<_> = plan.iter().filter_map(|c| c.problem().ok()).collect();
    for format in [RowFormat::Csv, RowFormat::Jsonl] {
        if let Ok(r) = sweep::scan_output(&text, format, SWEEP_HEADER, problems.len(), |i| {
            SweepRow::unsolved(i, &problems[i]).planned(plan.get(i))
        }) {
            assert!(r.done.iter().all(|&c| c < plan.len()));
            assert!(r.complete <= text.len());
            assert!(r.complete == 0 || text.as_bytes()[r.complete - 1] == b'\n');
        }
    }
}
