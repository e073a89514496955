//! Tensor Chebyshev interpolants of a vector-valued function over a box, built by
//! doubling the degree until the interpolant's own error, measured against the function,
//! is within a tolerance: what makes a sampler's thousands of evaluations of an expensive
//! smooth model nearly free (a calibration's posterior; `docs/calibration.md`).
//!
//! **Nodes.** Chebyshev-Lobatto points `t_k = cos(pi k / n)`, `k = 0..=n`, in each
//! dimension, mapped to the box; the tensor grid has `(n + 1)^d` nodes. They are nested:
//! the nodes of degree `n` are the even-indexed ones of degree `2n`, so doubling reuses
//! every value.
//!
//! **Coefficients.** The interpolant `p(t) = sum_m c_m prod_j T_{m_j}(t_j)` through the
//! grid's values, by the discrete cosine transform (type I) along each dimension in turn
//! (Trefethen, *Approximation Theory and Approximation Practice*, ch. 3: `c_m = (2/n)
//! sum''_k v_k cos(pi m k / n)`, the end terms halved, `c_0` and `c_n` halved).
//!
//! **Error.** When degree `n` has been built, the function is evaluated at the new nodes
//! of degree `2n` (those with an odd index in some dimension), where the degree-`n`
//! interpolant was not fitted: its largest difference there is the check of degree `n`.
//! Once that is within the tolerance, the degree-`2n` interpolant (through every value,
//! at least as good) is kept and checked once more at points of a low-discrepancy
//! sequence (Roberts' `R_d`) inside the box that are no node of either grid: the error
//! reported is the larger of the two checks. A function that fails anywhere (`None`), or
//! that no degree up to the limit brings within the tolerance, gives no interpolant.

use rayon::prelude::*;
use schemars::JsonSchema;
use serde::Serialize;

/// An interpolant of `outputs` values over the box `lo..hi` (`d` dimensions).
#[derive(Debug, Clone)]
pub struct Interpolant {
    lo: Vec<f64>,
    hi: Vec<f64>,
    degree: usize,
    outputs: usize,
    /// `coef[o * (n + 1)^d + flat(m)]`, the last dimension fastest.
    coef: Vec<f64>,
}

/// How an interpolant was built and how well it does, as reported.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct Build {
    /// Degree in each dimension of the interpolant kept.
    pub degree: usize,
    /// Evaluations of the function (nodes and checks).
    pub evaluations: usize,
    /// The largest difference from the function at the checks (the nodes of the next
    /// degree and the low-discrepancy points), in the function's units.
    pub max_error: f64,
    /// The tolerance it was held to.
    pub tolerance: f64,
}

/// Why no interpolant was built.
#[derive(Debug, Clone, PartialEq)]
pub enum Failed {
    /// The function had no value at this point.
    NoValue(Vec<f64>),
    /// The last degree tried was this far from the function (above the tolerance).
    NotConverged {
        /// The degree checked last.
        degree: usize,
        /// Its largest difference from the function at the checks.
        error: f64,
    },
    /// The first grid alone would need more nodes than allowed.
    TooManyNodes(usize),
}

/// The Lobatto nodes of degree `n` on `[-1, 1]`, from 1 down to -1.
fn nodes(n: usize) -> Vec<f64> {
    (0..=n)
        .map(|k| {
            if 2 * k == n {
                0.0
            } else {
                (std::f64::consts::PI * k as f64 / n as f64).cos()
            }
        })
        .collect()
}

/// The multi-index of `flat` on a grid of `side` points in `d` dimensions (the last
/// fastest).
fn index(mut flat: usize, side: usize, d: usize) -> Vec<usize> {
    let mut out = vec![0; d];
    for j in (0..d).rev() {
        out[j] = flat % side;
        flat /= side;
    }
    out
}

impl Interpolant {
    /// The box's point of the grid node `k` (a multi-index) of degree `n`.
    fn node(lo: &[f64], hi: &[f64], t: &[f64], k: &[usize]) -> Vec<f64> {
        k.iter()
            .enumerate()
            .map(|(j, &kj)| lo[j] + 0.5 * (t[kj] + 1.0) * (hi[j] - lo[j]))
            .collect()
    }

    /// The interpolant of degree `n` through `values[flat(k)]` (each `outputs` long).
    fn through(lo: &[f64], hi: &[f64], n: usize, outputs: usize, values: &[Vec<f64>]) -> Self {
        let d = lo.len();
        let side = n + 1;
        let total = side.pow(d as u32);
        let mut coef = vec![0.0; outputs * total];
        for (f, v) in values.iter().enumerate() {
            for o in 0..outputs {
                coef[o * total + f] = v[o];
            }
        }
        // the DCT-I along each dimension in turn
        let cos: Vec<f64> = (0..side * side)
            .map(|i| {
                let (m, k) = (i / side, i % side);
                (std::f64::consts::PI * ((m * k) % (2 * n)) as f64 / n as f64).cos()
            })
            .collect();
        let mut line = vec![0.0; side];
        for o in 0..outputs {
            let block = &mut coef[o * total..(o + 1) * total];
            for j in 0..d {
                let stride = side.pow((d - 1 - j) as u32);
                for start in 0..total {
                    // each line along dimension j once: from its index-0 point
                    if (start / stride) % side != 0 {
                        continue;
                    }
                    for (k, l) in line.iter_mut().enumerate() {
                        *l = block[start + k * stride];
                    }
                    for m in 0..side {
                        let mut s = 0.0;
                        for (k, l) in line.iter().enumerate() {
                            let w = if k == 0 || k == n { 0.5 } else { 1.0 };
                            s += w * l * cos[m * side + k];
                        }
                        let w = if m == 0 || m == n { 0.5 } else { 1.0 };
                        block[start + m * stride] = w * 2.0 / n as f64 * s;
                    }
                }
            }
        }
        Self {
            lo: lo.to_vec(),
            hi: hi.to_vec(),
            degree: n,
            outputs,
            coef,
        }
    }

    /// Whether `x` lies in the box.
    pub fn contains(&self, x: &[f64]) -> bool {
        x.iter()
            .zip(self.lo.iter().zip(&self.hi))
            .all(|(v, (l, h))| v >= l && v <= h)
    }

    /// The interpolant's values at `x` (in the box).
    pub fn eval(&self, x: &[f64]) -> Vec<f64> {
        let d = self.lo.len();
        let side = self.degree + 1;
        let total = side.pow(d as u32);
        // T_0..T_n at each coordinate, by the recurrence
        let t: Vec<Vec<f64>> = (0..d)
            .map(|j| {
                let s =
                    (2.0 * (x[j] - self.lo[j]) / (self.hi[j] - self.lo[j]) - 1.0).clamp(-1.0, 1.0);
                let mut v = vec![1.0; side];
                if side > 1 {
                    v[1] = s;
                }
                for m in 2..side {
                    v[m] = 2.0 * s * v[m - 1] - v[m - 2];
                }
                v
            })
            .collect();
        (0..self.outputs)
            .map(|o| {
                // contract the last dimension first
                let mut cur: Vec<f64> = self.coef[o * total..(o + 1) * total].to_vec();
                for j in (0..d).rev() {
                    cur = cur
                        .chunks(side)
                        .map(|c| c.iter().zip(&t[j]).map(|(a, b)| a * b).sum())
                        .collect();
                }
                cur[0]
            })
            .collect()
    }

    /// Builds the interpolant of `f` (`outputs` values at a point) over `lo..hi`, from
    /// degree `start` doubling to at most `max_degree` and `max_nodes` nodes, its error
    /// held to `tolerance` (see the module's notes). `f` is evaluated on the pool's
    /// threads.
    #[allow(clippy::too_many_arguments)]
    pub fn build(
        lo: &[f64],
        hi: &[f64],
        outputs: usize,
        f: &(dyn Fn(&[f64]) -> Option<Vec<f64>> + Sync),
        tolerance: f64,
        start: usize,
        max_degree: usize,
        max_nodes: usize,
    ) -> Result<(Self, Build), Failed> {
        let d = lo.len();
        let grid = |n: usize| (n + 1).checked_pow(d as u32).unwrap_or(usize::MAX);
        if grid(start) > max_nodes {
            return Err(Failed::TooManyNodes(grid(start)));
        }
        let evaluate = |points: &[Vec<f64>]| -> Result<Vec<Vec<f64>>, Failed> {
            points
                .par_iter()
                .map(|x| f(x).ok_or_else(|| Failed::NoValue(x.clone())))
                .collect()
        };
        let mut n = start;
        let t = nodes(n);
        let mut last_error = f64::INFINITY;
        let points: Vec<Vec<f64>> = (0..grid(n))
            .map(|k| Self::node(lo, hi, &t, &index(k, n + 1, d)))
            .collect();
        let mut values = evaluate(&points)?;
        let mut evaluations = values.len();
        loop {
            let p = Self::through(lo, hi, n, outputs, &values);
            let m = 2 * n;
            if m > max_degree || grid(m) > max_nodes {
                return Err(Failed::NotConverged {
                    degree: n / 2,
                    error: last_error,
                });
            }
            // the next grid: the old values at its even nodes, the function at the rest
            let tm = nodes(m);
            let side = m + 1;
            let fresh: Vec<usize> = (0..grid(m))
                .filter(|&k| index(k, side, d).iter().any(|i| i % 2 == 1))
                .collect();
            let fresh_points: Vec<Vec<f64>> = fresh
                .iter()
                .map(|&k| Self::node(lo, hi, &tm, &index(k, side, d)))
                .collect();
            let fresh_values = evaluate(&fresh_points)?;
            evaluations += fresh_values.len();
            let error = p.worst(&fresh_points, &fresh_values);
            let mut next: Vec<Option<Vec<f64>>> = vec![None; grid(m)];
            for (k, v) in fresh.iter().zip(fresh_values) {
                next[*k] = Some(v);
            }
            for (k, v) in values.into_iter().enumerate() {
                let coarse = index(k, n + 1, d);
                let flat = coarse.iter().fold(0, |acc, i| acc * side + 2 * i);
                next[flat] = Some(v);
            }
            values = next.into_iter().map(|v| v.unwrap_or_default()).collect();
            n = m;
            last_error = error;
            if error <= tolerance {
                let q = Self::through(lo, hi, n, outputs, &values);
                // the kept interpolant against the function between the nodes
                let checks = roberts(d, check_points(d))
                    .into_iter()
                    .map(|u| {
                        u.iter()
                            .enumerate()
                            .map(|(j, s)| lo[j] + s * (hi[j] - lo[j]))
                            .collect::<Vec<f64>>()
                    })
                    .collect::<Vec<_>>();
                let check_values = evaluate(&checks)?;
                evaluations += check_values.len();
                let kept = q.worst(&checks, &check_values);
                let max_error = error.max(kept);
                if kept > tolerance {
                    return Err(Failed::NotConverged {
                        degree: n,
                        error: kept,
                    });
                }
                return Ok((
                    q,
                    Build {
                        degree: n,
                        evaluations,
                        max_error,
                        tolerance,
                    },
                ));
            }
        }
    }
}

impl Interpolant {
    /// The largest difference from `values` (the function's, at `points`) over every
    /// output.
    fn worst(&self, points: &[Vec<f64>], values: &[Vec<f64>]) -> f64 {
        points
            .iter()
            .zip(values)
            .map(|(x, v)| max_difference(&self.eval(x), v))
            .fold(0.0, f64::max)
    }
}

fn max_difference(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// The low-discrepancy checks of a kept interpolant in `d` dimensions.
pub fn check_points(d: usize) -> usize {
    8 * d.max(1) + 8
}

/// `count` points of Roberts' `R_d` sequence in the unit cube (`frac(0.5 + i alpha)`,
/// `alpha_j = phi_d^-(j+1)` with `phi_d` the root of `x^(d+1) = x + 1`), from `i = 1`.
fn roberts(d: usize, count: usize) -> Vec<Vec<f64>> {
    let d = d.max(1);
    let mut phi = 2.0f64;
    for _ in 0..60 {
        phi = (1.0 + phi).powf(1.0 / (d as f64 + 1.0));
    }
    let alpha: Vec<f64> = (1..=d).map(|j| phi.powi(-(j as i32))).collect();
    (1..=count)
        .map(|i| alpha.iter().map(|a| (0.5 + i as f64 * a).fract()).collect())
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A polynomial of degree 3 in each dimension is reproduced exactly by degree 4 and
    /// passes its check at once.
    #[test]
    fn a_polynomial_is_its_own_interpolant() {
        let f = |x: &[f64]| Some(vec![x[0].powi(3) - 2.0 * x[0] * x[1] + x[1].powi(2), x[0]]);
        let (p, b) =
            Interpolant::build(&[-1.0, 2.0], &[3.0, 5.0], 2, &f, 1e-10, 4, 64, 10_000).unwrap();
        assert!(b.max_error < 1e-10, "{b:?}");
        assert_eq!(b.degree, 8);
        for x in [[0.3, 2.2], [2.9, 4.9], [-1.0, 5.0]] {
            let v = p.eval(&x);
            let w = f(&x).unwrap();
            assert!(
                (v[0] - w[0]).abs() < 1e-11 && (v[1] - w[1]).abs() < 1e-12,
                "{v:?} {w:?}"
            );
        }
    }

    /// A smooth function of three inputs: the error reported bounds the error found at
    /// points of an independent pseudo-random sequence, and is within the tolerance.
    #[test]
    fn the_reported_error_bounds_the_error_between_the_nodes() {
        let f = |x: &[f64]| {
            Some(vec![
                (x[0] * x[1]).exp() / (1.0 + x[2] * x[2]),
                (x[0] + x[2]).sin(),
            ])
        };
        let (lo, hi) = ([0.0, -0.5, 0.0], [1.0, 0.5, 2.0]);
        let (p, b) = Interpolant::build(&lo, &hi, 2, &f, 1e-6, 4, 32, 50_000).unwrap();
        assert!(b.max_error <= 1e-6);
        let mut s = 12345u64;
        let mut worst: f64 = 0.0;
        for _ in 0..2000 {
            let x: Vec<f64> = (0..3)
                .map(|j| {
                    s = s
                        .wrapping_mul(6364136223846793005)
                        .wrapping_add(1442695040888963407);
                    lo[j] + (s >> 11) as f64 / (1u64 << 53) as f64 * (hi[j] - lo[j])
                })
                .collect();
            worst = worst.max(max_difference(&p.eval(&x), &f(&x).unwrap()));
        }
        // the checks see the error of degree n at the next nodes; the kept degree 2n is
        // better: the error anywhere stays within the tolerance
        assert!(worst <= 1e-6, "{worst} vs {b:?}");
    }

    /// A function with a kink (no smooth interpolant) or without a value somewhere gives
    /// no interpolant.
    #[test]
    fn a_kink_or_a_missing_value_gives_none() {
        let kink = |x: &[f64]| Some(vec![(x[0] - 0.3).abs()]);
        assert!(matches!(
            Interpolant::build(&[0.0], &[1.0], 1, &kink, 1e-8, 4, 64, 1000),
            Err(Failed::NotConverged { .. })
        ));
        let hole = |x: &[f64]| if x[0] > 0.9 { None } else { Some(vec![x[0]]) };
        assert!(matches!(
            Interpolant::build(&[0.0], &[1.0], 1, &hole, 1e-8, 4, 64, 1000),
            Err(Failed::NoValue(_))
        ));
        let f = |x: &[f64]| Some(vec![x[0]]);
        assert!(matches!(
            Interpolant::build(&[0.0; 4], &[1.0; 4], 1, &f, 1e-8, 8, 64, 1000),
            Err(Failed::TooManyNodes(6561))
        ));
    }
}
