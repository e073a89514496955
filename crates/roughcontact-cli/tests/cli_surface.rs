//! `roughcontact surface`: a trace file in, sigma and m out; bad traces exit with code 2.

mod common;

use common::bin;

fn sine_csv(n: usize, header: &str) -> String {
    // 0.25 um spacing (in mm), a 1 um sine of 50 um wavelength (in um)
    let mut s = format!("{header}\n");
    for i in 0..n {
        let x = i as f64 * 0.25e-3;
        s.push_str(&format!(
            "{x},{}\n",
            (2.0 * std::f64::consts::PI * x / 0.05).sin()
        ));
    }
    s
}

#[test]
fn a_trace_gives_the_parameter_keys_of_a_case() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("t.csv");
    std::fs::write(&path, sine_csv(4001, "x [mm],z [um]")).unwrap();
    let out = bin()
        .args(["surface", path.to_str().unwrap(), "--format", "json"])
        .assert()
        .success();
    let v: serde_json::Value = serde_json::from_slice(&out.get_output().stdout).unwrap();
    // the parameter table's own keys, so the output can feed a case
    for key in [
        "roughness",
        "slope",
        "ra",
        "skewness",
        "kurtosis",
        "sampling_interval",
        "points",
        "warnings",
    ] {
        assert!(!v[key].is_null(), "{key}");
    }
    let rq = v["roughness"].as_f64().unwrap();
    assert!((rq / (1e-6 / 2f64.sqrt()) - 1.0).abs() < 2e-3, "{rq}");
    // units by flags instead of the header: the same answer
    let bare = dir.path().join("b.csv");
    std::fs::write(&bare, sine_csv(4001, "x,z")).unwrap();
    let out = bin()
        .args([
            "surface",
            bare.to_str().unwrap(),
            "--x-unit",
            "1mm",
            "--z-unit",
            "1um",
            "--format",
            "json",
        ])
        .assert()
        .success();
    let w: serde_json::Value = serde_json::from_slice(&out.get_output().stdout).unwrap();
    assert_eq!(v["roughness"], w["roughness"]);
    // a readable table
    let out = bin()
        .args(["surface", path.to_str().unwrap()])
        .assert()
        .success();
    let text = String::from_utf8_lossy(&out.get_output().stdout).to_string();
    assert!(
        text.contains("roughness Rq (sigma)") && text.contains("RMS slope"),
        "{text}"
    );
}

#[test]
fn bad_traces_and_options_exit_with_code_2() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("t.csv");
    std::fs::write(&path, sine_csv(4001, "x [mm],z [um]")).unwrap();
    let short = dir.path().join("s.csv");
    std::fs::write(&short, sine_csv(100, "x [mm],z [um]")).unwrap();
    let nan = dir.path().join("n.csv");
    std::fs::write(
        &nan,
        sine_csv(400, "x [mm],z [um]").replacen("\n0.001,", "\n0.001,nan\n0.00099,", 1),
    )
    .unwrap();
    for (file, extra, needle) in [
        (&short, vec![], "at least 256"),
        (&path, vec!["--cutoff", "1mm"], "--cutoff = "),
        (&path, vec!["--cutoff", "-1mm"], "cutoff"),
        (&path, vec!["--form", "spline"], "form"),
        (&path, vec!["--form-degree", "11"], "--form-degree"),
        (&path, vec!["--x-unit", "1um"], "--x-unit"),
    ] {
        let mut args = vec!["surface", file.to_str().unwrap()];
        args.extend(extra);
        let out = bin().args(&args).assert().code(2);
        let e = String::from_utf8_lossy(&out.get_output().stderr).to_string();
        assert!(
            e.contains(needle) && !e.contains("panicked"),
            "{args:?}: {e}"
        );
    }
    let out = bin()
        .args(["surface", nan.to_str().unwrap()])
        .assert()
        .code(2);
    let e = String::from_utf8_lossy(&out.get_output().stderr).to_string();
    assert!(
        e.contains("finite") || e.contains("not a number") || e.contains("increase"),
        "{e}"
    );
}
