//! Conductance tables for finite-element codes ([`conductance_table`]): a flat-flat joint's
//! conductance against the contact pressure, on points chosen so that linear interpolation
//! between neighbours (what an FE code does between the rows of a table) is within a stated
//! tolerance of the model, checked on every interval; and the forms the codes read
//! ([`calculix`], [`csv`]).
//!
//! The pressure is the table's variable: the case gives the joint (surfaces, hardness,
//! conductivities, a gas, emissivities), not a load or a pressure. Every row is the
//! `thermal` command's own answer for the case at that pressure: the microcontacts'
//! conductance `h_c` of the case's asperity law, the gas gap's `h_g` there (with a gas) and
//! the radiation's `h_r` (with emissivities); the joint's `h_j = h_c + h_g + h_r` is what an
//! FE code takes as the interface's conductance in contact.

use schemars::JsonSchema;
use serde::Serialize;

use super::thermal::thermal_unchecked;
use super::types::*;
use crate::case::CaseSpec;
use crate::finite;
use roughcontact_core::diagnostics::Diagnostics;
use roughcontact_core::error::{ParamError, SolveError};
use roughcontact_core::message::Message;
use roughcontact_core::params::Param;
use roughcontact_model::mechanics::micro::AsperityModel;
use roughcontact_model::mechanics::solver::Solver;

/// The interpolation tolerance by default: linear interpolation between rows within 0.5 %
/// of the model.
pub const DEFAULT_TOLERANCE: f64 = 0.005;
/// The tolerances a table can be asked for.
pub const TOLERANCE_RANGE: (f64, f64) = (1e-5, 0.1);
/// The most rows a table may have: a table that would need more is refused (ask for a
/// looser tolerance or a narrower range).
pub const MAX_TABLE_ROWS: usize = 2000;
/// The widest pressure range: six decades.
pub const MAX_DECADES: f64 = 6.0;
/// The rows a table starts from, per decade of pressure, before it is refined.
const START_PER_DECADE: f64 = 4.0;
/// Where the interpolation is checked in each interval: at `k / CHECKS` of its width,
/// `k = 1 .. CHECKS - 1` (linear in the pressure, as an FE code interpolates).
const CHECKS: usize = 8;

/// One row of a conductance table, SI.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, JsonSchema)]
pub struct ConductanceRow {
    /// Contact pressure, Pa.
    #[schemars(extend("x-unit" = "Pa"))]
    pub pressure: f64,
    /// The joint's conductance h_j = h_c + h_g + h_r, W/(m^2 K): the FE code's value.
    #[schemars(extend("x-unit" = "W/(m^2 K)"))]
    pub joint_conductance: f64,
    /// The microcontacts' conductance h_c, W/(m^2 K).
    #[schemars(extend("x-unit" = "W/(m^2 K)"))]
    pub contact_conductance: f64,
    /// The gas gap's conductance h_g at this pressure, W/(m^2 K) (with a gas).
    #[schemars(extend("x-unit" = "W/(m^2 K)"))]
    pub gap_conductance: Option<f64>,
    /// The radiation's conductance h_r, W/(m^2 K) (with emissivities).
    #[schemars(extend("x-unit" = "W/(m^2 K)"))]
    pub radiation_conductance: Option<f64>,
}

/// `export`: a flat-flat joint's conductance against the contact pressure.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct ConductanceTable {
    /// "export".
    pub command: &'static str,
    /// The microcontacts' law.
    pub asperity_model: AsperityModel,
    /// The joint's temperature, K, if the case gives it (the gas's and the radiation's).
    #[schemars(extend("x-unit" = "K"))]
    pub temperature: Option<f64>,
    /// The largest relative error of linear interpolation between rows that was accepted.
    pub tolerance: f64,
    /// The largest relative error of linear interpolation found at the checked pressures
    /// (at most `tolerance`), in h_j and h_c alike.
    pub max_interpolation_error: f64,
    /// The pressures the interpolation was checked at, besides the rows.
    pub checked_pressures: usize,
    /// The rows, pressure increasing; every conductance increases with it (checked).
    pub rows: Vec<ConductanceRow>,
    /// Notes and warnings (the case's at the first row).
    #[serde(flatten)]
    pub diagnostics: Diagnostics,
}

/// The table of the case's flat-flat joint over contact pressures `from` to `to` (Pa),
/// with linear interpolation between rows within `tolerance` (relative) of the model.
///
/// Refused, naming the input: a case with a load or a pressure (the table's variable), a
/// curved contact, a range that is empty, crosses zero or spans more than
/// [`MAX_DECADES`], a tolerance outside [`TOLERANCE_RANGE`], and a table that would need
/// more than [`MAX_TABLE_ROWS`] rows. Every number of the result is finite (checked).
pub fn conductance_table(
    case: &CaseSpec,
    from: f64,
    to: f64,
    tolerance: f64,
) -> Result<ConductanceTable, SolveError> {
    let table = table_unchecked(case, from, to, tolerance)?;
    finite::check(&table)?;
    Ok(table)
}

fn range_error(message: String) -> SolveError {
    SolveError::Param(ParamError::conflict(Message::text(message)))
}

fn table_unchecked(
    case: &CaseSpec,
    from: f64,
    to: f64,
    tolerance: f64,
) -> Result<ConductanceTable, SolveError> {
    for given in [Param::Load, Param::Pressure] {
        if case.contains(given) {
            return Err(SolveError::Param(ParamError::conflict(
                Message::text("")
                    .n(given)
                    .t(" is given, but a conductance table runs over the contact pressure itself: give the joint without it"),
            )));
        }
    }
    if !(from.is_finite() && to.is_finite() && from > 0.0 && to > from) {
        return Err(range_error(format!(
            "the table's pressures must be a range from a positive pressure to a larger one, got {from} Pa to {to} Pa"
        )));
    }
    let decades = (to / from).log10();
    if decades > MAX_DECADES {
        return Err(range_error(format!(
            "the table's range spans {decades:.1} decades; at most {MAX_DECADES} (one table per regime of the joint)"
        )));
    }
    if !(TOLERANCE_RANGE.0..=TOLERANCE_RANGE.1).contains(&tolerance) {
        return Err(SolveError::Param(ParamError::conflict(Message::text(
            format!(
            "the table's interpolation tolerance must be from {} to {} (relative), got {tolerance}",
            TOLERANCE_RANGE.0, TOLERANCE_RANGE.1
        ),
        ))));
    }
    // the joint's shape, read with the table's first pressure in place
    let mut probe = case.clone();
    probe.set(Param::Pressure, from)?;
    if matches!(probe.geometry()?, crate::case::Geometry::Curved(_)) {
        return Err(SolveError::Param(ParamError::conflict(
            Message::text("a conductance table is of a flat-flat (conforming) joint: give the bodies flat (no ")
                .n(Param::Radius)
                .t(")"),
        )));
    }
    let solver = Solver::default();
    let mut first: Option<ThermalReport> = None;
    let mut evaluate = |p: f64| -> Result<ConductanceRow, SolveError> {
        let mut c = case.clone();
        c.set(Param::Pressure, p)?;
        let r = match thermal_unchecked(&c, &solver)? {
            ThermalOutcome::One(r) => *r,
            ThermalOutcome::Both(b) => b.full,
        };
        let Some(h_c) = r.contact_conductance else {
            return Err(SolveError::Param(ParamError::conflict(Message::text(
                "a conductance table is of a flat-flat (conforming) joint: give the bodies flat (no radius)",
            ))));
        };
        let row = ConductanceRow {
            pressure: p,
            joint_conductance: h_c
                + r.gap_conductance.unwrap_or(0.0)
                + r.radiation_conductance.unwrap_or(0.0),
            contact_conductance: h_c,
            gap_conductance: r.gap_conductance,
            radiation_conductance: r.radiation_conductance,
        };
        if first.is_none() {
            first = Some(r);
        }
        Ok(row)
    };
    // start log-spaced, then halve (in log p) every interval whose linear interpolation
    // misses the model by more than the tolerance at a checked pressure
    let n0 = ((decades * START_PER_DECADE).ceil() as usize).max(1);
    let mut rows = Vec::with_capacity(n0 + 1);
    for i in 0..=n0 {
        let p = from * (to / from).powf(i as f64 / n0 as f64);
        rows.push(evaluate(if i == n0 { to } else { p })?);
    }
    let mut checked = 0;
    let mut worst = 0.0f64;
    let mut i = 0;
    while i + 1 < rows.len() {
        let (a, b) = (rows[i], rows[i + 1]);
        let mut miss = 0.0f64;
        for k in 1..CHECKS {
            let t = k as f64 / CHECKS as f64;
            let m = evaluate(a.pressure + t * (b.pressure - a.pressure))?;
            for (ya, yb, y) in [
                (
                    a.joint_conductance,
                    b.joint_conductance,
                    m.joint_conductance,
                ),
                (
                    a.contact_conductance,
                    b.contact_conductance,
                    m.contact_conductance,
                ),
            ] {
                miss = miss.max(((ya + t * (yb - ya)) / y - 1.0).abs());
            }
        }
        if miss > tolerance {
            if rows.len() >= MAX_TABLE_ROWS {
                return Err(SolveError::Param(ParamError::conflict(Message::text(format!(
                    "the table would need more than {MAX_TABLE_ROWS} rows for linear interpolation within {tolerance} of the model: ask for a looser tolerance or a narrower range"
                )))));
            }
            rows.insert(i + 1, evaluate((a.pressure * b.pressure).sqrt())?);
            continue;
        }
        checked += CHECKS - 1;
        worst = worst.max(miss);
        i += 1;
    }
    // monotone: an FE code's table of conductance against pressure increases
    if let Some(w) = rows.windows(2).find(|w| {
        w[1].joint_conductance < w[0].joint_conductance
            || w[1].contact_conductance < w[0].contact_conductance
    }) {
        return Err(SolveError::Param(ParamError::conflict(Message::text(format!(
            "the model's conductance falls between {} Pa and {} Pa: the table would not be monotone",
            w[0].pressure, w[1].pressure
        )))));
    }
    let first = first.expect("at least two rows were evaluated");
    let mut diagnostics = Diagnostics::default();
    for d in first
        .diagnostics
        .typed()
        .iter()
        .chain(first.mechanics.diagnostics().typed())
    {
        diagnostics.push(d.clone());
    }
    Ok(ConductanceTable {
        command: "export",
        asperity_model: case.asperity_model(),
        temperature: first
            .gas
            .as_ref()
            .map(|g| g.temperature)
            .or(first.radiation.map(|r| r.temperature)),
        tolerance,
        max_interpolation_error: worst,
        checked_pressures: checked,
        rows,
        diagnostics,
    })
}

/// The table as CalculiX (and Abaqus) read it: a `*GAP CONDUCTANCE` card whose data lines
/// are `conductance, contact pressure[, temperature]` (SI: W/(m^2 K), Pa, K), after
/// comment lines (`**`) that say what it is. It goes under the `*SURFACE INTERACTION` of
/// the contact pair (docs/export.md).
pub fn calculix(table: &ConductanceTable) -> String {
    let mut s =
        format!(
        "** roughcontact {}: joint conductance h_j = h_c + h_g + h_r of a flat-flat joint ({}) \
         against the contact pressure\n** linear interpolation between lines within {} of the \
         model (checked at {} pressures); units W/(m^2 K), Pa{}\n*GAP CONDUCTANCE\n",
        env!("CARGO_PKG_VERSION"),
        roughcontact_core::params::Choice::name(table.asperity_model),
        table.tolerance,
        table.checked_pressures,
        if table.temperature.is_some() { ", K" } else { "" },
    );
    for r in &table.rows {
        match table.temperature {
            Some(t) => s.push_str(&format!(
                "{:.9e}, {:.9e}, {t}\n",
                r.joint_conductance, r.pressure
            )),
            None => s.push_str(&format!(
                "{:.9e}, {:.9e}\n",
                r.joint_conductance, r.pressure
            )),
        }
    }
    s
}

/// The table as CSV with the units in the header (`pressure [Pa]`, ...); an absent column
/// (no gas, no radiation) is left out.
pub fn csv(table: &ConductanceTable) -> String {
    let gas = table.rows.iter().any(|r| r.gap_conductance.is_some());
    let radiation = table.rows.iter().any(|r| r.radiation_conductance.is_some());
    let mut s =
        String::from("pressure [Pa],joint_conductance [W/(m^2 K)],contact_conductance [W/(m^2 K)]");
    if gas {
        s.push_str(",gap_conductance [W/(m^2 K)]");
    }
    if radiation {
        s.push_str(",radiation_conductance [W/(m^2 K)]");
    }
    s.push('\n');
    for r in &table.rows {
        s.push_str(&format!(
            "{:e},{:e},{:e}",
            r.pressure, r.joint_conductance, r.contact_conductance
        ));
        if gas {
            s.push_str(&format!(",{:e}", r.gap_conductance.unwrap_or(f64::NAN)));
        }
        if radiation {
            s.push_str(&format!(
                ",{:e}",
                r.radiation_conductance.unwrap_or(f64::NAN)
            ));
        }
        s.push('\n');
    }
    s
}
