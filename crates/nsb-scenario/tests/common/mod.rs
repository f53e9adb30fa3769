//! The ranges tables of `docs/scenario-format.md`, and the check that a
//! format applies the ranges its table documents (shared by the test files
//! of one robot, a team and a swarm).

// Each test file is its own crate and uses only part of this module.
#![allow(dead_code)]

use std::path::Path;

use nsb_scenario::scenario::ScenarioError;

/// The rows of the ranges table under `heading` (`## Ranges`, `### Team
/// ranges`): `(field, parameter, range)`, once per field of a row that
/// names several.
pub fn documented(heading: &str) -> Vec<(String, String, String)> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/scenario-format.md");
    let doc = std::fs::read_to_string(path).unwrap();
    let level = heading.split(' ').next().unwrap();
    let section = doc
        .split(&format!("\n{heading}\n"))
        .nth(1)
        .unwrap_or_else(|| panic!("a `{heading}` section"))
        .split(&format!("\n{level} "))
        .next()
        .unwrap();
    let code = |cell: &str| cell.trim().trim_matches('`').to_owned();
    let mut out = Vec::new();
    for row in section.lines().filter(|l| l.starts_with("| `")) {
        let cells: Vec<&str> = row.split('|').collect();
        for field in cells[1].split(',') {
            out.push((code(field), code(cells[2]), code(cells[3])));
        }
    }
    out
}

/// That `cases` are the fields of `doc` in order, and that each case's
/// line of `full` (`written`) made `-2e9` (`bad`) is refused by `parse` at
/// the field `at` with the documented parameter and range.
pub fn assert_ranges_applied(
    doc: &[(String, String, String)],
    cases: &[(&str, &str, &str, &str)],
    full: &str,
    parse: impl Fn(&str) -> ScenarioError,
) {
    assert_eq!(
        doc.iter().map(|d| d.0.as_str()).collect::<Vec<_>>(),
        cases.iter().map(|c| c.0).collect::<Vec<_>>(),
        "the documented fields are the ones checked here"
    );
    for ((field, param, range), (_, written, bad, at)) in doc.iter().zip(cases) {
        assert_eq!(full.matches(written).count(), 1, "`{written}`");
        let err = parse(&full.replace(written, bad));
        assert_eq!(err.field(), *at, "{field}: {err}");
        assert_eq!(
            err.problem(),
            format!("`{param}` = -2000000000 is out of range; allowed range: {range}"),
            "{field}"
        );
    }
}
