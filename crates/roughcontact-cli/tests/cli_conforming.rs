//! Flat-flat (conforming) joints through the real binary.

use crate::common;
use common::{json, refused_with, repo};

const SURFACE: [&str; 14] = [
    "--roughness",
    "1.41um",
    "--slope",
    "0.107",
    "--vickers-c1",
    "6.27GPa",
    "--vickers-c2",
    "-0.15",
    "--conductivity",
    "16.6",
    "--modulus",
    "112.1GPa",
    "--body-radius",
    "12.5mm",
];

/// `command` with the surface (and, for `thermal`, the conductivity) and `extra`.
fn with(command: &str, extra: &[&str]) -> Vec<String> {
    let mut v = vec![command.to_string()];
    v.extend(
        SURFACE
            .chunks(2)
            .filter(|f| command == "thermal" || f[0] != "--conductivity")
            .flatten()
            .map(|s| s.to_string()),
    );
    v.extend(extra.iter().map(|s| s.to_string()));
    v
}

fn args(v: &[String]) -> Vec<&str> {
    v.iter().map(String::as_str).collect()
}

#[test]
fn flat_radius_load_or_pressure_give_the_same_joint() {
    let by_load = json(&args(&with(
        "thermal",
        &["--radius", "flat", "--load", "490.87385212340513N"],
    )));
    let by_pressure = json(&args(&with(
        "thermal",
        &[
            "--radius1",
            "flat",
            "--radius2",
            "flat",
            "--pressure",
            "1MPa",
        ],
    )));
    let no_radius = json(&args(&with("thermal", &["--pressure", "1MPa"])));
    for v in [&by_load, &by_pressure, &no_radius] {
        assert_eq!(v["mechanics"]["geometry"], "flat");
        assert!(v["macro_resistance"].as_f64().unwrap().abs() < f64::MIN_POSITIVE);
        let (h, rs, rj) = (
            v["contact_conductance"].as_f64().unwrap(),
            v["micro_resistance"].as_f64().unwrap(),
            v["joint_resistance"].as_f64().unwrap(),
        );
        // R_s = 1/(h_c pi b^2) and R_j = R_s.
        assert!((rs * h * std::f64::consts::PI * 0.0125f64.powi(2) - 1.0).abs() < 1e-12);
        assert!((rj / rs - 1.0).abs() < 1e-15);
    }
    let h = |v: &serde_json::Value| v["contact_conductance"].as_f64().unwrap();
    assert!((h(&by_load) / h(&by_pressure) - 1.0).abs() < 1e-12);
    assert!((h(&no_radius) / h(&by_pressure) - 1.0).abs() < 1e-15);
    // Mechanics: A_r/A_a = P / H_mic.
    let m = json(&args(&with(
        "solve",
        &["--radius", "flat", "--pressure", "1MPa"],
    )));
    let ratio = m["real_area_ratio"].as_f64().unwrap();
    assert!((ratio * m["microhardness"].as_f64().unwrap() / 1e6 - 1.0).abs() < 1e-10);
    assert!(
        m["microcontact_density"].as_f64().unwrap() > 0.0
            && m["separation"].as_f64().unwrap() > 0.0
    );
    // Both microhardness variants and both asperity models are selectable.
    let x = json(&args(&with(
        "thermal",
        &["--pressure", "1MPa", "--conforming-hardness", "explicit"],
    )));
    // The two microhardness variants differ by about 1 % here (docs/conforming.md).
    assert!((h(&x) / h(&by_pressure) - 1.0).abs() > 1e-4);
    let e = json(&args(&with(
        "thermal",
        &["--pressure", "1MPa", "--asperity-model", "elastic"],
    )));
    assert!((h(&e) / e["elastic_contact_conductance"].as_f64().unwrap() - 1.0).abs() < 1e-15);
}

#[test]
fn bad_flat_inputs_are_refused() {
    let flat_no_area: Vec<String> = vec![
        "thermal",
        "--radius",
        "flat",
        "--load",
        "50N",
        "--roughness",
        "1um",
        "--slope",
        "0.1",
        "--hardness",
        "3GPa",
        "--conductivity",
        "16",
    ]
    .into_iter()
    .map(String::from)
    .collect();
    refused_with(&args(&flat_no_area), 2, "--body-radius");
    refused_with(&args(&flat_no_area), 2, "--pressure");
    refused_with(
        &args(&with(
            "solve",
            &["--radius", "flat", "--pressure", "1MPa", "--load", "50N"],
        )),
        2,
        "the load is given twice",
    );
    refused_with(
        &args(&with("solve", &["--radius", "flat", "--pressure", "5GPa"])),
        2,
        "--pressure: pressure = 5000000000: must be below",
    );
    refused_with(
        &args(&with("solve", &["--radius", "25mm", "--pressure", "1MPa"])),
        2,
        "is for flat-flat joints",
    );
    refused_with(
        &[
            "solve",
            "--load",
            "50N",
            "--roughness",
            "1um",
            "--hardness",
            "3GPa",
        ],
        2,
        "radius is missing",
    );
}

#[test]
fn validate_conforming_reports_per_specimen_and_overall() {
    let v = json(&[
        "validate",
        "conforming",
        &repo("data/conforming-vacuum-hegazy1985.csv"),
    ]);
    assert_eq!(v["overall"]["points"], 207);
    assert_eq!(v["specimens"].as_array().unwrap().len(), 9);
    for s in v["specimens"].as_array().unwrap() {
        assert!(
            s["rms_relative_error"].as_f64().unwrap() > 0.0
                && s["mean_relative_error"].is_f64()
                && s["geometric_mean_ratio"].as_f64().unwrap() > 0.0
                && s["points"].as_u64().unwrap() > 0
        );
    }
    // Fractions, not percent: 12.4 % RMS (implicit), 12.7 % (explicit).
    let (rms, rms_x) = (
        v["overall"]["rms_relative_error"].as_f64().unwrap(),
        v["explicit"]["overall"]["rms_relative_error"]
            .as_f64()
            .unwrap(),
    );
    assert!(rms > 0.05 && rms < 0.2 && rms_x > 0.05 && rms_x < 0.2);
    let out = common::bin()
        .args([
            "validate",
            "conforming",
            &repo("data/conforming-vacuum-hegazy1985.csv"),
        ])
        .assert()
        .success();
    let text = String::from_utf8_lossy(&out.get_output().stdout).to_string();
    assert!(
        text.contains("PSS0304") && text.contains("all") && text.contains("207"),
        "{text}"
    );
}

/// `export`: the conductance table through the binary: the JSON result, the CalculiX card
/// to a file (written whole, not over an existing file without --overwrite), and the
/// refusals with exit 2 naming the flag.
#[test]
fn export_writes_the_table_and_refuses_bad_input() {
    let base = [
        "export",
        "--roughness",
        "1.41um",
        "--slope",
        "0.107",
        "--vickers-c1",
        "6.27GPa",
        "--vickers-c2",
        "-0.15",
        "--conductivity",
        "16.6",
        "--pressure-range",
        "0.1MPa:100MPa",
    ];
    let v = json(&base);
    assert_eq!(v["command"], "export");
    let rows = v["rows"].as_array().unwrap();
    assert!(rows.len() >= 13, "{v}");
    assert!(v["max_interpolation_error"].as_f64().unwrap() <= 0.005);
    // the thermal command at a row's pressure gives that row (the same model)
    let t = json(&[
        "thermal",
        "--roughness",
        "1.41um",
        "--slope",
        "0.107",
        "--vickers-c1",
        "6.27GPa",
        "--vickers-c2",
        "-0.15",
        "--conductivity",
        "16.6",
        "--pressure",
        "0.1MPa",
    ]);
    // the first row is at the range's start exactly
    let row = &rows[0];
    assert_eq!(row["pressure"], 1e5);
    assert_eq!(row["contact_conductance"], t["contact_conductance"]);
    // the card to a file
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("joint.inp");
    let p = path.to_str().unwrap();
    let mut a: Vec<&str> = base.to_vec();
    a.extend(["--fe", "calculix", "-o", p]);
    common::bin().args(&a).assert().success();
    let card = std::fs::read_to_string(&path).unwrap();
    assert!(card.lines().any(|l| l == "*GAP CONDUCTANCE"), "{card}");
    refused_with(&a, 2, "--overwrite");
    // refusals
    let with = |extra: &[&'static str]| {
        let mut v: Vec<&str> = base.to_vec();
        v.extend(extra);
        v
    };
    refused_with(&with(&["--fe", "nastran"]), 2, "--fe");
    refused_with(&with(&["-o", "x.inp"]), 2, "--fe calculix|abaqus");
    refused_with(
        &with(&["--clearance-range", "5um:1mm"]),
        2,
        "--clearance-range",
    );
    refused_with(
        &with(&["--temperature-range", "400K:300K"]),
        2,
        "temperature",
    );
    refused_with(&with(&["--table-tolerance", "50%"]), 2, "tolerance");
    refused_with(
        &with(&["--table-tolerance", "half"]),
        2,
        "--table-tolerance",
    );
    refused_with(&with(&["--load", "5N"]), 2, "--load");
    refused_with(&with(&["--radius", "25mm"]), 2, "--radius");
    let mut crossing = base.to_vec();
    *crossing.last_mut().unwrap() = "-1MPa:100MPa";
    refused_with(&crossing, 2, "positive pressure");
    *crossing.last_mut().unwrap() = "0.1MPa";
    refused_with(&crossing, 2, "--pressure-range");
    // the open gap in air: the clearance table, every FE form of it but CalculiX's
    let mut gap: Vec<&str> = base[..base.len() - 2].to_vec();
    gap.extend(common::gas_at_1atm("air"));
    gap.extend(["--clearance-range", "5um:1mm"]);
    let v = json(&gap);
    let gap_rows = v["gap_rows"].as_array().unwrap();
    assert_eq!(v["variable"], "clearance");
    assert!(gap_rows.len() > 10 && v["rows"].as_array().unwrap().is_empty());
    for form in ["abaqus", "ansys", "comsol", "moose", "csv"] {
        let mut a = gap.clone();
        a.extend(["--fe", form]);
        common::bin().args(&a).assert().success();
    }
    let mut a = gap.clone();
    a.extend(["--fe", "calculix"]);
    refused_with(&a, 2, "abaqus");
    let mut a = gap.clone();
    *a.last_mut().unwrap() = "1um:1mm";
    refused_with(&a, 2, "--roughness");
    // against the temperature: a grid, the temperature in every row
    let v = json(&with(&["--temperature-range", "300K:400K"]));
    let temps = v["temperatures"].as_array().unwrap();
    assert!(temps.len() >= 3 && temps[0] == 300.0);
    assert!(v["rows"]
        .as_array()
        .unwrap()
        .iter()
        .all(|r| r["temperature"].is_f64()));
}
