//! The second hostile-input campaign (issue "Nothing it writes replaces what it should not,
//! and every request ends") through the real binary: one test per finding that is not the
//! output files' (`cli_output_safety.rs`) or the server's (`cli_serve.rs`), each the exact
//! command of the finding (or its shape) and the clean answer or refusal it now gets.

use crate::common;
use common::{bin, json, refused_with, table1};

use std::time::{Duration, Instant};

/// Stderr of a run expected to succeed.
fn stderr_of(args: &[&str]) -> String {
    let out = bin().args(args).assert().success();
    String::from_utf8_lossy(&out.get_output().stderr).to_string()
}

/// The diagnostic codes of a JSON result (at any depth).
fn codes(v: &serde_json::Value) -> Vec<String> {
    let mut out = Vec::new();
    fn walk(v: &serde_json::Value, out: &mut Vec<String>) {
        match v {
            serde_json::Value::Object(m) => {
                if let Some(serde_json::Value::Array(d)) = m.get("diagnostics") {
                    out.extend(
                        d.iter()
                            .filter_map(|x| x["code"].as_str().map(String::from)),
                    );
                }
                m.values().for_each(|x| walk(x, out));
            }
            serde_json::Value::Array(a) => a.iter().for_each(|x| walk(x, out)),
            _ => {}
        }
    }
    walk(v, &mut out);
    out
}

#[test]
fn near_hertz_cases_that_ran_for_minutes_answer_at_once() {
    // the finding's three: 60 s, 145 s and more than 150 s before; each now the Hertz limit
    // (the bound is generous: they take milliseconds)
    let cases: [&[&str]; 3] = [
        &[
            "solve",
            "--model",
            "both",
            "--load",
            "5.46e12",
            "--radius",
            "1.673e-6",
            "--modulus",
            "595425",
            "--roughness",
            "1.265e-6",
            "--slope",
            "1.54e-5",
            "--hardness",
            "3.29e12",
        ],
        &[
            "solve",
            "--load",
            "3.873e11",
            "--radius",
            "0.0758",
            "--modulus",
            "2439.46",
            "--roughness",
            "7.97e-14",
            "--hardness",
            "3.30e7",
        ],
        &[
            "thermal",
            "--load",
            "4.771",
            "--radius",
            "1.061e-6",
            "--modulus",
            "8275.54",
            "--roughness",
            "1.56e-16",
            "--slope",
            "2.72e-6",
            "--hardness",
            "1.39e8",
            "--conductivity",
            "234.9",
            "--body-radius",
            "1.566e-4",
        ],
    ];
    for args in cases {
        let t = Instant::now();
        let v = json(args);
        assert!(t.elapsed() < Duration::from_secs(10), "{args:?}");
        assert!(codes(&v).contains(&"hertz_limit".to_string()), "{args:?}");
    }
}

#[test]
fn a_case_past_its_work_limit_ends_with_a_clear_error() {
    // alpha = 1e-9 with a hardness-limited law: 7.9e8 multiply-adds; at 1e7 it stops
    let args = [
        "solve",
        "--load",
        "1.3333e18",
        "--radius",
        "1e5",
        "--modulus",
        "1e11",
        "--roughness",
        "1e-6",
        "--slope",
        "0.1",
        "--hardness",
        "1e8",
        "--work-limit",
        "1e7",
    ];
    refused_with(&args, 3, "work limit of 1.0e7 multiply-adds (--work-limit)");
    refused_with(
        &["solve", &table1(), "--work-limit", "10"],
        2,
        "--work-limit",
    );
}

#[test]
fn the_nan_clamp_is_a_refusal_naming_the_roughness() {
    let args = [
        "solve",
        "--model",
        "both",
        "--load",
        "2.1872e295",
        "--radius",
        "2.74786e-207",
        "--modulus",
        "1.72607e-42",
        "--roughness",
        "4.74781e-270",
        "--slope",
        "2.58657e307",
        "--vickers-c1",
        "5.73093e7",
        "--vickers-c2",
        "-0.8682",
    ];
    refused_with(&args, 2, "--roughness");
}

#[test]
fn the_exact_conductance_law_answers_where_microcontacts_merge() {
    let t = table1();
    let args = [
        "thermal",
        &t,
        "--conductivity",
        "16.6W/mK",
        "--conductance-law",
        "exact",
        "--hardness",
        "1GPa",
        "--load",
        "1kN:20kN:log:8",
    ];
    let out = bin().args(args).assert().success();
    let csv = String::from_utf8_lossy(&out.get_output().stdout).to_string();
    let last = csv.lines().last().unwrap();
    assert!(last.starts_with("2e4,"), "{csv}");
    assert!(!last.to_lowercase().contains("nan"), "{last}");
    // one load: R_s = 0, the merged microcontacts warned of, 1/R_s null in JSON
    let v = json(&[
        "thermal",
        &t,
        "--conductivity",
        "16.6W/mK",
        "--conductance-law",
        "exact",
        "--hardness",
        "1GPa",
        "--load",
        "20kN",
    ]);
    assert_eq!(v["micro_resistance"], 0.0, "{v}");
    assert!(codes(&v).contains(&"real_area_ratio".to_string()));
}

#[test]
fn compare_warns_of_an_impossible_real_area() {
    let err = stderr_of(&[
        "compare",
        "--modulus",
        "112.1GPa",
        "--roughness",
        "1.41um",
        "--slope",
        "0.107",
        "--summit-density",
        "1e10",
        "--hardness",
        "3GPa",
        "--load",
        "50",
        "--radius",
        "1nm",
        "--summit-radius",
        "20um",
    ]);
    assert!(err.contains("more real than apparent area"), "{err}");
}

#[test]
fn deterministic_says_when_a_realisation_cannot_resolve_the_contact() {
    let base = [
        "deterministic",
        "--radius",
        "25mm",
        "--roughness",
        "1.41um",
        "--modulus",
        "112.1GPa",
        "--hardness",
        "3GPa",
        "--grid",
        "256",
        "--seeds",
        "1",
    ];
    // long wavelengths: the centre in a valley, P0 = 0
    let mut args = base.to_vec();
    args.extend(["--load", "50N", "--slope", "0.03"]);
    let v = json(&args);
    assert!(codes(&v).contains(&"few_central_spots".to_string()), "{v}");
    // a load a pixel carries: its central disk holds no pixel, so there is no realised P0
    // (it answered max_pressure 0 as a success; issue 39): refused, naming the load
    let mut args = base.to_vec();
    args.extend(["--load", "1e-6N", "--slope", "0.107"]);
    refused_with(&args, 2, "holds no pixel");
    refused_with(&args, 2, "give a larger --load");
    // a contact of a few pixels: answered, with the warning
    let mut args = base.to_vec();
    args.extend(["--load", "1e-2N", "--slope", "0.107"]);
    let v = json(&args);
    assert!(codes(&v).contains(&"unresolved_contact".to_string()), "{v}");
    // a smooth sphere with the usual flags: the slope ignored, with a note
    let mut args = base.to_vec();
    args[4] = "0";
    args.extend(["--load", "50N", "--slope", "0.107", "--grid", "64"]);
    args.retain(|a| *a != "256");
    let pos = args.iter().position(|a| *a == "--grid").unwrap();
    args.remove(pos);
    let v = json(&args);
    assert!(codes(&v).contains(&"slope_ignored".to_string()), "{v}");
}

#[test]
fn a_height_map_in_the_wrong_unit_and_an_oversize_one_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let map = dir.path().join("map.txt");
    let rows: Vec<String> = (0..64)
        .map(|i| {
            (0..64)
                .map(|j| format!("{:.3}", ((i * 7 + j * 13) % 17) as f64 * 0.1))
                .collect::<Vec<_>>()
                .join(" ")
        })
        .collect();
    std::fs::write(&map, rows.join("\n")).unwrap();
    let m = map.to_str().unwrap();
    let base = [
        "deterministic",
        "--height-map",
        m,
        "--z-unit",
        "1um",
        "--load",
        "50N",
        "--radius",
        "25mm",
        "--modulus",
        "112.1GPa",
        "--hardness",
        "3GPa",
    ];
    let mut args = base.to_vec();
    args.extend(["--pixel", "1m"]);
    refused_with(&args, 2, "larger than the sphere's radius");
    // one line of more heights than a map may have: refused while it is read
    let line = dir.path().join("line.txt");
    {
        use std::io::Write;
        let mut f = std::io::BufWriter::new(std::fs::File::create(&line).unwrap());
        for _ in 0..(1usize << 24) + 10 {
            f.write_all(b"1 ").unwrap();
        }
    }
    let mut args = base.to_vec();
    args[2] = line.to_str().unwrap();
    args.extend(["--pixel", "1um"]);
    refused_with(&args, 2, "too large a map");
}

#[test]
fn a_header_with_a_missing_bracket_is_refused_not_read_as_metres() {
    let dir = tempfile::tempdir().unwrap();
    let trace = dir.path().join("t.csv");
    let mut text = String::from("x [mm,z [um]\n");
    for i in 0..400 {
        text.push_str(&format!("{},{}\n", i as f64 * 1e-3, (i % 7) as f64 * 0.1));
    }
    std::fs::write(&trace, text).unwrap();
    refused_with(
        &["surface", trace.to_str().unwrap()],
        2,
        "unmatched brackets",
    );
}

#[test]
fn gas_inputs_outside_the_model_are_named() {
    let t = table1();
    let gas = [
        "thermal",
        &t,
        "--conductivity",
        "16.6W/mK",
        "--gas",
        "nitrogen",
        "--temperature",
        "300K",
        "--accommodation",
        "0.8",
        "--body-radius",
        "12.5mm",
    ];
    let mut args = gas.to_vec();
    args.extend(["--gas-pressure", "1e12"]);
    assert!(stderr_of(&args).contains("dilute-gas"));
    let err = stderr_of(&[
        "thermal",
        &t,
        "--conductivity",
        "16.6W/mK",
        "--gas",
        "vacuum",
        "--gas-pressure",
        "1atm",
    ]);
    assert!(
        err.contains("--gas-pressure") && err.contains("ignored"),
        "{err}"
    );
    refused_with(
        &[
            "thermal",
            &t,
            "--conductivity",
            "16.6W/mK",
            "--gas",
            "nitrogen",
            "--gas-pressure",
            "1atm",
            "--temperature",
            "1e-300K",
            "--gas-data-range",
            "extrapolate",
        ],
        2,
        "--temperature",
    );
}

#[test]
fn a_library_conductivity_outside_its_table_is_warned_of() {
    for t in ["1e6K", "300K"] {
        let v = json(&[
            "thermal",
            "--material1",
            "ss304",
            "--material2",
            "ss304",
            "--load",
            "50N",
            "--radius",
            "25mm",
            "--roughness",
            "1.41um",
            "--slope",
            "0.107",
            "--temperature",
            t,
        ]);
        assert!(
            codes(&v).contains(&"material_conductivity_outside".to_string()),
            "{t}"
        );
    }
}

#[test]
fn uncertainty_prints_units() {
    let dir = tempfile::tempdir().unwrap();
    let h = dir.path().join("h.svg");
    let out = bin()
        .args([
            "uncertainty",
            &table1(),
            "--conductivity",
            "16.6W/mK",
            "--vary",
            "roughness=10%",
            "--samples",
            "16",
            "--histogram",
            h.to_str().unwrap(),
        ])
        .assert()
        .success();
    let text = String::from_utf8_lossy(&out.get_output().stdout).to_string();
    let row = text
        .lines()
        .find(|l| l.trim_start().starts_with("joint_resistance"))
        .unwrap();
    assert!(row.contains("K/W +-"), "{row}");
    assert!(text.contains("mean 1.4100e-6 m"), "{text}");
    let svg = std::fs::read_to_string(&h).unwrap();
    assert!(svg.contains("joint_resistance [K/W]"));
}

/// The third campaign's kind 7 (issue "The new surfaces as hard as the old"): each refusal
/// names what the user gave, not an input derived from it.
#[test]
fn refusals_name_what_was_given_not_what_was_derived() {
    let case = [
        "solve",
        "--radius",
        "25mm",
        "--load",
        "50N",
        "--slope",
        "0.107",
        "--modulus",
        "112.1GPa",
        "--summit-radius",
        "20um",
        "--summit-density",
        "2000/mm^2",
    ];
    fn with<'a>(case: &[&'a str], extra: &[&'a str]) -> Vec<&'a str> {
        [case, extra].concat()
    }
    // a smooth surface leaves no yield strength from the microhardness: the roughness
    refused_with(
        &with(
            &case,
            &[
                "--roughness",
                "0",
                "--vickers-c1",
                "6.27GPa",
                "--vickers-c2",
                "-0.15",
                "--asperity-model",
                "elastoplastic",
            ],
        ),
        2,
        "--roughness: roughness = 0: leaves no yield strength",
    );
    // a hardness that makes S_y absurd: the hardness (it said --yield-strength)
    refused_with(
        &with(
            &case,
            &[
                "--roughness",
                "1.41um",
                "--hardness",
                "1e15",
                "--asperity-model",
                "elastoplastic",
            ],
        ),
        2,
        "--hardness: hardness = 1000000000000000: gives the yield strength",
    );
    // a yield strength beyond what the fit takes: the rule, not an overflow
    refused_with(
        &with(
            &case,
            &[
                "--roughness",
                "1.41um",
                "--vickers-c1",
                "6.27GPa",
                "--vickers-c2",
                "-0.15",
                "--asperity-model",
                "elastoplastic",
                "--yield-strength",
                "1e13",
            ],
        ),
        2,
        "is beyond what Jackson and Green's fit takes",
    );
    // a modulus of 1e-300 GPa: every input of alpha named with its value
    refused_with(
        &[
            "solve",
            "--radius",
            "25mm",
            "--load",
            "50N",
            "--roughness",
            "1.41um",
            "--slope",
            "0.107",
            "--modulus",
            "1e-300GPa",
            "--vickers-c1",
            "6.27GPa",
            "--vickers-c2",
            "-0.15",
        ],
        2,
        "--modulus = 1e-291 Pa",
    );
    // deterministic: a contact larger than the sphere names the load, modulus and radius
    // (it blamed the window the program derived)
    let det = [
        "deterministic",
        "--radius",
        "25mm",
        "--roughness",
        "1.41um",
        "--slope",
        "0.04",
        "--hardness",
        "3GPa",
        "--grid",
        "64",
        "--seeds",
        "1",
    ];
    for extra in [
        ["--load", "1MN", "--modulus", "112.1GPa"],
        ["--load", "50N", "--modulus", "1e-3Pa"],
    ] {
        let args = [&det[..], &extra[..]].concat();
        refused_with(&args, 2, "the contact is too large for the sphere");
        refused_with(&args, 2, "--load =");
    }
    // and a measured map smaller than the contact names the map, not a window
    let dir = tempfile::tempdir().unwrap();
    let map = dir.path().join("map.csv");
    let rows: Vec<String> = (0..64)
        .map(|i| {
            (0..64)
                .map(|j| format!("{:.6}", (j as f64 * 0.2).sin() + (i as f64 * 0.145).cos()))
                .collect::<Vec<_>>()
                .join(",")
        })
        .collect();
    std::fs::write(&map, rows.join("\n")).unwrap();
    refused_with(
        &[
            "deterministic",
            "--height-map",
            map.to_str().unwrap(),
            "--pixel",
            "8um",
            "--z-unit",
            "1um",
            "--radius",
            "25mm",
            "--load",
            "1N",
            "--modulus",
            "112.1GPa",
            "--hardness",
            "3GPa",
            "--roughness",
            "3um",
        ],
        2,
        "the height map (64 x 8.0000e-6 m",
    );
}
