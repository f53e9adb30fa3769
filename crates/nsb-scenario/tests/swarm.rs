//! Swarm scenarios (`[swarm]`): the robots of lists and layouts, the
//! refusals (placed at the key they name), the documented ranges, and a
//! run that is exactly nsb-swarm's `Swarm::run`.

mod common;

use std::path::Path;

use common::{assert_ranges_applied, documented};
use nsb_core::Scheme;
use nsb_core::sim::Outcome;
use nsb_scenario::scenario::{AnyScenario, ErrorKind, Limits};
use nsb_scenario::swarm::{SwarmScenario, simulate};
use nsb_swarm::Parked;

fn circle_swap() -> SwarmScenario {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/circle-swap.toml");
    match AnyScenario::from_path_with(&path, &Limits::default()).unwrap() {
        AnyScenario::Swarm(s) => *s,
        _ => panic!("circle-swap.toml is a swarm scenario"),
    }
}

/// A valid swarm that gives every numeric field once, each on a line of its own.
const FULL: &str = r#"[swarm]
radius = 0.5
max_speed = 1.0
clearance = 0.3
detection = 0.9
activation = "smooth"
band = 0.2
gain = 4.0
goal_gain = 5.0
goal_tolerance = 0.2
stall_distance = 0.05
model = "unicycle"
look_ahead = 0.05
wheel_base = 0.4
max_wheel_speed = 1.5

[[swarm.robots]]
start = [30.0, 0.0]
goal = [40.0, 0.0]
radius = 0.6
max_speed = 1.2

[[swarm.circle]]
n = 6
radius = 5.0
centre = [100.0, 0.0]

[[swarm.tiled]]
copies = 2
n = 4
radius = 3.0
spacing = 20.0

[simulation]
dt = 0.1
duration = 5.0
"#;

#[test]
fn robots_come_from_the_list_then_each_circle_then_each_tiling() {
    let s = SwarmScenario::from_toml_str(FULL, "f.toml").unwrap();
    assert_eq!(s.robots(), 1 + 6 + 8);
    assert_eq!(s.starts()[0], [30.0, 0.0]);
    assert_eq!((s.radii()[0], s.max_speeds()[0]), (0.6, 1.2));
    assert_eq!(s.starts()[1], [105.0, 0.0]);
    assert_eq!((s.radii()[1], s.max_speeds()[1]), (0.5, 1.0));
    let g = s.goals()[1];
    assert!((g[0] - 95.0).abs() < 1e-12 && g[1].abs() < 1e-12);
    // The second copy of the tiling is `spacing` along x.
    assert_eq!(s.starts()[7], [3.0, 0.0]);
    assert_eq!(s.starts()[11], [23.0, 0.0]);
    assert_eq!(s.max_steps(), 50);
    assert_eq!(s.name, "f");
}

/// Tiled copies far apart run as their first copy does: robot k of every
/// copy gets robot k's share of the speed jitter, so after the same steps
/// each has moved as its twin in copy 0 (to rounding: the copies' offsets
/// are not exact in binary).
#[test]
fn every_tiled_copy_runs_as_the_first_one() {
    let text = r#"[swarm]
radius = 0.5
max_speed = 1.0
jitter = 0.5

[[swarm.robots]]
start = [-40.0, 0.0]
goal = [-30.0, 0.0]

[[swarm.tiled]]
copies = 3
n = 8
radius = 6.0
spacing = 50.0

[simulation]
dt = 0.1
duration = 3.0
"#;
    let s = SwarmScenario::from_toml_str(text, "tiled.toml").unwrap();
    let mut swarm = s.swarm(Scheme::Nsb);
    swarm.run(s.max_steps());
    let moved: Vec<[f64; 2]> = (0..s.robots())
        .map(|i| {
            let (p, q) = (swarm.positions()[i], s.starts()[i]);
            [p[0] - q[0], p[1] - q[1]]
        })
        .collect();
    let (first, n) = (1, 8);
    for copy in 1..3 {
        for k in 0..n {
            let (a, b) = (moved[first + k], moved[first + copy * n + k]);
            assert!(
                (a[0] - b[0]).abs() < 1e-9 && (a[1] - b[1]).abs() < 1e-9,
                "copy {copy}, robot {k}: moved {b:?}, copy 0 moved {a:?}"
            );
        }
    }
    // The robots within a copy still differ in speed (the jitter acts).
    let length = |v: [f64; 2]| v[0].hypot(v[1]);
    let (slowest, fastest) = moved[first..first + n]
        .iter()
        .map(|&v| length(v))
        .fold((f64::INFINITY, 0.0f64), |(lo, hi), l| {
            (lo.min(l), hi.max(l))
        });
    assert!(fastest - slowest > 0.05, "{slowest} .. {fastest}");
}

#[test]
fn the_shipped_circle_swap_is_a_swarm_every_robot_of_which_arrives_under_nsb() {
    let s = circle_swap();
    assert_eq!(s.robots(), 24);
    let run = simulate(&s, Scheme::Nsb);
    assert!(run.robots.iter().all(|r| r.outcome == Outcome::Reached));
    assert_eq!(run.report.contacts.pair_steps, 0);
    assert_eq!(run.summary.outcome, "reached");
    assert_eq!(run.summary.makespan, run.report.makespan);
    // Every robot's arrival is within the run and the last one is the makespan.
    let last = run.robots.iter().filter_map(|r| r.arrival_step).max();
    assert_eq!(last, run.report.makespan);
    // The kept states: the start, every record_every-th step, the last.
    assert_eq!(run.frames[0], 0);
    assert_eq!(*run.frames.last().unwrap(), run.report.steps);
    assert!(
        run.frames
            .windows(2)
            .all(|w| w[1] - w[0] <= s.record_every())
    );
}

#[test]
fn a_run_is_the_engines_run_bit_for_bit() {
    let s = circle_swap();
    for scheme in [Scheme::Lcs, Scheme::Nsb] {
        let run = simulate(&s, scheme);
        let mut swarm = s.swarm(scheme);
        let report = swarm.run(s.max_steps());
        assert_eq!(report, run.report, "{scheme}");
        for (i, r) in run.robots.iter().enumerate() {
            assert_eq!(
                r.final_position.map(f64::to_bits),
                swarm.positions()[i].map(f64::to_bits)
            );
            assert_eq!(r.outcome, swarm.outcomes()[i]);
        }
        assert_eq!(run.positions.last().unwrap(), &swarm.positions().to_vec());
    }
}

#[test]
fn the_documented_example_is_valid() {
    let doc = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/scenario-format.md"),
    )
    .unwrap();
    let section = doc.split("\n## Swarms\n").nth(1).unwrap();
    let example = section
        .split("```toml\n")
        .nth(1)
        .unwrap()
        .split("```")
        .next()
        .unwrap();
    let s = SwarmScenario::from_toml_str(example, "e.toml").unwrap();
    assert_eq!(s.robots(), 25);
}

/// The error of `text` as `line:col: field: problem`.
fn refusal(text: &str) -> String {
    let err = SwarmScenario::from_toml_str(text, "s.toml").unwrap_err();
    assert_eq!(err.kind(), ErrorKind::Invalid, "{err}");
    err.to_string().trim_start_matches("s.toml:").to_owned()
}

const BASE: &str =
    "[swarm]\nradius = 0.5\nmax_speed = 1.0\n\n[[swarm.circle]]\nn = 8\nradius = 6.0\n";

/// [`BASE`] with `line` in `[swarm]`, at line 4.
fn with(line: &str) -> String {
    BASE.replacen("\n\n", &format!("\n{line}\n"), 1)
}

#[test]
fn refusals_name_the_key_and_place() {
    let cases = [
        // Nothing but the table: no robot.
        ("[swarm]\nradius = 0.5\n", "1:1: swarm: no robots"),
        // A layout needs the swarm-wide radius.
        (
            "[swarm]\nmax_speed = 1.0\n[[swarm.circle]]\nn = 8\nradius = 6.0\n",
            "3:1: swarm.radius: missing",
        ),
        (
            &BASE.replace("n = 8", "n = 0"),
            "6:5: swarm.circle[0].n: 0 is out of range; allowed range: [1, 10000]",
        ),
        (
            &BASE.replace("n = 8", "n = 20000"),
            "6:5: swarm.circle[0].n: 20000 is out of range",
        ),
        // Eight robots of radius 0.5 on a circle of radius 1 overlap.
        (
            &BASE.replace("radius = 6.0", "radius = 1.0"),
            "5:1: swarm.circle[0]: robots",
        ),
        (
            &format!("{BASE}[[swarm.robots]]\nstart = [0.0, 0.0]\ngoal = [6.0, 0.0]\n"),
            "5:1: swarm.circle[0]: robots 0 and 5 goal",
        ),
        (
            &format!("{BASE}[[obstacles]]\ncentre = [6.0, 0.0]\nradius = 1.0\n"),
            "5:1: swarm.circle[0]: robot 0 starts on obstacles[0]",
        ),
        (
            &with("gain = 30.0"),
            "4:8: swarm.gain: `gain` = 30 is out of range; it must be at most 1/dt (gain·dt ≤ 1) for the damper rule",
        ),
        (
            &with("clearance = 1.0\ndetection = 0.5"),
            "5:13: swarm.detection:",
        ),
        (
            &with("jitter = 2.0"),
            "4:10: swarm.jitter: `jitter` = 2 is out of range; it must be in [0, 1]",
        ),
        (
            &with("neighbours = 12"),
            "4:14: swarm.neighbours: 12 is out of range; allowed range: [0, 11]",
        ),
        (
            &with("look_ahead = 0.1"),
            "4:14: swarm.look_ahead: is for model = \"unicycle\" only",
        ),
        (
            &with("model = \"unicycle\""),
            "4:9: swarm.look_ahead: missing",
        ),
        (
            &with("model = \"wheels\""),
            "4:9: swarm.model: unknown robot model `wheels`",
        ),
        (&with("band = 0.1"), "4:8: swarm.band:"),
        (
            &with("parked = \"stop\""),
            "4:10: swarm.parked: unknown parked mode `stop`; expected one of yield, hold",
        ),
        (
            &format!("{BASE}[[tasks]]\nkind = \"goal\"\n"),
            "8:1: tasks: a swarm scenario gives no [[tasks]]",
        ),
        (
            &format!("[robot]\nstart = [0.0, 0.0]\n{BASE}"),
            "1:1: robot: a swarm scenario gives its robots in [swarm]",
        ),
        (
            &format!(
                "{BASE}[[obstacles]]\nshape = \"segment\"\na = [0.0, 0.0]\nb = [1.0, 0.0]\ncentre = [1.0, 0.0]\n"
            ),
            "12:10: obstacles[0].centre: not a key of a shape \"segment\"",
        ),
        (
            &format!("{BASE}[simulation]\ndt = 0.001\nduration = 1e6\n"),
            "10:12: simulation.duration:",
        ),
    ];
    for (text, expected) in cases {
        let got = refusal(text);
        assert!(
            got.starts_with(expected),
            "expected `{expected}…`, got `{got}`"
        );
    }
}

#[test]
fn an_obstacle_shape_is_refused_as_an_obstacle_task_refuses_it() {
    let one_robot = "[robot]\nstart = [0.0, 0.0]\n\n[[tasks]]\nkind = \"goal\"\n\
                     position = [10.0, 0.0]\n\n[[tasks]]\nkind = \"obstacle\"\nd = 1.0\nthr = 2.0\n";
    let cases = [
        (
            "shape = \"polygon\"\nvertices = [[0.0, 5.0], [1.0, 5.0]]\n",
            "vertices",
            "a polygon needs at least 3 vertices, got 2",
        ),
        (
            "shape = \"segment\"\na = [1.0, 5.0]\nb = [1.0, 5.0]\n",
            "b",
            "coincide",
        ),
        (
            "shape = \"polyline\"\n",
            "vertices",
            "missing: the polyline's vertices",
        ),
        (
            "radius = 1.0\n",
            "centre",
            "missing: the obstacle centre [x, y]",
        ),
        ("shape = \"star\"\n", "shape", "star"),
        (
            "shape = \"segment\"\na = [0.0, 5.0]\nb = [1.0, 5.0]\nradius = -1.0\n",
            "radius",
            "out of range",
        ),
    ];
    for (shape, key, says) in cases {
        let task = nsb_scenario::scenario::Scenario::from_toml_str(
            &format!("{one_robot}{shape}"),
            "t.toml",
        )
        .unwrap_err();
        let swarm =
            SwarmScenario::from_toml_str(&format!("{BASE}[[obstacles]]\n{shape}"), "s.toml")
                .unwrap_err();
        assert_eq!(task.field(), format!("tasks[1].{key}"), "{task}");
        assert_eq!(swarm.field(), format!("obstacles[0].{key}"), "{swarm}");
        assert!(task.problem().contains(says), "{task}");
        assert_eq!(swarm.problem(), task.problem());
    }
}

#[test]
fn a_shape_other_than_a_circle_is_inflated_by_its_radius() {
    let wall = "[[obstacles]]\nshape = \"segment\"\na = [-20.0, 20.0]\nb = [20.0, 20.0]\n";
    let thin = SwarmScenario::from_toml_str(&format!("{BASE}{wall}"), "s.toml").unwrap();
    let thick =
        SwarmScenario::from_toml_str(&format!("{BASE}{wall}radius = 1.5\n"), "s.toml").unwrap();
    let p = nsb_core::nalgebra::Vector2::new(0.0, 25.0);
    let gap = |s: &SwarmScenario| s.obstacles()[0].shape.nearest(&p).clearance;
    assert_eq!(gap(&thin), 5.0);
    assert_eq!(gap(&thick), 3.5);
}

/// `parked` reaches the engine's options: "yield" by default, "hold" when
/// given; every name the refusal lists is one it takes.
#[test]
fn parked_reaches_the_engine() {
    let parked = |text: &str| {
        SwarmScenario::from_toml_str(text, "p.toml")
            .unwrap()
            .options(Scheme::Nsb)
            .parked
    };
    assert_eq!(parked(BASE), Parked::Yield);
    assert_eq!(parked(&with("parked = \"hold\"")), Parked::Hold);
    assert_eq!(parked(&with("parked = \"yield\"")), Parked::Yield);
    let listed = refusal(&with("parked = \"Hold\""));
    let names = listed.rsplit("expected one of ").next().unwrap();
    for name in names.split(", ") {
        assert!(name.parse::<Parked>().is_ok(), "{listed}");
    }
    assert_eq!(names.split(", ").count(), 2, "{listed}");
}

/// Robot 0 parked on its goal at the origin, robot 1 driving through it:
/// how far robot 0 gets from its goal while robot 1 passes, under the
/// file's `parked` line.
fn farthest_a_parked_robot_goes(parked: &str) -> f64 {
    let text = format!(
        "[swarm]\nradius = 0.5\nmax_speed = 1.0\n{parked}\n\n\
         [[swarm.robots]]\nstart = [0.0, 0.0]\ngoal = [0.0, 0.0]\n\n\
         [[swarm.robots]]\nstart = [-10.0, 0.0]\ngoal = [10.0, 0.0]\n\n\
         [simulation]\ndt = 0.1\nduration = 60.0\n"
    );
    let s = SwarmScenario::from_toml_str(&text, "pass.toml").unwrap();
    let mut swarm = s.swarm(Scheme::Nsb);
    let mut farthest = 0.0f64;
    while swarm.step() && swarm.steps() < s.max_steps() {
        let [x, y] = swarm.positions()[0];
        farthest = farthest.max(x.hypot(y));
    }
    assert_eq!(swarm.outcomes(), [Outcome::Reached; 2], "{parked}");
    farthest
}

#[test]
fn a_held_robot_stays_put_and_a_yielding_one_gives_way() {
    assert_eq!(farthest_a_parked_robot_goes("parked = \"hold\""), 0.0);
    // More than its goal tolerance (one step of travel, 0.1).
    assert!(farthest_a_parked_robot_goes("parked = \"yield\"") > 0.3);
    assert!(farthest_a_parked_robot_goes("") > 0.3);
}

#[test]
fn unknown_keys_are_syntax_errors_at_their_line() {
    let err = SwarmScenario::from_toml_str(&with("radus = 1.0"), "s.toml").unwrap_err();
    assert_eq!(err.kind(), ErrorKind::Syntax);
    assert_eq!(err.position().map(|p| p.0), Some(4));
}

#[test]
fn every_documented_swarm_range_is_the_one_applied() {
    SwarmScenario::from_toml_str(FULL, "r.toml").unwrap();
    // The line of FULL giving each field, that line out of range, and the
    // field the error must name.
    let cases = [
        (
            "swarm.radius",
            "radius = 0.5",
            "radius = -2e9",
            "swarm.radius",
        ),
        (
            "swarm.robots[].radius",
            "radius = 0.6",
            "radius = -2e9",
            "swarm.robots[0].radius",
        ),
        (
            "swarm.max_speed",
            "max_speed = 1.0",
            "max_speed = -2e9",
            "swarm.max_speed",
        ),
        (
            "swarm.robots[].max_speed",
            "max_speed = 1.2",
            "max_speed = -2e9",
            "swarm.robots[0].max_speed",
        ),
        (
            "swarm.robots[].start",
            "start = [30.0, 0.0]",
            "start = [-2e9, 0.0]",
            "swarm.robots[0].start[0]",
        ),
        (
            "swarm.robots[].goal",
            "goal = [40.0, 0.0]",
            "goal = [40.0, -2e9]",
            "swarm.robots[0].goal[1]",
        ),
        (
            "swarm.circle[].radius",
            "radius = 5.0",
            "radius = -2e9",
            "swarm.circle[0].radius",
        ),
        (
            "swarm.tiled[].radius",
            "radius = 3.0",
            "radius = -2e9",
            "swarm.tiled[0].radius",
        ),
        (
            "swarm.tiled[].spacing",
            "spacing = 20.0",
            "spacing = -2e9",
            "swarm.tiled[0].spacing",
        ),
        (
            "swarm.circle[].centre",
            "centre = [100.0, 0.0]",
            "centre = [-2e9, 0.0]",
            "swarm.circle[0].centre[0]",
        ),
        (
            "swarm.clearance",
            "clearance = 0.3",
            "clearance = -2e9",
            "swarm.clearance",
        ),
        (
            "swarm.detection",
            "detection = 0.9",
            "detection = -2e9",
            "swarm.detection",
        ),
        ("swarm.band", "band = 0.2", "band = -2e9", "swarm.band"),
        ("swarm.gain", "\ngain = 4.0", "\ngain = -2e9", "swarm.gain"),
        (
            "swarm.goal_gain",
            "goal_gain = 5.0",
            "goal_gain = -2e9",
            "swarm.goal_gain",
        ),
        (
            "swarm.goal_tolerance",
            "goal_tolerance = 0.2",
            "goal_tolerance = -2e9",
            "swarm.goal_tolerance",
        ),
        (
            "swarm.stall_distance",
            "stall_distance = 0.05",
            "stall_distance = -2e9",
            "swarm.stall_distance",
        ),
        (
            "swarm.look_ahead",
            "look_ahead = 0.05",
            "look_ahead = -2e9",
            "swarm.look_ahead",
        ),
        (
            "swarm.wheel_base",
            "wheel_base = 0.4",
            "wheel_base = -2e9",
            "swarm.wheel_base",
        ),
        (
            "swarm.max_wheel_speed",
            "max_wheel_speed = 1.5",
            "max_wheel_speed = -2e9",
            "swarm.max_wheel_speed",
        ),
    ];
    assert_ranges_applied(&documented("### Swarm ranges"), &cases, FULL, |text| {
        SwarmScenario::from_toml_str(text, "r.toml").unwrap_err()
    });
}

#[test]
fn a_long_outline_goes_to_the_engine_in_pieces_and_stays_whole_for_plots() {
    // A 20-gon of radius 2 around (30, 30): more vertices than the engine's capacity.
    let ring: Vec<String> = (0..20)
        .map(|k| {
            let a = k as f64 * std::f64::consts::TAU / 20.0;
            format!("[{:?}, {:?}]", 30.0 + 2.0 * a.cos(), 30.0 + 2.0 * a.sin())
        })
        .collect();
    let text = format!(
        "{BASE}[[obstacles]]\nshape = \"polygon\"\nvertices = [{}]\n",
        ring.join(", ")
    );
    let s = SwarmScenario::from_toml_str(&text, "s.toml").unwrap();
    assert!(s.options(Scheme::Nsb).obstacles.len() > 1);
    let plotted = s.obstacles();
    assert_eq!(plotted.len(), 1);
    assert_eq!(plotted[0].shape.outline().len(), 20);
    assert_eq!(plotted[0].d, s.clearance());
    // A robot inside it is refused, whole or in pieces.
    let inside = format!("{text}[[swarm.robots]]\nstart = [30.0, 30.0]\ngoal = [40.0, 40.0]\n");
    let err = SwarmScenario::from_toml_str(&inside, "s.toml").unwrap_err();
    assert!(
        err.to_string().contains("robot 0 starts on obstacles[0]"),
        "{err}"
    );
}
