//! Deterministic boundary-element contact of a rough sphere: a Gaussian random surface
//! realised on a grid (or a measured one), the elastic half-space by FFT, the pressure
//! capped at the hardness; radially averaged over an ensemble of seeds and set beside
//! the statistical full model (see `docs/deterministic.md`).

pub mod contact;
pub mod elastic;
pub mod ensemble;
pub mod fft2;
pub mod surface;

/// Most pixels per side (the padded grid is twice as large).
pub const MAX_GRID: u64 = 2048;
