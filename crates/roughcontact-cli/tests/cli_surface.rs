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

#[test]
fn measured_surfaces_feed_any_command_and_say_where_they_came_from() {
    let dir = tempfile::tempdir().unwrap();
    let t1 = dir.path().join("t1.csv");
    std::fs::write(&t1, sine_csv(4001, "x [mm],z [um]")).unwrap();
    let t2 = dir.path().join("t2.csv");
    std::fs::write(&t2, sine_csv(2001, "x [mm],z [um]")).unwrap();
    let surface = |p: &std::path::Path| -> serde_json::Value {
        let out = bin()
            .args(["surface", p.to_str().unwrap(), "--format", "json"])
            .assert()
            .success();
        serde_json::from_slice(&out.get_output().stdout).unwrap()
    };
    let (s1, s2) = (surface(&t1), surface(&t2));
    let f = |v: &serde_json::Value, k: &str| v[k].as_f64().unwrap();
    // a case file naming the traces relative to itself
    let case = dir.path().join("case.toml");
    std::fs::write(
        &case,
        "load = \"50N\"\nradius = \"25mm\"\nmodulus = \"112.1GPa\"\nvickers_c1 = \"6.27GPa\"\n\
         vickers_c2 = -0.15\nconductivity = 16.6\nbody_radius = \"12.5mm\"\n\
         [body1]\nsurface = \"t1.csv\"\n[body2]\nsurface = \"t2.csv\"\n",
    )
    .unwrap();
    for command in ["hertz", "solve", "thermal"] {
        let out = bin()
            .args([command, case.to_str().unwrap(), "--format", "json"])
            .assert()
            .success();
        let v: serde_json::Value = serde_json::from_slice(&out.get_output().stdout).unwrap();
        let input = if command == "thermal" {
            &v["mechanics"]["input"]
        } else {
            &v["input"]
        };
        // Eq. 1 of the two traces' values, each as `surface` gives it
        let sigma = f(&s1, "roughness").hypot(f(&s2, "roughness"));
        let m = f(&s1, "slope").hypot(f(&s2, "slope"));
        assert!(
            (f(input, "roughness") / sigma - 1.0).abs() < 1e-12,
            "{command}"
        );
        if command != "hertz" {
            assert!((f(input, "slope") / m - 1.0).abs() < 1e-12, "{command}");
        }
        let surfaces = input["surfaces"].as_array().expect("the origins");
        assert_eq!(surfaces.len(), 2);
        assert_eq!(surfaces[0]["file"], "t1.csv");
        assert_eq!(surfaces[1]["body"], 2);
        assert_eq!(surfaces[0]["trace"]["points"], 4001);
    }
    // the same by flags, with the table naming the files
    let out = bin()
        .args([
            "solve",
            "--load",
            "50N",
            "--radius",
            "25mm",
            "--modulus",
            "112.1GPa",
            "--hardness",
            "3GPa",
            "--surface1",
            t1.to_str().unwrap(),
            "--surface2",
            t2.to_str().unwrap(),
        ])
        .assert()
        .success();
    let table = String::from_utf8_lossy(&out.get_output().stdout).to_string();
    assert!(
        table.contains("body 1 measured (trace)") && table.contains("t2.csv"),
        "{table}"
    );
    // a surface beside a roughness: a conflict (2); a missing file: an I/O error (1)
    let out = bin()
        .args(["solve", case.to_str().unwrap(), "--roughness1", "1um"])
        .assert()
        .code(2);
    let e = String::from_utf8_lossy(&out.get_output().stderr).to_string();
    assert!(
        e.contains("--surface1") && e.contains("--roughness1"),
        "{e}"
    );
    let out = bin()
        .args([
            "solve",
            case.to_str().unwrap(),
            "--surface2",
            "/no/such/trace.csv",
        ])
        .assert()
        .code(1);
    let e = String::from_utf8_lossy(&out.get_output().stderr).to_string();
    assert!(e.contains("/no/such/trace.csv"), "{e}");
    // a bad trace: the key and the line
    let bad = dir.path().join("bad.csv");
    std::fs::write(&bad, "x [mm],z [um]\n0,1\n1,nan\n").unwrap();
    let out = bin()
        .args([
            "solve",
            case.to_str().unwrap(),
            "--surface2",
            bad.to_str().unwrap(),
        ])
        .assert()
        .code(2);
    let e = String::from_utf8_lossy(&out.get_output().stderr).to_string();
    assert!(e.contains("--surface2") && !e.contains("panicked"), "{e}");
}
