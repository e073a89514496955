//! Elastic-plastic microcontacts: Jackson and Green's (2005) single summit on
//! Greenwood-Williamson statistics, from Hertz's summits to hardness-limited ones in one
//! law.
//!
//! **The summit** ([`JacksonGreen`]; Jackson and Green 2005, J. Tribology 127, 343-354, a
//! fit to finite elements for an elastic-perfectly plastic hemisphere on a rigid flat):
//! with `C = 1.295 exp(0.736 nu)`, the critical interference
//! `omega_c = (pi C S_y / (2 E'))^2 beta`, the critical load
//! `P_c = (4/3) (beta/E')^2 (C pi S_y / 2)^3` (Hertz's load at `omega_c`) and
//! `w = omega / omega_c`:
//!
//! * `w <= 1.9`: Hertz, `P = (4/3) E' beta^(1/2) omega^(3/2)`, `A = pi beta omega`;
//! * `w > 1.9`: `P / P_c = exp(-w^(5/12) / 4) w^(3/2)
//!   + (4 H_G / (C S_y)) (1 - exp(-w^(5/9) / 25)) w`,
//!   `A = pi beta omega (w / 1.9)^B`, `B = 0.14 exp(23 S_y / E')`,
//!   `H_G / S_y = 2.84 (1 - exp(-0.82 (a / beta)^(-0.7)))`, `a = sqrt(A / pi)`.
//!
//! The published fit is not continuous at `w = 1.9`: the load jumps up by a few tenths of
//! a per cent (0.46 % at `S_y/E' = 0.01`, `nu = 0.3`; [`JacksonGreen::jump`], tested), the
//! area is continuous. **Decision**: the source's form as it is. On the surface the jump
//! is harmless: the surface's pressure is an integral over the summit heights, which is
//! smooth in the separation, and its derivative is computed as the integral of the load
//! against the derivative of the height density, so the jump is in it exactly (it is not
//! differentiated).
//!
//! **The surface** (as the elastic law, [`super::elastic`]): summits of one radius `beta`
//! and areal density `eta`, Gaussian heights with standard deviation `sigma` (Greenwood
//! and Tripp's `sigma_s = sigma`) about the plane the separation `Y` is measured from, so
//! that with `S_y -> infinity` this law is the elastic law exactly. With `h = Y/sigma`,
//! `u` the interference in units of `sigma`, `k = omega_c / sigma` and `phi` the standard
//! normal density:
//!
//! * `P(Y) = eta P_c G_P(h)`, `G_P(h) = int_0^inf f(u/k) phi(u + h) du`, `f = P_1/P_c`;
//! * `dP/dY = -eta P_c G_D(h) / sigma`, `G_D(h) = int_0^inf f(u/k) (u + h) phi(u + h) du`;
//! * `A_r/A_a = eta pi beta omega_c G_A(h)`, `G_A(h) = int_0^inf a(u/k) phi(u + h) du`,
//!   `a = A_1 / (pi beta omega_c)`;
//! * `n = eta Q(h)` (`Q` the normal tail), the mean contact radius
//!   `sqrt((A_r/A_a) / (pi n))`.
//!
//! The three integrals are tabulated once per law (per `(k, q, B, C)`, cached for the
//! process: the solver's continuation and repeated solves reuse them) as Chebyshev
//! expansions of `ln G` on unit intervals of `[-10, 12]`; each node by composite
//! Gauss-Legendre quadrature in `u` with the summit law evaluated once on the
//! quadrature's nodes (a panel boundary at the elastic limit `u = 1.9 k`, where the load
//! jumps, and `u = t^2` on the first panel, where `u^(3/2)` is not smooth). Relative error
//! against adaptive double-exponential quadrature under 1e-9 (tests). Beyond `h = 12` the
//! pressure, the area and the count are zero (below 1e-31 of their value at `h = 0`);
//! below `h = -10` (interferences of more than ten roughnesses) the sums are evaluated
//! directly.
//!
//! **Regimes** for reporting ([`ElastoplasticLaw::regimes`](crate::mechanics::micro::MicrocontactLaw::regimes)): elastic `w <= 1.9` (the
//! law's own boundary), fully plastic `w > 110` (Kogut and Etsion's onset of fully
//! plastic contact; Jackson and Green's fit is continuous there, the boundary only sorts
//! the spots), elastic-plastic between.

mod law;
mod summit;
mod table;

pub use law::ElastoplasticLaw;
pub use summit::{
    softer_body_poisson, yield_from_hardness, Fit, JacksonGreen, Summit, DEFAULT_POISSON,
    ELASTIC_LIMIT, FULLY_PLASTIC, HARDNESS_OVER_YIELD,
};

#[cfg(test)]
mod tests;
