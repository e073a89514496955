//! The renderer of [`Chart`](super::Chart): plotters lays the chart out as SVG, resvg
//! renders that SVG to PNG, both with the embedded DejaVu Sans. Built with the `figures`
//! feature only.

use std::sync::OnceLock;

use plotters::coord::ranged1d::{AsRangedCoord, ValueFormatter};
use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;

use super::*;

const PALETTE: [RGBColor; 8] = [
    RGBColor(0, 90, 181),
    RGBColor(220, 50, 32),
    RGBColor(0, 140, 70),
    RGBColor(230, 140, 0),
    RGBColor(120, 60, 160),
    RGBColor(0, 160, 170),
    RGBColor(140, 90, 40),
    RGBColor(90, 90, 90),
];

/// Registers the embedded font for plotters' SVG layout (once).
pub fn register_fonts() {
    fonts();
}

fn fonts() {
    static ONCE: OnceLock<()> = OnceLock::new();
    ONCE.get_or_init(|| {
        // Registration fails only for a malformed font, which the embedded one is not.
        let _ = plotters::style::register_font(
            "sans-serif",
            FontStyle::Normal,
            dejavu::sans::regular(),
        );
    });
}

fn range(values: impl Iterator<Item = f64>, log: bool) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.filter(|v| v.is_finite() && (!log || *v > 0.0)) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() {
        return (if log { 1.0 } else { 0.0 }, 1.0);
    }
    if log {
        (lo / 1.3, hi * 1.3)
    } else {
        let pad = 0.04 * (hi - lo).max(hi.abs() * 1e-3).max(1e-300);
        (
            if lo >= 0.0 && lo < 0.1 * hi {
                0.0
            } else {
                lo - pad
            },
            hi + pad,
        )
    }
}

fn tick(v: f64) -> String {
    if v == 0.0 {
        return "0".into();
    }
    let a = v.abs();
    if !(1e-3..1e5).contains(&a) {
        let e = a.log10().floor();
        let m = v / 10f64.powf(e);
        if (m.abs() - 1.0).abs() < 1e-9 {
            return format!("{}1e{}", if v < 0.0 { "-" } else { "" }, e as i32);
        }
        return format!("{m:.1}e{}", e as i32);
    }
    let s = format!("{v:.4}");
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

fn draw<DB: DrawingBackend, X, Y>(
    root: &DrawingArea<DB, Shift>,
    c: &Chart,
    x: X,
    y: Y,
) -> Result<(), String>
where
    X: AsRangedCoord<Value = f64>,
    Y: AsRangedCoord<Value = f64>,
    X::CoordDescType: ValueFormatter<f64>,
    Y::CoordDescType: ValueFormatter<f64>,
{
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    let (title_area, rest) = root.split_vertically(46);
    title_area
        .draw(&Text::new(
            c.title.clone(),
            (20, 12),
            ("sans-serif", 22).into_font().color(&BLACK),
        ))
        .map_err(|e| e.to_string())?;
    let mut chart = ChartBuilder::on(&rest)
        .margin_left(12)
        .margin_right(24)
        .margin_top(30)
        .margin_bottom(8)
        .x_label_area_size(58)
        // category names need room: about 10 px per character at 18 px
        .y_label_area_size(
            c.y_categories
                .iter()
                .map(|n| 10 * n.chars().count() as u32 + 24)
                .fold(86, u32::max),
        )
        .build_cartesian_2d(x, y)
        .map_err(|e| e.to_string())?;
    chart
        .configure_mesh()
        .light_line_style(RGBColor(235, 235, 235))
        .bold_line_style(RGBColor(210, 210, 210))
        .label_style(("sans-serif", 18))
        .axis_desc_style(("sans-serif", 20))
        .x_desc(c.x_label.clone())
        .y_desc(c.y_label.clone())
        .x_label_formatter(&|v| tick(*v))
        .y_label_formatter(&|v| {
            if c.y_categories.is_empty() {
                return tick(*v);
            }
            let i = v.round();
            match c.y_categories.get(i as usize) {
                Some(name) if (v - i).abs() < 1e-6 && i >= 0.0 => name.clone(),
                _ => String::new(),
            }
        })
        .x_labels(8)
        .y_labels(if c.y_categories.is_empty() {
            8
        } else {
            // one label per category: ticks at the whole numbers of the range
            c.y_categories.len() * 2 + 1
        })
        .draw()
        .map_err(|e| e.to_string())?;
    for s in &c.series {
        let color = PALETTE[s.color % PALETTE.len()];
        let pts: Vec<(f64, f64)> = s
            .x
            .iter()
            .zip(&s.y)
            .filter(|(x, y)| {
                x.is_finite() && y.is_finite() && (!c.x_log || **x > 0.0) && (!c.y_log || **y > 0.0)
            })
            .map(|(x, y)| (*x, *y))
            .collect();
        let style = ShapeStyle::from(&color).stroke_width(3);
        let drawn = match s.kind {
            Kind::Line => chart
                .draw_series(LineSeries::new(pts, style))
                .map_err(|e| e.to_string())?,
            Kind::Dashed => chart
                .draw_series(DashedLineSeries::new(pts, 10, 7, style))
                .map_err(|e| e.to_string())?,
            Kind::Points => chart
                .draw_series(
                    pts.into_iter()
                        .map(|p| Circle::new(p, 5, ShapeStyle::from(&color).filled())),
                )
                .map_err(|e| e.to_string())?,
            Kind::Bars => chart
                .draw_series(pts.chunks_exact(2).map(|c| {
                    Rectangle::new([c[0], c[1]], ShapeStyle::from(&color.mix(0.8)).filled())
                }))
                .map_err(|e| e.to_string())?,
        };
        if !s.label.is_empty() {
            let kind = s.kind;
            drawn.label(s.label.clone()).legend(
                move |(x, y)| -> DynElement<'static, DB, (i32, i32)> {
                    let stroke = ShapeStyle::from(&color).stroke_width(3);
                    match kind {
                        Kind::Points => {
                            Circle::new((x + 12, y), 5, ShapeStyle::from(&color).filled())
                                .into_dyn()
                        }
                        Kind::Dashed => {
                            DashedPathElement::new(vec![(x, y), (x + 24, y)], 8, 6, stroke)
                                .into_dyn()
                        }
                        Kind::Line => {
                            PathElement::new(vec![(x, y), (x + 24, y)], stroke).into_dyn()
                        }
                        Kind::Bars => Rectangle::new(
                            [(x, y - 6), (x + 24, y + 6)],
                            ShapeStyle::from(&color.mix(0.8)).filled(),
                        )
                        .into_dyn(),
                    }
                },
            );
        }
    }
    for (x, label) in &c.vlines {
        let (y0, y1) = {
            let r = chart.y_range();
            (r.start, r.end)
        };
        let drawn = chart
            .draw_series(DashedLineSeries::new(
                vec![(*x, y0), (*x, y1)],
                6,
                6,
                ShapeStyle::from(&BLACK).stroke_width(2),
            ))
            .map_err(|e| e.to_string())?;
        if !label.is_empty() {
            drawn.label(label.clone()).legend(|(x, y)| {
                DashedPathElement::new(
                    vec![(x, y), (x + 24, y)],
                    6,
                    6,
                    ShapeStyle::from(&BLACK).stroke_width(2),
                )
            });
        }
    }
    let any_label =
        c.series.iter().any(|s| !s.label.is_empty()) || c.vlines.iter().any(|(_, l)| !l.is_empty());
    if !any_label {
        root.present().map_err(|e| e.to_string())?;
        return Ok(());
    }
    chart
        .configure_series_labels()
        .position(match c.legend {
            Legend::UpperRight => SeriesLabelPosition::UpperRight,
            Legend::UpperLeft => SeriesLabelPosition::UpperLeft,
            Legend::UpperMiddle => SeriesLabelPosition::UpperMiddle,
            Legend::LowerLeft => SeriesLabelPosition::LowerLeft,
            Legend::LowerRight => SeriesLabelPosition::LowerRight,
        })
        .label_font(("sans-serif", 18))
        .background_style(WHITE.mix(0.85))
        .border_style(RGBColor(160, 160, 160))
        .draw()
        .map_err(|e| e.to_string())?;
    root.present().map_err(|e| e.to_string())?;
    Ok(())
}

fn draw_any<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, c: &Chart) -> Result<(), String> {
    let (x0, x1) = c
        .x_range
        .unwrap_or_else(|| range(c.series.iter().flat_map(|s| s.x.iter().copied()), c.x_log));
    let (y0, y1) = c
        .y_range
        .unwrap_or_else(|| range(c.series.iter().flat_map(|s| s.y.iter().copied()), c.y_log));
    match (c.x_log, c.y_log) {
        (false, false) => draw(root, c, x0..x1, y0..y1),
        (true, false) => draw(root, c, (x0..x1).log_scale(), y0..y1),
        (false, true) => draw(root, c, x0..x1, (y0..y1).log_scale()),
        (true, true) => draw(root, c, (x0..x1).log_scale(), (y0..y1).log_scale()),
    }
}

/// The chart as the text of an SVG file.
pub fn svg(chart: &Chart) -> Result<String, String> {
    fonts();
    let mut text = String::new();
    {
        let root = SVGBackend::with_string(&mut text, SIZE).into_drawing_area();
        draw_any(&root, chart)?;
    }
    Ok(text)
}

/// The PNG of an SVG text (the chart's own SVG), with the embedded font.
pub fn png_of_svg(svg: &str) -> Result<Vec<u8>, String> {
    use resvg::{tiny_skia, usvg};
    let mut options = usvg::Options::default();
    let db = options.fontdb_mut();
    db.load_font_data(dejavu::sans::regular().to_vec());
    db.set_sans_serif_family("DejaVu Sans");
    let tree = usvg::Tree::from_str(svg, &options).map_err(|e| e.to_string())?;
    let size = tree.size().to_int_size();
    let mut pixmap = tiny_skia::Pixmap::new(size.width(), size.height())
        .ok_or_else(|| "empty picture".to_string())?;
    resvg::render(&tree, tiny_skia::Transform::default(), &mut pixmap.as_mut());
    pixmap.encode_png().map_err(|e| e.to_string())
}
