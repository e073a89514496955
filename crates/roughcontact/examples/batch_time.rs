//! Times `Solver::solve_many` on 10 000 variations of the Table 1 case (loads 40-60 N)
//! against one-by-one solves: `cargo run --release --example batch_time`.
use roughcontact::solver::{Problem, Solver};
use std::time::Instant;
fn main() {
    let n = 10_000;
    let contact = roughcontact::reference::table1::contact();
    let h = roughcontact::reference::table1::hardness();
    let problems: Vec<Problem> = (0..n)
        .map(|i| Problem::plastic(contact.clone(), 40.0 + 20.0 * i as f64 / n as f64, h).unwrap())
        .collect();
    let s = Solver::default();
    s.solve(&problems[0]).unwrap();
    let t = Instant::now();
    let many = s.solve_many(&problems);
    let tm = t.elapsed().as_secs_f64();
    let t = Instant::now();
    let single: Vec<_> = problems.iter().map(|p| s.solve(p)).collect();
    let ts = t.elapsed().as_secs_f64();
    let passes: usize = many
        .iter()
        .map(|r| r.as_ref().unwrap().convergence.passes)
        .sum();
    let passes1: usize = single
        .iter()
        .map(|r| r.as_ref().unwrap().convergence.passes)
        .sum();
    let mut hist = std::collections::BTreeMap::new();
    for r in &single {
        *hist
            .entry(r.as_ref().unwrap().convergence.grid_points)
            .or_insert(0) += 1;
    }
    println!("rings: {hist:?}");
    println!(
        "solve_many {tm:.3} s ({} threads, {:.2} passes per case); one by one {ts:.3} s ({:.2} passes per case)",
        rayon::current_num_threads(),
        passes as f64 / n as f64,
        passes1 as f64 / n as f64
    );
}
