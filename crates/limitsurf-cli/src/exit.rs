//! Mapping results to one-line messages and exit codes.

use std::process::ExitCode;

/// Exit code for bad input, unsupported requests and usage errors.
pub const BAD_INPUT: u8 = 2;
/// Exit code for internal errors.
pub const INTERNAL: u8 = 1;
/// Exit code when standard output was closed by its reader (128 + SIGPIPE, what a
/// shell reports for a tool that SIGPIPE stopped).
pub const STDOUT_CLOSED: u8 = 141;

/// Print the error (one line) and choose the exit code.
pub fn report(result: anyhow::Result<()>) -> ExitCode {
    match result {
        Ok(()) => ExitCode::SUCCESS,
        // A reader that stopped reading (`| head`): quiet, as SIGPIPE would be.
        Err(e) if e.downcast_ref::<crate::outputs::StdoutClosed>().is_some() => {
            ExitCode::from(STDOUT_CLOSED)
        }
        Err(e) => {
            let internal = e
                .downcast_ref::<limitsurf::Error>()
                .is_some_and(|e| !e.is_user_error());
            eprintln!("limitsurf: error: {}", one_line(&chain(&e)));
            ExitCode::from(if internal { INTERNAL } else { BAD_INPUT })
        }
    }
}

/// The error and its causes, `: `-separated, leaving out a cause that the message
/// before it already ends with (a file error names the OS error in its own message and
/// carries it again as its source).
fn chain(e: &anyhow::Error) -> String {
    let mut text = String::new();
    for cause in e.chain() {
        let part = cause.to_string();
        if text.is_empty() {
            text = part;
        } else if !text.ends_with(&part) {
            text = format!("{text}: {part}");
        }
    }
    text
}

/// clap's own help and version output exit 0; its usage errors exit 2.
pub fn usage_error(e: clap::Error) -> ExitCode {
    use clap::error::ErrorKind;
    let code = match e.kind() {
        ErrorKind::DisplayHelp | ErrorKind::DisplayVersion => 0,
        ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => BAD_INPUT,
        _ => BAD_INPUT,
    };
    let _ = e.print();
    ExitCode::from(code)
}

/// A panic is a bug: say so in one line and exit 1, without a backtrace dump.
pub fn install_panic_hook() {
    std::panic::set_hook(Box::new(|info| {
        let msg = info
            .payload()
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| info.payload().downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "unknown panic".to_string());
        let place = info
            .location()
            .map(|l| format!(" at {}:{}", l.file(), l.line()))
            .unwrap_or_default();
        eprintln!(
            "limitsurf: internal error (please report): {}{place}",
            one_line(&msg)
        );
        std::process::exit(INTERNAL as i32);
    }));
}

fn one_line(text: &str) -> String {
    text.split_whitespace().collect::<Vec<_>>().join(" ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_cause_already_in_the_message_is_not_repeated() {
        let io = std::io::Error::new(std::io::ErrorKind::NotFound, "No such file");
        let e = anyhow::Error::new(limitsurf::Error::Io {
            path: "a.obj".into(),
            source: io,
        });
        assert_eq!(chain(&e), "a.obj: No such file");
        let e = anyhow::anyhow!("inner").context("outer");
        assert_eq!(chain(&e), "outer: inner");
    }
}
