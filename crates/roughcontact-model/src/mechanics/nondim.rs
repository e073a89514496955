//! Dimensionless groups of the rough sphere-flat problem (paper, Eqs. 22, 23).
//!
//! With constant microhardness the dimensionless problem depends only on the roughness
//! parameter `alpha` and on `H_mic / P0_Hz = (pi/2) tau H_mic / E'` (see the solver
//! docs); the paper uses `alpha`, `tau` and `E'/H_mic`.

use std::f64::consts::PI;

use roughcontact_core::{Metre, Newton, Pascal};

/// Roughness parameter, Eq. (22): `alpha = sigma rho / a_Hz^2 = sigma (16 rho E'^2 / 9 F^2)^(1/3)`,
/// the roughness over the Hertzian approach (Johnson 1985; Greenwood and Tripp 1967).
pub fn roughness_parameter(roughness: Metre, radius: Metre, hertz_radius: Metre) -> f64 {
    roughness * radius / (hertz_radius * hertz_radius)
}

/// Geometric parameter, Eq. (23): `tau = rho / a_Hz = (4 E' rho^2 / 3 F)^(1/3)`.
pub fn geometric_parameter(radius: Metre, hertz_radius: Metre) -> f64 {
    radius / hertz_radius
}

/// Microhardness parameter `E' / H_mic` (paper, Fig. 11).
pub fn modulus_to_hardness(modulus: Pascal, hardness: Pascal) -> f64 {
    modulus / hardness
}

/// `H_mic / P0_Hz = (pi / 2) tau H_mic / E'`, the group that (with `alpha`) fixes the
/// constant-hardness problem. From `P0_Hz = 2 E' a_Hz / (pi rho)`.
pub fn hardness_to_hertz_pressure(tau: f64, modulus_to_hardness: f64) -> f64 {
    0.5 * PI * tau / modulus_to_hardness
}

/// Greenwood and Tripp's (1967) asperity parameter `mu = (8/3) eta sigma sqrt(2 rho beta)`
/// for summit density `eta` (1/m^2), roughness `sigma`, radius `rho` and summit radius
/// `beta` (m). Their other group is alpha, Eq. (22).
pub fn greenwood_tripp_mu(
    summit_density: f64,
    roughness: Metre,
    radius: Metre,
    summit_radius: Metre,
) -> f64 {
    8.0 / 3.0 * summit_density * roughness * (2.0 * radius * summit_radius).sqrt()
}

/// Inverse of Eqs. (22) and (23): the load `F` (N) and radius `rho` (m) that give `alpha`
/// and `tau` for roughness `sigma` (m) and modulus `E'` (Pa). From
/// `a_Hz = sigma tau^2 / alpha` (since `alpha = sigma tau / a_Hz`... `alpha = sigma rho / a^2
/// = sigma tau / a`), `rho = tau a_Hz` and `F = 4 E' a_Hz^3 / (3 rho)`.
pub fn dimensional_case(
    alpha: f64,
    tau: f64,
    roughness: Metre,
    modulus: Pascal,
) -> (Newton, Metre) {
    let a = roughness * tau / alpha;
    let rho = tau * a;
    let load = 4.0 * modulus * a.powi(3) / (3.0 * rho);
    (load, rho)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mechanics::hertz::HertzContact;
    use approx::assert_relative_eq;

    #[test]
    fn table1_groups() {
        // Issue reference values: alpha = 0.8556, tau = 123.16.
        let h = HertzContact::new(112.1e9, 0.025, 50.0).unwrap();
        let alpha = roughness_parameter(1.41e-6, 0.025, h.contact_radius);
        let tau = geometric_parameter(0.025, h.contact_radius);
        assert_relative_eq!(alpha, 0.855_556, max_relative = 1e-5);
        assert_relative_eq!(tau, 123.164_3, max_relative = 1e-6);
        // Eq. 22's second form.
        let alt = 1.41e-6 * (16.0 * 0.025 * 112.1e9f64.powi(2) / (9.0 * 2500.0)).cbrt();
        assert_relative_eq!(alpha, alt, max_relative = 1e-13);
        // Eq. 23's second form.
        let alt = (4.0 * 112.1e9 * 0.025f64.powi(2) / (3.0 * 50.0)).cbrt();
        assert_relative_eq!(tau, alt, max_relative = 1e-13);
        // H/P0_Hz identity
        let hmic = 2e9;
        let direct = hmic / h.max_pressure;
        let via = hardness_to_hertz_pressure(tau, modulus_to_hardness(112.1e9, hmic));
        assert_relative_eq!(direct, via, max_relative = 1e-13);
    }

    #[test]
    fn inverse_pair() {
        let (f, rho) = dimensional_case(0.8555564677749088, 123.16428426290976, 1.41e-6, 112.1e9);
        assert_relative_eq!(f, 50.0, max_relative = 1e-12);
        assert_relative_eq!(rho, 0.025, max_relative = 1e-12);
    }
}
