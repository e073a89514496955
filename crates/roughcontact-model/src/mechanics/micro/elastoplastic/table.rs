//! The summit laws integrated over Gaussian summit heights, tabulated once per law as
//! Chebyshev expansions (the quadrature and the cache of the module's description).

use std::f64::consts::PI;
use std::sync::{Arc, Mutex, OnceLock};

use super::summit::*;

/// Tabulated range of `h = Y / sigma`.
pub(super) const H_MIN: f64 = -10.0;
pub(super) const H_MAX: f64 = 12.0;
pub(super) const PIECES: usize = 22;
pub(super) const DEGREE: usize = 13;
/// Quadrature in `u`: Gauss-Legendre nodes per panel, the widest panel and the reach of
/// the height density beyond its peak (in `sigma`).
pub(super) const GL_NODES: usize = 10;
pub(super) const PANEL: f64 = 0.5;
pub(super) const REACH: f64 = 10.0;
/// Tables kept for the process.
pub(super) const CACHE: usize = 64;

/// Gauss-Legendre nodes and weights on [-1, 1].
pub(super) fn gauss_legendre() -> &'static ([f64; GL_NODES], [f64; GL_NODES]) {
    static GL: OnceLock<([f64; GL_NODES], [f64; GL_NODES])> = OnceLock::new();
    GL.get_or_init(|| {
        let n = GL_NODES;
        let mut x = [0.0; GL_NODES];
        let mut w = [0.0; GL_NODES];
        for i in 0..n {
            // Newton on P_n from Chebyshev's guess
            let mut z = (PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
            for _ in 0..100 {
                let (mut p0, mut p1) = (1.0, z);
                for k in 2..=n {
                    let p2 = ((2 * k - 1) as f64 * z * p1 - (k - 1) as f64 * p0) / k as f64;
                    p0 = p1;
                    p1 = p2;
                }
                let dp = n as f64 * (z * p1 - p0) / (z * z - 1.0);
                let dz = p1 / dp;
                z -= dz;
                if dz.abs() < 1e-16 {
                    let (mut p0, mut p1) = (1.0, z);
                    for k in 2..=n {
                        let p2 = ((2 * k - 1) as f64 * z * p1 - (k - 1) as f64 * p0) / k as f64;
                        p0 = p1;
                        p1 = p2;
                    }
                    let dp = n as f64 * (z * p1 - p0) / (z * z - 1.0);
                    w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
                    break;
                }
            }
            x[i] = z;
        }
        (x, w)
    })
}

/// The summit law on quadrature nodes in `u` (interference over sigma): node, weight,
/// `f(u/k)`, `a(u/k)`.
#[derive(Debug)]
pub(super) struct Nodes {
    pub(super) u: Vec<f64>,
    pub(super) weight: Vec<f64>,
    pub(super) load: Vec<f64>,
    pub(super) area: Vec<f64>,
}

impl Nodes {
    /// Nodes covering `[0, top]`, a panel boundary at each of the fit's breaks (the
    /// elastic limit, where the load jumps, ...), the first panel in `u = t^2`.
    pub(super) fn new(k: f64, shape: &Shape, top: f64) -> Self {
        let (gx, gw) = gauss_legendre();
        let elastic = shape.fit.elastic_limit() * k;
        let mut edges = vec![0.0];
        let first = elastic.min(PANEL).min(top);
        edges.push(first);
        let mut at = first;
        let stops: Vec<f64> = shape
            .fit
            .breaks()
            .iter()
            .map(|w| (w * k).min(top))
            .chain([top])
            .collect();
        for stop in stops {
            if stop <= at {
                continue;
            }
            // beyond the elastic limit the fit has powers of w (w^(5/12), ...) that are
            // not smooth on the scale of w itself: panels growing from the limit's size
            if at > 0.0 && at < PANEL {
                while at < PANEL.min(stop) {
                    let next = (2.0 * at).min(PANEL).min(stop);
                    edges.push(next);
                    at = next;
                }
                if stop <= at {
                    continue;
                }
            }
            let pieces = ((stop - at) / PANEL).ceil().max(1.0) as usize;
            let width = (stop - at) / pieces as f64;
            for i in 1..=pieces {
                edges.push(if i == pieces {
                    stop
                } else {
                    at + i as f64 * width
                });
            }
            at = stop;
        }
        let mut out = Nodes {
            u: Vec::new(),
            weight: Vec::new(),
            load: Vec::new(),
            area: Vec::new(),
        };
        for (i, pair) in edges.windows(2).enumerate() {
            let (lo, hi) = (pair[0], pair[1]);
            if hi <= lo {
                continue;
            }
            for (x, w) in gx.iter().zip(gw) {
                let (u, weight) = if i == 0 {
                    // u = t^2, t in [0, sqrt(hi)]
                    let s = hi.sqrt();
                    let t = 0.5 * s * (x + 1.0);
                    (t * t, 0.5 * s * w * 2.0 * t)
                } else {
                    (0.5 * (lo + hi) + 0.5 * (hi - lo) * x, 0.5 * (hi - lo) * w)
                };
                out.u.push(u);
                out.weight.push(weight);
                out.load.push(load_ratio(u / k, shape));
                out.area.push(area_ratio(u / k, shape));
            }
        }
        out
    }

    /// `G_a = int sqrt(a(u/k)) phi(u + h) du` at `h` (in the first entry): the spots'
    /// radii, `a_1 = sqrt(beta omega_c a(w))`.
    pub(super) fn radius_integral(&self, h: f64) -> [f64; 3] {
        let mut g = 0.0;
        for i in 0..self.u.len() {
            g += self.weight[i] * phi(self.u[i] + h) * self.area[i].sqrt();
        }
        [g, 1.0, 1.0]
    }

    /// `G_P` by regime at `h` (a panel boundary at each regime's limit: each node is in
    /// one regime).
    pub(super) fn regime_integrals(&self, h: f64, k: f64, fit: Fit) -> [f64; 3] {
        let mut g = [0.0; 3];
        for i in 0..self.u.len() {
            let w = self.u[i] / k;
            let regime = if w <= fit.elastic_limit() {
                0
            } else if w <= FULLY_PLASTIC {
                1
            } else {
                2
            };
            g[regime] += self.weight[i] * phi(self.u[i] + h) * self.load[i];
        }
        g
    }

    /// `(G_P, G_D, G_A)` at `h`.
    pub(super) fn integrals(&self, h: f64) -> [f64; 3] {
        let mut g = [0.0; 3];
        for i in 0..self.u.len() {
            let s = self.u[i] + h;
            let d = self.weight[i] * phi(s);
            g[0] += d * self.load[i];
            g[1] += d * self.load[i] * s;
            g[2] += d * self.area[i];
        }
        g
    }
}

/// Chebyshev pieces of `ln G_P`, `ln G_D`, `ln G_A` on `[H_MIN, H_MAX]`, and the nodes
/// for the direct sums below it.
#[derive(Debug)]
pub(super) struct Table {
    pub(super) coefficients: Vec<[[f64; DEGREE + 1]; 3]>,
    /// The same of `G_P` by regime, built on the first call for the regimes.
    pub(super) regimes: OnceLock<Vec<[[f64; DEGREE + 1]; 3]>>,
    /// The same of the spots' radii (`G_a`), built on the first call for a conductance.
    pub(super) radii: OnceLock<Vec<[[f64; DEGREE + 1]; 3]>>,
    pub(super) nodes: Nodes,
    pub(super) k: f64,
    pub(super) shape: Shape,
}

/// Chebyshev pieces of `ln g(h)` (three functions) on `[H_MIN, H_MAX]`.
pub(super) fn chebyshev(g: impl Fn(f64) -> [f64; 3]) -> Vec<[[f64; DEGREE + 1]; 3]> {
    let width = (H_MAX - H_MIN) / PIECES as f64;
    let m = DEGREE + 1;
    (0..PIECES)
        .map(|piece| {
            let (lo, hi) = (
                H_MIN + piece as f64 * width,
                H_MIN + (piece + 1) as f64 * width,
            );
            let values: Vec<[f64; 3]> = (0..m)
                .map(|j| {
                    let x = (PI * (j as f64 + 0.5) / m as f64).cos();
                    g(0.5 * (lo + hi) + 0.5 * (hi - lo) * x).map(|v| v.max(f64::MIN_POSITIVE).ln())
                })
                .collect();
            let mut c3 = [[0.0; DEGREE + 1]; 3];
            for (which, c) in c3.iter_mut().enumerate() {
                for (i, ci) in c.iter_mut().enumerate() {
                    let s: f64 = (0..m)
                        .map(|j| {
                            values[j][which] * (PI * i as f64 * (j as f64 + 0.5) / m as f64).cos()
                        })
                        .sum();
                    *ci = 2.0 * s / m as f64;
                }
                c[0] *= 0.5;
            }
            c3
        })
        .collect()
}

/// The three functions of `coefficients` at `h` in `[H_MIN, H_MAX]`.
pub(super) fn evaluate(coefficients: &[[[f64; DEGREE + 1]; 3]], h: f64) -> [f64; 3] {
    evaluate_only(coefficients, h, [true; 3])
}

/// Those of the functions that `which` names (the others 0).
pub(super) fn evaluate_only(
    coefficients: &[[[f64; DEGREE + 1]; 3]],
    h: f64,
    which: [bool; 3],
) -> [f64; 3] {
    let width = (H_MAX - H_MIN) / PIECES as f64;
    let piece = (((h - H_MIN) / width) as usize).min(PIECES - 1);
    let lo = H_MIN + piece as f64 * width;
    let x = 2.0 * (h - lo) / width - 1.0;
    let mut i = 0;
    coefficients[piece].map(|c| {
        i += 1;
        if !which[i - 1] {
            return 0.0;
        }
        let (mut b1, mut b2) = (0.0, 0.0);
        for &ci in c.iter().skip(1).rev() {
            let b0 = 2.0 * x * b1 - b2 + ci;
            b2 = b1;
            b1 = b0;
        }
        (x * b1 - b2 + c[0]).exp()
    })
}

/// `G_P` and `G_D` at `h` in `[H_MIN, H_MAX]` (the pressure's pair): the two Clenshaw
/// recurrences side by side in one loop.
pub(super) fn evaluate_pair(coefficients: &[[[f64; DEGREE + 1]; 3]], h: f64) -> (f64, f64) {
    let width = (H_MAX - H_MIN) / PIECES as f64;
    let piece = (((h - H_MIN) / width) as usize).min(PIECES - 1);
    let lo = H_MIN + piece as f64 * width;
    let x = 2.0 * (h - lo) / width - 1.0;
    let [p, d, _] = &coefficients[piece];
    let two_x = 2.0 * x;
    let (mut p1, mut p2, mut d1, mut d2) = (0.0, 0.0, 0.0, 0.0);
    for i in (1..=DEGREE).rev() {
        let p0 = two_x * p1 - p2 + p[i];
        let d0 = two_x * d1 - d2 + d[i];
        p2 = p1;
        p1 = p0;
        d2 = d1;
        d1 = d0;
    }
    ((x * p1 - p2 + p[0]).exp(), (x * d1 - d2 + d[0]).exp())
}

impl Table {
    pub(super) fn build(k: f64, shape: Shape) -> Self {
        let nodes = Nodes::new(k, &shape, -H_MIN + REACH);
        Self {
            coefficients: chebyshev(|h| nodes.integrals(h)),
            regimes: OnceLock::new(),
            radii: OnceLock::new(),
            nodes,
            k,
            shape,
        }
    }

    pub(super) fn integrals(&self, h: f64) -> [f64; 3] {
        self.integrals_only(h, [true; 3])
    }

    /// `(G_P, G_D)` at `h` (the pressure and its derivative).
    pub(super) fn pressure_pair(&self, h: f64) -> (f64, f64) {
        if h > H_MAX {
            return (0.0, 0.0);
        }
        if h < H_MIN {
            let [gp, gd, _] = deep_integrals(h, self.k, &self.shape);
            return (gp, gd);
        }
        evaluate_pair(&self.coefficients, h)
    }

    /// Those of `(G_P, G_D, G_A)` that `which` names (the pressure needs two).
    pub(super) fn integrals_only(&self, h: f64, which: [bool; 3]) -> [f64; 3] {
        if h > H_MAX {
            return [0.0; 3];
        }
        if h < H_MIN {
            return deep_integrals(h, self.k, &self.shape);
        }
        evaluate_only(&self.coefficients, h, which)
    }

    /// `G_a` at `h` (zero above the table; below it, the spots are those of a summit at
    /// the mean interference, a conductance that the alleviation factor, near zero there,
    /// makes immaterial: evaluated directly all the same).
    pub(super) fn radius_integral(&self, h: f64) -> f64 {
        if h > H_MAX {
            return 0.0;
        }
        if h < H_MIN {
            return deep_radius_integral(h, self.k, &self.shape);
        }
        let coefficients = self
            .radii
            .get_or_init(|| chebyshev(|h| self.nodes.radius_integral(h)));
        evaluate_only(coefficients, h, [true, false, false])[0]
    }

    /// `G_P` by regime at `h` (zero above the table).
    pub(super) fn regime_integrals(&self, h: f64) -> [f64; 3] {
        if h > H_MAX {
            return [0.0; 3];
        }
        if h < H_MIN {
            return regime_integrals(h, self.k, &self.shape);
        }
        let coefficients = self
            .regimes
            .get_or_init(|| chebyshev(|h| self.nodes.regime_integrals(h, self.k, self.shape.fit)));
        evaluate(coefficients, h)
    }
}

/// `(G_P, G_D, G_A)` below the table (`h < H_MIN`: every summit within reach of the
/// height density is in contact): Gauss-Legendre in the summit height `v = u + h` over
/// `[-REACH, REACH]`, a panel boundary where a summit reaches the elastic limit, the law
/// evaluated at each node (a fixed cost, whatever `h`).
pub(super) fn deep_integrals(h: f64, k: f64, shape: &Shape) -> [f64; 3] {
    let (gx, gw) = gauss_legendre();
    let mut edges: Vec<f64> = (0..=((2.0 * REACH / PANEL) as usize))
        .map(|i| -REACH + i as f64 * PANEL)
        .collect();
    for w in shape.fit.breaks() {
        let limit = h + w * k;
        if limit > -REACH && limit < REACH {
            edges.push(limit);
        }
    }
    edges.sort_by(f64::total_cmp);
    let mut g = [0.0; 3];
    for pair in edges.windows(2).filter(|p| p[1] > p[0]) {
        let (lo, hi) = (pair[0], pair[1]);
        for (x, w) in gx.iter().zip(gw) {
            let v = 0.5 * (lo + hi) + 0.5 * (hi - lo) * x;
            let d = 0.5 * (hi - lo) * w * phi(v);
            let u = v - h;
            let f = load_ratio(u / k, shape);
            g[0] += d * f;
            g[1] += d * f * v;
            g[2] += d * area_ratio(u / k, shape);
        }
    }
    g
}

/// `G_a` below the table: Gauss-Legendre in the summit height over `[-REACH, REACH]`.
pub(super) fn deep_radius_integral(h: f64, k: f64, shape: &Shape) -> f64 {
    let (gx, gw) = gauss_legendre();
    let mut g = 0.0;
    for i in 0..((2.0 * REACH / PANEL) as usize) {
        let (lo, hi) = (-REACH + i as f64 * PANEL, -REACH + (i + 1) as f64 * PANEL);
        for (x, w) in gx.iter().zip(gw) {
            let v = 0.5 * (lo + hi) + 0.5 * (hi - lo) * x;
            g += 0.5 * (hi - lo) * w * phi(v) * area_ratio((v - h) / k, shape).sqrt();
        }
    }
    g
}

/// `G_P` by regime (elastic, elastic-plastic, fully plastic) at `h`: Gauss-Legendre in
/// the summit height `v = u + h` over `[-REACH, REACH]`, panel boundaries where a summit
/// touches (`u = 0`) and where it reaches each regime's limit.
pub(super) fn regime_integrals(h: f64, k: f64, shape: &Shape) -> [f64; 3] {
    let (gx, gw) = gauss_legendre();
    let mut edges: Vec<f64> = (0..=((2.0 * REACH / PANEL) as usize))
        .map(|i| -REACH + i as f64 * PANEL)
        .collect();
    let limits = [h, h + shape.fit.elastic_limit() * k, h + FULLY_PLASTIC * k];
    edges.extend(limits.iter().filter(|v| v.abs() < REACH));
    // the fit's other breaks (Kogut and Etsion's w = 6) are panel ends too
    edges.extend(
        shape
            .fit
            .breaks()
            .iter()
            .map(|w| h + w * k)
            .filter(|v| v.abs() < REACH),
    );
    edges.sort_by(f64::total_cmp);
    let mut g = [0.0; 3];
    for pair in edges.windows(2).filter(|p| p[1] > p[0]) {
        let (lo, hi) = (pair[0], pair[1]);
        let mid = 0.5 * (lo + hi);
        if mid <= limits[0] {
            continue;
        }
        let regime = if mid <= limits[1] {
            0
        } else if mid <= limits[2] {
            1
        } else {
            2
        };
        for (x, w) in gx.iter().zip(gw) {
            // from the touch point, v = lo + (hi - lo) t^2 (u^(3/2) is not smooth there)
            let (v, weight) = if lo.to_bits() == limits[0].to_bits() {
                let t = 0.5 * (x + 1.0);
                (lo + (hi - lo) * t * t, (hi - lo) * w * t)
            } else {
                (mid + 0.5 * (hi - lo) * x, 0.5 * (hi - lo) * w)
            };
            g[regime] += weight * phi(v) * load_ratio((v - h) / k, shape);
        }
    }
    g
}

/// The table of `(fit, k, q, B, C)`, built once for the process (at most [`CACHE`] kept).
pub(super) fn table(k: f64, shape: Shape) -> Arc<Table> {
    type Cache = Mutex<Vec<([u64; 5], Arc<Table>)>>;
    static TABLES: OnceLock<Cache> = OnceLock::new();
    let key = [
        shape.fit as u64,
        k.to_bits(),
        shape.q.to_bits(),
        shape.b.to_bits(),
        shape.c.to_bits(),
    ];
    let cache = TABLES.get_or_init(|| Mutex::new(Vec::new()));
    if let Some((_, t)) = cache
        .lock()
        .unwrap_or_else(|e| e.into_inner())
        .iter()
        .find(|(kk, _)| *kk == key)
    {
        return t.clone();
    }
    let t = Arc::new(Table::build(k, shape));
    let mut cache = cache.lock().unwrap_or_else(|e| e.into_inner());
    if cache.len() >= CACHE {
        cache.remove(0);
    }
    cache.push((key, t.clone()));
    t
}
