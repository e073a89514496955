//! Helpers shared by the CLI tests (each test file uses some of them).
#![allow(dead_code)]

use assert_cmd::Command;
use serde_json::Value;

/// The `roughcontact` binary.
pub fn bin() -> Command {
    Command::cargo_bin("roughcontact").expect("binary builds")
}

/// A path in the repository, as a string argument.
pub fn repo(path: &str) -> String {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .join(path)
        .to_string_lossy()
        .into_owned()
}

/// The Table 1 case file.
pub fn table1() -> String {
    repo("examples/table1.toml")
}

/// Runs the binary with `--format json`, expects success, returns the JSON.
pub fn json(args: &[&str]) -> Value {
    let out = bin()
        .args(args)
        .args(["--format", "json"])
        .assert()
        .success();
    serde_json::from_slice(&out.get_output().stdout).expect("valid JSON")
}

/// Runs the binary, expects exit code `code` and a message containing `needle`, with no
/// panic or backtrace.
pub fn refused_with(args: &[&str], code: i32, needle: &str) {
    let out = bin().args(args).assert().code(code);
    let stderr = String::from_utf8_lossy(&out.get_output().stderr).to_string();
    assert!(
        stderr.contains(needle),
        "stderr {stderr:?} lacks {needle:?} for {args:?}"
    );
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert!(!stderr.contains("RUST_BACKTRACE"), "{stderr}");
}

/// The flags of `gas` at 1 atm and 300 K, accommodation 0.8.
pub fn gas_at_1atm(gas: &str) -> [&str; 8] {
    [
        "--gas",
        gas,
        "--gas-pressure",
        "1atm",
        "--temperature",
        "300K",
        "--accommodation",
        "0.8",
    ]
}

/// `|a / b - 1|`.
pub fn rel(a: f64, b: f64) -> f64 {
    (a / b - 1.0).abs()
}
