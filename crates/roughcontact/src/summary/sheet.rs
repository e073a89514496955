//! The summary as data ([`Summary`], [`Section`], [`Table`], [`Columns`]), the trait
//! each result's summary implements ([`Summarise`]) and the numbers with units a person
//! reads ([`length`], [`pressure`], [`force`], [`area`], [`significant`]). The summaries
//! of the commands, beside this file, build on it.

use std::fmt::Write as _;

use roughcontact_core::diagnostics::Diagnostics;
use roughcontact_core::message::Message;
use roughcontact_core::params::FrontEnd;

/// A result that has a readable summary and diagnostics.
pub trait Summarise {
    /// The summary, as data.
    fn summary(&self) -> Summary;
    /// The notes and warnings that go with the summary.
    fn diagnostics(&self) -> Vec<&Diagnostics>;
}

/// A command's summary: its sections, in order.
#[derive(Debug, Default, Clone, PartialEq)]
pub struct Summary {
    /// The sections.
    pub sections: Vec<Section>,
}

/// One section of a summary.
#[derive(Debug, Clone, PartialEq)]
pub enum Section {
    /// A titled table of `(label, value with unit)` rows.
    Table(Table),
    /// A table of several columns (the validations' programmes and specimens).
    Columns(Columns),
    /// Lines of text: a heading or notes (ends with a newline); a message, so that a key
    /// it names is spelled as the front end writes it.
    Text(Message),
}

impl Section {
    /// A text section.
    pub fn text(text: impl Into<Message>) -> Self {
        Section::Text(text.into())
    }
}

impl Summary {
    /// A summary of `sections`.
    pub fn of(sections: impl IntoIterator<Item = Section>) -> Self {
        Self {
            sections: sections.into_iter().collect(),
        }
    }

    /// The summary as text (ends with a newline), keys spelled for `front_end`.
    pub fn render(&self, front_end: FrontEnd) -> String {
        self.sections
            .iter()
            .map(|s| match s {
                Section::Table(t) => t.render(),
                Section::Columns(c) => c.render(),
                Section::Text(t) => t.render(front_end),
            })
            .collect()
    }

    /// Its two-column tables (what the web page shows).
    pub fn tables(&self) -> Vec<&Table> {
        self.sections
            .iter()
            .filter_map(|s| match s {
                Section::Table(t) => Some(t),
                _ => None,
            })
            .collect()
    }
}

impl From<Table> for Summary {
    fn from(t: Table) -> Self {
        Summary::of([Section::Table(t)])
    }
}

impl From<Table> for Section {
    fn from(t: Table) -> Self {
        Section::Table(t)
    }
}

impl From<Columns> for Section {
    fn from(c: Columns) -> Self {
        Section::Columns(c)
    }
}

fn scaled(value: f64, units: &[(&str, f64)]) -> String {
    if !value.is_finite() {
        return format!("{value}");
    }
    if value == 0.0 {
        return format!("0 {}", units[0].0);
    }
    let unit = units
        .iter()
        .find(|(_, f)| value.abs() >= *f * 0.999_999_5)
        .unwrap_or(&units[units.len() - 1]);
    format!("{} {}", significant(value / unit.1, 5), unit.0)
}

/// A number with `digits` significant digits, without trailing zeros.
pub fn significant(value: f64, digits: usize) -> String {
    if value == 0.0 || !value.is_finite() {
        return format!("{value}");
    }
    let magnitude = value.abs().log10().floor() as i32;
    if !(-4..=6).contains(&magnitude) {
        return format!("{:.*e}", digits.saturating_sub(1), value);
    }
    let decimals = (digits as i32 - 1 - magnitude).max(0) as usize;
    let s = format!("{value:.decimals$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// A length in m, mm, um or nm.
pub fn length(m: f64) -> String {
    scaled(m, &[("m", 1.0), ("mm", 1e-3), ("um", 1e-6), ("nm", 1e-9)])
}

/// A pressure in GPa, MPa, kPa or Pa.
pub fn pressure(pa: f64) -> String {
    scaled(pa, &[("GPa", 1e9), ("MPa", 1e6), ("kPa", 1e3), ("Pa", 1.0)])
}

/// A force in MN, kN, N or mN.
pub fn force(n: f64) -> String {
    scaled(n, &[("MN", 1e6), ("kN", 1e3), ("N", 1.0), ("mN", 1e-3)])
}

/// An area in m^2, mm^2 or um^2.
pub fn area(m2: f64) -> String {
    scaled(m2, &[("m^2", 1.0), ("mm^2", 1e-6), ("um^2", 1e-12)])
}

/// A value in `si_unit` with a readable prefix where the unit has a family here (m, Pa,
/// N, m^2), else the number and the unit.
pub fn with_unit(value: f64, si_unit: Option<&str>) -> String {
    match si_unit {
        Some("m") => length(value),
        Some("Pa") => pressure(value),
        Some("N") => force(value),
        Some("m^2") => area(value),
        Some(u) => format!("{} {u}", significant(value, 5)),
        None => significant(value, 5),
    }
}

/// A two-column table with a title (or none: a text section before it is its heading).
#[derive(Debug, Default, Clone, PartialEq)]
pub struct Table {
    title: Option<String>,
    rows: Vec<(String, String)>,
}

impl Table {
    /// A table titled `title`.
    pub fn new(title: impl Into<String>) -> Self {
        Self {
            title: Some(title.into()),
            rows: Vec::new(),
        }
    }

    /// A table without a title line.
    pub fn untitled() -> Self {
        Self::default()
    }

    /// Adds a row.
    pub fn row(&mut self, label: impl Into<String>, value: impl Into<String>) -> &mut Self {
        self.rows.push((label.into(), value.into()));
        self
    }

    /// Adds a blank separator row.
    pub fn gap(&mut self) -> &mut Self {
        self.rows.push((String::new(), String::new()));
        self
    }

    /// The title (as given: a leading newline spaces it from the table before).
    pub fn title(&self) -> &str {
        self.title.as_deref().unwrap_or("")
    }

    /// The rows, `(label, value with unit)`; a gap is an empty pair.
    pub fn rows(&self) -> &[(String, String)] {
        &self.rows
    }

    /// The title without the spacing around it (for a front end that lays out its own).
    pub fn heading(&self) -> &str {
        self.title().trim()
    }

    /// The rows without gaps and without the text layout's indentation (for a front end
    /// that lays out its own: the web page, Python's `summary()`).
    pub fn shown_rows(&self) -> Vec<(&str, &str)> {
        self.rows
            .iter()
            .filter(|(l, v)| !(l.is_empty() && v.is_empty()))
            .map(|(l, v)| (l.trim(), v.trim()))
            .collect()
    }

    /// The table as text.
    pub fn render(&self) -> String {
        let width = self
            .rows
            .iter()
            .map(|(l, _)| l.chars().count())
            .max()
            .unwrap_or(0);
        let mut out = String::new();
        if let Some(title) = &self.title {
            let _ = writeln!(out, "{title}");
        }
        for (label, value) in &self.rows {
            if label.is_empty() && value.is_empty() {
                out.push('\n');
            } else {
                let _ = writeln!(out, "  {label:<width$}  {value}");
            }
        }
        out
    }
}

/// A table of several columns: a header and rows of cells, each column of a fixed width,
/// the first left-aligned and the others right-aligned (names, then numbers).
#[derive(Debug, Clone, PartialEq)]
pub struct Columns {
    /// Each column's width, characters.
    pub widths: Vec<usize>,
    /// The column headings.
    pub header: Vec<String>,
    /// The rows' cells (numbers already with their units, `12.3 %`).
    pub rows: Vec<Vec<String>>,
}

impl Columns {
    /// A table with these headings and widths.
    pub fn new(header: &[&str], widths: &[usize]) -> Self {
        Self {
            widths: widths.to_vec(),
            header: header.iter().map(|h| h.to_string()).collect(),
            rows: Vec::new(),
        }
    }

    /// Adds a row.
    pub fn row(&mut self, cells: Vec<String>) -> &mut Self {
        self.rows.push(cells);
        self
    }

    fn line(&self, cells: &[String], out: &mut String) {
        out.push_str("  ");
        for (i, (cell, &w)) in cells.iter().zip(&self.widths).enumerate() {
            if i == 0 {
                let _ = write!(out, "{cell:<w$}");
            } else {
                let _ = write!(out, " {cell:>w$}");
            }
        }
        out.push('\n');
    }

    /// The table as text.
    pub fn render(&self) -> String {
        let mut out = String::new();
        self.line(&self.header, &mut out);
        for r in &self.rows {
            self.line(r, &mut out);
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn engineering_units() {
        assert_eq!(length(0.202_980_9e-3), "202.98 um");
        assert_eq!(length(0.025), "25 mm");
        assert_eq!(pressure(579.43e6), "579.43 MPa");
        assert_eq!(pressure(112.1e9), "112.1 GPa");
        assert_eq!(force(50.0), "50 N");
        assert_eq!(significant(123.164_28, 5), "123.16");
        assert_eq!(significant(1.2e-7, 3), "1.20e-7");
    }

    #[test]
    fn columns_render_as_the_validations_printed_them() {
        let mut c = Columns::new(&["group", "points", "lumped"], &[8, 6, 10]);
        c.row(vec!["He".into(), "12".into(), format!("{:.3}", 1.0456)]);
        assert_eq!(
            c.render(),
            format!(
                "  {:<8} {:>6} {:>10}\n  {:<8} {:>6} {:>10.3}\n",
                "group", "points", "lumped", "He", 12, 1.0456
            )
        );
    }
}
