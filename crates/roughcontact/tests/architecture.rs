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

/// The code lines (comments dropped) of every `.rs` file under `dir`, with its path.
fn code_lines(dir: &Path) -> Vec<(PathBuf, String)> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap().filter_map(|e| e.ok()) {
            let p = e.path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().is_some_and(|x| x == "rs") {
                let text = std::fs::read_to_string(&p).unwrap();
                for line in text.lines() {
                    let code = line.split("//").next().unwrap_or("");
                    if !code.trim().is_empty() {
                        out.push((p.clone(), code.to_string()));
                    }
                }
            }
        }
    }
    out
}

/// Inside the top library crate the layers run case resolution (with the data-file
/// readers) -> one-case reports -> studies (many cases each) -> summaries, and the
/// registry of commands above them all: `case/` and `finite.rs` name no report, the
/// reports no study, neither a summary, and nothing the registry. (Between crates the
/// compiler holds the layers; inside one, this test does.)
#[test]
fn case_resolution_names_no_report_and_reports_no_summary() {
    let src = root().join("crates/roughcontact/src");
    let rules: [(&str, &[&str]); 5] = [
        (
            "case",
            &[
                "crate::report",
                "crate::study",
                "crate::summary",
                "crate::registry",
            ],
        ),
        (
            "finite.rs",
            &[
                "crate::case",
                "crate::report",
                "crate::study",
                "crate::summary",
                "crate::registry",
            ],
        ),
        (
            "report",
            &["crate::study", "crate::summary", "crate::registry"],
        ),
        ("study", &["crate::summary", "crate::registry"]),
        ("summary", &["crate::registry"]),
    ];
    for (place, forbidden) in rules {
        let path = src.join(place);
        let lines = if path.is_dir() {
            code_lines(&path)
        } else {
            std::fs::read_to_string(&path)
                .unwrap()
                .lines()
                .map(|l| (path.clone(), l.split("//").next().unwrap_or("").to_string()))
                .collect()
        };
        for (file, line) in lines {
            for f in forbidden {
                assert!(
                    !line.contains(f),
                    "{}: `{}` imports up the layers ({f})",
                    file.display(),
                    line.trim()
                );
            }
        }
    }
}

/// The model crate takes the vocabulary from the core crate by name, never through its
/// own root's re-exports (which would make its `lib.rs` a room every module imports, and
/// whose `pub use` lines point up at the modules).
#[test]
fn the_model_crate_imports_the_vocabulary_from_the_core_crate() {
    let core = [
        "budget",
        "check",
        "choice",
        "choices",
        "diagnostics",
        "error",
        "limits",
        "message",
        "params",
        "resume",
        "units",
        "Metre",
        "Newton",
        "Pascal",
        "Conductivity",
        "ParamError",
        "SolveError",
        "Param",
        "Key",
        "FrontEnd",
    ];
    // the top crate too, for the lower crates' modules (its own, case, report, study,
    // summary, finite, are its own layers)
    let model = [
        "mechanics",
        "heat",
        "surfaces",
        "studies",
        "data",
        "bem",
        "conforming",
        "correlations",
        "datafile",
        "fit",
        "gap",
        "gas",
        "halfspace",
        "hardness",
        "heightmap",
        "hertz",
        "materials",
        "micro",
        "nondim",
        "reference",
        "roots",
        "solver",
        "surface",
        "sweep",
        "thermal",
        "trace",
        "uncertainty",
    ];
    let top = code_lines(&root().join("crates/roughcontact/src"))
        .into_iter()
        .filter(|(f, _)| !f.ends_with("lib.rs"));
    for (file, line) in top {
        for name in core.iter().chain(&model) {
            let through_root = format!("crate::{name}");
            let whole = line.find(&through_root).is_some_and(|i| {
                let rest = &line[i + through_root.len()..];
                !rest.starts_with(|c: char| c.is_alphanumeric() || c == '_')
            });
            assert!(
                !whole && !line.contains("use crate::{"),
                "{}: `{}` takes a lower crate's module through the crate root",
                file.display(),
                line.trim()
            );
        }
    }
    for (file, line) in code_lines(&root().join("crates/roughcontact-model/src")) {
        for name in core {
            let through_root = format!("crate::{name}");
            let at = line.find(&through_root);
            let whole = at.is_some_and(|i| {
                let rest = &line[i + through_root.len()..];
                !rest.starts_with(|c: char| c.is_alphanumeric() || c == '_')
            });
            assert!(
                !whole && !line.contains("use crate::{"),
                "{}: `{}` takes the vocabulary through the crate root",
                file.display(),
                line.trim()
            );
        }
    }
}

/// docs/layout.md's tree is the tree: every crate, every module of the three library
/// crates (a file or folder under `src/`) and every script is named in it, and every
/// `src/` path it names exists.
#[test]
fn the_layout_names_every_module_and_script() {
    let text = std::fs::read_to_string(root().join("docs/layout.md")).unwrap();
    let start = text.find("```\n").unwrap() + 4;
    let tree = &text[start..start + text[start..].find("```").unwrap()];
    // each line's words, with the crate (or top folder) it sits under
    let mut under = String::new();
    let mut named: BTreeSet<(String, String)> = BTreeSet::new();
    for line in tree.lines() {
        if !line.starts_with(' ') {
            under = line.split_whitespace().next().unwrap_or("").to_string();
        }
        let mut folder = String::new();
        for word in line.split_whitespace() {
            let word = word.trim_end_matches([',', ';', ':']);
            if let Some(rest) = word.strip_prefix("src/") {
                // `src/heat/ thermal.rs gap.rs`: the later plain file names of the line are
                // in that folder; `src/units.rs check.rs`: in src/ itself
                let path = rest.trim_end_matches('/');
                named.insert((under.clone(), path.to_string()));
                folder = if rest.ends_with('/') {
                    path.to_string()
                } else {
                    path.rsplit_once('/')
                        .map_or(String::new(), |(f, _)| f.to_string())
                };
            } else if word.ends_with(".rs") && line.trim_start().starts_with("src/") {
                let path = if folder.is_empty() {
                    word.to_string()
                } else {
                    format!("{folder}/{word}")
                };
                named.insert((under.clone(), path));
            }
        }
    }
    for (name, dir) in members() {
        let crate_dir = format!("{}/", dir.strip_prefix(root()).unwrap().display());
        assert!(
            tree.lines().any(|l| l.starts_with(&crate_dir)),
            "docs/layout.md does not name {crate_dir} ({name})"
        );
        if !["roughcontact-core", "roughcontact-model", "roughcontact"].contains(&name.as_str()) {
            continue;
        }
        // every module of the crate: a file or folder under src/, and the folders' files
        // where the tree names them (src/case/data/)
        for e in std::fs::read_dir(dir.join("src")).unwrap() {
            let path = e.unwrap().path();
            let file = path.file_name().unwrap().to_string_lossy().to_string();
            if file == "lib.rs" {
                continue;
            }
            let key = file.trim_end_matches('/').to_string();
            assert!(
                named.contains(&(crate_dir.clone(), key.clone())),
                "docs/layout.md does not name src/{key} of {crate_dir}"
            );
        }
    }
    // every path the tree names exists
    for (crate_dir, path) in &named {
        assert!(
            root().join(crate_dir).join("src").join(path).exists(),
            "docs/layout.md names {crate_dir}src/{path}, which is not in the tree"
        );
    }
    // every script
    for e in std::fs::read_dir(root().join("scripts")).unwrap() {
        let file = e.unwrap().file_name().to_string_lossy().to_string();
        if file.ends_with(".sh") {
            assert!(
                tree.contains(&file),
                "docs/layout.md does not name scripts/{file}"
            );
        }
    }
}

/// The recipes of docs/architecture.md name files that exist: every backticked path of the
/// "Recipes" section that ends in a source file's extension is a file of the tree (a
/// partial path, `case/laws.rs`, the end of one), so a recipe cannot name a file that
/// moved. A path with a placeholder (`summary/<command>.rs`) or of a trial's file that
/// was not merged (said in the text) is left out.
#[test]
fn the_recipes_name_files_that_exist() {
    let doc = std::fs::read_to_string(root().join("docs/architecture.md")).unwrap();
    let start = doc.find("\n## Recipes").expect("a Recipes section");
    let end = doc[start + 1..]
        .find("\n## ")
        .map_or(doc.len(), |i| start + 1 + i);
    let recipes = &doc[start..end];
    let mut files = Vec::new();
    let mut stack = vec![root()];
    while let Some(dir) = stack.pop() {
        for e in std::fs::read_dir(&dir).unwrap() {
            let path = e.unwrap().path();
            let name = path.file_name().unwrap().to_string_lossy().to_string();
            if path.is_dir() {
                if !name.starts_with('.') && name != "target" && name != "node_modules" {
                    stack.push(path);
                }
            } else {
                files.push(path.strip_prefix(root()).unwrap().display().to_string());
            }
        }
    }
    let trials = [
        "micro/trial.rs",
        "report/groups.rs",
        "summary/groups.rs",
        "commands/groups.rs",
    ];
    let mut named = 0;
    for (i, piece) in recipes.split('`').enumerate() {
        if i % 2 == 0 || piece.contains(['<', ' ', '*']) || trials.contains(&piece) {
            continue;
        }
        let ext = piece.rsplit_once('.').map(|(_, e)| e);
        if !matches!(ext, Some("rs" | "py" | "toml" | "md" | "sh" | "json"))
            || !piece.contains('/') && ext != Some("rs")
        {
            continue;
        }
        named += 1;
        let found = files
            .iter()
            .any(|f| f == piece || f.ends_with(&format!("/{piece}")));
        assert!(
            found,
            "docs/architecture.md's recipes name `{piece}`, which is no file of the tree"
        );
    }
    assert!(named > 40, "the scan found {named} paths in the recipes");
}
