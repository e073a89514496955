use super::law::*;
use super::summit::*;
use crate::mechanics::micro::elastic::ElasticLaw;
use crate::mechanics::micro::MicrocontactLaw;
use std::f64::consts::PI;

/// Table 1's modulus and a summit of 20 um; S_y/E' = 0.01.
fn summit() -> JacksonGreen {
    JacksonGreen::new(112.1e9, 20e-6, 0.3, 1.121e9).unwrap()
}

#[test]
fn the_summit_is_hertz_below_the_elastic_limit_and_jackson_greens_above() {
    let s = summit();
    let (e, beta) = (112.1e9, 20e-6);
    // the published expressions, written out here independently of the module
    let c = 1.295 * (0.736f64 * 0.3).exp();
    let sy = 1.121e9;
    let omega_c = (PI * c * sy / (2.0 * e)).powi(2) * beta;
    let p_c = 4.0 / 3.0 * (beta / e).powi(2) * (c * PI * sy / 2.0).powi(3);
    assert!((s.critical_interference() / omega_c - 1.0).abs() < 1e-14);
    assert!((s.critical_load() / p_c - 1.0).abs() < 1e-14);
    // P_c is Hertz's load at omega_c
    let hertz = |w: f64| 4.0 / 3.0 * e * beta.sqrt() * w.powf(1.5);
    assert!((hertz(omega_c) / p_c - 1.0).abs() < 1e-12);
    for w in [0.1, 1.0, 1.9] {
        let omega = w * omega_c;
        assert!((s.load(omega) / hertz(omega) - 1.0).abs() < 1e-12, "{w}");
        assert!((s.area(omega) / (PI * beta * omega) - 1.0).abs() < 1e-12);
    }
    let bb = 0.14 * (23.0 * sy / e).exp();
    for w in [2.0, 10.0, 110.0, 1000.0] {
        let omega = w * omega_c;
        let area = PI * beta * omega * (w / 1.9f64).powf(bb);
        let a = (area / PI).sqrt();
        let hg = 2.84 * sy * (1.0 - (-0.82 * (a / beta).powf(-0.7)).exp());
        let p = p_c
            * ((-0.25 * w.powf(5.0 / 12.0)).exp() * w.powf(1.5)
                + 4.0 * hg / (c * sy) * (1.0 - (-w.powf(5.0 / 9.0) / 25.0).exp()) * w);
        assert!((s.load(omega) / p - 1.0).abs() < 1e-12, "{w}");
        assert!((s.area(omega) / area - 1.0).abs() < 1e-12, "{w}");
    }
}

#[test]
fn the_fit_jumps_a_little_at_the_elastic_limit_and_tends_to_a_hardness() {
    let s = summit();
    let j = s.jump();
    println!("jump at w = 1.9: {:.3} %", 100.0 * j);
    // measured 0.46 % at S_y/E' = 0.01 (the module docs): small, upward
    assert!(j > 0.0 && j < 0.01, "{j}");
    // the area is continuous
    let w = 1.9 * s.critical_interference();
    assert!((s.area(w * (1.0 + 1e-12)) / s.area(w) - 1.0).abs() < 1e-9);
    // the mean pressure grows from Hertz's towards a hardness of a few S_y (Jackson
    // and Green's H_G/S_y tends to 2.84 for small a/beta; their fit gives H_G at
    // moderate w and P/A falls below it as the summit flattens)
    let pm = |w: f64| s.mean_pressure(w * s.critical_interference()) / 1.121e9;
    assert!(pm(1.0) < pm(10.0));
    assert!(pm(100.0) > 1.5 && pm(100.0) < 2.84, "{}", pm(100.0));
    // monotone load
    let mut last = 0.0;
    for i in 1..400 {
        let w = 0.05 * 1.03f64.powi(i);
        let p = s.load_ratio(w);
        assert!(p > last, "{w}");
        last = p;
    }
}

#[test]
fn the_tables_agree_with_adaptive_quadrature() {
    let mut worst = 0.0f64;
    for (sy, beta) in [(1.121e9, 20e-6), (5e9, 5e-6), (0.3e9, 50e-6), (1e12, 20e-6)] {
        let law = ElastoplasticLaw::new(1.41e-6, beta, 1e10, 112.1e9, 0.3, sy).unwrap();
        for h in [
            -9.7, -6.0, -3.0, -1.0, -0.3, 0.0, 0.4, 1.0, 2.5, 4.0, 6.0, 9.0, 11.5,
        ] {
            let t = law.integrals(h);
            let r = law.integrals_by_quadrature(h);
            for i in 0..3 {
                let e = (t[i] / r[i] - 1.0).abs();
                worst = worst.max(e);
                assert!(
                    e < 1e-9,
                    "S_y {sy} beta {beta} h {h} [{i}]: {} vs {}",
                    t[i],
                    r[i]
                );
            }
        }
        // below the table: the direct sums
        let (t, r) = (law.integrals(-13.0), law.integrals_by_quadrature(-13.0));
        for i in 0..3 {
            assert!((t[i] / r[i] - 1.0).abs() < 1e-9);
        }
    }
    println!("worst relative error of the tables: {worst:e}");
}

#[test]
fn the_derivative_is_that_of_the_pressure() {
    let law = ElastoplasticLaw::new(1.41e-6, 20e-6, 1e10, 112.1e9, 0.3, 1.121e9).unwrap();
    for y in [-4e-6, -1e-6, 0.0, 1e-6, 5e-6] {
        let d = 1e-10;
        let fd = (law.pressure(y + d).0 - law.pressure(y - d).0) / (2.0 * d);
        let (_, dp) = law.pressure(y);
        assert!((fd / dp - 1.0).abs() < 1e-6, "{y}: {fd} vs {dp}");
    }
}

#[test]
fn an_infinite_yield_strength_gives_the_elastic_law() {
    let (sigma, beta, eta, e) = (1.41e-6, 20e-6, 1e10, 112.1e9);
    let elastic = ElasticLaw::new(sigma, beta, eta, e).unwrap();
    // S_y/E' = 1: omega_c ~ 270 sigma, no summit within reach leaves Hertz
    let ep = ElastoplasticLaw::new(sigma, beta, eta, e, 0.3, e).unwrap();
    for y in [-8e-6, -2e-6, 0.0, 3e-6, 1e-5] {
        let (p, dp) = ep.pressure(y);
        let (pe, dpe) = elastic.pressure(y);
        assert!((p / pe - 1.0).abs() < 1e-9, "{y}: {p} vs {pe}");
        assert!((dp / dpe - 1.0).abs() < 1e-9, "{y}");
        let (m, me) = (ep.microcontacts(y), elastic.microcontacts(y));
        assert!((m.real_area_ratio / me.real_area_ratio - 1.0).abs() < 1e-9);
        assert!((m.density / me.density - 1.0).abs() < 1e-12);
        // the spots' conductance: the elastic law's F_1/2 from the table of sqrt(a)
        let (h, he) = (
            ep.spot_conductance(y, 16.6).unwrap(),
            elastic.spot_conductance(y, 16.6).unwrap(),
        );
        let both_infinite = h.is_infinite() && he.is_infinite();
        assert!(
            both_infinite || (h / he - 1.0).abs() < 1e-8,
            "{y}: {h} vs {he}"
        );
        let r = ep.regimes(y).unwrap();
        assert!(r.contacts[0] / m.density > 1.0 - 1e-12);
        assert!((r.pressure[0] / p - 1.0).abs() < 1e-6, "{y}");
    }
}

#[test]
fn a_soft_surface_is_mostly_plastic_and_the_fractions_add_up() {
    let law = ElastoplasticLaw::new(1.41e-6, 20e-6, 1e10, 112.1e9, 0.3, 0.5e9).unwrap();
    let r = law.regimes(0.0).unwrap();
    let n = law.microcontacts(0.0).density;
    assert!((r.contacts.iter().sum::<f64>() / n - 1.0).abs() < 1e-12);
    // the regimes' pressures add up to the law's (quadrature of the shares: 1e-6)
    let p = law.pressure(0.0).0;
    assert!((r.pressure.iter().sum::<f64>() / p - 1.0).abs() < 1e-6);
    let shares = crate::mechanics::micro::RegimeShares::of(r.contacts).unwrap();
    assert!(
        shares.elastic < 0.05 && shares.fully_plastic > 0.5,
        "{shares:?}"
    );
    // bad inputs are named
    let e = ElastoplasticLaw::new(1.41e-6, 20e-6, 1e10, 112.1e9, 0.3, -1.0).unwrap_err();
    assert!(e.to_string().contains("yield_strength"), "{e}");
    let e = ElastoplasticLaw::new(1.41e-6, 20e-6, 1e10, 112.1e9, 0.7, 1e9).unwrap_err();
    assert!(e.to_string().contains("poisson"), "{e}");
    // an extreme summit radius is named as such, not as the yield strength
    for beta in [1e-320, 1e308] {
        let e = ElastoplasticLaw::new(1.41e-6, beta, 1e10, 112.1e9, 0.3, 1e9).unwrap_err();
        assert!(e.to_string().contains("summit_radius"), "{beta}: {e}");
    }
    for s_y in [1e-320, 1e308] {
        let e = ElastoplasticLaw::new(1.41e-6, 20e-6, 1e10, 112.1e9, 0.3, s_y).unwrap_err();
        assert!(e.to_string().contains("yield_strength"), "{s_y}: {e}");
    }
}

/// Kogut and Etsion's summit, written out from the note's expressions.
#[test]
fn kogut_etsions_summit_is_its_published_power_laws() {
    let (e, beta, nu, sy) = (112.1e9, 20e-6, 0.3, 1.121e9);
    let s = Summit::with_fit(Fit::KogutEtsion, e, beta, nu, sy).unwrap();
    let k = 0.454 + 0.41 * nu;
    let h = 2.8 * sy;
    let omega_c = (PI * k * h / (2.0 * e)).powi(2) * beta;
    let p_c = 4.0 / 3.0 * e * beta.sqrt() * omega_c.powf(1.5);
    let a_c = PI * beta * omega_c;
    assert!((s.critical_interference() / omega_c - 1.0).abs() < 1e-14);
    assert!((s.critical_load() / p_c - 1.0).abs() < 1e-12);
    for (w, p, a) in [
        (0.5, 0.5f64.powf(1.5), 0.5),
        (1.0, 1.0, 1.0),
        (3.0, 1.03 * 3f64.powf(1.425), 0.93 * 3f64.powf(1.136)),
        (6.0, 1.03 * 6f64.powf(1.425), 0.93 * 6f64.powf(1.136)),
        (50.0, 1.40 * 50f64.powf(1.263), 0.94 * 50f64.powf(1.146)),
        (110.0, 1.40 * 110f64.powf(1.263), 0.94 * 110f64.powf(1.146)),
    ] {
        let omega = w * omega_c;
        assert!((s.load(omega) / (p * p_c) - 1.0).abs() < 1e-12, "P at {w}");
        assert!((s.area(omega) / (a * a_c) - 1.0).abs() < 1e-12, "A at {w}");
    }
    // fully plastic beyond 110: A = 2 pi beta omega, P = H A
    for w in [111.0, 500.0, 5000.0] {
        let omega = w * omega_c;
        assert!((s.area(omega) / (2.0 * PI * beta * omega) - 1.0).abs() < 1e-12);
        assert!((s.mean_pressure(omega) / h - 1.0).abs() < 1e-12);
    }
    // the documented jumps (a few per cent): 3 % up at w = 1; at 6 and 110
    assert!((s.jump() - 0.03).abs() < 1e-12);
    let at = |w: f64| s.load_ratio(w);
    let up6 = at(6.0 + 1e-9) / at(6.0) - 1.0;
    let up110 = at(110.0 + 1e-9) / at(110.0) - 1.0;
    println!(
        "Kogut-Etsion jumps: 1: 3 %, 6: {:.2} %, 110: {:.2} %",
        100.0 * up6,
        100.0 * up110
    );
    assert!(up6.abs() < 0.05 && up110.abs() < 0.10, "{up6} {up110}");
    // the same omega_c as Jackson and Green's within 0.1 % at nu = 0.3 (2.8 K vs C)
    let jg = Summit::new(e, beta, nu, sy).unwrap();
    assert!((jg.critical_interference() / omega_c - 1.0).abs() < 2e-3);
}

#[test]
fn kogut_etsions_tables_agree_with_adaptive_quadrature_and_tend_to_the_elastic_law() {
    for (sy, beta) in [(1.121e9, 20e-6), (0.3e9, 50e-6)] {
        let law =
            ElastoplasticLaw::with_fit(Fit::KogutEtsion, 1.41e-6, beta, 1e10, 112.1e9, 0.3, sy)
                .unwrap();
        for h in [-9.7, -3.0, -1.0, 0.0, 1.0, 4.0, 9.0, -13.0] {
            let t = law.integrals(h);
            let r = law.integrals_by_quadrature(h);
            for i in 0..3 {
                let e = (t[i] / r[i] - 1.0).abs();
                assert!(e < 1e-9, "S_y {sy} h {h} [{i}]: {} vs {}", t[i], r[i]);
            }
        }
        // the derivative is the pressure's (the jumps are integrated, not differentiated)
        let y = 0.5 * 1.41e-6;
        let (p, dp) = law.pressure(y);
        let d = 1e-6 * 1.41e-6;
        let fd = (law.pressure(y + d).0 - law.pressure(y - d).0) / (2.0 * d);
        assert!((fd / dp - 1.0).abs() < 1e-6, "{fd} vs {dp} (P {p})");
    }
    // S_y -> infinity: the elastic law
    let ke = ElastoplasticLaw::with_fit(Fit::KogutEtsion, 1.41e-6, 20e-6, 1e10, 112.1e9, 0.3, 1e12)
        .unwrap();
    let el = ElasticLaw::new(1.41e-6, 20e-6, 1e10, 112.1e9).unwrap();
    for y in [-1e-6, 0.0, 2e-6] {
        assert!((ke.pressure(y).0 / el.pressure(y).0 - 1.0).abs() < 1e-9);
    }
}
