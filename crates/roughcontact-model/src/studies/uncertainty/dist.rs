//! Input distributions: normal, lognormal, uniform, triangular, truncated to a parameter's
//! physical range ([`Support`]) by inverse-CDF sampling.

use schemars::JsonSchema;
use serde::Serialize;

use roughcontact_core::error::ParamError;
use roughcontact_core::params::{Key, Kind, Name, Support};
use roughcontact_core::units::{self, Quantity};

/// The shape of a distribution.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Shape {
    /// Normal with a mean and a standard deviation.
    Normal,
    /// Lognormal with the mean and standard deviation of the variable itself (not of its
    /// logarithm).
    Lognormal,
    /// Uniform between a lower and an upper bound.
    Uniform,
    /// Triangular with a lower bound, a mode and an upper bound.
    Triangular,
}

/// A distribution of one input, SI. Parameters by shape: normal and lognormal `mean`,
/// `std`; uniform `lower`, `upper`; triangular `lower`, `mode`, `upper`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, JsonSchema)]
pub struct Distribution {
    /// Shape.
    pub shape: Shape,
    /// Mean (normal, lognormal).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mean: Option<f64>,
    /// Standard deviation (normal, lognormal).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub std: Option<f64>,
    /// Lower bound (uniform, triangular).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub lower: Option<f64>,
    /// Mode (triangular).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mode: Option<f64>,
    /// Upper bound (uniform, triangular).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub upper: Option<f64>,
}

/// The standard normal CDF.
pub fn normal_cdf(z: f64) -> f64 {
    0.5 * libm::erfc(-z / std::f64::consts::SQRT_2)
}

/// The standard normal quantile, `u` in (0, 1): puruspe's inverse erfc (its own erfc
/// inside limits it to about 1e-9), polished by one Newton step on libm's erfc (about
/// 1.5e-16), which squares the error.
pub fn normal_quantile(u: f64) -> f64 {
    let z = -std::f64::consts::SQRT_2 * puruspe::inverfc(2.0 * u);
    let density = (-0.5 * z * z).exp() / (2.0 * std::f64::consts::PI).sqrt();
    if density > 0.0 && z.is_finite() {
        z - (normal_cdf(z) - u) / density
    } else {
        z
    }
}

/// The quantile of Student's t distribution with `nu > 0` degrees of freedom, `p` in (0, 1):
/// by the inverse regularised incomplete beta function (`t^2 = nu (1 - x) / x` with `x =
/// I^-1_{2 min(p, 1 - p)}(nu / 2, 1 / 2)`), the sign of `p - 1/2`; the normal's beyond
/// `nu = 1e7`, where the two agree to 1e-7. NaN for `p` or `nu` outside their ranges.
pub fn student_t_quantile(p: f64, nu: f64) -> f64 {
    if !(p > 0.0 && p < 1.0 && nu > 0.0) {
        return f64::NAN;
    }
    if nu > 1e7 {
        return normal_quantile(p);
    }
    // the median exactly (the beta quantile at 1 is t = 0 only to roundoff)
    if (p - 0.5).abs() < f64::EPSILON {
        return 0.0;
    }
    let tail = 2.0 * p.min(1.0 - p);
    let x = puruspe::invbetai(tail, 0.5 * nu, 0.5);
    let t = (nu * (1.0 - x) / x).sqrt();
    if p < 0.5 {
        -t
    } else {
        t
    }
}

impl Distribution {
    fn two(shape: Shape, a: f64, b: f64) -> Self {
        let mut d = Self {
            shape,
            mean: None,
            std: None,
            lower: None,
            mode: None,
            upper: None,
        };
        match shape {
            Shape::Normal | Shape::Lognormal => {
                d.mean = Some(a);
                d.std = Some(b);
            }
            Shape::Uniform | Shape::Triangular => {
                d.lower = Some(a);
                d.upper = Some(b);
            }
        }
        d
    }

    /// Normal with `mean` and standard deviation `std` (> 0).
    pub fn normal(key: impl Into<Name>, mean: f64, std: f64) -> Result<Self, ParamError> {
        Self::two(Shape::Normal, mean, std).checked(key.into())
    }

    /// Lognormal with the variable's `mean` (> 0) and standard deviation `std` (> 0).
    pub fn lognormal(key: impl Into<Name>, mean: f64, std: f64) -> Result<Self, ParamError> {
        Self::two(Shape::Lognormal, mean, std).checked(key.into())
    }

    /// Uniform on `[lower, upper]`, `lower < upper`.
    pub fn uniform(key: impl Into<Name>, lower: f64, upper: f64) -> Result<Self, ParamError> {
        Self::two(Shape::Uniform, lower, upper).checked(key.into())
    }

    /// Triangular on `[lower, upper]` with its peak at `mode`.
    pub fn triangular(
        key: impl Into<Name>,
        lower: f64,
        mode: f64,
        upper: f64,
    ) -> Result<Self, ParamError> {
        let mut d = Self::two(Shape::Triangular, lower, upper);
        d.mode = Some(mode);
        d.checked(key.into())
    }

    fn checked(self, name: Name) -> Result<Self, ParamError> {
        let all = [self.mean, self.std, self.lower, self.mode, self.upper];
        if let Some(v) = all.iter().flatten().find(|v| !v.is_finite()) {
            return Err(ParamError::invalid(
                name,
                *v,
                "a distribution's parameters must be finite",
            ));
        }
        match self.shape {
            Shape::Normal | Shape::Lognormal => {
                let (mean, std) = (self.mean.unwrap_or(0.0), self.std.unwrap_or(0.0));
                if std <= 0.0 {
                    return Err(ParamError::invalid(
                        name,
                        std,
                        "the standard deviation of its distribution must be > 0",
                    ));
                }
                if self.shape == Shape::Lognormal && mean <= 0.0 {
                    return Err(ParamError::invalid(
                        name,
                        mean,
                        "the mean of a lognormal distribution must be > 0",
                    ));
                }
            }
            Shape::Uniform | Shape::Triangular => {
                let (lo, hi) = (self.lower.unwrap_or(0.0), self.upper.unwrap_or(0.0));
                if lo >= hi {
                    return Err(ParamError::invalid(
                        name,
                        hi,
                        format!(
                            "the upper bound of its distribution must exceed the lower bound {lo}"
                        ),
                    ));
                }
                if let Some(m) = self.mode {
                    if !(lo..=hi).contains(&m) {
                        return Err(ParamError::invalid(
                            name,
                            m,
                            format!(
                                "the mode of a triangular distribution must lie in [{lo}, {hi}]"
                            ),
                        ));
                    }
                }
            }
        }
        Ok(self)
    }

    /// Reads a distribution of `key` from text, numbers in SI or with the key's units:
    ///
    /// * `10%`: normal about `base` (the case's value) with a standard deviation of 10 %
    ///   of it;
    /// * `normal:MEAN:STD`, `lognormal:MEAN:STD` (STD may be `P%` of MEAN),
    ///   `uniform:LOWER:UPPER`, `triangular:LOWER:MODE:UPPER`;
    /// * `normal:P%`, `lognormal:P%` (about `base`, standard deviation P % of it),
    ///   `uniform:P%` and `triangular:P%` (`base` +- P %, the mode at `base`).
    pub fn parse(key: Key, text: &str, base: Option<f64>) -> Result<Self, ParamError> {
        let quantity = match key.param.info().kind {
            Kind::Quantity(q) => q,
            _ => Quantity::Length,
        };
        Self::parse_as(Name::Key(key), Some(quantity), text, base)
    }

    /// A distribution of a relative quantity that is no parameter (a calibration's fitted
    /// scatter), in the grammar of [`Distribution::parse`]; its numbers are fractions,
    /// written as numbers or as `P%` (`uniform:0.5%:100%` is `uniform:0.005:1`), and a
    /// relative spread has no base to be taken about.
    pub fn parse_fraction(name: Name, text: &str) -> Result<Self, ParamError> {
        Self::parse_as(name, None, text, None)
    }

    /// The grammar of [`Distribution::parse`], its numbers read in `quantity` (`None`: a
    /// fraction, `P%` allowed).
    fn parse_as(
        name: Name,
        quantity: Option<Quantity>,
        text: &str,
        base: Option<f64>,
    ) -> Result<Self, ParamError> {
        let unreadable = |why: String| ParamError::Unreadable {
            param: name,
            text: text.to_string(),
            why,
        };
        let fields: Vec<&str> = text.trim().split(':').map(str::trim).collect();
        let number = |t: &str| -> Result<f64, ParamError> {
            match quantity {
                Some(q) => units::parse(t, q).map_err(|e| unreadable(e.reason().to_string())),
                None => units::parse_fraction(t).map_err(|e| unreadable(e.reason().to_string())),
            }
        };
        let percent = |t: &str| -> Option<Result<f64, ParamError>> {
            let p = t.strip_suffix('%')?;
            Some(
                p.trim()
                    .parse::<f64>()
                    .ok()
                    .filter(|p| p.is_finite() && *p > 0.0)
                    .map(|p| p / 100.0)
                    .ok_or_else(|| unreadable(format!("{t}: a percentage must be a number > 0"))),
            )
        };
        let base_value = || -> Result<f64, ParamError> {
            if quantity.is_none() {
                return Err(unreadable(
                    "a fraction's distribution takes its numbers (uniform:0.5%:100%, \
                     normal:0.1:0.02, ...), not a spread about a value"
                        .into(),
                ));
            }
            base.filter(|b| b.is_finite()).ok_or_else(|| {
                ParamError::missing(
                    name,
                    "a relative spread (P%) is taken about the case's value: give the case a \
                     value of this key, or an absolute distribution (normal:MEAN:STD, ...)",
                )
            })
        };
        let relative = |shape: Shape, p: f64| -> Result<Self, ParamError> {
            let b = base_value()?;
            let spread = p * b.abs();
            match shape {
                Shape::Normal => Self::normal(name, b, spread),
                Shape::Lognormal => Self::lognormal(name, b, spread),
                Shape::Uniform => Self::uniform(name, b - spread, b + spread),
                Shape::Triangular => Self::triangular(name, b - spread, b, b + spread),
            }
        };
        let shape = |s: &str| match s.to_ascii_lowercase().as_str() {
            "normal" | "gaussian" => Some(Shape::Normal),
            "lognormal" => Some(Shape::Lognormal),
            "uniform" => Some(Shape::Uniform),
            "triangular" => Some(Shape::Triangular),
            _ => None,
        };
        const FORMS: &str = "expected P% or normal:MEAN:STD, lognormal:MEAN:STD, \
                             uniform:LOWER:UPPER, triangular:LOWER:MODE:UPPER (or DIST:P%)";
        match fields.as_slice() {
            [one] => match percent(one) {
                Some(p) => relative(Shape::Normal, p?),
                None => Err(unreadable(FORMS.into())),
            },
            [s, rest @ ..] => {
                let shape = shape(s)
                    .ok_or_else(|| unreadable(format!("unknown distribution {s:?}: {FORMS}")))?;
                match (shape, rest) {
                    (_, [p]) if p.ends_with('%') => relative(shape, percent(p).unwrap_or(Ok(0.0))?),
                    (Shape::Normal | Shape::Lognormal, [m, s]) => {
                        let mean = number(m)?;
                        let std = match percent(s) {
                            Some(p) => p? * mean.abs(),
                            None => number(s)?,
                        };
                        match shape {
                            Shape::Normal => Self::normal(name, mean, std),
                            _ => Self::lognormal(name, mean, std),
                        }
                    }
                    (Shape::Uniform, [lo, hi]) => Self::uniform(name, number(lo)?, number(hi)?),
                    (Shape::Triangular, [lo, mode, hi]) => {
                        Self::triangular(name, number(lo)?, number(mode)?, number(hi)?)
                    }
                    _ => Err(unreadable(FORMS.into())),
                }
            }
            [] => Err(unreadable(FORMS.into())),
        }
    }

    /// (mu, s) of the logarithm of a lognormal variable with this mean and std.
    fn log_parameters(&self) -> (f64, f64) {
        let (m, sd) = (self.mean.unwrap_or(1.0), self.std.unwrap_or(0.0));
        let s2 = (sd / m).powi(2).ln_1p();
        (m.ln() - 0.5 * s2, s2.sqrt())
    }

    /// The cumulative distribution function at `x`.
    pub fn cdf(&self, x: f64) -> f64 {
        match self.shape {
            Shape::Normal => {
                if x == f64::INFINITY {
                    return 1.0;
                }
                normal_cdf((x - self.mean.unwrap_or(0.0)) / self.std.unwrap_or(1.0))
            }
            Shape::Lognormal => {
                if x <= 0.0 {
                    return 0.0;
                }
                let (mu, s) = self.log_parameters();
                normal_cdf((x.ln() - mu) / s)
            }
            Shape::Uniform => {
                let (lo, hi) = (self.lower.unwrap_or(0.0), self.upper.unwrap_or(1.0));
                ((x - lo) / (hi - lo)).clamp(0.0, 1.0)
            }
            Shape::Triangular => {
                let (a, c, b) = (
                    self.lower.unwrap_or(0.0),
                    self.mode.unwrap_or(0.5),
                    self.upper.unwrap_or(1.0),
                );
                if x <= a {
                    0.0
                } else if x >= b {
                    1.0
                } else if x <= c {
                    (x - a).powi(2) / ((b - a) * (c - a))
                } else {
                    1.0 - (b - x).powi(2) / ((b - a) * (b - c))
                }
            }
        }
    }

    /// The quantile at `u` in (0, 1).
    pub fn quantile(&self, u: f64) -> f64 {
        match self.shape {
            Shape::Normal => {
                self.mean.unwrap_or(0.0) + self.std.unwrap_or(1.0) * normal_quantile(u)
            }
            Shape::Lognormal => {
                let (mu, s) = self.log_parameters();
                (mu + s * normal_quantile(u)).exp()
            }
            Shape::Uniform => {
                let (lo, hi) = (self.lower.unwrap_or(0.0), self.upper.unwrap_or(1.0));
                lo + u * (hi - lo)
            }
            Shape::Triangular => {
                let (a, c, b) = (
                    self.lower.unwrap_or(0.0),
                    self.mode.unwrap_or(0.5),
                    self.upper.unwrap_or(1.0),
                );
                let fc = (c - a) / (b - a);
                if u < fc {
                    a + (u * (b - a) * (c - a)).sqrt()
                } else {
                    b - ((1.0 - u) * (b - a) * (b - c)).sqrt()
                }
            }
        }
    }

    /// The logarithm of the density at `x` (before truncation); `-inf` outside the
    /// support.
    pub fn ln_pdf(&self, x: f64) -> f64 {
        const LN_SQRT_2PI: f64 = 0.918_938_533_204_672_8;
        match self.shape {
            Shape::Normal => {
                let (m, sd) = (self.mean.unwrap_or(0.0), self.std.unwrap_or(1.0));
                let t = (x - m) / sd;
                -0.5 * t * t - sd.ln() - LN_SQRT_2PI
            }
            Shape::Lognormal => {
                if x <= 0.0 {
                    return f64::NEG_INFINITY;
                }
                let (mu, s) = self.log_parameters();
                let t = (x.ln() - mu) / s;
                -0.5 * t * t - s.ln() - x.ln() - LN_SQRT_2PI
            }
            Shape::Uniform => {
                let (lo, hi) = (self.lower.unwrap_or(0.0), self.upper.unwrap_or(1.0));
                if x < lo || x > hi {
                    f64::NEG_INFINITY
                } else {
                    -(hi - lo).ln()
                }
            }
            Shape::Triangular => {
                let (a, c, b) = (
                    self.lower.unwrap_or(0.0),
                    self.mode.unwrap_or(0.5),
                    self.upper.unwrap_or(1.0),
                );
                let f = if x < a || x > b {
                    0.0
                } else if x <= c {
                    2.0 * (x - a) / ((b - a) * (c - a))
                } else {
                    2.0 * (b - x) / ((b - a) * (b - c))
                };
                f.ln()
            }
        }
    }

    /// The mean of the distribution (before truncation).
    pub fn mean_value(&self) -> f64 {
        match self.shape {
            Shape::Normal | Shape::Lognormal => self.mean.unwrap_or(0.0),
            Shape::Uniform => 0.5 * (self.lower.unwrap_or(0.0) + self.upper.unwrap_or(0.0)),
            Shape::Triangular => {
                (self.lower.unwrap_or(0.0) + self.mode.unwrap_or(0.0) + self.upper.unwrap_or(0.0))
                    / 3.0
            }
        }
    }

    /// The variance of the distribution (before truncation).
    pub fn variance(&self) -> f64 {
        match self.shape {
            Shape::Normal | Shape::Lognormal => self.std.unwrap_or(0.0).powi(2),
            Shape::Uniform => {
                (self.upper.unwrap_or(0.0) - self.lower.unwrap_or(0.0)).powi(2) / 12.0
            }
            Shape::Triangular => {
                let (a, c, b) = (
                    self.lower.unwrap_or(0.0),
                    self.mode.unwrap_or(0.0),
                    self.upper.unwrap_or(0.0),
                );
                (a * a + b * b + c * c - a * b - a * c - b * c) / 18.0
            }
        }
    }
}

impl Truncated {
    /// The standard normal, untruncated.
    pub fn standard_normal() -> Self {
        Self {
            distribution: Distribution::two(Shape::Normal, 0.0, 1.0),
            support: Support::between(f64::NEG_INFINITY, false, f64::INFINITY, false),
            u_lower: 0.0,
            u_upper: 1.0,
        }
    }
}

/// A distribution truncated to a support: sampled as `Q(F(lo) + u (F(hi) - F(lo)))`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Truncated {
    /// The distribution.
    pub distribution: Distribution,
    /// The support it is truncated to.
    pub(crate) support: Support,
    /// F at the support's lower end.
    pub(crate) u_lower: f64,
    /// F at the support's upper end.
    pub(crate) u_upper: f64,
}

/// Smallest probability a truncation may keep: below it the distribution lies outside
/// the parameter's physical range and truncation is refused.
pub const MIN_KEPT_MASS: f64 = 1e-6;

impl Truncated {
    /// `distribution` truncated to `support`; refused when (almost) no probability lies
    /// inside it.
    pub fn new(
        name: Name,
        distribution: Distribution,
        support: Support,
    ) -> Result<Self, ParamError> {
        let u_lower = if support.lower == f64::NEG_INFINITY {
            0.0
        } else {
            distribution.cdf(support.lower)
        };
        let u_upper = if support.upper == f64::INFINITY {
            1.0
        } else {
            distribution.cdf(support.upper)
        };
        // NaN (a CDF of a NaN bound) is refused too
        if (u_upper - u_lower).is_nan() || u_upper - u_lower < MIN_KEPT_MASS {
            return Err(ParamError::invalid(
                name,
                distribution.mean_value(),
                format!(
                    "its distribution puts (almost) all its probability outside the physical \
                     range {support}, so it cannot be truncated to it (kept mass {:.1e})",
                    (u_upper - u_lower).max(0.0)
                ),
            ));
        }
        Ok(Self {
            distribution,
            support,
            u_lower,
            u_upper,
        })
    }

    /// The logarithm of the truncated density at `x` (`-inf` outside the support).
    pub fn ln_pdf(&self, x: f64) -> f64 {
        let s = self.support;
        if !(x >= s.lower && x <= s.upper) {
            return f64::NEG_INFINITY;
        }
        self.distribution.ln_pdf(x) - (self.u_upper - self.u_lower).ln()
    }

    /// The unit coordinate of `x`: `(F(x) - F(lo)) / (F(hi) - F(lo))`, the inverse of
    /// [`Truncated::value`].
    pub fn unit(&self, x: f64) -> f64 {
        ((self.distribution.cdf(x) - self.u_lower) / (self.u_upper - self.u_lower)).clamp(0.0, 1.0)
    }

    /// The support.
    pub fn support(&self) -> Support {
        self.support
    }

    /// The probability removed by the truncation.
    pub fn removed_mass(&self) -> f64 {
        1.0 - (self.u_upper - self.u_lower)
    }

    /// The value at the unit coordinate `u` in [0, 1).
    pub fn value(&self, u: f64) -> f64 {
        // keep away from 0 and 1, where the normal quantile is infinite
        let u = u.clamp(1e-12, 1.0 - 1e-12);
        let v = self
            .distribution
            .quantile(self.u_lower + u * (self.u_upper - self.u_lower));
        // the quantile of F(end) is the end only to rounding: keep every value inside
        let s = self.support;
        let v = v.clamp(s.lower, s.upper);
        let inward = |x: f64, up: bool| {
            let d = x.abs() * f64::EPSILON + f64::MIN_POSITIVE;
            if up {
                x + d
            } else {
                x - d
            }
        };
        // after the clamp, a value outside is an open end itself: step inside
        if s.contains(v) {
            v
        } else {
            inward(v, v <= s.lower)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_fraction_reads_in_the_same_grammar_with_percentages_as_numbers() {
        let name = Name::Other("scatter");
        let u = Distribution::parse_fraction(name, "uniform:0.5%:100%").unwrap();
        assert_eq!(u, Distribution::uniform(name, 0.005, 1.0).unwrap());
        let l = Distribution::parse_fraction(name, "lognormal:0.1:0.03").unwrap();
        assert_eq!(l, Distribution::lognormal(name, 0.1, 0.03).unwrap());
        // a standard deviation as P% is of the mean, as for every other distribution
        let n = Distribution::parse_fraction(name, "normal:10%:5%").unwrap();
        assert_eq!(n, Distribution::normal(name, 0.1, 0.1 * 0.05).unwrap());
        let t = Distribution::parse_fraction(name, "triangular:1%:5%:20%").unwrap();
        assert_eq!(t, Distribution::triangular(name, 0.01, 0.05, 0.2).unwrap());
        for bad in [
            "uniform:5%",
            "5%",
            "uniform:1mm:2mm",
            "beta:1:2",
            "uniform:a:b",
        ] {
            let e = Distribution::parse_fraction(name, bad)
                .unwrap_err()
                .to_string();
            assert!(e.contains("scatter"), "{bad}: {e}");
        }
    }
    use roughcontact_core::params::Param;

    fn key(p: Param) -> Key {
        Key::effective(p)
    }

    #[test]
    fn quantile_inverts_cdf() {
        let ds = [
            Distribution::normal("x", 2.0, 0.3).unwrap(),
            Distribution::lognormal("x", 2.0, 0.8).unwrap(),
            Distribution::uniform("x", -1.0, 3.0).unwrap(),
            Distribution::triangular("x", 0.0, 0.3, 1.0).unwrap(),
        ];
        for d in ds {
            for u in [1e-6, 0.01, 0.2, 0.5, 0.77, 0.999] {
                let x = d.quantile(u);
                assert!((d.cdf(x) - u).abs() < 1e-12, "{d:?} {u}");
            }
        }
        // the lognormal's mean and std are the variable's: check by quadrature of Q(u)
        let d = Distribution::lognormal("x", 2.0, 0.8).unwrap();
        let n = 200_000;
        let (mut s, mut s2) = (0.0, 0.0);
        for i in 0..n {
            let x = d.quantile((i as f64 + 0.5) / n as f64);
            s += x;
            s2 += x * x;
        }
        let mean = s / n as f64;
        let var = s2 / n as f64 - mean * mean;
        assert!((mean - 2.0).abs() < 1e-3, "{mean}");
        assert!((var.sqrt() - 0.8).abs() < 5e-3, "{}", var.sqrt());
        // standard normal quantiles
        assert!((normal_quantile(0.975) - 1.959_963_984_540_054).abs() < 1e-12);
    }

    #[test]
    fn parse_forms() {
        let r = key(Param::Roughness);
        let d = Distribution::parse(r, "10%", Some(1.41e-6)).unwrap();
        assert_eq!(d.shape, Shape::Normal);
        assert!((d.std.unwrap() - 0.141e-6).abs() < 1e-18);
        let d = Distribution::parse(r, "normal:1.41um:0.2um", None).unwrap();
        assert!((d.mean.unwrap() - 1.41e-6).abs() < 1e-18);
        let d = Distribution::parse(r, "lognormal:1.41um:10%", None).unwrap();
        assert!((d.std.unwrap() - 0.141e-6).abs() < 1e-18);
        let c1 = key(Param::VickersC1);
        let d = Distribution::parse(c1, "uniform:5GPa:7GPa", None).unwrap();
        assert_eq!((d.lower, d.upper), (Some(5e9), Some(7e9)));
        let d = Distribution::parse(c1, "triangular:5GPa:6GPa:7GPa", None).unwrap();
        assert_eq!(d.mode, Some(6e9));
        let d = Distribution::parse(c1, "uniform:10%", Some(6e9)).unwrap();
        assert_eq!((d.lower, d.upper), (Some(5.4e9), Some(6.6e9)));
        for bad in [
            "normal:1um",
            "normal:1um:-1um",
            "normal:1um:0",
            "uniform:2um:1um",
            "triangular:1um:3um:2um",
            "beta:1:2",
            "-5%",
            "abc",
            "normal:1N:1N",
            "",
        ] {
            let e = Distribution::parse(r, bad, Some(1e-6))
                .unwrap_err()
                .to_string();
            assert!(e.starts_with("roughness"), "{bad}: {e}");
        }
        let e = Distribution::parse(r, "10%", None).unwrap_err().to_string();
        assert!(e.contains("relative spread"), "{e}");
    }

    #[test]
    fn truncation() {
        let pos = Support::positive();
        let d = Distribution::normal("x", 1.0, 1.0).unwrap();
        let t = Truncated::new("x".into(), d, pos).unwrap();
        assert!((t.removed_mass() - normal_cdf(-1.0)).abs() < 1e-15);
        for u in [0.0, 1e-9, 0.5, 0.999_999] {
            assert!(t.value(u) > 0.0);
        }
        let d = Distribution::uniform("x", -2.0, -1.0).unwrap();
        let e = Truncated::new("x".into(), d, pos).unwrap_err().to_string();
        assert!(e.contains("cannot be truncated"), "{e}");
        let d = Distribution::normal("x", -50.0, 1.0).unwrap();
        assert!(Truncated::new("x".into(), d, pos).is_err());
    }

    #[test]
    #[allow(clippy::float_cmp)] // the median is returned as an exact 0
    fn student_t_quantiles_are_the_tables() {
        // scipy.stats.t.ppf (SciPy 1.17.1): (p, nu, t)
        for (p, nu, t) in [
            (0.95, 1.0, 6.313_751_514_675_037),
            (0.95, 6.0, 1.943_180_280_515_304),
            (0.95, 10.0, 1.812_461_122_811_676),
            (0.975, 5.0, 2.570_581_835_636_315),
            (0.75, 8.0, 0.706_386_612_644_839),
            (0.05, 17.0, -1.739_606_726_075_073),
        ] {
            let q = student_t_quantile(p, nu);
            assert!((q - t).abs() < 1e-9 * t.abs(), "p {p} nu {nu}: {q} vs {t}");
        }
        // the normal's limit, and the refusals
        assert!((student_t_quantile(0.95, 1e8) - 1.644_853_626_951_472).abs() < 1e-12);
        assert!((student_t_quantile(0.95, 1e6) - 1.644_853_626_951_472).abs() < 1e-5);
        assert_eq!(student_t_quantile(0.5, 3.0), 0.0);
        assert!(student_t_quantile(1.0, 3.0).is_nan());
        assert!(student_t_quantile(0.9, 0.0).is_nan());
    }
}
