//! A contact case as users describe it: values for keys of the parameter table.
//!
//! [`CaseSpec`] holds the values a user gave, keyed by [`Key`](roughcontact_core::params::Key) (see [`roughcontact_core::params`]),
//! each with where it came from ([`Origin`]). Every front end fills it the same way:
//! [`CaseSpec::set_input`] reads a front end's native value ([`Input`]: a text with a
//! unit, a number, an integer) for a key, checking it against the key's kind; the TOML
//! reader ([`CaseSpec::from_toml`]) and the Python keywords both go through it. The
//! resolution into library types (the equivalent contact, the microhardness, the full
//! model's problem) is in [`resolve`](self#resolution); the rules are:
//!
//! * modulus: `modulus` (E'), or `body1.modulus`, `body1.poisson`, `body2.modulus`,
//!   `body2.poisson` (Eq. 4); not both.
//! * radius: `radius` (rho), or `body1.radius`, `body2.radius` (Eq. 5; a body without a
//!   radius is flat), or `out_of_flatness` with `body_radius` (Eq. 31); one of them.
//! * roughness: `roughness` (sigma), or `body1.roughness`, `body2.roughness` (Eq. 1; a
//!   body without roughness is smooth); not both.
//! * slope: `slope` (m), or `body1.slope`, `body2.slope` (Eq. 1), or none of them:
//!   Lambert's correlation (Eq. 20) on the equivalent roughness.
//! * hardness: `hardness` (constant H_mic) or `vickers_c1` with `vickers_c2` (Eqs. 3, 10);
//!   not both.
//! * `load` (F), `body_radius` (b_L), `conductivity` (k_s) or `body1.conductivity` and
//!   `body2.conductivity` (harmonic mean).
//!
//! # Resolution
//!
//! See the methods of [`CaseSpec`] in `resolve.rs`: [`CaseSpec::contact`],
//! [`CaseSpec::microhardness`], [`CaseSpec::problem`], [`CaseSpec::approx_options`],
//! [`CaseSpec::solver_config`].

pub mod data;
pub mod deterministic;
mod gas;
pub mod laws;
mod library;
mod measured;
mod origins;
pub mod persson;
mod resolve;
mod spec;
pub mod thermal;
pub mod uncertainty;

pub use measured::{
    surface, surface_map, surface_map_report, surface_of, surface_trace_report,
    surface_trace_report_of, SurfaceMapReport, SurfaceTraceReport,
};
pub use origins::{LibraryValue, LibraryValues, MeasuredSurface, ReadResult};

pub use gas::GasInputs;
pub use resolve::{FlatSurface, Geometry, NominalPressure};
pub use spec::{
    count_rule, expected, read_value, unknown, CaseSpec, Entry, Input, Origin, Value, BODY,
    DESCRIPTIVE_KEYS, INPUT_CORRELATION, STUDY_TABLES, VARY,
};
