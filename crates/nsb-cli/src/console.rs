//! stdout and stderr written with their errors handled: `println!` and
//! `eprintln!` panic when the write fails (`nsb check FILE > /dev/full`).

use std::io::{self, Write};

/// Writes `text` to stdout and flushes it; the failure, if any.
pub(crate) fn out(text: &str) -> io::Result<()> {
    let mut stdout = io::stdout().lock();
    stdout.write_all(text.as_bytes())?;
    stdout.flush()
}

/// Writes `text` to stderr, best effort: if stderr cannot be written there
/// is nowhere left to say so, and the exit code still tells what happened.
pub(crate) fn err(text: &str) {
    let mut stderr = io::stderr().lock();
    let _ = stderr
        .write_all(text.as_bytes())
        .and_then(|()| stderr.flush());
}
