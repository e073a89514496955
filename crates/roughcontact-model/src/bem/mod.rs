//! Deterministic boundary-element contact of a rough sphere: a Gaussian random surface
//! realised on a grid (or a measured one), the elastic half-space by FFT, the pressure
//! capped at the hardness; radially averaged over an ensemble of seeds and set beside
//! the statistical full model (see `docs/deterministic.md`).

pub mod contact;
pub mod elastic;
pub mod ensemble;
pub mod flat;
/// The two-dimensional transforms, at their old path (they are the crate's, below the
/// surfaces and the boundary elements alike).
pub use crate::fft2;
pub mod surface;

pub use roughcontact_core::limits::MAX_GRID;

/// Distance of each pixel centre (`n x n`, row-major, pixel `d`) from the window's centre,
/// m: the sphere's axis is there.
pub fn pixel_radii(n: usize, d: f64) -> Vec<f64> {
    let c = 0.5 * n as f64;
    (0..n * n)
        .map(|k| {
            let (i, j) = ((k / n) as f64 + 0.5 - c, (k % n) as f64 + 0.5 - c);
            i.hypot(j) * d
        })
        .collect()
}

/// The separation of a sphere of radius `rho` above a plane (`r^2 / (2 rho)`) at each
/// pixel of an `n x n` grid of pixel `d` centred on the sphere's axis, m.
pub fn sphere_separation(n: usize, d: f64, rho: f64) -> Vec<f64> {
    pixel_radii(n, d)
        .iter()
        .map(|r| r * r / (2.0 * rho))
        .collect()
}

/// Bytes one seed's solve holds per pixel of its grid, about (measured on Table 1's sphere
/// with the hardness capped: 1024^2 192 MB for one seed and 327 MB for two at once,
/// 4096^2 2.9 GB for one, the shared influence spectrum included: 135-140 bytes a pixel).
pub const SEED_BYTES_PER_PIXEL: usize = 140;

/// The memory the seeds solved at once may hold together, bytes: beyond it they wait
/// their turn (on a machine of many cores a 4096^2 ensemble would otherwise hold 2.3 GB a
/// core; the transforms of large grids use every core within one seed anyway).
pub const SEEDS_MEMORY: usize = 4 << 30;

/// How many seeds of an `n x n` grid are solved at once (at least one).
pub fn seeds_at_once(n: usize) -> usize {
    (SEEDS_MEMORY / (SEED_BYTES_PER_PIXEL * n * n).max(1)).max(1)
}

/// `solve(seed)` for every seed `0..seeds` on the pool's threads, at most
/// [`seeds_at_once`] of them at a time, in seed order; stops at the first group with an
/// error.
pub fn map_seeds<T: Send, E: Send>(
    seeds: usize,
    n: usize,
    solve: &(dyn Fn(usize) -> Result<T, E> + Sync),
) -> Result<Vec<T>, E> {
    use rayon::prelude::*;
    let group = seeds_at_once(n);
    let mut out = Vec::with_capacity(seeds);
    let mut start = 0;
    while start < seeds {
        let end = (start + group).min(seeds);
        let done: Result<Vec<T>, E> = (start..end).into_par_iter().map(solve).collect();
        out.extend(done?);
        start = end;
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    #[test]
    fn seeds_are_solved_in_groups_that_fit_the_memory_in_order() {
        assert_eq!(super::seeds_at_once(4096), 1);
        assert!(super::seeds_at_once(2048) >= 6);
        // in order, whatever the grouping; an error stops it
        let out = super::map_seeds(13, 4096, &|s| Ok::<_, ()>(s * s)).unwrap();
        assert_eq!(out, (0..13).map(|s| s * s).collect::<Vec<_>>());
        let e = super::map_seeds(13, 4096, &|s| if s == 5 { Err(s) } else { Ok(s) });
        assert_eq!(e, Err(5));
    }
}
