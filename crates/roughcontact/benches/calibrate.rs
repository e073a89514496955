//! Benchmarks of `calibrate` (issue #30) and `validate calibration` (issue 38, below) on
//! the Table 1 thermal case (full model), on all
//! cores: three parameters (`vickers_c1`, `slope`, the fitted scatter) on ten
//! measurements, the MAP with its Laplace covariance (target under 1 s) and the posterior
//! by the ensemble sampler to converged diagnostics (target under 30 s). The data are the
//! model's own R_j at ten loads from 10 N to 1 kN with 5 % log-normal noise (Python's
//! `random.seed(4)`, `gauss(0, 1)`), written out here so that the benchmark reads no
//! file. The posterior's timing includes its predictive at the data (200 draws); the
//! MAP's has no bands (a Laplace answer with a scatter fitted on ten points is refused).

use criterion::{criterion_group, criterion_main, Criterion};
use roughcontact::case::data::read_calibration_data;
use roughcontact::case::CaseSpec;
use roughcontact::params::FrontEnd;
use roughcontact::solver::Solver;
use roughcontact::study::calibrate::{calibrate, CalibrationOptions};
use std::hint::black_box;

const TABLE1: &str = r#"
radius = "25mm"
roughness = "1.41um"
slope = 0.107
modulus = "112.1GPa"
vickers_c1 = "6.27GPa"
vickers_c2 = -0.15
conductivity = "16.6W/mK"
body_radius = "12.5mm"
load = "50N"
"#;

const DATA: &str = "load [N],joint_resistance [K/W]
10,293.48
16.68,211.95
27.83,149.47
46.42,120.05
77.43,98.929
129.2,79.5
215.4,70.845
359.4,53.371
599.5,47.921
1000,39.507
";

fn bench(c: &mut Criterion) {
    let solver = Solver::default();
    let case = CaseSpec::from_toml(TABLE1, "bench").unwrap();
    let data = read_calibration_data(DATA).unwrap();
    let fits: Vec<(String, String)> = [
        ("vickers_c1", "uniform:2GPa:12GPa"),
        ("slope", "lognormal:0.107:0.015"),
        ("scatter", "uniform:0.005:0.5"),
    ]
    .iter()
    .map(|(k, p)| (k.to_string(), p.to_string()))
    .collect();
    // the MAP and its Laplace covariance without the bands: with a scatter fitted on ten
    // points a Laplace answer is refused (docs/calibration.md), but it is still what the
    // sampler starts from
    let map_only = CalibrationOptions {
        mcmc: false,
        bands: false,
        ..CalibrationOptions::default()
    };
    let mut group = c.benchmark_group("calibrate");
    group.sample_size(10);
    group.bench_function("three_parameters_ten_points_map_laplace", |b| {
        b.iter(|| {
            calibrate(
                black_box(&case),
                &data,
                &fits,
                FrontEnd::Toml,
                &map_only,
                &solver,
            )
            .unwrap()
        })
    });
    group.bench_function("three_parameters_ten_points_posterior", |b| {
        b.iter(|| {
            let r = calibrate(
                black_box(&case),
                &data,
                &fits,
                FrontEnd::Toml,
                &CalibrationOptions::default(),
                &solver,
            )
            .unwrap();
            assert!(r.sampler.as_ref().is_some_and(|s| s.converged));
            r
        })
    });
    group.finish();
}

/// `validate calibration` on the two shipped files with its defaults (issue 38's targets:
/// under 3 minutes for the sphere-flat file, under 10 s for the flat-flat one).
fn held_out(c: &mut Criterion) {
    use roughcontact::case::data::HeldOutRows;
    use roughcontact::case::data::{
        read_conforming_data, read_thermal_data, CONFORMING_DATA, THERMAL_DATA,
    };
    use roughcontact::study::held_out::{validate_calibration, HeldOutOptions};
    let solver = Solver::default();
    let sphere = read_thermal_data(THERMAL_DATA).unwrap();
    let flat = read_conforming_data(CONFORMING_DATA).unwrap();
    let options = HeldOutOptions::default();
    let mut group = c.benchmark_group("validate_calibration");
    group.sample_size(10);
    group.bench_function("sphere_flat_205", |b| {
        b.iter(|| {
            validate_calibration(
                HeldOutRows::SphereFlat(&sphere),
                "b",
                &options,
                &solver,
                &|| {},
            )
            .unwrap()
        })
    });
    group.bench_function("flat_flat_hegazy_207", |b| {
        b.iter(|| {
            validate_calibration(HeldOutRows::FlatFlat(&flat), "b", &options, &solver, &|| {})
                .unwrap()
        })
    });
    group.finish();
}

criterion_group!(benches, bench, held_out);
criterion_main!(benches);
