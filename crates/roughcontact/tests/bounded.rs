//! Every computation ends (issue "Nothing it writes replaces what it should not, and every
//! request ends"): the hostile near-Hertz cases that ran for minutes are answered as the
//! Hertz limit; a case the solver cannot answer stops at its work limit with a clear
//! error; a cancelled solve stops; and random extreme cases through `solve`, `thermal`
//! and the batch API each end, with an answer or a typed error, within a per-case bound.

use std::time::{Duration, Instant};

use roughcontact::study;

use proptest::prelude::*;
use roughcontact::budget::Cancel;
use roughcontact::case::CaseSpec;
use roughcontact::sweep::DimensionlessCase;
use roughcontact::{report, Param, SolveError, Solver, SolverConfig};

/// A case from (key, value) pairs, SI.
fn case(values: &[(Param, f64)]) -> CaseSpec {
    let mut c = CaseSpec::new();
    for &(p, v) in values {
        c.set(p, v).unwrap();
    }
    c
}

#[test]
fn the_hostile_near_hertz_cases_are_answered_as_the_hertz_limit() {
    use Param::*;
    let solver = Solver::default();
    // the three: 60 s, 145 s, more than 150 s before
    let cases = [
        case(&[
            (Load, 5.46e12),
            (Radius, 1.673e-6),
            (Modulus, 595425.0),
            (Roughness, 1.265e-6),
            (Slope, 1.54e-5),
            (Hardness, 3.29e12),
        ]),
        case(&[
            (Load, 3.873e11),
            (Radius, 0.0758),
            (Modulus, 2439.46),
            (Roughness, 7.97e-14),
            (Hardness, 3.30e7),
        ]),
    ];
    for c in &cases {
        let t = Instant::now();
        let r = serde_json::to_value(report::solve(c, &solver).unwrap()).unwrap();
        assert!(t.elapsed() < Duration::from_secs(5), "{:?}", t.elapsed());
        assert_eq!(r["convergence"]["grid"], "hertz_limit", "{r}");
        assert_eq!(r["convergence"]["work"], 0);
        assert_eq!(r["max_pressure_ratio"], 1.0);
        let codes: Vec<&str> = r["diagnostics"]
            .as_array()
            .unwrap()
            .iter()
            .filter_map(|d| d["code"].as_str())
            .collect();
        assert!(codes.contains(&"hertz_limit"), "{codes:?}");
    }
    let mut thermal = case(&[
        (Load, 4.771),
        (Radius, 1.061e-6),
        (Modulus, 8275.54),
        (Roughness, 1.56e-16),
        (Slope, 2.72e-6),
        (Hardness, 1.39e8),
        (Conductivity, 234.9),
    ]);
    thermal.set(Param::BodyRadius, 1.566e-4).unwrap();
    let t = Instant::now();
    let r = serde_json::to_value(report::thermal(&thermal, &solver).unwrap()).unwrap();
    assert!(t.elapsed() < Duration::from_secs(5), "{:?}", t.elapsed());
    assert!(r["joint_resistance"].as_f64().unwrap() > 0.0, "{r}");
}

/// A hardness-limited case very near the Hertz limit (alpha = 1e-9, E'/H_mic = 1000):
/// not Hertz's (its law caps the pressure), and the most expensive case of the measured
/// range (7.9e8 multiply-adds).
fn hard_case() -> roughcontact::Problem {
    DimensionlessCase::new(1e-9, 10.0, 1000.0)
        .unwrap()
        .problem()
        .unwrap()
}

#[test]
fn a_solve_past_its_work_limit_stops_with_a_clear_error() {
    let p = hard_case();
    let s = Solver::default().solve(&p).unwrap();
    assert!(s.convergence.work > 1e8 as u64, "{}", s.convergence.work);
    assert!(s.convergence.work <= roughcontact::budget::DEFAULT_WORK_LIMIT);
    let tight = Solver::new(SolverConfig::default().work_limit(1e8).unwrap());
    match tight.solve(&p) {
        Err(e @ SolveError::WorkLimit { .. }) => {
            assert_eq!(e.code(), "work_limit");
            let text = e.render(roughcontact::FrontEnd::Toml);
            assert!(
                text.contains("work_limit") && text.contains("1.0e8"),
                "{text}"
            );
        }
        other => panic!("{other:?}"),
    }
    // the limit is checked on the configured value
    assert!(SolverConfig::default().work_limit(1e5).is_err());
    assert!(SolverConfig::default().work_limit(f64::NAN).is_err());
}

#[test]
fn a_cancelled_solve_stops_within_an_iteration() {
    let p = hard_case();
    let token = Cancel::new();
    let solver = Solver::default().with_cancel(token.clone());
    token.cancel();
    assert!(matches!(solver.solve(&p), Err(SolveError::Cancelled)));
    // a deadline in the past is a cancellation too; a fresh token does not stop anything
    let late = Solver::default().with_cancel(Cancel::with_deadline(Instant::now()));
    assert!(matches!(late.solve(&p), Err(SolveError::Cancelled)));
    let fresh = Solver::default().with_cancel(Cancel::new());
    assert!(fresh.solve(&p).is_ok());
    // a cancellation from another thread while it runs
    let token = Cancel::new();
    let solver = Solver::default().with_cancel(token.clone());
    let stopper = std::thread::spawn(move || {
        std::thread::sleep(Duration::from_millis(20));
        token.cancel();
    });
    let t = Instant::now();
    let out = solver.solve(&p);
    stopper.join().unwrap();
    // it either finished before the cancellation or stopped soon after it (the bound is
    // generous: one Newton iteration here is well under a millisecond)
    assert!(
        out.is_ok() || matches!(out, Err(SolveError::Cancelled)),
        "{out:?}"
    );
    assert!(t.elapsed() < Duration::from_secs(5), "{:?}", t.elapsed());
}

#[test]
fn the_uncertainty_loop_and_the_boundary_elements_stop_when_cancelled() {
    use Param::*;
    let token = Cancel::new();
    token.cancel();
    let solver = Solver::default().with_cancel(token);
    let c = case(&[
        (Load, 50.0),
        (Radius, 0.025),
        (Modulus, 112.1e9),
        (Roughness, 1.41e-6),
        (Slope, 0.107),
        (Hardness, 3e9),
        (Conductivity, 16.6),
    ]);
    // the nominal case is checked first (it stops there), or every row is skipped
    let vary = [(roughcontact::Key::effective(Roughness), "10%".to_string())];
    let t = Instant::now();
    let out = study::uncertainty(&c, &vary, &[], &[50.0], &solver);
    assert!(matches!(out, Err(SolveError::Cancelled)), "{out:?}");
    let mut c = c;
    c.set(Slope, 0.05).unwrap();
    let out = study::deterministic(&c, &solver);
    assert!(matches!(out, Err(SolveError::Cancelled)), "{out:?}");
    assert!(t.elapsed() < Duration::from_secs(5), "{:?}", t.elapsed());
}

/// Per-case bound of the random extreme cases: their work limit is 2e9 (about 3 s at the
/// solver's slowest measured rate, 0.7e9 a second); 60 s leaves room for a loaded machine
/// and the thermal model's second solve.
const PER_CASE: Duration = Duration::from_secs(60);

fn log_uniform(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    (lo.ln()..hi.ln()).prop_map(f64::exp)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    /// Random extreme (but valid) cases: each command ends with an answer or a typed
    /// error within the per-case bound, and an answer spent at most its work limit.
    #[test]
    fn random_extreme_cases_end_in_bounded_time(
        load in log_uniform(1e-6, 1e13),
        radius in log_uniform(1e-7, 1e2),
        modulus in log_uniform(1e3, 1e12),
        roughness in log_uniform(1e-16, 1e-4),
        slope in log_uniform(1e-6, 1.0),
        hardness in log_uniform(1e6, 1e13),
    ) {
        use Param::*;
        let limit = 2e9;
        let solver = Solver::new(SolverConfig::default().work_limit(limit).unwrap());
        let mut c = case(&[
            (Load, load), (Radius, radius), (Modulus, modulus), (Roughness, roughness),
            (Slope, slope), (Hardness, hardness), (Conductivity, 20.0),
        ]);
        let t = Instant::now();
        if let Ok(r) = report::solve(&c, &solver) {
            let r = serde_json::to_value(r).unwrap();
            if let Some(work) = r["convergence"]["work"].as_f64() {
                // the meter stops at the first charge past the limit: one factorisation
                // of the largest adaptive grid (4096 rings) at most beyond it
                prop_assert!(work <= limit + 4096f64.powi(3) / 3.0, "{work}");
            }
        }
        prop_assert!(t.elapsed() < PER_CASE, "solve took {:?}", t.elapsed());
        let t = Instant::now();
        let _ = report::thermal(&c, &solver);
        prop_assert!(t.elapsed() < PER_CASE, "thermal took {:?}", t.elapsed());
        // the batch API on the case and its neighbour
        let t = Instant::now();
        let problems: Vec<_> = [1.0, 2.0]
            .iter()
            .filter_map(|f| {
                c.set(Load, load * f).ok()?;
                c.problem().ok()
            })
            .collect();
        let out = solver.solve_many(&problems);
        prop_assert_eq!(out.len(), problems.len());
        prop_assert!(t.elapsed() < 2 * PER_CASE, "batch took {:?}", t.elapsed());
    }
}
