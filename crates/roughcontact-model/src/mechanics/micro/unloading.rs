//! Unloading of plastic (CMY) microcontacts: each spot formed plastically at the largest
//! load recovers elastically when the load falls (derived here; no published coefficient
//! is used).
//!
//! **The loaded spot.** At the smallest separation `Y_max` a surface element reached (its
//! largest load), the Cooper-Mikic-Yovanovich law ([`super::plastic`]) gives `n_s` spots
//! per unit area of mean radius `a_s`, with `n_s pi a_s^2 = A_r/A_a` exactly (Eqs. 2, 9,
//! 11), each carrying `f = P_max / n_s = pi a_s^2 H_mic`.
//!
//! **Elastic unloading.** Unloading a plastically flattened contact is elastic (as in
//! Johnson's (1985) analyses of indentation; Etsion, Kligerman and Kadin 2005 find it by
//! finite elements for a sphere). The recovered contact is taken as a Hertzian one whose radius of
//! curvature `R'` makes Hertz's contact carry the loaded spot's load `f` over its radius
//! `a_s`: from `f = 4 E' a^3 / (3 R')` and `a^2 = R' delta`, the elastic part of its
//! interference is
//!
//! ```text
//! delta_e = a_s^2 / R' = 3 f / (4 E' a_s) = (3 pi / 4) H_mic a_s / E'
//!         = (3/4) sqrt(8 pi) (H_mic / E') (sigma / m) erfcx(lambda_max)
//! ```
//!
//! and, the element's separation risen by `Delta = Y - Y_max`, with `xi = 1 - Delta /
//! delta_e` of the elastic interference left,
//!
//! ```text
//! P = P_max xi^(3/2),   a = a_s xi^(1/2),   n = n_s,   A_r/A_a = (A_r/A_a)_max xi
//! ```
//!
//! (Hertz at a fixed `R'`), until `xi = 0`, where the spots let go (`P = 0`). Below
//! `Y_max` (a load above the largest) the element is loaded plastically again, by the
//! CMY law itself. The unloading exponent 3/2 is Hertz's: Etsion, Kligerman and Kadin
//! fitted an exponent that grows from 3/2 with the interference, and Kadin, Kligerman and
//! Etsion (2006) integrate their sphere's law over Greenwood-Williamson summits; neither
//! fit could be read, so neither is used.
//!
//! **One mean spot.** CMY describe an element's spots by their number and mean radius; the
//! unloading here gives every spot of an element that mean spot, so all of an element's
//! spots let go together at `Delta = delta_e`. A spread of spot sizes would let the small
//! ones go first and the large ones later: the element's `P(Y)` would fall more gradually,
//! over the same scale `delta_e`. The sphere's elements unload at different separations, so
//! the whole contact's unloading curve is smooth.
//!
//! **Conductance.** The spots' conductance is CMY's
//! `2 k_s n a (1 - sqrt(A_r/A_a))^(3/2)`; on unloading its ratio to the loaded element's is
//! [`conductance_ratio`], `xi^(1/2) ((1 - sqrt(A_max xi)) / (1 - sqrt(A_max)))^(3/2)`,
//! which multiplies the loaded element's own conductance (of the case's conductance law).

use std::f64::consts::PI;

use crate::mechanics::micro::plastic::erfcx;
use roughcontact_core::{Metre, Pascal};

/// A surface element's plastic spots at its largest load, and their elastic recovery.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoadedSpots {
    /// The smallest separation the element reached `Y_max`, m.
    pub separation: Metre,
    /// Its pressure there `P_max`, Pa.
    pub pressure: Pascal,
    /// Its real over apparent area there.
    pub real_area_ratio: f64,
    /// The elastic interference its spots recover, `delta_e`, m (infinite where the spots
    /// have merged).
    pub recovery: Metre,
}

impl LoadedSpots {
    /// The spots of an element loaded to separation `Y_max` (m) at pressure `P_max` (Pa),
    /// microhardness `H_mic` (Pa), on a surface of roughness `sigma` (m) and slope `m`,
    /// against an effective modulus `E'` (Pa).
    pub fn new(
        separation: Metre,
        pressure: Pascal,
        microhardness: Pascal,
        roughness: Metre,
        slope: f64,
        modulus: Pascal,
    ) -> Self {
        let lambda = separation / (std::f64::consts::SQRT_2 * roughness);
        let recovery = recovery(lambda, microhardness, roughness, slope, modulus);
        Self {
            separation,
            pressure,
            real_area_ratio: crate::mechanics::micro::plastic::real_area_ratio(lambda),
            recovery: if recovery.is_nan() {
                f64::INFINITY
            } else {
                recovery
            },
        }
    }

    /// The same spots with separations in units of `length` (m) and pressures of
    /// `pressure` (Pa): the solver's dimensionless scales.
    pub fn scaled(&self, length: Metre, pressure: Pascal) -> Self {
        Self {
            separation: self.separation / length,
            pressure: self.pressure / pressure,
            real_area_ratio: self.real_area_ratio,
            recovery: self.recovery / length,
        }
    }

    /// The share of the elastic interference left at separation `Y >= Y_max` (m), in
    /// `[0, 1]` (1 at `Y_max`).
    pub fn remaining(&self, separation: Metre) -> f64 {
        (1.0 - (separation - self.separation) / self.recovery).clamp(0.0, 1.0)
    }

    /// The pressure (Pa) and `dP/dY` (Pa/m) on unloading at separation `Y >= Y_max` (m).
    pub fn pressure_at(&self, separation: Metre) -> (Pascal, f64) {
        let xi = self.remaining(separation);
        if xi <= 0.0 {
            return (0.0, 0.0);
        }
        let root = xi.sqrt();
        (
            self.pressure * xi * root,
            -1.5 * self.pressure * root / self.recovery,
        )
    }
}

/// The gap (in units of the recovery `delta_e`) at `rho = r / a_s` from the centre of a
/// recovered spot that keeps `xi` of its interference: the Hertz contact of the module docs
/// (curvature `R' = a_s^2 / delta_e`, interference `xi delta_e`, contact radius
/// `a = a_s sqrt(xi)`), whose gap outside its contact is (Johnson 1985, Eq. 3.42b for the
/// displacement, both bodies in `E'`)
///
/// ```text
/// h / delta_e = rho^2/2 - s^2 + ((2 s^2 - rho^2) asin(s/rho) + s sqrt(rho^2 - s^2)) / pi,  s = sqrt(xi)
/// ```
///
/// (0 at `rho = s`); a spot that has let go (`xi = 0`) is the sphere lifted by
/// `lift = (Delta - delta_e) / delta_e >= 0`: `lift + rho^2 / 2`. Inside the contact, 0.
pub fn recovered_gap(rho: f64, xi: f64, lift: f64) -> f64 {
    if xi <= 0.0 {
        return lift.max(0.0) + 0.5 * rho * rho;
    }
    let s = xi.min(1.0).sqrt();
    if rho <= s {
        return 0.0;
    }
    let elastic =
        ((2.0 * s * s - rho * rho) * (s / rho).asin() + s * ((rho - s) * (rho + s)).sqrt()) / PI;
    (0.5 * rho * rho - s * s + elastic).max(0.0)
}

/// The share `xi = (P / P_max)^(2/3)` of its elastic interference a uniformly loaded
/// element keeps when its pressure falls from `P_max` to `P` (`P = P_max xi^(3/2)`), in
/// `[0, 1]`: a flat-flat joint's unloading, whose one element carries the nominal pressure.
pub fn remaining_at_pressure(pressure: Pascal, max_pressure: Pascal) -> f64 {
    (pressure / max_pressure).clamp(0.0, 1.0).powf(2.0 / 3.0)
}

/// The elastic interference `delta_e = (3/4) sqrt(8 pi) (H_mic/E') (sigma/m) erfcx(lambda)`
/// (m) that a CMY element's mean spot recovers on unloading from `lambda = Y/(sqrt(2)
/// sigma)` (module docs).
pub fn recovery(
    lambda: f64,
    microhardness: Pascal,
    roughness: Metre,
    slope: f64,
    modulus: Pascal,
) -> Metre {
    0.75 * (8.0 * PI).sqrt() * (microhardness / modulus) * (roughness / slope) * erfcx(lambda)
}

/// The spots' conductance on unloading over the loaded element's, with `xi` of the elastic
/// interference left and `A_max` the loaded real area ratio (module docs): 1 at `xi = 1`,
/// 0 at `xi = 0`.
pub fn conductance_ratio(xi: f64, real_area_ratio: f64) -> f64 {
    let xi = xi.clamp(0.0, 1.0);
    let a = real_area_ratio.clamp(0.0, 1.0);
    if a >= 1.0 {
        // merged spots have no constriction at their largest load: the ratio of two
        // unbounded conductances is not defined; they are taken as unchanged
        return 1.0;
    }
    xi.sqrt() * ((1.0 - (a * xi).sqrt()) / (1.0 - a.sqrt())).powf(1.5)
}

#[cfg(test)]
#[allow(clippy::float_cmp)] // exact: the branch's ends are exact values (1, 0, P_max)
mod tests {
    use super::*;
    use crate::mechanics::micro::plastic::{microcontact_density, microcontact_radius};

    // Table 1's surface: sigma 1.41 um, m 0.107, E' 112.1 GPa, H_mic 4 GPa
    const S: f64 = 1.41e-6;
    const M: f64 = 0.107;
    const E: f64 = 112.1e9;
    const H: f64 = 4e9;

    #[test]
    fn the_recovery_is_hertz_for_the_loaded_spot() {
        // a Hertzian spot of curvature R' = 4 E' a^3 / (3 f) loaded through delta_e has the
        // loaded spot's radius and load (independent of the closed form in lambda)
        for lambda in [0.5, 1.0, 2.0, 3.0] {
            let a = microcontact_radius(lambda, S, M);
            let n = microcontact_density(lambda, S, M);
            let p = H * 0.5 * libm::erfc(lambda);
            let f = p / n;
            assert!((f / (PI * a * a * H) - 1.0).abs() < 1e-12, "n pi a^2 = A_r");
            let r_prime = 4.0 * E * a.powi(3) / (3.0 * f);
            let d = recovery(lambda, H, S, M, E);
            assert!(((r_prime * d).sqrt() / a - 1.0).abs() < 1e-12);
            let hertz = 4.0 / 3.0 * E * r_prime.sqrt() * d.powf(1.5);
            assert!((hertz / f - 1.0).abs() < 1e-12);
        }
    }

    #[test]
    fn unloading_is_continuous_at_the_largest_load_and_lets_go_at_the_recovery() {
        let y = 2.0 * std::f64::consts::SQRT_2 * S;
        let p = H * 0.5 * libm::erfc(2.0);
        let s = LoadedSpots::new(y, p, H, S, M, E);
        assert_eq!(s.pressure_at(y).0, p);
        assert_eq!(s.remaining(y), 1.0);
        assert_eq!(s.pressure_at(y + 1.000001 * s.recovery), (0.0, 0.0));
        assert_eq!(s.pressure_at(y + 2.0 * s.recovery), (0.0, 0.0));
        // the derivative against a central difference (step 1e-6 of the recovery: the
        // truncation error is O(step^2), the rounding 1e-16 / 1e-6)
        let x = y + 0.3 * s.recovery;
        let h = 1e-6 * s.recovery;
        let numeric = (s.pressure_at(x + h).0 - s.pressure_at(x - h).0) / (2.0 * h);
        assert!((s.pressure_at(x).1 / numeric - 1.0).abs() < 1e-8);
        // P = P_max xi^(3/2)
        assert!((s.pressure_at(x).0 / (p * 0.7f64.powf(1.5)) - 1.0).abs() < 1e-12);
        // Table 1's elements recover a third of sigma or so: stiffer than loading (which
        // spans several sigma)
        assert!(s.recovery > 0.1 * S && s.recovery < S, "{}", s.recovery / S);
    }

    #[test]
    fn the_conductance_ratio_has_its_limits() {
        for a in [0.0, 1e-3, 0.1, 0.5] {
            assert_eq!(conductance_ratio(1.0, a), 1.0);
            assert_eq!(conductance_ratio(0.0, a), 0.0);
        }
        // few spots: sqrt(xi), the spots' radii
        assert!((conductance_ratio(0.25, 1e-12) / 0.5 - 1.0).abs() < 1e-5);
        // crowded spots lose less (their constriction eases as they shrink)
        assert!(conductance_ratio(0.25, 0.3) > conductance_ratio(0.25, 1e-3));
        assert_eq!(conductance_ratio(0.5, 1.0), 1.0);
    }

    #[test]
    fn the_recovered_gap_is_hertz_outside_the_contact() {
        for xi in [0.01, 0.3, 0.9] {
            let s = f64::sqrt(xi);
            // closed at the contact's edge, open and widening outside it
            assert_eq!(recovered_gap(s, xi, 0.0), 0.0);
            assert_eq!(recovered_gap(0.5 * s, xi, 0.0), 0.0);
            let g: Vec<f64> = (1..=20)
                .map(|k| recovered_gap(s + k as f64 * 0.05, xi, 0.0))
                .collect();
            assert!(g[0] > 0.0 && g.windows(2).all(|w| w[1] > w[0]), "{g:?}");
            // near the edge the gap opens as (r - a)^(3/2) (Hertz): the ratio at two
            // distances e and 4e is 8, to O(e)
            let e = 1e-6 * s;
            let ratio = recovered_gap(s + 4.0 * e, xi, 0.0) / recovered_gap(s + e, xi, 0.0);
            assert!((ratio / 8.0 - 1.0).abs() < 1e-4, "{ratio}");
            // far away the elastic displacement is Boussinesq's F / (pi E' r) for the
            // Hertz load F = 4 E' a^3 / (3 R'): (4/3) s^3 / (pi rho) in units of delta_e,
            // and the next term of the series of asin and the root, (2/15) s^5 /
            // (pi rho^3) (the rest is O((s/rho)^4) of it, below 1e-6 at rho = 20)
            let rho = 20.0;
            let far = recovered_gap(rho, xi, 0.0) - (0.5 * rho * rho - s * s);
            let series = (4.0 / 3.0 * s.powi(3) / rho + 2.0 / 15.0 * s.powi(5) / rho.powi(3)) / PI;
            assert!((far / series - 1.0).abs() < 1e-6, "{far} {series}");
        }
        // a spot that has just let go is the unloaded sphere (continuous in xi)
        for rho in [0.1, 0.5, 1.0] {
            let just = recovered_gap(rho, 1e-14, 0.0);
            assert!((just - 0.5 * rho * rho).abs() < 1e-6, "{just}");
            assert_eq!(recovered_gap(rho, 0.0, 0.25), 0.25 + 0.5 * rho * rho);
        }
    }

    #[test]
    fn merged_spots_never_let_go() {
        // lambda -> -inf: erfcx overflows, the recovery is infinite, the pressure stays
        let s = LoadedSpots::new(-40.0 * S, H, H, S, M, E);
        assert_eq!(s.recovery, f64::INFINITY);
        assert_eq!(s.pressure_at(-30.0 * S), (H, 0.0));
    }
}
