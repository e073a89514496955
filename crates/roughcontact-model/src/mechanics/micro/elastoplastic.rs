//! Elastic-plastic microcontacts: Jackson and Green's (2005) single summit on
//! Greenwood-Williamson statistics, from Hertz's summits to hardness-limited ones in one
//! law.
//!
//! **The summit** ([`JacksonGreen`]; Jackson and Green 2005, J. Tribology 127, 343-354, a
//! fit to finite elements for an elastic-perfectly plastic hemisphere on a rigid flat):
//! with `C = 1.295 exp(0.736 nu)`, the critical interference
//! `omega_c = (pi C S_y / (2 E'))^2 beta`, the critical load
//! `P_c = (4/3) (beta/E')^2 (C pi S_y / 2)^3` (Hertz's load at `omega_c`) and
//! `w = omega / omega_c`:
//!
//! * `w <= 1.9`: Hertz, `P = (4/3) E' beta^(1/2) omega^(3/2)`, `A = pi beta omega`;
//! * `w > 1.9`: `P / P_c = exp(-w^(5/12) / 4) w^(3/2)
//!   + (4 H_G / (C S_y)) (1 - exp(-w^(5/9) / 25)) w`,
//!   `A = pi beta omega (w / 1.9)^B`, `B = 0.14 exp(23 S_y / E')`,
//!   `H_G / S_y = 2.84 (1 - exp(-0.82 (a / beta)^(-0.7)))`, `a = sqrt(A / pi)`.
//!
//! The published fit is not continuous at `w = 1.9`: the load jumps up by a few tenths of
//! a per cent (0.46 % at `S_y/E' = 0.01`, `nu = 0.3`; [`JacksonGreen::jump`], tested), the
//! area is continuous. **Decision**: the source's form as it is. On the surface the jump
//! is harmless: the surface's pressure is an integral over the summit heights, which is
//! smooth in the separation, and its derivative is computed as the integral of the load
//! against the derivative of the height density, so the jump is in it exactly (it is not
//! differentiated).
//!
//! **The surface** (as the elastic law, [`super::elastic`]): summits of one radius `beta`
//! and areal density `eta`, Gaussian heights with standard deviation `sigma` (Greenwood
//! and Tripp's `sigma_s = sigma`) about the plane the separation `Y` is measured from, so
//! that with `S_y -> infinity` this law is the elastic law exactly. With `h = Y/sigma`,
//! `u` the interference in units of `sigma`, `k = omega_c / sigma` and `phi` the standard
//! normal density:
//!
//! * `P(Y) = eta P_c G_P(h)`, `G_P(h) = int_0^inf f(u/k) phi(u + h) du`, `f = P_1/P_c`;
//! * `dP/dY = -eta P_c G_D(h) / sigma`, `G_D(h) = int_0^inf f(u/k) (u + h) phi(u + h) du`;
//! * `A_r/A_a = eta pi beta omega_c G_A(h)`, `G_A(h) = int_0^inf a(u/k) phi(u + h) du`,
//!   `a = A_1 / (pi beta omega_c)`;
//! * `n = eta Q(h)` (`Q` the normal tail), the mean contact radius
//!   `sqrt((A_r/A_a) / (pi n))`.
//!
//! The three integrals are tabulated once per law (per `(k, q, B, C)`, cached for the
//! process: the solver's continuation and repeated solves reuse them) as Chebyshev
//! expansions of `ln G` on unit intervals of `[-10, 12]`; each node by composite
//! Gauss-Legendre quadrature in `u` with the summit law evaluated once on the
//! quadrature's nodes (a panel boundary at the elastic limit `u = 1.9 k`, where the load
//! jumps, and `u = t^2` on the first panel, where `u^(3/2)` is not smooth). Relative error
//! against adaptive double-exponential quadrature under 1e-9 (tests). Beyond `h = 12` the
//! pressure, the area and the count are zero (below 1e-31 of their value at `h = 0`);
//! below `h = -10` (interferences of more than ten roughnesses) the sums are evaluated
//! directly.
//!
//! **Regimes** for reporting ([`ElastoplasticLaw::regimes`]): elastic `w <= 1.9` (the
//! law's own boundary), fully plastic `w > 110` (Kogut and Etsion's onset of fully
//! plastic contact; Jackson and Green's fit is continuous there, the boundary only sorts
//! the spots), elastic-plastic between.

use std::f64::consts::PI;
use std::sync::{Arc, Mutex, OnceLock};

use crate::mechanics::micro::{MicrocontactLaw, MicrocontactState, RegimeDensities};
use roughcontact_core::check;
use roughcontact_core::error::ParamError;
use roughcontact_core::params::Param;
use roughcontact_core::{Metre, Pascal};

/// The dimensionless interference `omega / omega_c` up to which a summit is Hertz's.
pub const ELASTIC_LIMIT: f64 = 1.9;
/// The dimensionless interference beyond which a summit is reported fully plastic
/// (Kogut and Etsion 2002).
pub const FULLY_PLASTIC: f64 = 110.0;
/// Tabulated range of `h = Y / sigma`.
const H_MIN: f64 = -10.0;
const H_MAX: f64 = 12.0;
const PIECES: usize = 22;
const DEGREE: usize = 13;
/// Quadrature in `u`: Gauss-Legendre nodes per panel, the widest panel and the reach of
/// the height density beyond its peak (in `sigma`).
const GL_NODES: usize = 10;
const PANEL: f64 = 0.5;
const REACH: f64 = 10.0;
/// Tables kept for the process.
const CACHE: usize = 64;

/// Standard normal density.
fn phi(s: f64) -> f64 {
    (-0.5 * s * s).exp() / (2.0 * PI).sqrt()
}

/// The fit of the elastic-plastic summit.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Fit {
    /// Jackson and Green (2005): one expression beyond Hertz, continuous at full
    /// plasticity (the default).
    JacksonGreen,
    /// Kogut and Etsion (2002): piecewise power laws in `1 <= w <= 6` and `6 < w <= 110`,
    /// fully plastic (`A = 2 pi beta omega`, `P = H A`) beyond.
    KogutEtsion,
}

impl Fit {
    /// The interference `omega / omega_c` up to which a summit is Hertz's.
    pub fn elastic_limit(self) -> f64 {
        match self {
            Fit::JacksonGreen => ELASTIC_LIMIT,
            Fit::KogutEtsion => 1.0,
        }
    }

    /// Where the fit's pieces meet, or a regime changes (quadrature panels end there).
    fn breaks(self) -> &'static [f64] {
        match self {
            Fit::JacksonGreen => &[ELASTIC_LIMIT, FULLY_PLASTIC],
            Fit::KogutEtsion => &[1.0, 6.0, FULLY_PLASTIC],
        }
    }
}

/// What the load and the area ratios of a summit depend on besides `w`.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Shape {
    fit: Fit,
    q: f64,
    b: f64,
    c: f64,
}

/// Jackson and Green's elastic-plastic summit (the default fit of [`Summit`]).
pub type JacksonGreen = Summit;

/// An elastic-plastic summit: Jackson and Green's (2005) fit ([`Summit::new`]) or Kogut
/// and Etsion's (2002) ([`Summit::with_fit`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Summit {
    fit: Fit,
    modulus: Pascal,
    summit_radius: Metre,
    yield_strength: Pascal,
    /// Jackson and Green's `C = 1.295 exp(0.736 nu)`; Kogut and Etsion's `2.8 K`, `K =
    /// 0.454 + 0.41 nu` (both: `omega_c = (pi C S_y / (2 E'))^2 beta`).
    c: f64,
    /// `B = 0.14 exp(23 S_y / E')`.
    b: f64,
    /// `q = pi C S_y / (2 E')`: `omega_c = q^2 beta`.
    q: f64,
    critical_interference: Metre,
    critical_load: f64,
}

impl Summit {
    /// Jackson and Green's summit of radius `beta` (m) with effective modulus `E'` (Pa),
    /// Poisson's ratio `nu` and yield strength `S_y` (Pa) of the softer body.
    pub fn new(
        modulus: Pascal,
        summit_radius: Metre,
        poisson: f64,
        yield_strength: Pascal,
    ) -> Result<Self, ParamError> {
        Self::with_fit(
            Fit::JacksonGreen,
            modulus,
            summit_radius,
            poisson,
            yield_strength,
        )
    }

    /// The summit of `fit`: Kogut and Etsion's with `K = 0.454 + 0.41 nu`, `H = 2.8 S_y`,
    /// `omega_c = (pi K H / (2 E'))^2 beta` and `P_c` Hertz's load there (what the note
    /// writes as `(4/3) E' beta^(1/2) omega_c^(3/2)`).
    pub fn with_fit(
        fit: Fit,
        modulus: Pascal,
        summit_radius: Metre,
        poisson: f64,
        yield_strength: Pascal,
    ) -> Result<Self, ParamError> {
        let modulus = check::positive(Param::Modulus, modulus)?;
        let summit_radius = check::positive(Param::SummitRadius, summit_radius)?;
        let yield_strength = check::positive(Param::YieldStrength, yield_strength)?;
        let poisson = check::by_rule(Param::Poisson, poisson)?;
        // Jackson-Green's B = 0.14 exp(23 S_y/E') overflows beyond S_y/E' = (ln MAX -
        // ln 0.14)/23 = 30.9: summits that yield that late stay elastic (the law tends to the
        // elastic one well before: S_y = E' is already it), so say so by that rule rather
        // than by an infinite critical interference
        let most = (f64::MAX.ln() - 0.14f64.ln()) / 23.0;
        if fit == Fit::JacksonGreen && yield_strength / modulus >= most {
            return Err(ParamError::invalid(
                Param::YieldStrength,
                yield_strength,
                format!(
                    "is beyond what Jackson and Green's fit takes: its B = 0.14 exp(23 S_y/E') \
                     overflows from S_y = {most:.1} E' ({:.4e} Pa); summits that yield that late \
                     stay elastic (give the elastic law)",
                    most * modulus
                ),
            ));
        }
        let (c, b) = match fit {
            Fit::JacksonGreen => (
                1.295 * (0.736 * poisson).exp(),
                0.14 * (23.0 * yield_strength / modulus).exp(),
            ),
            Fit::KogutEtsion => (HARDNESS_OVER_YIELD * (0.454 + 0.41 * poisson), 0.0),
        };
        let q = PI * c * yield_strength / (2.0 * modulus);
        let critical_interference = q * q * summit_radius;
        let critical_load =
            4.0 / 3.0 * (summit_radius / modulus).powi(2) * (c * PI * yield_strength / 2.0).powi(3);
        // when the yield strength's own factors (q^2, B, (C pi S_y/2)^3) are usable, an
        // interference or a load out of range is the summit radius's doing: name it
        let q_usable = (q * q).is_normal()
            && b.is_finite()
            && (c * PI * yield_strength / 2.0).powi(3).is_normal();
        if q_usable
            && !(critical_interference.is_normal()
                && critical_load.is_finite()
                && critical_load > 0.0)
        {
            return Err(ParamError::invalid(
                Param::SummitRadius,
                summit_radius,
                "gives a critical interference or load that is not a finite positive number",
            ));
        }
        if !(critical_interference.is_finite()
            && critical_interference > 0.0
            && critical_load.is_finite()
            && critical_load > 0.0
            && b.is_finite())
        {
            return Err(ParamError::invalid(
                Param::YieldStrength,
                yield_strength,
                "gives a critical interference or load that is not a finite positive number",
            ));
        }
        Ok(Self {
            fit,
            modulus,
            summit_radius,
            yield_strength,
            c,
            b,
            q,
            critical_interference,
            critical_load,
        })
    }

    /// The fit.
    pub fn fit(&self) -> Fit {
        self.fit
    }

    fn shape(&self) -> Shape {
        Shape {
            fit: self.fit,
            q: self.q,
            b: self.b,
            c: self.c,
        }
    }

    /// The critical interference `omega_c`, m.
    pub fn critical_interference(&self) -> Metre {
        self.critical_interference
    }

    /// The critical load `P_c`, N.
    pub fn critical_load(&self) -> f64 {
        self.critical_load
    }

    /// `P / P_c` at `w = omega / omega_c`.
    pub fn load_ratio(&self, w: f64) -> f64 {
        load_ratio(w, &self.shape())
    }

    /// `A / A_c` at `w` (`A_c = pi beta omega_c`).
    pub fn area_ratio(&self, w: f64) -> f64 {
        area_ratio(w, &self.shape())
    }

    /// The load on the summit at interference `omega` (m), N.
    pub fn load(&self, interference: Metre) -> f64 {
        if interference <= 0.0 {
            return 0.0;
        }
        self.critical_load * self.load_ratio(interference / self.critical_interference)
    }

    /// The contact area at interference `omega` (m), m^2.
    pub fn area(&self, interference: Metre) -> f64 {
        if interference <= 0.0 {
            return 0.0;
        }
        PI * self.summit_radius
            * self.critical_interference
            * self.area_ratio(interference / self.critical_interference)
    }

    /// The mean contact pressure `P / A` at interference `omega` (m), Pa.
    pub fn mean_pressure(&self, interference: Metre) -> Pascal {
        self.load(interference) / self.area(interference)
    }

    /// The relative jump of the load at the elastic limit (`w = 1.9`; Kogut and Etsion's
    /// `w = 1`): the fit's value over Hertz's, less 1.
    pub fn jump(&self) -> f64 {
        let limit = self.fit.elastic_limit();
        let beyond = match self.fit {
            Fit::JacksonGreen => jg_load_ratio(limit, self.q, self.b, self.c),
            Fit::KogutEtsion => ke_load_ratio(limit, self.c),
        };
        beyond / limit.powf(1.5) - 1.0
    }
}

/// Tabor's ratio of the hardness to the yield strength, `H = 2.8 S_y`, as Kogut and
/// Etsion take it; the case resolution takes a yield strength nobody gave from the
/// microhardness by it too ([`yield_from_hardness`]).
pub const HARDNESS_OVER_YIELD: f64 = 2.8;

/// The yield strength `S_y = H / 2.8` (Pa) of a microhardness `H` (Pa).
pub fn yield_from_hardness(hardness: f64) -> f64 {
    hardness / HARDNESS_OVER_YIELD
}

/// Poisson's ratio when none is given.
pub const DEFAULT_POISSON: f64 = 0.3;

/// Poisson's ratio of the softer body, from each body's ratio `nu` and Young's modulus
/// `e` where given: the body with the lower modulus when both ratios and both moduli are
/// given, else the first ratio given, else [`DEFAULT_POISSON`].
pub fn softer_body_poisson(nu: [Option<f64>; 2], e: [Option<f64>; 2]) -> f64 {
    match nu {
        [Some(a), Some(b)] => match e {
            [Some(e1), Some(e2)] if e2 < e1 => b,
            _ => a,
        },
        [Some(a), None] => a,
        [None, Some(b)] => b,
        [None, None] => DEFAULT_POISSON,
    }
}

/// Kogut and Etsion's `P / P_c` beyond the elastic limit (`C = 2.8 K`): `1.03 w^1.425` to
/// `w = 6`, `1.40 w^1.263` to 110, `P = H A` (`A = 2 pi beta omega`) beyond, which is
/// `(3 / K) w` in these units (`P_c = (2/3) pi K H beta omega_c`).
fn ke_load_ratio(w: f64, c: f64) -> f64 {
    if w <= 6.0 {
        1.03 * w.powf(1.425)
    } else if w <= FULLY_PLASTIC {
        1.40 * w.powf(1.263)
    } else {
        3.0 * HARDNESS_OVER_YIELD / c * w
    }
}

/// Kogut and Etsion's `A / A_c` beyond the elastic limit: `0.93 w^1.136`, `0.94
/// w^1.146`, `2 w` (fully plastic).
fn ke_area_ratio(w: f64) -> f64 {
    if w <= 6.0 {
        0.93 * w.powf(1.136)
    } else if w <= FULLY_PLASTIC {
        0.94 * w.powf(1.146)
    } else {
        2.0 * w
    }
}

/// Jackson and Green's `P / P_c` beyond the elastic limit.
fn jg_load_ratio(w: f64, q: f64, b: f64, c: f64) -> f64 {
    let a_over_beta = q * (w * (w / ELASTIC_LIMIT).powf(b)).sqrt();
    let hardness_over_yield = 2.84 * (1.0 - (-0.82 * a_over_beta.powf(-0.7)).exp());
    (-0.25 * w.powf(5.0 / 12.0)).exp() * w.powf(1.5)
        + 4.0 * hardness_over_yield / c * (1.0 - (-w.powf(5.0 / 9.0) / 25.0).exp()) * w
}

fn load_ratio(w: f64, s: &Shape) -> f64 {
    if w <= 0.0 {
        0.0
    } else if w <= s.fit.elastic_limit() {
        w.powf(1.5)
    } else {
        match s.fit {
            Fit::JacksonGreen => jg_load_ratio(w, s.q, s.b, s.c),
            Fit::KogutEtsion => ke_load_ratio(w, s.c),
        }
    }
}

fn area_ratio(w: f64, s: &Shape) -> f64 {
    if w <= 0.0 {
        0.0
    } else if w <= s.fit.elastic_limit() {
        w
    } else {
        match s.fit {
            Fit::JacksonGreen => w * (w / ELASTIC_LIMIT).powf(s.b),
            Fit::KogutEtsion => ke_area_ratio(w),
        }
    }
}

/// Gauss-Legendre nodes and weights on [-1, 1].
fn gauss_legendre() -> &'static ([f64; GL_NODES], [f64; GL_NODES]) {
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
struct Nodes {
    u: Vec<f64>,
    weight: Vec<f64>,
    load: Vec<f64>,
    area: Vec<f64>,
}

impl Nodes {
    /// Nodes covering `[0, top]`, a panel boundary at each of the fit's breaks (the
    /// elastic limit, where the load jumps, ...), the first panel in `u = t^2`.
    fn new(k: f64, shape: &Shape, top: f64) -> Self {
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
    fn radius_integral(&self, h: f64) -> [f64; 3] {
        let mut g = 0.0;
        for i in 0..self.u.len() {
            g += self.weight[i] * phi(self.u[i] + h) * self.area[i].sqrt();
        }
        [g, 1.0, 1.0]
    }

    /// `G_P` by regime at `h` (a panel boundary at each regime's limit: each node is in
    /// one regime).
    fn regime_integrals(&self, h: f64, k: f64, fit: Fit) -> [f64; 3] {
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
    fn integrals(&self, h: f64) -> [f64; 3] {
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
struct Table {
    coefficients: Vec<[[f64; DEGREE + 1]; 3]>,
    /// The same of `G_P` by regime, built on the first call for the regimes.
    regimes: OnceLock<Vec<[[f64; DEGREE + 1]; 3]>>,
    /// The same of the spots' radii (`G_a`), built on the first call for a conductance.
    radii: OnceLock<Vec<[[f64; DEGREE + 1]; 3]>>,
    nodes: Nodes,
    k: f64,
    shape: Shape,
}

/// Chebyshev pieces of `ln g(h)` (three functions) on `[H_MIN, H_MAX]`.
fn chebyshev(g: impl Fn(f64) -> [f64; 3]) -> Vec<[[f64; DEGREE + 1]; 3]> {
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
fn evaluate(coefficients: &[[[f64; DEGREE + 1]; 3]], h: f64) -> [f64; 3] {
    evaluate_only(coefficients, h, [true; 3])
}

/// Those of the functions that `which` names (the others 0).
fn evaluate_only(coefficients: &[[[f64; DEGREE + 1]; 3]], h: f64, which: [bool; 3]) -> [f64; 3] {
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
fn evaluate_pair(coefficients: &[[[f64; DEGREE + 1]; 3]], h: f64) -> (f64, f64) {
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
    fn build(k: f64, shape: Shape) -> Self {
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

    fn integrals(&self, h: f64) -> [f64; 3] {
        self.integrals_only(h, [true; 3])
    }

    /// `(G_P, G_D)` at `h` (the pressure and its derivative).
    fn pressure_pair(&self, h: f64) -> (f64, f64) {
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
    fn integrals_only(&self, h: f64, which: [bool; 3]) -> [f64; 3] {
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
    fn radius_integral(&self, h: f64) -> f64 {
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
    fn regime_integrals(&self, h: f64) -> [f64; 3] {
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
fn deep_integrals(h: f64, k: f64, shape: &Shape) -> [f64; 3] {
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
fn deep_radius_integral(h: f64, k: f64, shape: &Shape) -> f64 {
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
fn regime_integrals(h: f64, k: f64, shape: &Shape) -> [f64; 3] {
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
fn table(k: f64, shape: Shape) -> Arc<Table> {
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

/// Elastic-plastic summits (Jackson and Green's, or Kogut and Etsion's) on
/// Greenwood-Williamson statistics.
#[derive(Debug, Clone)]
pub struct ElastoplasticLaw {
    roughness: Metre,
    summit: Summit,
    poisson: f64,
    summit_density: f64,
    /// `k = omega_c / sigma`.
    k: f64,
    table: Arc<Table>,
}

impl PartialEq for ElastoplasticLaw {
    fn eq(&self, other: &Self) -> bool {
        self.roughness == other.roughness
            && self.summit == other.summit
            && self.summit_density == other.summit_density
    }
}

impl ElastoplasticLaw {
    /// Jackson and Green's summits: roughness `sigma` (m), summit radius `beta` (m), summit
    /// density `eta` (1/m^2), effective modulus `E'` (Pa), Poisson's ratio `nu` and yield
    /// strength `S_y` (Pa) of the softer body.
    pub fn new(
        roughness: Metre,
        summit_radius: Metre,
        summit_density: f64,
        modulus: Pascal,
        poisson: f64,
        yield_strength: Pascal,
    ) -> Result<Self, ParamError> {
        Self::with_fit(
            Fit::JacksonGreen,
            roughness,
            summit_radius,
            summit_density,
            modulus,
            poisson,
            yield_strength,
        )
    }

    /// The summits of `fit`, the other inputs as [`ElastoplasticLaw::new`]'s.
    pub fn with_fit(
        fit: Fit,
        roughness: Metre,
        summit_radius: Metre,
        summit_density: f64,
        modulus: Pascal,
        poisson: f64,
        yield_strength: Pascal,
    ) -> Result<Self, ParamError> {
        let roughness = check::positive(Param::Roughness, roughness)?;
        let summit_density = check::positive(Param::SummitDensity, summit_density)?;
        let summit = Summit::with_fit(fit, modulus, summit_radius, poisson, yield_strength)?;
        let k = summit.critical_interference / roughness;
        if !(k.is_finite() && k > 0.0) {
            return Err(ParamError::invalid(
                Param::YieldStrength,
                yield_strength,
                "gives a critical interference that is not a finite multiple of the roughness",
            ));
        }
        Ok(Self {
            roughness,
            summit,
            poisson,
            summit_density,
            k,
            table: table(k, summit.shape()),
        })
    }

    /// The summit law.
    pub fn summit(&self) -> &Summit {
        &self.summit
    }

    /// `(G_P, G_D, G_A)` at `h` by adaptive double-exponential quadrature (slow: the
    /// reference of the tables' tests).
    pub fn integrals_by_quadrature(&self, h: f64) -> [f64; 3] {
        use quadrature::double_exponential::integrate;
        let shape = self.summit.shape();
        let k = self.k;
        let top = (-h).max(0.0) + 2.0 * REACH;
        let parts = |g: &dyn Fn(f64) -> f64| {
            let mut edges = vec![0.0];
            edges.extend(shape.fit.breaks().iter().map(|w| (w * k).min(top)));
            let peak = (-h).clamp(0.0, top);
            edges.push(peak);
            edges.push(top);
            edges.sort_by(f64::total_cmp);
            let sum = |tol: f64| {
                edges
                    .windows(2)
                    .filter(|w| w[1] > w[0])
                    .map(|w| integrate(g, w[0], w[1], tol).integral)
                    .sum::<f64>()
            };
            // a relative tolerance: the tail's values are far below any absolute one
            let rough = sum(1e-15);
            sum(1e-14 * rough.abs().max(f64::MIN_POSITIVE))
        };
        [
            parts(&|u| load_ratio(u / k, &shape) * phi(u + h)),
            parts(&|u| load_ratio(u / k, &shape) * (u + h) * phi(u + h)),
            parts(&|u| area_ratio(u / k, &shape) * phi(u + h)),
        ]
    }

    /// `(G_P, G_D, G_A)` at `h` as the law evaluates them.
    pub fn integrals(&self, h: f64) -> [f64; 3] {
        self.table.integrals(h)
    }
}

impl MicrocontactLaw for ElastoplasticLaw {
    fn pressure(&self, separation: Metre) -> (Pascal, f64) {
        let h = separation / self.roughness;
        let (gp, gd) = self.table.pressure_pair(h);
        let scale = self.summit_density * self.summit.critical_load;
        (scale * gp, -scale * gd / self.roughness)
    }

    fn microcontacts(&self, separation: Metre) -> MicrocontactState {
        let h = separation / self.roughness;
        let [_, _, ga] = self.table.integrals_only(h, [false, false, true]);
        let ratio = self.summit_density
            * PI
            * self.summit.summit_radius
            * self.summit.critical_interference
            * ga;
        let density = self.summit_density * 0.5 * libm::erfc(h / std::f64::consts::SQRT_2);
        let radius = if density > 0.0 {
            (ratio / (PI * density)).sqrt()
        } else {
            0.0
        };
        MicrocontactState {
            real_area_ratio: ratio,
            density,
            mean_radius: Some(radius).filter(|r| r.is_finite()),
            microhardness: None,
        }
    }

    fn pressure_ceiling(&self) -> Pascal {
        f64::INFINITY
    }

    /// `N_a = eta sqrt(beta omega_c) G_a(h)`.
    fn spot_conductance(&self, separation: Metre, conductivity: f64) -> Option<f64> {
        let h = separation / self.roughness;
        let radii = self.summit_density
            * (self.summit.summit_radius * self.summit.critical_interference).sqrt()
            * self.table.radius_integral(h);
        let ratio = self.microcontacts(separation).real_area_ratio;
        Some(crate::mechanics::micro::spot_conductance(
            conductivity,
            radii,
            ratio,
        ))
    }

    fn regimes(&self, separation: Metre) -> Option<RegimeDensities> {
        let h = separation / self.roughness;
        if h > H_MAX {
            return None;
        }
        let q = |x: f64| 0.5 * libm::erfc(x / std::f64::consts::SQRT_2);
        let (all, plastic, fully) = (
            q(h),
            q(h + self.summit.fit.elastic_limit() * self.k),
            q(h + FULLY_PLASTIC * self.k),
        );
        let eta = self.summit_density;
        let scale = eta * self.summit.critical_load;
        let g = self.table.regime_integrals(h);
        Some(RegimeDensities {
            contacts: [eta * (all - plastic), eta * (plastic - fully), eta * fully],
            pressure: g.map(|x| scale * x),
        })
    }

    fn at_roughness(&self, roughness: Metre) -> Result<Arc<dyn MicrocontactLaw>, ParamError> {
        Ok(Arc::new(Self::with_fit(
            self.summit.fit,
            roughness,
            self.summit.summit_radius,
            self.summit_density,
            self.summit.modulus,
            self.poisson,
            self.summit.yield_strength,
        )?))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mechanics::micro::elastic::ElasticLaw;

    /// Table 1's modulus and a summit of 20 um; S_y/E' = 0.01.
    fn summit() -> JacksonGreen {
        JacksonGreen::new(112.1e9, 20e-6, 0.3, 1.121e9).unwrap()
    }

    #[test]
    fn the_summit_is_hertz_below_the_elastic_limit_and_jackson_greens_above() {
        let s = summit();
        let (e, beta) = (112.1e9, 20e-6);
        // the published expressions, written out here independently of the module
        let c = 1.295 * (0.736f64 * 0.3).exp();
        let sy = 1.121e9;
        let omega_c = (PI * c * sy / (2.0 * e)).powi(2) * beta;
        let p_c = 4.0 / 3.0 * (beta / e).powi(2) * (c * PI * sy / 2.0).powi(3);
        assert!((s.critical_interference() / omega_c - 1.0).abs() < 1e-14);
        assert!((s.critical_load() / p_c - 1.0).abs() < 1e-14);
        // P_c is Hertz's load at omega_c
        let hertz = |w: f64| 4.0 / 3.0 * e * beta.sqrt() * w.powf(1.5);
        assert!((hertz(omega_c) / p_c - 1.0).abs() < 1e-12);
        for w in [0.1, 1.0, 1.9] {
            let omega = w * omega_c;
            assert!((s.load(omega) / hertz(omega) - 1.0).abs() < 1e-12, "{w}");
            assert!((s.area(omega) / (PI * beta * omega) - 1.0).abs() < 1e-12);
        }
        let bb = 0.14 * (23.0 * sy / e).exp();
        for w in [2.0, 10.0, 110.0, 1000.0] {
            let omega = w * omega_c;
            let area = PI * beta * omega * (w / 1.9f64).powf(bb);
            let a = (area / PI).sqrt();
            let hg = 2.84 * sy * (1.0 - (-0.82 * (a / beta).powf(-0.7)).exp());
            let p = p_c
                * ((-0.25 * w.powf(5.0 / 12.0)).exp() * w.powf(1.5)
                    + 4.0 * hg / (c * sy) * (1.0 - (-w.powf(5.0 / 9.0) / 25.0).exp()) * w);
            assert!((s.load(omega) / p - 1.0).abs() < 1e-12, "{w}");
            assert!((s.area(omega) / area - 1.0).abs() < 1e-12, "{w}");
        }
    }

    #[test]
    fn the_fit_jumps_a_little_at_the_elastic_limit_and_tends_to_a_hardness() {
        let s = summit();
        let j = s.jump();
        println!("jump at w = 1.9: {:.3} %", 100.0 * j);
        // measured 0.46 % at S_y/E' = 0.01 (the module docs): small, upward
        assert!(j > 0.0 && j < 0.01, "{j}");
        // the area is continuous
        let w = 1.9 * s.critical_interference();
        assert!((s.area(w * (1.0 + 1e-12)) / s.area(w) - 1.0).abs() < 1e-9);
        // the mean pressure grows from Hertz's towards a hardness of a few S_y (Jackson
        // and Green's H_G/S_y tends to 2.84 for small a/beta; their fit gives H_G at
        // moderate w and P/A falls below it as the summit flattens)
        let pm = |w: f64| s.mean_pressure(w * s.critical_interference()) / 1.121e9;
        assert!(pm(1.0) < pm(10.0));
        assert!(pm(100.0) > 1.5 && pm(100.0) < 2.84, "{}", pm(100.0));
        // monotone load
        let mut last = 0.0;
        for i in 1..400 {
            let w = 0.05 * 1.03f64.powi(i);
            let p = s.load_ratio(w);
            assert!(p > last, "{w}");
            last = p;
        }
    }

    #[test]
    fn the_tables_agree_with_adaptive_quadrature() {
        let mut worst = 0.0f64;
        for (sy, beta) in [(1.121e9, 20e-6), (5e9, 5e-6), (0.3e9, 50e-6), (1e12, 20e-6)] {
            let law = ElastoplasticLaw::new(1.41e-6, beta, 1e10, 112.1e9, 0.3, sy).unwrap();
            for h in [
                -9.7, -6.0, -3.0, -1.0, -0.3, 0.0, 0.4, 1.0, 2.5, 4.0, 6.0, 9.0, 11.5,
            ] {
                let t = law.integrals(h);
                let r = law.integrals_by_quadrature(h);
                for i in 0..3 {
                    let e = (t[i] / r[i] - 1.0).abs();
                    worst = worst.max(e);
                    assert!(
                        e < 1e-9,
                        "S_y {sy} beta {beta} h {h} [{i}]: {} vs {}",
                        t[i],
                        r[i]
                    );
                }
            }
            // below the table: the direct sums
            let (t, r) = (law.integrals(-13.0), law.integrals_by_quadrature(-13.0));
            for i in 0..3 {
                assert!((t[i] / r[i] - 1.0).abs() < 1e-9);
            }
        }
        println!("worst relative error of the tables: {worst:e}");
    }

    #[test]
    fn the_derivative_is_that_of_the_pressure() {
        let law = ElastoplasticLaw::new(1.41e-6, 20e-6, 1e10, 112.1e9, 0.3, 1.121e9).unwrap();
        for y in [-4e-6, -1e-6, 0.0, 1e-6, 5e-6] {
            let d = 1e-10;
            let fd = (law.pressure(y + d).0 - law.pressure(y - d).0) / (2.0 * d);
            let (_, dp) = law.pressure(y);
            assert!((fd / dp - 1.0).abs() < 1e-6, "{y}: {fd} vs {dp}");
        }
    }

    #[test]
    fn an_infinite_yield_strength_gives_the_elastic_law() {
        let (sigma, beta, eta, e) = (1.41e-6, 20e-6, 1e10, 112.1e9);
        let elastic = ElasticLaw::new(sigma, beta, eta, e).unwrap();
        // S_y/E' = 1: omega_c ~ 270 sigma, no summit within reach leaves Hertz
        let ep = ElastoplasticLaw::new(sigma, beta, eta, e, 0.3, e).unwrap();
        for y in [-8e-6, -2e-6, 0.0, 3e-6, 1e-5] {
            let (p, dp) = ep.pressure(y);
            let (pe, dpe) = elastic.pressure(y);
            assert!((p / pe - 1.0).abs() < 1e-9, "{y}: {p} vs {pe}");
            assert!((dp / dpe - 1.0).abs() < 1e-9, "{y}");
            let (m, me) = (ep.microcontacts(y), elastic.microcontacts(y));
            assert!((m.real_area_ratio / me.real_area_ratio - 1.0).abs() < 1e-9);
            assert!((m.density / me.density - 1.0).abs() < 1e-12);
            // the spots' conductance: the elastic law's F_1/2 from the table of sqrt(a)
            let (h, he) = (
                ep.spot_conductance(y, 16.6).unwrap(),
                elastic.spot_conductance(y, 16.6).unwrap(),
            );
            let both_infinite = h.is_infinite() && he.is_infinite();
            assert!(
                both_infinite || (h / he - 1.0).abs() < 1e-8,
                "{y}: {h} vs {he}"
            );
            let r = ep.regimes(y).unwrap();
            assert!(r.contacts[0] / m.density > 1.0 - 1e-12);
            assert!((r.pressure[0] / p - 1.0).abs() < 1e-6, "{y}");
        }
    }

    #[test]
    fn a_soft_surface_is_mostly_plastic_and_the_fractions_add_up() {
        let law = ElastoplasticLaw::new(1.41e-6, 20e-6, 1e10, 112.1e9, 0.3, 0.5e9).unwrap();
        let r = law.regimes(0.0).unwrap();
        let n = law.microcontacts(0.0).density;
        assert!((r.contacts.iter().sum::<f64>() / n - 1.0).abs() < 1e-12);
        // the regimes' pressures add up to the law's (quadrature of the shares: 1e-6)
        let p = law.pressure(0.0).0;
        assert!((r.pressure.iter().sum::<f64>() / p - 1.0).abs() < 1e-6);
        let shares = crate::mechanics::micro::RegimeShares::of(r.contacts).unwrap();
        assert!(
            shares.elastic < 0.05 && shares.fully_plastic > 0.5,
            "{shares:?}"
        );
        // bad inputs are named
        let e = ElastoplasticLaw::new(1.41e-6, 20e-6, 1e10, 112.1e9, 0.3, -1.0).unwrap_err();
        assert!(e.to_string().contains("yield_strength"), "{e}");
        let e = ElastoplasticLaw::new(1.41e-6, 20e-6, 1e10, 112.1e9, 0.7, 1e9).unwrap_err();
        assert!(e.to_string().contains("poisson"), "{e}");
        // an extreme summit radius is named as such, not as the yield strength
        for beta in [1e-320, 1e308] {
            let e = ElastoplasticLaw::new(1.41e-6, beta, 1e10, 112.1e9, 0.3, 1e9).unwrap_err();
            assert!(e.to_string().contains("summit_radius"), "{beta}: {e}");
        }
        for s_y in [1e-320, 1e308] {
            let e = ElastoplasticLaw::new(1.41e-6, 20e-6, 1e10, 112.1e9, 0.3, s_y).unwrap_err();
            assert!(e.to_string().contains("yield_strength"), "{s_y}: {e}");
        }
    }

    /// Kogut and Etsion's summit, written out from the note's expressions.
    #[test]
    fn kogut_etsions_summit_is_its_published_power_laws() {
        let (e, beta, nu, sy) = (112.1e9, 20e-6, 0.3, 1.121e9);
        let s = Summit::with_fit(Fit::KogutEtsion, e, beta, nu, sy).unwrap();
        let k = 0.454 + 0.41 * nu;
        let h = 2.8 * sy;
        let omega_c = (PI * k * h / (2.0 * e)).powi(2) * beta;
        let p_c = 4.0 / 3.0 * e * beta.sqrt() * omega_c.powf(1.5);
        let a_c = PI * beta * omega_c;
        assert!((s.critical_interference() / omega_c - 1.0).abs() < 1e-14);
        assert!((s.critical_load() / p_c - 1.0).abs() < 1e-12);
        for (w, p, a) in [
            (0.5, 0.5f64.powf(1.5), 0.5),
            (1.0, 1.0, 1.0),
            (3.0, 1.03 * 3f64.powf(1.425), 0.93 * 3f64.powf(1.136)),
            (6.0, 1.03 * 6f64.powf(1.425), 0.93 * 6f64.powf(1.136)),
            (50.0, 1.40 * 50f64.powf(1.263), 0.94 * 50f64.powf(1.146)),
            (110.0, 1.40 * 110f64.powf(1.263), 0.94 * 110f64.powf(1.146)),
        ] {
            let omega = w * omega_c;
            assert!((s.load(omega) / (p * p_c) - 1.0).abs() < 1e-12, "P at {w}");
            assert!((s.area(omega) / (a * a_c) - 1.0).abs() < 1e-12, "A at {w}");
        }
        // fully plastic beyond 110: A = 2 pi beta omega, P = H A
        for w in [111.0, 500.0, 5000.0] {
            let omega = w * omega_c;
            assert!((s.area(omega) / (2.0 * PI * beta * omega) - 1.0).abs() < 1e-12);
            assert!((s.mean_pressure(omega) / h - 1.0).abs() < 1e-12);
        }
        // the documented jumps (a few per cent): 3 % up at w = 1; at 6 and 110
        assert!((s.jump() - 0.03).abs() < 1e-12);
        let at = |w: f64| s.load_ratio(w);
        let up6 = at(6.0 + 1e-9) / at(6.0) - 1.0;
        let up110 = at(110.0 + 1e-9) / at(110.0) - 1.0;
        println!(
            "Kogut-Etsion jumps: 1: 3 %, 6: {:.2} %, 110: {:.2} %",
            100.0 * up6,
            100.0 * up110
        );
        assert!(up6.abs() < 0.05 && up110.abs() < 0.10, "{up6} {up110}");
        // the same omega_c as Jackson and Green's within 0.1 % at nu = 0.3 (2.8 K vs C)
        let jg = Summit::new(e, beta, nu, sy).unwrap();
        assert!((jg.critical_interference() / omega_c - 1.0).abs() < 2e-3);
    }

    #[test]
    fn kogut_etsions_tables_agree_with_adaptive_quadrature_and_tend_to_the_elastic_law() {
        for (sy, beta) in [(1.121e9, 20e-6), (0.3e9, 50e-6)] {
            let law =
                ElastoplasticLaw::with_fit(Fit::KogutEtsion, 1.41e-6, beta, 1e10, 112.1e9, 0.3, sy)
                    .unwrap();
            for h in [-9.7, -3.0, -1.0, 0.0, 1.0, 4.0, 9.0, -13.0] {
                let t = law.integrals(h);
                let r = law.integrals_by_quadrature(h);
                for i in 0..3 {
                    let e = (t[i] / r[i] - 1.0).abs();
                    assert!(e < 1e-9, "S_y {sy} h {h} [{i}]: {} vs {}", t[i], r[i]);
                }
            }
            // the derivative is the pressure's (the jumps are integrated, not differentiated)
            let y = 0.5 * 1.41e-6;
            let (p, dp) = law.pressure(y);
            let d = 1e-6 * 1.41e-6;
            let fd = (law.pressure(y + d).0 - law.pressure(y - d).0) / (2.0 * d);
            assert!((fd / dp - 1.0).abs() < 1e-6, "{fd} vs {dp} (P {p})");
        }
        // S_y -> infinity: the elastic law
        let ke =
            ElastoplasticLaw::with_fit(Fit::KogutEtsion, 1.41e-6, 20e-6, 1e10, 112.1e9, 0.3, 1e12)
                .unwrap();
        let el = ElasticLaw::new(1.41e-6, 20e-6, 1e10, 112.1e9).unwrap();
        for y in [-1e-6, 0.0, 2e-6] {
            assert!((ke.pressure(y).0 / el.pressure(y).0 - 1.0).abs() < 1e-9);
        }
    }
}
