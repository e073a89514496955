//! Benchmarks of the full numerical model (issue #3): the Table 1 case at three grid
//! sizes with a warm influence-matrix cache (one `Solver` reused, as in a sweep), and the
//! one-off cost of building the influence matrix.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use roughcontact::halfspace::InfluenceMatrix;
use roughcontact::solver::{Problem, Solver, SolverConfig};
use roughcontact::{EquivalentContact, Microhardness};
use std::hint::black_box;

fn table1(hardness: Microhardness) -> Problem {
    let contact = EquivalentContact::new(112.1e9, 0.025, 1.41e-6, Some(0.107)).unwrap();
    Problem::plastic(contact, 50.0, hardness).unwrap()
}

fn solve(c: &mut Criterion) {
    let mut group = c.benchmark_group("table1");
    let vickers = table1(Microhardness::vickers(6.27e9, -0.15).unwrap());
    let constant = table1(Microhardness::constant(3.5e9).unwrap());
    let default = Solver::default();
    group.bench_function("default_grid_local_hardness", |b| {
        b.iter(|| default.solve(black_box(&vickers)).unwrap())
    });
    group.bench_function("default_grid_constant_hardness", |b| {
        b.iter(|| default.solve(black_box(&constant)).unwrap())
    });
    for n in [100, 200, 400, 800] {
        let solver = Solver::new(SolverConfig::default().grid_points(n).unwrap());
        group.bench_with_input(BenchmarkId::new("grid", n), &n, |b, _| {
            b.iter(|| solver.solve(black_box(&vickers)).unwrap())
        });
    }
    group.finish();
}

fn kernel(c: &mut Criterion) {
    let mut group = c.benchmark_group("influence_matrix");
    group.sample_size(10);
    for n in [200, 400] {
        group.bench_with_input(BenchmarkId::new("build", n), &n, |b, &n| {
            b.iter(|| InfluenceMatrix::uniform(black_box(n)))
        });
    }
    group.finish();
}

criterion_group!(benches, solve, kernel);
criterion_main!(benches);
