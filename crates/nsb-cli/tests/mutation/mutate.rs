//! The mutations of a scenario file: a small TOML-aware scanner that finds
//! every number (a `key = number`, the numbers of `[ ... ]` arrays, also
//! nested and spread over several lines, and those of inline tables), and
//! the edits made from them and from the file's lines.
//!
//! The scanner knows comments, basic and literal strings, table headers and
//! brackets; it does not know multi-line strings (`"""`, `'''`), so
//! [`numbers`] refuses a file that has one rather than misreading it.

/// A number in a scenario file: where its text is, and the field it belongs to.
#[derive(Clone, Debug, PartialEq)]
pub struct Number {
    /// Byte range of the number's text.
    pub span: (usize, usize),
    /// 1-based line of the number.
    pub line: usize,
    /// The field, e.g. `tasks[2].vertices[1][0]`.
    pub field: String,
}

/// One mutated file: what kind of edit (`nan`, `delete line` ...), what it
/// changed, and the new text.
#[derive(Clone, Debug)]
pub struct Mutation {
    /// The kind, for the per-kind counts.
    pub kind: &'static str,
    /// What was changed, for messages (`line 12: tasks[0].d = nan`).
    pub what: String,
    /// The mutated file.
    pub text: String,
    /// Where the message must point (line and field) if the edit must be
    /// refused wherever it is made: a value that no field accepts.
    pub refused_at: Option<(usize, String)>,
}

/// What each number is set to (kind, replacement text, whether every field
/// refuses it): non-finite values, magnitudes at the ends of `f64`, zero, a
/// negative, two wrong types, and the ends of the range that nsb-core
/// accepts (`nsb_core::limits`: magnitudes within 1e-9..1e9), where a value
/// that passes validation is most likely to overflow.
pub const VALUES: [(&str, &str, bool); 13] = [
    ("nan", "nan", true),
    ("inf", "inf", true),
    ("-inf", "-inf", true),
    ("1e308", "1e308", true),
    ("-1e308", "-1e308", true),
    ("1e-300", "1e-300", false),
    ("0", "0", false),
    ("-1", "-1", false),
    ("string", "\"junk\"", true),
    ("table", "{ x = 1.0 }", true),
    ("1e9", "1e9", false),
    ("-1e9", "-1e9", false),
    ("1e-9", "1e-9", false),
];

/// Whether a bare TOML token is a number (decimal, with exponent or
/// underscores, hex/octal/binary, `inf`, `nan`), not `true` or a word.
fn is_number(token: &str) -> bool {
    let t = token.trim_start_matches(['+', '-']);
    t == "inf" || t == "nan" || t.starts_with(|c: char| c.is_ascii_digit())
}

/// Where a value is being scanned: the array index or inline-table key at
/// each open bracket.
enum Level {
    Array(usize),
    Table(String),
}

fn field(table: &str, key: &str, levels: &[Level]) -> String {
    let mut f = if table.is_empty() {
        key.to_owned()
    } else {
        format!("{table}.{key}")
    };
    for level in levels {
        match level {
            Level::Array(i) => f.push_str(&format!("[{i}]")),
            Level::Table(k) if !k.is_empty() => f.push_str(&format!(".{k}")),
            Level::Table(_) => {}
        }
    }
    f
}

/// End (exclusive) of the string starting at byte `i` of `line` (`"` with
/// escapes, or `'`), or the line's end if it is not closed.
fn string_end(line: &str, i: usize) -> usize {
    let b = line.as_bytes();
    let quote = b[i];
    let mut j = i + 1;
    while j < b.len() {
        if quote == b'"' && b[j] == b'\\' {
            j += 2;
            continue;
        }
        if b[j] == quote {
            return j + 1;
        }
        j += 1;
    }
    b.len()
}

fn is_token_byte(c: u8) -> bool {
    c.is_ascii_alphanumeric() || matches!(c, b'_' | b'+' | b'-' | b'.' | b':')
}

/// Every number of `text` in file order. Panics on a multi-line string.
pub fn numbers(text: &str) -> Vec<Number> {
    assert!(
        !text.contains("\"\"\"") && !text.contains("'''"),
        "the mutator does not know multi-line strings"
    );
    let mut found = Vec::new();
    let mut table = String::new();
    // Entries seen of each array of tables (`[[tasks]]`, `[[swarm.circle]]`).
    let mut entries: std::collections::BTreeMap<String, usize> = Default::default();
    let mut key = String::new();
    // Open brackets of the value being scanned (it may span lines).
    let mut levels: Vec<Level> = Vec::new();
    let mut offset = 0;
    for (n, line) in text.split_inclusive('\n').enumerate() {
        let b = line.as_bytes();
        let mut i = 0;
        if levels.is_empty() {
            let trimmed = line.trim_start();
            i = line.len() - trimmed.len();
            if trimmed.starts_with('[') {
                let name = trimmed.trim_start_matches('[');
                let name = &name[..name.find(']').unwrap_or(name.len())];
                table = name.trim().to_owned();
                if trimmed.starts_with("[[") {
                    let seen = entries.entry(table.clone()).or_default();
                    table = format!("{table}[{seen}]");
                    *seen += 1;
                }
                offset += line.len();
                continue;
            }
            if trimmed.is_empty() || trimmed.starts_with('#') {
                offset += line.len();
                continue;
            }
            // A key line: the key runs to the first `=` outside quotes.
            let mut j = i;
            while j < b.len() && b[j] != b'=' {
                j = if b[j] == b'"' || b[j] == b'\'' {
                    string_end(line, j)
                } else {
                    j + 1
                };
            }
            key = line[i..j].trim().trim_matches(['"', '\'']).to_owned();
            i = j + 1;
        }
        while i < b.len() {
            let c = b[i];
            match c {
                b'#' => break,
                b'"' | b'\'' => {
                    i = string_end(line, i);
                    continue;
                }
                b'[' => levels.push(Level::Array(0)),
                b'{' => levels.push(Level::Table(String::new())),
                b']' | b'}' => {
                    levels.pop();
                }
                b',' => {
                    if let Some(Level::Array(k)) = levels.last_mut() {
                        *k += 1;
                    }
                }
                _ if is_token_byte(c) => {
                    let start = i;
                    while i < b.len() && is_token_byte(b[i]) {
                        i += 1;
                    }
                    let token = &line[start..i];
                    let rest = line[i..].trim_start();
                    if let (Some(Level::Table(k)), true) =
                        (levels.last_mut(), rest.starts_with('='))
                    {
                        // The key of an inline table's entry.
                        *k = token.to_owned();
                    } else if is_number(token) {
                        found.push(Number {
                            span: (offset + start, offset + i),
                            line: n + 1,
                            field: field(&table, &key, &levels),
                        });
                    }
                    continue;
                }
                _ => {}
            }
            i += 1;
        }
        offset += line.len();
    }
    found
}

/// `text` with each number set to each of [`VALUES`] in turn.
pub fn number_mutations(text: &str) -> Vec<Mutation> {
    let mut all = Vec::new();
    for n in numbers(text) {
        for (kind, value, refused) in VALUES {
            let (a, b) = n.span;
            all.push(Mutation {
                kind,
                what: format!("line {}: {} = {value}", n.line, n.field),
                text: format!("{}{value}{}", &text[..a], &text[b..]),
                refused_at: refused.then(|| (n.line, n.field.clone())),
            });
        }
    }
    all
}

/// `text` with each line deleted, and with each line duplicated.
pub fn line_mutations(text: &str) -> Vec<Mutation> {
    let lines: Vec<&str> = text.split_inclusive('\n').collect();
    let mut all = Vec::new();
    for (i, line) in lines.iter().enumerate() {
        let before = lines[..i].concat();
        let after = lines[i + 1..].concat();
        all.push(Mutation {
            kind: "delete line",
            what: format!("line {} deleted", i + 1),
            text: format!("{before}{after}"),
            refused_at: None,
        });
        let copy = if line.ends_with('\n') {
            format!("{line}{line}")
        } else {
            format!("{line}\n{line}")
        };
        all.push(Mutation {
            kind: "duplicate line",
            what: format!("line {} duplicated", i + 1),
            text: format!("{before}{copy}{after}"),
            refused_at: None,
        });
    }
    all
}

/// The largest char boundary of `text` at or below `i`.
fn floor_boundary(text: &str, mut i: usize) -> usize {
    while !text.is_char_boundary(i) {
        i -= 1;
    }
    i
}

/// `text` cut short: at a quarter, half and three quarters of its bytes; in
/// the middle of its middle and of its last number; in the middle of the
/// key of its middle line; just after its last `=` and its first `[`; and
/// without its last two bytes. Each cut point once.
pub fn truncations(text: &str) -> Vec<Mutation> {
    let len = text.len();
    let mut cuts: Vec<(usize, &str)> = vec![
        (len / 4, "a quarter"),
        (len / 2, "half"),
        (3 * len / 4, "three quarters"),
        (len.saturating_sub(2), "the last two bytes cut"),
    ];
    let nums = numbers(text);
    if let Some(n) = nums.get(nums.len() / 2) {
        cuts.push(((n.span.0 + n.span.1) / 2, "mid-number (middle)"));
    }
    if let Some(n) = nums.last() {
        cuts.push(((n.span.0 + n.span.1) / 2, "mid-number (last)"));
    }
    let key_lines: Vec<(usize, &str)> = text
        .split_inclusive('\n')
        .scan(0, |offset, line| {
            let at = *offset;
            *offset += line.len();
            Some((at, line))
        })
        .filter(|(_, l)| l.contains('=') && !l.trim_start().starts_with('#'))
        .collect();
    if let Some((at, line)) = key_lines.get(key_lines.len() / 2) {
        let key = line.find('=').unwrap_or(0);
        cuts.push((at + key / 2, "mid-key"));
    }
    if let Some(i) = text.rfind('=') {
        cuts.push((i + 1, "after the last `=`"));
    }
    if let Some(i) = text.find("= [") {
        cuts.push((i + 3, "after the first `[`"));
    }
    let mut seen = Vec::new();
    let mut all = Vec::new();
    for (at, label) in cuts {
        let at = floor_boundary(text, at);
        if seen.contains(&at) {
            continue;
        }
        seen.push(at);
        all.push(Mutation {
            kind: "truncate",
            what: format!("cut at byte {at} of {len} ({label})"),
            text: text[..at].to_owned(),
            refused_at: None,
        });
    }
    all
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fields(text: &str) -> Vec<(String, String)> {
        numbers(text)
            .into_iter()
            .map(|n| (n.field, text[n.span.0..n.span.1].to_owned()))
            .collect()
    }

    fn pairs(list: &[(&str, &str)]) -> Vec<(String, String)> {
        list.iter()
            .map(|(a, b)| ((*a).to_owned(), (*b).to_owned()))
            .collect()
    }

    #[test]
    fn finds_keys_arrays_nested_multiline_and_inline_tables() {
        let text = "# d = 1.0 in a comment\n\
                    name = \"a 1.0 # b\" # 2.0\n\
                    [robot]\n\
                    start = [0.0, -8e-1] # cm\n\
                    speed_limit = 5\n\
                    stall_detection = true\n\
                    [[tasks]]\n\
                    vertices = [\n  [1.5, +2],\n  [3_000.0, inf], # x\n  [nan, 0x1f],\n]\n\
                    escape = { tangential = 3.0 }\n\
                    [[tasks]]\n\
                    d = 8.0\n";
        assert_eq!(
            fields(text),
            pairs(&[
                ("robot.start[0]", "0.0"),
                ("robot.start[1]", "-8e-1"),
                ("robot.speed_limit", "5"),
                ("tasks[0].vertices[0][0]", "1.5"),
                ("tasks[0].vertices[0][1]", "+2"),
                ("tasks[0].vertices[1][0]", "3_000.0"),
                ("tasks[0].vertices[1][1]", "inf"),
                ("tasks[0].vertices[2][0]", "nan"),
                ("tasks[0].vertices[2][1]", "0x1f"),
                ("tasks[0].escape.tangential", "3.0"),
                ("tasks[1].d", "8.0"),
            ])
        );
        assert_eq!(numbers(text)[10].line, 15);
    }

    #[test]
    fn every_number_gets_every_value_and_every_line_both_edits() {
        let text = "[robot]\nstart = [0.0, 1.0]\n";
        let m = number_mutations(text);
        assert_eq!(m.len(), 2 * VALUES.len());
        assert_eq!(m[0].text, "[robot]\nstart = [nan, 1.0]\n");
        assert_eq!(
            m[VALUES.len() + 9].text,
            "[robot]\nstart = [0.0, { x = 1.0 }]\n"
        );
        assert_eq!(
            m[VALUES.len()].refused_at,
            Some((2, "robot.start[1]".into()))
        );
        assert_eq!(m[6].refused_at, None); // 0: valid for some fields
        let l = line_mutations(text);
        assert_eq!(l.len(), 4);
        assert_eq!(l[0].text, "start = [0.0, 1.0]\n");
        assert_eq!(
            l[3].text,
            "[robot]\nstart = [0.0, 1.0]\nstart = [0.0, 1.0]\n"
        );
        let t = truncations(text);
        assert!(t.iter().any(|m| m.text == "[robot]\nstart = [0.0, 1"));
        assert!(t.iter().all(|m| m.text.len() < text.len()));
    }
}
