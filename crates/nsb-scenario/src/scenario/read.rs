//! Reading a scenario file: bounded in size, UTF-8 checked, so that a wrong
//! path (`/dev/zero`, a video) is refused instead of read until memory runs out.

use std::io::Read;
use std::path::Path;

use super::error::ScenarioError;
use super::limits::Limits;

/// The largest scenario file read, in bytes: 1 MiB. The shipped scenarios are
/// 1–4 kB, and 64 tasks with every key and a comment each stay far below it.
pub const MAX_FILE_BYTES: u64 = 1 << 20;

/// The text of the scenario file at `path`, at most [`MAX_FILE_BYTES`] long.
///
/// Errors: [`ErrorKind::Io`](super::ErrorKind::Io) if the file cannot be read
/// ([`ScenarioError::io_error_kind`] says why) or is too large;
/// [`ErrorKind::Syntax`](super::ErrorKind::Syntax) if it is not UTF-8, with the
/// line and column of the first byte that is not.
///
/// # Example
/// ```
/// use nsb_scenario::scenario::read_text;
/// let err = read_text("/dev/zero".as_ref()).unwrap_err();
/// assert_eq!(
///     err.to_string(),
///     "/dev/zero: larger than 1048576 bytes, the most a scenario file may have; is it the right file?"
/// );
/// # let missing = read_text("no/such/file.toml".as_ref()).unwrap_err();
/// # assert_eq!(missing.io_error_kind(), Some(std::io::ErrorKind::NotFound));
/// ```
pub fn read_text(path: &Path) -> Result<String, ScenarioError> {
    let origin = path.display().to_string();
    let file = std::fs::File::open(path).map_err(|e| ScenarioError::io(&origin, &e))?;
    let mut bytes = Vec::new();
    // One byte past the limit tells a file of exactly the limit from a larger one.
    file.take(MAX_FILE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| ScenarioError::io(&origin, &e))?;
    if bytes.len() as u64 > MAX_FILE_BYTES {
        return Err(ScenarioError::too_large(&origin, MAX_FILE_BYTES));
    }
    String::from_utf8(bytes).map_err(|e| {
        let valid = e.utf8_error().valid_up_to();
        let bytes = e.as_bytes();
        let text = std::str::from_utf8(&bytes[..valid]).unwrap_or_default();
        ScenarioError::not_utf8(&origin, text, bytes.get(valid).copied().unwrap_or(0))
    })
}

/// Reads the file at `path` ([`read_text`]) and hands its text to `parse`,
/// with the path as the origin that messages name: every format's
/// `from_path_with`.
pub(crate) fn parse_file<T>(
    path: &Path,
    limits: &Limits,
    parse: impl FnOnce(&str, &str, &Limits) -> Result<T, ScenarioError>,
) -> Result<T, ScenarioError> {
    let text = read_text(path)?;
    parse(&text, &path.display().to_string(), limits)
}
