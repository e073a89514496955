//! `deterministic`: the rough sphere simulated on realised Gaussian surfaces by the
//! boundary-element method ([`roughcontact_model::bem`]), averaged over an ensemble of seeds, beside
//! the statistical full model for the same case (constant hardness; the realised mean
//! sigma and slope).

use schemars::JsonSchema;
use serde::Serialize;

use crate::case::CaseSpec;
use roughcontact_core::diagnostics::Diagnostics;
use roughcontact_core::error::{ParamError, SolveError};
use roughcontact_core::params::Param;
use roughcontact_model::bem::ensemble;
use roughcontact_model::bem::surface::CUTOFF_PIXELS;
use roughcontact_model::mechanics::hertz::HertzContact;
use roughcontact_model::mechanics::solver::Solver;

pub use crate::case::deterministic::DEFAULT_SEEDS;
use crate::case::deterministic::{DeterministicGrid, DeterministicInputs};

/// A mean over the seeds with its standard error.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, JsonSchema)]
pub struct Estimate {
    /// Mean over the seeds.
    pub mean: f64,
    /// Standard error of the mean (std / sqrt(seeds); null for one seed).
    pub std_error: Option<f64>,
}

impl Estimate {
    pub(crate) fn of(values: impl Iterator<Item = f64>) -> Self {
        let v: Vec<f64> = values.collect();
        let n = v.len() as f64;
        let mean = v.iter().sum::<f64>() / n;
        let std_error = (v.len() > 1)
            .then(|| (v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0) / n).sqrt());
        Self { mean, std_error }
    }
}

/// The realised surfaces.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct RealisedSurface {
    /// "generated" (Gaussian random surfaces, one per seed) or "height_map" (the map given).
    pub source: &'static str,
    /// RMS height, m (each realisation scaled to it exactly).
    #[schemars(extend("x-unit" = "m"))]
    pub roughness: f64,
    /// RMS profile slope m (the model's slope), mean over the seeds.
    pub slope: Estimate,
    /// RMS gradient, mean over the seeds: sqrt(2) m for an isotropic surface.
    pub gradient: Estimate,
    /// Hurst exponent (generated surfaces).
    pub hurst: Option<f64>,
    /// Roll-off wavelength, m (generated surfaces).
    #[schemars(extend("x-unit" = "m"))]
    pub rolloff: Option<f64>,
    /// Short-wavelength cutoff, m (generated surfaces).
    #[schemars(extend("x-unit" = "m"))]
    pub cutoff: Option<f64>,
}

/// The statistical full model for the same case.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct FullModelValues {
    /// Mean pressure over the central disk (as the simulation's), Pa.
    #[schemars(extend("x-unit" = "Pa"))]
    pub max_pressure: f64,
    /// P(0), Pa.
    #[schemars(extend("x-unit" = "Pa"))]
    pub central_pressure: f64,
    /// a_L (1 % of P0), m.
    #[schemars(extend("x-unit" = "m"))]
    pub macrocontact_radius: f64,
    /// Real contact area, m^2.
    #[schemars(extend("x-unit" = "m^2"))]
    pub real_contact_area: f64,
    /// A_r H / F.
    pub real_area_hardness_to_load: f64,
    /// 1 / R_j of the full thermal model in a vacuum between half-spaces (R_s + R_L, no
    /// flux tube: the boundary elements' problem), W/K, with a conductivity and a law that
    /// has the curved contact's thermal model.
    #[schemars(extend("x-unit" = "W/K"))]
    pub joint_conductance: Option<f64>,
    /// dF/du0 of the full model by the central difference of its approach at
    /// `(1 -+ 0.05) F`, N/m, with a conductivity.
    #[schemars(extend("x-unit" = "N/m"))]
    pub stiffness: Option<f64>,
}

/// Radial profiles: the simulation's annulus averages over the seeds, the full model and
/// Hertz at the same radii.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct DeterministicProfile {
    /// Mid-radius of each annulus (one pixel wide), m.
    #[schemars(extend("x-unit" = "m"))]
    pub r: Vec<f64>,
    /// Mean over the seeds of the annulus-averaged pressure, Pa.
    #[schemars(extend("x-unit" = "Pa"))]
    pub pressure: Vec<f64>,
    /// Its standard error over the seeds, Pa (0 for one seed).
    #[schemars(extend("x-unit" = "Pa"))]
    pub std_error: Vec<f64>,
    /// The full model's P(r), Pa.
    #[schemars(extend("x-unit" = "Pa"))]
    pub full_model: Vec<f64>,
    /// Hertz's pressure, Pa.
    #[schemars(extend("x-unit" = "Pa"))]
    pub hertz: Vec<f64>,
}

/// The result of `deterministic`.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct DeterministicReport {
    /// "deterministic".
    pub command: &'static str,
    /// Pixels per side.
    pub grid: usize,
    /// Side of the window, m.
    #[schemars(extend("x-unit" = "m"))]
    pub window: f64,
    /// Side of a pixel, m.
    #[schemars(extend("x-unit" = "m"))]
    pub pixel: f64,
    /// Seeds simulated.
    pub seeds: usize,
    /// Load, N.
    #[schemars(extend("x-unit" = "N"))]
    pub load: f64,
    /// Constant hardness, Pa.
    #[schemars(extend("x-unit" = "Pa"))]
    pub hardness: f64,
    /// The realised surfaces' statistics.
    pub surface: RealisedSurface,
    /// Mean pressure over the central disk of radius `central_radius`, Pa.
    pub max_pressure: Estimate,
    /// Radius of the central disk, m.
    #[schemars(extend("x-unit" = "m"))]
    pub central_radius: f64,
    /// Macrocontact radius a_L (annulus-averaged pressure at 1 % of the central), m.
    pub macrocontact_radius: Estimate,
    /// Real contact area, m^2.
    pub real_contact_area: Estimate,
    /// A_r H / F: 1 when every contact point is at the hardness.
    pub real_area_hardness_to_load: Estimate,
    /// Fraction of the contact pixels at the hardness.
    pub plastic_fraction: Estimate,
    /// Contact spots (4-connected clusters of contact pixels) reaching into the central
    /// disk: what the realised P0 averages over, per seed.
    pub central_spots: Estimate,
    /// Pixels in contact, per seed.
    pub contact_pixels: Estimate,
    /// Most iterations of a seed's contact solve.
    pub iterations: usize,
    /// The effective conductivity k_s, W/(m K), if given.
    #[schemars(extend("x-unit" = "W/(m K)"))]
    pub conductivity: Option<f64>,
    /// The isothermal spots' conductance of each seed's contact mask between half-spaces,
    /// W/K (the half-space's operator with k_s for the modulus: micro- and macroscopic
    /// constriction together), with a conductivity.
    #[schemars(extend("x-unit" = "W/K"))]
    pub spots_conductance: Option<Estimate>,
    /// The spots' conductance over the full model's joint conductance.
    pub joint_conductance_ratio: Option<f64>,
    /// The normal stiffness dF/dd of each seed by the central difference of its own
    /// load-approach curve (two more solves at `(1 -+ 0.05) F`), N/m, with a conductivity.
    #[schemars(extend("x-unit" = "N/m"))]
    pub stiffness: Option<Estimate>,
    /// Barber's analogy on it, `k_s K / E'`, W/K: the spots' conductance where the contact
    /// is elastic (to the discretisation's error), apart where pixels are at the hardness.
    #[schemars(extend("x-unit" = "W/K"))]
    pub analogy_conductance: Option<Estimate>,
    /// The full model for the same case (the realised mean sigma and slope).
    pub full_model: FullModelValues,
    /// The simulation's central pressure over the full model's (same disk).
    pub max_pressure_ratio: f64,
    /// The simulation's a_L over the full model's.
    pub macrocontact_radius_ratio: f64,
    /// Hertz for the same case.
    pub hertz: HertzContact,
    /// The radial profiles.
    pub profile: DeterministicProfile,
    /// Notes and warnings.
    #[serde(flatten)]
    pub diagnostics: Diagnostics,
}

/// Simulates the case's rough sphere on realised surfaces and compares it with the full
/// model (see the module docs and `docs/deterministic.md`).
pub fn deterministic(case: &CaseSpec, solver: &Solver) -> Result<DeterministicReport, SolveError> {
    deterministic_with(case, None, solver)
}

/// Fewer contact spots than this under the central disk (over all the seeds together) are
/// warned of: the relative scatter of a mean over `N` spots is about `1/sqrt(N)`, 30 % at
/// 10. (Table 1 on 7.8 um pixels has about 4 a seed: its 40 seeds average 160.)
const MIN_CENTRAL_SPOTS: f64 = 10.0;
/// Fewer pixels in contact than this are warned of: the contact area is then counted in
/// pixels a few at a time (a spot is at least one).
const MIN_CONTACT_PIXELS: f64 = 100.0;

/// [`deterministic`], or with `map` the measured height map instead of generated
/// surfaces: its central square (levelled, an even side of at most
/// [`roughcontact_model::bem::MAX_GRID`] pixels) is the grid and the window, its Sq and RMS profile
/// slope replace the case's roughness and slope, one surface (no seeds).
pub fn deterministic_with(
    case: &CaseSpec,
    map: Option<&roughcontact_model::surfaces::heightmap::HeightMap>,
    solver: &Solver,
) -> Result<DeterministicReport, SolveError> {
    deterministic_observed(case, map, solver, &|| {})
}

/// [`deterministic_with`], calling `seed_done` as each seed's contact solve ends (for a
/// progress bar: the number of seeds is the case's `seeds`, 1 with a map).
pub fn deterministic_observed(
    case: &CaseSpec,
    map: Option<&roughcontact_model::surfaces::heightmap::HeightMap>,
    solver: &Solver,
    seed_done: &(dyn Fn() + Sync),
) -> Result<DeterministicReport, SolveError> {
    let inputs = case.deterministic_inputs(map)?;
    // the approximate model's a_L sizes the window
    // (with the plastic microcontacts, whatever the case's law: a size, not a result)
    let mut approx_case = inputs.case.clone();
    approx_case.set_choice(Param::Model, crate::report::Model::Approx)?;
    approx_case.set_choice(
        Param::AsperityModel,
        roughcontact_model::mechanics::micro::AsperityModel::Plastic,
    )?;
    for p in [
        Param::SummitRadius,
        Param::SummitDensity,
        Param::YieldStrength,
    ] {
        approx_case.remove(p);
    }
    let expected = match crate::report::solve(&approx_case, solver)? {
        crate::report::SolveReport::Approx(a) => a.contact.macrocontact_radius,
        _ => inputs.hertz.contact_radius,
    };
    let DeterministicGrid {
        window,
        grid,
        seeds,
        hurst,
        spec,
        pixel,
    } = inputs.grid(expected, solver.cancel_token().cloned())?;
    let DeterministicInputs {
        case,
        measured,
        contact,
        load,
        hardness,
        smooth,
        hertz: hz,
        ..
    } = inputs;
    let case = &case;
    let mut diagnostics = Diagnostics::default();
    if smooth && case.number(Param::Slope).is_some_and(|m| m > 0.0) {
        diagnostics.push(roughcontact_core::diagnostics::Diagnostic::SlopeIgnored);
    }
    let (results, spectrum) = match &measured {
        Some((p, heights, _, _)) => {
            diagnostics.extend(p.diagnostics.typed().iter().cloned());
            let one = ensemble::run_measured(&spec, heights, p.slope, p.gradient)?;
            seed_done();
            (vec![one], None)
        }
        None => {
            let q = ensemble::wavenumbers(&spec)?;
            let cutoff = 2.0 * std::f64::consts::PI / q.cutoff;
            if cutoff < CUTOFF_PIXELS * pixel * (1.0 - 1e-9) {
                diagnostics.push(roughcontact_core::diagnostics::Diagnostic::CoarseGrid {
                    cutoff,
                    pixel,
                    pixels: cutoff / pixel,
                });
            }
            (ensemble::run_with(&spec, seed_done)?, Some(q))
        }
    };
    let est = |f: &dyn Fn(&ensemble::SeedResult) -> f64| Estimate::of(results.iter().map(f));
    // a realisation that cannot resolve the contact says so: too few spots under the
    // central disk, over all the seeds, for P0 to be an average over microcontacts, or too
    // few pixels in contact
    let spots = est(&|s| s.central_spots as f64).mean;
    if !smooth && spots * (results.len() as f64) < MIN_CENTRAL_SPOTS {
        diagnostics.push(
            roughcontact_core::diagnostics::Diagnostic::FewCentralSpots {
                spots: spots * results.len() as f64,
                central_radius: spec.central_radius,
                rolloff: spectrum.map(|q| 2.0 * std::f64::consts::PI / q.rolloff),
            },
        );
    }
    let pixels = est(&|s| s.contact_pixels as f64).mean;
    // a central disk that holds no pixel has no realised P0 (its mean over no pixels
    // would read 0): refused, naming the load and the grid, not answered as a success
    if spec.central_radius < 0.5 * pixel {
        return Err(ParamError::conflict(
            roughcontact_core::message::Message::text(format!(
                "the realised contact is smaller than the grid resolves: its central disk \
                 (r < {:.4e} m) holds no pixel of {pixel:.4e} m ({pixels:.0} pixels in contact \
                 on average), so there is no realised P0; give a larger ",
                spec.central_radius
            ))
            .n(Param::Load)
            .t(", or a finer grid (")
            .n(Param::Grid)
            .t(" or a smaller ")
            .n(Param::Window)
            .t(")"),
        )
        .into());
    }
    let at_edge: Vec<f64> = results
        .iter()
        .filter(|s| s.edge_pixels > 0)
        .map(|s| s.edge_pixels as f64)
        .collect();
    if !at_edge.is_empty() {
        diagnostics.push(
            roughcontact_core::diagnostics::Diagnostic::ContactAtWindowEdge {
                seeds: at_edge.len(),
                of: results.len(),
                pixels: at_edge.iter().sum::<f64>() / at_edge.len() as f64,
                window: spec.window,
            },
        );
    }
    if pixels < MIN_CONTACT_PIXELS {
        diagnostics
            .push(roughcontact_core::diagnostics::Diagnostic::UnresolvedContact { pixels, pixel });
    }
    let slope_est = est(&|s| s.slope);
    let full_case = realised_case(
        case,
        hardness,
        slope_est.mean,
        window,
        spectrum.map(|q| (q, &spec.spectrum, spec.grid)),
        &mut diagnostics,
    )?;
    let full = match crate::report::solve(&full_case, solver)? {
        crate::report::SolveReport::Full(f) => f,
        _ => {
            return Err(ParamError::invalid(
                Param::Model,
                f64::NAN,
                "internal: the full model did not answer",
            )
            .into())
        }
    };
    let fp = &full.profile;
    let interp = |r: f64| -> f64 {
        match fp.r.iter().position(|x| *x >= r) {
            Some(0) => fp.pressure[0],
            Some(k) => {
                let t = (r - fp.r[k - 1]) / (fp.r[k] - fp.r[k - 1]);
                fp.pressure[k - 1] + t * (fp.pressure[k] - fp.pressure[k - 1])
            }
            None => 0.0,
        }
    };
    // the full model's mean over the central disk: int P 2 pi r dr / (pi r_c^2)
    let rc = spec.central_radius;
    let steps = 400;
    let disk = (0..steps)
        .map(|i| {
            let r = (i as f64 + 0.5) * rc / steps as f64;
            interp(r) * 2.0 * r * (rc / steps as f64)
        })
        .sum::<f64>()
        / (rc * rc);
    // the full thermal model between half-spaces (no flux tube), in a vacuum, when a
    // conductivity is given and the law has the curved contact's thermal model (a smooth
    // sphere has none: its spot is Hertz's disk, 2 k_s a_Hz)
    let conductivity = spec.conductivity;
    let joint_conductance = match conductivity {
        Some(_) if !smooth && case.law().capabilities().has_curved_thermal => {
            let mut thermal_case = full_case.clone();
            thermal_case.remove(Param::BodyRadius);
            match crate::report::thermal(&thermal_case, solver)? {
                crate::report::ThermalOutcome::One(t) => {
                    t.resistance.map(|r| 1.0 / r.joint_resistance)
                }
                crate::report::ThermalOutcome::Both(b) => {
                    b.full.resistance.map(|r| 1.0 / r.joint_resistance)
                }
            }
        }
        _ => None,
    };
    let spots_conductance = conductivity.map(|_| {
        Estimate::of(
            results
                .iter()
                .map(|s| s.spots_conductance.unwrap_or(f64::NAN)),
        )
    });
    // the full model's dF/du0 beside the seeds' (its approach at (1 -+ s) F)
    let model_stiffness = match conductivity {
        Some(_) => {
            let s = roughcontact_model::bem::flat::STIFFNESS_STEP;
            let approach = |f: f64| -> Result<f64, SolveError> {
                let mut c = full_case.clone();
                c.set(Param::Load, f)?;
                match crate::report::solve(&c, solver)? {
                    crate::report::SolveReport::Full(r) => Ok(r.approach),
                    _ => Err(ParamError::invalid(
                        Param::Model,
                        f64::NAN,
                        "internal: the full model did not answer",
                    )
                    .into()),
                }
            };
            let (below, above) = (approach((1.0 - s) * load)?, approach((1.0 + s) * load)?);
            Some(2.0 * s * load / (below - above).abs())
        }
        None => None,
    };
    let full_values = FullModelValues {
        stiffness: model_stiffness,
        joint_conductance,
        max_pressure: disk,
        central_pressure: full.contact.max_pressure,
        macrocontact_radius: full.contact.macrocontact_radius,
        real_contact_area: full.real_contact_area,
        real_area_hardness_to_load: full.real_contact_area * hardness / load,
    };
    let r = ensemble::radii(grid, pixel);
    let bins = r.len();
    let mean_profile: Vec<f64> = (0..bins)
        .map(|k| results.iter().map(|s| s.profile[k]).sum::<f64>() / seeds as f64)
        .collect();
    let se_profile: Vec<f64> = (0..bins)
        .map(|k| {
            if seeds < 2 {
                return 0.0;
            }
            let m = mean_profile[k];
            (results
                .iter()
                .map(|s| (s.profile[k] - m).powi(2))
                .sum::<f64>()
                / (seeds as f64 - 1.0)
                / seeds as f64)
                .sqrt()
        })
        .collect();
    let hertz_p: Vec<f64> = r
        .iter()
        .map(|x| {
            let s = 1.0 - (x / hz.contact_radius).powi(2);
            if s > 0.0 {
                hz.max_pressure * s.sqrt()
            } else {
                0.0
            }
        })
        .collect();
    let max_pressure = est(&|s| s.central_pressure);
    // a_L of the ensemble-averaged profile (the model's pressure is an average over many
    // microcontacts: one seed's annuli at the 1 % level catch stray spots), its standard
    // error by the jackknife over the seeds
    let a_of = |skip: Option<usize>| -> f64 {
        let kept: Vec<&ensemble::SeedResult> = results
            .iter()
            .enumerate()
            .filter(|(i, _)| Some(*i) != skip)
            .map(|(_, s)| s)
            .collect();
        let m = kept.len() as f64;
        let profile: Vec<f64> = (0..bins)
            .map(|k| kept.iter().map(|s| s.profile[k]).sum::<f64>() / m)
            .collect();
        let p0 = kept.iter().map(|s| s.central_pressure).sum::<f64>() / m;
        ensemble::edge(&r, &profile, 0.01 * p0)
    };
    let a_all = a_of(None);
    let macrocontact_radius = Estimate {
        mean: a_all,
        std_error: (seeds > 1).then(|| {
            let loo: Vec<f64> = (0..seeds).map(|i| a_of(Some(i))).collect();
            let m = loo.iter().sum::<f64>() / seeds as f64;
            let n = seeds as f64;
            ((n - 1.0) / n * loo.iter().map(|x| (x - m).powi(2)).sum::<f64>()).sqrt()
        }),
    };
    let report = DeterministicReport {
        command: "deterministic",
        grid,
        window,
        pixel,
        seeds,
        load,
        hardness,
        surface: RealisedSurface {
            source: if measured.is_some() {
                "height_map"
            } else {
                "generated"
            },
            roughness: contact.roughness(),
            slope: slope_est,
            gradient: est(&|s| s.gradient),
            hurst: spectrum.map(|_| hurst),
            rolloff: spectrum.map(|q| 2.0 * std::f64::consts::PI / q.rolloff),
            cutoff: spectrum.map(|q| 2.0 * std::f64::consts::PI / q.cutoff),
        },
        max_pressure_ratio: max_pressure.mean / full_values.max_pressure,
        macrocontact_radius_ratio: macrocontact_radius.mean / full_values.macrocontact_radius,
        max_pressure,
        central_radius: rc,
        macrocontact_radius,
        real_contact_area: est(&|s| s.real_contact_area),
        real_area_hardness_to_load: est(&|s| s.real_contact_area * hardness / load),
        plastic_fraction: est(&|s| s.plastic_fraction),
        central_spots: est(&|s| s.central_spots as f64),
        contact_pixels: est(&|s| s.contact_pixels as f64),
        iterations: results.iter().map(|s| s.iterations).max().unwrap_or(0),
        conductivity,
        joint_conductance_ratio: spots_conductance
            .zip(joint_conductance)
            .map(|(s, j)| s.mean / j),
        spots_conductance,
        stiffness: conductivity
            .map(|_| Estimate::of(results.iter().map(|s| s.stiffness.unwrap_or(f64::NAN)))),
        analogy_conductance: conductivity.map(|k| {
            Estimate::of(
                results
                    .iter()
                    .map(|s| k * s.stiffness.unwrap_or(f64::NAN) / spec.modulus),
            )
        }),
        full_model: full_values,
        hertz: hz,
        profile: DeterministicProfile {
            full_model: r.iter().map(|x| interp(*x)).collect(),
            r,
            pressure: mean_profile,
            std_error: se_profile,
            hertz: hertz_p,
        },
        diagnostics,
    };
    crate::finite::check(&report)?;
    Ok(report)
}

/// The case the statistical models answer beside the boundary elements: the case's law
/// (the full model for a sphere), the constant hardness for a law that takes one, the
/// realised mean `slope`; a law on the spectrum gets the realised surfaces' own (the
/// window its long cutoff, the roll-off the realisations had) unless the case gives them,
/// and a law with summits gets McCool's from the realised spectrum's moments (with a note)
/// when the case gives none. `generated`: the generated surfaces' wavenumbers, spectrum
/// and grid (`None` for a measured map).
pub(crate) fn realised_case(
    case: &CaseSpec,
    hardness: f64,
    slope: f64,
    window: f64,
    generated: Option<(
        roughcontact_model::bem::surface::Wavenumbers,
        &roughcontact_model::bem::surface::SpectrumSpec,
        usize,
    )>,
    diagnostics: &mut Diagnostics,
) -> Result<CaseSpec, SolveError> {
    let spectrum = generated.map(|g| g.0);
    let pixel = window / generated.map_or(1, |g| g.2) as f64;
    // the full model for the same case with the case's law: constant hardness (for a law
    // that takes one), the realised mean slope, and summits from the realised spectrum's
    // moments when the law has summits and none are given
    let law = case.law();
    let mut full_case = case.clone();
    full_case.set_choice(Param::Model, crate::report::Model::Full)?;
    full_case.remove(Param::VickersC1);
    full_case.remove(Param::VickersC2);
    if law.capabilities().takes_hardness {
        full_case.set(Param::Hardness, hardness)?;
    } else {
        full_case.remove(Param::Hardness);
    }
    let mut realised = CaseSpec::new();
    realised.set(Param::Slope, slope)?;
    // a law on the spectrum has the realised surfaces' own: its longest wavelength the
    // window (their plateau runs from it to the roll-off), unless the case gives one,
    if law.capabilities().takes_spectrum {
        if case.number(Param::LongCutoff).is_none() {
            realised.set(Param::LongCutoff, window)?;
        }
        // and the roll-off the realisations were given (found from the grid when the case
        // has none)
        if let (None, Some(q)) = (case.number(Param::Rolloff), spectrum) {
            realised.set(Param::Rolloff, 2.0 * std::f64::consts::PI / q.rolloff)?;
        }
    }
    let summits_given =
        case.number(Param::SummitRadius).is_some() || case.number(Param::SummitDensity).is_some();
    if let (true, false, Some((q, spectrum, grid))) =
        (law.capabilities().takes_summits, summits_given, generated)
    {
        let (r2, r4) =
            roughcontact_model::bem::surface::profile_moment_ratios(grid, pixel, q, spectrum.hurst);
        let sigma2 = spectrum.roughness.powi(2);
        let (m2, m4) = (r2 * sigma2, r4 * sigma2);
        let (radius, density) = roughcontact_model::surfaces::surface::mccool_summits(m2, m4);
        realised.set(Param::SummitRadius, radius)?;
        realised.set(Param::SummitDensity, density)?;
        diagnostics.push(
            roughcontact_core::diagnostics::Diagnostic::SummitsFromSpectrum { radius, density },
        );
    }
    let full_case = full_case.merged_with(&realised);
    Ok(full_case)
}
