//! Elastic asperities (Greenwood-Tripp) and `roughcontact compare` through the binary.

use crate::common;
use common::bin;

use serde_json::Value;

const CASE: [&str; 8] = [
    "--load",
    "50N",
    "--radius",
    "10mm",
    "--modulus",
    "112GPa",
    "--roughness",
    "1um",
];

fn args(extra: &[&'static str]) -> Vec<&'static str> {
    let mut v = CASE.to_vec();
    v.extend_from_slice(extra);
    v
}

fn refused(a: &[&str], needle: &str) {
    let out = bin().args(a).assert().code(2);
    let e = String::from_utf8_lossy(&out.get_output().stderr).to_string();
    assert!(e.contains(needle), "{e:?} lacks {needle:?}");
    assert!(!e.contains("panicked"));
}

#[test]
fn elastic_solve_reports_gt_groups() {
    let out = bin()
        .arg("solve")
        .args(args(&[
            "--asperity-model",
            "elastic",
            "--summit-radius",
            "20um",
            "--summit-density",
            "2000/mm^2",
            "--format",
            "json",
        ]))
        .assert()
        .success();
    let v: Value = serde_json::from_slice(&out.get_output().stdout).unwrap();
    assert_eq!(v["asperity_model"], "elastic");
    // mu = (8/3) eta sigma sqrt(2 rho beta) = (8/3) 2e9 1e-6 sqrt(2 0.01 2e-5) = 3.3731
    assert!((v["greenwood_tripp"]["mu"].as_f64().unwrap() / 3.373_096 - 1.0).abs() < 1e-5);
    assert!(v["profile"]["microhardness"][0].is_null());
    assert!((v["load"].as_f64().unwrap() / 50.0 - 1.0).abs() < 1e-8);
}

#[test]
fn each_model_refuses_the_others_parameters() {
    let mut e = vec!["solve"];
    e.extend(args(&[
        "--asperity-model",
        "elastic",
        "--summit-radius",
        "20um",
        "--summit-density",
        "2e9",
        "--hardness",
        "3GPa",
    ]));
    // one message for every pair of laws (case/laws.rs): whose inputs, and what this one uses
    refused(
        &e,
        "the microhardness belongs to the plastic model (--asperity-model plastic); the \
         elastic model uses --summit-radius and --summit-density",
    );
    let mut p = vec!["solve"];
    p.extend(args(&["--hardness", "3GPa", "--summit-radius", "20um"]));
    refused(
        &p,
        "--summit-radius and --summit-density belong to the elastic model (--asperity-model \
         elastic); the plastic model uses the microhardness",
    );
    let mut m = vec!["solve"];
    m.extend(args(&[
        "--asperity-model",
        "elastic",
        "--summit-radius",
        "20um",
    ]));
    refused(&m, "summit_density is missing");
    let mut b = vec!["solve"];
    b.extend(args(&[
        "--asperity-model",
        "elastic",
        "--summit-radius",
        "-20um",
        "--summit-density",
        "2e9",
    ]));
    refused(&b, "summit_radius = -0.00002");
    let mut u = vec!["solve"];
    u.extend(args(&[
        "--asperity-model",
        "elastic",
        "--summit-radius",
        "20um",
        "--summit-density",
        "2e9/mm",
    ]));
    refused(&u, "unknown unit");
    let mut a = vec!["solve"];
    a.extend(args(&[
        "--asperity-model",
        "elastic",
        "--summit-radius",
        "20um",
        "--summit-density",
        "2e9",
        "--model",
        "approx",
    ]));
    refused(&a, "correlations are for plastic asperities");
}

#[test]
fn compare_shows_both_laws_and_hertz() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("cmp.csv");
    let out = bin()
        .arg("compare")
        .args(args(&[
            "--slope",
            "0.1",
            "--hardness",
            "3GPa",
            "--summit-radius",
            "20um",
            "--summit-density",
            "2000/mm^2",
            "--format",
            "json",
            "--profile",
        ]))
        .arg(&csv)
        .assert()
        .success();
    let v: Value = serde_json::from_slice(&out.get_output().stdout).unwrap();
    let (p, e, h) = (
        v["plastic"]["max_pressure"].as_f64().unwrap(),
        v["elastic"]["max_pressure"].as_f64().unwrap(),
        v["hertz"]["max_pressure"].as_f64().unwrap(),
    );
    assert!(p < h && e < h);
    assert!(
        (v["relative_difference"]["max_pressure"].as_f64().unwrap() - (e / p - 1.0)).abs() < 1e-12
    );
    let text = std::fs::read_to_string(&csv).unwrap();
    assert!(
        text.starts_with("r [m],hertz_pressure [Pa],plastic_pressure [Pa],elastic_pressure [Pa]")
    );
    assert_eq!(text.lines().count(), 202);
    refused(
        &[
            "compare",
            "--load",
            "50N",
            "--radius",
            "10mm",
            "--modulus",
            "112GPa",
            "--roughness",
            "1um",
            "--summit-radius",
            "20um",
            "--summit-density",
            "2e9",
        ],
        "hardness is missing",
    );
}
