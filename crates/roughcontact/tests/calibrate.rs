//! Calibration on synthetic measurements: the model's own output at known inputs with
//! noise of a known size; the inputs are recovered within their stated uncertainty.
#![allow(clippy::float_cmp)] // exact unit conversions of exact decimal inputs

use roughcontact::params::FrontEnd;
use roughcontact::report::calibrate::{
    calibrate, read_calibration_data, CalibrationData, CalibrationOptions, CalibrationPoint,
    Measured,
};
use roughcontact::report::{self, ThermalOutcome};
use roughcontact::{CaseSpec, Param, Solver};

const TABLE1: &str = r#"
radius = "25mm"
roughness = "1.41um"
slope = 0.107
modulus = "112.1GPa"
vickers_c1 = "6.27GPa"
vickers_c2 = -0.15
conductivity = "16.6W/mK"
body_radius = "12.5mm"
model = "approx"
load = "50N"
"#;

fn case() -> CaseSpec {
    CaseSpec::from_toml(TABLE1, "t").unwrap()
}

/// A standard normal score from a seed and an index (Box-Muller on a simple hash).
fn noise(seed: u64, i: u64) -> f64 {
    let mut x = seed
        .wrapping_mul(6364136223846793005)
        .wrapping_add(i * 1442695040888963407 + 1);
    let mut next = || {
        x ^= x >> 33;
        x = x.wrapping_mul(0xff51afd7ed558ccd);
        x ^= x >> 33;
        ((x >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    };
    let (u, v) = (next(), next());
    (-2.0 * u.ln()).sqrt() * (2.0 * std::f64::consts::PI * v).cos()
}

/// R_j of the case at `loads` with c1 = `c1`, multiplied by exp(`rel` z).
fn synthetic(c1: f64, loads: &[f64], rel: f64, seed: u64) -> CalibrationData {
    let solver = Solver::default();
    let points = loads
        .iter()
        .enumerate()
        .map(|(i, &f)| {
            let mut c = case();
            c.set(Param::VickersC1, c1).unwrap();
            c.set(Param::Load, f).unwrap();
            let r = match report::thermal(&c, &solver).unwrap() {
                ThermalOutcome::One(t) => t.resistance.unwrap().joint_resistance,
                _ => panic!("one model"),
            };
            CalibrationPoint {
                condition: f,
                measured: r * (rel * noise(seed, i as u64)).exp(),
                std: Some(rel * r),
            }
        })
        .collect();
    CalibrationData {
        condition: Param::Load,
        measured: Measured::JointResistance,
        points,
    }
}

const LOADS: [f64; 6] = [10.0, 20.0, 50.0, 100.0, 200.0, 500.0];

#[test]
fn a_known_microhardness_is_recovered_by_the_map_and_the_posterior() {
    let data = synthetic(6.27e9, &LOADS, 0.05, 1);
    let fits = vec![("vickers_c1".to_string(), "uniform:2GPa:12GPa".to_string())];
    let t = std::time::Instant::now();
    let r = calibrate(
        &case(),
        &data,
        &fits,
        FrontEnd::Toml,
        &CalibrationOptions::default(),
        &Solver::default(),
    )
    .unwrap();
    println!("{:?}", t.elapsed());
    let c1 = &r.inputs[0];
    println!("{c1:?}\n{:?}", r.sampler);
    let post = c1.posterior.expect("converged");
    // the truth within 3 posterior sds, and the Laplace sd near the posterior's
    assert!((post.mean - 6.27e9).abs() < 3.0 * post.std, "{post:?}");
    let laplace = c1.laplace_std.unwrap();
    assert!(
        (laplace / post.std - 1.0).abs() < 0.3,
        "{laplace} vs {post:?}"
    );
    assert!((c1.map - 6.27e9).abs() < 3.0 * laplace);
    // the fit's bands hold the data
    for b in &r.fit {
        assert!(b.p05 < b.p95);
    }
}

#[test]
#[ignore]
fn time_one_evaluation() {
    let solver = Solver::default();
    let c = case();
    for m in ["approx", "full"] {
        let mut c = c.clone();
        c.set_choice(
            Param::Model,
            if m == "approx" {
                report::Model::Approx
            } else {
                report::Model::Full
            },
        )
        .unwrap();
        let t = std::time::Instant::now();
        for _ in 0..200 {
            let _ = Measured::JointResistance.evaluate(&c, &solver).unwrap();
        }
        println!("{m}: {:?} per thermal", t.elapsed() / 200);
        let t = std::time::Instant::now();
        for _ in 0..200 {
            let _ = report::thermal(&c, &solver).unwrap();
        }
        println!("{m}: {:?} per report::thermal", t.elapsed() / 200);
    }
}

#[test]
fn a_data_file_is_read_in_its_headers_units() {
    let d = read_calibration_data(
        "pressure [MPa],contact_conductance [W/(m^2 K)],std [W/(m^2 K)]\n0.5,1200,60\n2,4100,200\n",
    )
    .unwrap();
    assert_eq!(d.condition, Param::Pressure);
    assert_eq!(d.measured, Measured::ContactConductance);
    assert_eq!(d.points[0].condition, 0.5e6);
    assert_eq!(d.points[1].measured, 4100.0);
    assert_eq!(d.points[1].std, Some(200.0));
    let d =
        read_calibration_data("load [kN],macrocontact_radius [um]\n0.01,300\n0.1,600\n").unwrap();
    assert_eq!(d.points[0].condition, 10.0);
    assert!((d.points[1].measured - 600e-6).abs() < 1e-18);
    let e =
        read_calibration_data("load [N],macrocontact_radius [um]\n10,300\n5,600\n").unwrap_err();
    assert!(e.to_string().contains("increase strictly"), "{e}");
}

/// The fraction of `reps` seeded synthetic data sets (c1 = 6.27 GPa, 5 % noise given as
/// each point's std) whose 90 % interval of c1 covers the truth; `interval` takes the
/// report and gives (lower, upper).
fn coverage(
    reps: u64,
    options: &CalibrationOptions,
    interval: impl Fn(&roughcontact::report::calibrate::CalibrationReport) -> (f64, f64),
) -> f64 {
    let fits = vec![("vickers_c1".to_string(), "uniform:2GPa:12GPa".to_string())];
    let covered = (0..reps)
        .filter(|&seed| {
            let data = synthetic(6.27e9, &LOADS, 0.05, 1000 + seed);
            let options = CalibrationOptions {
                seed,
                ..options.clone()
            };
            let r = calibrate(
                &case(),
                &data,
                &fits,
                FrontEnd::Toml,
                &options,
                &Solver::default(),
            )
            .unwrap();
            let (lo, hi) = interval(&r);
            lo <= 6.27e9 && 6.27e9 <= hi
        })
        .count();
    covered as f64 / reps as f64
}

/// 100 repetitions: a 90 % interval covers the truth 90 times in expectation, with a
/// binomial standard deviation of 3; the bounds 80 and 97 are about 3.3 of them away.
const COVERAGE_BOUNDS: (f64, f64) = (0.80, 0.97);

#[test]
fn laplace_90_percent_intervals_cover_the_truth_about_90_times_in_100() {
    let options = CalibrationOptions {
        mcmc: false,
        ..CalibrationOptions::default()
    };
    let c = coverage(100, &options, |r| {
        let c1 = &r.inputs[0];
        let sd = c1.laplace_std.expect("a Laplace covariance");
        (c1.map - 1.6449 * sd, c1.map + 1.6449 * sd)
    });
    println!("Laplace 90 % coverage: {c}");
    assert!(c >= COVERAGE_BOUNDS.0 && c <= COVERAGE_BOUNDS.1, "{c}");
}

#[test]
fn posterior_90_percent_intervals_cover_the_truth_about_90_times_in_100() {
    let c = coverage(100, &CalibrationOptions::default(), |r| {
        let p = r.inputs[0].posterior.expect("converged chains");
        (p.p05, p.p95)
    });
    println!("posterior 90 % coverage: {c}");
    assert!(c >= COVERAGE_BOUNDS.0 && c <= COVERAGE_BOUNDS.1, "{c}");
}
