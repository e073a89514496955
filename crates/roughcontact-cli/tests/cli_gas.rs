//! Joints in a gas through the binary: one case, a gas-pressure range, the gas command,
//! the validation, and the refusals.

use crate::common;
use common::{bin, json, refused_with, repo, table1};

fn in_gas<'a>(t1: &'a str, extra: &[&'a str]) -> Vec<&'a str> {
    let mut v = vec![
        "thermal",
        t1,
        "--conductivity",
        "16.6W/mK",
        "--body-radius",
        "12.5mm",
    ];
    v.extend_from_slice(extra);
    v
}

#[test]
fn table1_in_air_gives_every_element() {
    let t1 = table1();
    let v = json(&in_gas(
        &t1,
        &[
            "--gas",
            "air",
            "--gas-pressure",
            "1atm",
            "--temperature",
            "300K",
            "--solid-molar-mass",
            "55.85g/mol",
            "--emissivity1",
            "0.3",
            "--emissivity2",
            "0.3",
        ],
    ));
    for key in [
        "micro_resistance",
        "microgap_resistance",
        "macro_resistance",
        "macrogap_resistance",
        "radiation_resistance",
        "joint_resistance",
        "gas_heat_flow_share",
    ] {
        assert!(v[key].as_f64().unwrap() > 0.0, "{key}: {v}");
    }
    assert_eq!(v["gas"]["accommodation_source"][0], "correlation");
    // the gas's notes are the thermal model's own, not the mechanics'
    let notes = v["notes"].to_string();
    assert!(
        !v["mechanics"]["notes"]
            .to_string()
            .contains("accommodation"),
        "{v}"
    );
    assert!(
        notes.contains("accommodation coefficients estimated"),
        "{notes}"
    );
    // the table names every element
    let out = bin()
        .args(in_gas(
            &t1,
            &[
                "--gas",
                "air",
                "--gas-pressure",
                "1atm",
                "--temperature",
                "25degC",
                "--accommodation",
                "0.8",
            ],
        ))
        .assert()
        .success();
    let text = String::from_utf8_lossy(&out.get_output().stdout).to_string();
    for row in [
        "microgap resistance",
        "macrogap resistance",
        "heat flow through the gas",
        "(air)",
    ] {
        assert!(text.contains(row), "{row}: {text}");
    }
    // a vacuum is today's answer
    let vac = json(&in_gas(&t1, &[]));
    let zero = json(&in_gas(
        &t1,
        &[
            "--gas",
            "air",
            "--gas-pressure",
            "0",
            "--temperature",
            "300",
        ],
    ));
    assert_eq!(vac["joint_resistance"], zero["joint_resistance"]);
    assert!(zero.get("microgap_resistance").is_none());
}

#[test]
fn gas_pressure_range_writes_the_s_curve() {
    let t1 = table1();
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("he.csv");
    bin()
        .args(in_gas(
            &t1,
            &[
                "--gas",
                "helium",
                "--gas-pressure",
                "1Pa:1atm:log:11",
                "--temperature",
                "400K",
                "--accommodation-model",
                "measured",
                "-o",
                path.to_str().unwrap(),
            ],
        ))
        .assert()
        .success();
    let text = std::fs::read_to_string(&path).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 12);
    let header: Vec<&str> = lines[0].split(',').collect();
    let col = |name: &str| header.iter().position(|h| h.starts_with(name)).unwrap();
    let (p, h) = (col("gas_pressure"), col("joint_conductance"));
    let rows: Vec<(f64, f64)> = lines[1..]
        .iter()
        .map(|l| {
            let c: Vec<&str> = l.split(',').collect();
            (c[p].parse().unwrap(), c[h].parse().unwrap())
        })
        .collect();
    assert!((rows[0].0 - 1.0).abs() < 1e-12 && (rows[10].0 - 101_325.0).abs() < 1e-6);
    assert!(
        rows.windows(2).all(|w| w[1].1 > w[0].1),
        "h_j rises with gas pressure"
    );
    // one range at a time
    refused_with(
        &in_gas(
            &t1,
            &[
                "--gas",
                "helium",
                "--gas-pressure",
                "1Pa:1kPa:log:3",
                "--load",
                "1N:2N:log:2",
                "--temperature",
                "300",
                "--accommodation",
                "0.6",
            ],
        ),
        2,
        "one range at a time",
    );
}

#[test]
fn gas_command_and_validation() {
    let v = json(&[
        "gas",
        "--gas",
        "argon",
        "--temperature",
        "300K",
        "--gas-pressure",
        "1atm",
    ]);
    let k = v["properties"]["conductivity"].as_f64().unwrap();
    assert!((k - 0.01774).abs() < 2e-4, "{v}");
    assert!(v["mean_free_path"].as_f64().unwrap() > 5e-8);
    let v = json(&[
        "validate",
        "gas",
        &repo("data/gas-gap-conforming-song1989-digitised.csv"),
    ]);
    assert_eq!(v["overall"]["lumped"]["points"], 113);
    assert_eq!(v["overall"]["integral"]["points"], 113);
    let (l, i) = (
        v["overall"]["lumped"]["geometric_mean_ratio"]
            .as_f64()
            .unwrap(),
        v["overall"]["integral"]["geometric_mean_ratio"]
            .as_f64()
            .unwrap(),
    );
    // the integral form conducts more than the lumped one (Jensen); both near the data
    assert!(i > l && l > 0.8 && i < 1.2, "{l} {i}");
}

#[test]
fn bad_gas_input_names_the_flag() {
    let t1 = table1();
    let ok = [
        "--gas",
        "air",
        "--temperature",
        "300",
        "--accommodation",
        "0.8",
    ];
    let with = |extra: &[&'static str]| {
        let mut v: Vec<&str> = ok.to_vec();
        v.extend_from_slice(extra);
        v
    };
    for (extra, needle) in [
        (with(&["--gas-pressure", "-1atm"]), "--gas-pressure"),
        (
            with(&["--gas-pressure", "1atm", "--accommodation1", "0.5"]),
            "--accommodation",
        ),
        (
            with(&[
                "--gas-pressure",
                "1atm",
                "--emissivity1",
                "1.5",
                "--emissivity2",
                "0.5",
            ]),
            "--emissivity1",
        ),
        (vec!["--gas", "xenon"], "--gas"),
        (vec!["--gas-pressure", "1atm"], "--gas"),
        (
            vec![
                "--gas",
                "air",
                "--gas-pressure",
                "1atm",
                "--accommodation",
                "0.8",
            ],
            "--temperature",
        ),
        (
            vec![
                "--gas",
                "air",
                "--gas-pressure",
                "1atm",
                "--accommodation",
                "0.8",
                "--temperature",
                "0K",
            ],
            "--temperature",
        ),
        (
            vec![
                "--gas",
                "air",
                "--gas-pressure",
                "1atm",
                "--temperature",
                "300",
            ],
            "--solid-molar-mass",
        ),
    ] {
        let mut args = in_gas(&t1, &[]);
        args.extend(extra.iter().copied());
        refused_with(&args, 2, needle);
    }
    // the macrogap needs the flux tube
    refused_with(
        &[
            "thermal",
            &t1,
            "--conductivity",
            "16.6",
            "--gas",
            "air",
            "--gas-pressure",
            "1atm",
            "--temperature",
            "300",
            "--accommodation",
            "0.8",
        ],
        2,
        "--body-radius",
    );
}
