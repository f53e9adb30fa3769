//! Why a scenario file was refused, with the place in the file it came from.

use std::fmt;
use std::ops::Range;

use super::locate::{key_path, line_column};

/// What kind of failure a [`ScenarioError`] is, so that callers can choose
/// an exit code or an exception class.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum ErrorKind {
    /// The file could not be read, or is larger than a scenario file may be.
    Io,
    /// The text is not UTF-8 or not valid TOML, or a key or value has the
    /// wrong type.
    Syntax,
    /// The TOML is well formed but a value is out of range or inconsistent.
    Invalid,
}

/// A refused scenario. `Display` gives the whole message on one line:
/// `<file>:<line>:<col>: <field path>: <problem>`. Only a file that could not
/// be read ([`ErrorKind::Io`]) has neither place nor field: `<file>: <problem>`.
///
/// # Example
/// ```
/// use nsb_scenario::scenario::Scenario;
/// let text = "[robot]\nstart = [0.0, 0.0]\n[simulation]\ndt = -1.0\n";
/// let err = Scenario::from_toml_str(text, "bad.toml").unwrap_err();
/// assert_eq!(
///     err.to_string(),
///     "bad.toml:4:6: simulation.dt: `dt` = -1 is out of range; allowed range: [1e-9, 1e9]"
/// );
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ScenarioError {
    kind: ErrorKind,
    origin: String,
    position: Option<(usize, usize)>,
    field: String,
    problem: String,
    /// The operating system's error, when reading the file failed.
    io: Option<(std::io::ErrorKind, Option<i32>)>,
}

/// Field of messages about the text itself rather than one key.
const WHOLE_TEXT: &str = "toml";

impl ScenarioError {
    /// An error of `kind` at `field`, located by the byte `span` of `text`;
    /// without a span (something missing from the whole file) at line 1,
    /// column 1. Public for formats built on scenario files (nsb-sweep's
    /// `[sweep]` section), so that their messages read the same.
    pub fn new(
        kind: ErrorKind,
        origin: &str,
        text: &str,
        span: Option<Range<usize>>,
        field: impl Into<String>,
        problem: impl Into<String>,
    ) -> Self {
        let field = one_line(&field.into());
        Self {
            kind,
            origin: origin.to_owned(),
            position: Some(span.map_or((1, 1), |s| line_column(text, s.start))),
            field: if field.is_empty() {
                WHOLE_TEXT.to_owned()
            } else {
                field
            },
            problem: one_line(&problem.into()),
            io: None,
        }
    }

    /// The file could not be read.
    pub(crate) fn io(origin: &str, err: &std::io::Error) -> Self {
        Self {
            kind: ErrorKind::Io,
            origin: origin.to_owned(),
            position: None,
            field: String::new(),
            problem: one_line(&format!("cannot read the scenario file: {err}")),
            io: Some((err.kind(), err.raw_os_error())),
        }
    }

    /// The file is larger than `limit` bytes.
    pub(crate) fn too_large(origin: &str, limit: u64) -> Self {
        Self {
            kind: ErrorKind::Io,
            origin: origin.to_owned(),
            position: None,
            field: String::new(),
            problem: format!(
                "larger than {limit} bytes, the most a scenario file may have; is it the right file?"
            ),
            io: None,
        }
    }

    /// The file's bytes are not UTF-8: `valid` is the text before byte
    /// `byte`, the first that is not.
    pub(crate) fn not_utf8(origin: &str, valid: &str, byte: u8) -> Self {
        let offset = valid.len();
        let problem = format!(
            "not UTF-8 text (byte 0x{byte:02x} at offset {offset}); save the file as UTF-8"
        );
        Self::new(
            ErrorKind::Syntax,
            origin,
            valid,
            Some(offset..offset),
            WHOLE_TEXT,
            problem,
        )
    }

    /// A TOML syntax or type error, with the field path recovered from its span.
    pub fn toml(origin: &str, text: &str, err: &toml::de::Error) -> Self {
        let span = err.span();
        let field = span
            .as_ref()
            .map(|s| key_path(text, s.start))
            .unwrap_or_default();
        Self::new(ErrorKind::Syntax, origin, text, span, field, err.message())
    }

    /// What kind of failure this is.
    pub fn kind(&self) -> ErrorKind {
        self.kind
    }

    /// The file (or `<string>`) the scenario came from.
    pub fn origin(&self) -> &str {
        &self.origin
    }

    /// The 1-based line and column of the offending text: `None` only for a
    /// file that could not be read.
    pub fn position(&self) -> Option<(usize, usize)> {
        self.position
    }

    /// The dotted path of the offending key, e.g. `tasks[0].d`; `toml` for
    /// the text as a whole; empty for a file that could not be read.
    pub fn field(&self) -> &str {
        &self.field
    }

    /// What is wrong, including the allowed range for out-of-range values.
    pub fn problem(&self) -> &str {
        &self.problem
    }

    /// The kind of the operating system's error, when the file could not be
    /// read (`NotFound` for a missing file), so that callers can map it to
    /// their own (Python's `FileNotFoundError`).
    pub fn io_error_kind(&self) -> Option<std::io::ErrorKind> {
        self.io.map(|(kind, _)| kind)
    }

    /// The operating system's error code (`errno`), when the file could not
    /// be read and the system gave one.
    pub fn raw_os_error(&self) -> Option<i32> {
        self.io.and_then(|(_, code)| code)
    }
}

impl fmt::Display for ScenarioError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.origin)?;
        if let Some((line, col)) = self.position {
            write!(f, ":{line}:{col}")?;
        }
        if !self.field.is_empty() {
            write!(f, ": {}", self.field)?;
        }
        write!(f, ": {}", self.problem)
    }
}

impl std::error::Error for ScenarioError {}

/// `s` on one line: toml's messages end with a newline and may hold several.
fn one_line(s: &str) -> String {
    s.trim()
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .collect::<Vec<_>>()
        .join("; ")
}
