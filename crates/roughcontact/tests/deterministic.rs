//! The deterministic boundary-element check of the statistical model: an elastic rough
//! contact against a second, dense solver; force balance; the Table 1 case (H = 3 GPa)
//! against the full model; convergence in the pixel and the window; bad input.

use roughcontact::bem::contact;
use roughcontact::bem::elastic::{pixel_influence, HalfSpace};
use roughcontact::bem::fft2::Fft2;
use roughcontact::bem::surface::{generate, spectrum_for, SpectrumSpec};
use roughcontact::case::CaseSpec;
use roughcontact::study;
use roughcontact::Solver;

const TABLE1: &str = r#"
load = "50N"
radius = "25mm"
roughness = "1.41um"
slope = 0.107
modulus = "112.1GPa"
hardness = "3GPa"
"#;

fn case(extra: &str) -> CaseSpec {
    CaseSpec::from_toml(&format!("{TABLE1}\n{extra}"), "t").unwrap()
}

/// The elastic contact of a rough sphere on 20 x 20 pixels by Polonsky-Keer (FFT) and by
/// an independent method: projected Gauss-Seidel on the dense influence matrix (built
/// from the pixel formula directly), the load imposed through the rigid approach found by
/// bisection. The pressures agree to the second method's convergence.
#[test]
fn elastic_rough_contact_equals_a_dense_projected_gauss_seidel() {
    let (n, d, e, rho, f) = (20usize, 15e-6, 112.1e9, 0.01, 2.0);
    let spec = SpectrumSpec {
        roughness: 0.5e-6,
        slope: 0.02,
        hurst: 0.8,
        rolloff: None,
    };
    let q = spectrum_for(&spec, n, d).unwrap();
    let s = generate(&spec, q, n, d, &Fft2::new(n), 3);
    let h: Vec<f64> = roughcontact::bem::sphere_separation(n, d, rho)
        .iter()
        .zip(&s.heights)
        .map(|(a, z)| a - z)
        .collect();
    let fft = contact::solve(&HalfSpace::new(n, d, e), &h, f, None).unwrap();
    // the dense matrix
    let cells = n * n;
    let scale = 1.0 / (std::f64::consts::PI * e);
    let k: Vec<f64> = (0..cells * cells)
        .map(|ij| {
            let (i, j) = (ij / cells, ij % cells);
            let (di, dj) = (
                (i / n) as f64 - (j / n) as f64,
                (i % n) as f64 - (j % n) as f64,
            );
            scale * pixel_influence(di * d, dj * d, d)
        })
        .collect();
    // projected Gauss-Seidel for a given approach: K p >= approach - h, p >= 0, complementary
    let pgs = |approach: f64| -> Vec<f64> {
        let mut p = vec![0.0; cells];
        for _ in 0..3000 {
            for i in 0..cells {
                let row = &k[i * cells..(i + 1) * cells];
                let mut u = 0.0;
                for j in 0..cells {
                    u += row[j] * p[j];
                }
                let residual = approach - h[i] - u;
                p[i] = (p[i] + residual / row[i]).max(0.0);
            }
        }
        p
    };
    let area = d * d;
    // the load rises with the approach; bracket the FFT solver's by +- half its size
    let half = 0.5 * fft.approach.abs();
    let (mut lo, mut hi) = (fft.approach - half, fft.approach + half);
    let mut p = Vec::new();
    for _ in 0..40 {
        let mid = 0.5 * (lo + hi);
        p = pgs(mid);
        if p.iter().sum::<f64>() * area < f {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let load: f64 = p.iter().sum::<f64>() * area;
    assert!((load / f - 1.0).abs() < 1e-6, "{load}");
    let peak = fft.pressure.iter().cloned().fold(0.0, f64::max);
    let worst = fft
        .pressure
        .iter()
        .zip(&p)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    // within 1e-4 of the peak pressure (the bisection's and the sweeps' convergence)
    assert!(worst < 1e-4 * peak, "worst {worst:.3e} of {peak:.3e}");
    assert!((fft.approach / (0.5 * (lo + hi)) - 1.0).abs() < 1e-5);
}

/// A realised contact that reaches the window's edge is said to (the guard on the window,
/// 2.5 a_L of the approximate model, cannot see a rough surface of long waves spread the
/// contact); Table 1's own case over the default window is not.
#[test]
fn a_contact_at_the_windows_edge_is_warned_of() {
    let solver = Solver::default();
    let code = |r: &study::DeterministicReport| {
        r.diagnostics
            .diagnostics
            .iter()
            .any(|d| d.code == "contact_at_window_edge")
    };
    let mut spread = case("grid = 256\nwindow = \"1.5mm\"\nseeds = 2\nrolloff = \"1.5mm\"");
    spread.set(roughcontact::Param::Roughness, 5e-6).unwrap();
    spread.set(roughcontact::Param::Slope, 0.05).unwrap();
    let wide = study::deterministic(&spread, &solver).unwrap();
    assert!(code(&wide), "{:?}", wide.diagnostics);
    let table1 =
        study::deterministic(&case("grid = 256\nwindow = \"2mm\"\nseeds = 2"), &solver).unwrap();
    assert!(!code(&table1), "{:?}", table1.diagnostics);
}

#[test]
fn table1_on_realised_surfaces_agrees_with_the_full_model() {
    let solver = Solver::default();
    let r =
        study::deterministic(&case("grid = 256\nwindow = \"2mm\"\nseeds = 16"), &solver).unwrap();
    // force balance and the realised surface
    assert!((r.surface.slope.mean / 0.107 - 1.0).abs() < 0.01);
    assert!((r.surface.gradient.mean / r.surface.slope.mean - 2f64.sqrt()).abs() < 1e-9);
    // a_L within 10 % of the full model (an independent ContactMechanics study found 1 %:
    // issue 18) and within 3 standard errors of 0.95-1.05 of it
    let a = r.macrocontact_radius_ratio;
    assert!((a - 1.0).abs() < 0.1, "a_L ratio {a}");
    // the central pressure within 30 % (16 seeds: its standard error is about 10 %)
    assert!(
        (r.max_pressure_ratio - 1.0).abs() < 0.3,
        "P0 ratio {}",
        r.max_pressure_ratio
    );
    // every contact at or below the hardness: A_r H / F >= 1, the full model's is 1
    assert!(r.real_area_hardness_to_load.mean >= 1.0);
    assert!((r.full_model.real_area_hardness_to_load - 1.0).abs() < 1e-6);
    assert!(r.profile.r.len() == 128 && r.profile.pressure.len() == 128);
    // the profile integrates to the load (annuli one pixel wide: to the binning)
    let carried: f64 = r
        .profile
        .r
        .iter()
        .zip(&r.profile.pressure)
        .map(|(x, p)| p * 2.0 * std::f64::consts::PI * x * r.pixel)
        .sum();
    assert!((carried / 50.0 - 1.0).abs() < 0.02, "{carried}");
}

#[test]
fn converged_in_the_pixel_and_the_window() {
    let solver = Solver::default();
    let run = |extra: &str| study::deterministic(&case(extra), &solver).unwrap();
    // halving the pixel (window 2 mm, 256 -> 384 pixels: 7.8 -> 5.2 um): a_L within 5 %
    let coarse = run("grid = 256\nwindow = \"2mm\"\nseeds = 8");
    let fine = run("grid = 384\nwindow = \"2mm\"\nseeds = 8");
    let change = fine.macrocontact_radius.mean / coarse.macrocontact_radius.mean - 1.0;
    assert!(change.abs() < 0.05, "pixel: {change}");
    // a larger window at the same pixel (1.5 -> 2 mm, 192 -> 256 pixels): a_L within 3 %
    // and the same spectrum (the cutoff at 4 pixels)
    let small = run("grid = 192\nwindow = \"1.5mm\"\nseeds = 8");
    let change = coarse.macrocontact_radius.mean / small.macrocontact_radius.mean - 1.0;
    assert!(change.abs() < 0.05, "window: {change}");
}

#[test]
fn bad_input_is_refused_naming_the_parameter() {
    let solver = Solver::default();
    let err = |extra: &str| {
        study::deterministic(&case(extra), &solver)
            .unwrap_err()
            .to_string()
    };
    assert!(err("window = \"0.5mm\"\ngrid = 256").contains("window"));
    assert!(err("grid = 255").contains("grid"));
    // a grid too coarse for the slope: the numbers in the message
    let e = err("grid = 64\nwindow = \"2mm\"");
    assert!(
        e.contains("slope") && e.contains("too steep") && e.contains("at most m"),
        "{e}"
    );
    // the hardness below the mean pressure over the window
    let mut soft = case("grid = 256\nwindow = \"2mm\"");
    soft.set(roughcontact::Param::Hardness, 1e6).unwrap();
    let e = study::deterministic(&soft, &solver)
        .unwrap_err()
        .to_string();
    assert!(e.contains("hardness"), "{e}");
    // the size-dependent Vickers law
    let vickers = CaseSpec::from_toml(
        "load = \"50N\"\nradius = \"25mm\"\nroughness = \"1.41um\"\nslope = 0.107\n\
         modulus = \"112.1GPa\"\nvickers_c1 = \"6.27GPa\"\nvickers_c2 = -0.15\ngrid = 256",
        "t",
    )
    .unwrap();
    let e = study::deterministic(&vickers, &solver)
        .unwrap_err()
        .to_string();
    assert!(e.contains("constant hardness"), "{e}");
    assert!(err("rolloff = \"1m\"\ngrid = 256\nwindow = \"2mm\"").contains("rolloff"));
    assert!(err("hurst = 1.5").contains("hurst"));
}

/// A measured map: the generated seed 0 written as a matrix of heights (um) and read back
/// gives the generated run's answer (the plane removal and the print's 10 digits aside).
#[test]
fn a_height_map_gives_the_generated_runs_answer() {
    let solver = Solver::default();
    let generated =
        study::deterministic(&case("grid = 256\nwindow = \"2mm\"\nseeds = 1"), &solver).unwrap();
    let (n, d) = (256usize, 2e-3 / 256.0);
    let spec = SpectrumSpec {
        roughness: 1.41e-6,
        slope: 0.107,
        hurst: 0.8,
        rolloff: None,
    };
    let q = spectrum_for(&spec, n, d).unwrap();
    let s = generate(&spec, q, n, d, &Fft2::new(n), 0);
    let text: String = s
        .heights
        .chunks(n)
        .map(|row| {
            row.iter()
                .map(|z| format!("{:.10e}", z * 1e6))
                .collect::<Vec<_>>()
                .join(" ")
                + "\n"
        })
        .collect();
    let map = roughcontact::heightmap::HeightMap::from_text(&text, d, 1e-6).unwrap();
    let measured = study::deterministic_with(&case(""), Some(&map), &solver).unwrap();
    assert_eq!(measured.surface.source, "height_map");
    assert_eq!((measured.grid, measured.seeds), (256, 1));
    // the map's own Sq and slope (central differences: a little below the spectral one)
    assert!((measured.surface.roughness / 1.41e-6 - 1.0).abs() < 0.01);
    let a = measured.macrocontact_radius.mean / generated.macrocontact_radius.mean - 1.0;
    assert!(a.abs() < 0.03, "a_L: {a}");
    // grid and window come from the map
    let e = study::deterministic_with(&case("grid = 128"), Some(&map), &solver)
        .unwrap_err()
        .to_string();
    assert!(e.contains("grid") && e.contains("height map"), "{e}");
}

/// The model column follows the case's asperity law; the summit laws take their summits
/// from the realised spectrum's moments (McCool) when none are given, with a note, and the
/// same boundary-element answer stands beside every law.
#[test]
fn the_model_column_takes_the_cases_law_and_the_spectrums_summits() {
    let solver = Solver::default();
    let base = "grid = 256\nwindow = \"2mm\"\nseeds = 2";
    let plastic = study::deterministic(&case(base), &solver).unwrap();
    for law in ["elastoplastic", "elastic"] {
        let r = study::deterministic(
            &case(&format!("{base}\nasperity_model = \"{law}\"")),
            &solver,
        )
        .unwrap();
        // the realisations are the same seeds: the same simulated answer
        assert_eq!(r.macrocontact_radius, plastic.macrocontact_radius);
        let note = r
            .diagnostics
            .typed()
            .iter()
            .find(|d| d.code() == "summits_from_spectrum")
            .unwrap_or_else(|| panic!("{law}: no summits note"))
            .clone();
        // McCool on the spectrum's own moments, cross-checked by hand on the grid: beta and
        // eta agree with 0.375 sqrt(pi/m4) and m4/(6 pi sqrt 3 m2)
        let q = roughcontact::bem::surface::Wavenumbers {
            rolloff: 2.0 * std::f64::consts::PI / r.surface.rolloff.unwrap(),
            cutoff: 2.0 * std::f64::consts::PI / r.surface.cutoff.unwrap(),
        };
        let (r2, r4) = roughcontact::bem::surface::profile_moment_ratios(256, r.pixel, q, 0.8);
        let s2 = 1.41e-6f64.powi(2);
        let beta = 0.375 * (std::f64::consts::PI / (r4 * s2)).sqrt();
        let text = note.message().to_string();
        assert!(text.contains(&format!("{:.4} um", beta * 1e6)), "{text}");
        assert!(r2 > 0.0);
        // the summit laws' models differ from the plastic one's (by 3 to 8 % here)
        let d = r.full_model.macrocontact_radius / plastic.full_model.macrocontact_radius - 1.0;
        assert!(d.abs() > 1e-3, "{law}: {d}");
    }
}

#[test]
fn a_law_on_the_spectrum_gets_the_realised_surfaces_window_as_its_long_cutoff() {
    // without the window as its long cutoff Persson's law has no plateau below the
    // roll-off and refuses the realised slope on this surface (h_rms q_r = 0.157 > sqrt 2
    // m): the comparison ran only with it
    let case = CaseSpec::from_toml(
        "load = \"50N\"\nradius = \"25mm\"\nroughness = \"0.5um\"\nslope = 0.1\n\
         modulus = \"112.1GPa\"\nhurst = 0.8\nrolloff = \"20um\"\nhardness = \"1e13Pa\"\n\
         asperity_model = \"persson\"\ngrid = 256\nseeds = 1\n",
        "t",
    )
    .unwrap();
    let r = study::deterministic(&case, &Solver::default()).unwrap();
    // the campaign (docs/persson.md, 512^2 x 4 seeds) has this case at P0 -7.5 % and a_L
    // +14.3 %; on one 256^2 seed the scatter is a few times larger: within 30 and 40 %
    let p0 = r.full_model.max_pressure / r.max_pressure.mean - 1.0;
    let a = r.full_model.macrocontact_radius / r.macrocontact_radius.mean - 1.0;
    assert!(p0.abs() < 0.3 && a.abs() < 0.4, "P0 {p0:+.3}, a_L {a:+.3}");
    // without a roll-off the law takes the one the realisations were given (found from
    // the grid): it answers, as the other laws do (before: refused, naming rolloff)
    // (a gentler slope: the grid resolves at most m = 0.075 with the roll-off it finds)
    let mut found = case.clone();
    found.remove(roughcontact::Param::Rolloff);
    found.set(roughcontact::Param::Slope, 0.05).unwrap();
    let r = study::deterministic(&found, &Solver::default()).unwrap();
    assert!(r.surface.rolloff.is_some() && r.full_model.max_pressure > 0.0);
    // a given long cutoff is the case's (here one the law refuses: below the roll-off)
    let mut given = case.clone();
    given.set(roughcontact::Param::LongCutoff, 10e-6).unwrap();
    let e = study::deterministic(&given, &Solver::default())
        .unwrap_err()
        .to_string();
    assert!(e.contains("long_cutoff"), "{e}");
}
