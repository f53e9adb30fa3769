//! Each kind's list of allowed keys, checked against [`RawTask`]'s fields and
//! against what the kind's builder actually reads.

use super::super::ErrorKind;
use super::super::raw::RawTask;
use super::entry::EVERY_KIND;
use super::{goal, obstacle, wall_follow};
use crate::scenario::Scenario;
use nsb_core::task::ShapeKind;

/// A kind (an obstacle: of one shape), its allowed keys and a valid entry.
struct Kind {
    label: &'static str,
    allowed: Vec<&'static str>,
    entry: &'static str,
}

fn kinds() -> Vec<Kind> {
    let mut kinds = vec![
        Kind {
            label: "goal",
            allowed: goal::KEYS.to_vec(),
            entry: "kind = \"goal\"\nposition = [40.0, 0.0]",
        },
        Kind {
            label: "wall_follow",
            allowed: wall_follow::KEYS.to_vec(),
            entry: "kind = \"wall_follow\"\nobstacle = \"rock\"\nspeed = 5.0",
        },
    ];
    for shape in ShapeKind::ALL {
        let (label, entry) = match shape {
            ShapeKind::Circle => (
                "circle",
                "kind = \"obstacle\"\ncentre = [20.0, -10.0]\nd = 2.0\nthr = 3.0",
            ),
            ShapeKind::Segment => (
                "segment",
                "kind = \"obstacle\"\nshape = \"segment\"\na = [20.0, -12.0]\nb = [20.0, -8.0]\nd = 2.0\nthr = 3.0",
            ),
            ShapeKind::Polygon => (
                "polygon",
                "kind = \"obstacle\"\nshape = \"polygon\"\n\
                 vertices = [[18.0, -12.0], [22.0, -12.0], [22.0, -8.0], [18.0, -8.0]]\nd = 2.0\nthr = 3.0",
            ),
            ShapeKind::Polyline => (
                "polyline",
                "kind = \"obstacle\"\nshape = \"polyline\"\n\
                 vertices = [[18.0, -12.0], [22.0, -12.0], [22.0, -8.0]]\nd = 2.0\nthr = 3.0",
            ),
        };
        let allowed = obstacle::KEYS
            .iter()
            .chain(obstacle::shape_keys(shape))
            .copied()
            .collect();
        kinds.push(Kind {
            label,
            allowed,
            entry,
        });
    }
    kinds
}

/// A scenario whose `tasks[1]` is `entry`, after an obstacle `rock` (for
/// wall following) and before the goal (unless `entry` is the goal).
fn scenario(entry: &str) -> String {
    let mut text = String::from(
        "[robot]\nstart = [0.0, 0.0]\n\n[[tasks]]\nkind = \"obstacle\"\nname = \"rock\"\n\
         centre = [20.0, 30.0]\nd = 2.0\nthr = 3.0\n\n[[tasks]]\n",
    );
    text.push_str(entry);
    text.push('\n');
    if !entry.contains("kind = \"goal\"") {
        text.push_str("\n[[tasks]]\nkind = \"goal\"\nposition = [40.0, 0.0]\n");
    }
    text
}

/// `entry` with `key = value` replacing its line for `key`, or added.
fn with_key(entry: &str, key: &str, value: &str) -> String {
    let prefix = format!("{key} = ");
    let mut lines: Vec<String> = entry
        .lines()
        .filter(|l| !l.starts_with(&prefix))
        .map(str::to_owned)
        .collect();
    lines.push(format!("{key} = {value}"));
    lines.join("\n")
}

/// A value of the key's type that its builder must refuse.
fn bad_value(key: &str) -> &'static str {
    match key {
        "position" | "centre" | "a" | "b" | "velocity" => "[nan, 0.0]",
        "vertices" => "[[nan, 0.0], [1.0, 0.0], [0.0, 1.0]]",
        "offsets" => "[[nan, 0.0], [0.0, 0.0]]",
        "pairs" => "[[0, 0]]",
        "activation" | "reference" | "shape" | "obstacle" => "\"bogus\"",
        "escape" => "{ tangential = nan }",
        "name" => "\"not a name\"",
        _ => "nan",
    }
}

/// A value of the key's type that a builder reading it would accept.
fn good_value(key: &str) -> &'static str {
    match key {
        "position" | "centre" | "a" | "b" | "velocity" => "[1.0, 1.0]",
        "vertices" => "[[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]]",
        "offsets" => "[[1.0, 1.0], [0.0, 0.0]]",
        "pairs" => "[[0, 1]]",
        "activation" => "\"always\"",
        "reference" => "\"previous\"",
        "shape" => "\"circle\"",
        "obstacle" => "0",
        "escape" => "{ tangential = 1.0 }",
        "name" => "\"x\"",
        _ => "1.0",
    }
}

fn is_at(field: &str, key: &str) -> bool {
    let path = format!("tasks[1].{key}");
    field == path
        || field.starts_with(&format!("{path}["))
        || field.starts_with(&format!("{path}."))
}

#[test]
fn every_raw_key_is_allowed_somewhere_and_every_allowed_key_exists() {
    let kinds = kinds();
    let team = crate::scenario::team::keys();
    for key in RawTask::KEYS {
        assert!(
            EVERY_KIND.contains(key)
                || kinds.iter().any(|k| k.allowed.contains(key))
                || team.contains(key),
            "`{key}` is a field of RawTask that no kind reads"
        );
    }
    for kind in &kinds {
        for key in kind.allowed.iter().chain(EVERY_KIND) {
            assert!(
                RawTask::KEYS.contains(key),
                "{}: `{key}` is no field of RawTask",
                kind.label
            );
        }
    }
}

#[test]
fn the_base_entries_are_valid() {
    for kind in kinds() {
        let text = scenario(kind.entry);
        if let Err(e) = Scenario::from_toml_str(&text, "<test>") {
            panic!("{}: {e}\n{text}", kind.label);
        }
    }
}

#[test]
fn every_allowed_key_is_read_by_its_builder() {
    for kind in kinds() {
        for key in kind.allowed.iter().chain(EVERY_KIND) {
            let text = scenario(&with_key(kind.entry, key, bad_value(key)));
            let err = Scenario::from_toml_str(&text, "<test>")
                .expect_err(&format!("{}: a bad `{key}` passed: not read?", kind.label));
            assert_eq!(err.kind(), ErrorKind::Invalid, "{}: {err}", kind.label);
            assert!(is_at(err.field(), key), "{}: `{key}`: {err}", kind.label);
        }
    }
}

#[test]
fn every_other_key_is_refused() {
    for kind in kinds() {
        for key in RawTask::KEYS {
            if kind.allowed.contains(key) || EVERY_KIND.contains(key) {
                continue;
            }
            let text = scenario(&with_key(kind.entry, key, good_value(key)));
            let err = Scenario::from_toml_str(&text, "<test>")
                .expect_err(&format!("{}: `{key}` was accepted", kind.label));
            assert_eq!(
                err.field(),
                format!("tasks[1].{key}"),
                "{}: {err}",
                kind.label
            );
            assert!(
                err.problem().contains("does not apply to"),
                "{}: {err}",
                kind.label
            );
        }
    }
}

#[test]
fn every_numeric_key_has_its_range_documented() {
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/scenario-format.md");
    let doc = std::fs::read_to_string(path).unwrap();
    for key in RawTask::KEYS {
        let field = match bad_value(key) {
            "nan" | "[nan, 0.0]" | "[[nan, 0.0], [0.0, 0.0]]" => format!("`tasks[].{key}`"),
            "{ tangential = nan }" => format!("`tasks[].{key}.tangential`"),
            "[[nan, 0.0], [1.0, 0.0], [0.0, 1.0]]" => format!("`tasks[].{key}`"),
            _ => continue,
        };
        assert!(
            doc.lines()
                .any(|l| l.starts_with("| ") && l.contains(&field)),
            "{field} is not in the ranges table of docs/scenario-format.md"
        );
    }
}
