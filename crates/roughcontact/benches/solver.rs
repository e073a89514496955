//! Benchmarks of the full numerical model: the Table 1 case at the default accuracy (graded
//! rings to 1e-4 on P0 and a_L) and on uniform grids, near the Hertz limit (alpha = 1e-4,
//! 1e-6), a batch of 10 000 Table 1 variations (`Solver::solve_many`), all with a warm
//! influence-matrix cache (one `Solver` reused, as in a sweep), and the one-off cost of
//! building the influence matrix.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use roughcontact::halfspace::InfluenceMatrix;
use roughcontact::nondim;
use roughcontact::solver::{Problem, Solver, SolverConfig};
use roughcontact::{EquivalentContact, Microhardness};
use std::hint::black_box;

fn table1(hardness: Microhardness) -> Problem {
    let contact = roughcontact::reference::table1::contact();
    Problem::plastic(contact, 50.0, hardness).unwrap()
}

fn solve(c: &mut Criterion) {
    let mut group = c.benchmark_group("table1");
    let vickers = table1(roughcontact::reference::table1::hardness());
    let constant = table1(Microhardness::constant(3.5e9).unwrap());
    let default = Solver::default();
    group.bench_function("default_accuracy_local_hardness", |b| {
        b.iter(|| default.solve(black_box(&vickers)).unwrap())
    });
    group.bench_function("default_accuracy_constant_hardness", |b| {
        b.iter(|| default.solve(black_box(&constant)).unwrap())
    });
    // Jackson-Green summits (20 um, 2000/mm^2, S_y = H*/2.8 = 1.52 GPa): with the law's
    // tables cached (a repeated case), and with a new law each time (its tables built)
    let elastoplastic = |s_y: f64| {
        let contact = roughcontact::reference::table1::contact();
        Problem::elastoplastic(contact, 50.0, 20e-6, 2e9, 0.3, s_y).unwrap()
    };
    let cached = elastoplastic(1.52e9);
    group.bench_function("default_accuracy_elastoplastic", |b| {
        b.iter(|| default.solve(black_box(&cached)).unwrap())
    });
    let mut fresh = 0u64;
    group.bench_function("default_accuracy_elastoplastic_new_law", |b| {
        b.iter(|| {
            fresh += 1;
            let p = elastoplastic(1.52e9 * (1.0 + 1e-12 * fresh as f64));
            default.solve(black_box(&p)).unwrap()
        })
    });
    // Persson's law on Table 1's self-affine spectrum (roll-off 1 mm, Hurst 0.8, the short
    // cutoff from sigma and m): the solve with the law built, and the law's building
    // (the theory's table) with the solve, as a case from scratch
    let persson_case = || {
        roughcontact::CaseSpec::from_toml(
            "load = \"50N\"\nradius = \"25mm\"\nroughness = \"1.41um\"\nslope = 0.107\n\
             modulus = \"112.1GPa\"\nasperity_model = \"persson\"\nrolloff = \"1mm\"",
            "bench",
        )
        .unwrap()
    };
    let persson = persson_case().problem().unwrap();
    group.bench_function("default_accuracy_persson", |b| {
        b.iter(|| default.solve(black_box(&persson)).unwrap())
    });
    let case = persson_case();
    group.bench_function("default_accuracy_persson_with_its_table", |b| {
        b.iter(|| default.solve(&black_box(&case).problem().unwrap()).unwrap())
    });
    for n in [100, 200, 400, 800] {
        let solver = Solver::new(SolverConfig::default().grid_points(n).unwrap());
        group.bench_with_input(BenchmarkId::new("grid", n), &n, |b, _| {
            b.iter(|| solver.solve(black_box(&vickers)).unwrap())
        });
    }
    group.finish();
    // near the Hertz limit (tau = 1000, E'/H = 30, constant hardness), default accuracy
    let mut group = c.benchmark_group("hertz_limit");
    group.sample_size(10);
    for alpha in [1e-4, 1e-6] {
        let (load, rho) = nondim::dimensional_case(alpha, 1e3, 1e-6, 112.1e9);
        let contact = EquivalentContact::new(112.1e9, rho, 1e-6, Some(0.1)).unwrap();
        let p = Problem::plastic(
            contact,
            load,
            Microhardness::constant(112.1e9 / 30.0).unwrap(),
        )
        .unwrap();
        default.solve(&p).unwrap();
        group.bench_with_input(
            BenchmarkId::new("default_accuracy", alpha),
            &alpha,
            |b, _| b.iter(|| default.solve(black_box(&p)).unwrap()),
        );
    }
    group.finish();
    // 10 000 variations of Table 1 (loads 40-60 N) in one call, on all cores
    let mut group = c.benchmark_group("batch");
    group.sample_size(10);
    let contact = roughcontact::reference::table1::contact();
    let h = roughcontact::reference::table1::hardness();
    let problems: Vec<Problem> = (0..10_000)
        .map(|i| Problem::plastic(contact.clone(), 40.0 + 20.0 * i as f64 / 1e4, h).unwrap())
        .collect();
    group.bench_function("table1_variations_10000", |b| {
        b.iter(|| default.solve_many(black_box(&problems)))
    });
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

/// The whole thermal model of `examples/table1-thermal.toml` from its case: the vacuum
/// joint, the gaps filled with a 0.2 W/(m K) grease, air at 1 atm (the gas's integral
/// form) for scale, both bodies coated with 5 um of silver, and unloaded from 500 N in a
/// vacuum and in air.
fn thermal(c: &mut Criterion) {
    let mut group = c.benchmark_group("thermal");
    let base = include_str!("../../../examples/table1-thermal.toml");
    let solver = Solver::default();
    for (name, extra) in [
        ("table1_vacuum", ""),
        (
            "table1_grease",
            "gap_fill = \"grease\"\nfill_conductivity = 0.2\n",
        ),
        (
            "table1_air",
            "gas = \"air\"\ngas_pressure = \"1atm\"\ntemperature = 300\naccommodation = 0.8\n",
        ),
    ] {
        let case = roughcontact::CaseSpec::from_toml(&format!("{base}\n{extra}"), "bench").unwrap();
        group.bench_function(name, |b| {
            b.iter(|| roughcontact::report::thermal(black_box(&case), &solver).unwrap())
        });
    }
    // both bodies plated with 5 um of silver (examples/table1-thermal-coated.toml)
    let coated = include_str!("../../../examples/table1-thermal-coated.toml");
    let case = roughcontact::CaseSpec::from_toml(coated, "bench").unwrap();
    group.bench_function("table1_silver", |b| {
        b.iter(|| roughcontact::report::thermal(black_box(&case), &solver).unwrap())
    });
    // loaded to 500 N (ten times its load), then unloaded to 50 N
    let base = include_str!("../../../examples/table1-thermal.toml");
    let unloaded = format!("{base}\nunload_from = \"500N\"\n");
    let case = roughcontact::CaseSpec::from_toml(&unloaded, "bench").unwrap();
    group.bench_function("table1_unloaded", |b| {
        b.iter(|| roughcontact::report::thermal(black_box(&case), &solver).unwrap())
    });
    // the same unloading in air at 1 atm (the flattened surface's gaps), beside table1_air
    let air = "gas = \"air\"\ngas_pressure = \"1atm\"\ntemperature = 300\naccommodation = 0.8\n";
    let case = roughcontact::CaseSpec::from_toml(&format!("{unloaded}{air}"), "bench").unwrap();
    group.bench_function("table1_unloaded_air", |b| {
        b.iter(|| roughcontact::report::thermal(black_box(&case), &solver).unwrap())
    });
    group.finish();
}

criterion_group!(benches, solve, kernel, thermal);
criterion_main!(benches);
