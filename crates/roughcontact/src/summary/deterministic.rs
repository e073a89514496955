//! The `deterministic` check's summary.

use super::sheet::{length, pressure, significant, Columns, Section, Summarise, Summary, Table};

fn estimate(e: &crate::study::Estimate, f: fn(f64) -> String) -> String {
    match e.std_error {
        Some(s) => format!("{} +- {}", f(e.mean), f(s)),
        None => f(e.mean),
    }
}

impl Summarise for crate::study::DeterministicReport {
    fn summary(&self) -> Summary {
        let mut t = Table::new(format!(
            "Rough sphere on realised surfaces: {} seeds, {}^2 pixels of {} (window {})",
            self.seeds,
            self.grid,
            length(self.pixel),
            length(self.window)
        ));
        t.row(
            "surface slope m (realised)",
            estimate(&self.surface.slope, |x| significant(x, 4)),
        )
        .row(
            "areal gradient (sqrt 2 m)",
            estimate(&self.surface.gradient, |x| significant(x, 4)),
        )
        .row(
            "surface",
            match (
                self.surface.hurst,
                self.surface.rolloff,
                self.surface.cutoff,
            ) {
                (Some(h), Some(r), Some(c)) => format!(
                    "generated: Hurst {h}, roll-off {}, cutoff {}",
                    length(r),
                    length(c)
                ),
                _ => "the height map given".to_string(),
            },
        )
        .gap()
        .row(
            "P0 (mean over r < a_Hz/4)",
            format!(
                "{}   full model {}   ratio {}",
                estimate(&self.max_pressure, pressure),
                pressure(self.full_model.max_pressure),
                significant(self.max_pressure_ratio, 4)
            ),
        )
        .row(
            "a_L (1 % of P0)",
            format!(
                "{}   full model {}   ratio {}",
                estimate(&self.macrocontact_radius, length),
                length(self.full_model.macrocontact_radius),
                significant(self.macrocontact_radius_ratio, 4)
            ),
        )
        .row(
            "a_L / a_Hz",
            format!(
                "{}   full model {}",
                significant(self.macrocontact_radius.mean / self.hertz.contact_radius, 4),
                significant(
                    self.full_model.macrocontact_radius / self.hertz.contact_radius,
                    4
                )
            ),
        )
        .row(
            "A_r H / F",
            format!(
                "{}   full model {}",
                estimate(&self.real_area_hardness_to_load, |x| significant(x, 4)),
                significant(self.full_model.real_area_hardness_to_load, 4)
            ),
        )
        .row(
            "contact pixels at the hardness",
            estimate(&self.plastic_fraction, |x| significant(x, 3)),
        );
        if let Some(k) = &self.stiffness {
            t.row(
                "stiffness dF/dd (load-approach)",
                format!(
                    "{} N/m   full model {}",
                    estimate(k, |x| significant(x, 4)),
                    self.full_model
                        .stiffness
                        .map_or("-".into(), |j| format!("{} N/m", significant(j, 4)))
                ),
            );
        }
        if let Some(a) = &self.analogy_conductance {
            t.row(
                "k_s K / E' (Barber)",
                format!("{} W/K", estimate(a, |x| significant(x, 4))),
            );
        }
        if let Some(c) = &self.spots_conductance {
            t.row(
                "spots' conductance (BEM)",
                format!(
                    "{} W/K   full model 1/(R_s + R_L) {}",
                    estimate(c, |x| significant(x, 4)),
                    self.full_model
                        .joint_conductance
                        .map_or("-".into(), |j| format!("{} W/K", significant(j, 4)))
                ),
            );
        }
        t.into()
    }

    fn diagnostics(&self) -> Vec<&roughcontact_core::diagnostics::Diagnostics> {
        vec![&self.diagnostics]
    }
}

/// The surface's row: generated (its Hurst exponent, roll-off and cutoff) or the map's.
fn surface_row(s: &crate::study::RealisedSurface) -> String {
    match (s.hurst, s.rolloff, s.cutoff) {
        (Some(h), Some(r), Some(c)) => format!(
            "generated: Hurst {h}, roll-off {}, cutoff {}",
            length(r),
            length(c)
        ),
        _ => "the height map given (taken as periodic)".to_string(),
    }
}

impl Summarise for crate::study::DeterministicFlatReport {
    fn summary(&self) -> Summary {
        let mut t = Table::new(format!(
            "Flat contact of realised periodic surfaces: {} seeds, {}^2 pixels of {} (window {})",
            self.seeds,
            self.grid,
            length(self.pixel),
            length(self.window)
        ));
        t.row(
            "roughness sigma, slope m (realised)",
            format!(
                "{}, {}",
                length(self.surface.roughness),
                estimate(&self.surface.slope, |x| significant(x, 4))
            ),
        )
        .row("surface", surface_row(&self.surface))
        .row(
            "E', hardness",
            format!("{}, {}", pressure(self.modulus), pressure(self.hardness)),
        )
        .row(
            "Persson's form",
            format!(
                "{} (gamma {})",
                roughcontact_core::params::Choice::name(self.correction),
                significant(self.gamma, 4)
            ),
        );
        let thermal = self.conductivity.is_some();
        let mut heads = vec![
            "p [MPa]",
            "A/A0 BEM",
            "Persson",
            "model",
            "u [um] BEM",
            "Persson",
            "model",
            "K [Pa/m] BEM",
            "Persson",
            "model",
        ];
        if thermal {
            heads.extend(["h spots", "k_s K/E'", "Persson", "model"]);
        }
        let widths = vec![12; heads.len()];
        let mut c = Columns::new(&heads, &widths);
        let v = |x: f64| significant(x, 4);
        let m = |x: Option<f64>| x.map_or("-".into(), v);
        for r in &self.rows {
            let mut l = vec![
                v(r.pressure / 1e6),
                v(r.area_fraction.mean),
                v(r.persson.area_fraction.mean),
                m(r.model.map(|x| x.area_fraction)),
                v(r.mean_gap.mean * 1e6),
                v(r.persson.separation.mean * 1e6),
                m(r.model.map(|x| x.separation * 1e6)),
                v(r.stiffness.mean),
                v(r.persson.stiffness.mean),
                m(r.model.map(|x| x.stiffness)),
            ];
            if thermal {
                l.push(m(r.spots_conductance.map(|e| e.mean)));
                l.push(m(r.analogy_conductance.map(|e| e.mean)));
                l.push(m(r.persson.contact_conductance.map(|e| e.mean)));
                l.push(m(r.model.and_then(|x| x.contact_conductance)));
            }
            c.row(l);
        }
        let note = if thermal {
            "\n(conductances in W/(m^2 K); model: the flat-flat joint of the case's law on the \
             realised sigma and m)\n"
        } else {
            "\n(model: the flat-flat joint of the case's law on the realised sigma and m)\n"
        };
        Summary::of([t.into(), Section::text("\n"), c.into(), Section::text(note)])
    }

    fn diagnostics(&self) -> Vec<&roughcontact_core::diagnostics::Diagnostics> {
        vec![&self.diagnostics]
    }
}

impl Summarise for crate::study::DeterministicOutcome {
    fn summary(&self) -> Summary {
        match self {
            crate::study::DeterministicOutcome::Sphere(r) => r.summary(),
            crate::study::DeterministicOutcome::Flat(r) => r.summary(),
        }
    }

    fn diagnostics(&self) -> Vec<&roughcontact_core::diagnostics::Diagnostics> {
        match self {
            crate::study::DeterministicOutcome::Sphere(r) => r.diagnostics(),
            crate::study::DeterministicOutcome::Flat(r) => r.diagnostics(),
        }
    }
}
