//! Every `[x, y]` field takes exactly two numbers: a longer or shorter array
//! is refused at the array, naming the field, instead of being cut to two.

use nsb_scenario::scenario::{ErrorKind, Scenario};

/// A valid scenario with every point field: the start, a circle's centre and
/// velocity, a segment's ends, a polygon's vertices, the goal and its velocity.
const BASE: &str = r#"[robot]
start = [0.0, 0.0]

[[tasks]]
kind = "obstacle"
centre = [20.0, -5.0]
velocity = [0.0, 0.1]
d = 2.0
thr = 3.0

[[tasks]]
kind = "obstacle"
shape = "segment"
a = [30.0, 10.0]
b = [30.0, 20.0]
d = 2.0
thr = 3.0

[[tasks]]
kind = "obstacle"
shape = "polygon"
vertices = [[10.0, 20.0], [14.0, 20.0], [14.0, 24.0]]
d = 2.0
thr = 3.0

[[tasks]]
kind = "goal"
position = [40.0, -3.0]
velocity = [0.0, 0.5]
"#;

/// Each point as written in [`BASE`] and its field path.
const POINTS: &[(&str, &str)] = &[
    ("start = [0.0, 0.0]", "robot.start"),
    ("centre = [20.0, -5.0]", "tasks[0].centre"),
    ("velocity = [0.0, 0.1]", "tasks[0].velocity"),
    ("a = [30.0, 10.0]", "tasks[1].a"),
    ("b = [30.0, 20.0]", "tasks[1].b"),
    ("[10.0, 20.0]", "tasks[2].vertices[0]"),
    ("[14.0, 24.0]", "tasks[2].vertices[2]"),
    ("position = [40.0, -3.0]", "tasks[3].position"),
    ("velocity = [0.0, 0.5]", "tasks[3].velocity"),
];

/// The 1-based line and column of byte `offset` of `text`, counted here
/// rather than by the library under test.
fn place(text: &str, offset: usize) -> String {
    let before = &text[..offset];
    let line = before.lines().count() + usize::from(before.ends_with('\n') || before.is_empty());
    let col = offset - before.rfind('\n').map_or(0, |i| i + 1) + 1;
    format!("{line}:{col}")
}

/// `BASE` with the array of `written` replaced by `items`, and where that
/// array starts.
fn with_items(written: &str, items: &str) -> (String, usize) {
    let at = BASE.find(written).unwrap();
    let open = at + written.find('[').unwrap();
    let close = at + written.rfind(']').unwrap();
    let text = format!("{}[{items}]{}", &BASE[..open], &BASE[close + 1..]);
    (text, open)
}

#[test]
fn the_base_scenario_is_valid() {
    Scenario::from_toml_str(BASE, "<base>").unwrap();
}

#[test]
fn three_items_are_refused_at_every_point_field() {
    for extra in ["1.0, 2.0, \"junk\"", "1.0, 2.0, 3.0", "1.0, 2.0, [3.0]"] {
        for (written, field) in POINTS {
            let (text, open) = with_items(written, extra);
            let err = Scenario::from_toml_str(&text, "p.toml").unwrap_err();
            assert_eq!(
                err.to_string(),
                format!(
                    "p.toml:{}: {field}: expected [x, y], 2 numbers, got 3 items",
                    place(&text, open)
                ),
                "{written} with [{extra}]"
            );
            assert_eq!(err.kind(), ErrorKind::Syntax);
        }
    }
}

#[test]
fn fewer_than_two_items_are_refused_at_every_point_field() {
    for (items, got) in [("1.0", "got 1 item"), ("", "got 0 items")] {
        for (written, field) in POINTS {
            let (text, open) = with_items(written, items);
            let err = Scenario::from_toml_str(&text, "p.toml").unwrap_err();
            assert_eq!(
                err.to_string(),
                format!(
                    "p.toml:{}: {field}: expected [x, y], 2 numbers, {got}",
                    place(&text, open)
                ),
            );
        }
    }
}

#[test]
fn a_coordinate_of_the_wrong_type_is_refused_at_the_coordinate() {
    let (text, open) = with_items("position = [40.0, -3.0]", "40.0, \"west\"");
    let err = Scenario::from_toml_str(&text, "p.toml").unwrap_err();
    let at = open + "[40.0, ".len();
    assert_eq!(
        err.to_string(),
        format!(
            "p.toml:{}: tasks[3].position[1]: invalid type: string \"west\", expected f64",
            place(&text, at)
        )
    );
}

#[test]
fn a_point_that_is_not_an_array_is_refused() {
    let text = BASE.replace("start = [0.0, 0.0]", "start = \"origin\"");
    let err = Scenario::from_toml_str(&text, "p.toml").unwrap_err();
    assert_eq!(
        err.to_string(),
        "p.toml:2:9: robot.start: invalid type: string \"origin\", expected [x, y], 2 numbers"
    );
}

#[test]
fn integers_are_coordinates() {
    let text = BASE.replace("position = [40.0, -3.0]", "position = [40, -3]");
    let s = Scenario::from_toml_str(&text, "p.toml").unwrap();
    assert_eq!(s.goal(), [40.0, -3.0]);
}
