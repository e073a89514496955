//! `roughcontact sweep` and `roughcontact fit` through the real binary, including a sweep
//! killed with SIGKILL and resumed.

use crate::common;
use common::bin;

use std::io::Write;
use std::process::Stdio;
use std::time::{Duration, Instant};

use serde_json::Value;

fn sorted_rows(text: &str) -> Vec<String> {
    let mut rows: Vec<String> = text.lines().skip(1).map(str::to_string).collect();
    rows.sort();
    rows
}

#[test]
fn dimensionless_sweep_rows_and_columns() {
    let out = bin()
        .args([
            "sweep",
            "--alpha",
            "0.01,1,100",
            "--tau",
            "50:80000:log:2",
            "--modulus-to-hardness",
            "30",
        ])
        .assert()
        .success();
    let text = String::from_utf8_lossy(&out.get_output().stdout).to_string();
    let header = text.lines().next().unwrap();
    for col in [
        "alpha",
        "tau",
        "modulus_to_hardness",
        "max_pressure_ratio",
        "macrocontact_radius_ratio",
        "gamma",
        "iterations",
        "eq24_error",
        "eq26_error",
        "improved_max_pressure_error",
    ] {
        assert!(header.split(',').any(|c| c == col), "{col}");
    }
    let rows = sorted_rows(&text);
    assert_eq!(rows.len(), 6);
    // The planned groups are reported exactly.
    assert!(
        rows.iter().any(|r| r.starts_with("0,0.01,50,30,")),
        "{rows:?}"
    );
    // JSON lines: one object per case.
    let out = bin()
        .args([
            "sweep",
            "--alpha",
            "0.1,1",
            "--tau",
            "100",
            "--modulus-to-hardness",
            "30",
            "--format",
            "jsonl",
        ])
        .assert()
        .success();
    let lines: Vec<Value> = String::from_utf8_lossy(&out.get_output().stdout)
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), 2);
    assert!(lines
        .iter()
        .all(|v| v["max_pressure_ratio"].is_f64() && v["error"].is_null()));
}

#[test]
fn load_sweep_over_a_case() {
    let case = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/table1.toml");
    let out = bin()
        .args(["sweep", case.to_str().unwrap(), "--load", "10N:1kN:log:3"])
        .assert()
        .success();
    let text = String::from_utf8_lossy(&out.get_output().stdout).to_string();
    let rows = sorted_rows(&text);
    assert_eq!(rows.len(), 3);
    assert!(rows[0].contains(",10,") || rows.iter().any(|r| r.split(',').nth(5) == Some("10")));
}

/// A load sweep with the elastic-plastic law: each row is `solve`'s answer at its load.
#[test]
fn load_sweep_with_the_elastoplastic_law_is_solve_at_each_load() {
    let case = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/table1.toml");
    let law = [
        "--asperity-model",
        "elastoplastic",
        "--summit-radius",
        "20um",
        "--summit-density",
        "2000/mm^2",
    ];
    let out = bin()
        .args([
            "sweep",
            case.to_str().unwrap(),
            "--load",
            "10N:100N:log:2",
            "--format",
            "jsonl",
        ])
        .args(law)
        .assert()
        .success();
    let text = String::from_utf8_lossy(&out.get_output().stdout).to_string();
    let mut rows: Vec<Value> = text
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    rows.sort_by_key(|r| r["case"].as_u64());
    for (row, load) in rows.iter().zip(["10N", "100N"]) {
        let solved = bin()
            .args([
                "solve",
                case.to_str().unwrap(),
                "--load",
                load,
                "--format",
                "json",
            ])
            .args(law)
            .assert()
            .success();
        let s: Value = serde_json::from_slice(&solved.get_output().stdout).unwrap();
        // the same problem solved cold: the same ratio to the last bit
        assert_eq!(
            row["max_pressure_ratio"], s["max_pressure_ratio"],
            "{row} vs {}",
            s["max_pressure_ratio"]
        );
    }
}

#[test]
fn refusals() {
    let refused = |args: &[&str], needle: &str| {
        let out = bin().args(args).assert().code(2);
        let e = String::from_utf8_lossy(&out.get_output().stderr).to_string();
        assert!(e.contains(needle), "{e}");
    };
    refused(
        &["sweep", "--alpha", "1"],
        "needs --alpha, --tau and --modulus-to-hardness",
    );
    refused(
        &[
            "sweep",
            "--alpha",
            "-1",
            "--tau",
            "100",
            "--modulus-to-hardness",
            "30",
        ],
        "alpha = -1",
    );
    refused(
        &[
            "sweep",
            "--alpha",
            "1:2:log",
            "--tau",
            "100",
            "--modulus-to-hardness",
            "30",
        ],
        "four fields",
    );
    refused(&["sweep"], "give a dimensionless grid");
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("s.csv");
    std::fs::write(&path, "exists\n").unwrap();
    refused(
        &[
            "sweep",
            "--alpha",
            "1",
            "--tau",
            "100",
            "--modulus-to-hardness",
            "30",
            "-o",
            path.to_str().unwrap(),
        ],
        "pass --resume",
    );
    refused(
        &[
            "sweep",
            "--alpha",
            "1",
            "--tau",
            "100",
            "--modulus-to-hardness",
            "30",
            "-o",
            path.to_str().unwrap(),
            "--resume",
        ],
        "its header is not this tool's sweep header",
    );
    // a file that cannot be read is exit code 1; a row that cannot be used is exit code 2
    common::refused_with(&["fit", "/nonexistent.csv"], 1, "cannot read");
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("bad.csv");
    std::fs::write(
        &bad,
        "alpha,tau,hardness_to_hertz_pressure,max_pressure_ratio,macrocontact_radius_ratio,solved\n\
         0.1,100,2,0.9,1.1,true\n\
         0.2,100,2,NaN,1.2,true\n",
    )
    .unwrap();
    refused(
        &["fit", bad.to_str().unwrap()],
        "line 3, column max_pressure_ratio",
    );
    std::fs::write(
        &bad,
        "alpha,tau,hardness_to_hertz_pressure,max_pressure_ratio,macrocontact_radius_ratio,solved\n\
         0.1,100,2,,,false\n",
    )
    .unwrap();
    refused(&["fit", bad.to_str().unwrap()], "no solved rows");
}

#[test]
fn killed_sweep_resumes_to_exactly_the_uninterrupted_rows() {
    // 320 cases on a fine grid (a few seconds on 2 cores), so that a SIGKILL lands mid-run.
    let grid = [
        "--alpha",
        "0.01:100:log:40",
        "--tau",
        "50:80000:log:4",
        "--modulus-to-hardness",
        "10,100",
        "--grid-points",
        "600",
    ];
    let dir = tempfile::tempdir().unwrap();
    let reference = dir.path().join("reference.csv");
    let resumed = dir.path().join("resumed.csv");
    bin()
        .arg("sweep")
        .args(grid)
        .args(["-o", reference.to_str().unwrap()])
        .assert()
        .success();
    let expected = sorted_rows(&std::fs::read_to_string(&reference).unwrap());
    assert_eq!(expected.len(), 320);

    let exe = assert_cmd::cargo::cargo_bin("roughcontact");
    let mut child = std::process::Command::new(&exe)
        .arg("sweep")
        .args(grid)
        .args(["-o", resumed.to_str().unwrap()])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let start = Instant::now();
    loop {
        let rows = std::fs::read_to_string(&resumed)
            .map(|t| t.lines().count())
            .unwrap_or(0);
        if rows > 30 || start.elapsed() > Duration::from_secs(60) {
            break;
        }
        std::thread::sleep(Duration::from_millis(5));
    }
    let still_running = child.try_wait().unwrap().is_none();
    child.kill().unwrap(); // SIGKILL
    child.wait().unwrap();
    let partial = std::fs::read_to_string(&resumed).unwrap();
    let done_before = partial.lines().count() - 1;
    assert!(
        still_running && done_before < 320,
        "the sweep finished before it could be killed ({done_before} rows)"
    );
    // A row cut by the kill (simulated: no newline at the end) is dropped on resume.
    std::fs::OpenOptions::new()
        .append(true)
        .open(&resumed)
        .unwrap()
        .write_all(b"319,0.5,12")
        .unwrap();

    bin()
        .arg("sweep")
        .args(grid)
        .args(["-o", resumed.to_str().unwrap(), "--resume"])
        .assert()
        .success();
    let got = sorted_rows(&std::fs::read_to_string(&resumed).unwrap());
    assert_eq!(got.len(), 320, "rows missing or doubled");
    assert_eq!(
        got, expected,
        "resumed rows differ from the uninterrupted run"
    );
    // Resuming a finished sweep changes nothing.
    bin()
        .arg("sweep")
        .args(grid)
        .args(["-o", resumed.to_str().unwrap(), "--resume"])
        .assert()
        .success();
    assert_eq!(
        sorted_rows(&std::fs::read_to_string(&resumed).unwrap()),
        expected
    );
}

#[test]
fn fit_reports_the_papers_forms_and_the_improved_correlation() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("study.csv");
    bin()
        .args([
            "sweep",
            "--alpha",
            "0.01:100:log:9",
            "--tau",
            "50:80000:log:6",
            "--modulus-to-hardness",
            "10,30,100,300",
            "-o",
            path.to_str().unwrap(),
        ])
        .assert()
        .success();
    let out = bin()
        .args(["fit", path.to_str().unwrap(), "--format", "json"])
        .assert()
        .success();
    let v: Value = serde_json::from_slice(&out.get_output().stdout).unwrap();
    for (eq, names) in [("eq24", ["c", "d"]), ("eq26", ["c0", "e"])] {
        for n in names {
            assert!(v[eq]["coefficients"][n].is_f64(), "{eq}.{n}");
            assert!(v[eq]["uncertainties"][n].as_f64().unwrap() > 0.0);
        }
        let (fit, paper) = (
            v[eq]["rms_relative_error"].as_f64().unwrap(),
            v[eq]["paper"]["rms_relative_error"].as_f64().unwrap(),
        );
        // A least-squares refit of the same form cannot be worse than the paper's constants.
        assert!(fit <= paper * (1.0 + 1e-9), "{eq}: {fit} vs {paper}");
        assert!(v[eq]["max_relative_error"].is_f64());
    }
    // The improved correlation beats the paper's on this data by several times.
    let ip = v["improved"]["max_pressure_ratio"]["builtin"]["rms_relative_error"]
        .as_f64()
        .unwrap();
    assert!(ip < 0.02 && ip * 3.0 < v["eq24"]["paper"]["rms_relative_error"].as_f64().unwrap());
    let out = bin()
        .args(["fit", path.to_str().unwrap()])
        .assert()
        .success();
    let text = String::from_utf8_lossy(&out.get_output().stdout).to_string();
    assert!(text.contains("Eq. (24)") && text.contains("+-"), "{text}");
}

#[test]
fn resume_of_a_file_of_blank_lines_starts_it_afresh() {
    // issue 39: the blank lines were kept and the header and rows written after them
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("blank.csv");
    let args = [
        "sweep",
        "--alpha",
        "0.1,1",
        "--tau",
        "100",
        "--modulus-to-hardness",
        "30",
    ];
    bin()
        .args(args)
        .args(["-o", path.to_str().unwrap()])
        .assert()
        .success();
    let whole = std::fs::read_to_string(&path).unwrap();
    std::fs::write(&path, "\n\n  \n").unwrap();
    bin()
        .args(args)
        .args(["-o", path.to_str().unwrap(), "--resume"])
        .assert()
        .success();
    // rows are written as cases finish: the same lines, the header first
    let again = std::fs::read_to_string(&path).unwrap();
    let sorted = |t: &str| {
        let mut l: Vec<String> = t.lines().skip(1).map(str::to_string).collect();
        l.sort();
        l
    };
    assert_eq!(again.lines().next(), whole.lines().next());
    assert_eq!(sorted(&again), sorted(&whole));
}

#[test]
fn resume_refuses_a_file_of_another_sweep_and_leaves_it_untouched() {
    let dir = tempfile::tempdir().unwrap();
    let grid = [
        "sweep",
        "--alpha",
        "0.1,1,10",
        "--tau",
        "100",
        "--modulus-to-hardness",
        "30",
    ];
    let run = |path: &std::path::Path, extra: &[&str]| {
        let mut c = bin();
        c.args(grid)
            .args(["-o", path.to_str().unwrap()])
            .args(extra);
        c
    };
    for format in ["csv", "jsonl"] {
        let path = dir.path().join(format!("s.{format}"));
        run(&path, &["--format", format]).assert().success();
        let full = std::fs::read_to_string(&path).unwrap();
        let lines: Vec<&str> = full.lines().collect();
        let first_row = if format == "csv" { 1 } else { 0 };
        // each spoiled copy is refused with its reason, and left exactly as it was
        let spoil = |row: &str| -> String {
            let mut l: Vec<String> = lines.iter().map(|s| s.to_string()).collect();
            l[first_row] = row.to_string();
            l.join("\n") + "\n"
        };
        let row = lines[first_row];
        // the row with field `name` set to `value` (CSV: by header position; JSONL: by key)
        let with = |name: &str, value: &str| -> String {
            if format == "csv" {
                let at = lines[0].split(',').position(|h| h == name).unwrap();
                let mut f: Vec<&str> = row.split(',').collect();
                f[at] = value;
                f.join(",")
            } else {
                let mut v: Value = serde_json::from_str(row).unwrap();
                v[name] = serde_json::from_str(value).unwrap_or(Value::String(value.into()));
                v.to_string()
            }
        };
        // JSONL rows carry their schema version: a row of another version (or of a build
        // before versions) is refused by name
        let other_version = if format == "jsonl" {
            Some((with("schema_version", "0"), "written with schema_version 0"))
        } else {
            None
        };
        // rows are written as the cases finish, so the first row may be any case: the
        // refusal names the alpha that row's case plans (read back from the row itself)
        let planned: f64 = if format == "csv" {
            let at = lines[0].split(',').position(|h| h == "alpha").unwrap();
            row.split(',').nth(at).unwrap().parse().unwrap()
        } else {
            serde_json::from_str::<Value>(row).unwrap()["alpha"]
                .as_f64()
                .unwrap()
        };
        assert!([0.1, 1.0, 10.0].contains(&planned), "{format}: {row}");
        let wrong_alpha = format!("has alpha = 0.2, this sweep plans {planned}");
        let cases = other_version.into_iter().chain([
            // the value as a number, not Rust's Some(0.2) (issue 39)
            (with("alpha", "0.2"), wrong_alpha.as_str()),
            (with("solved", "maybe"), "solved"),
            (with("max_pressure_ratio", "NaN"), "not a number"),
            (with("case", "7"), "this sweep has 3 cases"),
            (lines[first_row + 1].to_string(), "twice"),
        ]);
        for (bad_row, needle) in cases {
            let text = spoil(&bad_row);
            std::fs::write(&path, &text).unwrap();
            let out = run(&path, &["--format", format, "--resume"])
                .assert()
                .code(2);
            let e = String::from_utf8_lossy(&out.get_output().stderr).to_string();
            assert!(e.contains(needle), "{format}: {e}");
            assert!(!e.contains("Some("), "{format}: {e}");
            assert_eq!(
                std::fs::read_to_string(&path).unwrap(),
                text,
                "{format}: file changed"
            );
        }
        // a file cut after its first row, mid-way through the second, resumes to the full set
        let cut = lines[..=first_row].join("\n") + "\n" + &lines[first_row + 1][..10];
        std::fs::write(&path, cut).unwrap();
        run(&path, &["--format", format, "--resume"])
            .assert()
            .success();
        let mut got: Vec<String> = std::fs::read_to_string(&path)
            .unwrap()
            .lines()
            .map(str::to_string)
            .collect();
        let mut want: Vec<String> = lines.iter().map(|s| s.to_string()).collect();
        got.sort();
        want.sort();
        assert_eq!(got, want, "{format}");
    }
}
