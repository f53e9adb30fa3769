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
    refuses_bytes(text.as_bytes(), fragments);
}

/// [`refuses`] for a file of any bytes.
fn refuses_bytes(bytes: &[u8], fragments: &[&str]) {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("bad.toml");
    fs::write(&file, bytes).unwrap();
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
        assert_eq!(stderr.lines().count(), 1, "not one line: {stderr}");
        assert!(!stderr.contains("panicked"), "{stderr}");
        for f in fragments {
            assert!(stderr.contains(f), "missing `{f}` in: {stderr}");
        }
        assert!(!out.exists(), "{sub} wrote output for a bad scenario");
    }
    // The library says the same, with the origin it is given.
    let err = nsb_scenario::scenario::Scenario::from_path(Path::new(&origin)).unwrap_err();
    for f in fragments {
        assert!(
            err.to_string().contains(f),
            "library: missing `{f}` in: {err}"
        );
    }
}

#[test]
fn the_base_scenario_is_valid() {
    nsb_scenario::scenario::Scenario::from_toml_str(BASE, "<base>").unwrap();
}

#[test]
fn negative_time_step() {
    let text = format!("[simulation]\ndt = -0.05\n\n{BASE}");
    refuses(
        &text,
        &["bad.toml:2:6: simulation.dt: `dt` = -0.05 is out of range; allowed range: [1e-9, 1e9]"],
    );
}

#[test]
fn zero_time_step() {
    let text = format!("[simulation]\ndt = 0.0\n\n{BASE}");
    refuses(
        &text,
        &["bad.toml:2:6: simulation.dt: `dt` = 0 is out of range; allowed range: [1e-9, 1e9]"],
    );
}

#[test]
fn d_not_below_thr() {
    refuses(
        &replace("d = 8.0", "d = 10.0"),
        &[
            "bad.toml:8:7: tasks[0].thr: `thr` (10) must be greater than `d` (10): the detection \
             zone must contain the forbidden zone",
        ],
    );
}

#[test]
fn nan_literal() {
    refuses(
        &replace("d = 8.0", "d = nan"),
        &["bad.toml:7:5: tasks[0].d: `d` must be a finite number; allowed range: [1e-9, 1e9]"],
    );
}

#[test]
fn infinite_literal() {
    refuses(
        &replace("centre = [20.0, -5.0]", "centre = [inf, -5.0]"),
        &[
            "bad.toml:6:11: tasks[0].centre[0]: `position` must be a finite number; allowed range: [-1e9, 1e9]",
        ],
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
        &["bad.toml:1:1: tasks: the task list is empty"],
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
            "start = [0.0, 0.0]\nmodel = \"tracked\"",
        ),
        &[
            "bad.toml:3:9: robot.model: unknown robot model `tracked`; expected one of holonomic, unicycle",
        ],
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
        &[
            "bad.toml:8:14: tasks[0].band: activation rule \"hysteresis\" needs `band` (how far \
             beyond `d` it reaches); allowed range: [1e-9, 1e9]",
        ],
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
        &["bad.toml:9:8: tasks[0].gain: `gain` = -10 is out of range; allowed range: [1e-9, 1e9]"],
    );
}

#[test]
fn toml_syntax_error() {
    refuses(
        &format!("{BASE}\nthis is = not toml\n"),
        &["bad.toml:14:6: tasks[1]: key with no value, expected `=`"],
    );
}

#[test]
fn toml_syntax_error_in_a_value() {
    refuses(
        &replace("d = 8.0", "d = 8.0.0"),
        &["bad.toml:7:8: tasks[0].d: invalid float, expected nothing"],
    );
}

#[test]
fn missing_robot_table() {
    refuses(
        &BASE.replace("[robot]\nstart = [0.0, 0.0]\n", ""),
        &["bad.toml:1:1: robot: missing: the [robot] table with start = [x, y] is required"],
    );
}

#[test]
fn point_with_an_extra_item() {
    refuses(
        &replace("start = [0.0, 0.0]", "start = [0.0, 0.0, \"junk\"]"),
        &["bad.toml:2:9: robot.start: expected [x, y], 2 numbers, got 3 items"],
    );
    refuses(
        &replace("position = [40.0, -3.0]", "position = [40.0, -3.0, 1.0]"),
        &["bad.toml:12:12: tasks[1].position: expected [x, y], 2 numbers, got 3 items"],
    );
    refuses(
        &replace(
            "centre = [20.0, -5.0]",
            "shape = \"polygon\"\nvertices = [[18.0, -9.0], [26.0, -9.0, 0.0], [26.0, -1.0]]",
        ),
        &["bad.toml:7:27: tasks[0].vertices[1]: expected [x, y], 2 numbers, got 3 items"],
    );
}

#[test]
fn file_that_is_not_utf8() {
    let mut bytes = BASE.as_bytes().to_vec();
    let at = BASE.find("-5.0").unwrap();
    bytes[at] = 0xff;
    refuses_bytes(
        &bytes,
        &[&format!(
            "bad.toml:6:17: toml: not UTF-8 text (byte 0xff at offset {at}); save the file as UTF-8"
        )],
    );
}

#[cfg(unix)]
#[test]
fn endless_file() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    for sub in ["check", "run"] {
        let mut cmd = Command::cargo_bin("nsb").unwrap();
        cmd.args([sub, "/dev/zero"]);
        if sub == "run" {
            cmd.arg("--out").arg(&out);
        }
        cmd.assert()
            .code(2)
            .stdout(predicate::str::is_empty())
            .stderr(
                "error: /dev/zero: larger than 1048576 bytes, the most a scenario file may have; \
                 is it the right file?\n",
            );
        assert!(!out.exists());
    }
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
            "bad.toml:3:12: simulation.duration: duration / dt = 100000000 steps × (2 tasks + 1) \
             × 3 schemes = 900000000 records, more than the limit of 5000000",
            "--max-records",
        ],
    );
}

#[test]
fn record_limit_flag() {
    let paper = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/paper.toml");
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let nsb = |sub: &str, max: &str| {
        let mut cmd = Command::cargo_bin("nsb").unwrap();
        cmd.arg(sub).arg(&paper).args(["--max-records", max]);
        if sub == "run" {
            cmd.arg("--no-plots").arg("--out").arg(&out);
        }
        cmd.assert()
    };
    // 1200 steps × (2 tasks + 1) × 3 schemes = 10800 records.
    for sub in ["check", "run"] {
        nsb(sub, "10")
            .code(2)
            .stdout(predicate::str::is_empty())
            .stderr(predicate::str::contains(
                "paper.toml:30:12: simulation.duration: duration / dt = 1200 steps × (2 tasks + 1) \
                 × 3 schemes = 10800 records, more than the limit of 10",
            ))
            .stderr(predicate::str::contains("--max-records"));
        assert!(!out.exists(), "{sub} wrote output over the limit");
    }
    nsb("check", "10800").code(0);
    nsb("run", "10800").code(0);
    assert!(out.join("paper-nsb.csv").exists());
}

#[test]
fn record_limit_flag_takes_a_count() {
    Command::cargo_bin("nsb")
        .unwrap()
        .args(["check", "x.toml", "--max-records", "many"])
        .assert()
        .code(2)
        .stderr(predicate::str::contains(
            "invalid value 'many' for '--max-records <N>'",
        ));
}

/// The largest time step and duration allowed: one step of 1e9 s, which
/// overshoots an uncapped goal by 1e9 times its distance.
const HUGE_STEP: &str = "[simulation]\ndt = 1e9\nduration = 1e9\n\n";

#[test]
fn huge_time_step_with_an_uncapped_goal() {
    refuses(
        &format!("{HUGE_STEP}{BASE}"),
        &[
            "bad.toml:2:6: simulation.dt: dt × gain × max(1, weight) = 1000000000 for the goal \
             task `goal` (tasks[1]) must be less than 2 when nothing caps the speed",
        ],
    );
}

#[test]
fn time_step_beyond_its_bound() {
    refuses(
        &format!("[simulation]\ndt = 1e300\nduration = 1e301\n\n{BASE}"),
        &["bad.toml:2:6: simulation.dt: `dt` = 1e300 is out of range; allowed range: [1e-9, 1e9]"],
    );
}

#[test]
fn huge_time_step_with_a_capped_goal_has_a_finite_path_length() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("step.toml");
    let text = format!(
        "{HUGE_STEP}{}",
        replace(
            "position = [40.0, -3.0]",
            "position = [40.0, -3.0]\nmax_speed = 5.0"
        )
    );
    fs::write(&file, text).unwrap();
    let assert = Command::cargo_bin("nsb")
        .unwrap()
        .arg("run")
        .arg(&file)
        .args(["--format", "json", "--no-plots", "--out"])
        .arg(dir.path().join("out"))
        .assert()
        .code(0);
    let json: serde_json::Value = serde_json::from_slice(&assert.get_output().stdout).unwrap();
    let runs = json.as_array().unwrap();
    assert_eq!(runs.len(), 3);
    for run in runs {
        let length = run["path_length"].as_f64();
        assert!(length.is_some_and(f64::is_finite), "{run}");
    }
}

// The paper's future work: unicycles, walls and boxes, remedies, stall detector.

#[test]
fn unicycle_with_zero_look_ahead() {
    refuses(
        &replace(
            "start = [0.0, 0.0]",
            "start = [0.0, 0.0]\nmodel = \"unicycle\"\nlook_ahead = 0.0",
        ),
        &[
            "bad.toml:4:14: robot.look_ahead: `look_ahead` = 0 is out of range; allowed range: [1e-9, 1e9]",
        ],
    );
}

#[test]
fn unicycle_with_negative_look_ahead() {
    refuses(
        &replace(
            "start = [0.0, 0.0]",
            "start = [0.0, 0.0]\nmodel = \"unicycle\"\nlook_ahead = -1.0",
        ),
        &["bad.toml:4:14: robot.look_ahead: `look_ahead` = -1 is out of range"],
    );
}

#[test]
fn unicycle_without_look_ahead() {
    refuses(
        &replace(
            "start = [0.0, 0.0]",
            "start = [0.0, 0.0]\nmodel = \"unicycle\"",
        ),
        &["bad.toml:3:9: robot.look_ahead: missing: the look-ahead distance b"],
    );
}

#[test]
fn unicycle_with_zero_wheel_limit() {
    refuses(
        &replace(
            "start = [0.0, 0.0]",
            "start = [0.0, 0.0]\nmodel = \"unicycle\"\nlook_ahead = 1.0\nmax_wheel_speed = 0.0",
        ),
        &[
            "bad.toml:5:19: robot.max_wheel_speed: `max_wheel_speed` = 0 is out of range; allowed range: [1e-9, 1e9]",
        ],
    );
}

#[test]
fn unicycle_key_on_a_holonomic_robot() {
    refuses(
        &replace(
            "start = [0.0, 0.0]",
            "start = [0.0, 0.0]\nwheel_base = 10.0",
        ),
        &["bad.toml:3:14: robot.wheel_base: `wheel_base` applies only to model = \"unicycle\""],
    );
}

#[test]
fn self_intersecting_polygon() {
    refuses(
        &replace(
            "centre = [20.0, -5.0]",
            "shape = \"polygon\"\nvertices = [[18.0, -9.0], [26.0, -9.0], [18.0, -1.0], [26.0, -1.0]]",
        ),
        &[
            "bad.toml:7:12: tasks[0].vertices: a polygon has edges 1 and 3 that cross or touch: a polygon must be simple (its vertices listed in order around it)",
        ],
    );
}

#[test]
fn polygon_with_two_vertices() {
    refuses(
        &replace(
            "centre = [20.0, -5.0]",
            "shape = \"polygon\"\nvertices = [[18.0, -9.0], [26.0, -9.0]]",
        ),
        &["bad.toml:7:12: tasks[0].vertices: a polygon needs at least 3 vertices, got 2"],
    );
}

#[test]
fn segment_with_coinciding_ends() {
    refuses(
        &replace(
            "centre = [20.0, -5.0]",
            "shape = \"segment\"\na = [20.0, -5.0]\nb = [20.0, -5.0]",
        ),
        &["bad.toml:8:5: tasks[0].b: the segment's ends `a` and `b` coincide"],
    );
}

#[test]
fn circle_key_on_a_segment() {
    refuses(
        &replace(
            "centre = [20.0, -5.0]",
            "shape = \"segment\"\na = [20.0, -9.0]\nb = [20.0, -1.0]\ncentre = [1.0, 1.0]",
        ),
        &[
            "bad.toml:9:10: tasks[0].centre: `centre` does not apply to an obstacle of shape \"segment\"",
        ],
    );
}

#[test]
fn unknown_obstacle_shape() {
    refuses(
        &replace("centre = [20.0, -5.0]", "shape = \"star\""),
        &["bad.toml:6:9: tasks[0].shape: unknown obstacle shape `star`"],
    );
}

#[test]
fn escape_with_negative_speed() {
    refuses(
        &replace("d = 8.0", "d = 8.0\nescape = { tangential = -2.0 }"),
        &[
            "bad.toml:8:25: tasks[0].escape.tangential: `tangential` = -2 is out of range; allowed range: [1e-9, 1e9]",
        ],
    );
}

#[test]
fn escape_of_an_unknown_kind() {
    refuses(
        &replace("d = 8.0", "d = 8.0\nescape = { noise = 1.0 }"),
        &["bad.toml:8:", "tasks[0].escape", "noise"],
    );
}

#[test]
fn wall_follow_of_a_missing_obstacle() {
    refuses(
        &replace(
            "[[tasks]]\nkind = \"goal\"",
            "[[tasks]]\nkind = \"wall_follow\"\nobstacle = \"rock\"\nspeed = 5.0\n\n[[tasks]]\nkind = \"goal\"",
        ),
        &[
            "bad.toml:12:12: tasks[1].obstacle: no obstacle task named `rock` above this task; \
             wall_follow must be listed below (after) the obstacle task it follows",
        ],
    );
}

#[test]
fn wall_follow_of_an_index_out_of_range() {
    refuses(
        &replace(
            "[[tasks]]\nkind = \"goal\"",
            "[[tasks]]\nkind = \"wall_follow\"\nobstacle = 3\nspeed = 5.0\n\n[[tasks]]\nkind = \"goal\"",
        ),
        &[
            "bad.toml:12:12: tasks[1].obstacle: no task with index 3 above this task (indices 0 to 0 are)",
        ],
    );
}

#[test]
fn wall_follow_of_a_goal() {
    let text = BASE.replace(
        "[[tasks]]\nkind = \"goal\"\nposition = [40.0, -3.0]\n",
        "[[tasks]]\nkind = \"goal\"\nposition = [40.0, -3.0]\n\n[[tasks]]\nkind = \"wall_follow\"\nobstacle = \"goal\"\nspeed = 5.0\n",
    );
    refuses(
        &text,
        &[
            "bad.toml:16:12: tasks[2].obstacle: tasks[1] (`goal`) is a task of kind \"goal\", not an obstacle",
        ],
    );
}

#[test]
fn wall_follow_without_speed() {
    refuses(
        &replace(
            "[[tasks]]\nkind = \"goal\"",
            "[[tasks]]\nkind = \"wall_follow\"\nobstacle = 0\n\n[[tasks]]\nkind = \"goal\"",
        ),
        &["bad.toml:10:1: tasks[1].speed: missing: the wall-following speed"],
    );
}

#[test]
fn wall_follow_cone_beyond_a_right_angle() {
    refuses(
        &replace(
            "[[tasks]]\nkind = \"goal\"",
            "[[tasks]]\nkind = \"wall_follow\"\nobstacle = 0\nspeed = 5.0\ncone = 2.0\n\n[[tasks]]\nkind = \"goal\"",
        ),
        &["bad.toml:14:8: tasks[1].cone: `cone` = 2 is out of range; allowed range: (0, π/2] rad"],
    );
}

#[test]
fn negative_stall_window() {
    refuses(
        &format!("[simulation]\nstall_window = -1.0\n\n{BASE}"),
        &[
            "bad.toml:2:16: simulation.stall_window: `stall_window` = -1 is out of range; allowed range: [1e-9, 1e9] s",
        ],
    );
}

#[test]
fn stall_settings_with_the_detector_off() {
    refuses(
        &format!("[simulation]\nstall_detection = false\nstall_window = 2.0\n\n{BASE}"),
        &["bad.toml:3:16: simulation.stall_window: has no effect with stall_detection = false"],
    );
}

#[test]
fn moving_obstacle_with_infinite_velocity() {
    refuses(
        &replace("d = 8.0", "d = 8.0\nvelocity = [inf, 0.0]"),
        &[
            "bad.toml:8:13: tasks[0].velocity[0]: `velocity` must be a finite number; allowed range: [-1e9, 1e9]",
        ],
    );
}
