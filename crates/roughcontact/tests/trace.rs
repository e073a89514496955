//! Surface parameters from measured traces, against synthetic traces of known statistics:
//! a sine (exact values), a Gaussian random profile of a given spectrum (its Rq and
//! Delta q within the stated sampling error), a line or an arc plus a profile (the form
//! removed), the Gaussian filter's transmission, and refusals.

use std::f64::consts::PI;

use roughcontact::trace::{analyse, gaussian_roughness, Form, Trace, MIN_POINTS};

/// A deterministic pseudo-random sequence in [0, 1) (SplitMix64), so the tests need no RNG
/// crate and are reproducible.
fn uniform(seed: u64) -> impl FnMut() -> f64 {
    let mut s = seed;
    move || {
        s = s.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = s;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
}

fn grid(n: usize, dx: f64) -> Vec<f64> {
    (0..n).map(|i| i as f64 * dx).collect()
}

#[test]
fn a_sine_has_its_exact_parameters() {
    // z = A sin(k x) over whole periods: Rq = A/sqrt 2, Ra = 2A/pi, Rsk = 0, Rku = 1.5,
    // Delta q = A k / sqrt 2 (the seven-point derivative is exact to (k dx)^6 / 140)
    let (a, wavelength, dx) = (1e-6, 100e-6, 0.5e-6);
    let k = 2.0 * PI / wavelength;
    let n = 40 * 200 + 1; // 40 periods
    let x = grid(n, dx);
    let z: Vec<f64> = x.iter().map(|x| a * (k * x).sin()).collect();
    let r = analyse(&Trace::new(x, z).unwrap(), Form::Line, 2, None).unwrap();
    let rel = |v: f64, want: f64| (v / want - 1.0).abs();
    // (the least-squares line of a sine over 40 periods takes 2.5e-4 of its RMS: 1e-3)
    assert!(rel(r.roughness, a / 2f64.sqrt()) < 1e-3, "{}", r.roughness);
    assert!(rel(r.ra, 2.0 * a / PI) < 1e-3, "{}", r.ra);
    assert!(
        r.skewness.abs() < 5e-3 && rel(r.kurtosis, 1.5) < 5e-3,
        "{} {}",
        r.skewness,
        r.kurtosis
    );
    assert!(rel(r.slope, a * k / 2f64.sqrt()) < 1e-3, "{}", r.slope);
    // a sine is far from Gaussian: flagged
    assert!(r
        .diagnostics
        .diagnostics
        .iter()
        .any(|d| d.code == "non_gaussian_heights"));
}

/// A Gaussian random process on the trace: Fourier modes `j = j_lo..j_hi` of the trace's
/// length `L` (wavelengths 200 um down to 8 um) with independent normal cosine and sine
/// coefficients of variance `s_j^2` from a self-affine spectrum (Box-Muller from the
/// SplitMix sequence). Its expected Rq^2 is `sum s_j^2` and expected Delta q^2
/// `sum (s_j k_j)^2`; a realisation scatters about them as the sampling error says.
fn gaussian_profile(n: usize, dx: f64, seed: u64) -> (Vec<f64>, Vec<f64>, f64, f64) {
    let mut u = uniform(seed);
    let mut normal = move || {
        let (a, b) = (u().max(1e-300), u());
        (-2.0 * a.ln()).sqrt() * (2.0 * PI * b).cos()
    };
    let length = n as f64 * dx;
    let (j_lo, j_hi) = ((length / 200e-6).ceil() as usize, (length / 8e-6) as usize);
    let modes: Vec<(f64, f64, f64, f64)> = (j_lo..=j_hi)
        .map(|j| {
            let k = 2.0 * PI * j as f64 / length;
            let s = k.powf(-1.6);
            (k, s, s * normal(), s * normal())
        })
        .collect();
    let var: f64 = modes.iter().map(|m| m.1 * m.1).sum();
    let scale = 1.2e-6 / var.sqrt();
    let x = grid(n, dx);
    let z = x
        .iter()
        .map(|x| {
            modes
                .iter()
                .map(|(k, _, a, b)| scale * (a * (k * x).cos() + b * (k * x).sin()))
                .sum()
        })
        .collect();
    let dq2: f64 = modes
        .iter()
        .map(|(k, s, _, _)| (scale * s * k).powi(2))
        .sum();
    (x, z, 1.2e-6, dq2.sqrt())
}

#[test]
fn a_gaussian_profile_gives_its_roughness_and_slope_within_the_stated_error() {
    let mut worst = (0.0f64, 0.0f64);
    for seed in 1..=6 {
        let (x, z, rq, dq) = gaussian_profile(20_000, 0.25e-6, seed);
        let r = analyse(&Trace::new(x, z).unwrap(), Form::Line, 2, None).unwrap();
        let (er, es) = (
            (r.roughness - rq).abs() / r.roughness_standard_error,
            (r.slope - dq).abs() / r.slope_standard_error,
        );
        println!(
            "seed {seed}: Rq {:.4} um ({:.4}, se {:.3}), Dq {:.4} ({dq:.4}, se {:.4}), Rsk {:.2} Rku {:.2}",
            r.roughness * 1e6,
            rq * 1e6,
            r.roughness_standard_error * 1e6,
            r.slope,
            r.slope_standard_error,
            r.skewness,
            r.kurtosis
        );
        worst = (worst.0.max(er), worst.1.max(es));
        assert!(
            r.diagnostics.warnings.is_empty(),
            "{:?}",
            r.diagnostics.warnings
        );
    }
    // within four standard errors in every one of six traces (a 4-sigma bound: the
    // stated error is honest, not a fit); and the errors are a few per cent, not tiny
    println!(
        "worst deviation in standard errors: Rq {:.2}, Dq {:.2}",
        worst.0, worst.1
    );
    assert!(worst.0 < 4.0 && worst.1 < 4.0, "{worst:?}");
}

#[test]
fn forms_are_removed() {
    let (x, z0, _, _) = gaussian_profile(8000, 0.25e-6, 9);
    let base = analyse(
        &Trace::new(x.clone(), z0.clone()).unwrap(),
        Form::Line,
        2,
        None,
    )
    .unwrap();
    // a tilted line plus the profile: the same parameters after line removal
    let tilted: Vec<f64> = x
        .iter()
        .zip(&z0)
        .map(|(x, z)| z + 3e-3 * x + 2e-6)
        .collect();
    let r = analyse(&Trace::new(x.clone(), tilted).unwrap(), Form::Line, 2, None).unwrap();
    assert!((r.roughness / base.roughness - 1.0).abs() < 1e-9);
    assert!((r.slope / base.slope - 1.0).abs() < 1e-9);
    // an arc of radius 25 mm (a sphere's profile) plus the profile: the circle removes it
    // to the profile's own parameters (the residual of the algebraic fit is far below Rq)
    let x_mid = x[x.len() / 2];
    let arc: Vec<f64> = x
        .iter()
        .zip(&z0)
        .map(|(x, z)| z + (0.025f64.powi(2) - (x - x_mid).powi(2)).sqrt())
        .collect();
    let r = analyse(
        &Trace::new(x.clone(), arc.clone()).unwrap(),
        Form::Circle,
        2,
        None,
    )
    .unwrap();
    println!(
        "circle: Rq {} vs {}, Dq {} vs {}",
        r.roughness, base.roughness, r.slope, base.slope
    );
    assert!(
        (r.roughness / base.roughness - 1.0).abs() < 0.01,
        "{}",
        r.roughness
    );
    assert!((r.slope / base.slope - 1.0).abs() < 0.01);
    // a quadratic removes it nearly as well; a line does not
    let q = analyse(
        &Trace::new(x.clone(), arc.clone()).unwrap(),
        Form::Polynomial,
        2,
        None,
    )
    .unwrap();
    assert!((q.roughness / base.roughness - 1.0).abs() < 0.02);
    let l = analyse(&Trace::new(x, arc).unwrap(), Form::Line, 2, None).unwrap();
    assert!(l.roughness > 2.0 * base.roughness);
}

#[test]
fn the_gaussian_filter_transmits_half_at_the_cutoff() {
    // ISO 16610-21: the roughness profile's transmission of a sine of wavelength lambda is
    // 1 - exp(-pi (a lambda_c / lambda)^2), a = sqrt(ln 2 / pi): 0.5 at lambda_c
    let (dx, cutoff) = (0.5e-6, 0.25e-3);
    let alpha = (std::f64::consts::LN_2 / PI).sqrt();
    for ratio in [0.3, 1.0, 3.0] {
        let wavelength = ratio * cutoff;
        let n = (40.0 * cutoff / dx) as usize;
        let z: Vec<f64> = (0..n)
            .map(|i| (2.0 * PI * i as f64 * dx / wavelength).sin())
            .collect();
        let r = gaussian_roughness(&z, dx, cutoff);
        let rq = (r.iter().map(|v| v * v).sum::<f64>() / r.len() as f64).sqrt();
        let want = 1.0 - (-PI * (alpha * cutoff / wavelength).powi(2)).exp();
        println!(
            "lambda/lambda_c {ratio}: transmission {:.4} (ISO {want:.4})",
            rq * 2f64.sqrt()
        );
        assert!((rq * 2f64.sqrt() - want).abs() < 2e-3, "{ratio}: {rq}");
    }
}

#[test]
fn waviness_is_filtered_and_the_ends_trimmed() {
    let (x, z0, _, _) = gaussian_profile(16_000, 0.25e-6, 4);
    let base = analyse(
        &Trace::new(x.clone(), z0.clone()).unwrap(),
        Form::Line,
        2,
        None,
    )
    .unwrap();
    let wavy: Vec<f64> = x
        .iter()
        .zip(&z0)
        .map(|(x, z)| z + 5e-6 * (2.0 * PI * x / 2e-3).sin())
        .collect();
    let raw = analyse(
        &Trace::new(x.clone(), wavy.clone()).unwrap(),
        Form::Line,
        2,
        None,
    )
    .unwrap();
    assert!(raw.roughness > 2.0 * base.roughness);
    let f = analyse(&Trace::new(x, wavy).unwrap(), Form::Line, 2, Some(0.25e-3)).unwrap();
    assert_eq!(f.evaluated_points, 16_000 - 2 * 1000);
    // the profile's longest wavelengths (200 um) lose a few per cent at 250 um
    assert!(
        (f.roughness / base.roughness - 1.0).abs() < 0.1,
        "{}",
        f.roughness
    );
    assert!((f.slope / base.slope - 1.0).abs() < 0.02);
}

#[test]
fn units_from_the_header_or_given() {
    let mut text = String::from("x [mm],z [um]\n");
    for i in 0..400 {
        let x = i as f64 * 0.5e-3; // mm
        text.push_str(&format!("{x},{}\n", (2.0 * PI * x / 0.05).sin()));
    }
    let t = Trace::from_csv(&text, None, None).unwrap();
    assert!((t.spacing() - 0.5e-6).abs() < 1e-18);
    let r = analyse(&t, Form::Line, 2, None).unwrap();
    // four periods: the least-squares line takes 2 % of the sine's RMS
    assert!(
        (r.roughness / (1e-6 / 2f64.sqrt()) - 1.0).abs() < 0.03,
        "{}",
        r.roughness
    );
    // the same numbers without units in the header, with the units given
    let bare = text.replacen("x [mm],z [um]", "x,z", 1);
    let t2 = Trace::from_csv(&bare, Some(1e-3), Some(1e-6)).unwrap();
    assert_eq!(t.x, t2.x);
    // a header unit and a different given unit: refused
    assert!(Trace::from_csv(&text, Some(1e-6), None).is_err());
    // coarse sampling is warned about
    let coarse = text.replacen("x [mm]", "x [m]", 1);
    let t3 = Trace::from_csv(&coarse, None, None).unwrap();
    let r3 = analyse(&t3, Form::Line, 2, None).unwrap();
    assert!(r3
        .diagnostics
        .diagnostics
        .iter()
        .any(|d| d.code == "coarse_sampling"));
}

#[test]
fn bad_traces_are_refused_with_the_reason() {
    let ok = |n: usize| {
        (
            grid(n, 1e-6),
            (0..n)
                .map(|i| (i as f64 * 0.1).sin() * 1e-6)
                .collect::<Vec<_>>(),
        )
    };
    let msg = |r: Result<Trace, roughcontact::trace::TraceError>| r.unwrap_err().to_string();
    let (x, z) = ok(MIN_POINTS - 1);
    assert!(msg(Trace::new(x, z)).contains("at least 256"));
    let (mut x, z) = ok(400);
    x.swap(10, 11);
    assert!(msg(Trace::new(x, z)).contains("increase"));
    let (mut x, z) = ok(400);
    x[200] += 0.3e-6;
    assert!(msg(Trace::new(x, z)).contains("equally spaced"));
    let (x, mut z) = ok(400);
    z[5] = f64::NAN;
    assert!(msg(Trace::new(x, z)).contains("finite"));
    let (x, z) = ok(400);
    let t = Trace::new(x, z).unwrap();
    let e = analyse(&t, Form::Line, 2, Some(0.2e-3))
        .unwrap_err()
        .to_string();
    assert!(e.contains("three cutoffs"), "{e}");
    assert!(analyse(&t, Form::Polynomial, 11, None).is_err());
    let flat = Trace::new(grid(400, 1e-6), vec![1e-6; 400]).unwrap();
    assert!(analyse(&flat, Form::Line, 2, None)
        .unwrap_err()
        .to_string()
        .contains("flat"));
    assert!(Trace::from_csv("x,z\n1,nan\n", None, None).is_err());
    assert!(Trace::from_csv("x [furlong],z\n1,2\n", None, None)
        .unwrap_err()
        .to_string()
        .contains("unknown length unit"));
    assert!(Trace::from_csv("x,z\n1,abc\n", None, None)
        .unwrap_err()
        .to_string()
        .contains("line 2"));
}
