//! The `uncertainty` study's summary.

use roughcontact_core::message::Message;
use roughcontact_core::params::Name;

use super::sheet::{significant, Section, Summary, Table};

/// The summary of an uncertainty run, with the sensitivity indices of `result` (the
/// output a person asked for; all of them are in the JSON).
pub fn uncertainty(r: &crate::study::UncertaintyReport, result: &str) -> Summary {
    {
        let mut t = Table::new(format!(
            "Uncertainty of {} ({} {} samples, seed {}, {} evaluations)",
            r.evaluate, r.samples, r.sampling, r.seed, r.evaluations
        ));
        for i in &r.inputs {
            let d = &i.distribution;
            let unit =
                roughcontact_core::Key::parse(&i.name, roughcontact_core::params::FrontEnd::Toml)
                    .and_then(|k| k.si_unit())
                    .map_or(String::new(), |u| format!(" {u}"));
            let mut text = format!("{:?}", d.shape).to_lowercase();
            for (name, v) in [
                ("mean", d.mean),
                ("std", d.std),
                ("lower", d.lower),
                ("mode", d.mode),
                ("upper", d.upper),
            ] {
                if let Some(v) = v {
                    text.push_str(&format!(" {name} {}{unit}", significant(v, 5)));
                }
            }
            if i.truncated_mass > 1e-6 {
                text.push_str(&format!(" (truncated to {})", i.support));
            }
            t.row(format!("input {}", i.name), text);
        }
        t.gap();
        let main: Vec<&String> = r
            .outputs
            .keys()
            .filter(|k| !k.contains('.') || k.as_str() == result)
            .collect();
        for k in main {
            let o = &r.outputs[k];
            let unit = r.units.get(k).map_or(String::new(), |u| format!(" {u}"));
            let p: Vec<String> = o
                .percentiles
                .iter()
                .map(|(n, v)| format!("{n} {}{unit}", significant(*v, 5)))
                .collect();
            t.row(
                k.clone(),
                format!(
                    "{}{unit} +- {}{unit} ({})",
                    significant(o.mean, 5),
                    significant(o.std, 3),
                    p.join(", ")
                ),
            );
        }
        t.gap();
        t.row("failed samples", r.failed.count.to_string());
        if let Some(Some(ix)) = r
            .sensitivity
            .as_ref()
            .map(|s| s.get(result).cloned().flatten())
        {
            t.gap();
            let mut rows: Vec<_> = ix.iter().collect();
            rows.sort_by(|a, b| b.1.total.total_cmp(&a.1.total));
            for (name, i) in rows {
                t.row(
                    format!("{} <- {name}", result),
                    format!(
                        "first order {:.3} +- {:.3}, total {:.3} +- {:.3}",
                        i.first_order, i.first_order_conf, i.total, i.total_conf
                    ),
                );
            }
        }
        Summary::of([
            t.into(),
            Section::text(
                Message::text("(all results: ")
                    .n(Name::Other("format"))
                    .t(" json)\n"),
            ),
        ])
    }
}
