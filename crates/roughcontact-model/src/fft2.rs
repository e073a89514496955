//! Two-dimensional real FFTs of an `n x n` grid (row-major): real-to-complex along rows
//! (`realfft`), complex along the `n/2 + 1` columns (`rustfft`). Planned once, shared by
//! threads; each call brings its own scratch.

use std::sync::Arc;

use realfft::{ComplexToReal, RealFftPlanner, RealToComplex};
use rustfft::num_complex::Complex64;
use rustfft::{Fft, FftPlanner};

/// The signed index of bin `k` of an `n`-point transform: `k` up to `n/2`, `k - n` above.
pub fn signed_bin(k: usize, n: usize) -> f64 {
    if k <= n / 2 {
        k as f64
    } else {
        k as f64 - n as f64
    }
}

/// Wavenumbers (rad/m) of the bins of an `n`-point transform of pixel `d`.
pub fn wavenumber(k: usize, n: usize, d: f64) -> f64 {
    2.0 * std::f64::consts::PI * signed_bin(k, n) / (n as f64 * d)
}

/// Rows one task of the pool transforms at least (a row of a few thousand points is a few
/// microseconds: fewer would spend more on the hand-over than on the work).
const ROWS_PER_TASK: usize = 32;

/// Transforms of this size and more run their rows and columns on the threads of the pool;
/// smaller ones serially (a 256^2 ensemble's seeds already fill the pool: handing a
/// 512-point transform's rows out cost it a third more time, measured).
const PARALLEL_FROM: usize = 1024;

/// Columns one task of the pool gathers and transforms (16 complex values, 256 bytes, of
/// each row: whole cache lines).
const COLUMNS_PER_BLOCK: usize = 16;

/// The planned transforms of one size.
pub struct Fft2 {
    n: usize,
    r2c: Arc<dyn RealToComplex<f64>>,
    c2r: Arc<dyn ComplexToReal<f64>>,
    forward: Arc<dyn Fft<f64>>,
    inverse: Arc<dyn Fft<f64>>,
}

impl std::fmt::Debug for Fft2 {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Fft2({0} x {0})", self.n)
    }
}

impl Fft2 {
    /// Plans the transforms of an `n x n` grid (`n` even).
    pub fn new(n: usize) -> Self {
        let mut real = RealFftPlanner::<f64>::new();
        let mut complex = FftPlanner::<f64>::new();
        Self {
            n,
            r2c: real.plan_fft_forward(n),
            c2r: real.plan_fft_inverse(n),
            forward: complex.plan_fft_forward(n),
            inverse: complex.plan_fft_inverse(n),
        }
    }

    /// Side of the grid.
    pub fn n(&self) -> usize {
        self.n
    }

    /// Columns of the half spectrum, `n/2 + 1`.
    pub fn half(&self) -> usize {
        self.n / 2 + 1
    }

    /// Forward transform of `input` (`n * n`, row-major; used as scratch) into
    /// `spectrum` (`n` rows of `n/2 + 1`, row-major), unnormalised.
    pub fn forward(&self, input: &mut [f64], spectrum: &mut [Complex64]) {
        self.forward_rows(input, spectrum, self.n);
    }

    /// [`Fft2::forward`] of an input whose rows from `rows` on are zero (a zero-padded
    /// grid's): their transforms, zero, are written without being computed. The rows'
    /// transforms run on the threads of the pool (each row's arithmetic is the same
    /// whatever the thread: the result is bit for bit the serial one).
    pub fn forward_rows(&self, input: &mut [f64], spectrum: &mut [Complex64], rows: usize) {
        use rayon::prelude::*;
        let (n, h) = (self.n, self.half());
        let rows = rows.min(n);
        let (head, tail) = spectrum.split_at_mut(rows * h);
        // lengths are the planned ones: the transform cannot fail
        let row = |(row, out): (&mut [f64], &mut [Complex64])| {
            let _ = self.r2c.process(row, out);
        };
        if n < PARALLEL_FROM {
            input[..rows * n]
                .chunks_mut(n)
                .zip(head.chunks_mut(h))
                .for_each(row);
        } else {
            input[..rows * n]
                .par_chunks_mut(n)
                .zip(head.par_chunks_mut(h))
                .with_min_len(ROWS_PER_TASK)
                .for_each(row);
        }
        tail.iter_mut().for_each(|v| *v = Complex64::new(0.0, 0.0));
        self.columns(spectrum, &self.forward);
    }

    /// Inverse transform of `spectrum` (destroyed) into `output`, normalised by `n^2`.
    pub fn inverse(&self, spectrum: &mut [Complex64], output: &mut [f64]) {
        self.inverse_rows(spectrum, output, self.n);
    }

    /// [`Fft2::inverse`] of only the output's first `rows` rows (the rest of `output` is
    /// left as it was): what a zero-padded convolution keeps. Rows in parallel, as
    /// [`Fft2::forward_rows`].
    pub fn inverse_rows(&self, spectrum: &mut [Complex64], output: &mut [f64], rows: usize) {
        use rayon::prelude::*;
        let (n, h) = (self.n, self.half());
        let rows = rows.min(n);
        self.columns(spectrum, &self.inverse);
        let scale = 1.0 / (n * n) as f64;
        let row = |(row, out): (&mut [Complex64], &mut [f64])| {
            // the imaginary parts of the first and last bins of a real signal's row
            // spectrum are zero up to rounding; realfft refuses them otherwise
            row[0].im = 0.0;
            row[h - 1].im = 0.0;
            let _ = self.c2r.process(row, out);
            out.iter_mut().for_each(|v| *v *= scale);
        };
        if n < PARALLEL_FROM {
            spectrum[..rows * h]
                .chunks_mut(h)
                .zip(output[..rows * n].chunks_mut(n))
                .for_each(row);
        } else {
            spectrum[..rows * h]
                .par_chunks_mut(h)
                .zip(output[..rows * n].par_chunks_mut(n))
                .with_min_len(ROWS_PER_TASK)
                .for_each(row);
        }
    }

    /// The column transforms, in waves of [`COLUMNS_PER_BLOCK`]-column blocks: each block
    /// gathered into a contiguous buffer and transformed on a thread of the pool, then the
    /// wave written back row by row in parallel. Each column's transform is the serial
    /// one's arithmetic, so the result is bit for bit the same on any number of threads.
    fn columns(&self, spectrum: &mut [Complex64], fft: &Arc<dyn Fft<f64>>) {
        use rayon::prelude::*;
        let (n, h) = (self.n, self.half());
        let zero = Complex64::new(0.0, 0.0);
        if n < PARALLEL_FROM {
            let mut column = vec![zero; n];
            let mut scratch = vec![zero; fft.get_inplace_scratch_len()];
            for c in 0..h {
                for (r, v) in column.iter_mut().enumerate() {
                    *v = spectrum[r * h + c];
                }
                fft.process_with_scratch(&mut column, &mut scratch);
                for (r, v) in column.iter().enumerate() {
                    spectrum[r * h + c] = *v;
                }
            }
            return;
        }
        let block = COLUMNS_PER_BLOCK.min(h);
        let wave = block * 2 * rayon::current_num_threads().max(1);
        let mut work = vec![zero; wave.min(h) * n];
        let mut start = 0;
        while start < h {
            let end = (start + wave).min(h);
            let columns = end - start;
            let view: &[Complex64] = spectrum;
            work[..columns * n]
                .par_chunks_mut(block * n)
                .enumerate()
                .for_each(|(b, buf)| {
                    let c0 = start + b * block;
                    let width = buf.len() / n;
                    for r in 0..n {
                        let row = &view[r * h + c0..r * h + c0 + width];
                        for (k, v) in row.iter().enumerate() {
                            buf[k * n + r] = *v;
                        }
                    }
                    let mut scratch = vec![zero; fft.get_inplace_scratch_len()];
                    fft.process_with_scratch(buf, &mut scratch);
                });
            let done: &[Complex64] = &work[..columns * n];
            spectrum
                .par_chunks_mut(h)
                .enumerate()
                .with_min_len(ROWS_PER_TASK)
                .for_each(|(r, row)| {
                    for (k, v) in row[start..end].iter_mut().enumerate() {
                        *v = done[k * n + r];
                    }
                });
            start = end;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A deterministic, irregular `n x n` field.
    fn sample(n: usize) -> Vec<f64> {
        (0..n * n)
            .map(|i| ((i * 7919) % 97) as f64 / 97.0 - 0.3)
            .collect()
    }

    #[test]
    fn round_trip_and_a_known_transform() {
        let n = 16;
        let f = Fft2::new(n);
        let x = sample(n);
        let mut work = x.clone();
        let mut s = vec![Complex64::new(0.0, 0.0); n * f.half()];
        f.forward(&mut work, &mut s);
        // the DC bin is the sum
        let sum: f64 = x.iter().sum();
        assert!((s[0].re - sum).abs() < 1e-12 && s[0].im.abs() < 1e-12);
        // one bin against the direct sum
        let (kr, kc) = (3usize, 5usize);
        let mut direct = Complex64::new(0.0, 0.0);
        for r in 0..n {
            for c in 0..n {
                let phase = -2.0 * std::f64::consts::PI * ((kr * r + kc * c) as f64) / n as f64;
                direct += x[r * n + c] * Complex64::new(phase.cos(), phase.sin());
            }
        }
        assert!((s[kr * f.half() + kc] - direct).norm() < 1e-10);
        let mut back = vec![0.0; n * n];
        f.inverse(&mut s, &mut back);
        for (a, b) in x.iter().zip(&back) {
            assert!((a - b).abs() < 1e-13);
        }
    }

    #[test]
    fn the_parallel_transforms_are_the_serial_ones_bit_for_bit() {
        // at PARALLEL_FROM the rows and columns go to the pool; the same input through the
        // serial loops (one column at a time, as below the threshold) gives the same bits
        let n = PARALLEL_FROM;
        let f = Fft2::new(n);
        let x = sample(n);
        let mut work = x.clone();
        let mut s = vec![Complex64::new(0.0, 0.0); n * f.half()];
        f.forward(&mut work, &mut s);
        // the serial reference: rows, then each column alone
        let h = f.half();
        let mut reference = vec![Complex64::new(0.0, 0.0); n * h];
        let mut input = x.clone();
        for (row, out) in input.chunks_mut(n).zip(reference.chunks_mut(h)) {
            let _ = f.r2c.process(row, out);
        }
        let mut column = vec![Complex64::new(0.0, 0.0); n];
        for c in 0..h {
            for (r, v) in column.iter_mut().enumerate() {
                *v = reference[r * h + c];
            }
            f.forward.process(&mut column);
            for (r, v) in column.iter().enumerate() {
                reference[r * h + c] = *v;
            }
        }
        assert!(s
            .iter()
            .zip(&reference)
            .all(|(p, q)| p.re.to_bits() == q.re.to_bits() && p.im.to_bits() == q.im.to_bits()));
        let mut back = vec![0.0; n * n];
        f.inverse(&mut s, &mut back);
        let worst = x
            .iter()
            .zip(&back)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(worst < 1e-12, "{worst}");
    }

    #[test]
    fn the_padded_rows_transforms_are_the_whole_ones_bit_for_bit() {
        // an input zero from row 9 on: the forward transform skipping those rows, and the
        // inverse of the first 9 rows only, equal the whole transforms exactly
        let n = 18;
        let f = Fft2::new(n);
        let x: Vec<f64> = (0..n * n)
            .map(|i| {
                if i / n < 9 {
                    ((i * 7919) % 97) as f64 / 97.0 - 0.3
                } else {
                    0.0
                }
            })
            .collect();
        let (mut a, mut b) = (x.clone(), x.clone());
        let mut whole = vec![Complex64::new(0.0, 0.0); n * f.half()];
        let mut part = vec![Complex64::new(1.0, 1.0); n * f.half()];
        f.forward(&mut a, &mut whole);
        f.forward_rows(&mut b, &mut part, 9);
        assert!(whole
            .iter()
            .zip(&part)
            .all(|(p, q)| p.re.to_bits() == q.re.to_bits() && p.im.to_bits() == q.im.to_bits()));
        let (mut all, mut first) = (vec![0.0; n * n], vec![7.0; n * n]);
        f.inverse(&mut whole.clone(), &mut all);
        f.inverse_rows(&mut part, &mut first, 9);
        assert!(all[..9 * n]
            .iter()
            .zip(&first[..9 * n])
            .all(|(p, q)| p.to_bits() == q.to_bits()));
        assert!(first[9 * n..].iter().all(|v| v.to_bits() == 7f64.to_bits()));
    }
}
