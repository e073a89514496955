//! CSV exporters over the `csv` crate. Columns and their units come from the result
//! type's JSON schema (`x-unit`), so a field added to a result type is a column here
//! without any change: the header is `name [unit]` (or `name` for a field without a
//! unit), a row is the value serialised by serde, flattened by the schema's columns.

use std::io::Write;

use roughcontact::report::SolveReport;
use schemars::JsonSchema;
use serde::Serialize;
use serde_json::Value;

use crate::error::CliError;

/// How numbers are written.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Floats {
    /// The shortest decimal that reads back exactly, without an exponent (`0.01`, `10`).
    Shortest,
    /// Scientific, the shortest mantissa that reads back exactly (`1e1`, `2.5e-6`).
    Scientific,
}

/// A column: its name and unit.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Column {
    /// Field name.
    pub name: String,
    /// Unit, if the field has one.
    pub unit: Option<String>,
}

impl Column {
    /// `name [unit]` or `name`.
    pub fn header(&self) -> String {
        match &self.unit {
            Some(u) => format!("{} [{u}]", self.name),
            None => self.name.clone(),
        }
    }
}

/// The top-level fields of `T` (flattened fields included), in declaration order.
pub fn columns<T: JsonSchema>() -> Vec<Column> {
    let schema = schemars::schema_for!(T);
    let props = schema
        .get("properties")
        .and_then(Value::as_object)
        .cloned()
        .unwrap_or_default();
    props
        .iter()
        .map(|(name, p)| Column {
            name: name.clone(),
            unit: p.get("x-unit").and_then(Value::as_str).map(str::to_string),
        })
        .collect()
}

fn number(v: f64, floats: Floats) -> String {
    if !v.is_finite() {
        return String::new();
    }
    match floats {
        Floats::Shortest => v.to_string(),
        Floats::Scientific => format!("{v:e}"),
    }
}

/// One CSV field of a JSON value.
fn field(v: &Value, floats: Floats) -> String {
    match v {
        Value::Null => String::new(),
        Value::Bool(b) => b.to_string(),
        Value::Number(n) => match (n.as_u64(), n.as_i64(), n.as_f64()) {
            (Some(u), _, _) => u.to_string(),
            (_, Some(i), _) => i.to_string(),
            (_, _, Some(f)) => number(f, floats),
            _ => n.to_string(),
        },
        Value::String(s) => s.clone(),
        other => other.to_string(),
    }
}

/// Writes rows of one result type, header first.
pub struct RowWriter<W: Write> {
    csv: csv::Writer<W>,
    columns: Vec<Column>,
    floats: Floats,
}

impl<W: Write> RowWriter<W> {
    /// A writer for rows of `T`; writes the header unless `header` is false (appending).
    pub fn new<T: JsonSchema>(out: W, floats: Floats, header: bool) -> Result<Self, CliError> {
        let mut csv = csv::WriterBuilder::new()
            .has_headers(false)
            .from_writer(out);
        let columns = columns::<T>();
        if header {
            csv.write_record(columns.iter().map(Column::header))
                .map_err(csv_error)?;
        }
        Ok(Self {
            csv,
            columns,
            floats,
        })
    }

    /// The header line of rows of `T` (without the newline).
    pub fn header_line<T: JsonSchema>() -> String {
        columns::<T>()
            .iter()
            .map(Column::header)
            .collect::<Vec<_>>()
            .join(",")
    }

    /// Writes one row and flushes it (a killed process leaves at most a partial last row).
    pub fn row<T: Serialize>(&mut self, value: &T) -> Result<(), CliError> {
        let v = serde_json::to_value(value)?;
        let fields: Vec<String> = self
            .columns
            .iter()
            .map(|c| field(v.get(&c.name).unwrap_or(&Value::Null), self.floats))
            .collect();
        self.csv.write_record(&fields).map_err(csv_error)?;
        self.csv.flush()?;
        Ok(())
    }

    /// Flushes.
    pub fn finish(mut self) -> Result<W, CliError> {
        self.csv.flush()?;
        self.csv
            .into_inner()
            .map_err(|e| CliError::Other(e.to_string()))
    }
}

fn csv_error(e: csv::Error) -> CliError {
    match e.into_kind() {
        csv::ErrorKind::Io(io) => CliError::from(io),
        other => CliError::Other(format!("{other:?}")),
    }
}

/// Writes a columnar value (a struct of equal-length arrays, such as a profile) as CSV:
/// one column per field, numbers in scientific notation, non-finite values empty.
pub fn columnar<T: Serialize + JsonSchema>(value: &T) -> Result<Vec<u8>, CliError> {
    let v = serde_json::to_value(value)?;
    let cols = columns::<T>();
    // a column that is null (not defined for this case) is written empty
    let arrays: Vec<Option<&Vec<Value>>> = cols
        .iter()
        .map(|c| v.get(&c.name).and_then(Value::as_array))
        .collect();
    let mut w = csv::WriterBuilder::new()
        .has_headers(false)
        .from_writer(Vec::new());
    w.write_record(cols.iter().map(Column::header))
        .map_err(csv_error)?;
    let rows = arrays.iter().flatten().map(|a| a.len()).max().unwrap_or(0);
    for i in 0..rows {
        w.write_record(arrays.iter().map(|a| {
            field(
                a.and_then(|a| a.get(i)).unwrap_or(&Value::Null),
                Floats::Scientific,
            )
        }))
        .map_err(csv_error)?;
    }
    w.into_inner().map_err(|e| CliError::Other(e.to_string()))
}

/// The radial profiles of a solution as CSV (the full model's for both models); none for a
/// flat-flat joint.
pub fn profile_csv(r: &SolveReport) -> Option<Result<Vec<u8>, CliError>> {
    Some(match r {
        SolveReport::Full(f) => columnar(&f.profile),
        SolveReport::Approx(a) => columnar(&a.profile),
        SolveReport::Both(b) => columnar(&b.full.profile),
        SolveReport::Conforming(_) => return None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Serialize, JsonSchema)]
    struct Row {
        /// N
        #[schemars(extend("x-unit" = "N"))]
        load: f64,
        count: usize,
        note: Option<String>,
    }

    #[test]
    fn rows_from_the_schema() {
        let mut w = RowWriter::new::<Row>(Vec::new(), Floats::Scientific, true).unwrap();
        w.row(&Row {
            load: 10.0,
            count: 3,
            note: Some("a, b".into()),
        })
        .unwrap();
        w.row(&Row {
            load: f64::NAN,
            count: 0,
            note: None,
        })
        .unwrap();
        let text = String::from_utf8(w.finish().unwrap()).unwrap();
        assert_eq!(text, "load [N],count,note\n1e1,3,\"a, b\"\n,0,\n");
        assert_eq!(number(0.01, Floats::Shortest), "0.01");
        assert_eq!(
            number(66666.66666666664, Floats::Shortest),
            "66666.66666666664"
        );
    }
}
