//! # roughcontact-core
//!
//! The bottom layer of [roughcontact](https://example.invalid/roughcontact): what every
//! other layer names and reports with, and nothing that computes a contact.
//!
//! * [`units`]: SI values from text with units (`"25mm"`, `"112.1GPa"`);
//! * [`params`]: the parameter table (every key a user can give: its name, kind, range,
//!   default, group, help) and [`choices`], the enums of its choice keys (`model`, `gas`,
//!   ...) made with `choice!`;
//! * [`message`], [`error`], [`diagnostics`]: messages that name parameters, spelled by
//!   each front end; the typed errors; the notes and warnings;
//! * [`check`], [`limits`], [`budget`], [`resume`]: the shared rules of values, the
//!   resource limits, the work budget and cancellation of a computation, and the rules of
//!   resuming an interrupted output.
//!
//! The layers above it (`roughcontact-model`: the physics and numerics;
//! `roughcontact`: case resolution and the reports) depend on it and never the other way:
//! the compiler holds the layering (docs/architecture.md).

pub mod budget;
pub mod check;
pub mod choice;
pub mod choices;
pub mod diagnostics;
pub mod error;
pub mod limits;
pub mod message;
pub mod params;
pub mod resume;
pub mod units;

/// The version of the JSON outputs' schema, defined once for every layer: each JSON
/// document and JSON Lines row the tool writes carries it as `"schema_version"`, its first
/// key (`roughcontact::schema`). Raised when a field is removed or renamed or changes its
/// unit or meaning; never for an added field (CHANGELOG.md).
pub const SCHEMA_VERSION: u32 = 3;

/// The key [`SCHEMA_VERSION`] is written under (the field of `roughcontact::schema::Versioned`,
/// whose test holds the two together).
pub const SCHEMA_VERSION_KEY: &str = "schema_version";

/// Length in metres.
pub type Metre = f64;
/// Force in newtons.
pub type Newton = f64;
/// Pressure or modulus in pascals.
pub type Pascal = f64;
/// Thermal conductivity in W/(m K).
pub type Conductivity = f64;

pub use error::{ParamError, SolveError};
pub use params::{FrontEnd, Key, Param};
