//! A calibration's setup: its options and error model, the priors of the fitted inputs
//! and of the scatter, and the work it takes, all before any solve. The run is the
//! parent module's; the chains file (`chains.rs`) identifies a run by this setup.

use schemars::JsonSchema;
use serde::Serialize;

use crate::case::data::{CalibrationData, Measured};
use crate::case::CaseSpec;
use roughcontact_core::choices::{CalibrateOn, CalibrationError};
use roughcontact_core::error::ParamError;
use roughcontact_core::params::{FrontEnd, Key, Name};

use roughcontact_model::studies::discrepancy::Discrepancy;
use roughcontact_model::studies::uncertainty::dist::{Distribution, Truncated};

/// How a calibration runs.
#[derive(Debug, Clone, PartialEq)]
pub struct CalibrationOptions {
    /// The model's own error in the likelihood and the bands.
    pub model_error: ErrorModel,
    /// Sample the posterior (else the MAP and Laplace only).
    pub mcmc: bool,
    /// Walkers (default: the larger of 16 and four times the parameters, even).
    pub walkers: Option<usize>,
    /// Most sampler steps.
    pub max_steps: usize,
    /// Seed.
    pub seed: u64,
    /// Conditions to predict at (SI).
    pub predict: Vec<f64>,
    /// Posterior draws of the predictive.
    pub draws: usize,
    /// Compute the bands at the data and at `predict` (a held-out study needs the MAP
    /// alone).
    pub bands: bool,
    /// Let the sampler evaluate a Chebyshev surrogate of the model, its error checked
    /// against the model (off: the model itself at every step).
    pub surrogate: bool,
}

impl Default for CalibrationOptions {
    fn default() -> Self {
        Self {
            model_error: ErrorModel::None,
            mcmc: true,
            walkers: None,
            max_steps: 20_000,
            seed: 0,
            predict: Vec::new(),
            draws: 200,
            bands: true,
            surrogate: true,
        }
    }
}

/// The model's own error in a calibration (the choice [`CalibrationError`] made data).
#[derive(Debug, Clone, PartialEq)]
pub enum ErrorModel {
    /// None: the measurements' uncertainty or a fitted scatter alone.
    None,
    /// The model's scatter against the 205 sphere-flat vacuum measurements (ln), added to
    /// each point's variance; its bias is not applied.
    Validation,
    /// A discrepancy learned from shipped measurements (`held_out::learned_error`).
    Learned(Box<LearnedError>),
}

impl ErrorModel {
    /// The choice it was made from.
    pub fn choice(&self) -> CalibrationError {
        match self {
            ErrorModel::None => CalibrationError::None,
            ErrorModel::Validation => CalibrationError::Validation,
            ErrorModel::Learned(_) => CalibrationError::Learned,
        }
    }
}

/// The discrepancy of calibrated predictions learned from shipped measurements: the
/// held-out errors of `validate calibration`'s procedure over every series of a file
/// (docs/calibration.md). With it, a calibration's likelihood gives each point the file's
/// within-series scatter, and its bands are the model at the MAP times the learned
/// error's Student-t quantiles at `u = ln(x / x_c)`, `x_c` the geometric mean of the
/// data's conditions; its bias is corrected (the band's median).
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct LearnedError {
    /// The file it was learned from.
    pub data: String,
    /// What the file measures.
    pub measured: Measured,
    /// Series of the file it was learned from.
    pub series: usize,
    /// The fitted input of the procedure (its key).
    pub fitted: &'static str,
    /// The procedure's calibration points.
    pub calibrate_on: CalibrateOn,
    /// How many.
    pub calibration_points: usize,
    /// The file's pooled within-series standard deviation of ln(measured / model): each
    /// point's error in the likelihood.
    pub within_series: f64,
    /// The calibrated predictions' error against u.
    pub calibrated: Discrepancy,
    /// The uncalibrated model's error against u (the same points).
    pub uncalibrated: Discrepancy,
}

impl LearnedError {
    /// `+1` when `measured` is the file's quantity, `-1` when it is its reciprocal (a
    /// joint resistance against a conductance: the error in ln changes sign), none when
    /// the file says nothing of it.
    pub fn sign(&self, measured: Measured) -> Option<f64> {
        use Measured::{ContactConductance as H, JointResistance as R};
        match (self.measured, measured) {
            (a, b) if a == b => Some(1.0),
            (R, H) | (H, R) => Some(-1.0),
            _ => None,
        }
    }

    /// The band's quantiles ([`BAND_QUANTILES`](roughcontact_model::studies::discrepancy::BAND_QUANTILES)) of the measured quantity at `u` about
    /// `map`, for data measuring it with `sign`; and whether calibrating helps there (the
    /// calibrated error's spread no wider than the uncalibrated model's).
    pub fn band(&self, map: f64, u: f64, sign: f64) -> ([f64; 5], bool) {
        (
            self.calibrated.band(map, u, sign),
            self.calibrated.spread(u) <= self.uncalibrated.spread(u),
        )
    }
}

/// The fewest residual degrees of freedom (points less fitted inputs) for a Laplace
/// answer with a fitted scatter: with fewer, the normal's 90 % band is narrower than the
/// Student-t predictive it stands for by more than 10 % (`t_0.95(nu) / z_0.95 > 1.1`;
/// 11, computed), and the scatter's MAP collapses towards zero on few points.
pub fn min_scatter_dof() -> usize {
    let z = roughcontact_model::studies::uncertainty::dist::normal_quantile(0.95);
    (1..1000)
        .find(|&nu| {
            roughcontact_model::studies::uncertainty::dist::student_t_quantile(0.95, nu as f64) / z
                <= 1.1
        })
        .unwrap_or(1000)
}

/// Most rows (walkers x steps) a sampler may hold: 12 times the default run's 16 x 20 000.
pub const MAX_CHAIN_ROWS: usize = 4_000_000;
/// The name of the fitted inputs' list in messages (`--fit`, `fit`).
pub const FIT: &str = "fit";
/// The name of the fitted relative scatter.
pub const SCATTER: &str = "scatter";
/// The scatter's prior when none is given: uniform on 0.5 % to 100 %.
pub(super) const SCATTER_PRIOR: (f64, f64) = (0.005, 1.0);

/// Whether the relative scatter is fitted: when asked for (`scatter=PRIOR`), or when the
/// data give no uncertainty and no learned error stands for it.
pub(super) fn scatter_fitted(
    data: &CalibrationData,
    fits: &[(String, String)],
    options: &CalibrationOptions,
) -> bool {
    fits.iter().any(|(k, _)| k.trim() == SCATTER)
        || (!data.points.iter().all(|p| p.std.is_some())
            && !matches!(options.model_error, ErrorModel::Learned(_)))
}

/// The walkers of a sampler of `dim` parameters: as asked for, else the larger of 16 and
/// four per parameter; made even.
pub(super) fn walkers_of(dim: usize, options: &CalibrationOptions) -> usize {
    options
        .walkers
        .unwrap_or_else(|| (4 * dim).max(16).next_multiple_of(2))
}

/// Most model evaluations (solves) a calibration may make: the data's points times the
/// MAP's and the sampler's evaluations, and the posterior draws times the points and the
/// predictions. 1e8: the default sampler on ten points needs about 3.3e6, so 30 times that
/// (about 6 hours of the full model on two cores at its 0.2 ms a solve, far less for
/// flat joints); a calibration beyond it is refused before any solve.
pub const MAX_CALIBRATION_SOLVES: f64 = 1e8;

/// The sampler's steps between its convergence checks (and chains-file writes).
pub(super) const SAMPLER_BATCH: usize = 100;

/// The MAP search's most evaluations of the posterior.
pub(super) const MAP_EVALUATIONS: usize = 4000;

/// The most solves a calibration of `points` points with `dim` parameters and these
/// options can make ([`MAX_CALIBRATION_SOLVES`] bounds it).
pub fn calibration_solves(points: usize, dim: usize, options: &CalibrationOptions) -> f64 {
    let laplace = 2 * dim * dim + 2 * dim + 1;
    let sampler = if options.mcmc {
        walkers_of(dim, options) as f64 * options.max_steps as f64
    } else {
        0.0
    };
    // the sampler's surrogate: each of its boxes at most its node limit and the checks
    let surrogate = if options.mcmc && options.surrogate {
        (super::SURROGATE_BOX_STDS.len()
            * (super::SURROGATE_MAX_NODES
                + roughcontact_model::studies::surrogate::check_points(dim))) as f64
    } else {
        0.0
    };
    let per_point = (MAP_EVALUATIONS + laplace) as f64 + sampler + surrogate;
    let bands = if options.bands {
        (options.draws as f64 + 1.0) * (points + options.predict.len()) as f64
    } else {
        0.0
    };
    points as f64 * per_point + bands
}

/// The sampler's parameters and walkers for these fits (what a chains file holds per
/// row and per step).
pub fn sampler_shape(
    data: &CalibrationData,
    fits: &[(String, String)],
    options: &CalibrationOptions,
) -> (usize, usize) {
    let keys = fits.iter().filter(|(k, _)| k.trim() != SCATTER).count();
    let dim = keys + usize::from(scatter_fitted(data, fits, options));
    (dim, walkers_of(dim, options))
}

/// The prior of the scatter from `text`, in the distributions' one grammar
/// ([`Distribution::parse_fraction`]: dimensionless and relative, `5%` = 0.05).
pub(super) fn scatter_prior(text: &str) -> Result<Distribution, ParamError> {
    Distribution::parse_fraction(Name::Other(SCATTER), text)
}

/// The fitted keys of `fits` (`KEY=PRIOR` as `front_end` spells keys), their priors
/// truncated to their physical ranges, and the scatter's prior if fitted.
#[allow(clippy::type_complexity)]
pub(super) fn priors(
    case: &CaseSpec,
    fits: &[(String, String)],
    measured: Measured,
    front_end: FrontEnd,
) -> Result<
    (
        Vec<(Key, Distribution, Truncated)>,
        Option<(Distribution, Truncated)>,
    ),
    ParamError,
> {
    use roughcontact_core::choices::Evaluate;
    let evaluate = if measured.is_thermal() {
        Evaluate::Thermal
    } else {
        Evaluate::Solve
    };
    let mut keys = Vec::new();
    let mut scatter = None;
    for (name, text) in fits {
        if name.trim() == SCATTER {
            if scatter.is_some() {
                return Err(ParamError::conflict(
                    roughcontact_core::message::Message::text(format!(
                        "{SCATTER} is fitted twice: give one prior"
                    )),
                ));
            }
            let d = scatter_prior(text)?;
            let support =
                roughcontact_core::params::Support::between(0.0, false, f64::INFINITY, false);
            scatter = Some((d, Truncated::new(Name::Other(SCATTER), d, support)?));
            continue;
        }
        // a name that cannot vary is refused as uncertainty refuses it, but as a fit
        let key =
            crate::case::uncertainty::vary_key(name, evaluate, front_end).map_err(|e| match e {
                ParamError::Unreadable { text, why, .. } => ParamError::Unreadable {
                    param: Name::Other(FIT),
                    text,
                    why: why
                        .replace("can vary", "can be fitted")
                        .replace("can:", "can be:"),
                },
                other => other,
            })?;
        if keys
            .iter()
            .any(|(k, _, _): &(Key, Distribution, Truncated)| *k == key)
        {
            return Err(ParamError::conflict(
                roughcontact_core::message::Message::default()
                    .n(key)
                    .t(" is fitted twice: give one prior"),
            ));
        }
        let base = case.get(key);
        let d = Distribution::parse(key, text, base)?;
        let f = roughcontact_model::studies::uncertainty::Factor::input(key, d)?;
        keys.push((key, d, f.distribution));
    }
    if keys.is_empty() {
        return Err(ParamError::missing(
            Name::Other("fit"),
            "a calibration needs at least one input to fit (KEY=PRIOR)",
        ));
    }
    Ok((keys, scatter))
}
