//! One vocabulary in the outputs: every `validate` reports its statistics as the one
//! `Stats` shape, and the old per-command spellings (`rms`, `mean`, a bare geometric
//! mean under `lumped`) are gone from every validation's schema.

use roughcontact::registry;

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
    let validations: Vec<_> = registry::outputs()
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
