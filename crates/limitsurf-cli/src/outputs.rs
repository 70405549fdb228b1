//! Everything a command writes, so that a failing command loses nothing.
//!
//! * **Files** are written to a temporary file beside their destination (same
//!   directory, same extension, a name starting with `.`) and renamed into place only
//!   when the whole command has succeeded ([`commit`]); on failure every temporary file
//!   is removed ([`abandon`]) and each destination keeps what it had. A destination
//!   that is one of the command's inputs is refused unless `--force` is given. A
//!   destination that is a device or a pipe (`/dev/stdout`) is written in place.
//! * **Ctrl-C** removes every temporary file and exits with 130
//!   ([`install_interrupt_handler`]): an interrupted command loses nothing either.
//! * **Standard output** goes through [`print`]: a closed pipe ends the command quietly
//!   ([`StdoutClosed`], exit status 141 as for a tool that SIGPIPE stopped), any other
//!   write error is an error (exit 2), never a panic.

use anyhow::{Context, Result};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Mutex;

/// Staged files: (temporary, destination).
static STAGED: Mutex<Vec<(PathBuf, PathBuf)>> = Mutex::new(Vec::new());
/// Temporary files being written right now (removed on an interrupt too).
static IN_PROGRESS: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());
/// The command's input files, canonical.
static INPUTS: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());
static FORCE: AtomicBool = AtomicBool::new(false);
static COUNTER: AtomicUsize = AtomicUsize::new(0);

/// Standard output was closed by its reader (a pipe into `head`): stop quietly.
#[derive(Debug)]
pub struct StdoutClosed;

impl std::fmt::Display for StdoutClosed {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("standard output was closed")
    }
}

impl std::error::Error for StdoutClosed {}

/// Allow outputs to replace inputs (`--force`).
pub fn set_force(force: bool) {
    FORCE.store(force, Ordering::Relaxed);
}

/// Note `path` as an input of the command.
pub fn input(path: &Path) {
    if let Ok(canonical) = path.canonicalize() {
        lock(&INPUTS).push(canonical);
    }
}

/// Write `path` with `write`, which writes the file it is given (a temporary one
/// beside `path`); the file appears at `path` at [`commit`].
pub fn file(path: &Path, write: impl FnOnce(&Path) -> Result<()>) -> Result<()> {
    refuse_input(path)?;
    if limitsurf::io::is_special(path) {
        // A device or a pipe (`-o /dev/stdout`): written in place, never renamed over.
        return write(path).with_context(|| format!("writing {}", path.display()));
    }
    let temp = temporary(path);
    lock(&IN_PROGRESS).push(temp.clone());
    let result = write(&temp);
    lock(&IN_PROGRESS).retain(|p| p != &temp);
    if let Err(e) = result {
        remove_temporary(&temp);
        return Err(e.context(format!("writing {}", path.display())));
    }
    lock(&STAGED).push((temp, path.to_path_buf()));
    Ok(())
}

/// On Ctrl-C (SIGINT): remove every temporary file, say so, and exit with 130, as a
/// shell reports a command that SIGINT stopped. Existing outputs keep what they had.
pub fn install_interrupt_handler() {
    let _ = ctrlc::set_handler(|| {
        for temp in std::mem::take(&mut *lock(&IN_PROGRESS)) {
            remove_temporary(&temp);
        }
        abandon();
        crate::progress::finish();
        eprintln!("limitsurf: interrupted; no output was written");
        std::process::exit(130);
    });
}

/// Remove a temporary file and the one the library's own atomic writer may be filling
/// beside it (`io::write_atomically`: `.NAME.partial-PID`).
fn remove_temporary(temp: &Path) {
    let _ = std::fs::remove_file(temp);
    if let Some(name) = temp.file_name() {
        let partial = format!(".{}.partial-{}", name.to_string_lossy(), std::process::id());
        let _ = std::fs::remove_file(temp.with_file_name(partial));
    }
}

/// [`file`] with the bytes to write.
pub fn bytes(path: &Path, data: &[u8]) -> Result<()> {
    file(path, |temp| {
        std::fs::write(temp, data).with_context(|| format!("writing {}", temp.display()))
    })
}

/// Move every staged file into place. A rename that fails is reported, and the files
/// not yet moved are removed.
pub fn commit() -> Result<()> {
    let staged = std::mem::take(&mut *lock(&STAGED));
    let mut failure = None;
    for (temp, path) in staged {
        if failure.is_some() {
            let _ = std::fs::remove_file(&temp);
            continue;
        }
        if let Err(e) = std::fs::rename(&temp, &path) {
            let _ = std::fs::remove_file(&temp);
            failure = Some(anyhow::anyhow!("writing {}: {e}", path.display()));
        }
    }
    failure.map_or(Ok(()), Err)
}

/// Remove every staged file: the command failed.
pub fn abandon() {
    for (temp, _) in std::mem::take(&mut *lock(&STAGED)) {
        remove_temporary(&temp);
    }
}

/// Write `text` to standard output (module docs for its errors).
pub fn print(text: &str) -> Result<()> {
    let mut out = std::io::stdout().lock();
    let result = out.write_all(text.as_bytes()).and_then(|()| out.flush());
    result.map_err(stdout_error)
}

/// The error of a failed write to standard output.
pub fn stdout_error(e: std::io::Error) -> anyhow::Error {
    if e.kind() == std::io::ErrorKind::BrokenPipe {
        anyhow::Error::new(StdoutClosed)
    } else {
        anyhow::anyhow!("writing standard output: {e}")
    }
}

/// `println!` that returns write errors instead of panicking.
#[macro_export]
macro_rules! say {
    ($($arg:tt)*) => {
        $crate::outputs::print(&format!("{}\n", format_args!($($arg)*)))
    };
}

fn refuse_input(path: &Path) -> Result<()> {
    if FORCE.load(Ordering::Relaxed) {
        return Ok(());
    }
    let Ok(canonical) = path.canonicalize() else {
        return Ok(()); // does not exist yet
    };
    if lock(&INPUTS).contains(&canonical) {
        return Err(limitsurf::Error::invalid(
            path.display().to_string(),
            "is an input of this command; writing over it would lose it (give --force to \
             allow it)",
        )
        .into());
    }
    Ok(())
}

/// `dir/.name.limitsurf-PID-N.ext`: beside `path`, so the rename never crosses file
/// systems, and with its extension, so that writers choosing a format by extension
/// choose the same.
fn temporary(path: &Path) -> PathBuf {
    let n = COUNTER.fetch_add(1, Ordering::Relaxed);
    let name = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let ext = path
        .extension()
        .map(|e| format!(".{}", e.to_string_lossy()))
        .unwrap_or_default();
    let file = format!(".{name}.limitsurf-{}-{n}{ext}", std::process::id());
    path.with_file_name(file)
}

fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|p| p.into_inner())
}
