//! The approximate model (Eqs. 17-32) against its own definitions and the full model.

use roughcontact::correlations::RadiusRatio as _;
use std::f64::consts::PI;

use roughcontact::correlations::{
    self, approximate, critical_load, critical_load_eq29, RadiusCorrelation, Regime,
};
use roughcontact::nondim;
use roughcontact::solver::{Problem, Solver};
use roughcontact::{EquivalentContact, Microhardness};

fn rel(a: f64, b: f64) -> f64 {
    (a / b - 1.0).abs()
}

/// Fig. 16 of the paper: rho = 10 m, E' = 112 GPa, sigma = 2 um, b_L = 12 mm.
fn fig16() -> (EquivalentContact, f64) {
    (
        EquivalentContact::new(112e9, 10.0, 2e-6, None).unwrap(),
        0.012,
    )
}

#[test]
fn eq29_against_the_exact_critical_load() {
    let (c, b) = fig16();
    let f29 = critical_load_eq29(c.modulus(), c.radius(), c.roughness(), b);
    // By hand: (4 * 112e9 / 30) * (1.44e-4 - 4.5e-5)^1.5 = 1.4933e10 * 9.8504e-7 = 14710 N
    assert!(rel(f29, 14_710.0) < 1e-3, "{f29}");
    let f25 = critical_load(&c, b, RadiusCorrelation::Eq25).unwrap();
    let f26 = critical_load(&c, b, RadiusCorrelation::Eq26).unwrap();
    let d25 = f29 / f25 - 1.0;
    let d26 = f29 / f26 - 1.0;
    println!("Fig. 16 case: F_c Eq. 29 = {f29:.1} N, root of Eqs. 24-25 = {f25:.1} N ({:+.1} %), root of Eq. 26 = {f26:.1} N ({:+.1} %)", 100.0 * d25, 100.0 * d26);
    // The roots really satisfy a_L(F_c) = b_L.
    for (f, corr) in [
        (f25, RadiusCorrelation::Eq25),
        (f26, RadiusCorrelation::Eq26),
    ] {
        let s = approximate(&c, f * (1.0 - 1e-12), None, corr).unwrap();
        assert!(rel(s.macrocontact_radius, b) < 1e-9);
    }
    // Measured over a range of large-radius cases: Eq. 29 is within 10 % of both roots
    // (the 1.9 % from the dropped factor 1.0125^1.5 plus Eq. 28 vs Eqs. 25/26).
    let mut worst: f64 = 0.0;
    for rho in [1.0, 3.0, 10.0, 30.0, 100.0] {
        for sigma in [0.5e-6, 2e-6, 5e-6] {
            let c = EquivalentContact::new(112e9, rho, sigma, None).unwrap();
            let b = 0.0125;
            if b * b / (sigma * rho) < 5.0 {
                continue; // near the flat limit F_c -> 0 and relative errors lose meaning
            }
            let f29 = critical_load_eq29(112e9, rho, sigma, b);
            for corr in [RadiusCorrelation::Eq25, RadiusCorrelation::Eq26] {
                worst = worst.max(rel(f29, critical_load(&c, b, corr).unwrap()));
            }
        }
    }
    println!(
        "worst relative difference of Eq. 29 from the exact roots: {:.1} %",
        100.0 * worst
    );
    assert!(worst < 0.15, "{worst}");
}

#[test]
fn pressure_is_continuous_at_the_critical_load() {
    let (c, b) = fig16();
    for corr in [RadiusCorrelation::Eq26, RadiusCorrelation::Eq25] {
        let fc = critical_load(&c, b, corr).unwrap();
        let below = approximate(&c, fc * (1.0 - 1e-9), Some(b), corr).unwrap();
        let above = approximate(&c, fc * (1.0 + 1e-9), Some(b), corr).unwrap();
        assert_eq!(below.regime, Regime::BelowCriticalLoad);
        assert_eq!(above.regime, Regime::ElasticCompression);
        for i in 0..=100 {
            let r = b * 1.2 * i as f64 / 100.0;
            let (pb, pa) = (below.pressure(r), above.pressure(r));
            assert!(
                (pb - pa).abs() < 1e-6 * below.max_pressure,
                "r {r}: {pb} {pa}"
            );
        }
        assert!(rel(below.gamma, above.gamma) < 1e-6);
    }
}

#[test]
fn above_the_critical_load_the_body_carries_the_load() {
    // Eq. 27: critical profile (integrates to F_c by Eq. 19 with a_L = b_L) plus a uniform
    // (F - F_c) / (pi b_L^2). The integral of the profile is F.
    let (c, b) = fig16();
    for load in [2e4, 5e4, 2e5] {
        let s = approximate(&c, load, Some(b), RadiusCorrelation::Eq26).unwrap();
        assert_eq!(s.regime, Regime::ElasticCompression);
        assert!(rel(s.macrocontact_radius, b) < 1e-15);
        let f = quadrature::double_exponential::integrate(
            |t: f64| PI * b * b * s.pressure(b * (1.0 - t).max(0.0).sqrt()),
            0.0,
            1.0,
            1e-14,
        )
        .integral;
        assert!(rel(f, load) < 1e-10, "{f} vs {load}");
        // Pressure rises with load at every point (Fig. 16).
        let more = approximate(&c, 2.0 * load, Some(b), RadiusCorrelation::Eq26).unwrap();
        for i in 0..50 {
            let r = b * i as f64 / 50.0;
            assert!(more.pressure(r) > s.pressure(r));
        }
    }
}

#[test]
fn flat_surfaces_have_no_critical_load_by_eq29() {
    // b_L^2 / (sigma rho) <= 2.25: F_c (Eq. 29) = 0 and the criterion says flat.
    let b = 0.0125;
    let sigma = 2e-6;
    let rho = b * b / (2.0 * sigma); // b^2/(sigma rho) = 2
    let c = EquivalentContact::new(112e9, rho, sigma, None).unwrap();
    let s = approximate(&c, 100.0, Some(b), RadiusCorrelation::Eq26).unwrap();
    assert_eq!(s.critical_load_eq29, Some(0.0));
    assert!(s.flatness.unwrap().flat);
    assert!(s
        .diagnostics
        .iter()
        .any(|w| w.message().to_string().contains("flat surface")));
}

#[test]
fn warnings_outside_the_range_and_refusals() {
    let c = roughcontact::reference::table1::contact();
    let s = approximate(&c, 50.0, None, RadiusCorrelation::Eq26).unwrap();
    assert!(s.diagnostics.is_empty(), "{:?}", s.diagnostics); // Table 1 is inside
                                                              // tau = 5 (small radius, large load): outside 50 <= tau <= 80000
    let (f, rho) = nondim::dimensional_case(0.5, 5.0, 1e-6, 112e9);
    let c = EquivalentContact::new(112e9, rho, 1e-6, None).unwrap();
    let s = approximate(&c, f, None, RadiusCorrelation::Eq26).unwrap();
    assert!(s
        .diagnostics
        .iter()
        .any(|w| w.message().to_string().contains("tau")));
    let (f, rho) = nondim::dimensional_case(300.0, 500.0, 1e-6, 112e9);
    let c = EquivalentContact::new(112e9, rho, 1e-6, None).unwrap();
    let s = approximate(&c, f, None, RadiusCorrelation::Eq26).unwrap();
    assert!(s
        .diagnostics
        .iter()
        .any(|w| w.message().to_string().contains("alpha")));
    // unphysical: refused
    assert!(approximate(&c, f, Some(0.0), RadiusCorrelation::Eq26).is_err());
    assert!(approximate(&c, f, Some(-1.0), RadiusCorrelation::Eq26).is_err());
    assert!(approximate(&c, -1.0, None, RadiusCorrelation::Eq26).is_err());
}

#[test]
fn correlations_against_the_full_model_over_the_papers_range() {
    // Issue #4: over a grid inside the range, the RMS relative difference between the
    // correlations and the full model is under the paper's 8 %. Constant microhardness
    // with E'/H_mic = 30, close to Table 1's (112.1 GPa / ~3.5 GPa); alpha 0.01..100 and
    // tau 50..80000, logarithmic, 9 x 6.
    let solver = Solver::default();
    let (e, sigma, eh) = (112.1e9, 1e-6, 30.0);
    let mut sq = [0.0f64; 3];
    let mut worst = [(0.0f64, 0.0, 0.0); 3];
    let mut count = 0;
    for i in 0..9 {
        let alpha = 10f64.powf(-2.0 + 0.5 * i as f64);
        for j in 0..6 {
            let tau = 50.0 * 1600f64.powf(j as f64 / 5.0);
            let (load, rho) = nondim::dimensional_case(alpha, tau, sigma, e);
            let c = EquivalentContact::new(e, rho, sigma, Some(0.1)).unwrap();
            let full = solver
                .solve(
                    &Problem::plastic(c.clone(), load, Microhardness::constant(e / eh).unwrap())
                        .unwrap(),
                )
                .unwrap();
            let errors = [
                correlations::max_pressure_ratio(alpha, tau) / full.max_pressure_ratio - 1.0,
                RadiusCorrelation::Eq26.radius_ratio(alpha, tau) / full.macrocontact_radius_ratio
                    - 1.0,
                RadiusCorrelation::Eq25.radius_ratio(alpha, tau) / full.macrocontact_radius_ratio
                    - 1.0,
            ];
            for k in 0..3 {
                sq[k] += errors[k] * errors[k];
                if errors[k].abs() > worst[k].0.abs() {
                    worst[k] = (errors[k], alpha, tau);
                }
            }
            count += 1;
        }
    }
    let rms: Vec<f64> = sq.iter().map(|s| (s / count as f64).sqrt()).collect();
    for (k, name) in ["P0' (Eq. 24)", "a_L' (Eq. 26)", "a_L' (Eq. 25)"]
        .iter()
        .enumerate()
    {
        let (w, a, t) = worst[k];
        println!(
            "{name}: RMS {:.1} %, worst {:+.1} % at alpha = {a:.3}, tau = {t:.0}",
            100.0 * rms[k],
            100.0 * w
        );
    }
    assert!(rms[0] < 0.08 && rms[1] < 0.08 && rms[2] < 0.08, "{rms:?}");
}
