//! The solver's helpers outside a pass: the first domain and state of a solve, the next
//! domain after a pass, moving a state between grids, reading a profile's centre and
//! edge, and the errors of a failed solve.

use super::newton::{self, balance_approach, Eval, Grid, Outcome, ScaledLaw, State, Tolerances};
use crate::mechanics::correlations;
use crate::mechanics::micro::MicrocontactLaw;
use roughcontact_core::error::SolveError;
use roughcontact_core::message::Message;
use roughcontact_core::params::Param;

/// Where the pressure falls to `P0 / 100`: the paper's macrocontact radius.
pub(super) const MACROCONTACT_PRESSURE: f64 = 0.01;
/// Target position of the tail point in the domain after re-sizing.
pub(super) const TAIL_FRACTION: f64 = 0.85;
/// Re-size when the tail point lies inside this fraction of the domain.
pub(super) const SHRINK_BELOW: f64 = 0.7;

/// The error for a failed solve: a law pinned at its pressure maximum cannot carry the
/// load (the law says what that means); anything else did not converge.
pub(super) fn classify_failure(
    law: Option<&dyn MicrocontactLaw>,
    scaled: &ScaledLaw,
    st: &State,
    iterations: usize,
    outcome: &Outcome,
    tol: &Tolerances,
) -> SolveError {
    let at_limit = scaled.y_min.is_finite() && st.y.iter().any(|&y| y <= scaled.y_min);
    if at_limit {
        if let Some(e) = law.and_then(|l| l.saturation_error()) {
            return e;
        }
    }
    not_converged(iterations, outcome.residual, outcome.load_error, tol)
}

pub(super) fn no_start(iterations: usize, outer: f64, tol: &Tolerances) -> SolveError {
    SolveError::NotConverged {
        iterations,
        residual: f64::INFINITY,
        tolerance: tol.residual,
        load_error: -1.0,
        hint: format!(
            "no starting point: a domain of {outer:.3e} a_Hz cannot carry the load even \
             where the microcontact law saturates"
        )
        .into(),
    }
}

/// What to do with the domain after a pass.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Domain {
    /// The domain fits: keep the solution.
    Accept,
    /// The pressure at the edge is too high and no pass is left.
    TooSmallAtLimit,
    /// Enlarge to this outer radius (units of a_Hz).
    Grow(f64),
    /// Shrink to this outer radius (once), so the rings resolve the contact.
    Shrink(f64),
}

/// The domain decision for a pass on `[0, outer]` whose edge pressure is `edge` (relative
/// to P0) and whose tail point (P = 1e-7 P0) is at `tail`: grow by 1.5 while the edge
/// pressure exceeds `edge_limit`; shrink once to `tail / 0.85` when the tail lies inside
/// 0.7 of the domain.
pub(super) fn next_domain(
    outer: f64,
    edge: f64,
    tail: Option<f64>,
    edge_limit: f64,
    shrunk: bool,
    last_pass: bool,
) -> Domain {
    let too_small = edge > edge_limit;
    let too_large = !shrunk && tail.is_some_and(|t| t < SHRINK_BELOW * outer);
    if last_pass || !(too_small || too_large) {
        return if too_small {
            Domain::TooSmallAtLimit
        } else {
            Domain::Accept
        };
    }
    match (too_small, tail) {
        (true, _) => Domain::Grow(outer * 1.5),
        (false, Some(t)) => Domain::Shrink(t / TAIL_FRACTION),
        (false, None) => Domain::Accept,
    }
}

pub(super) fn not_converged(
    iterations: usize,
    residual: f64,
    load_error: f64,
    tol: &Tolerances,
) -> SolveError {
    SolveError::NotConverged {
        iterations,
        residual,
        tolerance: tol.residual,
        load_error,
        hint: Message::text("try a finer grid (")
            .n(Param::GridPoints)
            .t(") or more iterations (")
            .n(Param::MaxIterations)
            .t(")"),
    }
}

/// Initial outer radius (units of a_Hz): 1.6 times the larger of the correlation's a_L'
/// (Eq. 26, at least 1) and 1.1 times the radius that carries the load at the law's
/// pressure ceiling.
pub(super) fn initial_domain(law: &ScaledLaw, alpha: f64, tau: f64) -> f64 {
    let a_corr = correlations::macrocontact_radius_ratio(alpha, tau).max(1.0);
    let eta = law.ceiling;
    let a_sat = (2.0 / (3.0 * eta)).sqrt();
    1.6 * a_corr.max(1.1 * a_sat)
}

/// Initial state from the general profile (Eqs. 17, 19, 24, 26), capped at the law's
/// ceiling and widened to carry the load where the cap cuts it. Two candidates; the
/// geometric one is taken if its residual is small, else the one with the smaller merit:
///
/// * *geometric*: the profile's bulk deformation with the approach that balances the load
///   (good when the pressure is smooth, alpha >~ 0.1);
/// * *on the law*: inside the profile each separation is the one at which the law gives
///   the profile's pressure (so the load is balanced by Eq. 19), outside it is geometric,
///   and the approach is the mean offset (good near the Hertz limit, where the law is so
///   steep that a geometric start is far off in units of sigma).
pub(super) fn initial_state(
    grid: &Grid,
    law: &ScaledLaw,
    alpha: f64,
    tau: f64,
    s: f64,
) -> Option<State> {
    let p0 = correlations::max_pressure_ratio(alpha, tau).min(1.0);
    let a_l = correlations::macrocontact_radius_ratio(alpha, tau).max(1.0);
    let gamma = correlations::profile_exponent(p0, a_l).max(0.5);
    let ceiling = law.eval(law.y_min.max(-1e300)).0;
    let cap = if ceiling.is_finite() && ceiling > 0.0 {
        0.999 * ceiling
    } else {
        f64::INFINITY
    };
    let profile = |k: f64| -> Vec<f64> {
        grid.x
            .iter()
            .map(|&x| {
                let xi = x / (k * a_l);
                if xi < 1.0 {
                    (p0 * (1.0 - xi * xi).powf(gamma)).min(cap)
                } else {
                    0.0
                }
            })
            .collect()
    };
    // Where the ceiling cuts the profile (a saturated, fully plastic centre), widen it
    // until it carries the load again.
    let mut p = profile(1.0);
    if grid.load_error(&p) < -1e-3 {
        let (mut lo, mut hi) = (1.0, 2.0);
        while grid.load_error(&profile(hi)) < 0.0 && hi < 1e4 {
            lo = hi;
            hi *= 2.0;
        }
        // to 1e-6 of the width: a start, which Newton refines
        let (_, hi) = crate::roots::bisect(
            lo,
            hi,
            |mid| grid.load_error(&profile(mid)) < 0.0,
            crate::roots::Tol::Relative(1e-6),
            200,
        );
        p = profile(hi);
    }
    let mut w = vec![0.0; p.len()];
    grid.kernel.apply(&p, grid.c, &mut w);
    let base: Vec<f64> = w
        .iter()
        .zip(&grid.x)
        .map(|(w, x)| w + 0.5 * x * x)
        .collect();
    let u = balance_approach(grid, law, &base, s)?;
    let geometric = State {
        y: base.iter().map(|b| (b - u).max(law.y_min)).collect(),
        u,
    };
    let mut e_geo = Eval::default();
    newton::evaluate(grid, law, s, &geometric, &mut e_geo);
    if e_geo.residual < GOOD_START {
        return Some(geometric);
    }
    // On the law inside the profile, geometric outside; approach = mean offset.
    let inside: Vec<Option<f64>> = p
        .iter()
        .map(|&pi| (pi > 0.0).then(|| law.separation_for(pi, s)))
        .collect();
    let (sum, count) = inside
        .iter()
        .zip(&base)
        .filter_map(|(y, b)| y.map(|y| b - y))
        .fold((0.0, 0usize), |(s, c), d| (s + d, c + 1));
    if count == 0 {
        return Some(geometric);
    }
    let u_law = sum / count as f64;
    let on_law = State {
        y: inside
            .iter()
            .zip(&base)
            .map(|(y, b)| y.unwrap_or((b - u_law).max(law.y_min)))
            .collect(),
        u: u_law,
    };
    let mut e_law = Eval::default();
    newton::evaluate(grid, law, s, &on_law, &mut e_law);
    Some(if e_law.merit < e_geo.merit {
        on_law
    } else {
        geometric
    })
}

/// A geometric start with a residual below this (units of sqrt(2) sigma) is taken as is.
pub(super) const GOOD_START: f64 = 5.0;

/// The state on a new grid: linear interpolation of y; beyond the old domain the sphere
/// profile `y_last + (x^2 - x_last^2) / 2` (the bulk deformation varies slowly there).
pub(super) fn interpolate(old_x: &[f64], old: &State, new_x: &[f64]) -> State {
    let last = old_x.len() - 1;
    let y = new_x
        .iter()
        .map(|&x| {
            if x <= old_x[0] {
                old.y[0]
            } else if x >= old_x[last] {
                old.y[last] + 0.5 * (x * x - old_x[last] * old_x[last])
            } else {
                let k = old_x.partition_point(|&t| t <= x);
                let t = (x - old_x[k - 1]) / (old_x[k] - old_x[k - 1]);
                old.y[k - 1] + t * (old.y[k] - old.y[k - 1])
            }
        })
        .collect();
    State { y, u: old.u }
}

/// The start on the next nested grid `y_h + (y_h - y_2h) / 4`, from the states of the
/// last two grids interpolated on it (`start` holds `y_h`): the change of the discrete
/// solution from one grid to the next falls by `2^-p` at the discretisation's order
/// `p = 2` (Richardson). The fine grid's truncation error is what a start interpolated
/// from the coarse grid misses; near the Hertz limit the steep law turns it into a large
/// residual (alpha = 1e-4, 128 rings: 20 in units of lambda from `y_h`, 10 from the
/// extrapolation) and a poor chord Jacobian (6 chord steps, 4 from the extrapolation).
/// Separations stay above the law's lower limit `y_min`, as Newton's iterates do.
pub(super) fn extrapolate(start: &mut State, older: &State, y_min: f64) {
    for (y, o) in start.y.iter_mut().zip(&older.y) {
        *y = (*y + RICHARDSON * (*y - o)).max(y_min);
    }
    start.u += RICHARDSON * (start.u - older.u);
}

/// `2^-p` for the discretisation's order `p = 2`.
pub(super) const RICHARDSON: f64 = 0.25;

/// Central pressure `p(w(0) - u)`.
pub(super) fn centre_pressure(grid: &Grid, law: &ScaledLaw, st: &State) -> f64 {
    law.eval(centre_separation(&grid.x, &st.y).max(law.y_min)).0
}

/// The separation at `r = 0` extrapolated from the first three nodes, quadratic in `x^2`.
pub(super) fn centre_separation(x: &[f64], y: &[f64]) -> f64 {
    if x.len() < 3 {
        return y[0];
    }
    let t = [x[0] * x[0], x[1] * x[1], x[2] * x[2]];
    (0..3)
        .map(|i| {
            let basis: f64 = (0..3)
                .filter(|&j| j != i)
                .map(|j| (0.0 - t[j]) / (t[i] - t[j]))
                .product();
            y[i] * basis
        })
        .sum()
}

/// The outermost radius where the pressure falls through `level`: between the bracketing
/// nodes `k` (at or above) and `k + 1` (below), the root of the cubic through `ln p` at
/// nodes `k - 1 .. k + 2` (fourth-order, so that `a_L` is as accurate as the pressures
/// themselves on a coarse grid); linear interpolation of `ln p` where those four nodes
/// are not all in contact or the cubic is not monotone there, and linear in `p` if the
/// outer node is zero.
pub(super) fn crossing(x: &[f64], p: &[f64], level: f64) -> Option<f64> {
    let k = (0..p.len()).rev().find(|&i| p[i] >= level)?;
    if k + 1 >= p.len() {
        return None; // still above the level at the edge
    }
    let (p1, p2) = (p[k], p[k + 1]);
    if p2 <= 0.0 {
        let t = (p1 - level) / p1;
        return Some(x[k] + t.clamp(0.0, 1.0) * (x[k + 1] - x[k]));
    }
    let target = level.ln();
    let linear = {
        let t = (target - p1.ln()) / (p2.ln() - p1.ln());
        x[k] + t.clamp(0.0, 1.0) * (x[k + 1] - x[k])
    };
    if k == 0 || k + 2 >= p.len() || p[k - 1] <= 0.0 || p[k + 2] <= 0.0 {
        return Some(linear);
    }
    let xs = [x[k - 1], x[k], x[k + 1], x[k + 2]];
    let ys = [p[k - 1].ln(), p1.ln(), p2.ln(), p[k + 2].ln()];
    let cubic = |t: f64| -> f64 {
        (0..4)
            .map(|i| {
                let basis: f64 = (0..4)
                    .filter(|&j| j != i)
                    .map(|j| (t - xs[j]) / (xs[i] - xs[j]))
                    .product();
                ys[i] * basis
            })
            .sum()
    };
    // the cubic must fall monotonically through the level between the two nodes
    let (a, b) = (x[k], x[k + 1]);
    let samples: Vec<f64> = (0..=4)
        .map(|i| cubic(a + (b - a) * i as f64 / 4.0))
        .collect();
    if samples.windows(2).any(|w| w[1] > w[0]) {
        return Some(linear);
    }
    // false position (Illinois) on the bracket; the cubic falls, so on its negation
    let rise = |t: f64| -(cubic(t) - target);
    Some(crate::roots::illinois(
        rise,
        (a, rise(a)),
        (b, rise(b)),
        0.0,
        crate::roots::Tol::Relative(1e-14),
        60,
    ))
}
