//! A gas's properties at the case's temperature ([`gas`]).

use super::types::*;
use crate::case::CaseSpec;
use crate::finite;
use roughcontact_core::diagnostics::Diagnostics;
use roughcontact_core::error::SolveError;
use roughcontact_model::heat::gas::GasLibrary as _;

/// A gas's properties at the case's temperature, and its mean free path at the case's gas
/// pressure if given and above 0 (at 0 the path is unbounded: none, with a note).
///
/// Every number of the result is finite (checked before it is returned).
pub fn gas(case: &CaseSpec) -> Result<GasReport, SolveError> {
    let crate::case::GasInputs {
        gas,
        temperature: t,
        properties,
        notes,
        pressure,
    } = case.gas_inputs()?;
    let mut diagnostics = Diagnostics::default();
    diagnostics.extend(notes);
    // at 0 Pa (a vacuum) the mean free path is unbounded: none, and a note that says so
    let free_path_at = pressure.filter(|p| *p > 0.0);
    if pressure.is_some() && free_path_at.is_none() {
        diagnostics.push(roughcontact_core::diagnostics::Diagnostic::MeanFreePathUnbounded);
    }
    let report = GasReport {
        command: "gas",
        gas,
        temperature: t,
        valid_range: gas.range().map(|(a, b)| [a, b]),
        properties,
        beta: properties.beta(),
        pressure,
        mean_free_path: free_path_at.map(|p| properties.mean_free_path(t, p)),
        diagnostics,
    };
    finite::check(&report)?;
    Ok(report)
}
