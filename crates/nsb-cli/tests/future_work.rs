//! The paper's future work through the command line: each new scenario's
//! outcome, read from what `nsb run` writes (CSV and JSON), and the
//! properties its runs must keep.

use std::collections::HashMap;
use std::fs;
use std::path::{Path, PathBuf};

use assert_cmd::Command;
use nsb_core::nalgebra::Vector2;
use nsb_scenario::scenario::Scenario;

fn scenario_path(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("../../scenarios/{name}.toml"))
}

/// Runs `nsb run` on a shipped scenario; returns the JSON summaries by
/// scheme and the CSV of each scheme as columns by name.
struct Run {
    summary: HashMap<String, serde_json::Value>,
    csv: HashMap<String, HashMap<String, Vec<Option<f64>>>>,
}

fn run(name: &str) -> Run {
    let out = tempfile::tempdir().unwrap();
    Command::cargo_bin("nsb")
        .unwrap()
        .args(["run", "--no-plots", "--out"])
        .arg(out.path())
        .arg(scenario_path(name))
        .assert()
        .success();
    let json = fs::read_to_string(out.path().join(format!("{name}-summary.json"))).unwrap();
    let runs: Vec<serde_json::Value> = serde_json::from_str(&json).unwrap();
    let mut summary = HashMap::new();
    let mut csv = HashMap::new();
    for r in runs {
        let scheme = r["scheme"].as_str().unwrap().to_owned();
        let text = fs::read_to_string(out.path().join(format!("{name}-{scheme}.csv"))).unwrap();
        let mut lines = text.lines();
        let header: Vec<String> = lines.next().unwrap().split(',').map(String::from).collect();
        let mut cols: HashMap<String, Vec<Option<f64>>> =
            header.iter().map(|h| (h.clone(), Vec::new())).collect();
        for line in lines {
            for (h, cell) in header.iter().zip(line.split(',')) {
                cols.get_mut(h).unwrap().push(cell.parse().ok());
            }
        }
        csv.insert(scheme.clone(), cols);
        summary.insert(scheme, r);
    }
    Run { summary, csv }
}

fn col(run: &Run, scheme: &str, name: &str) -> Vec<f64> {
    run.csv[scheme][name]
        .iter()
        .map(|x| x.unwrap_or_else(|| panic!("{scheme}: empty cell in {name}")))
        .collect()
}

fn min_clearance(run: &Run, scheme: &str, i: usize) -> f64 {
    run.summary[scheme]["min_clearance"][i].as_f64().unwrap()
}

/// One step of the robot at the speed limit: how far the discrete-time loop
/// may overshoot the circle σ = d before the avoidance task pushes back.
fn one_step(s: &Scenario) -> f64 {
    s.speed_limit().unwrap() * s.dt()
}

#[test]
fn collinear_reaches_the_goal_with_the_tangential_remedy() {
    let r = run("collinear");
    let s = Scenario::from_path(&scenario_path("collinear")).unwrap();
    assert_eq!(r.summary.len(), 4);
    for (scheme, summary) in &r.summary {
        assert_eq!(summary["outcome"], "reached", "{scheme}");
        assert_eq!(summary["reached_goal"], true, "{scheme}");
    }
    for scheme in ["nsb", "nsb-strict"] {
        assert!(
            min_clearance(&r, scheme, 0) >= 8.0 - one_step(&s) - 1e-9,
            "{scheme}"
        );
    }
}

#[test]
fn collinear_reaches_the_goal_with_wall_following() {
    let r = run("collinear-wall");
    let s = Scenario::from_path(&scenario_path("collinear-wall")).unwrap();
    for (scheme, summary) in &r.summary {
        assert_eq!(summary["outcome"], "reached", "{scheme}");
        assert!(
            min_clearance(&r, scheme, 0) >= 8.0 - one_step(&s) - 1e-9,
            "{scheme}"
        );
    }
    // The wall-following task did engage (it is what got the robot round).
    let active = col(&r, "nsb", "around_active");
    assert!(active.iter().any(|&a| a > 0.0));
}

#[test]
fn collinear_stuck_reports_stuck_in_the_json() {
    let r = run("collinear-stuck");
    for (scheme, summary) in &r.summary {
        assert_eq!(summary["outcome"], "stuck", "{scheme}");
        assert_eq!(summary["time_to_goal"], serde_json::Value::Null, "{scheme}");
    }
}

#[test]
fn unicycle_wheel_speeds_never_exceed_the_limit() {
    let r = run("unicycle");
    let s = Scenario::from_path(&scenario_path("unicycle")).unwrap();
    let nsb_scenario::scenario::Model::Unicycle(u) = s.model() else {
        panic!("unicycle.toml is not a unicycle")
    };
    let limit = u.max_wheel_speed.unwrap();
    for (scheme, summary) in &r.summary {
        assert_eq!(summary["outcome"], "reached", "{scheme}");
        let mut at_limit = 0;
        for wheel in ["wheel_left", "wheel_right"] {
            for w in col(&r, scheme, wheel) {
                assert!(w.abs() <= limit * (1.0 + 1e-12), "{scheme}: {wheel} at {w}");
                if w.abs() > limit - 1e-9 {
                    at_limit += 1;
                }
            }
        }
        // The limit does bind somewhere, or this test would prove nothing.
        assert!(at_limit > 0, "{scheme}: no wheel reached the limit");
        // Heading recorded, in (−π, π].
        for h in col(&r, scheme, "heading") {
            assert!(h > -std::f64::consts::PI && h <= std::f64::consts::PI);
        }
    }
    assert!(min_clearance(&r, "nsb", 0) >= 8.0 - one_step(&s) - 1e-9);
}

#[test]
fn unicycle_look_ahead_point_moves_as_the_heading_says() {
    // p = axle + b (cos φ, sin φ): over one step the axle moves along the
    // heading, so p_{k+1} − p_k − b[(cos φ_{k+1}, sin φ_{k+1}) − (cos φ_k, sin φ_k)]
    // is parallel to (cos φ_k, sin φ_k), with length v·Δt = (l + r)/2·Δt.
    let r = run("unicycle");
    let s = Scenario::from_path(&scenario_path("unicycle")).unwrap();
    let nsb_scenario::scenario::Model::Unicycle(u) = s.model() else {
        panic!()
    };
    let (x, y, h) = (
        col(&r, "nsb", "x"),
        col(&r, "nsb", "y"),
        col(&r, "nsb", "heading"),
    );
    let (l, rt) = (col(&r, "nsb", "wheel_left"), col(&r, "nsb", "wheel_right"));
    for k in 0..x.len() - 1 {
        let f = |a: f64| Vector2::new(a.cos(), a.sin());
        let axle_move =
            Vector2::new(x[k + 1] - x[k], y[k + 1] - y[k]) - (f(h[k + 1]) - f(h[k])) * u.look_ahead;
        let expected = f(h[k]) * ((l[k] + rt[k]) / 2.0 * s.dt());
        assert!((axle_move - expected).norm() < 1e-9, "step {k}");
    }
}

#[test]
fn corridor_passes_the_gap_keeping_clear_of_boxes_and_wall() {
    let r = run("corridor");
    let s = Scenario::from_path(&scenario_path("corridor")).unwrap();
    let obstacles = s.obstacles();
    assert_eq!(obstacles.len(), 3);
    for (scheme, summary) in &r.summary {
        assert_eq!(summary["outcome"], "reached", "{scheme}");
        for (i, o) in obstacles.iter().enumerate() {
            assert!(
                min_clearance(&r, scheme, i) > 0.0,
                "{scheme} touched {}",
                o.name
            );
        }
        // Through the gap: the path crosses x = 22 (the boxes' middle) between them.
        let (x, y) = (col(&r, scheme, "x"), col(&r, scheme, "y"));
        let k = x.iter().position(|&x| x >= 22.0).unwrap();
        assert!(y[k].abs() < 5.0, "{scheme} at ({}, {})", x[k], y[k]);
    }
    // NSB keeps the top-priority clearance: never below d − one step.
    for (i, o) in obstacles.iter().enumerate() {
        assert!(
            min_clearance(&r, "nsb", i) >= o.d - one_step(&s) - 1e-9,
            "nsb: {}",
            o.name
        );
    }
}

#[test]
fn corridor_nsb_leaves_the_top_task_untouched() {
    // Under NSB, v = v1 + N1(…) with N1 = I − r̂r̂ᵀ, so r̂·v = r̂·v1 whenever
    // the top task (upper_box) is active and the speed limit does not
    // scale the command. r̂ comes from the geometry, not from the trace.
    let r = run("corridor");
    let s = Scenario::from_path(&scenario_path("corridor")).unwrap();
    let shape = s.obstacles()[0].shape;
    let limit = s.speed_limit().unwrap();
    let c = |n: &str| col(&r, "nsb", n);
    let (x, y, vx, vy) = (c("x"), c("y"), c("vx"), c("vy"));
    let (ax, ay, act) = (c("upper_box_vx"), c("upper_box_vy"), c("upper_box_active"));
    let mut checked = 0;
    for k in 0..x.len() {
        let v = Vector2::new(vx[k], vy[k]);
        if act[k] > 0.0 && v.norm() < limit * (1.0 - 1e-9) {
            let n = shape.nearest(&Vector2::new(x[k], y[k])).normal.unwrap();
            let v1 = Vector2::new(ax[k], ay[k]);
            assert!((n.dot(&v) - n.dot(&v1)).abs() < 1e-9, "step {k}");
            checked += 1;
        }
    }
    assert!(checked > 0, "the top task was never active unsaturated");
}

#[test]
fn moving_obstacle_is_recorded_and_avoided() {
    let r = run("moving");
    let s = Scenario::from_path(&scenario_path("moving")).unwrap();
    let o = &s.obstacles()[0];
    for (scheme, summary) in &r.summary {
        assert_eq!(summary["outcome"], "reached", "{scheme}");
        // The recorded centre is the start centre moved at the velocity.
        let (t, cx, cy) = (
            col(&r, scheme, "t"),
            col(&r, scheme, "obstacle_cx"),
            col(&r, scheme, "obstacle_cy"),
        );
        for k in 0..t.len() {
            assert!((cx[k] - (o.centre[0] + o.velocity[0] * t[k])).abs() < 1e-9);
            assert!(
                (cy[k] - (o.centre[1] + o.velocity[1] * t[k])).abs() < 1e-9,
                "{scheme} k={k}"
            );
        }
    }
    // One step of the robot plus one of the obstacle.
    let slack = one_step(&s) + 1.0 * s.dt();
    assert!(min_clearance(&r, "nsb", 0) >= o.d - slack - 1e-9);
}

#[test]
fn corridor_rounds_corners_without_chattering() {
    // The robot slides round the upper box's corner and the wall's end; each
    // avoidance task switches on once and off once (2 switches), the lower
    // box is never engaged.
    let s = Scenario::from_path(&scenario_path("corridor")).unwrap();
    for scheme in [nsb_core::Scheme::Nsb, nsb_core::Scheme::NsbStrict] {
        let t = nsb_scenario::trace::simulate(&s, scheme);
        assert_eq!(t.summary.outcome, "reached");
        let switches: Vec<usize> = (0..3).map(|i| t.activation_switches(i)).collect();
        assert_eq!(switches, [2, 0, 2], "{scheme}");
        assert_eq!(t.summary.forbidden_entries, 2, "{scheme}");
    }
}
