//! One summit: Jackson and Green's (2005) or Kogut and Etsion's (2002) load and area
//! against interference, and the yield strength and Poisson's ratio the summit takes from
//! the bodies.

use std::f64::consts::PI;

use roughcontact_core::check;
use roughcontact_core::error::ParamError;
use roughcontact_core::params::Param;
use roughcontact_core::{Metre, Pascal};

/// The dimensionless interference `omega / omega_c` up to which a summit is Hertz's.
pub const ELASTIC_LIMIT: f64 = 1.9;
/// The dimensionless interference beyond which a summit is reported fully plastic
/// (Kogut and Etsion 2002).
pub const FULLY_PLASTIC: f64 = 110.0;

/// Standard normal density.
pub(super) fn phi(s: f64) -> f64 {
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
    pub(super) fn breaks(self) -> &'static [f64] {
        match self {
            Fit::JacksonGreen => &[ELASTIC_LIMIT, FULLY_PLASTIC],
            Fit::KogutEtsion => &[1.0, 6.0, FULLY_PLASTIC],
        }
    }
}

/// What the load and the area ratios of a summit depend on besides `w`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Shape {
    pub(super) fit: Fit,
    pub(super) q: f64,
    pub(super) b: f64,
    pub(super) c: f64,
}

/// Jackson and Green's elastic-plastic summit (the default fit of [`Summit`]).
pub type JacksonGreen = Summit;

/// An elastic-plastic summit: Jackson and Green's (2005) fit ([`Summit::new`]) or Kogut
/// and Etsion's (2002) ([`Summit::with_fit`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Summit {
    pub(super) fit: Fit,
    pub(super) modulus: Pascal,
    pub(super) summit_radius: Metre,
    pub(super) yield_strength: Pascal,
    /// Jackson and Green's `C = 1.295 exp(0.736 nu)`; Kogut and Etsion's `2.8 K`, `K =
    /// 0.454 + 0.41 nu` (both: `omega_c = (pi C S_y / (2 E'))^2 beta`).
    pub(super) c: f64,
    /// `B = 0.14 exp(23 S_y / E')`.
    pub(super) b: f64,
    /// `q = pi C S_y / (2 E')`: `omega_c = q^2 beta`.
    pub(super) q: f64,
    pub(super) critical_interference: Metre,
    pub(super) critical_load: f64,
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

    pub(super) fn shape(&self) -> Shape {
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
pub(super) fn ke_load_ratio(w: f64, c: f64) -> f64 {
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
pub(super) fn ke_area_ratio(w: f64) -> f64 {
    if w <= 6.0 {
        0.93 * w.powf(1.136)
    } else if w <= FULLY_PLASTIC {
        0.94 * w.powf(1.146)
    } else {
        2.0 * w
    }
}

/// Jackson and Green's `P / P_c` beyond the elastic limit.
pub(super) fn jg_load_ratio(w: f64, q: f64, b: f64, c: f64) -> f64 {
    let a_over_beta = q * (w * (w / ELASTIC_LIMIT).powf(b)).sqrt();
    let hardness_over_yield = 2.84 * (1.0 - (-0.82 * a_over_beta.powf(-0.7)).exp());
    (-0.25 * w.powf(5.0 / 12.0)).exp() * w.powf(1.5)
        + 4.0 * hardness_over_yield / c * (1.0 - (-w.powf(5.0 / 9.0) / 25.0).exp()) * w
}

pub(super) fn load_ratio(w: f64, s: &Shape) -> f64 {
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

pub(super) fn area_ratio(w: f64, s: &Shape) -> f64 {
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
