//! Why a scenario file was refused, with the place in the file it came from.

use std::fmt;
use std::ops::Range;

use toml::de::{DeTable, DeValue};

/// What kind of failure a [`ScenarioError`] is, so that callers can choose
/// an exit code or an exception class.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum ErrorKind {
    /// The file could not be read.
    Io,
    /// The text is not valid TOML, or a key or value has the wrong type.
    Syntax,
    /// The TOML is well formed but a value is out of range or inconsistent.
    Invalid,
}

/// A refused scenario. `Display` gives the whole message:
/// `<file>:<line>:<col>: <field path>: <problem>` (line and column when known).
///
/// # Example
/// ```
/// use nsb_scenario::scenario::Scenario;
/// let text = "[robot]\nstart = [0.0, 0.0]\n[simulation]\ndt = -1.0\n";
/// let err = Scenario::from_toml_str(text, "bad.toml").unwrap_err();
/// assert_eq!(
///     err.to_string(),
///     "bad.toml:4:6: simulation.dt: -1 is out of range; allowed range: (0, ∞)"
/// );
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ScenarioError {
    kind: ErrorKind,
    origin: String,
    position: Option<(usize, usize)>,
    field: String,
    problem: String,
}

impl ScenarioError {
    /// An error of `kind` at `field`, located by the byte `span` of `text` if known.
    pub(crate) fn new(
        kind: ErrorKind,
        origin: &str,
        text: &str,
        span: Option<Range<usize>>,
        field: impl Into<String>,
        problem: impl Into<String>,
    ) -> Self {
        Self {
            kind,
            origin: origin.to_owned(),
            position: span.map(|s| line_column(text, s.start)),
            field: field.into(),
            problem: problem.into(),
        }
    }

    /// The file could not be read.
    pub(crate) fn io(origin: &str, err: &std::io::Error) -> Self {
        Self {
            kind: ErrorKind::Io,
            origin: origin.to_owned(),
            position: None,
            field: String::new(),
            problem: format!("cannot read the scenario file: {err}"),
        }
    }

    /// A TOML syntax or type error, with the field path recovered from its span.
    pub(crate) fn toml(origin: &str, text: &str, err: &toml::de::Error) -> Self {
        let span = err.span();
        let field = span
            .as_ref()
            .map(|s| field_at(text, s.start))
            .unwrap_or_default();
        // toml's messages end with a newline and may hold several lines; keep one.
        let problem = err.message().trim().replace('\n', "; ");
        Self::new(ErrorKind::Syntax, origin, text, span, field, problem)
    }

    /// What kind of failure this is.
    pub fn kind(&self) -> ErrorKind {
        self.kind
    }

    /// The file (or `<string>`) the scenario came from.
    pub fn origin(&self) -> &str {
        &self.origin
    }

    /// The 1-based line and column of the offending text, when known.
    pub fn position(&self) -> Option<(usize, usize)> {
        self.position
    }

    /// The dotted path of the offending key, e.g. `tasks[0].d` (empty for the whole file).
    pub fn field(&self) -> &str {
        &self.field
    }

    /// What is wrong, including the allowed range for out-of-range values.
    pub fn problem(&self) -> &str {
        &self.problem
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

/// The 1-based line and column (in characters) of byte `offset` in `text`.
pub(crate) fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let offset = offset.min(text.len());
    let before = text.get(..offset).unwrap_or(text);
    let line = before.matches('\n').count() + 1;
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    let col = before[line_start..].chars().count() + 1;
    (line, col)
}

/// The dotted key path (`tasks[1].gain`) of the innermost key or value whose
/// text contains byte `offset`: toml's serde errors carry a span but not the path.
fn field_at(text: &str, offset: usize) -> String {
    let Ok(root) = DeTable::parse(text) else {
        return String::new();
    };
    let mut path = String::new();
    walk_table(root.get_ref(), offset, &mut path);
    path
}

fn walk_table(table: &DeTable<'_>, offset: usize, path: &mut String) {
    for (key, value) in table {
        let in_key = key.span().contains(&offset);
        let in_value = value.span().contains(&offset) || covers(value.get_ref(), offset);
        if in_key || in_value {
            if !path.is_empty() {
                path.push('.');
            }
            path.push_str(key.get_ref());
            if !in_key {
                walk_value(value.get_ref(), offset, path);
            }
            return;
        }
    }
}

fn walk_value(value: &DeValue<'_>, offset: usize, path: &mut String) {
    match value {
        DeValue::Table(t) => walk_table(t, offset, path),
        DeValue::Array(items) => {
            for (i, item) in items.iter().enumerate() {
                if item.span().contains(&offset) || covers(item.get_ref(), offset) {
                    path.push_str(&format!("[{i}]"));
                    walk_value(item.get_ref(), offset, path);
                    return;
                }
            }
        }
        _ => {}
    }
}

/// Whether a table's entries (which for `[header]` tables may lie outside the
/// table's own span) contain `offset`.
fn covers(value: &DeValue<'_>, offset: usize) -> bool {
    match value {
        DeValue::Table(t) => t.iter().any(|(k, v)| {
            k.span().contains(&offset) || v.span().contains(&offset) || covers(v.get_ref(), offset)
        }),
        DeValue::Array(items) => items
            .iter()
            .any(|v| v.span().contains(&offset) || covers(v.get_ref(), offset)),
        _ => false,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_column_counts_from_one() {
        let text = "a = 1\nbc = 2\n";
        assert_eq!(line_column(text, 0), (1, 1));
        assert_eq!(line_column(text, 6), (2, 1));
        assert_eq!(line_column(text, 11), (2, 6));
    }

    #[test]
    fn field_path_reaches_array_of_tables() {
        let text = "[[tasks]]\nkind = \"goal\"\n\n[[tasks]]\nkind = \"obstacle\"\nd = 8.0\n";
        let at = text.find("8.0").unwrap();
        assert_eq!(field_at(text, at), "tasks[1].d");
        let at = text.find("\"goal\"").unwrap();
        assert_eq!(field_at(text, at), "tasks[0].kind");
    }
}
