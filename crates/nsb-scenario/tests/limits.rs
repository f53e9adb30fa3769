//! The record limit counts what a run keeps (steps × (tasks + 1) for each
//! scheme) and is a parameter of parsing; a goal step that would diverge is
//! refused, so that no accepted scenario overflows to an infinite path.

use std::path::Path;

use nsb_core::Scheme;
use nsb_scenario::scenario::{AnyScenario, Limits, Scenario};
use nsb_scenario::trace::simulate;

fn paper_text() -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/paper.toml");
    std::fs::read_to_string(path).unwrap()
}

/// The paper: 60 s / 50 ms = 1200 steps × (2 tasks + 1) × 3 schemes.
const PAPER_RECORDS: u64 = 1200 * 3 * 3;

fn with_max(text: &str, max_records: u64) -> Result<Scenario, String> {
    let limits = Limits::default().with_max_records(max_records);
    Scenario::from_toml_str_with(text, "paper.toml", &limits).map_err(|e| e.to_string())
}

#[test]
fn the_default_limit_passes_every_shipped_scenario() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios");
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        // Sweep files (sweep-*.toml) are nsb-sweep's, tested there.
        let sweep = path
            .file_name()
            .is_some_and(|n| n.to_string_lossy().starts_with("sweep-"));
        if path.extension().is_some_and(|e| e == "toml") && !sweep {
            // One-robot, team and swarm scenarios alike.
            AnyScenario::from_path_with(&path, &Limits::default())
                .unwrap_or_else(|e| panic!("{e}"));
        }
    }
}

#[test]
fn a_run_at_the_limit_passes_and_one_record_more_is_refused() {
    let text = paper_text();
    with_max(&text, PAPER_RECORDS).unwrap();
    let err = with_max(&text, PAPER_RECORDS - 1).unwrap_err();
    assert!(
        err.starts_with(
            "paper.toml:30:12: simulation.duration: duration / dt = 1200 steps × (2 tasks + 1) \
             × 3 schemes = 10800 records, more than the limit of 10799"
        ),
        "{err}"
    );
    assert!(err.contains("--max-records"), "{err}");
}

#[test]
fn fewer_schemes_record_less() {
    let paper = paper_text();
    let text = paper.replace(
        "schemes = [\"lcs\", \"msc\", \"nsb\"]",
        "schemes = [\"nsb\"]",
    );
    assert_ne!(text, paper, "paper.toml lists its schemes differently");
    with_max(&text, PAPER_RECORDS / 3).unwrap();
    assert!(with_max(&text, PAPER_RECORDS / 3 - 1).is_err());
}

#[test]
fn without_simulation_values_the_limit_points_at_the_start_of_the_file() {
    let text = "[robot]\nstart = [0.0, 0.0]\n[[tasks]]\nkind = \"goal\"\nposition = [40.0, 0.0]\n";
    let err = with_max(text, 10).unwrap_err();
    assert!(
        err.starts_with("paper.toml:1:1: simulation.duration: duration / dt = 1200 steps"),
        "{err}"
    );
}

/// The largest time step and duration allowed: one step of 1e9 s.
const UNCAPPED: &str = "[simulation]\ndt = 1e9\nduration = 1e9\n\n[robot]\nstart = [0.0, 0.0]\n\n\
    [[tasks]]\nkind = \"obstacle\"\ncentre = [20.0, -5.0]\nd = 8.0\nthr = 10.0\n\n\
    [[tasks]]\nkind = \"goal\"\nposition = [40.0, -3.0]\n";

#[test]
fn a_huge_time_step_with_an_uncapped_goal_is_refused() {
    let err = Scenario::from_toml_str(UNCAPPED, "dt.toml").unwrap_err();
    assert_eq!(
        err.to_string(),
        "dt.toml:2:6: simulation.dt: dt × gain × max(1, weight) = 1000000000 for the goal task \
         `goal` (tasks[1]) must be less than 2 when nothing caps the speed: each step would \
         overshoot the goal by more than the last, until the run diverges; lower dt or \
         gain, or set the goal's max_speed"
    );
}

#[test]
fn a_time_step_beyond_its_bound_is_refused_by_the_range_check() {
    let text = UNCAPPED.replace("dt = 1e9", "dt = 1e300");
    let err = Scenario::from_toml_str(&text, "dt.toml").unwrap_err();
    assert_eq!(
        err.to_string(),
        "dt.toml:2:6: simulation.dt: `dt` = 1e300 is out of range; allowed range: [1e-9, 1e9]"
    );
}

#[test]
fn a_large_gain_is_refused_at_the_gain_and_the_weight_counts() {
    let base = "[robot]\nstart = [0.0, 0.0]\n[[tasks]]\nkind = \"goal\"\nposition = [40.0, 0.0]\n";
    // dt = 0.05: gain 40 gives dt·gain = 2.
    let err = Scenario::from_toml_str(&format!("{base}gain = 40.0\n"), "g.toml").unwrap_err();
    assert!(
        err.to_string()
            .starts_with("g.toml:6:8: tasks[0].gain: dt × gain × max(1, weight) = 2 "),
        "{err}"
    );
    Scenario::from_toml_str(&format!("{base}gain = 39.0\n"), "g.toml").unwrap();
    let err = Scenario::from_toml_str(&format!("{base}weight = 40.0\n"), "g.toml").unwrap_err();
    assert!(
        err.to_string()
            .starts_with("g.toml:6:10: tasks[0].weight: "),
        "{err}"
    );
    // A cap on the speed keeps the run bounded.
    Scenario::from_toml_str(&format!("{base}gain = 40.0\nmax_speed = 5.0\n"), "g.toml").unwrap();
    let capped = base.replace(
        "start = [0.0, 0.0]",
        "start = [0.0, 0.0]\nspeed_limit = 5.0",
    );
    Scenario::from_toml_str(&format!("{capped}gain = 40.0\n"), "g.toml").unwrap();
}

#[test]
fn a_huge_time_step_with_a_capped_goal_runs_to_a_finite_path_length() {
    let text = UNCAPPED.replace(
        "position = [40.0, -3.0]",
        "position = [40.0, -3.0]\nmax_speed = 5.0",
    );
    let s = Scenario::from_toml_str(&text, "dt.toml").unwrap();
    for scheme in Scheme::ALL {
        let trace = simulate(&s, scheme);
        assert!(
            trace.summary.path_length.is_finite(),
            "{scheme}: {:?}",
            trace.summary
        );
        assert!(
            trace.final_position.iter().all(|x| x.is_finite()),
            "{scheme}"
        );
        for row in &trace.samples {
            assert!(
                row.position
                    .iter()
                    .chain(&row.command)
                    .all(|x| x.is_finite()),
                "{scheme}"
            );
        }
    }
}

#[test]
fn a_stall_window_of_more_steps_than_the_core_counts_is_refused() {
    let text = "[simulation]\ndt = 1e-9\nduration = 1e-6\nstall_window = 10.0\n\n\
        [robot]\nstart = [0.0, 0.0]\n[[tasks]]\nkind = \"goal\"\nposition = [40.0, 0.0]\n";
    let err = Scenario::from_toml_str(text, "s.toml").unwrap_err();
    assert_eq!(
        err.to_string(),
        "s.toml:4:16: simulation.stall_window: `stall_window` = 10000000000 is out of range; \
         allowed range: [1, 1e9] steps (the window in steps: stall_window / dt, rounded)"
    );
    let fits = text.replace("stall_window = 10.0", "stall_window = 1.0");
    let s = Scenario::from_toml_str(&fits, "s.toml").unwrap();
    assert_eq!(s.stall_steps(), Some(1_000_000_000));
}
