//! What every report checks before it returns: finite numbers, and the solver a case asks for.

use crate::case::CaseSpec;
use roughcontact_core::error::SolveError;
use roughcontact_model::heat::thermal::ThermalResistance;
use roughcontact_model::mechanics::solver::Solver;

/// The solver for a case: `base` (whose influence-matrix cache it shares) with the case's
/// numerical settings.
pub(super) fn solver_for(case: &CaseSpec, base: &Solver) -> Result<Solver, SolveError> {
    Ok(base.with_config(case.solver_config()?))
}

/// A_r/A_a from which a result is flagged as outside the microcontact relations' range
/// (the Vickers law peaks at 0.89 for c2 = -0.15; only a constant hardness or elastic
/// summits go beyond).
pub(super) const REAL_AREA_WARNING: f64 = 0.9;

/// `value` if it is finite, else the error that names it.
pub(super) fn finite(quantity: &'static str, value: f64) -> Result<f64, SolveError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(SolveError::NonFinite { quantity, value })
    }
}

/// The results of a thermal resistance that must be finite.
pub(super) fn finite_resistance(r: &ThermalResistance) -> Result<(), SolveError> {
    finite("micro_resistance", r.micro_resistance)?;
    finite("macro_resistance", r.macro_resistance)?;
    finite("joint_resistance", r.joint_resistance)?;
    finite("joint_conductance", r.joint_conductance)?;
    Ok(())
}
