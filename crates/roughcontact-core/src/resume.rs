//! Resuming an interrupted output (`sweep --output`, `uncertainty --samples-output`, and
//! the chunks of a distributed uncertainty run): which bytes are complete rows, whether a
//! trailing fragment is a row cut off by a kill (and may be dropped) or something else
//! (and the file is refused untouched), and the error that says which line is wrong.
//!
//! A run writes each row with one write ending in a newline, so a kill leaves at most one
//! partial row: a fragment without a newline that begins as a row begins and is no longer
//! than a row can be ([`MAX_FRAGMENT`]). Anything else at the end of a file (a note, a
//! 10 MB line, a file of another program) means the file is not this run's, and nothing
//! of it is changed.

use std::fmt;

use crate::params::{FrontEnd, Name};

/// Largest output a resumed run reads back, bytes.
pub const MAX_RESUME_FILE: u64 = 4 << 30;

/// Longest trailing fragment taken for a row cut off by a kill, bytes: a row of the
/// longest result type is a few kilobytes.
pub const MAX_FRAGMENT: usize = 1 << 20;

/// Why an existing output cannot be resumed (or a chunk cannot be merged).
#[derive(Debug, Clone, PartialEq)]
pub struct ResumeError {
    /// Line of the file (1-based).
    pub line: usize,
    /// What is wrong.
    pub message: String,
    /// The input whose value differs from this run's, if that is what is wrong, with the
    /// file's value and this run's (SI, with the unit).
    pub mismatch: Option<Mismatch>,
}

/// An input whose value in the file differs from this run's.
#[derive(Debug, Clone, PartialEq)]
pub struct Mismatch {
    /// The input (or a setting of the run: `seed`, `samples`, `evaluate`).
    pub name: Name,
    /// Its value in the file (`not given` when the file has none).
    pub file: String,
    /// Its value in this run (`not given` when the run has none).
    pub run: String,
}

impl ResumeError {
    /// An error at `line` (1-based).
    pub fn at(line: usize, message: impl Into<String>) -> Self {
        Self {
            line,
            message: message.into(),
            mismatch: None,
        }
    }

    /// The error as `front_end` spells the input it names.
    pub fn render(&self, front_end: FrontEnd) -> String {
        match &self.mismatch {
            None => format!("line {}: {}", self.line, self.message),
            Some(m) => format!(
                "line {}: it was written with {} = {}, this run has {} = {} ({})",
                self.line,
                m.name.spelled(front_end),
                m.file,
                m.name.spelled(front_end),
                m.run,
                self.message
            ),
        }
    }
}

impl fmt::Display for ResumeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.render(FrontEnd::Toml))
    }
}

impl std::error::Error for ResumeError {}

/// The bytes of `text` that are complete lines (up to and including its last newline),
/// after checking that what follows them is a row cut off while it was written: shorter
/// than [`MAX_FRAGMENT`] and accepted by `row_prefix` (which says whether a text can be the
/// beginning of one of this output's lines). Otherwise the error names the fragment's line.
pub fn complete_lines(text: &str, row_prefix: impl Fn(&str) -> bool) -> Result<usize, ResumeError> {
    let complete = text.rfind('\n').map_or(0, |i| i + 1);
    let fragment = &text[complete..];
    if fragment.is_empty() {
        return Ok(complete);
    }
    let line = text[..complete].matches('\n').count() + 1;
    if fragment.len() > MAX_FRAGMENT {
        return Err(ResumeError::at(
            line,
            format!(
                "its last line is {} bytes without a newline, longer than any row this tool \
                 writes: not a row cut off by an interrupted run (the file is left as it is)",
                fragment.len()
            ),
        ));
    }
    if !row_prefix(fragment) {
        return Err(ResumeError::at(
            line,
            "its last line has no newline and does not begin as this output's rows do: not \
             a row cut off by an interrupted run (the file is left as it is)",
        ));
    }
    Ok(complete)
}

/// Whether `fragment` can be the beginning of a line that begins with `start` (it is a
/// prefix of `start`, or `start` a prefix of it).
pub fn begins_as(fragment: &str, start: &str) -> bool {
    fragment.starts_with(start) || start.starts_with(fragment)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_cut_row_is_dropped_anything_else_refused() {
        let row = |f: &str| begins_as(f, "{\"row\":");
        assert_eq!(complete_lines("a\nb\n", row), Ok(4));
        assert_eq!(complete_lines("a\n{\"row\":3,\"inp", row), Ok(2));
        assert_eq!(complete_lines("a\n{\"ro", row), Ok(2));
        // a note without a newline: refused, naming its line
        let e = complete_lines("notes", row).unwrap_err();
        assert_eq!(e.line, 1);
        let e = complete_lines("a\nb\nnotes", row).unwrap_err();
        assert_eq!(e.line, 3);
        // a row-like fragment longer than any row
        let long = format!("a\n{{\"row\":1,{}", "x".repeat(MAX_FRAGMENT));
        let e = complete_lines(&long, row).unwrap_err();
        assert!(e.message.contains("longer than any row"), "{e}");
    }
}
