//! The thermal model against the thesis' own tabulated model and the 205 measurements
//! (data/nonconforming-vacuum-bahrami2004.csv), and its limits; Persson's theory's
//! command and law (`models/persson.rs`, in this binary: one test binary fewer to link).

#[path = "models/persson.rs"]
mod persson;

use roughcontact::correlations::RadiusCorrelation;
use roughcontact::solver::{Problem, Solver};
use roughcontact::thermal::{self, ConductanceLaw};
use roughcontact::{EquivalentContact, Microhardness};

use roughcontact::case::data::ThermalDataRow as Row;
use roughcontact::study::validation;

/// A column's value, from the text the library's reader kept.
trait Text {
    fn f(&self, k: &str) -> f64;
    fn half_unit(&self, k: &str) -> f64;
}

impl Text for Row {
    fn f(&self, k: &str) -> f64 {
        self.text[k]
            .parse()
            .unwrap_or_else(|_| panic!("{} {k}", self.case_id))
    }
    /// Half a unit in the last printed digit of a column (its rounding).
    fn half_unit(&self, k: &str) -> f64 {
        let t = &self.text[k];
        match t.split_once('.') {
            Some((_, frac)) => 0.5 * 10f64.powi(-(frac.len() as i32)),
            None => 0.5,
        }
    }
}

const DATA: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../data/nonconforming-vacuum-bahrami2004.csv"
);

fn rows() -> Vec<Row> {
    roughcontact::case::data::read_thermal_data(&std::fs::read_to_string(DATA).expect("data file"))
        .expect("the data file reads")
}

/// The compact model's (alpha, tau, B, R_s, R_L, R_j) for the row's inputs, optionally with
/// one input changed (for the rounding propagation).
fn compact(row: &Row, change: Option<(&str, f64)>) -> [f64; 6] {
    let v = |k: &str| match change {
        Some((key, delta)) if key == k => row.f(k) + delta,
        _ => row.f(k),
    };
    let contact = EquivalentContact::new(
        v("E_eff_GPa") * 1e9,
        v("rho_m"),
        v("sigma_eff_um") * 1e-6,
        Some(v("slope_eff")),
    )
    .unwrap();
    // c2 = 0 moved up by half a unit would leave the correlation's range (c2 <= 0).
    let hardness = Microhardness::vickers(v("c1_GPa") * 1e9, v("c2").min(0.0)).unwrap();
    let b = v("b_L_mm") * 1e-3;
    let load = v("force_N");
    let r = thermal::compact(
        &contact,
        load,
        &hardness,
        v("k_s_W_mK"),
        Some(b),
        RadiusCorrelation::Eq26,
    )
    .unwrap();
    let hz = roughcontact::HertzContact::new(contact.modulus(), contact.radius(), load).unwrap();
    let alpha = contact.roughness() * contact.radius() / hz.contact_radius.powi(2);
    let tau = contact.radius() / hz.contact_radius;
    [
        alpha,
        tau,
        r.macrocontact_radius / b,
        r.micro_resistance,
        r.macro_resistance,
        r.joint_resistance,
    ]
}

const INPUTS: [&str; 9] = [
    "E_eff_GPa",
    "sigma_eff_um",
    "slope_eff",
    "rho_m",
    "c1_GPa",
    "c2",
    "k_s_W_mK",
    "b_L_mm",
    "force_N",
];
const THESIS: [&str; 6] = [
    "thesis_alpha",
    "thesis_tau",
    "thesis_B",
    "thesis_R_s_K_W",
    "thesis_R_L_K_W",
    "thesis_R_j_K_W",
];

#[test]
fn thesis_columns_are_reproduced_within_the_rounding_of_the_table() {
    // Tolerance per row and column: half a unit in the last printed digit of the thesis
    // value, plus the effect of rounding every input column to its printed digits (the
    // model evaluated with each input moved by half a unit, deviations added: a
    // linearised worst case). Measured: the largest deviation is 0.996 of it.
    let mut worst = (0.0f64, String::new());
    let mut sq = [0.0f64; 6];
    let mut n = [0usize; 6];
    for row in rows() {
        let base = compact(&row, None);
        let mut tol = [0.0f64; 6];
        for input in INPUTS {
            let h = row.half_unit(input);
            let up = compact(&row, Some((input, h)));
            let down = compact(&row, Some((input, -h)));
            for k in 0..6 {
                tol[k] += (up[k] - base[k]).abs().max((down[k] - base[k]).abs());
            }
        }
        for k in 0..6 {
            let thesis = row.f(THESIS[k]);
            let allowed = tol[k] + row.half_unit(THESIS[k]);
            let used = (base[k] - thesis).abs() / allowed;
            if used > worst.0 {
                worst = (
                    used,
                    format!(
                        "{} {}: {} vs thesis {}",
                        row.case_id, THESIS[k], base[k], thesis
                    ),
                );
            }
            assert!(
                used <= 1.0,
                "{} {}: ours {} thesis {} tolerance {}",
                row.case_id,
                THESIS[k],
                base[k],
                thesis,
                allowed
            );
            if thesis != 0.0 {
                sq[k] += (base[k] / thesis - 1.0).powi(2);
                n[k] += 1;
            }
        }
    }
    let rms: Vec<String> = (0..6)
        .map(|k| {
            format!(
                "{} {:.2} %",
                THESIS[k],
                100.0 * (sq[k] / n[k] as f64).sqrt()
            )
        })
        .collect();
    println!(
        "RMS relative difference from the thesis columns: {}",
        rms.join(", ")
    );
    println!(
        "largest share of the tolerance used: {:.3} ({})",
        worst.0, worst.1
    );
    // The note reports about 1.5 % RMS for R_j.
    assert!((sq[5] / n[5] as f64).sqrt() < 0.02);
}

fn rms_and_mean(errors: &[f64]) -> (f64, f64) {
    let n = errors.len() as f64;
    (
        (errors.iter().map(|e| e * e).sum::<f64>() / n).sqrt(),
        errors.iter().sum::<f64>() / n,
    )
}

#[test]
fn accuracy_against_the_measurements() {
    // A measurement of accuracy, not a fit: the thresholds only guard against regressions
    // (measured: compact 16.4 % RMS, as the note's "about 16 %"). The statistics of the
    // library's validation are recomputed here from its points.
    let v = validation::validate_thermal(
        &rows(),
        "data",
        &Solver::default(),
        roughcontact::micro::AsperityModel::Plastic,
        &|| {},
    )
    .unwrap();
    let compact_err: Vec<f64> = v
        .points
        .iter()
        .map(|p| p.compact / p.measured - 1.0)
        .collect();
    let full_err: Vec<f64> = v
        .points
        .iter()
        .filter_map(|p| p.full.map(|f| f / p.measured - 1.0))
        .collect();
    let failures = v.points.len() - full_err.len();
    let (rc, mc) = rms_and_mean(&compact_err);
    let (rf, mf) = rms_and_mean(&full_err);
    println!(
        "compact: RMS {:.1} %, mean {:+.1} % (205 points)",
        100.0 * rc,
        100.0 * mc
    );
    println!(
        "full:    RMS {:.1} %, mean {:+.1} % ({} points, {failures} not solved)",
        100.0 * rf,
        100.0 * mf,
        full_err.len()
    );
    assert_eq!(v.points.len(), 205);
    assert!((v.overall.compact.rms_relative_error - rc).abs() < 1e-15);
    assert!((v.overall.full.mean_relative_error - mf).abs() < 1e-15);
    // The compact model is the same in the library's validation and this file's own
    // evaluation of each row.
    for (p, row) in v.points.iter().zip(rows()) {
        assert!(
            (p.compact / compact(&row, None)[5] - 1.0).abs() < 1e-12,
            "{}",
            p.case_id
        );
    }
    assert!(rc < 0.18);
    assert!(failures == 0);
    assert!(rf < 0.35);
}

#[test]
fn macro_resistance_vanishes_at_and_above_the_critical_load() {
    let contact = EquivalentContact::new(112e9, 10.0, 2e-6, Some(0.1)).unwrap();
    let b = 0.012;
    let hardness = Microhardness::constant(3e9).unwrap();
    let fc =
        roughcontact::correlations::critical_load(&contact, b, RadiusCorrelation::Eq26).unwrap();
    for f in [fc, 1.5 * fc, 10.0 * fc] {
        let r = thermal::compact(
            &contact,
            f,
            &hardness,
            20.0,
            Some(b),
            RadiusCorrelation::Eq26,
        )
        .unwrap();
        assert!(r.macro_resistance.abs() < f64::MIN_POSITIVE, "F = {f}");
        assert!((r.joint_resistance - r.micro_resistance).abs() < 1e-300);
    }
    let below = thermal::compact(
        &contact,
        0.5 * fc,
        &hardness,
        20.0,
        Some(b),
        RadiusCorrelation::Eq26,
    )
    .unwrap();
    assert!(below.macro_resistance > 0.0);
}

#[test]
fn joint_resistance_has_a_minimum_in_roughness() {
    // Rougher surfaces raise R_s but spread the macrocontact and lower R_L (the note).
    // Slope from Lambert's correlation (Eq. 20), so m grows with sigma.
    let base = EquivalentContact::new(112e9, 0.0143, 1e-6, None).unwrap();
    let hardness = Microhardness::vickers(3.93e9, 0.0).unwrap();
    let (b, k, load) = (7.15e-3, 40.7, 26.1);
    let solver = Solver::default();
    let compact_r = |s: f64| -> Result<f64, roughcontact::ParamError> {
        let c = base.with_roughness(s)?;
        Ok(
            thermal::compact(&c, load, &hardness, k, Some(b), RadiusCorrelation::Eq26)?
                .joint_resistance,
        )
    };
    let (s_c, r_c) = thermal::minimise_in_roughness(0.01e-6, 100e-6, compact_r)
        .unwrap()
        .expect("interior minimum");
    println!(
        "compact: minimum R_j = {r_c:.3} K/W at sigma = {:.3} um",
        s_c * 1e6
    );
    let full_r = |s: f64| -> Result<f64, roughcontact::ParamError> {
        let c = base.with_roughness(s)?;
        let p = Problem::plastic(c.clone(), load, hardness)?;
        let sol = solver.solve(&p).map_err(|e| {
            roughcontact::ParamError::conflict(roughcontact::message::Message::text(e.to_string()))
        })?;
        Ok(thermal::full(&sol, &c, k, Some(b), ConductanceLaw::Correlation)?.joint_resistance)
    };
    let (s_f, r_f) = thermal::minimise_in_roughness(0.01e-6, 100e-6, full_r)
        .unwrap()
        .expect("interior minimum");
    println!(
        "full:    minimum R_j = {r_f:.3} K/W at sigma = {:.3} um",
        s_f * 1e6
    );
    // A minimum: both neighbours (x 1.5) are higher.
    for (s, r, f) in [
        (
            s_c,
            r_c,
            &compact_r as &dyn Fn(f64) -> Result<f64, roughcontact::ParamError>,
        ),
        (s_f, r_f, &full_r),
    ] {
        assert!(f(s * 1.5).unwrap() > r && f(s / 1.5).unwrap() > r);
    }
}
