//! Commands as library calls: a [`CaseSpec`] in, one result type per command out.
//!
//! Every front end calls these functions and serialises what they return (the CLI's
//! `--format json`, Python's `to_dict()` and attributes, the web API), so a result field,
//! a note or a warning is defined here once. The policy that decides which warnings a
//! result carries (a macrocontact larger than the body, an `E'/H_mic` outside the checked
//! range, a slope from Lambert's correlation) lives here too.
//!
//! * [`hertz`] -> [`HertzReport`]
//! * [`solve`] -> [`SolveReport`] (full, approximate or both models)
//! * [`thermal()`] -> [`ThermalOutcome`]
//! * [`compare`] -> [`CompareReport`] (plastic vs elastic asperities vs Hertz)
//! * [`thermal_range`] -> [`ThermalRow`]s (a load or gas-pressure range)
//! * [`gas`] -> [`GasReport`] (a gas's properties)
//!
//! One case in, one result out: the many-case work (uncertainty, validation, calibration,
//! deterministic ensembles) is in [`crate::study`].

mod types;

use crate::finite;
pub use crate::finite::first_non_finite;

use crate::case::thermal::{CurvedThermalInputs, FlatJointInputs, ThermalInputs, ThermalJoint};
use crate::case::{CaseSpec, Geometry};
use roughcontact_core::diagnostics::{Diagnostic, Diagnostics};
use roughcontact_core::error::SolveError;
use roughcontact_core::params::Param;
use roughcontact_model::heat::gas::GasLibrary as _;
use roughcontact_model::heat::thermal::{self, MicroResistance, ThermalResistance};
use roughcontact_model::mechanics::conforming::ConformingState;
use roughcontact_model::mechanics::correlations::ApproxSolution;
use roughcontact_model::mechanics::hertz::HertzContact;
use roughcontact_model::mechanics::micro::AsperityModel;
use roughcontact_model::mechanics::nondim;
use roughcontact_model::mechanics::solver::{Problem, Solution, Solver};
use roughcontact_model::surfaces::surface::SlopeSource;

pub use types::*;

pub use roughcontact_core::choices::Model;

/// Smooth (Hertz) contact of the case and its dimensionless groups.
///
/// Every number of the result is finite (checked before it is returned).
pub fn hertz(case: &CaseSpec) -> Result<HertzReport, SolveError> {
    let report = hertz_unchecked(case)?;
    finite::check(&report)?;
    Ok(report)
}

fn hertz_unchecked(case: &CaseSpec) -> Result<HertzReport, SolveError> {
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

/// The solver for a case: `base` (whose influence-matrix cache it shares) with the case's
/// numerical settings.
fn solver_for(case: &CaseSpec, base: &Solver) -> Result<Solver, SolveError> {
    Ok(base.with_config(case.solver_config()?))
}

/// A_r/A_a from which a result is flagged as outside the microcontact relations' range
/// (the Vickers law peaks at 0.89 for c2 = -0.15; only a constant hardness or elastic
/// summits go beyond).
const REAL_AREA_WARNING: f64 = 0.9;

/// `value` if it is finite, else the error that names it.
fn finite(quantity: &'static str, value: f64) -> Result<f64, SolveError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(SolveError::NonFinite { quantity, value })
    }
}

/// The results of a thermal resistance that must be finite.
fn finite_resistance(r: &ThermalResistance) -> Result<(), SolveError> {
    finite("micro_resistance", r.micro_resistance)?;
    finite("macro_resistance", r.macro_resistance)?;
    finite("joint_resistance", r.joint_resistance)?;
    finite("joint_conductance", r.joint_conductance)?;
    Ok(())
}

/// The full model's report for one case and its solution.
fn full_report(case: &CaseSpec, problem: &Problem, s: Solution) -> Result<FullReport, SolveError> {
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

fn solve_full_unchecked(case: &CaseSpec, solver: &Solver) -> Result<FullReport, SolveError> {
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

fn solve_approx_unchecked(case: &CaseSpec) -> Result<ApproxReport, SolveError> {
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
fn approx_report(case: &CaseSpec, a: ApproxSolution) -> Result<ApproxReport, SolveError> {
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

fn solve_unchecked(case: &CaseSpec, solver: &Solver) -> Result<SolveReport, SolveError> {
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

/// The thermal joint resistance of a curved case with `model`'s mechanics.
fn thermal_curved(
    case: &CaseSpec,
    model: Model,
    solver: &Solver,
    inputs: &ThermalInputs,
    curved: &CurvedThermalInputs,
) -> Result<(ThermalResistance, Mechanics), SolveError> {
    let environment = inputs.environment.as_ref();
    let k_s = inputs.conductivity;
    let law = inputs.conductance_law;
    let contact = &curved.contact;
    let gap_body = curved.gap_radius;
    let radiation = environment
        .and_then(|e| e.radiation)
        .map(|r| 1.0 / (r.conductance * std::f64::consts::PI * gap_body * gap_body));
    let gas = environment
        .and_then(|e| e.gas.as_ref())
        .map(|g| g.gap_gas());
    let to_gaps =
        |g: Option<roughcontact_model::heat::gap::GapConductances>| thermal::GapResistances {
            microgap: g.map(|g| 1.0 / g.microgap),
            macrogap: g.and_then(|g| (g.macrogap > 0.0).then(|| 1.0 / g.macrogap)),
            radiation,
        };
    Ok(match model {
        Model::Approx => {
            let a = case.approximate()?;
            let r = match curved.micro_resistance {
                MicroResistance::Compact => thermal::compact_from(
                    &a,
                    contact,
                    curved.load,
                    &curved.required_hardness()?,
                    k_s,
                )?,
                MicroResistance::Integrated => {
                    thermal::integrated(&a, &curved.conforming()?, k_s, law)?
                }
            };
            let gaps = match &gas {
                Some(g) => {
                    let joint = curved.conforming()?;
                    Some(roughcontact_model::heat::gap::approximate_gaps(
                        &a,
                        |p| joint.at_pressure(p, Param::Load).ok().map(|s| s.separation),
                        contact.radius(),
                        contact.roughness(),
                        gap_body,
                        g,
                    ))
                }
                None => None,
            };
            let r = if environment.is_some() {
                r.with_gaps(to_gaps(gaps))
            } else {
                r
            };
            (r, Mechanics::Approx(Box::new(approx_report(case, a)?)))
        }
        _ => {
            let problem = case.problem()?;
            let s = solver_for(case, solver)?.solve(&problem)?;
            // the law's own spots where it describes them (summits), else the plastic
            // correlation over the microhardness profile
            let spots = match problem.law() {
                Some(l) => thermal::full_spots(&s, l.as_ref(), k_s, curved.body_radius)?,
                None => None,
            };
            let r = match spots {
                Some(r) => r,
                None => thermal::full(&s, contact, k_s, curved.body_radius, law)?,
            };
            let gaps = gas.map(|g| {
                roughcontact_model::heat::gap::full_model_gaps(
                    &s,
                    contact.modulus(),
                    contact.radius(),
                    contact.roughness(),
                    gap_body,
                    &g,
                )
            });
            let r = if environment.is_some() {
                r.with_gaps(to_gaps(gaps))
            } else {
                r
            };
            (
                r,
                Mechanics::Full(Box::new(full_report(case, &problem, s)?)),
            )
        }
    })
    .and_then(|(r, m)| finite_resistance(&r).map(|_| (r, m)))
}

/// The thermal resistance of a flat-flat joint: the microcontacts only (no macrocontact
/// constriction), R_s = 1 / (h_c A_a) when the area is known.
fn thermal_flat(
    case: &CaseSpec,
    model: Model,
    inputs: &ThermalInputs,
    flat: &FlatJointInputs,
) -> Result<ThermalReport, SolveError> {
    let environment = inputs.environment.as_ref();
    let k_s = inputs.conductivity;
    let law = inputs.conductance_law;
    let (mechanics, plastic_state) = conforming_report(case, flat)?;
    let surface = mechanics.input.surface;
    let joint = crate::case::laws::FlatJoint {
        joint: &flat.joint,
        surface: &flat.surface,
        summits: flat.summits.as_deref(),
    };
    let conductance_of = |m: AsperityModel, state: &ConformingState| {
        crate::case::laws::law(m).flat_conductance(&joint, state, k_s, law)
    };
    // the result reports both laws' conductances (the elastic one needs E')
    // (the plastic and the elastic ones at the plastic mechanics' state; the chosen law's
    // at its own)
    let plastic = match &plastic_state {
        Some(st) => Some(conductance_of(AsperityModel::Plastic, st)?),
        None => None,
    };
    let elastic = plastic_state
        .as_ref()
        .and_then(|st| conductance_of(AsperityModel::Elastic, st).ok());
    let h = conductance_of(case.asperity_model(), &mechanics.state)?;
    finite("contact_conductance", h)?;
    // the microgap and radiation over the apparent area, in parallel with the microcontacts
    let h_g = environment.and_then(|e| e.gas.as_ref()).map(|g| {
        let y = mechanics.state.separation;
        g.gap_gas().local(y, surface.roughness)
    });
    let h_r = environment.and_then(|e| e.radiation).map(|r| r.conductance);
    let resistance = match (mechanics.input.area, mechanics.input.body_radius) {
        (Some(area), Some(b)) => {
            let r = ThermalResistance::flat(1.0 / (h * area), b, k_s, law);
            let r = if environment.is_some() {
                r.with_gaps(thermal::GapResistances {
                    microgap: h_g.map(|h| 1.0 / (h * area)),
                    macrogap: None,
                    radiation: h_r.map(|h| 1.0 / (h * area)),
                })
            } else {
                r
            };
            finite_resistance(&r)?;
            Some(r)
        }
        _ => None,
    };
    Ok(ThermalReport {
        command: "thermal",
        model,
        resistance,
        contact_conductance: Some(h),
        elastic_contact_conductance: elastic,
        plastic_contact_conductance: plastic,
        gap_conductance: h_g,
        radiation_conductance: h_r,
        gas: environment.and_then(|e| e.gas.clone()),
        radiation: environment.and_then(|e| e.radiation),
        mechanics: Mechanics::Conforming(Box::new(mechanics)),
    })
}

/// The thermal joint resistance of a case with `model`'s mechanics (a flat-flat joint:
/// the conforming model).
fn thermal_with(
    case: &CaseSpec,
    model: Model,
    solver: &Solver,
) -> Result<ThermalReport, SolveError> {
    let inputs = case.thermal_inputs()?;
    let env = inputs.environment.as_ref();
    let mut report = match &inputs.joint {
        ThermalJoint::Flat(flat) => thermal_flat(case, model, &inputs, flat)?,
        ThermalJoint::Curved(curved) => {
            let (resistance, mechanics) = thermal_curved(case, model, solver, &inputs, curved)?;
            ThermalReport {
                command: "thermal",
                model,
                resistance: Some(resistance),
                contact_conductance: None,
                elastic_contact_conductance: None,
                plastic_contact_conductance: None,
                gap_conductance: None,
                radiation_conductance: None,
                gas: env.and_then(|e| e.gas.clone()),
                radiation: env.and_then(|e| e.radiation),
                mechanics,
            }
        }
    };
    // the environment's notes and warnings go with the mechanics' own, and so do the
    // case's (a library conductivity taken at the end of its table)
    let d = match &mut report.mechanics {
        Mechanics::Full(m) => &mut m.diagnostics,
        Mechanics::Approx(m) => &mut m.diagnostics,
        Mechanics::Conforming(m) => &mut m.diagnostics,
    };
    for x in env.iter().flat_map(|e| &e.diagnostics).chain(&inputs.notes) {
        d.push(x.clone());
    }
    Ok(report)
}

/// The thermal joint resistance of a case (model full, approx or both; a flat-flat joint
/// is answered by the conforming model whatever the model).
///
/// Every number of the result is finite (checked before it is returned).
pub fn thermal(case: &CaseSpec, solver: &Solver) -> Result<ThermalOutcome, SolveError> {
    let report = thermal_unchecked(case, solver)?;
    finite::check(&report)?;
    Ok(report)
}

fn thermal_unchecked(case: &CaseSpec, solver: &Solver) -> Result<ThermalOutcome, SolveError> {
    let model = case.choice::<Model>(Param::Model);
    if model != Model::Both || case.geometry()? == Geometry::Flat {
        return Ok(ThermalOutcome::One(Box::new(thermal_with(
            case, model, solver,
        )?)));
    }
    let approx = thermal_with(case, Model::Approx, solver)?;
    let full = thermal_with(case, Model::Full, solver)?;
    let (a, f) = match (&approx.resistance, &full.resistance) {
        (Some(a), Some(f)) => (a, f),
        _ => unreachable!("a curved contact always has resistances"),
    };
    Ok(ThermalOutcome::Both(Box::new(ThermalBoth {
        command: "thermal",
        model: Model::Both,
        relative_difference: ThermalDifferences {
            joint_resistance: a.joint_resistance / f.joint_resistance - 1.0,
            micro_resistance: a.micro_resistance / f.micro_resistance - 1.0,
        },
        full,
        approx,
    })))
}

/// The conforming model's report of a flat-flat joint, and the plastic mechanics' state
/// (the joint's own, or beside the summits' when the law has them: `None` when the plastic
/// microcontacts cannot carry the pressure the summits do).
fn conforming_report(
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

fn solve_flat_unchecked(case: &CaseSpec) -> Result<ConformingReport, SolveError> {
    if !case.law().capabilities().has_flat_mechanics {
        return Err(SolveError::Param(roughcontact_core::ParamError::conflict(
            roughcontact_core::message::Message::text("the mechanics of a flat-flat joint are those of plastic microcontacts (CMY); for elastic asperities ")
                .set(Param::AsperityModel, roughcontact_core::params::Choice::name(case.asperity_model()))
                .t(" the thermal command reports Mikic's conductance"),
        )));
    }
    conforming_report(case, &case.flat_joint_inputs()?).map(|(r, _)| r)
}

/// A gas's properties at the case's temperature, and its mean free path at the case's gas
/// pressure if given and above 0 (at 0 the path is unbounded: none, with a note).
///
/// Every number of the result is finite (checked before it is returned).
pub fn gas(case: &CaseSpec) -> Result<GasReport, SolveError> {
    let crate::case::GasInputs {
        gas,
        temperature: t,
        properties,
        notes,
        pressure,
    } = case.gas_inputs()?;
    let mut diagnostics = Diagnostics::default();
    diagnostics.extend(notes);
    // at 0 Pa (a vacuum) the mean free path is unbounded: none, and a note that says so
    let free_path_at = pressure.filter(|p| *p > 0.0);
    if pressure.is_some() && free_path_at.is_none() {
        diagnostics.push(roughcontact_core::diagnostics::Diagnostic::MeanFreePathUnbounded);
    }
    let report = GasReport {
        command: "gas",
        gas,
        temperature: t,
        valid_range: gas.range().map(|(a, b)| [a, b]),
        properties,
        beta: properties.beta(),
        pressure,
        mean_free_path: free_path_at.map(|p| properties.mean_free_path(t, p)),
        diagnostics,
    };
    finite::check(&report)?;
    Ok(report)
}

/// The inputs a thermal range may run over ([`thermal_range`]; `thermal --load A:B:log:N`,
/// Python's `thermal_range(over=...)`).
pub const THERMAL_RANGES: [Param; 2] = [Param::Load, Param::GasPressure];

/// The thermal model over a range of one parameter (`load` or `gas_pressure`): one row
/// per value, a failed solve as a row with its error (an invalid parameter is an error).
pub fn thermal_range(
    case: &CaseSpec,
    param: Param,
    values: &[f64],
    solver: &Solver,
) -> Result<Vec<ThermalRow>, SolveError> {
    if !THERMAL_RANGES.contains(&param) {
        return Err(SolveError::Param(
            roughcontact_core::error::ParamError::conflict(
                roughcontact_core::message::Message::text("a thermal range is over ")
                    .n(THERMAL_RANGES[0])
                    .t(" or ")
                    .n(THERMAL_RANGES[1]),
            ),
        ));
    }
    let model = match case.choice::<Model>(Param::Model) {
        Model::Both => Model::Full,
        m => m,
    };
    let mut rows = Vec::with_capacity(values.len());
    for &value in values {
        let mut c = case.clone();
        c.set(param, value)?;
        let load = c.load().map_or(f64::NAN, |l| l);
        let pressure = c.environment()?.and_then(|e| e.gas).map(|g| g.pressure);
        let pressure = pressure.or((param == Param::GasPressure).then_some(value));
        rows.push(match thermal_with(&c, model, solver) {
            Ok(r) => match &r.resistance {
                Some(x) => ThermalRow::of(load, pressure, x),
                None => ThermalRow::failed(load, pressure, "no area to give a resistance".into()),
            },
            Err(SolveError::Param(p)) => return Err(SolveError::Param(p)),
            Err(e) => ThermalRow::failed(load, pressure, e.to_string()),
        });
    }
    Ok(rows)
}

/// Plastic asperities, elastic asperities and Hertz for one case (the case needs the
/// microhardness and the summit parameters; each law sees only its own).
///
/// Every number of the result is finite (checked before it is returned).
pub fn compare(case: &CaseSpec, solver: &Solver) -> Result<CompareReport, SolveError> {
    let report = compare_unchecked(case, solver)?;
    finite::check(&report)?;
    Ok(report)
}

fn compare_unchecked(case: &CaseSpec, solver: &Solver) -> Result<CompareReport, SolveError> {
    let mut plastic = case.clone();
    plastic.remove(Param::SummitRadius);
    plastic.remove(Param::SummitDensity);
    plastic.remove(Param::YieldStrength);
    plastic.set_choice(Param::AsperityModel, AsperityModel::Plastic)?;
    let mut elastic = case.clone();
    for p in [
        Param::Hardness,
        Param::VickersC1,
        Param::VickersC2,
        Param::YieldStrength,
    ] {
        elastic.remove(p);
    }
    elastic.set_choice(Param::AsperityModel, AsperityModel::Elastic)?;
    let mut elastoplastic = case.clone();
    elastoplastic.set_choice(Param::AsperityModel, AsperityModel::Elastoplastic)?;
    if case.microhardness()?.is_none() {
        return Err(SolveError::Param(roughcontact_core::ParamError::missing(
            Param::Hardness,
            "compare needs the microhardness for the plastic model",
        )));
    }
    let p = solve_full(&plastic, solver)?;
    let e = solve_full(&elastic, solver)?;
    let ep = solve_full(&elastoplastic, solver)?;
    Ok(CompareReport {
        command: "compare",
        hertz: p.contact.hertz,
        alpha: p.contact.alpha,
        tau: p.contact.tau,
        greenwood_tripp: e.greenwood_tripp,
        relative_difference: Differences::of(&e.contact, &p.contact),
        plastic: p,
        elastic: e,
        elastoplastic: ep,
    })
}

/// The numeric fields of rows of `T` as columns, in the type's field order (from its
/// schema): `NaN` where a row is missing or a field is null. Whole numbers become `f64`.
pub fn numeric_columns<T: serde::Serialize + schemars::JsonSchema>(
    rows: &[Option<T>],
) -> Vec<(String, Vec<f64>)> {
    let schema = schemars::schema_for!(T);
    let numeric: Vec<String> = schema
        .get("properties")
        .and_then(|p| p.as_object())
        .map(|p| {
            p.iter()
                .filter(|(_, v)| {
                    let t = v.get("type");
                    let is = |name: &str| {
                        t.and_then(|t| t.as_str()) == Some(name)
                            || t.and_then(|t| t.as_array())
                                .is_some_and(|a| a.iter().any(|x| x.as_str() == Some(name)))
                    };
                    is("number") || is("integer")
                })
                .map(|(k, _)| k.clone())
                .collect()
        })
        .unwrap_or_default();
    let values: Vec<Option<serde_json::Value>> = rows
        .iter()
        .map(|r| r.as_ref().and_then(|r| serde_json::to_value(r).ok()))
        .collect();
    numeric
        .into_iter()
        .map(|name| {
            let col = values
                .iter()
                .map(|v| {
                    v.as_ref()
                        .and_then(|v| v.get(&name))
                        .and_then(|x| x.as_f64())
                        .unwrap_or(f64::NAN)
                })
                .collect();
            (name, col)
        })
        .collect()
}

/// One case of a batch of full-model solves ([`solve_batch`]): the scalar results (the
/// macrocontact's fields as in `solve`, flattened; its `hertz` object is not a column).
#[derive(Debug, Clone, PartialEq, serde::Serialize, schemars::JsonSchema)]
pub struct BatchRecord {
    /// P0, a_L, their ratios, alpha, tau, gamma.
    #[serde(flatten)]
    pub contact: Macrocontact,
    /// Approach u0, m.
    #[schemars(extend("x-unit" = "m"))]
    pub approach: f64,
    /// Load recovered, N.
    #[schemars(extend("x-unit" = "N"))]
    pub load: f64,
    /// Real contact area, m^2.
    #[schemars(extend("x-unit" = "m^2"))]
    pub real_contact_area: f64,
    /// Rings of the final grid.
    pub grid_points: usize,
    /// Estimated relative error of P0 and a_L (null for a fixed grid).
    pub error_estimate: Option<f64>,
}

impl BatchRecord {
    /// The record of a solution.
    pub fn of(s: &roughcontact_model::mechanics::solver::Solution) -> Self {
        Self {
            contact: Macrocontact::of(s),
            approach: s.approach,
            load: s.load,
            real_contact_area: s.real_contact_area,
            grid_points: s.convergence.grid_points,
            error_estimate: s.convergence.error_estimate,
        }
    }
}

/// The full model for many variations of one case: `base` with, for case `i`, each
/// `(key, values)` of `arrays` set to `values[i]` (SI; all arrays of one length). Input
/// errors are refused before anything is solved, with the element they are in (`None`:
/// the base case or the arrays' lengths); the solves run on all cores
/// ([`Solver::solve_many`], neighbours warm-starting each other), and each case's solve
/// error is its own entry.
#[allow(clippy::type_complexity)]
pub fn solve_batch(
    base: &CaseSpec,
    arrays: &[(roughcontact_core::params::Key, Vec<f64>)],
    solver: &Solver,
) -> Result<Vec<Result<BatchRecord, SolveError>>, (Option<usize>, roughcontact_core::ParamError)> {
    let n = arrays.first().map_or(1, |(_, v)| v.len());
    // held to the sweep-size limit, as a range of values is, before any case is built
    if n as u64 > roughcontact_core::limits::max_sweep_cases() {
        let key = arrays[0].0;
        return Err((
            None,
            roughcontact_core::ParamError::conflict(
                roughcontact_core::message::Message::default()
                    .n(key)
                    .t(format!(
                        " has {n} values: a batch has at most {}",
                        roughcontact_core::limits::sweep_limit_text()
                    )),
            ),
        ));
    }
    if let Some((key, v)) = arrays.iter().find(|(_, v)| v.len() != n) {
        return Err((
            None,
            roughcontact_core::ParamError::conflict(
                roughcontact_core::message::Message::text(
                    "every array of a batch has the same length: ",
                )
                .n(*key)
                .t(format!(" has {}, the first {n}", v.len())),
            ),
        ));
    }
    if base.choice_given(Param::Model) && base.choice::<Model>(Param::Model) != Model::Full {
        return Err((
            None,
            roughcontact_core::ParamError::invalid(
                Param::Model,
                f64::NAN,
                "a batch is solved by the full model only: leave model out (or give \"full\"); \
                 the approximate model is a closed form, cheap case by case",
            ),
        ));
    }
    let solver = base
        .solver_config()
        .map(|c| solver.with_config(c))
        .map_err(|e| (None, e))?;
    let mut problems = Vec::with_capacity(n);
    for i in 0..n {
        let mut case = base.clone();
        for (key, values) in arrays {
            case.set(*key, values[i]).map_err(|e| (Some(i), e))?;
        }
        problems.push(case.problem().map_err(|e| (Some(i), e))?);
    }
    Ok(solver
        .solve_many(&problems)
        .into_iter()
        .map(|r| {
            let record = BatchRecord::of(&r?);
            finite::check(&record)?;
            Ok(record)
        })
        .collect())
}

pub use crate::case::{surface, surface_map, surface_of};
