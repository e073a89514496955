//! `deterministic` with a flat (radius flat, nominal pressures) and the spots' conductance
//! of the sphere: the boundary elements' rows against the model crate's own solve of the
//! same realisation, the stiffness analogy on the same masks, Persson's theory on the
//! realisations' periodograms, the flat-flat model's exact plastic relation, the measured
//! map's route, the smooth sphere's isothermal disk, bad input.

use roughcontact::bem::elastic::HalfSpace;
use roughcontact::bem::fft2::Fft2;
use roughcontact::bem::flat::flat_rows;
use roughcontact::bem::surface::{generate, spectrum_for, SpectrumSpec};
use roughcontact::case::CaseSpec;
use roughcontact::study::{self, DeterministicOutcome};
use roughcontact::Solver;

/// A steel-like flat joint, elastic (a hardness above every local pressure: the problem of
/// Persson's theory), on a 256 um window of 1 um pixels.
const FLAT: &str = r#"
radius = "flat"
roughness = "1um"
slope = 0.1
modulus = "112.1GPa"
hardness = "10000GPa"
conductivity = "16.6W/mK"
window = "256um"
grid = 256
"#;

fn case(extra: &str) -> CaseSpec {
    CaseSpec::from_toml(FLAT, "t")
        .unwrap()
        .merged_with(&CaseSpec::from_toml(extra, "extra").unwrap())
}

fn flat(case: &CaseSpec, pressures: &[f64]) -> study::DeterministicFlatReport {
    study::deterministic_flat(case, None, Some(pressures), &Solver::default(), &|| {}).unwrap()
}

/// One seed's rows are the model crate's solve of the same realisation (seed 0 of the same
/// spectrum): the study adds nothing to the boundary elements' numbers.
#[test]
fn one_seed_is_the_boundary_elements_solve_of_that_realisation() {
    let pressures = [1e7, 1e8];
    let r = flat(&case("seeds = 1"), &pressures);
    let (n, d) = (256usize, 1e-6);
    let spec = SpectrumSpec {
        roughness: 1e-6,
        slope: 0.1,
        hurst: 0.8,
        rolloff: None,
    };
    let q = spectrum_for(&spec, n, d).unwrap();
    let s = generate(&spec, q, n, d, &Fft2::new(n), 0);
    let rows = flat_rows(
        &HalfSpace::periodic(n, d, 112.1e9),
        Some(&HalfSpace::periodic(n, d, 16.6)),
        &s.heights,
        &pressures,
        Some(1e13),
    )
    .unwrap();
    for (a, b) in r.rows.iter().zip(&rows) {
        assert_eq!(
            a.area_fraction.mean.to_bits(),
            b.point.area_fraction.to_bits()
        );
        assert_eq!(a.mean_gap.mean.to_bits(), b.point.mean_gap.to_bits());
        assert_eq!(a.stiffness.mean.to_bits(), b.stiffness.to_bits());
        assert!(a.area_fraction.std_error.is_none());
    }
    assert_eq!((r.seeds, r.grid, r.geometry), (1, 256, "flat"));
    assert!((r.surface.slope.mean - s.slope()).abs() < 1e-15);
}

/// Elastic, four seeds at p/E* from 1e-4 to 1e-3: the spots' conductance of each mask
/// against Barber's analogy on the finite-difference stiffness, and Persson's theory (Yang
/// and Persson's form) on the same realisations.
#[test]
fn the_spots_conduct_as_the_stiffness_says_and_persson_is_near_the_boundary_elements() {
    let e = 112.1e9;
    let pressures = [1e-4 * e, 1e-3 * e];
    let r = flat(&case("seeds = 4"), &pressures);
    for row in &r.rows {
        assert!(row.plastic_fraction.mean.to_bits() == 0, "elastic: {row:?}");
        // the analogy holds for the mask's incremental stiffness exactly (the same
        // operator); the finite difference approximates that to its truncation
        // (STIFFNESS_STEP^2 / 3 = 0.08 %) and the edge pixels by which the masks at
        // (1 -+ 0.05) p differ from p's: 1 % allowed (measured: 0.05-0.1 %)
        let spots = row.spots_conductance.unwrap().mean;
        let analogy = row.analogy_conductance.unwrap().mean;
        assert!((spots / analogy - 1.0).abs() < 0.01, "{spots} vs {analogy}");
        // Persson's area and separation within the corrected theories' known accuracy
        // (a few to about 20 %; docs/persson.md's table on these families: up to 18 %
        // in A/A0 and 8 % in u at these pressures): 25 % allowed
        let a = row.persson.area_fraction.mean / row.area_fraction.mean - 1.0;
        let u = row.persson.separation.mean / row.mean_gap.mean - 1.0;
        assert!(a.abs() < 0.25 && u.abs() < 0.25, "A {a}, u {u}: {row:?}");
        // the theory's conductance is its stiffness's, k_s K / E'
        let h = row.persson.contact_conductance.unwrap().mean;
        assert!((h / (16.6 * row.persson.stiffness.mean / e) - 1.0).abs() < 1e-12);
    }
    // more pressure, more contact, a smaller gap, a stiffer joint
    let (lo, hi) = (&r.rows[0], &r.rows[1]);
    assert!(hi.area_fraction.mean > lo.area_fraction.mean);
    assert!(hi.mean_gap.mean < lo.mean_gap.mean);
    assert!(hi.stiffness.mean > lo.stiffness.mean);
}

/// The model column is the flat-flat joint of the case's law: with plastic microcontacts
/// at a constant hardness, A_r/A_a = P/H exactly (CMY, Eq. 2) and CMY's conductance; the
/// boundary elements capped at a real hardness have pixels at it.
#[test]
fn the_plastic_model_column_and_a_capped_contact() {
    let r = flat(
        &case("seeds = 2\nhardness = \"3GPa\"\ngrid = 128\nwindow = \"128um\""),
        &[1e7, 3e7],
    );
    for row in &r.rows {
        let m = row.model.unwrap();
        assert!(
            (m.area_fraction / (row.pressure / 3e9) - 1.0).abs() < 1e-9,
            "{m:?}"
        );
        assert!(m.stiffness > 0.0 && m.separation > 0.0);
        assert_eq!(
            m.contact_conductance.map(f64::to_bits),
            m.plastic_conductance.map(f64::to_bits)
        );
        assert!(row.plastic_fraction.mean > 0.0, "{row:?}");
        // no pixel carries more than the hardness
        assert!(row.area_fraction.mean >= row.pressure / 3e9);
    }
    // a law on the spectrum has no flat-flat model: Persson's is the comparison
    let p = flat(
        &case("seeds = 1\ngrid = 128\nwindow = \"128um\"\nasperity_model = \"persson\"\nrolloff = \"32um\""),
        &[1e7],
    );
    assert!(p.rows[0].model.is_none());
}

/// A measured map: its levelled central square is the one surface (taken as periodic),
/// solved as the model crate solves those heights; the generated seed 0 written as a map
/// and read back gives about the generated run's rows (the plane removed from a periodic
/// realisation leaves a step where its edges meet, which the periodic solve sees).
#[test]
fn a_height_map_is_its_levelled_square_solved_as_periodic() {
    let pressures = [3e7];
    let generated = flat(&case("seeds = 1"), &pressures);
    let (n, d) = (256usize, 1e-6);
    let spec = SpectrumSpec {
        roughness: 1e-6,
        slope: 0.1,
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
    let mut c = case("");
    c.remove(roughcontact::Param::Window);
    c.remove(roughcontact::Param::Grid);
    let measured =
        study::deterministic_flat(&c, Some(&map), Some(&pressures), &Solver::default(), &|| {})
            .unwrap();
    assert_eq!(measured.surface.source, "height_map");
    assert_eq!((measured.grid, measured.seeds), (256, 1));
    let (square, side) = map.square(roughcontact::bem::MAX_GRID as usize);
    let rows = flat_rows(
        &HalfSpace::periodic(side, d, 112.1e9),
        None,
        &square,
        &pressures,
        Some(1e13),
    )
    .unwrap();
    let (a, b) = (&measured.rows[0], &generated.rows[0]);
    assert_eq!(
        a.area_fraction.mean.to_bits(),
        rows[0].point.area_fraction.to_bits()
    );
    assert_eq!(a.stiffness.mean.to_bits(), rows[0].stiffness.to_bits());
    // against the generated surface unlevelled: the area and the gap within 15 %
    // (measured: 7 %, 6 %); the stiffness of one seed's 0.4 % contact is set by its few
    // largest clusters, which the seam's step moves (measured: 37 % lower), so it is only
    // printed
    println!(
        "stiffness: measured {:.5e} generated {:.5e}",
        a.stiffness.mean, b.stiffness.mean
    );
    let codes: Vec<&str> = measured
        .diagnostics
        .typed()
        .iter()
        .map(|d| d.code())
        .collect();
    // the plane removed from a periodic realisation leaves a seam: warned
    assert!(codes.contains(&"periodic_seam"), "{codes:?}");
    for (x, y) in [
        (a.area_fraction.mean, b.area_fraction.mean),
        (a.mean_gap.mean, b.mean_gap.mean),
    ] {
        println!("measured {x:.5e} generated {y:.5e}");
        assert!((x / y - 1.0).abs() < 0.15, "{x} vs {y}");
    }
}

#[test]
fn bad_input_is_refused_naming_the_parameter() {
    let solver = Solver::default();
    let err = |c: &CaseSpec, p: Option<&[f64]>| {
        study::deterministic_flat(c, None, p, &solver, &|| {})
            .unwrap_err()
            .to_string()
    };
    assert!(err(&case(""), None).contains("pressure"));
    assert!(err(&case(""), Some(&[])).contains("1 to"));
    assert!(err(&case(""), Some(&[-1e6])).contains("pressure"));
    assert!(err(&case(""), Some(&[f64::NAN])).contains("pressure"));
    assert!(err(&case(""), Some(&vec![1e6; 101])).contains("1 to 100"));
    let soft = case("hardness = \"1MPa\"");
    assert!(err(&soft, Some(&[2e6])).contains("hardness"));
    let mut no_window = case("");
    no_window.remove(roughcontact::Param::Window);
    let e = err(&no_window, Some(&[1e6]));
    assert!(e.contains("window") && e.contains("rolloff"), "{e}");
    // the window from the roll-off: 8 of them
    let r = flat(
        &no_window
            .merged_with(&CaseSpec::from_toml("rolloff = \"32um\"\nseeds = 1", "extra").unwrap()),
        &[1e7],
    );
    assert!((r.window - 256e-6).abs() < 1e-15);
    // a sphere's radius, or a load, with pressures
    let sphere = CaseSpec::from_toml(
        "radius = \"25mm\"\nroughness = \"1um\"\nslope = 0.1\nmodulus = \"112.1GPa\"\n\
         hardness = \"3GPa\"\nwindow = \"256um\"",
        "t",
    )
    .unwrap();
    assert!(err(&sphere, Some(&[1e6])).contains("radius"));
    let mut loaded = case("");
    loaded.set(roughcontact::Param::Load, 10.0).unwrap();
    assert!(err(&loaded, Some(&[1e6])).contains("load"));
    let smooth = case("roughness = 0");
    assert!(err(&smooth, Some(&[1e6])).contains("roughness"));
    // the dispatch: a flat case is the flat's; a sphere's the sphere's
    let one = case("pressure = \"10MPa\"\nseeds = 1\ngrid = 64\nwindow = \"64um\"\nslope = 0.2");
    assert!(matches!(
        study::deterministic_run(&one, None, None, &solver, &|| {}).unwrap(),
        DeterministicOutcome::Flat(_)
    ));
}

/// The smooth sphere through the whole command: its one spot is Hertz's disk, whose
/// conductance between half-spaces is 2 k_s a_Hz (Holm); 256 pixels over 5 a_L put 50
/// across the disk: 1 % (measured: 3e-4).
#[test]
fn the_smooth_spheres_spot_is_hertzs_isothermal_disk() {
    let c = CaseSpec::from_toml(
        "load = \"50N\"\nradius = \"25mm\"\nroughness = 0\nmodulus = \"112.1GPa\"\n\
         hardness = \"30GPa\"\nconductivity = \"16.6W/mK\"\ngrid = 256\nseeds = 1",
        "t",
    )
    .unwrap();
    let r = study::deterministic(&c, &Solver::default()).unwrap();
    let exact = 2.0 * 16.6 * r.hertz.contact_radius;
    let got = r.spots_conductance.unwrap().mean;
    assert!((got / exact - 1.0).abs() < 0.01, "{got} vs {exact}");
    // no thermal model of a smooth sphere to compare with
    assert!(r.full_model.joint_conductance.is_none() && r.joint_conductance_ratio.is_none());
    // its stiffness is Hertz's 2 E' a (F ~ delta^(3/2): the central difference's
    // truncation 1e-4), the full model's too, and Barber's analogy on it is the spot's
    // conductance (elastic: the same operator; the masks at (1 -+ 0.05) F differ by their
    // rims): 1 % each
    let hertz = 2.0 * 112.1e9 * r.hertz.contact_radius;
    let k = r.stiffness.unwrap().mean;
    assert!((k / hertz - 1.0).abs() < 0.01, "{k} vs {hertz}");
    let model = r.full_model.stiffness.unwrap();
    assert!((model / hertz - 1.0).abs() < 0.01, "{model} vs {hertz}");
    let analogy = r.analogy_conductance.unwrap().mean;
    assert!((analogy / got - 1.0).abs() < 0.01, "{analogy} vs {got}");
}

/// Table 1 (H = 3 GPa) with a conductivity: the full model's joint conductance is the
/// thermal command's 1/(R_s + R_L) for the realised case between half-spaces, and the
/// spots' conductance is reported as it comes out (docs/deterministic.md: 0.73-0.75 of
/// the model's at 256-512 pixels over 2 mm; bounded here between 0.5 and 1.2 so that a
/// change of either side shows).
#[test]
fn table1s_spots_beside_the_full_thermal_model() {
    let c = CaseSpec::from_toml(
        "load = \"50N\"\nradius = \"25mm\"\nroughness = \"1.41um\"\nslope = 0.107\n\
         modulus = \"112.1GPa\"\nhardness = \"3GPa\"\nconductivity = \"16.6W/mK\"\n\
         grid = 256\nwindow = \"2mm\"\nseeds = 4",
        "t",
    )
    .unwrap();
    let r = study::deterministic(&c, &Solver::default()).unwrap();
    let ratio = r.joint_conductance_ratio.unwrap();
    assert!(ratio > 0.5 && ratio < 1.2, "{ratio}");
    let mut t = c.clone();
    t.set(roughcontact::Param::Slope, r.surface.slope.mean)
        .unwrap();
    for p in [
        roughcontact::Param::Grid,
        roughcontact::Param::Window,
        roughcontact::Param::Seeds,
    ] {
        t.remove(p);
    }
    let j = match roughcontact::report::thermal(&t, &Solver::default()).unwrap() {
        roughcontact::report::ThermalOutcome::One(x) => x.resistance.unwrap().joint_resistance,
        _ => unreachable!("one model"),
    };
    let model = r.full_model.joint_conductance.unwrap();
    assert!((model * j - 1.0).abs() < 1e-9, "{model} vs 1/{j}");
}
