//! The `validate thermal`, `validate conforming` and `validate gas` summaries.

use crate::study::validation::{ConformingValidation, Stats, ThermalValidation};
use roughcontact_core::diagnostics::Diagnostics;

use super::sheet::{Columns, Section, Summarise, Summary, Table};

/// What a validation's `law` columns are: the law and the rule its summits come by.
fn validation_law(
    model: roughcontact_model::mechanics::micro::AsperityModel,
    what: &str,
) -> Section {
    Section::text(format!(
        "law = {what}{} summits: beta, eta from sigma and m (eta beta sigma = {}, McCool), S_y = H*/2.8, nu = 0.3 (an assumption: the data have no m4)\n\n",
        crate::case::laws::law(model).capabilities().label,
        roughcontact_model::surfaces::surface::SUMMIT_PRODUCT
    ))
}

impl Summarise for ThermalValidation {
    fn summary(&self) -> Summary {
        let mut sections = vec![Section::text(format!(
            "Thermal joint resistance vs measurements ({} points, {})\n\
             relative error = model / measured - 1; compact = thesis model (Eq. 26, compact R_s); full = full mechanics, R_s integrated (CMY correlation)\n\n",
            self.overall.compact.points, self.data
        ))];
        let pct = |x: f64| format!("{:.1} %", 100.0 * x);
        let with_law = self.overall.law.is_some();
        if with_law {
            sections.push(validation_law(self.asperity_model, "full mechanics with "));
        }
        let mut heads = vec![
            "programme",
            "points",
            "compact RMS",
            "compact mean",
            "full RMS",
            "full mean",
        ];
        let mut widths = vec![22, 6, 14, 14, 14, 14];
        if with_law {
            heads.extend(["law points", "law RMS", "law mean"]);
            widths.extend([10, 14, 14]);
        }
        let mut c = Columns::new(&heads, &widths);
        for g in self.programmes.iter().chain([&self.overall]) {
            let mut cells = vec![
                g.programme.clone(),
                g.compact.points.to_string(),
                pct(g.compact.rms_relative_error),
                pct(g.compact.mean_relative_error),
                pct(g.full.rms_relative_error),
                pct(g.full.mean_relative_error),
            ];
            if let Some(l) = &g.law {
                cells.extend([
                    l.points.to_string(),
                    pct(l.rms_relative_error),
                    pct(l.mean_relative_error),
                ]);
            }
            c.row(cells);
        }
        sections.push(c.into());
        let failed: Vec<_> = self
            .points
            .iter()
            .filter(|p| with_law && p.law.is_none())
            .collect();
        if !failed.is_empty() {
            let mut text = format!(
                "\n  the law's full model not solved for {} points:\n",
                failed.len()
            );
            for p in failed {
                text.push_str(&format!(
                    "    {}: {}\n",
                    p.case_id,
                    p.law_error.as_deref().unwrap_or("")
                ));
            }
            sections.push(Section::text(text));
        }
        let failed: Vec<_> = self.points.iter().filter(|p| p.full.is_none()).collect();
        if !failed.is_empty() {
            let mut text = format!("\n  full model not solved for {} points:\n", failed.len());
            for p in failed {
                text.push_str(&format!(
                    "    {}: {}\n",
                    p.case_id,
                    p.full_error.as_deref().unwrap_or("")
                ));
            }
            sections.push(Section::text(text));
        }
        let mut t = Table::new("\nCompact model vs the thesis' own model columns (RMS relative difference; the columns are\nrounded to about two decimals, and every row agrees within that rounding, see the tests)");
        let a = &self.thesis_agreement;
        t.row("R_s", pct(a.micro_resistance.rms_relative_error))
            .row("R_L", pct(a.macro_resistance.rms_relative_error))
            .row("R_j", pct(a.joint_resistance.rms_relative_error));
        sections.push(t.into());
        Summary::of(sections)
    }
    fn diagnostics(&self) -> Vec<&Diagnostics> {
        Vec::new()
    }
}

impl Summarise for ConformingValidation {
    fn summary(&self) -> Summary {
        let head = Section::text(format!(
            "Contact conductance of flat-flat joints vs measurements ({} points, {})\n\
             relative error = model / measured - 1; CMY correlation; implicit = Vickers law solved with the microcontact size (Eqs. 3, 10, 11), explicit = Song and Yovanovich\n\n",
            self.overall.points, self.data
        ));
        let pct = |x: f64| format!("{:.1} %", 100.0 * x);
        let mut sections = vec![head];
        if self.law.is_some() {
            sections.push(validation_law(self.asperity_model, ""));
        }
        let mut heads = vec![
            "specimen",
            "points",
            "implicit RMS",
            "implicit mean",
            "explicit RMS",
            "explicit mean",
        ];
        let mut widths = vec![14, 6, 14, 14, 14, 14];
        if self.law.is_some() {
            heads.extend(["law RMS", "law mean"]);
            widths.extend([14, 14]);
        }
        let mut c = Columns::new(&heads, &widths);
        let mut line = |name: &str, a: &Stats, b: &Stats, l: Option<&Stats>| {
            let mut cells = vec![
                name.to_string(),
                a.points.to_string(),
                pct(a.rms_relative_error),
                pct(a.mean_relative_error),
                pct(b.rms_relative_error),
                pct(b.mean_relative_error),
            ];
            if let Some(l) = l {
                cells.extend([pct(l.rms_relative_error), pct(l.mean_relative_error)]);
            }
            c.row(cells);
        };
        for (a, b) in self.specimens.iter().zip(&self.explicit.specimens) {
            let l = self
                .law
                .as_ref()
                .and_then(|v| v.specimens.iter().find(|s| s.specimen == a.specimen))
                .map(|s| &s.errors);
            line(&a.specimen, &a.errors, &b.errors, l);
        }
        line(
            "all",
            &self.overall,
            &self.explicit.overall,
            self.law.as_ref().map(|v| &v.overall),
        );
        sections.push(c.into());
        Summary::of(sections)
    }
    fn diagnostics(&self) -> Vec<&Diagnostics> {
        Vec::new()
    }
}

impl Summarise for crate::study::validation::GasValidation {
    fn summary(&self) -> Summary {
        let head = Section::text(format!(
            "Joints in a gas vs measurements ({} points, {})\n\
             model h_j = measured vacuum h_c + h_g(Y) at the conforming model's separation; geometric mean of model / measured; accommodation: Song and Yovanovich's measured values\n\n",
            self.overall.lumped.points, self.data
        ));
        let mut c = Columns::new(&["group", "points", "lumped", "integral"], &[30, 6, 10, 10]);
        for g in self
            .gases
            .iter()
            .chain(&self.regimes)
            .chain(std::iter::once(&self.overall))
        {
            c.row(vec![
                g.group.clone(),
                g.lumped.points.to_string(),
                format!("{:.3}", g.lumped.geometric_mean_ratio),
                format!("{:.3}", g.integral.geometric_mean_ratio),
            ]);
        }
        Summary::of([head, c.into()])
    }
    fn diagnostics(&self) -> Vec<&Diagnostics> {
        Vec::new()
    }
}
