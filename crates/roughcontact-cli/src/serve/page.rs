//! The page: a form generated from the parameter table, and what the page shows of a case
//! ([`view`]: the CLI's summary, the figures as SVG drawn by [`crate::figures`], the
//! downloads).

use std::fmt::Write as _;

use roughcontact::case::CaseSpec;
use roughcontact::diagnostics::Level;
use roughcontact::params::{Command, FrontEnd, Group, Key, Kind, Param};
use roughcontact::report;
use roughcontact::Solver;
use schemars::JsonSchema;
use serde::Serialize;

use super::http::{ApiError, ErrorDetail};
use crate::figures;
use crate::output::Summarise;

/// The command whose keys the form holds (its groups include those of hertz and solve).
pub const FORM_COMMAND: Command = Command::Thermal;

/// Loads of the R_j-against-load figure: this many, from a tenth of the case's load to ten
/// times it, evenly in log.
pub const LOAD_POINTS: usize = 17;

/// One section of the summary: a title and its rows, as the CLI prints them.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct Section {
    /// The title line.
    pub title: String,
    /// `(label, value with unit)` rows.
    pub rows: Vec<(String, String)>,
}

/// What the page shows of a case.
#[derive(Debug, Clone, Serialize, JsonSchema)]
pub struct View {
    /// The summary of `thermal` (of `solve` when the case has no thermal inputs), as the
    /// CLI's table output.
    pub summary: Vec<Section>,
    /// Warnings, with parameters by their TOML keys.
    pub warnings: Vec<String>,
    /// Notes.
    pub notes: Vec<String>,
    /// The pressure against Hertz (the figure of `solve --plot`), SVG; null for a
    /// flat-flat joint.
    pub pressure_svg: Option<String>,
    /// R_j, R_s and R_L against the load from a tenth to ten times the case's (the figure
    /// of `thermal --load A:B --plot`), SVG; null without the thermal inputs.
    pub resistance_svg: Option<String>,
    /// Persson's A/A0, u/h_rms and (with a conductivity) h_j h_rms/k_s against the
    /// pressure on the case's spectrum (the figure of `persson --plot`), SVG, when the
    /// case's law takes the spectrum (`asperity_model = "persson"`): over the pressures the
    /// law sees (P0/1000 to P0 of a sphere; p/100 to 100 p of a flat).
    pub spectrum_svg: Option<String>,
    /// Why there are no thermal results (the mechanics are shown without them).
    pub thermal_error: Option<ErrorDetail>,
    /// The result as the CLI's `--format json` prints it: `thermal`'s, or `solve`'s when
    /// there are no thermal results.
    pub result: serde_json::Value,
    /// The case as a TOML case file (SI values), loadable by the CLI.
    pub case_toml: String,
    /// The radial profiles as `solve --profile` writes them, CSV; null for a flat-flat
    /// joint.
    pub profile_csv: Option<String>,
}

/// The sections of a summary from its tables' data (titles trimmed, gaps left out): the
/// page shows what the CLI's table shows, without reading its text back.
pub fn sections(summary: &crate::output::Summary) -> Vec<Section> {
    summary
        .tables()
        .into_iter()
        .map(|t| Section {
            title: t.heading().to_string(),
            rows: t
                .shown_rows()
                .into_iter()
                .map(|(l, v)| (l.to_string(), v.to_string()))
                .collect(),
        })
        .collect()
}

fn svg(chart: Option<figures::chart::Chart>) -> Result<Option<String>, ApiError> {
    chart
        .map(|c| figures::chart::svg(&c).map_err(|e| ApiError::internal(&e)))
        .transpose()
}

/// Pressures of the spectrum figure, evenly in log.
pub const SPECTRUM_POINTS: usize = 31;

/// Persson's theory on the case's spectrum at [`SPECTRUM_POINTS`] pressures from `lo` to
/// `hi` (Pa): the case's keys that `persson` takes.
fn spectrum_report(case: &CaseSpec, lo: f64, hi: f64) -> Result<report::PerssonReport, ApiError> {
    let pressures: Vec<f64> = (0..SPECTRUM_POINTS)
        .map(|i| lo * (hi / lo).powf(i as f64 / (SPECTRUM_POINTS - 1) as f64))
        .collect();
    report::persson(
        &case.for_command(Command::Persson),
        Some(&pressures),
        &[],
        None,
    )
    .map_err(|e| ApiError::solve(&e))
}

/// A flat-flat joint under Persson's law: the `persson` command's answer at the case's
/// pressure, with its figure around it (the flat-flat model has no such law).
fn persson_view(case: &CaseSpec, pressure: f64) -> Result<View, ApiError> {
    let one = report::persson(
        &case.for_command(Command::Persson),
        Some(&[pressure]),
        &[],
        None,
    )
    .map_err(|e| ApiError::solve(&e))?;
    let range = spectrum_report(case, pressure / 100.0, pressure * 100.0)?;
    let (warnings, notes) = rendered(&one);
    Ok(View {
        summary: sections(&one.summary()),
        warnings,
        notes,
        pressure_svg: None,
        resistance_svg: None,
        spectrum_svg: svg(figures::persson_chart(&range))?,
        thermal_error: None,
        result: to_value(&one)?,
        case_toml: case.to_toml(),
        profile_csv: None,
    })
}

/// What the page shows of `case`.
pub fn view(case: &CaseSpec, solver: &Solver) -> Result<View, ApiError> {
    let spectral = case.law().capabilities().takes_spectrum;
    if let (true, Some(p), Ok(roughcontact::case::Geometry::Flat)) =
        (spectral, case.number(Param::Pressure), case.geometry())
    {
        return persson_view(case, p);
    }
    let solved = report::solve(case, solver).map_err(|e| ApiError::solve(&e))?;
    // the law's own curve over the local pressures it sees, P0/1000 to P0
    let spectrum_svg = match (&solved, spectral) {
        (report::SolveReport::Full(f), true) => {
            let p0 = f.contact.max_pressure;
            svg(figures::persson_chart(&spectrum_report(
                case,
                p0 / 1000.0,
                p0,
            )?))?
        }
        _ => None,
    };
    let profile_csv = crate::output::csv::profile_csv(&solved)
        .map(|r| r.map(|b| String::from_utf8_lossy(&b).into_owned()))
        .transpose()
        .map_err(|e| ApiError::internal(&e.to_string()))?;
    let pressure_svg = svg(figures::solve_chart(&solved))?;
    let (summary, diagnostics, result, thermal_error, resistance_svg) =
        match report::thermal(case, solver) {
            Ok(t) => {
                let chart = resistance_against_load(case, solver);
                (t.summary(), rendered(&t), to_value(&t)?, None, svg(chart)?)
            }
            Err(e) => (
                solved.summary(),
                rendered(&solved),
                to_value(&solved)?,
                Some(ApiError::solve(&e).body().error.clone()),
                None,
            ),
        };
    let (warnings, notes) = diagnostics;
    Ok(View {
        summary: sections(&summary),
        warnings,
        notes,
        pressure_svg,
        resistance_svg,
        spectrum_svg,
        thermal_error,
        result,
        case_toml: case.to_toml(),
        profile_csv,
    })
}

fn to_value<T: Serialize>(value: &T) -> Result<serde_json::Value, ApiError> {
    serde_json::to_value(value).map_err(|e| ApiError::internal(&e.to_string()))
}

fn rendered<S: Summarise>(r: &S) -> (Vec<String>, Vec<String>) {
    let (mut warnings, mut notes) = (Vec::new(), Vec::new());
    for d in r.diagnostics() {
        for (level, message) in d.rendered(FrontEnd::Toml) {
            match level {
                Level::Warning => warnings.push(message),
                Level::Note => notes.push(message),
            }
        }
    }
    (warnings, notes)
}

/// The R_j-against-load figure of `case` ([`LOAD_POINTS`] loads around its own); none
/// when the case has no load or no row has a resistance.
fn resistance_against_load(case: &CaseSpec, solver: &Solver) -> Option<figures::chart::Chart> {
    let load = case.load().ok()?;
    let loads: Vec<f64> = (0..LOAD_POINTS)
        .map(|i| load * 10f64.powf(-1.0 + 2.0 * i as f64 / (LOAD_POINTS - 1) as f64))
        .collect();
    let rows = report::thermal_range(case, Param::Load, &loads, solver).ok()?;
    figures::resistance_chart(&rows, false, Some(load))
}

fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            c => out.push(c),
        }
    }
    out
}

/// The input of one key: a select for a choice, else a text box that takes a number with
/// a unit as the CLI does.
fn field(key: Key, label: &str) -> String {
    let info = key.param.info();
    let name = escape(&key.spelled(FrontEnd::Toml));
    let help = escape(&key.help());
    let select = |empty: String, options: Vec<(&str, &str)>| {
        let mut s = format!("<select name=\"{name}\" id=\"f-{name}\" title=\"{help}\">");
        let _ = write!(s, "<option value=\"\">{}</option>", escape(&empty));
        for (value, title) in options {
            let _ = write!(
                s,
                "<option value=\"{0}\" title=\"{1}\">{0}</option>",
                escape(value),
                escape(title)
            );
        }
        s.push_str("</select>");
        s
    };
    let input = match info.kind {
        Kind::Choice(choice) => select(
            format!("default ({})", choice.default),
            choice.values.iter().map(|v| (v.name, v.help)).collect(),
        ),
        Kind::Material => select(
            "none".into(),
            roughcontact::materials::library()
                .iter()
                .map(|m| (m.name.as_str(), m.title.as_str()))
                .collect(),
        ),
        _ => format!(
            "<input name=\"{name}\" id=\"f-{name}\" placeholder=\"{}\" title=\"{help}\" \
             autocomplete=\"off\" spellcheck=\"false\">",
            escape(info.example)
        ),
    };
    format!(
        "<div class=\"field\"><label for=\"f-{name}\" title=\"{help}\">{}</label>{input}\
         <div class=\"msg\" data-for=\"{name}\"></div></div>\n",
        escape(label)
    )
}

/// Whether the server takes `key`: not a file (requests never touch the file system), nor
/// the options of reading one.
pub fn served(key: Key) -> bool {
    let info = key.param.info();
    info.kind != Kind::File && !matches!(info.group, Group::Surface | Group::Heights)
}

/// The form: the effective keys of [`FORM_COMMAND`] by group, then the per-body keys.
pub fn form() -> String {
    let keys: Vec<Key> = FORM_COMMAND
        .keys()
        .into_iter()
        .filter(|k| served(*k))
        .collect();
    let mut groups: Vec<Group> = Vec::new();
    for k in &keys {
        let g = k.param.info().group;
        if !groups.contains(&g) {
            groups.push(g);
        }
    }
    let mut out = String::new();
    for (i, g) in groups.iter().enumerate() {
        let fields: String = keys
            .iter()
            .filter(|k| k.body.is_none() && k.param.info().group == *g)
            .map(|k| field(*k, &k.label()))
            .collect();
        let open = if matches!(g, Group::Contact | Group::Thermal) {
            " open"
        } else {
            ""
        };
        let _ = writeln!(
            out,
            "<details{open}><summary>{}</summary><div class=\"grid\">{fields}</div></details>",
            escape(g.heading())
        );
        if i == 0 {
            // Per-body values right after the contact's effective ones.
            let per_body: String = keys
                .iter()
                .filter(|k| k.body.is_some())
                .map(|k| field(*k, &k.label()))
                .collect();
            let _ = writeln!(
                out,
                "<details><summary>Per body (1 and 2; instead of the effective values)</summary>\
                 <div class=\"grid\">{per_body}</div></details>"
            );
        }
    }
    out
}

/// The whole page (no external resources).
pub fn html() -> String {
    include_str!("page.html")
        .replace("{{FORM}}", &form())
        .replace("{{VERSION}}", env!("CARGO_PKG_VERSION"))
        .replace("{{STYLE}}", include_str!("page.css"))
        .replace("{{EXAMPLE}}", &example_json())
        .replace("{{SCRIPT}}", include_str!("page.js"))
}

/// The example case of the page's "Table 1 case" button: `examples/table1-thermal.toml`
/// as a JSON object, `</` escaped for a script element.
fn example_json() -> String {
    let table: toml::Table = include_str!("../../../../examples/table1-thermal.toml")
        .parse()
        .unwrap_or_default();
    let keys: serde_json::Map<String, serde_json::Value> = table
        .into_iter()
        .filter(|(k, _)| !roughcontact::case::DESCRIPTIVE_KEYS.contains(&k.as_str()))
        .map(|(k, v)| {
            let text = match v {
                toml::Value::String(s) => s,
                other => other.to_string(),
            };
            (k, serde_json::Value::String(text))
        })
        .collect();
    serde_json::Value::Object(keys)
        .to_string()
        .replace("</", "<\\/")
}

#[cfg(test)]
mod tests {
    use super::*;
    use roughcontact::summary::{Summary, Table};

    #[test]
    fn sections_are_the_tables_data() {
        let mut t = Table::new("Title line");
        t.row("max pressure P0", "314.32 MPa   (P0/P0_Hz = 0.54246)")
            .gap()
            .row("alpha, tau (Eqs. 22, 23)", "0.85556, 123.16");
        let mut u = Table::new("\nSecond");
        u.row("x", "1 m").row("", "a continued value");
        assert_eq!(
            sections(&Summary::of([t.into(), u.into()])),
            vec![
                Section {
                    title: "Title line".into(),
                    rows: vec![
                        (
                            "max pressure P0".into(),
                            "314.32 MPa   (P0/P0_Hz = 0.54246)".into()
                        ),
                        ("alpha, tau (Eqs. 22, 23)".into(), "0.85556, 123.16".into()),
                    ],
                },
                Section {
                    title: "Second".into(),
                    rows: vec![
                        ("x".into(), "1 m".into()),
                        ("".into(), "a continued value".into())
                    ],
                },
            ]
        );
    }

    #[test]
    fn the_form_has_every_key_once_and_escapes_its_texts() {
        let page = html();
        for key in FORM_COMMAND.keys() {
            if !served(key) {
                let name = key.spelled(FrontEnd::Toml);
                assert!(!page.contains(&format!(" name=\"{name}\"")), "{name}");
                continue;
            }
            let name = key.spelled(FrontEnd::Toml);
            assert_eq!(
                page.matches(&format!(" name=\"{name}\"")).count(),
                1,
                "{name}"
            );
            assert_eq!(
                page.matches(&format!("data-for=\"{name}\"")).count(),
                1,
                "{name}"
            );
        }
        assert!(!page.contains("{{"), "a placeholder was left");
        assert_eq!(
            escape("<a href=\"x\">'&"),
            "&lt;a href=&quot;x&quot;&gt;&#39;&amp;"
        );
    }
}
