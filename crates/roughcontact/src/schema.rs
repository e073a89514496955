//! The version of the JSON outputs, defined once: every JSON document the tool writes (the
//! CLI's `--format json`, each row of `sweep --format jsonl`, the web API's answers) carries
//! `"schema_version": SCHEMA_VERSION` as its first key, and the JSON Schemas the CLI writes
//! (`roughcontact schema`) say so.
//!
//! The policy (CHANGELOG.md): adding a field or a warning keeps the version; removing or
//! renaming a field, changing its unit or its meaning raises it. A script reads the version
//! first and refuses what it does not know.

use schemars::JsonSchema;
use serde::Serialize;

pub use roughcontact_core::{SCHEMA_VERSION, SCHEMA_VERSION_KEY};

/// An output with its schema version in front: `{"schema_version": 2, ...the output's
/// fields}`. The output must serialise as a JSON object (every report does).
#[derive(Debug, Clone, Serialize, JsonSchema)]
#[schemars(rename = "Versioned{T}")]
pub struct Versioned<T> {
    /// The version of this output's schema: raised when a field is removed or renamed or
    /// changes its unit or meaning, never for an added field.
    pub schema_version: u32,
    /// The output itself.
    #[serde(flatten)]
    pub output: T,
}

impl<T> Versioned<T> {
    /// `output` with this release's schema version.
    pub fn new(output: T) -> Self {
        Self {
            schema_version: SCHEMA_VERSION,
            output,
        }
    }
}

/// The JSON Schema (draft 2020-12) of `T`'s output as the tool writes it: with its
/// `schema_version`, units in `x-unit`.
pub fn json_schema<T: JsonSchema>() -> serde_json::Value {
    // the schema of what is written (a field skipped when empty is not required)
    let mut schema = schemars::generate::SchemaSettings::draft2020_12()
        .for_serialize()
        .into_generator()
        .into_root_schema_for::<Versioned<T>>();
    if let Some(object) = schema.as_object_mut() {
        object.insert(
            "title".into(),
            serde_json::Value::String(<T as JsonSchema>::schema_name().into_owned()),
        );
    }
    schema.to_value()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Serialize, JsonSchema)]
    struct Out {
        /// A load.
        load: f64,
    }

    #[test]
    fn the_version_comes_first_and_the_schema_requires_it() {
        let text = serde_json::to_string(&Versioned::new(&Out { load: 2.0 })).unwrap();
        assert_eq!(
            text,
            format!("{{\"schema_version\":{SCHEMA_VERSION},\"load\":2.0}}")
        );
        let schema = json_schema::<Out>();
        assert_eq!(schema["title"], "Out");
        let required = schema["required"].as_array().unwrap();
        assert!(required.iter().any(|r| r == "schema_version"));
        // the key the lower layers read is the field's name
        assert_eq!(SCHEMA_VERSION_KEY, "schema_version");
        assert!(required.iter().any(|r| r == "load"));
    }
}
