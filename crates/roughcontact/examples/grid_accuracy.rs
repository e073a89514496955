//! Accuracy and time of the full model's grids against the 1600-ring uniform reference,
//! over the corners of the range (alpha 1e-4..100, tau 5..1e6, E'/H_mic 3..1000) and the
//! Table 1 case: `cargo run --release --example grid_accuracy [-- --accuracy 1e-4]`.
//! Prints one row per case and grid; the README's table comes from it.

use roughcontact::solver::{Problem, Solver, SolverConfig};
use roughcontact::sweep;
use std::time::Instant;

fn time(solver: &Solver, p: &Problem) -> (roughcontact::solver::Solution, f64) {
    let s = solver.solve(p).expect("solves");
    let reps = 20;
    let t = Instant::now();
    for _ in 0..reps {
        std::hint::black_box(solver.solve(p).unwrap());
    }
    (s, t.elapsed().as_secs_f64() / reps as f64)
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let accuracy: f64 = args
        .iter()
        .position(|a| a == "--accuracy")
        .map(|i| args[i + 1].parse().unwrap())
        .unwrap_or(1e-4);
    let quick = args.iter().any(|a| a == "--quick");
    let mut cases: Vec<(String, Problem)> = Vec::new();
    let contact = roughcontact::reference::table1::contact();
    cases.push((
        "table1".into(),
        Problem::plastic(contact, 50.0, roughcontact::reference::table1::hardness()).unwrap(),
    ));
    let alphas: &[f64] = if quick {
        &[1e-4, 1.0, 100.0]
    } else {
        &[1e-4, 1e-3, 1e-2, 0.1, 1.0, 10.0, 100.0]
    };
    for c in sweep::grid(alphas, &[5.0, 1e3, 1e6], &[3.0, 30.0, 1000.0]).unwrap() {
        cases.push((
            format!(
                "a={:.0e} t={:.0e} E/H={}",
                c.alpha, c.tau, c.modulus_to_hardness
            ),
            c.problem().unwrap(),
        ));
    }
    let reference = Solver::new(SolverConfig::default().grid_points(1600).unwrap());
    let graded = Solver::new(SolverConfig::default().accuracy(accuracy).unwrap());
    let mut worst = 0.0f64;
    let mut worst_bound = f64::INFINITY;
    println!("case, rings, error_estimate, err_P0, err_aL, time_us");
    for (name, p) in &cases {
        let r = match reference.solve(p) {
            Ok(r) => r,
            Err(e) => {
                println!("{name}: reference fails: {e}");
                continue;
            }
        };
        let (g, t) = match graded.solve(p) {
            Ok(_) => time(&graded, p),
            Err(e) => {
                println!("{name}: graded fails: {e}");
                continue;
            }
        };
        let e0 = (g.max_pressure / r.max_pressure - 1.0).abs();
        let el = (g.macrocontact_radius / r.macrocontact_radius - 1.0).abs();
        let est = g.convergence.error_estimate.unwrap_or(f64::NAN);
        worst = worst.max(e0.max(el));
        worst_bound = worst_bound.min(est / e0.max(el));
        println!(
            "{name}, {}, {est:.1e}, {e0:.1e}, {el:.1e}, {:.0}",
            g.convergence.grid_points,
            t * 1e6
        );
    }
    println!("worst error {worst:.2e}; smallest estimate/error {worst_bound:.2}");
    // uniform grids on three of the cases, for the README's table
    for (name, p) in cases
        .iter()
        .filter(|(n, _)| n == "table1" || n == "a=1e-4 t=1e3 E/H=30" || n == "a=1e2 t=1e3 E/H=30")
    {
        let r = reference.solve(p).unwrap();
        for n in [100, 200, 400] {
            let (u, t) = time(
                &Solver::new(SolverConfig::default().grid_points(n).unwrap()),
                p,
            );
            let e = (u.max_pressure / r.max_pressure - 1.0)
                .abs()
                .max((u.macrocontact_radius / r.macrocontact_radius - 1.0).abs());
            println!("{name}, uniform {n}, {e:.1e}, {:.0} us", t * 1e6);
        }
    }
}
