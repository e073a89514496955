//! The deterministic check's inputs (the `deterministic` command), resolved from a case
//! and an optional measured height map: the contact, the load, the constant hardness, the
//! realised surface's square and the boundary-element grid. The report
//! ([`crate::study::deterministic`]) only runs the models on them.

use crate::case::spec::CaseSpec;
use roughcontact_core::error::{ParamError, SolveError};
use roughcontact_core::params::Param;
use roughcontact_model::bem::ensemble::EnsembleSpec;
use roughcontact_model::bem::flat::FlatEnsembleSpec;
use roughcontact_model::bem::surface::SpectrumSpec;
use roughcontact_model::mechanics::hardness::Microhardness;
use roughcontact_model::mechanics::hertz::HertzContact;
use roughcontact_model::surfaces::surface::EquivalentContact;

/// Pixels per side when none are given.
pub const DEFAULT_GRID: u64 = Param::Grid.table_default() as u64;
/// Seeds when none are given.
pub const DEFAULT_SEEDS: u64 = Param::Seeds.table_default() as u64;
/// Hurst exponent when none is given.
pub const DEFAULT_HURST: f64 = Param::Hurst.table_default();
/// The window when none is given, in macrocontact radii of the approximate model.
pub const WINDOW_IN_RADII: f64 = 5.0;
/// The smallest window, in macrocontact radii of the approximate model: the pressure must
/// have fallen to nothing well inside it (the half window is 1.25 a_L).
pub const MIN_WINDOW_IN_RADII: f64 = 2.5;
/// The central pressure is the mean over the disk of this fraction of the Hertz radius
/// (for the simulation and the full model alike: one pixel is too noisy).
pub const CENTRAL_FRACTION: f64 = 0.25;

/// A measured height map's central square: its parameters, heights, side and pixel.
pub type MeasuredSquare = (
    roughcontact_model::surfaces::heightmap::MapReport,
    Vec<f64>,
    usize,
    f64,
);

/// The inputs of the deterministic check that do not depend on a model's answer.
#[derive(Debug, Clone)]
pub struct DeterministicInputs {
    /// The case, with a height map's roughness, slope, grid, window and seeds set.
    pub case: CaseSpec,
    /// The measured square, with a height map.
    pub measured: Option<MeasuredSquare>,
    /// The equivalent contact.
    pub contact: EquivalentContact,
    /// The load, N.
    pub load: f64,
    /// The constant hardness, Pa.
    pub hardness: f64,
    /// Whether the sphere is smooth (roughness 0).
    pub smooth: bool,
    /// The slope to realise (0 for a smooth sphere).
    pub slope: f64,
    /// The Hertz contact of the case.
    pub hertz: HertzContact,
}

/// The boundary-element grid of the check, once the approximate model's a_L is known.
#[derive(Debug, Clone)]
pub struct DeterministicGrid {
    /// Side of the simulated window, m.
    pub window: f64,
    /// Pixels per side.
    pub grid: usize,
    /// Realisations.
    pub seeds: usize,
    /// Hurst exponent.
    pub hurst: f64,
    /// What the ensemble solves.
    pub spec: EnsembleSpec,
    /// Pixel size, m.
    pub pixel: f64,
}

impl CaseSpec {
    /// The deterministic check's inputs ([`DeterministicInputs`]); with `map`, its central
    /// square (levelled, an even side of at most [`roughcontact_model::bem::MAX_GRID`] pixels) is the
    /// grid and the window, its Sq and RMS profile slope replace the case's roughness and
    /// slope, one surface (no seeds).
    pub fn deterministic_inputs(
        &self,
        map: Option<&roughcontact_model::surfaces::heightmap::HeightMap>,
    ) -> Result<DeterministicInputs, SolveError> {
        let (case, measured) = self.measured_square(map)?;
        let contact = case.contact(true)?;
        let load = case.load()?;
        let hardness = case.constant_hardness()?;
        if !contact.radius().is_finite() {
            return Err(ParamError::invalid(
                Param::Radius,
                contact.radius(),
                "must be finite: the deterministic simulation is of a sphere",
            )
            .into());
        }
        let smooth = contact.roughness() == 0.0;
        // a smooth sphere (the usual flags with roughness 0) has no slope to realise
        let slope = if smooth { 0.0 } else { contact.slope() };
        let hz = HertzContact::new(contact.modulus(), contact.radius(), load)?;
        Ok(DeterministicInputs {
            case,
            measured,
            contact,
            load,
            hardness,
            smooth,
            slope,
            hertz: hz,
        })
    }

    /// The constant hardness the boundary elements cap the pressure at, Pa (the Vickers
    /// law is refused: it is not defined pixel by pixel).
    fn constant_hardness(&self) -> Result<f64, SolveError> {
        match self.required_microhardness()? {
            Microhardness::Constant(h) => Ok(h),
            _ => Err(ParamError::invalid(
                Param::VickersC1,
                self.number(Param::VickersC1).unwrap_or(f64::NAN),
                "the deterministic simulation takes a constant hardness (give hardness): the \
                 size-dependent Vickers law is not defined pixel by pixel",
            )
            .into()),
        }
    }

    /// The grid, seeds, Hurst exponent and roll-off of the realised surfaces.
    fn realisations(&self) -> Result<Realisations, ParamError> {
        let grid = self.count(Param::Grid).unwrap_or(DEFAULT_GRID) as usize;
        if grid % 2 != 0 {
            return Err(ParamError::invalid(
                Param::Grid,
                grid as f64,
                "must be even",
            ));
        }
        let seeds = self.count(Param::Seeds).unwrap_or(DEFAULT_SEEDS) as usize;
        let hurst = match self.number(Param::Hurst) {
            Some(h) => roughcontact_core::check::in_open_closed(Param::Hurst, h, 0.0, 1.0)?,
            None => DEFAULT_HURST,
        };
        let rolloff = self
            .number(Param::Rolloff)
            .map(|r| roughcontact_core::check::positive(Param::Rolloff, r))
            .transpose()?;
        Ok(Realisations {
            grid,
            seeds,
            hurst,
            rolloff,
        })
    }

    /// The flat contact's inputs ([`DeterministicFlatInputs`]) at `pressures` (Pa; `None`:
    /// the case's `pressure`); with `map`, its central square (levelled, taken as
    /// periodic) is the one surface, as for the sphere.
    pub fn deterministic_flat_inputs(
        &self,
        map: Option<&roughcontact_model::surfaces::heightmap::HeightMap>,
        pressures: Option<&[f64]>,
        cancel: Option<roughcontact_core::budget::Cancel>,
    ) -> Result<DeterministicFlatInputs, SolveError> {
        let (case, measured) = self.measured_square(map)?;
        let pressures = case.nominal_pressures(
            pressures,
            MAX_FLAT_PRESSURES,
            "the flat contact (three contact solves each)",
        )?;
        if case.number(Param::Load).is_some() {
            return Err(ParamError::conflict(
                roughcontact_core::message::Message::text(
                    "the flat contact takes nominal pressures (",
                )
                .n(Param::Pressure)
                .t("), the sphere the load (")
                .n(Param::Load)
                .t("): give one"),
            )
            .into());
        }
        if case.geometry()? != crate::case::Geometry::Flat {
            return Err(ParamError::invalid(
                Param::Radius,
                case.number(Param::Radius).unwrap_or(f64::NAN),
                roughcontact_core::message::Message::text(
                    "is a sphere's: the contact at nominal pressures is a flat's (give ",
                )
                .set(Param::Radius, "flat")
                .t("), a sphere's takes the load"),
            )
            .into());
        }
        let surface = case.flat_surface()?;
        let modulus = case.effective_modulus()?;
        let hardness = case.constant_hardness()?;
        if let Some(p) = pressures.iter().find(|p| **p >= hardness) {
            return Err(ParamError::invalid(
                Param::Pressure,
                *p,
                format!(
                    "is at or above the hardness ({hardness:e} Pa): the whole window would be \
                     in contact at the hardness"
                ),
            )
            .into());
        }
        if surface.roughness == 0.0 {
            return Err(ParamError::invalid(
                Param::Roughness,
                0.0,
                "must be positive: a smooth flat on a flat is in full contact at any pressure",
            )
            .into());
        }
        let Realisations {
            grid,
            seeds,
            hurst,
            rolloff,
        } = case.realisations()?;
        let window = match (case.number(Param::Window), rolloff) {
            (Some(w), _) => roughcontact_core::check::positive(Param::Window, w)?,
            (None, Some(r)) => FLAT_WINDOW_IN_ROLLOFFS * r,
            (None, None) => {
                return Err(ParamError::missing(
                    Param::Window,
                    roughcontact_core::message::Message::text(
                        "the flat contact's periodic window has no size of its own: give \
                         its side (e.g. 256um) or the roll-off wavelength ",
                    )
                    .n(Param::Rolloff)
                    .t(format!(
                        " (the window is then {FLAT_WINDOW_IN_ROLLOFFS} of them)"
                    )),
                )
                .into())
            }
        };
        let (correction, gamma) = case.persson_correction()?;
        let spec = FlatEnsembleSpec {
            modulus,
            hardness: Some(hardness),
            conductivity: case.optional_conductivity()?,
            spectrum: SpectrumSpec {
                roughness: surface.roughness,
                slope: surface.slope,
                hurst,
                rolloff,
            },
            grid,
            window,
            seeds,
            pressures,
            cancel,
        };
        Ok(DeterministicFlatInputs {
            case,
            measured,
            surface,
            hardness,
            correction,
            gamma,
            hurst,
            pixel: window / grid as f64,
            spec,
        })
    }

    /// The measured map's central square and the case with its roughness, slope, grid,
    /// window and one seed set (the map sets them: a case that gives them is refused);
    /// without a map, the case as it is.
    fn measured_square(
        &self,
        map: Option<&roughcontact_model::surfaces::heightmap::HeightMap>,
    ) -> Result<(CaseSpec, Option<MeasuredSquare>), SolveError> {
        let measured = match map {
            None => None,
            Some(m) => {
                for p in [
                    Param::Grid,
                    Param::Window,
                    Param::Seeds,
                    Param::Hurst,
                    Param::Rolloff,
                ] {
                    if self.contains(p) {
                        return Err(ParamError::conflict(
                            roughcontact_core::message::Message::text("")
                                .n(p)
                                .t(" is set by the height map (its pixels and size): leave it out"),
                        )
                        .into());
                    }
                }
                let unusable =
                    |e: roughcontact_model::surfaces::trace::TraceError| ParamError::Unreadable {
                        param: roughcontact_core::params::Name::Other("height map"),
                        text: String::new(),
                        why: e.to_string(),
                    };
                let (heights, side) = m.square(roughcontact_model::bem::MAX_GRID as usize);
                let square = roughcontact_model::surfaces::heightmap::HeightMap::new(
                    side,
                    side,
                    heights.clone(),
                    m.pixel(),
                )
                .map_err(unusable)?;
                let parameters = square.parameters().map_err(unusable)?;
                Some((parameters, heights, side, m.pixel()))
            }
        };
        let mut case = self.clone();
        if let Some((p, _, side, pixel)) = &measured {
            let mut over = CaseSpec::new();
            over.set(Param::Roughness, p.roughness)?;
            over.set(Param::Slope, p.slope)?;
            over.set_input(
                roughcontact_core::params::Key::effective(Param::Grid),
                crate::case::spec::Input::Integer(*side as i64),
                crate::case::spec::Origin::Program,
            )?;
            over.set(Param::Window, *side as f64 * pixel)?;
            over.set_input(
                roughcontact_core::params::Key::effective(Param::Seeds),
                crate::case::spec::Input::Integer(1),
                crate::case::spec::Origin::Program,
            )?;
            case = case.merged_with(&over);
        }
        Ok((case, measured))
    }
}

/// The grid, seeds, Hurst exponent and roll-off of the realised surfaces.
struct Realisations {
    grid: usize,
    seeds: usize,
    hurst: f64,
    rolloff: Option<f64>,
}

/// Most nominal pressures of one flat contact run (three contact solves each).
pub const MAX_FLAT_PRESSURES: usize = 100;

/// The flat contact's window when none is given, in roll-off wavelengths: the spectrum's
/// plateau then spans three octaves below the roll-off, and each realisation holds 64
/// roll-off patches.
pub const FLAT_WINDOW_IN_ROLLOFFS: f64 = 8.0;

/// The inputs of the flat contact on realised surfaces (the `deterministic` command with
/// a flat: `radius = "flat"` and nominal pressures).
#[derive(Debug, Clone)]
pub struct DeterministicFlatInputs {
    /// The case, with a height map's roughness, slope, grid, window and seeds set.
    pub case: CaseSpec,
    /// The measured square, with a height map.
    pub measured: Option<MeasuredSquare>,
    /// The sum surface (sigma, m and where m came from).
    pub surface: crate::case::FlatSurface,
    /// The constant hardness, Pa.
    pub hardness: f64,
    /// Persson's form for the comparison.
    pub correction: roughcontact_model::mechanics::persson::Correction,
    /// Its gamma.
    pub gamma: f64,
    /// Hurst exponent of the generated surfaces.
    pub hurst: f64,
    /// Pixel size, m.
    pub pixel: f64,
    /// What the ensemble solves.
    pub spec: FlatEnsembleSpec,
}

impl DeterministicInputs {
    /// The grid, window, seeds and spectrum, given `expected`, the approximate model's
    /// a_L (which sizes the default window and bounds the smallest).
    pub fn grid(
        &self,
        expected: f64,
        cancel: Option<roughcontact_core::budget::Cancel>,
    ) -> Result<DeterministicGrid, SolveError> {
        let Self {
            case,
            measured,
            contact,
            load,
            hardness,
            slope,
            hertz: hz,
            ..
        } = self;
        let (load, hardness, slope) = (*load, *hardness, *slope);
        // the sphere's parabolic profile ends well inside its radius: a window of a metre
        // under a 25 mm sphere (a pixel size in the wrong unit) is refused, not simulated
        let window_limit = contact.radius();
        let window = match case.number(Param::Window) {
            Some(w) => roughcontact_core::check::positive(Param::Window, w)?,
            None => WINDOW_IN_RADII * expected,
        };
        if window > window_limit && measured.is_none() && case.number(Param::Window).is_none() {
            // the window is the contact's (WINDOW_IN_RADII a_L): the inputs that make the
            // contact that large are what the user gave, each named with its value
            return Err(ParamError::conflict(
                roughcontact_core::message::Message::text(format!(
                    "the contact is too large for the sphere: the approximate model's a_L is \
                     {expected:.4e} m, so the window ({WINDOW_IN_RADII} a_L = {window:.4e} m) \
                     is larger than the sphere's radius ({window_limit:.4e} m), from "
                ))
                .n(Param::Load)
                .t(format!(" = {load:e} N, "))
                .n(Param::Modulus)
                .t(format!(" = {:e} Pa and ", contact.modulus()))
                .n(Param::Radius)
                .t(format!(
                    " = {:e} m: a smaller load, a stiffer modulus or a larger radius",
                    contact.radius()
                )),
            )
            .into());
        }
        if window > window_limit {
            let (param, value) = match &measured {
                Some((_, _, _, pixel)) => (Param::Pixel, *pixel),
                None => (Param::Window, window),
            };
            return Err(ParamError::invalid(
                param,
                value,
                format!(
                    "gives a window of {window:.4e} m, larger than the sphere's radius \
                 ({window_limit:.4e} m): the sphere's parabolic profile does not reach that \
                 far (is the pixel in the right unit?)"
                ),
            )
            .into());
        }
        if window < MIN_WINDOW_IN_RADII * expected {
            if let Some((_, _, side, pixel)) = &measured {
                // the map's size is the window: say so, not a window nobody gave
                return Err(ParamError::conflict(
                    roughcontact_core::message::Message::text(format!(
                        "the height map ({side} x {pixel:.4e} m = {window:.4e} m a side) is \
                         smaller than the expected contact: the approximate model's a_L is \
                         {expected:.4e} m, and the map must span at least \
                         {MIN_WINDOW_IN_RADII} a_L ({:.4e} m) for the pressure to vanish inside \
                         it; a larger map, or a smaller ",
                        MIN_WINDOW_IN_RADII * expected
                    ))
                    .n(Param::Load),
                )
                .into());
            }
            return Err(ParamError::invalid(
                Param::Window,
                window,
                format!(
                    "is smaller than the expected contact: the approximate model's a_L is \
                 {expected:.4e} m, and the window must be at least {MIN_WINDOW_IN_RADII} a_L \
                 ({:.4e} m) for the pressure to vanish inside it",
                    MIN_WINDOW_IN_RADII * expected
                ),
            )
            .into());
        }
        let Realisations {
            grid,
            seeds,
            hurst,
            rolloff,
        } = case.realisations()?;
        let conductivity = case.optional_conductivity()?;
        let spec = EnsembleSpec {
            modulus: contact.modulus(),
            radius: contact.radius(),
            load,
            hardness: Some(hardness),
            spectrum: SpectrumSpec {
                roughness: contact.roughness(),
                slope,
                hurst,
                rolloff,
            },
            grid,
            window,
            seeds,
            central_radius: CENTRAL_FRACTION * hz.contact_radius,
            cancel,
            conductivity,
            // the stiffness is the thermal judge's (Barber's analogy beside the spots'
            // conductance): found when a conductivity is given
            stiffness: conductivity.is_some(),
        };
        let pixel = window / grid as f64;
        Ok(DeterministicGrid {
            window,
            grid,
            seeds,
            hurst,
            spec,
            pixel,
        })
    }
}
