//! A contact case as users describe it: effective values or two bodies, a hardness, a load.
//!
//! [`CaseSpec`] holds optional SI values under the names shared by every interface: the
//! command-line flags (`--radius` is key `radius`, `--modulus1` is key `body1.modulus`),
//! the TOML case files and the Python keyword arguments. It resolves into the validated
//! library types with the rules below; every error names the key.
//!
//! * modulus: `modulus` (E'), or `body1.modulus`, `body1.poisson`, `body2.modulus`,
//!   `body2.poisson` (Eq. 4); not both.
//! * radius: `radius` (rho), or `body1.radius`, `body2.radius` (Eq. 5; a body without a
//!   radius is flat); not both.
//! * roughness: `roughness` (sigma), or `body1.roughness`, `body2.roughness` (Eq. 1; a
//!   body without roughness is smooth); not both.
//! * slope: `slope` (m), or `body1.slope`, `body2.slope` (Eq. 1), or none of them:
//!   Lambert's correlation (Eq. 20) on the equivalent roughness.
//! * hardness: `hardness` (constant H_mic) or `vickers_c1` with `vickers_c2` (Eqs. 3, 10);
//!   not both.
//! * `load` (F), `body_radius` (b_L), `out_of_flatness` (delta; gives rho by Eq. 31
//!   when no radius is given), `conductivity` (k_s) or `body1.conductivity` and
//!   `body2.conductivity` (harmonic mean).

use crate::check;
use crate::error::ParamError;
use crate::hardness::Microhardness;
use crate::surface::{self, Body, EquivalentContact};
use crate::units::Quantity;
use crate::{Metre, Newton};

/// Per-body values of a [`CaseSpec`], SI.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct BodySpec {
    /// Young's modulus, Pa.
    pub modulus: Option<f64>,
    /// Poisson's ratio.
    pub poisson: Option<f64>,
    /// Radius of curvature, m (`INFINITY` or absent: flat).
    pub radius: Option<f64>,
    /// RMS roughness, m.
    pub roughness: Option<f64>,
    /// Mean absolute slope.
    pub slope: Option<f64>,
    /// Thermal conductivity, W/(m K).
    pub conductivity: Option<f64>,
}

impl BodySpec {
    fn is_empty_mechanical(&self) -> bool {
        self.modulus.is_none() && self.poisson.is_none()
    }
}

/// A case as given by the user: every value optional, SI units.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct CaseSpec {
    /// Applied load F, N.
    pub load: Option<f64>,
    /// Equivalent radius of curvature rho, m.
    pub radius: Option<f64>,
    /// Equivalent RMS roughness sigma, m.
    pub roughness: Option<f64>,
    /// Equivalent mean absolute slope m.
    pub slope: Option<f64>,
    /// Effective elastic modulus E', Pa.
    pub modulus: Option<f64>,
    /// Constant microhardness H_mic, Pa.
    pub hardness: Option<f64>,
    /// Vickers coefficient c1, Pa.
    pub vickers_c1: Option<f64>,
    /// Vickers exponent c2.
    pub vickers_c2: Option<f64>,
    /// Radius of the bodies (flux tube) b_L, m.
    pub body_radius: Option<f64>,
    /// Maximum out-of-flatness delta, m (Eq. 31).
    pub out_of_flatness: Option<f64>,
    /// Effective (harmonic-mean) thermal conductivity k_s, W/(m K).
    pub conductivity: Option<f64>,
    /// Summit radius beta of elastic asperities, m.
    pub summit_radius: Option<f64>,
    /// Summit density eta of elastic asperities, 1/m^2.
    pub summit_density: Option<f64>,
    /// First body.
    pub body1: BodySpec,
    /// Second body.
    pub body2: BodySpec,
}

/// Every key a [`CaseSpec`] accepts and the kind of quantity it holds.
pub const KEYS: &[(&str, Quantity)] = &[
    ("load", Quantity::Force),
    ("radius", Quantity::Length),
    ("roughness", Quantity::Length),
    ("slope", Quantity::Dimensionless),
    ("modulus", Quantity::Pressure),
    ("hardness", Quantity::Pressure),
    ("vickers_c1", Quantity::Pressure),
    ("vickers_c2", Quantity::Dimensionless),
    ("body_radius", Quantity::Length),
    ("out_of_flatness", Quantity::Length),
    ("conductivity", Quantity::Conductivity),
    ("summit_radius", Quantity::Length),
    ("summit_density", Quantity::Density),
    ("body1.modulus", Quantity::Pressure),
    ("body1.poisson", Quantity::Dimensionless),
    ("body1.radius", Quantity::Length),
    ("body1.roughness", Quantity::Length),
    ("body1.slope", Quantity::Dimensionless),
    ("body1.conductivity", Quantity::Conductivity),
    ("body2.modulus", Quantity::Pressure),
    ("body2.poisson", Quantity::Dimensionless),
    ("body2.radius", Quantity::Length),
    ("body2.roughness", Quantity::Length),
    ("body2.slope", Quantity::Dimensionless),
    ("body2.conductivity", Quantity::Conductivity),
];

/// The kind of quantity of a key, or `None` for an unknown key.
pub fn quantity_of(key: &str) -> Option<Quantity> {
    KEYS.iter().find(|(k, _)| *k == key).map(|(_, q)| *q)
}

const HARDNESS_KEYS: [&str; 3] = ["hardness", "vickers_c1", "vickers_c2"];

/// Looks up the field of a key, as `&` or `&mut` (one table for both).
macro_rules! field {
    ($spec:expr, $key:expr, $($amp:tt)+) => {{
        let (body, name) = match $key.split_once('.') {
            Some(("body1", f)) => (Some(1), f),
            Some(("body2", f)) => (Some(2), f),
            Some(_) => (Some(0), ""),
            None => (None, $key),
        };
        match body {
            Some(0) => None,
            Some(b) => {
                let spec = if b == 1 { $($amp)+ $spec.body1 } else { $($amp)+ $spec.body2 };
                match name {
                    "modulus" => Some($($amp)+ spec.modulus),
                    "poisson" => Some($($amp)+ spec.poisson),
                    "radius" => Some($($amp)+ spec.radius),
                    "roughness" => Some($($amp)+ spec.roughness),
                    "slope" => Some($($amp)+ spec.slope),
                    "conductivity" => Some($($amp)+ spec.conductivity),
                    _ => None,
                }
            }
            None => match name {
                "load" => Some($($amp)+ $spec.load),
                "radius" => Some($($amp)+ $spec.radius),
                "roughness" => Some($($amp)+ $spec.roughness),
                "slope" => Some($($amp)+ $spec.slope),
                "modulus" => Some($($amp)+ $spec.modulus),
                "hardness" => Some($($amp)+ $spec.hardness),
                "vickers_c1" => Some($($amp)+ $spec.vickers_c1),
                "vickers_c2" => Some($($amp)+ $spec.vickers_c2),
                "body_radius" => Some($($amp)+ $spec.body_radius),
                "out_of_flatness" => Some($($amp)+ $spec.out_of_flatness),
                "conductivity" => Some($($amp)+ $spec.conductivity),
                "summit_radius" => Some($($amp)+ $spec.summit_radius),
                "summit_density" => Some($($amp)+ $spec.summit_density),
                _ => None,
            },
        }
    }};
}

impl CaseSpec {
    /// Sets `key` (see [`KEYS`]) to an SI value.
    pub fn set(&mut self, key: &str, value: f64) -> Result<(), ParamError> {
        match field!(self, key, &mut) {
            Some(slot) => {
                *slot = Some(value);
                Ok(())
            }
            None => Err(ParamError::Conflict(format!(
                "unknown parameter '{key}'; known: {}",
                KEYS.iter().map(|(k, _)| *k).collect::<Vec<_>>().join(", ")
            ))),
        }
    }

    /// The value of `key`, if set.
    pub fn get(&self, key: &str) -> Option<f64> {
        field!(self, key, &).and_then(|v| *v)
    }

    /// `self` with every value of `overrides` that is set replacing its own. A hardness
    /// in `overrides` (constant or Vickers) replaces the whole hardness of `self`.
    pub fn merged_with(&self, overrides: &CaseSpec) -> CaseSpec {
        let mut out = self.clone();
        if HARDNESS_KEYS.iter().any(|k| overrides.get(k).is_some()) {
            out.hardness = None;
            out.vickers_c1 = None;
            out.vickers_c2 = None;
        }
        for (key, _) in KEYS {
            if let Some(v) = overrides.get(key) {
                // `key` comes from KEYS, so the slot exists.
                if let Some(slot) = field!(out, *key, &mut) {
                    *slot = Some(v);
                }
            }
        }
        out
    }

    /// The load F, N (required, > 0).
    pub fn load(&self) -> Result<Newton, ParamError> {
        match self.load {
            Some(f) => check::positive("load", f),
            None => Err(ParamError::missing(
                "load",
                "give the applied force, e.g. 50N",
            )),
        }
    }

    fn body(&self, index: u8) -> Result<Body, ParamError> {
        let spec = if index == 1 { &self.body1 } else { &self.body2 };
        let prefix = format!("body{index}.");
        let modulus = spec.modulus.ok_or_else(|| {
            ParamError::missing(
                format!("{prefix}modulus"),
                "per-body moduli need both bodies' modulus and poisson",
            )
        })?;
        let poisson = spec.poisson.ok_or_else(|| {
            ParamError::missing(
                format!("{prefix}poisson"),
                "per-body moduli need both bodies' modulus and poisson",
            )
        })?;
        Body::new(modulus, poisson).map_err(|e| e.in_context(&prefix))
    }

    /// Effective modulus E' (Pa): given, or by Eq. (4) from the bodies.
    pub fn effective_modulus(&self) -> Result<f64, ParamError> {
        let per_body = !(self.body1.is_empty_mechanical() && self.body2.is_empty_mechanical());
        match (self.modulus, per_body) {
            (Some(_), true) => Err(ParamError::Conflict(
                "modulus given both as the effective value (modulus) and per body \
                 (body1/body2 modulus, poisson): give one"
                    .into(),
            )),
            (Some(e), false) => check::positive("modulus", e),
            (None, true) => Ok(surface::effective_modulus(&self.body(1)?, &self.body(2)?)),
            (None, false) => Err(ParamError::missing(
                "modulus",
                "give the effective modulus E' or both bodies' modulus and poisson",
            )),
        }
    }

    fn body_value(
        spec: &BodySpec,
        index: u8,
        pick: fn(&BodySpec) -> Option<f64>,
        name: &str,
        rule: fn(&str, f64) -> Result<f64, ParamError>,
    ) -> Result<Option<f64>, ParamError> {
        match pick(spec) {
            Some(v) => rule(&format!("body{index}.{name}"), v).map(Some),
            None => Ok(None),
        }
    }

    /// Equivalent radius rho (m): given; or by Eq. (5) from the bodies; or from the
    /// out-of-flatness by Eq. (31), `rho = b_L^2 / (2 delta)`.
    pub fn effective_radius(&self) -> Result<Metre, ParamError> {
        let r1 = Self::body_value(
            &self.body1,
            1,
            |b| b.radius,
            "radius",
            check::positive_or_infinite,
        )?;
        let r2 = Self::body_value(
            &self.body2,
            2,
            |b| b.radius,
            "radius",
            check::positive_or_infinite,
        )?;
        let per_body = r1.is_some() || r2.is_some();
        let sources = [
            self.radius.is_some(),
            per_body,
            self.out_of_flatness.is_some(),
        ];
        if sources.iter().filter(|s| **s).count() > 1 {
            return Err(ParamError::Conflict(
                "the curvature is given more than once: give one of radius, the bodies' \
                 radii (body1/body2 radius) or out_of_flatness (with body_radius)"
                    .into(),
            ));
        }
        if let Some(r) = self.radius {
            return check::positive("radius", r);
        }
        if let Some(delta) = self.out_of_flatness {
            let delta = check::positive("out_of_flatness", delta)?;
            let b = self.body_radius.ok_or_else(|| {
                ParamError::missing(
                    "body_radius",
                    "out_of_flatness gives the radius of curvature only with the body \
                     radius (Eq. 31: rho = b_L^2 / (2 delta))",
                )
            })?;
            let b = check::positive("body_radius", b)?;
            return Ok(crate::correlations::radius_from_flatness(b, delta));
        }
        if per_body {
            let rho =
                surface::effective_radius(r1.unwrap_or(f64::INFINITY), r2.unwrap_or(f64::INFINITY));
            if rho.is_infinite() {
                return Err(ParamError::Conflict(
                    "both bodies are flat: the sphere-flat model needs at least one curved \
                     body (give a radius of curvature)"
                        .into(),
                ));
            }
            return Ok(rho);
        }
        Err(ParamError::missing(
            "radius",
            "give the equivalent radius of curvature, the bodies' radii, or the \
             out-of-flatness with the body radius",
        ))
    }

    /// Whether any roughness (effective or per body) was given.
    pub fn roughness_given(&self) -> bool {
        self.roughness.is_some() || self.body1.roughness.is_some() || self.body2.roughness.is_some()
    }

    /// The equivalent contact (Eqs. 1, 4, 5, 20). With `require_roughness`, a case without
    /// any roughness is refused; otherwise it is smooth.
    pub fn contact(&self, require_roughness: bool) -> Result<EquivalentContact, ParamError> {
        let modulus = self.effective_modulus()?;
        let radius = self.effective_radius()?;
        let s1 = Self::body_value(
            &self.body1,
            1,
            |b| b.roughness,
            "roughness",
            check::non_negative,
        )?;
        let s2 = Self::body_value(
            &self.body2,
            2,
            |b| b.roughness,
            "roughness",
            check::non_negative,
        )?;
        let m1 = Self::body_value(&self.body1, 1, |b| b.slope, "slope", check::non_negative)?;
        let m2 = Self::body_value(&self.body2, 2, |b| b.slope, "slope", check::non_negative)?;
        let body_rough = s1.is_some() || s2.is_some();
        let body_slope = m1.is_some() || m2.is_some();
        if self.roughness.is_some() && body_rough {
            return Err(ParamError::Conflict(
                "roughness given both as the effective value (roughness) and per body: give one"
                    .into(),
            ));
        }
        if self.slope.is_some() && body_slope {
            return Err(ParamError::Conflict(
                "slope given both as the effective value (slope) and per body: give one".into(),
            ));
        }
        if require_roughness && !self.roughness_given() {
            return Err(ParamError::missing(
                "roughness",
                "the rough-contact models need the RMS roughness (0 for a smooth surface)",
            ));
        }
        let roughness = match self.roughness {
            Some(s) => check::non_negative("roughness", s)?,
            None => surface::effective_roughness(s1.unwrap_or(0.0), s2.unwrap_or(0.0)),
        };
        let slope = match self.slope {
            Some(m) => Some(m),
            None if body_slope || body_rough => {
                surface::combine_slopes((s1.unwrap_or(0.0), m1), (s2.unwrap_or(0.0), m2))?
            }
            None => None,
        };
        EquivalentContact::new(modulus, radius, roughness, slope)
    }

    /// The microhardness, if given: constant `hardness`, or `vickers_c1` with `vickers_c2`.
    pub fn microhardness(&self) -> Result<Option<Microhardness>, ParamError> {
        match (self.hardness, self.vickers_c1, self.vickers_c2) {
            (Some(_), Some(_), _) | (Some(_), _, Some(_)) => Err(ParamError::Conflict(
                "hardness given twice: give either a constant hardness or the Vickers \
                 coefficients vickers_c1 and vickers_c2, not both"
                    .into(),
            )),
            (Some(h), None, None) => Microhardness::constant(h).map(Some),
            (None, Some(c1), Some(c2)) => Microhardness::vickers(c1, c2).map(Some),
            (None, Some(_), None) => Err(ParamError::missing(
                "vickers_c2",
                "the Vickers correlation needs both vickers_c1 and vickers_c2",
            )),
            (None, None, Some(_)) => Err(ParamError::missing(
                "vickers_c1",
                "the Vickers correlation needs both vickers_c1 and vickers_c2",
            )),
            (None, None, None) => Ok(None),
        }
    }

    /// The microhardness, required.
    pub fn required_microhardness(&self) -> Result<Microhardness, ParamError> {
        self.microhardness()?.ok_or_else(|| {
            ParamError::missing(
                "hardness",
                "the plastic model needs the microhardness: a constant hardness or the \
                 Vickers coefficients vickers_c1 and vickers_c2",
            )
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn table1() -> CaseSpec {
        let mut c = CaseSpec::default();
        for (k, v) in [
            ("load", 50.0),
            ("radius", 0.025),
            ("roughness", 1.41e-6),
            ("slope", 0.107),
            ("modulus", 112.1e9),
            ("vickers_c1", 6.27e9),
            ("vickers_c2", -0.15),
        ] {
            c.set(k, v).unwrap();
        }
        c
    }

    #[test]
    fn every_key_has_a_slot() {
        let mut c = CaseSpec::default();
        for (i, (k, _)) in KEYS.iter().enumerate() {
            c.set(k, i as f64).unwrap();
            assert_eq!(c.get(k), Some(i as f64), "{k}");
        }
        assert!(c.set("bogus", 1.0).is_err());
        assert!(c.set("body3.radius", 1.0).is_err());
        assert_eq!(quantity_of("body2.radius"), Some(Quantity::Length));
    }

    #[test]
    fn table1_resolves() {
        let c = table1();
        let contact = c.contact(true).unwrap();
        assert_relative_eq!(contact.radius(), 0.025, max_relative = 1e-15);
        assert_relative_eq!(c.load().unwrap(), 50.0, max_relative = 1e-15);
        assert!(matches!(
            c.microhardness().unwrap(),
            Some(Microhardness::Vickers(_))
        ));
    }

    #[test]
    fn per_body_resolves_like_effective() {
        let mut c = CaseSpec::default();
        for (k, v) in [
            ("load", 50.0),
            ("body1.modulus", 224.2e9),
            ("body1.poisson", 0.0),
            ("body2.modulus", 224.2e9),
            ("body2.poisson", 0.0),
            ("body1.radius", 0.05),
            ("body2.radius", 0.05),
            ("body1.roughness", 1e-6),
            ("body2.roughness", 1e-6),
            ("body1.slope", 0.06),
            ("body2.slope", 0.08),
        ] {
            c.set(k, v).unwrap();
        }
        let contact = c.contact(true).unwrap();
        assert_relative_eq!(contact.modulus(), 112.1e9, max_relative = 1e-14);
        assert_relative_eq!(contact.radius(), 0.025, max_relative = 1e-14);
        assert_relative_eq!(
            contact.roughness(),
            2f64.sqrt() * 1e-6,
            max_relative = 1e-14
        );
        assert_relative_eq!(contact.slope(), 0.1, max_relative = 1e-14);
    }

    #[test]
    fn flatness_gives_radius_eq31() {
        let mut c = CaseSpec::default();
        c.set("body_radius", 0.0125).unwrap();
        c.set("out_of_flatness", 5e-6).unwrap();
        // rho = b^2 / (2 delta) = 1.5625e-4 / 1e-5 = 15.625 m
        assert_relative_eq!(c.effective_radius().unwrap(), 15.625, max_relative = 1e-14);
        c.set("radius", 1.0).unwrap();
        assert!(c.effective_radius().is_err());
    }

    #[test]
    fn conflicts_and_missing() {
        let mut c = table1();
        c.set("hardness", 3e9).unwrap();
        assert!(c
            .microhardness()
            .unwrap_err()
            .to_string()
            .contains("hardness given twice"));
        let mut c = table1();
        c.vickers_c2 = None;
        assert!(c
            .microhardness()
            .unwrap_err()
            .to_string()
            .contains("vickers_c2 is missing"));
        let mut c = table1();
        c.set("body1.modulus", 1e9).unwrap();
        assert!(c
            .contact(true)
            .unwrap_err()
            .to_string()
            .contains("modulus given both"));
        let mut c = table1();
        c.set("body2.roughness", 1e-6).unwrap();
        assert!(c
            .contact(true)
            .unwrap_err()
            .to_string()
            .contains("roughness given both"));
        let mut c = table1();
        c.roughness = None;
        assert!(c
            .contact(true)
            .unwrap_err()
            .to_string()
            .contains("roughness is missing"));
        assert!(c.contact(false).is_ok());
        let mut c = table1();
        c.load = None;
        assert!(c.load().is_err());
        let mut c = table1();
        c.load = Some(-1.0);
        assert_eq!(
            c.load().unwrap_err().to_string(),
            "load = -1: must be finite and > 0"
        );
        let mut c = table1();
        c.modulus = None;
        c.body1.modulus = Some(-5.0);
        c.body1.poisson = Some(0.3);
        c.body2.modulus = Some(5e9);
        c.body2.poisson = Some(0.3);
        let e = c.contact(true).unwrap_err().to_string();
        assert!(e.starts_with("body1.modulus = -5"), "{e}");
        c.body1.modulus = Some(5e9);
        c.body2.poisson = Some(0.7);
        let e = c.contact(true).unwrap_err().to_string();
        assert!(
            e.starts_with("body2.poisson = 0.7: must be finite and in (-1, 0.5]"),
            "{e}"
        );
    }

    #[test]
    fn merge_overrides_and_replaces_hardness() {
        let base = table1();
        let mut over = CaseSpec::default();
        over.set("load", 100.0).unwrap();
        over.set("hardness", 3e9).unwrap();
        let m = base.merged_with(&over);
        assert_eq!(m.load, Some(100.0));
        assert_eq!(m.vickers_c1, None);
        assert!(matches!(
            m.microhardness().unwrap(),
            Some(Microhardness::Constant(_))
        ));
        assert_eq!(m.radius, Some(0.025));
    }
}

/// Reads one user value for `key`: a number in SI, a number with a unit suffix of the
/// key's kind (`"25mm"`), or `"flat"` / `"inf"` for a radius of curvature.
pub fn parse_value(key: &str, text: &str) -> Result<f64, String> {
    let kind = quantity_of(key).ok_or_else(|| {
        format!(
            "unknown parameter '{key}'; known: {}",
            KEYS.iter().map(|(k, _)| *k).collect::<Vec<_>>().join(", ")
        )
    })?;
    if (key == "body1.radius" || key == "body2.radius") && text.trim().eq_ignore_ascii_case("flat")
    {
        return Ok(f64::INFINITY);
    }
    crate::units::parse(text, kind).map_err(|e| e.to_string())
}

#[cfg(test)]
mod parse_tests {
    use super::*;

    #[test]
    fn values_by_key() {
        assert_eq!(parse_value("radius", "25mm"), Ok(0.025));
        assert_eq!(parse_value("body2.radius", "flat"), Ok(f64::INFINITY));
        assert!(parse_value("radius", "flat").is_err());
        assert!(parse_value("load", "25mm")
            .unwrap_err()
            .contains("is a unit of a length"));
        assert!(parse_value("nonsense", "1")
            .unwrap_err()
            .contains("unknown parameter"));
    }
}

impl CaseSpec {
    /// The effective conductivity k_s (W/(m K)): given, or the harmonic mean of the two
    /// bodies' conductivities; not both.
    pub fn effective_conductivity(&self) -> Result<f64, ParamError> {
        let (k1, k2) = (self.body1.conductivity, self.body2.conductivity);
        match (self.conductivity, k1, k2) {
            (Some(_), Some(_), _) | (Some(_), _, Some(_)) => Err(ParamError::Conflict(
                "conductivity given both as the effective value and per body: give one".into(),
            )),
            (Some(k), None, None) => check::positive("conductivity", k),
            (None, Some(k1), Some(k2)) => crate::thermal::harmonic_conductivity(k1, k2),
            (None, Some(_), None) => Err(ParamError::missing("body2.conductivity", "per-body conductivities need both bodies")),
            (None, None, Some(_)) => Err(ParamError::missing("body1.conductivity", "per-body conductivities need both bodies")),
            (None, None, None) => Err(ParamError::missing(
                "conductivity",
                "the thermal model needs the effective conductivity k_s or both bodies' conductivities",
            )),
        }
    }

    /// The body radius b_L (m), if given (> 0).
    pub fn body_radius(&self) -> Result<Option<f64>, ParamError> {
        self.body_radius
            .map(|b| check::positive("body_radius", b))
            .transpose()
    }
}

/// Which asperity model a case is solved with.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Asperities {
    /// Plastic microcontacts (the paper's model): needs the microhardness.
    #[default]
    Plastic,
    /// Elastic summits (Greenwood and Tripp): needs summit_radius and summit_density.
    Elastic,
}

impl CaseSpec {
    /// The full model's problem for this case and asperity model. The plastic model needs
    /// a microhardness and refuses summit parameters; the elastic model needs
    /// `summit_radius` and `summit_density` and refuses a hardness. A smooth surface
    /// (roughness 0) needs neither (its answer is Hertz's).
    pub fn problem(&self, asperities: Asperities) -> Result<crate::solver::Problem, ParamError> {
        use crate::solver::Problem;
        let contact = self.contact(true)?;
        let load = self.load()?;
        let summits = self.summit_radius.is_some() || self.summit_density.is_some();
        match asperities {
            Asperities::Plastic => {
                if summits {
                    return Err(ParamError::Conflict(
                        "summit_radius and summit_density belong to the elastic model \
                         (--asperity-model elastic); the plastic model uses the microhardness"
                            .into(),
                    ));
                }
                match self.microhardness()? {
                    Some(h) => Problem::plastic(contact, load, h),
                    None => Problem::smooth(contact, load),
                }
            }
            Asperities::Elastic => {
                if self.microhardness()?.is_some() {
                    return Err(ParamError::Conflict(
                        "a microhardness belongs to the plastic model; the elastic model \
                         (Greenwood-Tripp) uses summit_radius and summit_density"
                            .into(),
                    ));
                }
                if contact.roughness() == 0.0 && !summits {
                    return Problem::smooth(contact, load);
                }
                let why = "the elastic model needs the summit radius and the summit density";
                let beta = self
                    .summit_radius
                    .ok_or_else(|| ParamError::missing("summit_radius", why))?;
                let eta = self
                    .summit_density
                    .ok_or_else(|| ParamError::missing("summit_density", why))?;
                Problem::elastic(contact, load, beta, eta)
            }
        }
    }
}

impl CaseSpec {
    /// Options of the approximate model for this case: the paper's correlations with the
    /// given a_L correlation, or (`improved`) the improved correlation at the case's
    /// microhardness (a Vickers law's value at lambda = 0, see
    /// [`Microhardness::representative`]).
    pub fn approx_options(
        &self,
        radius_correlation: crate::correlations::RadiusCorrelation,
        improved: bool,
    ) -> Result<crate::correlations::ApproxOptions, ParamError> {
        use crate::correlations::{ApproxOptions, CorrelationSet};
        let correlations = if improved {
            let contact = self.contact(true)?;
            let h = self.microhardness()?.ok_or_else(|| {
                ParamError::missing(
                    "hardness",
                    "the improved correlation needs the microhardness (hardness or vickers_c1, vickers_c2)",
                )
            })?;
            CorrelationSet::Improved {
                hardness: h.representative(contact.roughness(), contact.slope()),
            }
        } else {
            CorrelationSet::Paper
        };
        Ok(ApproxOptions {
            radius_correlation,
            correlations,
        })
    }

    /// The approximate model (Eqs. 17-32) for this case, with the body radius if given and
    /// a warning when the paper's correlations are used at an E'/H_mic outside the range
    /// where they were checked.
    pub fn approximate(
        &self,
        options: &crate::correlations::ApproxOptions,
    ) -> Result<crate::correlations::ApproxSolution, ParamError> {
        let contact = self.contact(true)?;
        let mut s = crate::correlations::approximate_with(
            &contact,
            self.load()?,
            self.body_radius()?,
            options,
        )?;
        if options.correlations == crate::correlations::CorrelationSet::Paper {
            if let Some(h) = self.microhardness()? {
                let eh = contact.modulus() / h.representative(contact.roughness(), contact.slope());
                s.warnings.extend(crate::correlations::hardness_warning(eh));
            }
        }
        Ok(s)
    }
}
