//! Rows that several commands' summaries share: where inputs came from, the alpha and
//! tau row, a macrocontact's rows, the regimes.

use crate::report::Macrocontact;
use roughcontact_core::diagnostics::Diagnostics;

use super::sheet::{length, pressure, significant, Table};

/// Where inputs came from: measured surfaces and library values, one row per body each.
pub(super) fn origin_rows(t: &mut Table, origins: &crate::report::InputOrigins) {
    measured_rows(t, &origins.surfaces);
    library_rows(t, &origins.materials);
}

/// The row of the dimensionless groups.
pub(super) fn alpha_tau_row(t: &mut Table, alpha: f64, tau: f64) -> &mut Table {
    t.row(
        "alpha, tau (Eqs. 22, 23)",
        format!("{}, {}", significant(alpha, 5), significant(tau, 5)),
    )
}

/// One row per body whose roughness and slope were measured from a file.
pub(super) fn measured_rows(t: &mut Table, surfaces: &[crate::case::MeasuredSurface]) {
    for m in surfaces {
        let what = if m.height_map.is_some() {
            "height map"
        } else {
            "trace"
        };
        t.row(
            format!("body {} measured ({what})", m.body),
            format!(
                "{}: sigma {}, m {}",
                m.file,
                length(m.roughness),
                significant(m.slope, 4)
            ),
        );
    }
}

/// One row per body whose values came from the materials library: the entry, the keys it
/// gave and their sources, the alloy's spread of c1 when the entry is the alloy default.
pub(super) fn library_rows(t: &mut Table, materials: &[crate::case::LibraryValues]) {
    for m in materials {
        let mut sources: Vec<&str> = Vec::new();
        for v in &m.values {
            if !sources.contains(&v.source.as_str()) {
                sources.push(&v.source);
            }
        }
        let keys: Vec<String> = m
            .values
            .iter()
            .map(|v| {
                let name = v.key.rsplit('.').next().unwrap_or(&v.key).to_string();
                let conductivity = roughcontact_core::Param::Conductivity.info().name;
                match (name.as_str(), m.conductivity_temperature) {
                    (n, Some(temp)) if n == conductivity => format!(
                        "conductivity {} W/(m K) at {} K",
                        significant(v.value, 4),
                        significant(temp, 5)
                    ),
                    _ => name,
                }
            })
            .collect();
        let mut text = format!(
            "{}: {} [{}]",
            m.material,
            keys.join(", "),
            sources.join("; ")
        );
        let (lo, hi) = (m.alloy_c1_range[0], m.alloy_c1_range[1]);
        if m.alloy_default && hi > lo {
            text.push_str(&format!(
                "; the alloy default: its specimens' c1 vary from {} to {}",
                pressure(lo),
                pressure(hi)
            ));
        }
        if let Some([a, b]) = m.conductivity_outside {
            text.push_str(&format!(
                "; the temperature is outside the conductivity data ({} to {} K): the end value",
                significant(a, 5),
                significant(b, 5)
            ));
        }
        t.row(format!("body {} from the library", m.body), text);
    }
}

/// The diagnostics of the measured surfaces' traces and maps (coarse sampling, heights
/// far from Gaussian, anisotropy), shown with the result's own.
pub(super) fn measured_diagnostics(surfaces: &[crate::case::MeasuredSurface]) -> Vec<&Diagnostics> {
    surfaces
        .iter()
        .flat_map(|m| {
            m.trace
                .iter()
                .map(|t| &t.diagnostics)
                .chain(m.height_map.iter().map(|h| &h.diagnostics))
        })
        .collect()
}

/// The rows of P0 and a_L with their Hertz ratios (`p_label`, `a_label` name them).
pub(super) fn macrocontact_rows(t: &mut Table, c: &Macrocontact, p_label: &str, a_label: &str) {
    t.row(
        p_label,
        format!(
            "{}   (P0/P0_Hz = {})",
            pressure(c.max_pressure),
            significant(c.max_pressure_ratio, 5)
        ),
    )
    .row(
        a_label,
        format!(
            "{}   (a_L/a_Hz = {})",
            length(c.macrocontact_radius),
            significant(c.macrocontact_radius_ratio, 5)
        ),
    );
}

/// The readable summary of a flat-flat joint.
/// The rows of the microcontacts' and the load's shares by regime.
pub(super) fn regime_rows(t: &mut Table, r: &roughcontact_model::mechanics::micro::Regimes) {
    let shares = |x: &roughcontact_model::mechanics::micro::RegimeShares| {
        format!(
            "elastic {:.1} %, elastic-plastic {:.1} %, fully plastic {:.1} %",
            100.0 * x.elastic,
            100.0 * x.elastic_plastic,
            100.0 * x.fully_plastic
        )
    };
    t.row("microcontacts by regime", shares(&r.contacts))
        .row("load by regime", shares(&r.load));
}
