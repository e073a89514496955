//! Conforming (flat-flat) rough joints: the flat limit of the paper's model.
//!
//! Two nominally flat rough surfaces under a nominal pressure `P = F / A_a` (uniform: no
//! curvature, so no macrocontact), with the microcontacts of Cooper, Mikic and Yovanovich
//! (CMY, paper Eq. 2) everywhere at the same mean-plane separation `Y`, `lambda = Y /
//! (sqrt(2) sigma)`:
//!
//! * `A_r / A_a = erfc(lambda) / 2 = P / H_mic` (Eqs. 2, 15)
//! * `a_s = sqrt(8/pi) (sigma/m) exp(lambda^2) erfc(lambda)`,
//!   `n_s = (1/16) (m/sigma)^2 exp(-2 lambda^2) / erfc(lambda)` (Eq. 2)
//!
//! **Microhardness** ([`HardnessMethod`]):
//!
//! * `implicit` (default): the Vickers correlation (Eq. 3) with `d_v = sqrt(2 pi) a_s`
//!   (Eq. 10) and `a_s(lambda)` (Eq. 11), solved together with `P = H_mic(lambda)
//!   erfc(lambda) / 2` for `lambda`: exactly the full model's local law, so that the flat
//!   limit of the sphere-flat model is this model (see [`crate::mechanics::micro::plastic`]).
//! * `explicit`: Song and Yovanovich's approximation [Song and Yovanovich 1988]:
//!   `P/H_c = [P / (c1 (1.62 sigma'/m)^c2)]^(1/(1 + 0.071 c2))`, `sigma' = sigma / 1 um`.
//!   Its error against the implicit solution is measured in the tests: within 6 % (5.7 %
//!   at worst, at c2 = -0.35) over c2 from -0.35 to 0, P/c1 from 1e-6 to 1e-2 and
//!   sigma/m from 5 to 50 um.
//!
//! A constant microhardness needs neither: `P / H_mic` directly.
//!
//! **Conductance** of the microcontacts per unit apparent area: the CMY correlation
//! `h_c = 1.25 k_s (m/sigma) (P/H_mic)^0.95` [Yovanovich 1982] or the exact CMY expression
//! in `lambda` [CMY 1969] ([`ConductanceLaw`]).
//!
//! **Elastic microcontacts** (Mikic 1974), for smooth, hard surfaces:
//! `h_c = 1.54 k_s (m/sigma) (sqrt(2) P / (E' m))^0.94`, with Mikic's plasticity index
//! `gamma = H_mic / (E' m)`: `gamma >= 3` elastic, `gamma <= 0.33` plastic, between the
//! two the mode is ambiguous and both conductances are reported. The constants are as the
//! Waterloo group reports them [Bahrami 2005 review; Yovanovich 2005]; Mikic's own paper
//! was not available to this project (see `docs/conforming.md`).

use crate::mechanics::micro::conductance::Conductance as _;
use schemars::JsonSchema;
use serde::Serialize;

use crate::mechanics::hardness::{Microhardness, VICKERS_REFERENCE_DIAGONAL};
use crate::mechanics::micro::plastic::{self, PlasticLaw};
use crate::mechanics::micro::MicrocontactLaw;
use crate::roots;
use roughcontact_core::check;
use roughcontact_core::choices::ConductanceLaw;
use roughcontact_core::error::{ParamError, SolveError};
use roughcontact_core::message::Message;
use roughcontact_core::params::Param;
use roughcontact_core::{Metre, Pascal};

pub use roughcontact_core::choices::HardnessMethod;

/// Mikic's deformation mode of the asperities from the plasticity index.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Deformation {
    /// `gamma <= 0.33`.
    Plastic,
    /// `0.33 < gamma < 3`: both models are reported.
    Ambiguous,
    /// `gamma >= 3`.
    Elastic,
}

/// Mikic's plasticity-index limits.
pub const PLASTIC_BELOW: f64 = 0.33;
/// See [`PLASTIC_BELOW`].
pub const ELASTIC_ABOVE: f64 = 3.0;

/// Mikic's plasticity index `gamma = H_mic / (E' m)` and the mode it indicates.
pub fn plasticity_index(microhardness: Pascal, modulus: Pascal, slope: f64) -> (f64, Deformation) {
    let gamma = microhardness / (modulus * slope);
    let mode = if gamma <= PLASTIC_BELOW {
        Deformation::Plastic
    } else if gamma >= ELASTIC_ABOVE {
        Deformation::Elastic
    } else {
        Deformation::Ambiguous
    };
    (gamma, mode)
}

/// Song and Yovanovich's explicit `P / H_c` for nominal pressure `p` (Pa), Vickers `c1`
/// (Pa), `c2`, roughness `sigma` (m) and slope `m`.
pub fn explicit_pressure_ratio(
    p: Pascal,
    c1: Pascal,
    c2: f64,
    roughness: Metre,
    slope: f64,
) -> f64 {
    let sigma_prime = roughness / VICKERS_REFERENCE_DIAGONAL;
    (p / (c1 * (1.62 * sigma_prime / slope).powf(c2))).powf(1.0 / (1.0 + 0.071 * c2))
}

/// `lambda` with `erfc(lambda) = 2 x`, for `0 < x < 1` (Newton with a bisection guard).
pub fn lambda_for_area_ratio(x: f64) -> f64 {
    let target = 2.0 * x;
    roots::newton_bracketed(
        |l| {
            let f = plastic::erfc(l) - target;
            let df = -std::f64::consts::FRAC_2_SQRT_PI * (-l * l).exp();
            roots::NewtonStep {
                residual: f,
                step: f / df,
                root_above: f > 0.0,
            }
        },
        (-10.0, 27.0),
        0.0,
        0.0,
        roots::Tol::Mixed(1e-15),
        200,
    )
}

/// The microcontacts of a conforming joint at one nominal pressure.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, JsonSchema)]
pub struct ConformingState {
    /// Nominal contact pressure P, Pa.
    #[schemars(extend("x-unit" = "Pa"))]
    pub pressure: f64,
    /// Dimensionless mean-plane separation lambda = Y / (sqrt(2) sigma).
    pub lambda: f64,
    /// Mean-plane separation Y, m.
    #[schemars(extend("x-unit" = "m"))]
    pub separation: f64,
    /// A_r / A_a = P / H_mic.
    pub real_area_ratio: f64,
    /// Microcontacts per unit apparent area n_s, 1/m^2 (Eq. 2).
    #[schemars(extend("x-unit" = "1/m^2"))]
    pub microcontact_density: f64,
    /// Mean microcontact radius a_s, m (Eq. 2); none where the microcontacts have merged
    /// (A_r/A_a -> 1, where a_s grows without bound and overflows).
    #[schemars(extend("x-unit" = "m"))]
    pub microcontact_radius: Option<f64>,
    /// Microhardness H_mic (H_c), Pa.
    #[schemars(extend("x-unit" = "Pa"))]
    pub microhardness: f64,
}

impl ConformingState {
    fn at_lambda(
        pressure: f64,
        lambda: f64,
        roughness: Metre,
        slope: f64,
        microhardness: f64,
    ) -> Self {
        Self {
            pressure,
            lambda,
            separation: std::f64::consts::SQRT_2 * roughness * lambda,
            real_area_ratio: plastic::real_area_ratio(lambda),
            microcontact_density: plastic::microcontact_density(lambda, roughness, slope),
            microcontact_radius: Some(plastic::microcontact_radius(lambda, roughness, slope))
                .filter(|r| r.is_finite()),
            microhardness,
        }
    }
}

/// A conforming rough joint: the sum surface and its microhardness.
#[derive(Debug, Clone, PartialEq)]
pub struct Conforming {
    roughness: Metre,
    slope: f64,
    hardness: Microhardness,
    method: HardnessMethod,
    law: PlasticLaw,
}

impl Conforming {
    /// The joint of a sum surface with roughness `sigma` (m, > 0), slope `m` (> 0) and
    /// microhardness, with the hardness `method` for a Vickers law.
    pub fn new(
        roughness: Metre,
        slope: f64,
        hardness: Microhardness,
        method: HardnessMethod,
    ) -> Result<Self, ParamError> {
        let law = PlasticLaw::new(roughness, slope, hardness)?;
        Ok(Self {
            roughness,
            slope,
            hardness,
            method,
            law,
        })
    }

    /// The largest nominal pressure the surface can carry, Pa: `H_mic` for a constant
    /// microhardness (full contact), the maximum of `H_mic(lambda) erfc(lambda)/2` for the
    /// implicit Vickers law.
    pub fn pressure_limit(&self) -> Pascal {
        self.law.pressure_ceiling()
    }

    /// The microcontacts at nominal pressure `p` (Pa). `pressure` names the key the
    /// pressure came from in the message of a pressure the surface cannot carry.
    pub fn at_pressure(&self, p: Pascal, pressure: Param) -> Result<ConformingState, SolveError> {
        let p = check::positive(pressure, p)?;
        match (self.hardness, self.method) {
            (Microhardness::Vickers(v), HardnessMethod::Explicit) => {
                let ratio = explicit_pressure_ratio(p, v.c1(), v.c2(), self.roughness, self.slope);
                if ratio.is_nan() || ratio >= 1.0 {
                    return Err(self.too_high(p, pressure, Some(p / ratio)));
                }
                let lambda = lambda_for_area_ratio(ratio);
                Ok(ConformingState::at_lambda(
                    p,
                    lambda,
                    self.roughness,
                    self.slope,
                    p / ratio,
                ))
            }
            _ => {
                if p >= self.pressure_limit() {
                    return Err(self.too_high(p, pressure, None));
                }
                let lambda = self.implicit_lambda(p);
                let h = self.law.microhardness(lambda);
                Ok(ConformingState::at_lambda(
                    p,
                    lambda,
                    self.roughness,
                    self.slope,
                    h,
                ))
            }
        }
    }

    /// The root of `H_mic(lambda) erfc(lambda) / 2 = p` above the law's pressure maximum
    /// (bisection to 1e-14 in lambda; `P` falls monotonically there).
    fn implicit_lambda(&self, p: Pascal) -> f64 {
        let peak = self.law.peak_lambda();
        let lo = if peak.is_finite() { peak } else { -12.0 };
        roots::midpoint(roots::bisect(
            lo,
            30.0,
            |mid| self.law.pressure_lambda(mid).0 > p,
            roots::Tol::Width(1e-14),
            200,
        ))
    }

    fn too_high(&self, p: Pascal, pressure: Param, h: Option<Pascal>) -> SolveError {
        let limit = self.pressure_limit();
        let rule = match (self.hardness, h) {
            (Microhardness::Constant(h), _) => format!(
                "must be below the microhardness H_mic = {h:.4e} Pa (A_r/A_a = P/H_mic < 1)"
            ),
            (_, Some(h)) => format!(
                "must be below the contact microhardness H_c = {h:.4e} Pa of Song and \
                 Yovanovich's correlation (A_r/A_a = P/H_c < 1)"
            ),
            _ => format!(
                "must be below {limit:.4e} Pa, the most the Vickers law can carry \
                 (H_mic(lambda) erfc(lambda)/2 peaks at A_r/A_a = {:.3})",
                plastic::real_area_ratio(self.law.peak_lambda())
            ),
        };
        SolveError::Param(ParamError::invalid(pressure, p, Message::text(rule)))
    }

    /// The plastic microcontacts' conductance per unit apparent area, W/(m^2 K), at `state`
    /// for conductivity `k_s` (W/(m K)) and `law`.
    pub fn conductance(&self, state: &ConformingState, k_s: f64, law: ConductanceLaw) -> f64 {
        law.conductance(
            k_s,
            self.roughness,
            self.slope,
            state.pressure,
            state.microhardness,
            state.lambda,
        )
    }
}

/// A flat-flat joint whose microcontacts are a summit law's (Greenwood-Williamson
/// statistics: the elastic-plastic summits of [`crate::mechanics::micro::elastoplastic`]): the
/// separation `d` of the flat from the summits' mean plane (the surface's own: the
/// summits' heights have the surface's sigma, Greenwood and Tripp's choice) where the
/// law's pressure is the nominal one, and the microcontacts there.
#[derive(Debug, Clone, PartialEq)]
pub struct SummitJoint {
    /// The microcontacts at the nominal pressure; `microhardness` is the mean pressure on
    /// the spots, `P A_a / A_r` (what `A_r/A_a = P/H_mic` makes it for summits), `lambda`
    /// the separation over `sqrt(2) sigma`.
    pub state: ConformingState,
    /// The spots by regime (`None` for a law of one regime).
    pub regimes: Option<crate::mechanics::micro::Regimes>,
}

/// The joint of `law`'s summits (on a surface of roughness `roughness`, m) at nominal
/// pressure `p` (Pa); `pressure` names the key the pressure came from.
///
/// The law's pressure falls monotonically with the separation; the root is bracketed
/// between `12 sigma` (no summit touches beyond the tables' reach) and a separation found
/// by stepping down by `sigma`, doubling, at most 60 times (a pressure the summits cannot
/// carry within `-2^60 sigma` is refused), then bisected to `1e-13 (|lo| + |hi| +
/// sigma)`.
pub fn summit_joint(
    law: &dyn MicrocontactLaw,
    roughness: Metre,
    p: Pascal,
    pressure: Param,
) -> Result<SummitJoint, SolveError> {
    let p = check::positive(pressure, p)?;
    let sigma = check::positive(Param::Roughness, roughness)?;
    let hi = 12.0 * sigma;
    let floor = law.min_separation();
    let mut step = sigma;
    let mut lo: f64 = 0.0;
    let mut found = false;
    for _ in 0..60 {
        let at = lo.max(floor);
        if law.pressure(at).0 > p {
            lo = at;
            found = true;
            break;
        }
        if at <= floor {
            break;
        }
        lo -= step;
        step *= 2.0;
    }
    if !found {
        return Err(ParamError::invalid(
            pressure,
            p,
            "is more than the summits can carry (the flat would pass through the surface)",
        )
        .into());
    }
    let d = roots::midpoint(roots::bisect(
        lo,
        hi,
        |x| law.pressure(x).0 > p,
        roots::Tol::Span(1e-13, sigma),
        200,
    ));
    let m = law.microcontacts(d);
    // more real than apparent area: the summits cannot carry the pressure on separate
    // microcontacts (a yield strength far below the pressure); the plastic law refuses the
    // same case, and so does this one, naming the pressure and the area it would need
    if m.real_area_ratio.is_nan() || m.real_area_ratio >= 1.0 {
        return Err(ParamError::invalid(
            pressure,
            p,
            format!(
                "is more than the summits can carry on separate microcontacts: A_r/A_a would be \
                 {:.3e} (more real than apparent area; the law's yield strength or hardness is \
                 far below the pressure)",
                m.real_area_ratio
            ),
        )
        .into());
    }
    let regimes = law.regimes(d).and_then(|r| {
        Some(crate::mechanics::micro::Regimes {
            contacts: crate::mechanics::micro::RegimeShares::of(r.contacts)?,
            load: crate::mechanics::micro::RegimeShares::of(r.pressure)?,
        })
    });
    Ok(SummitJoint {
        state: ConformingState {
            pressure: p,
            lambda: d / (std::f64::consts::SQRT_2 * sigma),
            separation: d,
            real_area_ratio: m.real_area_ratio,
            microcontact_density: m.density,
            microcontact_radius: m.mean_radius.filter(|r| r.is_finite()),
            microhardness: p / m.real_area_ratio,
        },
        regimes,
    })
}

/// Mikic's (1974) elastic conductance per unit apparent area, W/(m^2 K):
/// `1.54 k_s (m/sigma) (sqrt(2) P / (E' m))^0.94`.
pub fn mikic_elastic_conductance(
    k_s: f64,
    roughness: Metre,
    slope: f64,
    p: Pascal,
    modulus: Pascal,
) -> f64 {
    1.54 * k_s * (slope / roughness) * (std::f64::consts::SQRT_2 * p / (modulus * slope)).powf(0.94)
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn cmy_relations_by_hand() {
        // Constant H = 3 GPa, P = 3 MPa: A_r/A_a = 1e-3, erfc(lambda) = 2e-3,
        // lambda = 2.185_124_219 (erfc^-1(0.002), by bisection on math.erfc).
        let c = Conforming::new(
            1e-6,
            0.1,
            Microhardness::constant(3e9).unwrap(),
            HardnessMethod::Implicit,
        )
        .unwrap();
        let s = c.at_pressure(3e6, Param::Pressure).unwrap();
        assert_relative_eq!(s.real_area_ratio, 1e-3, max_relative = 1e-12);
        assert_relative_eq!(s.lambda, 2.185_124_219, max_relative = 1e-9);
        assert_relative_eq!(
            s.separation,
            2f64.sqrt() * 1e-6 * s.lambda,
            max_relative = 1e-15
        );
        // n_s pi a_s^2 = A_r/A_a (Eq. 2 is consistent).
        let area =
            s.microcontact_density * std::f64::consts::PI * s.microcontact_radius.unwrap().powi(2);
        assert_relative_eq!(area, 1e-3, max_relative = 1e-12);
        // a_s = sqrt(8/pi) (sigma/m) exp(l^2) erfc(l) (Eq. 2).
        let l = s.lambda;
        let a_s = (8.0 / std::f64::consts::PI).sqrt() * 1e-5 * (l * l).exp() * 2e-3;
        assert_relative_eq!(s.microcontact_radius.unwrap(), a_s, max_relative = 1e-9);
        // h_c by the correlation: 1.25 * 20 * 1e5 * 1e-3^0.95
        let h = c.conductance(&s, 20.0, ConductanceLaw::Correlation);
        assert_relative_eq!(
            h,
            1.25 * 20.0 * 1e5 * 1e-3f64.powf(0.95),
            max_relative = 1e-12
        );
    }

    #[test]
    fn implicit_hardness_is_the_root_of_the_vickers_law() {
        // Direct root of P = c1 (4 sigma/(m d0) erfcx(l))^c2 erfc(l)/2, by bisection on a
        // fresh expression (Eqs. 3, 10, 11).
        let (sigma, m, c1, c2) = (1.2e-6, 0.09, 5.0e9, -0.25);
        let direct = |l: f64| {
            c1 * (4.0 * sigma / (m * 1e-6) * plastic::erfcx(l)).powf(c2) * plastic::erfc(l) / 2.0
        };
        let c = Conforming::new(
            sigma,
            m,
            Microhardness::vickers(c1, c2).unwrap(),
            HardnessMethod::Implicit,
        )
        .unwrap();
        for p in [1e5, 1e6, 1e7, 1e8] {
            let s = c.at_pressure(p, Param::Pressure).unwrap();
            assert_relative_eq!(direct(s.lambda), p, max_relative = 1e-10);
            assert_relative_eq!(s.real_area_ratio, p / s.microhardness, max_relative = 1e-10);
        }
        assert!(c
            .at_pressure(10.0 * c.pressure_limit(), Param::Pressure)
            .is_err());
    }

    #[test]
    fn explicit_form_against_the_implicit_solution() {
        // Over the users' range c2 in [-0.35, 0], P/c1 in [1e-6, 1e-2] (sigma/m from 5 to
        // 50 um): the explicit H_c against the implicit H_mic.
        let mut worst: f64 = 0.0;
        for i in 0..=7 {
            let c2 = -0.35 * i as f64 / 7.0;
            for sm in [5e-6, 1.5e-5, 5e-5] {
                let (sigma, m) = (sm * 0.1, 0.1);
                let h = Microhardness::vickers(5e9, c2).unwrap();
                let imp = Conforming::new(sigma, m, h, HardnessMethod::Implicit).unwrap();
                let exp = Conforming::new(sigma, m, h, HardnessMethod::Explicit).unwrap();
                for k in 0..=8 {
                    let p = 5e9 * 10f64.powf(-6.0 + 0.5 * k as f64);
                    let (Ok(a), Ok(b)) = (
                        imp.at_pressure(p, Param::Pressure),
                        exp.at_pressure(p, Param::Pressure),
                    ) else {
                        continue;
                    };
                    let e = (b.microhardness / a.microhardness - 1.0).abs();
                    if e > worst {
                        worst = e;
                        println!(
                            "c2 {c2:.3} sigma/m {sm:e} P/c1 {:.1e}: {:.2} %",
                            p / 5e9,
                            100.0 * e
                        );
                    }
                }
            }
        }
        println!(
            "explicit vs implicit microhardness: worst {:.2} %",
            100.0 * worst
        );
        // Measured 5.7 % (at c2 = -0.35, the steepest size effect); the documented bound
        // (docs/conforming.md) is 6 %.
        assert!(worst < 0.06, "{worst}");
    }

    #[test]
    fn plasticity_index_and_mikic() {
        assert_eq!(plasticity_index(1e10, 100e9, 0.1).1, Deformation::Ambiguous);
        assert_eq!(plasticity_index(1e9, 100e9, 0.1).1, Deformation::Plastic);
        assert_eq!(plasticity_index(40e9, 100e9, 0.1).1, Deformation::Elastic);
        // m = 0.1: 1.54 (m/sigma) (sqrt(2)/m)^0.94 (P/E')^0.94 = 1.864 / sigma (P/E')^0.94
        let h = mikic_elastic_conductance(1.0, 1e-6, 0.1, 1e7, 1e11);
        assert_relative_eq!(
            h,
            1.54 * 0.1 * (2f64.sqrt() / 0.1).powf(0.94) * 1e-4f64.powf(0.94) / 1e-6,
            max_relative = 1e-12
        );
    }

    #[test]
    fn erfc_inverse() {
        for x in [1e-12, 1e-6, 1e-3, 0.1, 0.25, 0.49, 0.7, 0.99] {
            let l = lambda_for_area_ratio(x);
            assert_relative_eq!(plastic::erfc(l) / 2.0, x, max_relative = 1e-12);
        }
    }
}
