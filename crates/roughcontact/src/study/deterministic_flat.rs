//! `deterministic` with a flat (`radius = "flat"` and nominal pressures): the nominally
//! flat contact of realised periodic surfaces on the periodic half-space by the boundary
//! elements ([`roughcontact_model::bem::flat`]), averaged over seeds, beside Persson's
//! theory on each realisation's own periodogram and the flat-flat joint model of the case's
//! law on the realised sigma and slope (`docs/deterministic.md`, "The flat contact").

use schemars::JsonSchema;
use serde::Serialize;

use super::deterministic::{realised_case, Estimate, RealisedSurface};
use crate::case::CaseSpec;
use roughcontact_core::diagnostics::{Diagnostic, Diagnostics};
use roughcontact_core::error::{ParamError, SolveError};
use roughcontact_core::params::{Name, Param};
use roughcontact_model::bem::flat::{self, FlatSeed, STIFFNESS_STEP};
use roughcontact_model::bem::surface::CUTOFF_PIXELS;
use roughcontact_model::mechanics::persson::{Correction, PerssonPoint, PerssonTheory};
use roughcontact_model::mechanics::solver::Solver;
use roughcontact_model::surfaces::heightmap::HeightMap;
use roughcontact_model::surfaces::spectrum::{Spectrum, Window};

/// Persson's theory on the realisations' periodograms at one pressure: the means over the
/// seeds.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct PerssonValues {
    /// A/A0.
    pub area_fraction: Estimate,
    /// Mean interfacial separation u, m.
    #[schemars(extend("x-unit" = "m"))]
    pub separation: Estimate,
    /// K = -dp/du, Pa/m.
    #[schemars(extend("x-unit" = "Pa/m"))]
    pub stiffness: Estimate,
    /// k_s K / E', W/(m^2 K), with a conductivity.
    #[schemars(extend("x-unit" = "W/(m^2 K)"))]
    pub contact_conductance: Option<Estimate>,
}

/// The flat-flat joint model of the case's law on the realised sigma and mean slope at one
/// pressure (the `solve` and `thermal` commands' answer for that flat case).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, JsonSchema)]
pub struct FlatModelValues {
    /// A_r/A_a.
    pub area_fraction: f64,
    /// The separation Y of the mean planes, m.
    #[schemars(extend("x-unit" = "m"))]
    pub separation: f64,
    /// -dp/dY by the central difference of the model's own Y at `(1 -+ 0.05) p`, Pa/m.
    #[schemars(extend("x-unit" = "Pa/m"))]
    pub stiffness: f64,
    /// The law's contact conductance h_c, W/(m^2 K), with a conductivity.
    #[schemars(extend("x-unit" = "W/(m^2 K)"))]
    pub contact_conductance: Option<f64>,
    /// Mikic's elastic correlation, W/(m^2 K), with a conductivity.
    #[schemars(extend("x-unit" = "W/(m^2 K)"))]
    pub elastic_conductance: Option<f64>,
    /// CMY's plastic correlation, W/(m^2 K), with a conductivity.
    #[schemars(extend("x-unit" = "W/(m^2 K)"))]
    pub plastic_conductance: Option<f64>,
}

/// The flat contact at one nominal pressure.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct FlatContactRow {
    /// Nominal pressure p, Pa.
    #[schemars(extend("x-unit" = "Pa"))]
    pub pressure: f64,
    /// The boundary elements' A/A0 (pixels in contact over all).
    pub area_fraction: Estimate,
    /// The boundary elements' mean gap (Persson's u), m.
    #[schemars(extend("x-unit" = "m"))]
    pub mean_gap: Estimate,
    /// -dp/du by the central difference of each seed's own load-approach curve, Pa/m.
    #[schemars(extend("x-unit" = "Pa/m"))]
    pub stiffness: Estimate,
    /// The isothermal spots' conductance of each seed's contact mask, W/(m^2 K), with a
    /// conductivity.
    #[schemars(extend("x-unit" = "W/(m^2 K)"))]
    pub spots_conductance: Option<Estimate>,
    /// The stiffness analogy k_s K / E' on each seed's finite-difference K, W/(m^2 K),
    /// with a conductivity (Barber: the spots' conductance, to the discretisation's error).
    #[schemars(extend("x-unit" = "W/(m^2 K)"))]
    pub analogy_conductance: Option<Estimate>,
    /// Fraction of the contact pixels at the hardness (0: the contact is elastic).
    pub plastic_fraction: Estimate,
    /// Most iterations of a seed's contact solve at this pressure.
    pub iterations: usize,
    /// Persson's theory on the realisations' periodograms.
    pub persson: PerssonValues,
    /// The flat-flat joint model of the case's law (`None` for a law on the spectrum:
    /// Persson's is above).
    pub model: Option<FlatModelValues>,
}

/// The result of `deterministic` with a flat.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct DeterministicFlatReport {
    /// "deterministic".
    pub command: &'static str,
    /// "flat".
    pub geometry: &'static str,
    /// Pixels per side.
    pub grid: usize,
    /// Side of the periodic window, m.
    #[schemars(extend("x-unit" = "m"))]
    pub window: f64,
    /// Side of a pixel, m.
    #[schemars(extend("x-unit" = "m"))]
    pub pixel: f64,
    /// Seeds simulated.
    pub seeds: usize,
    /// The contact modulus E', Pa.
    #[schemars(extend("x-unit" = "Pa"))]
    pub modulus: f64,
    /// Constant hardness, Pa.
    #[schemars(extend("x-unit" = "Pa"))]
    pub hardness: f64,
    /// The effective conductivity k_s, W/(m K), if given.
    #[schemars(extend("x-unit" = "W/(m K)"))]
    pub conductivity: Option<f64>,
    /// The realised surfaces' statistics.
    pub surface: RealisedSurface,
    /// Persson's form.
    pub correction: Correction,
    /// Its gamma.
    pub gamma: f64,
    /// The relative step of the finite differences.
    pub stiffness_step: f64,
    /// One row per pressure, in the order asked.
    pub rows: Vec<FlatContactRow>,
    /// Notes and warnings.
    #[serde(flatten)]
    pub diagnostics: Diagnostics,
}

/// One realisation's Persson points at each pressure (from its periodogram, no window: a
/// generated surface is periodic, and a measured square is taken as periodic by the
/// boundary elements too), and its RMS height.
type SeedTheory = Vec<PerssonPoint>;

/// The flat contact of the case's realised surfaces at `pressures` (Pa; `None`: the
/// case's `pressure`), or of the measured `map`'s central square; see the module docs.
/// `seed_done` is called as each seed ends.
///
/// Every number of the result is finite (checked before it is returned).
pub fn deterministic_flat(
    case: &CaseSpec,
    map: Option<&HeightMap>,
    pressures: Option<&[f64]>,
    solver: &Solver,
    seed_done: &(dyn Fn() + Sync),
) -> Result<DeterministicFlatReport, SolveError> {
    let inputs = case.deterministic_flat_inputs(map, pressures, solver.cancel_token().cloned())?;
    let spec = &inputs.spec;
    let case = &inputs.case;
    let (modulus, correction, gamma) = (spec.modulus, inputs.correction, inputs.gamma);
    let pressures = spec.pressures.clone();
    let unusable = |e: roughcontact_model::surfaces::trace::TraceError| {
        SolveError::Param(ParamError::Unreadable {
            param: Name::Other("spectrum"),
            text: String::new(),
            why: e.to_string(),
        })
    };
    let theory = |heights: &[f64]| -> Result<SeedTheory, SolveError> {
        let n = spec.grid;
        let map =
            HeightMap::new(n, n, heights.to_vec(), spec.window / n as f64).map_err(unusable)?;
        let psd = Spectrum::from_map(&map, Window::None).map_err(unusable)?;
        PerssonTheory::new(&psd, modulus, correction, Some(gamma))
            .and_then(|t| t.curve(&pressures))
            .map_err(unusable)
    };
    let mut diagnostics = Diagnostics::default();
    if inputs.surface.slope_source == roughcontact_model::surfaces::surface::SlopeSource::Lambert {
        diagnostics.push(Diagnostic::LambertSlope {
            slope: inputs.surface.slope,
        });
    }
    let (seeds, generated): (Vec<FlatSeed<SeedTheory>>, _) = match &inputs.measured {
        Some((p, heights, side, _)) => {
            diagnostics.extend(p.diagnostics.typed().iter().cloned());
            let (step, typical) = seam(heights, *side);
            if step > SEAM_RATIO * typical {
                diagnostics.push(Diagnostic::PeriodicSeam { step, typical });
            }
            let one = flat::run_flat_measured(spec, heights, p.slope, p.gradient, &theory)?;
            seed_done();
            (vec![one], None)
        }
        None => {
            let q = roughcontact_model::bem::surface::spectrum_for(
                &spec.spectrum,
                spec.grid,
                inputs.pixel,
            )?;
            let cutoff = 2.0 * std::f64::consts::PI / q.cutoff;
            if cutoff < CUTOFF_PIXELS * inputs.pixel * (1.0 - 1e-9) {
                diagnostics.push(Diagnostic::CoarseGrid {
                    cutoff,
                    pixel: inputs.pixel,
                    pixels: cutoff / inputs.pixel,
                });
            }
            (flat::run_flat(spec, seed_done, &theory)?, Some(q))
        }
    };
    let est = |f: &dyn Fn(&FlatSeed<SeedTheory>) -> f64| Estimate::of(seeds.iter().map(f));
    let slope = est(&|s| s.slope);
    let k_s = spec.conductivity;
    // the flat-flat model of the case's law on the realised surface, one flat case a
    // pressure (and its two neighbours for the stiffness)
    let law = case.law();
    let model_case = match law.capabilities().flat_joint_command {
        Some(_) => None,
        None => {
            let mut c = realised_case(
                case,
                inputs.hardness,
                slope.mean,
                spec.window,
                generated.map(|q| (q, &spec.spectrum, spec.grid)),
                &mut diagnostics,
            )?;
            // the flat-flat joint takes the microhardness whatever its law (its plastic
            // mechanics and CMY's conductance beside the law's)
            c.remove(Param::Load);
            c.set(Param::Hardness, inputs.hardness)?;
            Some(c)
        }
    };
    let model_at = |p: f64| -> Result<FlatModelValues, SolveError> {
        let Some(base) = &model_case else {
            return Err(
                ParamError::conflict(roughcontact_core::message::Message::text(
                    "internal: no flat-flat model for this law",
                ))
                .into(),
            );
        };
        // the conductances at p only: the neighbours give the stiffness's separations
        let separation_at = |p: f64, thermal: bool| -> Result<ModelAt, SolveError> {
            let mut c = base.clone();
            c.set(Param::Pressure, p)?;
            if thermal {
                let t = match crate::report::thermal(&c, solver)? {
                    crate::report::ThermalOutcome::One(t) => t,
                    crate::report::ThermalOutcome::Both(b) => Box::new(b.full),
                };
                let crate::report::Mechanics::Conforming(m) = &t.mechanics else {
                    return Err(internal());
                };
                Ok((
                    m.state.real_area_ratio,
                    m.state.separation,
                    Some([
                        t.contact_conductance,
                        t.elastic_contact_conductance,
                        t.plastic_contact_conductance,
                    ]),
                ))
            } else {
                match crate::report::solve(&c, solver)? {
                    crate::report::SolveReport::Conforming(m) => {
                        Ok((m.state.real_area_ratio, m.state.separation, None))
                    }
                    _ => Err(internal()),
                }
            }
        };
        let (area, y, h) = separation_at(p, k_s.is_some())?;
        let (_, below, _) = separation_at((1.0 - STIFFNESS_STEP) * p, false)?;
        let (_, above, _) = separation_at((1.0 + STIFFNESS_STEP) * p, false)?;
        let [contact, elastic, plastic] = h.unwrap_or([None; 3]);
        Ok(FlatModelValues {
            area_fraction: area,
            separation: y,
            stiffness: 2.0 * STIFFNESS_STEP * p / (below - above),
            contact_conductance: contact,
            elastic_conductance: elastic,
            plastic_conductance: plastic,
        })
    };
    let mut rows = Vec::with_capacity(pressures.len());
    for (i, &p) in pressures.iter().enumerate() {
        let persson_k = est(&|s| s.extra[i].stiffness);
        rows.push(FlatContactRow {
            pressure: p,
            area_fraction: est(&|s| s.rows[i].point.area_fraction),
            mean_gap: est(&|s| s.rows[i].point.mean_gap),
            stiffness: est(&|s| s.rows[i].stiffness),
            spots_conductance: k_s
                .map(|_| est(&|s| s.rows[i].spots_conductance.unwrap_or(f64::NAN))),
            analogy_conductance: k_s.map(|k| est(&|s| k * s.rows[i].stiffness / modulus)),
            plastic_fraction: est(&|s| s.rows[i].plastic_fraction),
            iterations: seeds
                .iter()
                .map(|s| s.rows[i].point.iterations)
                .max()
                .unwrap_or(0),
            persson: PerssonValues {
                area_fraction: est(&|s| s.extra[i].area_fraction),
                separation: est(&|s| s.extra[i].separation),
                contact_conductance: k_s.map(|k| est(&|s| k * s.extra[i].stiffness / modulus)),
                stiffness: persson_k,
            },
            model: model_case.as_ref().map(|_| model_at(p)).transpose()?,
        });
    }
    let report = DeterministicFlatReport {
        command: "deterministic",
        geometry: "flat",
        grid: spec.grid,
        window: spec.window,
        pixel: inputs.pixel,
        seeds: seeds.len(),
        modulus,
        hardness: inputs.hardness,
        conductivity: k_s,
        surface: RealisedSurface {
            source: if inputs.measured.is_some() {
                "height_map"
            } else {
                "generated"
            },
            roughness: inputs.surface.roughness,
            slope,
            gradient: est(&|s| s.gradient),
            hurst: generated.map(|_| inputs.hurst),
            rolloff: generated.map(|q| 2.0 * std::f64::consts::PI / q.rolloff),
            cutoff: generated.map(|q| 2.0 * std::f64::consts::PI / q.cutoff),
        },
        correction,
        gamma,
        stiffness_step: STIFFNESS_STEP,
        rows,
        diagnostics,
    };
    crate::finite::check(&report)?;
    Ok(report)
}

/// The flat-flat model at one pressure: A_r/A_a, Y and, with a conductivity, the law's,
/// Mikic's and CMY's conductances.
type ModelAt = (f64, f64, Option<[Option<f64>; 3]>);

fn internal() -> SolveError {
    ParamError::conflict(roughcontact_core::message::Message::text(
        "internal: the flat-flat model did not answer for a flat case",
    ))
    .into()
}

/// A seam steeper than this many times the map's own RMS step between neighbouring pixels
/// is warned of: a surface whose edges meet has a seam step like any other (ratio 1), and
/// at 3 the seam is a ridge of steps the surface itself has in well under 1 % of its pixels
/// (for Gaussian steps).
pub const SEAM_RATIO: f64 = 3.0;

/// The RMS height step across the periodic seam of an `n x n` map (its last column to its
/// first, its last row to its first) and the RMS step between neighbouring pixels inside
/// it, m.
fn seam(z: &[f64], n: usize) -> (f64, f64) {
    let (mut across, mut inside) = (0.0, 0.0);
    for i in 0..n {
        for j in 0..n {
            let right = z[i * n + (j + 1) % n] - z[i * n + j];
            let down = z[((i + 1) % n) * n + j] - z[i * n + j];
            let at_seam = |k: usize| k + 1 == n;
            for (d, edge) in [(right, at_seam(j)), (down, at_seam(i))] {
                if edge {
                    across += d * d;
                } else {
                    inside += d * d;
                }
            }
        }
    }
    let edges = (2 * n) as f64;
    let rest = (2 * n * (n - 1)) as f64;
    ((across / edges).sqrt(), (inside / rest).sqrt())
}

#[cfg(test)]
mod tests {
    use super::seam;

    #[test]
    fn a_periodic_maps_seam_is_like_its_inside_and_a_tilted_ones_is_not() {
        let n = 64;
        let two_pi = 2.0 * std::f64::consts::PI;
        // two periods each way: the edges meet, the seam's step is an inside one
        let wave: Vec<f64> = (0..n * n)
            .map(|k| {
                let (i, j) = ((k / n) as f64, (k % n) as f64);
                (two_pi * 2.0 * j / n as f64).cos() + (two_pi * 3.0 * i / n as f64).sin()
            })
            .collect();
        let (step, typical) = seam(&wave, n);
        assert!(step < 1.5 * typical, "{step} vs {typical}");
        // the same with a tilt of one wave height over the map: the seam jumps by it
        let tilted: Vec<f64> = wave
            .iter()
            .enumerate()
            .map(|(k, z)| z + (k % n) as f64 / n as f64)
            .collect();
        let (step, typical) = seam(&tilted, n);
        assert!(step > super::SEAM_RATIO * typical, "{step} vs {typical}");
    }
}
