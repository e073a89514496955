//! The microcontact laws of the full model, each registered once: what the case
//! resolution, the reports and the thermal network need to know of a law is a [`Law`]
//! value in [`LAWS`]. The law's physics is its module in `micro/` (the
//! [`roughcontact_model::mechanics::micro::MicrocontactLaw`] trait the solver works on); its registration here says
//! which inputs it takes, how its problem is built from a case, what it can do beyond the
//! full model (the approximate model's correlations, the curved thermal model, a flat
//! joint's mechanics and conductance) and what its report echoes. Nothing else in the
//! library matches on [`AsperityModel`]: adding a law is its module, its value of
//! `AsperityModel` (`roughcontact-core/src/choices.rs`) and one entry here.

use super::resolve::FlatSurface;
use super::spec::CaseSpec;
use roughcontact_core::error::{ParamError, SolveError};
use roughcontact_core::message::Message;
use roughcontact_core::params::{Choice as _, Param};
use roughcontact_model::heat::thermal::ConductanceLaw;
use roughcontact_model::mechanics::conforming::{Conforming, ConformingState};
use roughcontact_model::mechanics::hardness::Microhardness;
use roughcontact_model::mechanics::micro::elastoplastic::{
    softer_body_poisson, yield_from_hardness, ElastoplasticLaw, Fit, DEFAULT_POISSON,
    HARDNESS_OVER_YIELD,
};
use roughcontact_model::mechanics::micro::AsperityModel;
use roughcontact_model::mechanics::micro::MicrocontactLaw;
use roughcontact_model::mechanics::solver::Problem;
use roughcontact_model::surfaces::surface::EquivalentContact;
use std::sync::Arc;

/// A flat-flat joint as a law's conductance sees it: the plastic mechanics' joint, the sum
/// surface, and the law's own summits when its mechanics are theirs.
#[derive(Debug, Clone, Copy)]
pub struct FlatJoint<'a> {
    /// The conforming (plastic) model of the joint.
    pub joint: &'a Conforming,
    /// The sum surface.
    pub surface: &'a FlatSurface,
    /// The law's summits ([`Law::flat_summits`]).
    pub summits: Option<&'a dyn MicrocontactLaw>,
}

/// What a law is and can do beyond the full model, as data: one constant per law, read
/// by the case resolution, the reports, the studies and the summaries (none of them
/// matches on [`AsperityModel`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Capabilities {
    /// Its value of `asperity_model`.
    pub model: AsperityModel,
    /// Its name as a person reads it in a summary ("elastic (Greenwood-Tripp)").
    pub label: &'static str,
    /// Whether [`Law::inputs`] names more than one thing ("belong", not "belongs").
    pub inputs_plural: bool,
    /// Whether a slope estimated by Lambert's correlation is noted (it sets the plastic
    /// law's microhardness and its pressure).
    pub notes_lambert_slope: bool,
    /// Whether the approximate model's correlations (Eqs. 24, 26) are for this law.
    pub has_correlations: bool,
    /// Whether the thermal model of a curved contact takes this law's microcontacts.
    pub has_curved_thermal: bool,
    /// Whether the law's microcontacts are summits of a radius and a density
    /// ([`Param::SummitRadius`], [`Param::SummitDensity`]).
    pub takes_summits: bool,
    /// Whether the law takes a microhardness (its own or to derive another input from).
    pub takes_hardness: bool,
    /// The other laws whose inputs this law also takes (then they are not refused under
    /// it).
    pub takes_inputs_of: &'static [AsperityModel],
    /// Whether a flat-flat joint's mechanics are this law's.
    pub has_flat_mechanics: bool,
    /// Whether a flat-flat joint's mechanics are this law's summits ([`Law::flat_summits`]).
    pub has_flat_summits: bool,
    /// Whether the validations can run it on the shipped measurements, whose rows give
    /// sigma, m and the microhardness but no summits (its summits then from sigma and m).
    pub validates: bool,
    /// The command that answers a flat-flat joint under this law instead of `thermal`
    /// and `solve` (`None`: they do).
    pub flat_joint_command: Option<&'static str>,
    /// Whether the law is built on the case's self-affine spectrum (its long cutoff among
    /// its inputs: the realised surfaces' window when a check realises them).
    pub takes_spectrum: bool,
}

/// A law that can do nothing beyond the full model (the fields a law's constant leaves).
const NOTHING: Capabilities = Capabilities {
    model: AsperityModel::Plastic,
    label: "",
    inputs_plural: false,
    notes_lambert_slope: false,
    has_correlations: false,
    has_curved_thermal: false,
    takes_summits: false,
    takes_hardness: false,
    takes_inputs_of: &[],
    has_flat_mechanics: false,
    has_flat_summits: false,
    validates: false,
    flat_joint_command: None,
    takes_spectrum: false,
};

/// What the library knows of one microcontact law: its capabilities as data, its inputs
/// and how its problem is built from a case.
pub trait Law: Sync {
    /// What the law is and can do, as data ([`Capabilities`]).
    fn capabilities(&self) -> &'static Capabilities;

    /// Its value of `asperity_model`.
    fn model(&self) -> AsperityModel {
        self.capabilities().model
    }

    /// Whether the case gives this law's own inputs (then another law refuses the case).
    fn given(&self, case: &CaseSpec) -> Result<bool, ParamError>;

    /// Its inputs, for messages ("the microhardness", "summit_radius and summit_density").
    fn inputs(&self) -> Message;

    /// The full model's problem for the case (another law's inputs already refused).
    fn problem(
        &self,
        case: &CaseSpec,
        contact: EquivalentContact,
        load: f64,
    ) -> Result<Problem, ParamError>;

    /// The microhardness its report echoes (`hardness` of the result).
    fn reported_hardness(&self, _case: &CaseSpec) -> Result<Option<Microhardness>, ParamError> {
        Ok(None)
    }

    /// Greenwood and Tripp's `mu` where the law has it (the elastic summits').
    fn greenwood_tripp_mu(&self, _case: &CaseSpec, _contact: &EquivalentContact) -> Option<f64> {
        None
    }

    /// Notes on how the case's inputs became the law's (a value derived or assumed), for
    /// a sum surface of roughness `sigma` (m) and slope `m`.
    fn notes(
        &self,
        _case: &CaseSpec,
        _roughness: f64,
        _slope: f64,
    ) -> Vec<roughcontact_core::diagnostics::Diagnostic> {
        Vec::new()
    }

    /// The summits of a flat-flat joint whose mechanics are this law's own (a law of
    /// summits on Greenwood-Williamson statistics); `None`: the joint is solved with the
    /// plastic mechanics (CMY).
    fn flat_summits(
        &self,
        _case: &CaseSpec,
        _surface: &FlatSurface,
    ) -> Result<Option<Arc<dyn MicrocontactLaw>>, ParamError> {
        Ok(None)
    }

    /// A flat-flat joint's contact conductance (W/m^2K) with this law's microcontacts, at
    /// `state`: the joint's under its mechanics (the plastic ones, or the law's own
    /// summits, [`Law::flat_summits`]).
    fn flat_conductance(
        &self,
        joint: &FlatJoint<'_>,
        state: &ConformingState,
        k_s: f64,
        law: ConductanceLaw,
    ) -> Result<f64, SolveError>;
}

/// The plastic microcontacts of the paper (Cooper-Mikic-Yovanovich).
struct Plastic;

const PLASTIC: Capabilities = Capabilities {
    model: AsperityModel::Plastic,
    label: "plastic (Cooper-Mikic-Yovanovich)",
    notes_lambert_slope: true,
    has_correlations: true,
    has_curved_thermal: true,
    takes_hardness: true,
    has_flat_mechanics: true,
    validates: true,
    ..NOTHING
};

impl Law for Plastic {
    fn capabilities(&self) -> &'static Capabilities {
        &PLASTIC
    }
    fn given(&self, case: &CaseSpec) -> Result<bool, ParamError> {
        Ok(case.microhardness()?.is_some())
    }
    fn inputs(&self) -> Message {
        Message::text("the microhardness")
    }
    fn problem(
        &self,
        case: &CaseSpec,
        contact: EquivalentContact,
        load: f64,
    ) -> Result<Problem, ParamError> {
        match case.microhardness()? {
            Some(h) => Problem::plastic(contact, load, h),
            None => Problem::smooth(contact, load),
        }
    }
    fn reported_hardness(&self, case: &CaseSpec) -> Result<Option<Microhardness>, ParamError> {
        case.microhardness()
    }
    fn flat_conductance(
        &self,
        flat: &FlatJoint<'_>,
        state: &ConformingState,
        k_s: f64,
        law: ConductanceLaw,
    ) -> Result<f64, SolveError> {
        Ok(flat.joint.conductance(state, k_s, law))
    }
}

/// The summits' radius and density of a case, which `who` needs (named when missing).
fn summits(case: &CaseSpec, who: &str) -> Result<(f64, f64), ParamError> {
    let why = format!("{who} needs the summit radius and the summit density");
    let beta = case
        .number(Param::SummitRadius)
        .ok_or_else(|| ParamError::missing(Param::SummitRadius, why.clone()))?;
    let eta = case
        .number(Param::SummitDensity)
        .ok_or_else(|| ParamError::missing(Param::SummitDensity, why))?;
    Ok((beta, eta))
}

/// Elastic Hertzian summits (Greenwood-Williamson statistics; Greenwood and Tripp).
struct Elastic;

const ELASTIC: Capabilities = Capabilities {
    model: AsperityModel::Elastic,
    label: "elastic (Greenwood-Tripp)",
    inputs_plural: true,
    has_curved_thermal: true,
    takes_summits: true,
    ..NOTHING
};

impl Law for Elastic {
    fn capabilities(&self) -> &'static Capabilities {
        &ELASTIC
    }
    fn given(&self, case: &CaseSpec) -> Result<bool, ParamError> {
        Ok(case.number(Param::SummitRadius).is_some()
            || case.number(Param::SummitDensity).is_some())
    }
    fn inputs(&self) -> Message {
        Message::default()
            .n(Param::SummitRadius)
            .t(" and ")
            .n(Param::SummitDensity)
    }
    fn problem(
        &self,
        case: &CaseSpec,
        contact: EquivalentContact,
        load: f64,
    ) -> Result<Problem, ParamError> {
        if contact.roughness() == 0.0 && !self.given(case)? {
            return Problem::smooth(contact, load);
        }
        let (beta, eta) = summits(case, "the elastic model")?;
        Problem::elastic(contact, load, beta, eta)
    }
    fn greenwood_tripp_mu(&self, case: &CaseSpec, contact: &EquivalentContact) -> Option<f64> {
        match (
            case.number(Param::SummitRadius),
            case.number(Param::SummitDensity),
        ) {
            (Some(beta), Some(eta)) if contact.roughness() > 0.0 => {
                Some(roughcontact_model::mechanics::nondim::greenwood_tripp_mu(
                    eta,
                    contact.roughness(),
                    contact.radius(),
                    beta,
                ))
            }
            _ => None,
        }
    }
    fn flat_conductance(
        &self,
        flat: &FlatJoint<'_>,
        state: &ConformingState,
        k_s: f64,
        _law: ConductanceLaw,
    ) -> Result<f64, SolveError> {
        let surface = flat.surface;
        let e = surface.modulus.ok_or_else(|| {
            ParamError::missing(
                Param::Modulus,
                "Mikic's elastic conductance of a flat-flat joint needs the effective modulus",
            )
        })?;
        Ok(
            roughcontact_model::mechanics::conforming::mikic_elastic_conductance(
                k_s,
                surface.roughness,
                surface.slope,
                state.pressure,
                e,
            ),
        )
    }
}

/// Elastic-plastic summits (Jackson and Green's fit, or Kogut and Etsion's, on
/// Greenwood-Williamson statistics): the elastic law's summits with a yield strength,
/// given or from the microhardness.
struct Elastoplastic(Fit);

impl Elastoplastic {
    /// `S_y`: given, or `H / 2.8` with the microhardness at the diagonal `sigma/m` (the
    /// compact thermal model's effective microhardness `H*`; a constant one as is).
    fn yield_strength(
        &self,
        case: &CaseSpec,
        roughness: f64,
        slope: f64,
    ) -> Result<f64, ParamError> {
        if let Some(s) = case.number(Param::YieldStrength) {
            return roughcontact_core::check::positive(Param::YieldStrength, s);
        }
        let h = case.microhardness()?.ok_or_else(|| {
            ParamError::missing(
                Param::YieldStrength,
                Message::text("the elastoplastic model needs the yield strength (")
                    .n(Param::YieldStrength)
                    .t(format!(
                        ") or the microhardness (S_y = H/{HARDNESS_OVER_YIELD})"
                    )),
            )
        })?;
        let s_y = yield_from_hardness(roughcontact_model::heat::thermal::effective_microhardness(
            &h, roughness, slope,
        ));
        // a smooth surface has no diagonal sigma/m to take the microhardness at: say so, by
        // the input that makes it, not by the yield strength nobody gave
        if !(s_y.is_finite() && s_y > 0.0) {
            return Err(ParamError::invalid(
                Param::Roughness,
                roughness,
                Message::text(format!(
                    "leaves no yield strength from the microhardness (S_y = \
                     H*/{HARDNESS_OVER_YIELD} at the diagonal sigma/m): give ",
                ))
                .n(Param::YieldStrength)
                .t(", or no summits for the smooth (Hertz) answer"),
            ));
        }
        Ok(s_y)
    }

    /// An error of the law's construction that names the yield strength, when the yield
    /// strength was not given but taken from the microhardness: named by the hardness input
    /// it came from (with the value it gave), not by the yield strength nobody gave.
    fn blamed_on_hardness(&self, case: &CaseSpec, e: ParamError) -> ParamError {
        if case.number(Param::YieldStrength).is_some() {
            return e;
        }
        match e {
            ParamError::Invalid {
                param: roughcontact_core::params::Name::Key(k),
                value,
                rule,
            } if k.param == Param::YieldStrength => {
                let source = if case.number(Param::Hardness).is_some() {
                    Param::Hardness
                } else {
                    Param::VickersC1
                };
                ParamError::invalid(
                    source,
                    case.number(source).unwrap_or(f64::NAN),
                    Message::text(format!(
                        "gives the yield strength S_y = H*/{HARDNESS_OVER_YIELD} = {value:.4e} \
                         Pa (none given), which "
                    ))
                    .then(rule),
                )
            }
            other => other,
        }
    }

    /// Poisson's ratio of the softer body ([`softer_body_poisson`]).
    fn poisson(&self, case: &CaseSpec) -> f64 {
        use roughcontact_core::params::Body;
        let nu = Body::BOTH.map(|b| case.body_number(Param::Poisson, b));
        let e = Body::BOTH.map(|b| case.body_number(Param::Modulus, b));
        softer_body_poisson(nu, e)
    }
}

/// The elastic-plastic fits: the microhardness (S_y from it), the summits, and the other
/// fit's yield strength are theirs too.
const JACKSON_GREEN: Capabilities = Capabilities {
    model: AsperityModel::Elastoplastic,
    label: "elastic-plastic (Jackson-Green)",
    has_curved_thermal: true,
    takes_summits: true,
    takes_hardness: true,
    takes_inputs_of: &[
        AsperityModel::Plastic,
        AsperityModel::Elastic,
        AsperityModel::KogutEtsion,
    ],
    has_flat_mechanics: true,
    has_flat_summits: true,
    validates: true,
    ..NOTHING
};
const KOGUT_ETSION: Capabilities = Capabilities {
    model: AsperityModel::KogutEtsion,
    label: "elastic-plastic (Kogut-Etsion)",
    takes_inputs_of: &[
        AsperityModel::Plastic,
        AsperityModel::Elastic,
        AsperityModel::Elastoplastic,
    ],
    ..JACKSON_GREEN
};

impl Law for Elastoplastic {
    fn capabilities(&self) -> &'static Capabilities {
        match self.0 {
            Fit::JacksonGreen => &JACKSON_GREEN,
            Fit::KogutEtsion => &KOGUT_ETSION,
        }
    }
    fn given(&self, case: &CaseSpec) -> Result<bool, ParamError> {
        Ok(case.number(Param::YieldStrength).is_some())
    }
    fn inputs(&self) -> Message {
        Message::default().n(Param::YieldStrength)
    }
    fn problem(
        &self,
        case: &CaseSpec,
        contact: EquivalentContact,
        load: f64,
    ) -> Result<Problem, ParamError> {
        let summits_given = Elastic.given(case)?;
        if contact.roughness() == 0.0 && !summits_given && !self.given(case)? {
            return Problem::smooth(contact, load);
        }
        let (beta, eta) = summits(case, "the elastoplastic model")?;
        let s_y = self.yield_strength(case, contact.roughness(), contact.slope())?;
        Problem::elastoplastic_fit(self.0, contact, load, beta, eta, self.poisson(case), s_y)
            .map_err(|e| self.blamed_on_hardness(case, e))
    }
    fn reported_hardness(&self, case: &CaseSpec) -> Result<Option<Microhardness>, ParamError> {
        case.microhardness()
    }
    fn notes(
        &self,
        case: &CaseSpec,
        roughness: f64,
        slope: f64,
    ) -> Vec<roughcontact_core::diagnostics::Diagnostic> {
        use roughcontact_core::diagnostics::Diagnostic;
        use roughcontact_core::params::Body;
        let mut out = Vec::new();
        if roughness == 0.0 {
            return out;
        }
        if case.number(Param::YieldStrength).is_none() {
            if let Ok(s_y) = self.yield_strength(case, roughness, slope) {
                out.push(Diagnostic::YieldFromHardness {
                    yield_strength: s_y,
                    hardness: s_y * HARDNESS_OVER_YIELD,
                });
            }
        }
        if Body::BOTH
            .iter()
            .all(|&b| case.body_number(Param::Poisson, b).is_none())
        {
            out.push(Diagnostic::PoissonAssumed {
                poisson: DEFAULT_POISSON,
            });
        }
        out
    }
    fn greenwood_tripp_mu(&self, case: &CaseSpec, contact: &EquivalentContact) -> Option<f64> {
        Elastic.greenwood_tripp_mu(case, contact)
    }
    fn flat_summits(
        &self,
        case: &CaseSpec,
        surface: &FlatSurface,
    ) -> Result<Option<Arc<dyn MicrocontactLaw>>, ParamError> {
        let (beta, eta) = summits(case, "the elastoplastic model")?;
        let modulus = surface.modulus.ok_or_else(|| {
            ParamError::missing(
                Param::Modulus,
                "the elastoplastic summits of a flat-flat joint need the effective modulus",
            )
        })?;
        let s_y = self.yield_strength(case, surface.roughness, surface.slope)?;
        Ok(Some(Arc::new(
            ElastoplasticLaw::with_fit(
                self.0,
                surface.roughness,
                beta,
                eta,
                modulus,
                self.poisson(case),
                s_y,
            )
            .map_err(|e| self.blamed_on_hardness(case, e))?,
        )))
    }
    fn flat_conductance(
        &self,
        flat: &FlatJoint<'_>,
        state: &ConformingState,
        k_s: f64,
        _law: ConductanceLaw,
    ) -> Result<f64, SolveError> {
        let summits = flat.summits.ok_or_else(|| {
            SolveError::Param(ParamError::conflict(Message::text(
                "the elastoplastic conductance of a flat-flat joint needs its summits",
            )))
        })?;
        summits
            .spot_conductance(state.separation, k_s)
            .ok_or_else(|| {
                SolveError::Param(ParamError::conflict(Message::text(
                    "the summits of a flat-flat joint describe no spots",
                )))
            })
    }
}

/// Persson's theory on the case's self-affine spectrum (docs/persson.md): its mean
/// separation `u(p)`, inverted, is the local law; elastic (no hardness); the spots'
/// conductance `k_s K / E*` for the curved thermal model.
struct Persson;

const PERSSON: Capabilities = Capabilities {
    model: AsperityModel::Persson,
    label: "Persson's theory (its mean separation as the local law)",
    inputs_plural: true,
    has_curved_thermal: true,
    flat_joint_command: Some("persson"),
    takes_spectrum: true,
    ..NOTHING
};

/// The keys only Persson's law takes.
const PERSSON_KEYS: [Param; 4] = [
    Param::ShortCutoff,
    Param::LongCutoff,
    Param::Correction,
    Param::Gamma,
];

impl Law for Persson {
    fn capabilities(&self) -> &'static Capabilities {
        &PERSSON
    }
    fn given(&self, case: &CaseSpec) -> Result<bool, ParamError> {
        Ok(PERSSON_KEYS.iter().any(|p| case.contains(*p)))
    }
    fn inputs(&self) -> Message {
        Message::default()
            .n(Param::Rolloff)
            .t(", ")
            .n(Param::Hurst)
            .t(", ")
            .n(Param::ShortCutoff)
            .t(", ")
            .n(Param::LongCutoff)
            .t(", ")
            .n(Param::Correction)
            .t(" and ")
            .n(Param::Gamma)
    }
    fn problem(
        &self,
        case: &CaseSpec,
        contact: EquivalentContact,
        load: f64,
    ) -> Result<Problem, ParamError> {
        if contact.roughness() == 0.0 {
            return Problem::smooth(contact, load);
        }
        if case.microhardness()?.is_some() {
            return Err(ParamError::conflict(
                Message::text("Persson's theory is elastic: leave out the microhardness (")
                    .n(Param::Hardness)
                    .t(" or the Vickers coefficients) under ")
                    .set(Param::AsperityModel, AsperityModel::Persson.name())
                    .t(" (a material's are not used)"),
            ));
        }
        let law = case.persson_law(contact.modulus())?;
        Problem::with_law(contact, load, Some(Arc::new(law)))
    }
    fn flat_conductance(
        &self,
        _flat: &FlatJoint<'_>,
        _state: &ConformingState,
        _k_s: f64,
        _law: ConductanceLaw,
    ) -> Result<f64, SolveError> {
        Err(SolveError::Param(ParamError::conflict(
            Message::text("a flat-flat joint under ")
                .set(Param::AsperityModel, AsperityModel::Persson.name())
                .t(" is the persson command's (roughcontact persson): its conductance against the pressure, from the same spectrum"),
        )))
    }
}

/// Every law, one entry each.
pub static LAWS: [&dyn Law; 5] = [
    &Plastic,
    &Elastic,
    &Elastoplastic(Fit::JacksonGreen),
    &Elastoplastic(Fit::KogutEtsion),
    &Persson,
];

/// The registered law of `model`.
pub fn law(model: AsperityModel) -> &'static dyn Law {
    LAWS.iter()
        .copied()
        .find(|l| l.model() == model)
        .unwrap_or(LAWS[0])
}

/// The messages, one after another.
fn join(parts: impl IntoIterator<Item = Message>) -> Message {
    Message(parts.into_iter().flat_map(|m| m.0).collect())
}

/// `asperity_model = "<name>"`, as the front end writes it, for messages.
pub fn setting(model: AsperityModel) -> Message {
    Message::default().set(Param::AsperityModel, model.name())
}

impl CaseSpec {
    /// The full model's problem for this case and its asperity model. The plastic model
    /// needs a microhardness and refuses summit parameters; the elastic model needs
    /// `summit_radius` and `summit_density` and refuses a hardness. A smooth surface
    /// (roughness 0) needs neither (its answer is Hertz's).
    pub fn problem(&self) -> Result<Problem, ParamError> {
        self.problem_with(self.asperity_model())
    }

    /// [`CaseSpec::problem`] with the given asperity model.
    pub fn problem_with(&self, asperities: AsperityModel) -> Result<Problem, ParamError> {
        let contact = self.contact(true)?;
        let load = self.load()?;
        self.refuse_other_laws(asperities)?;
        law(asperities).problem(self, contact, load)
    }

    /// The registered law of the case's `asperity_model`.
    pub fn law(&self) -> &'static dyn Law {
        law(self.asperity_model())
    }

    /// Refuses another law's inputs under `model`: `summit_radius and summit_density
    /// belong to the elastic model (asperity_model = "elastic"); the plastic model uses
    /// the microhardness`.
    pub fn refuse_other_laws(&self, model: AsperityModel) -> Result<(), ParamError> {
        let this = law(model);
        for other in LAWS.iter().filter(|l| {
            l.model() != model && !this.capabilities().takes_inputs_of.contains(&l.model())
        }) {
            if other.given(self)? {
                let verb = if other.capabilities().inputs_plural {
                    " belong to the "
                } else {
                    " belongs to the "
                };
                let head = other.inputs().t(verb).t(other.model().name()).t(" model (");
                let tail = Message::text("); the ").t(model.name()).t(" model uses ");
                return Err(ParamError::conflict(join([
                    head,
                    setting(other.model()),
                    tail,
                    this.inputs(),
                ])));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_asperity_model_has_exactly_one_law() {
        let values = <AsperityModel as roughcontact_core::params::Choice>::INFO.values;
        for v in values {
            let m: AsperityModel = v.name.parse().unwrap();
            assert_eq!(LAWS.iter().filter(|l| l.model() == m).count(), 1, "{m:?}");
            assert_eq!(law(m).model(), m);
        }
        assert_eq!(LAWS.len(), values.len());
        // a law never takes its own inputs "of another"
        for l in LAWS {
            assert!(!l.capabilities().takes_inputs_of.contains(&l.model()));
        }
    }
}
