//! Output files: what a path names decides how it is written, and nothing is replaced
//! that should not be.
//!
//! * a **regular file** (or a new name) is written whole or not at all: a temporary file
//!   in the same directory, synced, then renamed over it, with the old file's permissions;
//! * a **symbolic link** is followed (as editors do): its target is replaced atomically,
//!   and the link stays a link;
//! * a **device, FIFO, socket or terminal** is written to (streamed), never replaced: a
//!   rename would turn `/dev/null` into a regular file; its write errors (`/dev/full`: no
//!   space left) are reported with the path;
//! * a directory is refused.
//!
//! Streams of rows (`sweep --output`, `uncertainty --samples-output`) go through
//! [`open_stream`], which follows links the same way and refuses to resume from anything
//! but a regular file.

use std::fs::{File, Metadata, OpenOptions};
use std::io::{self, Write as _};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

use crate::error::CliError;

/// Links followed before a path is refused as a loop (as the kernel's `ELOOP`).
const MAX_LINKS: usize = 40;

/// The error for a failed write to `path`, naming it.
pub fn write_error(path: &Path, e: &io::Error) -> CliError {
    CliError::Other(format!("cannot write {}: {e}", path.display()))
}

/// `dir`, which `flag` gave as the directory to write into: it must exist already (nothing
/// is created on a guess).
pub fn existing_dir<'a>(dir: &'a Path, flag: &str) -> Result<&'a Path, CliError> {
    if dir.is_dir() {
        Ok(dir)
    } else {
        Err(CliError::Input(format!(
            "{flag} {}: not a directory",
            dir.display()
        )))
    }
}

/// What a path leads to once its symbolic links are followed.
#[derive(Debug)]
pub enum Target {
    /// Nothing there yet: a new regular file at this path (a dangling link's target).
    New(PathBuf),
    /// A regular file, with its metadata (its permissions are kept).
    Regular(PathBuf, Metadata),
    /// A device, FIFO, socket or terminal: written to in place.
    Stream(PathBuf),
}

/// Follows the symbolic links of `path`'s last component (relative links from the link's
/// own directory), at most [`MAX_LINKS`] of them, and says what is there.
pub fn resolve(path: &Path) -> io::Result<Target> {
    let mut p = path.to_path_buf();
    for _ in 0..=MAX_LINKS {
        match std::fs::symlink_metadata(&p) {
            Err(e) if e.kind() == io::ErrorKind::NotFound => return Ok(Target::New(p)),
            Err(e) => return Err(e),
            Ok(m) if m.file_type().is_symlink() => {
                let link = std::fs::read_link(&p)?;
                p = match p.parent() {
                    Some(dir) if link.is_relative() => dir.join(link),
                    _ => link,
                };
            }
            Ok(m) if m.is_dir() => {
                return Err(io::Error::new(
                    io::ErrorKind::IsADirectory,
                    "is a directory",
                ))
            }
            Ok(m) if m.is_file() => return Ok(Target::Regular(p, m)),
            Ok(_) => return Ok(Target::Stream(p)),
        }
    }
    Err(io::Error::other(format!(
        "more than {MAX_LINKS} symbolic links (a loop?)"
    )))
}

/// Checks, before the work that produces it, that `path` can be written by
/// [`write_whole`]: not a directory, not a link loop, and its directory exists (else an
/// input error, exit 2).
pub fn check_writable(path: &Path) -> Result<(), CliError> {
    // the path as given cannot be written: the user's input (exit 2), said before any work
    let fail = |e: io::Error| CliError::Input(format!("cannot write {}: {e}", path.display()));
    let target = match resolve(path).map_err(fail)? {
        Target::New(p) | Target::Regular(p, _) => p,
        Target::Stream(_) => return Ok(()),
    };
    let dir = match target.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    if dir.is_dir() {
        Ok(())
    } else {
        Err(fail(io::Error::new(
            io::ErrorKind::NotFound,
            format!("its directory {} does not exist", dir.display()),
        )))
    }
}

/// The refusal to replace an existing regular file at `path` without `--overwrite`.
pub fn refuse_existing(path: Option<&Path>, overwrite: bool) -> Result<(), CliError> {
    match path.filter(|p| is_regular(p) && !overwrite) {
        Some(p) => Err(CliError::Input(format!(
            "{} exists: pass --overwrite to replace it",
            p.display()
        ))),
        None => Ok(()),
    }
}

/// Writes `bytes` to `path`: a regular file (or a new one, or a link's target) whole or
/// not at all; a device, FIFO or terminal streamed (see the module). Errors name `path`.
pub fn write_whole(path: &Path, bytes: &[u8]) -> Result<(), CliError> {
    let fail = |e: io::Error| write_error(path, &e);
    match resolve(path).map_err(fail)? {
        Target::Stream(p) => {
            let mut f = OpenOptions::new().write(true).open(&p).map_err(fail)?;
            f.write_all(bytes).and_then(|_| f.flush()).map_err(fail)
        }
        Target::New(p) => replace(&p, bytes, None).map_err(fail),
        Target::Regular(p, m) => replace(&p, bytes, Some(m.permissions())).map_err(fail),
    }
}

/// A temporary file beside `target`, written, synced and renamed over it.
fn replace(
    target: &Path,
    bytes: &[u8],
    permissions: Option<std::fs::Permissions>,
) -> io::Result<()> {
    static COUNTER: AtomicU64 = AtomicU64::new(0);
    let dir = match target.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let name = target
        .file_name()
        .map(|n| n.to_string_lossy().to_string())
        .unwrap_or_else(|| "output".into());
    let tmp = dir.join(format!(
        ".{name}.{}.{}.tmp",
        std::process::id(),
        COUNTER.fetch_add(1, Ordering::Relaxed)
    ));
    let result = (|| {
        // create_new: never open (and so never follow) something already at the name
        let mut f = OpenOptions::new().write(true).create_new(true).open(&tmp)?;
        f.write_all(bytes)?;
        if let Some(p) = permissions {
            f.set_permissions(p)?;
        }
        f.sync_all()?;
        drop(f);
        std::fs::rename(&tmp, target)?;
        // the rename itself on disk (best effort: some file systems refuse to sync a
        // directory)
        if let Ok(d) = File::open(&dir) {
            let _ = d.sync_all();
        }
        Ok(())
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result
}

/// How a stream of rows opens its file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StreamMode {
    /// A new file, or (with `overwrite`) an existing regular file truncated; a device or
    /// FIFO is written to.
    Create {
        /// Replace an existing regular file's content.
        overwrite: bool,
    },
    /// Appends to an existing regular file (a resumed run), or creates it.
    Append,
}

/// An open row stream and the path it writes (a link's target).
#[derive(Debug)]
pub struct Stream {
    /// The file.
    pub file: File,
    /// Whether it is a regular file (one that can be resumed, truncated, measured).
    pub regular: bool,
}

/// Opens `path` for a stream of rows. `flag` names the option in the refusal of an
/// existing file (`--samples-output`); `again` says how to continue or start again.
pub fn open_stream(path: &Path, mode: StreamMode, again: &str) -> Result<Stream, CliError> {
    let fail = |e: io::Error| write_error(path, &e);
    match (resolve(path).map_err(fail)?, mode) {
        (Target::Stream(p), StreamMode::Append) => Err(CliError::Input(format!(
            "{}: not a regular file ({}), so there is no run to resume",
            path.display(),
            p.display()
        ))),
        (Target::Stream(p), StreamMode::Create { .. }) => Ok(Stream {
            file: OpenOptions::new().write(true).open(&p).map_err(fail)?,
            regular: false,
        }),
        (Target::Regular(..), StreamMode::Create { overwrite: false }) => Err(CliError::Input(
            format!("{} exists: {again}", path.display()),
        )),
        (Target::Regular(p, _), StreamMode::Create { overwrite: true }) => Ok(Stream {
            file: OpenOptions::new()
                .write(true)
                .truncate(true)
                .open(&p)
                .map_err(fail)?,
            regular: true,
        }),
        (Target::Regular(p, _), StreamMode::Append) => Ok(Stream {
            file: OpenOptions::new().append(true).open(&p).map_err(fail)?,
            regular: true,
        }),
        // nothing to resume yet: a fresh start
        (Target::New(p), _) => Ok(Stream {
            file: OpenOptions::new()
                .write(true)
                .create_new(true)
                .open(&p)
                .map_err(fail)?,
            regular: true,
        }),
    }
}

/// Opens the row stream of a run that may be resumed (`sweep --output`, `uncertainty
/// --samples-output`): with `resume`, appended to (the caller has checked the rows already
/// there against the run); else created, an existing file refused unless `overwrite`
/// (`again` says how to go on). `header`, the stream's first line, is written when the
/// file starts empty and to a device or a FIFO (which start anew each time).
pub fn open_rows(
    path: &Path,
    resume: bool,
    overwrite: bool,
    again: &str,
    header: Option<&str>,
) -> Result<Stream, CliError> {
    let mode = if resume {
        StreamMode::Append
    } else {
        StreamMode::Create { overwrite }
    };
    let mut stream = open_stream(path, mode, again)?;
    if let Some(h) = header {
        let fail = |e: io::Error| write_error(path, &e);
        let empty = stream.regular && std::fs::metadata(path).map_err(fail)?.len() == 0;
        if empty || !stream.regular {
            stream
                .file
                .write_all(h.as_bytes())
                .and_then(|_| stream.file.flush())
                .map_err(fail)?;
        }
    }
    Ok(stream)
}

/// Whether `path` (its links followed) names an existing regular file.
pub fn is_regular(path: &Path) -> bool {
    matches!(resolve(path), Ok(Target::Regular(..)))
}

/// Whether fd 1 was closed when the process started (`>&-`). Read before `main`: the
/// standard library's start-up opens `/dev/null` on a closed standard descriptor, after
/// which every write would be lost without an error and a closed stdout cannot be told
/// from a `>/dev/null`.
static STDOUT_CLOSED_AT_START: std::sync::atomic::AtomicBool =
    std::sync::atomic::AtomicBool::new(false);

/// The one piece of code that runs before `main` (and the crate's one `unsafe`: the
/// constructor's link section). It only looks at `/proc/self/fd/1` (no descriptor is
/// opened, nothing allocated beyond the path); without a `/proc` it says nothing.
#[cfg(target_os = "linux")]
#[allow(unsafe_code)]
mod start_probe {
    #[ctor::ctor(unsafe)]
    fn probe() {
        let proc_fds = std::fs::symlink_metadata("/proc/self/fd").is_ok();
        let closed = proc_fds && std::fs::symlink_metadata("/proc/self/fd/1").is_err();
        super::STDOUT_CLOSED_AT_START.store(closed, std::sync::atomic::Ordering::Relaxed);
    }
}

/// Whether stdout is open: not closed when the process started (`>&-`; see
/// [`STDOUT_CLOSED_AT_START`]).
pub fn stdout_is_open() -> bool {
    !STDOUT_CLOSED_AT_START.load(std::sync::atomic::Ordering::Relaxed)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_link_is_followed_and_stays_a_link() {
        let dir = tempfile::tempdir().unwrap();
        let target = dir.path().join("t.csv");
        std::fs::write(&target, "old").unwrap();
        let link = dir.path().join("link.csv");
        std::os::unix::fs::symlink("t.csv", &link).unwrap();
        write_whole(&link, b"new").unwrap();
        assert!(std::fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink());
        assert_eq!(std::fs::read_to_string(&target).unwrap(), "new");
        // a dangling link creates its target
        let dangling = dir.path().join("d.csv");
        std::os::unix::fs::symlink("made.csv", &dangling).unwrap();
        write_whole(&dangling, b"x").unwrap();
        assert_eq!(
            std::fs::read_to_string(dir.path().join("made.csv")).unwrap(),
            "x"
        );
        // a loop is refused
        let a = dir.path().join("a");
        let b = dir.path().join("b");
        std::os::unix::fs::symlink("b", &a).unwrap();
        std::os::unix::fs::symlink("a", &b).unwrap();
        assert!(write_whole(&a, b"x").is_err());
    }

    #[test]
    fn permissions_are_kept_and_no_temporary_file_is_left() {
        use std::os::unix::fs::PermissionsExt as _;
        let dir = tempfile::tempdir().unwrap();
        let f = dir.path().join("p.csv");
        std::fs::write(&f, "old").unwrap();
        std::fs::set_permissions(&f, std::fs::Permissions::from_mode(0o640)).unwrap();
        write_whole(&f, b"new").unwrap();
        let mode = std::fs::metadata(&f).unwrap().permissions().mode() & 0o777;
        assert_eq!(mode, 0o640);
        let names: Vec<_> = std::fs::read_dir(dir.path()).unwrap().collect();
        assert_eq!(names.len(), 1, "only the output remains");
        // a directory is refused, naming it
        let e = write_whole(dir.path(), b"x").unwrap_err().to_string();
        assert!(e.contains("is a directory"), "{e}");
    }
}
