//! `roughcontact uncertainty` through the real binary: the JSON keys the issue names, the
//! charts, an interrupted run resumed to the same answer, and bad requests (exit 2).

use crate::common;

use common::bin;

const TABLE1: &str = "../../examples/table1.toml";

fn base() -> Vec<String> {
    [
        "uncertainty",
        TABLE1,
        "--conductivity",
        "16.6W/mK",
        "--vary",
        "roughness=10%",
        "--vary",
        "slope=normal:0.107:0.015",
        "--vary",
        "vickers_c1=uniform:5GPa:7GPa",
        "--samples",
        "128",
        "--format",
        "json",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect()
}

fn json(args: &[String]) -> serde_json::Value {
    let out = bin().args(args).assert().success();
    serde_json::from_slice(&out.get_output().stdout).unwrap()
}

#[test]
fn table1_json_has_the_statistics_and_indices() {
    let dir = tempfile::tempdir().unwrap();
    let mut args = base();
    let (t, h) = (dir.path().join("t.svg"), dir.path().join("h.csv"));
    args.extend(
        [
            "--sensitivity",
            "sobol",
            "--tornado",
            t.to_str().unwrap(),
            "--histogram",
            h.to_str().unwrap(),
        ]
        .map(String::from),
    );
    let v = json(&args);
    assert_eq!(v["samples"], 128);
    assert_eq!(v["evaluations"], 128 * 5);
    assert_eq!(v["failed"]["count"], 0);
    let rj = &v["outputs"]["joint_resistance"];
    for k in ["mean", "std", "p05", "p50", "p95", "count"] {
        assert!(rj[k].is_number(), "{k}: {rj}");
    }
    for k in ["mean", "std", "p05", "p50", "p95"] {
        assert!(rj["mc_error"][k].as_f64().unwrap() > 0.0, "{k}");
    }
    for input in ["roughness", "slope", "vickers_c1"] {
        let i = &v["sensitivity"]["joint_resistance"][input];
        assert!(
            i["first_order"].is_number() && i["total"].is_number(),
            "{input}"
        );
    }
    assert!(std::fs::read_to_string(&t).unwrap().contains("<svg"));
    let csv = std::fs::read_to_string(&h).unwrap();
    assert!(csv.lines().count() > 40, "{csv}");
}

#[test]
fn an_interrupted_run_resumes_to_the_same_answer() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("s.jsonl");
    let p = path.to_str().unwrap().to_string();
    let mut args = base();
    args.extend(["--samples-output".to_string(), p.clone()]);
    let whole = json(&args);
    let text = std::fs::read_to_string(&path).unwrap();
    // the run's header, then one line per row
    assert_eq!(text.lines().count(), 1 + 128);
    // keep the header, 50 complete rows and half of the next, as a kill would
    let lines: Vec<&str> = text.lines().collect();
    let mut cut = lines[..51].join("\n");
    cut.push('\n');
    cut.push_str(&lines[51][..lines[51].len() / 2]);
    std::fs::write(&path, &cut).unwrap();
    // without --resume or --overwrite an existing file is refused
    bin().args(&args).assert().code(2);
    let mut resumed_args = args.clone();
    resumed_args.push("--resume".into());
    let resumed = json(&resumed_args);
    assert_eq!(resumed, whole);
    assert_eq!(
        std::fs::read_to_string(&path).unwrap().lines().count(),
        1 + 128
    );
    // a file of another run (another seed) is refused untouched
    let before = std::fs::read_to_string(&path).unwrap();
    let mut other = resumed_args.clone();
    other.extend(["--seed".to_string(), "9".to_string()]);
    let out = bin().args(&other).assert().code(2);
    let err = String::from_utf8_lossy(&out.get_output().stderr).to_string();
    assert!(err.contains("another run"), "{err}");
    assert_eq!(std::fs::read_to_string(&path).unwrap(), before);
}

#[test]
fn bad_requests_exit_2_with_a_message() {
    let cases: [(&[&str], &str); 9] = [
        (&["--vary", "roughnes=10%"], "these can"),
        (&["--vary", "roughness"], "KEY=DIST"),
        (&["--vary", "load=uniform:-2N:-1N"], "cannot be truncated"),
        (
            &["--vary", "modulus=normal:100GPa:-1GPa"],
            "standard deviation",
        ),
        (&["--vary", "roughness=5%"], "varied twice"),
        (&["--samples", "8"], "--samples"),
        (&["--percentiles", "5,150"], "percentiles"),
        (&["--input-correlation", "roughness,slope=2"], "(-1, 1)"),
        (&["--vary", "grid_points=10%"], "these can"),
    ];
    for (extra, want) in cases {
        let mut args = base();
        args.extend(extra.iter().map(|s| s.to_string()));
        let out = bin().args(&args).assert().code(2);
        let err = String::from_utf8_lossy(&out.get_output().stderr).to_string();
        assert!(err.contains(want), "{extra:?}: {err}");
        assert!(!err.contains("panicked"), "{err}");
    }
    // tornado without sensitivity
    let mut args = base();
    args.extend(["--tornado".into(), "/tmp/never.svg".into()]);
    let out = bin().args(&args).assert().code(2);
    assert!(String::from_utf8_lossy(&out.get_output().stderr).contains("--sensitivity"));
}

#[test]
fn a_study_file_equals_the_same_study_in_flags() {
    let file = json(
        &[
            "uncertainty",
            "../../examples/table1-uncertainty.toml",
            "--samples",
            "64",
            "--format",
            "json",
        ]
        .map(String::from),
    );
    let flags = json(
        &[
            "uncertainty",
            TABLE1,
            "--conductivity",
            "16.6W/mK",
            "--vary",
            "roughness=10%",
            "--vary",
            "slope=normal:0.107:0.015",
            "--vary",
            "vickers_c1=uniform:5GPa:7GPa",
            "--vary",
            "conductivity=lognormal:16.6W/mK:7%",
            "--input-correlation",
            "roughness,slope=0.5",
            "--samples",
            "64",
            "--format",
            "json",
        ]
        .map(String::from),
    );
    assert_eq!(file["outputs"], flags["outputs"]);
    assert_eq!(file["correlations"][0]["value"], 0.5);
    // a flag replaces the file's entry of the same key
    let replaced = json(
        &[
            "uncertainty",
            "../../examples/table1-uncertainty.toml",
            "--vary",
            "roughness=1%",
            "--samples",
            "64",
            "--format",
            "json",
        ]
        .map(String::from),
    );
    let sd = |v: &serde_json::Value| {
        v["inputs"]
            .as_array()
            .unwrap()
            .iter()
            .find(|i| i["name"] == "roughness")
            .unwrap()["distribution"]["std"]
            .as_f64()
            .unwrap()
    };
    assert!((sd(&replaced) / 1.41e-8 - 1.0).abs() < 1e-9);
    assert_eq!(replaced["inputs"].as_array().unwrap().len(), 4);
    // other commands read the case and ignore the study
    bin()
        .args(["thermal", "../../examples/table1-uncertainty.toml"])
        .assert()
        .success();
}

#[test]
fn the_models_correlation_choice_is_not_the_inputs_correlation() {
    // --correlation is the approximate model's choice (a parameter of the table); the
    // study's correlations are --input-correlation / [input_correlation]
    let v = json(
        &[
            "uncertainty",
            "../../examples/table1-uncertainty.toml",
            "--model",
            "approx",
            "--correlation",
            "improved",
            "--samples",
            "16",
            "--format",
            "json",
        ]
        .map(String::from),
    );
    assert_eq!(v["correlations"][0]["value"], 0.5);
    assert_eq!(v["failed"]["count"], 0);
}
