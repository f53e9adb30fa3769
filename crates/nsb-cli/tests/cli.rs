//! The `nsb` binary on every shipped scenario: exit code, table, files.

use std::fs;
use std::path::{Path, PathBuf};

use assert_cmd::Command;
use nsb_core::{Scheme, paper};
use nsb_scenario::scenario::{AnyScenario, Limits, Scenario};
use nsb_scenario::trace::simulate;
use predicates::prelude::*;

fn scenarios_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios")
}

fn shipped() -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = fs::read_dir(scenarios_dir())
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        // Sweep files (docs/sweep-format.md) are `nsb sweep`'s: tests/sweep.rs.
        .filter(|p| {
            !p.file_name()
                .is_some_and(|n| n.to_string_lossy().starts_with("sweep-"))
        })
        .collect();
    v.sort();
    v
}

fn nsb() -> Command {
    Command::cargo_bin("nsb").unwrap()
}

#[test]
fn the_required_scenarios_are_shipped() {
    let names: Vec<String> = shipped()
        .iter()
        .map(|p| p.file_stem().unwrap().to_string_lossy().into_owned())
        .collect();
    for required in [
        "paper",
        "collinear",
        "collinear-stuck",
        "collinear-wall",
        "field",
        "chatter",
        "unicycle",
        "corridor",
        "moving",
        "formation",
    ] {
        assert!(
            names.iter().any(|n| n == required),
            "{required}.toml missing: {names:?}"
        );
    }
}

#[test]
fn check_accepts_every_shipped_scenario() {
    for path in shipped() {
        nsb()
            .arg("check")
            .arg(&path)
            .assert()
            .success()
            .stdout(predicate::str::contains(": ok ("));
    }
}

#[test]
fn run_writes_table_csv_json_and_plots_for_every_shipped_scenario() {
    for path in shipped() {
        // Team scenarios write other columns and figures: tests/team.rs.
        let AnyScenario::Robot(s) = AnyScenario::from_path_with(&path, &Limits::default()).unwrap()
        else {
            continue;
        };
        let out = tempfile::tempdir().unwrap();
        nsb()
            .arg("run")
            .arg(&path)
            .arg("--out")
            .arg(out.path())
            .assert()
            .success()
            .stdout(predicate::str::contains("reached goal"))
            .stdout(predicate::str::contains("outcome"))
            .stdout(predicate::str::contains("time to goal [s]"))
            .stdout(predicate::str::contains("paper's convention"));
        for &scheme in s.schemes() {
            let trace = simulate(&s, scheme);
            let csv =
                fs::read_to_string(out.path().join(format!("{}-{}.csv", s.name, scheme))).unwrap();
            // Header plus one row per step.
            assert_eq!(
                csv.lines().count(),
                trace.samples.len() + 1,
                "{}",
                path.display()
            );
            assert!(
                !csv.contains("NaN") && !csv.contains("inf"),
                "{}",
                path.display()
            );
        }
        let json = fs::read_to_string(out.path().join(format!("{}-summary.json", s.name))).unwrap();
        let runs: serde_json::Value = serde_json::from_str(&json).unwrap();
        assert_eq!(runs.as_array().unwrap().len(), s.schemes().len());
        let figures = [
            ("trajectory", "x [cm]"),
            ("zoom", "y [cm]"),
            ("velocity", "speed [cm/s]"),
            ("distance", "σ [cm]"),
            ("angles", "angle [rad]"),
            ("activation", "activation level [-]"),
        ];
        let wheels = [("wheels", "speed [cm/s]")];
        let unicycle = matches!(s.model(), nsb_scenario::scenario::Model::Unicycle(_));
        let wheel_svg = out.path().join(format!("{}-wheels.svg", s.name));
        assert_eq!(wheel_svg.exists(), unicycle, "{}", path.display());
        let extra: &[(&str, &str)] = if unicycle { &wheels } else { &[] };
        for &(kind, unit) in figures.iter().chain(extra) {
            let svg =
                fs::read_to_string(out.path().join(format!("{}-{kind}.svg", s.name))).unwrap();
            assert!(
                svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"),
                "{kind}"
            );
            // Axis descriptions with units are SVG text, drawn by the viewer's own font.
            assert!(svg.contains("<text"), "{kind}");
            assert!(svg.contains(unit), "{kind}: axis unit {unit}");
            if !matches!(kind, "trajectory" | "zoom") {
                assert!(svg.contains("time t [s]"), "{kind}: time axis");
            }
        }
        // Atomic writes leave no temporary files behind.
        for e in fs::read_dir(out.path()).unwrap() {
            let name = e.unwrap().file_name().to_string_lossy().into_owned();
            assert!(!name.starts_with(".nsb-"), "left over: {name}");
        }
    }
}

#[test]
fn json_table_of_the_paper_equals_nsb_core_paper_run() {
    let out = tempfile::tempdir().unwrap();
    let assert = nsb()
        .args(["run", "--format", "json", "--scheme", "all", "--no-plots"])
        .arg(scenarios_dir().join("paper.toml"))
        .arg("--out")
        .arg(out.path())
        .assert()
        .success();
    let stdout = String::from_utf8(assert.get_output().stdout.clone()).unwrap();
    let runs: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    let runs = runs.as_array().unwrap();
    assert_eq!(runs.len(), 3);
    for (run, scheme) in runs.iter().zip([Scheme::Lcs, Scheme::Msc, Scheme::Nsb]) {
        let core = paper::run::<f64>(scheme);
        let keys: Vec<&str> = run
            .as_object()
            .unwrap()
            .keys()
            .map(|k| k.as_str())
            .collect();
        let mut expected = vec![
            "scheme",
            "reached_goal",
            "time_to_goal",
            "path_length",
            "min_clearance",
            "time_in_forbidden",
            "forbidden_entries",
            "first_detection_time",
            "first_forbidden_time",
            "steps",
            "outcome",
        ];
        let mut keys_sorted = keys.clone();
        keys_sorted.sort();
        expected.sort();
        assert_eq!(keys_sorted, expected);
        assert_eq!(run["scheme"], scheme.name());
        assert_eq!(run["steps"], core.steps());
        assert_eq!(run["reached_goal"], core.reached_goal());
        assert_eq!(run["outcome"], "reached");
        assert_eq!(run["time_to_goal"].as_f64(), core.time_to_goal());
        assert_eq!(run["path_length"].as_f64(), Some(core.path_length()));
        assert_eq!(run["min_clearance"][0].as_f64(), core.min_clearance(0));
        assert_eq!(run["forbidden_entries"], core.forbidden_entries());
        assert_eq!(
            run["first_detection_time"].as_f64(),
            core.first_detection().map(|k| core.time(k))
        );
        assert_eq!(
            run["first_forbidden_time"].as_f64(),
            core.first_forbidden().map(|k| core.time(k))
        );
    }
    // --no-plots: CSV and JSON only.
    assert!(!out.path().join("paper-trajectory.svg").exists());
    assert!(out.path().join("paper-nsb.csv").exists());
}

#[test]
fn csv_floats_read_back_bit_for_bit() {
    let out = tempfile::tempdir().unwrap();
    let path = scenarios_dir().join("paper.toml");
    nsb()
        .args(["run", "--scheme", "nsb", "--no-plots", "--out"])
        .arg(out.path())
        .arg(&path)
        .assert()
        .success();
    let s = Scenario::from_path(&path).unwrap();
    let trace = simulate(&s, Scheme::Nsb);
    let csv = fs::read_to_string(out.path().join("paper-nsb.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(
        header,
        [
            "t",
            "x",
            "y",
            "vx",
            "vy",
            "obstacle_sigma",
            "obstacle_vx",
            "obstacle_vy",
            "obstacle_active",
            "obstacle_theta",
            "obstacle_rng",
            "goal_sigma",
            "goal_vx",
            "goal_vy",
            "goal_active"
        ]
    );
    for (line, row) in lines.zip(&trace.samples) {
        let cells: Vec<f64> = line.split(',').map(|c| c.parse().unwrap()).collect();
        let o = &row.tasks[0];
        let expected = [
            row.t,
            row.position[0],
            row.position[1],
            row.command[0],
            row.command[1],
            o.sigma,
            o.velocity[0],
            o.velocity[1],
            o.activation,
            o.theta.unwrap(),
            o.rng.unwrap(),
            row.tasks[1].sigma,
            row.tasks[1].velocity[0],
            row.tasks[1].velocity[1],
            row.tasks[1].activation,
        ];
        assert_eq!(cells.len(), expected.len());
        for (c, e) in cells.iter().zip(expected) {
            assert_eq!(c.to_bits(), e.to_bits(), "{line}");
        }
    }
}

#[test]
fn csv_format_prints_one_row_per_scheme() {
    let out = tempfile::tempdir().unwrap();
    nsb()
        .args(["run", "--format", "csv", "--no-plots", "--out"])
        .arg(out.path())
        .arg(scenarios_dir().join("field.toml"))
        .assert()
        .success()
        .stdout(predicate::str::starts_with(
            "scheme,reached_goal,time_to_goal,path_length,min_clearance_rock,min_clearance_pillar,",
        ))
        .stdout(predicate::str::contains("\nnsb-strict,true,"));
}

#[test]
fn collinear_without_a_remedy_is_a_local_minimum_reported_stuck() {
    let s = Scenario::from_path(&scenarios_dir().join("collinear-stuck.toml")).unwrap();
    let max_steps = (s.duration() / s.dt()).ceil() as usize;
    for &scheme in s.schemes() {
        let t = simulate(&s, scheme);
        assert_eq!(t.summary.outcome, "stuck", "{scheme}");
        assert!(
            !t.summary.reached_goal,
            "{scheme} escaped the local minimum"
        );
        // The stall detector ends the run long before the time limit.
        assert!(
            t.summary.steps < max_steps / 4,
            "{scheme}: {}",
            t.summary.steps
        );
        // Stopped in front of the obstacle, on the start–goal line.
        assert!(
            t.final_position[0] < 20.0,
            "{scheme}: {:?}",
            t.final_position
        );
        assert!(
            t.final_position[1].abs() < 1e-9,
            "{scheme}: {:?}",
            t.final_position
        );
    }
}

#[test]
fn hysteresis_and_smooth_activation_remove_the_chattering() {
    let switches = |file: &str| {
        let s = Scenario::from_path(&scenarios_dir().join(file)).unwrap();
        let t = simulate(&s, Scheme::Nsb);
        assert!(t.summary.reached_goal, "{file}");
        t.activation_switches(0)
    };
    let geometric = switches("paper.toml");
    let hysteresis = switches("chatter.toml");
    let smooth = switches("chatter-smooth.toml");
    assert!(geometric >= 10, "the paper's rule chatters: {geometric}");
    // On once when the robot reaches the circle, off once when it leaves.
    assert_eq!(hysteresis, 2);
    assert_eq!(smooth, 2);
}

#[test]
fn field_is_crossed_by_every_scheme_keeping_clear_of_every_obstacle() {
    let s = Scenario::from_path(&scenarios_dir().join("field.toml")).unwrap();
    let obstacles = s.obstacles();
    assert!(obstacles.len() >= 3);
    let mut radii: Vec<f64> = obstacles.iter().map(|o| o.radius).collect();
    radii.dedup();
    assert!(radii.len() >= 3, "different radii: {radii:?}");
    for &scheme in s.schemes() {
        let t = simulate(&s, scheme);
        assert!(t.summary.reached_goal, "{scheme}");
        for (c, o) in t.summary.min_clearance.iter().zip(&obstacles) {
            assert!(*c > 0.0, "{scheme} hit {}", o.name);
        }
    }
}

#[test]
fn help_shows_examples_and_exit_codes() {
    for args in [
        vec!["--help"],
        vec!["run", "--help"],
        vec!["check", "--help"],
    ] {
        nsb()
            .args(&args)
            .assert()
            .success()
            .stdout(predicate::str::contains("Examples:"))
            .stdout(predicate::str::contains("Exit codes").or(predicate::str::contains("exits 2")));
    }
}

#[test]
fn unwritable_output_directory_is_a_runtime_error() {
    let dir = tempfile::tempdir().unwrap();
    let blocker = dir.path().join("file");
    fs::write(&blocker, "not a directory").unwrap();
    nsb()
        .arg("run")
        .arg(scenarios_dir().join("paper.toml"))
        .arg("--out")
        .arg(blocker.join("sub"))
        .assert()
        .code(1)
        .stderr(predicate::str::contains(
            "cannot create the output directory",
        ));
}

#[test]
fn readme_shows_the_real_paper_table() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let readme = fs::read_to_string(root.join("README.md")).unwrap();
    let section = &readme[readme.find("## Results: the paper's scenario").unwrap()..];
    let start = section.find("```text\n").unwrap() + "```text\n".len();
    let block = &section[start..start + section[start..].find("```").unwrap()];
    let out = tempfile::tempdir().unwrap();
    let assert = nsb()
        .current_dir(&root)
        .args(["run", "scenarios/paper.toml", "--no-plots", "--out"])
        .arg(out.path())
        .assert()
        .success();
    let stdout = String::from_utf8(assert.get_output().stdout.clone()).unwrap();
    assert_eq!(
        block, stdout,
        "README.md is out of date: paste the output of `nsb run scenarios/paper.toml`"
    );
}

#[test]
fn readme_beyond_the_paper_quotes_real_runs() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let readme = fs::read_to_string(root.join("README.md")).unwrap();
    let start = readme.find("## Beyond the paper").unwrap();
    let section = &readme[start..start + readme[start..].find("\n## Layout").unwrap()];
    // (scenario, scheme, what the README says) — each checked against a fresh run.
    let time = |file: &str, scheme: Scheme| {
        let s = Scenario::from_path(&scenarios_dir().join(file)).unwrap();
        simulate(&s, scheme).summary
    };
    let t = |x: Option<f64>| format!("{:.2} s", x.unwrap());
    let c = |x: f64| format!("{x:.3}");
    let u = time("unicycle.toml", Scheme::Nsb);
    let claims = [
        t(u.time_to_goal),
        format!("min clearance {} cm", c(u.min_clearance[0])),
        t(time("unicycle.toml", Scheme::Msc).time_to_goal),
        t(time("unicycle.toml", Scheme::Lcs).time_to_goal),
        t(time("corridor.toml", Scheme::Nsb).time_to_goal),
        {
            let m = time("corridor.toml", Scheme::Nsb).min_clearance;
            format!("{} / {} / {} cm", c(m[0]), c(m[1]), c(m[2]))
        },
        format!(
            "after {} steps",
            time("collinear-stuck.toml", Scheme::Nsb).steps
        ),
        t(time("collinear.toml", Scheme::Nsb).time_to_goal),
        t(time("collinear-wall.toml", Scheme::Nsb).time_to_goal),
        t(time("moving.toml", Scheme::Nsb).time_to_goal),
        format!(
            "min clearance {} cm",
            c(time("moving.toml", Scheme::Nsb).min_clearance[0])
        ),
    ];
    for claim in claims {
        assert!(
            section.contains(&claim),
            "README.md `Beyond the paper` lacks `{claim}`"
        );
    }
    for s in ["lcs", "msc", "nsb", "nsb-strict"] {
        let scheme: Scheme = s.parse().unwrap();
        assert_eq!(time("collinear-stuck.toml", scheme).outcome, "stuck", "{s}");
        assert_eq!(time("collinear.toml", scheme).outcome, "reached", "{s}");
    }
}

/// A goal ranked above an obstacle is valid but hides it under NSB: `check`
/// and `run` say so on stderr (and still succeed); shipped scenarios never warn.
#[test]
fn a_goal_above_other_tasks_is_warned_about() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("upside-down.toml");
    fs::write(
        &file,
        "[robot]\nstart = [0.0, 0.0]\n\n[[tasks]]\nkind = \"goal\"\nposition = [40.0, -3.0]\n\n\
         [[tasks]]\nkind = \"obstacle\"\ncentre = [20.0, -5.0]\nd = 8.0\nthr = 10.0\n",
    )
    .unwrap();
    let warning = format!(
        "warning: {}:5:8: tasks[0]: task `goal` has full rank",
        file.display()
    );
    nsb()
        .arg("check")
        .arg(&file)
        .assert()
        .success()
        .stderr(predicate::str::starts_with(warning.clone()));
    nsb()
        .args(["run", "--no-plots", "--scheme", "nsb", "--out"])
        .arg(dir.path().join("out"))
        .arg(&file)
        .assert()
        .success()
        .stderr(predicate::str::contains(warning));
    for s in shipped() {
        nsb()
            .arg("check")
            .arg(&s)
            .assert()
            .success()
            .stderr(predicate::str::is_empty());
    }
}
