//! `roughcontact solve` through the real binary.

use crate::common;
use common::{bin, refused_with as refused, table1};

use serde_json::Value;

fn solve_json(extra: &[&str]) -> Value {
    let out = bin()
        .args(["solve", &table1(), "--format", "json"])
        .args(extra)
        .assert()
        .success();
    serde_json::from_slice(&out.get_output().stdout).expect("valid JSON")
}

#[test]
fn json_has_the_documented_keys() {
    let v = solve_json(&[]);
    for key in [
        "max_pressure",
        "macrocontact_radius",
        "approach",
        "alpha",
        "tau",
        "hertz",
        "profile",
        "load",
        "real_contact_area",
        "microcontact_count",
        "iterations",
        "residual",
    ] {
        assert!(!v[key].is_null(), "missing {key}");
    }
    for key in ["contact_radius", "max_pressure", "approach"] {
        assert!(v["hertz"][key].is_f64(), "hertz.{key}");
    }
    let profile = v["profile"].as_object().unwrap();
    let n = profile["r"].as_array().unwrap().len();
    // rings to the default accuracy (64 for Table 1, whose edge band is so wide that
    // the grid is uniform), plus the centre
    assert!(n > 50, "{n}");
    assert_eq!(v["convergence"]["grid"], "uniform");
    assert!(v["convergence"]["error_estimate"].as_f64().unwrap() <= 1e-4);
    for key in [
        "r",
        "ring_width",
        "pressure",
        "separation",
        "bulk_deformation",
        "microcontact_radius",
        "microcontact_density",
        "microhardness",
        "real_area_ratio",
    ] {
        assert_eq!(profile[key].as_array().unwrap().len(), n, "{key}");
    }
    // Physically: rough contact spreads the load (Fig. 5).
    let p0 = v["max_pressure"].as_f64().unwrap();
    assert!(p0 < v["hertz"]["max_pressure"].as_f64().unwrap());
    assert!((v["load"].as_f64().unwrap() / 50.0 - 1.0).abs() < 1e-8);
}

#[test]
fn flags_equal_the_case_file() {
    let a = solve_json(&[]);
    let out = bin()
        .args([
            "solve",
            "--load",
            "50N",
            "--radius",
            "25mm",
            "--roughness",
            "1.41um",
            "--slope",
            "0.107",
            "--modulus",
            "112.1GPa",
            "--vickers-c1",
            "6.27GPa",
            "--vickers-c2",
            "-0.15",
            "--format",
            "json",
        ])
        .assert()
        .success();
    let b: Value = serde_json::from_slice(&out.get_output().stdout).unwrap();
    assert_eq!(a["max_pressure"], b["max_pressure"]);
    assert_eq!(a["macrocontact_radius"], b["macrocontact_radius"]);
}

#[test]
fn profile_csv_has_named_columns_with_units() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("p.csv");
    bin()
        .args(["solve", &table1(), "--profile", path.to_str().unwrap()])
        .assert()
        .success();
    let text = std::fs::read_to_string(&path).unwrap();
    let mut lines = text.lines();
    let header = lines.next().unwrap();
    assert_eq!(
        header,
        "r [m],ring_width [m],pressure [Pa],separation [m],bulk_deformation [m],\
         microcontact_radius [m],microcontact_density [1/m^2],microhardness [Pa],\
         real_area_ratio [-]"
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    assert!(rows.len() > 50);
    assert!(rows.iter().all(|r| r.len() == 9));
    assert!(rows[0][0].abs() < f64::MIN_POSITIVE, "first point is r = 0");
}

#[test]
fn table_summary_is_readable() {
    let out = bin().args(["solve", &table1()]).assert().success();
    let text = String::from_utf8_lossy(&out.get_output().stdout).to_string();
    assert!(text.contains("max pressure P0"), "{text}");
    assert!(text.contains("P0/P0_Hz = 0.542"), "{text}");
    assert!(text.contains("a_L/a_Hz = 1.99"), "{text}");
}

#[test]
fn smooth_surface_is_hertz_and_needs_no_hardness() {
    let out = bin()
        .args([
            "solve",
            "--load",
            "50N",
            "--radius",
            "25mm",
            "--roughness",
            "0",
            "--modulus",
            "112.1GPa",
            "--format",
            "json",
        ])
        .assert()
        .success();
    let v: Value = serde_json::from_slice(&out.get_output().stdout).unwrap();
    assert_eq!(v["max_pressure"], v["hertz"]["max_pressure"]);
    assert!(v["microcontact_count"].is_null());
}

#[test]
fn refusals_and_failures() {
    let base = [
        "solve",
        "--load",
        "50N",
        "--radius",
        "25mm",
        "--modulus",
        "112.1GPa",
    ];
    let with = |extra: &[&'static str]| {
        let mut v = base.to_vec();
        v.extend_from_slice(extra);
        v
    };
    refused(&with(&["--roughness", "1um"]), 2, "hardness is missing");
    refused(&with(&["--hardness", "3GPa"]), 2, "roughness is missing");
    refused(
        &with(&[
            "--roughness",
            "1um",
            "--hardness",
            "3GPa",
            "--vickers-c1",
            "6GPa",
            "--vickers-c2",
            "-0.1",
        ]),
        2,
        "hardness given twice",
    );
    refused(
        &with(&[
            "--roughness",
            "1um",
            "--hardness",
            "3GPa",
            "--grid-points",
            "2",
        ]),
        2,
        "grid_points = 2",
    );
    refused(
        &with(&[
            "--roughness",
            "1um",
            "--hardness",
            "3GPa",
            "--tolerance",
            "-1",
        ]),
        2,
        "tolerance = -1",
    );
    // A solver that does not converge says so, with iterations and residual: exit code 3.
    refused(
        &with(&[
            "--roughness",
            "0.01um",
            "--hardness",
            "3GPa",
            "--max-iterations",
            "1",
        ]),
        3,
        "did not converge after",
    );
    // The Vickers law cannot carry a fully plastic contact: exit code 3, with the reason.
    refused(
        &[
            "solve",
            "--load",
            "1e6N",
            "--radius",
            "1mm",
            "--modulus",
            "112.1GPa",
            "--roughness",
            "1um",
            "--slope",
            "0.1",
            "--vickers-c1",
            "1GPa",
            "--vickers-c2",
            "-0.3",
        ],
        3,
        "local microhardness law cannot carry this load",
    );
}

#[test]
fn approximate_model_keys_and_values() {
    let v = solve_json(&["--model", "approx"]);
    for key in [
        "max_pressure",
        "macrocontact_radius",
        "alpha",
        "tau",
        "hertz",
        "profile",
        "gamma",
        "regime",
        "warnings",
    ] {
        assert!(v.get(key).is_some(), "missing {key}");
    }
    assert!(v["approach"].is_null());
    assert!(v["critical_load"].is_null()); // no body radius
    assert_eq!(v["regime"], "half_space");
    // Eq. 24 at Table 1: 0.55038; Eq. 26: 1.76676; gamma by Eq. 19.
    let p = v["max_pressure_ratio"].as_f64().unwrap();
    let a = v["macrocontact_radius_ratio"].as_f64().unwrap();
    assert!((p - 0.55038).abs() < 1e-5 && (a - 1.76676).abs() < 1e-5);
    assert!((v["gamma"].as_f64().unwrap() - (1.5 * p * a * a - 1.0)).abs() < 1e-12);
    let eq25 = solve_json(&["--model", "approx", "--radius-correlation", "eq25"]);
    assert!(eq25["macrocontact_radius"] != v["macrocontact_radius"]);
}

#[test]
fn both_models_side_by_side() {
    let v = solve_json(&["--model", "both"]);
    let full = v["full"]["max_pressure"].as_f64().unwrap();
    let approx = v["approx"]["max_pressure"].as_f64().unwrap();
    let d = v["relative_difference"]["max_pressure"].as_f64().unwrap();
    assert!((d - (approx / full - 1.0)).abs() < 1e-12);
    let out = bin()
        .args(["solve", &table1(), "--model", "both"])
        .assert()
        .success();
    let text = String::from_utf8_lossy(&out.get_output().stdout).to_string();
    assert!(
        text.contains("difference") && text.contains("+1.5 %"),
        "{text}"
    );
}

#[test]
fn finite_bodies_and_flatness() {
    // Fig. 16 case above the critical load.
    let out = bin()
        .args([
            "solve",
            "--model",
            "approx",
            "--radius",
            "10m",
            "--modulus",
            "112GPa",
            "--roughness",
            "2um",
            "--load",
            "50kN",
            "--body-radius",
            "12mm",
            "--format",
            "json",
        ])
        .assert()
        .success();
    let v: Value = serde_json::from_slice(&out.get_output().stdout).unwrap();
    assert_eq!(v["regime"], "elastic_compression");
    assert!((v["macrocontact_radius"].as_f64().unwrap() - 0.012).abs() < 1e-15);
    let f29 = v["critical_load_eq29"].as_f64().unwrap();
    assert!((f29 / 14_710.0 - 1.0).abs() < 1e-3);
    // Out-of-flatness instead of a radius (Eq. 31), flat by Eq. 32: warned on stderr.
    let out = bin()
        .args([
            "solve",
            "--model",
            "approx",
            "--out-of-flatness",
            "2um",
            "--body-radius",
            "12.5mm",
            "--modulus",
            "112GPa",
            "--roughness",
            "2um",
            "--load",
            "500N",
        ])
        .assert()
        .success();
    let stderr = String::from_utf8_lossy(&out.get_output().stderr).to_string();
    assert!(stderr.contains("warning: flat surface"), "{stderr}");
    // Outside the correlations' range: warned, never silent (JSON field, stderr line).
    let out = bin()
        .args([
            "solve",
            "--model",
            "approx",
            "--radius",
            "1mm",
            "--modulus",
            "112GPa",
            "--roughness",
            "1um",
            "--load",
            "1kN",
        ])
        .assert()
        .success();
    let stderr = String::from_utf8_lossy(&out.get_output().stderr).to_string();
    assert!(stderr.contains("warning: tau"), "{stderr}");
    // The full model warns when its macrocontact exceeds the body.
    let out = bin()
        .args([
            "solve",
            &table1(),
            "--body-radius",
            "0.3mm",
            "--format",
            "json",
        ])
        .assert()
        .success();
    let v: Value = serde_json::from_slice(&out.get_output().stdout).unwrap();
    assert!(v["warnings"][0]
        .as_str()
        .unwrap()
        .contains("exceeds the body radius"));
}

#[test]
fn unphysical_finite_body_inputs_are_refused() {
    let base = [
        "solve",
        "--model",
        "approx",
        "--modulus",
        "112GPa",
        "--roughness",
        "2um",
        "--load",
        "500N",
    ];
    let with = |extra: &[&'static str]| {
        let mut v = base.to_vec();
        v.extend_from_slice(extra);
        v
    };
    refused(
        &with(&["--radius", "10m", "--body-radius", "0"]),
        2,
        "body_radius = 0",
    );
    refused(
        &with(&["--radius", "10m", "--body-radius", "-1mm"]),
        2,
        "body_radius = -0.001",
    );
    refused(
        &with(&["--out-of-flatness", "-2um", "--body-radius", "12mm"]),
        2,
        "out_of_flatness = -0.000002",
    );
    refused(
        &with(&["--out-of-flatness", "2um"]),
        2,
        "body_radius is missing",
    );
    refused(
        &with(&[
            "--out-of-flatness",
            "2um",
            "--body-radius",
            "12mm",
            "--radius",
            "1m",
        ]),
        2,
        "curvature is given more than once",
    );
}

#[test]
fn improved_correlation_is_selectable_and_needs_the_hardness() {
    let v = solve_json(&["--model", "approx", "--correlation", "improved"]);
    assert!(v["correlations"]["improved"]["hardness"].as_f64().is_some());
    // Close to the full model on Table 1 (docs/guide/parametric.md: 0.5419 vs 0.5425, 2.004 vs 1.997).
    let full = solve_json(&[]);
    let rel = |k: &str| (v[k].as_f64().unwrap() / full[k].as_f64().unwrap() - 1.0).abs();
    assert!(rel("max_pressure_ratio") < 0.01 && rel("macrocontact_radius_ratio") < 0.01);
    let paper = solve_json(&["--model", "approx"]);
    assert_eq!(paper["correlations"], "paper");
    refused(
        &[
            "solve",
            "--model",
            "approx",
            "--correlation",
            "improved",
            "--load",
            "50N",
            "--radius",
            "25mm",
            "--modulus",
            "112GPa",
            "--roughness",
            "1um",
        ],
        2,
        "the improved correlation needs the microhardness",
    );
}
