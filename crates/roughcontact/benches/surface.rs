//! Benchmarks of `surface` on long traces (issue "Nothing it writes replaces what it
//! should not, and every request ends": it was quadratic in the trace's length): a random
//! walk (the most correlated profile: its autocorrelation crosses zero at a quarter of the
//! trace) of 1e5 and 2e6 points at 0.5 um, line form removed, without a filter and with
//! the Gaussian filter at a third of the length.

use criterion::{criterion_group, criterion_main, Criterion};
use roughcontact::trace::{analyse, Form, Trace};
use std::hint::black_box;

fn walk(n: usize) -> Trace {
    let mut state: u64 = 0x9E37_79B9_7F4A_7C15;
    let mut z = 0.0;
    let zs: Vec<f64> = (0..n)
        .map(|_| {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            z += ((state >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 1e-6;
            z
        })
        .collect();
    let xs: Vec<f64> = (0..n).map(|i| i as f64 * 0.5e-6).collect();
    Trace::new(xs, zs).unwrap()
}

fn surface(c: &mut Criterion) {
    let mut group = c.benchmark_group("surface");
    group.sample_size(10);
    for n in [100_000usize, 2_000_000] {
        let t = walk(n);
        let length = (n - 1) as f64 * 0.5e-6;
        group.bench_function(format!("walk_{n}"), |b| {
            b.iter(|| black_box(analyse(&t, Form::Line, 1, None).unwrap()))
        });
        group.bench_function(format!("walk_{n}_cutoff_third"), |b| {
            b.iter(|| black_box(analyse(&t, Form::Line, 1, Some(length / 3.1)).unwrap()))
        });
    }
    group.finish();
}

criterion_group!(benches, surface);
criterion_main!(benches);
