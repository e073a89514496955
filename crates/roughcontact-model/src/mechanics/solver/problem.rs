//! The physics of one case, immutable: equivalent contact, load and microcontact law.

use std::sync::Arc;

use crate::mechanics::hardness::Microhardness;
use crate::mechanics::hertz::HertzContact;
use crate::mechanics::micro::elastic::ElasticLaw;
use crate::mechanics::micro::elastoplastic::ElastoplasticLaw;
use crate::mechanics::micro::plastic::PlasticLaw;
use crate::mechanics::micro::MicrocontactLaw;
use crate::mechanics::nondim;
use crate::surfaces::surface::EquivalentContact;
use roughcontact_core::error::ParamError;
use roughcontact_core::params::Param;
use roughcontact_core::{Metre, Newton};

/// One rough sphere-flat case: what the full numerical model solves.
#[derive(Debug, Clone)]
pub struct Problem {
    contact: EquivalentContact,
    load: Newton,
    hertz: HertzContact,
    /// `None` for a smooth surface (roughness 0): the answer is Hertz's.
    law: Option<Arc<dyn MicrocontactLaw>>,
}

/// The smallest alpha of a rough surface the full model takes (the Hertz limit answers
/// every case below 4e-8; this only keeps its scales inside floating point).
pub const MIN_ALPHA: f64 = 1e-200;

impl Problem {
    /// The case of `contact` under `load` (N, > 0) with microcontact law `law`, built for
    /// the contact's roughness (`None` only for a smooth contact).
    pub fn with_law(
        contact: EquivalentContact,
        load: Newton,
        law: Option<Arc<dyn MicrocontactLaw>>,
    ) -> Result<Self, ParamError> {
        let hertz = HertzContact::new(contact.modulus(), contact.radius(), load)?;
        if law.is_none() && contact.roughness() > 0.0 {
            return Err(ParamError::missing(
                Param::Hardness,
                "a rough surface needs an asperity model (for the plastic model, the \
                 microhardness)",
            ));
        }
        let law = if contact.roughness() == 0.0 {
            None
        } else {
            law
        };
        let problem = Self {
            contact,
            load,
            hertz,
            law,
        };
        // The dimensionless groups must exist too: rho/a_Hz and sigma rho/a_Hz^2 overflow
        // for a huge radius under a tiny load.
        for (group, value, param, input) in [
            (
                "tau = rho/a_Hz",
                problem.tau(),
                Param::Radius,
                problem.contact.radius(),
            ),
            (
                "alpha = sigma rho/a_Hz^2",
                problem.alpha(),
                Param::Roughness,
                problem.contact.roughness(),
            ),
        ] {
            if !value.is_finite() {
                return Err(ParamError::invalid(
                    param,
                    input,
                    format!("gives {group} = {value} with this load: too extreme to compute"),
                ));
            }
        }
        // a rough surface whose alpha underflows is numerically smooth: the microcontact
        // law's scales (sigma against the Hertz approach) are lost in floating point
        let alpha = problem.alpha();
        if problem.law.is_some() && alpha < MIN_ALPHA {
            // alpha is the four inputs' together: name each with its value, so that the
            // extreme one (a roughness, or a modulus of 1e-300 GPa) is seen, not blamed on
            // the roughness alone
            let c = &problem.contact;
            return Err(ParamError::conflict(
                roughcontact_core::message::Message::text(format!(
                    "alpha = sigma rho/a_Hz^2 = {alpha:.3e} is below {MIN_ALPHA:e}, from "
                ))
                .n(Param::Roughness)
                .t(format!(" = {:e} m, ", c.roughness()))
                .n(Param::Radius)
                .t(format!(" = {:e} m, ", c.radius()))
                .n(Param::Load)
                .t(format!(" = {:e} N and ", problem.load()))
                .n(Param::Modulus)
                .t(format!(
                    " = {:e} Pa: so smooth against this contact that the answer is Hertz's; \
                     check the one that is extreme, or give roughness 0 for Hertz's answer",
                    c.modulus()
                )),
            ));
        }
        Ok(problem)
    }

    /// A smooth contact (roughness 0): no asperity model is needed; the answer is Hertz's.
    pub fn smooth(contact: EquivalentContact, load: Newton) -> Result<Self, ParamError> {
        Self::with_law(contact, load, None)
    }

    /// Plastic microcontacts with microhardness `hardness` (the paper's model).
    pub fn plastic(
        contact: EquivalentContact,
        load: Newton,
        hardness: Microhardness,
    ) -> Result<Self, ParamError> {
        let law: Option<Arc<dyn MicrocontactLaw>> = if contact.roughness() > 0.0 {
            Some(Arc::new(PlasticLaw::new(
                contact.roughness(),
                contact.slope(),
                hardness,
            )?))
        } else {
            None
        };
        Self::with_law(contact, load, law)
    }

    /// Elastic summits of radius `beta` (m) and density `eta` (1/m^2) (Greenwood and Tripp).
    pub fn elastic(
        contact: EquivalentContact,
        load: Newton,
        summit_radius: Metre,
        summit_density: f64,
    ) -> Result<Self, ParamError> {
        roughcontact_core::check::positive(Param::SummitRadius, summit_radius)?;
        roughcontact_core::check::positive(Param::SummitDensity, summit_density)?;
        let law: Option<Arc<dyn MicrocontactLaw>> = if contact.roughness() > 0.0 {
            Some(Arc::new(ElasticLaw::new(
                contact.roughness(),
                summit_radius,
                summit_density,
                contact.modulus(),
            )?))
        } else {
            None
        };
        Self::with_law(contact, load, law)
    }

    /// Elastic-plastic summits (Jackson and Green) of radius `beta` (m) and density `eta`
    /// (1/m^2), with Poisson's ratio `nu` and yield strength `S_y` (Pa) of the softer body.
    pub fn elastoplastic(
        contact: EquivalentContact,
        load: Newton,
        summit_radius: Metre,
        summit_density: f64,
        poisson: f64,
        yield_strength: f64,
    ) -> Result<Self, ParamError> {
        Self::elastoplastic_fit(
            crate::mechanics::micro::elastoplastic::Fit::JacksonGreen,
            contact,
            load,
            summit_radius,
            summit_density,
            poisson,
            yield_strength,
        )
    }

    /// [`Problem::elastoplastic`] with the summit fit `fit` (Jackson and Green's, or Kogut
    /// and Etsion's).
    pub fn elastoplastic_fit(
        fit: crate::mechanics::micro::elastoplastic::Fit,
        contact: EquivalentContact,
        load: Newton,
        summit_radius: Metre,
        summit_density: f64,
        poisson: f64,
        yield_strength: f64,
    ) -> Result<Self, ParamError> {
        let law: Option<Arc<dyn MicrocontactLaw>> = if contact.roughness() > 0.0 {
            Some(Arc::new(ElastoplasticLaw::with_fit(
                fit,
                contact.roughness(),
                summit_radius,
                summit_density,
                contact.modulus(),
                poisson,
                yield_strength,
            )?))
        } else {
            roughcontact_core::check::positive(Param::SummitRadius, summit_radius)?;
            roughcontact_core::check::positive(Param::SummitDensity, summit_density)?;
            roughcontact_core::check::positive(Param::YieldStrength, yield_strength)?;
            None
        };
        Self::with_law(contact, load, law)
    }

    /// The microcontact law (`None` for a smooth contact).
    pub fn law(&self) -> Option<&Arc<dyn MicrocontactLaw>> {
        self.law.as_ref()
    }

    /// The equivalent contact.
    pub fn contact(&self) -> &EquivalentContact {
        &self.contact
    }
    /// The load, N.
    pub fn load(&self) -> Newton {
        self.load
    }
    /// The Hertz solution of the same bodies and load.
    pub fn hertz(&self) -> &HertzContact {
        &self.hertz
    }
    /// Roughness parameter alpha, Eq. (22).
    pub fn alpha(&self) -> f64 {
        nondim::roughness_parameter(
            self.contact.roughness(),
            self.contact.radius(),
            self.hertz.contact_radius,
        )
    }
    /// Geometric parameter tau, Eq. (23).
    pub fn tau(&self) -> f64 {
        nondim::geometric_parameter(self.contact.radius(), self.hertz.contact_radius)
    }
}
