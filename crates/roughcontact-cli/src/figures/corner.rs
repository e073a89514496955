//! The corner plot of `calibrate --corner`: the posterior of every fitted input (a
//! histogram on the diagonal) and of every pair (the samples below it), in the inputs'
//! display units; drawn as SVG (plotters) and, for `.png`, rendered from that SVG as the
//! charts are.

use std::path::Path;

#[cfg(feature = "figures")]
use plotters::prelude::*;

#[cfg(feature = "figures")]
use super::chart::register_fonts;
use super::chart::{image_bytes, wants_png};
use crate::error::CliError;

/// Bins of a diagonal histogram.
#[cfg(feature = "figures")]
const BINS: usize = 30;
/// Most samples drawn in a pair's panel (every k-th of the posterior's).
#[cfg(feature = "figures")]
const MAX_POINTS: usize = 3000;
/// Pixels of one panel.
#[cfg(feature = "figures")]
const PANEL: u32 = 260;

#[cfg_attr(not(feature = "figures"), allow(dead_code))]
/// A display unit for values in `si`: (label, factor) so that the numbers read well.
fn display(si: Option<&str>, values: &[f64]) -> (String, f64) {
    let typical = values.iter().map(|v| v.abs()).fold(0.0, f64::max);
    match si {
        Some("Pa") if typical >= 1e8 => ("GPa".into(), 1e-9),
        Some("Pa") => ("MPa".into(), 1e-6),
        Some("m") if typical < 1e-3 => ("um".into(), 1e6),
        Some("m") => ("mm".into(), 1e3),
        Some(u) => (u.to_string(), 1.0),
        None => (String::new(), 1.0),
    }
}

#[cfg_attr(not(feature = "figures"), allow(dead_code))]
fn bounds(v: &[f64]) -> (f64, f64) {
    let lo = v.iter().cloned().fold(f64::INFINITY, f64::min);
    let hi = v.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    let pad = 0.03 * (hi - lo).max(hi.abs() * 1e-9).max(1e-300);
    (lo - pad, hi + pad)
}

/// The corner plot of `samples` (each a vector of the inputs `names`, SI, with their SI
/// `units`) as SVG text.
#[cfg(feature = "figures")]
pub fn corner_svg(
    names: &[String],
    units: &[Option<&str>],
    samples: &[Vec<f64>],
) -> Result<String, String> {
    let n = names.len();
    if n == 0 || samples.is_empty() {
        return Err("no posterior samples to draw".into());
    }
    register_fonts();
    let columns: Vec<Vec<f64>> = (0..n)
        .map(|i| samples.iter().map(|s| s[i]).collect())
        .collect();
    let shown: Vec<(String, Vec<f64>)> = columns
        .iter()
        .enumerate()
        .map(|(i, c)| {
            let (unit, f) = display(units.get(i).copied().flatten(), c);
            let label = if unit.is_empty() {
                names[i].clone()
            } else {
                format!("{} ({unit})", names[i])
            };
            (label, c.iter().map(|v| v * f).collect())
        })
        .collect();
    let step = samples.len().div_ceil(MAX_POINTS).max(1);
    let size = (PANEL * n as u32 + 40, PANEL * n as u32 + 40);
    let mut text = String::new();
    {
        let root = SVGBackend::with_string(&mut text, size).into_drawing_area();
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let inner = root.margin(10, 30, 10, 30);
        let panels = inner.split_evenly((n, n));
        let blue = RGBColor(0, 90, 181);
        for i in 0..n {
            for j in 0..=i {
                let area = &panels[i * n + j];
                let (x0, x1) = bounds(&shown[j].1);
                let bottom = i == n - 1;
                let mut b = ChartBuilder::on(area);
                b.margin(6)
                    .x_label_area_size(if bottom { 44 } else { 14 })
                    .y_label_area_size(if j == 0 { 60 } else { 14 });
                if i == j {
                    // the marginal: a histogram, normalised to its highest bin
                    let w = (x1 - x0) / BINS as f64;
                    let mut counts = [0usize; BINS];
                    for v in &shown[i].1 {
                        let k = (((v - x0) / w) as usize).min(BINS - 1);
                        counts[k] += 1;
                    }
                    let top = *counts.iter().max().unwrap_or(&1) as f64;
                    let mut c = b
                        .build_cartesian_2d(x0..x1, 0.0..1.08)
                        .map_err(|e| e.to_string())?;
                    c.configure_mesh()
                        .disable_mesh()
                        .y_labels(0)
                        .x_labels(if bottom { 4 } else { 0 })
                        .label_style(("sans-serif", 14))
                        .axis_desc_style(("sans-serif", 15))
                        .x_desc(if bottom {
                            shown[j].0.clone()
                        } else {
                            String::new()
                        })
                        .draw()
                        .map_err(|e| e.to_string())?;
                    c.draw_series(counts.iter().enumerate().map(|(k, &m)| {
                        let a = x0 + k as f64 * w;
                        Rectangle::new([(a, 0.0), (a + w, m as f64 / top)], blue.mix(0.6).filled())
                    }))
                    .map_err(|e| e.to_string())?;
                } else {
                    let (y0, y1) = bounds(&shown[i].1);
                    let mut c = b
                        .build_cartesian_2d(x0..x1, y0..y1)
                        .map_err(|e| e.to_string())?;
                    c.configure_mesh()
                        .disable_mesh()
                        .x_labels(if bottom { 4 } else { 0 })
                        .y_labels(if j == 0 { 4 } else { 0 })
                        .label_style(("sans-serif", 14))
                        .axis_desc_style(("sans-serif", 15))
                        .x_desc(if bottom {
                            shown[j].0.clone()
                        } else {
                            String::new()
                        })
                        .y_desc(if j == 0 {
                            shown[i].0.clone()
                        } else {
                            String::new()
                        })
                        .draw()
                        .map_err(|e| e.to_string())?;
                    c.draw_series(
                        shown[j]
                            .1
                            .iter()
                            .zip(&shown[i].1)
                            .step_by(step)
                            .map(|(x, y)| Circle::new((*x, *y), 1, blue.mix(0.35).filled())),
                    )
                    .map_err(|e| e.to_string())?;
                }
            }
        }
        root.present().map_err(|e| e.to_string())?;
    }
    Ok(text)
}

/// The corner plot: not in a build without the renderer.
#[cfg(not(feature = "figures"))]
pub fn corner_svg(
    _names: &[String],
    _units: &[Option<&str>],
    _samples: &[Vec<f64>],
) -> Result<String, String> {
    Err("no picture renderer in this build".into())
}

/// Writes the corner plot to `path` (.svg or .png), whole or not at all.
pub fn write_corner(
    path: &Path,
    names: &[String],
    units: &[Option<&str>],
    samples: &[Vec<f64>],
) -> Result<(), CliError> {
    wants_png(path)?;
    let svg = corner_svg(names, units, samples)
        .map_err(|e| CliError::Other(format!("cannot draw {}: {e}", path.display())))?;
    crate::output::file::write_whole(path, &image_bytes(svg, path)?)
}
