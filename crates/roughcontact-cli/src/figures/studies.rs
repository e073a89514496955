//! Charts of the studies' results: the uncertainty study's Sobol' indices (a tornado) and
//! its samples (a histogram), the deterministic check's pressure against the full model,
//! and a calibration's measurements with its fit and bands.

use roughcontact::case::data::Measured;
use roughcontact::study::calibrate::{Band, CalibrationReport};
use roughcontact::study::{DeterministicFlatReport, DeterministicReport, UncertaintyReport};
use roughcontact::uncertainty;

use super::chart::MPA;
use super::chart::{Chart, Kind, Legend, Series};
use crate::output;

/// First-order and total indices of `result` as horizontal bars, largest total on top.
pub fn tornado(report: &UncertaintyReport, result: &str) -> Option<Chart> {
    let ix = report.sensitivity.as_ref()?.get(result)?.as_ref()?;
    let mut rows: Vec<(&String, &uncertainty::IndexRecord)> = ix.iter().collect();
    rows.sort_by(|a, b| a.1.total.total_cmp(&b.1.total));
    let (mut first, mut total) = (
        Series::new("first order", vec![], vec![], Kind::Bars, 0),
        Series::new("total", vec![], vec![], Kind::Bars, 1),
    );
    for (i, (_, r)) in rows.iter().enumerate() {
        let y = i as f64;
        total.x.extend([0.0, r.total.max(0.0)]);
        total.y.extend([y, y + 0.38]);
        first.x.extend([0.0, r.first_order.max(0.0)]);
        first.y.extend([y - 0.38, y]);
    }
    let top = rows
        .iter()
        .map(|r| r.1.total + r.1.total_conf)
        .fold(0.0f64, f64::max);
    let mut series = vec![total, first];
    // the 95 % confidence intervals as whiskers on the bars' centre lines
    for (i, (_, r)) in rows.iter().enumerate() {
        let y = i as f64;
        for (v, c, at) in [
            (r.total, r.total_conf, y + 0.19),
            (r.first_order, r.first_order_conf, y - 0.19),
        ] {
            series.push(Series::new(
                if i == 0 && at > y {
                    "95 % interval"
                } else {
                    ""
                },
                vec![(v - c).max(0.0), v + c],
                vec![at, at],
                Kind::Line,
                7,
            ));
        }
    }
    Some(Chart {
        title: format!("Sobol' indices of {result} ({} samples)", report.samples),
        x_label: "Sobol' index (share of the variance)".into(),
        y_label: String::new(),
        series,
        x_range: Some((0.0, (top * 1.1).clamp(0.05, 1.1))),
        y_range: Some((-0.7, rows.len() as f64 - 0.3)),
        legend: Legend::LowerRight,
        y_categories: rows.iter().map(|r| r.0.clone()).collect(),
        ..Default::default()
    })
}

/// A histogram of `values` (40 bins) with the reported percentiles marked.
pub fn histogram(report: &UncertaintyReport, result: &str, values: &[f64]) -> Chart {
    let finite: Vec<f64> = values.iter().copied().filter(|v| v.is_finite()).collect();
    let (lo, hi) = finite
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &v| {
            (l.min(v), h.max(v))
        });
    let bins = 40;
    let width = if hi > lo {
        (hi - lo) / bins as f64
    } else {
        1.0
    };
    let mut counts = vec![0usize; bins];
    for v in &finite {
        let k = (((v - lo) / width) as usize).min(bins - 1);
        counts[k] += 1;
    }
    let mut bars = Series::new("samples", vec![], vec![], Kind::Bars, 0);
    for (k, c) in counts.iter().enumerate() {
        bars.x
            .extend([lo + k as f64 * width, lo + (k + 1) as f64 * width]);
        bars.y.extend([0.0, *c as f64]);
    }
    let vlines = report
        .outputs
        .get(result)
        .map(|o| {
            o.percentiles
                .iter()
                .map(|(k, v)| {
                    let unit = report.units.get(result).map_or("", String::as_str);
                    (*v, format!("{k} = {} {unit}", output::significant(*v, 4)))
                })
                .collect()
        })
        .unwrap_or_default();
    let x_label = match report.units.get(result) {
        Some(u) => format!("{result} [{u}]"),
        None => result.to_string(),
    };
    Chart {
        title: format!("{result}: {} samples", finite.len()),
        x_label,
        y_label: "samples per bin".into(),
        series: vec![bars],
        vlines,
        ..Default::default()
    }
}

/// The comparison chart: the ensemble's annulus-averaged pressure +- its standard error,
/// the full model, Hertz.
pub fn deterministic_chart(r: &DeterministicReport) -> Chart {
    let (mm, mpa) = (1e3, 1e-6);
    let p = &r.profile;
    let upto = (1.6 * r.full_model.macrocontact_radius).min(p.r.last().copied().unwrap_or(0.0));
    let keep: Vec<usize> = (0..p.r.len()).filter(|&k| p.r[k] <= upto).collect();
    let x: Vec<f64> = keep.iter().map(|&k| p.r[k] * mm).collect();
    let series = |label: &str, v: &dyn Fn(usize) -> f64, kind, color| {
        Series::new(
            label,
            x.clone(),
            keep.iter().map(|&k| v(k) * mpa).collect(),
            kind,
            color,
        )
    };
    Chart {
        title: format!(
            "Deterministic ({} seeds, {}^2 pixels of {:.2} um) vs the full model",
            r.seeds,
            r.grid,
            r.pixel * 1e6
        ),
        x_label: "r (mm)".into(),
        y_label: "P (MPa)".into(),
        series: vec![
            series("boundary elements, mean", &|k| p.pressure[k], Kind::Line, 0),
            series(
                "+- standard error",
                &|k| p.pressure[k] + p.std_error[k],
                Kind::Dashed,
                7,
            ),
            series(
                "",
                &|k| (p.pressure[k] - p.std_error[k]).max(0.0),
                Kind::Dashed,
                7,
            ),
            series("full model", &|k| p.full_model[k], Kind::Line, 1),
            series("Hertz", &|k| p.hertz[k], Kind::Dashed, 2),
        ],
        vlines: vec![
            (
                r.macrocontact_radius.mean * mm,
                format!(
                    "a_L = {:.3} mm (simulated)",
                    r.macrocontact_radius.mean * mm
                ),
            ),
            (
                r.full_model.macrocontact_radius * mm,
                format!(
                    "a_L = {:.3} mm (full model)",
                    r.full_model.macrocontact_radius * mm
                ),
            ),
        ],
        ..Default::default()
    }
}

/// The flat contact's chart (`deterministic --radius flat --plot`): A/A0 and u/h_rms
/// against the nominal pressure, log-log, by the boundary elements (the seeds' means, as
/// points), Persson's theory on the same realisations and the flat-flat model.
pub fn deterministic_flat_chart(r: &DeterministicFlatReport) -> Option<Chart> {
    if r.rows.len() < 2 {
        return None;
    }
    let x: Vec<f64> = r.rows.iter().map(|row| row.pressure * 1e-6).collect();
    let h = r.surface.roughness;
    let column = |f: &dyn Fn(&roughcontact::study::FlatContactRow) -> f64| -> Vec<f64> {
        r.rows.iter().map(f).collect()
    };
    let mut series = vec![
        Series::new(
            "A/A0, boundary elements",
            x.clone(),
            column(&|row| row.area_fraction.mean),
            Kind::Points,
            0,
        ),
        Series::new(
            "A/A0, Persson",
            x.clone(),
            column(&|row| row.persson.area_fraction.mean),
            Kind::Line,
            0,
        ),
        Series::new(
            "u / h_rms, boundary elements",
            x.clone(),
            column(&|row| row.mean_gap.mean / h),
            Kind::Points,
            1,
        ),
        Series::new(
            "u / h_rms, Persson",
            x.clone(),
            column(&|row| row.persson.separation.mean / h),
            Kind::Line,
            1,
        ),
    ];
    if r.rows.iter().all(|row| row.model.is_some()) {
        let model = |f: &dyn Fn(&roughcontact::study::FlatModelValues) -> f64| -> Vec<f64> {
            r.rows
                .iter()
                .filter_map(|row| row.model.as_ref().map(f))
                .collect()
        };
        series.push(Series::new(
            "A/A0, flat-flat model",
            x.clone(),
            model(&|m| m.area_fraction),
            Kind::Dashed,
            0,
        ));
        series.push(Series::new(
            "Y / h_rms, flat-flat model",
            x.clone(),
            model(&|m| m.separation / h),
            Kind::Dashed,
            1,
        ));
    }
    let values = series
        .iter()
        .flat_map(|s| s.y.iter().copied())
        .filter(|v| *v > 0.0);
    let (lowest, highest) = values.fold((f64::INFINITY, 0.0f64), |(lo, hi), v| {
        (lo.min(v), hi.max(v))
    });
    Some(Chart {
        title: format!(
            "Flat contact on realised surfaces ({} seeds, {}^2 pixels of {:.2} um)",
            r.seeds,
            r.grid,
            r.pixel * 1e6
        ),
        x_label: "nominal pressure p (MPa)".into(),
        y_label: "A/A0, u/h_rms (-)".into(),
        x_log: true,
        y_log: true,
        series,
        // A/A0 rises across the lower half and u/h_rms runs along the top, both over the
        // whole width: two decades above the gap hold the legend
        y_range: Some((0.5 * lowest, 200.0 * highest)),
        ..Default::default()
    })
}

/// The chart of `calibrate --plot`: the measurements, the model at the MAP and the 50 %
/// and 90 % bands of a new measurement (posterior predictive, or the learned error's),
/// over the data and the predicted conditions, log-log.
pub fn calibration_chart(r: &CalibrationReport) -> Chart {
    // the condition's and the measurement's display units
    let (x_name, x_unit, x_scale) = match r.condition {
        "load" => ("load F", "N", 1.0),
        "pressure" => ("nominal pressure P", "MPa", MPA),
        "gas_pressure" => ("gas pressure p_g", "Pa", 1.0),
        "temperature" => ("temperature T", "K", 1.0),
        other => (other, "SI", 1.0),
    };
    let (y_name, y_unit, y_scale) = match r.measured {
        Measured::JointResistance => ("joint resistance R_j", "K/W", 1.0),
        Measured::ContactConductance => ("contact conductance h_c", "W/(m^2 K)", 1.0),
        Measured::MacrocontactRadius => ("macrocontact radius a_L", "um", 1e6),
        Measured::MaxPressure => ("maximum pressure P0", "MPa", MPA),
    };
    let mut bands: Vec<&Band> = r.fit.iter().chain(&r.prediction).collect();
    bands.sort_by(|a, b| a.condition.total_cmp(&b.condition));
    // a predicted condition that is a data point's (the same number) is drawn once
    bands.dedup_by(|a, b| a.condition.to_bits() == b.condition.to_bits());
    let x: Vec<f64> = bands.iter().map(|b| b.condition * x_scale).collect();
    let column = |f: fn(&Band) -> f64| bands.iter().map(|b| f(b) * y_scale).collect::<Vec<_>>();
    let series = vec![
        Series::new(
            "measured",
            r.points.iter().map(|p| p.condition * x_scale).collect(),
            r.points.iter().map(|p| p.measured * y_scale).collect(),
            Kind::Points,
            0,
        ),
        Series::new(
            "model at the MAP",
            x.clone(),
            column(|b| b.map),
            Kind::Line,
            0,
        ),
        Series::new("50 % band", x.clone(), column(|b| b.p25), Kind::Dashed, 1),
        Series::new("", x.clone(), column(|b| b.p75), Kind::Dashed, 1),
        Series::new("90 % band", x.clone(), column(|b| b.p05), Kind::Dashed, 2),
        Series::new("", x, column(|b| b.p95), Kind::Dashed, 2),
    ];
    Chart {
        title: format!(
            "Calibration: {y_name} against {x_name}, {}",
            if r.learned_error.is_some() {
                "the MAP with the learned error"
            } else if r.sampler.as_ref().is_some_and(|s| s.converged) {
                "posterior predictive"
            } else {
                "posterior predictive (Laplace)"
            }
        ),
        x_label: format!("{x_name} ({x_unit})"),
        y_label: format!("{y_name} ({y_unit})"),
        x_log: true,
        y_log: true,
        series,
        legend: if r.measured == Measured::JointResistance {
            Legend::UpperRight
        } else {
            Legend::UpperLeft
        },
        ..Default::default()
    }
}
