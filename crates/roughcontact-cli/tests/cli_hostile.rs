//! The hostile-input campaign (issue 19) through the real binary: one test per kind of
//! misbehaviour it found, each checking the clean answer or the clean refusal (exit code,
//! a message naming the flag as written, no panic, no NaN, no lost file).
//!
//! Kinds 8 and 9 (data rows, sweep resume) are also covered in depth by `cli_thermal.rs`
//! (`validate` rows) and `cli_sweep.rs` (`resume_refuses_...`, the kill -9 test); kind 14
//! is Python's (`crates/roughcontact-py/tests/test_hostile.py`).

use crate::common;
use common::{bin, json, refused_with, table1};

use std::io::Write;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// `args` on the Table 1 case file.
fn on_table1<'a>(command: &'a str, extra: &[&'a str], t1: &'a str) -> Vec<&'a str> {
    let mut v = vec![command, t1];
    v.extend_from_slice(extra);
    v
}

/// A clean stdout: no NaN or inf printed as an answer.
fn assert_finite_output(args: &[&str]) -> String {
    let out = bin().args(args).assert().success();
    let text = String::from_utf8_lossy(&out.get_output().stdout).to_string();
    let lower = text.to_lowercase();
    assert!(
        !lower.contains("nan") && !lower.contains(" inf"),
        "{args:?}: {text}"
    );
    text
}

#[test]
fn kind01_non_ascii_text_is_refused_not_a_panic() {
    let t1 = table1();
    for (flag, value) in [
        ("--load", "５０N"),
        ("--radius", "😀"),
        ("--modulus", "112,1GPa"),
        ("--load", "50Ｎ"),
        ("--load", "\u{200b}50N"),
    ] {
        refused_with(&on_table1("solve", &[flag, value], &t1), 2, flag);
    }
    // the micro sign is a unit prefix like u
    assert_eq!(
        json(&on_table1("solve", &["--roughness", "1.41µm"], &t1))["max_pressure"],
        json(&on_table1("solve", &["--roughness", "1.41um"], &t1))["max_pressure"]
    );
    // in a TOML value and in a range
    let dir = tempfile::tempdir().unwrap();
    let case = dir.path().join("case.toml");
    std::fs::write(
        &case,
        std::fs::read_to_string(&t1)
            .unwrap()
            .replace("load = \"50N\"", "load = \"５０N\""),
    )
    .unwrap();
    let text = std::fs::read_to_string(&case).unwrap();
    assert!(
        text.contains("５０N"),
        "the example's load line changed: {text}"
    );
    refused_with(&["solve", case.to_str().unwrap()], 2, "load");
    refused_with(
        &on_table1("sweep", &["--load", "1N:５N:log:3"], &t1),
        2,
        "--load",
    );
}

#[test]
fn kind02_exponent_overflow_is_refused_not_a_silent_value() {
    let hertz = |load: &str, modulus: &str| {
        vec![
            "hertz".to_string(),
            "--load".into(),
            load.into(),
            "--radius".into(),
            "25mm".into(),
            "--modulus".into(),
            modulus.into(),
        ]
    };
    for (load, modulus, needle) in [
        ("1e99999999999N", "112GPa", "load = inf"),
        ("50N", "1e2147483647GPa", "modulus = inf"),
        ("1e-99999999999N", "112GPa", "load = 0"),
        ("50N", "1e-2147483648GPa", "modulus = 0"),
    ] {
        let a = hertz(load, modulus);
        let a: Vec<&str> = a.iter().map(String::as_str).collect();
        refused_with(&a, 2, needle);
    }
}

#[test]
fn kind03_solver_overflow_is_refused_naming_the_load() {
    let t1 = table1();
    // overflows a derived quantity (a_Hz): refused as input, naming the load
    refused_with(
        &on_table1("solve", &["--load", "1.7e308"], &t1),
        2,
        "--load",
    );
    // finite derived quantities, but far outside the model's range: the solver says so
    // (exit 3, the reason and what to try), never a panic
    for load in ["1e300N", "1e-300N"] {
        refused_with(
            &on_table1("solve", &["--load", load], &t1),
            3,
            "solver did not converge",
        );
    }
}

#[test]
fn kind04_improved_correlation_never_sees_nan() {
    let t1 = table1();
    refused_with(
        &on_table1(
            "solve",
            &[
                "--model",
                "approx",
                "--correlation",
                "improved",
                "--load",
                "1e-320",
            ],
            &t1,
        ),
        2,
        "--load",
    );
    // and a valid extreme case answers with finite numbers
    assert_finite_output(&on_table1(
        "solve",
        &[
            "--model",
            "approx",
            "--correlation",
            "improved",
            "--load",
            "1mN",
        ],
        &t1,
    ));
}

#[test]
fn kind05_merging_microcontacts_give_finite_answers_and_a_warning() {
    let t1 = table1();
    let args = on_table1(
        "thermal",
        &[
            "--conductivity",
            "16.6W/mK",
            "--conductance-law",
            "exact",
            "--hardness",
            "1GPa",
            "--load",
            "10kN",
        ],
        &t1,
    );
    let out = bin().args(&args).assert().success();
    let e = String::from_utf8_lossy(&out.get_output().stderr).to_string();
    assert!(e.contains("warning: A_r/A_a"), "{e}");
    assert_finite_output(&args);
    let v = json(&args);
    assert!(v["joint_resistance"].as_f64().unwrap().is_finite(), "{v}");
    // a load range: every row has finite numbers or its error
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("r.csv");
    let mut range = args.clone();
    let at = range.iter().position(|a| *a == "10kN").unwrap();
    range[at] = "1kN:1MN:log:7";
    range.extend(["-o", csv.to_str().unwrap()]);
    let code = bin().args(&range).output().unwrap().status.code();
    assert!(matches!(code, Some(0) | Some(3)), "{code:?}");
    let text = std::fs::read_to_string(&csv).unwrap();
    let header: Vec<&str> = text.lines().next().unwrap().split(',').collect();
    let error_col = header
        .iter()
        .position(|h| h.starts_with("error"))
        .expect("an error column");
    for row in text.lines().skip(1) {
        let cells: Vec<&str> = row.split(',').collect();
        let has_error = !cells[error_col].is_empty();
        let has_nan = cells.iter().any(|c| c.eq_ignore_ascii_case("nan"));
        assert!(!has_nan, "NaN in {row}");
        let joint = header
            .iter()
            .position(|h| h.starts_with("joint_resistance"))
            .unwrap();
        assert!(
            has_error || !cells[joint].is_empty(),
            "a row without R_j or error: {row}"
        );
    }
}

#[test]
fn kind06_derived_quantities_out_of_range_are_refused() {
    refused_with(
        &[
            "hertz",
            "--load",
            "1e-320",
            "--radius",
            "25mm",
            "--modulus",
            "112GPa",
        ],
        2,
        "a_Hz = 0",
    );
    let t1 = table1();
    refused_with(
        &on_table1("thermal", &["--conductivity", "1e-320"], &t1),
        2,
        "--conductivity",
    );
    refused_with(
        &[
            "thermal",
            &t1,
            "--conductivity1",
            "1e-320",
            "--conductivity2",
            "16",
        ],
        2,
        "--conductivity1",
    );
}

#[test]
fn kind07_the_parameter_the_user_gave_is_named() {
    let t1 = table1();
    refused_with(
        &on_table1(
            "solve",
            &["--model", "approx", "--body-radius", "1e-300"],
            &t1,
        ),
        2,
        "--body-radius",
    );
    refused_with(
        &on_table1(
            "solve",
            &[
                "--modulus1",
                "1e-320",
                "--poisson1",
                "0.3",
                "--modulus2",
                "100GPa",
                "--poisson2",
                "0.3",
            ],
            &t1,
        ),
        2,
        "--modulus1",
    );
}

#[test]
fn kind08_validate_refuses_nonsense_rows_by_line_and_column() {
    let data =
        std::fs::read_to_string(common::repo("data/conforming-vacuum-hegazy1985.csv")).unwrap();
    let header: Vec<&str> = data.lines().next().unwrap().split(',').collect();
    let at = header
        .iter()
        .position(|h| *h == "h_measured_W_m2K")
        .unwrap();
    let dir = tempfile::tempdir().unwrap();
    for bad in ["0", "NaN", "-1", "inf"] {
        let mut lines: Vec<String> = data.lines().map(str::to_string).collect();
        let mut cells: Vec<String> = lines[5].split(',').map(str::to_string).collect();
        cells[at] = bad.into();
        lines[5] = cells.join(",");
        let path = dir.path().join("bad.csv");
        std::fs::write(&path, lines.join("\n")).unwrap();
        refused_with(
            &["validate", "conforming", path.to_str().unwrap()],
            2,
            "line 6, column h_measured_W_m2K",
        );
    }
}

#[test]
fn kind09_resume_refuses_another_sweeps_rows() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("s.csv");
    let sweep = |alpha: &str, resume: bool| {
        let mut c = bin();
        c.args([
            "sweep",
            "--alpha",
            alpha,
            "--tau",
            "100",
            "--modulus-to-hardness",
            "30",
        ])
        .args(["-o", path.to_str().unwrap()]);
        if resume {
            c.arg("--resume");
        }
        c
    };
    sweep("0.1,1", false).assert().success();
    let before = std::fs::read_to_string(&path).unwrap();
    let out = sweep("0.3,3", true).assert().code(2);
    let e = String::from_utf8_lossy(&out.get_output().stderr).to_string();
    assert!(e.contains("another sweep"), "{e}");
    assert_eq!(std::fs::read_to_string(&path).unwrap(), before);
    // a garbage row counts as nothing
    std::fs::write(
        &path,
        format!("{}\n1,garbage,NaN\n", before.lines().next().unwrap()),
    )
    .unwrap();
    sweep("0.1,1", true).assert().code(2);
}

#[test]
fn kind10_requests_beyond_the_limits_are_refused_before_allocating() {
    refused_with(
        &[
            "sweep",
            "--alpha",
            "1:2:log:1000000",
            "--tau",
            "1:2:log:1000000",
            "--modulus-to-hardness",
            "1:2:log:1000000",
        ],
        2,
        "ROUGHCONTACT_MAX_SWEEP_CASES",
    );
    let t1 = table1();
    refused_with(
        &on_table1("solve", &["--grid-points", "20000"], &t1),
        2,
        "ROUGHCONTACT_MAX_GRID_POINTS",
    );
    refused_with(
        &on_table1(
            "thermal",
            &["--conductivity", "16", "--load", "1N:2N:log:100000000"],
            &t1,
        ),
        2,
        "--load",
    );
    // the environment sets the limits (here lower, so that the test stays cheap)
    let out = bin()
        .env("ROUGHCONTACT_MAX_GRID_POINTS", "100")
        .args(on_table1("solve", &["--grid-points", "200"], &t1))
        .assert()
        .code(2);
    let e = String::from_utf8_lossy(&out.get_output().stderr).to_string();
    assert!(e.contains("from 16 to 100"), "{e}");
    bin()
        .env("ROUGHCONTACT_MAX_SWEEP_CASES", "2")
        .args([
            "sweep",
            "--alpha",
            "1,2,3",
            "--tau",
            "100",
            "--modulus-to-hardness",
            "30",
        ])
        .assert()
        .code(2);
}

#[test]
fn kind11_stdout_errors_are_reported_plainly() {
    let t1 = table1();
    let exe = || Command::new(assert_cmd::cargo::cargo_bin("roughcontact"));
    let full = || {
        std::fs::OpenOptions::new()
            .write(true)
            .open("/dev/full")
            .unwrap()
    };
    let out = exe().args(["solve", &t1]).stdout(full()).output().unwrap();
    assert_eq!(out.status.code(), Some(1));
    let e = String::from_utf8_lossy(&out.stderr).to_string();
    assert!(e.contains("cannot write to stdout"), "{e}");
    assert!(!e.contains("internal error"), "{e}");
    // help and version too (issue 39: `--help > /dev/full` exited 0)
    for args in [vec!["--help"], vec!["--version"], vec!["solve", "--help"]] {
        let out = exe().args(&args).stdout(full()).output().unwrap();
        assert_eq!(out.status.code(), Some(1), "{args:?}");
        let e = String::from_utf8_lossy(&out.stderr).to_string();
        assert!(e.contains("cannot write to stdout"), "{args:?}: {e}");
    }
    assert!(exe().arg("--help").output().unwrap().status.success());
    // a closed pipe (the reader went away): quiet, no message
    for args in [
        vec!["solve", t1.as_str()],
        vec![
            "sweep",
            "--alpha",
            "0.1:10:log:40",
            "--tau",
            "100",
            "--modulus-to-hardness",
            "30",
        ],
    ] {
        let mut child = exe()
            .args(&args)
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        drop(child.stdout.take());
        let out = child.wait_with_output().unwrap();
        let e = String::from_utf8_lossy(&out.stderr).to_string();
        assert!(e.is_empty(), "{args:?}: {e}");
        assert!(
            matches!(out.status.code(), Some(0) | Some(1)),
            "{:?}",
            out.status
        );
    }
    // a full stderr never aborts the run
    let out = exe()
        .args(["solve", "/nonexistent.toml"])
        .stderr(full())
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
}

#[test]
fn kind12_unreadable_input_files_exit_1_and_are_bounded() {
    let dir = tempfile::tempdir().unwrap();
    let big = dir.path().join("big.toml");
    let mut f = std::fs::File::create(&big).unwrap();
    f.write_all(&vec![b'#'; 2 << 20]).unwrap();
    for path in [
        "/nonexistent/case.toml",
        dir.path().to_str().unwrap(),
        "/dev/zero",
        big.to_str().unwrap(),
    ] {
        refused_with(&["solve", path], 1, "cannot read case file");
    }
    refused_with(
        &["validate", "thermal", "/dev/zero"],
        1,
        "cannot read data file",
    );
}

#[test]
fn kind13_a_fifo_is_refused_at_once() {
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("case.toml");
    let made = Command::new("mkfifo").arg(&fifo).status().unwrap();
    assert!(made.success());
    let start = Instant::now();
    refused_with(&["solve", fifo.to_str().unwrap()], 1, "not a regular file");
    assert!(
        start.elapsed() < Duration::from_secs(30),
        "blocked on the FIFO"
    );
}

#[test]
fn kind15_impossible_areas_are_warned() {
    let v = json(&[
        "solve",
        "--asperity-model",
        "elastic",
        "--load",
        "10MN",
        "--radius",
        "10mm",
        "--modulus",
        "112GPa",
        "--roughness",
        "1.41um",
        "--slope",
        "0.107",
        "--summit-radius",
        "10um",
        "--summit-density",
        "1e10",
    ]);
    let codes: Vec<&str> = v["diagnostics"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(|d| d["code"].as_str())
        .collect();
    assert!(codes.contains(&"real_area_ratio"), "{v}");
}

#[test]
fn kind16_infinity_is_a_flat_radius() {
    let t1 = table1();
    let a = json(&on_table1(
        "solve",
        &["--radius1", "25mm", "--radius2", "infinity"],
        &t1,
    ));
    let b = json(&on_table1(
        "solve",
        &["--radius1", "25mm", "--radius2", "flat"],
        &t1,
    ));
    assert_eq!(a["max_pressure"], b["max_pressure"]);
}

#[test]
fn kind17_messages_name_the_flag() {
    let t1 = table1();
    refused_with(
        &on_table1("solve", &["--grid-points", "-1"], &t1),
        2,
        "--grid-points",
    );
    use std::os::unix::ffi::OsStrExt;
    let out = bin()
        .arg("solve")
        .arg(&t1)
        .arg("--load")
        .arg(std::ffi::OsStr::from_bytes(b"5\xff0N"))
        .assert()
        .code(2);
    let e = String::from_utf8_lossy(&out.get_output().stderr).to_string();
    assert!(e.contains("--load"), "{e}");
}

#[test]
fn kind18_smaller_cli_defects() {
    // --list needs no --out
    let out = bin().args(["figures", "--list"]).assert().success();
    assert!(String::from_utf8_lossy(&out.get_output().stdout).contains("fig05"));
    // --only '' selects nothing and is refused
    refused_with(&["figures", "--only", "", "--out", "/tmp/x"], 2, "--only");
    // figures from outside the repository: the data ship in the binary
    let dir = tempfile::tempdir().unwrap();
    bin()
        .current_dir(dir.path())
        .args(["figures", "--out", "figs", "--only", "thermal-validation"])
        .assert()
        .success();
    assert!(dir.path().join("figs/thermal-validation.csv").exists());
    // thermal load ranges refuse to overwrite, like sweep
    let t1 = table1();
    let csv = dir.path().join("r.csv");
    std::fs::write(&csv, "keep me\n").unwrap();
    let range = |extra: &[&str]| {
        let mut a = vec![
            "thermal",
            t1.as_str(),
            "--conductivity",
            "16",
            "--load",
            "10N:100N:log:3",
            "-o",
            csv.to_str().unwrap(),
        ];
        a.extend_from_slice(extra);
        a.into_iter().map(str::to_string).collect::<Vec<_>>()
    };
    let a = range(&[]);
    let a: Vec<&str> = a.iter().map(String::as_str).collect();
    refused_with(&a, 2, "--overwrite");
    assert_eq!(std::fs::read_to_string(&csv).unwrap(), "keep me\n");
    let a = range(&["--overwrite"]);
    let a: Vec<&str> = a.iter().map(String::as_str).collect();
    bin().args(&a).assert().success();
    assert!(std::fs::read_to_string(&csv).unwrap().lines().count() == 4);
    // a flag overrides the file key by key
    let v = json(&on_table1("solve", &["--vickers-c1", "7GPa"], &t1));
    assert!(v["max_pressure"].as_f64().unwrap().is_finite());
}
