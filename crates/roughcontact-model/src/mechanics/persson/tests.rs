use super::*;
use crate::surfaces::spectrum::{Level, SelfAffine};
use std::f64::consts::PI;

/// A self-affine spectrum of magnification 1000: H 0.8, the roll-off a decade above the
/// long cutoff, h'_rms 0.1.
fn spectrum(per_decade: usize) -> Spectrum {
    SelfAffine {
        hurst: 0.8,
        long_cutoff: 2.0 * PI / 1e-3,
        rolloff: 2.0 * PI / 1e-4,
        short_cutoff: 2.0 * PI / 1e-6,
        level: Level::GradientRms(0.1),
    }
    .sampled(per_decade)
    .unwrap()
}

const E: f64 = 100e9;

/// E_1(x) = \int_x^inf e^-t / t dt: its series below 1, its continued fraction above
/// (Abramowitz and Stegun 5.1.11 and 5.1.22), to 1e-15.
fn e1(x: f64) -> f64 {
    if x < 1.0 {
        let mut sum = -0.577_215_664_901_532_9 - x.ln();
        let mut term = 1.0;
        for k in 1..200 {
            term *= -x / k as f64;
            let add = -term / k as f64;
            sum += add;
            if add.abs() < 1e-17 * sum.abs() {
                break;
            }
        }
        sum
    } else {
        // Lentz's method on e^-x / (x + 1/(1 + 1/(x + 2/(1 + 2/(x + ...)))))
        let mut f = x;
        let tiny = 1e-300;
        let (mut c, mut d) = (x, 0.0);
        for k in 1..500 {
            let a = k as f64;
            for (num, den) in [(a, 1.0), (a, x)] {
                d = den + num * d;
                d = if d.abs() < tiny { tiny } else { d };
                c = den + num / c;
                c = if c.abs() < tiny { tiny } else { c };
                d = 1.0 / d;
                let delta = c * d;
                f *= delta;
                if (delta - 1.0).abs() < 1e-16 {
                    return (-x).exp() / f;
                }
            }
        }
        (-x).exp() / f
    }
}

#[test]
fn the_exponential_integral_of_the_test_is_right() {
    // tabulated values (A&S Table 5.1): E1(0.5) = 0.5597735948, E1(1) = 0.2193839344,
    // E1(2) = 0.04890051071, E1(5) = 0.001148295591
    for (x, v) in [
        (0.5, 0.559_773_594_8),
        (1.0, 0.219_383_934_4),
        (2.0, 0.048_900_510_71),
        (5.0, 0.001_148_295_591),
    ] {
        assert!((e1(x) / v - 1.0).abs() < 1e-9, "E1({x}) = {}", e1(x));
    }
}

#[test]
fn persson_2001_has_the_closed_form_area_and_separation() {
    let s = spectrum(200);
    let t = PerssonTheory::new(&s, E, Correction::Persson2001, None).unwrap();
    let g = s.gradient_rms();
    let ps: Vec<f64> = (0..12)
        .map(|i| 1e-4 * E * 10f64.powf(i as f64 / 4.0))
        .collect();
    let curve = t.curve(&ps).unwrap();
    for r in &curve {
        // A/A0 = erf(sqrt(2) p / (E* h'_rms))
        let a = libm::erf(2f64.sqrt() * r.pressure / (E * g));
        assert!((r.area_fraction / a - 1.0).abs() < 1e-12, "{r:?} {a}");
        // u = (sqrt(pi) E* / 2) \int q^2 C E1(p^2 / 2 V_c) / sqrt(2 V_c) dq, by its own
        // quadrature: Simpson's in ln q on 400 points a decade of the spectrum's power law
        let (q0, q1) = (s.q[0], *s.q.last().unwrap());
        let n = 2 * ((q1 / q0).log10() * 200.0).ceil() as usize;
        let h = (q1 / q0).ln() / n as f64;
        let mut u = 0.0;
        let vc = |q: f64| {
            // V_c(q) = E*^2 M_2(q) / 4 with M_2 to q exact for the model: the samples'
            // cumulative moment interpolated is not exact, so integrate C here too
            let m = Spectrum::new(
                s.q.iter().copied().filter(|v| *v < q).chain([q]).collect(),
                s.q.iter()
                    .copied()
                    .filter(|v| *v < q)
                    .chain([q])
                    .map(|v| s.at(v))
                    .collect(),
            )
            .map(|p| p.moment(2))
            .unwrap_or(0.0);
            E * E * m / 4.0
        };
        for i in 1..n {
            let q = q0 * (i as f64 * h).exp();
            let v = vc(q);
            let w = if i % 2 == 1 { 4.0 } else { 2.0 };
            u += w * q * q * s.at(q) * e1(r.pressure.powi(2) / (2.0 * v)) / (2.0 * v).sqrt() * q;
        }
        let u = u * h / 3.0 * PI.sqrt() * E / 2.0;
        assert!(
            (r.separation / u - 1.0).abs() < 2e-3,
            "p/E* {}: u {} vs {u}",
            r.pressure / E,
            r.separation
        );
    }
}

#[test]
fn yang_persson_with_gamma_one_is_persson_2001() {
    let s = spectrum(20);
    let a = PerssonTheory::new(&s, E, Correction::Persson2001, None).unwrap();
    let b = PerssonTheory::new(&s, E, Correction::YangPersson2008, Some(1.0)).unwrap();
    for p in [1e-4 * E, 1e-3 * E, 1e-2 * E] {
        let (x, y) = (a.march(p), b.march(p));
        assert!(
            (x.0 / y.0 - 1.0).abs() < 1e-12 && (x.1 / y.1 - 1.0).abs() < 1e-12,
            "{x:?} {y:?}"
        );
    }
}

#[test]
fn the_small_pressure_slope_and_full_contact() {
    let s = spectrum(20);
    let g = s.gradient_rms();
    for (c, kappa) in [
        // Persson: sqrt(8 / pi); the corrections: sqrt(8 / (pi gamma)) where most of the
        // spectrum is in small contact (S -> gamma), to a few per cent at magnification 1000
        (Correction::Persson2001, (8.0 / PI).sqrt()),
        (Correction::YangPersson2008, (8.0 / (PI * 0.45)).sqrt()),
        (Correction::WangMuser2017, (8.0 / (PI * 5.0 / 9.0)).sqrt()),
    ] {
        let t = PerssonTheory::new(&s, E, c, None).unwrap();
        let p = 1e-6 * E * g;
        let k = t.area(p) / (p / (E * g));
        let tol = if c == Correction::Persson2001 {
            1e-6
        } else {
            0.05
        };
        assert!((k / kappa - 1.0).abs() < tol, "{c:?}: kappa {k} vs {kappa}");
        // full contact: A/A0 -> 1, u -> 0
        let full = t.curve(&[10.0 * E * g]).unwrap()[0];
        assert!(full.area_fraction > 1.0 - 1e-12, "{full:?}");
        let small = t.curve(&[1e-3 * E * g]).unwrap()[0];
        assert!(
            full.separation < 1e-3 * small.separation,
            "{full:?} {small:?}"
        );
    }
}

#[test]
fn the_stiffness_is_minus_dp_du_and_the_curves_converge_with_the_sampling() {
    for c in [
        Correction::Persson2001,
        Correction::YangPersson2008,
        Correction::WangMuser2017,
    ] {
        let t = PerssonTheory::new(&spectrum(20), E, c, None).unwrap();
        let ps: Vec<f64> = (0..41)
            .map(|i| 1e-4 * E * 10f64.powf(i as f64 / 20.0))
            .collect();
        let curve = t.curve(&ps).unwrap();
        for w in curve.windows(3) {
            // central difference across the neighbours against K at the middle: the
            // second-order error of a step of 10^(1/20) in p, ~1e-3
            let k = -(w[2].pressure - w[0].pressure) / (w[2].separation - w[0].separation);
            assert!(
                (k / w[1].stiffness - 1.0).abs() < 5e-3,
                "{c:?} {k} {:?}",
                w[1]
            );
            // u falls and A/A0 rises with p
            assert!(w[2].separation < w[0].separation && w[2].area_fraction > w[0].area_fraction);
        }
        // 20 samples a decade against 200: the trapezoidal march's error
        // 20 samples a decade against 60 and 200: the march's error, second order in the
        // step (0.3-0.8 % in u at 20 a decade; 200 is within 1e-4 of the closed form, the
        // test above)
        let at = |n: usize| {
            PerssonTheory::new(&spectrum(n), E, c, None)
                .unwrap()
                .curve(&ps)
                .unwrap()
        };
        let (mid, fine) = (at(60), at(200));
        let (mut worst, mut worst_mid) = (0.0f64, 0.0f64);
        for ((a, m), b) in curve.iter().zip(&mid).zip(&fine) {
            assert!(
                (a.area_fraction / b.area_fraction - 1.0).abs() < 1e-3,
                "{c:?} {a:?} {b:?}"
            );
            let (ea, em) = (
                a.separation / b.separation - 1.0,
                m.separation / b.separation - 1.0,
            );
            assert!(ea.abs() < 2e-2, "{c:?} {a:?} {b:?}");
            worst = worst.max(ea.abs());
            worst_mid = worst_mid.max(em.abs());
        }
        println!("{c:?}: u against 200 samples a decade: {worst:.2e} at 20, {worst_mid:.2e} at 60");
        // a third of the step, about a ninth of the largest error
        assert!(
            worst_mid < worst / 5.0,
            "{c:?}: {worst:e} at 20 a decade, {worst_mid:e} at 60"
        );
    }
}

#[test]
fn bad_input_is_refused_naming_it() {
    let s = spectrum(10);
    let text = |e: TraceError| e.0.render(roughcontact_core::params::FrontEnd::Cli);
    assert!(
        text(PerssonTheory::new(&s, 0.0, Correction::Persson2001, None).unwrap_err())
            .contains("modulus")
    );
    assert!(
        text(PerssonTheory::new(&s, E, Correction::YangPersson2008, Some(1.5)).unwrap_err())
            .contains("gamma")
    );
    let t = PerssonTheory::new(&s, E, Correction::Persson2001, None).unwrap();
    assert!(text(t.curve(&[1e6, -1.0]).unwrap_err()).contains("pressure"));
    assert!(text(t.curve(&[f64::NAN]).unwrap_err()).contains("pressure"));
}

#[test]
fn the_law_inverts_the_theorys_separation_and_scales_with_the_heights() {
    use crate::mechanics::micro::MicrocontactLaw;
    let model = SelfAffine {
        hurst: 0.8,
        long_cutoff: 2.0 * PI / 1e-3,
        rolloff: 2.0 * PI / 1e-4,
        short_cutoff: 2.0 * PI / 1e-7,
        level: Level::HeightRms(1e-6),
    };
    let s = model.sampled(60).unwrap();
    let t = PerssonTheory::new(&s, E, Correction::YangPersson2008, None).unwrap();
    let law = t.law(s.height_rms(), s.gradient_rms()).unwrap();
    // off the table's nodes (a factor 10^(1/32) between them), the theory's own u(p) and
    // K(p): the law gives back p and -K (the Hermite rule with exact slopes)
    let scale = E * s.gradient_rms();
    let pressures: Vec<f64> = (0..40)
        .map(|i| 2e-7 * scale * 10f64.powf(i as f64 * 0.17 + 1.0 / 32.0))
        .filter(|p| *p < 5.0 * scale)
        .collect();
    let points = t.curve(&pressures).unwrap();
    let (mut worst_p, mut worst_k) = (0.0f64, 0.0f64);
    for pt in &points {
        let (p, dp) = law.pressure(pt.separation);
        worst_p = worst_p.max((p / pt.pressure - 1.0).abs());
        worst_k = worst_k.max((-dp / pt.stiffness - 1.0).abs());
        let a = law.microcontacts(pt.separation).real_area_ratio;
        assert!((a / pt.area_fraction - 1.0).abs() < 2e-2, "{a} {pt:?}");
        let h = law.spot_conductance(pt.separation, 16.6).unwrap();
        assert!((h / (16.6 * -dp / E) - 1.0).abs() < 1e-15);
    }
    // measured: within 1.3e-6 in p everywhere, K within 1e-5 below p = 0.1 E* h'_rms and
    // 1.3e-3 at 0.92 (where A/A0 is 0.8 and u falls to zero); held at 1e-5 and 2e-3
    assert!(worst_p < 1e-5, "{worst_p}");
    assert!(worst_k < 2e-3, "{worst_k}");
    // monotone, and beyond the table's ends continued with their slopes
    let mut last = f64::INFINITY;
    for i in 0..400 {
        let y = -1e-6 + i as f64 * 2.5e-8;
        let (p, dp) = law.pressure(y);
        assert!(p < last && dp < 0.0 && p.is_finite(), "{y} {p} {dp}");
        last = p;
    }
    // the heights scaled by 2: P_2(Y) = 2 P(Y / 2)
    let twice = law.at_roughness(2e-6).unwrap();
    for y in [1e-7, 1e-6, 3e-6] {
        let (a, da) = twice.pressure(2.0 * y);
        let (b, db) = law.pressure(y);
        // (the scale is 2e-6 over the sampled spectrum's h_rms, 1e-6 to 1e-12)
        assert!((a / (2.0 * b) - 1.0).abs() < 1e-10 && (da / db - 1.0).abs() < 1e-10);
    }
    assert!(law.at_roughness(0.0).is_err());
}

#[test]
fn a_jagged_measured_spectrum_keeps_a_finite_positive_stiffness() {
    // the inverted spectrum of a random-walk profile (1024 points of 0.5 um, steps of
    // 20 nm RMS; `surface` of numpy's default_rng(7)), whose increments jump from sample
    // to sample: before the corrections' extrapolated S was limited, Yang and Persson's K
    // came out infinite at 100 MPa (A/A0 0.057) on E* = 100 GPa
    #[allow(clippy::excessive_precision, clippy::unreadable_literal)]
    const Q: [f64; 33] = [
        12271.846303085124,
        24543.69260617025,
        36815.53890925542,
        49087.3852123405,
        61359.23151542568,
        190114.62543626304,
        220665.7428378947,
        257513.8337333906,
        294353.77023343724,
        337196.6045045264,
        386319.49445814063,
        441445.26608811936,
        502846.171136895,
        649944.3526371693,
        735901.4321736717,
        827872.0395151253,
        932121.685086401,
        1048650.3693109292,
        1183474.8274451047,
        1336842.5488869848,
        1508505.156394989,
        1698708.606743515,
        1907209.2217109418,
        2146286.4831316858,
        2416182.253762222,
        2716654.576533555,
        3053963.5061372397,
        3434128.601187518,
        3863409.307004105,
        4341805.192163203,
        4875336.286453749,
        5476281.652990111,
        6042223.586313303,
    ];
    #[allow(clippy::excessive_precision, clippy::unreadable_literal)]
    const C: [f64; 33] = [
        8.303694875928646e-24,
        8.2815166095081e-24,
        8.540782428738695e-24,
        3.574482550544932e-24,
        9.761079431011176e-26,
        4.365915992422645e-27,
        6.1530150444447215e-27,
        3.336967211456071e-27,
        9.235113721535394e-28,
        3.4595405221229544e-27,
        2.092061769205569e-27,
        8.262022567065552e-28,
        1.8739756245202634e-28,
        2.2935092200409935e-29,
        2.050952946873849e-28,
        6.537214758693839e-29,
        5.80834248251108e-29,
        2.9748593189682447e-29,
        1.2572603704250608e-29,
        2.5678132165990516e-29,
        1.745276296339645e-29,
        1.2110302346262977e-29,
        1.507418837932978e-29,
        4.920822744356375e-30,
        3.5797624190099376e-30,
        4.574234866196702e-30,
        1.541079640333348e-30,
        1.3373152533056029e-30,
        1.1166356991584114e-30,
        4.119836426341984e-31,
        1.0258851835724953e-31,
        3.85066022665349e-32,
        3.962912022465758e-31,
    ];
    let s = Spectrum::new(Q.to_vec(), C.to_vec()).unwrap();
    let pressures: Vec<f64> = (0..30).map(|i| 1e6 * 10f64.powf(i as f64 / 10.0)).collect();
    for correction in [Correction::YangPersson2008, Correction::WangMuser2017] {
        let t = PerssonTheory::new(&s, E, correction, None).unwrap();
        for p in t.curve(&pressures).unwrap() {
            if p.area_fraction < 0.99 {
                assert!(
                    p.stiffness.is_finite() && p.stiffness > 0.0,
                    "{correction:?} {p:?}"
                );
            }
        }
    }
}

#[test]
fn pressures_too_small_and_spectra_too_large_are_refused_not_a_panic() {
    let s = spectrum(20);
    let t = PerssonTheory::new(&s, E, Correction::YangPersson2008, None).unwrap();
    let e = t.curve(&[1e-320]).unwrap_err().to_string();
    assert!(e.contains("pressure") && e.contains("decades"), "{e}");
    let huge = Spectrum::new(vec![1e3, 1e4], vec![1e308, 1e308]).unwrap();
    let e = PerssonTheory::new(&huge, E, Correction::Persson2001, None)
        .and_then(|t| t.curve(&[1e6]))
        .unwrap_err()
        .to_string();
    assert!(e.contains("not finite") || e.contains("slope"), "{e}");
}

#[test]
fn the_separation_distribution_keeps_the_area_and_the_volume() {
    let s = spectrum(20);
    let g = s.gradient_rms();
    let h = s.height_rms();
    for c in [Correction::Persson2001, Correction::YangPersson2008] {
        let t = PerssonTheory::new(&s, E, c, None).unwrap();
        let pressures: Vec<f64> = [1e-4, 1e-3, 1e-2, 0.1].iter().map(|l| l * E * g).collect();
        let curve = t.curve(&pressures).unwrap();
        let d = t.separation_distributions(&curve).unwrap();
        for (point, d) in curve.iter().zip(&d) {
            // the bands and the contact are the whole area (a telescoping sum of the
            // march's areas: rounding only)
            let shares: f64 = d.bands.iter().map(|b| b.share).sum::<f64>() + d.contact;
            assert!((shares - 1.0).abs() < 1e-12, "{c:?} {shares}");
            assert_eq!(d.contact.to_bits(), point.area_fraction.to_bits());
            // the bands' volumes are u(p) (telescoping, unless a band's mean was clipped
            // at zero: none is here)
            let volume = d.over_bands(|m, _| m);
            assert!(
                (volume / point.separation - 1.0).abs() < 1e-9,
                "{c:?} p {:e}: {volume:e} vs u {:e}",
                point.pressure,
                point.separation
            );
            // folding at zero only adds; each band's width is within the spectrum's h_rms
            assert!(d.folded_mean() >= point.separation * (1.0 - 1e-12));
            assert!(d.bands.iter().all(|b| b.width <= h && b.mean >= 0.0));
        }
        // at small pressure nearly all the area leaves contact at the first magnifications,
        // with nearly the whole roughness unresolved: the distribution is about the
        // Gaussian of h_rms there
        let share: f64 = d[0]
            .bands
            .iter()
            .filter(|b| b.width > 0.9 * h)
            .map(|b| b.share)
            .sum();
        assert!(share > 0.9, "{c:?}: {share}");
    }
}

#[test]
fn a_single_wavelength_in_full_contact_is_johnson_greenwood_and_higginsons() {
    // z = D cos(q x) cos(q y), wavelength l = 2 pi / q (Johnson, Greenwood and Higginson
    // 1985): the contact is whole above p* = sqrt(2) pi E* D / l = E* q D / sqrt 2, and
    // there the pressure is p + p* cos(q x) cos(q y), of variance p*^2 / 4, the elastic
    // energy (E*/4) sum |k| |z_k|^2 = sqrt(2) E* q D^2 / 16 (four waves of |k| = sqrt 2 q
    // and amplitude D/4). Linear elasticity in full contact depends on the spectrum
    // alone: its isotropic equivalent is a ring at sqrt(2) q of h_rms^2 = D^2 / 4; here a
    // band 2e-3 wide, which moves M_1 and M_2 by 1e-6 of themselves (eps^2).
    let (l, d) = (100e-6, 1e-6);
    let q = 2.0 * PI / l;
    let ring = 2f64.sqrt() * q;
    let eps = 1e-3;
    let qs: Vec<f64> = (0..11)
        .map(|i| ring * (1.0 - eps + 2.0 * eps * i as f64 / 10.0))
        .collect();
    // 2 pi C0 \int q dq over the band = D^2 / 4
    let c0 = d * d / 4.0 / (PI * (qs[10].powi(2) - qs[0].powi(2)));
    let s = Spectrum::new(qs, vec![c0; 11]).unwrap();
    assert!((s.height_rms() / (d / 2.0) - 1.0).abs() < 1e-12);
    let full = E * q * d / 2f64.sqrt();
    let t = PerssonTheory::new(&s, E, Correction::Persson2001, None).unwrap();
    let v = t.full_contact_variance();
    assert!(
        (v / (full * full / 4.0) - 1.0).abs() < 2e-6,
        "{v} vs {}",
        full * full / 4.0
    );
    let u_el = 2f64.sqrt() * E * q * d * d / 16.0;
    assert!(
        (t.full_energy() / u_el - 1.0).abs() < 2e-6,
        "{}",
        t.full_energy()
    );
    // at p* the exact contact is whole; the theory's Gaussian pressure leaves
    // 1 - erf(sqrt 2) = 4.6 % of the area at negative pressure, out of contact
    let at = t.curve(&[full]).unwrap()[0];
    assert!(
        (at.area_fraction - libm::erf(2f64.sqrt())).abs() < 1e-6,
        "{at:?}"
    );
    // beyond, the theory closes on the exact answer: A/A0 -> 1, u -> 0, U -> the
    // flattened energy (erf(3 sqrt 2) = 1 - 2e-9; u ~ (h_rms / 4) e^-18)
    let far = t.curve(&[3.0 * full]).unwrap()[0];
    assert!(far.area_fraction > 1.0 - 1e-8, "{far:?}");
    assert!(far.separation < 1e-6 * d, "{far:?}");
    assert!((far.elastic_energy / u_el - 1.0).abs() < 1e-6, "{far:?}");
    // and the corrections (S(1) = 1) agree with it there
    for c in [Correction::YangPersson2008, Correction::WangMuser2017] {
        let other = PerssonTheory::new(&s, E, c, None).unwrap();
        let a = other.curve(&[2.0 * full]).unwrap()[0].area_fraction;
        let b = t.curve(&[2.0 * full]).unwrap()[0].area_fraction;
        assert!((a - b).abs() < 1e-5, "{c:?}: {a} vs {b}");
    }
}
