//! Splitting a sweep file into its base scenario and its `[sweep]` section,
//! each a text of the same lines and columns as the file (the other part's
//! characters become spaces), so that the scenario reader and the sweep
//! reader both report `file:line:col` of the file itself.

/// The two parts of a sweep file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct Parts {
    /// The base scenario: every table but `[sweep]` and its sub-tables.
    pub scenario: String,
    /// `[sweep]`, `[sweep.*]` and `[[sweep.*]]` tables only.
    pub sweep: String,
    /// Whether the file has a `[sweep]` table (or a sub-table of it).
    pub has_sweep: bool,
}

/// Splits `text` at its table headers: a line that starts with `[` outside
/// any string or bracketed value (a TOML value never starts a line there).
pub(crate) fn split(text: &str) -> Parts {
    let mut scenario = String::with_capacity(text.len());
    let mut sweep = String::with_capacity(text.len());
    let mut in_sweep = false;
    let mut has_sweep = false;
    let mut lexer = Lexer::default();
    for line in text.split_inclusive('\n') {
        if lexer.at_top()
            && let Some(name) = header(line)
        {
            in_sweep = name == "sweep" || name.starts_with("sweep.");
            has_sweep |= in_sweep;
        }
        lexer.scan(line);
        let (keep, blank) = if in_sweep {
            (&mut sweep, &mut scenario)
        } else {
            (&mut scenario, &mut sweep)
        };
        keep.push_str(line);
        blank.extend(line.chars().map(|c| if c == '\n' { '\n' } else { ' ' }));
    }
    Parts {
        scenario,
        sweep,
        has_sweep,
    }
}

/// The dotted name of a `[table]` or `[[array]]` header line, spaces
/// around the dots removed (`[ sweep . grid ]` is `sweep.grid`).
fn header(line: &str) -> Option<String> {
    let rest = line.trim_start().strip_prefix('[')?;
    let rest = rest.strip_prefix('[').unwrap_or(rest);
    let name = rest.split(']').next()?;
    Some(
        name.split('.')
            .map(|p| p.trim().trim_matches('"').trim_matches('\''))
            .collect::<Vec<_>>()
            .join("."),
    )
}

/// Where the scan is between lines: inside a multi-line string, or inside
/// a bracketed value (an array or inline table over several lines).
#[derive(Default)]
struct Lexer {
    /// Inside `"""` or `'''`.
    multiline: Option<&'static str>,
    /// Open `[` and `{` of values.
    depth: usize,
}

impl Lexer {
    fn at_top(&self) -> bool {
        self.multiline.is_none() && self.depth == 0
    }

    fn scan(&mut self, line: &str) {
        let header_line = self.at_top() && line.trim_start().starts_with('[');
        let mut rest = line;
        // A header's own brackets do not open a value.
        if header_line {
            return;
        }
        while !rest.is_empty() {
            if let Some(close) = self.multiline {
                match rest.find(close) {
                    Some(i) => {
                        rest = &rest[i + close.len()..];
                        // `""""` ends with the extra quotes inside the string.
                        rest = rest.trim_start_matches(&close[..1]);
                        self.multiline = None;
                    }
                    None => return,
                }
                continue;
            }
            let Some(c) = rest.chars().next() else { return };
            let after = &rest[c.len_utf8()..];
            rest = match c {
                '#' => return,
                '"' | '\'' => {
                    let triple = if c == '"' { "\"\"\"" } else { "'''" };
                    if rest.starts_with(triple) {
                        self.multiline = Some(triple);
                        &rest[3..]
                    } else {
                        skip_string(after, c)
                    }
                }
                '[' | '{' => {
                    self.depth += 1;
                    after
                }
                ']' | '}' => {
                    self.depth = self.depth.saturating_sub(1);
                    after
                }
                _ => after,
            };
        }
    }
}

/// The text after a one-line string that `quote` opened (`\` escapes only
/// in basic strings); the rest of the line if it does not close.
fn skip_string(s: &str, quote: char) -> &str {
    let mut chars = s.char_indices();
    while let Some((i, c)) = chars.next() {
        if c == '\\' && quote == '"' {
            chars.next();
        } else if c == quote {
            return &s[i + 1..];
        }
    }
    ""
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sweep_tables_go_to_their_own_part_keeping_lines_and_columns() {
        let text = "[robot]\nstart = [0.0, 0.0]\n[sweep]\nworlds = 3\n\
                    [[tasks]]\nkind = \"goal\"\n[[sweep.grid]]\nfield = \"a\"\n";
        let p = split(text);
        assert!(p.has_sweep);
        assert_eq!(p.scenario.lines().count(), text.lines().count());
        assert_eq!(p.sweep.lines().count(), text.lines().count());
        assert_eq!(p.scenario.lines().nth(4), Some("[[tasks]]"));
        assert_eq!(p.scenario.lines().nth(3).unwrap().trim(), "");
        assert_eq!(p.sweep.lines().nth(3), Some("worlds = 3"));
        assert_eq!(p.sweep.lines().nth(7), Some("field = \"a\""));
        assert_eq!(p.sweep.lines().nth(5).unwrap().trim(), "");
        assert!(toml::from_str::<toml::Table>(&p.scenario).is_ok());
        assert!(toml::from_str::<toml::Table>(&p.sweep).is_ok());
    }

    #[test]
    fn brackets_inside_values_and_strings_are_not_headers() {
        let text = "[[tasks]]\nvertices = [\n[0.0, 0.0],\n[1.0, 0.0]]\n\
                    name = \"\"\"\n[sweep]\n\"\"\"\n[sweep]\nworlds = 1 # [x]\n";
        let p = split(text);
        assert_eq!(p.scenario.lines().nth(2), Some("[0.0, 0.0],"));
        assert_eq!(p.scenario.lines().nth(5), Some("[sweep]"));
        assert_eq!(p.sweep.lines().nth(7), Some("[sweep]"));
        assert_eq!(p.sweep.lines().nth(8), Some("worlds = 1 # [x]"));
    }

    #[test]
    fn a_file_without_sweep_is_all_scenario() {
        let p = split("[robot]\nstart = [0.0, 0.0]\n");
        assert!(!p.has_sweep);
        assert_eq!(p.scenario, "[robot]\nstart = [0.0, 0.0]\n");
        assert_eq!(p.sweep.trim(), "");
    }
}
