//! Benchmarks of the deterministic boundary-element simulation (issue #18): one plastic
//! rough-sphere solve of the Table 1 case (H = 3 GPa, sigma 1.41 um, m 0.107) on 256^2
//! pixels of 7.8 um and on 512^2 pixels of 3.9 um over 2 mm (surface generation included,
//! the half-space built once as the ensemble does), and the 40-seed 256^2 ensemble end to
//! end (surfaces, solves on both cores, radial averages, the full model beside it).

use criterion::{criterion_group, criterion_main, Criterion};
use roughcontact::bem::contact;
use roughcontact::bem::elastic::HalfSpace;
use roughcontact::bem::fft2::Fft2;
use roughcontact::bem::surface::{generate, spectrum_for, SpectrumSpec};
use roughcontact::case::CaseSpec;
use roughcontact::study;
use roughcontact::Solver;
use std::hint::black_box;

fn one_solve(n: usize) -> impl FnMut() -> contact::Contact {
    let d = 2e-3 / n as f64;
    let spec = SpectrumSpec {
        roughness: 1.41e-6,
        slope: 0.107,
        hurst: 0.8,
        rolloff: None,
    };
    let q = spectrum_for(&spec, n, d).unwrap();
    let hs = HalfSpace::new(n, d, 112.1e9);
    let fft = Fft2::new(n);
    let sphere = roughcontact::bem::sphere_separation(n, d, 0.025);
    move || {
        let s = generate(&spec, q, n, d, &fft, 1);
        let h: Vec<f64> = sphere.iter().zip(&s.heights).map(|(a, z)| a - z).collect();
        contact::solve(&hs, &h, 50.0, Some(3e9)).unwrap()
    }
}

fn bem(c: &mut Criterion) {
    let mut group = c.benchmark_group("bem");
    group.sample_size(10);
    let mut s256 = one_solve(256);
    group.bench_function("table1_plastic_256", |b| b.iter(|| black_box(s256())));
    let mut s512 = one_solve(512);
    group.bench_function("table1_plastic_512", |b| b.iter(|| black_box(s512())));
    let case = CaseSpec::from_toml(
        "load = \"50N\"\nradius = \"25mm\"\nroughness = \"1.41um\"\nslope = 0.107\n\
         modulus = \"112.1GPa\"\nhardness = \"3GPa\"\ngrid = 256\nwindow = \"2mm\"\nseeds = 40",
        "bench",
    )
    .unwrap();
    let solver = Solver::default();
    group.bench_function("table1_ensemble_40_seeds_256", |b| {
        b.iter(|| study::deterministic(black_box(&case), &solver).unwrap())
    });
    group.finish();
}

criterion_group!(benches, bem);
criterion_main!(benches);
