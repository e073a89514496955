//! One case's mechanics: Hertz ([`hertz`]), the full and the approximate model ([`solve`]).

use super::checks::*;
use super::conforming::*;
use super::types::*;
use crate::case::{CaseSpec, Geometry};
use crate::finite;
use roughcontact_core::choices::Model;
use roughcontact_core::diagnostics::{Diagnostic, Diagnostics};
use roughcontact_core::error::SolveError;
use roughcontact_core::params::Param;
use roughcontact_model::mechanics::correlations::ApproxSolution;
use roughcontact_model::mechanics::hertz::HertzContact;
use roughcontact_model::mechanics::micro::AsperityModel;
use roughcontact_model::mechanics::nondim;
use roughcontact_model::mechanics::solver::{Problem, Solution, Solver};
use roughcontact_model::surfaces::surface::SlopeSource;

/// Smooth (Hertz) contact of the case and its dimensionless groups.
///
/// Every number of the result is finite (checked before it is returned).
pub fn hertz(case: &CaseSpec) -> Result<HertzReport, SolveError> {
    let report = hertz_unchecked(case)?;
    finite::check(&report)?;
    Ok(report)
}

pub(super) fn hertz_unchecked(case: &CaseSpec) -> Result<HertzReport, SolveError> {
    let contact = case.contact(false)?;
    let load = case.load()?;
    // Not used by Hertz, but a hardness given wrongly is still an error.
    case.microhardness()?;
    let hz = HertzContact::new(contact.modulus(), contact.radius(), load)?;
    let tau = nondim::geometric_parameter(contact.radius(), hz.contact_radius);
    let alpha = case.roughness_given().then(|| {
        nondim::roughness_parameter(contact.roughness(), contact.radius(), hz.contact_radius)
    });
    let mut diagnostics = Diagnostics::default();
    if alpha.is_none() {
        diagnostics.push(Diagnostic::NoRoughness);
    }
    Ok(HertzReport {
        command: "hertz",
        input: InputEcho {
            load,
            contact,
            origins: InputOrigins::of(case),
        },
        alpha,
        tau,
        hertz: hz,
        diagnostics,
    })
}

/// The full model's report for one case and its solution.
pub(super) fn full_report(
    case: &CaseSpec,
    problem: &Problem,
    s: Solution,
) -> Result<FullReport, SolveError> {
    let asperity_model = case.asperity_model();
    let law = crate::case::laws::law(asperity_model);
    let contact = problem.contact().clone();
    let mut diagnostics: Diagnostics = s.notes.iter().cloned().collect();
    diagnostics.extend(law.notes(case, contact.roughness(), contact.slope()));
    if law.capabilities().notes_lambert_slope
        && contact.roughness() > 0.0
        && contact.slope_source() == SlopeSource::Lambert
    {
        diagnostics.push(Diagnostic::LambertSlope {
            slope: contact.slope(),
        });
    }
    let max_ratio = s
        .profile
        .real_area_ratio
        .iter()
        .copied()
        .filter(|x| x.is_finite())
        .fold(0.0, f64::max);
    if contact.roughness() > 0.0 && max_ratio >= REAL_AREA_WARNING {
        diagnostics.push(Diagnostic::RealAreaRatio { max: max_ratio });
    }
    if let Some(b) = case.body_radius()? {
        let flatness = roughcontact_model::mechanics::correlations::FlatnessCriterion::new(
            b,
            contact.roughness(),
            contact.radius(),
        );
        if contact.roughness() > 0.0 && flatness.flat {
            diagnostics.push(Diagnostic::FlatSurface {
                ratio: flatness.body_radius_squared_over_sigma_rho,
                out_of_flatness_over_roughness: flatness.out_of_flatness_over_roughness,
            });
        }
        if s.macrocontact_radius > b {
            diagnostics.push(Diagnostic::MacrocontactExceedsBody {
                macrocontact_radius: s.macrocontact_radius,
                body_radius: b,
            });
        }
    }
    let greenwood_tripp = law
        .greenwood_tripp_mu(case, &contact)
        .map(|mu| GreenwoodTripp { alpha: s.alpha, mu });
    let hardness = law.reported_hardness(case)?;
    for (q, v) in [
        ("max_pressure", s.max_pressure),
        ("macrocontact_radius", s.macrocontact_radius),
        ("approach", s.approach),
        ("load", s.load),
        ("real_contact_area", s.real_contact_area),
    ] {
        finite(q, v)?;
    }
    Ok(FullReport {
        command: "solve",
        model: Model::Full,
        asperity_model,
        input: InputEcho {
            load: problem.load(),
            contact,
            origins: InputOrigins::of(case),
        },
        hardness,
        greenwood_tripp,
        contact: Macrocontact::of(&s),
        approach: s.approach,
        load: s.load,
        real_contact_area: s.real_contact_area,
        microcontact_count: s.microcontact_count,
        regimes: s.regimes,
        finite_body: FiniteBody::default(),
        iterations: s.convergence.iterations,
        residual: s.convergence.residual,
        load_error: s.convergence.load_error,
        convergence: s.convergence,
        diagnostics,
        profile: s.profile,
    })
}

/// The full model for a case (its asperity model and numerics).
///
/// Every number of the result is finite (checked before it is returned).
pub fn solve_full(case: &CaseSpec, solver: &Solver) -> Result<FullReport, SolveError> {
    let report = solve_full_unchecked(case, solver)?;
    finite::check(&report)?;
    Ok(report)
}

pub(super) fn solve_full_unchecked(
    case: &CaseSpec,
    solver: &Solver,
) -> Result<FullReport, SolveError> {
    let problem = case.problem()?;
    let s = solver_for(case, solver)?.solve(&problem)?;
    full_report(case, &problem, s)
}

/// The approximate model for a case.
///
/// Every number of the result is finite (checked before it is returned).
pub fn solve_approx(case: &CaseSpec) -> Result<ApproxReport, SolveError> {
    let report = solve_approx_unchecked(case)?;
    finite::check(&report)?;
    Ok(report)
}

pub(super) fn solve_approx_unchecked(case: &CaseSpec) -> Result<ApproxReport, SolveError> {
    if !case.law().capabilities().has_correlations {
        return Err(SolveError::Param(roughcontact_core::ParamError::conflict(
            roughcontact_core::message::Message::text(
                "the approximate model's correlations are for plastic asperities: use ",
            )
            .set(Param::Model, "full")
            .t(" with ")
            .set(
                Param::AsperityModel,
                roughcontact_core::params::Choice::name(case.asperity_model()),
            ),
        )));
    }
    approx_report(case, case.approximate()?)
}

/// The approximate model's report for a case and its solution.
pub(super) fn approx_report(
    case: &CaseSpec,
    a: ApproxSolution,
) -> Result<ApproxReport, SolveError> {
    for (q, v) in [
        ("max_pressure", a.max_pressure),
        ("macrocontact_radius", a.macrocontact_radius),
        ("gamma", a.gamma),
    ] {
        finite(q, v)?;
    }
    let contact = case.contact(true)?;
    let load = case.load()?;
    let hardness = case.microhardness()?;
    Ok(ApproxReport {
        command: "solve",
        model: Model::Approx,
        asperity_model: AsperityModel::Plastic,
        input: InputEcho {
            load,
            contact,
            origins: InputOrigins::of(case),
        },
        hardness,
        contact: Macrocontact {
            alpha: a.alpha,
            tau: a.tau,
            hertz: a.hertz,
            max_pressure: a.max_pressure,
            macrocontact_radius: a.macrocontact_radius,
            max_pressure_ratio: a.max_pressure_ratio,
            macrocontact_radius_ratio: a.macrocontact_radius_ratio,
            gamma: a.gamma,
        },
        approach: None,
        load,
        real_contact_area: None,
        microcontact_count: None,
        regimes: None,
        uniform_pressure: a.uniform_pressure,
        radius_correlation: a.radius_correlation,
        correlations: a.correlations,
        body_radius: a.body_radius,
        finite_body: FiniteBody {
            critical_load: a.critical_load,
            critical_load_eq29: a.critical_load_eq29,
            regime: Some(a.regime),
        },
        flatness: a.flatness,
        iterations: None,
        residual: None,
        load_error: None,
        diagnostics: a.diagnostics.iter().cloned().collect(),
        profile: a.profile,
    })
}

/// The case with the model its `model` choice names (a flat-flat joint: the conforming
/// model).
///
/// Every number of the result is finite (checked before it is returned).
pub fn solve(case: &CaseSpec, solver: &Solver) -> Result<SolveReport, SolveError> {
    let report = solve_unchecked(case, solver)?;
    finite::check(&report)?;
    Ok(report)
}

pub(super) fn solve_unchecked(case: &CaseSpec, solver: &Solver) -> Result<SolveReport, SolveError> {
    if case.geometry()? == Geometry::Flat {
        return Ok(SolveReport::Conforming(Box::new(solve_flat(case)?)));
    }
    match case.choice::<Model>(Param::Model) {
        Model::Full => Ok(SolveReport::Full(Box::new(solve_full(case, solver)?))),
        Model::Approx => Ok(SolveReport::Approx(Box::new(solve_approx(case)?))),
        Model::Both => {
            // The same refusal as the approximate model alone, before any solving.
            let approx = solve_approx(case)?;
            let full = solve_full(case, solver)?;
            Ok(SolveReport::Both(Box::new(BothReport {
                command: "solve",
                model: Model::Both,
                relative_difference: Differences::of(&approx.contact, &full.contact),
                full,
                approx,
            })))
        }
    }
}
