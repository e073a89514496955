//! Microcontact laws: how the local mean-plane separation `Y` sets the equivalent
//! pressure on the elastic half-space.
//!
//! * [`plastic`]: Cooper, Mikic and Yovanovich (1969), the paper's law (Eqs. 2, 9-11, 15).
//!
//! A law maps the local separation `Y` (m) to the equivalent pressure `P` (Pa) and its
//! derivative; the full numerical model ([`crate::solver`]) is written against the
//! [`MicrocontactLaw`] trait, so the laws are interchangeable.

pub mod elastic;
pub mod plastic;

use serde::Serialize;

use crate::{Metre, Pascal};

/// The microcontacts of a surface element at one local separation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MicrocontactState {
    /// Real over apparent area `A_r / A_a`.
    pub real_area_ratio: f64,
    /// Number of microcontacts per unit apparent area, 1/m^2.
    pub density: f64,
    /// Mean microcontact radius `a_s`, m.
    pub mean_radius: Metre,
    /// Microhardness at this separation, Pa (plastic laws only).
    pub microhardness: Option<Pascal>,
}

/// A microcontact law: equivalent pressure as a function of the local separation.
pub trait MicrocontactLaw: Sync + Send {
    /// Equivalent pressure `P(Y)` (Pa) and `dP/dY` (Pa/m) at separation `Y` (m).
    fn pressure(&self, separation: Metre) -> (Pascal, f64);

    /// Smallest separation at which the law is used, m. Below it `dP/dY` would change
    /// sign (a law with a pressure maximum); `-INFINITY` when the law is monotone.
    fn min_separation(&self) -> Metre {
        f64::NEG_INFINITY
    }

    /// Microcontact statistics at separation `Y` (m).
    fn microcontacts(&self, separation: Metre) -> MicrocontactState;

    /// A pressure the law cannot exceed or that marks its upper range, Pa (used for the
    /// initial domain estimate); `INFINITY` when unbounded.
    fn pressure_ceiling(&self) -> Pascal;
}
