//! `roughcontact deterministic` through the real binary: the JSON keys the issue names,
//! the comparison plot, bad input (exit 2).

use crate::common;

use common::bin;

#[test]
fn table1_json_and_plot() {
    let dir = tempfile::tempdir().unwrap();
    let plot = dir.path().join("p.svg");
    let out = bin()
        .args([
            "deterministic",
            "../../examples/table1.toml",
            "--hardness",
            "3GPa",
            "--grid",
            "256",
            "--window",
            "2mm",
            "--seeds",
            "4",
            "--plot",
            plot.to_str().unwrap(),
            "--format",
            "json",
        ])
        .assert()
        .success();
    let v: serde_json::Value = serde_json::from_slice(&out.get_output().stdout).unwrap();
    for k in ["max_pressure", "macrocontact_radius", "real_contact_area"] {
        assert!(
            v[k]["mean"].is_number() && v[k]["std_error"].is_number(),
            "{k}"
        );
        assert!(v["full_model"][k].is_number(), "{k}");
    }
    for k in ["slope", "gradient"] {
        assert!(v["surface"][k]["mean"].is_number(), "{k}");
    }
    for k in ["r", "pressure", "std_error", "full_model", "hertz"] {
        assert_eq!(v["profile"][k].as_array().unwrap().len(), 128, "{k}");
    }
    assert!(std::fs::read_to_string(&plot).unwrap().contains("<svg"));
}

#[test]
fn bad_input_exits_2() {
    for (extra, want) in [
        (&["--grid", "256", "--window", "0.3mm"][..], "window"),
        (&["--grid", "64", "--window", "2mm"][..], "too steep"),
        (&["--grid", "8"][..], "grid"),
        (&["--seeds", "0"][..], "seeds"),
    ] {
        let mut args = vec![
            "deterministic",
            "../../examples/table1.toml",
            "--hardness",
            "3GPa",
        ];
        args.extend(extra);
        let out = bin().args(&args).assert().code(2);
        let err = String::from_utf8_lossy(&out.get_output().stderr).to_string();
        assert!(err.contains(want), "{extra:?}: {err}");
    }
    // the Vickers law of the Table 1 file: a constant hardness is needed
    let out = bin()
        .args(["deterministic", "../../examples/table1.toml"])
        .assert()
        .code(2);
    assert!(String::from_utf8_lossy(&out.get_output().stderr).contains("constant hardness"));
}

#[test]
fn a_height_map_file_through_surface_and_deterministic() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("map.csv");
    // 64 x 64 heights (um): two crossed sines, 8 um pixels
    let mut text = String::from("# a height map in um\n");
    for i in 0..64 {
        let row: Vec<String> = (0..64)
            .map(|j| {
                let (x, y) = (j as f64 * 8.0, i as f64 * 8.0);
                format!("{:.6}", (x / 40.0).sin() + (y / 55.0).cos())
            })
            .collect();
        text.push_str(&row.join(","));
        text.push('\n');
    }
    std::fs::write(&path, &text).unwrap();
    let p = path.to_str().unwrap();
    let out = bin()
        .args([
            "surface", p, "--pixel", "8um", "--z-unit", "1um", "--format", "json",
        ])
        .assert()
        .success();
    let v: serde_json::Value = serde_json::from_slice(&out.get_output().stdout).unwrap();
    assert_eq!(v["kind"], "height_map");
    assert_eq!(v["rows"], 64);
    assert!(v["roughness"].as_f64().unwrap() > 0.5e-6);
    assert!((v["gradient_to_slope"].as_f64().unwrap() - 2f64.sqrt()).abs() < 1e-12);
    // the same map saved with a UTF-8 byte-order mark (as spreadsheets write): the same
    // answer (issue 39: it was refused, "cannot read \u{feff}0.09471")
    let bom = dir.path().join("bom.csv");
    let unmarked: String = text.lines().skip(1).collect::<Vec<_>>().join("\n");
    std::fs::write(&bom, format!("\u{feff}{unmarked}\n")).unwrap();
    let plain = dir.path().join("plain.csv");
    std::fs::write(&plain, format!("{unmarked}\n")).unwrap();
    let run = |f: &std::path::Path| {
        let out = bin()
            .args([
                "surface",
                f.to_str().unwrap(),
                "--pixel",
                "8um",
                "--z-unit",
                "1um",
            ])
            .args(["--format", "json"])
            .assert()
            .success();
        let mut v: serde_json::Value = serde_json::from_slice(&out.get_output().stdout).unwrap();
        v.as_object_mut().unwrap().remove("file");
        v
    };
    assert_eq!(run(&bom), run(&plain));
    // a map with a missing point: exit 2 naming the place
    let bad = dir.path().join("bad.csv");
    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    // line 5 of the file (after the comment) is the map's row 5: its first value missing
    let row: Vec<&str> = lines[5].split(',').collect();
    lines[5] = std::iter::once("nan")
        .chain(row[1..].iter().copied())
        .collect::<Vec<_>>()
        .join(",");
    std::fs::write(&bad, lines.join("\n")).unwrap();
    let out = bin()
        .args(["surface", bad.to_str().unwrap(), "--pixel", "8um"])
        .assert()
        .code(2);
    let err = String::from_utf8_lossy(&out.get_output().stderr).to_string();
    assert!(err.contains("row 5, column 1"), "{err}");
    // deterministic on the map needs --pixel, and refuses a window the map sets
    let out = bin()
        .args([
            "deterministic",
            "--height-map",
            bad.to_str().unwrap(),
            "--load",
            "1N",
        ])
        .assert()
        .code(2);
    assert!(String::from_utf8_lossy(&out.get_output().stderr).contains("--pixel"));
}

/// The flat contact through the binary: a range of pressures, the JSON's rows with the
/// boundary elements', Persson's and the flat-flat model's numbers, the table's units, and
/// what the flat refuses (exit 2).
#[test]
fn the_flat_contact_over_a_pressure_range() {
    let base = [
        "deterministic",
        "--roughness",
        "1um",
        "--slope",
        "0.2",
        "--modulus",
        "112.1GPa",
        "--hardness",
        "3GPa",
        "--conductivity",
        "16.6W/mK",
        "--window",
        "64um",
        "--grid",
        "64",
        "--seeds",
        "2",
    ];
    let flat: Vec<&str> = base
        .iter()
        .copied()
        .chain(["--radius", "flat", "--pressure", "10MPa:100MPa:log:3"])
        .collect();
    let out = bin()
        .args(&flat)
        .args(["--format", "json"])
        .assert()
        .success();
    let v: serde_json::Value = serde_json::from_slice(&out.get_output().stdout).unwrap();
    assert_eq!(
        (v["command"].as_str(), v["geometry"].as_str()),
        (Some("deterministic"), Some("flat"))
    );
    let rows = v["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 3);
    for r in rows {
        for k in [
            "area_fraction",
            "mean_gap",
            "stiffness",
            "spots_conductance",
            "analogy_conductance",
        ] {
            assert!(r[k]["mean"].as_f64().unwrap() > 0.0, "{k}: {r}");
        }
        for k in [
            "area_fraction",
            "separation",
            "stiffness",
            "contact_conductance",
        ] {
            assert!(
                r["persson"][k]["mean"].as_f64().unwrap() > 0.0,
                "persson {k}"
            );
        }
        assert!(r["model"]["plastic_conductance"].as_f64().unwrap() > 0.0);
    }
    // the plot: A/A0 and u/h_rms by the three routes, and its data as CSV
    let dir = tempfile::tempdir().unwrap();
    let (svg, csv) = (dir.path().join("flat.svg"), dir.path().join("flat.csv"));
    for f in [&svg, &csv] {
        bin()
            .args(&flat)
            .args(["--plot", f.to_str().unwrap()])
            .assert()
            .success();
    }
    assert!(std::fs::read_to_string(&svg).unwrap().contains("<svg"));
    let data = std::fs::read_to_string(&csv).unwrap();
    assert!(
        data.contains("Persson") && data.contains("flat-flat model"),
        "{data}"
    );
    let out = bin().args(&flat).assert().success();
    let table = String::from_utf8_lossy(&out.get_output().stdout).to_string();
    assert!(
        table.contains("p [MPa]") && table.contains("W/(m^2 K)"),
        "{table}"
    );
    // the sphere's plots are not the flat's; a sphere's radius with pressures is refused
    for (extra, want) in [
        (
            &["--radius", "flat", "--pressure", "10MPa", "--plot", "x.svg"][..],
            "--plot",
        ),
        (
            &[
                "--radius",
                "flat",
                "--pressure",
                "1MPa:10MPa:log:2",
                "--profile",
                "x.csv",
            ][..],
            "--profile",
        ),
        (
            &["--radius", "25mm", "--pressure", "1MPa:10MPa:log:2"][..],
            "--radius",
        ),
        (&["--radius", "flat", "--pressure", "3GPa"][..], "hardness"),
        (
            &["--radius", "flat", "--pressure", "1MPa:10MPa:log:101"][..],
            "1 to 100",
        ),
        (&["--radius", "flat"][..], "--pressure"),
    ] {
        let out = bin().args(base).args(extra).assert().code(2);
        let err = String::from_utf8_lossy(&out.get_output().stderr).to_string();
        assert!(
            err.contains(want) && !err.contains("panicked"),
            "{extra:?}: {err}"
        );
    }
}
