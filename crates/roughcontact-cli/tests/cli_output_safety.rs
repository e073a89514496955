//! Nothing an output writes replaces what it should not (issue "Nothing it writes replaces
//! what it should not"), through the real binary: device nodes, FIFOs and terminals are
//! written to, never replaced; a symbolic link is followed and stays a link; a closed
//! stdout and a full disk are errors naming what was lost; a resumed run refuses a file of
//! another run, a note and an over-long fragment, leaving them untouched.
//!
//! Run as root in CI (the device nodes are only replaceable by root, which is what made the
//! old writer's rename turn `/dev/full` into a regular file); as another user the same
//! assertions hold trivially for the devices and fully for the rest.

use crate::common;

use std::os::unix::fs::FileTypeExt as _;
use std::path::Path;

use common::{bin, refused_with, table1};

fn is_char_device(path: &str) -> bool {
    std::fs::symlink_metadata(path)
        .map(|m| m.file_type().is_char_device())
        .unwrap_or(false)
}

fn uncertainty(extra: &[&str]) -> Vec<String> {
    let mut args: Vec<String> = [
        "uncertainty",
        &table1(),
        "--conductivity",
        "16.6W/mK",
        "--vary",
        "roughness=10%",
        "--samples",
        "16",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    args.extend(extra.iter().map(|s| s.to_string()));
    args
}

/// Character devices like `/dev/null` (1, 3) and `/dev/full` (1, 7) under names with the
/// extensions the charts need, made with mknod (root only: `None` otherwise).
fn device_nodes(dir: &Path) -> Option<Vec<(String, &'static str)>> {
    let mut made = Vec::new();
    for (name, minor) in [
        ("null.svg", "3"),
        ("null.png", "3"),
        ("null.csv", "3"),
        ("full.svg", "7"),
        ("full.csv", "7"),
    ] {
        let path = dir.join(name);
        let ok = std::process::Command::new("mknod")
            .arg(&path)
            .args(["c", "1", minor])
            .status()
            .is_ok_and(|s| s.success());
        if !ok {
            return None;
        }
        made.push((path.to_string_lossy().into_owned(), name));
    }
    Some(made)
}

#[test]
fn device_nodes_are_written_to_never_replaced() {
    let t = table1();
    // a full device: no space left, exit 1, the path named, the node still a device
    refused_with(&["solve", &t, "--profile", "/dev/full"], 1, "/dev/full");
    assert!(is_char_device("/dev/full"));
    refused_with(&["solve", &t, "--profile", "/dev/full"], 1, "No space left");
    // /dev/null takes an output and stays /dev/null
    bin()
        .args(["solve", &t, "--profile", "/dev/null"])
        .assert()
        .success();
    assert!(is_char_device("/dev/null"));
    // a stream of samples into a full device names it
    let args = uncertainty(&["--samples-output", "/dev/full"]);
    let out = bin().args(&args).assert().code(1);
    let err = String::from_utf8_lossy(&out.get_output().stderr).to_string();
    assert!(
        err.contains("/dev/full") && err.contains("No space left"),
        "{err}"
    );
    assert!(is_char_device("/dev/full"));
    bin()
        .args(uncertainty(&["--samples-output", "/dev/null"]))
        .assert()
        .success();
    assert!(is_char_device("/dev/null"));
    // resuming from a device is refused: there is nothing to read back
    let args = uncertainty(&["--samples-output", "/dev/null", "--resume"]);
    let out = bin().args(&args).assert().code(2);
    let err = String::from_utf8_lossy(&out.get_output().stderr).to_string();
    assert!(err.contains("not a regular file"), "{err}");
    assert!(is_char_device("/dev/null"));

    // charts into device nodes named as charts (root makes them)
    let dir = tempfile::tempdir().unwrap();
    let Some(nodes) = device_nodes(dir.path()) else {
        eprintln!("not root: the chart device nodes are not tested");
        return;
    };
    let node = |name: &str| nodes.iter().find(|n| n.1 == name).unwrap().0.clone();
    for name in ["null.svg", "null.png", "null.csv"] {
        let path = node(name);
        let flag = if name.ends_with("csv") {
            "--profile"
        } else {
            "--plot"
        };
        bin().args(["solve", &t, flag, &path]).assert().success();
        assert!(is_char_device(&path), "{name}");
        let args = uncertainty(&[
            "--sensitivity",
            "sobol",
            "--tornado",
            &path,
            "--histogram",
            &path,
        ]);
        bin().args(&args).assert().success();
        assert!(is_char_device(&path), "{name}");
    }
    for (name, flag) in [("full.svg", "--plot"), ("full.csv", "--profile")] {
        let path = node(name);
        refused_with(&["solve", &t, flag, &path], 1, "No space left");
        assert!(is_char_device(&path), "{name}");
        let args = uncertainty(&["--sensitivity", "sobol", "--tornado", &path]);
        let out = bin().args(&args).assert().code(1);
        let err = String::from_utf8_lossy(&out.get_output().stderr).to_string();
        assert!(err.contains(&path), "{err}");
        assert!(is_char_device(&path), "{name}");
    }
}

#[test]
fn a_fifo_is_streamed_to() {
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("f.csv");
    let made = std::process::Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .unwrap();
    assert!(made.success());
    let reader = {
        let fifo = fifo.clone();
        std::thread::spawn(move || std::fs::read_to_string(fifo).unwrap())
    };
    bin()
        .args(["solve", &table1(), "--profile", fifo.to_str().unwrap()])
        .assert()
        .success();
    let text = reader.join().unwrap();
    assert!(text.starts_with("r [m],"), "{text}");
    assert!(std::fs::symlink_metadata(&fifo)
        .unwrap()
        .file_type()
        .is_fifo());
}

#[test]
fn a_symbolic_link_is_followed_and_stays_a_link() {
    let dir = tempfile::tempdir().unwrap();
    let target = dir.path().join("target.csv");
    std::fs::write(&target, "stale").unwrap();
    let link = dir.path().join("link.csv");
    std::os::unix::fs::symlink(&target, &link).unwrap();
    let args = uncertainty(&[
        "--sensitivity",
        "sobol",
        "--tornado",
        link.to_str().unwrap(),
    ]);
    bin().args(&args).assert().success();
    assert!(std::fs::symlink_metadata(&link)
        .unwrap()
        .file_type()
        .is_symlink());
    let text = std::fs::read_to_string(&target).unwrap();
    assert!(text.starts_with("series,"), "{text}");
    // and a profile through a relative link in another directory
    let sub = dir.path().join("sub");
    std::fs::create_dir(&sub).unwrap();
    let rel = sub.join("p.csv");
    std::os::unix::fs::symlink("../target.csv", &rel).unwrap();
    bin()
        .args(["solve", &table1(), "--profile", rel.to_str().unwrap()])
        .assert()
        .success();
    assert!(std::fs::read_to_string(&target)
        .unwrap()
        .starts_with("r [m],"));
    assert!(std::fs::symlink_metadata(&rel)
        .unwrap()
        .file_type()
        .is_symlink());
}

#[test]
fn a_closed_stdout_is_an_error_not_a_silent_success() {
    let binary = assert_cmd::cargo::cargo_bin("roughcontact");
    let out = std::process::Command::new("sh")
        .arg("-c")
        .arg("exec \"$0\" solve \"$1\" >&-")
        .arg(&binary)
        .arg(table1())
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("stdout is closed"), "{err}");
    // /dev/null is a destination the user chose: fine
    let out = std::process::Command::new("sh")
        .arg("-c")
        .arg("exec \"$0\" solve \"$1\" >/dev/null")
        .arg(&binary)
        .arg(table1())
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0));
    // a full stdout names it
    let out = std::process::Command::new("sh")
        .arg("-c")
        .arg("exec \"$0\" solve \"$1\" >/dev/full")
        .arg(&binary)
        .arg(table1())
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("stdout") && err.contains("No space left"),
        "{err}"
    );
}

/// Runs `args`, expects exit 2 with `needle`, and the file at `path` unchanged.
fn refused_untouched(args: &[String], path: &Path, needle: &str) {
    let before = std::fs::read(path).unwrap();
    let out = bin().args(args).assert().code(2);
    let err = String::from_utf8_lossy(&out.get_output().stderr).to_string();
    assert!(err.contains(needle), "{args:?}: {err}");
    assert!(
        std::fs::read(path).unwrap() == before,
        "{args:?} changed it"
    );
}

#[test]
fn a_resumed_run_refuses_a_file_of_another_case() {
    let dir = tempfile::tempdir().unwrap();
    let s = dir.path().join("s.jsonl");
    let p = s.to_str().unwrap();
    bin()
        .args(uncertainty(&["--samples-output", p]))
        .assert()
        .success();
    // an input that is not varied, the command evaluated, the seed: each named
    for (extra, needle) in [
        (
            &["--load", "100N"][..],
            "--load = 50 N, this run has --load = 100 N",
        ),
        (&["--conductivity", "20W/mK"][..], "--conductivity"),
        (&["--evaluate", "solve"][..], "--evaluate = thermal"),
        (&["--seed", "3"][..], "--seed = 0, this run has --seed = 3"),
        (&["--samples", "32"][..], "--samples"),
    ] {
        let mut args = uncertainty(&["--samples-output", p, "--resume"]);
        args.extend(extra.iter().map(|s| s.to_string()));
        refused_untouched(&args, &s, needle);
    }
    // the same run resumes (nothing to do) and says the same
    bin()
        .args(uncertainty(&["--samples-output", p, "--resume"]))
        .assert()
        .success();
}

#[test]
fn a_resumed_run_never_cuts_what_is_not_a_cut_row() {
    let dir = tempfile::tempdir().unwrap();
    // a note without a newline
    let notes = dir.path().join("n.txt");
    std::fs::write(&notes, "notes").unwrap();
    let args = uncertainty(&["--samples-output", notes.to_str().unwrap(), "--resume"]);
    refused_untouched(&args, &notes, "not a row cut off");
    // a samples file whose last line is a 10 MB fragment
    let s = dir.path().join("s.jsonl");
    let p = s.to_str().unwrap();
    bin()
        .args(uncertainty(&["--samples-output", p]))
        .assert()
        .success();
    let mut text = std::fs::read_to_string(&s).unwrap();
    text.push_str("{\"row\":3,");
    text.push_str(&"x".repeat(10 << 20));
    std::fs::write(&s, &text).unwrap();
    let args = uncertainty(&["--samples-output", p, "--resume"]);
    refused_untouched(&args, &s, "longer than any row");
    // a file without the header (another program's, or an old version's)
    let other = dir.path().join("o.jsonl");
    std::fs::write(&other, "{\"row\":0}\n").unwrap();
    let args = uncertainty(&["--samples-output", other.to_str().unwrap(), "--resume"]);
    refused_untouched(&args, &other, "not a samples file");
    // a sweep output ending in a note: refused untouched too
    let sweep = dir.path().join("sweep.csv");
    bin()
        .args([
            "sweep",
            "--alpha",
            "1,10",
            "--tau",
            "100",
            "--modulus-to-hardness",
            "30",
            "--output",
            sweep.to_str().unwrap(),
        ])
        .assert()
        .success();
    let mut text = std::fs::read_to_string(&sweep).unwrap();
    text.push_str("my notes");
    std::fs::write(&sweep, &text).unwrap();
    let before = std::fs::read(&sweep).unwrap();
    let out = bin()
        .args([
            "sweep",
            "--alpha",
            "1,10",
            "--tau",
            "100",
            "--modulus-to-hardness",
            "30",
            "--output",
            sweep.to_str().unwrap(),
            "--resume",
        ])
        .assert()
        .code(2);
    let err = String::from_utf8_lossy(&out.get_output().stderr).to_string();
    assert!(err.contains("not a row cut off"), "{err}");
    assert_eq!(std::fs::read(&sweep).unwrap(), before);
}
