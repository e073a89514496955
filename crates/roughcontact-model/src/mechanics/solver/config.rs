//! Numerical settings of the full model, checked by setters.

use roughcontact_core::error::ParamError;
use roughcontact_core::params::Param;

/// Numerical settings of the full numerical model. By default the grid is chosen for the
/// accuracy target (graded rings, `P0` and `a_L` within 1e-4 relative of the converged
/// answer); a fixed number of uniform rings (`grid_points`) instead is for reference runs.
#[derive(Debug, Clone, PartialEq)]
pub struct SolverConfig {
    /// `None`: graded rings to the accuracy target.
    pub(crate) grid_points: Option<usize>,
    pub(crate) tolerance: f64,
    pub(crate) load_tolerance: f64,
    pub(crate) max_iterations: usize,
    pub(crate) edge_pressure: f64,
    pub(crate) accuracy: f64,
    pub(crate) work_limit: Option<u64>,
    /// Whether cases near the Hertz limit are answered by it (off only in the tests that
    /// measure the limit's deviation with the solver).
    pub(crate) hertz_limit: bool,
}

impl Default for SolverConfig {
    fn default() -> Self {
        Self {
            grid_points: None,
            tolerance: Param::Tolerance.table_default(),
            load_tolerance: 1e-10,
            max_iterations: Param::MaxIterations.table_default() as usize,
            edge_pressure: Param::EdgePressure.table_default(),
            accuracy: Self::DEFAULT_ACCURACY,
            work_limit: None,
            hertz_limit: true,
        }
    }
}

impl SolverConfig {
    /// The default accuracy target: relative error of `P0` and `a_L`.
    pub const DEFAULT_ACCURACY: f64 = Param::Accuracy.table_default();

    /// Relative accuracy of `P0` and `a_L` that the graded grid is refined to, in
    /// the range and default of [`Param::Accuracy`] in the table ([1e-8, 0.1], 1e-4). Ignored with a fixed `grid_points`.
    pub fn accuracy(mut self, accuracy: f64) -> Result<Self, ParamError> {
        roughcontact_core::check::by_rule(Param::Accuracy, accuracy)?;
        self.accuracy = accuracy;
        Ok(self)
    }

    /// The accuracy target.
    pub fn accuracy_target(&self) -> f64 {
        self.accuracy
    }

    /// Number of uniform rings on the radial domain, 16 to
    /// [`roughcontact_core::limits::max_grid_points`] (4000 unless raised), instead of graded rings
    /// chosen for the accuracy target (reference runs).
    pub fn grid_points(mut self, n: usize) -> Result<Self, ParamError> {
        if !(16..=roughcontact_core::limits::max_grid_points() as usize).contains(&n) {
            return Err(ParamError::invalid(
                Param::GridPoints,
                n as f64,
                roughcontact_core::limits::grid_points_rule(),
            ));
        }
        self.grid_points = Some(n);
        Ok(self)
    }

    /// Tolerance on the residual of the discrete separation equations, in units of
    /// `sqrt(2) sigma` (the scale of `lambda`), in the range of [`Param::Tolerance`] ((0, 1e-3]; default 1e-9).
    pub fn tolerance(mut self, tol: f64) -> Result<Self, ParamError> {
        roughcontact_core::check::by_rule(Param::Tolerance, tol)?;
        self.tolerance = tol;
        Ok(self)
    }

    /// Tolerance on the relative load balance `|F_integrated / F - 1|`, in (0, 1e-8]
    /// (the requirement is 1e-8). Default 1e-10.
    pub fn load_tolerance(mut self, tol: f64) -> Result<Self, ParamError> {
        if !(tol > 0.0 && tol <= 1e-8) {
            return Err(ParamError::invalid(
                "load_tolerance",
                tol,
                "must be in (0, 1e-8]",
            ));
        }
        self.load_tolerance = tol;
        Ok(self)
    }

    /// Maximum Newton iterations per pass, in the range of [`Param::MaxIterations`] (1 to 10 000; default 60).
    pub fn max_iterations(mut self, n: usize) -> Result<Self, ParamError> {
        roughcontact_core::check::by_rule(Param::MaxIterations, n as f64)?;
        self.max_iterations = n;
        Ok(self)
    }

    /// Pressure at the outer edge of the domain relative to `P0`, in the range of
    /// [`Param::EdgePressure`] ((0, 1e-3]; default 1e-6). The domain is enlarged until the
    /// edge pressure is below it.
    pub fn edge_pressure(mut self, ratio: f64) -> Result<Self, ParamError> {
        roughcontact_core::check::by_rule(Param::EdgePressure, ratio)?;
        self.edge_pressure = ratio;
        Ok(self)
    }

    /// Most work one solve may spend, multiply-adds ([`roughcontact_core::budget`]), in the range of
    /// [`Param::WorkLimit`] ([1e6, 1e15]).
    /// Default [`roughcontact_core::budget::default_work_limit`] (2e10; with a fixed grid at least 30
    /// factorisations of it). A solve that needs more ends with
    /// [`roughcontact_core::SolveError::WorkLimit`].
    pub fn work_limit(mut self, limit: f64) -> Result<Self, ParamError> {
        roughcontact_core::check::by_rule(Param::WorkLimit, limit)?;
        self.work_limit = Some(limit as u64);
        Ok(self)
    }

    /// The work limit of one solve, multiply-adds.
    pub fn work_limit_value(&self) -> u64 {
        self.work_limit
            .unwrap_or_else(|| roughcontact_core::budget::default_work_limit(self.grid_points))
    }

    /// The fixed number of rings, if one was set.
    pub fn fixed_grid_points(&self) -> Option<usize> {
        self.grid_points
    }
}
