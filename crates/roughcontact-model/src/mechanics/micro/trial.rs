//! A counting trial of the "Add a microcontact law" recipe (not merged): the plastic law
//! under another name.

use std::sync::Arc;

use crate::mechanics::micro::plastic::PlasticLaw;
use crate::mechanics::micro::{MicrocontactLaw, MicrocontactState};
use roughcontact_core::error::ParamError;
use roughcontact_core::{Metre, Pascal};

/// The plastic law, delegated.
#[derive(Debug, Clone)]
pub struct TrialLaw(pub PlasticLaw);

impl MicrocontactLaw for TrialLaw {
    fn pressure(&self, separation: Metre) -> (Pascal, f64) {
        self.0.pressure(separation)
    }
    fn microcontacts(&self, separation: Metre) -> MicrocontactState {
        self.0.microcontacts(separation)
    }
    fn pressure_ceiling(&self) -> Pascal {
        self.0.pressure_ceiling()
    }
    fn at_roughness(&self, roughness: Metre) -> Result<Arc<dyn MicrocontactLaw>, ParamError> {
        self.0.at_roughness(roughness)
    }
}
