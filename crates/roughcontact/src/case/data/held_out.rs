//! The files `validate calibration` reads: sphere-flat or flat-flat measurement series,
//! told apart by their header.

use super::rows::{read_conforming_data, read_thermal_data, ConformingDataRow, ThermalDataRow};
use roughcontact_model::data::datafile::DataError;

/// A data file a held-out validation reads: sphere-flat or flat-flat, told apart by its
/// header (a `force_N` column or a `pressure_MPa` one).
#[derive(Debug, Clone, PartialEq)]
pub enum HeldOutData {
    /// Sphere-flat joints in a vacuum.
    SphereFlat(Vec<ThermalDataRow>),
    /// Flat-flat joints in a vacuum.
    FlatFlat(Vec<ConformingDataRow>),
}

impl HeldOutData {
    /// Reads a data file's text (comment lines `#` before the header are skipped).
    pub fn read(text: &str) -> Result<Self, DataError> {
        let header = text
            .lines()
            .find(|l| !l.trim_start().starts_with('#') && !l.trim().is_empty())
            .unwrap_or("");
        let has = |c: &str| header.split(',').any(|h| h.trim().trim_matches('"') == c);
        if has("force_N") {
            read_thermal_data(text).map(Self::SphereFlat)
        } else if has("pressure_MPa") {
            read_conforming_data(text).map(Self::FlatFlat)
        } else {
            Err(DataError {
                line: 1,
                column: None,
                message: "neither a sphere-flat file (a force_N column) nor a flat-flat one (a \
                          pressure_MPa column): see data/README.md"
                    .to_string(),
            })
        }
    }

    /// Its rows.
    pub fn rows(&self) -> HeldOutRows<'_> {
        match self {
            Self::SphereFlat(r) => HeldOutRows::SphereFlat(r),
            Self::FlatFlat(r) => HeldOutRows::FlatFlat(r),
        }
    }
}

/// The rows of a data file a held-out validation runs on.
#[derive(Debug, Clone, Copy)]
pub enum HeldOutRows<'a> {
    /// Sphere-flat joints in a vacuum (R_j against load).
    SphereFlat(&'a [ThermalDataRow]),
    /// Flat-flat joints in a vacuum (h against pressure).
    FlatFlat(&'a [ConformingDataRow]),
}
