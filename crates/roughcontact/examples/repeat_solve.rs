//! Solves one benchmark case N times with one `Solver` (after one warm-up solve), for
//! instruction counts that do not depend on the machine's load:
//! `cargo run --release --example repeat_solve -- CASE N`, CASE one of `table1` (local
//! hardness), `hertz-1e-4`, `hertz-1e-6` (tau 1e3, E'/H 30, constant hardness, as in the
//! `solver` benchmark), `study` (the paper's 9 x 6 study, E'/H 30, one case after the
//! other), or the whole thermal model of `examples/table1-thermal.toml` from its case
//! (`thermal`: the vacuum joint; `thermal-air`: air at 1 atm, 300 K, accommodation 0.8;
//! `thermal-grease`: the gaps filled with a 0.2 W/(m K) grease; `thermal-silver`: both
//! bodies coated with 5 um of silver, `examples/table1-thermal-coated.toml`;
//! `thermal-unloaded`: loaded to 500 N, ten times its load, then unloaded to 50 N).
//! `scripts/instructions.sh` runs it under callgrind.
use roughcontact::nondim;
use roughcontact::solver::{Problem, Solver};
use roughcontact::sweep;
use roughcontact::{EquivalentContact, Microhardness};
use std::hint::black_box;

fn log_range(a: f64, b: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| (a.ln() + (b.ln() - a.ln()) * i as f64 / (n - 1) as f64).exp())
        .collect()
}

fn hertz(alpha: f64) -> Problem {
    let (load, rho) = nondim::dimensional_case(alpha, 1e3, 1e-6, 112.1e9);
    let contact = EquivalentContact::new(112.1e9, rho, 1e-6, Some(0.1)).unwrap();
    let hardness = Microhardness::constant(112.1e9 / 30.0).unwrap();
    Problem::plastic(contact, load, hardness).unwrap()
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let usage = "usage: repeat_solve table1|table1-elastoplastic|hertz-1e-4|hertz-1e-6|study|thermal|thermal-air|thermal-grease|thermal-silver|thermal-unloaded|thermal-unloaded-air N";
    let (Some(name), Some(n)) = (
        args.get(1),
        args.get(2).and_then(|n| n.parse::<usize>().ok()),
    ) else {
        eprintln!("{usage}");
        std::process::exit(2);
    };
    let thermal = match name.as_str() {
        "thermal" => Some(""),
        "thermal-air" => {
            Some("gas = \"air\"\ngas_pressure = \"1atm\"\ntemperature = 300\naccommodation = 0.8\n")
        }
        "thermal-grease" => Some("gap_fill = \"grease\"\nfill_conductivity = 0.2\n"),
        "thermal-unloaded" => Some("unload_from = \"500N\"\n"),
        "thermal-unloaded-air" => Some(
            "unload_from = \"500N\"\ngas = \"air\"\ngas_pressure = \"1atm\"\ntemperature = 300\naccommodation = 0.8\n",
        ),
        _ => None,
    };
    let coated = include_str!("../../../examples/table1-thermal-coated.toml");
    let thermal = thermal.map(|extra| {
        let base = include_str!("../../../examples/table1-thermal.toml");
        format!("{base}\n{extra}")
    });
    let thermal = thermal.or((name == "thermal-silver").then(|| coated.to_string()));
    if let Some(toml) = thermal {
        let case = roughcontact::CaseSpec::from_toml(&toml, "bench").unwrap();
        let solver = Solver::default();
        roughcontact::report::thermal(&case, &solver).unwrap();
        for _ in 0..n {
            black_box(roughcontact::report::thermal(black_box(&case), &solver).unwrap());
        }
        return;
    }
    let problems = match name.as_str() {
        "table1" => {
            let contact = roughcontact::reference::table1::contact();
            let hardness = roughcontact::reference::table1::hardness();
            vec![Problem::plastic(contact, 50.0, hardness).unwrap()]
        }
        "table1-elastoplastic" => {
            let contact = roughcontact::reference::table1::contact();
            vec![Problem::elastoplastic(contact, 50.0, 20e-6, 2e9, 0.3, 1.52e9).unwrap()]
        }
        "hertz-1e-4" => vec![hertz(1e-4)],
        "hertz-1e-6" => vec![hertz(1e-6)],
        "study" => sweep::grid(
            &log_range(0.01, 100.0, 9),
            &log_range(50.0, 80_000.0, 6),
            &[30.0],
        )
        .unwrap()
        .iter()
        .map(|c| c.problem().unwrap())
        .collect(),
        _ => {
            eprintln!("{usage}");
            std::process::exit(2);
        }
    };
    let solver = Solver::default();
    for p in &problems {
        solver.solve(p).unwrap();
    }
    for _ in 0..n {
        for p in &problems {
            black_box(solver.solve(black_box(p)).unwrap());
        }
    }
}
