//! Models against measurements: data files read into cases of the vocabulary, every row
//! evaluated by the same commands users run ([`crate::report`]), statistics of the
//! relative errors `model / measured - 1`.
//!
//! * Thermal joint resistance of sphere-flat contacts in a vacuum
//!   ([`read_thermal_data`], [`validate_thermal`]): the 205 points of
//!   `data/nonconforming-vacuum-bahrami2004.csv` (columns in `data/README.md`).
//! * Contact conductance of conforming (flat-flat) joints in a vacuum
//!   ([`read_conforming_data`], [`validate_conforming`]): Hegazy's 207 points,
//!   `data/conforming-vacuum-hegazy1985.csv`.
//!
//! Nothing here is fitted to the data. Text is parsed here; reading files is the caller's.

use std::collections::BTreeMap;

use schemars::JsonSchema;
use serde::Serialize;

use crate::case::CaseSpec;
use crate::report::{self, Model, ThermalOutcome};
use roughcontact_core::error::SolveError;
use roughcontact_core::params::Param;
pub use roughcontact_model::datafile::DataError;
use roughcontact_model::datafile::{read_rows, FieldError, Fields};
use roughcontact_model::micro::AsperityModel;
use roughcontact_model::solver::Solver;

/// A case input of a data row in the file's unit (`scale` to SI), checked by the
/// parameter's rules and set on `case`; returns the value as in the file.
fn input(
    row: &mut Fields,
    case: &mut CaseSpec,
    column: &str,
    param: Param,
    scale: f64,
) -> Result<f64, FieldError> {
    let value = row.number(column, false, |_| true, "a number")?;
    case.set(param, value * scale)
        .map_err(|e| FieldError::new(column, e.to_string()))?;
    row.note_input(param, column);
    Ok(value)
}

/// A step of resolving a row's case; a refused parameter names its column.
fn resolved<T>(
    row: &Fields,
    step: Result<T, roughcontact_core::ParamError>,
) -> Result<T, FieldError> {
    step.map_err(|e| {
        let column = match e.param() {
            Some(roughcontact_core::params::Name::Key(k)) => row.column_of(k.param),
            _ => None,
        };
        FieldError::new(column.unwrap_or("inputs"), e.to_string())
    })
}

/// One row of a thermal data file (sphere-flat, vacuum): the case it describes and the
/// values the validation compares with. Every value was checked when the file was read.
#[derive(Debug, Clone, PartialEq)]
pub struct ThermalDataRow {
    /// Point id.
    pub case_id: String,
    /// Specimen label; its first word names the programme.
    pub test: String,
    /// The inputs as a case of the vocabulary (SI).
    pub case: CaseSpec,
    /// Radius of curvature rho, m (for the thesis' alpha and tau).
    pub rho_m: f64,
    /// Measured R_j, K/W.
    pub r_exp: f64,
    /// The thesis model's R_s, K/W (0 where not tabulated).
    pub thesis_rs: f64,
    /// The thesis model's R_L, K/W.
    pub thesis_rl: f64,
    /// The thesis model's R_j, K/W.
    pub thesis_rj: f64,
    /// Every field of the row as text (for checks of the file's rounding).
    pub text: BTreeMap<String, String>,
}

impl ThermalDataRow {
    fn read(row: &mut Fields) -> Result<Self, FieldError> {
        let mut case = CaseSpec::new();
        input(row, &mut case, "force_N", Param::Load, 1.0)?;
        input(row, &mut case, "E_eff_GPa", Param::Modulus, 1e9)?;
        let rho_m = input(row, &mut case, "rho_m", Param::Radius, 1.0)?;
        input(row, &mut case, "sigma_eff_um", Param::Roughness, 1e-6)?;
        input(row, &mut case, "slope_eff", Param::Slope, 1.0)?;
        input(row, &mut case, "c1_GPa", Param::VickersC1, 1e9)?;
        input(row, &mut case, "c2", Param::VickersC2, 1.0)?;
        input(row, &mut case, "k_s_W_mK", Param::Conductivity, 1.0)?;
        input(row, &mut case, "b_L_mm", Param::BodyRadius, 1e-3)?;
        // the rules of every parameter, as the thermal command applies them
        resolved(row, case.problem())?;
        resolved(row, case.required_microhardness())?;
        resolved(row, case.effective_conductivity())?;
        resolved(row, case.body_radius())?;
        // 0 marks a value the thesis does not tabulate
        let tabulated = |row: &mut Fields, column| {
            row.number(column, true, |x| x >= 0.0, ">= 0 (0 = not tabulated)")
        };
        Ok(Self {
            case_id: row.text("case_id")?,
            test: row.text("test")?,
            case,
            rho_m,
            r_exp: row.measured("R_exp_K_W")?,
            thesis_rs: tabulated(row, "thesis_R_s_K_W")?,
            thesis_rl: tabulated(row, "thesis_R_L_K_W")?,
            thesis_rj: tabulated(row, "thesis_R_j_K_W")?,
            text: row.all(),
        })
    }

    /// The row as a case of the vocabulary (SI).
    pub fn case(&self) -> Result<CaseSpec, roughcontact_core::ParamError> {
        Ok(self.case.clone())
    }

    /// The experimental programme, from the first word of the test label.
    pub fn programme(&self) -> String {
        let first = self.test.split_whitespace().next().unwrap_or("");
        match first {
            "CC" => "Clausing and Chao",
            "FG" => "Fletcher and Gyorog",
            "McM&M" => "McMillan and Mikic",
            "M&R" => "Mikic and Rohsenow",
            "S&G" => "Smuda and Gyorog",
            other => other,
        }
        .to_string()
    }
}

/// Reads the text of a thermal data file (header row; extra columns are ignored). Every
/// value is checked: case inputs by the parameters' rules, measured values positive and
/// finite; an error names the line and column.
pub fn read_thermal_data(text: &str) -> Result<Vec<ThermalDataRow>, DataError> {
    read_rows(text, "data", |row| ThermalDataRow::read(row).map(Some))
}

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

/// The 205 vacuum measurements of Bahrami's thesis shipped in the library
/// (data/nonconforming-vacuum-bahrami2004.csv, a link to the crate's own copy so that a
/// packaged crate, or the Python sdist, carries it): the model error of uncertainty runs.
pub const THERMAL_DATA: &str = include_str!("../../data/nonconforming-vacuum-bahrami2004.csv");

/// The 207 flat-flat vacuum measurements of Hegazy (1985), as `data/` ships them (the
/// learned model error of a flat joint's calibration comes from them).
pub const CONFORMING_DATA: &str = include_str!("../../data/conforming-vacuum-hegazy1985.csv");

/// RMS and mean of relative errors.
#[derive(Debug, Default, Clone, Copy, PartialEq, Serialize, JsonSchema)]
pub struct Stats {
    /// Number of points.
    pub points: usize,
    /// RMS of model / measured - 1.
    pub rms_relative_error: f64,
    /// Mean of model / measured - 1.
    pub mean_relative_error: f64,
}

impl Stats {
    /// The statistics of `errors`.
    pub fn of(errors: &[f64]) -> Self {
        let n = errors.len();
        if n == 0 {
            return Self::default();
        }
        Self {
            points: n,
            rms_relative_error: (errors.iter().map(|e| e * e).sum::<f64>() / n as f64).sqrt(),
            mean_relative_error: errors.iter().sum::<f64>() / n as f64,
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
    /// and m by [`roughcontact_model::surface::summits_from_roughness`]), K/W; `null` for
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
fn resistances(outcome: ThermalOutcome) -> Option<roughcontact_model::thermal::ThermalResistance> {
    match outcome {
        ThermalOutcome::One(r) => r.resistance,
        ThermalOutcome::Both(b) => b.full.resistance,
    }
}

/// The row's case with the asperity law `law` in place of the plastic microcontacts: its
/// summits from the row's sigma and m ([`roughcontact_model::surface::summits_from_roughness`]),
/// the yield strength from its microhardness, Poisson's ratio 0.3 (the rows give none).
/// `None` for the plastic law (the rows' own).
fn with_law(
    case: &CaseSpec,
    law: AsperityModel,
) -> Result<Option<CaseSpec>, roughcontact_core::ParamError> {
    check_validation_law(law)?;
    if law == AsperityModel::Plastic {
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
    let (beta, eta) = roughcontact_model::surface::summits_from_roughness(sigma, m);
    case.set(Param::SummitRadius, beta)?;
    case.set(Param::SummitDensity, eta)?;
    case.set_choice(Param::AsperityModel, law)?;
    Ok(Some(case))
}

/// Whether `law` can stand beside the plastic law in a validation (its inputs from a row's
/// sigma, m and microhardness): the elastic-plastic summits. The elastic law is refused:
/// its flat-flat conductance is Mikic's correlation (the conforming validation's rows
/// report it beside CMY's in `thermal`), and its summits have no microhardness to take.
pub fn check_validation_law(law: AsperityModel) -> Result<(), roughcontact_core::ParamError> {
    match law {
        AsperityModel::Plastic | AsperityModel::Elastoplastic | AsperityModel::KogutEtsion => {
            Ok(())
        }
        _ => Err(roughcontact_core::ParamError::conflict(
            roughcontact_core::message::Message::text("a validation takes ")
                .set(Param::AsperityModel, "plastic")
                .t(" or ")
                .set(Param::AsperityModel, "elastoplastic")
                .t(" (or ")
                .set(Param::AsperityModel, "kogut_etsion")
                .t("): the elastic summits take no microhardness, and the rows give no summits"),
        )),
    }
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
        law: (law != AsperityModel::Plastic).then(|| {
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

/// One row of a conforming (flat-flat) data file: the case it describes and the measured
/// conductance. Extra columns are ignored; every value was checked when the file was read.
#[derive(Debug, Clone, PartialEq)]
pub struct ConformingDataRow {
    /// Point id; the specimen pair is the part before the last `-`.
    pub case_id: String,
    /// The inputs as a flat-flat case of the vocabulary (SI).
    pub case: CaseSpec,
    /// Nominal pressure, MPa.
    pub pressure_mpa: f64,
    /// Measured contact conductance, W/(m^2 K).
    pub h_measured: f64,
    /// The specimens' material (`material_a`), if the file names it.
    pub material: Option<String>,
    /// The experimental programme: the `source` column's "data orig. NAME" (or the whole
    /// source), if the file has one.
    pub programme: Option<String>,
}

impl ConformingDataRow {
    fn read(row: &mut Fields) -> Result<Self, FieldError> {
        let mut case = CaseSpec::new();
        let pressure_mpa = input(row, &mut case, "pressure_MPa", Param::Pressure, 1e6)?;
        input(row, &mut case, "sigma_eff_um", Param::Roughness, 1e-6)?;
        input(row, &mut case, "slope_eff", Param::Slope, 1.0)?;
        input(row, &mut case, "c1_GPa", Param::VickersC1, 1e9)?;
        input(row, &mut case, "c2", Param::VickersC2, 1.0)?;
        input(row, &mut case, "k_s_W_mK", Param::Conductivity, 1.0)?;
        // optional: only the plasticity index uses it
        if row.has("E_eff_GPa") {
            input(row, &mut case, "E_eff_GPa", Param::Modulus, 1e9)?;
        }
        resolved(row, case.set(Param::Radius, f64::INFINITY))?;
        // the rules of every parameter, as the conforming command applies them
        resolved(row, case.nominal_pressure())?;
        resolved(row, case.flat_surface())?;
        resolved(row, case.required_microhardness())?;
        resolved(row, case.effective_conductivity())?;
        if row.has("E_eff_GPa") {
            resolved(row, case.effective_modulus())?;
        }
        Ok(Self {
            case_id: row.text("case_id")?,
            case,
            pressure_mpa,
            h_measured: row.measured("h_measured_W_m2K")?,
            material: if row.has("material_a") {
                Some(row.text("material_a")?)
            } else {
                None
            },
            programme: if row.has("source") {
                let s = row.text("source")?;
                Some(match s.split_once("data orig. ") {
                    Some((_, name)) => name.trim_end_matches(')').trim().to_string(),
                    None => s,
                })
            } else {
                None
            },
        })
    }

    /// The row as a flat-flat case of the vocabulary (SI).
    pub fn case(&self) -> Result<CaseSpec, roughcontact_core::ParamError> {
        Ok(self.case.clone())
    }

    /// The specimen pair: the id before its last `-`.
    pub fn specimen(&self) -> String {
        match self.case_id.rsplit_once('-') {
            Some((s, _)) => s.to_string(),
            None => self.case_id.clone(),
        }
    }
}

/// Reads the text of a conforming data file (header row; extra columns are ignored), with
/// the checks of [`read_thermal_data`].
pub fn read_conforming_data(text: &str) -> Result<Vec<ConformingDataRow>, DataError> {
    read_rows(text, "data", |row| ConformingDataRow::read(row).map(Some))
}

/// Relative errors `model / measured - 1` of a set of points, as fractions.
#[derive(Debug, Default, Clone, Copy, PartialEq, Serialize, JsonSchema)]
pub struct Errors {
    /// Number of points.
    pub points: usize,
    /// RMS.
    pub rms: f64,
    /// Mean.
    pub mean: f64,
}

impl Errors {
    /// The statistics of `errors`.
    pub fn of(errors: &[f64]) -> Self {
        let s = Stats::of(errors);
        Self {
            points: s.points,
            rms: s.rms_relative_error,
            mean: s.mean_relative_error,
        }
    }
}

/// Errors of one specimen pair.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct SpecimenErrors {
    /// The specimen pair.
    pub specimen: String,
    /// Its errors.
    #[serde(flatten)]
    pub errors: Errors,
}

/// The errors of one microhardness variant, overall and per specimen.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct VariantErrors {
    /// All points.
    pub overall: Errors,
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
    pub hardness_method: roughcontact_model::conforming::HardnessMethod,
    /// All points (implicit microhardness).
    pub overall: Errors,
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
        overall: Errors::of(&points.iter().map(|p| err(p)).collect::<Vec<_>>()),
        specimens: by
            .into_iter()
            .map(|(specimen, e)| SpecimenErrors {
                specimen,
                errors: Errors::of(&e),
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
    use roughcontact_model::conforming::HardnessMethod;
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
        law: (law != AsperityModel::Plastic)
            .then(|| variant(&points, |p| p.law.unwrap_or(f64::NAN))),
        points,
    })
}

/// The microhardness of Hegazy's (1985) SS 304 and Ni 200 specimens as tabulated in
/// `data/conforming-vacuum-hegazy1985.csv` (the same laboratory, materials and finish
/// process as Song and Yovanovich's specimens, whose own microhardness the digitised gas
/// data do not carry): c1 (Pa), c2.
pub const GAS_DATA_MICROHARDNESS: [(&str, f64, f64); 2] =
    [("SS304", 6.27e9, -0.23), ("Ni200", 6.3e9, -0.26)];

/// One row of a gas-gap data file (conforming joints in a gas).
#[derive(Debug, Clone, PartialEq)]
pub struct GasDataRow {
    /// Point id.
    pub case_id: String,
    /// The gas.
    pub gas: roughcontact_model::gas::Gas,
    /// Material of the specimen pair.
    pub material: String,
    /// The flat-flat case: pressure, surface, microhardness, gas, gas pressure,
    /// temperature, and the measured accommodation coefficients of Song and Yovanovich.
    pub case: CaseSpec,
    /// Measured joint conductance in the gas, W/(m^2 K).
    pub h_measured: f64,
    /// Measured contact conductance of the pair in a vacuum, W/(m^2 K).
    pub h_vacuum: f64,
}

impl GasDataRow {
    fn read(row: &mut Fields) -> Result<Self, FieldError> {
        use roughcontact_model::gas::{AccommodationModel, Gas};
        let mut case = CaseSpec::new();
        input(row, &mut case, "pressure_MPa", Param::Pressure, 1e6)?;
        input(row, &mut case, "sigma_eff_um", Param::Roughness, 1e-6)?;
        input(row, &mut case, "slope_eff", Param::Slope, 1.0)?;
        input(row, &mut case, "temperature_K", Param::Temperature, 1.0)?;
        input(
            row,
            &mut case,
            "gas_pressure_torr",
            Param::GasPressure,
            101_325.0 / 760.0,
        )?;
        let material = row.text("material")?;
        let (_, c1, c2) = GAS_DATA_MICROHARDNESS
            .iter()
            .find(|(m, _, _)| m.eq_ignore_ascii_case(&material))
            .ok_or_else(|| {
                FieldError::new("material", format!("{material:?}: expected SS304 or Ni200"))
            })?;
        resolved(row, case.set(Param::VickersC1, *c1))?;
        resolved(row, case.set(Param::VickersC2, *c2))?;
        resolved(row, case.set(Param::Radius, f64::INFINITY))?;
        let name = row.text("gas")?;
        let gas = match name.to_ascii_lowercase().as_str() {
            "he" | "helium" => Gas::Helium,
            "ar" | "argon" => Gas::Argon,
            "n2" | "nitrogen" => Gas::Nitrogen,
            "air" => Gas::Air,
            "h2" | "hydrogen" => Gas::Hydrogen,
            "co2" => Gas::CarbonDioxide,
            _ => {
                return Err(FieldError::new(
                    "gas",
                    format!("{name:?}: expected He, Ar, N2, air, H2 or CO2"),
                ))
            }
        };
        resolved(row, case.set_choice(Param::Gas, gas))?;
        resolved(
            row,
            case.set_choice(Param::AccommodationModel, AccommodationModel::Measured),
        )?;
        // the rules of every parameter, as the thermal command applies them
        resolved(row, case.nominal_pressure())?;
        resolved(row, case.flat_surface())?;
        resolved(row, case.environment())?;
        Ok(Self {
            case_id: row.text("case_id")?,
            gas,
            material,
            case,
            h_measured: row.measured("h_joint_W_m2K")?,
            h_vacuum: row.measured("h_c_vacuum_W_m2K")?,
        })
    }
}

/// Reads the text of a gas-gap data file (header row; extra columns are ignored), with the
/// checks of [`read_thermal_data`].
pub fn read_gas_data(text: &str) -> Result<Vec<GasDataRow>, DataError> {
    read_rows(text, "data", |row| GasDataRow::read(row).map(Some))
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
    pub gas: roughcontact_model::gas::Gas,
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
    /// Points.
    pub points: usize,
    /// Geometric mean of lumped / measured.
    pub lumped: f64,
    /// Geometric mean of integral / measured.
    pub integral: f64,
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
    use roughcontact_model::conforming::{Conforming, HardnessMethod};
    use roughcontact_model::gap::GapConductance;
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
        let gm = |f: fn(&GasPoint) -> f64| {
            (pts.iter().map(|p| (f(p) / p.measured).ln()).sum::<f64>() / pts.len() as f64).exp()
        };
        GasGroup {
            group: name.to_string(),
            points: pts.len(),
            lumped: gm(|p| p.lumped),
            integral: gm(|p| p.integral),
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

#[cfg(test)]
mod tests {
    use super::*;

    const CONFORMING: &str =
        "case_id,sigma_eff_um,slope_eff,pressure_MPa,h_measured_W_m2K,k_s_W_mK,c1_GPa,c2\n\
                              X-01,0.9,0.11,0.5,3183.1,75.3,6.3,-0.26\n";

    /// The error for `CONFORMING` with `column` set to `value`.
    fn conforming_with(column: &str, value: &str) -> DataError {
        let mut lines = CONFORMING.lines();
        let header: Vec<&str> = lines.next().unwrap().split(',').collect();
        let row: Vec<String> = lines
            .next()
            .unwrap()
            .split(',')
            .zip(&header)
            .map(|(v, h)| {
                if *h == column {
                    value.to_string()
                } else {
                    v.to_string()
                }
            })
            .collect();
        read_conforming_data(&format!("{}\n{}\n", header.join(","), row.join(",")))
            .expect_err(&format!("{column} = {value} must be refused"))
    }

    #[test]
    fn a_good_row_reads_into_its_case() {
        let rows = read_conforming_data(CONFORMING).unwrap();
        assert_eq!(rows.len(), 1);
        let c = &rows[0].case;
        assert_eq!(c.number(Param::Pressure), Some(0.5e6));
        assert_eq!(c.number(Param::Roughness), Some(0.9e-6));
        assert_eq!(rows[0].specimen(), "X");
    }

    #[test]
    fn every_bad_value_names_its_line_and_column() {
        for (column, value, needle) in [
            ("h_measured_W_m2K", "0", "> 0"),
            ("h_measured_W_m2K", "-3", "> 0"),
            ("h_measured_W_m2K", "NaN", "finite"),
            ("h_measured_W_m2K", "inf", "finite"),
            ("h_measured_W_m2K", "", "empty"),
            ("pressure_MPa", "-1", "pressure"),
            ("pressure_MPa", "1e400", "finite"),
            ("sigma_eff_um", "0", "roughness"),
            ("k_s_W_mK", "abc", "not a number"),
            ("c2", "0.5", "c2"),
        ] {
            let e = conforming_with(column, value);
            assert_eq!((e.line, e.column.as_deref()), (2, Some(column)), "{e}");
            assert!(e.to_string().contains(needle), "{column}={value}: {e}");
        }
    }

    #[test]
    fn files_without_rows_or_columns_are_refused() {
        let header_only = CONFORMING.lines().next().unwrap();
        assert!(read_conforming_data(header_only)
            .unwrap_err()
            .to_string()
            .contains("no data rows"));
        assert!(read_conforming_data("").is_err());
        let e = read_conforming_data("case_id,sigma_eff_um\nX-1,0.9\n").unwrap_err();
        assert!(e.to_string().contains("missing column"), "{e}");
        // a ragged row is the csv crate's error, with its line
        let e = read_conforming_data(&format!("{CONFORMING}X-02,1\n")).unwrap_err();
        assert_eq!(e.line, 3, "{e}");
    }
}

#[cfg(test)]
mod thermal_rows {
    use super::*;

    const DATA: &str = include_str!("../../data/nonconforming-vacuum-bahrami2004.csv");

    #[test]
    fn the_shipped_file_reads_and_a_spoiled_row_is_named() {
        assert_eq!(read_thermal_data(DATA).unwrap().len(), 205);
        let mut lines: Vec<String> = DATA.lines().map(str::to_string).collect();
        // row 7 (line 8): measured R_j = -0.49
        let header: Vec<String> = lines[0].split(',').map(str::to_string).collect();
        let at = header.iter().position(|h| *h == "R_exp_K_W").unwrap();
        let mut cells: Vec<String> = lines[7].split(',').map(str::to_string).collect();
        cells[at] = format!("-{}", cells[at]);
        lines[7] = cells.join(",");
        let e = read_thermal_data(&lines.join("\n")).unwrap_err();
        assert_eq!((e.line, e.column.as_deref()), (8, Some("R_exp_K_W")), "{e}");
        // and a load the Hertz check refuses (force 0)
        let at = header.iter().position(|h| *h == "force_N").unwrap();
        let mut cells: Vec<String> = DATA
            .lines()
            .nth(3)
            .unwrap()
            .split(',')
            .map(str::to_string)
            .collect();
        cells[at] = "0".into();
        let text = format!("{}\n{}\n", lines[0], cells.join(","));
        let e = read_thermal_data(&text).unwrap_err();
        assert_eq!((e.line, e.column.as_deref()), (2, Some("force_N")), "{e}");
    }
}
