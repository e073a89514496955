//! # roughcontact
//!
//! Contact mechanics of rough sphere-flat (non-conforming) contacts, after Bahrami,
//! Culham, Yovanovich and Schneider, *Thermal Contact Resistance of Non-Conforming Rough
//! Surfaces, Part 1: Contact Mechanics Model*, J. Thermophysics and Heat Transfer 18(2),
//! 2004 ("the paper"; equation numbers below refer to it).
//!
//! ## Conventions
//!
//! * SI units everywhere, `f64`: metres, newtons, pascals. The type aliases [`Metre`],
//!   [`Newton`], [`Pascal`] document intent. Unit strings are parsed at the edges only
//!   ([`units`]).
//! * The two bodies are replaced by the equivalent contact of the paper (Figs. 1, 2): a
//!   rigid smooth sphere of radius `rho` on an elastic rough flat with modulus `E'`,
//!   roughness `sigma`, slope `m` ([`surface::EquivalentContact`]).
//! * Separations and displacements are positive when the surfaces move apart /
//!   into the half-space (paper, Fig. 3): `Y(r) = w_b(r) - u0 + r^2 / (2 rho)` (Eq. 8).
//! * Every constructor validates its inputs and returns [`error::ParamError`] naming the
//!   parameter and the rule it broke; solvers return [`error::SolveError`] when they do
//!   not converge.

pub mod bem;
pub mod budget;
pub mod case;
pub mod check;
pub mod conforming;
pub mod correlations;
pub mod diagnostics;
pub mod error;
pub mod fit;
#[doc(hidden)]
pub mod fuzz_checks;
pub mod gap;
pub mod gas;
pub mod halfspace;
pub mod hardness;
pub mod heightmap;
pub mod hertz;
pub mod limits;
pub mod materials;
pub mod message;
pub mod micro;
pub mod nondim;
pub mod params;
pub mod report;
pub mod resume;
pub mod solver;
pub mod surface;
pub mod sweep;
pub mod thermal;
pub mod trace;
pub mod uncertainty;
pub mod units;
pub mod validation;

/// Length in metres.
pub type Metre = f64;
/// Force in newtons.
pub type Newton = f64;
/// Pressure or modulus in pascals.
pub type Pascal = f64;

pub use case::CaseSpec;
pub use error::{ParamError, SolveError};
pub use hardness::{Microhardness, VickersCorrelation};
pub use hertz::HertzContact;
pub use params::{FrontEnd, Key, Param};
pub use solver::{Problem, Solution, Solver, SolverConfig};
pub use surface::{Body, EquivalentContact};
