//! Scalar root finding, once: bisection, false position (Illinois) and Newton's method with
//! a bisection guard, each on a bracket `[lo, hi]` that holds the root, plus a
//! golden-section minimiser. Every solver of a scalar equation in the library calls these
//! (the microhardness laws' peaks and inversions, the correlations' inverse, the rigid-plastic
//! start, the graded grid's edges, the load balance of the solver's start, the profile's
//! level crossing, the boundary elements' projection, the synthetic spectrum's cutoffs).
//!
//! ## The bracket and the side of the root
//!
//! A method is handed the bracket and a test that says on which side of a point `x` the
//! root lies (`true`: above `x`, so `x` becomes the new `lo`). Passing the side rather
//! than a sign convention lets a caller decide it from whatever it computes (`f(x) < 0`
//! for a rising `f`, `f(x) > 0` for a falling one, or `P(x) > target`) without rewriting
//! its function.
//!
//! ## Tolerances
//!
//! A [`Tol`] says when the bracket is narrow enough. It is tested after every update of the
//! bracket, with `x` the point just evaluated:
//!
//! | rule | narrow enough when | for |
//! |---|---|---|
//! | `Width(a)` | `hi - lo < a` | variables of order one (a dimensionless separation) |
//! | `Mixed(r)` | `hi - lo < r (1 + abs(x))` | relative for large `x`, absolute near zero |
//! | `Relative(r)` | `hi - lo <= r abs(hi)` | positive variables of any size |
//! | `Span(r, floor)` | `hi - lo <= r (abs(lo) + abs(hi) + floor)` | a floor for a bracket around zero |
//! | `Exhaust` | never: the method runs its whole iteration count | a fixed number of halvings, exact to the last bit |
//!
//! False position and Newton also stop when the residual `abs(f(x))` is at most their
//! `f_tol` (`0.0`: only an exact zero). Every method is bounded by its `max_iter`; when it
//! runs out it returns its best estimate (the bracket, its midpoint or the last iterate),
//! never loops on.
//!
//! These are the numerics' own floors (1e-12 to 1e-15 of the variable, far below the
//! models' accuracy targets); the accuracy a user asks for is met by the solvers above.

/// When a bracket is narrow enough (module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Tol {
    /// `hi - lo < a`.
    Width(f64),
    /// `hi - lo < r (1 + |x|)`, `x` the point just evaluated.
    Mixed(f64),
    /// `hi - lo <= r |hi|`.
    Relative(f64),
    /// `hi - lo <= r (|lo| + |hi| + floor)`.
    Span(f64, f64),
    /// Never: the whole iteration count runs.
    Exhaust,
}

impl Tol {
    /// Whether `[lo, hi]` is narrow enough, `x` the point just evaluated.
    #[inline]
    pub fn met(self, lo: f64, hi: f64, x: f64) -> bool {
        match self {
            Tol::Width(a) => hi - lo < a,
            Tol::Mixed(r) => hi - lo < r * (1.0 + x.abs()),
            Tol::Relative(r) => hi - lo <= r * hi.abs(),
            Tol::Span(r, floor) => hi - lo <= r * (hi.abs() + lo.abs() + floor),
            Tol::Exhaust => false,
        }
    }
}

/// Bisection: halves `[lo, hi]` until `tol` is met or `max_iter` halvings; returns the
/// bracket (its midpoint is the usual answer). `root_above(x)` says whether the root lies
/// above `x`; an error from it ends the search and is returned.
pub fn try_bisect<E>(
    mut lo: f64,
    mut hi: f64,
    mut root_above: impl FnMut(f64) -> Result<bool, E>,
    tol: Tol,
    max_iter: usize,
) -> Result<(f64, f64), E> {
    for _ in 0..max_iter {
        let mid = 0.5 * (lo + hi);
        if root_above(mid)? {
            lo = mid;
        } else {
            hi = mid;
        }
        if tol.met(lo, hi, mid) {
            break;
        }
    }
    Ok((lo, hi))
}

/// [`try_bisect`] with an infallible side test.
pub fn bisect(
    lo: f64,
    hi: f64,
    mut root_above: impl FnMut(f64) -> bool,
    tol: Tol,
    max_iter: usize,
) -> (f64, f64) {
    match try_bisect::<std::convert::Infallible>(lo, hi, |x| Ok(root_above(x)), tol, max_iter) {
        Ok(b) => b,
        Err(never) => match never {},
    }
}

/// The midpoint of a bracket.
#[inline]
pub fn midpoint((lo, hi): (f64, f64)) -> f64 {
    0.5 * (lo + hi)
}

/// False position with the Illinois modification, for a rising `f` with `f(lo) < 0 <
/// f(hi)` (pass `-f` for a falling one: negation is exact in floating point, so the
/// iterates are those of the falling function). The secant point replaces the end whose
/// residual has the same sign; an end kept twice in a row has its residual halved, which
/// makes the convergence superlinear where plain false position creeps. A secant point
/// outside the bracket (or not finite) is replaced by the midpoint.
///
/// Returns the point whose residual is at most `f_tol`; or, when `tol` is met after an
/// update, or after `max_iter` evaluations, the bracket's midpoint.
pub fn illinois(
    mut f: impl FnMut(f64) -> f64,
    (mut lo, mut f_lo): (f64, f64),
    (mut hi, mut f_hi): (f64, f64),
    f_tol: f64,
    tol: Tol,
    max_iter: usize,
) -> f64 {
    let mut side = 0;
    for _ in 0..max_iter {
        let mid = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
        let mid = if mid.is_finite() && mid > lo && mid < hi {
            mid
        } else {
            0.5 * (lo + hi)
        };
        let f_mid = f(mid);
        if f_mid.abs() <= f_tol {
            return mid;
        }
        if f_mid < 0.0 {
            lo = mid;
            f_lo = f_mid;
            if side == -1 {
                f_hi *= 0.5;
            }
            side = -1;
        } else {
            hi = mid;
            f_hi = f_mid;
            if side == 1 {
                f_lo *= 0.5;
            }
            side = 1;
        }
        if tol.met(lo, hi, mid) {
            break;
        }
    }
    0.5 * (lo + hi)
}

/// What a Newton evaluation at `x` gives: the residual (tested against `f_tol`), the step
/// (`x - step` is the Newton point: the caller forms `f / f'` in whatever way is accurate
/// for its function) and on which side of `x` the root lies.
#[derive(Debug, Clone, Copy)]
pub struct NewtonStep {
    /// The residual at `x`.
    pub residual: f64,
    /// `f(x) / f'(x)`.
    pub step: f64,
    /// Whether the root lies above `x`.
    pub root_above: bool,
}

/// Newton's method kept inside the bracket `[lo, hi]`: each evaluation narrows the bracket;
/// a Newton point outside it (or not finite) is replaced by the midpoint, so the method
/// converges wherever bisection would. Starts from `x` (inside the bracket); returns the
/// last point evaluated when its residual is at most `f_tol` or `tol` is met, or after
/// `max_iter` evaluations.
pub fn newton_bracketed(
    mut eval: impl FnMut(f64) -> NewtonStep,
    (mut lo, mut hi): (f64, f64),
    mut x: f64,
    f_tol: f64,
    tol: Tol,
    max_iter: usize,
) -> f64 {
    for _ in 0..max_iter {
        let s = eval(x);
        if s.root_above {
            lo = x;
        } else {
            hi = x;
        }
        if s.residual.abs() <= f_tol || tol.met(lo, hi, x) {
            break;
        }
        let newton = x - s.step;
        x = if newton.is_finite() && newton > lo && newton < hi {
            newton
        } else {
            0.5 * (lo + hi)
        };
    }
    x
}

/// Golden-section search for the minimum of a unimodal `f` on `[a, b]`, until `b - a <=
/// width`; returns the final interval. An error from `f` ends it and is returned.
pub fn try_golden_section<E>(
    mut a: f64,
    mut b: f64,
    mut f: impl FnMut(f64) -> Result<f64, E>,
    width: f64,
) -> Result<(f64, f64), E> {
    let g = (5f64.sqrt() - 1.0) / 2.0;
    let mut c = b - g * (b - a);
    let mut d = a + g * (b - a);
    let (mut fc, mut fd) = (f(c)?, f(d)?);
    // each step keeps 0.618 of the interval: bounded by ln(width / (b - a)) / ln 0.618
    while (b - a) > width {
        if fc < fd {
            b = d;
            d = c;
            fd = fc;
            c = b - g * (b - a);
            fc = f(c)?;
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + g * (b - a);
            fd = f(d)?;
        }
    }
    Ok((a, b))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bisection_finds_sqrt2_to_its_tolerance() {
        let (lo, hi) = bisect(1.0, 2.0, |x| x * x < 2.0, Tol::Width(1e-14), 200);
        assert!(hi - lo < 1e-14);
        assert!((midpoint((lo, hi)) - 2f64.sqrt()).abs() < 1e-14);
        // exhausting 60 halvings leaves the bracket at the last bit
        let (lo, hi) = bisect(1.0, 2.0, |x| x * x < 2.0, Tol::Exhaust, 60);
        assert!(hi - lo <= f64::EPSILON * 2.0);
    }

    #[test]
    fn bisection_passes_errors_through() {
        let r: Result<_, &str> = try_bisect(
            0.0,
            1.0,
            |x| if x < 0.3 { Err("no") } else { Ok(false) },
            Tol::Width(1e-12),
            100,
        );
        assert_eq!(r, Err("no"));
    }

    #[test]
    fn tolerances_mean_what_the_table_says() {
        assert!(Tol::Width(0.1).met(1.0, 1.05, 1.0));
        assert!(!Tol::Width(0.1).met(1.0, 1.2, 1.0));
        assert!(Tol::Mixed(0.1).met(10.0, 10.5, 10.0)); // 0.5 < 0.1 * 11
        assert!(Tol::Relative(0.1).met(9.0, 10.0, 9.5)); // 1 <= 0.1 * 10
        assert!(Tol::Span(0.1, 1.0).met(-0.05, 0.05, 0.0)); // 0.1 <= 0.1 * 1.1
        assert!(!Tol::Exhaust.met(0.0, 0.0, 0.0));
    }

    #[test]
    fn illinois_converges_superlinearly_on_a_rising_and_a_falling_function() {
        let mut n = 0;
        let f = |x: f64| x.powi(3) - 2.0;
        let x = illinois(
            |x| {
                n += 1;
                f(x)
            },
            (0.0, f(0.0)),
            (2.0, f(2.0)),
            0.0,
            Tol::Relative(1e-15),
            100,
        );
        assert!((x - 2f64.cbrt()).abs() < 1e-14, "{x}");
        assert!(n < 20, "{n} evaluations"); // bisection would take ~50
                                            // the falling function through its negation gives the same point
        let g = |x: f64| 2.0 - x.powi(3);
        let y = illinois(
            |x| -g(x),
            (0.0, -g(0.0)),
            (2.0, -g(2.0)),
            0.0,
            Tol::Relative(1e-15),
            100,
        );
        assert_eq!(x.to_bits(), y.to_bits()); // the same iterates, bit for bit
    }

    #[test]
    fn guarded_newton_converges_where_plain_newton_overshoots() {
        // atan: Newton from x = 2 diverges; inside the bracket it converges to 0
        let x = newton_bracketed(
            |x| NewtonStep {
                residual: x.atan(),
                step: x.atan() * (1.0 + x * x),
                root_above: x.atan() < 0.0,
            },
            (-3.0, 5.0),
            2.0,
            0.0,
            Tol::Mixed(1e-15),
            200,
        );
        assert!(x.abs() < 1e-14, "{x}");
    }

    #[test]
    fn golden_section_finds_a_parabolas_minimum() {
        let (a, b) = try_golden_section::<()>(-1.0, 3.0, |x| Ok((x - 0.7).powi(2)), 1e-9).unwrap();
        assert!(b - a <= 1e-9);
        assert!((0.5 * (a + b) - 0.7).abs() < 1e-9);
    }
}
