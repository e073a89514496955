//! `roughcontact solve` through the real binary.

use assert_cmd::Command;
use serde_json::Value;

fn bin() -> Command {
    Command::cargo_bin("roughcontact").expect("binary builds")
}

fn table1() -> String {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples/table1.toml")
        .to_string_lossy()
        .into_owned()
}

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
    assert!(n > 100);
    for key in [
        "r",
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
        "r [m],pressure [Pa],separation [m],bulk_deformation [m],microcontact_radius [m],\
         microcontact_density [1/m^2],microhardness [Pa],real_area_ratio [-]"
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    assert!(rows.len() > 100);
    assert!(rows.iter().all(|r| r.len() == 8));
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

fn refused(args: &[&str], code: i32, needle: &str) {
    let out = bin().args(args).assert().code(code);
    let stderr = String::from_utf8_lossy(&out.get_output().stderr).to_string();
    assert!(stderr.contains(needle), "{stderr:?} lacks {needle:?}");
    assert!(
        !stderr.contains("panicked") && !stderr.contains("RUST_BACKTRACE"),
        "{stderr}"
    );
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
