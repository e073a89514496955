//! Curve fits of the parametric study: the paper's forms of Eq. (24) and Eq. (26) refitted
//! by nonlinear least squares on relative error, and the improved correlation
//! ([`crate::mechanics::correlations::improved`]). Levenberg-Marquardt (MPFIT, `rmpfit`).
//!
//! Uncertainties are the 1-sigma errors of the covariance matrix scaled by the residual
//! variance `chi^2 / (n - p)` (the relative residuals carry no known measurement error).

use crate::mechanics::correlations::RadiusRatio as _;
use rmpfit::{MPFitter, MPPar, MPResult};
use serde::Serialize;

use crate::mechanics::correlations::improved::{self, ImprovedCorrelation, RigidPlastic};
use roughcontact_core::error::ParamError;

/// One point of a study: the groups and the full model's answers.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct StudyPoint {
    /// Roughness parameter alpha.
    pub alpha: f64,
    /// Geometric parameter tau.
    pub tau: f64,
    /// H_mic / P0_Hz.
    pub eta: f64,
    /// Full model P0'.
    pub max_pressure_ratio: f64,
    /// Full model a_L'.
    pub macrocontact_radius_ratio: f64,
}

/// Reads the solved rows of a sweep CSV (as `roughcontact sweep` writes it; rows with
/// `solved = false` are skipped). Each value must be positive and finite; an error names
/// the line and column; a file without solved rows is refused.
pub fn read_study(text: &str) -> Result<Vec<StudyPoint>, crate::data::datafile::DataError> {
    use crate::data::datafile::{read_rows, Fields};
    read_rows(text, "solved", |row: &mut Fields| {
        if row.get("solved").is_some_and(|s| s != "true") {
            return Ok(None);
        }
        let positive = |column| row.number(column, false, |x| x > 0.0, "> 0");
        Ok(Some(StudyPoint {
            alpha: positive("alpha")?,
            tau: positive("tau")?,
            eta: positive("hardness_to_hertz_pressure")?,
            max_pressure_ratio: positive("max_pressure_ratio")?,
            macrocontact_radius_ratio: positive("macrocontact_radius_ratio")?,
        }))
    })
}

/// Relative errors of a prediction.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, schemars::JsonSchema)]
pub struct ErrorSummary {
    /// RMS of `predicted / actual - 1`.
    pub rms_relative_error: f64,
    /// Largest `|predicted / actual - 1|`.
    pub max_relative_error: f64,
}

impl ErrorSummary {
    /// Errors of `predicted` against `actual`.
    pub fn of(predicted: &[f64], actual: &[f64]) -> Self {
        let e: Vec<f64> = predicted
            .iter()
            .zip(actual)
            .map(|(p, a)| p / a - 1.0)
            .collect();
        let n = e.len().max(1) as f64;
        Self {
            rms_relative_error: (e.iter().map(|x| x * x).sum::<f64>() / n).sqrt(),
            max_relative_error: e.iter().fold(0.0, |m, x| m.max(x.abs())),
        }
    }
}

/// A fitted set of coefficients.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FitResult {
    /// Coefficients.
    pub coefficients: Vec<f64>,
    /// Their 1-sigma uncertainties.
    pub uncertainties: Vec<f64>,
    /// Errors of the fit on the data.
    pub errors: ErrorSummary,
    /// MPFIT iterations.
    pub iterations: usize,
}

struct Problem<'a, F: Fn(&[f64], usize) -> f64> {
    model: F,
    actual: &'a [f64],
    pars: Vec<MPPar>,
}

impl<F: Fn(&[f64], usize) -> f64> MPFitter for Problem<'_, F> {
    fn eval(&mut self, params: &[f64], deviates: &mut [f64]) -> MPResult<()> {
        for (i, d) in deviates.iter_mut().enumerate() {
            let v = (self.model)(params, i) / self.actual[i] - 1.0;
            *d = if v.is_finite() { v } else { 1e10 };
        }
        Ok(())
    }
    fn number_of_points(&self) -> usize {
        self.actual.len()
    }
    fn parameters(&self) -> &[MPPar] {
        &self.pars
    }
}

fn least_squares<F: Fn(&[f64], usize) -> f64>(
    model: F,
    actual: &[f64],
    start: &[f64],
    lower_bounds: &[Option<f64>],
) -> Result<FitResult, ParamError> {
    least_squares_fixed(model, actual, start, lower_bounds, &[])
}

/// As [`least_squares`] with the parameters at indices `fixed` held at their start values
/// (their uncertainties are reported as 0).
fn least_squares_fixed<F: Fn(&[f64], usize) -> f64>(
    model: F,
    actual: &[f64],
    start: &[f64],
    lower_bounds: &[Option<f64>],
    fixed: &[usize],
) -> Result<FitResult, ParamError> {
    if actual.len() <= start.len() {
        return Err(ParamError::conflict(
            roughcontact_core::message::Message::text(format!(
                "the fit needs more than {} points, got {}",
                start.len(),
                actual.len()
            )),
        ));
    }
    let pars = lower_bounds
        .iter()
        .enumerate()
        .map(|(k, lo)| {
            let mut p = MPPar::default();
            if let Some(l) = lo {
                p.limited_low = true;
                p.limit_low = *l;
            }
            p.fixed = fixed.contains(&k);
            p
        })
        .collect();
    let mut x = start.to_vec();
    let mut problem = Problem {
        model,
        actual,
        pars,
    };
    let status = problem.mpfit(&mut x).map_err(|e| {
        ParamError::conflict(roughcontact_core::message::Message::text(format!(
            "the least-squares fit failed: {e:?}"
        )))
    })?;
    let dof = (actual.len() - (start.len() - fixed.len())) as f64;
    let scale = (status.best_norm / dof).sqrt();
    let predicted: Vec<f64> = (0..actual.len()).map(|i| (problem.model)(&x, i)).collect();
    Ok(FitResult {
        uncertainties: status.xerror.iter().map(|e| e * scale).collect(),
        errors: ErrorSummary::of(&predicted, actual),
        coefficients: x,
        iterations: status.n_iter,
    })
}

fn finite_points(points: &[StudyPoint]) -> Result<(), ParamError> {
    for p in points {
        for (name, v) in [
            ("alpha", p.alpha),
            ("tau", p.tau),
            ("eta", p.eta),
            ("max_pressure_ratio", p.max_pressure_ratio),
            ("macrocontact_radius_ratio", p.macrocontact_radius_ratio),
        ] {
            roughcontact_core::check::positive(name, v)?;
        }
    }
    Ok(())
}

/// Eq. (24)'s form `P0' = 1 / (1 + c alpha tau^d)`; coefficients `[c, d]` from `[1.37, -0.075]`.
pub fn fit_eq24(points: &[StudyPoint]) -> Result<FitResult, ParamError> {
    finite_points(points)?;
    let actual: Vec<f64> = points.iter().map(|p| p.max_pressure_ratio).collect();
    least_squares(
        |c, i| 1.0 / (1.0 + c[0] * points[i].alpha * points[i].tau.powf(c[1])),
        &actual,
        &[1.37, -0.075],
        &[Some(0.0), None],
    )
}

/// Eq. (26)'s form `a_L' = c0 sqrt(alpha + c0^-2 tau^(2e)) / tau^e`; coefficients `[c0, e]`
/// from `[1.80, 0.028]`. The paper ties `c0' = (1/c0)^2` so that `a_L' -> 1` as
/// alpha -> 0, and prints `c0' = 0.31 tau^0.056`, i.e. `e = 0.028`.
pub fn fit_eq26(points: &[StudyPoint]) -> Result<FitResult, ParamError> {
    finite_points(points)?;
    let actual: Vec<f64> = points.iter().map(|p| p.macrocontact_radius_ratio).collect();
    least_squares(
        |c, i| {
            let (a, t) = (points[i].alpha, points[i].tau);
            c[0] * (a + t.powf(2.0 * c[1]) / (c[0] * c[0])).sqrt() / t.powf(c[1])
        },
        &actual,
        &[1.80, 0.028],
        &[Some(0.0), None],
    )
}

/// The improved correlation's coefficients for `P0'` and `a_L'`, started from `start`
/// (e.g. [`ImprovedCorrelation::builtin`]). The blend exponents' alpha-dependence (`c1`,
/// `c2`) is held at its start value, so that the blends stay sharp as alpha -> 0 (the
/// limits `min(1, eta)` and `max(1, a_r')` are then the backbone's, not the correction's);
/// `c0` and the corrections are fitted.
pub fn fit_improved(
    points: &[StudyPoint],
    start: &ImprovedCorrelation,
) -> Result<(FitResult, FitResult), ParamError> {
    finite_points(points)?;
    let bases: Vec<Vec<f64>> = points
        .iter()
        .map(|p| improved::basis(p.alpha, p.eta))
        .collect();
    let rigid: Vec<RigidPlastic> = points
        .iter()
        .map(|p| improved::rigid_plastic_limit(p.alpha, p.eta))
        .collect();
    let mut bounds = vec![None; start.pressure.len()];
    bounds[0] = Some(0.05); // blend exponents stay positive
    bounds[1] = Some(0.0);
    bounds[2] = Some(0.0);
    let p_actual: Vec<f64> = points.iter().map(|p| p.max_pressure_ratio).collect();
    let a_actual: Vec<f64> = points.iter().map(|p| p.macrocontact_radius_ratio).collect();
    let p = least_squares_fixed(
        |c, i| {
            ImprovedCorrelation::pressure_with(
                c,
                points[i].alpha,
                points[i].eta,
                &bases[i],
                &rigid[i],
            )
        },
        &p_actual,
        &start.pressure,
        &bounds,
        &[1, 2],
    )?;
    let a = least_squares_fixed(
        |c, i| ImprovedCorrelation::radius_with(c, points[i].alpha, &bases[i], &rigid[i]),
        &a_actual,
        &start.radius,
        &bounds,
        &[1, 2],
    )?;
    Ok((p, a))
}

/// Named coefficients (`{"c": 1.37, "d": -0.075}`).
pub type Named = std::collections::BTreeMap<String, f64>;

fn named(names: &[&str], values: &[f64]) -> Named {
    names
        .iter()
        .zip(values)
        .map(|(n, v)| (n.to_string(), *v))
        .collect()
}

/// The paper's coefficients of a form and their errors on the same data.
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
pub struct PaperFit {
    /// The paper's coefficients.
    pub coefficients: Named,
    /// RMS of predicted / actual - 1.
    pub rms_relative_error: f64,
    /// Largest |predicted / actual - 1|.
    pub max_relative_error: f64,
}

/// A refitted form of the paper (Eq. 24 or 26).
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
pub struct FormFit {
    /// Refitted coefficients.
    pub coefficients: Named,
    /// Their 1-sigma uncertainties.
    pub uncertainties: Named,
    /// RMS of predicted / actual - 1 with the refit.
    pub rms_relative_error: f64,
    /// Largest |predicted / actual - 1| with the refit.
    pub max_relative_error: f64,
    /// Least-squares iterations.
    pub iterations: usize,
    /// The paper's coefficients on the same data.
    pub paper: PaperFit,
}

impl FormFit {
    fn new(
        names: &[&str],
        fit: &FitResult,
        paper_coefficients: &[f64],
        paper: ErrorSummary,
    ) -> Self {
        Self {
            coefficients: named(names, &fit.coefficients),
            uncertainties: named(names, &fit.uncertainties),
            rms_relative_error: fit.errors.rms_relative_error,
            max_relative_error: fit.errors.max_relative_error,
            iterations: fit.iterations,
            paper: PaperFit {
                coefficients: named(names, paper_coefficients),
                rms_relative_error: paper.rms_relative_error,
                max_relative_error: paper.max_relative_error,
            },
        }
    }
}

/// The improved correlation refitted, beside the shipped (builtin) coefficients.
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
pub struct ImprovedFit {
    /// Refitted coefficients.
    pub coefficients: Vec<f64>,
    /// RMS of predicted / actual - 1 with the refit.
    pub rms_relative_error: f64,
    /// Largest |predicted / actual - 1| with the refit.
    pub max_relative_error: f64,
    /// The shipped coefficients on the same data.
    pub builtin: ErrorSummary,
}

/// Both correlations of the improved model.
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
pub struct ImprovedFits {
    /// P0'.
    pub max_pressure_ratio: ImprovedFit,
    /// a_L'.
    pub macrocontact_radius_ratio: ImprovedFit,
}

/// `fit`: Eqs. (24), (26) and the improved correlation refitted to a study.
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
pub struct FitReport {
    /// "fit".
    pub command: &'static str,
    /// Points used.
    pub points: usize,
    /// Eq. (24), coefficients c, d.
    pub eq24: FormFit,
    /// Eq. (26), coefficients c0, e.
    pub eq26: FormFit,
    /// The improved correlation.
    pub improved: ImprovedFits,
}

/// Refits Eqs. (24), (26) and the improved correlation to `points`, beside the paper's and
/// the shipped coefficients.
pub fn fit_study(points: &[StudyPoint]) -> Result<FitReport, ParamError> {
    use crate::mechanics::correlations::{self, RadiusCorrelation};
    let p_actual: Vec<f64> = points.iter().map(|p| p.max_pressure_ratio).collect();
    let a_actual: Vec<f64> = points.iter().map(|p| p.macrocontact_radius_ratio).collect();
    let on = |f: &dyn Fn(&StudyPoint) -> f64, actual: &[f64]| {
        ErrorSummary::of(&points.iter().map(f).collect::<Vec<_>>(), actual)
    };
    let paper24 = on(
        &|p| correlations::max_pressure_ratio(p.alpha, p.tau),
        &p_actual,
    );
    let paper26 = on(
        &|p| RadiusCorrelation::Eq26.radius_ratio(p.alpha, p.tau),
        &a_actual,
    );
    let builtin = ImprovedCorrelation::builtin();
    let builtin_p = on(&|p| builtin.max_pressure_ratio(p.alpha, p.eta), &p_actual);
    let builtin_a = on(
        &|p| builtin.macrocontact_radius_ratio(p.alpha, p.eta),
        &a_actual,
    );
    let (ip, ia) = fit_improved(points, &builtin)?;
    let improved = |f: FitResult, b: ErrorSummary| ImprovedFit {
        coefficients: f.coefficients,
        rms_relative_error: f.errors.rms_relative_error,
        max_relative_error: f.errors.max_relative_error,
        builtin: b,
    };
    Ok(FitReport {
        command: "fit",
        points: points.len(),
        eq24: FormFit::new(&["c", "d"], &fit_eq24(points)?, &[1.37, -0.075], paper24),
        eq26: FormFit::new(&["c0", "e"], &fit_eq26(points)?, &[1.80, 0.028], paper26),
        improved: ImprovedFits {
            max_pressure_ratio: improved(ip, builtin_p),
            macrocontact_radius_ratio: improved(ia, builtin_a),
        },
    })
}
