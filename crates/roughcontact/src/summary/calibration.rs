//! The readable summary of `calibrate`.

use crate::report::calibrate::{Band, CalibrationReport};
use roughcontact_core::diagnostics::Diagnostics;

use super::{significant, Columns, Section, Summarise, Summary, Table};

impl Summarise for CalibrationReport {
    fn summary(&self) -> Summary {
        let mut sections = vec![Section::text(format!(
            "Calibration on {} measured points of {} [{}] against {}; error in ln {} (module docs)\n\n",
            self.points.len(),
            self.measured.name(),
            self.measured.unit(),
            self.condition,
            self.measured.name(),
        ))];
        let mut c = Columns::new(
            &[
                "input",
                "MAP",
                "Laplace sd",
                "posterior mean",
                "sd",
                "5 %",
                "95 %",
            ],
            &[22, 14, 12, 16, 12, 12, 12],
        );
        for i in &self.inputs {
            let p = i.posterior;
            let v = |x: Option<f64>| x.map_or("-".to_string(), |x| significant(x, 4));
            c.row(vec![
                i.key.clone(),
                significant(i.map, 5),
                v(i.laplace_std),
                v(p.map(|p| p.mean)),
                v(p.map(|p| p.std)),
                v(p.map(|p| p.p05)),
                v(p.map(|p| p.p95)),
            ]);
        }
        sections.push(c.into());
        if let Some(s) = &self.sampler {
            let mut t = Table::new("\nPosterior sampler (affine-invariant ensemble)");
            t.row(
                "walkers, steps (warm-up)",
                format!("{}, {} ({})", s.walkers, s.steps, s.warmup),
            )
            .row(
                "split R-hat",
                s.rhat
                    .iter()
                    .map(|r| format!("{r:.4}"))
                    .collect::<Vec<_>>()
                    .join(", "),
            )
            .row(
                "effective samples",
                s.effective_samples
                    .iter()
                    .map(|e| format!("{e:.0}"))
                    .collect::<Vec<_>>()
                    .join(", "),
            )
            .row(
                "autocorrelation time",
                s.autocorrelation_time
                    .iter()
                    .map(|e| format!("{e:.1}"))
                    .collect::<Vec<_>>()
                    .join(", "),
            )
            .row("acceptance", format!("{:.2}", s.acceptance))
            .row("converged", if s.converged { "yes" } else { "no" });
            sections.push(t.into());
        }
        if let Some(m) = self.model_scatter {
            let mut t = Table::new("");
            t.row("model scatter (ln)", format!("{m:.4}"));
            sections.push(t.into());
        }
        let bands = |title: &str, rows: &[Band]| -> Section {
            let mut c = Columns::new(
                &[
                    title, "measured", "MAP", "5 %", "25 %", "50 %", "75 %", "95 %",
                ],
                &[14, 12, 12, 12, 12, 12, 12, 12],
            );
            for b in rows {
                c.row(vec![
                    significant(b.condition, 5),
                    b.measured.map_or("-".into(), |m| significant(m, 5)),
                    significant(b.map, 5),
                    significant(b.p05, 5),
                    significant(b.p25, 5),
                    significant(b.p50, 5),
                    significant(b.p75, 5),
                    significant(b.p95, 5),
                ]);
            }
            c.into()
        };
        let unit_of = |p: &str| {
            crate::report::calibrate::CONDITIONS
                .iter()
                .find(|x| x.info().name == p)
                .and_then(|x| roughcontact_core::params::Key::effective(*x).si_unit())
                .unwrap_or("")
        };
        let head = format!("{} [{}]", self.condition, unit_of(self.condition));
        sections.push(Section::text(format!(
            "\nThe fit: posterior predictive at the data ({} [{}])\n",
            self.measured.name(),
            self.measured.unit()
        )));
        sections.push(bands(&head, &self.fit));
        if !self.prediction.is_empty() {
            sections.push(Section::text("\nPrediction\n"));
            sections.push(bands(&head, &self.prediction));
        }
        Summary::of(sections)
    }
    fn diagnostics(&self) -> Vec<&Diagnostics> {
        vec![&self.diagnostics]
    }
}
