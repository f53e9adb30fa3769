//! Reading a scenario file: at most `MAX_FILE_BYTES`, UTF-8, and an
//! unreadable file says why (and keeps the operating system's reason).

use std::io::ErrorKind as IoKind;
use std::path::PathBuf;

use nsb_scenario::scenario::{ErrorKind, MAX_FILE_BYTES, Scenario, read_text};

const VALID: &str =
    "[robot]\nstart = [0.0, 0.0]\n\n[[tasks]]\nkind = \"goal\"\nposition = [40.0, -3.0]\n";

/// A file of `bytes` in this test binary's scratch directory.
fn file(name: &str, bytes: &[u8]) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("nsb-scenario-reading");
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, bytes).unwrap();
    path
}

/// [`VALID`] padded with a comment to exactly `len` bytes.
fn padded(len: usize) -> Vec<u8> {
    let mut text = String::from(VALID);
    text.push('#');
    text.push_str(&" ".repeat(len - text.len() - 1));
    text.push('\n');
    assert_eq!(text.len(), len);
    text.into_bytes()
}

#[test]
fn a_file_of_the_largest_size_is_read() {
    let path = file("largest.toml", &padded(MAX_FILE_BYTES as usize));
    Scenario::from_path(&path).unwrap();
}

#[test]
fn a_larger_file_is_refused_without_reading_it_all() {
    let path = file("larger.toml", &padded(MAX_FILE_BYTES as usize + 1));
    let err = Scenario::from_path(&path).unwrap_err();
    assert_eq!(err.kind(), ErrorKind::Io);
    assert_eq!(err.io_error_kind(), None);
    assert_eq!(
        err.to_string(),
        format!(
            "{}: larger than 1048576 bytes, the most a scenario file may have; is it the right file?",
            path.display()
        )
    );
}

#[cfg(unix)]
#[test]
fn an_endless_file_is_refused() {
    let err = Scenario::from_path("/dev/zero".as_ref()).unwrap_err();
    assert_eq!(err.kind(), ErrorKind::Io);
    assert!(
        err.to_string()
            .starts_with("/dev/zero: larger than 1048576 bytes"),
        "{err}"
    );
}

#[test]
fn a_file_that_is_not_utf8_is_refused_at_the_first_bad_byte() {
    let mut bytes = b"[robot]\nstart = [0.0, 0.0]\n# caf".to_vec();
    let offset = bytes.len();
    bytes.extend_from_slice(b"\xe9\n");
    let path = file("latin1.toml", &bytes);
    let err = Scenario::from_path(&path).unwrap_err();
    assert_eq!(err.kind(), ErrorKind::Syntax);
    assert_eq!(err.position(), Some((3, 6)));
    assert_eq!(
        err.to_string(),
        format!(
            "{}:3:6: toml: not UTF-8 text (byte 0xe9 at offset {offset}); save the file as UTF-8",
            path.display()
        )
    );
}

#[test]
fn a_missing_file_keeps_the_reason() {
    let path = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("no-such-dir/none.toml");
    let err = read_text(&path).unwrap_err();
    assert_eq!(err.kind(), ErrorKind::Io);
    assert_eq!(err.io_error_kind(), Some(IoKind::NotFound));
    assert!(err.raw_os_error().is_some());
    assert!(
        err.to_string().starts_with(&format!(
            "{}: cannot read the scenario file: ",
            path.display()
        )),
        "{err}"
    );
    assert!(!err.to_string().contains('\n'));
}

#[test]
fn a_directory_is_refused() {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
    let err = Scenario::from_path(&dir).unwrap_err();
    assert_eq!(err.kind(), ErrorKind::Io);
    assert!(err.io_error_kind().is_some(), "{err}");
}

#[test]
fn read_text_gives_the_text() {
    let path = file("valid.toml", VALID.as_bytes());
    assert_eq!(read_text(&path).unwrap(), VALID);
}
