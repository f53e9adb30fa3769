//! A moving goal: one source of truth, the goal task, which the simulation
//! moves; a run ends where the goal is *now*, and the goal's σ is the
//! distance to where it was at each sample.

use nsb_core::Scheme;
use nsb_scenario::scenario::Scenario;
use nsb_scenario::trace::simulate;

/// A robot at the origin and a goal 40 cm ahead that drifts sideways at
/// 1 cm/s, slower than the robot's 5 cm/s.
const MOVING: &str = "[robot]\nstart = [0.0, 0.0]\nspeed_limit = 5.0\n\n\
    [[tasks]]\nkind = \"goal\"\nposition = [40.0, 0.0]\nvelocity = [0.0, 1.0]\n";

fn distance(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

#[test]
fn a_run_ends_within_tolerance_of_the_moved_goal_not_of_its_start() {
    let s = Scenario::from_toml_str(MOVING, "moving.toml").unwrap();
    assert_eq!(s.goal(), [40.0, 0.0]);
    assert_eq!(s.goal_velocity(), [0.0, 1.0]);
    let tolerance = s.goal_tolerance();
    for scheme in Scheme::ALL {
        let trace = simulate(&s, scheme);
        assert!(trace.summary.reached_goal, "{scheme}: {:?}", trace.summary);
        // Where the goal is when the run ends: 1 cm/s × the time taken.
        let t_end = trace.summary.steps as f64 * s.dt();
        let moved = [40.0, t_end];
        let end = trace.final_position;
        assert!(
            distance(end, moved) < tolerance,
            "{scheme}: {end:?} vs {moved:?}"
        );
        assert!(
            distance(end, [40.0, 0.0]) > 5.0,
            "{scheme}: {end:?} is near the goal's start"
        );
    }
}

#[test]
fn the_same_goal_fixed_ends_at_its_start() {
    let fixed = MOVING.replace("velocity = [0.0, 1.0]\n", "");
    let s = Scenario::from_toml_str(&fixed, "fixed.toml").unwrap();
    assert_eq!(s.goal_velocity(), [0.0, 0.0]);
    let trace = simulate(&s, Scheme::Nsb);
    assert!(trace.summary.reached_goal);
    assert!(distance(trace.final_position, [40.0, 0.0]) < s.goal_tolerance());
}

#[test]
fn the_goal_sigma_is_the_distance_to_where_the_goal_was_at_each_sample() {
    let s = Scenario::from_toml_str(MOVING, "moving.toml").unwrap();
    let trace = simulate(&s, Scheme::Nsb);
    for row in &trace.samples {
        let goal = [40.0, row.t];
        let expected = distance(row.position, goal);
        let sigma = row.tasks[0].sigma;
        assert!(
            (sigma - expected).abs() <= 1e-9 * expected.max(1.0),
            "t = {}: σ = {sigma}, distance to the goal {expected}",
            row.t
        );
    }
}

#[test]
fn a_goal_velocity_beyond_its_bound_is_refused() {
    let text = MOVING.replace("velocity = [0.0, 1.0]", "velocity = [0.0, 2e9]");
    let err = Scenario::from_toml_str(&text, "moving.toml").unwrap_err();
    assert_eq!(
        err.to_string(),
        "moving.toml:8:18: tasks[0].velocity[1]: `velocity` = 2000000000 is out of range; \
         allowed range: [-1e9, 1e9]"
    );
}
