//! `roughcontact schema`: the JSON Schemas of the outputs, from the result types themselves
//! (schemars), each with its `schema_version` ([`roughcontact::schema`]).

use std::path::PathBuf;

use clap::Args;

use serde_json::Value;

use crate::error::CliError;
use crate::output::{self, file};

/// Arguments of `roughcontact schema`.
#[derive(Debug, Args)]
pub struct SchemaArgs {
    /// The output whose schema to print (`roughcontact schema` lists them).
    output: Option<String>,
    /// Write every schema as DIR/<output>.schema.json instead (DIR must exist).
    #[arg(long, value_name = "DIR", conflicts_with = "output")]
    out_dir: Option<PathBuf>,
}

/// One JSON output of the tool: its name, what writes it, its schema.
pub struct Output {
    /// The name `roughcontact schema NAME` takes (and the file's stem).
    pub name: &'static str,
    /// The command line that writes it.
    pub written_by: String,
    /// Its JSON Schema.
    pub schema: fn() -> Value,
}

/// Every JSON output: the registered commands' ([`roughcontact::registry::outputs`]), in
/// their order, then the web API's error answer (the front end's own).
pub fn outputs() -> Vec<Output> {
    #[allow(unused_mut)]
    let mut all: Vec<Output> = roughcontact::registry::outputs()
        .map(|o| Output {
            name: o.name,
            written_by: format!(
                "{} --format {}{}",
                o.command,
                if o.lines { "jsonl" } else { "json" },
                if o.when.is_empty() {
                    String::new()
                } else {
                    format!(" ({})", o.when)
                }
            ),
            schema: o.schema,
        })
        .collect();
    #[cfg(feature = "serve")]
    all.push(Output {
        name: "serve-error",
        written_by: "serve: an error answer of the JSON API".into(),
        schema: roughcontact::schema::json_schema::<crate::serve::http::ErrorBody>,
    });
    all
}

fn pretty(value: &Value) -> Result<String, CliError> {
    let mut text = serde_json::to_string_pretty(value)?;
    text.push('\n');
    Ok(text)
}

/// Runs the command.
pub fn run(args: &SchemaArgs) -> Result<(), CliError> {
    let all = outputs();
    if let Some(dir) = &args.out_dir {
        let dir = file::existing_dir(dir, "--out-dir")?;
        for o in &all {
            let path = dir.join(format!("{}.schema.json", o.name));
            file::write_whole(&path, pretty(&(o.schema)())?.as_bytes())?;
        }
        return Ok(());
    }
    match &args.output {
        None => {
            let width = all.iter().map(|o| o.name.len()).max().unwrap_or(0);
            let mut text = format!(
                "JSON outputs (schema_version {}): roughcontact schema NAME prints one\n",
                roughcontact::schema::SCHEMA_VERSION
            );
            for o in &all {
                text.push_str(&format!("  {:width$}  {}\n", o.name, o.written_by));
            }
            output::write_stdout(&text)
        }
        Some(name) => match all.iter().find(|o| o.name == name) {
            Some(o) => output::write_stdout(&pretty(&(o.schema)())?),
            None => Err(CliError::Input(format!(
                "schema {name}: no such output; one of: {}",
                all.iter().map(|o| o.name).collect::<Vec<_>>().join(", ")
            ))),
        },
    }
}
