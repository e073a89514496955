//! The full numerical model (paper, Eqs. 6, 8, 10, 11, 14, 15; Appendix A).
//!
//! Unknowns: the equivalent pressure `P(r)` (Eq. 15), the local separation `Y(r)` (Eq. 8),
//! the bulk deformation `w_b(r)` of the elastic half-space (Eq. 6) and the approach `u0`,
//! closed by the load balance (Eq. 14). The paper solves them with a nested fixed-point
//! loop (Appendix A, Figs. 17-18); here they are solved together by Newton's method with
//! a line search, which converges for smooth and very rough surfaces alike, with
//! continuation in roughness as a fallback.
//!
//! **Dimensionless form.** Radii in units of `a_Hz` (`x = r / a_Hz`), separations and
//! displacements in units of the Hertz approach `omega_0 = a_Hz^2 / rho`, pressure in units
//! of `P0_Hz`. Since `P0_Hz rho / (E' a_Hz) = 2 / pi`, on `n` rings of width `h` with
//! midpoints `x_i` the equations are
//!
//! ```text
//! R_i = y_i - (2h/pi) sum_j G_ij p(y_j) + u - x_i^2 / 2 = 0      (Eqs. 6, 8, 15)
//! L   = 3 h sum_j p(y_j) x_j - 1 = 0                            (Eq. 14)
//! ```
//!
//! with `G` the unit-ring influence matrix and `u = u0 / omega_0`. The Jacobian
//! `I - (2h/pi) G diag(p')` (bordered by the load row) has identity columns wherever the
//! pressure does not respond to the separation (no contact, or a saturated plastic zone);
//! they are eliminated, so each factorisation covers the contact only, and later steps
//! reuse it (chord steps, O(n^2)) while they cut the merit `(|R/s|^2 + L^2)/2`
//! (`s = sqrt(2) alpha`) tenfold. On a refinement to at least 128 rings of a nested shape
//! with a soft law (rough surfaces) the steps are instead GMRES on the fine Jacobian,
//! preconditioned by the coarse grid's factorised Jacobian (see `newton::TwoGrid`).
//! The residual is reported in units of `sqrt(2) sigma`.
//!
//! **Discretisation.** Piecewise-constant pressure on `n` uniform rings on `[0, X]`,
//! collocation at the ring midpoints, exact ring influence coefficients
//! ([`crate::mechanics::halfspace`]). The influence matrix of unit rings is built once per `n` and
//! cached in the [`Solver`]; a grid of width `h` uses `h` times it.
//!
//! **Central values.** `r = 0` is not a collocation point. `P0` is the law at the
//! separation extrapolated to `r = 0` from the first three nodes (a quadratic in `r^2`:
//! the profile is even in `r`), and `w_b(0) = Y(0) + u0` (Eq. 8 at `r = 0`). The nodal
//! separations carry the discretisation error `O(h^2)` of the solution, which the steep
//! law does not amplify (the load balance fixes the pressure; the separation adjusts by a
//! fraction of `sigma`). Evaluating the displacement of the ring pressures at `r = 0`
//! instead (as earlier versions did) adds a quadrature error at a point where no equation
//! holds; near the Hertz limit the law turns it into a pressure error of `O(h^2 / alpha)`
//! (8 % on 32 rings at `alpha = 1e-4`, where the extrapolation is within 1e-4), which is
//! why those versions needed 512 rings there and 2048 at `alpha = 1e-6`.
//!
//! **Domain.** `X` starts from the correlations (Eqs. 24-26) and the radius at which the
//! load would be carried at full microhardness; after each solve it is enlarged while
//! the pressure at the edge exceeds `edge_pressure * P0` (default 1e-6) and shrunk once
//! to `x_tail / 0.85` when the tail point `x_tail` (where `P = 1e-7 P0`) lies inside
//! 0.7 X, so that the rings resolve the contact rather than empty space.
//!
//! **Macrocontact radius.** `a_L` is where `P(a_L) = 0.01 P0` (paper, after Eq. 15), by
//! linear interpolation of `ln P` between the two nodes that bracket it.
//!
//! **Smooth limit.** `sigma = 0` is answered by the Hertz solution (Eq. 16); as
//! `sigma -> 0` the numerical solution tends to it (tested at alpha = 1e-4).
//!
//! ```
//! use roughcontact_model::mechanics::solver::{Problem, Solver};
//! use roughcontact_model::{EquivalentContact, Microhardness};
//! // Table 1 of the paper
//! let contact = EquivalentContact::new(112.1e9, 0.025, 1.41e-6, Some(0.107)).unwrap();
//! let hardness = Microhardness::vickers(6.27e9, -0.15).unwrap();
//! let problem = Problem::plastic(contact, 50.0, hardness).unwrap();
//! let s = Solver::default().solve(&problem).unwrap();
//! assert!(s.max_pressure < problem.hertz().max_pressure);
//! assert!(s.macrocontact_radius > problem.hertz().contact_radius);
//! assert!((s.load / 50.0 - 1.0).abs() < 1e-8);
//! ```

mod config;
pub mod grid;
mod newton;
mod problem;
mod smooth;
mod solution;
mod start;

use std::collections::HashMap;
use std::f64::consts::{PI, SQRT_2};
use std::sync::{Arc, Mutex};

pub use config::SolverConfig;
pub use grid::GridShape;
pub use problem::Problem;
pub use solution::{Convergence, GridKind, Profile, Solution};

use crate::mechanics::correlations;
use crate::mechanics::halfspace::InfluenceMatrix;
use newton::{Eval, Grid, Outcome, ScaledLaw, State, Tolerances};
use roughcontact_core::diagnostics::Diagnostic;
use roughcontact_core::error::SolveError;
use roughcontact_core::message::Message;
use roughcontact_core::params::Param;
use start::*;

/// Solves [`Problem`]s with one [`SolverConfig`], caching the influence matrices so that a
/// sweep pays for each grid size once. Cheap to share across threads (`&Solver` is `Sync`).
#[derive(Debug, Default)]
pub struct Solver {
    config: SolverConfig,
    kernels: Arc<Mutex<HashMap<GridShape, Arc<InfluenceMatrix>>>>,
    /// Checked with the work limit: a cancelled solve ends within one Newton iteration.
    cancel: Option<roughcontact_core::budget::Cancel>,
}

/// Cases per run of warm starts in [`Solver::solve_many`] and sweeps: fixed, so that the
/// answers do not depend on the number of threads.
pub const WARM_RUN: usize = 16;
/// Times a refinement may place its grid again on a finer a_L.
const MAX_RESTARTS: usize = 3;
/// Rings of the first graded grid (the one the domain and the grading are placed with).
pub const START_RINGS: usize = 32;
/// The finest grid the accuracy target may ask for.
pub const MAX_ADAPTIVE_RINGS: usize = 4096;
/// Rings of the profile of a smooth (Hertz) answer without a fixed grid.
const SMOOTH_GRID_POINTS: usize = 200;
/// Refinements to at least this many rings solve their Newton steps by GMRES on the two
/// grids (below it the direct factorisation is as cheap).
const TWO_GRID_RINGS: usize = 128;
/// Grid shapes kept in a solver's cache.
const KERNEL_CACHE: usize = 256;

/// Largest relative deviation of the rough solution's P0 and a_L from Hertz's (a_L at
/// its 1 % point) near the Hertz limit, in units of alpha. Measured with the solver at
/// accuracy 1e-7 for alpha 1e-7 to 1e-5, tau 10 to 1e4 and H_mic / P0_Hz from 1.01 to
/// 1570 (plastic law): P0 at most 7.5 alpha (1.6 alpha for H_mic >= 1.5 P0_Hz), a_L at
/// most 20.6 alpha; the Vickers and elastic laws stay inside it too, and the real area
/// and the microcontact count inside twice it (the count 46 alpha at H_mic = 1.06 P0_Hz;
/// test `the_hertz_limit_is_within_its_bound`). The deviation is linear in alpha: the
/// microcontacts add a compliant layer of a few sigma to the Hertz problem.
pub const HERTZ_DEVIATION: f64 = 25.0;
/// The Hertz limit is answered where its bound is at most the accuracy target over this
/// (default accuracy 1e-4: alpha <= 4e-8, where the solver's iterations begin to grow as
/// the edge band, alpha^(2/3), narrows below the grids' reach).
const HERTZ_MARGIN: f64 = 100.0;
/// ... and where the law can carry this multiple of P0_Hz (a hardness-limited contact,
/// whose pressure the law caps, is not Hertz's at any alpha).
const HERTZ_CEILING: f64 = 1.05;
/// Rings, domain (units of a_Hz) and edge band of the Hertz limit's profile.
const HERTZ_LIMIT_RINGS: usize = 256;
const HERTZ_LIMIT_OUTER: f64 = 1.25;
const HERTZ_LIMIT_BAND: f64 = 1e-3;
/// Pressure (units of P0_Hz) of the law's tail that the separation outside the contact
/// starts from.
const HERTZ_LIMIT_TAIL: f64 = 1e-20;

/// Whether a case is answered by the Hertz limit: its deviation bound
/// ([`HERTZ_DEVIATION`] alpha) at most `accuracy / 100` and a law that can carry
/// `1.05 P0_Hz` (`ceiling` in units of P0_Hz).
fn hertz_limit_applies(alpha: f64, ceiling: f64, accuracy: f64) -> bool {
    HERTZ_DEVIATION * alpha <= accuracy / HERTZ_MARGIN && ceiling >= HERTZ_CEILING
}

/// The width (units of `a_Hz`) of the band at the macrocontact's edge over which the
/// pressure falls, as the graded grid expects it: `alpha^(2/3)` (near the Hertz limit the
/// gap outside the contact grows as `(r - a)^(3/2)` and the pressure vanishes once it is a
/// few `sigma`, `alpha` in units of the Hertz approach), at most [`MAX_BAND`].
fn edge_band(alpha: f64) -> f64 {
    alpha.cbrt().powi(2).clamp(1e-9, MAX_BAND)
}

/// The widest edge band (units of `a_Hz`): rough surfaces, whose pressure falls over a
/// width of the order of the macrocontact itself, are left uniform (a band as wide as the
/// domain grades nothing; grading them towards `a_L` took rings from the centre, where the
/// pressure is curved, and cost `P0` accuracy at `alpha = 100`).
const MAX_BAND: f64 = 1e3;

/// The estimated relative error of the finest of nested grids (each with twice the rings
/// of the one before) from their `(P0, a_L)`, the larger of the two: Roache's grid
/// convergence index. With three grids whose changes `d1` (coarse pair) and `d2` (fine
/// pair) have the same sign and an observed order `p = log2(d1 / d2)` from 1 to 3, it is
/// `1.25 |d2| / (2^min(p, 2) - 1)` (safety factor 1.25, the order no better than the
/// discretisation's 2). Three grids whose changes oscillate in sign or fall faster than
/// third order are not in the asymptotic range (a small `d2` can be a crossing by chance:
/// a saturated edge's `a_L` at alpha = 1, tau = 5, E'/H = 1000 changed by 6.7e-3 and then
/// 5e-6 while 7.9e-5 off), so the estimate is then `max(|d2|, |d1| / 4)`: no smaller than
/// the coarse change reduced at the scheme's second order. Two grids: `|d2|`, the
/// two-grid safety factor 3 over `2^2 - 1`.
fn error_estimate(history: &[(f64, f64)]) -> f64 {
    let k = history.len();
    let one = |q: &dyn Fn(&(f64, f64)) -> f64| -> f64 {
        let fine = q(&history[k - 1]);
        let d2 = (fine - q(&history[k - 2])) / fine;
        if k >= 3 {
            let d1 = (q(&history[k - 2]) - q(&history[k - 3])) / fine;
            if d1 * d2 > 0.0 {
                let p = (d1 / d2).log2();
                if (1.0..=3.0).contains(&p) {
                    return 1.25 * d2.abs() / (p.min(2.0).exp2() - 1.0);
                }
            }
            if d1 != 0.0 || d2 != 0.0 {
                return d2.abs().max(0.25 * d1.abs());
            }
        }
        d2.abs()
    };
    one(&|h| h.0).max(one(&|h| h.1))
}

/// The smallest three-grid estimate ([`error_estimate`]) a pair of grids whose two-grid
/// estimate is `two_grid` can give with a third, coarser grid: at the observed order 2,
/// `1.25 |d2| / 3`. A third grid is solved only where it could meet the target.
fn three_grid_bound(two_grid: f64) -> f64 {
    1.25 * two_grid / 3.0
}

/// The intermediate tolerances, for grids whose answer only places the domain or enters
/// the error estimate (`s = sqrt(2) alpha`, the law's scale in units of the Hertz
/// approach): residual [`INTERMEDIATE_RESIDUAL`] times the accuracy target over
/// `max(1, s)`, and load error [`INTERMEDIATE_LOAD`] times the target, never tighter than
/// `tol`.
fn intermediate(tol: &Tolerances, accuracy: f64, s: f64) -> Tolerances {
    Tolerances {
        residual: tol
            .residual
            .max(INTERMEDIATE_RESIDUAL * accuracy / s.max(1.0)),
        load: tol.load.max(INTERMEDIATE_LOAD * accuracy),
        ..*tol
    }
}

/// The intermediate residual per unit of accuracy target (1e-4 at the default 1e-4, in
/// units of `lambda`, divided by `s` where `s > 1`). A residual `r` (units of `lambda`) is
/// an error of `r s` in the separations (units of the Hertz approach), which moves `P0`
/// and `a_L` by about `r` relative where the law is steep (near the Hertz limit, where
/// `P` changes by itself over `s`) and by about `r s` where it is gentle (rough surfaces,
/// where the geometry changes over the Hertz approach): hence the division. Measured at
/// the corners of the range on 32 to 128 rings: `P0` and `a_L` moved by up to 2.3e-4 at
/// `r = 1e-4` undivided (alpha = 100, tau = 5), and by at most 1.5e-8 (a 1e-2 of the
/// target is allowed) with the division (test
/// `intermediate_tolerances_move_p0_and_a_l_by_far_less_than_the_target`).
const INTERMEDIATE_RESIDUAL: f64 = 1.0;
/// The intermediate load error per unit of accuracy target (1e-8 at the default, the
/// load balance the results promise): it scales the pressure, so `P0` by as much.
const INTERMEDIATE_LOAD: f64 = 1e-4;

/// Whether the ring of `grid` at `a_l` is at most a quarter of `band` wide: the grid
/// resolves the band the pressure falls over there.
fn resolves(grid: &Grid, a_l: f64, band: f64) -> bool {
    let k = grid.x.partition_point(|&t| t < a_l).min(grid.x.len() - 1);
    grid.width[k] <= 0.25 * band
}

/// The width of the band over which the separation rises by `4 sqrt(2) alpha` (the
/// range of `lambda` over which the pressure falls from the law's ceiling to nothing) at
/// the slope of the separation at `a_l`: from the nodes that bracket it.
fn steep_band(x: &[f64], y: &[f64], a_l: f64, alpha: f64) -> f64 {
    let k = x.partition_point(|&t| t < a_l).clamp(1, x.len() - 1);
    let slope = ((y[k] - y[k - 1]) / (x[k] - x[k - 1])).abs();
    let band = 4.0 * SQRT_2 * alpha / slope;
    if band.is_finite() {
        band.clamp(1e-9, MAX_BAND)
    } else {
        MAX_BAND
    }
}

/// How a solve places its grid.
#[derive(Debug, Clone, Copy)]
enum Placement {
    /// This shape, on a domain that grows or shrinks to fit.
    Fixed(GridShape),
    /// `n` rings graded towards the macrocontact's edge with the band `eps` (units of
    /// `a_Hz`), placed on each pass's solution.
    Graded { n: usize, eps: f64 },
}

/// Where a neighbouring case's solve placed its first graded grid, and its state there
/// (dimensionless): the start of a warm solve ([`Solver::solve_warm`]).
#[derive(Debug, Clone)]
pub struct WarmStart {
    shape: GridShape,
    outer: f64,
    x: Vec<f64>,
    state: State,
}

/// A solved pass: its grid and state, and the two numbers the accuracy target is on.
struct Pass {
    shape: GridShape,
    outer: f64,
    kernel: Arc<InfluenceMatrix>,
    state: State,
    /// P0 / P0_Hz.
    p0: f64,
    /// a_L / a_Hz (the domain's edge if the pressure never falls to 1 % of P0).
    a_l: f64,
    /// The width of the band the pressure falls over at a_L (units of a_Hz).
    band: f64,
    /// Whether the ring at a_L is at most a quarter of the band wide.
    resolved: bool,
    /// Whether it was solved to the intermediate tolerances only ([`intermediate`]).
    intermediate: bool,
}

impl Pass {
    fn new(
        shape: GridShape,
        outer: f64,
        kernel: Arc<InfluenceMatrix>,
        state: State,
        grid: &Grid,
        scaled: &ScaledLaw,
        ev: &Eval,
    ) -> Self {
        let p0 = centre_pressure(grid, scaled, &state);
        let a_l = crossing(&grid.x, &ev.p, p0 * MACROCONTACT_PRESSURE).unwrap_or(grid.outer());
        Self {
            shape,
            outer,
            kernel,
            state,
            p0,
            a_l,
            band: 1.0,
            resolved: true,
            intermediate: false,
        }
    }

    /// This pass with the edge band `band`, and whether its grid resolves it at a_L.
    fn banded(self, grid: &Grid, band: f64) -> Self {
        Self {
            band,
            resolved: resolves(grid, self.a_l, band),
            ..self
        }
    }
}

/// An edge band narrower than this fraction of a_L starts from a tight domain.
const NARROW_BAND: f64 = 0.05;
/// The tight domain's tail point: this many edge bands beyond the correlation's a_L.
const TAIL_BANDS: f64 = 4.0;

/// The tail point used to size the domain.
const TAIL_PRESSURE: f64 = 1e-7;
/// A graded placement is kept when the tail point lies beyond this fraction of the domain.
const SETTLED_TAIL: f64 = 0.6;
const MAX_PASSES: usize = 12;
/// A graded grid is placed when its edge lies within this fraction of the band of a_L.
const PLACED: f64 = 0.5;
/// Passes after which a graded placement is kept if the domain fits.
const MAX_PLACEMENTS: usize = 4;

impl Solver {
    /// A solver with the given settings.
    pub fn new(config: SolverConfig) -> Self {
        Self {
            config,
            kernels: Arc::default(),
            cancel: None,
        }
    }

    /// A solver with other settings that shares this one's influence-matrix cache (and
    /// cancellation token).
    pub fn with_config(&self, config: SolverConfig) -> Self {
        Self {
            config,
            kernels: Arc::clone(&self.kernels),
            cancel: self.cancel.clone(),
        }
    }

    /// This solver (its settings and cache) with a cancellation token: its solves end
    /// with [`SolveError::Cancelled`] within one Newton iteration of `cancel` being
    /// cancelled ([`roughcontact_core::budget`]).
    pub fn with_cancel(&self, cancel: roughcontact_core::budget::Cancel) -> Self {
        Self {
            config: self.config.clone(),
            kernels: Arc::clone(&self.kernels),
            cancel: Some(cancel),
        }
    }

    /// The cancellation token, if it has one.
    pub fn cancel_token(&self) -> Option<&roughcontact_core::budget::Cancel> {
        self.cancel.as_ref()
    }

    /// The settings.
    pub fn config(&self) -> &SolverConfig {
        &self.config
    }

    /// The influence matrix of a grid shape (edges on `[0, 1]`; built on first use, then
    /// cached; the cache holds at most 256 shapes and is cleared when full).
    pub fn kernel(&self, shape: GridShape) -> Arc<InfluenceMatrix> {
        let mut cache = match self.kernels.lock() {
            Ok(guard) => guard,
            Err(poisoned) => poisoned.into_inner(),
        };
        if cache.len() >= KERNEL_CACHE && !cache.contains_key(&shape) {
            cache.clear();
        }
        cache
            .entry(shape)
            .or_insert_with(|| Arc::new(InfluenceMatrix::new(&shape.edges())))
            .clone()
    }

    /// Solves one case. With a fixed number of rings (`grid_points`): uniform rings on a
    /// domain resized until it fits the contact. Otherwise (the
    /// default) to the accuracy target: rings graded towards the macrocontact's edge
    /// ([`grid`]), first [`START_RINGS`] of them while the domain and the grading are
    /// placed on the solution, then twice as many on the same domain until two successive
    /// grids agree on `P0` and `a_L` to the target; the finer one is returned, with the
    /// difference as its error estimate.
    pub fn solve(&self, problem: &Problem) -> Result<Solution, SolveError> {
        self.solve_hinted(problem, None, &mut None).map(|(s, _)| s)
    }

    /// Solves many cases on all cores (rayon), in order: the cases are split into
    /// contiguous runs of [`WARM_RUN`], and within a run each case starts from its
    /// predecessor's solution (grid placement and state, in the dimensionless variables)
    /// when it has one, so a sweep or a sample of neighbouring cases skips most of the
    /// placement passes, and its Newton steps start from the predecessor's factorised
    /// Jacobians on the same dimensionless grids (chord steps; refactorised where they do
    /// not contract tenfold: 10 000 Table 1 variations factorise 0.5 times a case instead
    /// of 3.3); a warm start that fails is retried cold, so the answers are those of
    /// [`Solver::solve`] to the accuracy target. The influence matrices are shared (one per
    /// grid shape).
    pub fn solve_many(&self, problems: &[Problem]) -> Vec<Result<Solution, SolveError>> {
        use rayon::prelude::*;
        problems
            .par_chunks(WARM_RUN)
            .flat_map_iter(|chunk| {
                let (mut warm, mut factors) = (None, Some(newton::FactorCache::new()));
                chunk
                    .iter()
                    .map(|p| self.solve_warm_with(p, &mut warm, &mut factors))
                    .collect::<Vec<_>>()
            })
            .collect()
    }

    /// [`Solver::solve`] starting from `warm`, a neighbouring case's [`WarmStart`] (its
    /// grid placement and state in the dimensionless variables), which is replaced by this
    /// case's. A warm start that fails is retried cold, so the answer is that of `solve` to
    /// the accuracy target; a neighbour that is far off only costs passes.
    pub fn solve_warm(
        &self,
        problem: &Problem,
        warm: &mut Option<WarmStart>,
    ) -> Result<Solution, SolveError> {
        self.solve_warm_with(problem, warm, &mut None)
    }

    /// [`Solver::solve_warm`], the Newton steps also starting from the neighbour's
    /// factorisations on the same dimensionless grids (`factors`, replaced by this
    /// case's); the cold retry starts from none.
    fn solve_warm_with(
        &self,
        problem: &Problem,
        warm: &mut Option<WarmStart>,
        factors: &mut Option<newton::FactorCache>,
    ) -> Result<Solution, SolveError> {
        let out = match warm.take() {
            Some(h) => match self.solve_hinted(problem, Some(&h), factors) {
                Ok(ok) => Ok(ok),
                Err(_) => self.solve_hinted(problem, None, &mut None),
            },
            None => self.solve_hinted(problem, None, factors),
        };
        out.map(|(s, h)| {
            *warm = h;
            s
        })
    }

    /// [`Solver::solve`], optionally from a neighbour's [`WarmStart`]; returns the one for
    /// the next case (none for a fixed grid or a smooth surface).
    fn solve_hinted(
        &self,
        problem: &Problem,
        hint: Option<&WarmStart>,
        factors: &mut Option<newton::FactorCache>,
    ) -> Result<(Solution, Option<WarmStart>), SolveError> {
        let mut stats = PassStats {
            factors: factors.take(),
            ..PassStats::default()
        };
        let out = self.solve_placed(problem, hint, &mut stats);
        *factors = stats.factors.take();
        out
    }

    /// [`Solver::solve_hinted`] with its pass statistics (and factorisations) given.
    fn solve_placed(
        &self,
        problem: &Problem,
        hint: Option<&WarmStart>,
        stats: &mut PassStats,
    ) -> Result<(Solution, Option<WarmStart>), SolveError> {
        let Some(law) = problem.law() else {
            return Ok((self.smooth_solution(problem), None));
        };
        let _meter = roughcontact_core::budget::Meter::install(
            self.config.work_limit_value(),
            self.cancel.as_ref(),
        );
        let tol = Tolerances {
            residual: self.config.tolerance,
            load: self.config.load_tolerance,
            max_iterations: self.config.max_iterations,
        };
        let hz = problem.hertz();
        let scaled = ScaledLaw::new(law.as_ref(), hz.approach, hz.max_pressure);
        if self.config.fixed_grid_points().is_none()
            && self.config.hertz_limit
            && hertz_limit_applies(problem.alpha(), scaled.ceiling, self.config.accuracy)
        {
            return Ok((self.hertz_limit(problem, &scaled), None));
        }
        let mut ev = Eval::default();
        let outer = initial_domain(&scaled, problem.alpha(), problem.tau());
        if let Some(n) = self.config.fixed_grid_points() {
            let pass = self.passes(
                problem,
                &scaled,
                Placement::Fixed(GridShape::Uniform(n)),
                outer,
                None,
                &tol,
                &mut ev,
                stats,
            )?;
            return Ok((self.finish(problem, &scaled, &pass, &ev, stats, None), None));
        }
        let eps = edge_band(problem.alpha());
        // grids that only place the domain or enter the error estimate are solved to the
        // intermediate tolerances; the one returned to the configured ones
        let loose = intermediate(&tol, self.config.accuracy, SQRT_2 * problem.alpha());
        let mut coarse = self.passes(
            problem,
            &scaled,
            Placement::Graded {
                n: START_RINGS,
                eps,
            },
            outer,
            hint,
            &loose,
            &mut ev,
            stats,
        )?;
        let next_hint = {
            let grid = Grid::new(&coarse.kernel, coarse.outer);
            WarmStart {
                shape: coarse.shape,
                outer: coarse.outer,
                x: grid.x.clone(),
                state: coarse.state.clone(),
            }
        };
        let max_rings =
            (roughcontact_core::limits::max_grid_points() as usize).min(MAX_ADAPTIVE_RINGS);
        // the nested grids' (P0, a_L), coarsest first: the placed grid, then doubled (and,
        // where three grids could meet the target at the first refinement, the placed
        // grid with half its rings in front, for the observed order)
        let mut history = vec![(coarse.p0, coarse.a_l)];
        let mut restarts = 0;
        // the grid before `coarse` on the same domain, for the extrapolated start
        let mut older: Option<Pass> = None;
        loop {
            let n = 2 * coarse.shape.len();
            let tols = (&tol, &loose);
            let mut fine = self.refine(
                problem,
                &scaled,
                &coarse,
                older.as_ref(),
                n,
                tols,
                &mut ev,
                stats,
            )?;
            // a grid placed on a coarse a_L can miss an edge band far narrower than its
            // rings: when the finer a_L lies outside the graded rings' tenth of the band
            // of the shape's edge, place the grid again on it (same rings) and start the
            // convergence history afresh (at most MAX_RESTARTS times)
            let misplaced = fine
                .shape
                .edge()
                .is_some_and(|f| (f * fine.outer - fine.a_l).abs() > PLACED * fine.band);
            if misplaced && restarts < MAX_RESTARTS && 2 * n <= max_rings {
                restarts += 1;
                let grid = Grid::new(&fine.kernel, fine.outer);
                let warm = WarmStart {
                    shape: fine.shape,
                    outer: fine.outer,
                    x: grid.x.clone(),
                    state: fine.state.clone(),
                };
                fine = self.passes(
                    problem,
                    &scaled,
                    Placement::Graded { n, eps: fine.band },
                    fine.outer,
                    Some(&warm),
                    &loose,
                    &mut ev,
                    stats,
                )?;
                history.clear();
                history.push((fine.p0, fine.a_l));
                coarse = fine;
                older = None;
                continue;
            }
            history.push((fine.p0, fine.a_l));
            if history.len() == 2
                && fine.resolved
                && three_grid_bound(error_estimate(&history)) <= self.config.accuracy
            {
                // `coarse` is the placed grid; its own evaluation buffer keeps `ev` the
                // fine grid's
                let half = coarse.shape.len() / 2;
                let mut ev_half = Eval::default();
                let tols = (&loose, &loose);
                let halved = self.refine(
                    problem,
                    &scaled,
                    &coarse,
                    None,
                    half,
                    tols,
                    &mut ev_half,
                    stats,
                );
                if let Ok(h) = halved {
                    history.insert(0, (h.p0, h.a_l));
                }
            }
            let mut estimate = error_estimate(&history);
            // (the history holds the placed grid and this one at least)
            let mut reached = estimate <= self.config.accuracy && fine.resolved;
            if reached && fine.intermediate {
                // solved to the intermediate tolerances on a prediction that it could not
                // be returned: to the configured ones now
                fine = self.polish(problem, &scaled, fine, &tol, &mut ev, stats)?;
                *history.last_mut().expect("pushed") = (fine.p0, fine.a_l);
                estimate = error_estimate(&history);
                reached = estimate <= self.config.accuracy && fine.resolved;
            }
            if reached || 2 * n > max_rings {
                if fine.intermediate {
                    fine = self.polish(problem, &scaled, fine, &tol, &mut ev, stats)?;
                }
                let mut out = self.finish(problem, &scaled, &fine, &ev, stats, Some(estimate));
                if !reached {
                    out.notes.push(Diagnostic::AccuracyNotReached {
                        estimate,
                        target: self.config.accuracy,
                        rings: n,
                    });
                }
                return Ok((out, Some(next_hint)));
            }
            older = Some(std::mem::replace(&mut coarse, fine));
        }
    }

    /// The solution on `from`'s shape with `n` rings, on the same domain, from `from`'s
    /// state interpolated (and extrapolated with `older`'s, the nested grid before `from`:
    /// [`extrapolate`]); `ev` holds its evaluation. Solved to `tols.0`, or to the
    /// intermediate `tols.1` when the grid cannot be returned: its ring at `from`'s a_L
    /// does not resolve the band there (a wrong prediction costs a [`Solver::polish`]).
    #[allow(clippy::too_many_arguments)]
    fn refine(
        &self,
        problem: &Problem,
        scaled: &ScaledLaw,
        from: &Pass,
        older: Option<&Pass>,
        n: usize,
        tols: (&Tolerances, &Tolerances),
        ev: &mut Eval,
        stats: &mut PassStats,
    ) -> Result<Pass, SolveError> {
        let shape = from.shape.with_len(n);
        let kernel = self.kernel(shape);
        let grid = Grid::new(&kernel, from.outer);
        let old = Grid::new(&from.kernel, from.outer);
        let mut start = interpolate(&old.x, &from.state, &grid.x);
        if let Some(o) = older {
            let older_grid = Grid::new(&o.kernel, o.outer);
            let older_start = interpolate(&older_grid.x, &o.state, &grid.x);
            extrapolate(&mut start, &older_start, scaled.y_min);
        }
        let intermediate = !resolves(&grid, from.a_l, from.band);
        let tol = if intermediate { tols.1 } else { tols.0 };
        // a refinement of a nested shape solves its Newton steps on the two grids
        let coarse = (n == 2 * from.shape.len() && n >= TWO_GRID_RINGS).then_some(&old);
        let (state, _) =
            self.solve_on_grid(problem, scaled, &grid, coarse, start, tol, ev, stats)?;
        stats.passes += 1;
        let pass = Pass::new(shape, from.outer, kernel.clone(), state, &grid, scaled, ev);
        Ok(Pass {
            intermediate: intermediate && tol != tols.0,
            ..pass.banded(&grid, from.band)
        })
    }

    /// `pass`, solved to the intermediate tolerances, solved on to `tol` from its state.
    fn polish(
        &self,
        problem: &Problem,
        scaled: &ScaledLaw,
        pass: Pass,
        tol: &Tolerances,
        ev: &mut Eval,
        stats: &mut PassStats,
    ) -> Result<Pass, SolveError> {
        let grid = Grid::new(&pass.kernel, pass.outer);
        let (state, _) =
            self.solve_on_grid(problem, scaled, &grid, None, pass.state, tol, ev, stats)?;
        let polished = Pass::new(
            pass.shape,
            pass.outer,
            pass.kernel.clone(),
            state,
            &grid,
            scaled,
            ev,
        );
        Ok(polished.banded(&grid, pass.band))
    }

    /// Passes over a domain resized until it fits the contact: on each, Newton from the
    /// previous pass's state (or the initial state), with continuation in roughness as
    /// the fallback (`solve_on_grid`). A fixed shape: the domain grows while the edge
    /// pressure is too high and shrinks once when the tail lies deep inside
    /// ([`next_domain`]). A graded shape is also re-placed on each pass's solution: the
    /// domain `X = a_L / f` puts the macrocontact's edge exactly at the shape's edge `f`,
    /// with the tail (`P = 1e-7 P0`) inside `0.85 X`; passes end when the placement no
    /// longer moves (the edge within a tenth of its band).
    #[allow(clippy::too_many_arguments)]
    fn passes(
        &self,
        problem: &Problem,
        scaled: &ScaledLaw,
        placement: Placement,
        mut outer: f64,
        hint: Option<&WarmStart>,
        tol: &Tolerances,
        ev: &mut Eval,
        stats: &mut PassStats,
    ) -> Result<Pass, SolveError> {
        let (alpha, tau) = (problem.alpha(), problem.tau());
        let mut shape = match placement {
            Placement::Fixed(shape) => shape,
            Placement::Graded { .. } if hint.is_some() => {
                let h = hint.expect("checked");
                outer = h.outer;
                h.shape
            }
            Placement::Graded { n, eps } => {
                let a_l = correlations::macrocontact_radius_ratio(alpha, tau).max(1.0);
                // a narrow edge band that the law does not saturate (its ceiling above the
                // Hertz pressure): the pressure vanishes a few bands beyond a_L, and the
                // domain is placed there at once rather than at the generous 1.6 a_L
                if eps < NARROW_BAND * a_l && scaled.ceiling >= 1.0 {
                    outer = outer.min((a_l + TAIL_BANDS * eps) / TAIL_FRACTION);
                }
                let f = (a_l / outer).min(0.9);
                let shape = GridShape::graded(n, f, eps / outer);
                if let Some(f) = shape.edge() {
                    outer = outer.max(a_l / f);
                }
                shape
            }
        };
        let mut previous: Option<Pass> = None;
        let mut shrunk = false;
        let mut count = 0;

        loop {
            count += 1;
            stats.passes += 1;
            let kernel = self.kernel(shape);
            let grid = Grid::new(&kernel, outer);
            let warm = match (&previous, hint) {
                (None, Some(h)) => Some(interpolate(&h.x, &h.state, &grid.x)),
                _ => None,
            };
            let start = match &previous {
                None if warm.is_some() => warm.expect("checked"),
                None => match initial_state(&grid, scaled, alpha, tau, SQRT_2 * alpha) {
                    Some(st) => st,
                    None => {
                        outer *= 1.5;
                        if count > MAX_PASSES {
                            return Err(no_start(stats.iterations, outer, tol));
                        }
                        continue;
                    }
                },
                Some(old) => {
                    let old_grid = Grid::new(&old.kernel, old.outer);
                    interpolate(&old_grid.x, &old.state, &grid.x)
                }
            };
            let (st, outcome) =
                self.solve_on_grid(problem, scaled, &grid, None, start, tol, ev, stats)?;
            let pass = Pass::new(shape, outer, kernel.clone(), st, &grid, scaled, ev);
            let n = shape.len();
            let edge = ev.p[n - 1] / pass.p0;
            let tail = crossing(&grid.x, &ev.p, pass.p0 * TAIL_PRESSURE);
            let last = count >= MAX_PASSES;
            match placement {
                Placement::Fixed(_) => {
                    match next_domain(outer, edge, tail, self.config.edge_pressure, shrunk, last) {
                        Domain::Accept => return Ok(pass),
                        Domain::TooSmallAtLimit => {
                            return Err(not_converged(
                                stats.iterations,
                                outcome.residual,
                                outcome.load_error,
                                tol,
                            ))
                        }
                        Domain::Grow(x) => outer = x,
                        Domain::Shrink(x) => {
                            outer = x;
                            shrunk = true;
                        }
                    }
                }
                Placement::Graded { n, eps: band } => {
                    // the band the pressure falls over where it is 1 % of P0: the a priori
                    // one, or narrower where the gap opens steeply there (a saturated,
                    // plastic edge: the separation rises by the law's range, about
                    // 4 sqrt(2) alpha, over 4 sqrt(2) alpha / slope)
                    let eps = band.min(steep_band(&grid.x, &pass.state.y, pass.a_l, alpha));
                    let too_small = edge > self.config.edge_pressure;
                    if too_small && last {
                        return Err(not_converged(
                            stats.iterations,
                            outcome.residual,
                            outcome.load_error,
                            tol,
                        ));
                    }
                    let wanted = if too_small {
                        1.5 * outer
                    } else {
                        tail.map_or(1.5 * outer, |t| t / TAIL_FRACTION)
                    };
                    let a_l = pass.a_l.min(0.95 * wanted);
                    let next = GridShape::graded(n, a_l / wanted, eps / wanted);
                    let next_outer = next.edge().map_or(wanted, |f| a_l / f);
                    // settled: the edge pressure small, the tail (if inside) in the outer
                    // part, and a graded grid's edge within half its band of a_L, or
                    // placed MAX_PLACEMENTS times (a coarse grid's a_L can swing by more
                    // than the band from one placement to the next; the refinement places
                    // the grid again on a finer a_L when it is off)
                    let settled = !too_small
                        && tail.is_none_or(|t| t >= SETTLED_TAIL * outer)
                        && (count >= MAX_PLACEMENTS
                            || shape
                                .edge()
                                .is_none_or(|f| (f * outer - pass.a_l).abs() <= PLACED * eps));
                    if settled || (last && !too_small) {
                        return Ok(Pass { band: eps, ..pass });
                    }
                    shape = next;
                    outer = next_outer;
                }
            }
            previous = Some(pass);
        }
    }

    /// The solution of the last pass.
    fn finish(
        &self,
        problem: &Problem,
        scaled: &ScaledLaw,
        pass: &Pass,
        ev: &Eval,
        stats: &PassStats,
        error_estimate: Option<f64>,
    ) -> Solution {
        let grid = Grid::new(&pass.kernel, pass.outer);
        let hz = problem.hertz();
        self.build_solution(
            problem,
            scaled,
            &grid,
            &pass.state,
            ev,
            Convergence {
                iterations: stats.iterations,
                factorizations: stats.factorizations,
                residual: ev.residual,
                load_error: ev.load_error,
                grid_points: pass.shape.len(),
                grid: match pass.shape {
                    GridShape::Uniform(_) => GridKind::Uniform,
                    GridShape::Graded { .. } => GridKind::Graded,
                },
                error_estimate,
                domain_radius: grid.outer() * hz.contact_radius,
                passes: stats.passes,
                continuation: stats.continuation,
                work: roughcontact_core::budget::spent(),
            },
        )
    }

    /// One pass on a fixed grid: Newton from `start`; if it fails, continuation in
    /// roughness; if that fails too, the error of [`classify_failure`].
    #[allow(clippy::too_many_arguments)]
    fn solve_on_grid(
        &self,
        problem: &Problem,
        scaled: &ScaledLaw,
        grid: &Grid,
        coarse: Option<&Grid>,
        mut st: State,
        tol: &Tolerances,
        ev: &mut Eval,
        stats: &mut PassStats,
    ) -> Result<(State, Outcome), SolveError> {
        let s = SQRT_2 * problem.alpha();
        let outcome = newton::newton(
            grid,
            coarse,
            scaled,
            s,
            &mut st,
            tol,
            ev,
            stats.factors.as_mut(),
        );
        stats.iterations += outcome.iterations;
        stats.factorizations += outcome.factorizations;
        if outcome.converged {
            return Ok((st, outcome));
        }
        self.check_budget(problem, stats.iterations)?;
        let continued = self.continuation(problem, grid, tol, ev);
        if let Err(fail) = &continued {
            self.check_budget(problem, stats.iterations + fail)?;
        }
        match continued {
            Ok((st_c, it, fa)) => {
                stats.iterations += it;
                stats.factorizations += fa;
                stats.continuation = true;
                let outcome = Outcome {
                    iterations: it,
                    factorizations: fa,
                    residual: ev.residual,
                    load_error: ev.load_error,
                    converged: true,
                };
                Ok((st_c, outcome))
            }
            // Report the target problem's own last residual, not the continuation's.
            Err(fail) => Err(classify_failure(
                problem.law().map(|l| l.as_ref()),
                scaled,
                &st,
                stats.iterations + fail,
                &outcome,
                tol,
            )),
        }
    }

    /// The error of a solve stopped by its work limit or its cancellation token
    /// ([`roughcontact_core::budget`]), if it was.
    fn check_budget(&self, problem: &Problem, iterations: usize) -> Result<(), SolveError> {
        match roughcontact_core::budget::stopped() {
            None => Ok(()),
            Some(roughcontact_core::budget::Stop::Cancelled) => Err(SolveError::Cancelled),
            Some(roughcontact_core::budget::Stop::Exhausted { limit, .. }) => {
                Err(SolveError::WorkLimit {
                    limit,
                    iterations,
                    alpha: problem.alpha(),
                    hint: Message::text(
                        "the case is outside the range the solver answers in bounded time \
                     (near the Hertz limit with a hardness-limited law, or a grid too \
                     coarse for it); raise ",
                    )
                    .n(Param::WorkLimit)
                    .t(" to let it run longer, or loosen ")
                    .n(Param::Accuracy),
                })
            }
        }
    }

    /// Continuation in roughness: solve at a rougher surface (easier: smoother pressure),
    /// then step the roughness down to the target, each solve starting from the last.
    fn continuation(
        &self,
        problem: &Problem,
        grid: &Grid,
        tol: &Tolerances,
        ev: &mut Eval,
    ) -> Result<(State, usize, usize), usize> {
        let hz = problem.hertz();
        let sigma = problem.contact().roughness();
        let alpha = problem.alpha();
        let tau = problem.tau();
        let base = problem.law();
        let mut iterations = 0;
        let mut factorizations = 0;
        // Find a rough enough start.
        let mut factor: f64 = 10.0;
        let mut start: Option<(State, f64)> = None;
        while factor <= 1e6 {
            let Some(Ok(law)) = base.map(|l| l.at_roughness(sigma * factor)) else {
                return Err(iterations);
            };
            let scaled = ScaledLaw::new(law.as_ref(), hz.approach, hz.max_pressure);
            let s = SQRT_2 * alpha * factor;
            if let Some(mut st) = initial_state(grid, &scaled, alpha * factor, tau, s) {
                let out = newton::newton(grid, None, &scaled, s, &mut st, tol, ev, None);
                iterations += out.iterations;
                factorizations += out.factorizations;
                if out.converged {
                    start = Some((st, factor));
                    break;
                }
            }
            if roughcontact_core::budget::stopped().is_some() {
                return Err(iterations);
            }
            factor *= 10.0;
        }
        let Some((mut st, mut factor)) = start else {
            return Err(iterations);
        };
        let mut ratio: f64 = 10f64.sqrt();
        let mut steps = 0;
        while factor > 1.0 {
            steps += 1;
            if steps > 200 || ratio < 1.0 + 1e-3 {
                return Err(iterations);
            }
            let next = (factor / ratio).max(1.0);
            let Some(Ok(law)) = base.map(|l| l.at_roughness(sigma * next)) else {
                return Err(iterations);
            };
            let scaled = ScaledLaw::new(law.as_ref(), hz.approach, hz.max_pressure);
            let s = SQRT_2 * alpha * next;
            let mut trial = st.clone();
            let out = newton::newton(grid, None, &scaled, s, &mut trial, tol, ev, None);
            iterations += out.iterations;
            factorizations += out.factorizations;
            if roughcontact_core::budget::stopped().is_some() {
                return Err(iterations);
            }
            if out.converged {
                st = trial;
                factor = next;
                ratio = (ratio * ratio).min(10.0);
            } else {
                ratio = ratio.sqrt();
            }
        }
        // `ev` holds the evaluation at the target roughness (factor = 1).
        Ok((st, iterations, factorizations))
    }

    fn build_solution(
        &self,
        problem: &Problem,
        scaled: &ScaledLaw,
        grid: &Grid,
        st: &State,
        ev: &Eval,
        convergence: Convergence,
    ) -> Solution {
        let hz = problem.hertz();
        let (a, omega0, p_hz) = (hz.contact_radius, hz.approach, hz.max_pressure);
        let law = problem.law();
        let n = grid.x.len();
        let y0 = centre_separation(&grid.x, &st.y).max(scaled.y_min);
        let w0 = y0 + st.u;
        let p0 = scaled.eval(y0).0;
        let mut profile = Profile::default();
        for v in [
            &mut profile.r,
            &mut profile.ring_width,
            &mut profile.pressure,
            &mut profile.separation,
            &mut profile.bulk_deformation,
            &mut profile.real_area_ratio,
        ] {
            v.reserve_exact(n + 1);
        }
        let mut push = |r: f64, width: f64, p: f64, y: f64, w: f64| {
            profile.r.push(r * a);
            profile.ring_width.push(width * a);
            profile.pressure.push(p * p_hz);
            profile.separation.push(y * omega0);
            profile.bulk_deformation.push(w * omega0);
            if let Some(law) = law {
                let m = law.microcontacts(y * omega0);
                let column = |c: &mut Option<Vec<f64>>, v: f64| {
                    c.get_or_insert_with(|| Vec::with_capacity(n + 1)).push(v)
                };
                profile
                    .microcontact_radius
                    .get_or_insert_with(|| Vec::with_capacity(n + 1))
                    .push(m.mean_radius);
                column(&mut profile.microcontact_density, m.density);
                if let Some(h) = m.microhardness {
                    column(&mut profile.microhardness, h);
                }
                profile.real_area_ratio.push(m.real_area_ratio);
            }
        };
        push(0.0, 0.0, p0, y0, w0);
        for i in 0..n {
            push(grid.x[i], grid.width[i], ev.p[i], st.y[i], ev.w[i]);
        }
        // Ring areas (dimensional) for the totals.
        let ring_area: Vec<f64> = (0..n)
            .map(|i| 2.0 * PI * grid.x[i] * grid.width[i] * a * a)
            .collect();
        let real_area = (0..n)
            .map(|i| profile.real_area_ratio[i + 1] * ring_area[i])
            .sum();
        let density = profile.microcontact_density.as_deref().unwrap_or_default();
        let count = (0..n)
            .map(|i| density.get(i + 1).copied().unwrap_or(0.0) * ring_area[i])
            .sum();
        // the regimes' shares of the microcontacts and of the load, over the rings
        let regimes = law.and_then(|law| {
            let mut contacts = [0.0; 3];
            let mut load = [0.0; 3];
            for (y, ring) in st.y.iter().zip(&ring_area) {
                let d = law.regimes(y * omega0)?;
                for j in 0..3 {
                    contacts[j] += d.contacts[j] * ring;
                    load[j] += d.pressure[j] * ring;
                }
            }
            Some(crate::mechanics::micro::Regimes {
                contacts: crate::mechanics::micro::RegimeShares::of(contacts)?,
                load: crate::mechanics::micro::RegimeShares::of(load)?,
            })
        });
        let a_l = crossing(&grid.x, &ev.p, p0 * MACROCONTACT_PRESSURE).unwrap_or(grid.outer());
        let mut notes = Vec::new();
        if convergence.continuation {
            notes.push(Diagnostic::Continuation);
        }
        Solution {
            max_pressure: p0 * p_hz,
            macrocontact_radius: a_l * a,
            approach: st.u * omega0,
            load: problem.load() * (1.0 + ev.load_error),
            real_contact_area: real_area,
            microcontact_count: Some(count),
            regimes,
            max_pressure_ratio: p0,
            macrocontact_radius_ratio: a_l,
            alpha: problem.alpha(),
            tau: problem.tau(),
            hertz: *hz,
            convergence,
            notes,
            profile,
        }
    }
}

/// Totals over the passes of one solve.
#[derive(Default)]
struct PassStats {
    passes: usize,
    iterations: usize,
    factorizations: usize,
    continuation: bool,
    /// Factorisations carried from case to case in a run of [`Solver::solve_many`].
    factors: Option<newton::FactorCache>,
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn domain_decisions() {
        // Edge pressure too high: grow by 1.5 (or give up on the last pass).
        assert_eq!(
            next_domain(4.0, 1e-3, None, 1e-6, false, false),
            Domain::Grow(6.0)
        );
        assert_eq!(
            next_domain(4.0, 1e-3, None, 1e-6, false, true),
            Domain::TooSmallAtLimit
        );
        // The tail well inside: shrink once to tail / 0.85.
        match next_domain(10.0, 1e-12, Some(5.1), 1e-6, false, false) {
            Domain::Shrink(x) => assert_relative_eq!(x, 6.0, max_relative = 1e-15),
            other => panic!("{other:?}"),
        }
        assert_eq!(
            next_domain(10.0, 1e-12, Some(5.1), 1e-6, true, false),
            Domain::Accept
        );
        // Tail in the outer part: accept.
        assert_eq!(
            next_domain(10.0, 1e-12, Some(8.0), 1e-6, false, false),
            Domain::Accept
        );
    }

    #[test]
    fn extrapolation_predicts_a_second_order_sequence_and_keeps_the_lower_limit() {
        // y_h = y* + C h^2: from y_2h = 1 + 4 and y_h = 1 + 1 the next grid's 1 + 1/4
        let older = State {
            y: vec![5.0, 0.0],
            u: 9.0,
        };
        let mut start = State {
            y: vec![2.0, -1.0],
            u: 3.0,
        };
        extrapolate(&mut start, &older, -1.1);
        assert_relative_eq!(start.y[0], 1.25, max_relative = 1e-15);
        assert_relative_eq!(start.u, 1.5, max_relative = 1e-15);
        // -1 - 1/4 would cross the law's lower limit -1.1
        assert_relative_eq!(start.y[1], -1.1, max_relative = 1e-15);
    }

    #[test]
    fn crossing_interpolates_ln_p() {
        let x = [0.0, 1.0, 2.0, 3.0];
        let p = [1.0, 0.1, 0.001, 0.0];
        // 0.01 between x = 1 (0.1) and x = 2 (0.001): halfway in ln p.
        assert_relative_eq!(crossing(&x, &p, 0.01).unwrap(), 1.5, max_relative = 1e-12);
        // Last nonzero node to zero: linear in p.
        assert_relative_eq!(crossing(&x, &p, 0.0005).unwrap(), 2.5, max_relative = 1e-12);
        assert_eq!(crossing(&x, &[1.0, 1.0, 1.0, 1.0], 0.5), None);
    }

    #[test]
    fn interpolation_continues_the_sphere() {
        let old = State {
            y: vec![0.0, 1.0],
            u: 0.3,
        };
        let st = interpolate(&[0.5, 1.5], &old, &[0.0, 1.0, 2.0]);
        assert!(st.y[0].abs() < f64::MIN_POSITIVE);
        assert_relative_eq!(st.y[1], 0.5, max_relative = 1e-15);
        // Beyond the old domain: y_last + (x^2 - x_last^2) / 2.
        assert_relative_eq!(st.y[2], 1.0 + 0.5 * (4.0 - 2.25), max_relative = 1e-15);
        assert_relative_eq!(st.u, 0.3, max_relative = 1e-15);
    }

    #[test]
    fn failures_are_classified_by_the_law() {
        use crate::mechanics::micro::plastic::PlasticLaw;
        let vickers =
            PlasticLaw::new(1e-6, 0.1, crate::Microhardness::vickers(6e9, -0.2).unwrap()).unwrap();
        let scaled = ScaledLaw::new(&vickers, 1e-6, 1e9);
        let tol = Tolerances {
            residual: 1e-9,
            load: 1e-10,
            max_iterations: 10,
        };
        let outcome = Outcome {
            iterations: 10,
            factorizations: 1,
            residual: 1e-3,
            load_error: 1e-2,
            converged: false,
        };
        let pinned = State {
            y: vec![scaled.y_min, 1.0],
            u: 0.0,
        };
        let free = State {
            y: vec![scaled.y_min + 1.0, 1.0],
            u: 0.0,
        };
        assert!(matches!(
            classify_failure(Some(&vickers), &scaled, &pinned, 10, &outcome, &tol),
            SolveError::HardnessLawExceeded { .. }
        ));
        assert!(matches!(
            classify_failure(Some(&vickers), &scaled, &free, 10, &outcome, &tol),
            SolveError::NotConverged { .. }
        ));
    }

    /// The Hertz limit's answer against the solver's (the limit switched off, accuracy
    /// 1e-7) near the limit, for the plastic law (constant hardness from just above P0_Hz
    /// to far above it; the Vickers law of Table 1) and the elastic law: P0 and a_L
    /// within the bound `HERTZ_DEVIATION alpha`, the real area and the microcontact count
    /// too (they follow the pressure); and the rule that picks it.
    #[test]
    fn the_hertz_limit_is_within_its_bound() {
        use crate::mechanics::hardness::Microhardness;
        use crate::surfaces::surface::EquivalentContact;
        let e = 112.1e9;
        let sigma = 1e-6;
        let mut cases = Vec::new();
        for alpha in [1e-6, 1e-7] {
            for (tau, hardness_ratio) in [(100.0, 1.06), (100.0, 1.57), (1e4, 157.0)] {
                let (load, rho) = crate::mechanics::nondim::dimensional_case(alpha, tau, sigma, e);
                let c = EquivalentContact::new(e, rho, sigma, Some(0.1)).unwrap();
                let p0 = crate::HertzContact::new(e, rho, load).unwrap().max_pressure;
                let h = Microhardness::constant(hardness_ratio * p0).unwrap();
                cases.push(Problem::plastic(c, load, h).unwrap());
            }
            // the Vickers law of Table 1 and the elastic law, at this alpha and tau = 200
            let (load, rho) = crate::mechanics::nondim::dimensional_case(alpha, 200.0, sigma, e);
            let c = EquivalentContact::new(e, rho, sigma, Some(0.107)).unwrap();
            let vickers = crate::data::reference::table1::hardness();
            let p = Problem::plastic(c.clone(), load, vickers).unwrap();
            if p.law().unwrap().pressure_ceiling() > 1.1 * p.hertz().max_pressure {
                cases.push(p);
            }
            cases.push(Problem::elastic(c, load, 20e-6, 1e10).unwrap());
        }
        let mut config = SolverConfig::default().accuracy(1e-7).unwrap();
        config.hertz_limit = false;
        let solver = Solver::new(config);
        let limit = Solver::default();
        let mut worst: f64 = 0.0;
        for p in &cases {
            let s = solver.solve(p).unwrap();
            let h = limit.hertz_limit(
                p,
                &ScaledLaw::new(
                    p.law().unwrap().as_ref(),
                    p.hertz().approach,
                    p.hertz().max_pressure,
                ),
            );
            let bound = HERTZ_DEVIATION * p.alpha();
            let dev = |a: f64, b: f64| (a / b - 1.0).abs();
            let d = [
                dev(s.max_pressure, h.max_pressure),
                dev(s.macrocontact_radius, h.macrocontact_radius),
                dev(s.real_contact_area, h.real_contact_area),
                dev(s.microcontact_count.unwrap(), h.microcontact_count.unwrap()),
            ];
            // P0 and a_L within the bound; the microcontact totals within twice it (the
            // count near saturation, H_mic = 1.06 P0_Hz: 46 alpha)
            for (k, (name, d)) in ["P0", "a_L", "A_r", "count"].iter().zip(d).enumerate() {
                let bound = if k < 2 { bound } else { 2.0 * bound };
                assert!(
                    d <= bound,
                    "{name}: {d:.2e} > {bound:.2e} at alpha {:.1e} tau {:.1e}",
                    p.alpha(),
                    p.tau()
                );
                worst = worst.max(d / p.alpha());
            }
            assert_eq!(h.convergence.grid, GridKind::HertzLimit);
            assert_eq!(h.load.to_bits(), p.load().to_bits());
        }
        eprintln!("largest deviation from the Hertz limit: {worst:.1} alpha");
        // the rule: far below the threshold and able to carry P0_Hz; not hardness-limited
        assert!(hertz_limit_applies(1e-9, 2.0, 1e-4));
        assert!(hertz_limit_applies(4e-8, f64::INFINITY, 1e-4));
        assert!(!hertz_limit_applies(5e-8, f64::INFINITY, 1e-4));
        assert!(!hertz_limit_applies(1e-12, 1.0, 1e-4));
        assert!(!hertz_limit_applies(1e-9, 2.0, 1e-8));
    }
}
