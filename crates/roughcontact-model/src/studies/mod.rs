//! Studies of many evaluations: sampling plans, distributions and statistics, calibration
//! (MAP, Laplace, the ensemble sampler), the learned model discrepancy, dimensionless
//! sweeps and the fitted correlations, and the Chebyshev surrogates of an expensive model.

pub mod calibrate;
pub mod discrepancy;
pub mod fit;
pub mod surrogate;
pub mod sweep;
pub mod uncertainty;
