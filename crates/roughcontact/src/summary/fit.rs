//! The `sweep --fit` correlations' summary.

use super::sheet::{significant, Section, Summary};

/// The summary of the correlations' refit to `source`'s solved cases.
pub fn fit(r: &roughcontact_model::studies::fit::FitReport, source: &str) -> Summary {
    {
        use std::fmt::Write as _;
        let path = source;
        let mut out = String::new();
        let pct = |x: f64| format!("{:.2} %", 100.0 * x);
        let _ = writeln!(out, "Fits to {} solved cases of {}", r.points, path);
        let _ = writeln!(out, "relative errors (value / full model - 1): RMS, max\n");
        let pm = |f: &roughcontact_model::studies::fit::FormFit, name: &str| {
            format!(
                "{name} = {} +- {}",
                significant(f.coefficients[name], 5),
                significant(f.uncertainties[name], 2)
            )
        };
        for (title, f, names) in [
            ("Eq. (24)  P0' = 1/(1 + c alpha tau^d)", &r.eq24, ["c", "d"]),
            (
                "Eq. (26)  a_L' = c0 sqrt(alpha + c0^-2 tau^2e) / tau^e",
                &r.eq26,
                ["c0", "e"],
            ),
        ] {
            let _ = writeln!(out, "{title}");
            let _ = writeln!(out, "  refitted: {}, {}", pm(f, names[0]), pm(f, names[1]));
            let _ = writeln!(
                out,
                "            RMS {}, max {}",
                pct(f.rms_relative_error),
                pct(f.max_relative_error)
            );
            let _ = writeln!(
                out,
                "  paper's:  RMS {}, max {}\n",
                pct(f.paper.rms_relative_error),
                pct(f.paper.max_relative_error)
            );
        }
        let (ip, ia) = (
            &r.improved.max_pressure_ratio,
            &r.improved.macrocontact_radius_ratio,
        );
        let _ = writeln!(
            out,
            "Improved correlation in (alpha, H_mic/P0_Hz) ({} coefficients each)",
            ip.coefficients.len()
        );
        for (name, f) in [("P0': ", ip), ("a_L':", ia)] {
            let _ = writeln!(
                out,
                "  {name} refitted RMS {}, max {};  builtin RMS {}, max {}",
                pct(f.rms_relative_error),
                pct(f.max_relative_error),
                pct(f.builtin.rms_relative_error),
                pct(f.builtin.max_relative_error)
            );
        }
        Summary::of([Section::text(out)])
    }
}
