//! The parametric study's claims: with constant hardness P0' and a_L' depend on alpha and
//! H_mic/P0_Hz only, and the improved correlation beats the paper's on points it was not
//! fitted to.

use roughcontact::correlations::RadiusRatio as _;
use roughcontact::correlations::{self, improved, RadiusCorrelation};
use roughcontact::solver::Solver;
use roughcontact::sweep::{self, DimensionlessCase};

fn rel(a: f64, b: f64) -> f64 {
    (a / b - 1.0).abs()
}

#[test]
fn tau_and_hardness_enter_only_through_their_combination() {
    // Same alpha and eta = (pi/2) tau H/E', different tau and E'/H: the same dimensionless
    // equations, so the same answers up to discretisation: the automatic domain starts from
    // Eq. (26), which depends on tau, so the rings differ slightly (measured 5e-5; bound 1e-4,
    // below the default grid's 1e-3 convergence bound).
    let solver = Solver::default();
    for (alpha, eta) in [(0.05, 3.0), (1.0, 50.0), (20.0, 1e3)] {
        let results: Vec<_> = [100.0, 1e3, 1e4]
            .iter()
            .map(|&tau| {
                let eh = std::f64::consts::FRAC_PI_2 * tau / eta;
                let case = DimensionlessCase::new(alpha, tau, eh).unwrap();
                solver.solve(&case.problem().unwrap()).unwrap()
            })
            .collect();
        for r in &results[1..] {
            assert!(
                rel(r.max_pressure_ratio, results[0].max_pressure_ratio) < 1e-4,
                "{alpha} {eta}"
            );
            assert!(
                rel(
                    r.macrocontact_radius_ratio,
                    results[0].macrocontact_radius_ratio
                ) < 1e-4
            );
        }
    }
}

#[test]
fn improved_correlation_on_a_held_out_grid() {
    // Issue #9 goal: RMS <= 2 %, max <= 5 % against the full model over the paper's range
    // (alpha <= 100, 50 <= tau <= 80000) and 10 <= E'/H <= 300, where the paper's
    // correlations are several times worse. Points between the fitting grid's nodes.
    let alphas: Vec<f64> = (0..8).map(|i| 10f64.powf(-2.8 + 0.6 * i as f64)).collect();
    let taus = [70.0, 400.0, 2500.0, 14_000.0, 60_000.0];
    let ehs = [12.0, 40.0, 150.0, 280.0];
    let cases = sweep::grid(&alphas, &taus, &ehs).unwrap();
    let problems: Vec<_> = cases.iter().map(|c| c.problem().unwrap()).collect();
    let records: Vec<_> = sweep::run_collect(&Solver::default(), &problems)
        .into_iter()
        .map(|r| r.unwrap())
        .collect();
    let stats = |errors: Vec<f64>| {
        let n = errors.len() as f64;
        (
            (errors.iter().map(|e| e * e).sum::<f64>() / n).sqrt(),
            errors.iter().fold(0.0f64, |m, e| m.max(e.abs())),
        )
    };
    let (ip_rms, ip_max) = stats(
        records
            .iter()
            .map(|r| r.improved_max_pressure_error)
            .collect(),
    );
    let (ia_rms, ia_max) = stats(
        records
            .iter()
            .map(|r| r.improved_macrocontact_radius_error)
            .collect(),
    );
    let (p24_rms, p24_max) = stats(records.iter().map(|r| r.eq24_error).collect());
    let (p26_rms, p26_max) = stats(records.iter().map(|r| r.eq26_error).collect());
    println!("{} held-out cases:", records.len());
    println!(
        "  P0':  improved RMS {:.2} % max {:.2} %; Eq. 24 RMS {:.1} % max {:.1} %",
        100.0 * ip_rms,
        100.0 * ip_max,
        100.0 * p24_rms,
        100.0 * p24_max
    );
    println!(
        "  a_L': improved RMS {:.2} % max {:.2} %; Eq. 26 RMS {:.1} % max {:.1} %",
        100.0 * ia_rms,
        100.0 * ia_max,
        100.0 * p26_rms,
        100.0 * p26_max
    );
    assert!(ip_rms <= 0.02 && ia_rms <= 0.02);
    assert!(ip_max <= 0.05 && ia_max <= 0.05);
    assert!(p24_rms > 3.0 * ip_rms && p26_rms > 3.0 * ia_rms);
}

#[test]
fn improved_correlation_limits() {
    // alpha -> 0 with a hard surface (eta > 1): Hertz exactly (the correction is tapered
    // off): within 0.3 % at alpha = 1e-5. At alpha = 1e-3, the edge of the fitted range,
    // the correlation is within its own error of the full model (P0' = 0.9995 there;
    // held-out maximum 1.3 %).
    for eta in [3.0, 10.0, 1e3, 1e4] {
        assert!(
            (improved::max_pressure_ratio(1e-5, eta) - 1.0).abs() < 3e-3,
            "{eta}"
        );
        assert!(
            (improved::macrocontact_radius_ratio(1e-5, eta) - 1.0).abs() < 3e-3,
            "{eta}"
        );
        assert!(
            (improved::max_pressure_ratio(1e-3, eta) / 0.9995 - 1.0).abs() < 0.015,
            "{eta}"
        );
    }
    // Smooth but soft (eta < 1): the saturated flat top, P0' = eta exactly (the cap), and
    // a_L' -> the flat top's radius sqrt(2 / (3 eta)).
    for eta in [0.3, 0.5] {
        assert!(rel(improved::max_pressure_ratio(1e-3, eta), eta) < 1e-12);
        assert!(
            rel(
                improved::macrocontact_radius_ratio(1e-6, eta),
                (2.0 / (3.0 * eta)).sqrt()
            ) < 0.01
        );
    }
    // Monotone in alpha at fixed eta (P0' falls, a_L' grows, as the full model does) up to
    // wiggles of the size of the fit's own errors: the largest rise of P0' above its running
    // minimum, or fall of a_L' below its running maximum, is under 4 % (measured 3.8 %: a_L'
    // at eta = 1e4 is +2.3 % high at the range edge alpha = 1e-3 and -1.5 % low at 2.5e-3,
    // both inside the fit's maximum error of 2.7 %).
    let mut worst = 0.0f64;
    for eta in [0.3, 3.0, 100.0, 1e4] {
        let mut extreme = (f64::INFINITY, 0.0f64);
        for i in 0..200 {
            let alpha = 10f64.powf(-3.0 + 5.0 * i as f64 / 199.0);
            let (p, a) = (
                improved::max_pressure_ratio(alpha, eta),
                improved::macrocontact_radius_ratio(alpha, eta),
            );
            worst = worst.max(p / extreme.0 - 1.0).max(extreme.1 / a - 1.0);
            extreme = (extreme.0.min(p), extreme.1.max(a));
        }
    }
    println!("largest wiggle: {:.2} %", 100.0 * worst);
    assert!(worst < 0.04, "{worst}");
    // The paper's correlations are unchanged by all this.
    assert!((correlations::max_pressure_ratio(0.855_556, 123.164) - 0.55038).abs() < 1e-5);
    assert!((RadiusCorrelation::Eq26.radius_ratio(0.855_556, 123.164) - 1.76676).abs() < 1e-5);
}
