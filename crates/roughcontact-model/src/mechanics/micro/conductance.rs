//! The local conductance of plastic microcontacts, W/(m^2 K): the laws a user chooses
//! (`conductance_law`, [`ConductanceLaw`]), used by the full model's thermal resistance
//! (`thermal`) and the conforming joint (`conforming`).

use std::f64::consts::PI;

use crate::mechanics::micro::plastic::real_area_ratio;
use roughcontact_core::choices::ConductanceLaw;
use roughcontact_core::{Conductivity, Metre, Pascal};

/// The local microcontact conductance of each [`ConductanceLaw`] (a trait, since the law
/// itself is a choice of the vocabulary, `roughcontact_core::choices`).
pub trait Conductance {
    /// Local conductance, W/(m^2 K), for pressure `P`, microhardness `H`, and
    /// dimensionless separation `lambda = Y / (sqrt(2) sigma)`.
    fn conductance(
        self,
        k_s: Conductivity,
        roughness: Metre,
        slope: f64,
        pressure: Pascal,
        hardness: Pascal,
        lambda: f64,
    ) -> f64;
}

impl Conductance for ConductanceLaw {
    fn conductance(
        self,
        k_s: Conductivity,
        roughness: Metre,
        slope: f64,
        pressure: Pascal,
        hardness: Pascal,
        lambda: f64,
    ) -> f64 {
        match self {
            Self::Correlation => {
                1.25 * k_s * (slope / roughness) * (pressure / hardness).max(0.0).powf(0.95)
            }
            Self::Exact => {
                // exp(-l^2) / (1 - sqrt(A_r/A_a))^1.5 in logarithms: with
                // eps = 1 - A_r/A_a = erfc(-l)/2 and 1 - sqrt(1 - eps) = eps / (1 +
                // sqrt(1 - eps)), both factors stay representable as A_r/A_a -> 1 (l -> -inf),
                // where the conductance grows without bound (full contact, no constriction).
                if lambda.is_nan() {
                    return f64::NAN;
                }
                let scale = k_s * slope / (2.0 * (2.0 * PI).sqrt() * roughness);
                if lambda >= 0.0 {
                    let ratio = real_area_ratio(lambda);
                    return scale * (-lambda * lambda).exp() / (1.0 - ratio.sqrt()).powf(1.5);
                }
                let eps_scaled = 0.5 * crate::mechanics::micro::plastic::erfcx(-lambda); // eps e^(l^2)
                let eps = eps_scaled * (-lambda * lambda).exp();
                let ln_gap = eps_scaled.ln() - lambda * lambda - (1.0 + (1.0 - eps).sqrt()).ln();
                scale * (-lambda * lambda - 1.5 * ln_gap).exp()
            }
        }
    }
}

pub use roughcontact_core::choices::MicroResistance;
