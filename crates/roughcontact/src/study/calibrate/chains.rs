//! The chains file of `calibrate --chains FILE.csv`: the sampler's walkers step by step,
//! each row's inputs (SI) beside its sampler coordinates and log posterior, headed by the
//! run's fingerprint, so that `--resume` continues exactly the run that wrote it and
//! refuses any other (or an edited file), leaving it as it was.

use rayon::prelude::*;

use super::setup::{priors, scatter_fitted, CalibrationOptions, ErrorModel, SCATTER};
use crate::case::data::CalibrationData;
use crate::case::CaseSpec;
use roughcontact_core::error::ParamError;
use roughcontact_core::params::FrontEnd;
use roughcontact_model::studies::calibrate::{self as cal, Coordinates};

/// The sampler's chains in the inputs' own units (and the sampler's coordinates).
#[derive(Debug, Clone, PartialEq)]
pub struct ChainTable {
    /// The fitted inputs' names as case files spell them (the chains file's columns).
    pub names: Vec<String>,
    /// Walkers.
    pub walkers: usize,
    /// Steps discarded as warm-up.
    pub warmup: usize,
    /// Step-major rows.
    pub rows: Vec<ChainRow>,
}

/// One walker at one step.
#[derive(Debug, Clone, PartialEq)]
pub struct ChainRow {
    /// Step (from 0).
    pub step: usize,
    /// Walker.
    pub walker: usize,
    /// The fitted inputs, SI.
    pub x: Vec<f64>,
    /// The sampler's unbounded coordinates (module docs of the numerics).
    pub z: Vec<f64>,
    /// The log posterior density in `z`.
    pub log_p: f64,
    /// Whether this step's proposal was accepted.
    pub accepted: bool,
}

/// The first characters of a chains file's first line; the rest is the run's
/// fingerprint ([`chains_fingerprint`]).
pub const CHAINS_MAGIC: &str = "# roughcontact calibrate chains v1 ";

/// What identifies a calibration's chains: the case, the data, the fits, the error model,
/// the seed and the walkers (FNV-1a of their canonical text, hex). A run with another of
/// these cannot continue a file's chains; the step limit may differ.
pub fn chains_fingerprint(
    case: &CaseSpec,
    data: &CalibrationData,
    fits: &[(String, String)],
    options: &CalibrationOptions,
) -> String {
    let mut text = case.to_toml();
    text.push_str(&format!(
        "\n{:?} {:?}\n",
        data.condition.info().name,
        data.measured.name()
    ));
    for p in &data.points {
        text.push_str(&format!(
            "{:x} {:x} {:?}\n",
            p.condition.to_bits(),
            p.measured.to_bits(),
            p.std.map(f64::to_bits)
        ));
    }
    for (k, v) in fits {
        text.push_str(&format!("{k}={v}\n"));
    }
    let learned = match &options.model_error {
        ErrorModel::Learned(l) => l.data.as_str(),
        _ => "",
    };
    text.push_str(&format!(
        "{} {learned} {} {:?}",
        options.model_error.choice(),
        options.seed,
        options.walkers
    ));
    // the sampler on the model itself moves its walkers otherwise (a surrogate's chains
    // are not continued by the model's, nor the other way)
    if !options.surrogate {
        text.push_str(" exact");
    }
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in text.bytes() {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    format!("{h:016x}")
}

/// The column line of a chains file for inputs `names` (keys as case files spell them).
pub fn chains_columns(names: &[String]) -> String {
    let mut out = String::from("step,walker");
    for n in names {
        out.push(',');
        out.push_str(n);
    }
    for n in names {
        out.push_str(",z_");
        out.push_str(n);
    }
    out.push_str(",log_posterior,accepted\n");
    out
}

/// Rows of a chains file (full precision: a resumed run reads back the very numbers).
pub fn chains_rows(rows: &[ChainRow]) -> String {
    let mut out = String::new();
    for r in rows {
        out.push_str(&format!("{},{}", r.step, r.walker));
        for v in r.x.iter().chain(&r.z) {
            out.push_str(&format!(",{v:e}"));
        }
        out.push_str(&format!(",{:e},{}\n", r.log_p, u8::from(r.accepted)));
    }
    out
}

/// The chains of a file written by the run of `fingerprint` with `dim` inputs and
/// `walkers` walkers: its whole steps, and the bytes they take (the rest, a step cut off
/// by an interrupted run, is to be dropped before appending). A file of another run, or
/// anything but a cut row at its end, is refused with its line.
pub fn read_chains(
    text: &str,
    fingerprint: &str,
    names: &[String],
    walkers: usize,
) -> Result<(Vec<ChainRow>, usize), roughcontact_core::resume::ResumeError> {
    let dim = names.len();
    let expected_columns = chains_columns(names);
    use roughcontact_core::resume::{begins_as, complete_lines, ResumeError};
    let mut lines = text.split_inclusive('\n');
    let first = lines.next().unwrap_or("");
    match first.trim_end().strip_prefix(CHAINS_MAGIC.trim_end()) {
        Some(f) if f.trim() == fingerprint => {}
        Some(_) => {
            return Err(ResumeError::at(
                1,
                "these chains are another calibration's (the case, the data, the fits, the \
                 error model, the seed or the walkers differ): the file is left as it is",
            ))
        }
        None => {
            return Err(ResumeError::at(
                1,
                "not a chains file of roughcontact calibrate (the file is left as it is)",
            ))
        }
    }
    let complete = complete_lines(text, |f| {
        f.chars()
            .all(|c| c.is_ascii_digit() || ",.-+eE\n".contains(c))
            || begins_as(f, "step")
    })?;
    let mut rows = Vec::new();
    let mut offset = first.len();
    let mut kept = offset;
    for (i, line) in text[..complete].split_inclusive('\n').enumerate().skip(1) {
        offset += line.len();
        if i == 1 {
            // the column line, as this calibration writes it
            if line.trim_end() != expected_columns.trim_end() {
                return Err(ResumeError::at(
                    2,
                    format!(
                        "the column line is not this calibration's ({}): the file is left as \
                         it is",
                        expected_columns.trim_end()
                    ),
                ));
            }
            kept = offset;
            continue;
        }
        let bad = |why: &str| ResumeError::at(i + 1, why.to_string());
        let fields: Vec<&str> = line.trim_end().split(',').collect();
        if fields.len() != 2 * dim + 4 {
            return Err(bad(
                "a row of the wrong number of columns for this calibration",
            ));
        }
        let n = rows.len();
        let int = |s: &str| {
            s.parse::<usize>()
                .map_err(|_| bad("step and walker must be counts"))
        };
        let (step, walker) = (int(fields[0])?, int(fields[1])?);
        if (step, walker) != (n / walkers, n % walkers) {
            return Err(bad("the rows are not the steps and walkers in order"));
        }
        let num = |s: &str| {
            s.parse::<f64>()
                .map_err(|_| bad("a value that is not a number"))
        };
        let values = fields[2..2 + 2 * dim]
            .iter()
            .map(|s| num(s))
            .collect::<Result<Vec<f64>, _>>()?;
        let log_p = num(fields[2 + 2 * dim])?;
        if log_p.is_nan() || log_p == f64::INFINITY {
            return Err(bad("a log posterior that is not a number or -inf"));
        }
        rows.push(ChainRow {
            step,
            walker,
            x: values[..dim].to_vec(),
            z: values[dim..].to_vec(),
            log_p,
            accepted: match fields[3 + 2 * dim] {
                "1" => true,
                "0" => false,
                _ => return Err(bad("accepted must be 0 or 1")),
            },
        });
        if rows.len() % walkers == 0 {
            kept = offset;
        }
    }
    rows.truncate(rows.len() / walkers * walkers);
    Ok((rows, kept))
}

/// The names of the inputs a calibration fits (the chains file's columns; keys as case files
/// spell them, `scatter` last when fitted).
pub fn chain_names(
    case: &CaseSpec,
    data: &CalibrationData,
    fits: &[(String, String)],
    front_end: FrontEnd,
    options: &CalibrationOptions,
) -> Result<Vec<String>, ParamError> {
    let (keys, given) = priors(case, fits, data.measured, front_end)?;
    Ok(keys
        .iter()
        .map(|k| k.0.spelled(FrontEnd::Toml))
        .chain(
            (given.is_some() || scatter_fitted(data, fits, options)).then(|| SCATTER.to_string()),
        )
        .collect())
}

/// The rows of a resumed chains file checked against this calibration: each row's inputs
/// are its coordinates' (to the bit: the file holds both at full precision), and the last
/// step's log posteriors are recomputed (so an edited value cannot steer the chains).
pub(super) fn check_previous(
    rows: &[ChainRow],
    coords: &Coordinates,
    walkers: usize,
    log_p: &(dyn Fn(&[f64]) -> f64 + Sync),
) -> Result<(), roughcontact_core::resume::ResumeError> {
    use roughcontact_core::resume::ResumeError;
    // the file's line of a row: the fingerprint and the columns come first
    let line = |k: usize| k + 3;
    for (k, r) in rows.iter().enumerate() {
        let x = coords.values(&r.z);
        if x.iter().zip(&r.x).any(|(a, b)| a.to_bits() != b.to_bits()) {
            return Err(ResumeError::at(
                line(k),
                "its inputs are not its sampler coordinates' (an edited value?): the file is \
                 left as it is",
            ));
        }
    }
    let last = rows.len().saturating_sub(walkers);
    let recomputed: Vec<f64> = rows[last..].par_iter().map(|r| log_p(&r.z)).collect();
    for (k, (r, lp)) in rows[last..].iter().zip(recomputed).enumerate() {
        // bit for bit (an -inf included), or to the roundoff of a sum in another order
        let same =
            r.log_p.to_bits() == lp.to_bits() || (r.log_p - lp).abs() <= 1e-9 * lp.abs().max(1.0);
        if !same {
            return Err(ResumeError::at(
                line(last + k),
                format!(
                    "its log posterior {:e} is not this calibration's at its coordinates \
                     ({lp:e}): the file is left as it is",
                    r.log_p
                ),
            ));
        }
    }
    Ok(())
}

/// The numerics' chains of `rows` (whole steps).
pub(super) fn chains_of(rows: &[ChainRow], walkers: usize, dim: usize) -> cal::Chains {
    cal::Chains {
        walkers,
        dim,
        z: rows.iter().flat_map(|r| r.z.iter().copied()).collect(),
        log_p: rows.iter().map(|r| r.log_p).collect(),
        accepted: rows.iter().filter(|r| r.accepted).count(),
        proposed: rows.len(),
        moved: rows.iter().map(|r| r.accepted).collect(),
    }
}

/// The rows of `chains` from step `from` on.
pub(super) fn rows_of(chains: &cal::Chains, coords: &Coordinates, from: usize) -> Vec<ChainRow> {
    (from..chains.steps())
        .flat_map(|s| {
            (0..chains.walkers).map(move |w| {
                let i = s * chains.walkers + w;
                let z = chains.z[i * chains.dim..(i + 1) * chains.dim].to_vec();
                ChainRow {
                    step: s,
                    walker: w,
                    x: coords.values(&z),
                    z,
                    log_p: chains.log_p[i],
                    accepted: chains.moved[i],
                }
            })
        })
        .collect()
}
