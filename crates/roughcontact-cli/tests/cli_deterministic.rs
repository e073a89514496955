//! `roughcontact deterministic` through the real binary: the JSON keys the issue names,
//! the comparison plot, bad input (exit 2).

mod common;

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
