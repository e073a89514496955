//! `validate calibration`: calibration judged on measurements it did not see, and the
//! discrepancy a calibrated prediction carries, learned from them (`calibrate
//! --model-error learned`). The procedure, each decision with its reason, is
//! docs/calibration.md's "The procedure, frozen before any held-out result"; in brief:
//!
//! 1. every series with at least `max(5, N + 2)` points: `vickers_c1` calibrated on `N`
//!    of its points chosen by a rule ([`CalibrateOn`](roughcontact_core::choices::CalibrateOn), default spread 3), the rest
//!    predicted;
//! 2. each series calibrated first alone (uniform prior, a third to three times the row's
//!    c1), then with a lognormal prior on `c1 / c1_row` pooled from the other series of
//!    its material ([`Pooling`](roughcontact_core::choices::Pooling), DerSimonian-Laird);
//! 3. each point's error in the likelihood: the other series' pooled within-series
//!    standard deviation of `ln(measured / model)`;
//! 4. the calibrated prediction's error learned from the other series' held-out points
//!    (leave one series out, each programme weighted once): bias `a + b u`, variance
//!    `v0 + v1 u^2`, Student-t with Kish's effective number of series less 2, `u = ln(x /
//!    x_c)` against the calibration conditions' geometric mean; the uncalibrated model's
//!    band likewise;
//! 5. scored: RMS errors, coverage of the 50 % and 90 % bands, interval scores (ln), a
//!    series bootstrap, and the verdict ([`Verdict`]).
//!
//! Nothing is fitted to the held-out points of the series being predicted.

mod results;
mod run;
mod series;
mod study;

pub use results::*;
pub use run::*;
