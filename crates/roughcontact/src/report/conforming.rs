//! A conforming (flat-flat) joint's report ([`solve_flat`]), for `solve` and `thermal`.

use super::checks::*;
use super::types::*;
use crate::case::thermal::FlatJointInputs;
use crate::case::CaseSpec;
use crate::finite;
use roughcontact_core::diagnostics::{Diagnostic, Diagnostics};
use roughcontact_core::error::SolveError;
use roughcontact_core::params::Param;
use roughcontact_model::mechanics::conforming::ConformingState;
use roughcontact_model::surfaces::surface::SlopeSource;

/// The conforming model's report of a flat-flat joint, and the plastic mechanics' state
/// (the joint's own, or beside the summits' when the law has them: `None` when the plastic
/// microcontacts cannot carry the pressure the summits do).
pub(super) fn conforming_report(
    case: &CaseSpec,
    flat: &FlatJointInputs,
) -> Result<(ConformingReport, Option<ConformingState>), SolveError> {
    let np = flat.pressure;
    let surface = flat.surface;
    let (state, regimes, plastic) = match &flat.summits {
        Some(law) => {
            let j = roughcontact_model::mechanics::conforming::summit_joint(
                law.as_ref(),
                surface.roughness,
                np.pressure,
                np.from,
            )?;
            let plastic = flat.joint.at_pressure(np.pressure, np.from).ok();
            (j.state, j.regimes, plastic)
        }
        None => {
            let state = flat.joint.at_pressure(np.pressure, np.from)?;
            (state, None, Some(state))
        }
    };
    let mut diagnostics = Diagnostics::default();
    if surface.slope_source == SlopeSource::Lambert {
        diagnostics.push(Diagnostic::LambertSlope {
            slope: surface.slope,
        });
    }
    if flat.model_chosen {
        diagnostics.push(Diagnostic::FlatJointModel);
    }
    // the microcontacts merge: the flat joint's relations assume them separate
    if state.real_area_ratio >= REAL_AREA_WARNING {
        diagnostics.push(Diagnostic::RealAreaRatio {
            max: state.real_area_ratio,
        });
    }
    diagnostics.extend(case.law().notes(case, surface.roughness, surface.slope));
    // Mikic's index of the plastic mechanics' microhardness
    let plasticity = surface.modulus.zip(plastic).map(|(e, p)| {
        roughcontact_model::mechanics::conforming::plasticity_index(
            p.microhardness,
            e,
            surface.slope,
        )
    });
    if let Some((gamma, mode)) = plasticity {
        if mode != roughcontact_model::mechanics::conforming::Deformation::Plastic {
            diagnostics.push(Diagnostic::PlasticityIndex {
                index: gamma,
                elastic: mode == roughcontact_model::mechanics::conforming::Deformation::Elastic,
            });
        }
    }
    let report = ConformingReport {
        command: "solve",
        geometry: "flat",
        input: FlatInput {
            origins: InputOrigins::of(case),
            pressure: np.pressure,
            load: np.load,
            body_radius: np.body_radius,
            area: np.area,
            surface,
        },
        asperity_model: case.asperity_model(),
        hardness: Some(flat.hardness),
        hardness_method: flat.method,
        real_contact_area: np.area.map(|a| a * state.real_area_ratio),
        microcontact_count: np.area.map(|a| a * state.microcontact_density),
        state,
        regimes,
        plasticity_index: plasticity.map(|p| p.0),
        deformation: plasticity.map(|p| p.1),
        diagnostics,
    };
    Ok((report, plastic))
}

/// The conforming model for a flat-flat case.
///
/// Every number of the result is finite (checked before it is returned).
pub fn solve_flat(case: &CaseSpec) -> Result<ConformingReport, SolveError> {
    let report = solve_flat_unchecked(case)?;
    finite::check(&report)?;
    Ok(report)
}

pub(super) fn solve_flat_unchecked(case: &CaseSpec) -> Result<ConformingReport, SolveError> {
    if case.law().capabilities().flat_joint_command.is_some() {
        // the law's flat joint is another command's: flat_joint_inputs says which
        case.flat_joint_inputs()?;
    }
    if !case.law().capabilities().has_flat_mechanics {
        return Err(SolveError::Param(roughcontact_core::ParamError::conflict(
            roughcontact_core::message::Message::text("the mechanics of a flat-flat joint are those of plastic microcontacts (CMY); for elastic asperities ")
                .set(Param::AsperityModel, roughcontact_core::params::Choice::name(case.asperity_model()))
                .t(" the thermal command reports Mikic's conductance"),
        )));
    }
    conforming_report(case, &case.flat_joint_inputs()?).map(|(r, _)| r)
}
