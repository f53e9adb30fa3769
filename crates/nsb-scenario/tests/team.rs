//! Team scenarios: what the `[team]` format refuses and how it says so
//! (`file:line:col: field: problem`, in the core's words where the core
//! owns the check), the documented team ranges, every team size, and the
//! run of `scenarios/formation.toml` (NSB arrives, keeps its clearance and
//! regains the shape; MSC cuts into the forbidden zones; LCS gets stuck),
//! with its trace checked against its own positions.

mod common;

use std::path::Path;

use common::{assert_ranges_applied, documented};
use nsb_core::Scheme;
use nsb_scenario::scenario::{AnyScenario, ErrorKind, Limits};
use nsb_scenario::team::{MAX_ROBOTS, MIN_ROBOTS, TeamScenario, simulate};

/// A valid team: four robots in a square, an obstacle, keep-apart, a
/// formation and the barycenter, each key on a line of its own.
const BASE: &str = r#"[team]
starts = [[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]]
radius = 0.5

[[tasks]]
kind = "obstacle"
name = "rock"
centre = [30.0, 2.0]
radius = 3.0
d = 2.0
thr = 4.0

[[tasks]]
kind = "keep_apart"
d = 2.0
thr = 3.0

[[tasks]]
kind = "formation"
offsets = [[-2.0, -2.0], [2.0, -2.0], [2.0, 2.0], [-2.0, 2.0]]

[[tasks]]
kind = "barycenter"
position = [60.0, 2.0]
"#;

/// `BASE` with `from` (which must occur once) replaced by `to`.
fn with(from: &str, to: &str) -> String {
    assert_eq!(
        BASE.matches(from).count(),
        1,
        "`{from}` is not unique in BASE"
    );
    BASE.replace(from, to)
}

/// The message for `text`, which must be refused as invalid.
fn refused(text: &str) -> String {
    let err = TeamScenario::from_toml_str(text, "t.toml").expect_err("accepted");
    assert_eq!(err.kind(), ErrorKind::Invalid, "{err}");
    err.to_string()
}

#[test]
fn the_base_team_is_valid_and_expands_its_entries() {
    let s = TeamScenario::from_toml_str(BASE, "t.toml").unwrap();
    assert_eq!(s.robots(), 4);
    let names: Vec<&str> = s.members().iter().map(|m| m.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "rock_r0",
            "rock_r1",
            "rock_r2",
            "rock_r3",
            "keep_apart1_0_1",
            "keep_apart1_0_2",
            "keep_apart1_0_3",
            "keep_apart1_1_2",
            "keep_apart1_1_3",
            "keep_apart1_2_3",
            "formation",
            "barycenter",
        ]
    );
    assert_eq!(s.barycenter_member(), 11);
    assert_eq!(s.formation_member(), Some(10));
    // The format's defaults: the formation tolerance is the goal tolerance.
    assert_eq!(s.formation_tolerance(), s.goal_tolerance());
    assert_eq!(s.obstacles().len(), 1);
    assert_eq!(s.obstacles()[0].task, 0);
}

#[test]
fn the_team_table_is_checked() {
    assert_eq!(
        refused(&with(
            "starts = [[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]]",
            "starts = [[0.0, 0.0]]"
        )),
        "t.toml:2:10: team.starts: 1 starts given; a team has 2 to 8 robots, one start each"
    );
    let nine: Vec<String> = (0..9).map(|i| format!("[{}.0, 0.0]", 3 * i)).collect();
    let err = refused(&with(
        "starts = [[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]]",
        &format!("starts = [{}]", nine.join(", ")),
    ));
    assert!(err.contains("team.starts: 9 starts given"), "{err}");
    assert_eq!(
        refused(&with(
            "[0.0, 4.0]]\nradius",
            "[0.0, 4.0], [9.0, 9.0]]\nradius"
        )),
        "t.toml:20:11: tasks[2].offsets: 4 offsets given; the team has 5 robots, give one \
         offset each"
    );
    assert_eq!(
        refused(&with("[4.0, 0.0], [4.0, 4.0]", "[0.0, 0.0], [4.0, 4.0]")),
        "t.toml:2:23: team.starts[1]: robots 0 and 1 start at the same point"
    );
    assert_eq!(
        refused(&with("radius = 0.5", "radius = 3.0")),
        "t.toml:2:23: team.starts[1]: robots 0 and 1 start 4 apart, less than 2 × radius = \
         6: they overlap"
    );
    assert_eq!(
        refused(&with("[4.0, 4.0], [0.0", "[30.0, 2.0], [0.0")),
        "t.toml:2:35: team.starts[2]: robot 2 starts inside obstacle `rock` (tasks[0]): \
         distance to its surface -3"
    );
    let err =
        TeamScenario::from_toml_str(&with("radius = 0.5", "start = 1.0"), "t.toml").unwrap_err();
    assert_eq!(err.kind(), ErrorKind::Syntax);
    assert!(err.to_string().contains("unknown field `start`"), "{err}");
    let missing = BASE.replace("[team]\n", "[scenario]\n");
    let err = TeamScenario::from_toml_str(&missing, "t.toml").unwrap_err();
    assert_eq!(err.kind(), ErrorKind::Syntax, "{err}");
    let no_team = "[[tasks]]\nkind = \"barycenter\"\nposition = [1.0, 1.0]\n";
    assert_eq!(
        refused(no_team),
        "t.toml:1:1: team: missing: the [team] table with starts = [[x, y], ...] is required"
    );
}

#[test]
fn a_file_has_team_or_robot_but_not_both() {
    let both = format!("[robot]\nstart = [0.0, 0.0]\n\n{BASE}");
    let err = AnyScenario::from_toml_str(&both, "t.toml").unwrap_err();
    assert_eq!(
        err.to_string(),
        "t.toml:1:1: robot: a team scenario gives its robots in [team], not [robot]; a file \
         has one of the two tables"
    );
    assert!(matches!(
        AnyScenario::from_toml_str(BASE, "t.toml"),
        Ok(AnyScenario::Team(_))
    ));
    // Not TOML at all: the one-robot reader's syntax error.
    let err = AnyScenario::from_toml_str("[team\n", "t.toml").unwrap_err();
    assert_eq!(err.kind(), ErrorKind::Syntax);
}

#[test]
fn team_task_kinds_and_their_keys_are_checked() {
    assert_eq!(
        refused(&with("kind = \"barycenter\"", "kind = \"goal\"")),
        "t.toml:23:8: tasks[3].kind: unknown team task kind `goal`; expected one of \
         barycenter, formation, keep_apart, obstacle, spread"
    );
    assert_eq!(
        refused(&with(
            "position = [60.0, 2.0]",
            "position = [60.0, 2.0]\noffsets = []"
        )),
        "t.toml:25:11: tasks[3].offsets: `offsets` does not apply to a team task of kind \
         \"barycenter\""
    );
    assert_eq!(
        refused(&with("thr = 4.0", "thr = 4.0\npairs = [[0, 1]]")),
        "t.toml:12:9: tasks[0].pairs: `pairs` does not apply to an obstacle of shape \"circle\""
    );
    assert_eq!(
        refused(&with("d = 2.0\nthr = 3.0", "thr = 3.0")),
        "t.toml:13:1: tasks[1].d: missing: the least distance `d` is required"
    );
    // `thr > d` is nsb-core's check, placed at `thr`.
    assert_eq!(
        refused(&with("thr = 3.0", "thr = 2.0")),
        "t.toml:16:7: tasks[1].thr: `thr` (2) must be greater than `d` (2): the detection zone \
         must contain the forbidden zone"
    );
    assert_eq!(
        refused(&with("thr = 3.0", "thr = 3.0\nactivation = \"hysteresis\"")),
        "t.toml:17:14: tasks[1].band: activation rule \"hysteresis\" needs `band` (how far \
         beyond `d` it reaches); allowed range: [1e-9, 1e9]"
    );
    let spread = "\n[[tasks]]\nkind = \"spread\"\ngain = 1.0\n";
    let err = refused(&format!("{BASE}{spread}"));
    assert!(
        err.contains("tasks[4].spread: missing: the desired spread"),
        "{err}"
    );
}

#[test]
fn keep_apart_pairs_are_two_different_robots_each_once() {
    let pairs = |p: &str| refused(&with("thr = 3.0", &format!("thr = 3.0\npairs = {p}")));
    assert_eq!(
        pairs("[[0, 4]]"),
        "t.toml:17:14: tasks[1].pairs[0][1]: robot 4 does not exist: the team has 4 robots (0 \
         to 3)"
    );
    assert_eq!(
        pairs("[[-1, 2]]"),
        "t.toml:17:11: tasks[1].pairs[0][0]: robot -1 does not exist: the team has 4 robots \
         (0 to 3)"
    );
    assert_eq!(
        pairs("[[1, 1]]"),
        "t.toml:17:10: tasks[1].pairs[0]: a pair task needs two different robots, got robot 1 \
         twice"
    );
    assert_eq!(
        pairs("[[0, 1], [1, 0]]"),
        "t.toml:17:18: tasks[1].pairs[1]: the pair of robots 1 and 0 is already listed as \
         pairs[0]"
    );
    assert_eq!(
        pairs("[[0, 1, 2]]"),
        "t.toml:17:10: tasks[1].pairs[0]: expected [i, j], 2 robot indices, got 3 items"
    );
    assert!(pairs("[]").contains("tasks[1].pairs: the list is empty"));
    let two = TeamScenario::from_toml_str(
        &with("thr = 3.0", "thr = 3.0\npairs = [[3, 0], [1, 2]]"),
        "t.toml",
    )
    .unwrap();
    let names: Vec<&str> = two.members()[4..6]
        .iter()
        .map(|m| m.name.as_str())
        .collect();
    assert_eq!(names, ["keep_apart1_3_0", "keep_apart1_1_2"]);
}

#[test]
fn one_barycenter_at_most_one_formation_and_unique_names() {
    let barycenter = "\n[[tasks]]\nkind = \"barycenter\"\nposition = [60.0, 2.0]\n";
    // Two entries of one kind would have the same default name.
    assert!(
        refused(&format!("{BASE}{barycenter}"))
            .contains("tasks[4].name: task name `barycenter` is already used by tasks[3]")
    );
    let named = barycenter.replace("position", "name = \"second\"\nposition");
    assert_eq!(
        refused(&format!("{BASE}{named}")),
        "t.toml:26:1: tasks[4].kind: 2 barycenter tasks given; exactly one barycenter task is \
         allowed (the run ends when it arrives)"
    );
    let formation = "\n[[tasks]]\nkind = \"formation\"\nname = \"f2\"\noffsets = [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [1.0, 1.0]]\n";
    assert!(
        refused(&format!("{BASE}{formation}"))
            .contains("tasks[4].kind: 2 formation tasks given; at most one formation task"),
    );
    let without = BASE
        .split("[[tasks]]\nkind = \"barycenter\"")
        .next()
        .unwrap();
    assert!(refused(without).contains(
        "tasks: no task of kind \"barycenter\"; exactly one barycenter task is required"
    ),);
    assert_eq!(
        refused(&with(
            "kind = \"barycenter\"",
            "kind = \"barycenter\"\nname = \"rock_r0\""
        )),
        "t.toml:24:8: tasks[3].name: task name `rock_r0` is already used by tasks[0]; names \
         must be unique"
    );
    let empty = "tasks = []\n[team]\nstarts = [[0.0, 0.0], [4.0, 0.0]]\n";
    assert_eq!(
        refused(empty),
        "t.toml:1:9: tasks: the task list is empty; give at least one [[tasks]] entry of kind \
         \"barycenter\""
    );
}

#[test]
fn a_team_expands_to_at_most_64_controller_tasks() {
    let starts: Vec<String> = (0..8).map(|i| format!("[{}.0, 0.0]", 3 * i)).collect();
    let mut text = format!("[team]\nstarts = [{}]\n", starts.join(", "));
    // 28 pairs, then 8 tasks per obstacle: the fifth obstacle makes 68.
    text.push_str("\n[[tasks]]\nkind = \"keep_apart\"\nd = 1.0\nthr = 2.0\n");
    for k in 0..5 {
        text.push_str(&format!(
            "\n[[tasks]]\nkind = \"obstacle\"\ncentre = [{}.0, 50.0]\nd = 1.0\nthr = 2.0\n",
            10 * k
        ));
    }
    text.push_str("\n[[tasks]]\nkind = \"barycenter\"\nposition = [60.0, 2.0]\n");
    let err = refused(&text);
    assert!(
        err.contains("tasks: too many tasks: the entries up to tasks[5] make 68 tasks"),
        "{err}"
    );
    assert!(err.contains("at most 64 allowed"), "{err}");
}

#[test]
fn the_goal_and_the_steps_are_checked() {
    // Robot 0's place, (30, 2) + (-2, -2) = (28, 0), is 2√2 from the
    // centre (30, 2): inside the obstacle of radius 3, let alone d = 2.
    let err = refused(&with("position = [60.0, 2.0]", "position = [30.0, 2.0]"));
    assert!(
        err.starts_with(
            "t.toml:24:12: tasks[3].position: robot 0's place at the goal (the barycenter's \
             goal plus its formation offset) lies inside the forbidden zone of obstacle `rock` \
             (tasks[0]): its clearance is -0.17"
        ),
        "{err}"
    );
    // The starts' mean is (2, 2) and their shape the offsets'.
    assert_eq!(
        refused(&with("position = [60.0, 2.0]", "position = [2.0, 2.0]")),
        "t.toml:2:10: team.starts: the team starts where the run ends: its barycenter is 0 \
         from the goal (goal_tolerance = 0.8) and its formation error is 0 \
         (formation_tolerance = 0.8); there is nothing to simulate"
    );
    // 0.05 × 50 = 2.5: each step would overshoot the goal.
    let err = refused(&with(
        "position = [60.0, 2.0]",
        "position = [60.0, 2.0]\ngain = 50.0",
    ));
    assert!(
        err.starts_with(
            "t.toml:25:8: tasks[3].gain: dt × gain × max(1, weight) = 2.5 for the task \
             `barycenter` (tasks[3]) must be less than 2"
        ),
        "{err}"
    );
    // A speed limit caps the step.
    TeamScenario::from_toml_str(
        &with(
            "position = [60.0, 2.0]",
            "position = [60.0, 2.0]\ngain = 50.0",
        )
        .replace("radius = 0.5", "radius = 0.5\nspeed_limit = 5.0"),
        "t.toml",
    )
    .unwrap();
}

/// A team that gives every team field of the documented ranges once.
const FULL: &str = r#"[team]
starts = [[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]]
speed_limit = 5.0
radius = 0.5
formation_tolerance = 0.5

[[tasks]]
kind = "formation"
offsets = [[-2.0, -2.0], [2.0, -2.0], [2.0, 2.0], [-2.0, 2.0]]

[[tasks]]
kind = "spread"
spread = 8.0

[[tasks]]
kind = "barycenter"
position = [60.0, 2.0]
"#;

#[test]
fn every_documented_team_range_is_the_one_applied() {
    TeamScenario::from_toml_str(FULL, "r.toml").unwrap();
    // The line of FULL giving each field, that line out of range, and
    // where the error must be.
    let cases = [
        (
            "team.starts",
            "starts = [[0.0, 0.0],",
            "starts = [[-2e9, 0.0],",
            "team.starts[0][0]",
        ),
        (
            "team.speed_limit",
            "speed_limit = 5.0",
            "speed_limit = -2e9",
            "team.speed_limit",
        ),
        (
            "team.radius",
            "radius = 0.5",
            "radius = -2e9",
            "team.radius",
        ),
        (
            "team.formation_tolerance",
            "formation_tolerance = 0.5",
            "formation_tolerance = -2e9",
            "team.formation_tolerance",
        ),
        (
            "tasks[].offsets",
            "offsets = [[-2.0,",
            "offsets = [[-2e9,",
            "tasks[0].offsets[0][0]",
        ),
        (
            "tasks[].spread",
            "spread = 8.0",
            "spread = -2e9",
            "tasks[1].spread",
        ),
    ];
    assert_ranges_applied(&documented("### Team ranges"), &cases, FULL, |text| {
        TeamScenario::from_toml_str(text, "r.toml").unwrap_err()
    });
}

/// A team of `n` robots on a circle of radius 4 keeping that shape while
/// its barycenter goes 30 cm.
fn circle_team(n: usize) -> String {
    let points: Vec<String> = (0..n)
        .map(|i| {
            let a = i as f64 * std::f64::consts::TAU / n as f64;
            format!("[{:?}, {:?}]", 4.0 * a.cos(), 4.0 * a.sin())
        })
        .collect();
    let list = points.join(", ");
    format!(
        "[team]\nstarts = [{list}]\nspeed_limit = 5.0\n\n\
         [[tasks]]\nkind = \"keep_apart\"\nd = 1.0\nthr = 2.0\n\n\
         [[tasks]]\nkind = \"formation\"\noffsets = [{list}]\n\n\
         [[tasks]]\nkind = \"barycenter\"\nposition = [30.0, 0.0]\nmax_speed = 3.0\n"
    )
}

#[test]
fn every_team_size_runs_and_no_other_is_read() {
    for n in MIN_ROBOTS..=MAX_ROBOTS {
        let s = TeamScenario::from_toml_str(&circle_team(n), "c.toml").unwrap();
        assert_eq!(s.robots(), n);
        let t = simulate(&s, Scheme::Nsb);
        assert_eq!(t.summary.outcome, "reached", "{n} robots");
        assert!(t.samples.iter().all(|r| r.positions.len() == n));
        let b = t
            .final_positions
            .iter()
            .fold([0.0, 0.0], |a, p| [a[0] + p[0], a[1] + p[1]]);
        let (bx, by) = (b[0] / n as f64, b[1] / n as f64);
        assert!(
            (bx - 30.0).hypot(by) < s.goal_tolerance(),
            "{n} robots: ({bx}, {by})"
        );
    }
    for n in [MIN_ROBOTS - 1, MAX_ROBOTS + 1] {
        let err = TeamScenario::from_toml_str(&circle_team(n), "c.toml").unwrap_err();
        assert!(
            err.to_string().contains(&format!(
                "team.starts: {n} starts given; a team has 2 to 8 robots"
            )),
            "{err}"
        );
    }
}

fn formation() -> TeamScenario {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/formation.toml");
    match AnyScenario::from_path_with(&path, &Limits::default()).unwrap() {
        AnyScenario::Team(t) => *t,
        _ => panic!("formation.toml is a team scenario"),
    }
}

#[test]
fn on_formation_toml_nsb_arrives_clear_of_the_posts_and_in_shape() {
    let s = formation();
    assert!(s.robots() >= 4);
    let limit = s.speed_limit().unwrap();
    // One step of travel at the robots' speed limit.
    let step = limit * s.dt();
    let obstacles = s.obstacles();
    let nsb = simulate(&s, Scheme::Nsb).summary;
    assert_eq!(nsb.outcome, "reached");
    for (o, clearances) in obstacles.iter().zip(&nsb.min_clearance) {
        assert_eq!(clearances.len(), s.robots());
        for (i, &c) in clearances.iter().enumerate() {
            assert!(c > o.d - step, "robot {i} came within {c} of {}", o.name);
        }
    }
    let final_shape = nsb.final_formation_error.unwrap();
    assert!(final_shape < s.formation_tolerance(), "{final_shape}");
    assert_eq!(nsb.collisions, Some(0));
    assert!(nsb.min_robot_distance > 2.0 * s.radius().unwrap());
    // What the file's comments claim of the other schemes.
    let msc = simulate(&s, Scheme::Msc).summary;
    assert_eq!(msc.outcome, "reached");
    let deepest = msc
        .min_clearance
        .iter()
        .flatten()
        .fold(f64::INFINITY, |a, &c| a.min(c));
    assert!(deepest < obstacles[0].d - step, "MSC stays out: {deepest}");
    assert!(msc.time_in_forbidden > 0.0 && nsb.time_in_forbidden == 0.0);
    let lcs = simulate(&s, Scheme::Lcs).summary;
    assert!(!lcs.reached_goal, "{}", lcs.outcome);
}

#[test]
fn a_team_trace_agrees_with_its_own_positions() {
    let s = formation();
    let goal = s.goal();
    let shape = s.shape().unwrap();
    let limit = s.speed_limit().unwrap();
    for &scheme in s.schemes() {
        let t = simulate(&s, scheme);
        assert_eq!(t.summary.steps, t.samples.len());
        for (k, r) in t.samples.iter().enumerate() {
            assert_eq!(r.t, k as f64 * s.dt());
            let n = r.positions.len() as f64;
            let (sx, sy) = r
                .positions
                .iter()
                .fold((0.0, 0.0), |a, p| (a.0 + p[0], a.1 + p[1]));
            let (bx, by) = (sx / n, sy / n);
            let bary = (goal[0] - bx).hypot(goal[1] - by);
            assert!((r.barycenter_error - bary).abs() < 1e-9, "{scheme} at {k}");
            let form = r
                .positions
                .iter()
                .zip(&shape)
                .map(|(p, o)| (p[0] - bx - o[0]).powi(2) + (p[1] - by - o[1]).powi(2))
                .sum::<f64>()
                .sqrt();
            assert!(
                (r.formation_error.unwrap() - form).abs() < 1e-9,
                "{scheme} at {k}"
            );
            // The per-robot limit holds for every robot.
            for v in &r.commands {
                assert!(v[0].hypot(v[1]) <= limit * (1.0 + 1e-12), "{scheme} at {k}");
            }
            // The next position is this one moved by the command for dt.
            let next = t
                .samples
                .get(k + 1)
                .map_or(&t.final_positions, |q| &q.positions);
            for ((p, v), q) in r.positions.iter().zip(&r.commands).zip(next) {
                for a in 0..2 {
                    assert!((p[a] + v[a] * s.dt() - q[a]).abs() < 1e-9);
                }
            }
        }
        let clearance = t
            .summary
            .min_clearance
            .iter()
            .flatten()
            .fold(f64::INFINITY, |a, &c| a.min(c));
        let seen = t
            .samples
            .iter()
            .flat_map(|r| r.positions.iter())
            .flat_map(|p| {
                s.obstacles()
                    .into_iter()
                    .map(move |o| (p[0] - o.centre[0]).hypot(p[1] - o.centre[1]) - o.radius)
            })
            .fold(f64::INFINITY, f64::min);
        assert!(clearance <= seen + 1e-9, "{scheme}: {clearance} vs {seen}");
    }
}

#[test]
fn the_record_limit_counts_the_controllers_tasks() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/formation.toml");
    // 120 s / 50 ms = 2400 steps × (4 + 4 obstacle tasks, 6 pairs, the
    // formation and the barycenter: 16 tasks + 1) × 3 schemes.
    let records = 2400 * 17 * 3;
    let limits = |n| Limits::default().with_max_records(n);
    TeamScenario::from_path_with(&path, &limits(records)).unwrap();
    let err = TeamScenario::from_path_with(&path, &limits(records - 1)).unwrap_err();
    assert!(
        err.to_string().contains(
            "simulation.duration: duration / dt = 2400 steps × (16 tasks + 1) × 3 schemes = \
             122400 records, more than the limit of 122399"
        ),
        "{err}"
    );
}
