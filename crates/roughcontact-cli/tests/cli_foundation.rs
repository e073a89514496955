//! The foundation through the real binary: Hertz values, case files, refusals.

use crate::common;
use common::{bin, json, rel};

fn examples() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples")
}

#[test]
fn hertz_table1_flags() {
    let v = json(&[
        "hertz",
        "--radius",
        "25mm",
        "--load",
        "50N",
        "--modulus",
        "112.1GPa",
    ]);
    // Issue #2 reference values (Table 1): a_Hz = 0.2030 mm, P0_Hz = 579.4 MPa, tau = 123.16;
    // tolerances are the rounding of those figures.
    assert!(rel(v["hertz"]["contact_radius"].as_f64().unwrap(), 0.2030e-3) < 2.5e-4);
    assert!(rel(v["hertz"]["max_pressure"].as_f64().unwrap(), 579.4e6) < 1e-4);
    assert!(rel(v["hertz"]["approach"].as_f64().unwrap(), 1.648_050e-6) < 1e-6);
    assert!(rel(v["tau"].as_f64().unwrap(), 123.16) < 5e-5);
    assert!(v["alpha"].is_null());
}

#[test]
fn toml_case_equals_flags() {
    let case = examples().join("table1.toml");
    let from_file = json(&["hertz", case.to_str().unwrap()]);
    let from_flags = json(&[
        "hertz",
        "--radius",
        "25mm",
        "--load",
        "50N",
        "--modulus",
        "112.1GPa",
        "--roughness",
        "1.41um",
        "--slope",
        "0.107",
    ]);
    assert_eq!(from_file["hertz"], from_flags["hertz"]);
    assert_eq!(from_file["tau"], from_flags["tau"]);
    assert_eq!(from_file["alpha"], from_flags["alpha"]);
    // alpha = 0.8556 (issue #2), rounding 5e-5
    assert!(rel(from_file["alpha"].as_f64().unwrap(), 0.8556) < 6e-5);
}

#[test]
fn flags_override_the_file() {
    let case = examples().join("table1.toml");
    let v = json(&["hertz", case.to_str().unwrap(), "--load", "400N"]);
    // a_Hz ~ F^(1/3): doubling twice... 8x load -> 2x radius
    let a = v["hertz"]["contact_radius"].as_f64().unwrap();
    assert!(rel(a, 2.0 * 0.202_980_922e-3) < 1e-8);
}

#[test]
fn per_body_flags() {
    let v = json(&[
        "hertz",
        "--load",
        "50N",
        "--modulus1",
        "224.2GPa",
        "--poisson1",
        "0",
        "--modulus2",
        "224.2GPa",
        "--poisson2",
        "0",
        "--radius1",
        "50mm",
        "--radius2",
        "50mm",
    ]);
    assert!(rel(v["input"]["modulus"].as_f64().unwrap(), 112.1e9) < 1e-14);
    assert!(rel(v["input"]["radius"].as_f64().unwrap(), 0.025) < 1e-14);
    let flat = json(&[
        "hertz",
        "--load",
        "50N",
        "--modulus",
        "112.1GPa",
        "--radius1",
        "25mm",
        "--radius2",
        "flat",
    ]);
    assert!(rel(flat["input"]["radius"].as_f64().unwrap(), 0.025) < 1e-14);
}

/// Runs the binary, expects exit code 2 and a one-line message containing `needle`.
fn refused(args: &[&str], needle: &str) {
    common::refused_with(args, 2, needle);
}

#[test]
fn every_rule_is_refused_with_exit_code_2() {
    let base = [
        "hertz",
        "--radius",
        "25mm",
        "--load",
        "50N",
        "--modulus",
        "112.1GPa",
    ];
    let with = |extra: &[&'static str]| {
        let mut v: Vec<&str> = base.to_vec();
        v.extend_from_slice(extra);
        v
    };
    // negative, zero, NaN, infinite
    refused(
        &[
            "hertz",
            "--radius",
            "25mm",
            "--load",
            "-50N",
            "--modulus",
            "1GPa",
        ],
        "load = -50",
    );
    refused(
        &[
            "hertz",
            "--radius",
            "25mm",
            "--load",
            "0",
            "--modulus",
            "1GPa",
        ],
        "load = 0",
    );
    refused(
        &[
            "hertz",
            "--radius",
            "0mm",
            "--load",
            "5",
            "--modulus",
            "1GPa",
        ],
        "radius = 0",
    );
    refused(
        &[
            "hertz",
            "--radius",
            "nan",
            "--load",
            "5",
            "--modulus",
            "1GPa",
        ],
        "radius = NaN",
    );
    refused(
        &[
            "hertz",
            "--radius",
            "1",
            "--load",
            "inf",
            "--modulus",
            "1GPa",
        ],
        "load = inf",
    );
    refused(
        &[
            "hertz",
            "--radius",
            "1",
            "--load",
            "5",
            "--modulus",
            "-1GPa",
        ],
        "modulus = -1000000000",
    );
    refused(&with(&["--roughness", "-1um"]), "roughness = -0.000001");
    refused(&with(&["--roughness", "1um", "--slope", "0"]), "slope = 0");
    refused(&with(&["--hardness", "-3GPa"]), "hardness = -3000000000");
    refused(
        &with(&["--vickers-c1", "6GPa", "--vickers-c2", "0.2"]),
        "vickers_c2 = 0.2",
    );
    // Poisson's ratio outside (-1, 0.5]
    for nu in ["0.51", "-1", "nan"] {
        refused(
            &[
                "hertz",
                "--radius",
                "25mm",
                "--load",
                "50N",
                "--modulus1",
                "200GPa",
                "--poisson1",
                nu,
                "--modulus2",
                "200GPa",
                "--poisson2",
                "0.3",
            ],
            "body1.poisson",
        );
    }
    // unknown unit, wrong kind of unit
    refused(
        &with(&["--roughness", "1.41furlong"]),
        "unknown unit 'furlong'",
    );
    refused(
        &[
            "hertz",
            "--radius",
            "25N",
            "--load",
            "50N",
            "--modulus",
            "1GPa",
        ],
        "--radius",
    );
    // hardness given twice, Vickers half-given
    refused(
        &with(&[
            "--hardness",
            "3GPa",
            "--vickers-c1",
            "6GPa",
            "--vickers-c2",
            "-0.1",
        ]),
        "hardness given twice",
    );
    refused(&with(&["--vickers-c1", "6GPa"]), "vickers_c2 is missing");
    // missing / conflicting
    refused(
        &["hertz", "--radius", "25mm", "--modulus", "1GPa"],
        "load is missing",
    );
    refused(
        &["hertz", "--load", "5N", "--modulus", "1GPa"],
        "radius is missing",
    );
    refused(
        &["hertz", "--load", "5N", "--radius", "1"],
        "modulus is missing",
    );
    refused(
        &with(&["--modulus1", "1GPa", "--poisson1", "0.3"]),
        "modulus given both",
    );
    refused(
        &[
            "hertz",
            "--load",
            "5N",
            "--modulus",
            "1GPa",
            "--radius1",
            "flat",
            "--radius2",
            "flat",
        ],
        "both bodies are flat",
    );
    // a case file that does not exist is a file error (exit 1), not an input error
    common::refused_with(
        &["hertz", "/nonexistent/case.toml"],
        1,
        "cannot read case file",
    );
    // clap's own usage errors also exit with 2
    refused(&["hertz", "--bogus-flag", "1"], "--bogus-flag");
}

#[test]
fn table_output_is_readable() {
    let out = bin()
        .args(["hertz", examples().join("table1.toml").to_str().unwrap()])
        .assert()
        .success();
    let text = String::from_utf8_lossy(&out.get_output().stdout).to_string();
    assert!(text.contains("contact radius a_Hz    202.98 um"), "{text}");
    assert!(text.contains("579.43 MPa"), "{text}");
}
