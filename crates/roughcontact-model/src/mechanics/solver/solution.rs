//! What the full model returns: scalars, profiles and convergence information.

use schemars::JsonSchema;
use serde::Serialize;

use crate::mechanics::hertz::HertzContact;
use roughcontact_core::diagnostics::Diagnostic;
use roughcontact_core::{Metre, Newton, Pascal};

/// Radial profiles on the solver's grid: `r = 0` then the ring midpoints. Equal lengths.
/// Quantities a law does not define (e.g. microhardness of elastic asperities, or any
/// microcontact statistic of a smooth surface) are NaN (`null` in JSON).
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema, Default)]
pub struct Profile {
    /// Radial position, m.
    #[schemars(extend("x-unit" = "m"))]
    pub r: Vec<Metre>,
    /// Width of the ring each point is the midpoint of, m (0 for the centre point).
    #[schemars(extend("x-unit" = "m"))]
    pub ring_width: Vec<Metre>,
    /// Equivalent contact pressure P(r), Pa (Eq. 15).
    #[schemars(extend("x-unit" = "Pa"))]
    pub pressure: Vec<Pascal>,
    /// Local mean-plane separation Y(r), m (Eq. 8).
    #[schemars(extend("x-unit" = "m"))]
    pub separation: Vec<Metre>,
    /// Bulk normal deformation w_b(r), m (Eq. 6).
    #[schemars(extend("x-unit" = "m"))]
    pub bulk_deformation: Vec<Metre>,
    /// Mean microcontact radius a_s(r), m (Eq. 11); none for a smooth contact, null at a
    /// point where the microcontacts have merged (A_r/A_a -> 1, where a_s grows without
    /// bound and overflows).
    #[schemars(extend("x-unit" = "m"))]
    pub microcontact_radius: Option<Vec<Option<Metre>>>,
    /// Microcontacts per unit apparent area n_s(r), 1/m^2 (Eq. 2); none for a smooth
    /// contact.
    #[schemars(extend("x-unit" = "1/m^2"))]
    pub microcontact_density: Option<Vec<f64>>,
    /// Local microhardness H_mic(r), Pa (Eq. 10); none without plastic asperities (a
    /// smooth contact, elastic summits).
    #[schemars(extend("x-unit" = "Pa"))]
    pub microhardness: Option<Vec<Pascal>>,
    /// Real over apparent area A_r/A_a(r) (Eq. 9).
    #[schemars(extend("x-unit" = "-"))]
    pub real_area_ratio: Vec<f64>,
}

impl Profile {
    /// Number of points.
    pub fn len(&self) -> usize {
        self.r.len()
    }
    /// Whether there are no points.
    pub fn is_empty(&self) -> bool {
        self.r.is_empty()
    }
    /// Apparent area that each point stands for, m^2, so that `sum(f_i w_i)` is the
    /// integral of `f` over the plane: 0 for the point at `r = 0`, the ring area
    /// `2 pi r_i h_i` for the ring midpoints `r_i` of width `h_i`, the same midpoint rule
    /// as the solver's own totals.
    pub fn area_weights(&self) -> Vec<f64> {
        self.r
            .iter()
            .zip(&self.ring_width)
            .map(|(&r, &h)| 2.0 * std::f64::consts::PI * r * h)
            .collect()
    }

    /// The inner and outer edges (m) of the rings, point 1 on (the centre point has
    /// none): each ring's midpoint less and plus half its width, uniform or graded.
    pub fn ring_edges(&self) -> Vec<(Metre, Metre)> {
        self.r
            .iter()
            .zip(&self.ring_width)
            .skip(1)
            .map(|(&r, &h)| (r - 0.5 * h, r + 0.5 * h))
            .collect()
    }
}

pub use roughcontact_core::choices::GridKind;

/// How a solution was obtained.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct Convergence {
    /// Newton iterations, all passes together.
    pub iterations: usize,
    /// LU factorisations of the Jacobian among them (the others are chord steps, O(n^2)).
    pub factorizations: usize,
    /// Final max-norm residual of the discrete separation equations, in units of
    /// `sqrt(2) sigma` (0 for the smooth Hertz answer and the Hertz limit, which solve
    /// none).
    pub residual: f64,
    /// Final relative load error `F_integrated / F - 1` (0 for the Hertz answers).
    pub load_error: f64,
    /// Number of rings of the final grid.
    pub grid_points: usize,
    /// Uniform rings or rings graded towards the macrocontact's edge (the accuracy target
    /// grades them when the edge band is narrow; a fixed `grid_points` is uniform).
    pub grid: GridKind,
    /// Estimated relative error of `P0` and `a_L` (the larger): their change from the
    /// grid with half the rings; null for a fixed grid.
    pub error_estimate: Option<f64>,
    /// Outer radius of the final domain, m.
    #[schemars(extend("x-unit" = "m"))]
    pub domain_radius: Metre,
    /// Passes over the domain (domain re-sizing) and continuation steps used.
    pub passes: usize,
    /// Whether continuation in roughness was needed.
    pub continuation: bool,
    /// Work spent, multiply-adds (the unit of the `work_limit`).
    pub work: u64,
}

/// Result of the full numerical model for one case.
#[derive(Debug, Clone, PartialEq)]
pub struct Solution {
    /// Maximum (central) pressure P0, Pa.
    pub max_pressure: Pascal,
    /// Macrocontact radius a_L, m: where P(a_L) = 0.01 P0 (paper, after Eq. 15).
    pub macrocontact_radius: Metre,
    /// Approach u0 of the sphere, m (Eq. 7).
    pub approach: Metre,
    /// Load recovered by integrating the pressure (Eq. 14), N.
    pub load: Newton,
    /// Real contact area, m^2.
    pub real_contact_area: f64,
    /// Total number of microcontacts (null for a smooth surface).
    pub microcontact_count: Option<f64>,
    /// The microcontacts' regimes over the solved domain (laws with more than one).
    pub regimes: Option<crate::mechanics::micro::Regimes>,
    /// P0 / P0_Hz.
    pub max_pressure_ratio: f64,
    /// a_L / a_Hz.
    pub macrocontact_radius_ratio: f64,
    /// Roughness parameter alpha, Eq. (22).
    pub alpha: f64,
    /// Geometric parameter tau, Eq. (23).
    pub tau: f64,
    /// The Hertz solution of the same case.
    pub hertz: HertzContact,
    /// Convergence information.
    pub convergence: Convergence,
    /// Remarks on how the answer was obtained (e.g. "smooth surface: Hertz").
    pub notes: Vec<Diagnostic>,
    /// Radial profiles.
    pub profile: Profile,
    /// On unloading ([`crate::mechanics::solver::Solver::unload`]): the largest load and
    /// each point's loaded spots; `None` on loading.
    pub unloading: Option<super::unload::Unloaded>,
}
