//! The `gas` command's summary.

use roughcontact_core::diagnostics::Diagnostics;

use super::sheet::{length, pressure, significant, Summarise, Summary, Table};

impl Summarise for crate::report::GasReport {
    fn diagnostics(&self) -> Vec<&Diagnostics> {
        vec![&self.diagnostics]
    }
    fn summary(&self) -> Summary {
        let p = &self.properties;
        let mut t = Table::new(format!(
            "Gas properties: {} at {} K",
            roughcontact_core::params::Choice::name(self.gas),
            significant(self.temperature, 6)
        ));
        t.row(
            "conductivity k_g",
            format!("{} W/(m K)", significant(p.conductivity, 5)),
        )
        .row(
            "viscosity mu",
            format!("{} uPa s", significant(p.viscosity * 1e6, 5)),
        )
        .row(
            "gamma, Pr",
            format!(
                "{}, {}",
                significant(p.heat_capacity_ratio, 5),
                significant(p.prandtl, 4)
            ),
        )
        .row(
            "molar mass",
            format!("{} g/mol", significant(p.molar_mass * 1e3, 6)),
        )
        .row("beta = 2 gamma/((gamma + 1) Pr)", significant(self.beta, 5));
        if let (Some(pr), Some(l)) = (self.pressure, self.mean_free_path) {
            t.row(
                "mean free path at",
                format!("{}: {}", pressure(pr), length(l)),
            );
        }
        if let Some([lo, hi]) = self.valid_range {
            t.row("data valid", format!("{lo} K to {hi} K"));
        }
        t.into()
    }
}
