//! The vocabulary is the library's: no library text speaks a front end's language, and
//! the table is complete and consistent.

use roughcontact::case::{CaseSpec, Input, Origin};
use roughcontact::diagnostics::Diagnostic;
use roughcontact::params::{all_keys, FrontEnd, Key, Kind, Param};

/// The contents of every string literal of a Rust source (comments skipped).
fn string_literals(src: &str) -> Vec<(usize, String)> {
    let b: Vec<char> = src.chars().collect();
    let (mut i, mut line) = (0, 1);
    let mut out = Vec::new();
    while i < b.len() {
        match b[i] {
            '\n' => line += 1,
            '/' if b.get(i + 1) == Some(&'/') => {
                while i < b.len() && b[i] != '\n' {
                    i += 1;
                }
                continue;
            }
            '/' if b.get(i + 1) == Some(&'*') => {
                while i + 1 < b.len() && !(b[i] == '*' && b[i + 1] == '/') {
                    line += usize::from(b[i] == '\n');
                    i += 1;
                }
                i += 2;
                continue;
            }
            // A char literal such as '"' or '\'' is not a string.
            '\'' if b.get(i + 2) == Some(&'\'') => i += 2,
            '\'' if b.get(i + 1) == Some(&'\\') && b.get(i + 3) == Some(&'\'') => i += 3,
            '"' => {
                let start = line;
                let mut s = String::new();
                i += 1;
                while i < b.len() && b[i] != '"' {
                    if b[i] == '\\' {
                        s.push(b[i]);
                        i += 1;
                    }
                    line += usize::from(b[i] == '\n');
                    s.push(b[i]);
                    i += 1;
                }
                out.push((start, s));
            }
            _ => {}
        }
        i += 1;
    }
    out
}

#[test]
fn no_library_text_names_a_command_line_flag() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = vec![root];
    let mut offences = Vec::new();
    let mut scanned = 0;
    while let Some(path) = files.pop() {
        if path.is_dir() {
            files.extend(std::fs::read_dir(&path).unwrap().map(|e| e.unwrap().path()));
            continue;
        }
        // Unit tests (at the end of a file, or a `#[cfg(test)] mod tests;` beside it in
        // `tests.rs`) may check the command line's spelling.
        if path.file_name().is_some_and(|f| f == "tests.rs") {
            continue;
        }
        if path.extension().is_some_and(|e| e == "rs") {
            let src = std::fs::read_to_string(&path).unwrap();
            let src = src.split("#[cfg(test)]").next().unwrap_or("");
            for (line, text) in string_literals(src) {
                scanned += 1;
                // The one definition of the command line's spelling (`Key::spelled`).
                let spelling_rule = text == "--{}" || text == "--{}{}";
                if text.contains("--") && !spelling_rule {
                    offences.push(format!("{}:{line}: {text:?}", path.display()));
                }
            }
        }
    }
    assert!(scanned > 300, "the scan found {scanned} literals");
    assert!(offences.is_empty(), "{offences:#?}");
}

#[test]
fn the_scanner_sees_strings_and_skips_comments() {
    let src = "// \"--a\"\nlet x = \"--b\"; /* \"--c\" */ let c = '\"'; let y = \"d\\\"--e\";";
    let found: Vec<String> = string_literals(src).into_iter().map(|(_, s)| s).collect();
    assert_eq!(found, vec!["--b".to_string(), "d\\\"--e".to_string()]);
}

#[test]
fn diagnostics_render_per_front_end() {
    let d = Diagnostic::MacrocontactExceedsBody {
        macrocontact_radius: 1e-3,
        body_radius: 5e-4,
    };
    assert!(d
        .message()
        .render(FrontEnd::Toml)
        .contains("model = \"approx\""));
    assert!(d.message().render(FrontEnd::Cli).contains("--model approx"));
    assert!(d
        .message()
        .render(FrontEnd::Python)
        .contains("model=\"approx\""));
}

#[test]
fn every_key_reads_a_value_of_its_kind() {
    // One good text per kind; each key stores it and reports it back.
    for key in all_keys() {
        let count;
        let text = match key.param.info().kind {
            Kind::Quantity(_) => "1.5",
            Kind::Curvature => "flat",
            Kind::Count { min, max } => {
                // a whole number inside the key's range
                count = ((min + max.min(200)) / 2).to_string();
                count.as_str()
            }
            Kind::Choice(c) => c.values[c.values.len() - 1].name,
            Kind::File => "surfaces/trace 1.csv",
            Kind::Material => "SS304",
        };
        let mut case = CaseSpec::new();
        case.set_input(key, Input::Text(text), Origin::Program)
            .unwrap_or_else(|e| panic!("{key}: {e}"));
        assert!(case.contains(key), "{key}");
        // And through TOML, by its canonical name.
        let toml = match key.body {
            Some(b) => format!(
                "[body{}]\n{} = \"{text}\"\n",
                b.number(),
                key.param.info().name
            ),
            None => format!("{} = \"{text}\"\n", key.param.info().name),
        };
        let read = CaseSpec::from_toml(&toml, "t").unwrap();
        assert_eq!(
            read.entry(key).map(|e| e.value.clone()),
            case.entry(key).map(|e| e.value.clone()),
            "{key}"
        );
    }
    assert_eq!(
        Key::parse("--vickers-c1", FrontEnd::Cli),
        Some(Key::effective(Param::VickersC1))
    );
}

// One vocabulary in the outputs: every `validate` reports its statistics as the one
// `Stats` shape, and the old per-command spellings (`rms`, `mean`, a bare geometric mean
// under `lumped`) are gone from every validation's schema.

/// Every property name anywhere in a schema, with the definition it sits in.
fn properties(v: &serde_json::Value, at: &str, out: &mut Vec<(String, String, serde_json::Value)>) {
    match v {
        serde_json::Value::Object(m) => {
            if let Some(serde_json::Value::Object(props)) = m.get("properties") {
                for (k, s) in props {
                    out.push((at.to_string(), k.clone(), s.clone()));
                }
            }
            for (k, s) in m {
                let here = if at == "$defs" || at == "definitions" {
                    k.as_str()
                } else {
                    at
                };
                properties(s, here, out);
            }
        }
        serde_json::Value::Array(a) => a.iter().for_each(|s| properties(s, at, out)),
        _ => {}
    }
}

#[test]
fn every_validation_reports_its_statistics_in_one_shape() {
    let validations: Vec<_> = roughcontact::registry::outputs()
        .filter(|o| o.command.starts_with("validate "))
        .collect();
    assert_eq!(
        validations.len(),
        4,
        "thermal, conforming, calibration, gas"
    );
    for o in validations {
        let schema = (o.schema)();
        let defs = schema.get("$defs").expect("definitions");
        // the one shape, with its four fields
        let stats = defs
            .get("Stats")
            .unwrap_or_else(|| panic!("{}: no Stats", o.name));
        let mut keys: Vec<_> = stats["properties"]
            .as_object()
            .unwrap()
            .keys()
            .cloned()
            .collect();
        keys.sort();
        assert_eq!(
            keys,
            [
                "geometric_mean_ratio",
                "mean_relative_error",
                "points",
                "rms_relative_error"
            ],
            "{}",
            o.name
        );
        let mut props = Vec::new();
        properties(&schema, "", &mut props);
        for (at, name, s) in &props {
            assert!(
                name != "rms" && name != "mean",
                "{}: {at}.{name} is the old vocabulary (Stats says rms_relative_error)",
                o.name
            );
            // a statistic of model against measured is a Stats, not a bare number
            if [
                "lumped",
                "integral",
                "full",
                "compact",
                "calibrated",
                "uncalibrated",
            ]
            .contains(&name.as_str())
                && at.ends_with("Group")
            {
                assert!(
                    s.to_string().contains("Stats"),
                    "{}: {at}.{name} is not a Stats: {s}",
                    o.name
                );
            }
        }
    }
}
