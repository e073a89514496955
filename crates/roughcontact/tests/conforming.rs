//! Conforming (flat-flat) joints: the flat limit of the sphere-flat model, and Hegazy's
//! 207 measurements.

use roughcontact::correlations::{self, RadiusCorrelation};
use roughcontact::report::{self, Mechanics, ThermalOutcome};
use roughcontact::study::validation;
use roughcontact::thermal::MicroResistance;
use roughcontact::{CaseSpec, EquivalentContact, Param, Solver};

/// The Table 1 surface at 50 N on bodies of b_L = 12.5 mm, k_s = 16.6 W/mK.
fn joint(radius: f64) -> CaseSpec {
    let mut c = CaseSpec::new();
    for (p, v) in [
        (Param::Load, 50.0),
        (Param::Roughness, 1.41e-6),
        (Param::Slope, 0.107),
        (Param::Modulus, 112.1e9),
        (Param::VickersC1, 6.27e9),
        (Param::VickersC2, -0.15),
        (Param::BodyRadius, 0.0125),
        (Param::Conductivity, 16.6),
        (Param::Radius, radius),
    ] {
        c.set(p, v).unwrap();
    }
    c
}

fn joint_resistance(case: &CaseSpec) -> f64 {
    match report::thermal(case, &Solver::default()).unwrap() {
        ThermalOutcome::One(r) => r.resistance.expect("an area").joint_resistance,
        ThermalOutcome::Both(_) => unreachable!(),
    }
}

/// R_j of the approximate model with the integrated micro resistance at radius `rho`.
fn curved(rho: f64) -> f64 {
    let mut c = joint(rho);
    c.set_choice(Param::Model, roughcontact::report::Model::Approx)
        .unwrap();
    c.set_choice(Param::MicroResistance, MicroResistance::Integrated)
        .unwrap();
    joint_resistance(&c)
}

#[test]
fn sphere_flat_resistance_tends_smoothly_to_the_flat_joint() {
    let flat = joint_resistance(&joint(f64::INFINITY));
    // rho from 10 mm to 100 m, 40 points a decade.
    let rhos: Vec<f64> = (0..=160)
        .map(|k| 0.01 * 10f64.powf(k as f64 / 40.0))
        .collect();
    let r: Vec<f64> = rhos.iter().map(|&rho| curved(rho)).collect();
    // Monotone: flatter bodies spread the contact (R_L falls to 0, and a more uniform
    // pressure conducts better since h ~ P^0.95 is concave), down to the flat joint.
    for (k, w) in r.windows(2).enumerate() {
        assert!(
            w[1] <= w[0] * (1.0 + 1e-9),
            "rho {}: {} -> {}",
            rhos[k],
            w[0],
            w[1]
        );
        // No jump: each step of 1/40 decade changes R_j by less than 5 % (measured: at most
        // 2.3 %, a smooth decline; a jump between regimes would be a step of the size of
        // the compact/conforming discrepancy, 10-20 %).
        assert!(w[1] / w[0] > 0.95, "rho {}: {} -> {}", rhos[k], w[0], w[1]);
    }
    let largest = r.windows(2).map(|w| 1.0 - w[1] / w[0]).fold(0.0, f64::max);
    println!("largest step of 1/40 decade: {:.2} %", 100.0 * largest);
    assert!(r[160] >= flat * (1.0 - 1e-9));
    let at_100m = r[160] / flat - 1.0;
    println!("R_j(100 m) / R_s(flat) - 1 = {at_100m:.3e}; R_s(flat) = {flat:.4} K/W");
    assert!(at_100m < 1e-3, "{at_100m}");
}

#[test]
fn continuous_at_the_critical_load_and_the_flatness_criterion() {
    // The critical-load switch (Eq. 27): the rho at which F_c(rho) = 50 N, by bisection.
    let fc = |rho: f64| {
        let c = EquivalentContact::new(112.1e9, rho, 1.41e-6, Some(0.107)).unwrap();
        correlations::critical_load(&c, 0.0125, RadiusCorrelation::Eq26).unwrap()
    };
    let (mut lo, mut hi) = (0.01f64, 100.0f64);
    assert!(fc(lo) > 50.0 && fc(hi) < 50.0);
    for _ in 0..200 {
        let mid = (lo * hi).sqrt();
        if fc(mid) > 50.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let switch = (lo * hi).sqrt();
    // The flatness criterion, Eq. (30): b_L^2 / (sigma rho) = 2.25.
    let criterion = 0.0125f64.powi(2) / (2.25 * 1.41e-6);
    println!("critical-load switch at rho = {switch:.4} m, Eq. 30 at rho = {criterion:.4} m");
    for rho in [switch, criterion] {
        let (a, b) = (curved(rho * (1.0 - 1e-7)), curved(rho * (1.0 + 1e-7)));
        // Continuous: the step is that of a smooth function over 2e-7 relative in rho
        // (|d ln R / d ln rho| < 1 here), plus the quadrature's 1e-9.
        assert!((a / b - 1.0).abs() < 1e-6, "rho {rho}: {a} vs {b}");
    }
}

#[test]
fn flat_joint_mechanics_and_refusals() {
    let case = joint(f64::INFINITY);
    let r = report::solve(&case, &Solver::default()).unwrap();
    let report::SolveReport::Conforming(c) = r else {
        panic!("a flat joint is answered by the conforming model")
    };
    // P = F / (pi b^2) and A_r/A_a = P / H_mic.
    let p = 50.0 / (std::f64::consts::PI * 0.0125f64.powi(2));
    assert!((c.input.pressure / p - 1.0).abs() < 1e-14);
    assert!((c.state.real_area_ratio / (p / c.state.microhardness) - 1.0).abs() < 1e-10);
    // The same joint given by its pressure.
    let mut by_pressure = case.clone();
    by_pressure.remove(Param::Load);
    by_pressure.set(Param::Pressure, p).unwrap();
    let ThermalOutcome::One(t) = report::thermal(&by_pressure, &Solver::default()).unwrap() else {
        unreachable!()
    };
    assert!(matches!(t.mechanics, Mechanics::Conforming(_)));
    let r = t.resistance.unwrap();
    assert!(r.macro_resistance.abs() < f64::MIN_POSITIVE);
    let h = t.contact_conductance.unwrap();
    assert!(
        (r.micro_resistance * h * std::f64::consts::PI * 0.0125f64.powi(2) - 1.0).abs() < 1e-12
    );
    // Refusals: load and pressure; no area; a pressure above the microhardness.
    let mut both = case.clone();
    both.set(Param::Pressure, 1e6).unwrap();
    let e = report::solve(&both, &Solver::default())
        .unwrap_err()
        .to_string();
    assert!(e.contains("the load is given twice"), "{e}");
    let mut no_area = case.clone();
    no_area.remove(Param::BodyRadius);
    let e = report::solve(&no_area, &Solver::default())
        .unwrap_err()
        .to_string();
    assert!(e.contains("body_radius") && e.contains("pressure"), "{e}");
    let mut crushing = by_pressure.clone();
    crushing.set(Param::Pressure, 1e10).unwrap();
    let e = report::solve(&crushing, &Solver::default())
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("pressure = 10000000000: must be below"),
        "{e}"
    );
}

/// The RMS and mean relative errors of the implicit and explicit CMY conductances on a
/// conforming data file's rows.
fn hegazy_statistics(text: &str) -> ((f64, f64), (f64, f64)) {
    let rows = roughcontact::case::data::read_conforming_data(text).unwrap();
    assert_eq!(rows.len(), 207);
    let v = validation::validate_conforming(
        &rows,
        "hegazy",
        &Solver::default(),
        roughcontact::micro::AsperityModel::Plastic,
        &|| {},
    )
    .unwrap();
    let errs = |f: fn(&validation::ConformingPoint) -> f64| -> (f64, f64) {
        let e: Vec<f64> = v.points.iter().map(|p| f(p) / p.measured - 1.0).collect();
        let n = e.len() as f64;
        (
            (e.iter().map(|x| x * x).sum::<f64>() / n).sqrt(),
            e.iter().sum::<f64>() / n,
        )
    };
    let (rms, mean) = errs(|p| p.implicit);
    let (rms_x, mean_x) = errs(|p| p.explicit);
    println!(
        "implicit: RMS {:.2} % mean {:+.2} %; explicit: RMS {:.2} % mean {:+.2} %",
        100.0 * rms,
        100.0 * mean,
        100.0 * rms_x,
        100.0 * mean_x
    );
    assert!(
        (v.overall.rms_relative_error - rms).abs() < 1e-15
            && (v.overall.mean_relative_error - mean).abs() < 1e-15
    );
    assert!((v.explicit.overall.rms_relative_error - rms_x).abs() < 1e-15);
    assert_eq!(v.specimens.len(), 9);
    ((rms, mean), (rms_x, mean_x))
}

#[test]
fn hegazy_statistics_recomputed() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../data/conforming-vacuum-hegazy1985.csv"
    );
    let text = std::fs::read_to_string(path).unwrap();
    // The independent CMY implementation with the explicit hardness reports 12.7 % RMS and
    // a mean of +3.8 % on these points as it has them, its SS 304 rows with Ni 200's
    // microhardness coefficients (6.3 GPa, -0.26); ours agrees to the rounding of those
    // figures on the same inputs.
    let as_the_reference: String = text
        .lines()
        .map(|l| {
            if l.starts_with("PSS") {
                l.replacen(",6.27,-0.23,", ",6.3,-0.26,", 1)
            } else {
                l.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("\n");
    assert_ne!(as_the_reference, text.trim_end());
    let (_, (rms_x, mean_x)) = hegazy_statistics(&as_the_reference);
    assert!(
        (rms_x - 0.127).abs() < 0.0005 && (mean_x - 0.038).abs() < 0.0005,
        "{rms_x} {mean_x}"
    );
    // With SS 304's own coefficients (data/README.md): measured 12.29 % RMS, mean -1.11 %
    // (implicit), 12.29 %, -0.11 % (explicit); a regression guard to the tables' 0.01 %.
    let ((rms, mean), (rms_x, mean_x)) = hegazy_statistics(&text);
    for (a, b) in [
        (rms, 0.1229),
        (mean, -0.0111),
        (rms_x, 0.1229),
        (mean_x, -0.0011),
    ] {
        assert!((a - b).abs() < 5e-5, "{a} vs {b}");
    }
}
