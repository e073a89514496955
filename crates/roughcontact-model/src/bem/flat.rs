//! The nominally flat contact of a periodic rough surface on the elastic half-space (the
//! problem of Persson's theory), by the same boundary elements: the periodic half-space
//! ([`HalfSpace::periodic`]) and Polonsky and Keer's iteration ([`super::contact::solve`]),
//! elastic, under a nominal pressure. Reports what the theory predicts: the relative
//! contact area, the mean gap (the separation of the mean planes) and the rigid approach.

use roughcontact_core::error::SolveError;

use super::contact;
use super::elastic::HalfSpace;

/// The boundary elements' answer at one nominal pressure.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlatPoint {
    /// Nominal pressure, Pa.
    pub pressure: f64,
    /// Pixels in contact over all pixels.
    pub area_fraction: f64,
    /// Mean gap between the deformed surface and the flat, m: Persson's u.
    pub mean_gap: f64,
    /// Iterations of the solve.
    pub iterations: usize,
    /// The solve's RMS gap over the contact against the heights' RMS.
    pub gap_residual: f64,
}

/// The heights `z` (m, `n x n`, periodic) pressed by a flat under each nominal pressure
/// of `pressures` (Pa) on the periodic half-space `half_space` (elastic).
pub fn flat_contact(
    half_space: &HalfSpace,
    z: &[f64],
    pressures: &[f64],
) -> Result<Vec<FlatPoint>, SolveError> {
    Ok(flat_contact_masks(half_space, z, pressures)?
        .into_iter()
        .map(|(p, _)| p)
        .collect())
}

/// [`flat_contact`] with each solve's contact mask (`p > 0`, row-major).
pub fn flat_contact_masks(
    half_space: &HalfSpace,
    z: &[f64],
    pressures: &[f64],
) -> Result<Vec<(FlatPoint, Vec<bool>)>, SolveError> {
    Ok(flat_contact_fields(half_space, z, pressures, false)?
        .into_iter()
        .map(|f| (f.point, f.mask))
        .collect())
}

/// One solve of [`flat_contact_fields`]: its answer, contact mask and gap field.
#[derive(Debug, Clone, PartialEq)]
pub struct FlatFields {
    /// The answer.
    pub point: FlatPoint,
    /// `p > 0`, row-major.
    pub mask: Vec<bool>,
    /// The gap between the deformed surface and the flat, m, row-major (0 on the mask);
    /// empty unless asked for.
    pub gaps: Vec<f64>,
}

/// [`flat_contact_masks`] with, if `gaps`, each solve's gap field
/// `g = h + u(p) - d` (clamped at 0: the solve's tolerance leaves rounding there).
pub fn flat_contact_fields(
    half_space: &HalfSpace,
    z: &[f64],
    pressures: &[f64],
    gaps: bool,
) -> Result<Vec<FlatFields>, SolveError> {
    let n = half_space.n();
    let d = half_space.pixel();
    // the flat's initial separation: zero at the highest point
    let top = z.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let h: Vec<f64> = z.iter().map(|v| top - v).collect();
    let mean_h = h.iter().sum::<f64>() / h.len() as f64;
    let area = (n as f64 * d).powi(2);
    let mut out = Vec::with_capacity(pressures.len());
    let mut scratch = half_space.scratch();
    for &p in pressures {
        let c = contact::solve(half_space, &h, p * area, None)?;
        // periodic: the mean displacement is zero, so the mean gap is mean(h) - d
        let mask: Vec<bool> = c.pressure.iter().map(|v| *v > 0.0).collect();
        let mut field = Vec::new();
        if gaps {
            field = vec![0.0; n * n];
            half_space.displacement(&c.pressure, &mut field, &mut scratch);
            for ((g, hi), on) in field.iter_mut().zip(&h).zip(&mask) {
                *g = if *on {
                    0.0
                } else {
                    (hi + *g - c.approach).max(0.0)
                };
            }
        }
        out.push(FlatFields {
            point: FlatPoint {
                pressure: p,
                area_fraction: c.contact_pixels as f64 / (n * n) as f64,
                mean_gap: mean_h - c.approach,
                iterations: c.iterations,
                gap_residual: c.gap_residual,
            },
            mask,
            gaps: field,
        });
    }
    Ok(out)
}

/// The incremental stiffness of a contact mask: the pressure increments on the mask that
/// move every contact point by the same approach, `G_MM dp = 1` (conjugate gradients on
/// the half-space's operator restricted to the mask), `K = mean(dp)` (Pa/m). On the
/// periodic half-space built with a conductivity in place of the modulus
/// (`k_s = 2 k_1 k_2 / (k_1 + k_2)`: a temperature `T(q) = 2 f(q) / (k_s |q|)` under a flux
/// `f` across two half-spaces, the elastic operator's form) the same solve is the
/// isothermal spots' conductance per unit area, W/(m^2 K): Barber's analogy, exact for
/// the same operator. Refused: an empty mask.
pub fn mask_stiffness(half_space: &HalfSpace, mask: &[bool]) -> Result<f64, SolveError> {
    let cells = mask.len();
    let m = mask.iter().filter(|v| **v).count();
    if m == 0 {
        return Err(SolveError::Param(
            roughcontact_core::error::ParamError::conflict(
                roughcontact_core::message::Message::text(
                    "the contact mask is empty: no spot conducts",
                ),
            ),
        ));
    }
    let mut scratch = half_space.scratch();
    let mut apply = |x: &[f64], out: &mut [f64]| {
        half_space.displacement(x, out, &mut scratch);
        for (o, on) in out.iter_mut().zip(mask) {
            if !on {
                *o = 0.0;
            }
        }
    };
    // CG from 0 on G_MM x = 1_M
    let mut x = vec![0.0; cells];
    let mut r: Vec<f64> = mask.iter().map(|on| if *on { 1.0 } else { 0.0 }).collect();
    let mut d = r.clone();
    let mut ad = vec![0.0; cells];
    let mut rr: f64 = r.iter().map(|v| v * v).sum();
    let target = 1e-10 * rr;
    for _ in 0..10 * cells.max(100) {
        apply(&d, &mut ad);
        let dad: f64 = d.iter().zip(&ad).map(|(a, b)| a * b).sum();
        if dad <= 0.0 {
            break;
        }
        let alpha = rr / dad;
        for i in 0..cells {
            x[i] += alpha * d[i];
            r[i] -= alpha * ad[i];
        }
        let next: f64 = r.iter().map(|v| v * v).sum();
        if next <= target {
            break;
        }
        let beta = next / rr;
        rr = next;
        for i in 0..cells {
            d[i] = r[i] + beta * d[i];
        }
    }
    Ok(x.iter().sum::<f64>() / cells as f64)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_masks_stiffness_is_the_load_approach_slope() {
        // the wavy surface in partial contact: the incremental stiffness of the mask
        // against -dp/du of the contact between 0.3 p* and 1.02 times it; the mask
        // changes across the step by its edges' pixels, so to a few per cent
        let (n, d, e) = (256, 1e-6, 1e9);
        let q = 2.0 * std::f64::consts::PI * 2.0 / (n as f64 * d);
        let a = 1e-8;
        let z: Vec<f64> = (0..n * n)
            .map(|k| a * (q * (k % n) as f64 * d).cos())
            .collect();
        let hs = HalfSpace::periodic(n, d, e);
        let p = 0.3 * e * a * q / 2.0;
        let r = flat_contact_masks(&hs, &z, &[p, 1.02 * p]).unwrap();
        let secant = (0.02 * p) / (r[0].0.mean_gap - r[1].0.mean_gap);
        let k = mask_stiffness(&hs, &r[0].1).unwrap();
        println!("mask stiffness {k:.6e} Pa/m, load-approach secant {secant:.6e} Pa/m");
        assert!((k / secant - 1.0).abs() < 0.05, "{k} vs {secant}");
        // the same solve with k_s for E': the conductance, k_s K / E' (Barber)
        let ks = 16.0;
        let thermal = HalfSpace::periodic(n, d, ks);
        let h = mask_stiffness(&thermal, &r[0].1).unwrap();
        // (the two solves stop at a residual of 1e-5 of the right-hand side each)
        assert!(
            (h / (ks * k / e) - 1.0).abs() < 1e-6,
            "{h} vs {}",
            ks * k / e
        );
    }

    #[test]
    fn a_wavy_surface_against_westergaards_exact_contact() {
        // z = A cos(q x) (one-dimensional waves): the contact is whole above
        // p* = E' A q / 2, and below it each wave touches over the fraction
        // (2 / pi) asin(sqrt(p / p*)) of its length (Westergaard 1939; Johnson, Contact
        // Mechanics, 1985, sec. 13.2)
        let (n, d, e) = (256, 1e-6, 1e9);
        let q = 2.0 * std::f64::consts::PI * 2.0 / (n as f64 * d);
        let a = 1e-8;
        let z: Vec<f64> = (0..n * n)
            .map(|k| a * (q * (k % n) as f64 * d).cos())
            .collect();
        let hs = HalfSpace::periodic(n, d, e);
        let full = e * a * q / 2.0;
        let r = flat_contact(&hs, &z, &[2.0 * full]).unwrap()[0];
        assert!((r.area_fraction - 1.0).abs() < 1e-12, "{r:?}");
        assert!(r.mean_gap.abs() < 1e-3 * a, "{r:?}");
        // the gap field's mean is the mean gap (the periodic displacement's mean is 0);
        // they differ by the solve's gap on the contact, which the field sets to 0 (its
        // RMS is the gap residual, 1e-4 of the heights' RMS or less)
        let f = flat_contact_fields(&hs, &z, &[0.3 * full], true).unwrap();
        let mean = f[0].gaps.iter().sum::<f64>() / (n * n) as f64;
        assert!(
            (mean - f[0].point.mean_gap).abs() < 1e-4 * a,
            "{mean:e} vs {:e}",
            f[0].point.mean_gap
        );
        assert!(f[0]
            .gaps
            .iter()
            .zip(&f[0].mask)
            .all(|(g, on)| *g >= 0.0 && (!on || g.to_bits() == 0)));
        for f in [0.1, 0.3, 0.6] {
            let r = flat_contact(&hs, &z, &[f * full]).unwrap()[0];
            let exact = 2.0 / std::f64::consts::PI * f64::sqrt(f).asin();
            // a wave is 128 pixels: the contact's edges to a pixel each, 2/128
            assert!(
                (r.area_fraction - exact).abs() < 2.0 / 128.0,
                "{f}: {r:?} vs {exact}"
            );
        }
    }
}
