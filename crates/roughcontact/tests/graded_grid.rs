//! Graded grids and the accuracy target (the full model's default): against uniform
//! reference grids at the corners of the range, the error estimate against the true
//! error, the exact ring kernel on unequal rings, batches and warm starts.

use roughcontact::halfspace::InfluenceMatrix;
use roughcontact::hertz::hertz_displacement;
use roughcontact::solver::{GridKind, GridShape, Problem, Solution, Solver, SolverConfig};

use crate::common;
use common::{table1, E};

/// A dimensionless case with constant hardness H = E'/eh.
fn case(alpha: f64, tau: f64, eh: f64) -> Problem {
    common::case(alpha, tau, eh, false)
}

fn uniform(n: usize) -> Solver {
    Solver::new(SolverConfig::default().grid_points(n).unwrap())
}

fn rel(a: f64, b: f64) -> f64 {
    (a / b - 1.0).abs()
}

/// The larger relative difference of P0 and a_L.
fn diff(a: &Solution, b: &Solution) -> f64 {
    rel(a.max_pressure, b.max_pressure).max(rel(a.macrocontact_radius, b.macrocontact_radius))
}

#[test]
fn default_accuracy_at_the_corners_against_uniform_references() {
    // Reference: 1600 uniform rings (the pre-graded reference), whose own error is bounded
    // by its change from 800 rings (second order: the change is three times its error, so
    // this bound is conservative). The default (accuracy 1e-4) must be within 1e-4 of the
    // converged answer, i.e. of the reference within 1e-4 plus the reference's bound; and
    // the reported estimate must bound the error the same way.
    let (fine, coarse) = (uniform(1600), uniform(800));
    let default = Solver::default();
    let mut cases = vec![("table1".to_string(), table1())];
    for alpha in [1e-4, 100.0] {
        for tau in [5.0, 1e6] {
            for eh in [3.0, 1000.0] {
                cases.push((format!("{alpha:e} {tau:e} {eh}"), case(alpha, tau, eh)));
            }
        }
    }
    cases.push(("1 1e3 30".into(), case(1.0, 1e3, 30.0)));
    for (name, p) in &cases {
        let r = fine.solve(p).unwrap();
        let r_bound = diff(&r, &coarse.solve(p).unwrap());
        let s = default.solve(p).unwrap();
        let err = diff(&s, &r);
        let est = s.convergence.error_estimate.unwrap();
        println!(
            "{name}: {} rings, error {err:.1e}, estimate {est:.1e}, reference bound {r_bound:.1e}",
            s.convergence.grid_points
        );
        assert!(
            err <= 1e-4 + r_bound,
            "{name}: {err} (reference bound {r_bound})"
        );
        assert!(est <= 1e-4, "{name}: {est}");
        assert!(err <= est + r_bound, "{name}: error {err}, estimate {est}");
    }
    // where the uniform reference is itself poor (a saturated centre, tau = 5: bound 9e-4
    // above) the limit is analytic: the pressure is H over the whole contact and falls to
    // zero within a band of about 4 sqrt(2) alpha / a_L' = 6e-5 a_Hz, so the load balance
    // F = pi a^2 H gives a_L' = sqrt(2 / (3 eta)), eta = H / P0_Hz, to the band's 7e-6
    let p = case(1e-4, 5.0, 1000.0);
    let s = default.solve(&p).unwrap();
    let eta = E / 1000.0 / p.hertz().max_pressure;
    assert!(rel(s.max_pressure_ratio, eta) < 1e-12);
    let a_sat = (2.0 / (3.0 * eta)).sqrt();
    let err = rel(s.macrocontact_radius_ratio, a_sat);
    let est = s.convergence.error_estimate.unwrap();
    println!(
        "saturated: a_L' {} vs {a_sat}: {err:.1e}, estimate {est:.1e}",
        s.macrocontact_radius_ratio
    );
    assert!(err <= 1e-4 && err <= est + 1e-5, "{err} {est}");
}

#[test]
fn a_tighter_target_is_met_and_the_estimate_bounds_the_error() {
    // Table 1 and a rough case at 1e-6, against 3200 uniform rings (bounded by its change
    // from 1600).
    for p in [table1(), case(10.0, 1e3, 30.0)] {
        let r = uniform(3200).solve(&p).unwrap();
        let r_bound = diff(&r, &uniform(1600).solve(&p).unwrap());
        let s = Solver::new(SolverConfig::default().accuracy(1e-6).unwrap())
            .solve(&p)
            .unwrap();
        let est = s.convergence.error_estimate.unwrap();
        let err = diff(&s, &r);
        println!(
            "1e-6: {} rings, error {err:.1e}, estimate {est:.1e}, ref {r_bound:.1e}",
            s.convergence.grid_points
        );
        assert!(est <= 1e-6);
        assert!(err <= est + r_bound, "{err} {est} {r_bound}");
    }
}

#[test]
fn a_fixed_grid_keeps_its_meaning() {
    let s = uniform(200).solve(&table1()).unwrap();
    assert_eq!(s.convergence.grid_points, 200);
    assert_eq!(s.convergence.grid, GridKind::Uniform);
    assert_eq!(s.convergence.error_estimate, None);
    assert_eq!(s.profile.r.len(), 201);
    // equal rings: every width the domain over 200
    let h = s.convergence.domain_radius / 200.0;
    assert!(s.profile.ring_width[1..].iter().all(|w| rel(*w, h) < 1e-12));
}

#[test]
fn near_the_hertz_limit_the_grid_is_graded_and_the_profile_integrates_to_the_load() {
    let p = case(1e-4, 1e3, 30.0);
    let s = Solver::default().solve(&p).unwrap();
    assert_eq!(s.convergence.grid, GridKind::Graded);
    let w = &s.profile.ring_width;
    let (lo, hi) = w[1..]
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(a, b), &x| (a.min(x), b.max(x)));
    assert!(hi / lo > 5.0, "{lo} {hi}");
    // the narrowest rings are at the macrocontact's edge
    let k = (1..w.len()).min_by(|&i, &j| w[i].total_cmp(&w[j])).unwrap();
    assert!((s.profile.r[k] / s.macrocontact_radius - 1.0).abs() < 0.02);
    // the rings' areas carry the load (the midpoint rule of the solver's own balance)
    let load: f64 = s
        .profile
        .area_weights()
        .iter()
        .zip(&s.profile.pressure)
        .map(|(a, p)| a * p)
        .sum();
    assert!(rel(load, p.load()) < 1e-8, "{load}");
}

#[test]
fn the_exact_kernel_on_graded_rings_gives_the_hertz_displacement() {
    // Ring-average Hertz pressure on rings graded towards the contact's edge (f = 0.5 of a
    // domain of 2 a): the collocated displacement is the Hertz one to the accuracy of the
    // uniform grid with the same rings or better (uniform 200: 1.4e-4, observed 2.5e-5).
    let check = |shape: GridShape| {
        let edges = shape.edges();
        let (x, n) = (2.0, edges.len() - 1);
        let g = InfluenceMatrix::new(&edges);
        let prim = |s: f64| -(1.0 - s.min(1.0).powi(2)).powf(1.5) / 3.0;
        let p: Vec<f64> = (0..n)
            .map(|j| {
                let (s0, s1) = (edges[j] * x, edges[j + 1] * x);
                (prim(s1) - prim(s0)) / (0.5 * (s1 * s1 - s0 * s0))
            })
            .collect();
        let mut w = vec![0.0; n];
        g.apply(&p, x, &mut w);
        let mut worst = 0.0f64;
        for (i, &t) in g.nodes().iter().enumerate() {
            worst = worst.max(rel(w[i], hertz_displacement(1.0, 1.0, 1.0, t * x)));
        }
        worst.max(rel(
            g.apply_centre(&p, x),
            hertz_displacement(1.0, 1.0, 1.0, 0.0),
        ))
    };
    let u = check(GridShape::Uniform(200));
    let graded = check(GridShape::graded(200, 0.5, 1e-3));
    println!("Hertz displacement: uniform {u:.1e}, graded {graded:.1e}");
    assert!(graded < u && graded < 5e-5, "{graded} vs {u}");
}

#[test]
fn an_unreachable_target_says_so() {
    let s = Solver::new(SolverConfig::default().accuracy(1e-8).unwrap())
        .solve(&case(1e-3, 5.0, 1000.0))
        .unwrap();
    let est = s.convergence.error_estimate.unwrap();
    if est > 1e-8 {
        assert!(
            s.notes.iter().any(|d| d.code() == "accuracy_not_reached"),
            "{:?}",
            s.notes
        );
    }
    assert!(SolverConfig::default().accuracy(0.0).is_err());
    assert!(SolverConfig::default().accuracy(f64::NAN).is_err());
    assert!(SolverConfig::default().accuracy(0.5).is_err());
}

#[test]
fn solve_many_answers_each_case_in_order_to_the_target() {
    // 60 neighbouring loads and one that cannot be carried, in between
    let contact = roughcontact::reference::table1::contact();
    let h = roughcontact::reference::table1::hardness();
    let mut problems: Vec<Problem> = (0..60)
        .map(|i| Problem::plastic(contact.clone(), 30.0 + i as f64, h).unwrap())
        .collect();
    problems.insert(30, Problem::plastic(contact.clone(), 1e12, h).unwrap());
    let solver = Solver::default();
    let many = solver.solve_many(&problems);
    assert_eq!(many.len(), problems.len());
    assert!(many[30].is_err());
    for (i, (r, p)) in many.iter().zip(&problems).enumerate() {
        if i == 30 {
            continue;
        }
        let warm = r.as_ref().unwrap();
        let cold = solver.solve(p).unwrap();
        assert!(rel(warm.load, p.load()) < 1e-8, "{i}");
        // both within the target of the converged answer
        assert!(diff(warm, &cold) <= 2e-4, "{i}: {}", diff(warm, &cold));
    }
    // deterministic: the same answers again (runs of fixed length, whatever the threads)
    let again = solver.solve_many(&problems);
    for (a, b) in many.iter().zip(&again) {
        if let (Ok(a), Ok(b)) = (a, b) {
            assert_eq!(a.max_pressure.to_bits(), b.max_pressure.to_bits());
        }
    }
}

#[test]
fn the_hertz_limit_at_alpha_1e_6_meets_the_default_target() {
    // Against a graded reference at 1e-7 (its own estimate bounds it): the default answer
    // within 1e-4 and within its estimate, without the accuracy_not_reached note (earlier
    // versions stopped at 2048 rings with 3.7e-4)
    let p = case(1e-6, 1e3, 30.0);
    let r = Solver::new(SolverConfig::default().accuracy(1e-7).unwrap())
        .solve(&p)
        .unwrap();
    let r_bound = r.convergence.error_estimate.unwrap();
    let s = Solver::default().solve(&p).unwrap();
    let (err, est) = (diff(&s, &r), s.convergence.error_estimate.unwrap());
    println!(
        "alpha 1e-6: {} rings, error {err:.1e}, estimate {est:.1e}; reference {} rings ({r_bound:.1e})",
        s.convergence.grid_points, r.convergence.grid_points
    );
    assert!(s.notes.iter().all(|d| d.code() != "accuracy_not_reached"));
    assert!(est <= 1e-4 && err <= 1e-4 + r_bound, "{err} {est}");
    assert!(err <= est + r_bound, "{err} {est} {r_bound}");
}

#[test]
fn the_central_pressure_is_not_amplified_by_the_steep_law() {
    // Near the Hertz limit P0 is taken from the separation extrapolated to r = 0 (a
    // quadratic in r^2 through the first three nodes), not from the ring pressures'
    // displacement at r = 0 (off the collocation points, its quadrature error times the
    // law's slope 1/sigma was 8 % on 32 rings at alpha = 1e-4). On uniform grids from 100
    // rings P0 converges at second order with the nodal pressures: within 2e-5 of 1600
    // rings already at 100 (the nodes' own error there), and the profile's first row
    // obeys Eq. (8) at r = 0: Y(0) = w_b(0) - u0.
    let p = case(1e-4, 1e3, 30.0);
    let fine = uniform(1600).solve(&p).unwrap();
    for n in [100, 200, 400] {
        let s = uniform(n).solve(&p).unwrap();
        let e = rel(s.max_pressure, fine.max_pressure);
        println!("uniform {n}: P0 {e:.1e}");
        assert!(e < 2e-5, "{n}: {e}");
        let (y0, w0) = (s.profile.separation[0], s.profile.bulk_deformation[0]);
        assert!((y0 - (w0 - s.approach)).abs() <= 1e-12 * w0.abs());
    }
}

#[test]
fn at_saturated_edges_the_estimate_bounds_the_error() {
    // tau = 5: the pressure saturates at H over the contact and falls in a narrow band at
    // its edge, where 1600 uniform rings are themselves off by up to 4e-4. Against graded
    // references at 1e-7 (bounded by their own estimates): the default answer within 1e-4
    // and within its estimate. At alpha = 1, E'/H = 1000, a_L on 16, 32, 64 rings changed
    // by 6.7e-3 and then 5e-6 while 7.9e-5 off: an oscillating history, which must not pass
    // for a converged one
    let fine = Solver::new(SolverConfig::default().accuracy(1e-7).unwrap());
    for (alpha, eh) in [(1.0, 1000.0), (1e-2, 1000.0), (1e-2, 30.0), (1e-4, 30.0)] {
        let p = case(alpha, 5.0, eh);
        let r = fine.solve(&p).unwrap();
        let r_bound = r.convergence.error_estimate.unwrap();
        let s = Solver::default().solve(&p).unwrap();
        let (err, est) = (diff(&s, &r), s.convergence.error_estimate.unwrap());
        println!(
            "alpha {alpha:e}, E'/H {eh}: {} rings, error {err:.1e}, estimate {est:.1e}, reference {r_bound:.1e}",
            s.convergence.grid_points
        );
        assert!(err <= 1e-4 + r_bound, "{alpha} {eh}: {err}");
        assert!(
            err <= est + r_bound,
            "{alpha} {eh}: error {err}, estimate {est}"
        );
    }
}

#[test]
fn solve_many_reuses_the_neighbours_factorisations() {
    // 32 neighbouring loads (two runs of 16): after the first case of a run, the Newton
    // steps start from the neighbour's factorisations on the same dimensionless grids, so
    // the run factorises far less than cold solves do, for the same answers (to the target)
    let contact = roughcontact::reference::table1::contact();
    let h = roughcontact::reference::table1::hardness();
    let problems: Vec<Problem> = (0..32)
        .map(|i| Problem::plastic(contact.clone(), 50.0 + 0.01 * i as f64, h).unwrap())
        .collect();
    let solver = Solver::default();
    let warm: Vec<Solution> = solver
        .solve_many(&problems)
        .into_iter()
        .map(Result::unwrap)
        .collect();
    let cold: Vec<Solution> = problems.iter().map(|p| solver.solve(p).unwrap()).collect();
    let count = |s: &[Solution]| -> usize { s.iter().map(|s| s.convergence.factorizations).sum() };
    println!(
        "factorisations: warm {}, cold {}",
        count(&warm),
        count(&cold)
    );
    assert!(2 * count(&warm) < count(&cold));
    for (w, c) in warm.iter().zip(&cold) {
        assert!(diff(w, c) <= 2e-4, "{}", diff(w, c));
        assert!(w.convergence.residual <= 1e-9);
    }
}

#[test]
fn intermediate_tolerances_move_p0_and_a_l_by_far_less_than_the_target() {
    // Grids that only place the domain or enter the error estimate are solved to the
    // solver's intermediate tolerances: the residual 1 x the accuracy target (units of
    // lambda) over max(1, sqrt(2) alpha), and the load error 1e-4 x the target (1e-4 and
    // 1e-8 at the default). Their P0 and a_L must then differ from the fully converged
    // (1e-9, 1e-10) ones by at most 1e-2 of the target, so that the estimate they enter is
    // unchanged at that level: checked on the grids the default meets (32 to 128 rings,
    // uniform here) at the corners of the range, Table 1 and near the Hertz limit.
    let target = SolverConfig::DEFAULT_ACCURACY;
    let mut cases = vec![table1(), case(1e-4, 1e3, 30.0), case(1e-6, 1e3, 30.0)];
    for alpha in [1e-4, 100.0] {
        for tau in [5.0, 1e6] {
            for eh in [3.0, 1000.0] {
                cases.push(case(alpha, tau, eh));
            }
        }
    }
    let mut worst = 0.0f64;
    for n in [32, 64, 128] {
        let tight = uniform(n);
        for p in &cases {
            let residual = target / (std::f64::consts::SQRT_2 * p.alpha()).max(1.0);
            let loose = Solver::new(
                SolverConfig::default()
                    .grid_points(n)
                    .unwrap()
                    .tolerance(residual)
                    .unwrap()
                    .load_tolerance(1e-4 * target)
                    .unwrap(),
            );
            let (Ok(a), Ok(b)) = (tight.solve(p), loose.solve(p)) else {
                continue; // a domain these rings cannot fit is no intermediate grid
            };
            worst = worst.max(diff(&a, &b));
        }
    }
    println!("largest change {worst:.1e}");
    assert!(worst <= 1e-2 * target, "{worst:.1e}");
}

#[test]
fn every_answer_meets_the_configured_tolerances() {
    // Grids are solved to the intermediate tolerances where they only place the domain or
    // enter the estimate, including a refinement predicted not to resolve the edge band;
    // one that turns out to be final is solved on to the configured tolerances (it
    // happens at alpha = 10^(-11/3), tau 1e2..1e5 with E'/H_mic = tau / 33). Over the
    // range, every answer's load error is within the default 1e-10 and its residual within
    // 1e-8: the default 1e-9 or Newton's rounding floor, which reaches 5.4e-9 at the
    // saturated corner alpha = 1e-4, tau = 5, E'/H = 1000 (before the intermediate
    // tolerances too); an intermediate grid (1e-4 at alpha < 0.7, 7e-7 at alpha = 100)
    // returned would fail.
    let s = Solver::default();
    let mut checked = 0;
    for k in -12..=6 {
        let alpha = 10f64.powf(k as f64 / 3.0);
        for tau in [5.0, 100.0, 1e3, 1e4, 1e5, 1e6] {
            for eh in [3.0, 10.0, 100.0, 1000.0] {
                for vickers in [false, true] {
                    let p = common::case(alpha, tau, eh, vickers);
                    let Ok(sol) = s.solve(&p) else {
                        continue; // a Vickers law that cannot carry the load: an error
                    };
                    let c = &sol.convergence;
                    assert!(
                        c.residual <= 1e-8 && c.load_error.abs() <= 1e-10,
                        "alpha {alpha:e} tau {tau:e} eh {eh} vickers {vickers}: {c:?}"
                    );
                    checked += 1;
                }
            }
        }
    }
    assert!(checked > 700, "{checked}");
}

#[test]
fn a_loose_residual_tolerance_keeps_the_configured_load_balance() {
    // With the residual tolerance at its loosest (1e-3, looser than the intermediate one)
    // the intermediate tolerances differ from the configured ones in the load balance
    // only; a grid solved to them and returned must still be solved on to the configured
    // 1e-10. The case is one where a refinement predicted not to be final is final.
    let s = Solver::new(SolverConfig::default().tolerance(1e-3).unwrap());
    for (tau, eh) in [(1e2, 3.0), (1e3, 10.0), (1e4, 100.0)] {
        let p = common::case(10f64.powf(-11.0 / 3.0), tau, eh, false);
        let c = s.solve(&p).unwrap().convergence;
        assert!(c.load_error.abs() <= 1e-10, "tau {tau:e}: {c:?}");
    }
}
