//! The approximate model: general pressure profile, correlations and finite bodies
//! (paper, Eqs. 17-32).

use crate::Metre;

/// Dimensionless maximum pressure, Eq. (24): `P0' = P0 / P0_Hz = 1 / (1 + 1.37 alpha tau^-0.075)`.
///
/// Fitted by the paper to its full model for `0 <= alpha <= 100`, `50 <= tau <= 80000`
/// (stated RMS difference under 8 %).
pub fn max_pressure_ratio(alpha: f64, tau: f64) -> f64 {
    1.0 / (1.0 + 1.37 * alpha * tau.powf(-0.075))
}

/// Dimensionless macrocontact radius from the maximum pressure, Eq. (25):
/// `a_L' = 1 - 1.50 ln P0' - 0.14 ln^2 P0' - 0.11 ln^3 P0'`.
pub fn macrocontact_radius_ratio_from_pressure(max_pressure_ratio: f64) -> f64 {
    let l = max_pressure_ratio.ln();
    1.0 - 1.50 * l - 0.14 * l * l - 0.11 * l * l * l
}

/// Dimensionless macrocontact radius, Eq. (26):
/// `a_L' = a_L / a_Hz = 1.80 sqrt(alpha + 0.31 tau^0.056) / tau^0.028`.
pub fn macrocontact_radius_ratio(alpha: f64, tau: f64) -> f64 {
    1.80 * (alpha + 0.31 * tau.powf(0.056)).sqrt() / tau.powf(0.028)
}

/// Exponent of the general pressure profile from the force balance, Eq. (19):
/// `gamma = 1.5 P0' a_L'^2 - 1`.
pub fn profile_exponent(max_pressure_ratio: f64, macrocontact_radius_ratio: f64) -> f64 {
    1.5 * max_pressure_ratio * macrocontact_radius_ratio.powi(2) - 1.0
}

/// Radius of curvature from the maximum out-of-flatness, Eq. (31) (Clausing and Chao 1965):
/// `rho = b_L^2 / (2 delta)`, m, for a body of radius `b_L` (m) and out-of-flatness
/// `delta` (m).
pub fn radius_from_flatness(body_radius: Metre, out_of_flatness: Metre) -> Metre {
    body_radius * body_radius / (2.0 * out_of_flatness)
}
