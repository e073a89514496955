use super::*;
use approx::assert_relative_eq;

#[test]
fn domain_decisions() {
    // Edge pressure too high: grow by 1.5 (or give up on the last pass).
    assert_eq!(
        next_domain(4.0, 1e-3, None, 1e-6, false, false),
        Domain::Grow(6.0)
    );
    assert_eq!(
        next_domain(4.0, 1e-3, None, 1e-6, false, true),
        Domain::TooSmallAtLimit
    );
    // The tail well inside: shrink once to tail / 0.85.
    match next_domain(10.0, 1e-12, Some(5.1), 1e-6, false, false) {
        Domain::Shrink(x) => assert_relative_eq!(x, 6.0, max_relative = 1e-15),
        other => panic!("{other:?}"),
    }
    assert_eq!(
        next_domain(10.0, 1e-12, Some(5.1), 1e-6, true, false),
        Domain::Accept
    );
    // Tail in the outer part: accept.
    assert_eq!(
        next_domain(10.0, 1e-12, Some(8.0), 1e-6, false, false),
        Domain::Accept
    );
}

#[test]
fn extrapolation_predicts_a_second_order_sequence_and_keeps_the_lower_limit() {
    // y_h = y* + C h^2: from y_2h = 1 + 4 and y_h = 1 + 1 the next grid's 1 + 1/4
    let older = State {
        y: vec![5.0, 0.0],
        u: 9.0,
    };
    let mut start = State {
        y: vec![2.0, -1.0],
        u: 3.0,
    };
    extrapolate(&mut start, &older, -1.1);
    assert_relative_eq!(start.y[0], 1.25, max_relative = 1e-15);
    assert_relative_eq!(start.u, 1.5, max_relative = 1e-15);
    // -1 - 1/4 would cross the law's lower limit -1.1
    assert_relative_eq!(start.y[1], -1.1, max_relative = 1e-15);
}

#[test]
fn crossing_interpolates_ln_p() {
    let x = [0.0, 1.0, 2.0, 3.0];
    let p = [1.0, 0.1, 0.001, 0.0];
    // 0.01 between x = 1 (0.1) and x = 2 (0.001): halfway in ln p.
    assert_relative_eq!(crossing(&x, &p, 0.01).unwrap(), 1.5, max_relative = 1e-12);
    // Last nonzero node to zero: linear in p.
    assert_relative_eq!(crossing(&x, &p, 0.0005).unwrap(), 2.5, max_relative = 1e-12);
    assert_eq!(crossing(&x, &[1.0, 1.0, 1.0, 1.0], 0.5), None);
}

#[test]
fn interpolation_continues_the_sphere() {
    let old = State {
        y: vec![0.0, 1.0],
        u: 0.3,
    };
    let st = interpolate(&[0.5, 1.5], &old, &[0.0, 1.0, 2.0]);
    assert!(st.y[0].abs() < f64::MIN_POSITIVE);
    assert_relative_eq!(st.y[1], 0.5, max_relative = 1e-15);
    // Beyond the old domain: y_last + (x^2 - x_last^2) / 2.
    assert_relative_eq!(st.y[2], 1.0 + 0.5 * (4.0 - 2.25), max_relative = 1e-15);
    assert_relative_eq!(st.u, 0.3, max_relative = 1e-15);
}

#[test]
fn failures_are_classified_by_the_law() {
    use crate::mechanics::micro::plastic::PlasticLaw;
    let vickers =
        PlasticLaw::new(1e-6, 0.1, crate::Microhardness::vickers(6e9, -0.2).unwrap()).unwrap();
    let scaled = ScaledLaw::new(&vickers, 1e-6, 1e9);
    let tol = Tolerances {
        residual: 1e-9,
        load: 1e-10,
        max_iterations: 10,
    };
    let outcome = Outcome {
        iterations: 10,
        factorizations: 1,
        residual: 1e-3,
        load_error: 1e-2,
        converged: false,
    };
    let pinned = State {
        y: vec![scaled.y_min, 1.0],
        u: 0.0,
    };
    let free = State {
        y: vec![scaled.y_min + 1.0, 1.0],
        u: 0.0,
    };
    assert!(matches!(
        classify_failure(Some(&vickers), &scaled, &pinned, 10, &outcome, &tol),
        SolveError::HardnessLawExceeded { .. }
    ));
    assert!(matches!(
        classify_failure(Some(&vickers), &scaled, &free, 10, &outcome, &tol),
        SolveError::NotConverged { .. }
    ));
}

/// The Hertz limit's answer against the solver's (the limit switched off, accuracy
/// 1e-7) near the limit, for the plastic law (constant hardness from just above P0_Hz
/// to far above it; the Vickers law of Table 1) and the elastic law: P0 and a_L
/// within the bound `HERTZ_DEVIATION alpha`, the real area and the microcontact count
/// too (they follow the pressure); and the rule that picks it.
#[test]
fn the_hertz_limit_is_within_its_bound() {
    use crate::mechanics::hardness::Microhardness;
    use crate::surfaces::surface::EquivalentContact;
    let e = 112.1e9;
    let sigma = 1e-6;
    let mut cases = Vec::new();
    for alpha in [1e-6, 1e-7] {
        for (tau, hardness_ratio) in [(100.0, 1.06), (100.0, 1.57), (1e4, 157.0)] {
            let (load, rho) = crate::mechanics::nondim::dimensional_case(alpha, tau, sigma, e);
            let c = EquivalentContact::new(e, rho, sigma, Some(0.1)).unwrap();
            let p0 = crate::HertzContact::new(e, rho, load).unwrap().max_pressure;
            let h = Microhardness::constant(hardness_ratio * p0).unwrap();
            cases.push(Problem::plastic(c, load, h).unwrap());
        }
        // the Vickers law of Table 1 and the elastic law, at this alpha and tau = 200
        let (load, rho) = crate::mechanics::nondim::dimensional_case(alpha, 200.0, sigma, e);
        let c = EquivalentContact::new(e, rho, sigma, Some(0.107)).unwrap();
        let vickers = crate::data::reference::table1::hardness();
        let p = Problem::plastic(c.clone(), load, vickers).unwrap();
        if p.law().unwrap().pressure_ceiling() > 1.1 * p.hertz().max_pressure {
            cases.push(p);
        }
        cases.push(Problem::elastic(c, load, 20e-6, 1e10).unwrap());
    }
    let mut config = SolverConfig::default().accuracy(1e-7).unwrap();
    config.hertz_limit = false;
    let solver = Solver::new(config);
    let limit = Solver::default();
    let mut worst: f64 = 0.0;
    for p in &cases {
        let s = solver.solve(p).unwrap();
        let h = limit.hertz_limit(
            p,
            &ScaledLaw::new(
                p.law().unwrap().as_ref(),
                p.hertz().approach,
                p.hertz().max_pressure,
            ),
        );
        let bound = HERTZ_DEVIATION * p.alpha();
        let dev = |a: f64, b: f64| (a / b - 1.0).abs();
        let d = [
            dev(s.max_pressure, h.max_pressure),
            dev(s.macrocontact_radius, h.macrocontact_radius),
            dev(s.real_contact_area, h.real_contact_area),
            dev(s.microcontact_count.unwrap(), h.microcontact_count.unwrap()),
        ];
        // P0 and a_L within the bound; the microcontact totals within twice it (the
        // count near saturation, H_mic = 1.06 P0_Hz: 46 alpha)
        for (k, (name, d)) in ["P0", "a_L", "A_r", "count"].iter().zip(d).enumerate() {
            let bound = if k < 2 { bound } else { 2.0 * bound };
            assert!(
                d <= bound,
                "{name}: {d:.2e} > {bound:.2e} at alpha {:.1e} tau {:.1e}",
                p.alpha(),
                p.tau()
            );
            worst = worst.max(d / p.alpha());
        }
        assert_eq!(h.convergence.grid, GridKind::HertzLimit);
        assert_eq!(h.load.to_bits(), p.load().to_bits());
    }
    eprintln!("largest deviation from the Hertz limit: {worst:.1} alpha");
    // the rule: far below the threshold and able to carry P0_Hz; not hardness-limited
    assert!(hertz_limit_applies(1e-9, 2.0, 1e-4));
    assert!(hertz_limit_applies(4e-8, f64::INFINITY, 1e-4));
    assert!(!hertz_limit_applies(5e-8, f64::INFINITY, 1e-4));
    assert!(!hertz_limit_applies(1e-12, 1.0, 1e-4));
    assert!(!hertz_limit_applies(1e-9, 2.0, 1e-8));
}
