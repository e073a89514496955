use super::*;
use crate::bem::surface::{generate, spectrum_for, SpectrumSpec};

fn model(level: Level) -> SelfAffine {
    SelfAffine {
        hurst: 0.8,
        long_cutoff: 2.0 * PI / 1e-3,
        rolloff: 2.0 * PI / 1e-4,
        short_cutoff: 2.0 * PI / 1e-6,
        level,
    }
}

#[test]
fn the_sampled_self_affine_spectrum_integrates_to_its_exact_moments() {
    let m = model(Level::HeightRms(1e-6));
    let s = m.sampled(10).unwrap();
    // a piecewise power law with the roll-off a sample: exact to rounding
    for k in [0, 2, 4] {
        let (a, b) = (s.moment(k), m.moment(k));
        assert!((a / b - 1.0).abs() < 1e-12, "M_{k}: {a} vs {b}");
    }
    assert!((s.height_rms() / 1e-6 - 1.0).abs() < 1e-12);
    // the three ways of setting the level give the same spectrum
    let g = m.moment(2).sqrt();
    let by_gradient = model(Level::GradientRms(g));
    let by_plateau = model(Level::Plateau(m.plateau()));
    assert!((by_gradient.plateau() / m.plateau() - 1.0).abs() < 1e-12);
    assert!((by_plateau.moment(0) / m.moment(0) - 1.0).abs() < 1e-12);
    // McCool's profile moments: m2 = M2 / 2 (the profile slope), m4 = 3 M4 / 8
    let [m0, m2, m4] = s.profile_moments();
    assert!((m0 - s.moment(0)).abs() <= 1e-15 * m0);
    assert!((m2 / (s.moment(2) / 2.0) - 1.0).abs() < 1e-15);
    assert!((m4 / (3.0 * s.moment(4) / 8.0) - 1.0).abs() < 1e-15);
}

#[test]
fn the_sum_surface_adds_the_spectra_and_their_moments() {
    let a = model(Level::HeightRms(1e-6)).sampled(10).unwrap();
    let b = SelfAffine {
        hurst: 0.5,
        ..model(Level::HeightRms(2e-6))
    }
    .sampled(7)
    .unwrap();
    let sum = Spectrum::sum(&a, &b).unwrap();
    // the squares add: sigma^2 = sigma_1^2 + sigma_2^2 (each a power law between its own
    // samples; the union's samples keep both exact only where both are power laws, so to
    // the interpolation's error between the two grids)
    let rms = sum.height_rms();
    assert!((rms / (5e-12f64).sqrt() - 1.0).abs() < 1e-3, "{rms}");
    assert!((sum.moment(2) / (a.moment(2) + b.moment(2)) - 1.0).abs() < 1e-3);
}

#[test]
fn a_periodic_maps_periodogram_gives_back_its_spectrum() {
    // a realised self-affine surface (Hurst 0.8) on 256^2 pixels of 1 um
    let (n, d) = (256, 1e-6);
    let spec = SpectrumSpec {
        roughness: 0.5e-6,
        slope: 0.04,
        hurst: 0.8,
        rolloff: None,
    };
    let q = spectrum_for(&spec, n, d).unwrap();
    assert!(q.cutoff / q.rolloff > 16.0, "{q:?}");
    let fft = Fft2::new(n);
    let surface = generate(&spec, q, n, d, &fft, 7);
    let map = HeightMap::new(n, n, surface.heights.clone(), d).unwrap();
    let s = Spectrum::from_map(&map, Window::None).unwrap();
    // the realisation's expected spectrum: the generator's shape (flat to q_r, the power
    // law to q_s) scaled so that the grid's wavenumbers hold sigma^2
    let shape = SelfAffine {
        hurst: 0.8,
        long_cutoff: 1e-3,
        rolloff: q.rolloff,
        short_cutoff: q.cutoff,
        level: Level::Plateau(1.0),
    };
    let dq = 2.0 * PI / (n as f64 * d);
    let mut total = 0.0;
    for i in 0..n {
        for j in 0..n {
            let (kx, ky) = (i as f64 - (n / 2) as f64, j as f64 - (n / 2) as f64);
            if kx != 0.0 || ky != 0.0 {
                total += shape.at(kx.hypot(ky) * dq) * dq * dq;
            }
        }
    }
    let scale = 0.25e-12 / total;
    // over the self-affine range the rings' mean against it: the periodogram's
    // normalisation; each ring a mean of ~2 pi k chi-square values, their ratio's mean
    // over the range within 5 %
    let ratio = |s: &Spectrum| {
        let r: Vec<f64> =
            s.q.iter()
                .zip(&s.c)
                .filter(|(q, _)| **q >= 2.0 * shape.rolloff && **q <= 0.5 * shape.short_cutoff)
                .map(|(q, c)| c / (scale * shape.at(*q)))
                .collect();
        r.iter().sum::<f64>() / r.len() as f64
    };
    // over 8 seeds: the Hurst exponent fitted between 2 q_r and q_s / 2 within 0.05, and
    // the Hann window's level against the plain periodogram's on the same maps within 5 %
    let (mut hann, mut hurst) = (0.0, 0.0);
    for seed in 0..8 {
        let z = generate(&spec, q, n, d, &fft, 100 + seed).heights;
        let m = HeightMap::new(n, n, z, d).unwrap();
        let none = Spectrum::from_map(&m, Window::None).unwrap();
        hann += ratio(&Spectrum::from_map(&m, Window::Hann).unwrap()) / ratio(&none) / 8.0;
        hurst += none
            .fit_hurst(2.0 * q.rolloff, 0.5 * q.cutoff)
            .unwrap()
            .hurst
            / 8.0;
    }
    // the level itself: a realisation is scaled to its sigma exactly, so where a few
    // longest waves hold most of the power (this spectrum's roll-off is at 2 rings) the
    // chance of theirs sets every ring's level (8 seeds: 7 % high, the mean of 1/chi^2);
    // with the roll-off at 16 pixels ~800 waves share it: 8 seeds within 2 %
    let broad = SpectrumSpec {
        rolloff: Some(16e-6),
        slope: 0.2,
        ..spec
    };
    let qb = spectrum_for(&broad, n, d).unwrap();
    let shape_b = SelfAffine {
        rolloff: qb.rolloff,
        short_cutoff: qb.cutoff,
        ..shape
    };
    let mut total_b = 0.0;
    for i in 0..n {
        for j in 0..n {
            let (kx, ky) = (i as f64 - (n / 2) as f64, j as f64 - (n / 2) as f64);
            if kx != 0.0 || ky != 0.0 {
                total_b += shape_b.at(kx.hypot(ky) * dq) * dq * dq;
            }
        }
    }
    let mut plain = 0.0;
    for seed in 0..8 {
        let z = generate(&broad, qb, n, d, &fft, 200 + seed).heights;
        let m = HeightMap::new(n, n, z, d).unwrap();
        let none = Spectrum::from_map(&m, Window::None).unwrap();
        let r: Vec<f64> = none
            .q
            .iter()
            .zip(&none.c)
            .filter(|(q, _)| **q <= 0.5 * qb.cutoff)
            .map(|(q, c)| c / (0.25e-12 / total_b * shape_b.at(*q)))
            .collect();
        plain += r.iter().sum::<f64>() / r.len() as f64 / 8.0;
    }
    println!("level against the expected: {plain:.4} (no window), Hann against none {hann:.4}; Hurst fitted {hurst:.4} (8 seeds)");
    assert!((plain - 1.0).abs() < 0.02, "{plain}");
    assert!((hann - 1.0).abs() < 0.05, "{hann}");
    assert!((hurst - 0.8).abs() < 0.05, "{hurst}");
    // the map of one seed: the periodogram's samples are the rings k = 1 .. N/2
    assert_eq!(s.q.len(), n / 2);
}

#[test]
fn bad_spectra_are_refused_naming_the_fault() {
    let refused = |q: Vec<f64>, c: Vec<f64>, what: &str| {
        let e = Spectrum::new(q, c)
            .unwrap_err()
            .0
            .render(roughcontact_core::params::FrontEnd::Cli);
        assert!(e.contains(what), "{what}: {e}");
    };
    refused(vec![1.0, 2.0], vec![1.0, -1.0], "not negative");
    refused(vec![1.0, 2.0], vec![1.0, f64::NAN], "not negative");
    refused(vec![2.0, 1.0], vec![1.0, 1.0], "increase");
    refused(vec![0.0, 1.0], vec![1.0, 1.0], "positive");
    refused(vec![1.0], vec![1.0], "2 to");
    refused(vec![1.0, 2.0], vec![0.0, 0.0], "zero everywhere");
    let mut m = model(Level::HeightRms(1e-6));
    m.hurst = 1.0;
    assert!(m
        .check()
        .unwrap_err()
        .0
        .render(roughcontact_core::params::FrontEnd::Cli)
        .contains("hurst"));
    m.hurst = 0.8;
    m.rolloff = m.short_cutoff * 2.0;
    assert!(m.check().is_err());
    let s = model(Level::HeightRms(1e-6)).sampled(10).unwrap();
    assert!(s.fit_hurst(1.0, 2.0).is_err());
}

#[test]
fn a_self_affine_spectrum_from_height_and_gradient_has_both() {
    // sigma 1.41 um and m 0.107 (Table 1's) with h'_rms = sqrt 2 m, roll-off 100 um
    let two_pi = 2.0 * std::f64::consts::PI;
    let (h, g) = (1.41e-6, 0.107 * 2f64.sqrt());
    for (hurst, ql) in [(0.3, two_pi / 1e-3), (0.8, two_pi / 1e-4)] {
        let m = SelfAffine::from_height_and_gradient(hurst, ql, two_pi / 1e-4, h, g).unwrap();
        // the closed-form moments of the model found (the bisection's 1e-12 in q_s moves
        // M_2 by (2 - 2H) 1e-12 relative)
        assert!((m.moment(0).sqrt() / h - 1.0).abs() < 1e-12);
        assert!((m.moment(2).sqrt() / g - 1.0).abs() < 1e-10, "{m:?}");
        // and the sampled spectrum's, which integrates the power law exactly
        let s = m.sampled(20).unwrap();
        assert!((s.gradient_rms() / g - 1.0).abs() < 1e-9);
    }
    // a slope the plateau alone exceeds is refused, naming the slope and the roll-off
    let e = SelfAffine::from_height_and_gradient(0.8, two_pi / 1e-3, two_pi / 1e-3, h, 1e-4)
        .unwrap_err()
        .to_string();
    assert!(e.contains("slope") && e.contains("rolloff"), "{e}");
    let e = SelfAffine::from_height_and_gradient(1.0, two_pi / 1e-3, two_pi / 1e-4, h, g)
        .unwrap_err()
        .to_string();
    assert!(e.contains("hurst"), "{e}");
}

#[test]
fn abels_inversion_of_a_power_law_profile_spectrum_is_the_closed_form() {
    // C_1D = B q^-(1 + 2H) -> C_2D = B q^-(2 + 2H) Gamma(1 + H) / (sqrt(pi) Gamma(H + 1/2))
    for hurst in [0.3f64, 0.8] {
        let q: Vec<f64> = (0..=80)
            .map(|i| 1e3 * 10f64.powf(i as f64 / 20.0))
            .collect();
        let b = 1e-20;
        let c1: Vec<f64> = q.iter().map(|q| b * q.powf(-(1.0 + 2.0 * hurst))).collect();
        let c2 = super::abel_inversion(&q, &c1);
        let factor = libm::tgamma(1.0 + hurst) / (PI.sqrt() * libm::tgamma(hurst + 0.5));
        for (i, (&q, &c)) in q.iter().zip(&c2).enumerate() {
            let exact = b * q.powf(-(2.0 + 2.0 * hurst)) * factor;
            // the trapezoidal rule in t at steps of 1/400: 1e-5
            assert!(
                (c / exact - 1.0).abs() < 1e-4,
                "H {hurst} sample {i}: {c} {exact}"
            );
        }
    }
}

#[test]
fn a_surfaces_profiles_give_back_its_2d_spectrum() {
    // a realised isotropic self-affine surface (256^2 pixels of 1 um, Hurst 0.8, roll-off
    // at 32 pixels, the cutoff at 4): each row a profile; the 2-D spectrum from the rows'
    // 1-D spectra (Abel's inversion), averaged over the rows, against the map's rings
    let (n, d) = (256, 1e-6);
    let spec = SpectrumSpec {
        roughness: 0.5e-6,
        slope: 0.12,
        hurst: 0.8,
        rolloff: Some(32e-6),
    };
    let q = spectrum_for(&spec, n, d).unwrap();
    let fft = Fft2::new(n);
    // the rows' binned 1-D periodograms averaged (the bins are the same for every row),
    // inverted once; the maps' rings at the bins' wavenumbers
    let (mut c1, mut rings, mut qs) = (Vec::new(), Vec::new(), Vec::new());
    let seeds = 4;
    for seed in 0..seeds {
        let surface = generate(&spec, q, n, d, &fft, 20 + seed);
        let map = HeightMap::new(n, n, surface.heights.clone(), d).unwrap();
        let psd = Spectrum::from_map(&map, Window::None).unwrap();
        for r in 0..n {
            let (bq, bc) =
                super::binned_periodogram(&surface.heights[r * n..(r + 1) * n], d).unwrap();
            if c1.is_empty() {
                c1 = vec![0.0; bq.len()];
                rings = vec![0.0; bq.len()];
                qs = bq;
            }
            for (s, c) in c1.iter_mut().zip(&bc) {
                *s += c / (seeds as usize * n) as f64;
            }
        }
        for (r, q) in rings.iter_mut().zip(&qs) {
            *r += psd.at(*q) / seeds as f64;
        }
    }
    let c2 = super::abel_inversion(&qs, &c1);
    let mut worst = 0.0f64;
    for ((c, r), q_) in c2.iter().zip(&rings).zip(&qs) {
        if *q_ > 2.0 * q.rolloff && *q_ < q.cutoff / 2.0 {
            worst = worst.max((c / r - 1.0).abs());
        }
    }
    // measured: within 24 % (the bins' scatter carried into the derivative the inversion
    // takes, and the cutoff's sharp drop felt below it), the rings and the rows each
    // within a few per cent of their expectations
    assert!(worst < 0.3, "{worst}");
    // a profile too short is refused, naming its length
    let e = Spectrum::from_profile(&[1.0; 10], d)
        .unwrap_err()
        .to_string();
    assert!(e.contains("too short"), "{e}");
}
