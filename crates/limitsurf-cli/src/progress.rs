//! Progress on standard error for the steps that may take longer than a few seconds.
//!
//! Each long step announces itself with [`phase`] (a spinner with the step and the time
//! elapsed) or [`counted`] (a bar over a known number of items). Where it goes:
//! - standard error is a terminal: an indicatif line, redrawn ten times a second from
//!   its own thread so that it moves while the library computes, and cleared when the
//!   step ends ([`finish`], also on Ctrl-C: `outputs.rs`);
//! - otherwise nothing, so that logs and pipes stay clean;
//! - `LIMITSURF_PROGRESS=lines` prints every step as one line instead (for logs and
//!   tests), `LIMITSURF_PROGRESS=never` turns progress off.
//!
//! A step never blocks on its display: a broken standard error is ignored here (the
//! command's own messages report it).

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::{IsTerminal, Write};
use std::sync::Mutex;
use std::time::Duration;

/// How progress is shown.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Mode {
    Bar,
    Lines,
    Off,
}

fn mode() -> Mode {
    match std::env::var("LIMITSURF_PROGRESS").as_deref() {
        Ok("lines") => Mode::Lines,
        Ok("never") => Mode::Off,
        _ if std::io::stderr().is_terminal() => Mode::Bar,
        _ => Mode::Off,
    }
}

/// The bar on screen, if any.
static CURRENT: Mutex<Option<ProgressBar>> = Mutex::new(None);

fn current() -> std::sync::MutexGuard<'static, Option<ProgressBar>> {
    CURRENT.lock().unwrap_or_else(|e| e.into_inner())
}

/// A step of unknown length: `what` with a spinner and the elapsed time.
pub fn phase(what: impl Into<String>) {
    let what = what.into();
    match mode() {
        Mode::Off => {}
        Mode::Lines => line(&what),
        Mode::Bar => {
            let bar = ProgressBar::with_draw_target(None, ProgressDrawTarget::stderr());
            bar.set_style(
                ProgressStyle::with_template("{spinner} {msg} ({elapsed})")
                    .unwrap_or_else(|_| ProgressStyle::default_spinner()),
            );
            show(bar, what);
        }
    }
}

/// A step over `total` items; advance it with [`Counter::inc`].
pub fn counted(what: impl Into<String>, total: u64) -> Counter {
    let what = what.into();
    let bar = match mode() {
        Mode::Off => None,
        Mode::Lines => {
            line(&format!("{what} ({total})"));
            None
        }
        Mode::Bar => {
            let bar = ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::stderr());
            bar.set_style(
                ProgressStyle::with_template(
                    "{msg} [{bar:30}] {pos}/{len} ({elapsed}, {eta} left)",
                )
                .unwrap_or_else(|_| ProgressStyle::default_bar())
                .progress_chars("=> "),
            );
            show(bar.clone(), what);
            Some(bar)
        }
    };
    Counter { bar }
}

/// Advances a [`counted`] step.
pub struct Counter {
    bar: Option<ProgressBar>,
}

impl Counter {
    /// One more item done.
    pub fn inc(&self) {
        if let Some(bar) = &self.bar {
            bar.inc(1);
        }
    }
}

/// Clear whatever progress is on screen (the command is done, failed or interrupted).
pub fn finish() {
    if let Some(bar) = current().take() {
        bar.finish_and_clear();
    }
}

fn show(bar: ProgressBar, what: String) {
    bar.set_message(what);
    bar.enable_steady_tick(Duration::from_millis(100));
    if let Some(old) = current().replace(bar) {
        old.finish_and_clear();
    }
}

fn line(what: &str) {
    let _ = writeln!(std::io::stderr(), "limitsurf: {what}…");
}
