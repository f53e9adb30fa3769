//! Every refusal prints `file:line:col: field: problem` on one line: TOML
//! syntax errors name the key (or table) they are in, and a missing table
//! points at the start of the file.

use nsb_scenario::scenario::{ErrorKind, Scenario};

const GOAL: &str = "[[tasks]]\nkind = \"goal\"\nposition = [40.0, -3.0]\n";

fn message(text: &str) -> String {
    Scenario::from_toml_str(text, "m.toml")
        .unwrap_err()
        .to_string()
}

/// `file:line:col: field: problem`, one line, with a field of key characters.
fn well_formed(message: &str) -> bool {
    let Some(rest) = message.strip_prefix("m.toml:") else {
        return false;
    };
    let mut parts = rest.splitn(4, ':');
    let (Some(line), Some(col), Some(field), Some(problem)) =
        (parts.next(), parts.next(), parts.next(), parts.next())
    else {
        return false;
    };
    let number = |s: &str| !s.is_empty() && s.chars().all(|c| c.is_ascii_digit());
    let field = field.trim_start();
    number(line)
        && number(col)
        && !field.is_empty()
        && field
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || "_-.[]".contains(c))
        && problem.starts_with(' ')
        && problem.len() > 1
        && !message.contains('\n')
}

#[test]
fn a_missing_robot_table_points_at_the_start_of_the_file() {
    assert_eq!(
        message(GOAL),
        "m.toml:1:1: robot: missing: the [robot] table with start = [x, y] is required"
    );
    assert_eq!(
        message(""),
        "m.toml:1:1: robot: missing: the [robot] table with start = [x, y] is required"
    );
}

#[test]
fn a_missing_task_list_points_at_the_start_of_the_file() {
    assert_eq!(
        message("[robot]\nstart = [0.0, 0.0]\n"),
        "m.toml:1:1: tasks: the task list is empty; give at least one [[tasks]] entry of kind \"goal\""
    );
}

#[test]
fn syntax_errors_name_the_key_or_table_they_are_in() {
    let cases = [
        (
            "[robot]\nstart = [0.0, 0.0]\nthis is = not toml\n",
            "m.toml:3:6: robot: key with no value, expected `=`",
        ),
        (
            "x = \n",
            "m.toml:1:5: x: string values must be quoted, expected literal string",
        ),
        (
            "[robot\nstart = [0, 0]\n",
            "m.toml:1:7: robot: unclosed table, expected `]`",
        ),
        (
            "[robot]\nstart = [0.0, 0.0]\nstart = [1.0, 1.0]\n",
            "m.toml:3:1: robot.start: duplicate key",
        ),
        (
            "[robot]\nstart = [0.0, 0.0]\n[robot]\n",
            "m.toml:3:2: robot: duplicate key",
        ),
        (
            "[scenario]\nname = \"unterminated\n",
            "m.toml:2:21: scenario.name: invalid basic string, expected `\"`",
        ),
        (
            "[robot]\nstart = [0.0, 0.0]\n[[tasks]]\nkind = \"goal\"\n[[tasks]]\nd = = 1\n",
            "m.toml:6:5: tasks[1].d: extra `=`, expected nothing",
        ),
    ];
    for (text, expected) in cases {
        assert_eq!(message(text), expected, "{text:?}");
        let err = Scenario::from_toml_str(text, "m.toml").unwrap_err();
        assert_eq!(err.kind(), ErrorKind::Syntax);
    }
}

#[test]
fn a_syntax_error_outside_any_key_is_a_toml_error() {
    let m = message("= 1\n");
    assert!(m.starts_with("m.toml:1:1: toml: "), "{m}");
}

#[test]
fn every_refusal_is_one_well_formed_line() {
    let base = format!("[robot]\nstart = [0.0, 0.0]\n\n{GOAL}");
    let cases = [
        String::new(),
        "[robot\n".into(),
        "[[tasks]\n".into(),
        "a = [1, \n".into(),
        "a = \"\"\"\nnever closed\n".into(),
        "a = 1979-05-27T07:32:00Zjunk\n".into(),
        "= 1\n".into(),
        "a.b = 1\na = 2\n".into(),
        base.replace("start = [0.0, 0.0]", "start = [0.0, 0.0, 0.0]"),
        base.replace("start = [0.0, 0.0]", "start = true"),
        base.replace("kind = \"goal\"", "kind = 3"),
        base.replace("kind = \"goal\"", "kind = \"goal\"\nradus = 1.0"),
        base.replace("[robot]", "[robots]"),
        base.replace("[[tasks]]", "[tasks]"),
        format!("{base}[simulation]\ndt = \"fast\"\n"),
        format!("{base}[simulation]\ndt = -1.0\n"),
        format!("{base}junk"),
    ];
    for text in &cases {
        let m = message(text);
        assert!(well_formed(&m), "{text:?} gave: {m:?}");
    }
}
