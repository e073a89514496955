//! Data tables (CSV with a header naming each column, units in the names): a reader that
//! checks every row and names the line and column of what it refuses. The measured data
//! sets (`validation`) and the parametric study read back by `fit` use it.

use std::collections::BTreeMap;

use roughcontact_core::params::Param;

/// A data file that cannot be used: the line (1-based, header = 1), the column if known.
#[derive(Debug, Clone, PartialEq)]
pub struct DataError {
    /// Line of the file (1 is the header).
    pub line: usize,
    /// The column, if the problem is one value.
    pub column: Option<String>,
    /// What is wrong.
    pub message: String,
}

impl std::fmt::Display for DataError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match &self.column {
            Some(c) => write!(f, "line {}, column {c}: {}", self.line, self.message),
            None => write!(f, "line {}: {}", self.line, self.message),
        }
    }
}

impl std::error::Error for DataError {}

/// A value of a data row that cannot be used: its column and why.
pub struct FieldError {
    column: String,
    message: String,
}

impl FieldError {
    /// An error of `column`.
    pub fn new(column: &str, message: String) -> Self {
        Self {
            column: column.to_string(),
            message,
        }
    }
}

/// One row of a data file by column name. Each column is named once, where it is read.
pub struct Fields<'a> {
    headers: &'a csv::StringRecord,
    record: &'a csv::StringRecord,
    /// The columns read as case inputs, by parameter (for errors found on resolving).
    inputs: Vec<(Param, String)>,
}

impl Fields<'_> {
    /// The value of `column`, trimmed (none if the file has no such column).
    pub fn get(&self, column: &str) -> Option<&str> {
        let i = self.headers.iter().position(|h| h.trim() == column)?;
        self.record.get(i).map(str::trim)
    }

    /// The columns' names, trimmed, in the file's order.
    pub fn headers(&self) -> Vec<&str> {
        self.headers.iter().map(str::trim).collect()
    }

    /// Whether `column` holds a value.
    pub fn has(&self, column: &str) -> bool {
        self.get(column).is_some_and(|v| !v.is_empty())
    }

    /// The text of `column` (an error if the column is missing).
    pub fn text(&self, column: &str) -> Result<String, FieldError> {
        self.get(column)
            .map(str::to_string)
            .ok_or_else(|| FieldError::new(column, "missing column".into()))
    }

    /// A number obeying `rule` (`what` says it); an empty or missing value is 0 if
    /// `default_zero`.
    pub fn number(
        &self,
        column: &str,
        default_zero: bool,
        rule: impl Fn(f64) -> bool,
        what: &str,
    ) -> Result<f64, FieldError> {
        let text = match self.get(column) {
            Some(t) if !t.is_empty() => t,
            _ if default_zero => return Ok(0.0),
            Some(_) => return Err(FieldError::new(column, "empty value".into())),
            None => return Err(FieldError::new(column, "missing column".into())),
        };
        let value: f64 = text
            .parse()
            .map_err(|_| FieldError::new(column, format!("{text:?} is not a number")))?;
        if value.is_finite() && rule(value) {
            Ok(value)
        } else {
            Err(FieldError::new(
                column,
                format!("must be finite and {what}, got {text}"),
            ))
        }
    }

    /// A measured value: positive and finite.
    pub fn measured(&self, column: &str) -> Result<f64, FieldError> {
        self.number(column, false, |x| x > 0.0, "> 0 (a measured value)")
    }

    /// Records that `column` gave `param` (an error found later on the parameter names
    /// the column: [`Fields::column_of`]).
    pub fn note_input(&mut self, param: Param, column: &str) {
        self.inputs.push((param, column.to_string()));
    }

    /// The column that gave `param`, if one did.
    pub fn column_of(&self, param: Param) -> Option<&str> {
        self.inputs
            .iter()
            .find(|(p, _)| *p == param)
            .map(|(_, c)| c.as_str())
    }

    /// Every column's value, by name.
    pub fn all(&self) -> BTreeMap<String, String> {
        self.headers
            .iter()
            .zip(self.record.iter())
            .map(|(h, v)| (h.trim().to_string(), v.trim().to_string()))
            .collect()
    }
}

/// Reads the rows of a CSV text with a header; `read` builds each row by column name
/// (`None` skips it). A file without `kept` rows (e.g. "data") is refused.
pub fn read_rows<T>(
    text: &str,
    kept: &str,
    read: impl Fn(&mut Fields) -> Result<Option<T>, FieldError>,
) -> Result<Vec<T>, DataError> {
    let mut reader = csv::Reader::from_reader(text.as_bytes());
    let headers = reader
        .headers()
        .map_err(|e| DataError {
            line: 1,
            column: None,
            message: e.to_string(),
        })?
        .clone();
    let mut rows = Vec::new();
    for (i, record) in reader.records().enumerate() {
        let line = i + 2;
        let record = record.map_err(|e| DataError {
            line,
            column: None,
            message: e.to_string(),
        })?;
        let mut fields = Fields {
            headers: &headers,
            record: &record,
            inputs: Vec::new(),
        };
        let row = read(&mut fields).map_err(|e| DataError {
            line,
            column: Some(e.column),
            message: e.message,
        })?;
        rows.extend(row);
    }
    if rows.is_empty() {
        return Err(DataError {
            line: 1,
            column: None,
            message: format!("the file has no {kept} rows"),
        });
    }
    Ok(rows)
}
