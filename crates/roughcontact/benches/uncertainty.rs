//! Benchmarks of uncertainty runs (issue #16) on the Table 1 thermal case, on all cores:
//! 4096 Sobol' samples of the full thermal model (three inputs varied; target under 5 s
//! on the 2-core machine), and first-order and total Sobol' indices of six inputs
//! (4096 base samples, 4096 x 8 = 32768 evaluations; target under 30 s). The time
//! includes planning (one nominal evaluation) and the statistics.

use criterion::{criterion_group, criterion_main, Criterion};
use roughcontact::case::CaseSpec;
use roughcontact::params::{FrontEnd, Key};
use roughcontact::solver::Solver;
use roughcontact::study;
use std::hint::black_box;

const TABLE1: &str = r#"
load = "50N"
radius = "25mm"
roughness = "1.41um"
slope = 0.107
modulus = "112.1GPa"
vickers_c1 = "6.27GPa"
vickers_c2 = -0.15
conductivity = "16.6W/mK"
samples = 4096
"#;

fn vary(list: &[(&str, &str)]) -> Vec<(Key, String)> {
    list.iter()
        .map(|(k, d)| (Key::parse(k, FrontEnd::Toml).unwrap(), d.to_string()))
        .collect()
}

fn uncertainty(c: &mut Criterion) {
    let solver = Solver::default();
    let case = CaseSpec::from_toml(TABLE1, "bench").unwrap();
    let three = vary(&[
        ("roughness", "10%"),
        ("slope", "normal:0.107:0.015"),
        ("vickers_c1", "uniform:5GPa:7GPa"),
    ]);
    let six = vary(&[
        ("roughness", "10%"),
        ("slope", "normal:0.107:0.015"),
        ("vickers_c1", "uniform:5GPa:7GPa"),
        ("vickers_c2", "uniform:-0.2:-0.1"),
        ("modulus", "5%"),
        ("conductivity", "lognormal:16.6W/mK:7%"),
    ]);
    let mut sensitivity = case.clone();
    sensitivity
        .set_input(
            Key::parse("sensitivity", FrontEnd::Toml).unwrap(),
            roughcontact::case::Input::Text("sobol"),
            roughcontact::case::Origin::Program,
        )
        .unwrap();
    let p = [5.0, 50.0, 95.0];
    let mut group = c.benchmark_group("uncertainty");
    group.sample_size(10);
    group.bench_function("table1_thermal_4096_samples", |b| {
        b.iter(|| study::uncertainty(black_box(&case), &three, &[], &p, &solver).unwrap())
    });
    group.bench_function("table1_thermal_sobol_indices_6_inputs_4096", |b| {
        b.iter(|| study::uncertainty(black_box(&sensitivity), &six, &[], &p, &solver).unwrap())
    });
    group.finish();
}

criterion_group!(benches, uncertainty);
criterion_main!(benches);
