use super::*;
use roughcontact_core::params::Param;

fn factor(p: Param, d: Distribution) -> Factor {
    Factor::input(Key::effective(p), d).unwrap()
}

fn linear_plan(sampling: Sampling, seed: u64, samples: u64) -> Plan {
    Plan::new(
        vec![
            factor(Param::Load, Distribution::normal("x", 50.0, 5.0).unwrap()),
            factor(
                Param::Modulus,
                Distribution::uniform("x", 100e9, 120e9).unwrap(),
            ),
            factor(
                Param::VickersC2,
                Distribution::triangular("x", -0.3, -0.15, -0.1).unwrap(),
            ),
        ],
        &[],
        samples,
        sampling,
        seed,
        Sensitivity::None,
    )
    .unwrap()
}

// y = 2 F + 1e-9 E' - 30 c2: mean and variance known exactly
fn linear(x: &[f64]) -> Result<Evaluation, Failure> {
    let mut e = Evaluation::default();
    e.outputs
        .insert("y".into(), 2.0 * x[0] + 1e-9 * x[1] - 30.0 * x[2]);
    Ok(e)
}

const LINEAR_MEAN: f64 = 2.0 * 50.0 + 110.0 - 30.0 * (-0.55 / 3.0);

fn linear_variance() -> f64 {
    let tri = Distribution::triangular("x", -0.3, -0.15, -0.1).unwrap();
    4.0 * 25.0 + 1e-18 * (20e9f64).powi(2) / 12.0 + 900.0 * tri.variance()
}

#[test]
fn linear_function_mean_and_variance_within_their_errors() {
    for sampling in [Sampling::Sobol, Sampling::Random] {
        let plan = linear_plan(sampling, 7, 4096);
        let s = evaluate(
            &plan,
            &(0..plan.rows()).collect::<Vec<_>>(),
            linear,
            &|_| {},
        );
        let a = analyse(&plan, &s, &DEFAULT_PERCENTILES).unwrap();
        let y = &a.outputs["y"];
        assert_eq!(y.count, 4096);
        // within 3 standard errors (the errors are independent-sampling ones, which
        // bound the scrambled Sobol' errors)
        assert!(
            (y.mean - LINEAR_MEAN).abs() < 3.0 * y.mc_error.mean,
            "{sampling}: {} vs {LINEAR_MEAN} +- {}",
            y.mean,
            y.mc_error.mean
        );
        let sd = linear_variance().sqrt();
        assert!(
            (y.std - sd).abs() < 3.0 * y.mc_error.std,
            "{sampling}: {} vs {sd} +- {}",
            y.std,
            y.mc_error.std
        );
    }
}

#[test]
fn random_sampling_errors_are_calibrated() {
    // over 40 seeds of plain Monte Carlo with 256 samples, the mean falls within 2
    // standard errors of the exact mean about 95 % of the time: at least 33 of 40
    // (binomial 5 % tail at n = 40, p = 0.95)
    let within = (0..40)
        .filter(|&seed| {
            let plan = linear_plan(Sampling::Random, seed, 256);
            let s = evaluate(
                &plan,
                &(0..plan.rows()).collect::<Vec<_>>(),
                linear,
                &|_| {},
            );
            let y = analyse(&plan, &s, &[50.0]).unwrap().outputs["y"].clone();
            (y.mean - LINEAR_MEAN).abs() < 2.0 * y.mc_error.mean
        })
        .count();
    assert!(within >= 33, "{within} of 40");
}

#[test]
fn rows_are_pure_functions_of_seed_and_row() {
    let plan = linear_plan(Sampling::Sobol, 3, 64);
    let all = evaluate(&plan, &(0..64).collect::<Vec<_>>(), linear, &|_| {});
    let mut chunks = evaluate(&plan, &(40..64).collect::<Vec<_>>(), linear, &|_| {});
    chunks.extend(evaluate(
        &plan,
        &(0..40).collect::<Vec<_>>(),
        linear,
        &|_| {},
    ));
    let a = analyse(&plan, &all, &[50.0]).unwrap();
    let b = analyse(&plan, &chunks, &[50.0]).unwrap();
    assert_eq!(a.outputs, b.outputs);
    let other = linear_plan(Sampling::Sobol, 4, 64);
    assert_ne!(plan.values(5), other.values(5));
    assert_eq!(
        plan.values(5),
        linear_plan(Sampling::Sobol, 3, 64).values(5)
    );
    // missing and repeated rows are refused
    assert!(analyse(&plan, &all[1..], &[50.0]).is_err());
    let mut twice = all.clone();
    twice.push(all[0].clone());
    assert!(analyse(&plan, &twice, &[50.0]).is_err());
}

#[test]
fn samples_rounded_and_refused() {
    let plan = linear_plan(Sampling::Sobol, 0, 1000);
    assert_eq!(plan.samples(), 1024);
    assert_eq!(plan.diagnostics()[0].code(), "samples_rounded");
    assert_eq!(linear_plan(Sampling::Random, 0, 1000).samples(), 1000);
    let f = vec![factor(
        Param::Load,
        Distribution::normal("x", 50.0, 5.0).unwrap(),
    )];
    for (n, sampling) in [(8, Sampling::Sobol), (70_000, Sampling::Sobol)] {
        let e = Plan::new(f.clone(), &[], n, sampling, 0, Sensitivity::None)
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("samples"), "{e}");
    }
    // the memory bound: 65536 Sobol' samples of 30 inputs with sensitivity
    let many: Vec<Factor> = (0..30)
        .map(|_| factor(Param::Load, Distribution::normal("x", 50.0, 5.0).unwrap()))
        .collect();
    let e = Plan::new(many, &[], 65536, Sampling::Sobol, 0, Sensitivity::Sobol)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("model evaluations") && e.contains("fewer samples"),
        "{e}"
    );
    let e = Plan::new(vec![], &[], 64, Sampling::Sobol, 0, Sensitivity::None).unwrap_err();
    assert!(e.to_string().contains("at least one input"), "{e}");
}

#[test]
fn failures_are_counted_by_cause() {
    let plan = linear_plan(Sampling::Sobol, 1, 256);
    let model = |x: &[f64]| -> Result<Evaluation, Failure> {
        if x[0] > 55.0 {
            Err(Failure {
                cause: "not_converged".into(),
                message: "too much".into(),
            })
        } else {
            linear(x)
        }
    };
    let s = evaluate(&plan, &(0..plan.rows()).collect::<Vec<_>>(), model, &|_| {});
    let expected = s.iter().filter(|s| s.inputs["load"] > 55.0).count();
    assert!(expected > 20);
    let a = analyse(&plan, &s, &[50.0]).unwrap();
    assert_eq!(a.failed.count, expected);
    assert_eq!(a.failed.causes.len(), 1);
    assert_eq!(a.failed.causes[0].count, expected);
    assert_eq!(a.outputs["y"].count, 256 - expected);
    assert!(a
        .diagnostics
        .typed()
        .iter()
        .any(|d| d.code() == "samples_failed"));
}

#[test]
fn correlated_inputs_have_the_asked_normal_score_correlation() {
    let f = vec![
        factor(Param::Load, Distribution::normal("x", 50.0, 5.0).unwrap()),
        factor(
            Param::Modulus,
            Distribution::normal("x", 1e11, 1e10).unwrap(),
        ),
    ];
    let plan = Plan::new(
        f,
        &[(0, 1, 0.6)],
        4096,
        Sampling::Sobol,
        0,
        Sensitivity::None,
    )
    .unwrap();
    let x: Vec<Vec<f64>> = (0..plan.rows()).map(|r| plan.values(r)).collect();
    let n = x.len() as f64;
    let m = |k: usize| x.iter().map(|v| v[k]).sum::<f64>() / n;
    let (m0, m1) = (m(0), m(1));
    let cov = x.iter().map(|v| (v[0] - m0) * (v[1] - m1)).sum::<f64>() / n;
    let s = |k: usize, mk: f64| (x.iter().map(|v| (v[k] - mk).powi(2)).sum::<f64>() / n).sqrt();
    let rho = cov / (s(0, m0) * s(1, m1));
    // normal marginals: the copula's correlation is the Pearson one; 4096 points give
    // it to about (1 - rho^2)/sqrt(n) = 0.01
    assert!((rho - 0.6).abs() < 0.03, "{rho}");
    let f = vec![
        factor(Param::Load, Distribution::normal("x", 50.0, 5.0).unwrap()),
        factor(
            Param::Modulus,
            Distribution::normal("x", 1e11, 1e10).unwrap(),
        ),
        factor(
            Param::VickersC1,
            Distribution::normal("x", 6e9, 1e8).unwrap(),
        ),
    ];
    // rho12 = rho13 = 0.9 and rho23 = -0.9 contradict each other
    let e = Plan::new(
        f,
        &[(0, 1, 0.9), (0, 2, 0.9), (1, 2, -0.9)],
        64,
        Sampling::Sobol,
        0,
        Sensitivity::None,
    )
    .unwrap_err();
    assert!(e.to_string().contains("positive definite"), "{e}");
}

/// Ishigami: y = sin x1 + a sin^2 x2 + b x3^4 sin x1, x_i uniform on (-pi, pi).
fn ishigami(x: &[f64]) -> Result<Evaluation, Failure> {
    let (a, b) = (7.0, 0.1);
    let mut e = Evaluation::default();
    e.outputs.insert(
        "y".into(),
        x[0].sin() + a * x[1].sin().powi(2) + b * x[2].powi(4) * x[0].sin(),
    );
    Ok(e)
}

#[test]
fn ishigami_indices_within_their_confidence_of_the_analytic_values() {
    use std::f64::consts::PI;
    let (a, b) = (7.0f64, 0.1f64);
    // analytic values (Ishigami and Homma 1990; Sobol' and Levitan 1999)
    let v1 = 0.5 * (1.0 + b * PI.powi(4) / 5.0).powi(2);
    let v2 = a * a / 8.0;
    let v13 = b * b * PI.powi(8) * (1.0 / 18.0 - 1.0 / 50.0);
    let v = v1 + v2 + v13;
    let first = [v1 / v, v2 / v, 0.0];
    let total = [(v1 + v13) / v, v2 / v, v13 / v];
    // any parameter with a positive support serves: the values are set by the
    // distribution (uniform on (-pi, pi) shifted is not needed: VickersC2 has a
    // bounded support, so use unbounded-support keys)
    let u = || Distribution::uniform("x", -PI, PI).unwrap();
    let f = vec![
        Factor {
            name: "x1".into(),
            distribution: Truncated::new("x1".into(), u(), unbounded()).unwrap(),
            support: unbounded(),
        },
        Factor {
            name: "x2".into(),
            distribution: Truncated::new("x2".into(), u(), unbounded()).unwrap(),
            support: unbounded(),
        },
        Factor {
            name: "x3".into(),
            distribution: Truncated::new("x3".into(), u(), unbounded()).unwrap(),
            support: unbounded(),
        },
    ];
    let plan = Plan::new(f, &[], 4096, Sampling::Sobol, 11, Sensitivity::Sobol).unwrap();
    assert_eq!(plan.rows(), 4096 * 5);
    let s = evaluate(
        &plan,
        &(0..plan.rows()).collect::<Vec<_>>(),
        ishigami,
        &|_| {},
    );
    let an = analyse(&plan, &s, &[50.0]).unwrap();
    let ix = an.sensitivity.unwrap()["y"].clone().unwrap();
    for (k, name) in ["x1", "x2", "x3"].iter().enumerate() {
        let i = ix[*name];
        // within the 95 % confidence interval
        assert!(
            (i.first_order - first[k]).abs() < i.first_order_conf,
            "{name}: S = {} +- {} vs {}",
            i.first_order,
            i.first_order_conf,
            first[k]
        );
        assert!(
            (i.total - total[k]).abs() < i.total_conf,
            "{name}: ST = {} +- {} vs {}",
            i.total,
            i.total_conf,
            total[k]
        );
        assert!(i.first_order_conf > 0.0 && i.first_order_conf < 0.1);
    }
}

fn unbounded() -> Support {
    Support::between(f64::NEG_INFINITY, false, f64::INFINITY, false)
}
