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
        if p <= 0.0 {
            return March::default();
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
                            let r = 0.5 * dvc / dvc1;
                            sm = (s0 + (s0 - s1) * r).max(0.0);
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
        let low = pressures.iter().copied().fold(top, f64::min);
        let mut grid: Vec<f64> = {
            let decades = (top / low).log10().max(0.0);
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
}

#[cfg(test)]
mod tests;
