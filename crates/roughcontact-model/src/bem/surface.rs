//! Gaussian random surfaces with an isotropic power spectrum: flat below the roll-off
//! wavenumber `q_r`, self-affine `(q/q_r)^(-2(1+H))` up to the short-wavelength cutoff
//! `q_s`, zero beyond. Realised by filtering white Gaussian noise in Fourier space (the
//! Hermitian symmetry of a real field is then automatic), seeded and reproducible, scaled
//! to the RMS height exactly; the cutoff `q_s` is chosen so that the expected RMS profile
//! slope is the one asked for.

use rand_core::{Rng, SeedableRng};
use rustfft::num_complex::Complex64;

use roughcontact_core::error::ParamError;
use roughcontact_core::params::{Name, Param};

use crate::fft2::{wavenumber, Fft2};

/// The spectrum asked for.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpectrumSpec {
    /// RMS height sigma, m.
    pub roughness: f64,
    /// RMS profile slope m (along one direction).
    pub slope: f64,
    /// Hurst exponent H of the self-affine range, in (0, 1].
    pub hurst: f64,
    /// Roll-off wavelength 2 pi / q_r, m; `None`: found from sigma and m with the cutoff at
    /// [`CUTOFF_PIXELS`] pixels.
    pub rolloff: Option<f64>,
}

/// The shortest wavelength of a surface whose roll-off is found, in pixels: four pixels
/// resolve a wavelength's peaks and valleys (at two, the Nyquist limit, a contact spot is
/// a single pixel).
pub const CUTOFF_PIXELS: f64 = 4.0;

/// The wavenumbers of a spectrum on a grid: roll-off `q_r` and cutoff `q_s`, rad/m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Wavenumbers {
    /// Roll-off.
    pub rolloff: f64,
    /// Short-wavelength cutoff.
    pub cutoff: f64,
}

/// A realised surface and its statistics.
#[derive(Debug, Clone, PartialEq)]
pub struct Surface {
    /// Heights, m (`n x n`, row-major, zero mean).
    pub heights: Vec<f64>,
    /// RMS height, m.
    pub roughness: f64,
    /// RMS slope along x (rows' direction).
    pub slope_x: f64,
    /// RMS slope along y.
    pub slope_y: f64,
    /// RMS gradient sqrt(m_x^2 + m_y^2) (sqrt 2 times the profile slope of an isotropic
    /// surface).
    pub gradient: f64,
    /// The short-wavelength cutoff 2 pi / q_s used, m.
    pub cutoff: f64,
    /// The roll-off wavelength 2 pi / q_r used, m.
    pub rolloff: f64,
}

impl Surface {
    /// The RMS profile slope, the mean of the two directions' (what the model's m is).
    pub fn slope(&self) -> f64 {
        (0.5 * (self.slope_x.powi(2) + self.slope_y.powi(2))).sqrt()
    }
}

/// The filter amplitude sqrt(C(q)) (unnormalised) of the spectrum with cutoff `qs`.
fn amplitude(q: f64, qr: f64, qs: f64, hurst: f64) -> f64 {
    if q > qs || q == 0.0 {
        0.0
    } else if q < qr {
        1.0
    } else {
        (q / qr).powf(-(1.0 + hurst))
    }
}

/// The bins of an `n x n` transform grouped by wavenumber magnitude: every bin `(i, j)`
/// with the same `i^2 + j^2` has the same amplitude, so a sum over the grid of a function
/// of `|q|` times a power of `q_x` is a sum over these shells, in increasing `|q|` (at
/// 1024^2 about 80 000 shells for the million bins, built from the quarter `i, j >= 0`
/// with each bin's multiplicity; the weights are integer sums, exact).
struct Shells {
    /// `|q|`, rad/m.
    q: Vec<f64>,
    /// Bins in the shell.
    w0: Vec<f64>,
    /// Their sum of `q_x^2`, 1/m^2.
    w2: Vec<f64>,
    /// Their sum of `q_x^4`, 1/m^4.
    w4: Vec<f64>,
}

impl Shells {
    fn new(n: usize, d: f64) -> Self {
        let half = n / 2;
        // the signed bins of an even n: 0 and n/2 once, the others twice (k and -k)
        let times = |k: usize| if k == 0 || 2 * k == n { 1u64 } else { 2 };
        let mut bins: Vec<(u64, u64, u64)> = Vec::with_capacity((half + 1) * (half + 1));
        for i in 0..=half.min(n - 1) {
            for j in 0..=half.min(n - 1) {
                let (i2, j2) = ((i * i) as u64, (j * j) as u64);
                bins.push((i2 + j2, j2, times(i) * times(j)));
            }
        }
        bins.sort_unstable();
        let unit = 2.0 * std::f64::consts::PI / (n as f64 * d);
        let mut shells = Shells {
            q: Vec::new(),
            w0: Vec::new(),
            w2: Vec::new(),
            w4: Vec::new(),
        };
        let mut k = 0;
        while k < bins.len() {
            let key = bins[k].0;
            let (mut c, mut s2, mut s4) = (0u64, 0u128, 0u128);
            while k < bins.len() && bins[k].0 == key {
                let (_, j2, m) = bins[k];
                c += m;
                s2 += (m * j2) as u128;
                s4 += m as u128 * (j2 as u128 * j2 as u128);
                k += 1;
            }
            shells.q.push(unit * (key as f64).sqrt());
            shells.w0.push(c as f64);
            shells.w2.push(unit.powi(2) * s2 as f64);
            shells.w4.push(unit.powi(4) * s4 as f64);
        }
        shells
    }

    /// The spectrum's profile moment ratios along x, `(m2/m0, m4/m0)`.
    fn ratios(&self, qr: f64, qs: f64, hurst: f64) -> (f64, f64) {
        let (mut m0, mut m2, mut m4) = (0.0, 0.0, 0.0);
        for (k, q) in self.q.iter().enumerate() {
            if *q > qs {
                break;
            }
            let a2 = amplitude(*q, qr, qs, hurst).powi(2);
            m0 += a2 * self.w0[k];
            m2 += a2 * self.w2[k];
            m4 += a2 * self.w4[k];
        }
        if m0 > 0.0 {
            (m2 / m0, m4 / m0)
        } else {
            (0.0, 0.0)
        }
    }
}

/// The expected profile moments along x of the spectrum `q` on a grid of `n` pixels of
/// side `d` (m): `(m2/m0, m4/m0)`, 1/m^2 and 1/m^4 (the summits' statistics, McCool).
pub fn profile_moment_ratios(n: usize, d: f64, q: Wavenumbers, hurst: f64) -> (f64, f64) {
    Shells::new(n, d).ratios(q.rolloff, q.cutoff, hurst)
}

/// The spectrum's wavenumbers on a grid of `n` pixels of side `d`: with a roll-off given,
/// the cutoff (between it and the grid's Nyquist wavenumber) whose spectrum has the slope
/// asked for; without, the cutoff at [`CUTOFF_PIXELS`] pixels and the roll-off (between it
/// and the window) that gives the slope.
pub fn spectrum_for(spec: &SpectrumSpec, n: usize, d: f64) -> Result<Wavenumbers, ParamError> {
    let two_pi = 2.0 * std::f64::consts::PI;
    let window = n as f64 * d;
    let shells = Shells::new(n, d);
    let target = (spec.slope / spec.roughness).powi(2);
    let slope_key = Name::Key(roughcontact_core::params::Key::effective(Param::Slope));
    let bisect = |lo: f64, hi: f64, rising: bool, f: &dyn Fn(f64) -> f64| {
        let side = |mid: f64| (f(mid.exp()) < target) == rising;
        crate::roots::midpoint(crate::roots::bisect(
            lo,
            hi,
            side,
            crate::roots::Tol::Exhaust,
            60,
        ))
        .exp()
    };
    match spec.rolloff {
        Some(rolloff) => {
            let qr = two_pi / rolloff;
            let nyquist = std::f64::consts::PI / d;
            if !(rolloff <= window && rolloff > 2.0 * d) {
                return Err(ParamError::invalid(
                    Name::Key(roughcontact_core::params::Key::effective(Param::Rolloff)),
                    rolloff,
                    format!(
                        "must lie between two pixels ({:.3e} m) and the window ({window:.3e} m)",
                        2.0 * d
                    ),
                ));
            }
            let at = |qs: f64| shells.ratios(qr, qs, spec.hurst).0;
            let top = nyquist * std::f64::consts::SQRT_2;
            let (least, most) = (at(qr), at(top));
            if target > most {
                return Err(ParamError::invalid(
                    slope_key,
                    spec.slope,
                    format!(
                        "is too steep for this grid: with sigma = {:.3e} m, Hurst {} and roll-off \
                     {rolloff:.3e} m its wavelengths would go below two pixels ({:.3e} m); the \
                     grid gives at most m = {:.4}: refine the grid (more pixels or a smaller \
                     window), or leave the roll-off to be found",
                        spec.roughness,
                        spec.hurst,
                        2.0 * d,
                        spec.roughness * most.sqrt()
                    ),
                ));
            }
            if target < least {
                return Err(ParamError::invalid(
                    slope_key,
                    spec.slope,
                    format!(
                    "is too gentle for a roll-off of {rolloff:.3e} m: the roll-off range alone \
                     gives m = {:.4}; give a longer roll-off wavelength",
                    spec.roughness * least.sqrt()
                ),
                ));
            }
            Ok(Wavenumbers {
                rolloff: qr,
                cutoff: bisect(qr.ln(), top.ln(), true, &at),
            })
        }
        None => {
            let qs = two_pi / (CUTOFF_PIXELS * d);
            let at = |qr: f64| shells.ratios(qr, qs, spec.hurst).0;
            let longest = two_pi / window;
            let (least, most) = (at(longest), at(qs));
            if target > most {
                return Err(ParamError::invalid(
                    slope_key,
                    spec.slope,
                    format!(
                        "is too steep for this grid: sigma = {:.3e} m with wavelengths down to \
                     {:.0} pixels ({:.3e} m) gives at most m = {:.4}: refine the grid (more \
                     pixels or a smaller window)",
                        spec.roughness,
                        CUTOFF_PIXELS,
                        CUTOFF_PIXELS * d,
                        spec.roughness * most.sqrt()
                    ),
                ));
            }
            if target < least {
                return Err(ParamError::invalid(
                    slope_key,
                    spec.slope,
                    format!(
                    "is too gentle for this window: a spectrum from the window ({window:.3e} m) \
                     down to {:.3e} m gives at least m = {:.4}: a larger window or a coarser grid",
                    CUTOFF_PIXELS * d,
                    spec.roughness * least.sqrt()
                ),
                ));
            }
            // the ratio falls as the roll-off wavenumber falls (more long waves)
            Ok(Wavenumbers {
                rolloff: bisect(longest.ln(), qs.ln(), true, &at),
                cutoff: qs,
            })
        }
    }
}

/// Realises the surface of `spec` with wavenumbers `q` (from [`spectrum_for`]) on `n x n`
/// pixels of side `d` from `seed`.
pub fn generate(
    spec: &SpectrumSpec,
    q: Wavenumbers,
    n: usize,
    d: f64,
    fft: &Fft2,
    seed: u64,
) -> Surface {
    let (qr, qs) = (q.rolloff, q.cutoff);
    let mut rng = rand_pcg::Pcg64::seed_from_u64(seed);
    let mut noise: Vec<f64> = (0..n * n)
        .map(|_| {
            let u = ((rng.next_u64() >> 11) as f64 + 0.5) * (1.0 / (1u64 << 53) as f64);
            crate::studies::uncertainty::dist::normal_quantile(u)
        })
        .collect();
    let h = fft.half();
    let mut spectrum = vec![Complex64::new(0.0, 0.0); n * h];
    fft.forward(&mut noise, &mut spectrum);
    for r in 0..n {
        let qy = wavenumber(r, n, d);
        for c in 0..h {
            let qx = wavenumber(c, n, d);
            spectrum[r * h + c] *= amplitude(qx.hypot(qy), qr, qs, spec.hurst);
        }
    }
    // the slopes by spectral differentiation (i q_x Z, i q_y Z)
    let mut dx = spectrum.clone();
    let mut dy = spectrum.clone();
    for r in 0..n {
        let qy = wavenumber(r, n, d);
        for c in 0..h {
            // the Nyquist column's derivative is not a real field's: zero (the spectrum is
            // cut below it anyway)
            let qx = if c == n / 2 { 0.0 } else { wavenumber(c, n, d) };
            let qy = if r == n / 2 { 0.0 } else { qy };
            dx[r * h + c] *= Complex64::new(0.0, qx);
            dy[r * h + c] *= Complex64::new(0.0, qy);
        }
    }
    let mut z = vec![0.0; n * n];
    fft.inverse(&mut spectrum, &mut z);
    let rms = |v: &[f64]| {
        let m = v.iter().sum::<f64>() / v.len() as f64;
        (v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / v.len() as f64).sqrt()
    };
    let mean = z.iter().sum::<f64>() / z.len() as f64;
    let scale = spec.roughness / rms(&z).max(f64::MIN_POSITIVE);
    z.iter_mut().for_each(|v| *v = (*v - mean) * scale);
    let mut gx = vec![0.0; n * n];
    let mut gy = vec![0.0; n * n];
    fft.inverse(&mut dx, &mut gx);
    fft.inverse(&mut dy, &mut gy);
    let (sx, sy) = (rms(&gx) * scale, rms(&gy) * scale);
    Surface {
        heights: z,
        roughness: spec.roughness,
        slope_x: sx,
        slope_y: sy,
        gradient: sx.hypot(sy),
        cutoff: 2.0 * std::f64::consts::PI / qs,
        rolloff: 2.0 * std::f64::consts::PI / qr,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The shells' moments are the sums over every bin of the grid (even and odd sides).
    #[test]
    fn shells_sum_what_the_grid_sums() {
        for n in [16usize, 17, 64] {
            let (d, qr, hurst) = (1e-6, 2.0e5, 0.7);
            let qs = 0.8 * std::f64::consts::PI / d;
            let (mut m0, mut m2, mut m4) = (0.0, 0.0, 0.0);
            for r in 0..n {
                let qy = wavenumber(r, n, d);
                for c in 0..n {
                    let qx = wavenumber(c, n, d);
                    let a2 = amplitude(qx.hypot(qy), qr, qs, hurst).powi(2);
                    m0 += a2;
                    m2 += a2 * qx * qx;
                    m4 += a2 * qx.powi(4);
                }
            }
            let (r2, r4) = Shells::new(n, d).ratios(qr, qs, hurst);
            // rounding only (the two sum in different orders)
            assert!(
                (r2 / (m2 / m0) - 1.0).abs() < 1e-12,
                "{n}: {r2} {}",
                m2 / m0
            );
            assert!(
                (r4 / (m4 / m0) - 1.0).abs() < 1e-12,
                "{n}: {r4} {}",
                m4 / m0
            );
        }
    }

    #[test]
    fn realised_statistics_are_the_ones_asked_for() {
        let spec = SpectrumSpec {
            roughness: 1.41e-6,
            slope: 0.107,
            hurst: 0.8,
            rolloff: None,
        };
        let (n, d) = (256, 2e-3 / 256.0);
        let qs = spectrum_for(&spec, n, d).unwrap();
        assert!((2.0 * std::f64::consts::PI / qs.cutoff / (4.0 * d) - 1.0).abs() < 1e-12);
        // a roll-off given: the cutoff is found, and the same roll-off gives it back
        let given = SpectrumSpec {
            rolloff: Some(2.0 * std::f64::consts::PI / qs.rolloff),
            ..spec
        };
        let back = spectrum_for(&given, n, d).unwrap();
        // the discrete spectrum's slope steps as the cutoff crosses a bin: back to within
        // one bin spacing 2 pi / window
        let bin = 2.0 * std::f64::consts::PI / (n as f64 * d);
        assert!((back.cutoff - qs.cutoff).abs() < bin, "{back:?} {qs:?}");
        let fft = Fft2::new(n);
        let mut slopes = Vec::new();
        for seed in 0..8 {
            let s = generate(&spec, qs, n, d, &fft, seed);
            assert!((s.roughness - 1.41e-6).abs() < 1e-18);
            let mean = s.heights.iter().sum::<f64>() / s.heights.len() as f64;
            assert!(mean.abs() < 1e-18);
            // isotropic: the gradient is sqrt 2 times the profile slope
            assert!((s.gradient / s.slope() - std::f64::consts::SQRT_2).abs() < 1e-12);
            slopes.push(s.slope());
        }
        // the expected slope within the scatter of 8 realisations (a few per cent: the
        // slope is dominated by the many short wavelengths)
        let mean = slopes.iter().sum::<f64>() / slopes.len() as f64;
        assert!((mean / 0.107 - 1.0).abs() < 0.03, "{mean}");
        // a finite-difference slope agrees with the spectral one to the discretisation
        let s = generate(&spec, qs, n, d, &fft, 1);
        let mut fd = 0.0;
        for r in 0..n {
            for c in 0..n {
                let next = s.heights[r * n + (c + 1) % n];
                fd += ((next - s.heights[r * n + c]) / d).powi(2);
            }
        }
        let fd = (fd / (n * n) as f64).sqrt();
        assert!(
            fd < s.slope_x && fd > 0.7 * s.slope_x,
            "{fd} vs {}",
            s.slope_x
        );
        // reproducible
        assert_eq!(
            generate(&spec, qs, n, d, &fft, 3),
            generate(&spec, qs, n, d, &fft, 3)
        );
    }

    #[test]
    fn impossible_spectra_are_refused() {
        let (n, d) = (64, 2e-3 / 64.0);
        let mut spec = SpectrumSpec {
            roughness: 1.41e-6,
            slope: 0.5,
            hurst: 0.8,
            rolloff: None,
        };
        let e = spectrum_for(&spec, n, d).unwrap_err().to_string();
        assert!(e.contains("slope") && e.contains("too steep"), "{e}");
        spec.rolloff = Some(250e-6);
        let e = spectrum_for(&spec, n, d).unwrap_err().to_string();
        assert!(e.contains("too steep"), "{e}");
        spec.slope = 1e-4;
        let e = spectrum_for(&spec, 256, 2e-3 / 256.0)
            .unwrap_err()
            .to_string();
        assert!(e.contains("too gentle"), "{e}");
        spec.rolloff = Some(1.0);
        assert!(spectrum_for(&spec, 256, 2e-3 / 256.0).is_err());
    }
}
