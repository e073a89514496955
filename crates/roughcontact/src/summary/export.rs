//! The `export` command's summary: the conductance table with its units.

use roughcontact_core::diagnostics::Diagnostics;

use super::sheet::{significant, Columns, Section, Summarise, Summary};

impl Summarise for crate::report::ConductanceTable {
    fn diagnostics(&self) -> Vec<&Diagnostics> {
        vec![&self.diagnostics]
    }
    fn summary(&self) -> Summary {
        let head = Section::text(format!(
            "Conductance of a flat-flat joint ({}) against the contact pressure: {} rows, \
             linear interpolation within {} % of the model (largest found {} % at {} \
             checked pressures)\n\n",
            roughcontact_core::params::Choice::name(self.asperity_model),
            self.rows.len(),
            significant(100.0 * self.tolerance, 3),
            significant(100.0 * self.max_interpolation_error, 3),
            self.checked_pressures
        ));
        let gas = self.rows.iter().any(|r| r.gap_conductance.is_some());
        let radiation = self.rows.iter().any(|r| r.radiation_conductance.is_some());
        let mut heads = vec!["pressure [MPa]", "h_j [W/(m^2 K)]", "h_c [W/(m^2 K)]"];
        if gas {
            heads.push("h_g [W/(m^2 K)]");
        }
        if radiation {
            heads.push("h_r [W/(m^2 K)]");
        }
        let widths = vec![16; heads.len()];
        let mut c = Columns::new(&heads, &widths);
        for r in &self.rows {
            let mut cells = vec![
                significant(r.pressure / 1e6, 5),
                significant(r.joint_conductance, 6),
                significant(r.contact_conductance, 6),
            ];
            if gas {
                cells.push(r.gap_conductance.map_or("-".into(), |h| significant(h, 6)));
            }
            if radiation {
                cells.push(
                    r.radiation_conductance
                        .map_or("-".into(), |h| significant(h, 6)),
                );
            }
            c.row(cells);
        }
        Summary::of([head, c.into()])
    }
}
