//! Where in the file an error is: the line and column of a byte offset, and
//! the dotted key path (`tasks[1].gain`) around it. toml's errors carry a
//! span but not the path.

use toml::de::{DeTable, DeValue};

/// The 1-based line and column (in characters) of byte `offset` in `text`.
pub(crate) fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let offset = offset.min(text.len());
    let before = text.get(..offset).unwrap_or(text);
    let line = before.matches('\n').count() + 1;
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    let col = before[line_start..].chars().count() + 1;
    (line, col)
}

/// The key path of byte `offset`: the innermost key or value that contains
/// it; in text that does not parse, the innermost value that parsed around it,
/// else the table header and key of its line. Empty if none of these is known.
pub(crate) fn key_path(text: &str, offset: usize) -> String {
    if let Ok(root) = DeTable::parse(text) {
        return path_in(root.get_ref(), offset, false);
    }
    // A syntax error: the values up to the error parsed, the one it stopped
    // in ends at the error (hence `inclusive`).
    let (root, _) = DeTable::parse_recoverable(text);
    let path = path_in(root.get_ref(), offset, true);
    if path.is_empty() {
        header_and_key(text, offset)
    } else {
        path
    }
}

/// The path of the innermost key or value of `root` that contains `offset`
/// (or, if `inclusive`, ends at it).
fn path_in(root: &DeTable<'_>, offset: usize, inclusive: bool) -> String {
    let mut path = String::new();
    Walk { offset, inclusive }.table(root, &mut path);
    path
}

struct Walk {
    offset: usize,
    inclusive: bool,
}

impl Walk {
    fn hits(&self, span: std::ops::Range<usize>) -> bool {
        span.contains(&self.offset) || (self.inclusive && span.end == self.offset)
    }

    fn table(&self, table: &DeTable<'_>, path: &mut String) {
        for (key, value) in table {
            let in_key = self.hits(key.span());
            let in_value = self.hits(value.span()) || self.covers(value.get_ref());
            if in_key || in_value {
                if !path.is_empty() {
                    path.push('.');
                }
                path.push_str(key.get_ref());
                if !in_key {
                    self.value(value.get_ref(), path);
                }
                return;
            }
        }
    }

    fn value(&self, value: &DeValue<'_>, path: &mut String) {
        match value {
            DeValue::Table(t) => self.table(t, path),
            DeValue::Array(items) => {
                for (i, item) in items.iter().enumerate() {
                    if self.hits(item.span()) || self.covers(item.get_ref()) {
                        path.push_str(&format!("[{i}]"));
                        self.value(item.get_ref(), path);
                        return;
                    }
                }
            }
            _ => {}
        }
    }

    /// Whether a table's entries (which for `[header]` tables may lie outside
    /// the table's own span) contain `offset`.
    fn covers(&self, value: &DeValue<'_>) -> bool {
        match value {
            DeValue::Table(t) => t.iter().any(|(k, v)| {
                self.hits(k.span()) || self.hits(v.span()) || self.covers(v.get_ref())
            }),
            DeValue::Array(items) => items
                .iter()
                .any(|v| self.hits(v.span()) || self.covers(v.get_ref())),
            _ => false,
        }
    }
}

/// For text that does not parse: the last table header at or before
/// `offset` (`robot`, `tasks[2]` for the third `[[tasks]]`), then the key
/// that the line of `offset` assigns, if it is a plain key.
fn header_and_key(text: &str, offset: usize) -> String {
    let offset = offset.min(text.len());
    if !text.is_char_boundary(offset) {
        return String::new();
    }
    let line_start = text[..offset].rfind('\n').map_or(0, |i| i + 1);
    let line_end = text[offset..].find('\n').map_or(text.len(), |i| offset + i);
    let mut header = String::new();
    let mut arrays: Vec<(&str, usize)> = Vec::new();
    for line in text[..line_end].lines() {
        header = match header_name(line) {
            None => continue,
            Some(Header::Table(n)) => n.to_owned(),
            Some(Header::Array(n)) => {
                let index = match arrays.iter_mut().find(|(a, _)| *a == n) {
                    Some((_, count)) => {
                        *count += 1;
                        *count
                    }
                    None => {
                        arrays.push((n, 0));
                        0
                    }
                };
                format!("{n}[{index}]")
            }
        };
    }
    let line = &text[line_start..line_end];
    let key = match header_name(line) {
        Some(_) => None,
        None => line
            .split_once('=')
            .map(|(k, _)| k.trim())
            .filter(|k| is_plain_key(k)),
    };
    match key {
        Some(k) if header.is_empty() => k.to_owned(),
        Some(k) => format!("{header}.{k}"),
        None => header,
    }
}

enum Header<'a> {
    Table(&'a str),
    Array(&'a str),
}

/// The name of a `[table]` or `[[array]]` header line, even an unclosed one.
fn header_name(line: &str) -> Option<Header<'_>> {
    let line = line.trim_start();
    let (inner, array) = match line.strip_prefix("[[") {
        Some(rest) => (rest, true),
        None => (line.strip_prefix('[')?, false),
    };
    let name = inner.split([']', '#']).next().unwrap_or("").trim();
    if !is_plain_key(name) {
        return None;
    }
    Some(if array {
        Header::Array(name)
    } else {
        Header::Table(name)
    })
}

/// A bare or dotted key of `A-Z a-z 0-9 _ -` (what scenario files use).
fn is_plain_key(k: &str) -> bool {
    !k.is_empty()
        && k.split('.').all(|part| {
            let part = part.trim();
            !part.is_empty()
                && part
                    .chars()
                    .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-')
        })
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
        assert_eq!(key_path(text, at), "tasks[1].d");
        let at = text.find("\"goal\"").unwrap();
        assert_eq!(key_path(text, at), "tasks[0].kind");
    }

    /// The path of the first syntax error toml finds in `text`.
    fn syntax_path(text: &str) -> String {
        let err = toml::from_str::<toml::Table>(text).unwrap_err();
        key_path(text, err.span().unwrap().start)
    }

    #[test]
    fn syntax_errors_name_the_enclosing_key() {
        assert_eq!(
            syntax_path("[robot]\nstart = [0.0, 0.0]\nthis is = not toml\n"),
            "robot"
        );
        assert_eq!(syntax_path("x = \n"), "x");
        assert_eq!(syntax_path("[robot\nstart = [0, 0]\n"), "robot");
        assert_eq!(syntax_path("a = \"unterminated\n"), "a");
        assert_eq!(
            syntax_path("[robot]\nstart = [0.0, 0.0]\nstart = [1.0, 1.0]\n"),
            "robot.start"
        );
        assert_eq!(syntax_path("[robot]\n[robot]\n"), "robot");
        assert_eq!(
            syntax_path("[[tasks]]\nkind = 1\n[[tasks]]\nkind = \"a\nd = 3\n"),
            "tasks[1].kind"
        );
        assert_eq!(
            syntax_path("[robot]\nstart = [0.0,\n 0.0 x]\n"),
            "robot.start[1]"
        );
        assert_eq!(syntax_path("[[tasks]]\n[[tasks]]\nd = = 1\n"), "tasks[1].d");
        assert_eq!(syntax_path("= 1\n"), "");
    }
}
