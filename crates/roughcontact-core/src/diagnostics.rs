//! Notes and warnings, typed: produced by the library once, phrased by each front end.
//!
//! A [`Diagnostic`] is a value with a stable `code` (snake_case), a [`Level`] and a
//! [`Message`]. Results carry them as [`Diagnostics`], which serialises as
//! `notes` and `warnings` (the messages, as strings) and `diagnostics` (objects with
//! `code`, `level` and `message`, for programs).

use schemars::JsonSchema;
use serde::Serialize;

use crate::message::Message;
use crate::params::{FrontEnd, Param};

/// How serious a diagnostic is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Level {
    /// How the answer was obtained.
    Note,
    /// The answer is outside a model's checked range, or a model assumption is broken.
    Warning,
}

/// A note or a warning about a result.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum Diagnostic {
    /// Roughness 0: the answer is Hertz's.
    SmoothSurface,
    /// Roughness 0 with a slope given: a smooth surface has none, the slope is ignored.
    SlopeIgnored,
    /// The full model needed continuation in roughness to converge.
    Continuation,
    /// So close to the Hertz limit that the answer is Hertz's pressure, with the
    /// microcontacts of the law at it (the solver's grids could not resolve the case).
    HertzLimit {
        /// The case's alpha.
        alpha: f64,
        /// The bound on the relative deviation of P0 and a_L from the rough solution.
        bound: f64,
    },
    /// The slope was estimated with Lambert's correlation, Eq. (20).
    LambertSlope {
        /// The estimated slope.
        slope: f64,
    },
    /// The yield strength of elastic-plastic asperities from the microhardness,
    /// `S_y = H*/2.8`.
    YieldFromHardness {
        /// S_y, Pa.
        yield_strength: f64,
        /// H* (the microhardness at the diagonal sigma/m), Pa.
        hardness: f64,
    },
    /// The summit parameters of a trace depend on its sampling interval.
    SummitSampling {
        /// The sampling interval, m.
        interval: f64,
    },
    /// The summits of the deterministic check's model column from the realised spectrum's
    /// moments (McCool), none given.
    SummitsFromSpectrum {
        /// Summit radius, m.
        radius: f64,
        /// Summit density, 1/m^2.
        density: f64,
    },
    /// A calibration's MAP has no Laplace covariance (its Hessian is not positive
    /// definite: a MAP on a prior's bound, or a direction the data do not constrain).
    LaplaceUnavailable,
    /// A calibration's chains did not converge within the step limit: no posterior.
    ChainsNotConverged {
        /// Steps run.
        steps: usize,
        /// The largest split R-hat.
        rhat: f64,
        /// The smallest effective sample size.
        effective_samples: f64,
    },
    /// Two fitted inputs the data hardly tell apart (|correlation| > 0.9).
    PoorlyIdentified {
        /// One input (its key as case files spell it, or `scatter`).
        first: String,
        /// The other.
        second: String,
        /// Their correlation.
        correlation: f64,
    },
    /// A calibration's bands would come from a Laplace normal with a fitted scatter on too
    /// few points: withheld.
    BandsWithheld {
        /// Points given.
        points: usize,
        /// Points a Laplace answer with a fitted scatter needs.
        needed: usize,
    },
    /// A calibration's model error is the discrepancy learned from a shipped file.
    LearnedModelError {
        /// The file.
        data: String,
        /// Its series.
        series: usize,
        /// The calibration points of the procedure it was learned from.
        points: usize,
    },
    /// Predictions where the learned discrepancy expects calibrating to make them worse.
    CalibrationWorse {
        /// How many predicted conditions.
        predictions: usize,
        /// The lowest of them, SI.
        lowest: f64,
        /// The highest, SI.
        highest: f64,
    },
    /// Predictions outside the range of u the learned discrepancy was learned on.
    LearnedErrorExtrapolated {
        /// How many predicted conditions.
        predictions: usize,
        /// The range's lower end, ln(x / x_c).
        lowest: f64,
        /// Its upper end.
        highest: f64,
    },
    /// Poisson's ratio of elastic-plastic asperities assumed (none given).
    PoissonAssumed {
        /// The value used.
        poisson: f64,
    },
    /// No roughness was given, so alpha is not computed (Hertz).
    NoRoughness,
    /// alpha or tau outside the range where Eqs. (24)-(26) were fitted.
    OutsideFittedRange {
        /// "alpha" or "tau".
        group: &'static str,
        /// Its value.
        value: f64,
        /// The fitted range.
        range: (f64, f64),
    },
    /// alpha or H_mic/P0_Hz outside the range of the improved correlation's study.
    OutsideImprovedRange {
        /// "alpha" or "H_mic/P0_Hz".
        group: &'static str,
        /// Its value.
        value: f64,
        /// The study's range.
        range: (f64, f64),
    },
    /// E'/H_mic outside the range where the paper's correlations were checked.
    ModulusToHardness {
        /// E'/H_mic.
        value: f64,
        /// The checked range.
        range: (f64, f64),
    },
    /// The flat-surface criterion (Eqs. 30, 32) holds.
    FlatSurface {
        /// b_L^2 / (sigma rho).
        ratio: f64,
        /// delta / sigma.
        out_of_flatness_over_roughness: f64,
    },
    /// A flat-flat joint was given a model choice that does not apply.
    FlatJointModel,
    /// Mikic's plasticity index says the asperities may deform elastically.
    PlasticityIndex {
        /// H_mic / (E' m).
        index: f64,
        /// Elastic (>= 3) rather than ambiguous.
        elastic: bool,
    },
    /// The microcontacts merge: A_r/A_a approaches or exceeds 1 somewhere.
    RealAreaRatio {
        /// The largest A_r/A_a of the profile.
        max: f64,
    },
    /// Accommodation coefficients were estimated, not given.
    AccommodationEstimated {
        /// How.
        source: crate::choices::AccommodationSource,
        /// The values on body 1 and body 2.
        values: [f64; 2],
    },
    /// Gas properties were extrapolated beyond their data's temperature range.
    GasDataExtrapolated {
        /// The gas.
        gas: crate::choices::Gas,
        /// The temperature, K.
        temperature: f64,
        /// The data's range, K.
        range: (f64, f64),
    },
    /// A gas at pressure 0: the vacuum model.
    GasAtZeroPressure,
    /// The `gas` command at pressure 0: the mean free path is unbounded, so none is given.
    MeanFreePathUnbounded,
    /// A library material's conductivity taken at the end of its table: the temperature
    /// is outside it.
    MaterialConductivityOutside {
        /// The body (1 or 2).
        body: u8,
        /// The library entry.
        material: String,
        /// The temperature, K.
        temperature: f64,
        /// The table's range, K.
        range: [f64; 2],
    },
    /// A gas pressure given with `gas = vacuum`: ignored.
    VacuumIgnoresPressure {
        /// The pressure given, Pa.
        pressure: f64,
    },
    /// A gas pressure beyond the dilute-gas range of the gas properties.
    DenseGas {
        /// The pressure, Pa.
        pressure: f64,
    },
    /// A trace sampled more coarsely than the slope needs.
    CoarseSampling {
        /// Sampling interval, m.
        interval: f64,
        /// The largest interval without this warning, m.
        limit: f64,
    },
    /// Heights far from the Gaussian distribution the model assumes.
    NonGaussianHeights {
        /// Rsk.
        skewness: f64,
        /// Rku.
        kurtosis: f64,
    },
    /// The full model's finest grid did not reach the accuracy target.
    AccuracyNotReached {
        /// The error estimate reached.
        estimate: f64,
        /// The target.
        target: f64,
        /// Rings of the finest grid.
        rings: usize,
    },
    /// The full model's macrocontact is larger than the body.
    MacrocontactExceedsBody {
        /// a_L, m.
        macrocontact_radius: f64,
        /// b_L, m.
        body_radius: f64,
    },
    /// The grid resolves the surface's shortest wavelength with fewer than four pixels.
    CoarseGrid {
        /// The cutoff wavelength, m.
        cutoff: f64,
        /// The pixel, m.
        pixel: f64,
        /// Pixels per cutoff wavelength.
        pixels: f64,
    },
    /// The realisations' central pressure rests on too few contact spots to be the
    /// average over many microcontacts that the model's P0 is.
    FewCentralSpots {
        /// Contact spots in the central disk, all seeds together.
        spots: f64,
        /// Radius of the central disk, m.
        central_radius: f64,
        /// The spectrum's roll-off wavelength, m (none for a measured map).
        rolloff: Option<f64>,
    },
    /// The realised contact reaches the edge of the boundary elements' window: the
    /// load it would carry beyond it is carried inside instead (nothing outside the
    /// window touches).
    ContactAtWindowEdge {
        /// Seeds whose contact has a pixel within two pixels of the window's inscribed
        /// circle or beyond it.
        seeds: usize,
        /// Seeds in all.
        of: usize,
        /// Their pixels in contact there, mean over those seeds.
        pixels: f64,
        /// The window's side, m.
        window: f64,
    },
    /// The contact covers too few pixels for the grid to resolve it.
    UnresolvedContact {
        /// Pixels in contact, mean over the seeds.
        pixels: f64,
        /// The pixel, m.
        pixel: f64,
    },
    /// A measured map taken as periodic (the flat contact) whose opposite edges do not
    /// meet: the step across its seam is steeper than its own slopes.
    PeriodicSeam {
        /// RMS height step across the seam (the edges' rows and columns), m.
        step: f64,
        /// RMS step between neighbouring pixels inside the map, m.
        typical: f64,
    },
    /// A height map's RMS slopes differ between its two directions.
    Anisotropic {
        /// Along the rows.
        slope_x: f64,
        /// Along the columns.
        slope_y: f64,
    },
    /// Sobol' samples rounded up to a power of two.
    SamplesRounded {
        /// Samples asked for.
        given: u64,
        /// Samples used.
        used: u64,
    },
    /// An input's distribution truncated to its physical range lost probability.
    Truncated {
        /// The input.
        name: String,
        /// Probability removed.
        removed: f64,
        /// The range, e.g. `(0, inf)`.
        support: String,
    },
    /// Samples of an uncertainty run without an answer.
    SamplesFailed {
        /// Rows without an answer.
        failed: usize,
        /// Rows evaluated.
        rows: usize,
    },
    /// Cases of a batch without an answer (their rows NaN, their reasons in `errors`).
    CasesFailed {
        /// Cases without an answer.
        failed: usize,
        /// Cases of the batch.
        cases: usize,
    },
    /// A warning that samples of an uncertainty run carried.
    SampleWarnings {
        /// The warning's code.
        code: String,
        /// Samples that carried it.
        count: usize,
        /// Samples summarised.
        samples: usize,
        /// Its message in the first of them.
        example: String,
    },
}

fn mm(x: f64) -> String {
    format!("{:.5} mm", x * 1e3)
}

impl Diagnostic {
    /// A stable identifier.
    pub fn code(&self) -> &'static str {
        match self {
            Self::SmoothSurface => "smooth_surface",
            Self::SlopeIgnored => "slope_ignored",
            Self::Continuation => "continuation",
            Self::HertzLimit { .. } => "hertz_limit",
            Self::LambertSlope { .. } => "lambert_slope",
            Self::YieldFromHardness { .. } => "yield_from_hardness",
            Self::PoissonAssumed { .. } => "poisson_assumed",
            Self::SummitSampling { .. } => "summit_sampling",
            Self::SummitsFromSpectrum { .. } => "summits_from_spectrum",
            Self::LaplaceUnavailable => "laplace_unavailable",
            Self::ChainsNotConverged { .. } => "chains_not_converged",
            Self::PoorlyIdentified { .. } => "poorly_identified",
            Self::BandsWithheld { .. } => "bands_withheld",
            Self::LearnedModelError { .. } => "learned_model_error",
            Self::CalibrationWorse { .. } => "calibration_worse",
            Self::LearnedErrorExtrapolated { .. } => "learned_error_extrapolated",
            Self::NoRoughness => "no_roughness",
            Self::OutsideFittedRange { .. } => "outside_fitted_range",
            Self::OutsideImprovedRange { .. } => "outside_improved_range",
            Self::ModulusToHardness { .. } => "modulus_to_hardness_unchecked",
            Self::FlatSurface { .. } => "flat_surface",
            Self::MacrocontactExceedsBody { .. } => "macrocontact_exceeds_body",
            Self::FlatJointModel => "flat_joint_model",
            Self::RealAreaRatio { .. } => "real_area_ratio",
            Self::PlasticityIndex { .. } => "plasticity_index",
            Self::AccommodationEstimated { .. } => "accommodation_estimated",
            Self::GasDataExtrapolated { .. } => "gas_data_extrapolated",
            Self::GasAtZeroPressure => "gas_at_zero_pressure",
            Self::MeanFreePathUnbounded => "mean_free_path_unbounded",
            Self::VacuumIgnoresPressure { .. } => "vacuum_ignores_pressure",
            Self::MaterialConductivityOutside { .. } => "material_conductivity_outside",
            Self::DenseGas { .. } => "dense_gas",
            Self::AccuracyNotReached { .. } => "accuracy_not_reached",
            Self::CoarseSampling { .. } => "coarse_sampling",
            Self::NonGaussianHeights { .. } => "non_gaussian_heights",
            Self::CoarseGrid { .. } => "coarse_grid",
            Self::FewCentralSpots { .. } => "few_central_spots",
            Self::UnresolvedContact { .. } => "unresolved_contact",
            Self::ContactAtWindowEdge { .. } => "contact_at_window_edge",
            Self::PeriodicSeam { .. } => "periodic_seam",
            Self::Anisotropic { .. } => "anisotropic",
            Self::SamplesRounded { .. } => "samples_rounded",
            Self::Truncated { .. } => "truncated_distribution",
            Self::SamplesFailed { .. } => "samples_failed",
            Self::CasesFailed { .. } => "cases_failed",
            Self::SampleWarnings { .. } => "sample_warnings",
        }
    }

    /// Note or warning.
    pub fn level(&self) -> Level {
        match self {
            Self::SmoothSurface
            | Self::SlopeIgnored
            | Self::Continuation
            | Self::HertzLimit { .. }
            | Self::LambertSlope { .. }
            | Self::YieldFromHardness { .. }
            | Self::PoissonAssumed { .. }
            | Self::LearnedModelError { .. }
            | Self::SummitSampling { .. }
            | Self::SummitsFromSpectrum { .. }
            | Self::NoRoughness
            | Self::FlatJointModel
            | Self::AccommodationEstimated { .. }
            | Self::GasAtZeroPressure
            | Self::MeanFreePathUnbounded
            | Self::SamplesRounded { .. }
            | Self::Truncated { .. }
            | Self::PlasticityIndex { elastic: false, .. } => Level::Note,
            _ => Level::Warning,
        }
    }

    /// What it says.
    pub fn message(&self) -> Message {
        match *self {
            Self::SmoothSurface => {
                "smooth surface (roughness 0): the Hertz solution (Eq. 16)".into()
            }
            Self::SlopeIgnored => Message::text("roughness 0: a smooth surface has no slope, so ")
                .n(Param::Slope)
                .t(" is ignored"),
            Self::Continuation => "converged with continuation in roughness".into(),
            Self::HertzLimit { alpha, bound } => format!(
                "the Hertz limit: at alpha = {alpha:.2e} the rough solution's P0 and a_L are \
                 Hertz's (a_L at its 1 % point) to within {bound:.1e}, far inside the accuracy \
                 target; the pressure is Hertz's and the microcontacts are the law's at it"
            )
            .into(),
            Self::CoarseSampling { interval, limit } => format!(
                "sampling interval {:.3} um is coarser than {:.3} um (ISO 3274's largest for \
                 the 2.5 um short-wavelength cutoff): the RMS slope depends on the sampling \
                 interval and is underestimated by coarse sampling",
                interval * 1e6,
                limit * 1e6
            )
            .into(),
            Self::NonGaussianHeights { skewness, kurtosis } => format!(
                "heights far from Gaussian (skewness {skewness:.2}, kurtosis {kurtosis:.2}; \
                 Gaussian: 0 and 3, flagged beyond 0.5 and 3 +- 1): the model assumes \
                 Gaussian heights"
            )
            .into(),
            Self::AccuracyNotReached {
                estimate,
                target,
                rings,
            } => Message::text(format!(
                "the finest grid ({rings} rings) reached an estimated error of {estimate:.1e} \
                 in P0 and a_L, above the target {target:.0e} ("
            ))
            .n(crate::params::Param::Accuracy)
            .t(")"),
            Self::YieldFromHardness {
                yield_strength,
                hardness,
            } => Message::text(format!(
                "yield strength S_y = H*/2.8 = {:.4} GPa from the microhardness H* = {:.4} GPa at \
                 the diagonal sigma/m (give ",
                yield_strength / 1e9,
                hardness / 1e9
            ))
            .n(crate::params::Param::YieldStrength)
            .t(" to set it)"),
            Self::LaplaceUnavailable => Message::text(
                "no Laplace covariance at the MAP: its Hessian is not positive definite (a MAP \
                 on a prior's bound, or a direction the data do not constrain); see the \
                 posterior",
            ),
            Self::ChainsNotConverged {
                steps,
                rhat,
                effective_samples,
            } => Message::text(format!(
                "the chains did not converge in {steps} steps (largest split R-hat {rhat:.3}, \
                 smallest effective sample size {effective_samples:.0}; needed below 1.05 and \
                 at least 400, over 50 autocorrelation times): no posterior is reported (give \
                 more steps, or fewer inputs)"
            )),
            Self::PoorlyIdentified {
                ref first,
                ref second,
                correlation,
            } => {
                // a key as the front end spells it; the scatter by its name
                let name = |m: Message, n: &str| match crate::params::Key::parse(n, FrontEnd::Toml)
                {
                    Some(k) => m.n(k),
                    None => m.t(n.to_string()),
                };
                name(
                    name(Message::text("the data hardly tell "), first).t(" and "),
                    second,
                )
                .t(format!(
                    " apart (correlation {correlation:.3}): their values trade against each \
                     other; fix one, or add data that separate them"
                ))
            }
            Self::BandsWithheld { points, needed } => Message::text(format!(
                "no bands: without converged chains they would come from the Laplace normal, \
                 which with a fitted scatter needs at least {needed} points ({points} given; \
                 docs/calibration.md): give more steps, the data's std, or more points"
            )),
            Self::LearnedModelError {
                ref data,
                series,
                points,
            } => Message::text(format!(
                "the model error is the discrepancy learned from {data} ({series} series; \
                 validate calibration's procedure, vickers_c1 on {points} points spread over \
                 each series): its bias corrected at each condition relative to the data's, \
                 its Student-t band about the MAP; a calibration unlike it is assumed to err \
                 alike"
            )),
            Self::CalibrationWorse {
                predictions,
                lowest,
                highest,
            } => Message::text(format!(
                "at {predictions} predicted conditions ({lowest:.4e} to {highest:.4e}, SI) the \
                 learned discrepancy expects the calibrated prediction to be worse than the \
                 uncalibrated model (its band is wider there): calibrating does not help there"
            )),
            Self::LearnedErrorExtrapolated {
                predictions,
                lowest,
                highest,
            } => Message::text(format!(
                "{predictions} predicted conditions lie outside the range the discrepancy was \
                 learned on (ln(x / x_c) from {lowest:.2} to {highest:.2}, x_c the data's \
                 geometric mean): its bias and spread are extrapolated there"
            )),
            Self::SummitsFromSpectrum { radius, density } => Message::text(format!(
                "the model's summits from the realised spectrum's moments (McCool: beta = \
                 0.375 sqrt(pi/m4), eta = m4/(6 pi sqrt(3) m2)): {:.4} um, {:.4} /mm^2 (give ",
                radius * 1e6,
                density * 1e-6
            ))
            .n(crate::params::Param::SummitRadius)
            .t(" and ")
            .n(crate::params::Param::SummitDensity)
            .t(" to set them)"),
            Self::SummitSampling { interval } => Message::text(format!(
                "the curvature (m4) and the summit parameters from it depend on the sampling \
                 interval ({:.4} um) even more than the slope does: compare traces sampled \
                 at two intervals before taking them as ",
                interval * 1e6
            ))
            .n(crate::params::Param::SummitRadius)
            .t(" and ")
            .n(crate::params::Param::SummitDensity),
            Self::PoissonAssumed { poisson } => Message::text(format!(
                "Poisson's ratio of the softer body taken as {poisson} for the elastic-plastic \
                 summits (give "
            ))
            .n(crate::params::Key::body(
                crate::params::Param::Poisson,
                crate::params::Body::One,
            ))
            .t(" and ")
            .n(crate::params::Key::body(
                crate::params::Param::Poisson,
                crate::params::Body::Two,
            ))
            .t(" to set it)"),
            Self::LambertSlope { slope } => {
                format!("slope estimated with Lambert's correlation (Eq. 20): m = {slope:.4}")
                    .into()
            }
            Self::NoRoughness => "no roughness given: alpha not computed".into(),
            Self::OutsideFittedRange {
                group,
                value,
                range,
            } => format!(
                "{group} = {value:.4}: outside {} <= {group} <= {}, where Eqs. (24)-(26) were \
                 fitted (stated RMS error under 8 %)",
                range.0, range.1
            )
            .into(),
            Self::OutsideImprovedRange {
                group,
                value,
                range,
            } => format!(
                "{group} = {value:.4}: outside {} <= {group} <= {}, where the improved \
                 correlation was fitted",
                range.0, range.1
            )
            .into(),
            Self::ModulusToHardness { value, range } => format!(
                "E'/H_mic = {value:.3}: the correlations ignore the microhardness; measured \
                 against the full model they keep the paper's 8 % RMS only for {} <= E'/H_mic \
                 <= {} (see README)",
                range.0, range.1
            )
            .into(),
            Self::FlatSurface {
                ratio,
                out_of_flatness_over_roughness,
            } => Message::text(format!(
                "flat surface by Eq. (30): b_L^2/(sigma rho) = {ratio:.3} <= 2.25 (delta/sigma = \
                 {out_of_flatness_over_roughness:.3} <= 1.125, Eq. 32): curvature has negligible \
                 effect on the pressure; the joint is a flat-flat (conforming) one ("
            ))
            .set(Param::Radius, "flat")
            .t(")"),
            Self::RealAreaRatio { max } => Message::text(format!(
                "A_r/A_a reaches {max:.3}{}: the microcontacts merge, and the microcontact \
                 relations (and the thermal conductance built on them) assume separate \
                 microcontacts; the result is outside the model's range",
                if max > 1.0 {
                    " (more real than apparent area: impossible)"
                } else {
                    ""
                }
            )),
            Self::FlatJointModel => Message::text(
                "flat surfaces: the conforming (flat-flat) model answers whatever the model \
                 choice (",
            )
            .n(Param::Model)
            .t(")"),
            Self::PlasticityIndex { index, elastic } => Message::text(format!(
                "plasticity index H_mic/(E' m) = {index:.3}: {} (Mikic 1974: elastic above 3, \
                 plastic below 0.33); elastic_contact_conductance gives Mikic's elastic value",
                if elastic {
                    "the asperities deform elastically"
                } else {
                    "elastic or plastic deformation, both conductances are reported"
                }
            )),
            Self::AccommodationEstimated { source, values } => Message::text(format!(
                "accommodation coefficients estimated ({}): {:.3} and {:.3}; measured values on \
                 engineering surfaces differ (He 0.58-0.67, Ar 0.87-0.96, N2 0.79-0.87, Song and \
                 Yovanovich 1989): give them with ",
                match source {
                    crate::choices::AccommodationSource::Correlation => {
                        "Song and Yovanovich's 1987 correlation"
                    }
                    crate::choices::AccommodationSource::Measured => {
                        "the middle of Song and Yovanovich's 1989 measured range"
                    }
                    crate::choices::AccommodationSource::Given => "given",
                },
                values[0],
                values[1]
            ))
            .n(Param::Accommodation),
            Self::GasDataExtrapolated {
                gas,
                temperature,
                range,
            } => Message::text(format!(
                "{temperature} K is outside the range of the {} data ({} K to {} K): the gas \
                 properties are extrapolated",
                crate::params::Choice::name(gas),
                range.0,
                range.1
            )),
            Self::GasAtZeroPressure => Message::text("gas pressure 0: the vacuum model (")
                .n(Param::GasPressure)
                .t(")"),
            Self::MeanFreePathUnbounded => Message::text("gas pressure 0 (")
                .n(Param::GasPressure)
                .t("): the mean free path is unbounded there (free-molecular), so none is given"),
            Self::MaterialConductivityOutside {
                body,
                ref material,
                temperature,
                range,
            } => Message::text(format!(
                "body {body}'s material {material}: its conductivity table covers {} to {} K \
                 and the joint is at {temperature} K, so the table's end value is used: the \
                 conductivity there is not measured (give it, or a temperature inside)",
                range[0], range[1]
            )),
            Self::VacuumIgnoresPressure { pressure } => Message::text("")
                .n(Param::GasPressure)
                .t(format!(" = {pressure:.4e} Pa is ignored: "))
                .set(Param::Gas, "vacuum")
                .t(" has no gas in the gaps"),
            Self::DenseGas { pressure } => Message::text(format!(
                "gas pressure {:.3e} Pa is above {} MPa, where the dilute-gas properties the \
                 model uses hold within a few percent (CoolProp, 300 K: air's conductivity \
                 +4 % at 3 MPa, +18 % at 10 MPa, more near condensation): the gap \
                 conductances are outside their range",
                pressure,
                crate::limits::DILUTE_GAS_PRESSURE / 1e6
            )),
            Self::FewCentralSpots {
                spots,
                central_radius,
                rolloff,
            } => format!(
                "the realised central pressure rests on {spots:.0} contact spots in the \
                 central disk (r < {:.3} um, all seeds), fewer than 10: not the average over many \
                 microcontacts the model's P0 is{}; P0 and a_L of the realisations are not \
                 comparable with the model here (more seeds average it, a shorter roll-off \
                 gives more spots)",
                central_radius * 1e6,
                rolloff.map_or(String::new(), |r| format!(
                    " (the surface's longest wavelength, {:.3} um, is comparable with the \
                     contact)",
                    r * 1e6
                ))
            )
            .into(),
            Self::ContactAtWindowEdge {
                seeds,
                of,
                pixels,
                window,
            } => format!(
                "the realised contact reaches the edge of the {:.4} mm window in {seeds} of \
                 {of} seeds ({pixels:.0} pixels within two of its inscribed circle or beyond \
                 it): nothing outside the window \
                 touches, so the load the surfaces would carry beyond it is pressed into it \
                 and the realised contact radius is the window's; give a larger window",
                window * 1e3
            )
            .into(),
            Self::UnresolvedContact { pixels, pixel } => format!(
                "the contact covers {pixels:.0} pixels of {:.3} um: fewer than 100, so the \
                 grid cannot resolve it and the realisations' P0, a_L and A_r H/F are set by \
                 the pixels; refine the grid (a smaller window or more pixels)",
                pixel * 1e6
            )
            .into(),
            Self::CoarseGrid {
                cutoff,
                pixel,
                pixels,
            } => format!(
                "the surface's shortest wavelength ({:.3} um) spans {pixels:.1} pixels of \
                 {:.3} um: fewer than 4, so its contact spots are a pixel or two and the \
                 pressure and contact area depend on the grid; refine the grid",
                cutoff * 1e6,
                pixel * 1e6
            )
            .into(),
            Self::PeriodicSeam { step, typical } => format!(
                "the flat contact takes the map as periodic, but its opposite edges do not \
                 meet: the step across the seam ({:.4} um RMS) is {:.1} times the map's own \
                 between neighbouring pixels ({:.4} um), so the seam is a ridge the solve \
                 presses on; a map whose edges match (or a larger one, whose seam is a smaller \
                 share) answers for the surface alone",
                step * 1e6,
                step / typical,
                typical * 1e6
            )
            .into(),
            Self::Anisotropic { slope_x, slope_y } => format!(
                "the map's RMS slopes differ by direction (rows {slope_x:.4}, columns \
                 {slope_y:.4}): the surface is anisotropic and the profile slope m used \
                 (their RMS) depends on the direction a profilometer would trace"
            )
            .into(),
            Self::SamplesRounded { given, used } => Message::text(format!(
                "{given} samples rounded up to {used}: Sobol' points are balanced in \
                 powers of two ("
            ))
            .n(Param::Samples)
            .t(")"),
            Self::Truncated {
                ref name,
                removed,
                ref support,
            } => format!(
                "{name}: its distribution was truncated to the physical range {support}, \
                 which removed {:.2} % of its probability (the samples follow the \
                 truncated distribution)",
                removed * 100.0
            )
            .into(),
            Self::SamplesFailed { failed, rows } => format!(
                "{failed} of {rows} samples have no answer (see failed, by cause): the \
                 statistics are over the others, and are biased if the failures \
                 cluster in one region of the inputs"
            )
            .into(),
            Self::CasesFailed { failed, cases } => format!(
                "{failed} of {cases} cases of the batch have no answer: their rows are NaN and \
                 their reasons are in errors"
            )
            .into(),
            Self::SampleWarnings {
                ref code,
                count,
                samples,
                ref example,
            } => format!("{count} of {samples} samples warn {code}, e.g.: {example}").into(),
            Self::MacrocontactExceedsBody {
                macrocontact_radius,
                body_radius,
            } => Message::text(format!(
                "the macrocontact radius ({}) exceeds the body radius ({}): the half-space \
                 model is outside its range; the approximate model handles this (Eq. 27, ",
                mm(macrocontact_radius),
                mm(body_radius)
            ))
            .set(Param::Model, "approx")
            .t(")"),
        }
    }
}

/// One diagnostic as programs read it.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct DiagnosticRecord {
    /// Stable identifier, e.g. `outside_fitted_range`.
    pub code: &'static str,
    /// `note` or `warning`.
    pub level: Level,
    /// The message.
    pub message: String,
}

/// The notes and warnings of a result (serialised as `notes`, `warnings`, `diagnostics`).
#[derive(Debug, Clone, PartialEq, Default, Serialize, JsonSchema)]
pub struct Diagnostics {
    /// How the answer was obtained (messages).
    pub notes: Vec<String>,
    /// Where the answer is outside a model's range (messages).
    pub warnings: Vec<String>,
    /// Every note and warning with its code.
    pub diagnostics: Vec<DiagnosticRecord>,
    #[serde(skip)]
    #[schemars(skip)]
    typed: Vec<Diagnostic>,
}

impl Diagnostics {
    /// Adds one.
    pub fn push(&mut self, d: Diagnostic) {
        let message = d.message().render(FrontEnd::Toml);
        match d.level() {
            Level::Note => self.notes.push(message.clone()),
            Level::Warning => self.warnings.push(message.clone()),
        }
        self.diagnostics.push(DiagnosticRecord {
            code: d.code(),
            level: d.level(),
            message,
        });
        self.typed.push(d);
    }

    /// Adds several.
    pub fn extend(&mut self, ds: impl IntoIterator<Item = Diagnostic>) {
        for d in ds {
            self.push(d);
        }
    }

    /// The typed diagnostics.
    pub fn typed(&self) -> &[Diagnostic] {
        &self.typed
    }

    /// `(level, message)` for a front end.
    pub fn rendered(&self, front_end: FrontEnd) -> Vec<(Level, String)> {
        self.typed
            .iter()
            .map(|d| (d.level(), d.message().render(front_end)))
            .collect()
    }
}

impl FromIterator<Diagnostic> for Diagnostics {
    fn from_iter<I: IntoIterator<Item = Diagnostic>>(iter: I) -> Self {
        let mut d = Diagnostics::default();
        d.extend(iter);
        d
    }
}
