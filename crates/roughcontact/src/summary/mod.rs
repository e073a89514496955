//! A command's summary as data: sections of rows, values with their units, notes. The
//! library builds it from a result ([`Summarise`], one impl per result type in the file of its command:
//! `solve.rs`, `thermal.rs`, `validation.rs`, ...; the data types in `sheet.rs`); the
//! front ends render it: the CLI's text ([`Summary::render`]), the web page's sections
//! ([`Summary::tables`]) and Python's `summary()`. Nothing reads rendered text back.
//!
//! Numbers are shown with units chosen for a person ([`length`], [`pressure`], [`force`],
//! [`area`]: `202.98 um`, `579.43 MPa`), five significant digits unless a row says
//! otherwise.

mod calibration;
mod deterministic;
mod export;
mod fit;
mod gas;
mod persson;
mod rows;
mod sheet;
mod solve;
mod surface;
mod thermal;
mod uncertainty;
mod validation;

pub use fit::fit;
pub use uncertainty::uncertainty;

pub use sheet::{
    area, force, length, pressure, significant, with_unit, Columns, Section, Summarise, Summary,
    Table,
};
