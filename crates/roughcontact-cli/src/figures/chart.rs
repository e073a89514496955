//! A small line/point chart drawn once as SVG (plotters), written as SVG or rendered from
//! that SVG to PNG (resvg: antialiased, rotated axis labels), so both files are the same
//! picture; its data beside it as CSV. The font the SVG names (sans-serif) is the embedded
//! DejaVu Sans, for the layout and the PNG alike (no system fonts).

// without the renderer the chart's drawing fields are built but never read
#![cfg_attr(not(feature = "figures"), allow(dead_code))]

use std::path::Path;

use crate::error::CliError;

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// Solid line.
    Line,
    /// Dashed line.
    Dashed,
    /// Markers only.
    Points,
    /// Filled rectangles: points `2k` and `2k + 1` are opposite corners of bar `k`.
    Bars,
}

/// One data series.
#[derive(Debug, Clone)]
pub struct Series {
    /// Legend label.
    pub label: String,
    /// x values.
    pub x: Vec<f64>,
    /// y values.
    pub y: Vec<f64>,
    /// Line, dashed or points.
    pub kind: Kind,
    /// Palette index.
    pub color: usize,
}

impl Series {
    /// A series.
    pub fn new(
        label: impl Into<String>,
        x: Vec<f64>,
        y: Vec<f64>,
        kind: Kind,
        color: usize,
    ) -> Self {
        Self {
            label: label.into(),
            x,
            y,
            kind,
            color,
        }
    }
}

/// A chart: axes, series, optional vertical markers.
#[derive(Debug, Clone, Default)]
pub struct Chart {
    /// Title (figure number and content).
    pub title: String,
    /// x quantity with unit, e.g. "r (mm)".
    pub x_label: String,
    /// y quantity with unit, e.g. "P (MPa)".
    pub y_label: String,
    /// Logarithmic x axis.
    pub x_log: bool,
    /// Logarithmic y axis.
    pub y_log: bool,
    /// Series.
    pub series: Vec<Series>,
    /// Vertical markers `(x, label)`.
    pub vlines: Vec<(f64, String)>,
    /// Fixed axis ranges (else from the data).
    pub x_range: Option<(f64, f64)>,
    /// Fixed y range.
    pub y_range: Option<(f64, f64)>,
    /// Where the legend goes (chosen per figure so that it covers no data).
    pub legend: Legend,
    /// Names of the y axis's whole-number positions (a categorical axis: y = 0, 1, ...).
    pub y_categories: Vec<String>,
}

/// Legend position.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Legend {
    /// Upper right (default).
    #[default]
    UpperRight,
    /// Upper left.
    UpperLeft,
    /// Upper middle.
    UpperMiddle,
    /// Lower left.
    LowerLeft,
    /// Lower right.
    LowerRight,
}

/// Width and height in pixels (readable at 600 px wide).
pub const SIZE: (u32, u32) = (900, 620);

/// Why a picture cannot be drawn by a build without its renderer.
#[cfg(not(feature = "figures"))]
const NO_RENDERER: &str = "this roughcontact was built without its picture renderer (cargo \
    feature `figures`): install it with the default features to draw";

#[cfg(feature = "figures")]
#[path = "draw.rs"]
mod draw;
#[cfg(feature = "figures")]
pub use draw::{png_of_svg, register_fonts, svg};

/// The chart as the text of an SVG file: not in this build.
#[cfg(not(feature = "figures"))]
pub fn svg(_chart: &Chart) -> Result<String, String> {
    Err(NO_RENDERER.into())
}

/// The PNG of an SVG text: not in this build.
#[cfg(not(feature = "figures"))]
pub fn png_of_svg(_svg: &str) -> Result<Vec<u8>, String> {
    Err(NO_RENDERER.into())
}

/// Refuses, naming `what` (a flag or a path), a picture this build cannot draw.
pub fn require_renderer(what: &str) -> Result<(), CliError> {
    #[cfg(not(feature = "figures"))]
    return Err(CliError::Input(format!("{what}: {NO_RENDERER}")));
    #[cfg(feature = "figures")]
    {
        let _ = what;
        Ok(())
    }
}

/// Whether `path` asks for a PNG (`.png`) rather than an SVG (`.svg`), in any case; any
/// other name is refused, and so is a picture in a build without the renderer.
pub fn wants_png(path: &Path) -> Result<bool, CliError> {
    match path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        .as_deref()
    {
        Some(ext @ ("svg" | "png")) => {
            require_renderer(&path.display().to_string()).map(|()| ext == "png")
        }
        _ => Err(CliError::Input(format!(
            "{}: the plot file must end in .svg or .png",
            path.display()
        ))),
    }
}

/// An SVG text as the bytes of `path`'s format ([`wants_png`]).
pub fn image_bytes(svg: String, path: &Path) -> Result<Vec<u8>, CliError> {
    let fail = |e: String| CliError::Other(format!("cannot draw {}: {e}", path.display()));
    if wants_png(path)? {
        png_of_svg(&svg).map_err(fail)
    } else {
        Ok(svg.into_bytes())
    }
}

/// Renders `chart` to `path` (.svg or .png), written whole or not at all.
pub fn render(chart: &Chart, path: &Path) -> Result<(), CliError> {
    wants_png(path)?;
    let text =
        svg(chart).map_err(|e| CliError::Other(format!("cannot draw {}: {e}", path.display())))?;
    crate::output::file::write_whole(path, &image_bytes(text, path)?)
}

/// Writes the chart's data as CSV: `series,<x label>,<y label>`, one row per point (the
/// series label quoted, numbers in scientific notation), whole or not at all.
pub fn write_csv(chart: &Chart, path: &Path) -> Result<(), CliError> {
    let bad = |e: csv::Error| CliError::Other(format!("cannot write {}: {e}", path.display()));
    let mut header = csv::WriterBuilder::new().from_writer(Vec::new());
    header
        .write_record(["series", &chart.x_label, &chart.y_label])
        .map_err(bad)?;
    let mut bytes = header
        .into_inner()
        .map_err(|e| CliError::Other(e.to_string()))?;
    let mut rows = csv::WriterBuilder::new()
        .quote_style(csv::QuoteStyle::NonNumeric)
        .from_writer(Vec::new());
    for s in &chart.series {
        let label = s.label.replace('"', "'");
        for (x, y) in s.x.iter().zip(&s.y) {
            if x.is_finite() && y.is_finite() {
                rows.write_record([label.as_str(), &format!("{x:e}"), &format!("{y:e}")])
                    .map_err(bad)?;
            }
        }
    }
    bytes.extend(
        rows.into_inner()
            .map_err(|e| CliError::Other(e.to_string()))?,
    );
    crate::output::file::write_whole(path, &bytes)
}

#[cfg(all(test, feature = "figures"))]
mod tests {
    use super::*;

    #[test]
    fn png_is_the_svg_rasterised_with_a_rotated_y_label() {
        let chart = Chart {
            title: "test".into(),
            x_label: "x (mm)".into(),
            y_label: "P (MPa)".into(),
            series: vec![Series::new(
                "line",
                vec![0.0, 1.0],
                vec![0.0, 2.0],
                Kind::Line,
                0,
            )],
            ..Default::default()
        };
        let svg = svg(&chart).unwrap();
        // The y label is drawn rotated (plotters writes a rotate transform for it).
        let label = svg.find("P (MPa)").unwrap();
        assert!(svg[..label]
            .rfind("<text")
            .is_some_and(|t| svg[t..label].contains("rotate")));
        let png = png_of_svg(&svg).unwrap();
        assert_eq!(&png[1..4], b"PNG");
        // Width and height in the IHDR chunk are the chart's size.
        let w = u32::from_be_bytes([png[16], png[17], png[18], png[19]]);
        let h = u32::from_be_bytes([png[20], png[21], png[22], png[23]]);
        assert_eq!((w, h), SIZE);
    }
}

/// Millimetres, micrometres and megapascals per SI unit, for the figures' axes.
pub(crate) const MM: f64 = 1e3;
/// Micrometres per metre.
pub(crate) const UM: f64 = 1e6;
/// Megapascals per pascal.
pub(crate) const MPA: f64 = 1e-6;

/// Writes `name.svg`, `name.png` and `name.csv` of a chart into `dir`.
pub fn write_all(
    chart: &Chart,
    dir: &Path,
    name: &str,
) -> Result<Vec<std::path::PathBuf>, CliError> {
    let mut written = Vec::new();
    for ext in ["svg", "png"] {
        let path = dir.join(format!("{name}.{ext}"));
        render(chart, &path)?;
        written.push(path);
    }
    let csv = dir.join(format!("{name}.csv"));
    write_csv(chart, &csv)?;
    written.push(csv);
    Ok(written)
}
