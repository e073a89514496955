//! The `deterministic` check's summary.

use super::sheet::{length, pressure, significant, Summarise, Summary, Table};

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
        t.into()
    }

    fn diagnostics(&self) -> Vec<&roughcontact_core::diagnostics::Diagnostics> {
        vec![&self.diagnostics]
    }
}
