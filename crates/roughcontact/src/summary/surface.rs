//! The `surface` command's summaries (a trace's, a height map's) and the `materials`
//! listing's.

use roughcontact_core::diagnostics::Diagnostics;
use roughcontact_core::message::Message;
use roughcontact_core::params::{Body, Key, Param};

use super::sheet::{length, pressure, significant, Section, Summarise, Summary, Table};

impl Summarise for roughcontact_model::surfaces::trace::SurfaceReport {
    fn diagnostics(&self) -> Vec<&Diagnostics> {
        vec![&self.diagnostics]
    }
    fn summary(&self) -> Summary {
        let um = |v: f64| format!("{} um", significant(v * 1e6, 4));
        let mut t = Table::new(format!(
            "Surface parameters of a trace ({} points, {} evaluated)",
            self.points, self.evaluated_points
        ));
        t.row(
            "roughness Rq (sigma)",
            format!(
                "{} +- {}",
                um(self.roughness),
                um(self.roughness_standard_error)
            ),
        )
        .row(
            "RMS slope Delta q (m)",
            format!(
                "{} +- {}   (Lambert's Eq. 20 at this Rq: {})",
                significant(self.slope, 4),
                significant(self.slope_standard_error, 2),
                significant(self.lambert_slope, 3)
            ),
        )
        .row("Ra", um(self.ra))
        .row(
            "skewness, kurtosis",
            format!(
                "{}, {}",
                significant(self.skewness, 3),
                significant(self.kurtosis, 3)
            ),
        )
        .row(
            "RMS curvature, bandwidth",
            format!(
                "{} 1/mm, alpha = {}",
                significant(self.curvature * 1e-3, 4),
                significant(self.bandwidth, 4)
            ),
        )
        .row(
            "summits (McCool)",
            format!(
                "radius {}, density {}/mm^2, height sd {}",
                um(self.summit_radius),
                significant(self.summit_density * 1e-6, 4),
                self.summit_roughness.map_or("-".to_string(), um)
            ),
        )
        .row("sampling interval", um(self.sampling_interval))
        .row(
            "correlation length",
            self.correlation_length
                .map_or("beyond a quarter of the trace".to_string(), um),
        )
        .row(
            "form removed, cutoff",
            format!(
                "{}{}, {}",
                roughcontact_core::params::Choice::name(self.form),
                self.form_degree
                    .map(|d| format!(" of degree {d}"))
                    .unwrap_or_default(),
                self.cutoff.map_or("no filter".to_string(), |c| format!(
                    "{} mm (ISO 16610-21 Gaussian)",
                    significant(c * 1e3, 4)
                ))
            ),
        );
        t.into()
    }
}

impl Summarise for roughcontact_model::surfaces::heightmap::MapReport {
    fn summary(&self) -> Summary {
        let mut t = Table::new(format!(
            "Height map: {} x {} pixels of {} (plane removed; ISO 25178)",
            self.rows,
            self.columns,
            length(self.pixel)
        ));
        t.row("Sq (roughness sigma)", length(self.roughness))
            .row("Sa", length(self.ra))
            .row("profile slope m (the model's)", significant(self.slope, 4))
            .row("Sdq (RMS gradient)", significant(self.gradient, 4))
            .row("Sdq / m", significant(self.gradient_to_slope, 4))
            .row(
                "slopes along rows / columns",
                format!(
                    "{} / {}",
                    significant(self.slope_x, 4),
                    significant(self.slope_y, 4)
                ),
            )
            .row(
                "Ssk, Sku",
                format!(
                    "{}, {}",
                    significant(self.skewness, 3),
                    significant(self.kurtosis, 3)
                ),
            );
        t.into()
    }
    fn diagnostics(&self) -> Vec<&Diagnostics> {
        vec![&self.diagnostics]
    }
}

impl Summarise for crate::case::SurfaceTraceReport {
    fn summary(&self) -> Summary {
        let mut sections = self.trace.summary().sections;
        let mut t = Table::new(
            "The isotropic surface's spectrum from the profile's (Hann window, Abel's inversion)",
        );
        spectrum_rows(&mut t, &self.spectrum);
        sections.push(Section::text("\n"));
        sections.push(t.into());
        Summary::of(sections)
    }
    fn diagnostics(&self) -> Vec<&Diagnostics> {
        vec![&self.trace.diagnostics]
    }
}

impl Summarise for crate::case::SurfaceMapReport {
    fn summary(&self) -> Summary {
        let mut sections = self.map.summary().sections;
        let mut t =
            Table::new("Its spectrum (radially averaged periodogram, Hann window, plane removed)");
        spectrum_rows(&mut t, &self.spectrum);
        sections.push(Section::text("\n"));
        sections.push(t.into());
        Summary::of(sections)
    }
    fn diagnostics(&self) -> Vec<&Diagnostics> {
        vec![&self.map.diagnostics]
    }
}

impl Summarise for roughcontact_model::data::materials::MaterialsReport {
    fn summary(&self) -> Summary {
        use roughcontact_model::data::materials::Conductivity;
        let heading = Message::text("Materials library (")
            .n(Key::body(Param::Material, Body::One))
            .t(", ")
            .n(Key::body(Param::Material, Body::Two))
            .t("): E from E' with nu; k, c1, c2 as measured\n");
        let mut t = Table::untitled();
        for m in &self.materials {
            let e = &m.entry;
            let k = match &e.conductivity {
                Conductivity::Constant(k) => format!("k {} W/(m K)", significant(*k, 4)),
                Conductivity::Table(rows) => format!(
                    "k {}-{} W/(m K) over {}-{} K",
                    significant(rows.iter().map(|r| r[1]).fold(f64::INFINITY, f64::min), 4),
                    significant(
                        rows.iter().map(|r| r[1]).fold(f64::NEG_INFINITY, f64::max),
                        4
                    ),
                    significant(rows[0][0], 5),
                    significant(rows[rows.len() - 1][0], 5)
                ),
            };
            t.row(
                if m.alloy_default {
                    e.name.clone()
                } else {
                    format!("  {}", e.name)
                },
                format!(
                    "E {}, nu {}, {k}, c1 {}, c2 {}   [{}]",
                    pressure(m.modulus),
                    significant(e.poisson, 3),
                    pressure(e.vickers_c1),
                    significant(e.vickers_c2, 3),
                    e.sources.vickers
                ),
            );
        }
        t.gap()
            .row("not yet (no sourced values)", self.not_yet.join(", "));
        Summary::of([Section::text(heading), t.into()])
    }
    fn diagnostics(&self) -> Vec<&Diagnostics> {
        Vec::new()
    }
}

/// A spectrum's statistics as rows of `t`, with their units.
pub(super) fn spectrum_rows(
    t: &mut Table,
    s: &roughcontact_model::surfaces::spectrum::SpectrumStatistics,
) {
    let two_pi = 2.0 * std::f64::consts::PI;
    t.row(
        "wavelengths",
        format!(
            "{} to {} ({} samples, magnification {})",
            length(two_pi / s.wavenumbers[1]),
            length(two_pi / s.wavenumbers[0]),
            s.samples,
            significant(s.magnification, 4)
        ),
    )
    .row("RMS height h_rms", length(s.height_rms))
    .row(
        "RMS gradient h'_rms, profile slope m",
        format!(
            "{}, {}",
            significant(s.gradient_rms, 5),
            significant(s.slope, 5)
        ),
    )
    .row(
        "profile moments m0, m2, m4",
        format!(
            "{} m^2, {}, {} m^-2",
            significant(s.profile_moments[0], 5),
            significant(s.profile_moments[1], 5),
            significant(s.profile_moments[2], 5)
        ),
    );
    if let Some(f) = &s.hurst_fit {
        t.row(
            "Hurst exponent fitted",
            format!(
                "{} ({} samples, {} to {}, residual RMS {} in ln C)",
                significant(f.hurst, 4),
                f.points,
                length(two_pi / f.range[1]),
                length(two_pi / f.range[0]),
                significant(f.residual_rms, 3)
            ),
        );
    }
}
