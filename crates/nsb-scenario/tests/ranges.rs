//! The ranges `docs/scenario-format.md` states are the ones the scenario
//! reader applies, which are nsb-core's (`Param::bound`): each documented
//! field set out of range is refused with the core's message, naming the
//! documented parameter and stating exactly the documented range; and every
//! numeric field of the format is documented.

mod common;

use std::collections::BTreeMap;

use nsb_scenario::scenario::Scenario;

/// A valid scenario that gives every numeric field once (velocities twice:
/// an obstacle's and the goal's), each on a line of its own.
const BASE: &str = r#"[simulation]
dt = 0.05
duration = 60.0
goal_tolerance = 0.8
stall_window = 1.0
stall_min_displacement = 0.05

[robot]
model = "unicycle"
start = [0.0, 0.0]
speed_limit = 5.0
heading = 0.0
look_ahead = 1.0
wheel_base = 10.0
max_wheel_speed = 10.0

[robot.lidar]
beams = 8
range_max = 30.0
gap = 1.5

[[tasks]]
kind = "obstacle"
name = "rock"
centre = [20.0, -5.0]
radius = 1.0
velocity = [0.0, 0.1]
d = 2.0
thr = 3.0
activation = "hysteresis"
band = 0.5
gain = 10.0
weight = 1.0
dead_band = 0.1
escape = { tangential = 1.0 }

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
kind = "wall_follow"
obstacle = "rock"
engage = 3.0
speed = 2.0
cone = 0.5

[[tasks]]
kind = "goal"
position = [40.0, -3.0]
velocity = [0.0, 0.2]
max_speed = 5.0
"#;

/// Each documented field: the line of [`BASE`] that gives it, that line
/// with a value out of every range, and the field the error must name.
const CASES: &[(&str, &str, &str, &str)] = &[
    (
        "robot.start",
        "start = [0.0, 0.0]",
        "start = [-2e9, 0.0]",
        "robot.start[0]",
    ),
    (
        "robot.speed_limit",
        "speed_limit = 5.0",
        "speed_limit = -2e9",
        "robot.speed_limit",
    ),
    (
        "robot.heading",
        "heading = 0.0",
        "heading = -2e9",
        "robot.heading",
    ),
    (
        "robot.look_ahead",
        "look_ahead = 1.0",
        "look_ahead = -2e9",
        "robot.look_ahead",
    ),
    (
        "robot.wheel_base",
        "wheel_base = 10.0",
        "wheel_base = -2e9",
        "robot.wheel_base",
    ),
    (
        "robot.max_wheel_speed",
        "max_wheel_speed = 10.0",
        "max_wheel_speed = -2e9",
        "robot.max_wheel_speed",
    ),
    ("simulation.dt", "dt = 0.05", "dt = -2e9", "simulation.dt"),
    (
        "simulation.duration",
        "duration = 60.0",
        "duration = -2e9",
        "simulation.duration",
    ),
    (
        "simulation.goal_tolerance",
        "goal_tolerance = 0.8",
        "goal_tolerance = -2e9",
        "simulation.goal_tolerance",
    ),
    (
        "simulation.stall_window",
        "stall_window = 1.0",
        "stall_window = -2e9",
        "simulation.stall_window",
    ),
    (
        "simulation.stall_min_displacement",
        "stall_min_displacement = 0.05",
        "stall_min_displacement = -2e9",
        "simulation.stall_min_displacement",
    ),
    (
        "tasks[].gain",
        "gain = 10.0",
        "gain = -2e9",
        "tasks[0].gain",
    ),
    (
        "tasks[].weight",
        "weight = 1.0",
        "weight = -2e9",
        "tasks[0].weight",
    ),
    (
        "tasks[].dead_band",
        "dead_band = 0.1",
        "dead_band = -2e9",
        "tasks[0].dead_band",
    ),
    (
        "tasks[].position",
        "position = [40.0, -3.0]",
        "position = [40.0, -2e9]",
        "tasks[4].position[1]",
    ),
    (
        "tasks[].velocity",
        "velocity = [0.0, 0.1]",
        "velocity = [-2e9, 0.1]",
        "tasks[0].velocity[0]",
    ),
    (
        "tasks[].velocity",
        "velocity = [0.0, 0.2]",
        "velocity = [0.0, 2e9]",
        "tasks[4].velocity[1]",
    ),
    (
        "tasks[].max_speed",
        "max_speed = 5.0",
        "max_speed = -2e9",
        "tasks[4].max_speed",
    ),
    (
        "tasks[].centre",
        "centre = [20.0, -5.0]",
        "centre = [2e9, -5.0]",
        "tasks[0].centre[0]",
    ),
    (
        "tasks[].radius",
        "radius = 1.0",
        "radius = -2e9",
        "tasks[0].radius",
    ),
    (
        "tasks[].a",
        "a = [30.0, 10.0]",
        "a = [30.0, 2e9]",
        "tasks[1].a[1]",
    ),
    (
        "tasks[].b",
        "b = [30.0, 20.0]",
        "b = [-2e9, 20.0]",
        "tasks[1].b[0]",
    ),
    (
        "tasks[].vertices",
        "[14.0, 24.0]]",
        "[14.0, -2e9]]",
        "tasks[2].vertices[2][1]",
    ),
    (
        "tasks[].d",
        "d = 2.0\nthr = 3.0\nactivation",
        "d = -2e9\nthr = 3.0\nactivation",
        "tasks[0].d",
    ),
    (
        "tasks[].thr",
        "thr = 3.0\nactivation",
        "thr = -2e9\nactivation",
        "tasks[0].thr",
    ),
    ("tasks[].band", "band = 0.5", "band = -2e9", "tasks[0].band"),
    (
        "tasks[].escape.tangential",
        "tangential = 1.0",
        "tangential = -2e9",
        "tasks[0].escape.tangential",
    ),
    (
        "tasks[].engage",
        "engage = 3.0",
        "engage = -2e9",
        "tasks[3].engage",
    ),
    (
        "tasks[].speed",
        "speed = 2.0",
        "speed = -2e9",
        "tasks[3].speed",
    ),
    ("tasks[].cone", "cone = 0.5", "cone = -2e9", "tasks[3].cone"),
    (
        "robot.lidar.range_max",
        "range_max = 30.0",
        "range_max = -2e9",
        "robot.lidar.range_max",
    ),
    (
        "robot.lidar.gap",
        "gap = 1.5",
        "gap = 2e9",
        "robot.lidar.gap",
    ),
];

/// The documented parameter and range of each field of the doc's ranges table.
fn documented() -> BTreeMap<String, (String, String)> {
    common::documented("## Ranges")
        .into_iter()
        .map(|(field, param, range)| (field, (param, range)))
        .collect()
}

#[test]
fn the_base_scenario_is_valid() {
    Scenario::from_toml_str(BASE, "<base>").unwrap();
}

#[test]
fn every_documented_range_is_the_one_applied() {
    let doc = documented();
    for (field, written, bad, at) in CASES {
        let (param, range) = doc
            .get(*field)
            .unwrap_or_else(|| panic!("`{field}` is not in the doc's ranges table"));
        assert_eq!(
            BASE.matches(written).count(),
            1,
            "`{written}` is not unique in BASE"
        );
        let text = BASE.replace(written, bad);
        let err = Scenario::from_toml_str(&text, "r.toml").unwrap_err();
        assert_eq!(err.field(), *at, "{field}: {err}");
        let value = bad
            .split(['=', '[', ','])
            .map(str::trim)
            .find(|s| s.contains("2e9"))
            .unwrap();
        let number = if value.starts_with('-') {
            "-2000000000"
        } else {
            "2000000000"
        };
        assert_eq!(
            err.problem(),
            format!("`{param}` = {number} is out of range; allowed range: {range}"),
            "{field}"
        );
    }
}

#[test]
fn every_documented_field_is_checked_here() {
    let checked: Vec<&str> = CASES.iter().map(|c| c.0).collect();
    for field in documented().keys() {
        assert!(
            checked.contains(&field.as_str()),
            "`{field}` is documented but not checked by this test"
        );
    }
}
