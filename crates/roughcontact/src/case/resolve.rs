//! Resolution of a [`CaseSpec`] into the library's validated types, with the rules of
//! the module docs. Every error names the key.

use super::spec::CaseSpec;
use roughcontact_core::check;
use roughcontact_core::error::ParamError;
use roughcontact_core::message::Message;
use roughcontact_core::params::{Body, Family, Key, Name, Param};
use roughcontact_core::{Metre, Newton, Pascal};
use roughcontact_model::mechanics::correlations::{
    self, ApproxOptions, ApproxSolution, Correlation, CorrelationSet,
};
use roughcontact_model::mechanics::hardness::Microhardness;
use roughcontact_model::mechanics::micro::AsperityModel;
use roughcontact_model::mechanics::solver::SolverConfig;
use roughcontact_model::surfaces::surface::{self, EquivalentContact};

/// The macroscopic shape of the contact.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Geometry {
    /// Sphere-flat, with the equivalent radius rho, m.
    Curved(Metre),
    /// Flat-flat (conforming).
    Flat,
}

/// The nominal pressure of a flat-flat joint and its area, if known.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NominalPressure {
    /// P, Pa.
    pub pressure: Pascal,
    /// The key it came from (`pressure`, or `load` with `body_radius`).
    pub from: Param,
    /// b_L, m, if given.
    pub body_radius: Option<Metre>,
    /// A_a = pi b_L^2, m^2, if known.
    pub area: Option<f64>,
    /// F, N, if known.
    pub load: Option<Newton>,
}

/// The sum surface of a flat-flat joint.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, schemars::JsonSchema)]
pub struct FlatSurface {
    /// Effective modulus E', Pa, if given (for the plasticity index and elastic asperities).
    #[schemars(extend("x-unit" = "Pa"))]
    pub modulus: Option<f64>,
    /// RMS roughness sigma, m (Eq. 1).
    #[schemars(extend("x-unit" = "m"))]
    pub roughness: f64,
    /// Mean absolute slope m (Eq. 1 or Lambert's Eq. 20).
    pub slope: f64,
    /// Where the slope came from.
    pub slope_source: roughcontact_model::surfaces::surface::SlopeSource,
}

/// `value` in (0, 1] (an emissivity, an accommodation coefficient).
pub(super) fn unit_interval(name: impl Into<Name>, value: f64) -> Result<f64, ParamError> {
    if value > 0.0 && value <= 1.0 {
        Ok(value)
    } else {
        Err(ParamError::invalid(name, value, "must be in (0, 1]"))
    }
}

pub(super) const B1: Body = Body::One;
pub(super) const B2: Body = Body::Two;

pub(super) fn k(param: Param, body: Body) -> Name {
    Name::Key(Key::body(param, body))
}

impl CaseSpec {
    /// The alternatives of `family` that have a value.
    fn alternatives(&self, family: Family) -> Vec<u8> {
        let mut alts: Vec<u8> = self
            .entries
            .keys()
            .filter_map(|k| k.alternative())
            .filter(|(f, _)| *f == family)
            .map(|(_, a)| a)
            .collect();
        alts.sort_unstable();
        alts.dedup();
        alts
    }

    /// A conflict when more than one alternative of `family` is given.
    pub(super) fn check_family(&self, family: Family) -> Result<(), ParamError> {
        if self.alternatives(family).len() <= 1 {
            return Ok(());
        }
        let per_body = |p: Param, what: &'static str| {
            Message::text(format!("{what} given both as the effective value ("))
                .n(p)
                .t(") and per body (")
                .n(k(p, B1))
                .t(", ")
                .n(k(p, B2))
                .t("): give one")
        };
        let why = match family {
            Family::Modulus => Message::text("modulus given both as the effective value (")
                .n(Param::Modulus)
                .t(") and per body (")
                .n(k(Param::Modulus, B1))
                .t(", ")
                .n(k(Param::Poisson, B1))
                .t(", ")
                .n(k(Param::Modulus, B2))
                .t(", ")
                .n(k(Param::Poisson, B2))
                .t("): give one"),
            Family::Curvature => {
                Message::text("the curvature is given more than once: give one of ")
                    .n(Param::Radius)
                    .t(", the bodies' radii (")
                    .n(k(Param::Radius, B1))
                    .t(", ")
                    .n(k(Param::Radius, B2))
                    .t(") or ")
                    .n(Param::OutOfFlatness)
                    .t(" (with ")
                    .n(Param::BodyRadius)
                    .t(")")
            }
            Family::Roughness => per_body(Param::Roughness, "roughness"),
            Family::Slope => per_body(Param::Slope, "slope"),
            Family::Conductivity => per_body(Param::Conductivity, "conductivity"),
            Family::Accommodation => {
                per_body(Param::Accommodation, "the accommodation coefficient")
            }
            Family::SolidMolarMass => per_body(Param::SolidMolarMass, "the solid's molar mass"),
            Family::Hardness => {
                Message::text("hardness given twice: give either a constant hardness (")
                    .n(Param::Hardness)
                    .t(") or the Vickers coefficients ")
                    .n(Param::VickersC1)
                    .t(" and ")
                    .n(Param::VickersC2)
                    .t(", not both")
            }
            Family::Load => Message::text("the load is given twice: give either the load (")
                .n(Param::Load)
                .t(") or, for a flat-flat joint, the nominal pressure (")
                .n(Param::Pressure)
                .t("), not both"),
        };
        Err(ParamError::conflict(why))
    }

    /// A number checked by `rule`, if set.
    fn checked(
        &self,
        key: Key,
        rule: fn(Name, f64) -> Result<f64, ParamError>,
    ) -> Result<Option<f64>, ParamError> {
        self.get(key).map(|v| rule(Name::Key(key), v)).transpose()
    }

    /// The nominal pressures a flat contact runs at: `given` (a range's values), else the
    /// case's one `pressure`; 1 to `max` of them, each positive and finite. `who` names the
    /// command in the messages ("Persson's theory").
    pub fn nominal_pressures(
        &self,
        given: Option<&[f64]>,
        max: usize,
        who: &str,
    ) -> Result<Vec<f64>, ParamError> {
        let pressures = match given {
            Some(p) => p.to_vec(),
            None => vec![self.number(Param::Pressure).ok_or_else(|| {
                ParamError::missing(
                    Param::Pressure,
                    format!(
                        "{who} runs at nominal pressures: give one or a range (e.g. \
                         1MPa:100MPa:log:3)"
                    ),
                )
            })?],
        };
        if pressures.is_empty() || pressures.len() > max {
            return Err(ParamError::conflict(Message::text(format!(
                "{who} takes 1 to {max} pressures, got {}",
                pressures.len()
            ))));
        }
        if let Some(p) = pressures.iter().find(|p| !(p.is_finite() && **p > 0.0)) {
            return Err(ParamError::invalid(
                Param::Pressure,
                *p,
                "must be positive and finite (a nominal contact pressure)",
            ));
        }
        Ok(pressures)
    }

    /// The load F, N (required, > 0) of a curved contact.
    pub fn load(&self) -> Result<Newton, ParamError> {
        self.check_family(Family::Load)?;
        if self.number(Param::Pressure).is_some() && self.number(Param::Load).is_none() {
            return Err(ParamError::conflict(
                Message::text("a nominal pressure (")
                    .n(Param::Pressure)
                    .t(") is for flat-flat joints; a curved contact needs the load (")
                    .n(Param::Load)
                    .t(")"),
            ));
        }
        match self.number(Param::Load) {
            Some(f) => check::positive(Param::Load, f),
            None => Err(ParamError::missing(
                Param::Load,
                "give the applied force, e.g. 50N",
            )),
        }
    }

    fn body(&self, body: Body) -> Result<surface::Body, ParamError> {
        let why = Message::text("per-body moduli need both bodies' ")
            .n(k(Param::Modulus, body))
            .t(" and ")
            .n(k(Param::Poisson, body));
        let modulus = self
            .body_number(Param::Modulus, body)
            .ok_or_else(|| ParamError::missing(k(Param::Modulus, body), why.clone()))?;
        let poisson = self
            .body_number(Param::Poisson, body)
            .ok_or_else(|| ParamError::missing(k(Param::Poisson, body), why))?;
        surface::Body::new(modulus, poisson).map_err(|e| e.for_body(body))
    }

    /// Effective modulus E' (Pa): given, or by Eq. (4) from the bodies.
    pub fn effective_modulus(&self) -> Result<f64, ParamError> {
        self.check_family(Family::Modulus)?;
        let per_body = Body::BOTH.iter().any(|&b| {
            self.body_number(Param::Modulus, b).is_some()
                || self.body_number(Param::Poisson, b).is_some()
        });
        match (self.number(Param::Modulus), per_body) {
            (Some(e), _) => check::positive(Param::Modulus, e),
            (None, true) => surface::effective_modulus_checked(&self.body(B1)?, &self.body(B2)?),
            (None, false) => Err(ParamError::missing(
                Param::Modulus,
                Message::text("give the effective modulus E' or both bodies' ")
                    .n(k(Param::Modulus, B1))
                    .t(" and ")
                    .n(k(Param::Poisson, B1))
                    .t(" (and body 2's)"),
            )),
        }
    }

    /// Whether the contact is curved (sphere-flat, with the equivalent radius rho, m) or
    /// flat-flat: `radius = "flat"`, both bodies flat, or no curvature given at all with
    /// the apparent area (`body_radius`) or a nominal pressure (`pressure`).
    pub fn geometry(&self) -> Result<Geometry, ParamError> {
        self.check_family(Family::Curvature)?;
        let given = self.number(Param::Radius).is_some()
            || self.number(Param::OutOfFlatness).is_some()
            || Body::BOTH
                .iter()
                .any(|&b| self.body_number(Param::Radius, b).is_some());
        if !given {
            return if self.number(Param::BodyRadius).is_some()
                || self.number(Param::Pressure).is_some()
            {
                Ok(Geometry::Flat)
            } else {
                Err(ParamError::missing(
                    Param::Radius,
                    Message::text("give the radius of curvature (")
                        .n(Param::Radius)
                        .t(", the bodies' ")
                        .n(k(Param::Radius, B1))
                        .t(" and ")
                        .n(k(Param::Radius, B2))
                        .t(", or ")
                        .n(Param::OutOfFlatness)
                        .t(" with ")
                        .n(Param::BodyRadius)
                        .t("), or for flat surfaces the apparent area (")
                        .n(Param::BodyRadius)
                        .t(") or the nominal pressure (")
                        .n(Param::Pressure)
                        .t(")"),
                ))
            };
        }
        let flat = |v: Option<f64>| v.is_none_or(f64::is_infinite);
        if self.number(Param::Radius).is_some_and(f64::is_infinite)
            || (self.number(Param::Radius).is_none()
                && self.number(Param::OutOfFlatness).is_none()
                && flat(self.body_number(Param::Radius, B1))
                && flat(self.body_number(Param::Radius, B2)))
        {
            return Ok(Geometry::Flat);
        }
        self.curved_radius().map(Geometry::Curved)
    }

    /// Equivalent radius rho (m) of a curved contact; a flat one is refused (its models are
    /// the conforming ones).
    pub fn effective_radius(&self) -> Result<Metre, ParamError> {
        match self.geometry()? {
            Geometry::Curved(rho) => Ok(rho),
            Geometry::Flat => Err(ParamError::conflict(
                Message::text(
                    "both bodies are flat (a flat-flat joint): the sphere-flat models need a \
                     radius of curvature (",
                )
                .n(Param::Radius)
                .t(", ")
                .n(k(Param::Radius, B1))
                .t(", ")
                .n(k(Param::Radius, B2))
                .t("); flat-flat joints are answered by the conforming model (solve, thermal)"),
            )),
        }
    }

    /// Equivalent radius rho (m): given; or by Eq. (5) from the bodies; or from the
    /// out-of-flatness by Eq. (31), `rho = b_L^2 / (2 delta)`.
    fn curved_radius(&self) -> Result<Metre, ParamError> {
        self.check_family(Family::Curvature)?;
        let r1 = self.checked(Key::body(Param::Radius, B1), check::positive_or_infinite)?;
        let r2 = self.checked(Key::body(Param::Radius, B2), check::positive_or_infinite)?;
        if let Some(r) = self.number(Param::Radius) {
            return check::positive(Param::Radius, r);
        }
        if let Some(delta) = self.number(Param::OutOfFlatness) {
            let delta = check::positive(Param::OutOfFlatness, delta)?;
            let b = self.number(Param::BodyRadius).ok_or_else(|| {
                ParamError::missing(
                    Param::BodyRadius,
                    Message::n(Message::default(), Param::OutOfFlatness).t(
                        " gives the radius of curvature only with the body radius (Eq. 31: \
                         rho = b_L^2 / (2 delta))",
                    ),
                )
            })?;
            let b = check::positive(Param::BodyRadius, b)?;
            return Ok(correlations::radius_from_flatness(b, delta));
        }
        if r1.is_some() || r2.is_some() {
            return Ok(surface::effective_radius(
                r1.unwrap_or(f64::INFINITY),
                r2.unwrap_or(f64::INFINITY),
            ));
        }
        Err(ParamError::missing(
            Param::Radius,
            "give the equivalent radius of curvature, the bodies' radii, or the \
             out-of-flatness with the body radius",
        ))
    }

    /// Whether any roughness (effective or per body) was given.
    pub fn roughness_given(&self) -> bool {
        self.number(Param::Roughness).is_some()
            || Body::BOTH
                .iter()
                .any(|&b| self.body_number(Param::Roughness, b).is_some())
    }

    /// The equivalent contact (Eqs. 1, 4, 5, 20). With `require_roughness`, a case without
    /// any roughness is refused; otherwise it is smooth.
    pub fn contact(&self, require_roughness: bool) -> Result<EquivalentContact, ParamError> {
        // a material gives a body's values once applied, a surface file its roughness and
        // slope once measured (the front ends complete a case before they resolve it; a
        // program calls CaseSpec::complete)
        for body in [B1, B2] {
            let key = Key::body(Param::Material, body);
            if self.contains(key)
                && !self
                    .library_values()
                    .iter()
                    .any(|v| v.body == body.number())
            {
                return Err(ParamError::missing(
                    Key::body(Param::Modulus, body),
                    roughcontact_core::message::Message::default()
                        .n(key)
                        .t(" names a material whose values have not been applied (CaseSpec::apply_materials)"),
                ));
            }
            let key = Key::body(Param::Surface, body);
            if self.contains(key) && !self.contains(Key::body(Param::Roughness, body)) {
                return Err(ParamError::missing(
                    Key::body(Param::Roughness, body),
                    roughcontact_core::message::Message::default()
                        .n(key)
                        .t(" names a file that has not been measured (CaseSpec::measure_surfaces)"),
                ));
            }
        }
        let modulus = self.effective_modulus()?;
        let radius = self.effective_radius()?;
        self.check_family(Family::Roughness)?;
        self.check_family(Family::Slope)?;
        let s1 = self.checked(Key::body(Param::Roughness, B1), check::non_negative)?;
        let s2 = self.checked(Key::body(Param::Roughness, B2), check::non_negative)?;
        let m1 = self.checked(Key::body(Param::Slope, B1), check::non_negative)?;
        let m2 = self.checked(Key::body(Param::Slope, B2), check::non_negative)?;
        if require_roughness && !self.roughness_given() {
            return Err(ParamError::missing(
                Param::Roughness,
                "the rough-contact models need the RMS roughness (0 for a smooth surface)",
            ));
        }
        let roughness = match self.number(Param::Roughness) {
            Some(s) => check::non_negative(Param::Roughness, s)?,
            None => surface::effective_roughness(s1.unwrap_or(0.0), s2.unwrap_or(0.0)),
        };
        let slope = match self.number(Param::Slope) {
            Some(m) => Some(m),
            None if s1.is_some() || s2.is_some() || m1.is_some() || m2.is_some() => {
                surface::combine_slopes((s1.unwrap_or(0.0), m1), (s2.unwrap_or(0.0), m2))?
            }
            None => None,
        };
        EquivalentContact::builder()
            .modulus(modulus)
            .radius(radius)
            .roughness(roughness)
            .slope_option(slope)
            .build()
    }

    /// The microhardness, if given: constant `hardness`, or `vickers_c1` with `vickers_c2`.
    pub fn microhardness(&self) -> Result<Option<Microhardness>, ParamError> {
        self.check_family(Family::Hardness)?;
        let why = || {
            Message::text("the Vickers correlation needs both ")
                .n(Param::VickersC1)
                .t(" and ")
                .n(Param::VickersC2)
        };
        let (h, c1, c2) = (
            self.number(Param::Hardness),
            self.number(Param::VickersC1),
            self.number(Param::VickersC2),
        );
        match (h, c1, c2) {
            (Some(h), _, _) => Microhardness::constant(h).map(Some),
            (None, Some(c1), Some(c2)) => Microhardness::vickers(c1, c2).map(Some),
            (None, Some(_), None) => Err(ParamError::missing(Param::VickersC2, why())),
            (None, None, Some(_)) => Err(ParamError::missing(Param::VickersC1, why())),
            (None, None, None) => Ok(None),
        }
    }

    /// The microhardness, required.
    pub fn required_microhardness(&self) -> Result<Microhardness, ParamError> {
        self.microhardness()?.ok_or_else(|| {
            ParamError::missing(
                Param::Hardness,
                Message::text("the plastic model needs the microhardness: a constant ")
                    .n(Param::Hardness)
                    .t(" or the Vickers coefficients ")
                    .n(Param::VickersC1)
                    .t(" and ")
                    .n(Param::VickersC2),
            )
        })
    }

    /// The effective conductivity k_s (W/(m K)): given, or the harmonic mean of the two
    /// bodies' conductivities; not both.
    pub fn effective_conductivity(&self) -> Result<f64, ParamError> {
        self.check_family(Family::Conductivity)?;
        let (k1, k2) = (
            self.body_number(Param::Conductivity, B1),
            self.body_number(Param::Conductivity, B2),
        );
        let both = || Message::text("per-body conductivities need both bodies");
        match (self.number(Param::Conductivity), k1, k2) {
            (Some(k), _, _) => check::invertible(Param::Conductivity, k),
            (None, Some(k1), Some(k2)) => roughcontact_model::heat::thermal::harmonic_conductivity(k1, k2),
            (None, Some(_), None) => Err(ParamError::missing(k(Param::Conductivity, B2), both())),
            (None, None, Some(_)) => Err(ParamError::missing(k(Param::Conductivity, B1), both())),
            (None, None, None) => Err(ParamError::missing(
                Param::Conductivity,
                Message::text("the thermal model needs the effective conductivity k_s or both bodies' conductivities (")
                    .n(k(Param::Conductivity, B1))
                    .t(", ")
                    .n(k(Param::Conductivity, B2))
                    .t(")"),
            )),
        }
    }

    /// The body radius b_L (m), if given (> 0).
    pub fn body_radius(&self) -> Result<Option<f64>, ParamError> {
        self.checked(Key::effective(Param::BodyRadius), check::positive)
    }

    /// The full model's numerical settings (`grid_points`, `accuracy`, `max_iterations`,
    /// `tolerance`, `edge_pressure`).
    pub fn solver_config(&self) -> Result<SolverConfig, ParamError> {
        let mut config = SolverConfig::default();
        if let Some(n) = self.count(Param::GridPoints) {
            config = config.grid_points(n as usize)?;
        }
        if let Some(n) = self.count(Param::MaxIterations) {
            config = config.max_iterations(n as usize)?;
        }
        if let Some(t) = self.number(Param::Tolerance) {
            config = config.tolerance(t)?;
        }
        if let Some(e) = self.number(Param::EdgePressure) {
            config = config.edge_pressure(e)?;
        }
        if let Some(a) = self.number(Param::Accuracy) {
            config = config.accuracy(a)?;
        }
        if let Some(w) = self.number(Param::WorkLimit) {
            config = config.work_limit(w)?;
        }
        Ok(config)
    }

    /// The asperity model chosen (`asperity_model`, plastic by default).
    pub fn asperity_model(&self) -> AsperityModel {
        self.choice(Param::AsperityModel)
    }

    /// The nominal pressure of a flat-flat joint: `pressure`, or `load` over the apparent
    /// area `pi body_radius^2`; not both.
    pub fn nominal_pressure(&self) -> Result<NominalPressure, ParamError> {
        self.check_family(Family::Load)?;
        let b = self.body_radius()?;
        let area = b.map(|b| std::f64::consts::PI * b * b);
        if let Some(p) = self.number(Param::Pressure) {
            let p = check::positive(Param::Pressure, p)?;
            return Ok(NominalPressure {
                pressure: p,
                from: Param::Pressure,
                body_radius: b,
                area,
                load: area.map(|a| p * a),
            });
        }
        let f = match self.number(Param::Load) {
            Some(f) => check::positive(Param::Load, f)?,
            None => {
                return Err(ParamError::missing(
                    Param::Load,
                    Message::text("give the load (")
                        .n(Param::Load)
                        .t(") with the bodies' radius (")
                        .n(Param::BodyRadius)
                        .t("), or the nominal pressure (")
                        .n(Param::Pressure)
                        .t(")"),
                ))
            }
        };
        let Some(a) = area else {
            return Err(ParamError::missing(
                Param::BodyRadius,
                Message::text(
                    "a flat-flat joint needs its apparent area: give the bodies' radius (",
                )
                .n(Param::BodyRadius)
                .t(", A_a = pi b_L^2) with the load, or the nominal pressure (")
                .n(Param::Pressure)
                .t(") instead of the load"),
            ));
        };
        let p = f / a;
        if !(p.is_finite() && p > 0.0) {
            return Err(ParamError::invalid(
                Param::Load,
                f,
                "gives a nominal pressure F/(pi b_L^2) that is not a finite positive number",
            ));
        }
        Ok(NominalPressure {
            pressure: p,
            from: Param::Load,
            body_radius: b,
            area: Some(a),
            load: Some(f),
        })
    }

    /// The sum surface of a flat-flat joint: roughness and slope (Eq. 1; Lambert's Eq. 20
    /// without a slope) and, if given, the effective modulus.
    pub fn flat_surface(&self) -> Result<FlatSurface, ParamError> {
        let modulus = if self.number(Param::Modulus).is_some()
            || Body::BOTH
                .iter()
                .any(|&b| self.body_number(Param::Modulus, b).is_some())
        {
            Some(self.effective_modulus()?)
        } else {
            None
        };
        // The same resolution of roughness and slope as a curved contact, on a unit sphere.
        let mut probe = self.clone();
        for key in Param::Radius.keys() {
            probe.remove(key);
        }
        probe.remove(Param::OutOfFlatness);
        probe.set(Param::Radius, 1.0)?;
        if modulus.is_none() {
            probe.set(Param::Modulus, 1.0)?;
        }
        let c = probe.contact(true)?;
        check::positive(Param::Roughness, c.roughness())?;
        Ok(FlatSurface {
            modulus,
            roughness: c.roughness(),
            slope: c.slope(),
            slope_source: c.slope_source(),
        })
    }

    /// Options of the approximate model for this case: the paper's correlations with the
    /// chosen a_L correlation, or (`correlation = "improved"`) the improved correlation
    /// at the case's microhardness (a Vickers law's value at lambda = 0, see
    /// [`Microhardness::representative`]).
    pub fn approx_options(&self) -> Result<ApproxOptions, ParamError> {
        let correlations = match self.choice::<Correlation>(Param::Correlation) {
            Correlation::Paper => CorrelationSet::Paper,
            Correlation::Improved => {
                let contact = self.contact(true)?;
                let h = self.microhardness()?.ok_or_else(|| {
                    ParamError::missing(
                        Param::Hardness,
                        Message::text("the improved correlation needs the microhardness (")
                            .n(Param::Hardness)
                            .t(" or ")
                            .n(Param::VickersC1)
                            .t(", ")
                            .n(Param::VickersC2)
                            .t(")"),
                    )
                })?;
                CorrelationSet::Improved {
                    hardness: h.representative(contact.roughness(), contact.slope()),
                }
            }
        };
        Ok(ApproxOptions {
            radius_correlation: self.choice(Param::RadiusCorrelation),
            correlations,
        })
    }

    /// The approximate model (Eqs. 17-32) for this case, with the body radius if given and
    /// a warning when the paper's correlations are used at an E'/H_mic outside the range
    /// where they were checked.
    pub fn approximate(&self) -> Result<ApproxSolution, ParamError> {
        let options = self.approx_options()?;
        let contact = self.contact(true)?;
        let mut s =
            correlations::approximate_with(&contact, self.load()?, self.body_radius()?, &options)?;
        if options.correlations == CorrelationSet::Paper {
            if let Some(h) = self.microhardness()? {
                let eh = contact.modulus() / h.representative(contact.roughness(), contact.slope());
                s.diagnostics.extend(correlations::hardness_warning(eh));
            }
        }
        Ok(s)
    }
}

#[cfg(test)]
mod tests;
