//! The approximate model: general pressure profile, correlations, finite bodies and the
//! flat-surface criterion (paper, Eqs. 17-32).
//!
//! * General profile, Eq. (17): `P(xi) = P0 (1 - xi^2)^gamma`, `xi = r / a_L`, with
//!   `gamma = 1.5 P0' a_L'^2 - 1` from the force balance (Eqs. 18, 19).
//! * `P0' = P0/P0_Hz` by Eq. (24); `a_L' = a_L/a_Hz` by Eq. (26) (default) or Eq. (25).
//!   Fitted by the paper for `0 <= alpha <= 100`, `50 <= tau <= 80000`, RMS error under
//!   8 %; outside that range the result comes with a warning.
//! * Finite bodies of radius `b_L`: above the critical load `F_c` the macrocontact
//!   fills the body and a uniform (Winkler) increment is added, Eq. (27).
//!   `F_c` by Eq. (29) uses the approximation Eq. (28), `a_L' = 1.5 sqrt(alpha + 0.45)`.
//! * Flat surfaces: `b_L^2 / (sigma rho) <= 2.25` (Eq. 30), or with Eq. (31)
//!   `rho = b_L^2 / (2 delta)`, `delta / sigma <= 1.125` (Eq. 32, printed as 1.12).
//!
//! **Which a_L correlation is the default.** Eq. (26) is the paper's direct fit in
//! `(alpha, tau)` and the one the companion thermal model (Part 2) and the thesis tables
//! use, so it is the default; Eq. (25) (from `P0'`) is selectable. Both tend to 1 as
//! `alpha -> 0`. Their measured errors against the full model are in the README.
//!
//! **Eq. (29) and continuity.** Eq. (29) follows from Eq. (28) with `a_L = b_L` only
//! after dropping a factor: Eq. (28) gives `a_Hz^2 = (b_L^2 - 2.25 sigma rho) / 1.0125`,
//! so Eq. (29) is low by `1.0125^1.5 - 1 = 1.9 %`, on top of the difference between Eq. (28)
//! and the correlation used for `a_L`. For the pressure to be continuous at `F_c`, the
//! regime switches at the load where the *chosen* `a_L` correlation reaches `b_L`
//! ([`critical_load`]); Eq. (29) is reported beside it ([`critical_load_eq29`]).

use std::f64::consts::PI;

use schemars::JsonSchema;
use serde::Serialize;

use crate::mechanics::hertz::HertzContact;
use crate::mechanics::nondim;
use crate::surfaces::surface::EquivalentContact;
use roughcontact_core::check;
use roughcontact_core::diagnostics::Diagnostic;
use roughcontact_core::error::ParamError;
use roughcontact_core::params::Param;
use roughcontact_core::{Metre, Newton, Pascal};

pub mod improved;

/// Validity range of Eqs. (24)-(26) stated by the paper: `0 <= alpha <= 100`.
pub const ALPHA_RANGE: (f64, f64) = (0.0, 100.0);
/// Validity range of Eqs. (24)-(26) stated by the paper: `50 <= tau <= 80000`.
pub const TAU_RANGE: (f64, f64) = (50.0, 80_000.0);
/// Flat-surface criterion, Eq. (30): `b_L^2 / (sigma rho) <= 2.25`.
pub const FLAT_LIMIT: f64 = 2.25;

/// Dimensionless maximum pressure, Eq. (24): `P0' = P0 / P0_Hz = 1 / (1 + 1.37 alpha tau^-0.075)`.
///
/// ```
/// // Table 1: alpha = 0.8556, tau = 123.16 -> P0' = 0.55038
/// let p = roughcontact_model::mechanics::correlations::max_pressure_ratio(0.855_556, 123.164);
/// assert!((p - 0.55038).abs() < 1e-5);
/// ```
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

/// The large-radius approximation of the macrocontact radius, Eq. (28):
/// `a_L' = 1.5 sqrt(alpha + 0.45)`, used for the critical load (Eq. 29).
pub fn macrocontact_radius_ratio_large_radius(alpha: f64) -> f64 {
    1.5 * (alpha + 0.45).sqrt()
}

/// Exponent of the general pressure profile from the force balance, Eq. (19):
/// `gamma = 1.5 P0' a_L'^2 - 1`.
pub fn profile_exponent(max_pressure_ratio: f64, macrocontact_radius_ratio: f64) -> f64 {
    1.5 * max_pressure_ratio * macrocontact_radius_ratio.powi(2) - 1.0
}

/// The general pressure profile, Eq. (17): `P0 (1 - xi^2)^gamma` for `|xi| < 1`, else 0.
pub fn general_pressure(xi: f64, max_pressure: Pascal, gamma: f64) -> Pascal {
    if xi.abs() < 1.0 {
        max_pressure * (1.0 - xi * xi).powf(gamma)
    } else {
        0.0
    }
}

/// Radius of curvature from the maximum out-of-flatness, Eq. (31) (Clausing and Chao 1965):
/// `rho = b_L^2 / (2 delta)`, m, for a body of radius `b_L` (m) and out-of-flatness
/// `delta` (m).
pub fn radius_from_flatness(body_radius: Metre, out_of_flatness: Metre) -> Metre {
    body_radius * body_radius / (2.0 * out_of_flatness)
}

/// The paper's critical load, Eq. (29):
/// `F_c = (4 E' / 3 rho) [max(0, b_L^2 - 2.25 sigma rho)]^(3/2)`, N.
pub fn critical_load_eq29(
    modulus: Pascal,
    radius: Metre,
    roughness: Metre,
    body_radius: Metre,
) -> Newton {
    let d = (body_radius * body_radius - FLAT_LIMIT * roughness * radius).max(0.0);
    4.0 * modulus / (3.0 * radius) * d.powf(1.5)
}

pub use roughcontact_core::choices::RadiusCorrelation;

pub use roughcontact_core::choices::Correlation;

/// `a_L'` of each [`RadiusCorrelation`] (a trait, since the choice itself belongs to the
/// vocabulary, `roughcontact_core::choices`).
pub trait RadiusRatio {
    /// `a_L'` for `alpha`, `tau`.
    fn radius_ratio(self, alpha: f64, tau: f64) -> f64;
}

impl RadiusRatio for RadiusCorrelation {
    fn radius_ratio(self, alpha: f64, tau: f64) -> f64 {
        match self {
            Self::Eq26 => macrocontact_radius_ratio(alpha, tau),
            Self::Eq25 => macrocontact_radius_ratio_from_pressure(max_pressure_ratio(alpha, tau)),
        }
    }
}

/// Which correlations give `P0'` and `a_L'`.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum CorrelationSet {
    /// The paper's: Eq. (24) and Eq. (26) or (25) (default).
    #[default]
    Paper,
    /// The improved correlation in (alpha, H_mic/P0_Hz) ([`improved`]), for a constant
    /// microhardness (Pa).
    Improved {
        /// The (effective) microhardness, Pa.
        #[schemars(extend("x-unit" = "Pa"))]
        hardness: Pascal,
    },
}

/// Settings of the approximate model.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, JsonSchema)]
pub struct ApproxOptions {
    /// Correlation for a_L with the paper's set.
    pub radius_correlation: RadiusCorrelation,
    /// Correlation set.
    pub correlations: CorrelationSet,
}

impl ApproxOptions {
    /// The paper's correlations with the given a_L correlation.
    pub fn paper(radius_correlation: RadiusCorrelation) -> Self {
        Self {
            radius_correlation,
            correlations: CorrelationSet::Paper,
        }
    }

    /// `(P0', a_L')` at `alpha`, `tau` for a contact whose Hertz pressure is `p_hz` (Pa).
    pub fn ratios(&self, alpha: f64, tau: f64, p_hz: Pascal) -> (f64, f64) {
        match self.correlations {
            CorrelationSet::Paper => (
                max_pressure_ratio(alpha, tau),
                self.radius_correlation.radius_ratio(alpha, tau),
            ),
            CorrelationSet::Improved { hardness } => {
                let eta = hardness / p_hz;
                (
                    improved::max_pressure_ratio(alpha, eta),
                    improved::macrocontact_radius_ratio(alpha, eta),
                )
            }
        }
    }
}

/// `(alpha, tau, hertz)` of a contact under a load.
fn groups(
    contact: &EquivalentContact,
    load: Newton,
) -> Result<(f64, f64, HertzContact), ParamError> {
    let hz = HertzContact::new(contact.modulus(), contact.radius(), load)?;
    let alpha =
        nondim::roughness_parameter(contact.roughness(), contact.radius(), hz.contact_radius);
    let tau = nondim::geometric_parameter(contact.radius(), hz.contact_radius);
    Ok((alpha, tau, hz))
}

/// Macrocontact radius (m) of the half-space correlations at load `F`.
fn correlation_radius(
    contact: &EquivalentContact,
    load: Newton,
    options: &ApproxOptions,
) -> Result<Metre, ParamError> {
    let (alpha, tau, hz) = groups(contact, load)?;
    Ok(options.ratios(alpha, tau, hz.max_pressure).1 * hz.contact_radius)
}

/// The critical load (N) at which the chosen correlation's macrocontact radius reaches the
/// body radius `b_L` (the root of `a_L(F) = b_L`, by bisection in `ln F` to 1e-13), or 0
/// when the macrocontact already fills the body as `F -> 0` (flat surfaces). `a_L(F)`
/// increases with `F` for both correlations.
pub fn critical_load(
    contact: &EquivalentContact,
    body_radius: Metre,
    corr: RadiusCorrelation,
) -> Result<Newton, ParamError> {
    critical_load_with(contact, body_radius, &ApproxOptions::paper(corr))
}

/// [`critical_load`] for any correlation set.
pub fn critical_load_with(
    contact: &EquivalentContact,
    body_radius: Metre,
    options: &ApproxOptions,
) -> Result<Newton, ParamError> {
    let b = check::positive(Param::BodyRadius, body_radius)?;
    // The trial loads are internal: an extreme body radius must not be reported as a bad
    // load, so their errors name the body radius.
    let out_of_range = || {
        ParamError::invalid(
            Param::BodyRadius,
            b,
            "is too extreme for this contact: the critical load (Eq. 29) cannot be computed",
        )
    };
    let f_of = |f: f64| {
        correlation_radius(contact, f, options)
            .map(|a| a - b)
            .map_err(|_| out_of_range())
    };
    // Bracket in ln F around the Hertz load that gives a_Hz = b_L.
    let f_hertz = 4.0 * contact.modulus() * b.powi(3) / (3.0 * contact.radius());
    if !(f_hertz.is_finite() && f_hertz > 0.0) {
        return Err(out_of_range());
    }
    let (mut lo, mut hi) = (f_hertz.ln() - 2.0, f_hertz.ln() + 2.0);
    let mut guard = 0;
    while f_of(lo.exp())? > 0.0 {
        lo -= 4.0;
        guard += 1;
        if guard > 200 || lo.exp() < f64::MIN_POSITIVE * 1e10 {
            return Ok(0.0);
        }
    }
    while f_of(hi.exp())? < 0.0 {
        hi += 4.0;
        if !hi.exp().is_finite() {
            return Err(out_of_range());
        }
    }
    let bracket = crate::roots::try_bisect(
        lo,
        hi,
        |mid| Ok(f_of(mid.exp())? < 0.0),
        crate::roots::Tol::Width(1e-13),
        200,
    )?;
    Ok(crate::roots::midpoint(bracket).exp())
}

/// Contact regime of a finite body.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Regime {
    /// No body radius given: half-space contact.
    HalfSpace,
    /// `F < F_c`: the macrocontact is smaller than the body.
    BelowCriticalLoad,
    /// `F >= F_c`: elastic compression, `a_L = b_L` (Eq. 27, second line).
    ElasticCompression,
}

/// The flat-surface criterion for a finite body (Eqs. 30-32).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, JsonSchema)]
pub struct FlatnessCriterion {
    /// `b_L^2 / (sigma rho)` (Eq. 30).
    pub body_radius_squared_over_sigma_rho: f64,
    /// `delta / sigma` with `delta = b_L^2 / (2 rho)` (Eqs. 31, 32).
    pub out_of_flatness_over_roughness: f64,
    /// Whether the surface counts as flat: `b_L^2 / (sigma rho) <= 2.25`, equivalently
    /// `delta / sigma <= 1.125`.
    pub flat: bool,
}

impl FlatnessCriterion {
    /// The criterion for body radius `b_L`, roughness `sigma` and radius `rho` (m).
    pub fn new(body_radius: Metre, roughness: Metre, radius: Metre) -> Self {
        let ratio = body_radius * body_radius / (roughness * radius);
        let delta = body_radius * body_radius / (2.0 * radius);
        Self {
            body_radius_squared_over_sigma_rho: ratio,
            out_of_flatness_over_roughness: delta / roughness,
            flat: ratio <= FLAT_LIMIT,
        }
    }
}

/// Pressure profile of the approximate model.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema, Default)]
pub struct ApproxProfile {
    /// Radial position, m.
    #[schemars(extend("x-unit" = "m"))]
    pub r: Vec<Metre>,
    /// Pressure, Pa (Eq. 17 or Eq. 27).
    #[schemars(extend("x-unit" = "Pa"))]
    pub pressure: Vec<Pascal>,
}

/// Result of the approximate model.
#[derive(Debug, Clone, PartialEq)]
pub struct ApproxSolution {
    /// Maximum (central) pressure, Pa: `P0` below `F_c`, `P0c + (F - F_c)/(pi b_L^2)` above.
    pub max_pressure: Pascal,
    /// Macrocontact radius a_L, m (`b_L` above the critical load).
    pub macrocontact_radius: Metre,
    /// `P0 / P0_Hz`.
    pub max_pressure_ratio: f64,
    /// `a_L / a_Hz`.
    pub macrocontact_radius_ratio: f64,
    /// Exponent of the general profile (Eq. 19; `gamma_c` above the critical load).
    pub gamma: f64,
    /// Uniform (Winkler) part of the pressure above the critical load, Pa (Eq. 27).
    pub uniform_pressure: Pascal,
    /// Roughness parameter, Eq. (22).
    pub alpha: f64,
    /// Geometric parameter, Eq. (23).
    pub tau: f64,
    /// The Hertz solution of the same bodies and load.
    pub hertz: HertzContact,
    /// Correlation used for a_L (with the paper's set).
    pub radius_correlation: RadiusCorrelation,
    /// Correlation set.
    pub correlations: CorrelationSet,
    /// Body radius b_L, m, if given.
    pub body_radius: Option<Metre>,
    /// Critical load at which the chosen correlation's a_L reaches b_L, N (the regime switch).
    pub critical_load: Option<Newton>,
    /// The paper's closed form, Eq. (29), N.
    pub critical_load_eq29: Option<Newton>,
    /// Contact regime.
    pub regime: Regime,
    /// Flat-surface criterion (Eqs. 30-32), if a body radius is given.
    pub flatness: Option<FlatnessCriterion>,
    /// Where the inputs lie outside the correlations' stated range.
    pub diagnostics: Vec<Diagnostic>,
    /// Pressure profile on `[0, 1.5 a_L]` (201 points).
    pub profile: ApproxProfile,
}

impl ApproxSolution {
    /// Pressure at radius `r` (m), Eq. (17) or (27).
    pub fn pressure(&self, r: Metre) -> Pascal {
        let base = self.max_pressure - self.uniform_pressure;
        let xi = r / self.macrocontact_radius;
        let winkler = if xi.abs() < 1.0 {
            self.uniform_pressure
        } else {
            0.0
        };
        general_pressure(xi, base, self.gamma) + winkler
    }
}

/// Range of `E'/H_mic` over which the correlations were measured against the full model
/// (9 x 6 grid over the paper's alpha, tau range) with RMS errors under 8 % for Eqs. 24,
/// 25 and 26 alike; the paper neglects this parameter (its Fig. 11). Outside it the
/// errors grow: 11 % RMS for Eq. (24) at 3, 12 % at 100, 72 % at 300.
pub const CHECKED_MODULUS_TO_HARDNESS: (f64, f64) = (10.0, 50.0);

/// A warning when `E'/H_mic` lies outside [`CHECKED_MODULUS_TO_HARDNESS`].
pub fn hardness_warning(modulus_to_hardness: f64) -> Option<Diagnostic> {
    let (lo, hi) = CHECKED_MODULUS_TO_HARDNESS;
    (!(lo..=hi).contains(&modulus_to_hardness)).then_some(Diagnostic::ModulusToHardness {
        value: modulus_to_hardness,
        range: CHECKED_MODULUS_TO_HARDNESS,
    })
}

/// Warnings for `alpha`, `tau` outside the correlations' stated range.
pub fn range_warnings(alpha: f64, tau: f64) -> Vec<Diagnostic> {
    let mut w = Vec::new();
    if alpha > ALPHA_RANGE.1 {
        w.push(Diagnostic::OutsideFittedRange {
            group: "alpha",
            value: alpha,
            range: ALPHA_RANGE,
        });
    }
    if !(TAU_RANGE.0..=TAU_RANGE.1).contains(&tau) {
        w.push(Diagnostic::OutsideFittedRange {
            group: "tau",
            value: tau,
            range: TAU_RANGE,
        });
    }
    w
}

/// The approximate model for `contact` under `load` (N): Eqs. (17)-(26), and with a body
/// radius `b_L` (m) Eqs. (27)-(32).
///
/// ```
/// use roughcontact_model::mechanics::correlations::{approximate, RadiusCorrelation};
/// use roughcontact_model::EquivalentContact;
/// let c = EquivalentContact::new(112.1e9, 0.025, 1.41e-6, Some(0.107)).unwrap();
/// let s = approximate(&c, 50.0, None, RadiusCorrelation::Eq26).unwrap();
/// assert!((s.max_pressure_ratio - 0.55038).abs() < 1e-5);   // Eq. 24
/// assert!((s.macrocontact_radius_ratio - 1.76676).abs() < 1e-5); // Eq. 26
/// ```
pub fn approximate(
    contact: &EquivalentContact,
    load: Newton,
    body_radius: Option<Metre>,
    corr: RadiusCorrelation,
) -> Result<ApproxSolution, ParamError> {
    approximate_with(contact, load, body_radius, &ApproxOptions::paper(corr))
}

/// [`approximate`] with any correlation set ([`ApproxOptions`]).
pub fn approximate_with(
    contact: &EquivalentContact,
    load: Newton,
    body_radius: Option<Metre>,
    options: &ApproxOptions,
) -> Result<ApproxSolution, ParamError> {
    let corr = options.radius_correlation;
    let load = check::positive(Param::Load, load)?;
    if let CorrelationSet::Improved { hardness } = options.correlations {
        check::positive(Param::Hardness, hardness)?;
    }
    let body_radius = body_radius
        .map(|b| check::positive(Param::BodyRadius, b))
        .transpose()?;
    let (alpha, tau, hz) = groups(contact, load)?;
    let mut warnings = match options.correlations {
        CorrelationSet::Paper => range_warnings(alpha, tau),
        CorrelationSet::Improved { hardness } => {
            improved::range_warnings(alpha, hardness / hz.max_pressure)
        }
    };
    let (sigma, rho, e) = (contact.roughness(), contact.radius(), contact.modulus());

    let (mut p0_ratio, mut a_ratio) = options.ratios(alpha, tau, hz.max_pressure);
    let mut gamma = profile_exponent(p0_ratio, a_ratio);
    let mut max_pressure = p0_ratio * hz.max_pressure;
    let mut a_l = a_ratio * hz.contact_radius;
    let mut uniform = 0.0;
    let mut regime = Regime::HalfSpace;
    let (mut f_c, mut f_c29, mut flatness) = (None, None, None);
    if let Some(b) = body_radius {
        let fc = critical_load_with(contact, b, options)?;
        f_c = Some(fc);
        f_c29 = Some(critical_load_eq29(e, rho, sigma, b));
        let crit = if sigma > 0.0 {
            Some(FlatnessCriterion::new(b, sigma, rho))
        } else {
            None
        };
        flatness = crit;
        if let Some(c) = crit.filter(|c| c.flat) {
            warnings.push(Diagnostic::FlatSurface {
                ratio: c.body_radius_squared_over_sigma_rho,
                out_of_flatness_over_roughness: c.out_of_flatness_over_roughness,
            });
        }
        if load >= fc {
            // Eq. (27), second line: the critical profile plus a uniform increment.
            regime = Regime::ElasticCompression;
            let (p0c, gamma_c) = if fc > 0.0 {
                let (ac, tc, hzc) = groups(contact, fc)?;
                let p0c_ratio = options.ratios(ac, tc, hzc.max_pressure).0;
                let gc = profile_exponent(p0c_ratio, b / hzc.contact_radius);
                (p0c_ratio * hzc.max_pressure, gc)
            } else {
                (0.0, 0.0)
            };
            uniform = (load - fc) / (PI * b * b);
            max_pressure = p0c + uniform;
            gamma = gamma_c;
            a_l = b;
            p0_ratio = max_pressure / hz.max_pressure;
            a_ratio = b / hz.contact_radius;
        } else {
            regime = Regime::BelowCriticalLoad;
        }
    }
    let n = 201;
    let r_max = 1.5 * a_l;
    let mut solution = ApproxSolution {
        max_pressure,
        macrocontact_radius: a_l,
        max_pressure_ratio: p0_ratio,
        macrocontact_radius_ratio: a_ratio,
        gamma,
        uniform_pressure: uniform,
        alpha,
        tau,
        hertz: hz,
        radius_correlation: corr,
        correlations: options.correlations,
        body_radius,
        critical_load: f_c,
        critical_load_eq29: f_c29,
        regime,
        flatness,
        diagnostics: std::mem::take(&mut warnings),
        profile: ApproxProfile::default(),
    };
    let r: Vec<f64> = (0..n).map(|i| r_max * i as f64 / (n - 1) as f64).collect();
    let p = r.iter().map(|&x| solution.pressure(x)).collect();
    solution.profile = ApproxProfile { r, pressure: p };
    Ok(solution)
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn hertz_limit() {
        // alpha = 0: P0' = 1, a_L' = 1 (both correlations), gamma = 0.5: Eq. 17 is Eq. 16.
        for tau in [50.0, 1e3, 8e4] {
            assert_relative_eq!(max_pressure_ratio(0.0, tau), 1.0, max_relative = 1e-15);
            assert_relative_eq!(
                macrocontact_radius_ratio_from_pressure(1.0),
                1.0,
                max_relative = 1e-15
            );
            let a = macrocontact_radius_ratio(0.0, tau);
            // Eq. 26 at alpha = 0: 1.8 sqrt(0.31) tau^0 = 1.0022 (the paper's rounding).
            assert_relative_eq!(a, 1.8 * 0.31f64.sqrt(), max_relative = 1e-12);
            assert!((a - 1.0).abs() < 3e-3);
        }
        assert_relative_eq!(profile_exponent(1.0, 1.0), 0.5, max_relative = 1e-15);
        let c = EquivalentContact::new(112.1e9, 0.025, 0.0, None).unwrap();
        let s = approximate(&c, 50.0, None, RadiusCorrelation::Eq25).unwrap();
        assert_relative_eq!(s.gamma, 0.5, max_relative = 1e-14);
        for (r, p) in s.profile.r.iter().zip(&s.profile.pressure) {
            assert!((p - s.hertz.pressure(*r)).abs() < 1e-9 * s.hertz.max_pressure);
        }
    }

    #[test]
    fn general_profile_integrates_to_the_load() {
        // Eqs. 18-19: 2 pi int_0^a P0 (1 - (r/a)^2)^gamma r dr = pi a^2 P0 / (gamma + 1) = F
        // for gamma = 1.5 P0' a'^2 - 1, any P0', a' with gamma >= 0 (gamma in (-1, 0) puts a
        // finite part of the load within 1e-16 a of the edge; the correlations never give it,
        // see below). Quadrature in t = 1 - (r/a)^2 (r dr = -a^2 dt / 2), to 1e-12.
        let hz = HertzContact::new(112.1e9, 0.025, 50.0).unwrap();
        for p0r in [0.05, 0.3, 0.7, 1.0] {
            for ar in [1.0, 1.3, 2.5, 6.0] {
                let gamma = profile_exponent(p0r, ar);
                if gamma < 0.0 {
                    continue;
                }
                let (p0, a) = (p0r * hz.max_pressure, ar * hz.contact_radius);
                let f = quadrature::double_exponential::integrate(
                    |t: f64| PI * a * a * general_pressure((1.0 - t).max(0.0).sqrt(), p0, gamma),
                    0.0,
                    1.0,
                    1e-16,
                )
                .integral;
                assert_relative_eq!(f, 50.0, max_relative = 1e-12);
            }
        }
    }

    #[test]
    fn correlations_give_gamma_of_at_least_one_half_in_range() {
        for i in 0..=40 {
            let alpha = if i == 0 {
                0.0
            } else {
                10f64.powf(-3.0 + 5.0 * i as f64 / 40.0)
            };
            for j in 0..=10 {
                let tau = 50.0 * 1600f64.powf(j as f64 / 10.0);
                for corr in [RadiusCorrelation::Eq26, RadiusCorrelation::Eq25] {
                    let g = profile_exponent(
                        max_pressure_ratio(alpha, tau),
                        corr.radius_ratio(alpha, tau),
                    );
                    assert!(g >= 0.499, "{alpha} {tau} {corr:?}: {g}");
                }
            }
        }
    }

    #[test]
    fn flat_criteria_agree_through_eq31() {
        // Eq. 30 with rho = b^2/(2 delta) (Eq. 31): b^2/(sigma rho) = 2 delta/sigma, so the
        // limit 2.25 is delta/sigma = 1.125 (the paper prints 1.12).
        let (b, sigma) = (0.0125, 2e-6);
        for ds in [
            0.5,
            1.0,
            1.12,
            1.125 * (1.0 - 1e-9),
            1.125 * (1.0 + 1e-9),
            1.2,
            5.0,
        ] {
            let rho = radius_from_flatness(b, ds * sigma);
            let c = FlatnessCriterion::new(b, sigma, rho);
            assert_relative_eq!(c.out_of_flatness_over_roughness, ds, max_relative = 1e-12);
            assert_eq!(c.flat, ds <= 1.125, "{ds}");
            assert_relative_eq!(
                c.body_radius_squared_over_sigma_rho,
                2.0 * ds,
                max_relative = 1e-12
            );
        }
        // F_c = 0 exactly at the flat limit (Eq. 29 with Eq. 30).
        let rho = b * b / (2.25 * sigma);
        assert!(critical_load_eq29(112e9, rho, sigma, b).abs() < 1e-30);
    }
}
