//! The approximate model and finite bodies (paper, Eqs. 17-32).

use crate::Metre;

/// Radius of curvature from the maximum out-of-flatness, Eq. (31) (Clausing and Chao 1965):
/// `rho = b_L^2 / (2 delta)`, m, for a body of radius `b_L` (m) and out-of-flatness
/// `delta` (m).
pub fn radius_from_flatness(body_radius: Metre, out_of_flatness: Metre) -> Metre {
    body_radius * body_radius / (2.0 * out_of_flatness)
}
