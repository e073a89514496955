//! The CLI's conventions: `--version` names the commit, completions and man pages come
//! from the same definitions as the flags, every JSON output begins with its schema
//! version and `roughcontact schema` writes the outputs' JSON Schemas.

use crate::common;

use common::{bin, refused_with, table1};
use serde_json::Value;

fn stdout(args: &[&str]) -> String {
    let out = bin().args(args).assert().success();
    String::from_utf8(out.get_output().stdout.clone()).unwrap()
}

/// The subcommands as `--help` lists them (the reference the generated files must cover).
fn subcommands() -> Vec<String> {
    let help = stdout(&["--help"]);
    let commands = help.split("Commands:").nth(1).unwrap();
    let commands = commands.split("Options:").next().unwrap();
    commands
        .lines()
        .filter_map(|l| l.split_whitespace().next())
        .filter(|c| *c != "help")
        .map(str::to_string)
        .collect()
}

#[test]
fn version_names_the_release_the_commit_and_the_schema_version() {
    let v = stdout(&["--version"]);
    assert!(
        v.starts_with(&format!(
            "roughcontact {} (commit ",
            env!("CARGO_PKG_VERSION")
        )),
        "{v}"
    );
    assert!(
        v.contains(&format!(
            "JSON schema_version {}",
            roughcontact::schema::SCHEMA_VERSION
        )),
        "{v}"
    );
    // built from this checkout: the commit is HEAD's (the build script reruns when it moves)
    let head = std::process::Command::new("git")
        .args(["rev-parse", "--short=12", "HEAD"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output();
    if let Some(out) = head.ok().filter(|o| o.status.success()) {
        let head = String::from_utf8(out.stdout).unwrap();
        assert!(
            v.contains(&format!("commit {}", head.trim())),
            "{v} vs HEAD {head}"
        );
    }
}

#[test]
fn completions_cover_every_command_in_each_shell() {
    let commands = subcommands();
    assert!(commands.len() >= 15, "{commands:?}");
    for shell in ["bash", "zsh", "fish", "powershell", "elvish"] {
        let text = stdout(&["completions", shell]);
        for c in &commands {
            assert!(text.contains(c.as_str()), "{shell} completions lack {c}");
        }
        // a flag of a command is completed too
        assert!(
            text.contains("asperity-model"),
            "{shell}: no --asperity-model"
        );
    }
    refused_with(&["completions", "tcsh"], 2, "invalid value 'tcsh'");
}

#[test]
fn man_pages_are_written_for_the_tool_and_each_command() {
    let page = stdout(&["man"]);
    assert!(
        page.contains(".TH roughcontact 1"),
        "{}",
        &page[..200.min(page.len())]
    );
    let dir = tempfile::tempdir().unwrap();
    bin()
        .args(["man", "--out-dir", dir.path().to_str().unwrap()])
        .assert()
        .success();
    for c in subcommands() {
        let path = dir.path().join(format!("roughcontact-{c}.1"));
        let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path:?}: {e}"));
        assert!(text.contains(&format!(".TH roughcontact-{c} 1")), "{c}");
    }
    // the same definitions as the flags: solve's page has --asperity-model and its help
    let solve = std::fs::read_to_string(dir.path().join("roughcontact-solve.1")).unwrap();
    assert!(
        solve.contains("asperity\\-model"),
        "solve's page lacks --asperity-model"
    );
    refused_with(
        &["man", "--out-dir", "/nonexistent/dir"],
        2,
        "--out-dir /nonexistent/dir: not a directory",
    );
}

#[test]
fn every_json_document_begins_with_its_schema_version() {
    let case = table1();
    let version = Value::from(roughcontact::schema::SCHEMA_VERSION);
    let runs: Vec<Vec<&str>> = vec![
        vec!["hertz", &case],
        vec!["solve", &case],
        vec![
            "compare",
            &case,
            "--summit-radius",
            "20um",
            "--summit-density",
            "2000/mm^2",
        ],
        vec![
            "thermal",
            &case,
            "--conductivity",
            "16.6W/mK",
            "--body-radius",
            "12.5mm",
        ],
        vec![
            "gas",
            "--gas",
            "argon",
            "--temperature",
            "300K",
            "--gas-pressure",
            "1atm",
        ],
        vec!["materials"],
    ];
    for args in runs {
        let text = stdout(&[args.as_slice(), &["--format", "json"]].concat());
        let v: Value = serde_json::from_str(&text).unwrap();
        let first = v.as_object().unwrap().iter().next().unwrap();
        assert_eq!(
            (first.0.as_str(), first.1),
            ("schema_version", &version),
            "{args:?}"
        );
    }
    // each row of a JSON Lines sweep too
    let rows = stdout(&[
        "sweep",
        &case,
        "--load",
        "10N:100N:lin:3",
        "--format",
        "jsonl",
    ]);
    assert_eq!(rows.lines().count(), 3, "{rows}");
    for line in rows.lines() {
        assert!(
            line.starts_with(&format!("{{\"schema_version\":{version},\"case\":")),
            "{line}"
        );
    }
}

#[test]
fn schemas_are_written_for_every_output_and_name_its_version() {
    let list = stdout(&["schema"]);
    let names: Vec<&str> = list
        .lines()
        .skip(1)
        .filter_map(|l| l.split_whitespace().next())
        .collect();
    assert!(
        names.contains(&"solve") && names.contains(&"calibrate") && names.contains(&"sweep-row"),
        "{names:?}"
    );
    let dir = tempfile::tempdir().unwrap();
    bin()
        .args(["schema", "--out-dir", dir.path().to_str().unwrap()])
        .assert()
        .success();
    for name in &names {
        let path = dir.path().join(format!("{name}.schema.json"));
        let schema: Value = serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
        assert_eq!(
            schema["$schema"], "https://json-schema.org/draft/2020-12/schema",
            "{name}"
        );
        assert!(
            schema["required"]
                .as_array()
                .unwrap()
                .iter()
                .any(|r| r == "schema_version"),
            "{name}"
        );
        // the file is what `schema NAME` prints
        let one: Value = serde_json::from_str(&stdout(&["schema", name])).unwrap();
        assert_eq!(one, schema, "{name}");
    }
    // units travel with the fields: hertz's contact radius is in metres
    let hertz: Value = serde_json::from_str(&stdout(&["schema", "hertz"])).unwrap();
    assert!(hertz.to_string().contains("\"x-unit\":\"m\""), "{hertz}");
    refused_with(
        &["schema", "nope"],
        2,
        "schema nope: no such output; one of: hertz, solve",
    );
}
