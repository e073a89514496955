//! The OpenAPI 3.1 document of the API, generated from the registry's served commands
//! ([`roughcontact::registry::web`]: paths), the parameter table (request bodies) and the
//! result types' JSON schemas (responses).

use roughcontact::case::DESCRIPTIVE_KEYS;
use roughcontact::params::{Choice, Command, FrontEnd, Key, Kind};
use roughcontact::schema::Versioned;
use schemars::generate::SchemaSettings;
use serde_json::{json, Map, Value};

use super::http::{ErrorBody, MAX_BODY};
use super::page::View;

/// The schema of one key's value.
fn key_schema(key: Key) -> Value {
    let info = key.param.info();
    let help = key.help();
    match info.kind {
        Kind::Choice(choice) => json!({
            "description": help,
            "type": "string",
            "enum": choice.values.iter().map(|v| v.name).collect::<Vec<_>>(),
            "default": choice.default,
        }),
        Kind::Count { min, max } => json!({
            "description": help,
            "oneOf": [
                {"type": "integer", "minimum": min, "maximum": max},
                {"type": "string", "description": "the integer as text"},
            ],
            "examples": [info.example],
        }),
        Kind::Curvature => json!({
            "description": format!("{help} (a length with a unit, SI metres as a number, or \"flat\")"),
            "oneOf": [{"type": "string"}, {"type": "number"}],
            "examples": [info.example],
        }),
        Kind::Material => json!({
            "description": help,
            "type": "string",
            "enum": roughcontact::materials::library().iter().map(|m| m.name.as_str()).collect::<Vec<_>>(),
        }),
        Kind::File => json!({
            "description": format!("{help} (refused by this server: it reads no files)"),
            "type": "string",
        }),
        Kind::Quantity(_) => json!({
            "description": format!("{help} (a number with a unit as text, or SI as a number)"),
            "oneOf": [{"type": "string"}, {"type": "number"}],
            "examples": [info.example],
        }),
    }
}

/// The request body of `command`: an object with its TOML keys (per-body values nested in
/// `body1`/`body2`, or flat as `"body1.modulus"`).
pub fn case_schema(command: Command) -> Value {
    let mut top = Map::new();
    let mut bodies = [Map::new(), Map::new()];
    for key in command
        .keys()
        .into_iter()
        .filter(|k| super::page::served(*k))
    {
        match key.body {
            None => {
                top.insert(key.spelled(FrontEnd::Toml), key_schema(key));
            }
            Some(b) => {
                bodies[b.number() as usize - 1]
                    .insert(key.param.info().name.to_string(), key_schema(key));
            }
        }
    }
    for (i, props) in bodies.into_iter().enumerate() {
        if !props.is_empty() {
            top.insert(
                format!("body{}", i + 1),
                json!({
                    "description": format!("Values of body {}", i + 1),
                    "type": "object",
                    "properties": props,
                    "additionalProperties": false,
                }),
            );
        }
    }
    for k in DESCRIPTIVE_KEYS {
        top.insert(
            k.to_string(),
            json!({"type": "string", "description": "Descriptive text, not read"}),
        );
    }
    json!({
        "type": "object",
        "description": format!(
            "The case of `{}`, as a TOML case file's keys (keys of other commands are \
             ignored; unknown keys are refused)",
            command.name()
        ),
        "properties": top,
    })
}

fn response(description: &str, schema: Value) -> Value {
    json!({
        "description": description,
        "content": {"application/json": {"schema": schema}},
    })
}

/// The document.
pub fn document() -> Value {
    let mut generator = SchemaSettings::draft2020_12()
        .for_serialize()
        .with(|s| {
            s.definitions_path = "/components/schemas".into();
            s.meta_schema = None;
        })
        .into_generator();
    let error = generator.subschema_for::<Versioned<ErrorBody>>().to_value();
    let mut paths = Map::new();
    let mut requests = Map::new();
    for (path, entry) in roughcontact::registry::web() {
        let Some(command) = entry.case else { continue };
        let name = format!("Case_{}", command.name());
        requests.insert(name.clone(), case_schema(command));
        let ok = entry
            .outputs
            .first()
            .map_or(Value::Null, |o| (o.subschema)(&mut generator).to_value());
        paths.insert(
            path.to_string(),
            operation(
                command.name(),
                &format!(
                    "`roughcontact {}`: the response is the CLI's `--format json` object",
                    command.name()
                ),
                &name,
                ok,
                &error,
            ),
        );
    }
    let view_case = format!("Case_{}", super::page::FORM_COMMAND.name());
    paths.insert(
        "/api/view".into(),
        operation(
            "view",
            "What the page shows: the summary, the figures as SVG, the downloads",
            &view_case,
            generator.subschema_for::<Versioned<View>>().to_value(),
            &error,
        ),
    );
    paths.insert(
        "/api/openapi.json".into(),
        json!({"get": {"operationId": "openapi", "summary": "This document",
            "responses": {"200": {"description": "The OpenAPI document",
                "content": {"application/json": {"schema": {"type": "object"}}}}}}}),
    );
    let mut schemas = generator.take_definitions(true);
    for (k, v) in requests {
        schemas.insert(k, v);
    }
    json!({
        "openapi": "3.1.0",
        "info": {
            "title": "roughcontact",
            "version": env!("CARGO_PKG_VERSION"),
            "description": format!(
                "Contact mechanics and thermal contact resistance of rough surfaces \
                 (Bahrami et al. 2004). Request bodies are JSON objects of at most {MAX_BODY} \
                 bytes with the TOML keys; numbers are SI or text with a unit (\"25mm\")."
            ),
        },
        "paths": paths,
        "components": {"schemas": schemas},
    })
}

fn operation(id: &str, summary: &str, case: &str, ok: Value, error: &Value) -> Value {
    json!({"post": {
        "operationId": id,
        "summary": summary,
        "requestBody": {"required": true, "content": {"application/json": {
            "schema": {"$ref": format!("#/components/schemas/{case}")}}}},
        "responses": {
            "200": response("The result", ok),
            "400": response("A parameter was rejected (named in the error), or the body is not a JSON object", error.clone()),
            "403": response("The request names a host the server does not answer to, or comes from a page of another origin", error.clone()),
            "408": response("The body did not arrive in time", error.clone()),
            "413": response("The body is too large", error.clone()),
            "415": response("The body is not declared Content-Type: application/json", error.clone()),
            "422": response("The model gave no trustworthy answer (not converged, load beyond the hardness law, work limit spent)", error.clone()),
            "503": response("No answer within the server's timeout (the computation is cancelled), or too many expensive requests waiting", error.clone()),
        },
    }})
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every `$ref` of `doc` that points at nothing.
    fn dangling_refs(doc: &Value) -> Vec<String> {
        fn walk(v: &Value, doc: &Value, out: &mut Vec<String>) {
            match v {
                Value::Object(m) => {
                    for (k, x) in m {
                        if k == "$ref" {
                            if let Some(r) = x.as_str() {
                                let found =
                                    r.strip_prefix('#').and_then(|p| doc.pointer(p)).is_some();
                                if !found {
                                    out.push(r.to_string());
                                }
                            }
                        } else {
                            walk(x, doc, out);
                        }
                    }
                }
                Value::Array(a) => a.iter().for_each(|x| walk(x, doc, out)),
                _ => {}
            }
        }
        let mut out = Vec::new();
        walk(doc, doc, &mut out);
        out
    }

    #[test]
    fn every_ref_resolves_and_every_endpoint_is_documented() {
        let doc = document();
        assert_eq!(dangling_refs(&doc), Vec::<String>::new());
        for (path, _) in roughcontact::registry::web() {
            assert!(
                doc["paths"][path]["post"]["responses"]["200"].is_object(),
                "{path}"
            );
        }
        // the request body of thermal holds every key thermal takes, by its TOML key
        let case = &doc["components"]["schemas"]["Case_thermal"]["properties"];
        for key in Command::Thermal
            .keys()
            .into_iter()
            .filter(|k| super::super::page::served(*k))
        {
            let found = match key.body {
                None => case[key.spelled(FrontEnd::Toml)].is_object(),
                Some(b) => case[format!("body{}", b.number())]["properties"][key.param.info().name]
                    .is_object(),
            };
            assert!(found, "{}", key.name());
        }
    }
}
