//! [`ElastoplasticLaw`]: the summits on Greenwood-Williamson statistics, a
//! [`MicrocontactLaw`] of the full model.

use std::f64::consts::PI;
use std::sync::Arc;

use super::summit::*;
use super::table::*;
use crate::mechanics::micro::{MicrocontactLaw, MicrocontactState, RegimeDensities};
use roughcontact_core::check;
use roughcontact_core::error::ParamError;
use roughcontact_core::params::Param;
use roughcontact_core::{Metre, Pascal};

/// Elastic-plastic summits (Jackson and Green's, or Kogut and Etsion's) on
/// Greenwood-Williamson statistics.
#[derive(Debug, Clone)]
pub struct ElastoplasticLaw {
    roughness: Metre,
    summit: Summit,
    poisson: f64,
    summit_density: f64,
    /// `k = omega_c / sigma`.
    k: f64,
    table: Arc<Table>,
}

impl PartialEq for ElastoplasticLaw {
    fn eq(&self, other: &Self) -> bool {
        self.roughness == other.roughness
            && self.summit == other.summit
            && self.summit_density == other.summit_density
    }
}

impl ElastoplasticLaw {
    /// Jackson and Green's summits: roughness `sigma` (m), summit radius `beta` (m), summit
    /// density `eta` (1/m^2), effective modulus `E'` (Pa), Poisson's ratio `nu` and yield
    /// strength `S_y` (Pa) of the softer body.
    pub fn new(
        roughness: Metre,
        summit_radius: Metre,
        summit_density: f64,
        modulus: Pascal,
        poisson: f64,
        yield_strength: Pascal,
    ) -> Result<Self, ParamError> {
        Self::with_fit(
            Fit::JacksonGreen,
            roughness,
            summit_radius,
            summit_density,
            modulus,
            poisson,
            yield_strength,
        )
    }

    /// The summits of `fit`, the other inputs as [`ElastoplasticLaw::new`]'s.
    pub fn with_fit(
        fit: Fit,
        roughness: Metre,
        summit_radius: Metre,
        summit_density: f64,
        modulus: Pascal,
        poisson: f64,
        yield_strength: Pascal,
    ) -> Result<Self, ParamError> {
        let roughness = check::positive(Param::Roughness, roughness)?;
        let summit_density = check::positive(Param::SummitDensity, summit_density)?;
        let summit = Summit::with_fit(fit, modulus, summit_radius, poisson, yield_strength)?;
        let k = summit.critical_interference / roughness;
        if !(k.is_finite() && k > 0.0) {
            return Err(ParamError::invalid(
                Param::YieldStrength,
                yield_strength,
                "gives a critical interference that is not a finite multiple of the roughness",
            ));
        }
        Ok(Self {
            roughness,
            summit,
            poisson,
            summit_density,
            k,
            table: table(k, summit.shape()),
        })
    }

    /// The summit law.
    pub fn summit(&self) -> &Summit {
        &self.summit
    }

    /// `(G_P, G_D, G_A)` at `h` by adaptive double-exponential quadrature (slow: the
    /// reference of the tables' tests).
    pub fn integrals_by_quadrature(&self, h: f64) -> [f64; 3] {
        use quadrature::double_exponential::integrate;
        let shape = self.summit.shape();
        let k = self.k;
        let top = (-h).max(0.0) + 2.0 * REACH;
        let parts = |g: &dyn Fn(f64) -> f64| {
            let mut edges = vec![0.0];
            edges.extend(shape.fit.breaks().iter().map(|w| (w * k).min(top)));
            let peak = (-h).clamp(0.0, top);
            edges.push(peak);
            edges.push(top);
            edges.sort_by(f64::total_cmp);
            let sum = |tol: f64| {
                edges
                    .windows(2)
                    .filter(|w| w[1] > w[0])
                    .map(|w| integrate(g, w[0], w[1], tol).integral)
                    .sum::<f64>()
            };
            // a relative tolerance: the tail's values are far below any absolute one
            let rough = sum(1e-15);
            sum(1e-14 * rough.abs().max(f64::MIN_POSITIVE))
        };
        [
            parts(&|u| load_ratio(u / k, &shape) * phi(u + h)),
            parts(&|u| load_ratio(u / k, &shape) * (u + h) * phi(u + h)),
            parts(&|u| area_ratio(u / k, &shape) * phi(u + h)),
        ]
    }

    /// `(G_P, G_D, G_A)` at `h` as the law evaluates them.
    pub fn integrals(&self, h: f64) -> [f64; 3] {
        self.table.integrals(h)
    }
}

impl MicrocontactLaw for ElastoplasticLaw {
    fn pressure(&self, separation: Metre) -> (Pascal, f64) {
        let h = separation / self.roughness;
        let (gp, gd) = self.table.pressure_pair(h);
        let scale = self.summit_density * self.summit.critical_load;
        (scale * gp, -scale * gd / self.roughness)
    }

    fn microcontacts(&self, separation: Metre) -> MicrocontactState {
        let h = separation / self.roughness;
        let [_, _, ga] = self.table.integrals_only(h, [false, false, true]);
        let ratio = self.summit_density
            * PI
            * self.summit.summit_radius
            * self.summit.critical_interference
            * ga;
        let density = self.summit_density * 0.5 * libm::erfc(h / std::f64::consts::SQRT_2);
        let radius = if density > 0.0 {
            (ratio / (PI * density)).sqrt()
        } else {
            0.0
        };
        MicrocontactState {
            real_area_ratio: ratio,
            density,
            mean_radius: Some(radius).filter(|r| r.is_finite()),
            microhardness: None,
        }
    }

    fn pressure_ceiling(&self) -> Pascal {
        f64::INFINITY
    }

    /// `N_a = eta sqrt(beta omega_c) G_a(h)`.
    fn spot_conductance(&self, separation: Metre, conductivity: f64) -> Option<f64> {
        let h = separation / self.roughness;
        let radii = self.summit_density
            * (self.summit.summit_radius * self.summit.critical_interference).sqrt()
            * self.table.radius_integral(h);
        let ratio = self.microcontacts(separation).real_area_ratio;
        Some(crate::mechanics::micro::spot_conductance(
            conductivity,
            radii,
            ratio,
        ))
    }

    fn regimes(&self, separation: Metre) -> Option<RegimeDensities> {
        let h = separation / self.roughness;
        if h > H_MAX {
            return None;
        }
        let q = |x: f64| 0.5 * libm::erfc(x / std::f64::consts::SQRT_2);
        let (all, plastic, fully) = (
            q(h),
            q(h + self.summit.fit.elastic_limit() * self.k),
            q(h + FULLY_PLASTIC * self.k),
        );
        let eta = self.summit_density;
        let scale = eta * self.summit.critical_load;
        let g = self.table.regime_integrals(h);
        Some(RegimeDensities {
            contacts: [eta * (all - plastic), eta * (plastic - fully), eta * fully],
            pressure: g.map(|x| scale * x),
        })
    }

    fn at_roughness(&self, roughness: Metre) -> Result<Arc<dyn MicrocontactLaw>, ParamError> {
        Ok(Arc::new(Self::with_fit(
            self.summit.fit,
            roughness,
            self.summit.summit_radius,
            self.summit_density,
            self.summit.modulus,
            self.poisson,
            self.summit.yield_strength,
        )?))
    }
}
