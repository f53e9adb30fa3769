//! A set of files that appears all together or not at all.
//!
//! [`write_all`] writes every file to a temporary file in the destination
//! directory (so that renames cannot cross file systems) and syncs it; only
//! when all are written does it rename them over their targets, having first
//! checked that no target is a directory and kept a hard link (or a copy) of
//! every old file. If anything fails, the temporaries are removed, the files
//! already renamed are put back as they were (the old file restored, or the
//! new one removed where there was none) and the directories it created
//! are removed.
//!
//! The guarantee: when `write_all` returns `Ok`, every target holds its new
//! contents; when it returns `Err`, every target is as it was before, byte
//! for byte (or still absent), unless restoring one failed too, which the
//! error then says. Each file is always whole: a reader sees the old file or
//! the new one, never part of one. Renaming several files is not atomic as a
//! set, though: a reader looking during the rename phase, or a crash (power
//! loss, `kill -9`) in it, may see some files new and the others old, and a
//! crash can leave hidden `.nsb-*.tmp` files behind.

use std::fmt;
use std::fs;
use std::io::{self, Write};
use std::path::{Path, PathBuf};

/// Why a set of files could not be written: the file (or directory) and the
/// failure.
#[derive(Debug)]
pub struct WriteError {
    /// The file or directory that failed.
    pub path: PathBuf,
    /// What could not be done to it (`write`, `create the output directory` ...).
    pub action: &'static str,
    /// The operating system's reason, and anything that could not be undone.
    pub source: io::Error,
}

impl fmt::Display for WriteError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{}: cannot {}: {}",
            self.path.display(),
            self.action,
            self.source
        )
    }
}

impl std::error::Error for WriteError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        Some(&self.source)
    }
}

fn fail(path: &Path, action: &'static str, source: io::Error) -> WriteError {
    WriteError {
        path: path.to_owned(),
        action,
        source,
    }
}

/// Writes `files` (plain file names and their contents) into `dir`, creating
/// it and its missing parents, all together or not at all (see the module
/// docs for exactly what that guarantees).
///
/// # Example
/// ```
/// let dir = tempfile::tempdir().unwrap();
/// let out = dir.path().join("out");
/// nsb_cli::output::write_all(&out, &[("a.txt", b"hello".as_slice()), ("b.txt", b"world")]).unwrap();
/// assert_eq!(std::fs::read_to_string(out.join("b.txt")).unwrap(), "world");
///
/// // `c.txt` is taken by a directory: nothing is written, `a.txt` is untouched.
/// std::fs::create_dir(out.join("c.txt")).unwrap();
/// let err = nsb_cli::output::write_all(&out, &[("a.txt", b"new".as_slice()), ("c.txt", b"x")]);
/// assert!(err.unwrap_err().to_string().contains("c.txt: cannot write"));
/// assert_eq!(std::fs::read_to_string(out.join("a.txt")).unwrap(), "hello");
/// ```
pub fn write_all(dir: &Path, files: &[(&str, &[u8])]) -> Result<(), WriteError> {
    write_all_with(dir, files, &mut |from, to| fs::rename(from, to))
}

/// [`write_all`] with the final renames done by `rename` (tests make it fail).
fn write_all_with(
    dir: &Path,
    files: &[(&str, &[u8])],
    rename: &mut dyn FnMut(&Path, &Path) -> io::Result<()>,
) -> Result<(), WriteError> {
    for (name, _) in files {
        if Path::new(name).file_name() != Some(name.as_ref()) {
            let problem = io::Error::new(io::ErrorKind::InvalidInput, "not a plain file name");
            return Err(fail(&dir.join(name), "write", problem));
        }
    }
    let created = create_dirs(dir)?;
    let result = commit(dir, files, rename);
    if result.is_err() {
        // Innermost first; a directory that is not empty stays.
        for d in created.iter().rev() {
            let _ = fs::remove_dir(d);
        }
    }
    result
}

/// Creates `dir` and its missing parents; returns those it created, outermost first.
fn create_dirs(dir: &Path) -> Result<Vec<PathBuf>, WriteError> {
    let mut missing = Vec::new();
    let mut d = Some(dir);
    while let Some(p) = d.filter(|p| !p.as_os_str().is_empty() && !p.exists()) {
        missing.push(p.to_owned());
        d = p.parent();
    }
    missing.reverse();
    fs::create_dir_all(dir).map_err(|e| fail(dir, "create the output directory", e))?;
    Ok(missing)
}

/// One file on its way: the temporary holding the new contents, the target,
/// and where the old target is kept until the set is in place.
struct Pending {
    temp: tempfile::TempPath,
    target: PathBuf,
    backup: Option<PathBuf>,
}

fn commit(
    dir: &Path,
    files: &[(&str, &[u8])],
    rename: &mut dyn FnMut(&Path, &Path) -> io::Result<()>,
) -> Result<(), WriteError> {
    // 1. Every new file written and synced; a failure drops (removes) the temporaries.
    let mut pending = Vec::with_capacity(files.len());
    for (name, contents) in files {
        let target = dir.join(name);
        let temp = temporary(dir, contents).map_err(|e| fail(&target, "write", e))?;
        pending.push(Pending {
            temp,
            target,
            backup: None,
        });
    }
    // 2. No target a directory (a rename over one would fail half-way).
    for p in &pending {
        if fs::symlink_metadata(&p.target).is_ok_and(|m| m.is_dir()) {
            let problem = io::Error::new(io::ErrorKind::AlreadyExists, "a directory has that name");
            return Err(fail(&p.target, "write", problem));
        }
    }
    // 3. Every old file kept, to put back if a rename fails.
    let kept = pending
        .iter_mut()
        .find_map(|p| keep_old(p).err().map(|e| fail(&p.target, "write", e)));
    if let Some(err) = kept {
        remove_backups(&pending);
        return Err(err);
    }
    // 4. The renames.
    for (i, p) in pending.iter().enumerate() {
        if let Err(e) = rename(&p.temp, &p.target) {
            let mut err = fail(&p.target, "write", e);
            let (done, left) = pending.split_at(i);
            if let Some(problem) = roll_back(done) {
                err.source =
                    io::Error::new(err.source.kind(), format!("{}; {problem}", err.source));
            }
            remove_backups(left);
            return Err(err);
        }
    }
    remove_backups(&pending);
    for p in pending {
        // Renamed: nothing left to delete.
        let _ = p.temp.keep();
    }
    sync_dir(dir);
    Ok(())
}

/// A synced temporary file in `dir` holding `contents`, readable by everyone
/// (tempfile makes private 0600 files; results are for everyone to read).
fn temporary(dir: &Path, contents: &[u8]) -> io::Result<tempfile::TempPath> {
    let mut builder = tempfile::Builder::new();
    builder.prefix(".nsb-").suffix(".tmp");
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        builder.permissions(fs::Permissions::from_mode(0o644));
    }
    let mut tmp = builder.tempfile_in(dir)?;
    tmp.write_all(contents)?;
    tmp.as_file().sync_all()?;
    Ok(tmp.into_temp_path())
}

/// Keeps the old target of `p`, if there is one, beside its temporary
/// (`<temporary>.old`): a hard link, or a copy where links are not supported.
fn keep_old(p: &mut Pending) -> io::Result<()> {
    if fs::symlink_metadata(&p.target).is_err() {
        return Ok(());
    }
    let mut backup = p.temp.to_path_buf().into_os_string();
    backup.push(".old");
    let backup = PathBuf::from(backup);
    if fs::hard_link(&p.target, &backup).is_err() {
        fs::copy(&p.target, &backup)?;
    }
    p.backup = Some(backup);
    Ok(())
}

/// Puts the targets of `done` (renamed already) back as they were; the
/// problems met, if any.
fn roll_back(done: &[Pending]) -> Option<String> {
    let mut problems = Vec::new();
    for p in done.iter().rev() {
        let undone = match &p.backup {
            Some(old) => fs::rename(old, &p.target),
            None => fs::remove_file(&p.target),
        };
        if let Err(e) = undone {
            problems.push(format!("could not restore {}: {e}", p.target.display()));
        }
    }
    (!problems.is_empty()).then(|| problems.join("; "))
}

fn remove_backups(pending: &[Pending]) {
    for old in pending.iter().filter_map(|p| p.backup.as_ref()) {
        let _ = fs::remove_file(old);
    }
}

/// Makes the renames durable where the platform allows (best effort: the
/// files are in place whether or not this succeeds).
fn sync_dir(dir: &Path) {
    #[cfg(unix)]
    if let Ok(d) = fs::File::open(dir) {
        let _ = d.sync_all();
    }
    #[cfg(not(unix))]
    let _ = dir;
}

#[cfg(test)]
mod tests {
    use super::*;

    fn listing(dir: &Path) -> Vec<(String, Vec<u8>)> {
        let mut v: Vec<(String, Vec<u8>)> = fs::read_dir(dir)
            .unwrap()
            .map(|e| {
                let e = e.unwrap();
                let name = e.file_name().to_string_lossy().into_owned();
                let bytes = if e.path().is_dir() {
                    b"<dir>".to_vec()
                } else {
                    fs::read(e.path()).unwrap()
                };
                (name, bytes)
            })
            .collect();
        v.sort();
        v
    }

    const NEW: [(&str, &[u8]); 3] = [
        ("a.csv", b"new a"),
        ("b.csv", b"new b"),
        ("c.csv", b"new c"),
    ];

    #[test]
    fn a_failed_rename_half_way_puts_every_file_back() {
        let dir = tempfile::tempdir().unwrap();
        fs::write(dir.path().join("a.csv"), "old a").unwrap();
        fs::write(dir.path().join("c.csv"), "old c").unwrap();
        let before = listing(dir.path());
        for fail_at in 0..NEW.len() {
            let mut calls = 0;
            let mut rename = |from: &Path, to: &Path| {
                calls += 1;
                if calls > fail_at {
                    Err(io::Error::other("injected"))
                } else {
                    fs::rename(from, to)
                }
            };
            let err = write_all_with(dir.path(), &NEW, &mut rename).unwrap_err();
            assert!(err.to_string().contains("injected"), "{err}");
            assert_eq!(listing(dir.path()), before, "failing rename {fail_at}");
        }
        write_all(dir.path(), &NEW).unwrap();
        let after: Vec<(String, Vec<u8>)> = NEW
            .iter()
            .map(|(n, c)| (n.to_string(), c.to_vec()))
            .collect();
        assert_eq!(listing(dir.path()), after);
    }

    #[test]
    fn a_directory_in_the_way_writes_nothing() {
        let dir = tempfile::tempdir().unwrap();
        fs::write(dir.path().join("a.csv"), "old a").unwrap();
        fs::create_dir(dir.path().join("c.csv")).unwrap();
        let before = listing(dir.path());
        let err = write_all(dir.path(), &NEW).unwrap_err();
        assert!(err.to_string().contains("c.csv: cannot write"), "{err}");
        assert_eq!(listing(dir.path()), before);
    }

    #[test]
    fn a_failure_removes_the_directories_it_created() {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("x/y");
        let bad: [(&str, &[u8]); 2] = [("a.csv", b"a"), ("../escape", b"b")];
        assert!(write_all(&out, &bad).is_err());
        assert!(!dir.path().join("x").exists());
        assert!(!dir.path().join("escape").exists());
        // Made to fail after the directory exists: a name taken by a directory
        // cannot be (it is new), so make the renames fail.
        let mut rename = |_: &Path, _: &Path| Err(io::Error::other("injected"));
        assert!(write_all_with(&out, &NEW, &mut rename).is_err());
        assert!(!dir.path().join("x").exists());
    }
}
