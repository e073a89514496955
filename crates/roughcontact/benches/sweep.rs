//! Benchmarks of the parametric study (issue #9): the paper's 9 x 6 grid (alpha 0.01-100,
//! tau 50-80000, logarithmic, E'/H_mic = 30) and 1000 cases, on all cores (rayon), one
//! `Solver` reused (warm influence-matrix cache, as `roughcontact sweep` runs).

use criterion::{criterion_group, criterion_main, Criterion};
use roughcontact::solver::Solver;
use roughcontact::sweep;
use std::hint::black_box;

fn log_range(a: f64, b: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| (a.ln() + (b.ln() - a.ln()) * i as f64 / (n - 1) as f64).exp())
        .collect()
}

fn sweeps(c: &mut Criterion) {
    let solver = Solver::default();
    let paper = sweep::grid(
        &log_range(0.01, 100.0, 9),
        &log_range(50.0, 80_000.0, 6),
        &[30.0],
    )
    .unwrap();
    let paper: Vec<_> = paper.iter().map(|c| c.problem().unwrap()).collect();
    let big = sweep::grid(
        &log_range(0.01, 100.0, 25),
        &log_range(50.0, 80_000.0, 10),
        &[10.0, 30.0, 100.0, 300.0],
    )
    .unwrap();
    let big: Vec<_> = big.iter().map(|c| c.problem().unwrap()).collect();
    sweep::run_collect(&solver, &paper); // warm the cache
    let mut group = c.benchmark_group("sweep");
    group.sample_size(10);
    group.bench_function("paper_grid_9x6", |b| {
        b.iter(|| sweep::run_collect(&solver, black_box(&paper)))
    });
    group.bench_function("1000_cases", |b| {
        b.iter(|| sweep::run_collect(&solver, black_box(&big)))
    });
    group.finish();
}

criterion_group!(benches, sweeps);
criterion_main!(benches);
