//! Models against measurements: data files read into cases of the vocabulary, every row
//! evaluated by the same commands users run ([`crate::report`]), statistics of the
//! relative errors `model / measured - 1`.
//!
//! * Thermal joint resistance of sphere-flat contacts in a vacuum ([`validate_thermal`]):
//!   the 205 points of `data/nonconforming-vacuum-bahrami2004.csv` (columns in
//!   `data/README.md`).
//! * Contact conductance of conforming (flat-flat) joints in a vacuum
//!   ([`validate_conforming`]): Hegazy's 207 points, `data/conforming-vacuum-hegazy1985.csv`.
//! * Joint conductance of conforming joints in a gas ([`validate_gas`]).
//!
//! Nothing here is fitted to the data. The files are read into rows with the case
//! resolution ([`crate::case::data`]); reading files is the caller's.

use std::collections::BTreeMap;

use schemars::JsonSchema;
use serde::Serialize;

use crate::case::data::{ConformingDataRow, GasDataRow, ThermalDataRow};
use crate::case::CaseSpec;
use crate::report::{self, Model, ThermalOutcome};
use roughcontact_core::error::SolveError;
use roughcontact_core::params::Param;
use roughcontact_model::mechanics::micro::AsperityModel;
use roughcontact_model::mechanics::solver::Solver;

/// A data row the model could not evaluate: its id and why.
#[derive(Debug, Clone, PartialEq)]
pub struct RowFailure {
    /// The row's `case_id`.
    pub case_id: String,
    /// What failed.
    pub error: SolveError,
}

impl std::fmt::Display for RowFailure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "case {}: {}", self.case_id, self.error)
    }
}

impl std::error::Error for RowFailure {}

/// `evaluate` on every row, in parallel (rayon), in the rows' order; `progress` is called
/// once per row as it finishes. The first failure (in row order) is returned.
fn each_row<R: Sync, T: Send>(
    rows: &[R],
    progress: &(dyn Fn() + Sync),
    id: impl Fn(&R) -> String + Sync,
    evaluate: impl Fn(&R) -> Result<T, SolveError> + Sync,
) -> Result<Vec<T>, RowFailure> {
    use rayon::prelude::*;
    rows.par_iter()
        .map(|row| {
            let out = evaluate(row).map_err(|error| RowFailure {
                case_id: id(row),
                error,
            });
            progress();
            out
        })
        .collect()
}

/// The statistics every validation reports of a set of points, in one shape: the RMS and
/// the mean of the relative errors `model / measured - 1` and the geometric mean of
/// `model / measured`.
#[derive(Debug, Default, Clone, Copy, PartialEq, Serialize, JsonSchema)]
pub struct Stats {
    /// Number of points.
    pub points: usize,
    /// RMS of model / measured - 1.
    pub rms_relative_error: f64,
    /// Mean of model / measured - 1.
    pub mean_relative_error: f64,
    /// Geometric mean of model / measured (1 for no points).
    pub geometric_mean_ratio: f64,
}

impl Stats {
    /// The statistics of `errors`.
    pub fn of(errors: &[f64]) -> Self {
        let n = errors.len();
        if n == 0 {
            return Self {
                geometric_mean_ratio: 1.0,
                ..Self::default()
            };
        }
        Self {
            points: n,
            rms_relative_error: (errors.iter().map(|e| e * e).sum::<f64>() / n as f64).sqrt(),
            mean_relative_error: errors.iter().sum::<f64>() / n as f64,
            geometric_mean_ratio: (errors.iter().map(|e| e.ln_1p()).sum::<f64>() / n as f64).exp(),
        }
    }
}

/// One data row evaluated: measured and modelled joint resistances, K/W.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct ThermalPoint {
    /// Point id.
    pub case_id: String,
    /// Experimental programme.
    pub programme: String,
    /// Measured R_j, K/W.
    #[schemars(extend("x-unit" = "K/W"))]
    pub measured: f64,
    /// Compact model's R_j, K/W.
    #[schemars(extend("x-unit" = "K/W"))]
    pub compact: f64,
    /// Full-model variant's R_j, K/W, if the full model solved the case.
    #[schemars(extend("x-unit" = "K/W"))]
    pub full: Option<f64>,
    /// Why the full model did not answer.
    pub full_error: Option<String>,
    /// The full model's R_j with the chosen asperity law (its summits from the row's sigma
    /// and m by [`roughcontact_model::surfaces::surface::summits_from_roughness`]), K/W; `null` for
    /// the plastic law (the `full` column).
    #[schemars(extend("x-unit" = "K/W"))]
    pub law: Option<f64>,
    /// Why the full model with the chosen law did not answer.
    pub law_error: Option<String>,
}

/// Statistics of one programme (or all).
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct Group {
    /// Programme name ("all" overall).
    pub programme: String,
    /// Compact model.
    pub compact: Stats,
    /// Full-model variant.
    pub full: Stats,
    /// The full model with the chosen asperity law (`null` for the plastic law).
    pub law: Option<Stats>,
}

/// The compact model against the thesis' own tabulated model columns.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct ThesisAgreement {
    /// R_s.
    pub micro_resistance: Stats,
    /// R_L.
    pub macro_resistance: Stats,
    /// R_j.
    pub joint_resistance: Stats,
}

/// `validate thermal`: the thermal model against measured joint resistances.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct ThermalValidation {
    /// "validate thermal".
    pub command: &'static str,
    /// The data file as named by the caller.
    pub data: String,
    /// The asperity law of the `law` columns (`plastic`: none beside CMY's).
    pub asperity_model: AsperityModel,
    /// All points.
    pub overall: Group,
    /// Per programme, by name.
    pub programmes: Vec<Group>,
    /// Compact model vs the thesis' tabulated model (rounded to about two decimals).
    pub thesis_agreement: ThesisAgreement,
    /// Every point.
    pub points: Vec<ThermalPoint>,
}

/// The resistances of a one-model thermal result (sphere-flat rows always have them).
fn resistances(
    outcome: ThermalOutcome,
) -> Option<roughcontact_model::heat::thermal::ThermalResistance> {
    match outcome {
        ThermalOutcome::One(r) => r.resistance,
        ThermalOutcome::Both(b) => b.full.resistance,
    }
}

/// The row's case with the asperity law `law` in place of the plastic microcontacts: its
/// summits from the row's sigma and m ([`roughcontact_model::surfaces::surface::summits_from_roughness`]),
/// the yield strength from its microhardness, Poisson's ratio 0.3 (the rows give none).
/// `None` for the plastic law (the rows' own).
fn with_law(
    case: &CaseSpec,
    law: AsperityModel,
) -> Result<Option<CaseSpec>, roughcontact_core::ParamError> {
    check_validation_law(law)?;
    if law == AsperityModel::default() {
        return Ok(None);
    }
    let mut case = case.clone();
    let (sigma, m) = match case.geometry()? {
        crate::case::Geometry::Flat => {
            let s = case.flat_surface()?;
            (s.roughness, s.slope)
        }
        _ => {
            let c = case.contact(true)?;
            (c.roughness(), c.slope())
        }
    };
    let (beta, eta) = roughcontact_model::surfaces::surface::summits_from_roughness(sigma, m);
    case.set(Param::SummitRadius, beta)?;
    case.set(Param::SummitDensity, eta)?;
    case.set_choice(Param::AsperityModel, law)?;
    Ok(Some(case))
}

/// Whether `law` can stand beside the plastic law in a validation (its inputs from a row's
/// sigma, m and microhardness): a law whose [`Capabilities::validates`] says so (the
/// elastic-plastic summits). The elastic law is refused: its flat-flat conductance is
/// Mikic's correlation (the conforming validation's rows report it beside CMY's in
/// `thermal`), and its summits have no microhardness to take.
///
/// [`Capabilities::validates`]: crate::case::laws::Capabilities::validates
pub fn check_validation_law(law: AsperityModel) -> Result<(), roughcontact_core::ParamError> {
    use crate::case::laws::{self, LAWS};
    if laws::law(law).capabilities().validates {
        return Ok(());
    }
    // "a validation takes A or B (or C, ...)": the laws that validate, from the registry
    let mut takes = roughcontact_core::message::Message::text("a validation takes ");
    let validating: Vec<_> = LAWS.iter().filter(|l| l.capabilities().validates).collect();
    for (i, l) in validating.iter().enumerate() {
        takes = match i {
            0 => takes,
            1 => takes.t(" or "),
            2 => takes.t(" (or "),
            _ => takes.t(", or "),
        }
        .then(laws::setting(l.model()));
    }
    if validating.len() > 2 {
        takes = takes.t(")");
    }
    Err(roughcontact_core::ParamError::conflict(takes.t(format!(
        ": the {} summits take no microhardness, and the rows give no summits",
        roughcontact_core::params::Choice::name(law)
    ))))
}

/// Evaluates every row with the compact model (`thermal`, model approx) and the
/// full-model variant (`thermal`, model full, CMY correlation), and, for a law other than
/// the plastic one, the full model with that law; gathers the statistics. `data` names the
/// file in the report.
pub fn validate_thermal(
    rows: &[ThermalDataRow],
    data: &str,
    solver: &Solver,
    law: AsperityModel,
    progress: &(dyn Fn() + Sync),
) -> Result<ThermalValidation, RowFailure> {
    let evaluated = each_row(
        rows,
        progress,
        |row| row.case_id.clone(),
        |row| {
            let mut case = row.case()?;
            case.set_choice(Param::Model, Model::Approx)?;
            let compact = resistances(report::thermal(&case, solver)?).ok_or_else(|| {
                roughcontact_core::ParamError::invalid(
                    Param::Radius,
                    row.rho_m,
                    "must be finite: a row of sphere-flat data is a curved contact",
                )
            })?;
            case.set_choice(Param::Model, Model::Full)?;
            let joint = |case: &CaseSpec| match report::thermal(case, solver) {
                Ok(o) => Ok((resistances(o).map(|r| r.joint_resistance), None)),
                Err(SolveError::Param(p)) => Err(SolveError::Param(p)),
                Err(e) => Ok((None, Some(e.to_string()))),
            };
            let (full, full_error) = joint(&case)?;
            let (with, law_error) = match with_law(&case, law)? {
                Some(c) => joint(&c)?,
                None => (None, None),
            };
            Ok((
                ThermalPoint {
                    case_id: row.case_id.clone(),
                    programme: row.programme(),
                    measured: row.r_exp,
                    compact: compact.joint_resistance,
                    full,
                    full_error,
                    law: with,
                    law_error,
                },
                compact,
            ))
        },
    )?;
    let rel = |ours: f64, theirs: f64| (theirs != 0.0).then(|| ours / theirs - 1.0);
    let (mut rs, mut rl, mut rj) = (Vec::new(), Vec::new(), Vec::new());
    for ((_, compact), row) in evaluated.iter().zip(rows) {
        rs.extend(rel(compact.micro_resistance, row.thesis_rs));
        rl.extend(rel(compact.macro_resistance, row.thesis_rl));
        rj.extend(rel(compact.joint_resistance, row.thesis_rj));
    }
    let points: Vec<ThermalPoint> = evaluated.into_iter().map(|(p, _)| p).collect();
    let group = |name: &str, pts: &[&ThermalPoint]| Group {
        programme: name.to_string(),
        compact: Stats::of(
            &pts.iter()
                .map(|p| p.compact / p.measured - 1.0)
                .collect::<Vec<_>>(),
        ),
        full: Stats::of(
            &pts.iter()
                .filter_map(|p| p.full.map(|f| f / p.measured - 1.0))
                .collect::<Vec<_>>(),
        ),
        law: (law != AsperityModel::default()).then(|| {
            Stats::of(
                &pts.iter()
                    .filter_map(|p| p.law.map(|f| f / p.measured - 1.0))
                    .collect::<Vec<_>>(),
            )
        }),
    };
    let mut by: BTreeMap<String, Vec<&ThermalPoint>> = BTreeMap::new();
    for p in &points {
        by.entry(p.programme.clone()).or_default().push(p);
    }
    let programmes = by.iter().map(|(name, pts)| group(name, pts)).collect();
    let all: Vec<&ThermalPoint> = points.iter().collect();
    let overall = group("all", &all);
    Ok(ThermalValidation {
        command: "validate thermal",
        data: data.to_string(),
        asperity_model: law,
        overall,
        programmes,
        thesis_agreement: ThesisAgreement {
            micro_resistance: Stats::of(&rs),
            macro_resistance: Stats::of(&rl),
            joint_resistance: Stats::of(&rj),
        },
        points,
    })
}

/// Errors of one specimen pair.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct SpecimenErrors {
    /// The specimen pair.
    pub specimen: String,
    /// Its errors.
    #[serde(flatten)]
    pub errors: Stats,
}

/// The errors of one microhardness variant, overall and per specimen.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct VariantErrors {
    /// All points.
    pub overall: Stats,
    /// Per specimen pair.
    pub specimens: Vec<SpecimenErrors>,
}

/// One point of a conforming validation.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct ConformingPoint {
    /// Point id.
    pub case_id: String,
    /// Specimen pair.
    pub specimen: String,
    /// Nominal pressure, Pa.
    #[schemars(extend("x-unit" = "Pa"))]
    pub pressure: f64,
    /// Measured h_c, W/(m^2 K).
    #[schemars(extend("x-unit" = "W/(m^2 K)"))]
    pub measured: f64,
    /// Model h_c with the implicit microhardness, W/(m^2 K).
    #[schemars(extend("x-unit" = "W/(m^2 K)"))]
    pub implicit: f64,
    /// Model h_c with Song and Yovanovich's explicit microhardness, W/(m^2 K).
    #[schemars(extend("x-unit" = "W/(m^2 K)"))]
    pub explicit: f64,
    /// Model h_c with the chosen asperity law (its summits from the row's sigma and m, the
    /// yield strength from the implicit microhardness), W/(m^2 K); `null` for the plastic
    /// law.
    #[schemars(extend("x-unit" = "W/(m^2 K)"))]
    pub law: Option<f64>,
}

/// `validate conforming`: the conforming model's contact conductance against measurements.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct ConformingValidation {
    /// "validate conforming".
    pub command: &'static str,
    /// The data file as named by the caller.
    pub data: String,
    /// The variant of `overall` and `specimens`: the implicit microhardness (the default).
    pub hardness_method: roughcontact_model::mechanics::conforming::HardnessMethod,
    /// All points (implicit microhardness).
    pub overall: Stats,
    /// Per specimen pair (implicit microhardness).
    pub specimens: Vec<SpecimenErrors>,
    /// With Song and Yovanovich's explicit microhardness.
    pub explicit: VariantErrors,
    /// The asperity law of `law` (`plastic`: none beside CMY's).
    pub asperity_model: AsperityModel,
    /// With the chosen asperity law (`null` for the plastic law).
    pub law: Option<VariantErrors>,
    /// Every point.
    pub points: Vec<ConformingPoint>,
}

fn variant(points: &[ConformingPoint], model: fn(&ConformingPoint) -> f64) -> VariantErrors {
    let err = |p: &ConformingPoint| model(p) / p.measured - 1.0;
    let points: Vec<&ConformingPoint> = points.iter().filter(|p| model(p).is_finite()).collect();
    let points = &points;
    let mut by: BTreeMap<String, Vec<f64>> = BTreeMap::new();
    for p in points {
        by.entry(p.specimen.clone()).or_default().push(err(p));
    }
    VariantErrors {
        overall: Stats::of(&points.iter().map(|p| err(p)).collect::<Vec<_>>()),
        specimens: by
            .into_iter()
            .map(|(specimen, e)| SpecimenErrors {
                specimen,
                errors: Stats::of(&e),
            })
            .collect(),
    }
}

/// Evaluates every row with the conforming model (`thermal` on a flat-flat case, CMY
/// correlation) with the implicit and the explicit microhardness, and, for a law other
/// than the plastic one, with that law's summits.
pub fn validate_conforming(
    rows: &[ConformingDataRow],
    data: &str,
    solver: &Solver,
    law: AsperityModel,
    progress: &(dyn Fn() + Sync),
) -> Result<ConformingValidation, RowFailure> {
    use roughcontact_model::mechanics::conforming::HardnessMethod;
    let points = each_row(
        rows,
        progress,
        |row| row.case_id.clone(),
        |row| {
            let mut case = row.case()?;
            let mut h = [0.0; 2];
            for (i, method) in [HardnessMethod::Implicit, HardnessMethod::Explicit]
                .into_iter()
                .enumerate()
            {
                case.set_choice(Param::ConformingHardness, method)?;
                let conductance = match report::thermal(&case, solver)? {
                    ThermalOutcome::One(r) => r.contact_conductance,
                    ThermalOutcome::Both(b) => b.full.contact_conductance,
                };
                // a flat-flat joint always has a contact conductance; a finite one is checked
                // by the report
                h[i] = conductance.ok_or(SolveError::NonFinite {
                    quantity: "contact_conductance",
                    value: f64::NAN,
                })?;
            }
            let with = match with_law(&row.case()?, law)? {
                Some(c) => match report::thermal(&c, solver)? {
                    ThermalOutcome::One(r) => r.contact_conductance,
                    ThermalOutcome::Both(b) => b.full.contact_conductance,
                },
                None => None,
            };
            Ok(ConformingPoint {
                case_id: row.case_id.clone(),
                specimen: row.specimen(),
                pressure: row.pressure_mpa * 1e6,
                measured: row.h_measured,
                implicit: h[0],
                explicit: h[1],
                law: with,
            })
        },
    )?;
    let implicit = variant(&points, |p| p.implicit);
    Ok(ConformingValidation {
        command: "validate conforming",
        data: data.to_string(),
        hardness_method: HardnessMethod::Implicit,
        overall: implicit.overall,
        specimens: implicit.specimens,
        explicit: variant(&points, |p| p.explicit),
        asperity_model: law,
        law: (law != AsperityModel::default())
            .then(|| variant(&points, |p| p.law.unwrap_or(f64::NAN))),
        points,
    })
}

/// The rarefaction regime of a gap by `M / Y`.
pub fn rarefaction_regime(m_over_y: f64) -> &'static str {
    if m_over_y < 0.1 {
        "continuum (M/Y < 0.1)"
    } else if m_over_y < 10.0 {
        "transition (0.1 <= M/Y < 10)"
    } else {
        "free molecular (M/Y >= 10)"
    }
}

/// One point of the gas validation.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct GasPoint {
    /// Point id.
    pub case_id: String,
    /// The gas.
    pub gas: roughcontact_model::heat::gas::Gas,
    /// Gas parameter over mean-plane separation, M/Y.
    pub gas_parameter_over_separation: f64,
    /// Rarefaction regime.
    pub regime: String,
    /// Measured h_j, W/(m^2 K).
    #[schemars(extend("x-unit" = "W/(m^2 K)"))]
    pub measured: f64,
    /// Model h_j = measured h_c (vacuum) + h_g, lumped form, W/(m^2 K).
    #[schemars(extend("x-unit" = "W/(m^2 K)"))]
    pub lumped: f64,
    /// The same with the integral form.
    #[schemars(extend("x-unit" = "W/(m^2 K)"))]
    pub integral: f64,
}

/// Geometric means of model/measured.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct GasGroup {
    /// The group (a gas, a regime or "all").
    pub group: String,
    /// The lumped form of h_g against the measurements.
    pub lumped: Stats,
    /// The integral form.
    pub integral: Stats,
}

/// `validate gas`: the gap conductance against joints measured in a gas.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct GasValidation {
    /// "validate gas".
    pub command: &'static str,
    /// The data file.
    pub data: String,
    /// All points.
    pub overall: GasGroup,
    /// Per gas.
    pub gases: Vec<GasGroup>,
    /// Per rarefaction regime.
    pub regimes: Vec<GasGroup>,
    /// Every point.
    pub points: Vec<GasPoint>,
}

/// The gas model against a gas-gap data file: each row's h_j is modelled as the pair's
/// measured vacuum contact conductance plus the gap conductance `h_g(Y)` at the conforming
/// model's mean-plane separation (so that only the gas model is tested), with both forms
/// of `h_g`; geometric means of model / measured overall, per gas and per rarefaction
/// regime. Nothing is fitted.
pub fn validate_gas(
    rows: &[GasDataRow],
    data: &str,
    progress: &(dyn Fn() + Sync),
) -> Result<GasValidation, RowFailure> {
    use roughcontact_model::heat::gap::GapConductance;
    use roughcontact_model::mechanics::conforming::{Conforming, HardnessMethod};
    let points = each_row(
        rows,
        progress,
        |r| r.case_id.clone(),
        |r| {
            let c = &r.case;
            let surface = c.flat_surface()?;
            let np = c.nominal_pressure()?;
            let joint = Conforming::new(
                surface.roughness,
                surface.slope,
                c.required_microhardness()?,
                HardnessMethod::Implicit,
            )?;
            let y = joint.at_pressure(np.pressure, np.from)?.separation;
            let env = c.environment()?;
            let gas = env.and_then(|e| e.gas).ok_or(SolveError::NonFinite {
                quantity: "gas",
                value: f64::NAN,
            })?;
            let h = |form| {
                let mut g = gas.gap_gas();
                g.form = form;
                r.h_vacuum + g.local(y, surface.roughness)
            };
            let m_over_y = gas.gas_parameter / y;
            Ok(GasPoint {
                case_id: r.case_id.clone(),
                gas: r.gas,
                gas_parameter_over_separation: m_over_y,
                regime: rarefaction_regime(m_over_y).to_string(),
                measured: r.h_measured,
                lumped: h(GapConductance::Lumped),
                integral: h(GapConductance::Integral),
            })
        },
    )?;
    let group = |name: &str, pts: &[&GasPoint]| {
        let stats = |f: fn(&GasPoint) -> f64| {
            Stats::of(
                &pts.iter()
                    .map(|p| f(p) / p.measured - 1.0)
                    .collect::<Vec<_>>(),
            )
        };
        GasGroup {
            group: name.to_string(),
            lumped: stats(|p| p.lumped),
            integral: stats(|p| p.integral),
        }
    };
    let by = |key: &dyn Fn(&GasPoint) -> String| {
        let mut m: BTreeMap<String, Vec<&GasPoint>> = BTreeMap::new();
        for p in &points {
            m.entry(key(p)).or_default().push(p);
        }
        m.iter().map(|(k, v)| group(k, v)).collect::<Vec<_>>()
    };
    let all: Vec<&GasPoint> = points.iter().collect();
    Ok(GasValidation {
        command: "validate gas",
        data: data.to_string(),
        overall: group("all", &all),
        gases: by(&|p| roughcontact_core::params::Choice::name(p.gas).to_string()),
        regimes: by(&|p| p.regime.clone()),
        points,
    })
}
