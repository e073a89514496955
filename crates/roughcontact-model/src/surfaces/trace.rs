//! Surface parameters from a measured profile (a profilometer trace): the RMS roughness
//! `sigma` (Rq) and the RMS profile slope `m` (Delta q, the `m` of Eq. 1) the model needs,
//! with Ra, skewness, kurtosis, their sampling errors and the checks a user needs.
//!
//! Steps, each a standard one:
//!
//! 1. **Form removal**: the least-squares line, circle (algebraic fit, then the residual
//!    from the fitted arc) or polynomial of a given degree, subtracted from the trace.
//! 2. **Waviness** (with a cutoff `lambda_c`): the ISO 16610-21 Gaussian profile filter,
//!    weighting `s(x) = exp(-pi (x / (a lambda_c))^2) / (a lambda_c)`, `a = sqrt(ln 2 / pi)`
//!    (50 % transmission at `lambda_c`), truncated at `+-lambda_c` (where the weight is
//!    6.5e-7 of its peak) and renormalised; the mean line is subtracted and `lambda_c` is
//!    trimmed at each end, where the filter would run off the trace.
//! 3. **Parameters** on what remains (ISO 4287): `Rq = sqrt(mean z^2)`, `Ra = mean |z|`,
//!    `Rsk = mean z^3 / Rq^3`, `Rku = mean z^4 / Rq^4`, and `Delta q` the RMS of the local
//!    slope by the seven-point formula of ISO 4287,
//!    `dz/dx = (z[i+3] - 9 z[i+2] + 45 z[i+1] - 45 z[i-1] + 9 z[i-2] - z[i-3]) / (60 dx)`.
//! 4. **Sampling error** of Rq and Delta q from the trace's own autocorrelation (for a
//!    Gaussian process the variance of the mean square is `(2 / N) sum_k rho_k^2` times its
//!    square, so the relative standard error of the RMS is `sqrt(sum_k rho_k^2 / (2 N))`,
//!    the sum over lags out to the autocorrelation's first zero).

use schemars::JsonSchema;
use serde::Serialize;

use roughcontact_core::diagnostics::{Diagnostic, Diagnostics};
use roughcontact_core::params::Param;

/// The fewest points a trace may have: a few hundred, so that the statistics and the
/// seven-point slope mean something.
pub const MIN_POINTS: usize = 256;
/// Largest relative deviation of a spacing from the mean spacing.
pub const SPACING_TOLERANCE: f64 = 0.01;
/// The largest sampling interval without a warning, m: ISO 3274's largest spacing for the
/// standard short-wavelength cutoff of 2.5 um (the RMS slope depends on the sampling
/// interval; coarser sampling misses the short wavelengths that carry it).
pub const COARSE_SAMPLING: f64 = 0.5e-6;
/// Skewness beyond which the heights are flagged as far from Gaussian.
pub const SKEWNESS_LIMIT: f64 = 0.5;
/// Excess kurtosis `|Rku - 3|` beyond which the heights are flagged as far from Gaussian.
pub const KURTOSIS_LIMIT: f64 = 1.0;

pub use roughcontact_core::choices::Form;

/// A profile: heights `z` (m) at positions `x` (m), equally spaced.
#[derive(Debug, Clone, PartialEq)]
pub struct Trace {
    /// Positions, m, strictly increasing and equally spaced.
    pub x: Vec<f64>,
    /// Heights, m.
    pub z: Vec<f64>,
}

/// What is wrong with a trace (a message that may name a parameter, spelled per front
/// end by [`TraceError::render`]).
#[derive(Debug, Clone, PartialEq)]
pub struct TraceError(pub roughcontact_core::message::Message);

impl TraceError {
    /// The message for a front end.
    pub fn render(&self, front_end: roughcontact_core::params::FrontEnd) -> String {
        self.0.render(front_end)
    }
}

impl std::fmt::Display for TraceError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0.render(roughcontact_core::params::FrontEnd::Toml))
    }
}

impl std::error::Error for TraceError {}

fn fail<T>(message: impl Into<String>) -> Result<T, TraceError> {
    Err(TraceError(roughcontact_core::message::Message::text(
        message.into(),
    )))
}

/// The scale (m per unit) of a header's unit, `x [mm]`, `x (um)` or `x_mm`; `None` if
/// the header names no unit.
fn header_unit(name: &str) -> Result<Option<f64>, TraceError> {
    let name = name.trim();
    let unit = match (name.find(['[', '(']), name.rfind([']', ')'])) {
        (Some(a), Some(b)) if b > a => Some(name[a + 1..b].trim().to_string()),
        // a bracket that opens or closes nothing names a unit that cannot be read: refused
        // rather than read as metres
        (Some(_), _) | (_, Some(_)) => {
            return fail(format!(
                "column {name:?}: unmatched brackets around its unit (write it as x [mm])"
            ))
        }
        (None, None) => name.split_once('_').map(|(_, u)| u.trim().to_string()),
    };
    let Some(unit) = unit else {
        return Ok(None);
    };
    let scale = match unit.as_str() {
        "m" => 1.0,
        "mm" => 1e-3,
        "um" | "µm" | "μm" | "micron" | "microns" => 1e-6,
        "nm" => 1e-9,
        "in" | "inch" => 0.0254,
        "uin" | "µin" | "microinch" => 0.0254e-6,
        other => {
            return fail(format!(
                "column {name:?}: unknown length unit {other:?} (m, mm, um, nm, in, uin)"
            ))
        }
    };
    Ok(Some(scale))
}

impl Trace {
    /// A trace from positions and heights (m): at least [`MIN_POINTS`] points, every value
    /// finite, `x` strictly increasing and equally spaced (to [`SPACING_TOLERANCE`]).
    pub fn new(x: Vec<f64>, z: Vec<f64>) -> Result<Self, TraceError> {
        if x.len() != z.len() {
            return fail(format!("{} positions but {} heights", x.len(), z.len()));
        }
        if x.len() > roughcontact_core::limits::MAX_TRACE_POINTS {
            return fail(format!(
                "{} points: more than the {} a trace may have",
                x.len(),
                roughcontact_core::limits::MAX_TRACE_POINTS
            ));
        }
        if x.len() < MIN_POINTS {
            return fail(format!(
                "{} points: a trace needs at least {MIN_POINTS} (a few hundred) for its \
                 statistics and slope",
                x.len()
            ));
        }
        for (i, (a, b)) in x.iter().zip(&z).enumerate() {
            if !a.is_finite() || !b.is_finite() {
                return fail(format!(
                    "point {}: x = {a}, z = {b}: values must be finite",
                    i + 1
                ));
            }
        }
        if let Some(i) = x.windows(2).position(|w| w[1] <= w[0]) {
            return fail(format!(
                "point {}: x = {:e} after {:e}: x must increase strictly",
                i + 2,
                x[i + 1],
                x[i]
            ));
        }
        let dx = (x[x.len() - 1] - x[0]) / (x.len() - 1) as f64;
        if let Some(i) = x
            .windows(2)
            .position(|w| ((w[1] - w[0]) / dx - 1.0).abs() > SPACING_TOLERANCE)
        {
            return fail(format!(
                "point {}: spacing {:.4e} m against a mean of {dx:.4e} m: the trace must be \
                 equally spaced (within {} %)",
                i + 2,
                x[i + 1] - x[i],
                SPACING_TOLERANCE * 100.0
            ));
        }
        Ok(Self { x, z })
    }

    /// Reads a CSV trace: a header row, then rows of `x, z` (the first two columns, or the
    /// columns named `x` and `z`). Units from the header (`x [mm]`, `z [um]`, `x_mm`) or
    /// from `x_unit`, `z_unit` (m per unit; the header's unit, if any, must agree);
    /// metres if neither says.
    pub fn from_csv(
        text: &str,
        x_unit: Option<f64>,
        z_unit: Option<f64>,
    ) -> Result<Self, TraceError> {
        let mut reader = csv::ReaderBuilder::new()
            .has_headers(true)
            .trim(csv::Trim::All)
            .comment(Some(b'#'))
            .flexible(true)
            .from_reader(text.as_bytes());
        let headers = reader
            .headers()
            .map_err(|e| {
                TraceError(roughcontact_core::message::Message::text(format!(
                    "header: {e}"
                )))
            })?
            .clone();
        if headers.len() < 2 {
            return fail("the header names fewer than two columns (x and z)");
        }
        let base = |h: &str| {
            h.split(['[', '(', '_'])
                .next()
                .unwrap_or("")
                .trim()
                .to_ascii_lowercase()
        };
        let find = |want: &str, default: usize| {
            headers
                .iter()
                .position(|h| base(h) == want)
                .unwrap_or(default)
        };
        let (ix, iz) = (find("x", 0), find("z", 1));
        let scale = |i: usize, given: Option<f64>, what: Param| -> Result<f64, TraceError> {
            let from_header = header_unit(&headers[i])?;
            match (from_header, given) {
                (Some(h), Some(g)) if (h / g - 1.0).abs() > 1e-12 => Err(TraceError(
                    roughcontact_core::message::Message::text(format!(
                        "column {:?} says {h:e} m per unit but ",
                        &headers[i]
                    ))
                    .n(what)
                    .t(format!(" = {g:e} m was given")),
                )),
                (Some(h), _) => Ok(h),
                (None, Some(g)) => Ok(g),
                (None, None) => Ok(1.0),
            }
        };
        let (sx, sz) = (
            scale(ix, x_unit, Param::XUnit)?,
            scale(iz, z_unit, Param::ZUnit)?,
        );
        let (mut x, mut z) = (Vec::new(), Vec::new());
        for (k, record) in reader.records().enumerate() {
            let line = k + 2;
            let record = record.map_err(|e| {
                TraceError(roughcontact_core::message::Message::text(format!(
                    "line {line}: {e}"
                )))
            })?;
            let get = |i: usize, name: &str| -> Result<f64, TraceError> {
                let text = record
                    .get(i)
                    .ok_or_else(|| TraceError(format!("line {line}: no {name} value").into()))?;
                let v: f64 = text.parse().map_err(|_| {
                    TraceError(format!("line {line}: {name} = {text:?} is not a number").into())
                })?;
                if !v.is_finite() {
                    return fail(format!(
                        "line {line}: {name} = {text}: values must be finite"
                    ));
                }
                Ok(v)
            };
            x.push(get(ix, "x")? * sx);
            z.push(get(iz, "z")? * sz);
        }
        Self::new(x, z)
    }

    /// The sampling interval, m.
    pub fn spacing(&self) -> f64 {
        (self.x[self.x.len() - 1] - self.x[0]) / (self.x.len() - 1) as f64
    }
}

/// The statistics of a roughness profile (after form removal and filtering).
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct SurfaceReport {
    /// "surface".
    pub command: &'static str,
    /// RMS roughness Rq (sigma of Eq. 1), m.
    #[schemars(extend("x-unit" = "m"))]
    pub roughness: f64,
    /// Standard error of Rq from the trace's length and autocorrelation, m.
    #[schemars(extend("x-unit" = "m"))]
    pub roughness_standard_error: f64,
    /// RMS profile slope Delta q (m of Eq. 1).
    #[schemars(extend("x-unit" = "-"))]
    pub slope: f64,
    /// Standard error of Delta q.
    #[schemars(extend("x-unit" = "-"))]
    pub slope_standard_error: f64,
    /// Arithmetic mean roughness Ra, m.
    #[schemars(extend("x-unit" = "m"))]
    pub ra: f64,
    /// Skewness Rsk (0 for Gaussian heights).
    #[schemars(extend("x-unit" = "-"))]
    pub skewness: f64,
    /// Kurtosis Rku (3 for Gaussian heights).
    #[schemars(extend("x-unit" = "-"))]
    pub kurtosis: f64,
    /// Sampling interval, m.
    #[schemars(extend("x-unit" = "m"))]
    pub sampling_interval: f64,
    /// Points of the trace.
    pub points: usize,
    /// Points evaluated (after the filter's ends are trimmed).
    pub evaluated_points: usize,
    /// Length evaluated, m.
    #[schemars(extend("x-unit" = "m"))]
    pub evaluation_length: f64,
    /// Correlation length of the heights (where the autocorrelation falls to 1/e), m; null
    /// when it does not fall that far within a quarter of the trace (waviness left in).
    #[schemars(extend("x-unit" = "m"))]
    pub correlation_length: Option<f64>,
    /// The form removed.
    pub form: Form,
    /// Degree of the polynomial form (null for a line or a circle).
    pub form_degree: Option<usize>,
    /// Waviness cutoff lambda_c of the Gaussian filter, m (null: not filtered).
    #[schemars(extend("x-unit" = "m"))]
    pub cutoff: Option<f64>,
    /// RMS profile curvature (the square root of the fourth spectral moment `m4`), 1/m.
    #[schemars(extend("x-unit" = "1/m"))]
    pub curvature: f64,
    /// Nayak's bandwidth `alpha = m0 m4 / m2^2` (`m0 = Rq^2`, `m2 = Delta q^2`).
    #[schemars(extend("x-unit" = "-"))]
    pub bandwidth: f64,
    /// Summit density of an isotropic Gaussian surface with these profile moments,
    /// `eta = m4 / (6 pi sqrt(3) m2)` (Nayak 1971; McCool 1986), 1/m^2.
    #[schemars(extend("x-unit" = "1/m^2"))]
    pub summit_density: f64,
    /// Mean summit radius `beta = 0.375 sqrt(pi / m4)` (McCool 1986), m.
    #[schemars(extend("x-unit" = "m"))]
    pub summit_radius: f64,
    /// Standard deviation of the summit heights `sigma sqrt(1 - 0.8968 / alpha)` (McCool
    /// 1986), m; null for a bandwidth below 0.8968 (the formula has no value there).
    #[schemars(extend("x-unit" = "m"))]
    pub summit_roughness: Option<f64>,
    /// Lambert's correlation (Eq. 20) at this Rq, for comparison only.
    #[schemars(extend("x-unit" = "-"))]
    pub lambert_slope: f64,
    /// Notes and warnings.
    #[serde(flatten)]
    pub diagnostics: Diagnostics,
}

/// Least squares: the coefficients `c` minimising `|A c - b|` for the `n x k` matrix `A`
/// whose row `i` (and `b_i`) `row(i, &mut buffer)` writes and returns, accumulated into the
/// normal equations as they come (no matrix is held: a trace of millions of points costs
/// `n k^2`); Gaussian elimination with partial pivoting (`k` is at most 11 and the columns
/// are well scaled by the callers).
fn least_squares(
    n: usize,
    k: usize,
    mut row: impl FnMut(usize, &mut [f64]) -> f64,
) -> Result<Vec<f64>, TraceError> {
    let mut m = vec![vec![0.0; k + 1]; k];
    let mut r = vec![0.0; k];
    for idx in 0..n {
        let bi = row(idx, &mut r);
        for i in 0..k {
            for j in 0..k {
                m[i][j] += r[i] * r[j];
            }
            m[i][k] += r[i] * bi;
        }
    }
    for col in 0..k {
        let pivot = (col..k)
            .max_by(|&a, &b| m[a][col].abs().total_cmp(&m[b][col].abs()))
            .unwrap_or(col);
        m.swap(col, pivot);
        if m[col][col].abs() < 1e-300 {
            return fail("the form fit is singular (too few distinct points for its degree)");
        }
        let pivot_row = m[col].clone();
        for (r, row) in m.iter_mut().enumerate() {
            if r != col {
                let f = row[col] / pivot_row[col];
                for (v, p) in row[col..].iter_mut().zip(&pivot_row[col..]) {
                    *v -= f * p;
                }
            }
        }
    }
    Ok((0..k).map(|i| m[i][k] / m[i][i]).collect())
}

/// `z` minus its least-squares form.
pub fn remove_form(trace: &Trace, form: Form, degree: usize) -> Result<Vec<f64>, TraceError> {
    let (x, z) = (&trace.x, &trace.z);
    // positions scaled to [-1, 1] for conditioning
    let (x0, half) = ((x[0] + x[x.len() - 1]) / 2.0, (x[x.len() - 1] - x[0]) / 2.0);
    let t: Vec<f64> = x.iter().map(|v| (v - x0) / half).collect();
    match form {
        Form::Line | Form::Polynomial => {
            let d = if form == Form::Line { 1 } else { degree };
            if !(1..=10).contains(&d) {
                return Err(TraceError(
                    roughcontact_core::message::Message::text(format!("{d}: "))
                        .n(Param::FormDegree)
                        .t(" must be from 1 to 10"),
                ));
            }
            let c = least_squares(t.len(), d + 1, |i, row| {
                for (p, r) in row.iter_mut().enumerate() {
                    *r = t[i].powi(p as i32);
                }
                z[i]
            })?;
            Ok(t.iter()
                .zip(z)
                .map(|(&ti, &zi)| {
                    zi - c
                        .iter()
                        .enumerate()
                        .map(|(p, cp)| cp * ti.powi(p as i32))
                        .sum::<f64>()
                })
                .collect())
        }
        Form::Circle => {
            // algebraic (Kasa) fit in scaled units: u^2 + w^2 + D u + E w + F = 0, with
            // u = t and w = z / half (both of order 1 over the trace)
            let w: Vec<f64> = z.iter().map(|v| v / half).collect();
            let c = least_squares(t.len(), 3, |i, row| {
                let (u, v) = (t[i], w[i]);
                row.copy_from_slice(&[u, v, 1.0]);
                -(u * u + v * v)
            })?;
            let (mut uc, mut wc) = (-c[0] / 2.0, -c[1] / 2.0);
            let r2 = uc * uc + wc * wc - c[2];
            if r2.is_nan() || r2 <= 0.0 {
                return fail("the circle fit failed (the trace is not an arc)");
            }
            // then the geometric fit (Gauss-Newton on the distances from the circle, from
            // the algebraic one, which is biased when the arc is short)
            let mut radius = r2.sqrt();
            for _ in 0..20 {
                let step = least_squares(t.len(), 3, |i, row| {
                    let (u, v) = (t[i], w[i]);
                    let d = ((u - uc).powi(2) + (v - wc).powi(2)).sqrt();
                    row.copy_from_slice(&[(u - uc) / d, (v - wc) / d, 1.0]);
                    d - radius
                })?;
                uc += step[0];
                wc += step[1];
                radius += step[2];
                if step.iter().map(|s| s.abs()).fold(0.0, f64::max) < 1e-15 * radius {
                    break;
                }
            }
            let r2 = radius * radius;
            let mean_w = w.iter().sum::<f64>() / w.len() as f64;
            let upper = mean_w > wc;
            let mut out = Vec::with_capacity(z.len());
            for (i, (&u, &v)) in t.iter().zip(&w).enumerate() {
                let s = r2 - (u - uc).powi(2);
                if s < 0.0 {
                    return fail(format!(
                        "point {}: beyond the fitted circle's width (radius {:.4e} m)",
                        i + 1,
                        r2.sqrt() * half
                    ));
                }
                let arc = if upper { wc + s.sqrt() } else { wc - s.sqrt() };
                out.push((v - arc) * half);
            }
            Ok(out)
        }
    }
}

/// The ISO 16610-21 Gaussian filter's mean line subtracted from `z` (spacing `dx`,
/// cutoff `cutoff`), with `cutoff` trimmed at each end: the roughness profile. The mean
/// line is the convolution with the filter's weights (out to one cutoff, normalised):
/// summed directly for a short filter, by FFT for a long one (a cutoff of thousands of
/// samples on a trace of millions: `O(n log n)` instead of `O(n k)`; the two agree to
/// rounding, tested).
pub fn gaussian_roughness(z: &[f64], dx: f64, cutoff: f64) -> Vec<f64> {
    let alpha = (std::f64::consts::LN_2 / std::f64::consts::PI).sqrt();
    // the filter's reach, one cutoff, in samples (a ratio within rounding of a whole
    // number is that number)
    let k = (cutoff / dx * (1.0 - 1e-12)).ceil() as usize;
    let weights: Vec<f64> = (0..=2 * k)
        .map(|j| {
            let x = (j as f64 - k as f64) * dx / (alpha * cutoff);
            (-std::f64::consts::PI * x * x).exp()
        })
        .collect();
    let total: f64 = weights.iter().sum();
    if weights.len() <= DIRECT_FILTER_TAPS {
        return (k..z.len() - k)
            .map(|i| {
                let mean: f64 = weights
                    .iter()
                    .enumerate()
                    .map(|(j, w)| w * z[i + j - k])
                    .sum::<f64>()
                    / total;
                z[i] - mean
            })
            .collect();
    }
    // the weights are symmetric, so the correlation is the convolution: its sample i + k
    // is the mean line at i
    let c = convolve(z, &weights);
    (k..z.len() - k).map(|i| z[i] - c[i + k] / total).collect()
}

/// Filters of at most this many taps are summed directly (`O(n k)` is then cheaper than
/// the FFT's constant).
const DIRECT_FILTER_TAPS: usize = 257;

/// The linear convolution of `a` and `b` (length `a.len() + b.len() - 1`) by real FFTs of
/// the zero-padded sequences.
fn convolve(a: &[f64], b: &[f64]) -> Vec<f64> {
    use realfft::RealFftPlanner;
    let len = a.len() + b.len() - 1;
    let size = len.next_power_of_two();
    let mut planner = RealFftPlanner::<f64>::new();
    let forward = planner.plan_fft_forward(size);
    let inverse = planner.plan_fft_inverse(size);
    let spectrum = |x: &[f64]| {
        let mut input = vec![0.0; size];
        input[..x.len()].copy_from_slice(x);
        let mut out = forward.make_output_vec();
        // the lengths are the plan's: this cannot fail
        let _ = forward.process(&mut input, &mut out);
        out
    };
    let (fa, fb) = (spectrum(a), spectrum(b));
    let mut product: Vec<_> = fa.iter().zip(&fb).map(|(x, y)| x * y).collect();
    // a real signal's spectrum has real ends; rounding can leave them a hair off
    if let Some(first) = product.first_mut() {
        first.im = 0.0;
    }
    if let Some(last) = product.last_mut() {
        last.im = 0.0;
    }
    let mut out = inverse.make_output_vec();
    let _ = inverse.process(&mut product, &mut out);
    out.truncate(len);
    let scale = 1.0 / size as f64;
    out.iter_mut().for_each(|v| *v *= scale);
    out
}

/// The relative standard error of the RMS of a zero-mean series from its autocorrelation
/// (`sqrt(sum_k rho_k^2 / (2 N))`, lags out to the first zero), and the lag (in samples,
/// interpolated) where the autocorrelation falls to 1/e.
fn rms_error_and_correlation(v: &[f64]) -> (f64, f64) {
    let n = v.len();
    let c0: f64 = v.iter().map(|a| a * a).sum::<f64>() / n as f64;
    let mut sum = 1.0;
    let mut length = f64::NAN;
    let mut previous = 1.0;
    // the first lags directly (a rough profile's autocorrelation crosses zero within a
    // few); a correlated one (a random walk crosses at n/4) takes every lag from one FFT
    let mut all: Option<Vec<f64>> = None;
    for lag in 1..n / 4 {
        let c = match &all {
            Some(r) => r[lag],
            None if lag <= DIRECT_LAGS => {
                v[..n - lag]
                    .iter()
                    .zip(&v[lag..])
                    .map(|(a, b)| a * b)
                    .sum::<f64>()
                    / n as f64
            }
            None => {
                let reversed: Vec<f64> = v.iter().rev().copied().collect();
                let r: Vec<f64> = convolve(v, &reversed)[n - 1..]
                    .iter()
                    .map(|x| x / n as f64)
                    .collect();
                let c = r[lag];
                all = Some(r);
                c
            }
        };
        let rho = c / c0;
        if length.is_nan() && rho < (-1.0f64).exp() {
            let target = (-1.0f64).exp();
            length = (lag - 1) as f64 + (previous - target) / (previous - rho);
        }
        if rho <= 0.0 {
            break;
        }
        sum += 2.0 * rho * rho;
        previous = rho;
    }
    ((sum / (2.0 * n as f64)).sqrt(), length)
}

/// Lags of the autocorrelation summed directly before the rest come from one FFT.
const DIRECT_LAGS: usize = 64;

/// The roughness profile of `trace`: its heights after removing `form` (polynomial
/// `degree`) and, with a cutoff, the Gaussian filter's waviness (its ends trimmed), the
/// mean removed; what [`analyse`] takes its parameters of and the spectrum of a trace is
/// of.
pub fn roughness_profile(
    trace: &Trace,
    form: Form,
    degree: usize,
    cutoff: Option<f64>,
) -> Result<Vec<f64>, TraceError> {
    let dx = trace.spacing();
    let length = trace.x[trace.x.len() - 1] - trace.x[0];
    let mut z = remove_form(trace, form, degree)?;
    if let Some(lc) = cutoff {
        if !(lc.is_finite() && lc > 0.0) {
            return Err(TraceError(
                roughcontact_core::message::Message::text("")
                    .n(Param::Cutoff)
                    .t(format!(" = {lc}: must be finite and > 0")),
            ));
        }
        if length < 3.0 * lc {
            return Err(TraceError(
                roughcontact_core::message::Message::text("")
                    .n(Param::Cutoff)
                    .t(format!(
                        " = {lc:.4e} m against a trace of {length:.4e} m: the trace must be at \
                         least three cutoffs long (the filter's reach, one cutoff, is trimmed \
                         at both ends)"
                    )),
            ));
        }
        if lc < 10.0 * dx {
            return Err(TraceError(
                roughcontact_core::message::Message::text("")
                    .n(Param::Cutoff)
                    .t(format!(
                        " = {lc:.4e} m: at least ten sampling intervals ({:.4e} m) are needed",
                        10.0 * dx
                    )),
            ));
        }
        z = gaussian_roughness(&z, dx, lc);
    }
    let n = z.len();
    if n < MIN_POINTS {
        return fail(format!(
            "{n} points are left after the filter's ends are trimmed: at least {MIN_POINTS} \
             are needed (a longer trace or a shorter cutoff)"
        ));
    }
    let mean = z.iter().sum::<f64>() / n as f64;
    for v in z.iter_mut() {
        *v -= mean;
    }
    Ok(z)
}

/// The parameters of `trace` after removing `form` (polynomial `degree`) and, with a
/// cutoff, the Gaussian filter's waviness.
pub fn analyse(
    trace: &Trace,
    form: Form,
    degree: usize,
    cutoff: Option<f64>,
) -> Result<SurfaceReport, TraceError> {
    let dx = trace.spacing();
    let z = roughness_profile(trace, form, degree, cutoff)?;
    let n = z.len();
    let moment = |p: i32| z.iter().map(|v| v.powi(p)).sum::<f64>() / n as f64;
    let rq = moment(2).sqrt();
    let scale = trace.z.iter().map(|v| v.abs()).fold(0.0, f64::max);
    if rq.is_nan() || rq <= 1e-9 * scale {
        return fail("the profile is flat after form removal: no roughness to measure");
    }
    let ra = z.iter().map(|v| v.abs()).sum::<f64>() / n as f64;
    let skewness = moment(3) / rq.powi(3);
    let kurtosis = moment(4) / rq.powi(4);
    let slopes: Vec<f64> = (3..n - 3)
        .map(|i| {
            (z[i + 3] - 9.0 * z[i + 2] + 45.0 * z[i + 1] - 45.0 * z[i - 1] + 9.0 * z[i - 2]
                - z[i - 3])
                / (60.0 * dx)
        })
        .collect();
    let dq = (slopes.iter().map(|s| s * s).sum::<f64>() / slopes.len() as f64).sqrt();
    // the second derivative to sixth order, as the slope
    let curvatures = (3..n - 3).map(|i| {
        (2.0 * z[i - 3] - 27.0 * z[i - 2] + 270.0 * z[i - 1] - 490.0 * z[i] + 270.0 * z[i + 1]
            - 27.0 * z[i + 2]
            + 2.0 * z[i + 3])
            / (180.0 * dx * dx)
    });
    let m4 = curvatures.map(|c| c * c).sum::<f64>() / (n - 6) as f64;
    let m2 = dq * dq;
    let bandwidth = rq * rq * m4 / (m2 * m2);
    if ![rq, ra, skewness, kurtosis, dq, m4, bandwidth]
        .iter()
        .all(|v| v.is_finite())
    {
        return fail(
            "the statistics overflow: heights or positions too large for double precision \
             (check the units)",
        );
    }
    let (rq_rel, corr) = rms_error_and_correlation(&z);
    let slope_mean = slopes.iter().sum::<f64>() / slopes.len() as f64;
    let centred: Vec<f64> = slopes.iter().map(|s| s - slope_mean).collect();
    let (dq_rel, _) = rms_error_and_correlation(&centred);
    let mut diagnostics = Diagnostics::default();
    if dx > COARSE_SAMPLING {
        diagnostics.push(Diagnostic::CoarseSampling {
            interval: dx,
            limit: COARSE_SAMPLING,
        });
    }
    if skewness.abs() > SKEWNESS_LIMIT || (kurtosis - 3.0).abs() > KURTOSIS_LIMIT {
        diagnostics.push(Diagnostic::NonGaussianHeights { skewness, kurtosis });
    }
    diagnostics.push(Diagnostic::SummitSampling { interval: dx });
    Ok(SurfaceReport {
        command: "surface",
        roughness: rq,
        roughness_standard_error: rq * rq_rel,
        slope: dq,
        slope_standard_error: dq * dq_rel,
        ra,
        skewness,
        kurtosis,
        sampling_interval: dx,
        points: trace.x.len(),
        evaluated_points: n,
        evaluation_length: (n - 1) as f64 * dx,
        correlation_length: Some(corr * dx).filter(|c| c.is_finite()),
        form,
        form_degree: (form == Form::Polynomial).then_some(degree),
        cutoff,
        curvature: m4.sqrt(),
        bandwidth,
        summit_density: crate::surfaces::surface::mccool_summits(m2, m4).1,
        summit_radius: crate::surfaces::surface::mccool_summits(m2, m4).0,
        summit_roughness: (bandwidth > 0.8968).then(|| rq * (1.0 - 0.8968 / bandwidth).sqrt()),
        lambert_slope: crate::surfaces::surface::lambert_slope(rq),
        diagnostics,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn curvature_bandwidth_and_summits_of_a_sinusoid() {
        // z = A sin(k x): m0 = A^2/2, m2 = A^2 k^2/2, m4 = A^2 k^4/2, alpha = 1 (a single
        // wavelength: the narrowest band, where McCool's summit sd has no value)
        let (a, lambda) = (1e-6, 100e-6);
        let k = 2.0 * std::f64::consts::PI / lambda;
        let n = 20_001;
        let dx = 10.0 * lambda / (n - 1) as f64;
        let x: Vec<f64> = (0..n).map(|i| i as f64 * dx).collect();
        let z: Vec<f64> = x.iter().map(|x| a * (k * x).sin()).collect();
        let t = Trace::new(x, z).unwrap();
        let r = analyse(&t, Form::Line, 1, None).unwrap();
        let m4 = a * a * k.powi(4) / 2.0;
        let m2 = a * a * k * k / 2.0;
        // sixth-order differences at 2000 points a wavelength are exact to 1e-18; the six
        // points the differences trim leave a window 3 dx short of whole wavelengths at
        // each end, which raises the mean of cos^2 by 3 dx / L = 1.5e-4: 5e-4 allowed
        assert!(
            (r.curvature / m4.sqrt() - 1.0).abs() < 5e-4,
            "{}",
            r.curvature
        );
        // the line removed from ten periods of a sine takes 0.5 % of its variance (m0)
        assert!((r.bandwidth - 1.0).abs() < 1e-2, "{}", r.bandwidth);
        let eta = m4 / (6.0 * std::f64::consts::PI * 3f64.sqrt() * m2);
        assert!((r.summit_density / eta - 1.0).abs() < 5e-4);
        assert!(
            (r.summit_radius / (0.375 * (std::f64::consts::PI / m4).sqrt()) - 1.0).abs() < 5e-4
        );
        assert!(r.summit_roughness.is_some_and(|s| s < 0.4 * r.roughness));
        assert!(r
            .diagnostics
            .typed()
            .iter()
            .any(|d| matches!(d, Diagnostic::SummitSampling { .. })));
    }

    /// A reproducible random walk (the correlated profile that made the direct sums
    /// quadratic) of `n` points.
    fn walk(n: usize) -> Vec<f64> {
        let mut state: u64 = 0x9E37_79B9_7F4A_7C15;
        let mut z = 0.0;
        (0..n)
            .map(|_| {
                state ^= state << 13;
                state ^= state >> 7;
                state ^= state << 17;
                z += (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
                z
            })
            .collect()
    }

    #[test]
    fn the_fft_paths_equal_the_direct_sums() {
        let z = walk(5000);
        // a long filter (k = 400 samples) by FFT against its direct sum
        let (dx, cutoff) = (1.0, 400.0);
        let fft = gaussian_roughness(&z, dx, cutoff);
        let alpha = (std::f64::consts::LN_2 / std::f64::consts::PI).sqrt();
        let k = 400usize;
        let w: Vec<f64> = (0..=2 * k)
            .map(|j| {
                (-std::f64::consts::PI * ((j as f64 - k as f64) / (alpha * cutoff)).powi(2)).exp()
            })
            .collect();
        let total: f64 = w.iter().sum();
        let scale = z.iter().map(|v| v.abs()).fold(0.0, f64::max);
        for (i, f) in (k..z.len() - k).zip(&fft) {
            let mean: f64 = w
                .iter()
                .enumerate()
                .map(|(j, wj)| wj * z[i + j - k])
                .sum::<f64>()
                / total;
            // rounding of sums of 801 terms of the profile's size, and of the FFT's
            assert!((z[i] - mean - f).abs() < 1e-11 * scale, "{i}");
        }
        // the autocorrelation past the direct lags by FFT: the same error and length as
        // the direct sums over every lag
        let m = z.iter().sum::<f64>() / z.len() as f64;
        let v: Vec<f64> = z.iter().map(|x| x - m).collect();
        let (rel, length) = rms_error_and_correlation(&v);
        let n = v.len();
        let c0: f64 = v.iter().map(|a| a * a).sum::<f64>() / n as f64;
        let (mut sum, mut len, mut prev) = (1.0, f64::NAN, 1.0);
        for lag in 1..n / 4 {
            let rho = v[..n - lag]
                .iter()
                .zip(&v[lag..])
                .map(|(a, b)| a * b)
                .sum::<f64>()
                / n as f64
                / c0;
            if len.is_nan() && rho < (-1.0f64).exp() {
                len = (lag - 1) as f64 + (prev - (-1.0f64).exp()) / (prev - rho);
            }
            if rho <= 0.0 {
                break;
            }
            sum += 2.0 * rho * rho;
            prev = rho;
        }
        assert!(
            length > DIRECT_LAGS as f64,
            "{length}: the FFT path is exercised"
        );
        assert!((rel / (sum / (2.0 * n as f64)).sqrt() - 1.0).abs() < 1e-9);
        assert!((length / len - 1.0).abs() < 1e-9);
    }
}
