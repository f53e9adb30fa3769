//! Files that appear whole or not at all: written to a temporary file in the
//! destination directory, then renamed over the target.

use std::io::{self, Write};
use std::path::Path;

/// Writes `contents` to `path` atomically: a reader sees the old file or the
/// new one, never a partial write, and a failure leaves no file behind.
///
/// # Example
/// ```
/// let dir = tempfile::tempdir().unwrap();
/// let path = dir.path().join("a.txt");
/// nsb_cli::output::write_atomic(&path, b"hello").unwrap();
/// assert_eq!(std::fs::read_to_string(&path).unwrap(), "hello");
/// ```
pub fn write_atomic(path: &Path, contents: &[u8]) -> io::Result<()> {
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    // Same directory, so the rename cannot cross file systems.
    let mut builder = tempfile::Builder::new();
    builder.prefix(".nsb-").suffix(".tmp");
    // tempfile creates private (0600) files; results are for everyone to read.
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        builder.permissions(std::fs::Permissions::from_mode(0o644));
    }
    let mut tmp = builder.tempfile_in(dir)?;
    tmp.write_all(contents)?;
    tmp.as_file().sync_all()?;
    tmp.persist(path).map_err(|e| e.error)?;
    Ok(())
}
