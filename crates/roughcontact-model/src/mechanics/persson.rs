//! Persson's theory of the elastic contact of a rough surface on a flat, on the whole
//! spectrum ([`PerssonTheory`]).
//!
//! Conventions (docs/persson.md): the spectrum `C(q)` of [`Spectrum`] (m^4), its long
//! cutoff `q_0` its first sample and the magnification `zeta = q / q_0`; the contact
//! modulus `E*` with `1/E* = (1 - nu_1^2)/E_1 + (1 - nu_2^2)/E_2` (the model's `E'`: the
//! rough surface rigid on an elastic half-space of `E*`, or two elastic bodies). The
//! variance of the contact pressure of the surface flattened up to `q` is
//! `V_c(q) = (pi / 2) E*^2 \int_{q_0}^{q} q'^3 C(q') dq' = E*^2 M_2(q) / 4`.
//!
//! * Area (Persson 2001): the pressure's distribution spreads as the magnification grows,
//!   its variance `V(q)` from 0 at `q_0` with `dV = S(P) dV_c`, and the contact area is
//!   the part at positive pressure, `P(q) = erf(p / sqrt(2 V(q)))`. Persson's own theory has
//!   `S = 1`, so `A/A0 = erf(sqrt(2) p / (E* h'_rms))`; Yang and Persson (2008) take
//!   `S = gamma + (1 - gamma) P^2` (the correction of the boundary condition at small
//!   contact, gamma = 0.45 by default); Wang and Müser (2017)
//!   `S = gamma - (2/9) P^2 + (11/9 - gamma) P^4` (gamma = 5/9). Each `S(1) = 1`: at full
//!   contact the three agree.
//! * Elastic energy per unit area `U(p) = (pi E* / 2) \int q^2 C(q) P(q) S(P(q)) dq`, and
//!   from `p = -dU/du` the mean interfacial separation
//!   `u(p) = \int_p^inf (1/p') (dU/dp') dp'` (Persson 2007; Yang and Persson 2008), the
//!   normal contact stiffness per unit area `K = -dp/du = p / (dU/dp)`, `dU/dp` carried through
//!   the march (forward mode).
//!
//! Checked against the closed forms of the uncorrected theory (the area's erf, the
//! separation's exponential integral) and a public implementation of the corrected ones
//! (tests; docs/persson.md).

use schemars::JsonSchema;
use serde::Serialize;

use crate::surfaces::spectrum::Spectrum;
use crate::surfaces::trace::TraceError;
use roughcontact_core::message::Message;

/// Which form of the theory (the choice `correction`, defined with the parameter table).
pub use roughcontact_core::choices::PerssonCorrection as Correction;

/// The default gamma of a correction: 0.45 for Yang and Persson (their value), 5/9 for
/// Wang and Müser (theirs); unused by Persson (2001).
pub fn default_gamma(correction: Correction) -> f64 {
    match correction {
        Correction::Persson2001 => 1.0,
        Correction::YangPersson2008 => 0.45,
        Correction::WangMuser2017 => 5.0 / 9.0,
    }
}

/// The theory on one spectrum.
#[derive(Debug, Clone, PartialEq)]
pub struct PerssonTheory {
    /// Running `M_0 = 2 pi \int q C dq` at each sample, m^2.
    m0: Vec<f64>,
    /// Running `V_c` at each sample, Pa^2.
    vc: Vec<f64>,
    /// `\int q^2 C dq` over each interval (the i-th from sample i-1 to i; the first 0).
    i2: Vec<f64>,
    modulus: f64,
    correction: Correction,
    gamma: f64,
}

/// The theory at one nominal pressure.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, JsonSchema)]
pub struct PerssonPoint {
    /// Nominal pressure p, Pa.
    #[schemars(extend("x-unit" = "Pa"))]
    pub pressure: f64,
    /// Relative contact area A/A0 at the spectrum's full magnification.
    pub area_fraction: f64,
    /// Mean interfacial separation u, m.
    #[schemars(extend("x-unit" = "m"))]
    pub separation: f64,
    /// Normal contact stiffness per unit area K = -dp/du, Pa/m.
    #[schemars(extend("x-unit" = "Pa/m"))]
    pub stiffness: f64,
    /// Elastic energy per unit area U, J/m^2.
    #[schemars(extend("x-unit" = "J/m^2"))]
    pub elastic_energy: f64,
}

/// One march: A/A0, U and dU/dp at one pressure.
#[derive(Debug, Clone, Copy, Default)]
struct March {
    area: f64,
    energy: f64,
    denergy: f64,
}

/// Log-spaced points a decade of pressure on which `U` is integrated for `u`.
const PER_DECADE: f64 = 24.0;
/// Most decades of pressure between the smallest asked and full contact (the
/// separation's grid has 24 points a decade).
pub const MAX_DECADES: f64 = 40.0;
/// `u` is integrated up to where `p / sqrt(2 V_c)` is this (erf is 1 to 1e-300 there; the
/// rest of the integral is `U / p` at that end).
const TOP: f64 = 30.0;

fn fail<T>(text: String) -> Result<T, TraceError> {
    Err(TraceError(Message::text(text)))
}

impl PerssonTheory {
    /// The theory on `spectrum` with contact modulus `modulus` (Pa), `correction` and its
    /// `gamma` (the correction's default if `None`; in (0, 1]).
    pub fn new(
        spectrum: &Spectrum,
        modulus: f64,
        correction: Correction,
        gamma: Option<f64>,
    ) -> Result<Self, TraceError> {
        if !(modulus.is_finite() && modulus > 0.0) {
            return fail(format!(
                "modulus: the contact modulus E* must be positive, got {modulus}"
            ));
        }
        let gamma = gamma.unwrap_or(default_gamma(correction));
        if !(gamma.is_finite() && gamma > 0.0 && gamma <= 1.0) {
            return fail(format!(
                "gamma: the correction's gamma must be in (0, 1], got {gamma}"
            ));
        }
        let m2 = spectrum.cumulative(2);
        let m1 = spectrum.cumulative(1);
        if m2.last().is_none_or(|v| *v <= 0.0) {
            return fail("the spectrum has no slope (M_2 = 0): no contact area follows".into());
        }
        let vc = m2.iter().map(|m| modulus * modulus * m / 4.0).collect();
        let mut i2 = vec![0.0];
        i2.extend(
            m1.windows(2)
                .map(|w| (w[1] - w[0]) / (2.0 * std::f64::consts::PI)),
        );
        Ok(Self {
            m0: spectrum.cumulative(0),
            vc,
            i2,
            modulus,
            correction,
            gamma,
        })
    }

    fn s(&self, p: f64) -> f64 {
        let g = self.gamma;
        match self.correction {
            Correction::Persson2001 => 1.0,
            Correction::YangPersson2008 => g + (1.0 - g) * p * p,
            Correction::WangMuser2017 => g - 2.0 / 9.0 * p * p + (11.0 / 9.0 - g) * p.powi(4),
        }
    }

    /// The variance of the contact pressure at full magnification of the flattened
    /// surface, `V_c`, Pa^2.
    pub fn full_contact_variance(&self) -> f64 {
        *self.vc.last().unwrap_or(&0.0)
    }

    fn s_prime(&self, p: f64) -> f64 {
        let g = self.gamma;
        match self.correction {
            Correction::Persson2001 => 0.0,
            Correction::YangPersson2008 => 2.0 * (1.0 - g) * p,
            Correction::WangMuser2017 => -4.0 / 9.0 * p + 4.0 * (11.0 / 9.0 - g) * p.powi(3),
        }
    }

    /// `(A/A0, U)` at nominal pressure `p`.
    fn march(&self, p: f64) -> (f64, f64) {
        let m = self.march_with_slope(p);
        (m.area, m.energy)
    }

    /// The march over the spectrum's samples at nominal pressure `p`: `dV = S dV_c` in
    /// each interval with `S` at the interval's middle extrapolated from the two samples
    /// before (the variable-step second-order rule of Adams and Bashforth: one `erf` a
    /// sample), the trapezoidal rule for `U`'s integrand `P S`, with the derivatives of `P`, `V` and `U` in `p` carried along
    /// (forward mode: the exact derivatives of the discrete scheme).
    fn march_with_slope(&self, p: f64) -> March {
        self.march_recording(p, None)
    }

    /// [`Self::march_with_slope`], pushing A/A0 at every sample onto `areas` if given.
    fn march_recording(&self, p: f64, mut areas: Option<&mut Vec<f64>>) -> March {
        if p <= 0.0 {
            if let Some(a) = areas {
                a.clear();
                a.resize(self.vc.len(), 0.0);
            }
            return March::default();
        }
        if let Some(a) = areas.as_deref_mut() {
            a.clear();
            a.push(1.0);
        }
        let two_over_root_pi = 2.0 / std::f64::consts::PI.sqrt();
        let (mut v, mut dv) = (0.0, 0.0);
        let (mut area, mut darea) = (1.0, 0.0);
        let (mut ps, mut dps) = (1.0, 0.0);
        let (mut energy, mut denergy) = (0.0, 0.0);
        // (S, dS/dp, dV_c) of the interval before
        let mut before: Option<(f64, f64, f64)> = None;
        for i in 1..self.vc.len() {
            let dvc = self.vc[i] - self.vc[i - 1];
            if dvc > 0.0 {
                match self.correction {
                    Correction::Persson2001 => {
                        let w = 2.0 * self.vc[i];
                        let x = p / w.sqrt();
                        area = libm::erf(x);
                        darea = two_over_root_pi * (-x * x).exp() / w.sqrt();
                        v = self.vc[i];
                    }
                    _ => {
                        // S at the interval's middle, extrapolated from the two samples
                        // before (second order, one erf a sample; at the first interval
                        // S at its start)
                        let (s0, ds0) = (self.s(area), self.s_prime(area) * darea);
                        let (mut sm, mut dsm) = (s0, ds0);
                        if let Some((s1, ds1, dvc1)) = before {
                            // at most one interval before's change: a measured spectrum's
                            // increments jump (a tiny one before a large one would fling
                            // the extrapolation); a smooth one's ratio is near 1/2
                            let r = (0.5 * dvc / dvc1).min(1.0);
                            sm = (s0 + (s0 - s1) * r).clamp(0.0, 1.0);
                            dsm = ds0 + (ds0 - ds1) * r;
                        }
                        before = Some((s0, ds0, dvc));
                        let w = v + dvc * sm;
                        let dw = dv + dvc * dsm;
                        let r = (2.0 * w).sqrt().recip();
                        let x = p * r;
                        area = libm::erf(x);
                        darea = two_over_root_pi * (-x * x).exp() * (r - x * dw * r * r);
                        v = w;
                        dv = dw;
                    }
                }
            }
            if let Some(a) = areas.as_deref_mut() {
                a.push(area);
            }
            let s = self.s(area);
            let next = area * s;
            let dnext = (s + area * self.s_prime(area)) * darea;
            energy += self.i2[i] * 0.5 * (ps + next);
            denergy += self.i2[i] * 0.5 * (dps + dnext);
            ps = next;
            dps = dnext;
        }
        let c = 0.5 * std::f64::consts::PI * self.modulus;
        March {
            area,
            energy: c * energy,
            denergy: c * denergy,
        }
    }

    /// A/A0 at nominal pressure `p` (Pa).
    pub fn area(&self, p: f64) -> f64 {
        self.march(p).0
    }

    /// The elastic energy per unit area at `p`, J/m^2.
    pub fn energy(&self, p: f64) -> f64 {
        self.march(p).1
    }

    /// A/A0, u, K and U at each of `pressures` (Pa, each positive and finite); refused
    /// otherwise, naming the pressure.
    ///
    /// `u(p) = \int_p^inf U / p'^2 dp' - U(p) / p` (by parts), in `s = ln p'` the integrand
    /// `f = U / p` with `df/ds = dU/dp - U / p` from the march: on the grid of the asked
    /// pressures and `PER_DECADE` log-spaced ones up to the top, each interval by the
    /// cubic Hermite rule `h (f_a + f_b) / 2 + h^2 (f'_a - f'_b) / 12`; past the top
    /// `U(top) / top`. `K = p / (dU/dp)`.
    pub fn curve(&self, pressures: &[f64]) -> Result<Vec<PerssonPoint>, TraceError> {
        use rayon::prelude::*;
        if let Some(p) = pressures.iter().find(|p| !(p.is_finite() && **p > 0.0)) {
            return fail(format!(
                "pressure: Persson's theory needs positive nominal pressures, got {p}"
            ));
        }
        let top = TOP * (2.0 * self.full_contact_variance()).sqrt();
        if !(top.is_finite() && top > 0.0) {
            return fail(format!(
                "the spectrum's contact pressure scale E* h'_rms is not finite ({top:e} Pa): \
                 check its values and the modulus"
            ));
        }
        let low = pressures.iter().copied().fold(top, f64::min);
        // the separation's grid runs from the smallest pressure to full contact: bounded
        let decades = (top / low).log10().max(0.0);
        if decades > MAX_DECADES {
            return fail(format!(
                "pressure: {low:e} Pa is more than {MAX_DECADES} decades below full contact \
                 ({top:e} Pa): give pressures the theory can resolve"
            ));
        }
        let mut grid: Vec<f64> = {
            let n = (decades * PER_DECADE).ceil().max(1.0) as usize;
            (0..=n)
                .map(|i| low * (top / low).powf(i as f64 / n as f64))
                .collect()
        };
        grid.extend(pressures.iter().copied());
        grid.sort_by(f64::total_cmp);
        grid.dedup();
        let marches: Vec<March> = grid.par_iter().map(|&p| self.march_with_slope(p)).collect();
        // the integral from each grid point to the top (or 0 past it)
        let f = |i: usize| marches[i].energy / grid[i];
        let df = |i: usize| marches[i].denergy - marches[i].energy / grid[i];
        let mut tail = vec![0.0; grid.len()];
        let t = grid.partition_point(|g| *g <= top).max(1) - 1;
        for i in (0..t).rev() {
            let h = (grid[i + 1] / grid[i]).ln();
            tail[i] =
                tail[i + 1] + h * (f(i) + f(i + 1)) / 2.0 + h * h * (df(i) - df(i + 1)) / 12.0;
        }
        let top_energy = marches[t].energy;
        let top_p = grid[t];
        let mut out = Vec::with_capacity(pressures.len());
        for &p in pressures {
            let i = grid.partition_point(|g| *g < p);
            let m = marches[i];
            let separation = if i >= t {
                // at or past the top: U rises to its full-contact value there
                ((self.full_energy() - m.energy).max(0.0)) / p
            } else {
                (tail[i] + top_energy / top_p - m.energy / p).max(0.0)
            };
            out.push(PerssonPoint {
                pressure: p,
                area_fraction: m.area,
                separation,
                stiffness: if m.denergy > 0.0 {
                    p / m.denergy
                } else {
                    f64::INFINITY
                },
                elastic_energy: m.energy,
            });
        }
        Ok(out)
    }

    /// The elastic energy per unit area of the flattened surface, `(pi E* / 2) \int q^2 C dq`.
    pub fn full_energy(&self) -> f64 {
        0.5 * std::f64::consts::PI * self.modulus * self.i2.iter().sum::<f64>()
    }

    /// The theory of the spectrum's part from sample `j` on (the wavelengths not yet
    /// resolved at magnification `q_j / q_0`), with the same modulus and correction.
    fn above(&self, j: usize) -> Self {
        let shift = |v: &[f64]| v[j..].iter().map(|x| x - v[j]).collect::<Vec<f64>>();
        let mut i2 = vec![0.0];
        i2.extend_from_slice(&self.i2[j + 1..]);
        Self {
            m0: shift(&self.m0),
            vc: shift(&self.vc),
            i2,
            modulus: self.modulus,
            correction: self.correction,
            gamma: self.gamma,
        }
    }

    /// Persson's distribution of the interfacial separations at each point of `points`
    /// (this theory's [`Self::curve`], whose separations it takes rather than computing
    /// them again), after Yang and Persson (2008) and Almqvist et al. (2011); derivation
    /// and decisions in docs/persson.md.
    ///
    /// On nodes `zeta_k` of the magnification (every sample, or every few for more than
    /// [`SEPARATION_NODES`]): the apparent contact area `A_k` (the march's `P` at `q_k`)
    /// and the mean separation inside it, `u1_k`, the theory on the spectrum's part above
    /// `q_k` at the local pressure `p A0 / A_k` (`u1_0 = u(p)`; 0 at the last node). The
    /// area leaving contact between two nodes, `A_k - A_(k+1)`, takes the volume
    /// `A_k u1_k - A_(k+1) u1_(k+1)` with it: that is its mean separation, and the bands'
    /// volumes sum to `u(p)` exactly. Within a band the separation is the folded Gaussian
    /// of the roughness the band does not resolve, RMS `h_k` with
    /// `h_k^2 = M_0 - (M_0(q_k) + M_0(q_(k+1))) / 2`.
    pub fn separation_distributions(
        &self,
        points: &[PerssonPoint],
    ) -> Result<Vec<SeparationDistribution>, TraceError> {
        use rayon::prelude::*;
        let full = points;
        let pressures: Vec<f64> = points.iter().map(|p| p.pressure).collect();
        let pressures = &pressures[..];
        let last = self.vc.len() - 1;
        let stride = last.div_ceil(SEPARATION_NODES).max(1);
        let mut nodes: Vec<usize> = (0..last).step_by(stride).collect();
        nodes.push(last);
        // A/A0 at every node, each pressure
        let areas: Vec<Vec<f64>> = pressures
            .par_iter()
            .map(|&p| {
                let mut a = Vec::with_capacity(self.vc.len());
                self.march_recording(p, Some(&mut a));
                nodes.iter().map(|&j| a[j]).collect()
            })
            .collect();
        // u1 at every inner node, each pressure: the theory above the node at p / A
        let inner: Vec<Vec<f64>> = nodes[1..nodes.len() - 1]
            .par_iter()
            .enumerate()
            .map(|(k, &j)| {
                let theory = self.above(j);
                let k = k + 1;
                let (asked, local): (Vec<usize>, Vec<f64>) = pressures
                    .iter()
                    .enumerate()
                    .filter(|(i, _)| areas[*i][k] > 0.0)
                    .map(|(i, p)| (i, p / areas[i][k]))
                    .filter(|(_, p)| p.is_finite())
                    .unzip();
                let mut u1 = vec![0.0; pressures.len()];
                if theory.full_contact_variance() > 0.0 && !local.is_empty() {
                    let points = theory.curve(&local)?;
                    for (i, point) in asked.iter().zip(points) {
                        u1[*i] = point.separation;
                    }
                }
                Ok(u1)
            })
            .collect::<Result<_, TraceError>>()?;
        let total = *self.m0.last().unwrap_or(&0.0);
        let out = pressures
            .iter()
            .enumerate()
            .map(|(i, &p)| {
                let a = &areas[i];
                let u1 = |k: usize| {
                    if k == 0 {
                        full[i].separation
                    } else if k == nodes.len() - 1 {
                        0.0
                    } else {
                        inner[k - 1][i]
                    }
                };
                // bands from node to node, each widened until the apparent contact has
                // fallen by MIN_BAND_DROP of itself: the fresh start of the theory above a
                // node is an approximation whose volume differs from the one before by
                // ~1e-4 of u, which a band of a tiny share would turn into a huge mean
                let mut bands = Vec::new();
                let mut start = 0;
                let (mut share_width, mut share_sum) = (0.0, 0.0);
                for k in 0..nodes.len() - 1 {
                    let part = (a[k] - a[k + 1]).max(0.0);
                    let unresolved = total - 0.5 * (self.m0[nodes[k]] + self.m0[nodes[k + 1]]);
                    share_width += part * unresolved.max(0.0);
                    share_sum += part;
                    let last_band = k + 1 == nodes.len() - 1;
                    if a[start] - a[k + 1] < MIN_BAND_DROP * a[start] && !last_band {
                        continue;
                    }
                    let share = a[start] - a[k + 1];
                    if share > 0.0 {
                        let volume = a[start] * u1(start) - a[k + 1] * u1(k + 1);
                        bands.push(SeparationBand {
                            share,
                            mean: (volume / share).max(0.0),
                            width: (share_width / share_sum.max(f64::MIN_POSITIVE)).sqrt(),
                        });
                    }
                    start = k + 1;
                    share_width = 0.0;
                    share_sum = 0.0;
                }
                SeparationDistribution {
                    pressure: p,
                    contact: a[nodes.len() - 1],
                    separation: full[i].separation,
                    bands,
                }
            })
            .collect();
        Ok(out)
    }
}

/// Most nodes of the magnification in [`PerssonTheory::separation_distributions`] (a
/// spectrum of more samples takes every few).
pub const SEPARATION_NODES: usize = 96;

/// A band of [`PerssonTheory::separation_distributions`] spans nodes until the apparent
/// contact has fallen by this share of itself (or the spectrum ends).
pub const MIN_BAND_DROP: f64 = 0.01;

/// One band of Persson's distribution of interfacial separations: the area that comes
/// out of contact between two nodes of the magnification.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, JsonSchema)]
pub struct SeparationBand {
    /// Its share of the nominal area.
    pub share: f64,
    /// The mean separation over it, m.
    #[schemars(extend("x-unit" = "m"))]
    pub mean: f64,
    /// The RMS height of the roughness it does not resolve (its separations' spread
    /// before folding at zero), m.
    #[schemars(extend("x-unit" = "m"))]
    pub width: f64,
}

/// Persson's distribution of the interfacial separations at one nominal pressure:
/// `P(u) = (A/A0) delta(u) + sum_k s_k [phi((u - m_k) / h_k) + phi((u + m_k) / h_k)] / h_k`
/// for `u >= 0` (`phi` the standard normal density; `s_k`, `m_k`, `h_k` a band's share,
/// mean and width). Its shares and `A/A0` sum to 1.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct SeparationDistribution {
    /// Nominal pressure p, Pa.
    #[schemars(extend("x-unit" = "Pa"))]
    pub pressure: f64,
    /// A/A0: the share at zero separation.
    pub contact: f64,
    /// The theory's mean interfacial separation u(p), m (the bands' volumes sum to it).
    #[schemars(extend("x-unit" = "m"))]
    pub separation: f64,
    /// The bands out of contact.
    pub bands: Vec<SeparationBand>,
}

impl SeparationDistribution {
    /// The mean of `f(u)` over the separations out of contact, `\int_0^inf f(u) P(u) du`
    /// without the contact's share, each band's folded Gaussian by `band(mean, width)`.
    pub fn over_bands(&self, band: impl Fn(f64, f64) -> f64) -> f64 {
        self.bands
            .iter()
            .map(|b| b.share * band(b.mean, b.width))
            .sum()
    }

    /// The mean separation of the folded distribution, m (at least `separation`: folding
    /// at zero moves the bands' negative tails up).
    pub fn folded_mean(&self) -> f64 {
        self.over_bands(|m, h| {
            if h <= 0.0 {
                return m;
            }
            let x = m / (h * std::f64::consts::SQRT_2);
            h * (2.0 / std::f64::consts::PI).sqrt() * (-x * x).exp() + m * libm::erf(x)
        })
    }
}

/// Persson's theory as the full model's local law (`asperity_model = "persson"`): the
/// mean interfacial separation `u(p)` of the spectrum, inverted, is the pressure `P(Y)` of
/// a surface element at the local separation `Y` (decision, docs/persson.md: the full
/// model's mean-plane separation is taken as Persson's mean interfacial separation; at
/// large separations they agree).
///
/// Built once from a table of the theory at [`LAW_PER_DECADE`] pressures a decade from
/// `1e-7 E* h'_rms` to `1e-2 E* h'_rms` and three times as many from there to
/// `10 E* h'_rms` (A/A0 is `erf(14)`, 1, there): `ln p` against `u`
/// by the cubic Hermite rule with the exact slopes `d ln p / du = -K / p`; beyond the
/// smallest pressure `ln p` goes on straight with its slope there (Persson's exponential
/// regime, `p ~ exp(-u / u_0)`), beyond the largest `p` linearly with the stiffness there
/// (the contact is full: a spring). The contact area is `ln A`
/// linear in `u` between the nodes; the spots' conductance is Barber's `k_s K / E*`.
///
/// The theory is homogeneous in the heights: the spectrum scaled by `s^2` has
/// `u_s(p) = s u(p / s)`, so the law at another roughness (the solver's continuation) is
/// the same table scaled, `P_s(Y) = s P(Y / s)`, exactly.
#[derive(Debug, Clone, PartialEq)]
pub struct PerssonLaw {
    /// Separations of the nodes at scale 1, increasing, m.
    u: Vec<f64>,
    /// `ln p` at the nodes (decreasing).
    lnp: Vec<f64>,
    /// `d ln p / du = -K / p` at the nodes, 1/m.
    slope: Vec<f64>,
    /// `ln (A/A0)` at the nodes.
    ln_area: Vec<f64>,
    /// The RMS height of the spectrum the table is of, m.
    roughness: f64,
    /// The scale `s` of the heights (the law's roughness over the table's).
    scale: f64,
    modulus: f64,
}

/// Table points a decade of pressure of [`PerssonLaw`] below `1e-2 E* h'_rms` (three
/// times as many above): off the nodes the law gives back the theory's `p` within 1e-6
/// and `K` within 1e-5 below `0.1 E* h'_rms`, within 2e-3 up to `0.9 E* h'_rms` (tested).
pub const LAW_PER_DECADE: usize = 16;

impl PerssonTheory {
    /// The theory as a local law of the full model ([`PerssonLaw`]), for a spectrum of
    /// RMS height `roughness` (m) and RMS gradient `gradient` (the spectrum's).
    pub fn law(&self, roughness: f64, gradient: f64) -> Result<PerssonLaw, TraceError> {
        if !(roughness.is_finite() && roughness > 0.0 && gradient.is_finite() && gradient > 0.0) {
            return fail(format!(
                "the spectrum's h_rms ({roughness} m) and h'_rms ({gradient}) must be positive"
            ));
        }
        let scale = self.modulus * gradient;
        // LAW_PER_DECADE up to 1e-2 E* h'_rms, three times as many above, where the
        // contact fills and u falls to zero
        let range = |lo: f64, hi: f64, per_decade: usize| {
            let n = ((hi / lo).log10() * per_decade as f64).round() as usize;
            (0..n).map(move |i| lo * (hi / lo).powf(i as f64 / n as f64))
        };
        let mut pressures: Vec<f64> = range(1e-7 * scale, 1e-2 * scale, LAW_PER_DECADE)
            .chain(range(1e-2 * scale, 10.0 * scale, 3 * LAW_PER_DECADE))
            .collect();
        pressures.push(10.0 * scale);
        let points = self.curve(&pressures)?;
        // increasing u: decreasing p
        let mut rows: Vec<&PerssonPoint> = points
            .iter()
            .filter(|p| p.separation > 0.0 && p.stiffness.is_finite() && p.area_fraction > 0.0)
            .collect();
        rows.reverse();
        if rows.len() < 4 || rows.windows(2).any(|w| w[1].separation <= w[0].separation) {
            return fail(
                "the spectrum's separation is not monotone over the law's pressures: refine \
                 its sampling"
                    .into(),
            );
        }
        Ok(PerssonLaw {
            u: rows.iter().map(|p| p.separation).collect(),
            lnp: rows.iter().map(|p| p.pressure.ln()).collect(),
            slope: rows.iter().map(|p| -p.stiffness / p.pressure).collect(),
            ln_area: rows.iter().map(|p| p.area_fraction.ln()).collect(),
            roughness,
            scale: 1.0,
            modulus: self.modulus,
        })
    }
}

impl PerssonLaw {
    /// `ln p`, `d ln p / du` and `ln (A/A0)` at separation `u` of the table (scale 1).
    fn at(&self, u: f64) -> (f64, f64, f64) {
        let n = self.u.len();
        if u <= self.u[0] {
            // past full contact: a spring of the top's stiffness K (linear in p, so it
            // stays finite however far the solver's trial separations go)
            let p0 = self.lnp[0].exp();
            let k = -self.slope[0] * p0;
            let p = p0 + k * (self.u[0] - u);
            return (p.ln(), -k / p, self.ln_area[0].min(0.0));
        }
        if u >= self.u[n - 1] {
            let d = u - self.u[n - 1];
            // the area falls with the pressure in the linear regime (A ~ p)
            return (
                self.lnp[n - 1] + self.slope[n - 1] * d,
                self.slope[n - 1],
                self.ln_area[n - 1] + self.slope[n - 1] * d,
            );
        }
        let i = self.u.partition_point(|v| *v <= u).clamp(1, n - 1) - 1;
        let (u0, u1) = (self.u[i], self.u[i + 1]);
        let h = u1 - u0;
        let t = (u - u0) / h;
        let (y0, y1, m0, m1) = (
            self.lnp[i],
            self.lnp[i + 1],
            self.slope[i],
            self.slope[i + 1],
        );
        let (t2, t3) = (t * t, t * t * t);
        let value = (2.0 * t3 - 3.0 * t2 + 1.0) * y0
            + (t3 - 2.0 * t2 + t) * h * m0
            + (-2.0 * t3 + 3.0 * t2) * y1
            + (t3 - t2) * h * m1;
        let derivative = ((6.0 * t2 - 6.0 * t) * y0
            + (3.0 * t2 - 4.0 * t + 1.0) * h * m0
            + (-6.0 * t2 + 6.0 * t) * y1
            + (3.0 * t2 - 2.0 * t) * h * m1)
            / h;
        let area = self.ln_area[i] + t * (self.ln_area[i + 1] - self.ln_area[i]);
        (value, derivative, area)
    }

    /// The law's RMS height, m.
    pub fn roughness(&self) -> f64 {
        self.roughness * self.scale
    }
}

impl crate::mechanics::micro::MicrocontactLaw for PerssonLaw {
    fn pressure(&self, separation: f64) -> (f64, f64) {
        let s = self.scale;
        let (lnp, slope, _) = self.at(separation / s);
        let p = lnp.exp();
        // P_s(Y) = s P(Y / s): dP_s/dY = P'(Y / s) = P slope
        (s * p, p * slope)
    }

    fn microcontacts(&self, separation: f64) -> crate::mechanics::micro::MicrocontactState {
        let (_, _, ln_area) = self.at(separation / self.scale);
        // Persson's theory gives the area, not the spots: no count, no radius
        crate::mechanics::micro::MicrocontactState {
            real_area_ratio: ln_area.exp().min(1.0),
            density: 0.0,
            mean_radius: None,
            microhardness: None,
        }
    }

    fn pressure_ceiling(&self) -> f64 {
        f64::INFINITY
    }

    fn counts_spots(&self) -> bool {
        false
    }

    fn at_roughness(
        &self,
        roughness: f64,
    ) -> Result<
        std::sync::Arc<dyn crate::mechanics::micro::MicrocontactLaw>,
        roughcontact_core::ParamError,
    > {
        let roughness = roughcontact_core::check::positive(
            roughcontact_core::params::Param::Roughness,
            roughness,
        )?;
        Ok(std::sync::Arc::new(Self {
            scale: roughness / self.roughness,
            ..self.clone()
        }))
    }

    /// Barber's analogy: `k_s K / E*`, `K = -dP/dY`.
    fn spot_conductance(&self, separation: f64, conductivity: f64) -> Option<f64> {
        let (_, dp) = self.pressure(separation);
        Some(conductivity * (-dp) / self.modulus)
    }
}

#[cfg(test)]
mod tests;
