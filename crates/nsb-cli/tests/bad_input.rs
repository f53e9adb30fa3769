//! Every kind of bad input: a clear message naming file, line:column, field
//! and problem, exit code 2, no panic, and no output file at all.

use std::fs;
use std::path::Path;

use assert_cmd::Command;
use predicates::prelude::*;

/// A valid scenario to break in one place.
const BASE: &str = r#"[robot]
start = [0.0, 0.0]

[[tasks]]
kind = "obstacle"
centre = [20.0, -5.0]
d = 8.0
thr = 10.0

[[tasks]]
kind = "goal"
position = [40.0, -3.0]
"#;

fn replace(from: &str, to: &str) -> String {
    assert!(BASE.contains(from), "{from}");
    BASE.replacen(from, to, 1)
}

/// Runs `nsb run` and `nsb check` on `text` and checks the message holds
/// every fragment (the file name is prepended as `bad.toml`).
fn refuses(text: &str, fragments: &[&str]) {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("bad.toml");
    fs::write(&file, text).unwrap();
    let out = dir.path().join("out");
    let origin = file.display().to_string();
    for sub in ["run", "check"] {
        let mut cmd = Command::cargo_bin("nsb").unwrap();
        cmd.current_dir(dir.path()).arg(sub).arg("bad.toml");
        if sub == "run" {
            cmd.arg("--out").arg(&out);
        }
        let assert = cmd.assert().code(2).stdout(predicate::str::is_empty());
        let stderr = String::from_utf8(assert.get_output().stderr.clone()).unwrap();
        assert!(stderr.starts_with("error: bad.toml"), "{stderr}");
        assert!(!stderr.contains("panicked"), "{stderr}");
        for f in fragments {
            assert!(stderr.contains(f), "missing `{f}` in: {stderr}");
        }
        assert!(!out.exists(), "{sub} wrote output for a bad scenario");
    }
    // The library says the same, with the origin it is given.
    let err = nsb_cli::scenario::Scenario::from_path(Path::new(&origin)).unwrap_err();
    for f in fragments {
        assert!(
            err.to_string().contains(f),
            "library: missing `{f}` in: {err}"
        );
    }
}

#[test]
fn the_base_scenario_is_valid() {
    nsb_cli::scenario::Scenario::from_toml_str(BASE, "<base>").unwrap();
}

#[test]
fn negative_time_step() {
    let text = format!("[simulation]\ndt = -0.05\n\n{BASE}");
    refuses(
        &text,
        &["bad.toml:2:6: simulation.dt: -0.05 is out of range; allowed range: (0, ∞)"],
    );
}

#[test]
fn zero_time_step() {
    let text = format!("[simulation]\ndt = 0.0\n\n{BASE}");
    refuses(
        &text,
        &["bad.toml:2:6: simulation.dt: 0 is out of range; allowed range: (0, ∞)"],
    );
}

#[test]
fn d_not_below_thr() {
    refuses(
        &replace("d = 8.0", "d = 10.0"),
        &[
            "bad.toml:8:7: tasks[0].thr: thr = 10 must be greater than d = 10",
            "allowed range: (10, ∞)",
        ],
    );
}

#[test]
fn nan_literal() {
    refuses(
        &replace("d = 8.0", "d = nan"),
        &["bad.toml:7:5: tasks[0].d: must be a finite number, got NaN; allowed range: (0, ∞)"],
    );
}

#[test]
fn infinite_literal() {
    refuses(
        &replace("centre = [20.0, -5.0]", "centre = [inf, -5.0]"),
        &["bad.toml:6:11: tasks[0].centre[0]: must be a finite number, got inf"],
    );
}

#[test]
fn goal_inside_an_obstacle() {
    refuses(
        &replace("position = [40.0, -3.0]", "position = [21.0, -5.0]"),
        &[
            "bad.toml:12:12: tasks[1].position:",
            "the goal lies inside the forbidden zone of obstacle `obstacle1`",
            "less than d = 8",
        ],
    );
}

#[test]
fn empty_task_list() {
    refuses(
        "tasks = []\n\n[robot]\nstart = [0.0, 0.0]\n",
        &["bad.toml:1:9: tasks: the task list is empty"],
    );
}

#[test]
fn missing_task_list() {
    refuses(
        "[robot]\nstart = [0.0, 0.0]\n",
        &["bad.toml: tasks: the task list is empty"],
    );
}

#[test]
fn no_goal_task() {
    let text = BASE.split("\n[[tasks]]\nkind = \"goal\"").next().unwrap();
    refuses(
        text,
        &["tasks: no task of kind \"goal\"; exactly one goal task is required"],
    );
}

#[test]
fn unknown_key() {
    refuses(
        &replace("d = 8.0", "d = 8.0\nradus = 1.0"),
        &["bad.toml:8:1: tasks[0].radus: unknown field `radus`, expected one of"],
    );
}

#[test]
fn unknown_table() {
    refuses(
        &format!("[robots]\nstart = [0.0, 0.0]\n\n{BASE}"),
        &["bad.toml:1:2: robots: unknown field `robots`"],
    );
}

#[test]
fn key_of_the_other_task_kind() {
    refuses(
        &replace(
            "position = [40.0, -3.0]",
            "position = [40.0, -3.0]\nthr = 3.0",
        ),
        &["bad.toml:13:7: tasks[1].thr: `thr` does not apply to a task of kind \"goal\""],
    );
}

#[test]
fn wrong_type() {
    refuses(
        &replace("d = 8.0", "d = \"eight\""),
        &["bad.toml:7:5: tasks[0].d: invalid type: string \"eight\", expected f64"],
    );
}

#[test]
fn wrong_array_length() {
    refuses(
        &replace("start = [0.0, 0.0]", "start = [0.0]"),
        &["bad.toml:2:9: robot.start:"],
    );
}

#[test]
fn unknown_scheme() {
    refuses(
        &format!("[scenario]\nschemes = [\"nsb\", \"potential\"]\n\n{BASE}"),
        &[
            "bad.toml:2:19: scenario.schemes[1]: unknown scheme `potential`; expected one of lcs, msc, nsb, nsb-strict",
        ],
    );
}

#[test]
fn unknown_scheme_on_the_command_line() {
    Command::cargo_bin("nsb")
        .unwrap()
        .args(["run", "x.toml", "--scheme", "potential"])
        .assert()
        .code(2)
        .stderr(predicate::str::contains(
            "invalid value 'potential' for '--scheme <SCHEME>'",
        ));
}

#[test]
fn unknown_robot_model() {
    refuses(
        &replace(
            "start = [0.0, 0.0]",
            "start = [0.0, 0.0]\nmodel = \"unicycle\"",
        ),
        &["bad.toml:3:9: robot.model: unknown robot model `unicycle`; expected `holonomic`"],
    );
}

#[test]
fn unknown_activation_rule() {
    refuses(
        &replace("d = 8.0", "d = 8.0\nactivation = \"sometimes\""),
        &[
            "tasks[0].activation: unknown activation rule `sometimes`; expected one of always, inside, geometric, hysteresis, smooth",
        ],
    );
}

#[test]
fn hysteresis_without_band() {
    refuses(
        &replace("d = 8.0", "d = 8.0\nactivation = \"hysteresis\""),
        &["bad.toml:8:14: tasks[0].band: missing: activation \"hysteresis\" needs `band`"],
    );
}

#[test]
fn too_many_tasks() {
    let mut text = String::from("[robot]\nstart = [0.0, 0.0]\n");
    for i in 0..70 {
        text.push_str(&format!(
            "[[tasks]]\nkind = \"obstacle\"\ncentre = [{}.0, 50.0]\nd = 1.0\nthr = 2.0\n",
            5 * i
        ));
    }
    text.push_str("[[tasks]]\nkind = \"goal\"\nposition = [40.0, -3.0]\n");
    refuses(
        &text,
        &["tasks: too many tasks: 71 given, at most 64 allowed"],
    );
}

#[test]
fn negative_gain() {
    refuses(
        &replace("thr = 10.0", "thr = 10.0\ngain = -10.0"),
        &["bad.toml:9:8: tasks[0].gain: -10 is out of range; allowed range: (0, ∞)"],
    );
}

#[test]
fn toml_syntax_error() {
    refuses(
        &format!("{BASE}\nthis is = not toml\n"),
        &["bad.toml:14:6:"],
    );
}

#[test]
fn missing_file() {
    Command::cargo_bin("nsb")
        .unwrap()
        .args(["check", "does-not-exist.toml"])
        .assert()
        .code(2)
        .stderr(predicate::str::contains(
            "error: does-not-exist.toml: cannot read the scenario file:",
        ));
}

#[test]
fn run_too_long_to_record() {
    let text = format!("[simulation]\ndt = 1e-6\nduration = 100.0\n\n{BASE}");
    refuses(
        &text,
        &[
            "bad.toml:3:12: simulation.duration: duration / dt = 100000000 steps for 2 tasks",
            "more than the 20000000 allowed",
        ],
    );
}
