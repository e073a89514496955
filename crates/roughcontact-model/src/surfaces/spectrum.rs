//! A surface's spectrum: the isotropic power spectral density `C(q)` over the wavenumber
//! `q` (rad/m), in Persson's convention
//! `C(q) = (2 pi)^-2 \int <h(x) h(0)> e^{-i q . x} d^2x` (m^4), so that the mean square
//! height is `h_rms^2 = \int C(q) d^2q = 2 pi \int q C(q) dq`.
//!
//! Its moments `M_k = 2 pi \int q^(1+k) C(q) dq` give the mean square height (`M_0`), the
//! mean square gradient `<|grad h|^2>` (`M_2`) and the mean square Laplacian (`M_4`); a
//! profile across an isotropic surface has McCool's `m0 = M_0`, `m2 = M_2 / 2` and
//! `m4 = 3 M_4 / 8`. Between samples the spectrum is taken as a power law (straight on
//! log-log axes), so a piecewise power law, as the self-affine model is, integrates
//! exactly.
//!
//! Where a spectrum comes from: a self-affine model ([`SelfAffine`]), a measured height map
//! ([`Spectrum::from_map`], the radially averaged periodogram, levelled and windowed as
//! stated), or two rough bodies ([`Spectrum::sum`]: the sum surface's spectrum is the sum
//! of the two, for independent surfaces).

use std::f64::consts::PI;

use rustfft::num_complex::Complex64;
use schemars::JsonSchema;
use serde::Serialize;

use crate::fft2::Fft2;
use crate::surfaces::heightmap::HeightMap;
use crate::surfaces::trace::TraceError;
use roughcontact_core::message::Message;

/// Most samples a spectrum may have.
pub const MAX_SAMPLES: usize = 1 << 20;

/// An isotropic power spectral density sampled at increasing wavenumbers.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct Spectrum {
    /// Wavenumbers q, rad/m, increasing.
    #[schemars(extend("x-unit" = "rad/m"))]
    pub q: Vec<f64>,
    /// C(q), m^4.
    #[schemars(extend("x-unit" = "m^4"))]
    pub c: Vec<f64>,
}

fn fail<T>(text: String) -> Result<T, TraceError> {
    Err(TraceError(Message::text(text)))
}

/// How a self-affine spectrum's level is set.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Level {
    /// The RMS height h_rms, m.
    HeightRms(f64),
    /// The RMS gradient h'_rms = sqrt(<|grad h|^2>) (sqrt 2 times a profile's RMS slope).
    GradientRms(f64),
    /// The plateau C0 = C(q) below the roll-off, m^4.
    Plateau(f64),
}

/// A self-affine spectrum: `C0` from the long cutoff `q_L` to the roll-off `q_r`,
/// `C0 (q / q_r)^(-2 (1 + H))` from there to the short cutoff `q_s`, zero outside.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, JsonSchema)]
pub struct SelfAffine {
    /// Hurst exponent H, in (0, 1).
    pub hurst: f64,
    /// The long-wavelength cutoff q_L, rad/m.
    pub long_cutoff: f64,
    /// The roll-off q_r (q_L <= q_r), rad/m.
    pub rolloff: f64,
    /// The short-wavelength cutoff q_s (> q_r), rad/m.
    pub short_cutoff: f64,
    /// Its level.
    pub level: Level,
}

/// The window a measured map's periodogram is taken with.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Window {
    /// None: right for a periodic map (a simulation's), whose mean alone is removed; a
    /// measured one leaks the jump at its edges into every wavenumber.
    None,
    /// Hann's, along both sides (the product of the two), after the least-squares plane
    /// is removed, the periodogram divided by the window's mean square so that the total
    /// power is kept.
    Hann,
}

/// A power law fitted to part of a spectrum: `C(q) = C(q_ref) (q / q_ref)^(-2 (1 + H))`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, JsonSchema)]
pub struct HurstFit {
    /// The Hurst exponent H = -slope / 2 - 1.
    pub hurst: f64,
    /// The log-log slope fitted.
    pub slope: f64,
    /// The fit's wavenumbers, from and to, rad/m.
    #[schemars(extend("x-unit" = "rad/m"))]
    pub range: [f64; 2],
    /// Samples in the fit.
    pub points: usize,
    /// The RMS of the fit's residuals in ln C.
    pub residual_rms: f64,
}

/// A spectrum's statistics: its range, its moments and (for a measured one) the Hurst
/// exponent fitted between twice its first wavenumber and half its last.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, JsonSchema)]
pub struct SpectrumStatistics {
    /// Its samples.
    pub samples: usize,
    /// Its wavenumbers, first and last, rad/m.
    #[schemars(extend("x-unit" = "rad/m"))]
    pub wavenumbers: [f64; 2],
    /// The magnification of the last sample, q_max / q_min.
    pub magnification: f64,
    /// RMS height h_rms = sqrt(M_0), m.
    #[schemars(extend("x-unit" = "m"))]
    pub height_rms: f64,
    /// RMS gradient h'_rms = sqrt(M_2).
    pub gradient_rms: f64,
    /// The RMS profile slope of the isotropic surface, h'_rms / sqrt 2 (the models' m).
    pub slope: f64,
    /// McCool's profile moments m0 (m^2), m2 (-), m4 (m^-2).
    pub profile_moments: [f64; 3],
    /// The Hurst exponent fitted between twice the first wavenumber and half the last
    /// (none without three samples there, or when not asked for).
    pub hurst_fit: Option<HurstFit>,
}

/// A profile's spectrum and the isotropic surface's it implies
/// ([`Spectrum::from_profile`]).
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct ProfileSpectrum {
    /// The profile's 1-D spectrum's wavenumbers (the bins' geometric means), rad/m.
    #[schemars(extend("x-unit" = "rad/m"))]
    pub q: Vec<f64>,
    /// The profile's 1-D spectrum `C_1D(q)` (m^3, two-sided: `h_rms^2 = 2 \int C_1D dq`),
    /// the periodogram averaged over each bin.
    #[schemars(extend("x-unit" = "m^3"))]
    pub c: Vec<f64>,
    /// The isotropic surface's 2-D spectrum at the same wavenumbers, by Abel's inversion
    /// of `C_1D` (what Persson's theory takes; floored at zero where the bins' scatter
    /// takes it below).
    pub surface: Spectrum,
}

/// A profile's own 1-D spectrum (the part of [`ProfileSpectrum`] a report echoes).
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct ProfileSpectrum1d {
    /// Wavenumbers (the bins' geometric means), rad/m.
    #[schemars(extend("x-unit" = "rad/m"))]
    pub q: Vec<f64>,
    /// `C_1D(q)`, m^3 (two-sided: `h_rms^2 = 2 \int C_1D dq`).
    #[schemars(extend("x-unit" = "m^3"))]
    pub c: Vec<f64>,
}

/// Bins a decade of a profile's periodogram.
pub const PROFILE_BINS_PER_DECADE: f64 = 20.0;

/// The fewest points of a profile whose spectrum is taken.
pub const MIN_PROFILE_POINTS: usize = 64;

impl SelfAffine {
    /// The plateau's multiple of `M_k`: `M_k / C0`.impl SelfAffine {
    /// The plateau's multiple of `M_k`: `M_k / C0`.impl SelfAffine {
    /// The plateau's multiple of `M_k`: `M_k / C0`.
    fn moment_per_plateau(&self, k: f64) -> f64 {
        let (ql, qr, qs, h) = (
            self.long_cutoff,
            self.rolloff,
            self.short_cutoff,
            self.hurst,
        );
        let flat = (qr.powf(2.0 + k) - ql.powf(2.0 + k)) / (2.0 + k);
        let e = k - 2.0 * h; // exponent + 1 of q^(1+k) (q/qr)^(-2-2H)
        let tail = if e.abs() < 1e-12 {
            qr.powf(2.0 + 2.0 * h) * (qs / qr).ln()
        } else {
            qr.powf(2.0 + 2.0 * h) * (qs.powf(e) - qr.powf(e)) / e
        };
        2.0 * PI * (flat + tail)
    }

    /// The plateau C0, m^4.
    pub fn plateau(&self) -> f64 {
        match self.level {
            Level::Plateau(c0) => c0,
            Level::HeightRms(h) => h * h / self.moment_per_plateau(0.0),
            Level::GradientRms(g) => g * g / self.moment_per_plateau(2.0),
        }
    }

    /// The exact moment `M_k` (k = 0, 2, 4: m^2, 1, m^-2).
    pub fn moment(&self, k: u32) -> f64 {
        self.plateau() * self.moment_per_plateau(k as f64)
    }

    /// `C(q)`, m^4.
    pub fn at(&self, q: f64) -> f64 {
        if q < self.long_cutoff || q > self.short_cutoff {
            0.0
        } else if q <= self.rolloff {
            self.plateau()
        } else {
            self.plateau() * (q / self.rolloff).powf(-2.0 * (1.0 + self.hurst))
        }
    }

    /// Checks the model, naming what is wrong.
    pub fn check(&self) -> Result<(), TraceError> {
        if !(self.hurst > 0.0 && self.hurst < 1.0) {
            return fail(format!(
                "hurst: the Hurst exponent must be in (0, 1), got {}",
                self.hurst
            ));
        }
        let (ql, qr, qs) = (self.long_cutoff, self.rolloff, self.short_cutoff);
        if !(ql.is_finite() && qr.is_finite() && qs.is_finite() && ql > 0.0 && ql <= qr && qr < qs)
        {
            return fail(format!(
                "the wavenumbers must be 0 < long cutoff <= roll-off < short cutoff, got {ql}, {qr}, {qs} rad/m"
            ));
        }
        let v = match self.level {
            Level::HeightRms(v) | Level::GradientRms(v) | Level::Plateau(v) => v,
        };
        if !(v.is_finite() && v > 0.0) {
            return fail(format!(
                "the spectrum's level (h_rms, h'_rms or C0) must be positive, got {v}"
            ));
        }
        Ok(())
    }

    /// The self-affine spectrum of RMS height `height_rms` and RMS gradient
    /// `gradient_rms` between `long_cutoff` and `rolloff` (rad/m): its short cutoff `q_s`
    /// is the one whose `M_2 / M_0` is `(gradient_rms / height_rms)^2` (the ratio grows
    /// with `q_s`, found by bisection in `ln q_s` to 1e-12). Refused, naming the fault:
    /// a gradient the plateau alone exceeds (the roll-off too short for the slope), or one
    /// that needs a cutoff beyond 1e12 roll-offs.
    pub fn from_height_and_gradient(
        hurst: f64,
        long_cutoff: f64,
        rolloff: f64,
        height_rms: f64,
        gradient_rms: f64,
    ) -> Result<SelfAffine, TraceError> {
        let with = |qs: f64| SelfAffine {
            hurst,
            long_cutoff,
            rolloff,
            short_cutoff: qs,
            level: Level::HeightRms(height_rms),
        };
        with(2.0 * rolloff).check()?;
        if !(gradient_rms.is_finite() && gradient_rms > 0.0) {
            return fail(format!(
                "slope: the RMS gradient must be positive, got {gradient_rms}"
            ));
        }
        let target = (gradient_rms / height_rms).powi(2);
        let ratio = |qs: f64| {
            let m = with(qs);
            m.moment_per_plateau(2.0) / m.moment_per_plateau(0.0)
        };
        let (mut lo, mut hi) = (rolloff * (1.0 + 1e-9), rolloff * 1e12);
        if ratio(lo) >= target {
            return fail(format!(
                "slope: a RMS gradient of {gradient_rms} on a RMS height of {height_rms} m is \
                 less than the plateau below the roll-off gives ({}): give a longer rolloff \
                 (or a smaller long_cutoff)",
                height_rms * ratio(lo).sqrt()
            ));
        }
        if ratio(hi) < target {
            return fail(format!(
                "slope: a RMS gradient of {gradient_rms} on a RMS height of {height_rms} m \
                 needs a short cutoff beyond 1e12 roll-offs"
            ));
        }
        while hi / lo - 1.0 > 1e-12 {
            let mid = (lo * hi).sqrt();
            if ratio(mid) < target {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let model = with((lo * hi).sqrt());
        model.check()?;
        Ok(model)
    }

    /// The model sampled at `per_decade` log-spaced wavenumbers a decade from `q_L` to
    /// `q_s`, with the roll-off a sample (so the sampled spectrum integrates exactly).
    pub fn sampled(&self, per_decade: usize) -> Result<Spectrum, TraceError> {
        self.check()?;
        let (ql, qr, qs) = (self.long_cutoff, self.rolloff, self.short_cutoff);
        let per_decade = per_decade.max(2) as f64;
        let mut q = Vec::new();
        let push_range = |a: f64, b: f64, q: &mut Vec<f64>| {
            if b <= a {
                return;
            }
            let n = ((b / a).log10() * per_decade).ceil().max(1.0) as usize;
            for i in 0..n {
                q.push(a * (b / a).powf(i as f64 / n as f64));
            }
        };
        push_range(ql, qr, &mut q);
        push_range(qr, qs, &mut q);
        q.push(qs);
        if q.len() > MAX_SAMPLES {
            return fail(format!(
                "the spectrum would take {} samples; at most {MAX_SAMPLES}",
                q.len()
            ));
        }
        let c = q.iter().map(|&q| self.at(q)).collect();
        Spectrum::new(q, c)
    }
}

impl Spectrum {
    /// A spectrum from samples; refused, naming the fault: fewer than two samples or more
    /// than [`MAX_SAMPLES`], wavenumbers not finite, positive and increasing, a `C` negative
    /// or not finite, or a spectrum of zeros.
    pub fn new(q: Vec<f64>, c: Vec<f64>) -> Result<Self, TraceError> {
        if q.len() != c.len() {
            return fail(format!(
                "the spectrum has {} wavenumbers and {} values",
                q.len(),
                c.len()
            ));
        }
        if q.len() < 2 || q.len() > MAX_SAMPLES {
            return fail(format!(
                "a spectrum needs 2 to {MAX_SAMPLES} samples, got {}",
                q.len()
            ));
        }
        if let Some(i) = q.iter().position(|v| !(v.is_finite() && *v > 0.0)) {
            return fail(format!(
                "the spectrum's wavenumber {} is {}: wavenumbers must be positive and finite",
                i + 1,
                q[i]
            ));
        }
        if let Some(i) = q.windows(2).position(|w| w[1] <= w[0]) {
            return fail(format!(
                "the spectrum's wavenumbers must increase: {} then {}",
                q[i],
                q[i + 1]
            ));
        }
        if let Some(i) = c.iter().position(|v| !(v.is_finite() && *v >= 0.0)) {
            return fail(format!(
                "the spectrum's value {} (at q = {} rad/m) is {}: a PSD is finite and not negative",
                i + 1,
                q[i],
                c[i]
            ));
        }
        if c.iter().all(|v| *v == 0.0) {
            return fail("the spectrum is zero everywhere: a smooth surface has none".into());
        }
        Ok(Self { q, c })
    }

    /// `C` at `q` by the power law between the neighbouring samples (linear where a sample
    /// is zero); zero outside the sampled range.
    pub fn at(&self, q: f64) -> f64 {
        let (qs, cs) = (&self.q, &self.c);
        if !(q >= qs[0] && q <= qs[qs.len() - 1]) {
            return 0.0;
        }
        let i = qs.partition_point(|v| *v <= q).clamp(1, qs.len() - 1);
        let (qa, qb, ca, cb) = (qs[i - 1], qs[i], cs[i - 1], cs[i]);
        if ca > 0.0 && cb > 0.0 {
            let s = (cb / ca).ln() / (qb / qa).ln();
            ca * (q / qa).powf(s)
        } else {
            ca + (q - qa) / (qb - qa) * (cb - ca)
        }
    }

    /// `2 pi \int_{q_a}^{q_b} q^(1+k) C(q) dq` over one interval, the power law between
    /// the samples integrated exactly.
    fn segment(qa: f64, qb: f64, ca: f64, cb: f64, k: f64) -> f64 {
        if ca > 0.0 && cb > 0.0 {
            // q = q_a t: ca q_a^(2+k) \int_1^r t^(1+k+s) dt, r = q_b / q_a (no power of
            // q_a alone, which a steep power law would overflow)
            let r = qb / qa;
            let s = (cb / ca).ln() / r.ln();
            let e = 2.0 + k + s;
            let integral = if e.abs() < 1e-12 {
                r.ln()
            } else {
                (r.powf(e) - 1.0) / e
            };
            2.0 * PI * ca * qa.powf(2.0 + k) * integral
        } else {
            // trapezoid of the integrand where the power law has no log
            PI * (qb - qa) * (qa.powf(1.0 + k) * ca + qb.powf(1.0 + k) * cb)
        }
    }

    /// The running moment `2 pi \int_{q_0}^{q_i} q^(1+k) C dq` at every sample (0 at the
    /// first).
    pub fn cumulative(&self, k: u32) -> Vec<f64> {
        let mut out = Vec::with_capacity(self.q.len());
        let mut sum = 0.0;
        out.push(0.0);
        for i in 1..self.q.len() {
            sum += Self::segment(self.q[i - 1], self.q[i], self.c[i - 1], self.c[i], k as f64);
            out.push(sum);
        }
        out
    }

    /// `M_k = 2 pi \int q^(1+k) C(q) dq` over the sampled range.
    pub fn moment(&self, k: u32) -> f64 {
        self.cumulative(k).last().copied().unwrap_or(0.0)
    }

    /// The RMS height h_rms = sqrt(M_0), m.
    pub fn height_rms(&self) -> f64 {
        self.moment(0).sqrt()
    }

    /// The RMS gradient h'_rms = sqrt(M_2).
    pub fn gradient_rms(&self) -> f64 {
        self.moment(2).sqrt()
    }

    /// McCool's profile moments of an isotropic surface: `m0 = M_0`, `m2 = M_2 / 2`,
    /// `m4 = 3 M_4 / 8`.
    pub fn profile_moments(&self) -> [f64; 3] {
        [
            self.moment(0),
            self.moment(2) / 2.0,
            3.0 * self.moment(4) / 8.0,
        ]
    }

    /// Its statistics ([`SpectrumStatistics`]); with `fit`, the Hurst exponent fitted
    /// between twice the first wavenumber and half the last (`None` without three
    /// samples there).
    pub fn statistics(&self, fit: bool) -> SpectrumStatistics {
        let (q0, q1) = (self.q[0], self.q[self.q.len() - 1]);
        let gradient = self.gradient_rms();
        SpectrumStatistics {
            samples: self.q.len(),
            wavenumbers: [q0, q1],
            magnification: q1 / q0,
            height_rms: self.height_rms(),
            gradient_rms: gradient,
            slope: gradient / std::f64::consts::SQRT_2,
            profile_moments: self.profile_moments(),
            hurst_fit: if fit {
                self.fit_hurst(2.0 * q0, q1 / 2.0).ok()
            } else {
                None
            },
        }
    }

    /// The spectrum of a profile `z` (heights at spacing `dx`, m; its form already
    /// removed, as [`crate::surfaces::trace::roughness_profile`] gives it) and the
    /// isotropic surface's it implies.
    ///
    /// The periodogram under a Hann window (divided by the window's mean square, so the
    /// power is kept), `C_1D(q_k) = (L / 2 pi) |Z_k / n|^2` at `q_k = 2 pi k / L`,
    /// `k = 1 .. n/2`, averaged over [`PROFILE_BINS_PER_DECADE`] log-spaced bins a decade;
    /// then the 2-D spectrum of the isotropic surface whose profiles have that spectrum,
    /// by Abel's inversion of `C_1D(q) = \int C_2D(sqrt(q^2 + k_y^2)) dk_y`:
    /// `C_2D(q) = -(1/pi) \int_q^inf C_1D'(k) / sqrt(k^2 - q^2) dk`
    /// `= -(1/pi) \int_0^inf C_1D'(q cosh t) dt`, with `C_1D` a power law between the
    /// bins and beyond the last one the power law fitted to the last decade of bins
    /// (**decision**: a profile says nothing of the wavenumbers past its sampling, and the
    /// surface's continue its trend rather than stop; stopping would add a spike
    /// `C_1D(q_max) / (pi sqrt(q_max^2 - q^2))` at the end). For a power law
    /// `C_1D = B q^-(1 + 2H)` this gives `C_2D = B q^-(2 + 2H) Gamma(1 + H) /
    /// (sqrt(pi) Gamma(H + 1/2))` (tested).
    ///
    /// Refused, naming the fault: fewer than [`MIN_PROFILE_POINTS`] heights, a spacing not
    /// positive, a value not finite, a profile without roughness.
    pub fn from_profile(z: &[f64], dx: f64) -> Result<ProfileSpectrum, TraceError> {
        let n = z.len();
        if n < MIN_PROFILE_POINTS {
            return fail(format!(
                "a trace of {n} points is too short for a spectrum: at least {MIN_PROFILE_POINTS}"
            ));
        }
        if !(dx.is_finite() && dx > 0.0) {
            return fail(format!("the trace's spacing must be positive, got {dx} m"));
        }
        if let Some(i) = z.iter().position(|v| !v.is_finite()) {
            return fail(format!("the trace's height {} is {}", i + 1, z[i]));
        }
        let (q, c) = binned_periodogram(z, dx)?;
        // where the inversion comes out below zero (the bins' scatter) it is floored at
        // zero and kept: leaving the sample out would bridge its neighbours' power law
        // over it (a trace's M_0 26 % high in the tests)
        let surface = Spectrum::new(q.clone(), abel_inversion(&q, &c))?;
        Ok(ProfileSpectrum { q, c, surface })
    }

    /// The sum surface's spectrum of two independent rough surfaces: `C_1 + C_2` on the
    /// union of their wavenumbers (each zero outside its own range).
    pub fn sum(a: &Spectrum, b: &Spectrum) -> Result<Spectrum, TraceError> {
        let mut q: Vec<f64> = a.q.iter().chain(&b.q).copied().collect();
        q.sort_by(f64::total_cmp);
        q.dedup();
        let c = q.iter().map(|&q| a.at(q) + b.at(q)).collect();
        Spectrum::new(q, c)
    }

    /// The radially averaged periodogram of a height map: the central square of the map,
    /// under a Hann window with its least-squares plane removed ([`HeightMap::square`]),
    /// without one (a periodic map) with its mean removed only,
    /// `C(q_k) = (L / 2 pi)^2 <|h_k|^2>` over the rings `|q| = k 2 pi / L`, `k = 1 .. N/2`
    /// (`h_k` the discrete transform divided by `N^2`, `L` the square's side, the ring's
    /// mean over the wavenumbers that round to it; beyond `N/2` the corners of the
    /// square's spectrum are not a full ring and are left out).
    pub fn from_map(map: &HeightMap, window: Window) -> Result<Spectrum, TraceError> {
        // a periodic map (no window) keeps its edges joined: its mean removed only; a
        // measured one (Hann) loses its least-squares plane, its tilt on the instrument
        let (mut z, n) = match window {
            Window::None => map.square_unlevelled(usize::MAX),
            Window::Hann => map.square(usize::MAX),
        };
        let d = map.pixel();
        let length = n as f64 * d;
        let mut power = 1.0;
        if window == Window::Hann {
            let w: Vec<f64> = (0..n)
                .map(|i| 0.5 - 0.5 * (2.0 * PI * i as f64 / n as f64).cos())
                .collect();
            let mean_square: f64 = w.iter().map(|v| v * v).sum::<f64>() / n as f64;
            power = mean_square * mean_square;
            for (k, v) in z.iter_mut().enumerate() {
                *v *= w[k / n] * w[k % n];
            }
        }
        let fft = Fft2::new(n);
        let h = fft.half();
        let mut spectrum = vec![Complex64::new(0.0, 0.0); n * h];
        fft.forward(&mut z, &mut spectrum);
        let rings = n / 2;
        let mut sum = vec![0.0; rings + 1];
        let mut count = vec![0usize; rings + 1];
        let norm = (length / (2.0 * PI)).powi(2) / ((n * n) as f64).powi(2) / power;
        for r in 0..n {
            let ky = crate::fft2::signed_bin(r, n);
            for c in 0..h {
                let kx = c as f64;
                let k = kx.hypot(ky).round() as usize;
                if k == 0 || k > rings {
                    continue;
                }
                // the half spectrum holds each wavenumber once except the columns 1 ..
                // n/2 - 1, whose mirror images are not stored: count them twice
                let weight = if c == 0 || c == n / 2 { 1 } else { 2 };
                sum[k] += weight as f64 * spectrum[r * h + c].norm_sqr() * norm;
                count[k] += weight;
            }
        }
        let dq = 2.0 * PI / length;
        let mut q = Vec::with_capacity(rings);
        let mut c = Vec::with_capacity(rings);
        for k in 1..=rings {
            if count[k] > 0 {
                q.push(k as f64 * dq);
                c.push(sum[k] / count[k] as f64);
            }
        }
        Spectrum::new(q, c)
    }

    /// The least-squares power law of `ln C` against `ln q` over `[from, to]` (rad/m),
    /// the samples there with `C > 0`; refused with fewer than three.
    pub fn fit_hurst(&self, from: f64, to: f64) -> Result<HurstFit, TraceError> {
        let pts: Vec<(f64, f64)> = self
            .q
            .iter()
            .zip(&self.c)
            .filter(|(q, c)| **q >= from && **q <= to && **c > 0.0)
            .map(|(q, c)| (q.ln(), c.ln()))
            .collect();
        if pts.len() < 3 {
            return fail(format!(
                "the spectrum has {} samples from {from} to {to} rad/m: a fit of the Hurst exponent needs three or more",
                pts.len()
            ));
        }
        let n = pts.len() as f64;
        let (mx, my) = pts
            .iter()
            .fold((0.0, 0.0), |(a, b), (x, y)| (a + x / n, b + y / n));
        let (sxy, sxx) = pts.iter().fold((0.0, 0.0), |(a, b), (x, y)| {
            (a + (x - mx) * (y - my), b + (x - mx) * (x - mx))
        });
        let slope = sxy / sxx;
        let residual_rms = (pts
            .iter()
            .map(|(x, y)| (y - (my + slope * (x - mx))).powi(2))
            .sum::<f64>()
            / n)
            .sqrt();
        Ok(HurstFit {
            hurst: -slope / 2.0 - 1.0,
            slope,
            range: [from, to],
            points: pts.len(),
            residual_rms,
        })
    }
}

/// A profile's Hann-windowed periodogram averaged over bins of equal width in `ln q`
/// ([`Spectrum::from_profile`]): the bins' wavenumbers and `C_1D` (zero bins left out).
fn binned_periodogram(z: &[f64], dx: f64) -> Result<(Vec<f64>, Vec<f64>), TraceError> {
    let n = z.len();
    let mean = z.iter().sum::<f64>() / n as f64;
    let w: Vec<f64> = (0..n)
        .map(|i| 0.5 - 0.5 * (2.0 * PI * i as f64 / n as f64).cos())
        .collect();
    let mean_square = w.iter().map(|v| v * v).sum::<f64>() / n as f64;
    let mut buffer: Vec<Complex64> = z
        .iter()
        .zip(&w)
        .map(|(v, w)| Complex64::new((v - mean) * w, 0.0))
        .collect();
    rustfft::FftPlanner::new()
        .plan_fft_forward(n)
        .process(&mut buffer);
    let length = n as f64 * dx;
    let norm = length / (2.0 * PI) / (n as f64 * n as f64) / mean_square;
    let dq = 2.0 * PI / length;
    // bins of equal width in ln k
    let mut q = Vec::new();
    let mut c = Vec::new();
    let (mut k, top) = (1usize, n / 2);
    while k <= top {
        let end = ((k as f64 * 10f64.powf(1.0 / PROFILE_BINS_PER_DECADE)).ceil() as usize)
            .max(k + 1)
            .min(top + 1);
        let power: f64 = (k..end).map(|j| buffer[j].norm_sqr()).sum::<f64>() * norm;
        let count = (end - k) as f64;
        let lnq: f64 = (k..end).map(|j| (j as f64 * dq).ln()).sum::<f64>() / count;
        q.push(lnq.exp());
        c.push(power / count);
        k = end;
    }
    if c.iter().all(|v| *v <= 0.0) {
        return fail("the trace is flat: no roughness, no spectrum".into());
    }
    // zero bins (an exactly periodic sine's neighbours) are left out: a power law
    // needs positive values
    let keep: Vec<usize> = (0..q.len()).filter(|&i| c[i] > 0.0).collect();
    let (q, c): (Vec<f64>, Vec<f64>) = keep.iter().map(|&i| (q[i], c[i])).unzip();
    if q.len() < 3 {
        return fail(format!(
            "the trace's spectrum has {} positive bins: at least 3 are needed",
            q.len()
        ));
    }
    Ok((q, c))
}

/// The power law `C = c_i (q / q_i)^s` through samples `i` and `i + 1`: its exponent.
fn exponent(q: &[f64], c: &[f64], i: usize) -> f64 {
    (c[i + 1] / c[i]).ln() / (q[i + 1] / q[i]).ln()
}

/// The 2-D spectrum at each `q` of the isotropic surface whose profiles have the 1-D
/// spectrum `c1` at `q` (a power law between samples, its log-log slope the five
/// neighbouring samples' least squares, the last decade's fitted power law beyond): `C_2D(q) = -(1/pi) \int_0^inf C_1D'(q cosh t) dt`, the trapezoidal rule in `t`
/// (steps of 1/400) out to `k = 1e4 q_max` (the tail's integrand there is below 1e-8 of
/// its start for any exponent below 0; for a flatter tail the rest is left out).
fn abel_inversion(q: &[f64], c1: &[f64]) -> Vec<f64> {
    let m = q.len();
    let last = q[m - 1];
    // the tail: least squares of ln C on ln q over the last decade (at least 3 samples)
    let from = q.partition_point(|v| *v < last / 10.0).min(m - 3);
    let (xs, ys): (Vec<f64>, Vec<f64>) = (from..m).map(|i| (q[i].ln(), c1[i].ln())).unzip();
    let (mx, my) = (
        xs.iter().sum::<f64>() / xs.len() as f64,
        ys.iter().sum::<f64>() / ys.len() as f64,
    );
    let sxy: f64 = xs.iter().zip(&ys).map(|(x, y)| (x - mx) * (y - my)).sum();
    let sxx: f64 = xs.iter().map(|x| (x - mx).powi(2)).sum();
    let tail = if sxx > 0.0 { sxy / sxx } else { -3.0 };
    let tail_at = (my + tail * (last.ln() - mx)).exp();
    // the local log-log slope at each sample, least squares over five neighbouring
    // samples (a periodogram's bins scatter: their pairwise exponents would carry the
    // scatter into the derivative the inversion takes); linear in ln q between samples
    let local: Vec<f64> = (0..m)
        .map(|i| {
            let (a, b) = (i.saturating_sub(1), (i + 2).min(m));
            let (a, b) = if b - a < 3 {
                (b.saturating_sub(3), b)
            } else {
                (a, b)
            };
            let pts: Vec<(f64, f64)> = (a..b).map(|j| (q[j].ln(), c1[j].ln())).collect();
            let n = pts.len() as f64;
            let (mx, my) = (
                pts.iter().map(|p| p.0).sum::<f64>() / n,
                pts.iter().map(|p| p.1).sum::<f64>() / n,
            );
            let sxy: f64 = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
            let sxx: f64 = pts.iter().map(|p| (p.0 - mx).powi(2)).sum();
            sxy / sxx
        })
        .collect();
    // dC/dk at k
    let slope = |k: f64| -> f64 {
        if k >= last {
            return tail * tail_at * (k / last).powf(tail) / k;
        }
        let i = q.partition_point(|v| *v <= k).clamp(1, m - 1) - 1;
        let s = exponent(q, c1, i);
        let f = (k / q[i]).ln() / (q[i + 1] / q[i]).ln();
        let local_slope = local[i] + f * (local[i + 1] - local[i]);
        local_slope * c1[i] * (k / q[i]).powf(s) / k
    };
    let dt = 1.0 / 400.0;
    q.iter()
        .map(|&qq| {
            let t_end = (1e4 * last / qq).acosh();
            let steps = (t_end / dt).ceil() as usize;
            let h = t_end / steps as f64;
            let mut sum = 0.5 * (slope(qq) + slope(qq * t_end.cosh()));
            for j in 1..steps {
                sum += slope(qq * (j as f64 * h).cosh());
            }
            // a negative value (noise where C_1D rises) is floored at zero
            (-sum * h / PI).max(0.0)
        })
        .collect()
}

#[cfg(test)]
mod tests;
