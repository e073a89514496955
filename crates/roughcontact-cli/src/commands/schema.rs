//! `roughcontact schema`: the JSON Schemas of the outputs, from the result types themselves
//! (schemars), each with its `schema_version` ([`roughcontact::schema`]).

use std::path::PathBuf;

use clap::Args;
use roughcontact::schema::json_schema;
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
    /// The command that writes it.
    pub written_by: &'static str,
    /// Its JSON Schema.
    pub schema: fn() -> Value,
}

use roughcontact::report as r;
use roughcontact::study::{self as st, calibrate, held_out, validation};
use roughcontact::{fit, heightmap, materials, sweep, trace};

fn output<T: schemars::JsonSchema>(name: &'static str, written_by: &'static str) -> Output {
    Output {
        name,
        written_by,
        schema: json_schema::<T>,
    }
}

/// Every JSON output, in the order of the commands.
pub fn outputs() -> Vec<Output> {
    #[allow(unused_mut)]
    let mut all = vec![
        output::<r::HertzReport>("hertz", "hertz --format json"),
        output::<r::SolveReport>("solve", "solve --format json"),
        output::<r::CompareReport>("compare", "compare --format json"),
        output::<r::ThermalOutcome>("thermal", "thermal --format json (one load)"),
        output::<sweep::SweepRow>("sweep-row", "sweep --format jsonl (each line)"),
        output::<r::GasReport>("gas", "gas --format json"),
        output::<materials::MaterialsReport>("materials", "materials --format json"),
        output::<trace::SurfaceReport>("surface", "surface --format json (a profile)"),
        output::<heightmap::MapReport>("surface-map", "surface --format json (a height map)"),
        output::<st::UncertaintyReport>("uncertainty", "uncertainty --format json"),
        output::<st::DeterministicReport>("deterministic", "deterministic --format json"),
        output::<calibrate::CalibrationReport>("calibrate", "calibrate --format json"),
        output::<fit::FitReport>("fit", "fit --format json"),
        output::<validation::ThermalValidation>(
            "validate-thermal",
            "validate thermal --format json",
        ),
        output::<validation::ConformingValidation>(
            "validate-conforming",
            "validate conforming --format json",
        ),
        output::<held_out::CalibrationValidation>(
            "validate-calibration",
            "validate calibration --format json",
        ),
        output::<validation::GasValidation>("validate-gas", "validate gas --format json"),
    ];
    #[cfg(feature = "serve")]
    all.push(output::<crate::serve::http::ErrorBody>(
        "serve-error",
        "serve: an error answer of the JSON API",
    ));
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
