//! Smooth sphere-flat contact: Hertz theory (paper, Eq. 16), the reference solution of
//! every rough model in the limit sigma -> 0.
//!
//! `a_Hz = (3 F rho / 4 E')^(1/3)`, `P0_Hz = 3 F / (2 pi a_Hz^2)`, approach (maximum
//! bulk deformation) `omega_0 = a_Hz^2 / rho`, pressure `P0_Hz sqrt(1 - (r/a_Hz)^2)`.
//! Displacements from Johnson (1985), *Contact Mechanics*, Eqs. (3.41a,b).

use std::f64::consts::PI;

use schemars::JsonSchema;
use serde::Serialize;

use roughcontact_core::check;
use roughcontact_core::error::ParamError;
use roughcontact_core::params::Param;
use roughcontact_core::{Metre, Newton, Pascal};

/// The Hertzian contact of a smooth rigid sphere on an elastic flat.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, JsonSchema)]
pub struct HertzContact {
    /// Contact radius `a_Hz`, m.
    #[schemars(extend("x-unit" = "m"))]
    pub contact_radius: Metre,
    /// Maximum (central) pressure `P0_Hz`, Pa.
    #[schemars(extend("x-unit" = "Pa"))]
    pub max_pressure: Pascal,
    /// Approach of distant points (= maximum bulk deformation) `a_Hz^2 / rho`, m.
    #[schemars(extend("x-unit" = "m"))]
    pub approach: Metre,
    #[serde(skip)]
    #[schemars(skip)]
    modulus: Pascal,
}

impl HertzContact {
    /// Hertz contact for effective modulus `E'` (Pa), equivalent radius `rho` (m) and load
    /// `F` (N), all finite and > 0.
    ///
    /// ```
    /// // Table 1 of Bahrami et al. (2004): a_Hz = 0.2030 mm, P0_Hz = 579.4 MPa
    /// let h = roughcontact_model::mechanics::hertz::HertzContact::new(112.1e9, 0.025, 50.0).unwrap();
    /// assert!((h.contact_radius / 0.20298e-3 - 1.0).abs() < 1e-4);
    /// assert!((h.max_pressure / 579.43e6 - 1.0).abs() < 1e-4);
    /// ```
    pub fn new(modulus: Pascal, radius: Metre, load: Newton) -> Result<Self, ParamError> {
        let modulus = check::positive(Param::Modulus, modulus)?;
        let radius = check::positive(Param::Radius, radius)?;
        let load = check::positive(Param::Load, load)?;
        let a = contact_radius(modulus, radius, load);
        let max_pressure = 3.0 * load / (2.0 * PI * a * a);
        let approach = a * a / radius;
        // The derived quantities under- or overflow for extreme (but finite) inputs: the
        // load is named, since it is what a user scales.
        for (what, v) in [
            ("the Hertz radius a_Hz", a),
            ("the Hertz pressure P0_Hz", max_pressure),
            ("the Hertz approach a_Hz^2/rho", approach),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(ParamError::invalid(
                    Param::Load,
                    load,
                    format!(
                        "gives {what} = {v} with this modulus and radius: too extreme to compute"
                    ),
                ));
            }
        }
        Ok(Self {
            contact_radius: a,
            max_pressure,
            approach,
            modulus,
        })
    }

    /// Hertz pressure at radius `r` (m), Eq. (16), Pa; zero outside the contact.
    pub fn pressure(&self, r: Metre) -> Pascal {
        let x = r / self.contact_radius;
        if x.abs() < 1.0 {
            self.max_pressure * (1.0 - x * x).sqrt()
        } else {
            0.0
        }
    }

    /// Normal surface displacement of the elastic half-space at radius `r` (m) under the
    /// Hertz pressure, m (Johnson 1985, Eq. 3.41). Equals the approach at `r = 0`.
    pub fn displacement(&self, r: Metre) -> Metre {
        hertz_displacement(self.max_pressure, self.contact_radius, self.modulus, r)
    }
}

/// Hertz contact radius `a_Hz = (3 F rho / 4 E')^(1/3)`, m (paper, after Eq. 16).
pub fn contact_radius(modulus: Pascal, radius: Metre, load: Newton) -> Metre {
    (3.0 * load * radius / (4.0 * modulus)).cbrt()
}

/// Displacement of a half-space with effective modulus `E'` under the pressure
/// `p0 sqrt(1 - r^2/a^2)` at radius `r`, m (Johnson 1985, Eqs. 3.41a,b):
/// inside, `pi p0 (2a^2 - r^2) / (4 a E')`; outside,
/// `p0 [(2a^2 - r^2) asin(a/r) + a sqrt(r^2 - a^2)] / (2 a E')`.
pub fn hertz_displacement(p0: Pascal, a: Metre, modulus: Pascal, r: Metre) -> Metre {
    let r = r.abs();
    if r <= a {
        PI * p0 * (2.0 * a * a - r * r) / (4.0 * a * modulus)
    } else {
        p0 * ((2.0 * a * a - r * r) * (a / r).asin() + a * (r * r - a * a).sqrt())
            / (2.0 * a * modulus)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn table1_by_hand() {
        // a = (3*50*0.025/(4*112.1e9))^(1/3) = 0.2029809 mm; P0 = 579.430 MPa
        let h = HertzContact::new(112.1e9, 0.025, 50.0).unwrap();
        assert_relative_eq!(h.contact_radius, 0.202_980_9e-3, max_relative = 1e-6);
        assert_relative_eq!(h.max_pressure, 579.430e6, max_relative = 1e-6);
        assert_relative_eq!(h.approach, 1.648_050e-6, max_relative = 1e-6);
        // The Hertz pressure integrates to F: P0 * 2 pi a^2 / 3.
        let f = h.max_pressure * 2.0 * PI * h.contact_radius.powi(2) / 3.0;
        assert_relative_eq!(f, 50.0, max_relative = 1e-14);
        // Central displacement equals the approach; continuous at the edge.
        assert_relative_eq!(h.displacement(0.0), h.approach, max_relative = 1e-14);
        let a = h.contact_radius;
        assert_relative_eq!(
            h.displacement(a * (1.0 - 1e-12)),
            h.displacement(a * (1.0 + 1e-12)),
            max_relative = 1e-9
        );
        // Far field: point load F (1/(pi E' r))
        let r = 1e3 * a;
        assert_relative_eq!(
            h.displacement(r),
            50.0 / (PI * 112.1e9 * r),
            max_relative = 1e-6
        );
    }

    #[test]
    fn refusals() {
        assert!(HertzContact::new(112.1e9, 0.025, 0.0).is_err());
        assert!(HertzContact::new(112.1e9, -0.025, 50.0).is_err());
        assert!(HertzContact::new(f64::NAN, 0.025, 50.0).is_err());
    }
}
