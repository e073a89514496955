//! Elastic microcontacts: Greenwood and Williamson (1966), as used by Greenwood and Tripp
//! (1967) for rough spheres.
//!
//! Spherical summits of one radius `beta` and areal density `eta` (1/m^2), Gaussian summit
//! heights with the surface's RMS roughness `sigma` (GT's assumption `sigma_s = sigma`),
//! each summit a Hertz contact. With `h = Y / sigma`:
//!
//! * `P(Y) = (4/3) eta E' beta^(1/2) sigma^(3/2) F_3/2(h)`
//! * `n / A_a = eta F_0(h)`, `A_r / A_a = pi eta beta sigma F_1(h)`, mean contact radius
//!   `sqrt(beta sigma F_1(h) / F_0(h))`
//!
//! with `F_n(h) = int_h^inf (s - h)^n phi(s) ds`, `phi` the standard normal density, and
//! `dF_n/dh = -n F_(n-1)`. `F_0 = erfc(h/sqrt 2)/2` in closed form; `F_1/2`, `F_1`, `F_3/2`
//! are tabulated once (first use) as Chebyshev expansions of `ln F_n` on unit intervals of
//! `[-10, 10]` (degree 20, coefficients from double-exponential quadrature), and outside
//! by their asymptotic series: relative error under 1e-11 against 30-digit values (measured
//! 2.8e-12; tests).

use std::f64::consts::PI;
use std::sync::OnceLock;

use std::sync::Arc;

use crate::mechanics::micro::{MicrocontactLaw, MicrocontactState};
use roughcontact_core::check;
use roughcontact_core::error::ParamError;
use roughcontact_core::params::Param;
use roughcontact_core::{Metre, Pascal};

const H_MIN: f64 = -10.0;
const H_MAX: f64 = 10.0;
const PIECES: usize = 20;
const DEGREE: usize = 20;

/// Standard normal density.
fn phi(s: f64) -> f64 {
    (-0.5 * s * s).exp() / (2.0 * PI).sqrt()
}

/// `F_n(h)` by quadrature (slow; builds the tables and serves as a reference).
pub fn gw_integral_quadrature(n: f64, h: f64) -> f64 {
    use quadrature::double_exponential::integrate;
    if h >= 0.0 {
        // exp(-h^2/2) factored out: F = phi(h) int_0^T t^n exp(-t^2/2 - t h) dt.
        let f = |t: f64| t.powf(n) * (-0.5 * t * t - t * h).exp();
        let upper = 40.0;
        let split = 1.0 / (1.0 + h);
        let j =
            integrate(f, 0.0, split, 1e-18).integral + integrate(f, split, upper, 1e-18).integral;
        phi(h) * j
    } else {
        let f = |t: f64| t.powf(n) * phi(t + h);
        let peak = -h;
        let scale = peak.powf(n).max(1.0);
        integrate(f, 0.0, peak, 1e-17 * scale).integral
            + integrate(f, peak, peak + 40.0, 1e-17 * scale).integral
    }
}

/// Chebyshev pieces of `ln F_n` on `[H_MIN, H_MAX]`.
struct Table {
    coefficients: Vec<[f64; DEGREE + 1]>,
}

impl Table {
    fn build(n: f64) -> Self {
        let width = (H_MAX - H_MIN) / PIECES as f64;
        let m = DEGREE + 1;
        let coefficients = (0..PIECES)
            .map(|k| {
                let (a, b) = (H_MIN + k as f64 * width, H_MIN + (k + 1) as f64 * width);
                let values: Vec<f64> = (0..m)
                    .map(|j| {
                        let x = (PI * (j as f64 + 0.5) / m as f64).cos();
                        gw_integral_quadrature(n, 0.5 * (a + b) + 0.5 * (b - a) * x).ln()
                    })
                    .collect();
                let mut c = [0.0; DEGREE + 1];
                for (i, ci) in c.iter_mut().enumerate() {
                    let s: f64 = (0..m)
                        .map(|j| values[j] * (PI * i as f64 * (j as f64 + 0.5) / m as f64).cos())
                        .sum();
                    *ci = 2.0 * s / m as f64;
                }
                c[0] *= 0.5;
                c
            })
            .collect();
        Self { coefficients }
    }

    fn ln_value(&self, h: f64) -> f64 {
        let width = (H_MAX - H_MIN) / PIECES as f64;
        let k = (((h - H_MIN) / width) as usize).min(PIECES - 1);
        let a = H_MIN + k as f64 * width;
        let x = 2.0 * (h - a) / width - 1.0;
        // Clenshaw
        let c = &self.coefficients[k];
        let (mut b1, mut b2) = (0.0, 0.0);
        for &ci in c.iter().skip(1).rev() {
            let b0 = 2.0 * x * b1 - b2 + ci;
            b2 = b1;
            b1 = b0;
        }
        x * b1 - b2 + c[0]
    }
}

fn table(n: f64) -> &'static Table {
    static HALF: OnceLock<Table> = OnceLock::new();
    static ONE: OnceLock<Table> = OnceLock::new();
    static THREE_HALVES: OnceLock<Table> = OnceLock::new();
    if n < 0.75 {
        HALF.get_or_init(|| Table::build(0.5))
    } else if n < 1.25 {
        ONE.get_or_init(|| Table::build(1.0))
    } else {
        THREE_HALVES.get_or_init(|| Table::build(1.5))
    }
}

/// Generalised binomial coefficient `C(n, k)`.
fn binomial(n: f64, k: usize) -> f64 {
    (0..k).fold(1.0, |acc, i| acc * (n - i as f64) / (i as f64 + 1.0))
}

/// Asymptotic series for `h > 10`: `Gamma(n+1) phi(h) h^-(n+1) sum_k (-1)^k (n+1)_2k / (2^k k! h^2k)`.
fn upper_tail(n: f64, h: f64) -> f64 {
    let mut term = 1.0;
    let mut sum = 1.0;
    for k in 1..30 {
        let kk = k as f64;
        term *= -(n + 2.0 * kk - 1.0) * (n + 2.0 * kk) / (2.0 * kk * h * h);
        sum += term;
        if term.abs() < 1e-17 * sum.abs() {
            break;
        }
    }
    puruspe::gamma(n + 1.0) * phi(h) * h.powf(-(n + 1.0)) * sum
}

/// Asymptotic series for `h < -10`: `(-h)^n sum_k C(n, 2k) (2k-1)!! / h^2k` (the moments of
/// the normal; the neglected part is of order `phi(h)`).
fn lower_tail(n: f64, h: f64) -> f64 {
    let mut sum = 1.0;
    let mut double_factorial = 1.0;
    for k in 1..30 {
        double_factorial *= 2.0 * k as f64 - 1.0;
        let term = binomial(n, 2 * k) * double_factorial / h.powi(2 * k as i32);
        sum += term;
        if term.abs() < 1e-17 * sum.abs() {
            break;
        }
    }
    (-h).powf(n) * sum
}

/// `F_n(h) = int_h^inf (s - h)^n phi(s) ds` for `n` in {0, 1/2, 1, 3/2}.
///
/// ```
/// use roughcontact_model::mechanics::micro::elastic::gw_integral;
/// // F_1(0) = phi(0) = 1/sqrt(2 pi); F_3/2(0) = 0.43001999366...
/// assert!((gw_integral(1.0, 0.0) / 0.398_942_280_401_432_7 - 1.0).abs() < 1e-11);
/// assert!((gw_integral(1.5, 0.0) / 0.430_019_993_662_259_8 - 1.0).abs() < 1e-11);
/// ```
pub fn gw_integral(n: f64, h: f64) -> f64 {
    if n == 0.0 {
        return 0.5 * libm::erfc(h / std::f64::consts::SQRT_2);
    }
    if h > H_MAX {
        upper_tail(n, h)
    } else if h < H_MIN {
        lower_tail(n, h)
    } else {
        table(n).ln_value(h).exp()
    }
}

/// The Greenwood-Williamson elastic law.
#[derive(Debug, Clone, PartialEq)]
pub struct ElasticLaw {
    roughness: Metre,
    modulus: Pascal,
    summit_radius: Metre,
    summit_density: f64,
    /// `(4/3) eta E' beta^(1/2) sigma^(3/2)`, Pa.
    scale: Pascal,
}

impl ElasticLaw {
    /// Elastic asperities: roughness `sigma` (m, > 0), summit radius `beta` (m, > 0),
    /// summit density `eta` (1/m^2, > 0), effective modulus `E'` (Pa, > 0).
    pub fn new(
        roughness: Metre,
        summit_radius: Metre,
        summit_density: f64,
        modulus: Pascal,
    ) -> Result<Self, ParamError> {
        let roughness = check::positive(Param::Roughness, roughness)?;
        let summit_radius = check::positive(Param::SummitRadius, summit_radius)?;
        let summit_density = check::positive(Param::SummitDensity, summit_density)?;
        let modulus = check::positive(Param::Modulus, modulus)?;
        Ok(Self {
            roughness,
            modulus,
            summit_radius,
            summit_density,
            scale: 4.0 / 3.0
                * summit_density
                * modulus
                * summit_radius.sqrt()
                * roughness.powf(1.5),
        })
    }
}

impl MicrocontactLaw for ElasticLaw {
    fn pressure(&self, separation: Metre) -> (Pascal, f64) {
        let h = separation / self.roughness;
        let p = self.scale * gw_integral(1.5, h);
        let dp = -1.5 * self.scale * gw_integral(0.5, h) / self.roughness;
        (p, dp)
    }

    fn microcontacts(&self, separation: Metre) -> MicrocontactState {
        let h = separation / self.roughness;
        let (f0, f1) = (gw_integral(0.0, h), gw_integral(1.0, h));
        let radius = if f0 > 0.0 {
            (self.summit_radius * self.roughness * f1 / f0).sqrt()
        } else {
            0.0
        };
        MicrocontactState {
            real_area_ratio: PI * self.summit_density * self.summit_radius * self.roughness * f1,
            density: self.summit_density * f0,
            mean_radius: Some(radius).filter(|r| r.is_finite()),
            microhardness: None,
        }
    }

    fn pressure_ceiling(&self) -> Pascal {
        f64::INFINITY
    }

    /// `N_a = eta sqrt(beta sigma) F_1/2(h)` (a Hertz spot's radius is `sqrt(beta omega)`).
    fn spot_conductance(&self, separation: Metre, conductivity: f64) -> Option<f64> {
        let h = separation / self.roughness;
        let radii = self.summit_density
            * (self.summit_radius * self.roughness).sqrt()
            * gw_integral(0.5, h);
        let ratio = self.microcontacts(separation).real_area_ratio;
        Some(crate::mechanics::micro::spot_conductance(
            conductivity,
            radii,
            ratio,
        ))
    }

    fn at_roughness(&self, roughness: Metre) -> Result<Arc<dyn MicrocontactLaw>, ParamError> {
        Ok(Arc::new(Self::new(
            roughness,
            self.summit_radius,
            self.summit_density,
            self.modulus,
        )?))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `(n, h, F_n(h))` at 30 digits, from scripts/gw_reference_values.py (mpmath).
    #[allow(clippy::excessive_precision)]
    const REFERENCE: &[(f64, f64, f64)] = &[
        (0.5, -10.0, 3.15828673588151865010663218641),
        (0.5, -6.0, 2.44074445142828028844342443739),
        (0.5, -3.0, 1.70413200192045061943893331525),
        (0.5, -1.0, 0.900602931270316304577074121369),
        (0.5, -0.25, 0.524412356109336767792845474416),
        (0.5, 0.0, 0.411089479331229276168302385302),
        (0.5, 0.5, 0.225335581697311613310380381893),
        (0.5, 1.0, 0.104153675307857693919372132125),
        (0.5, 2.0, 0.0124800402964390667971733395184),
        (0.5, 3.5, 0.000104071452907732349113548554654),
        (0.5, 5.0, 0.000000110145632077892806405597678739),
        (0.5, 7.5, 1.0175533466238800026862010754e-14),
        (0.5, 10.0, 2.11747929914161088206153110735e-24),
        (1.0, -10.0, 10.0000000000000000000000007475),
        (1.0, -6.0, 6.00000000015635697959709664279),
        (1.0, -3.0, 3.00038215431704772359564690839),
        (1.0, -1.0, 1.08331547058768629838306273857),
        (1.0, -0.25, 0.536344698223580138001439200991),
        (1.0, 0.0, 0.398942280401432677939946059934),
        (1.0, 0.5, 0.197796557401306029593532746901),
        (1.0, 1.0, 0.0833154705876862983830627385676),
        (1.0, 2.0, 0.00849070261682963754999892607765),
        (1.0, 3.5, 0.0000584809184214224383764523577633),
        (1.0, 5.0, 0.0000000534616553383281495394779692332),
        (1.0, 7.5, 4.11517783458376550491481864249e-15),
        (1.0, 10.0, 7.47456025458932803656903284426e-25),
        (1.5, -10.0, 31.7415877097263165508579659576),
        (1.5, -6.0, 14.8508644729108952781395861874),
        (1.5, -3.0, 5.41837727651169536519321372235),
        (1.5, -1.0, 1.40459747047395242273796832667),
        (1.5, -0.25, 0.605082679983616535577595134153),
        (1.5, 0.0, 0.430019993662259767688101812233),
        (1.5, 0.5, 0.195203603743790629885598499267),
        (1.5, 1.0, 0.0756681773909750714382575945113),
        (1.5, 2.0, 0.00664817762358709314320457667252),
        (1.5, 3.5, 0.0000382270777609610956983346024306),
        (1.5, 5.0, 0.0000000303385056187848485099994413406),
        (1.5, 7.5, 1.95305970285961343736387978911e-15),
        (1.5, 10.0, 3.10120650867316905638020842454e-25),
    ];

    #[test]
    fn against_30_digit_values() {
        let mut worst = 0.0f64;
        for &(n, h, want) in REFERENCE {
            let got = gw_integral(n, h);
            let err = (got / want - 1.0).abs();
            worst = worst.max(err);
            // Issue #5: relative error under 1e-10 for h from -10 to 10.
            assert!(err < 1e-10, "F_{n}({h}) = {got:e}, want {want:e}: {err:e}");
        }
        println!("worst relative error against mpmath: {worst:e}");
    }

    #[test]
    fn asymptotes_and_continuity_at_the_table_ends() {
        for n in [0.5, 1.0, 1.5] {
            for h in [H_MIN, H_MAX] {
                let inside = table(n).ln_value(h).exp();
                let outside = if h > 0.0 {
                    upper_tail(n, h)
                } else {
                    lower_tail(n, h)
                };
                assert!((inside / outside - 1.0).abs() < 1e-10, "n {n} h {h}");
            }
            // Far tails: decay like phi(h) h^-(n+1) Gamma(n+1); grow like (-h)^n.
            let h = 30.0;
            let lead = puruspe::gamma(n + 1.0) * phi(h) / h.powf(n + 1.0);
            assert!((gw_integral(n, h) / lead - 1.0).abs() < 0.01);
            assert!((gw_integral(n, -1e3) / 1e3f64.powf(n) - 1.0).abs() < 1e-5);
        }
        // F_1 = phi(h) - h F_0(h) (closed form) where it does not cancel.
        for h in [-3.0, 0.0, 2.0] {
            let closed = phi(h) - h * gw_integral(0.0, h);
            assert!((gw_integral(1.0, h) / closed - 1.0).abs() < 1e-12);
        }
    }

    #[test]
    fn derivative_relation() {
        // dF_3/2 / dh = -(3/2) F_1/2, dF_1/dh = -F_0.
        for h in [-5.0, -1.0, 0.3, 2.0, 6.0] {
            let d = 1e-5;
            let fd = (gw_integral(1.5, h + d) - gw_integral(1.5, h - d)) / (2.0 * d);
            assert!(
                (fd / (-1.5 * gw_integral(0.5, h)) - 1.0).abs() < 1e-8,
                "{h}"
            );
            let fd1 = (gw_integral(1.0, h + d) - gw_integral(1.0, h - d)) / (2.0 * d);
            assert!((fd1 / (-gw_integral(0.0, h)) - 1.0).abs() < 1e-8, "{h}");
        }
    }

    #[test]
    fn law_and_refusals() {
        let law = ElasticLaw::new(1e-6, 20e-6, 1e10, 100e9).unwrap();
        let (p, dp) = law.pressure(0.0);
        assert!(p > 0.0 && dp < 0.0);
        let m = law.microcontacts(-1e-6);
        assert!(m.real_area_ratio > 0.0 && m.density > 0.0 && m.microhardness.is_none());
        assert!(ElasticLaw::new(1e-6, -1.0, 1e10, 100e9).is_err());
        assert!(ElasticLaw::new(1e-6, 1e-5, 0.0, 100e9).is_err());
    }
}
