//! An improved correlation for `P0' = P0/P0_Hz` and `a_L' = a_L/a_Hz` in the two groups that
//! really govern the constant-hardness problem, `alpha` and `eta = H_mic/P0_Hz` (the paper's
//! `tau` and `E'/H_mic` enter only through `eta = (pi/2) tau H_mic/E'`; see [`crate::mechanics::nondim`]).
//!
//! **Form.** A physical backbone times a smooth correction:
//!
//! 1. *Rigid-plastic limit* (alpha large: the bulk deformation is negligible next to the
//!    roughness). The sphere indents the plastic layer: `P = (H/2) erfc((r^2/2 rho - u0) /
//!    (sqrt(2) sigma))`. With `z = u0/(sqrt(2) sigma)` the load balance (Eq. 14) is
//!    `ierfc(-z) = sqrt(2) / (3 alpha eta)` (`ierfc(x) = exp(-x^2)/sqrt(pi) - x erfc(x)`), and
//!    then `P0'_r = (eta/2) erfc(-z)`, `a_r'^2 = 2 sqrt(2) alpha (z + t)` with
//!    `erfc(t) = 0.01 erfc(-z)` (the paper's 1 % definition of a_L). As alpha -> 0 this is the
//!    flat plastic punch, `P0'_r -> eta`.
//! 2. *Blend with Hertz*: `P0'_b = (P0'_r^-n + 1)^(-1/n)`, `a_b' = (a_r'^n' + 1)^(1/n')`
//!    with `n = c0 + c1 alpha^-c2` (`c1 = 0.017`, `c2 = 1.5` fixed), so that alpha -> 0 gives
//!    `min(1, eta)` (Hertz, or the saturated flat top) and alpha -> infinity the
//!    rigid-plastic limit. `P0'` is capped at `eta` (the pressure cannot exceed H_mic).
//! 3. *Correction* `exp(sum_k c_k B_k)`, Chebyshev products in `X` (log alpha on
//!    [1e-3, 100]) and `Y` (log eta on [0.25, 2e4]), plus terms in `Z` (log eta on
//!    [0.25, 3], vanishing above) that follow the elastic-plastic transition of a saturated
//!    contact. Inputs are clamped to those ranges inside the correction only, and the
//!    correction is tapered by `alpha / (alpha + 1e-4)` so that alpha -> 0 is exactly the
//!    backbone's limit.
//!
//! The coefficients were fitted by `roughcontact fit` (relative least squares, MPFIT) to the
//! study in the README (alpha 1e-3..100 x tau 50..80000 x E'/H_mic 10..300, 2275 cases) and
//! checked on a held-out grid (`tests/improved_correlation.rs`).

use roughcontact_core::diagnostics::Diagnostic;
use std::f64::consts::{PI, SQRT_2};

use crate::mechanics::micro::plastic::erfc;

/// Range of `alpha` the improved correlation was fitted on.
pub const ALPHA_RANGE: (f64, f64) = (1e-3, 100.0);
/// Range of `eta = H_mic/P0_Hz` it was fitted on (the paper's tau range with E'/H_mic 10-300
/// gives 0.26 to 12 566).
pub const ETA_RANGE: (f64, f64) = (0.25, 2e4);

/// Degrees of the correction basis: (X, Y) products with `i + j <= max(DX, DY)`, then
/// `T_i(X) (T_j(Z) - 1)` for `i <= DXZ`, `1 <= j <= DZ`.
pub const DX: usize = 5;
/// See [`DX`].
pub const DY: usize = 4;
/// See [`DX`].
pub const DZ: usize = 4;
/// See [`DX`].
pub const DXZ: usize = 5;

/// `ierfc(x) = int_x^inf erfc(t) dt = exp(-x^2)/sqrt(pi) - x erfc(x)`.
pub fn ierfc(x: f64) -> f64 {
    if x > 0.0 {
        // exp(-x^2) (1/sqrt(pi) - x erfcx(x)): no overflow, mild cancellation for x < 30.
        (-x * x).exp() * (1.0 / PI.sqrt() - x * crate::mechanics::micro::plastic::erfcx(x))
    } else {
        (-x * x).exp() / PI.sqrt() - x * erfc(x)
    }
}

/// The rigid-plastic limit for roughness parameter `alpha` and `eta = H_mic/P0_Hz` (module
/// docs, step 1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigidPlastic {
    /// Approach over `sqrt(2) sigma`, `z = u0 / (sqrt(2) sigma)`.
    pub z: f64,
    /// `P0'_r`.
    pub max_pressure_ratio: f64,
    /// `a_r'`.
    pub macrocontact_radius_ratio: f64,
}

/// The rigid-plastic limit (module docs, step 1).
pub fn rigid_plastic_limit(alpha: f64, eta: f64) -> RigidPlastic {
    let target = (SQRT_2 / (3.0 * alpha * eta)).ln();
    // ln ierfc(-z) increases with z; bisection on a generous bracket.
    let z = crate::roots::midpoint(crate::roots::bisect(
        -30.0,
        10.0 + (SQRT_2 / (3.0 * alpha * eta)),
        |mid| ierfc(-mid).ln() < target,
        crate::roots::Tol::Mixed(1e-13),
        200,
    ));
    let e = erfc(-z);
    let p = 0.5 * eta * e;
    let t = if (0.0..=2.0).contains(&(0.01 * e)) {
        puruspe::inverfc(0.01 * e)
    } else {
        f64::NAN
    };
    let a = (2.0 * SQRT_2 * alpha * (z + t)).max(0.0).sqrt();
    RigidPlastic {
        z,
        max_pressure_ratio: p,
        macrocontact_radius_ratio: a,
    }
}

fn chebyshev(n: usize, x: f64) -> f64 {
    let (mut t0, mut t1) = (1.0, x);
    match n {
        0 => 1.0,
        _ => {
            for _ in 1..n {
                let t2 = 2.0 * x * t1 - t0;
                t0 = t1;
                t1 = t2;
            }
            t1
        }
    }
}

/// The correction basis at `(alpha, eta)` (module docs, step 3), in the fixed order the
/// coefficients use.
pub fn basis(alpha: f64, eta: f64) -> Vec<f64> {
    let x = (alpha.clamp(ALPHA_RANGE.0, ALPHA_RANGE.1).log10() + 0.5) / 2.5;
    let y = (eta.clamp(ETA_RANGE.0, ETA_RANGE.1).log10() - 1.85) / 2.3;
    let z = (eta.clamp(0.25, 3.0).log10() - 0.75f64.sqrt().log10()) / 12f64.sqrt().log10();
    let mut out = Vec::with_capacity(basis_len());
    for i in 0..=DX {
        for j in 0..=DY {
            if i + j <= DX.max(DY) {
                out.push(chebyshev(i, x) * chebyshev(j, y));
            }
        }
    }
    for i in 0..=DXZ {
        for j in 1..=DZ {
            out.push(chebyshev(i, x) * (chebyshev(j, z) - 1.0));
        }
    }
    out
}

/// Number of correction coefficients.
pub const fn basis_len() -> usize {
    let mut n = 0;
    let mut i = 0;
    while i <= DX {
        let mut j = 0;
        while j <= DY {
            if i + j <= if DX > DY { DX } else { DY } {
                n += 1;
            }
            j += 1;
        }
        i += 1;
    }
    n + (DXZ + 1) * DZ
}

/// `exp(-ln(b^-n + 1)/n)` and `exp(ln(b^n + 1)/n)` without overflow.
fn soft_min_one(b: f64, n: f64) -> f64 {
    let t = -n * b.ln();
    let log_sum = if t > 0.0 {
        t + (-t).exp().ln_1p()
    } else {
        t.exp().ln_1p()
    };
    (-log_sum / n).exp()
}

fn soft_max_one(b: f64, n: f64) -> f64 {
    1.0 / soft_min_one(1.0 / b, n)
}

/// Blend exponent `n = c0 + c1 alpha^-c2`.
fn blend_exponent(c: &[f64], alpha: f64) -> f64 {
    c[0] + c[1] * alpha.powf(-c[2])
}

/// Scale of the taper that switches the correction off as alpha -> 0.
pub const TAPER_ALPHA: f64 = 1e-4;

/// `exp(t(alpha) sum_k c_{k+3} B_k)` with the taper `t = alpha / (alpha + 1e-4)`, so that
/// alpha -> 0 is exactly the backbone's limit `min(1, eta)`.
fn correction(c: &[f64], alpha: f64, basis: &[f64]) -> f64 {
    let taper = alpha / (alpha + TAPER_ALPHA);
    (taper * basis.iter().zip(&c[3..]).map(|(b, k)| b * k).sum::<f64>()).exp()
}

/// A fitted improved correlation: blend exponents `(c0, c1, c2)` and correction
/// coefficients for `P0'` and for `a_L'`.
#[derive(Debug, Clone, PartialEq)]
pub struct ImprovedCorrelation {
    /// `[c0, c1, c2, correction...]` for `P0'`.
    pub pressure: Vec<f64>,
    /// `[c0, c1, c2, correction...]` for `a_L'`.
    pub radius: Vec<f64>,
}

impl ImprovedCorrelation {
    /// The coefficients shipped with the library (see the module docs).
    pub fn builtin() -> Self {
        Self {
            pressure: BUILTIN_PRESSURE.to_vec(),
            radius: BUILTIN_RADIUS.to_vec(),
        }
    }

    /// `P0'` from coefficients `c = [c0, c1, c2, correction...]` at `alpha`, `eta`, given the
    /// basis and the rigid-plastic limit there (precomputed by a fit). Capped at `eta`: the
    /// equivalent pressure never exceeds the microhardness (Eq. 15).
    pub fn pressure_with(
        c: &[f64],
        alpha: f64,
        eta: f64,
        basis: &[f64],
        rigid: &RigidPlastic,
    ) -> f64 {
        (soft_min_one(rigid.max_pressure_ratio, blend_exponent(c, alpha))
            * correction(c, alpha, basis))
        .min(eta)
    }

    /// `a_L'` from coefficients `c`, as [`Self::pressure_with`].
    pub fn radius_with(c: &[f64], alpha: f64, basis: &[f64], rigid: &RigidPlastic) -> f64 {
        soft_max_one(rigid.macrocontact_radius_ratio, blend_exponent(c, alpha))
            * correction(c, alpha, basis)
    }

    /// `P0'` at `(alpha, eta)` (NaN outside `alpha >= 0`, `eta > 0`, both finite).
    pub fn max_pressure_ratio(&self, alpha: f64, eta: f64) -> f64 {
        if !valid_groups(alpha, eta) {
            return f64::NAN;
        }
        Self::pressure_with(
            &self.pressure,
            alpha,
            eta,
            &basis(alpha, eta),
            &rigid_plastic_limit(alpha, eta),
        )
    }

    /// `a_L'` at `(alpha, eta)` (NaN outside `alpha >= 0`, `eta > 0`, both finite).
    pub fn macrocontact_radius_ratio(&self, alpha: f64, eta: f64) -> f64 {
        if !valid_groups(alpha, eta) {
            return f64::NAN;
        }
        Self::radius_with(
            &self.radius,
            alpha,
            &basis(alpha, eta),
            &rigid_plastic_limit(alpha, eta),
        )
    }
}

/// Whether `(alpha, eta)` are groups the correlation is defined for.
fn valid_groups(alpha: f64, eta: f64) -> bool {
    alpha.is_finite() && alpha >= 0.0 && eta.is_finite() && eta > 0.0
}

/// Improved `P0'` (builtin coefficients) for `alpha` and `eta = H_mic/P0_Hz`.
pub fn max_pressure_ratio(alpha: f64, eta: f64) -> f64 {
    ImprovedCorrelation::builtin().max_pressure_ratio(alpha, eta)
}

/// Improved `a_L'` (builtin coefficients) for `alpha` and `eta = H_mic/P0_Hz`.
pub fn macrocontact_radius_ratio(alpha: f64, eta: f64) -> f64 {
    ImprovedCorrelation::builtin().macrocontact_radius_ratio(alpha, eta)
}

/// Warnings when `(alpha, eta)` lie outside the fitted range.
pub fn range_warnings(alpha: f64, eta: f64) -> Vec<Diagnostic> {
    let mut w = Vec::new();
    if !(ALPHA_RANGE.0..=ALPHA_RANGE.1).contains(&alpha) && alpha > 0.0 {
        w.push(Diagnostic::OutsideImprovedRange {
            group: "alpha",
            value: alpha,
            range: ALPHA_RANGE,
        });
    }
    if !(ETA_RANGE.0..=ETA_RANGE.1).contains(&eta) {
        w.push(Diagnostic::OutsideImprovedRange {
            group: "H_mic/P0_Hz",
            value: eta,
            range: ETA_RANGE,
        });
    }
    w
}

// Fitted by `roughcontact fit study.csv --emit-rust` to the README's study
// (`roughcontact sweep --alpha 0.001:100:log:25 --tau 50:80000:log:13
// --modulus-to-hardness 10,20,30,50,100,200,300`), from `builtin_start(1.4, 0.017, 1.5)`
// for P0' and `builtin_start(2.0, 0.017, 1.5)` for a_L' (c1, c2 held).
/// `[c0, c1, c2, correction...]` for `P0'`.
const BUILTIN_PRESSURE: [f64; 3 + basis_len()] = [
    1.511280685486465e0,
    1.7e-2,
    1.5e0,
    -8.983027448516015e-3,
    -6.675931203688681e-3,
    4.02754915754055e-3,
    -1.8902774417022372e-3,
    9.650278002841107e-4,
    1.4414401699978934e-3,
    -3.4701482237365746e-3,
    1.0492139550621442e-3,
    -3.313605312800383e-4,
    -5.016490295018854e-5,
    1.294673068910171e-2,
    1.192162521838787e-2,
    -7.330223772306324e-3,
    2.99952462548657e-3,
    -2.4015190179245455e-3,
    1.0258201772925808e-2,
    -1.980034520000413e-3,
    -1.2020655639587968e-2,
    -4.834633922769418e-3,
    5.695199638545278e-4,
    -7.065092039910086e-1,
    3.879884734565027e-1,
    -1.3286278628730147e-1,
    2.170881889720788e-2,
    1.200935158778008e0,
    -6.927122959458109e-1,
    2.5391682343124067e-1,
    -4.5711391103214684e-2,
    -7.093928711629909e-1,
    4.784427532754323e-1,
    -2.1356870839053937e-1,
    4.683158240431413e-2,
    2.62021494329321e-1,
    -2.3926622711259193e-1,
    1.4243537210751217e-1,
    -4.0551526988967315e-2,
    -5.827790967180104e-2,
    7.172045968120483e-2,
    -6.768207670039915e-2,
    2.3020953794607245e-2,
    5.647290274233946e-3,
    -6.3458839545222235e-3,
    1.3884640192464255e-2,
    -1.1368060261943473e-2,
];
/// `[c0, c1, c2, correction...]` for `a_L'`.
const BUILTIN_RADIUS: [f64; 3 + basis_len()] = [
    2.4078630925410627e0,
    1.7e-2,
    1.5e0,
    2.2865041830554926e-2,
    5.616975857056233e-3,
    -2.6469093090023205e-3,
    1.0834955980117402e-3,
    -5.577811122528775e-4,
    -1.5988153100215986e-2,
    6.3469013654886205e-3,
    -2.2663594231475724e-3,
    5.900385007150677e-4,
    -2.2796024556700825e-4,
    -2.5082462267088566e-2,
    -1.8613561356146828e-2,
    9.15991133036553e-3,
    -3.1508588274774185e-3,
    2.0042712712195848e-2,
    -7.537321427868621e-3,
    -6.049373054550684e-4,
    1.4556338512824372e-2,
    1.3490308731282442e-2,
    -1.5242193517028903e-2,
    9.567422657117576e-3,
    -1.683135701471506e-3,
    -1.0135720135934503e-3,
    2.0741890366083246e-3,
    -1.3267656899086901e-2,
    6.6912882518696225e-3,
    -6.686550377579882e-4,
    -3.024794112169031e-3,
    -3.786317560097344e-3,
    -6.8755944576218385e-3,
    4.66608273357749e-3,
    1.7049941075999912e-3,
    1.614415674279489e-2,
    1.2314687765545191e-3,
    -3.1784025155904283e-3,
    5.267613689939604e-4,
    5.448952512156993e-3,
    5.6074232580137955e-3,
    7.753224684927403e-5,
    8.112893831159812e-4,
    -1.2620349014723555e-2,
    -5.29102403441313e-3,
    3.283762102202483e-3,
    1.12936613687519e-3,
];

/// The starting coefficients of a fit: blend exponents and a zero correction.
#[allow(dead_code)]
const fn builtin_start(c0: f64, c1: f64, c2: f64) -> [f64; 3 + basis_len()] {
    let mut a = [0.0; 3 + basis_len()];
    a[0] = c0;
    a[1] = c1;
    a[2] = c2;
    a
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn ierfc_identities() {
        // ierfc(0) = 1/sqrt(pi); ierfc(x) - ierfc(-x) = -2x; d/dx ierfc = -erfc.
        assert_relative_eq!(ierfc(0.0), 1.0 / PI.sqrt(), max_relative = 1e-15);
        for x in [0.3, 1.0, 2.5, 5.0] {
            assert_relative_eq!(ierfc(x) - ierfc(-x), -2.0 * x, max_relative = 1e-13);
            let h = 1e-6;
            assert_relative_eq!(
                (ierfc(x + h) - ierfc(x - h)) / (2.0 * h),
                -erfc(x),
                max_relative = 1e-7
            );
        }
    }

    #[test]
    fn rigid_limit_balances_the_load_and_has_its_limits() {
        // Load: (2/3) = sqrt(2) alpha eta ierfc(-z), and P0'_r = eta erfc(-z)/2.
        for (alpha, eta) in [(0.01, 5.0), (1.0, 10.0), (100.0, 1e3)] {
            let r = rigid_plastic_limit(alpha, eta);
            assert_relative_eq!(
                SQRT_2 * alpha * eta * ierfc(-r.z),
                2.0 / 3.0,
                max_relative = 1e-9
            );
            assert_relative_eq!(
                r.max_pressure_ratio,
                0.5 * eta * erfc(-r.z),
                max_relative = 1e-15
            );
            assert!(r.macrocontact_radius_ratio > 0.0);
        }
        // alpha -> 0: flat plastic punch, P0' -> eta, a' -> sqrt(2/(3 eta)).
        let r = rigid_plastic_limit(1e-9, 0.5);
        assert_relative_eq!(r.max_pressure_ratio, 0.5, max_relative = 1e-6);
        assert_relative_eq!(
            r.macrocontact_radius_ratio,
            (2.0 / 1.5f64).sqrt(),
            max_relative = 1e-3
        );
    }

    #[test]
    fn basis_size_and_the_z_terms_vanish_for_hard_surfaces() {
        assert_eq!(basis(1.0, 10.0).len(), basis_len());
        let b = basis(1.0, 50.0);
        let first_z = basis_len() - (DXZ + 1) * DZ;
        assert!(b[first_z..].iter().all(|v| v.abs() < 1e-12));
    }

    #[test]
    fn soft_min_is_stable() {
        assert_relative_eq!(soft_min_one(1e-300, 500.0), 1e-300, max_relative = 1e-10);
        assert_relative_eq!(soft_min_one(1e300, 500.0), 1.0, max_relative = 1e-10);
        assert_relative_eq!(soft_max_one(2.0, 1.0), 3.0, max_relative = 1e-14);
    }
}
