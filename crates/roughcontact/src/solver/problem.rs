//! The physics of one case, immutable: equivalent contact, load and microcontact law.

use crate::error::ParamError;
use crate::hardness::Microhardness;
use crate::hertz::HertzContact;
use crate::micro::elastic::ElasticLaw;
use crate::micro::plastic::PlasticLaw;
use crate::micro::MicrocontactLaw;
use crate::nondim;
use crate::surface::EquivalentContact;
use crate::{Metre, Newton};

/// How the asperities deform.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum AsperityModel {
    /// Plastic microcontacts (Cooper, Mikic and Yovanovich; the paper's model) at the
    /// given microhardness.
    Plastic(Microhardness),
    /// Elastic Hertzian summits (Greenwood and Williamson; Greenwood and Tripp's model).
    Elastic {
        /// Summit radius beta, m.
        summit_radius: Metre,
        /// Summit density eta, 1/m^2.
        summit_density: f64,
    },
}

/// A concrete microcontact law for a given roughness.
#[derive(Debug, Clone)]
pub(crate) enum Law {
    Plastic(PlasticLaw),
    Elastic(ElasticLaw),
}

impl Law {
    pub(crate) fn as_dyn(&self) -> &dyn MicrocontactLaw {
        match self {
            Law::Plastic(l) => l,
            Law::Elastic(l) => l,
        }
    }
}

/// One rough sphere-flat case: what the full numerical model solves.
#[derive(Debug, Clone)]
pub struct Problem {
    contact: EquivalentContact,
    load: Newton,
    /// `None` for a smooth surface given without an asperity model.
    model: Option<AsperityModel>,
    hertz: HertzContact,
    law: Option<Law>,
}

impl Problem {
    /// The case of `contact` under `load` (N, > 0) with asperity model `model`. A smooth
    /// contact (roughness 0) is accepted: its solution is Hertz's.
    pub fn new(
        contact: EquivalentContact,
        load: Newton,
        model: AsperityModel,
    ) -> Result<Self, ParamError> {
        let hertz = HertzContact::new(contact.modulus(), contact.radius(), load)?;
        let law = Self::law_for(&contact, contact.roughness(), model)?;
        Ok(Self {
            contact,
            load,
            model: Some(model),
            hertz,
            law,
        })
    }

    /// A smooth contact (roughness 0): no asperity model is needed; the answer is Hertz's.
    pub fn smooth(contact: EquivalentContact, load: Newton) -> Result<Self, ParamError> {
        if contact.roughness() > 0.0 {
            return Err(ParamError::missing(
                "hardness",
                "a rough surface needs an asperity model (for the plastic model, the \
                 microhardness)",
            ));
        }
        let hertz = HertzContact::new(contact.modulus(), contact.radius(), load)?;
        Ok(Self {
            contact,
            load,
            model: None,
            hertz,
            law: None,
        })
    }

    /// Plastic microcontacts with microhardness `hardness` (the paper's model).
    pub fn plastic(
        contact: EquivalentContact,
        load: Newton,
        hardness: Microhardness,
    ) -> Result<Self, ParamError> {
        Self::new(contact, load, AsperityModel::Plastic(hardness))
    }

    /// Elastic summits of radius `beta` (m) and density `eta` (1/m^2) (Greenwood and Tripp).
    pub fn elastic(
        contact: EquivalentContact,
        load: Newton,
        summit_radius: Metre,
        summit_density: f64,
    ) -> Result<Self, ParamError> {
        crate::check::positive("summit_radius", summit_radius)?;
        crate::check::positive("summit_density", summit_density)?;
        Self::new(
            contact,
            load,
            AsperityModel::Elastic {
                summit_radius,
                summit_density,
            },
        )
    }

    /// Greenwood and Tripp's parameter `mu = (8/3) eta sigma sqrt(2 rho beta)` for the elastic
    /// model (None for the plastic one).
    pub fn greenwood_tripp_mu(&self) -> Option<f64> {
        match self.model {
            Some(AsperityModel::Elastic {
                summit_radius,
                summit_density,
            }) => Some(crate::nondim::greenwood_tripp_mu(
                summit_density,
                self.contact.roughness(),
                self.contact.radius(),
                summit_radius,
            )),
            _ => None,
        }
    }

    fn law_for(
        contact: &EquivalentContact,
        roughness: Metre,
        model: AsperityModel,
    ) -> Result<Option<Law>, ParamError> {
        if roughness == 0.0 {
            return Ok(None);
        }
        Ok(Some(match model {
            AsperityModel::Plastic(h) => {
                Law::Plastic(PlasticLaw::new(roughness, contact.slope(), h)?)
            }
            AsperityModel::Elastic {
                summit_radius,
                summit_density,
            } => Law::Elastic(ElasticLaw::new(
                roughness,
                summit_radius,
                summit_density,
                contact.modulus(),
            )?),
        }))
    }

    /// The microcontact law at another roughness (continuation), same slope and model.
    pub(crate) fn law_at_roughness(&self, roughness: Metre) -> Result<Option<Law>, ParamError> {
        match self.model {
            Some(model) => Self::law_for(&self.contact, roughness, model),
            None => Ok(None),
        }
    }

    pub(crate) fn law(&self) -> Option<&Law> {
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
    /// The asperity model (`None` for a smooth contact built with [`Problem::smooth`]).
    pub fn model(&self) -> Option<AsperityModel> {
        self.model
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
