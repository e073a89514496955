//! The two bodies and the equivalent sphere-flat contact (Bahrami et al. 2004, Eqs. 1, 4, 5, 20).
//!
//! The contact of two curved rough bodies is replaced by a rigid, smooth sphere of
//! radius `rho` pressed on an elastic, rough flat with effective modulus `E'`, RMS
//! roughness `sigma` and mean absolute slope `m` (paper, Figs. 1 and 2).

use schemars::JsonSchema;
use serde::Serialize;

use roughcontact_core::check;
use roughcontact_core::error::ParamError;
use roughcontact_core::message::Message;
use roughcontact_core::params::{Body as Which, Key, Param};
use roughcontact_core::{Metre, Pascal};

/// One of the two contacting bodies, as measured.
#[derive(Debug, Clone, PartialEq)]
pub struct Body {
    youngs_modulus: Pascal,
    poisson_ratio: f64,
    radius_of_curvature: Metre,
    rms_roughness: Metre,
    mean_slope: Option<f64>,
}

impl Body {
    /// A smooth, flat body with Young's modulus `E` (Pa, > 0) and Poisson's ratio `nu`
    /// in (-1, 0.5]. Add curvature, roughness and slope with the `with_` methods.
    pub fn new(youngs_modulus: Pascal, poisson_ratio: f64) -> Result<Self, ParamError> {
        Ok(Self {
            youngs_modulus: check::positive(Param::Modulus, youngs_modulus)?,
            poisson_ratio: check::in_open_closed(Param::Poisson, poisson_ratio, -1.0, 0.5)?,
            radius_of_curvature: f64::INFINITY,
            rms_roughness: 0.0,
            mean_slope: None,
        })
    }

    /// Radius of curvature of the body's surface, m (> 0; `f64::INFINITY` is flat).
    pub fn with_radius(mut self, radius: Metre) -> Result<Self, ParamError> {
        self.radius_of_curvature = check::positive_or_infinite(Param::Radius, radius)?;
        Ok(self)
    }

    /// RMS roughness of the surface, m (>= 0).
    pub fn with_roughness(mut self, rms_roughness: Metre) -> Result<Self, ParamError> {
        self.rms_roughness = check::non_negative(Param::Roughness, rms_roughness)?;
        Ok(self)
    }

    /// Mean absolute asperity slope (>= 0, dimensionless).
    pub fn with_slope(mut self, mean_slope: f64) -> Result<Self, ParamError> {
        self.mean_slope = Some(check::non_negative(Param::Slope, mean_slope)?);
        Ok(self)
    }

    /// Young's modulus, Pa.
    pub fn youngs_modulus(&self) -> Pascal {
        self.youngs_modulus
    }
    /// Poisson's ratio.
    pub fn poisson_ratio(&self) -> f64 {
        self.poisson_ratio
    }
    /// Radius of curvature, m (`INFINITY` when flat).
    pub fn radius_of_curvature(&self) -> Metre {
        self.radius_of_curvature
    }
    /// RMS roughness, m.
    pub fn rms_roughness(&self) -> Metre {
        self.rms_roughness
    }
    /// Mean absolute slope, if given.
    pub fn mean_slope(&self) -> Option<f64> {
        self.mean_slope
    }
}

/// Effective elastic modulus, Eq. (4): `1/E' = (1 - nu1^2)/E1 + (1 - nu2^2)/E2`, Pa.
pub fn effective_modulus(body1: &Body, body2: &Body) -> Pascal {
    1.0 / (compliance(body1) + compliance(body2))
}

/// `(1 - nu^2) / E`, 1/Pa.
fn compliance(body: &Body) -> f64 {
    (1.0 - body.poisson_ratio.powi(2)) / body.youngs_modulus
}

/// [`effective_modulus`], refusing bodies whose compliance or whose effective modulus is
/// not a finite positive number (a modulus so small that `1/E` overflows, say), naming
/// the body's key.
pub fn effective_modulus_checked(body1: &Body, body2: &Body) -> Result<Pascal, ParamError> {
    let bodies = [(body1, Which::One), (body2, Which::Two)];
    for (b, which) in bodies {
        if !compliance(b).is_finite() {
            return Err(ParamError::invalid(
                Key::body(Param::Modulus, which),
                b.youngs_modulus,
                "is too small: 1/E overflows",
            ));
        }
    }
    let e = effective_modulus(body1, body2);
    if !(e.is_finite() && e > 0.0) {
        let (b, which) = if compliance(body1) >= compliance(body2) {
            bodies[0]
        } else {
            bodies[1]
        };
        return Err(ParamError::invalid(
            Key::body(Param::Modulus, which),
            b.youngs_modulus,
            "gives an effective modulus (Eq. 4) that is not a finite positive number",
        ));
    }
    Ok(e)
}

/// Equivalent radius of curvature, Eq. (5): `1/rho = 1/rho1 + 1/rho2`, m. A flat body
/// (infinite radius) contributes nothing; two flat bodies give `INFINITY`.
pub fn effective_radius(radius1: Metre, radius2: Metre) -> Metre {
    1.0 / (1.0 / radius1 + 1.0 / radius2)
}

/// Equivalent RMS roughness, Eq. (1): `sigma = sqrt(sigma1^2 + sigma2^2)`, m.
pub fn effective_roughness(sigma1: Metre, sigma2: Metre) -> Metre {
    sigma1.hypot(sigma2)
}

/// Equivalent mean absolute slope, Eq. (1): `m = sqrt(m1^2 + m2^2)`.
pub fn effective_slope(m1: f64, m2: f64) -> f64 {
    m1.hypot(m2)
}

/// Lambert's slope correlation, Eq. (20): `m = 0.076 (sigma / 1 um)^0.52`.
///
/// `sigma` in m. Lambert (1995) fitted it to bead-blasted metallic surfaces; the paper
/// uses it for the equivalent surface when the slope is not measured.
///
/// ```
/// let m = roughcontact_model::surfaces::surface::lambert_slope(1.0e-6);
/// assert!((m - 0.076).abs() < 1e-15);
/// ```
pub fn lambert_slope(rms_roughness: Metre) -> f64 {
    0.076 * (rms_roughness / 1e-6).powf(0.52)
}

/// Equivalent slope from two bodies' `(roughness, slope)` pairs by Eq. (1), or `None`
/// when neither rough body has a slope (Lambert's Eq. 20 then applies to the equivalent
/// surface). A smooth body (roughness 0) without a slope counts as slope 0; a slope given
/// for one rough body only is refused.
pub fn combine_slopes(
    body1: (Metre, Option<f64>),
    body2: (Metre, Option<f64>),
) -> Result<Option<f64>, ParamError> {
    let slope_of = |(sigma, m): (Metre, Option<f64>)| match m {
        Some(m) => Some(m),
        None if sigma == 0.0 => Some(0.0),
        None => None,
    };
    match (slope_of(body1), slope_of(body2)) {
        (Some(m1), Some(m2)) => Ok(Some(effective_slope(m1, m2))),
        (None, None) => Ok(None),
        (Some(_), None) | (None, Some(_)) => Err(ParamError::conflict(
            Message::text("slope given for one rough body only (")
                .n(Key::body(Param::Slope, Which::One))
                .t(", ")
                .n(Key::body(Param::Slope, Which::Two))
                .t(
                    "): give it for both or for neither (then Lambert's correlation, Eq. 20, \
                   estimates it)",
                ),
        )),
    }
}

/// Where the mean slope of the equivalent surface came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum SlopeSource {
    /// Given by the user (directly or per body, combined by Eq. 1).
    Given,
    /// Estimated from the equivalent roughness with Lambert's correlation, Eq. (20).
    Lambert,
    /// Not needed: the surface is smooth (sigma = 0), slope 0.
    Smooth,
}

/// The equivalent rigid smooth sphere on an elastic rough flat (paper, Fig. 2).
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct EquivalentContact {
    /// Effective modulus E', Pa (Eq. 4).
    #[schemars(extend("x-unit" = "Pa"))]
    modulus: Pascal,
    /// Equivalent radius of curvature rho, m (Eq. 5).
    #[schemars(extend("x-unit" = "m"))]
    radius: Metre,
    /// Equivalent RMS roughness sigma, m (Eq. 1).
    #[schemars(extend("x-unit" = "m"))]
    roughness: Metre,
    /// Equivalent mean absolute slope m (Eq. 1 or Lambert's Eq. 20).
    slope: f64,
    /// Where the slope came from.
    slope_source: SlopeSource,
}

/// Builds an [`EquivalentContact`] by name:
/// `EquivalentContact::builder().modulus(112.1e9).radius(0.025).roughness(1.41e-6).slope(0.107).build()`.
/// Without a slope, Lambert's Eq. (20) estimates it.
#[derive(Debug, Clone, Default)]
pub struct EquivalentContactBuilder {
    modulus: Option<Pascal>,
    radius: Option<Metre>,
    roughness: Option<Metre>,
    slope: Option<f64>,
}

impl EquivalentContactBuilder {
    /// Effective modulus E', Pa.
    pub fn modulus(mut self, modulus: Pascal) -> Self {
        self.modulus = Some(modulus);
        self
    }
    /// Equivalent radius rho, m.
    pub fn radius(mut self, radius: Metre) -> Self {
        self.radius = Some(radius);
        self
    }
    /// Equivalent RMS roughness sigma, m (default 0: smooth).
    pub fn roughness(mut self, roughness: Metre) -> Self {
        self.roughness = Some(roughness);
        self
    }
    /// Equivalent mean absolute slope m.
    pub fn slope(mut self, slope: f64) -> Self {
        self.slope = Some(slope);
        self
    }
    /// The slope, if known (`None`: Lambert's Eq. 20).
    pub fn slope_option(mut self, slope: Option<f64>) -> Self {
        self.slope = slope;
        self
    }
    /// The checked contact; modulus and radius are required.
    pub fn build(self) -> Result<EquivalentContact, ParamError> {
        let modulus = self
            .modulus
            .ok_or_else(|| ParamError::missing(Param::Modulus, "the contact needs E'"))?;
        let radius = self
            .radius
            .ok_or_else(|| ParamError::missing(Param::Radius, "the contact needs rho"))?;
        EquivalentContact::new(modulus, radius, self.roughness.unwrap_or(0.0), self.slope)
    }
}

impl EquivalentContact {
    /// From effective values: `E'` (Pa, > 0), `rho` (m, > 0 and finite), `sigma` (m, >= 0)
    /// and `m` (> 0 when sigma > 0). With `slope = None`, Lambert's Eq. (20) estimates it.
    pub fn new(
        modulus: Pascal,
        radius: Metre,
        roughness: Metre,
        slope: Option<f64>,
    ) -> Result<Self, ParamError> {
        let modulus = check::positive(Param::Modulus, modulus)?;
        let radius = check::positive(Param::Radius, radius)?;
        let roughness = check::non_negative(Param::Roughness, roughness)?;
        let (slope, slope_source) = match slope {
            _ if roughness == 0.0 => (slope.unwrap_or(0.0), SlopeSource::Smooth),
            Some(m) => (check::positive(Param::Slope, m)?, SlopeSource::Given),
            None => (lambert_slope(roughness), SlopeSource::Lambert),
        };
        if roughness == 0.0 {
            check::non_negative(Param::Slope, slope)?;
        }
        Ok(Self {
            modulus,
            radius,
            roughness,
            slope,
            slope_source,
        })
    }

    /// From two bodies, by Eqs. (1), (4) and (5). Slopes: give them for both rough bodies
    /// or for neither (then Lambert's Eq. 20 is applied to the equivalent roughness, as in
    /// the paper). A smooth body (sigma = 0) without a slope counts as slope 0.
    pub fn from_bodies(body1: &Body, body2: &Body) -> Result<Self, ParamError> {
        let radius = effective_radius(body1.radius_of_curvature, body2.radius_of_curvature);
        if radius.is_infinite() {
            return Err(ParamError::conflict(Message::text(
                "both bodies are flat: the sphere-flat model needs at least one curved body \
                 (give a radius of curvature)",
            )));
        }
        let roughness = effective_roughness(body1.rms_roughness, body2.rms_roughness);
        let slope = combine_slopes(
            (body1.rms_roughness, body1.mean_slope),
            (body2.rms_roughness, body2.mean_slope),
        )?;
        Self::new(
            effective_modulus_checked(body1, body2)?,
            radius,
            roughness,
            slope,
        )
    }

    /// A builder that names each value.
    pub fn builder() -> EquivalentContactBuilder {
        EquivalentContactBuilder::default()
    }

    /// Effective elastic modulus `E'`, Pa (Eq. 4).
    pub fn modulus(&self) -> Pascal {
        self.modulus
    }
    /// Equivalent radius of curvature `rho`, m (Eq. 5).
    pub fn radius(&self) -> Metre {
        self.radius
    }
    /// Equivalent RMS roughness `sigma`, m (Eq. 1).
    pub fn roughness(&self) -> Metre {
        self.roughness
    }
    /// Equivalent mean absolute slope `m` (Eq. 1 or Eq. 20).
    pub fn slope(&self) -> f64 {
        self.slope
    }
    /// Where the slope came from.
    pub fn slope_source(&self) -> SlopeSource {
        self.slope_source
    }
    /// The same contact with another roughness (slope kept unless it was estimated,
    /// in which case Lambert's correlation is re-applied).
    pub fn with_roughness(&self, roughness: Metre) -> Result<Self, ParamError> {
        let slope = match self.slope_source {
            SlopeSource::Given => Some(self.slope),
            SlopeSource::Lambert | SlopeSource::Smooth => None,
        };
        Self::new(self.modulus, self.radius, roughness, slope)
    }
}

/// The product `eta beta sigma` of Greenwood and Williamson's summits that
/// [`summits_from_roughness`] assumes: the middle of the range 0.03 to 0.05 Greenwood and
/// Williamson (1966) found for their surfaces.
pub const SUMMIT_PRODUCT: f64 = 0.04;

/// Summits for a surface known only by its roughness `sigma` (m) and mean absolute slope
/// `m`, for data without the fourth spectral moment (`docs/elastoplastic.md`): McCool's
/// `eta = m4 / (6 pi sqrt(3) m2)` and `beta = 0.375 sqrt(pi / m4)` with the mean square
/// slope of Gaussian slopes `m2 = (pi/2) m^2` and the bandwidth `alpha = sigma^2 m4 /
/// m2^2` set by `eta beta sigma = 0.375 sqrt(alpha) / (6 sqrt(3 pi)) =` [`SUMMIT_PRODUCT`]
/// (so `alpha = 3.86`). Returns `(beta, eta)`, m and 1/m^2. An assumption, not a
/// measurement: no fitted value.
pub fn summits_from_roughness(roughness: Metre, slope: f64) -> (Metre, f64) {
    use std::f64::consts::PI;
    let m2 = 0.5 * PI * slope * slope;
    let sqrt_alpha = SUMMIT_PRODUCT * 6.0 * (3.0 * PI).sqrt() / 0.375;
    let m4 = sqrt_alpha * sqrt_alpha * m2 * m2 / (roughness * roughness);
    mccool_summits(m2, m4)
}

/// McCool's (1986) summits of an isotropic Gaussian surface from a profile's mean square
/// slope `m2` and mean square curvature `m4` (Nayak 1971): `beta = 0.375 sqrt(pi / m4)`
/// (m) and `eta = m4 / (6 pi sqrt(3) m2)` (1/m^2), returned as `(beta, eta)`.
pub fn mccool_summits(m2: f64, m4: f64) -> (Metre, f64) {
    use std::f64::consts::PI;
    (0.375 * (PI / m4).sqrt(), m4 / (6.0 * PI * 3f64.sqrt() * m2))
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn effective_values_by_hand() {
        // Steel on aluminium: E1 = 207 GPa, nu1 = 0.3; E2 = 71 GPa, nu2 = 0.33.
        let b1 = Body::new(207e9, 0.3).unwrap().with_radius(0.05).unwrap();
        let b2 = Body::new(71e9, 0.33).unwrap().with_radius(0.025).unwrap();
        // 1/E' = 0.91/207e9 + 0.8911/71e9 = 4.39614e-12 + 1.25507e-11 = 1.69469e-11
        assert_relative_eq!(effective_modulus(&b1, &b2), 5.90079e10, max_relative = 1e-5);
        // 1/rho = 1/0.05 + 1/0.025 = 60 -> rho = 16.667 mm
        assert_relative_eq!(
            effective_radius(0.05, 0.025),
            1.0 / 60.0,
            max_relative = 1e-15
        );
        assert_relative_eq!(
            effective_radius(0.05, f64::INFINITY),
            0.05,
            max_relative = 1e-15
        );
        // Eq. 1: 3-4-5 triangle
        assert_relative_eq!(effective_roughness(3e-6, 4e-6), 5e-6, max_relative = 1e-15);
        assert_relative_eq!(effective_slope(0.03, 0.04), 0.05, max_relative = 1e-15);
    }

    #[test]
    fn lambert_by_hand() {
        // Eq. 20 at sigma = 1.41 um: 0.076 * 1.41^0.52 = 0.076 * 1.195614 = 0.0908673
        assert_relative_eq!(lambert_slope(1.41e-6), 0.090_867_3, max_relative = 1e-6);
        let c = EquivalentContact::new(112.1e9, 0.025, 1.41e-6, None).unwrap();
        assert_eq!(c.slope_source(), SlopeSource::Lambert);
    }

    #[test]
    fn from_bodies_combines() {
        let b1 = Body::new(112.1e9, 0.0).unwrap().with_radius(0.05).unwrap();
        let b1 = b1.with_roughness(1e-6).unwrap().with_slope(0.06).unwrap();
        let b2 = Body::new(112.1e9, 0.0).unwrap().with_radius(0.05).unwrap();
        let b2 = b2.with_roughness(1e-6).unwrap().with_slope(0.08).unwrap();
        let c = EquivalentContact::from_bodies(&b1, &b2).unwrap();
        assert_relative_eq!(c.modulus(), 56.05e9, max_relative = 1e-14);
        assert_relative_eq!(c.radius(), 0.025, max_relative = 1e-14);
        assert_relative_eq!(c.roughness(), 2f64.sqrt() * 1e-6, max_relative = 1e-14);
        assert_relative_eq!(c.slope(), 0.1, max_relative = 1e-14);
        assert_eq!(c.slope_source(), SlopeSource::Given);
    }

    #[test]
    fn smooth_body_needs_no_slope() {
        let rough = Body::new(200e9, 0.3).unwrap().with_roughness(1e-6).unwrap();
        let rough = rough.with_slope(0.1).unwrap();
        let smooth = Body::new(200e9, 0.3).unwrap().with_radius(0.01).unwrap();
        let c = EquivalentContact::from_bodies(&rough, &smooth).unwrap();
        assert_relative_eq!(c.slope(), 0.1, max_relative = 1e-15);
    }

    #[test]
    fn refusals() {
        assert!(Body::new(-1.0, 0.3).is_err());
        assert!(Body::new(1e9, 0.6).is_err());
        assert!(Body::new(1e9, -1.0).is_err());
        assert!(Body::new(1e9, f64::NAN).is_err());
        let b = Body::new(1e9, 0.3).unwrap();
        assert!(b.clone().with_radius(0.0).is_err());
        assert!(b.clone().with_radius(-0.01).is_err());
        assert!(b.clone().with_roughness(-1e-6).is_err());
        assert!(b.clone().with_slope(f64::INFINITY).is_err());
        let flat = Body::new(1e9, 0.3).unwrap();
        let e = EquivalentContact::from_bodies(&flat, &flat).unwrap_err();
        assert!(e.to_string().contains("both bodies are flat"));
        let r1 = Body::new(1e9, 0.3).unwrap().with_radius(0.01).unwrap();
        let r1 = r1.with_roughness(1e-6).unwrap().with_slope(0.1).unwrap();
        let r2 = Body::new(1e9, 0.3).unwrap().with_roughness(1e-6).unwrap();
        let e = EquivalentContact::from_bodies(&r1, &r2).unwrap_err();
        assert!(e.to_string().contains("one rough body only"), "{e}");
        assert!(EquivalentContact::new(1e9, f64::INFINITY, 1e-6, None).is_err());
        assert!(EquivalentContact::new(1e9, 0.01, 1e-6, Some(0.0)).is_err());
        assert!(EquivalentContact::new(1e9, 0.01, 0.0, Some(0.0)).is_ok());
    }
    #[test]
    fn summits_from_roughness_keep_the_product_and_mccools_relations() {
        let (sigma, m) = (1.41e-6, 0.107);
        let (beta, eta) = summits_from_roughness(sigma, m);
        assert!((eta * beta * sigma / SUMMIT_PRODUCT - 1.0).abs() < 1e-12);
        // McCool's relations give back m4 twice the same: from beta and from eta
        let pi = std::f64::consts::PI;
        let m2 = 0.5 * pi * m * m;
        let m4_beta = pi * (0.375 / beta).powi(2);
        let m4_eta = eta * 6.0 * pi * 3f64.sqrt() * m2;
        assert!((m4_beta / m4_eta - 1.0).abs() < 1e-12);
        // the bandwidth is 3.86 (sqrt(alpha) = 0.04 * 6 sqrt(3 pi) / 0.375)
        let alpha = sigma * sigma * m4_beta / (m2 * m2);
        assert!((alpha - 3.8603).abs() < 1e-3, "{alpha}");
        // Table 1's surface: 26.5 um and about 1070 summits per mm^2
        assert!((beta - 26.5e-6).abs() < 0.1e-6, "{beta}");
        assert!((eta * 1e-6 - 1070.0).abs() < 10.0, "{eta}");
    }
}
