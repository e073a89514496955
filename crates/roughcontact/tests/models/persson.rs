//! (A module of the `thermal` test binary.) The `persson` command's library call (`report::persson`): the case's self-affine
//! spectrum has the case's sigma and m, the uncorrected theory's area is its closed form,
//! the conductance is Barber's `k_s K / E*` (and in a vacuum the joint's exactly), the gas
//! gap's is the gap model's at the mean separation with the `gas` command's k_g and M,
//! measured maps give their periodograms (two: the sum), and bad input is refused naming it.

use roughcontact::report;
use roughcontact::CaseSpec;
use roughcontact_model::bem::surface::{generate, spectrum_for, SpectrumSpec};
use roughcontact_model::fft2::Fft2;
use roughcontact_model::surfaces::heightmap::HeightMap;
use roughcontact_model::surfaces::spectrum::Spectrum;

/// Table 1's sum surface (sigma, m, E', k_s) with a self-affine spectrum: roll-off 1 mm.
fn case(extra: &str) -> CaseSpec {
    CaseSpec::from_toml(
        &format!(
            "roughness = \"1.41um\"\nslope = 0.107\nmodulus = \"112.1GPa\"\n\
             conductivity = \"16.6W/mK\"\nrolloff = \"1mm\"\nhurst = 0.8\n{extra}"
        ),
        "test",
    )
    .unwrap()
}

fn pressures() -> Vec<f64> {
    (0..=8).map(|i| 1e4 * 10f64.powf(i as f64 / 2.0)).collect()
}

fn error(case: &CaseSpec) -> String {
    report::persson(case, Some(&pressures()), &[], None)
        .unwrap_err()
        .to_string()
}

#[test]
fn the_self_affine_spectrum_has_the_cases_sigma_and_m_and_the_area_its_closed_form() {
    let c = case("correction = \"persson\"");
    let r = report::persson(&c, Some(&pressures()), &[], None).unwrap();
    let s = &r.spectrum.statistics;
    // the short cutoff is found to 1e-12 in q_s: the slope to ~1e-11
    assert!((s.height_rms / 1.41e-6 - 1.0).abs() < 1e-12, "{s:?}");
    assert!((s.slope / 0.107 - 1.0).abs() < 1e-9, "{s:?}");
    assert!(r.spectrum.model.is_some() && s.hurst_fit.is_none());
    // Persson (2001): A/A0 = erf(sqrt 2 p / (E* h'_rms)) = erf(p / (E* m)), whatever the
    // march (S = 1 integrates exactly)
    for row in &r.rows {
        let exact = libm_erf(row.pressure / (112.1e9 * 0.107));
        assert!(
            (row.area_fraction / exact - 1.0).abs() < 1e-9,
            "{row:?} {exact}"
        );
        // Barber's analogy: h_c = k_s K / E*, and in a vacuum the joint is the spots
        let h_c = row.contact_conductance.unwrap();
        assert!((h_c / (16.6 * row.stiffness / 112.1e9) - 1.0).abs() < 1e-15);
        assert_eq!(row.joint_conductance.unwrap().to_bits(), h_c.to_bits());
        assert!(row.gap_conductance.is_none());
    }
    // the separation falls and the stiffness rises with the pressure
    assert!(r.rows.windows(2).all(|w| w[1].separation < w[0].separation));
    assert!(r.rows.windows(2).all(|w| w[1].stiffness > w[0].stiffness));
    // the default correction is Yang and Persson's with gamma 0.45: more area
    let d = report::persson(&case(""), Some(&pressures()), &[], None).unwrap();
    assert_eq!(d.gamma.to_bits(), 0.45f64.to_bits());
    // in the linear regime by 1/sqrt(gamma) = 1.49, less where the spectrum's start
    // keeps P near 1 and S above gamma (docs/persson.md: within 5 %)
    let ratio = d.rows[0].area_fraction / r.rows[0].area_fraction;
    assert!((ratio * 0.45f64.sqrt() - 1.0).abs() < 0.05, "{ratio}");
    // without a conductivity: no conductances
    let mut no_k = case("");
    no_k.remove(roughcontact::Param::Conductivity);
    let r = report::persson(&no_k, Some(&pressures()), &[], None).unwrap();
    assert!(r.rows.iter().all(|r| r.contact_conductance.is_none()));
}

/// erf as 1 - erfc (libm's, relative error about 1e-16).
fn libm_erf(x: f64) -> f64 {
    1.0 - roughcontact_model::mechanics::micro::plastic::erfc(x)
}

#[test]
fn a_short_cutoff_sets_the_spectrum_instead_of_the_slope() {
    let mut c = case("short_cutoff = \"20um\"");
    c.remove(roughcontact::Param::Slope);
    let r = report::persson(&c, Some(&pressures()), &[], None).unwrap();
    let m = r.spectrum.model.unwrap();
    let two_pi = 2.0 * std::f64::consts::PI;
    assert!((two_pi / m.short_cutoff / 20e-6 - 1.0).abs() < 1e-12);
    assert!((r.spectrum.statistics.height_rms / 1.41e-6 - 1.0).abs() < 1e-12);
    // both: refused, naming both
    let e = error(&case("short_cutoff = \"20um\""));
    assert!(e.contains("short_cutoff") && e.contains("slope"), "{e}");
}

#[test]
fn a_gas_in_the_gaps_is_the_gap_models_conductance_at_the_mean_separation() {
    let gas = "gas = \"air\"\ngas_pressure = \"1atm\"\ntemperature = \"300K\"\n\
               accommodation = 0.8\ngap_conductance = \"lumped\"";
    let r = report::persson(&case(gas), Some(&pressures()), &[], None).unwrap();
    // k_g and M from the gas command, independently of the report
    let g = report::gas(&CaseSpec::from_toml(gas, "gas").unwrap()).unwrap();
    let k_g = g.properties.conductivity;
    let m = 2.0 * (2.0 - 0.8) / 0.8 * g.beta * g.mean_free_path.unwrap();
    for row in &r.rows {
        let h_g = row.gap_conductance.unwrap();
        assert!(
            (h_g / (k_g / (row.separation + m)) - 1.0).abs() < 1e-12,
            "{row:?}"
        );
        let h_j = row.contact_conductance.unwrap() + h_g;
        assert!((row.joint_conductance.unwrap() / h_j - 1.0).abs() < 1e-15);
    }
    // the integral form over the spectrum's sigma is below the lumped one at the same
    // mean separation where the gap is a few sigma (1/(u+M) is convex)
    let integral = gas.replace("lumped", "integral");
    let ri = report::persson(&case(&integral), Some(&pressures()), &[], None).unwrap();
    for (a, b) in ri.rows.iter().zip(&r.rows) {
        assert!(a.gap_conductance.unwrap() >= b.gap_conductance.unwrap() * 0.999);
    }
    // a gas without a conductivity is refused, naming it
    let mut no_k = case(gas);
    no_k.remove(roughcontact::Param::Conductivity);
    let e = error(&no_k);
    assert!(e.contains("conductivity"), "{e}");
}

fn realised(seed: u64, sigma: f64) -> HeightMap {
    let (n, d) = (128, 1e-6);
    let spec = SpectrumSpec {
        roughness: sigma,
        slope: 0.05,
        hurst: 0.8,
        rolloff: None,
    };
    let q = spectrum_for(&spec, n, d).unwrap();
    let s = generate(&spec, q, n, d, &Fft2::new(n), seed);
    HeightMap::new(n, n, s.heights, d).unwrap()
}

#[test]
fn measured_maps_give_their_periodograms_and_two_the_sum_surfaces() {
    let c = CaseSpec::from_toml("modulus = \"100GPa\"\ncorrection = \"wang_muser\"", "t").unwrap();
    let (a, b) = (realised(1, 0.5e-6), realised(2, 0.3e-6));
    let one = report::persson(&c, Some(&pressures()), &[&a], None).unwrap();
    let own = Spectrum::from_map(&a, roughcontact_model::surfaces::spectrum::Window::Hann).unwrap();
    assert_eq!(one.spectrum.statistics.samples, own.q.len());
    assert!((one.spectrum.statistics.height_rms / own.height_rms() - 1.0).abs() < 1e-15);
    // a map's Hurst exponent is fitted and reported (the generator's 0.8, within the
    // periodogram's bias near the cutoffs on one 128^2 realisation)
    let fit = one.spectrum.statistics.hurst_fit.unwrap();
    assert!((fit.hurst - 0.8).abs() < 0.15, "{fit:?}");
    let two = report::persson(&c, Some(&pressures()), &[&a, &b], None).unwrap();
    let own_b =
        Spectrum::from_map(&b, roughcontact_model::surfaces::spectrum::Window::Hann).unwrap();
    let m0 = own.moment(0) + own_b.moment(0);
    // C_1 + C_2 at the rings; between them the sum's own power law, not the sum of the
    // two (0.6 % here, where neighbouring rings are far apart at the longest waves)
    assert!((two.spectrum.statistics.profile_moments[0] / m0 - 1.0).abs() < 1e-2);
    // the sum surface is rougher: less area at every pressure
    assert!(two
        .rows
        .iter()
        .zip(&one.rows)
        .all(|(t, o)| t.area_fraction < o.area_fraction));
    // samples given as they are
    let given = report::persson(&c, Some(&pressures()), &[], Some(own.clone())).unwrap();
    assert_eq!(given.rows, one.rows);
    // a self-affine key beside a measured spectrum is refused, naming it
    let mut both = c.clone();
    both.set(roughcontact::Param::Hurst, 0.5).unwrap();
    let e = report::persson(&both, Some(&pressures()), &[&a], None)
        .unwrap_err()
        .to_string();
    assert!(e.contains("hurst"), "{e}");
}

#[test]
fn bad_input_is_refused_naming_it() {
    for (toml, name) in [
        ("hurst = 1.0", "hurst"),
        ("long_cutoff = \"0.5mm\"", "long_cutoff"),
        ("correction = \"persson\"\ngamma = 0.5", "gamma"),
        ("slope = 1e-5", "rolloff"),
    ] {
        let mut c = case("");
        let extra = CaseSpec::from_toml(toml, "extra").unwrap();
        c = c.merged_with(&extra);
        let e = error(&c);
        assert!(e.contains(name), "{toml}: {e}");
    }
    let mut c = case("");
    c.remove(roughcontact::Param::Rolloff);
    assert!(error(&c).contains("rolloff"));
    let e = report::persson(&case(""), Some(&[1e5, -1.0]), &[], None)
        .unwrap_err()
        .to_string();
    assert!(e.contains("pressure"), "{e}");
    let e = report::persson(&case(""), None, &[], None)
        .unwrap_err()
        .to_string();
    assert!(e.contains("pressure"), "{e}");
    let e = report::persson(&case(""), Some(&[f64::NAN]), &[], None)
        .unwrap_err()
        .to_string();
    assert!(e.contains("pressure"), "{e}");
    // a gamma out of (0, 1]
    let e = error(&case("gamma = 1.5"));
    assert!(e.contains("gamma"), "{e}");
}

/// A rough sphere (Table 1's radius, load, sigma, m and E') under Persson's law, the
/// spectrum's heights scaled by `s` (sigma and m together: the same shape).
fn sphere(s: f64, load: f64) -> CaseSpec {
    CaseSpec::from_toml(
        &format!(
            "load = {load}\nradius = \"25mm\"\nroughness = {}\nslope = {}\n\
             modulus = \"112.1GPa\"\nasperity_model = \"persson\"\nrolloff = \"1mm\"\n\
             conductivity = \"16.6W/mK\"",
            1.41e-6 * s,
            0.107 * s
        ),
        "sphere",
    )
    .unwrap()
}

#[test]
fn the_persson_law_solves_the_rough_sphere_and_tends_to_hertz() {
    let solver = roughcontact::Solver::default();
    let s = solver.solve(&sphere(1.0, 50.0).problem().unwrap()).unwrap();
    // force balance (the solver's residual) and the rough sphere's spread
    assert!(common_rel(s.load, 50.0) < 1e-8, "{}", s.load);
    assert!(
        s.max_pressure_ratio < 1.0 && s.macrocontact_radius_ratio > 1.0,
        "{s:?}"
    );
    // a law of the area alone: no spots to count, the real area reported
    assert!(s.microcontact_count.is_none() && s.real_contact_area > 0.0);
    // the heights scaled towards zero (the spectrum's shape kept): Hertz
    let smooth = solver
        .solve(&sphere(1e-3, 50.0).problem().unwrap())
        .unwrap();
    assert!((smooth.max_pressure_ratio - 1.0).abs() < 1e-2, "{smooth:?}");
    assert!(
        (smooth.macrocontact_radius_ratio - 1.0).abs() < 1e-2,
        "{smooth:?}"
    );
    // roughness 0: Hertz exactly
    let mut zero = sphere(1.0, 50.0);
    zero.set(roughcontact::Param::Roughness, 0.0).unwrap();
    let z = solver.solve(&zero.problem().unwrap()).unwrap();
    assert!((z.max_pressure_ratio - 1.0).abs() < 1e-12);
    // the thermal model takes the spots' conductance k_s K / E*: the joint's resistance
    // falls with the load
    let r: Vec<f64> = [10.0, 50.0, 250.0]
        .iter()
        .map(
            |f| match report::thermal(&sphere(1.0, *f), &solver).unwrap() {
                report::ThermalOutcome::One(r) => r.resistance.unwrap().joint_resistance,
                report::ThermalOutcome::Both(b) => b.full.resistance.unwrap().joint_resistance,
            },
        )
        .collect();
    assert!(r[0] > r[1] && r[1] > r[2] && r[2] > 0.0, "{r:?}");
    // a hardness is refused (the law is elastic), naming it
    let mut hard = sphere(1.0, 50.0);
    hard.set(roughcontact::Param::Hardness, 3e9).unwrap();
    let e = hard.problem().unwrap_err().to_string();
    assert!(e.contains("hardness") || e.contains("microhardness"), "{e}");
    // a flat joint under the law is the persson command's
    let mut flat = sphere(1.0, 50.0);
    flat.remove(roughcontact::Param::Load);
    flat.set(roughcontact::Param::Radius, f64::INFINITY)
        .unwrap();
    flat.set(roughcontact::Param::Pressure, 1e6).unwrap();
    let e = report::thermal(&flat, &solver).unwrap_err().to_string();
    assert!(e.contains("persson command"), "{e}");
}

fn common_rel(a: f64, b: f64) -> f64 {
    (a / b - 1.0).abs()
}

#[test]
fn a_pressure_past_full_contact_is_refused_naming_it() {
    // Table 1's spectrum on E' 112.1 GPa: full contact near E* h'_rms = 17 GPa
    let e = report::persson(&case(""), Some(&[1e6, 1e12]), &[], None)
        .unwrap_err()
        .to_string();
    assert!(e.contains("pressure") && e.contains("full contact"), "{e}");
}
