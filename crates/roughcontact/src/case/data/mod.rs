//! Data files read into cases: the shipped measurement sets' rows ([`read_thermal_data`],
//! [`read_conforming_data`], [`read_gas_data`]), a user's calibration data
//! ([`read_calibration_data`]) and the held-out study's files ([`HeldOutData`]). Text
//! is parsed here, with the case resolution, and every value is checked by its parameter's
//! rules; reading files is the caller's. The studies that use them are in
//! [`crate::study`].

mod calibration;
mod held_out;
mod rows;

pub use calibration::{
    read_calibration_data, CalibrationData, CalibrationPoint, Measured, CONDITIONS,
};
pub use held_out::{HeldOutData, HeldOutRows};
pub use roughcontact_model::data::datafile::DataError;
pub use rows::{
    read_conforming_data, read_gas_data, read_thermal_data, ConformingDataRow, GasDataRow,
    ThermalDataRow, CONFORMING_DATA, GAS_DATA_MICROHARDNESS, THERMAL_DATA,
};

use crate::case::CaseSpec;
use roughcontact_core::params::Param;
use roughcontact_model::data::datafile::{FieldError, Fields};

/// A case input of a data row in the file's unit (`scale` to SI), checked by the
/// parameter's rules and set on `case`; returns the value as in the file.
pub(crate) fn input(
    row: &mut Fields,
    case: &mut CaseSpec,
    column: &str,
    param: Param,
    scale: f64,
) -> Result<f64, FieldError> {
    let value = row.number(column, false, |_| true, "a number")?;
    case.set(param, value * scale)
        .map_err(|e| FieldError::new(column, e.to_string()))?;
    row.note_input(param, column);
    Ok(value)
}

/// A step of resolving a row's case; a refused parameter names its column.
pub(crate) fn resolved<T>(
    row: &Fields,
    step: Result<T, roughcontact_core::ParamError>,
) -> Result<T, FieldError> {
    step.map_err(|e| {
        let column = match e.param() {
            Some(roughcontact_core::params::Name::Key(k)) => row.column_of(k.param),
            _ => None,
        };
        FieldError::new(column.unwrap_or("inputs"), e.to_string())
    })
}
