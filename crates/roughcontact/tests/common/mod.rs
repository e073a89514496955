//! Cases shared by the full model's test files.
#![allow(dead_code)]

use roughcontact::nondim;
use roughcontact::solver::Problem;
use roughcontact::{EquivalentContact, Microhardness};

/// Effective modulus of the dimensionless cases, Pa.
pub const E: f64 = 112.1e9;
/// Roughness of the dimensionless cases, m.
pub const SIGMA: f64 = 1e-6;
/// Slope of the dimensionless cases.
pub const SLOPE: f64 = 0.1;

/// A case given by its dimensionless groups, constant hardness H = E'/eh or a Vickers law
/// whose hardness at lambda = 0 is E'/eh (c2 = -0.15).
pub fn case(alpha: f64, tau: f64, eh: f64, vickers: bool) -> Problem {
    let (load, rho) = nondim::dimensional_case(alpha, tau, SIGMA, E);
    let contact = EquivalentContact::new(E, rho, SIGMA, Some(SLOPE)).unwrap();
    let hardness = if vickers {
        let c2 = -0.15;
        let c1 = E / eh / (4.0 * SIGMA / SLOPE / 1e-6f64).powf(c2);
        Microhardness::vickers(c1, c2).unwrap()
    } else {
        Microhardness::constant(E / eh).unwrap()
    };
    Problem::plastic(contact, load, hardness).unwrap()
}

/// Table 1 of the paper, local (Vickers) hardness.
pub fn table1() -> Problem {
    let contact = roughcontact::reference::table1::contact();
    Problem::plastic(contact, 50.0, roughcontact::reference::table1::hardness()).unwrap()
}

/// Asserts that the TOML case `toml` is refused (when read, or by the thermal model) with a
/// message containing `needle`.
pub fn refused_by_thermal(toml: &str, needle: &str) {
    let e = match roughcontact::CaseSpec::from_toml(toml, "test") {
        Err(e) => e.to_string(),
        Ok(c) => roughcontact::report::thermal(&c, &roughcontact::Solver::default())
            .unwrap_err()
            .to_string(),
    };
    assert!(e.contains(needle), "{toml}: {e}");
}

/// The 5 % and 95 % quantiles of the joint resistance (K/W) of `case` with `key` spread by
/// `spread` (an uncertainty run, default sampling), asserting that every sample answers.
pub fn joint_resistance_band(
    case: &roughcontact::CaseSpec,
    key: roughcontact::params::Key,
    spread: &str,
) -> (f64, f64) {
    let vary = [(key, spread.to_string())];
    let r = roughcontact::study::uncertainty(
        case,
        &vary,
        &[],
        &[5.0, 50.0, 95.0],
        &roughcontact::Solver::default(),
    )
    .unwrap();
    let v = serde_json::to_value(&r).unwrap();
    assert_eq!(v["failed"]["count"], 0, "{}", v["failed"]);
    let rj = &v["outputs"]["joint_resistance"];
    (rj["p05"].as_f64().unwrap(), rj["p95"].as_f64().unwrap())
}

/// Nitrogen at 1 atm and 300 K, accommodation 0.8, as a TOML case's lines.
pub const NITROGEN: &str =
    "gas = \"nitrogen\"\ngas_pressure = \"1atm\"\ntemperature = 300\naccommodation = 0.8\n";

/// The microgap and macrogap resistances (K/W) of a case answered by one model.
pub fn gap_resistances(c: &roughcontact::CaseSpec) -> (f64, f64) {
    let r = thermal_one(c).resistance.unwrap();
    (
        r.microgap_resistance.unwrap(),
        r.macrogap_resistance.unwrap(),
    )
}

/// Table 1 with what the thermal model needs besides (SS 304's k_s 16.6 W/(m K), b_L
/// 12.5 mm), as a TOML case's lines.
pub const TABLE1_THERMAL: &str =
    "load = \"50N\"\nradius = \"25mm\"\nroughness = \"1.41um\"\nslope = 0.107\n\
                      modulus = \"112.1GPa\"\nvickers_c1 = \"6.27GPa\"\nvickers_c2 = -0.15\n\
                      conductivity = 16.6\nbody_radius = \"12.5mm\"\n";

/// [`TABLE1_THERMAL`] with `extra` lines.
pub fn thermal_case(extra: &str) -> roughcontact::CaseSpec {
    roughcontact::CaseSpec::from_toml(&format!("{TABLE1_THERMAL}{extra}"), "test").unwrap()
}

/// The thermal report of a case answered by one model.
pub fn thermal_one(c: &roughcontact::CaseSpec) -> roughcontact::report::ThermalReport {
    match roughcontact::report::thermal(c, &roughcontact::Solver::default()).unwrap() {
        roughcontact::report::ThermalOutcome::One(r) => *r,
        roughcontact::report::ThermalOutcome::Both(_) => panic!("one model"),
    }
}
