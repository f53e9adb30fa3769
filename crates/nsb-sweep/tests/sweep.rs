//! A sweep's promises: worlds that depend only on (seed, k), the same rows
//! for any thread count or chunking, runs equal to `nsb run` on the
//! exported world, redraws reported, errors at the file's place.

use nsb_scenario::scenario::Scenario;
use nsb_scenario::trace::simulate;
use nsb_sweep::{Control, SweepSpec};

const PAPER: &str = include_str!("../../../scenarios/sweep-paper.toml");

/// The shipped sweep with `worlds` worlds.
fn paper(worlds: usize) -> SweepSpec {
    let text = PAPER.replace("worlds = 10000", &format!("worlds = {worlds}"));
    assert_ne!(text, PAPER);
    SweepSpec::from_toml_str(&text, "sweep-paper.toml", false).unwrap()
}

#[test]
fn rows_are_the_same_for_any_thread_count_and_chunking() {
    let spec = paper(12);
    let one = spec.run(0..12, Some(1), &Control::new()).unwrap();
    let two = spec.run(0..12, Some(2), &Control::new()).unwrap();
    assert!(one.complete);
    assert_eq!(one.rows.len(), 12 * 3);
    assert_eq!(one, two);
    let mut chunks = spec.run(8..12, Some(2), &Control::new()).unwrap().rows;
    chunks.splice(0..0, spec.run(0..8, Some(1), &Control::new()).unwrap().rows);
    assert_eq!(chunks, one.rows);
    let runs: Vec<u64> = one.rows.iter().map(|r| r.run).collect();
    assert_eq!(runs, (0..36).collect::<Vec<u64>>());
}

#[test]
fn a_world_depends_only_on_the_seed_and_its_index() {
    let a = paper(10);
    let b = paper(5000);
    for k in [0, 3, 9] {
        assert_eq!(a.world(k).unwrap(), b.world(k).unwrap());
    }
    assert_ne!(a.world(0).unwrap(), a.world(1).unwrap());
    let other = SweepSpec::from_toml_str(
        &PAPER.replace("seed = 2008", "seed = 2009"),
        "x.toml",
        false,
    )
    .unwrap();
    assert_ne!(other.world(0).unwrap(), a.world(0).unwrap());
    // Draws within the boxes, start and goal clear of every drawn obstacle.
    for k in 0..50 {
        let w = a.world(k).unwrap();
        let (s, g) = (w.start.unwrap(), w.goal.unwrap());
        assert!((-5.0..5.0).contains(&s[0]) && (35.0..45.0).contains(&g[0]));
        assert!((1..=3).contains(&w.obstacles.len()));
        for c in &w.obstacles {
            for p in [s, g] {
                assert!((p[0] - c.centre[0]).hypot(p[1] - c.centre[1]) - c.radius >= 10.0);
            }
        }
    }
}

#[test]
fn each_row_is_what_a_single_run_of_its_world_gives() {
    // Ten worlds of 1 to 3 obstacles: the first of each count is read from
    // its TOML, the others reuse its controller (`reuse.rs`); all must be
    // the runs of their own exported scenario.
    let spec = paper(10);
    let rows = spec.run(0..10, None, &Control::new()).unwrap().rows;
    let counts: Vec<usize> = (0..10)
        .map(|k| spec.world(k).unwrap().obstacles.len())
        .collect();
    for n in 1..=3 {
        assert!(
            counts.iter().filter(|&&c| c == n).count() >= 2,
            "{counts:?}"
        );
    }
    for k in 0..10 {
        let text = spec.scenario_text(&spec.world(k).unwrap(), 0);
        let single = Scenario::from_toml_str(&text, "exported.toml").unwrap();
        assert_eq!(
            single.obstacles().len(),
            spec.world(k).unwrap().obstacles.len()
        );
        for (s, &scheme) in single.schemes().iter().enumerate() {
            let trace = simulate(&single, scheme);
            let row = &rows[k * 3 + s];
            assert_eq!((row.world, row.scheme), (k, scheme));
            assert_eq!(row.summary, trace.summary);
            let switches: usize = single
                .obstacles()
                .iter()
                .map(|o| trace.activation_switches(o.task))
                .sum();
            assert_eq!(row.switches, switches);
        }
    }
}

#[test]
fn the_summary_counts_every_run_once() {
    let spec = paper(20);
    let rows = spec.run(0..20, Some(2), &Control::new()).unwrap().rows;
    let summary = spec.summarize(&rows);
    assert_eq!(summary.len(), 3);
    for (g, scheme) in summary.iter().zip(["lcs", "msc", "nsb"]) {
        assert_eq!(g.scheme, scheme);
        assert_eq!(g.runs, 20);
        let reached = rows
            .iter()
            .filter(|r| r.scheme.name() == scheme && r.summary.reached_goal)
            .count();
        assert_eq!(g.reached, reached);
        let [lo, hi] = g.success_ci95;
        assert!(lo <= g.success_rate && g.success_rate <= hi);
        let outcomes = g.success_rate + g.stuck_rate + g.timed_out_rate + g.diverged_rate;
        assert!((outcomes - 1.0).abs() < 1e-12);
    }
}

#[test]
fn a_cancelled_sweep_keeps_only_whole_worlds() {
    let spec = paper(6);
    let control = Control::new();
    control.cancel();
    let r = spec.run(0..6, Some(1), &control).unwrap();
    assert!(!r.complete);
    assert!(r.rows.is_empty() && r.worlds.is_empty());
}

#[test]
fn grid_points_multiply_the_runs_and_set_their_field() {
    let text = PAPER.replace("worlds = 10000", "worlds = 2")
        + "\n[[sweep.grid]]\nfield = \"obstacles.d\"\nvalues = [4.0, 8.0]\n\
           [[sweep.grid]]\nfield = \"robot.speed_limit\"\nfrom = 3.0\nto = 5.0\nsteps = 3\n";
    let spec = SweepSpec::from_toml_str(&text, "g.toml", false).unwrap();
    assert_eq!(spec.points(), 6);
    assert_eq!(spec.point_values(4), vec![8.0, 4.0]);
    let world = spec.world(1).unwrap();
    let s = spec.scenario(&world, 4).unwrap();
    assert_eq!(s.speed_limit(), Some(4.0));
    assert!(s.obstacles().iter().all(|o| o.d == 8.0));
    let rows = spec.run(0..2, Some(2), &Control::new()).unwrap().rows;
    assert_eq!(rows.len(), 2 * 6 * 3);
    assert_eq!(spec.summarize(&rows).len(), 6 * 3);
}

/// The error of sweep file `text`, as `nsb` prints it.
fn error(text: &str) -> String {
    SweepSpec::from_toml_str(text, "s.toml", false)
        .unwrap_err()
        .to_string()
}

#[test]
fn errors_name_the_place_in_the_file_for_both_parts() {
    // The base scenario's error, at its own line of the sweep file.
    let bad_base = PAPER.replace("dt = 0.05 ", "dt = -0.05");
    let e = error(&bad_base);
    assert!(
        e.starts_with("s.toml:19:6: simulation.dt: `dt` = -0.05 is out of range"),
        "{e}"
    );
    let bad = PAPER.replace("radius = [0.0, 3.0]", "radius = [3.0, 1.0]");
    assert_eq!(
        error(&bad),
        "s.toml:49:10: sweep.obstacles.radius: min 3 is above max 1: an empty range"
    );
    let bad = PAPER.replace("count = [1, 3]", "count = [-1, 3]");
    let e = error(&bad);
    assert!(
        e.starts_with("s.toml:46:9: sweep.obstacles.count: -1 is negative"),
        "{e}"
    );
    let e = error(&PAPER.replace("seed = 2008", "seed = -4"));
    assert!(
        e.starts_with("s.toml:34:8: sweep.seed: -4 is out of range"),
        "{e}"
    );
    let e = error(&PAPER.replace("worlds = 10000", "worlds = 0"));
    assert!(
        e.starts_with("s.toml:33:10: sweep.worlds: 0 is out of range"),
        "{e}"
    );
    let e = error(&PAPER.replace("min_separation", "min_separatoin"));
    assert!(e.contains("sweep.goal.min_separatoin"), "{e}");
    let e = error(&PAPER.replace("max = [45.0, 8.0]", "max = [45.0, -9.0]"));
    assert!(
        e.starts_with("s.toml:42:7: sweep.goal.max[1]: max -9 is below min -8"),
        "{e}"
    );
    let no_sweep = PAPER.split("[sweep]").next().unwrap();
    assert!(error(no_sweep).contains("sweep: missing: a sweep file needs a [sweep] table"));
}

#[test]
fn grid_errors_name_the_axis_and_the_value() {
    let with = |axis: &str| PAPER.replace("worlds = 10000", "worlds = 2") + axis;
    let e = error(&with(
        "\n[[sweep.grid]]\nfield = \"obstacles.d\"\nvalues = [4.0, 20.0]\n",
    ));
    assert!(
        e.starts_with("s.toml:64:16: sweep.grid[0]: obstacles.d = 20 makes world 0 invalid"),
        "{e}"
    );
    let e = error(&with(
        "\n[[sweep.grid]]\nfield = \"tasks[3].gain\"\nvalues = [1.0]\n",
    ));
    assert!(
        e.contains("sweep.grid[0].field: tasks[3]: the base scenario has 1 tasks"),
        "{e}"
    );
    let e = error(&with(
        "\n[[sweep.grid]]\nfield = \"simulation.dt\"\nvalues = []\n",
    ));
    assert!(e.contains("sweep.grid[0].values: empty"), "{e}");
    let e = error(&with(
        "\n[[sweep.grid]]\nfield = \"simulation.dt\"\nfrom = 0.1\nto = 0.01\nsteps = 3\n",
    ));
    assert!(
        e.contains("sweep.grid[0].to: 0.01 is not above from = 0.1"),
        "{e}"
    );
}

#[test]
fn more_runs_than_the_limit_need_force() {
    let big = PAPER.replace("worlds = 10000", "worlds = 400000");
    let e = error(&big);
    assert!(
        e.contains("sweep.worlds: 400000 worlds × 1 grid points × 3 schemes = 1200000 runs"),
        "{e}"
    );
    assert!(SweepSpec::from_toml_str(&big, "s.toml", true).is_ok());
}

#[test]
fn impossible_worlds_are_reported_when_redraws_run_out() {
    let text = PAPER
        .replace("keep_out = 10.0", "keep_out = 1000.0")
        .replace("seed = 2008", "seed = 2008\nmax_redraws = 20");
    let e = error(&text);
    assert!(
        e.starts_with("s.toml:32:1: sweep: world 0: no possible draw in 21 tries"),
        "{e}"
    );
}
