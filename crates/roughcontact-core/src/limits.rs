//! Resource limits: requests beyond them are refused before anything is allocated.
//!
//! | limit | default | raise with (environment) | why |
//! |---|---|---|---|
//! | rings of the full model's grid | 4000 | `ROUGHCONTACT_MAX_GRID_POINTS` (up to 20000) | memory grows as N^2 (4000 rings: about 0.5 GB, 10 s) |
//! | cases of one sweep | 1 000 000 | `ROUGHCONTACT_MAX_SWEEP_CASES` | the plan is held in memory (about 0.3 kB a case) |
//!
//! Input files have their own limits in the front ends (the README lists them); the
//! library reads no files, but holds the one bounded reader the front ends share
//! ([`read_bounded`]) and the limits they share.

use std::sync::OnceLock;

/// The largest grid the table's `grid_points` allows at all.
pub const HARD_MAX_GRID_POINTS: u64 = 20_000;
/// Default limit on the rings of the grid.
pub const DEFAULT_MAX_GRID_POINTS: u64 = 4_000;
/// Default limit on the cases of a sweep.
pub const DEFAULT_MAX_SWEEP_CASES: u64 = 1_000_000;
/// Environment variable that raises [`max_grid_points`].
pub const GRID_POINTS_VAR: &str = "ROUGHCONTACT_MAX_GRID_POINTS";
/// Environment variable that raises [`max_sweep_cases`].
pub const SWEEP_CASES_VAR: &str = "ROUGHCONTACT_MAX_SWEEP_CASES";

fn from_env(var: &str, default: u64, hard: u64) -> u64 {
    std::env::var(var)
        .ok()
        .and_then(|v| v.trim().parse::<u64>().ok())
        .map_or(default, |v| v.clamp(1, hard))
}

/// The most rings a grid may have (default 4000; the environment can raise it to 20000).
pub fn max_grid_points() -> u64 {
    static V: OnceLock<u64> = OnceLock::new();
    *V.get_or_init(|| {
        from_env(
            GRID_POINTS_VAR,
            DEFAULT_MAX_GRID_POINTS,
            HARD_MAX_GRID_POINTS,
        )
    })
}

/// The most cases a sweep may have (default 1 000 000).
pub fn max_sweep_cases() -> u64 {
    static V: OnceLock<u64> = OnceLock::new();
    *V.get_or_init(|| from_env(SWEEP_CASES_VAR, DEFAULT_MAX_SWEEP_CASES, u64::MAX))
}

/// The statement of the sweep-size limit for messages: the number and how to raise it
/// (a range of values, CLI or Python, is held to it too).
pub fn sweep_limit_text() -> String {
    format!(
        "{} (the sweep-size limit; the environment variable {SWEEP_CASES_VAR} raises it)",
        max_sweep_cases()
    )
}

/// The rule text of the grid-points limit.
pub fn grid_points_rule() -> String {
    format!(
        "must be an integer from 16 to {} (the memory limit; the environment variable \
         {GRID_POINTS_VAR} raises it, up to {HARD_MAX_GRID_POINTS})",
        max_grid_points()
    )
}

/// Most pixels per side of the deterministic grid (the padded grid is twice as large).
pub const MAX_GRID: u64 = 4096;

/// Fewest samples of an uncertainty run.
pub const MIN_SAMPLES: u64 = 16;
/// Most samples of an uncertainty run (of the base design; with sensitivity the rows are
/// `(d + 2)` times more).
pub const MAX_SAMPLES: u64 = 1 << 22;

/// Highest gas pressure (Pa) at which the dilute-gas properties the model uses (the
/// conductivity independent of pressure) hold within a few percent: CoolProp at 300 K
/// gives air's conductivity +1.3 % at 1 MPa, +4.2 % at 3 MPa, +18 % at 10 MPa (nitrogen
/// +21 %, argon +25 %; helium +4 %), and near condensation far more (nitrogen at 200 K:
/// +3.6 % at 1 MPa, +13 % at 3 MPa). Above it a result carries a warning.
pub const DILUTE_GAS_PRESSURE: f64 = 1e6;

/// Most points of a trace (a profilometer's millions fit; the analysis is O(n log n)).
pub const MAX_TRACE_POINTS: usize = 1 << 24;

/// Largest measurement file a front end reads (`validate`, `calibrate --data`), bytes.
pub const MAX_DATA_FILE: u64 = 64 << 20;

/// Largest trace or height-map file a front end reads (`surface`, `body1.surface`), bytes.
pub const MAX_TRACE_FILE: u64 = 64 << 20;

/// Largest height-map file `deterministic --height-map` reads, bytes (a map of
/// `heightmap::MAX_POINTS` heights of a dozen characters each).
pub const MAX_MAP_FILE: u64 = 256 << 20;

/// Opens a regular file of at most `limit` bytes for streaming (a FIFO or a device would
/// block or never end; a larger file is refused by its size, before it is read).
pub fn open_bounded(path: &std::path::Path, limit: u64) -> std::io::Result<std::fs::File> {
    use std::io::{Error, ErrorKind};
    let meta = std::fs::metadata(path)?;
    if !meta.is_file() {
        return Err(Error::new(ErrorKind::InvalidInput, "not a regular file"));
    }
    if meta.len() > limit {
        return Err(Error::new(
            ErrorKind::InvalidData,
            format!("{} bytes, larger than {limit} bytes", meta.len()),
        ));
    }
    std::fs::File::open(path)
}

/// [`read_bounded`] for a file of input data (a case, a trace, a height map, a table of
/// measurements): a leading UTF-8 byte-order mark, as spreadsheet programs write it, is
/// dropped. (A file this program writes and resumes is read as it is, byte for byte: its
/// offsets are the file's.)
pub fn read_input(path: &std::path::Path, limit: u64) -> std::io::Result<String> {
    read_bounded(path, limit).map(|t| match t.strip_prefix('\u{feff}') {
        Some(rest) => rest.to_string(),
        None => t,
    })
}

/// Reads a regular text file of at most `limit` bytes (a FIFO or a device would block or
/// never end: only regular files are read). For the front ends.
pub fn read_bounded(path: &std::path::Path, limit: u64) -> std::io::Result<String> {
    use std::io::{Error, ErrorKind, Read as _};
    if !std::fs::metadata(path)?.is_file() {
        return Err(Error::new(ErrorKind::InvalidInput, "not a regular file"));
    }
    let mut text = String::new();
    std::fs::File::open(path)?
        .take(limit + 1)
        .read_to_string(&mut text)?;
    if text.len() as u64 > limit {
        return Err(Error::new(
            ErrorKind::InvalidData,
            format!("larger than {limit} bytes"),
        ));
    }
    Ok(text)
}
