//! The readable summary of `calibrate`.

use crate::report::calibrate::{Band, CalibrationReport};
use crate::report::held_out::{CalibrationValidation, HeldOutStats};
use roughcontact_core::diagnostics::Diagnostics;

use super::{pressure, significant, with_unit, Columns, Section, Summarise, Summary, Table};

impl Summarise for CalibrationReport {
    fn summary(&self) -> Summary {
        let mut sections = vec![Section::text(format!(
            "Calibration on {} measured points of {} [{}] against {}; error in ln {} (docs/calibration.md)\n\n",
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
            let v = |x: Option<f64>| x.map_or("-".to_string(), |x| with_unit(x, i.unit));
            c.row(vec![
                i.key.clone(),
                with_unit(i.map, i.unit),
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

impl Summarise for CalibrationValidation {
    fn summary(&self) -> Summary {
        let pct = |x: f64| format!("{:.1} %", 100.0 * x);
        let mut sections = vec![Section::text(format!(
            "Held-out calibration on {}: {} fitted on the {} lowest {}s of every series with at \
             least {} points, the rest predicted ({})\n\n",
            self.data,
            self.fitted,
            self.calibrated_on,
            self.condition,
            crate::report::held_out::MIN_SERIES_POINTS,
            if self.sampled {
                "posterior bands"
            } else {
                "Laplace bands"
            },
        ))];
        let mut c = Columns::new(
            &[
                "series",
                "points",
                "error s",
                "c1 given",
                "c1 fitted [GPa]",
                "RMS before",
                "RMS after",
                "in 90 %",
            ],
            &[28, 7, 9, 11, 18, 11, 11, 8],
        );
        for s in &self.series {
            let st = HeldOutStats::of_series(s);
            c.row(vec![
                s.series.clone(),
                s.points.to_string(),
                format!("{:.3}", s.error),
                pressure(s.given_c1),
                match s.c1_std {
                    Some(sd) => format!(
                        "{} ± {}",
                        significant(s.map_c1 / 1e9, 3),
                        significant(sd / 1e9, 2)
                    ),
                    None => pressure(s.map_c1),
                },
                pct(st.uncalibrated.rms_relative_error),
                pct(st.calibrated.rms_relative_error),
                format!(
                    "{}/{}",
                    (st.inside_90 * st.points as f64).round(),
                    st.points
                ),
            ]);
        }
        sections.push(c.into());
        let o = &self.overall;
        let mut t = Table::new("\nAll held-out points");
        t.row("held-out points", o.points.to_string())
            .row(
                "RMS error, uncalibrated",
                pct(o.uncalibrated.rms_relative_error),
            )
            .row(
                "RMS error, calibrated",
                pct(o.calibrated.rms_relative_error),
            )
            .row(
                "mean error, uncalibrated / calibrated",
                format!(
                    "{} / {}",
                    pct(o.uncalibrated.mean_relative_error),
                    pct(o.calibrated.mean_relative_error)
                ),
            )
            .row("inside the 50 % band", pct(o.inside_50))
            .row("inside the 90 % band", pct(o.inside_90));
        sections.push(t.into());
        Summary::of(sections)
    }
    fn diagnostics(&self) -> Vec<&Diagnostics> {
        Vec::new()
    }
}
