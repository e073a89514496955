//! Microhardness of the softer body: constant, or Vickers correlation (Eqs. 3, 10).
//!
//! Hegazy's correlation, Eq. (3): `H_v = c1 (d_v / d0)^c2` with `d_v` the Vickers
//! diagonal and `d0 = 1 um`. With `d_v = sqrt(2 pi) a_s` (equal areas, paper after
//! Eq. 9) the local microhardness of a microcontact of radius `a_s` is Eq. (10):
//! `H_mic = c1 (sqrt(2 pi) a_s / d0)^c2`.

use schemars::JsonSchema;
use serde::Serialize;

use roughcontact_core::check;
use roughcontact_core::error::ParamError;
use roughcontact_core::params::Param;
use roughcontact_core::{Metre, Pascal};

/// Reference length of the Vickers correlation, `d0 = 1 um` (paper, after Eq. 3).
pub const VICKERS_REFERENCE_DIAGONAL: Metre = 1e-6;

/// Vickers microhardness correlation coefficients of the softer body (Eq. 3).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, JsonSchema)]
pub struct VickersCorrelation {
    /// Coefficient c1, Pa.
    #[schemars(extend("x-unit" = "Pa"))]
    c1: Pascal,
    /// Exponent c2.
    c2: f64,
}

impl VickersCorrelation {
    /// `c1` in Pa (> 0); `c2` dimensionless, in (-1, 0].
    ///
    /// The rule on `c2`: microhardness falls with indentation size (Hegazy's measured
    /// coefficients lie between about -0.35 and 0); `c2 <= -1` would make a larger
    /// microcontact carry a smaller force, and `c2 > 0` is outside the correlation's basis.
    pub fn new(c1: Pascal, c2: f64) -> Result<Self, ParamError> {
        let c1 = check::positive(Param::VickersC1, c1)?;
        let c2 = check::finite(Param::VickersC2, c2)?;
        if !(c2 > -1.0 && c2 <= 0.0) {
            return Err(ParamError::invalid(
                Param::VickersC2,
                c2,
                "must be in (-1, 0] (microhardness falls with indentation size)",
            ));
        }
        Ok(Self { c1, c2 })
    }

    /// Coefficient `c1`, Pa.
    pub fn c1(&self) -> Pascal {
        self.c1
    }
    /// Exponent `c2`.
    pub fn c2(&self) -> f64 {
        self.c2
    }

    /// Vickers microhardness for an indentation diagonal `d_v` (m), Eq. (3), Pa.
    pub fn vickers_hardness(&self, diagonal: Metre) -> Pascal {
        self.c1 * (diagonal / VICKERS_REFERENCE_DIAGONAL).powf(self.c2)
    }

    /// Local microhardness for a mean microcontact radius `a_s` (m), Eq. (10), Pa.
    ///
    /// ```
    /// use roughcontact_model::mechanics::hardness::VickersCorrelation;
    /// let v = VickersCorrelation::new(6.27e9, -0.15).unwrap();
    /// // a_s = 1 um -> d_v = sqrt(2 pi) um = 2.5066 um -> H = 6.27 GPa * 2.5066^-0.15 = 5.4627 GPa
    /// assert!((v.local_microhardness(1e-6) / 5.462_66e9 - 1.0).abs() < 1e-5);
    /// ```
    pub fn local_microhardness(&self, microcontact_radius: Metre) -> Pascal {
        self.vickers_hardness((2.0 * std::f64::consts::PI).sqrt() * microcontact_radius)
    }
}

/// Microhardness of the softer body in contact.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Microhardness {
    /// A constant effective microhardness `H_mic`, Pa (the approximate model's assumption).
    Constant(Pascal),
    /// Local microhardness from the Vickers correlation (Eqs. 3, 10, 11).
    Vickers(VickersCorrelation),
}

impl Microhardness {
    /// A constant microhardness, Pa (> 0).
    pub fn constant(hardness: Pascal) -> Result<Self, ParamError> {
        Ok(Self::Constant(check::positive(Param::Hardness, hardness)?))
    }

    /// Vickers coefficients `c1` (Pa) and `c2`.
    pub fn vickers(c1: Pascal, c2: f64) -> Result<Self, ParamError> {
        Ok(Self::Vickers(VickersCorrelation::new(c1, c2)?))
    }

    /// A representative constant value, Pa: the constant itself, or for the Vickers law
    /// the microhardness at `lambda = 0` (mean plane at the surface, `A_r/A_a = 1/2`):
    /// `c1 (4 sigma / (m d0))^c2`, since `a_s(0) = sqrt(8/pi) sigma/m` (Eqs. 10, 11).
    pub fn representative(&self, roughness: Metre, slope: f64) -> Pascal {
        match self {
            Self::Constant(h) => *h,
            Self::Vickers(v) => {
                v.local_microhardness((8.0 / std::f64::consts::PI).sqrt() * roughness / slope)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn eq3_and_eq10_by_hand() {
        let v = VickersCorrelation::new(6.27e9, -0.15).unwrap();
        // Eq. 3 at d_v = 10 um: 6.27 * 10^-0.15 = 6.27 * 0.707946 = 4.43882 GPa
        assert_relative_eq!(v.vickers_hardness(10e-6), 4.438_82e9, max_relative = 1e-5);
        // Eq. 10 at a_s = 4 um: d_v = 10.0265 um; 6.27 * 10.0265^-0.15 = 4.43706 GPa
        let d = (2.0 * std::f64::consts::PI).sqrt() * 4e-6;
        assert_relative_eq!(d, 10.026_513e-6, max_relative = 1e-7);
        assert_relative_eq!(v.local_microhardness(4e-6), 4.437_06e9, max_relative = 1e-5);
        // c2 = 0: constant
        let c = VickersCorrelation::new(3e9, 0.0).unwrap();
        assert_relative_eq!(c.local_microhardness(123e-6), 3e9, max_relative = 1e-15);
    }

    #[test]
    fn refusals() {
        assert!(VickersCorrelation::new(0.0, -0.1).is_err());
        assert!(VickersCorrelation::new(6e9, -1.0).is_err());
        assert!(VickersCorrelation::new(6e9, 0.1).is_err());
        assert!(VickersCorrelation::new(6e9, f64::NAN).is_err());
        assert!(Microhardness::constant(-1.0).is_err());
        let e = Microhardness::constant(f64::NAN).unwrap_err().to_string();
        assert!(e.starts_with("hardness = NaN"), "{e}");
    }
}
