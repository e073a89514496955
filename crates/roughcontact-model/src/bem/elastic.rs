//! The elastic half-space on a square grid: the exact influence of a uniformly loaded
//! square pixel (Love 1929) and its convolution with a pressure field by FFT on a grid
//! padded to twice the size (the DC-FFT approach of Liu, Wang and Liu 2000: the periodic
//! convolution of the padded arrays equals the linear one on the original grid).

use rustfft::num_complex::Complex64;

use crate::fft2::Fft2;

/// `X ln(Y + r) + Y ln(X + r)`, `r = sqrt(X^2 + Y^2)`: an antiderivative of `1/r` in both
/// variables, valid in every quadrant (a term whose coefficient is zero is zero).
fn corner(x: f64, y: f64) -> f64 {
    let r = x.hypot(y);
    let term = |c: f64, a: f64| if c == 0.0 { 0.0 } else { c * (a + r).ln() };
    term(x, y) + term(y, x)
}

/// Surface displacement at `(x, y)` from a unit pressure on the square pixel of side `d`
/// centred at the origin, times `pi E'`: the integral of `1/r` over the pixel.
pub fn pixel_influence(x: f64, y: f64, d: f64) -> f64 {
    let a = 0.5 * d;
    corner(x + a, y + a) - corner(x - a, y + a) - corner(x + a, y - a) + corner(x - a, y - a)
}

/// The half-space of effective modulus `E'` on an `n x n` grid of pixel `d`: the influence
/// spectrum on the padded `2n x 2n` grid, planned once.
#[derive(Debug)]
pub struct HalfSpace {
    n: usize,
    pixel: f64,
    modulus: f64,
    fft: Fft2,
    kernel: Vec<Complex64>,
    /// Periodic (the grid repeats; no padding) rather than an isolated window.
    periodic: bool,
}

impl HalfSpace {
    /// The half-space of modulus `modulus` (E', Pa) on `n x n` pixels of side `pixel` (m).
    pub fn new(n: usize, pixel: f64, modulus: f64) -> Self {
        let m = 2 * n;
        let fft = Fft2::new(m);
        let offset = |i: usize| {
            if i <= n {
                i as f64
            } else {
                i as f64 - m as f64
            }
        };
        let scale = 1.0 / (std::f64::consts::PI * modulus);
        let mut k = vec![0.0; m * m];
        // rows on the pool's threads (each value is computed alone: the same on any number)
        use rayon::prelude::*;
        k.par_chunks_mut(m).enumerate().for_each(|(i, row)| {
            for (j, v) in row.iter_mut().enumerate() {
                *v = scale * pixel_influence(offset(i) * pixel, offset(j) * pixel, pixel);
            }
        });
        let mut kernel = vec![Complex64::new(0.0, 0.0); m * fft.half()];
        fft.forward(&mut k, &mut kernel);
        Self {
            n,
            pixel,
            modulus,
            fft,
            kernel,
            periodic: false,
        }
    }

    /// The half-space under a periodic grid (the `n x n` window repeats without end, a
    /// nominally flat contact): `u(q) = 2 p(q) / (E' |q|)` for each wavenumber of the
    /// grid but the mean, whose displacement is the rigid approach's (zero here); `n` even.
    /// Persson's theory is of this problem.
    pub fn periodic(n: usize, pixel: f64, modulus: f64) -> Self {
        let fft = Fft2::new(n);
        let h = fft.half();
        let mut kernel = vec![Complex64::new(0.0, 0.0); n * h];
        for r in 0..n {
            let qy = crate::fft2::wavenumber(r, n, pixel);
            for c in 0..h {
                let q = crate::fft2::wavenumber(c, n, pixel).hypot(qy);
                if q > 0.0 {
                    // the inverse transform divides by n^2: the kernel is the plain ratio
                    kernel[r * h + c] = Complex64::new(2.0 / (modulus * q), 0.0);
                }
            }
        }
        Self {
            n,
            pixel,
            modulus,
            fft,
            kernel,
            periodic: true,
        }
    }

    /// Whether the grid repeats ([`HalfSpace::periodic`]).
    pub fn is_periodic(&self) -> bool {
        self.periodic
    }

    /// Side of the grid (pixels).
    pub fn n(&self) -> usize {
        self.n
    }

    /// Effective modulus E', Pa.
    pub fn modulus(&self) -> f64 {
        self.modulus
    }

    /// Side of a pixel, m.
    pub fn pixel(&self) -> f64 {
        self.pixel
    }

    /// Scratch for [`HalfSpace::displacement`].
    pub fn scratch(&self) -> Scratch {
        let m = if self.periodic { self.n } else { 2 * self.n };
        Scratch {
            real: vec![0.0; m * m],
            spectrum: vec![Complex64::new(0.0, 0.0); m * self.fft.half()],
        }
    }

    /// The surface displacement `u` (m, `n x n`) under the pressure `p` (Pa, `n x n`).
    pub fn displacement(&self, p: &[f64], u: &mut [f64], s: &mut Scratch) {
        if self.periodic {
            s.real.copy_from_slice(p);
            self.fft.forward(&mut s.real, &mut s.spectrum);
            for (a, k) in s.spectrum.iter_mut().zip(&self.kernel) {
                *a *= k;
            }
            self.fft.inverse(&mut s.spectrum, u);
            return;
        }
        let (n, m) = (self.n, 2 * self.n);
        // the padding's rows n.. are zero from the scratch's making and never written (the
        // transforms below skip them); its columns n.. of the first n rows are the last
        // call's scratch: zeroed
        for r in 0..n {
            let row = &mut s.real[r * m..(r + 1) * m];
            row[..n].copy_from_slice(&p[r * n..r * n + n]);
            row[n..].fill(0.0);
        }
        // the padding's rows are zero in and not wanted out: their row transforms skipped
        self.fft.forward_rows(&mut s.real, &mut s.spectrum, n);
        for (a, k) in s.spectrum.iter_mut().zip(&self.kernel) {
            *a *= k;
        }
        self.fft.inverse_rows(&mut s.spectrum, &mut s.real, n);
        for r in 0..n {
            u[r * n..r * n + n].copy_from_slice(&s.real[r * m..r * m + n]);
        }
    }
}

/// Work arrays of one convolution (one per thread).
#[derive(Debug, Clone)]
pub struct Scratch {
    real: Vec<f64>,
    spectrum: Vec<Complex64>,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pixel_influence_at_the_centre_and_far_away() {
        // the integral of 1/r over a square of side c from its centre: 4 c ln(1 + sqrt 2)
        let c = 2.0;
        let want = 4.0 * c * (1.0 + 2f64.sqrt()).ln();
        assert!((pixel_influence(0.0, 0.0, c) / want - 1.0).abs() < 1e-14);
        // far away: area / distance (a point load), to (c/r)^2
        let r = 100.0;
        assert!((pixel_influence(r, 0.0, c) * r / (c * c) - 1.0).abs() < 1e-4);
        // against a midpoint quadrature of 1/r (400^2 points) at a neighbouring pixel
        let (x, y) = (1.7, -0.9);
        let q = 400;
        let h = c / q as f64;
        let mut sum = 0.0;
        for i in 0..q {
            for j in 0..q {
                let xs = -1.0 + (i as f64 + 0.5) * h;
                let ys = -1.0 + (j as f64 + 0.5) * h;
                sum += h * h / (x - xs).hypot(y - ys);
            }
        }
        assert!((pixel_influence(x, y, c) / sum - 1.0).abs() < 1e-5, "{sum}");
    }

    #[test]
    fn the_periodic_half_space_of_a_sine_pressure_is_the_exact_one() {
        // p = p0 cos(q x): u = 2 p0 cos(q x) / (E' q) (Johnson, Contact Mechanics, the
        // periodic pressure on a half-space)
        let (n, d, e, p0) = (64, 1e-6, 100e9, 1e6);
        let hs = HalfSpace::periodic(n, d, e);
        let q = 2.0 * std::f64::consts::PI * 3.0 / (n as f64 * d);
        let p: Vec<f64> = (0..n * n)
            .map(|k| p0 * (q * (k % n) as f64 * d).cos())
            .collect();
        let mut u = vec![0.0; n * n];
        let mut s = hs.scratch();
        hs.displacement(&p, &mut u, &mut s);
        for k in [0, 5, 77, 1000, n * n - 1] {
            let want = 2.0 * p0 * (q * (k % n) as f64 * d).cos() / (e * q);
            assert!(
                (u[k] - want).abs() < 1e-12 * 2.0 * p0 / (e * q),
                "{k}: {} vs {want}",
                u[k]
            );
        }
    }

    #[test]
    fn fft_convolution_equals_the_direct_sum() {
        let (n, d, e) = (12, 1e-6, 100e9);
        let hs = HalfSpace::new(n, d, e);
        let p: Vec<f64> = (0..n * n).map(|i| ((i * 31) % 17) as f64 * 1e6).collect();
        let mut u = vec![0.0; n * n];
        let mut s = hs.scratch();
        // the scratch used before (its padding's columns hold the last call's values): the
        // answer is a fresh scratch's
        let other: Vec<f64> = (0..n * n).map(|i| ((i * 7) % 5) as f64 * 3e6).collect();
        hs.displacement(&other, &mut u, &mut s);
        hs.displacement(&p, &mut u, &mut s);
        let mut fresh = vec![0.0; n * n];
        hs.displacement(&p, &mut fresh, &mut hs.scratch());
        assert_eq!(u, fresh);
        let scale = 1.0 / (std::f64::consts::PI * e);
        for &(i, j) in &[(0usize, 0usize), (5, 7), (11, 11), (3, 10)] {
            let mut direct = 0.0;
            for a in 0..n {
                for b in 0..n {
                    direct += p[a * n + b]
                        * scale
                        * pixel_influence((i as f64 - a as f64) * d, (j as f64 - b as f64) * d, d);
                }
            }
            assert!((u[i * n + j] / direct - 1.0).abs() < 1e-10, "{i} {j}");
        }
    }
}
