//! The full numerical model (Eqs. 6, 8, 10, 11, 14, 15): analytic limits, consistency,
//! grid convergence, the paper's own algorithm (Appendix A) as a slow reference, an
//! independent quadrature of Eq. (6), the Table 1 case and the corners of the range.

use std::f64::consts::PI;

use roughcontact::correlations;
use roughcontact::halfspace::InfluenceMatrix;
use roughcontact::micro::MicrocontactLaw;
use roughcontact::solver::{Problem, Solution, Solver, SolverConfig};
use roughcontact::{EquivalentContact, Microhardness, SolveError};

use crate::common;
use common::{case, table1, E};

fn solve(p: &Problem) -> Solution {
    Solver::default().solve(p).unwrap()
}

fn rel(a: f64, b: f64) -> f64 {
    (a / b - 1.0).abs()
}

#[test]
fn smooth_limit_recovers_hertz() {
    // Issue #3: at alpha = 1e-4, P0/P0_Hz and a_L/a_Hz within 0.5 % of 1.
    for (tau, eh, vickers) in [(123.0, 30.0, false), (1e3, 30.0, true), (1e5, 10.0, false)] {
        let s = solve(&case(1e-4, tau, eh, vickers));
        assert!(
            (s.max_pressure_ratio - 1.0).abs() < 5e-3,
            "{}",
            s.max_pressure_ratio
        );
        assert!(
            (s.macrocontact_radius_ratio - 1.0).abs() < 5e-3,
            "{}",
            s.macrocontact_radius_ratio
        );
        // The pressure profile itself tends to Hertz: within 2 % of P0_Hz everywhere but
        // in the edge band, where the roughness smooths Hertz's square root over about
        // alpha^(2/3) a_Hz = 2e-3 a_Hz (Hertz gives 0.06 P0_Hz at that depth): outside 5
        // times that (the graded grid puts rings inside it, a uniform one did not).
        let hz = s.hertz;
        let band = 5.0 * 1e-4f64.powf(2.0 / 3.0) * hz.contact_radius;
        for (r, p) in s.profile.r.iter().zip(&s.profile.pressure) {
            if (r - hz.contact_radius).abs() < band {
                continue;
            }
            assert!(
                (p - hz.pressure(*r)).abs() < 0.02 * hz.max_pressure,
                "r = {r}"
            );
        }
    }
}

#[test]
fn zero_roughness_is_answered_by_hertz() {
    let contact = EquivalentContact::new(E, 0.025, 0.0, None).unwrap();
    let p = Problem::plastic(contact, 50.0, Microhardness::constant(3e9).unwrap()).unwrap();
    let s = solve(&p);
    assert!(rel(s.max_pressure, p.hertz().max_pressure) < 1e-15);
    assert!(rel(s.macrocontact_radius, p.hertz().contact_radius) < 1e-15);
    assert!(s
        .notes
        .iter()
        .any(|n| n.message().to_string().contains("Hertz")));
    assert_eq!(s.profile.r.len(), s.profile.pressure.len());
    assert!(s.microcontact_count.is_none());
}

#[test]
fn force_balance_and_residual() {
    for alpha in [1e-3, 0.1, 1.0, 30.0] {
        for tau in [10.0, 1e3, 1e5] {
            let s = solve(&case(alpha, tau, 30.0, false));
            // Issue #3: load balance better than 1e-8 relative (solver tolerance 1e-10).
            assert!(s.convergence.load_error.abs() < 1e-8, "{alpha} {tau}");
            // Integrate the reported profile independently (trapezoid on the midpoints
            // is second order; the rings carry the exact load): 1e-3.
            let r = &s.profile.r;
            let p = &s.profile.pressure;
            let f: f64 = (1..r.len() - 1)
                .map(|i| 2.0 * PI * r[i] * p[i] * 0.5 * (r[i + 1] - r[i - 1]))
                .sum();
            assert!(rel(f, s.load) < 1e-3, "{alpha} {tau}: {f} vs {}", s.load);
            assert!(s.convergence.residual <= 1e-9, "{}", s.convergence.residual);
        }
    }
}

#[test]
fn grid_convergence_at_several_alpha() {
    // Issue #3: doubling a uniform grid of 200 rings (alpha >= 1e-3) or 200 (1e-3 /
    // alpha)^(1/3) (below; the rule before graded grids) changes P0 and a_L by less than
    // 0.1 %: uniform reference grids converge.
    for alpha in [1e-4, 1e-3, 1e-2, 0.1, 1.0, 10.0, 100.0] {
        let p = case(alpha, 1e3, 30.0, false);
        let n = if alpha >= 1e-3 {
            200
        } else {
            ((200.0 * (1e-3 / alpha).cbrt() / 8.0).ceil() as usize) * 8
        };
        let coarse = Solver::new(SolverConfig::default().grid_points(n).unwrap())
            .solve(&p)
            .unwrap();
        let fine = Solver::new(SolverConfig::default().grid_points(2 * n).unwrap())
            .solve(&p)
            .unwrap();
        let dp = rel(coarse.max_pressure, fine.max_pressure);
        let da = rel(coarse.macrocontact_radius, fine.macrocontact_radius);
        println!("alpha {alpha:e}: n {n}: dP0 {dp:.2e}, da_L {da:.2e}");
        assert!(dp < 1e-3 && da < 1e-3, "alpha {alpha}: dP0 {dp}, daL {da}");
    }
}

#[test]
fn odd_and_even_grids_agree() {
    let p = table1();
    let a = Solver::new(SolverConfig::default().grid_points(201).unwrap())
        .solve(&p)
        .unwrap();
    let b = Solver::new(SolverConfig::default().grid_points(200).unwrap())
        .solve(&p)
        .unwrap();
    assert!(rel(a.max_pressure, b.max_pressure) < 1e-3);
    assert!(rel(a.macrocontact_radius, b.macrocontact_radius) < 1e-3);
}

#[test]
fn trends_in_roughness_and_load() {
    // P0 falls and a_L grows with sigma (paper, Fig. 9).
    let base = roughcontact::reference::table1::contact();
    let hardness = roughcontact::reference::table1::hardness();
    let mut last: Option<Solution> = None;
    for sigma in [0.02e-6, 0.1e-6, 0.5e-6, 1.41e-6, 4e-6, 14.4e-6] {
        let c = base.with_roughness(sigma).unwrap();
        let s = solve(&Problem::plastic(c, 50.0, hardness).unwrap());
        if let Some(prev) = &last {
            assert!(s.max_pressure < prev.max_pressure, "sigma {sigma}");
            assert!(
                s.macrocontact_radius > prev.macrocontact_radius,
                "sigma {sigma}"
            );
        }
        last = Some(s);
    }
    // Both grow with the load, as Hertz predicts (P0_Hz, a_Hz ~ F^(1/3)).
    let mut last: Option<Solution> = None;
    for load in [5.0, 50.0, 500.0, 5000.0] {
        let s = solve(&Problem::plastic(base.clone(), load, hardness).unwrap());
        if let Some(prev) = &last {
            assert!(s.max_pressure > prev.max_pressure);
            assert!(s.macrocontact_radius > prev.macrocontact_radius);
            // and approach Hertz (alpha ~ F^(-2/3) falls)
            assert!(s.max_pressure_ratio > prev.max_pressure_ratio);
        }
        last = Some(s);
    }
}

#[test]
fn table1_case() {
    let p = table1();
    let s = solve(&p);
    // alpha, tau of Table 1 (issue #2): 0.8556, 123.16.
    assert!(rel(s.alpha, 0.8556) < 1e-4 && rel(s.tau, 123.16) < 1e-4);
    // Converged values of this implementation with the local-hardness law, at N = 1600
    // (P0' = 0.54249, a_L' = 1.99684); the tolerance 1e-3 is the grid-convergence bound
    // of the default grid (test above).
    assert!(
        rel(s.max_pressure_ratio, 0.54249) < 1e-3,
        "{}",
        s.max_pressure_ratio
    );
    assert!(
        rel(s.macrocontact_radius_ratio, 1.99684) < 1e-3,
        "{}",
        s.macrocontact_radius_ratio
    );
    // The paper's correlations fitted to its model: Eq. (24) within its stated 8 %.
    let eq24 = correlations::max_pressure_ratio(s.alpha, s.tau);
    assert!(rel(eq24, s.max_pressure_ratio) < 0.08, "{eq24}");
    // Eq. (25) (a_L' from our P0') within 8 %; Eq. (26) differs by 11.5 % here (alpha
    // near 1 is where Eq. 26 is worst; the paper states an RMS, not a maximum).
    let eq25 = correlations::macrocontact_radius_ratio_from_pressure(s.max_pressure_ratio);
    assert!(rel(eq25, s.macrocontact_radius_ratio) < 0.08, "{eq25}");
    // Load, profiles, microcontacts.
    assert!(rel(s.load, 50.0) < 1e-8);
    let n = s.profile.len();
    let (a_s, n_s, h_mic) = (
        &s.profile
            .microcontact_radius
            .as_ref()
            .expect("a rough contact has a_s")
            .iter()
            .map(|a| a.expect("Table 1's microcontacts are separate everywhere"))
            .collect::<Vec<f64>>(),
        s.profile.microcontact_density.as_ref().expect("and n_s"),
        s.profile
            .microhardness
            .as_ref()
            .expect("and plastic asperities H_mic"),
    );
    for (name, col) in [
        ("pressure", &s.profile.pressure),
        ("separation", &s.profile.separation),
        ("bulk_deformation", &s.profile.bulk_deformation),
        ("microcontact_radius", a_s),
        ("microcontact_density", n_s),
        ("microhardness", h_mic),
        ("real_area_ratio", &s.profile.real_area_ratio),
    ] {
        assert_eq!(col.len(), n, "{name}");
    }
    // a_s and n_s fall with r (paper, Figs. 6, 7) inside the macrocontact; the
    // microhardness rises as a_s shrinks (Fig. 8, c2 < 0).
    let inside: Vec<usize> = (0..n)
        .filter(|&i| s.profile.r[i] < s.macrocontact_radius)
        .collect();
    for w in inside.windows(2) {
        let (i, j) = (w[0], w[1]);
        assert!(a_s[j] < a_s[i]);
        assert!(n_s[j] < n_s[i]);
        assert!(h_mic[j] > h_mic[i]);
        assert!(s.profile.pressure[j] < s.profile.pressure[i]);
    }
    // Real area and count are positive and the real area is a small fraction.
    let apparent = PI * s.macrocontact_radius.powi(2);
    assert!(s.real_contact_area > 0.0 && s.real_contact_area < 0.2 * apparent);
    // Totals equal the integrals of the profiles (midpoint rule on the rings = the
    // solver's own sums; here by trapezoid on the reported points, 1 %).
    let trap = |f: &dyn Fn(usize) -> f64| -> f64 {
        let r = &s.profile.r;
        (1..n - 1)
            .map(|i| 2.0 * PI * r[i] * f(i) * 0.5 * (r[i + 1] - r[i - 1]))
            .sum()
    };
    let area = trap(&|i| s.profile.real_area_ratio[i]);
    let count = trap(&|i| n_s[i]);
    assert!(
        rel(area, s.real_contact_area) < 0.01,
        "{area} {}",
        s.real_contact_area
    );
    assert!(rel(count, s.microcontact_count.unwrap()) < 0.01);
    assert!(s.microcontact_count.unwrap() > 10.0);
    // P0 is the pressure at r = 0 and the largest.
    assert!(rel(s.profile.pressure[0], s.max_pressure) < 1e-15);
    assert!(s
        .profile
        .pressure
        .iter()
        .all(|&p| p <= s.max_pressure * (1.0 + 1e-12)));
    // a_L: P(a_L) = 0.01 P0 (interpolated in the profile).
    let k = s
        .profile
        .r
        .iter()
        .position(|&r| r > s.macrocontact_radius)
        .unwrap();
    assert!(s.profile.pressure[k] < 0.01 * s.max_pressure);
    assert!(s.profile.pressure[k - 1] >= 0.01 * s.max_pressure);
}

/// The paper's algorithm (Appendix A, Figs. 17, 18): for a trial approach u0, iterate
/// P <- law(Y(w_b(P))) with under-relaxation until P converges (inner loop); then update
/// u0 by the secant method on the load error (outer loop). Same rings as `s`, so the two
/// answers must agree to the iteration tolerance.
fn appendix_a(p: &Problem, s: &Solution, law: &dyn MicrocontactLaw) -> (f64, f64) {
    let n = s.convergence.grid_points;
    let rho = p.contact().radius();
    let g = InfluenceMatrix::uniform(n);
    let h = s.convergence.domain_radius / n as f64; // m
    let r: Vec<f64> = g.nodes().iter().map(|&t| t * h).collect();
    let scale = h / p.contact().modulus();
    // Inner loop: under-relaxed fixed point; the relaxation is cut whenever the update
    // grows (the plain iteration diverges when the law is steep, which is why the paper's
    // scheme "stalls"), and the loop must converge.
    let inner = |u0: f64, pressure: &mut Vec<f64>| -> f64 {
        let mut w = vec![0.0; n];
        let mut omega: f64 = 0.5;
        let mut last_change = f64::INFINITY;
        for _ in 0..200_000 {
            g.apply(pressure, scale, &mut w);
            let target: Vec<f64> = (0..n)
                .map(|i| {
                    let y = w[i] - u0 + r[i] * r[i] / (2.0 * rho);
                    law.pressure(y.max(law.min_separation())).0
                })
                .collect();
            let change = (0..n)
                .map(|i| (target[i] - pressure[i]).abs())
                .fold(0.0, f64::max);
            if change < 1e-11 * p.hertz().max_pressure {
                let f: f64 = (0..n).map(|i| pressure[i] * 2.0 * PI * r[i] * h).sum();
                return f / p.load() - 1.0;
            }
            if change > last_change {
                omega *= 0.7;
            }
            last_change = change;
            for i in 0..n {
                pressure[i] += omega * (target[i] - pressure[i]);
            }
        }
        panic!("the reference fixed point did not converge");
    };
    let mut pressure: Vec<f64> = r.iter().map(|&x| p.hertz().pressure(x)).collect();
    let (mut u1, mut u2) = (
        s.approach - 0.01 * p.hertz().approach,
        s.approach + 0.01 * p.hertz().approach,
    );
    let mut f1 = inner(u1, &mut pressure);
    let mut f2 = inner(u2, &mut pressure);
    for _ in 0..50 {
        let u = u2 - f2 * (u2 - u1) / (f2 - f1);
        let f = inner(u, &mut pressure);
        (u1, f1, u2, f2) = (u2, f2, u, f);
        if f.abs() < 1e-10 {
            break;
        }
    }
    let mut w = vec![0.0; n];
    g.apply(&pressure, scale, &mut w);
    // P0 by the solver's definition: the separation at r = 0 extrapolated from the first
    // three nodes (a quadratic in r^2), then the law
    let y: Vec<f64> = (0..3)
        .map(|i| w[i] - u2 + r[i] * r[i] / (2.0 * rho))
        .collect();
    let t: Vec<f64> = r[..3].iter().map(|x| x * x).collect();
    let y0 = y[0] * t[1] * t[2] / ((t[0] - t[1]) * (t[0] - t[2]))
        + y[1] * t[0] * t[2] / ((t[1] - t[0]) * (t[1] - t[2]))
        + y[2] * t[0] * t[1] / ((t[2] - t[0]) * (t[2] - t[1]));
    let p0 = law.pressure(y0.max(law.min_separation())).0;
    (p0, u2)
}

#[test]
fn agrees_with_the_papers_algorithm() {
    for p in [
        table1(),
        case(0.3, 500.0, 30.0, false),
        case(5.0, 5e4, 100.0, false),
    ] {
        let s = solve(&p);
        let law = p.law().expect("rough cases only");
        let (p0, u0) = appendix_a(&p, &s, law.as_ref());
        println!(
            "appendix A: p0 {p0:.6e} vs {:.6e}; u0 {u0:.6e} vs {:.6e}; alpha {}",
            s.max_pressure, s.approach, s.alpha
        );
        assert!(rel(p0, s.max_pressure) < 1e-6, "{p0} vs {}", s.max_pressure);
        assert!((u0 - s.approach).abs() < 1e-6 * p.hertz().approach);
    }
}

#[test]
fn solution_satisfies_eq6_by_independent_quadrature() {
    // Rebuild w_b(r) from the solution's pressure by integrating Eq. (6) with a
    // double-exponential rule (piecewise-linear pressure between profile points), then
    // check Eq. (8) at the profile points: Y = w_b - u0 + r^2/(2 rho). The difference is
    // the discretisation error of the rings, O(h^2): required below 2 % of sigma and
    // 0.5 % of w_b(0). On Table 1's grid (uniform) and on a graded one (alpha = 1e-2).
    for p in [table1(), case(1e-2, 1e3, 30.0, false)] {
        eq6_check(&p);
    }
}

fn eq6_check(p: &Problem) {
    let s = solve(p);
    if p.alpha() < 0.1 {
        assert_eq!(s.convergence.grid, roughcontact::solver::GridKind::Graded);
    }
    let (r, pr) = (&s.profile.r, &s.profile.pressure);
    let interp = |x: f64| -> f64 {
        if x >= *r.last().unwrap() {
            return 0.0;
        }
        let k = r.partition_point(|&t| t <= x).max(1);
        let t = (x - r[k - 1]) / (r[k] - r[k - 1]);
        pr[k - 1] + t * (pr[k] - pr[k - 1])
    };
    let kk = |k: f64| ellip::ellipk(k * k).unwrap();
    let e = p.contact().modulus();
    let rmax = *r.last().unwrap();
    let eq6 = |x: f64| -> f64 {
        if x == 0.0 {
            let i = quadrature::double_exponential::integrate(interp, 0.0, rmax, 1e-6).integral;
            return 2.0 / e * i;
        }
        let a =
            quadrature::double_exponential::integrate(|t| t * interp(t) * kk(t / x), 0.0, x, 1e-9)
                .integral;
        let b = quadrature::double_exponential::integrate(|t| interp(t) * kk(x / t), x, rmax, 1e-9)
            .integral;
        4.0 / (PI * e * x) * a + 4.0 / (PI * e) * b
    };
    let sigma = p.contact().roughness();
    let rho = p.contact().radius();
    let w00 = s.profile.bulk_deformation[0];
    for i in (0..r.len()).step_by(17) {
        let w = eq6(r[i]);
        assert!(
            (w - s.profile.bulk_deformation[i]).abs() < 5e-3 * w00,
            "r {} w {w} vs {}",
            r[i],
            s.profile.bulk_deformation[i]
        );
        let y = w - s.approach + r[i] * r[i] / (2.0 * rho);
        assert!(
            (y - s.profile.separation[i]).abs() < 0.02 * sigma,
            "r {}",
            r[i]
        );
    }
}

#[test]
fn converges_at_the_corners_of_the_range() {
    // Issue #3: alpha 1e-4..1e3, tau 5..1e6, E'/H 3..1000, constant or local hardness.
    for alpha in [1e-4, 1e3] {
        for tau in [5.0, 1e6] {
            for eh in [3.0, 1000.0] {
                let s = solve(&case(alpha, tau, eh, false));
                assert!(s.convergence.load_error.abs() < 1e-8);
                match Solver::default().solve(&case(alpha, tau, eh, true)) {
                    Ok(s) => assert!(s.convergence.load_error.abs() < 1e-8),
                    // The Vickers law's pressure has a maximum (at A_r/A_a ~ 0.89): a load
                    // that needs more is refused, never answered with numbers. This
                    // happens only where the constant-hardness solution is saturated.
                    Err(SolveError::HardnessLawExceeded { area_ratio, .. }) => {
                        assert!(tau < 10.0 && eh > 100.0, "{alpha} {tau} {eh}");
                        assert!(area_ratio > 0.8 && area_ratio < 0.95);
                    }
                    Err(e) => panic!("{alpha} {tau} {eh}: {e}"),
                }
            }
        }
    }
}

#[test]
fn not_converging_says_so() {
    let solver = Solver::new(SolverConfig::default().max_iterations(1).unwrap());
    match solver.solve(&case(1e-3, 1e3, 30.0, false)) {
        Err(SolveError::NotConverged {
            iterations,
            residual,
            ..
        }) => {
            assert!(iterations >= 1);
            assert!(residual.is_finite() && residual > 1e-9);
        }
        other => panic!("expected NotConverged, got {other:?}"),
    }
    let message = solver
        .solve(&case(1e-3, 1e3, 30.0, false))
        .unwrap_err()
        .to_string();
    assert!(message.contains("did not converge after") && message.contains("residual"));
}

#[test]
fn config_setters_refuse_bad_values() {
    assert!(SolverConfig::default().grid_points(3).is_err());
    assert!(SolverConfig::default().tolerance(0.0).is_err());
    assert!(SolverConfig::default().tolerance(f64::NAN).is_err());
    assert!(SolverConfig::default().load_tolerance(1e-3).is_err());
    assert!(SolverConfig::default().max_iterations(0).is_err());
    assert!(SolverConfig::default().edge_pressure(0.5).is_err());
}
