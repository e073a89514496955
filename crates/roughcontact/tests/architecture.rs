//! docs/architecture.md's map is true: its ```crates block lists every crate of the
//! workspace with exactly the workspace crates it depends on (from each Cargo.toml), and
//! its ```modules block lists exactly the top-level modules of each library crate (from
//! their `src/` files). A crate or a module added, moved or given another dependency
//! fails this until the map says so; a dependency that runs up the layers fails to compile
//! (Cargo refuses cycles, and a crate sees only its dependencies).

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The lines of the fenced block opened by "```{tag}" in the architecture document.
fn block(tag: &str) -> Vec<String> {
    let doc = std::fs::read_to_string(root().join("docs/architecture.md")).unwrap();
    let start = doc
        .find(&format!("```{tag}\n"))
        .unwrap_or_else(|| panic!("docs/architecture.md has no ```{tag} block"));
    let body = &doc[start + tag.len() + 4..];
    let end = body.find("```").expect("the block ends");
    body[..end]
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .map(String::from)
        .collect()
}

/// `name -> set` from lines `name SEP a, b, c`.
fn map(lines: &[String], sep: &str) -> BTreeMap<String, BTreeSet<String>> {
    lines
        .iter()
        .map(|l| {
            let (k, v) = l.split_once(sep).unwrap_or((l, ""));
            let set = v
                .split(',')
                .map(str::trim)
                .filter(|s| !s.is_empty())
                .map(String::from)
                .collect();
            (k.trim().to_string(), set)
        })
        .collect()
}

/// The workspace's member crates: name -> directory.
fn members() -> BTreeMap<String, PathBuf> {
    let text = std::fs::read_to_string(root().join("Cargo.toml")).unwrap();
    let manifest: toml::Table = text.parse().unwrap();
    manifest["workspace"]["members"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| {
            let dir = root().join(m.as_str().unwrap());
            let text = std::fs::read_to_string(dir.join("Cargo.toml")).unwrap();
            let crate_manifest: toml::Table = text.parse().unwrap();
            let name = crate_manifest["package"]["name"]
                .as_str()
                .unwrap()
                .to_string();
            (name, dir)
        })
        .collect()
}

#[test]
fn the_crate_map_is_the_manifests() {
    let members = members();
    let doc = map(&block("crates"), "->");
    let mut actual = BTreeMap::new();
    for (name, dir) in &members {
        let text = std::fs::read_to_string(dir.join("Cargo.toml")).unwrap();
        let manifest: toml::Table = text.parse().unwrap();
        let deps: BTreeSet<String> = manifest
            .get("dependencies")
            .and_then(|d| d.as_table())
            .map(|d| {
                d.keys()
                    .filter(|k| members.contains_key(*k))
                    .cloned()
                    .collect()
            })
            .unwrap_or_default();
        actual.insert(name.clone(), deps);
    }
    assert_eq!(
        doc, actual,
        "docs/architecture.md's ```crates block against the workspace's manifests"
    );
}

#[test]
fn the_module_map_is_the_source_files() {
    let members = members();
    let doc = map(&block("modules"), ":");
    for (name, modules) in &doc {
        let dir = members
            .get(name)
            .unwrap_or_else(|| panic!("{name}: not a crate of the workspace"))
            .join("src");
        let actual: BTreeSet<String> = std::fs::read_dir(&dir)
            .unwrap()
            .filter_map(|e| e.ok())
            .filter_map(|e| {
                let path = e.path();
                let stem = path.file_stem()?.to_string_lossy().to_string();
                let module = path.is_dir() || path.extension().is_some_and(|x| x == "rs");
                (module && stem != "lib").then_some(stem)
            })
            .collect();
        assert_eq!(
            modules,
            &actual,
            "docs/architecture.md's ```modules line of {name} against {}",
            dir.display()
        );
    }
    // every library crate is in the module map
    for lib in ["roughcontact-core", "roughcontact-model", "roughcontact"] {
        assert!(
            doc.contains_key(lib),
            "{lib} is missing from the ```modules block"
        );
    }
}
