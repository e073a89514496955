//! # roughcontact-model
//!
//! The physics and numerics of [roughcontact](https://example.invalid/roughcontact): the
//! equivalent contact and its surfaces, Hertz, the microhardness, the microcontact laws,
//! the full model's solver, the correlations, conforming joints, the thermal networks,
//! gases and gaps, measured traces and height maps, the boundary-element check, sampling
//! and statistics. It sits on `roughcontact-core` (its names, units and errors, re-exported
//! here at the same paths) and knows nothing of case files or front ends: case
//! resolution and the reports are the `roughcontact` crate's.

pub use roughcontact_core::{
    budget, check, choices, diagnostics, error, limits, message, params, resume, units,
};
pub use roughcontact_core::{
    Conductivity, FrontEnd, Key, Metre, Newton, Param, ParamError, Pascal, SolveError,
};

pub mod bem;
pub mod calibrate;
pub mod conforming;
pub mod correlations;
pub mod datafile;
pub mod discrepancy;
pub mod fit;
pub mod gap;
pub mod gas;
pub mod halfspace;
pub mod hardness;
pub mod heightmap;
pub mod hertz;
pub mod materials;
pub mod micro;
pub mod nondim;
pub mod reference;
pub mod roots;
pub mod solver;
pub mod surface;
pub mod sweep;
pub mod thermal;
pub mod trace;
pub mod uncertainty;

pub use hardness::{Microhardness, VickersCorrelation};
pub use hertz::HertzContact;
pub use solver::{Problem, Solution, Solver, SolverConfig};
pub use surface::{Body, EquivalentContact};
