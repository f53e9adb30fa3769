//! The `nsb` binary on a team scenario (`scenarios/formation.toml`): check,
//! the results table (the same as the file's comments state), the per-step
//! CSV (every cell finite, the positions bit for bit those of the library's
//! run), the JSON summary and the SVG figures; and a refused team file.

use std::fs;
use std::path::{Path, PathBuf};

use assert_cmd::Command;
use nsb_core::Scheme;
use nsb_scenario::team::{TeamScenario, simulate};
use predicates::prelude::*;

fn formation_path() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/formation.toml")
}

fn nsb() -> Command {
    Command::cargo_bin("nsb").unwrap()
}

#[test]
fn check_describes_the_team() {
    nsb()
        .arg("check")
        .arg(formation_path())
        .assert()
        .success()
        .stderr(predicate::str::is_empty())
        .stdout(predicate::str::ends_with(
            "formation.toml: ok (team scenario `formation`: 4 robots, 5 tasks (16 in the \
             controller), 2 obstacles; schemes lcs, msc, nsb)\n",
        ));
}

/// `nsb run` into a fresh directory: the directory and stdout.
fn run(args: &[&str]) -> (tempfile::TempDir, String) {
    let out = tempfile::tempdir().unwrap();
    let done = nsb()
        .arg("run")
        .arg(formation_path())
        .arg("--out")
        .arg(out.path())
        .args(args)
        .assert()
        .success();
    let stdout = String::from_utf8(done.get_output().stdout.clone()).unwrap();
    (out, stdout)
}

#[test]
fn the_table_is_the_one_the_file_documents() {
    let (_, stdout) = run(&["--no-plots"]);
    let text = fs::read_to_string(formation_path()).unwrap();
    // The comment block after the line naming the command, up to the first
    // empty comment line after it.
    let documented: Vec<&str> = text
        .lines()
        .skip_while(|l| !l.contains("`nsb run scenarios/formation.toml`"))
        .skip(2)
        .take_while(|l| *l != "#")
        .map(|l| l.strip_prefix("#   ").expect("a table line"))
        .collect();
    assert!(documented.len() >= 10, "{documented:?}");
    let printed: Vec<&str> = stdout.lines().map(str::trim_end).collect();
    for line in documented {
        assert!(
            printed.contains(&line.trim_end()),
            "formation.toml documents\n{line}\nbut the run prints\n{stdout}"
        );
    }
}

#[test]
fn run_writes_finite_csv_json_and_figures() {
    let (out, stdout) = run(&[]);
    assert!(stdout.contains("team scenario `formation`"), "{stdout}");
    let s = TeamScenario::from_path(&formation_path()).unwrap();
    let mut names: Vec<String> = fs::read_dir(out.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(
        names,
        [
            "formation-barycenter-error.svg",
            "formation-distance.svg",
            "formation-formation-error.svg",
            "formation-lcs.csv",
            "formation-msc.csv",
            "formation-nsb.csv",
            "formation-summary.json",
            "formation-trajectory.svg",
        ]
    );
    for &scheme in s.schemes() {
        let trace = simulate(&s, scheme);
        let csv = fs::read_to_string(out.path().join(format!("formation-{scheme}.csv"))).unwrap();
        let mut lines = csv.lines();
        let header: Vec<&str> = lines.next().unwrap().split(',').collect();
        // t, 4 per robot, the two errors, then per task its activation and,
        // for the 4 + 4 obstacle and 6 keep-apart tasks, its σ.
        assert_eq!(header.len(), 1 + 4 * 4 + 2 + 16 + 14);
        assert_eq!(&header[..5], ["t", "x0", "y0", "vx0", "vy0"]);
        let rows: Vec<Vec<f64>> = lines
            .map(|l| {
                l.split(',')
                    .map(|c| c.parse::<f64>().unwrap_or(f64::NAN))
                    .collect()
            })
            .collect();
        assert_eq!(rows.len(), trace.samples.len(), "{scheme}");
        for (row, sample) in rows.iter().zip(&trace.samples) {
            assert_eq!(row.len(), header.len());
            assert!(row.iter().all(|x| x.is_finite()), "{scheme}: {row:?}");
            for (i, p) in sample.positions.iter().enumerate() {
                assert_eq!(row[1 + 4 * i].to_bits(), p[0].to_bits());
                assert_eq!(row[2 + 4 * i].to_bits(), p[1].to_bits());
            }
            let at = |name: &str| row[header.iter().position(|h| *h == name).unwrap()];
            assert_eq!(at("formation_error"), sample.formation_error.unwrap());
            assert_eq!(at("rock_r1_sigma"), sample.tasks[1].sigma);
        }
    }
    let json = fs::read_to_string(out.path().join("formation-summary.json")).unwrap();
    let runs: serde_json::Value = serde_json::from_str(&json).unwrap();
    let runs = runs.as_array().unwrap();
    assert_eq!(runs.len(), 3);
    let nsb = &runs[2];
    assert_eq!(nsb["scheme"], "nsb");
    assert_eq!(nsb["outcome"], "reached");
    assert_eq!(nsb["min_clearance"].as_array().unwrap().len(), 2);
    assert_eq!(nsb["min_clearance"][0].as_array().unwrap().len(), 4);
    assert_eq!(nsb["collisions"], 0);
    assert!(nsb["min_robot_distance"].as_f64().unwrap().is_finite());
    for (kind, label) in [
        ("trajectory", "x [cm]"),
        ("formation-error", "‖σ̃_f‖ [cm]"),
        ("barycenter-error", "‖σ̃_b‖ [cm]"),
        ("distance", "σ [cm]"),
    ] {
        let svg = fs::read_to_string(out.path().join(format!("formation-{kind}.svg"))).unwrap();
        assert!(
            svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"),
            "{kind}"
        );
        assert!(svg.contains(label), "{kind}: {label}");
        assert!(!svg.contains("NaN") && !svg.contains("inf"), "{kind}");
        if kind != "trajectory" {
            assert!(svg.contains("time t [s]"), "{kind}");
            for scheme in ["lcs", "msc", "nsb"] {
                // plotters writes a text element's content on a line of its own.
                assert!(
                    svg.contains(&format!("\n{scheme}\n")),
                    "{kind}: legend {scheme}"
                );
            }
        }
    }
}

#[test]
fn json_and_csv_tables_and_one_scheme() {
    let (out, stdout) = run(&["--no-plots", "--scheme", "nsb", "--format", "json"]);
    let runs: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    assert_eq!(runs.as_array().unwrap().len(), 1);
    assert_eq!(runs[0]["scheme"], "nsb");
    assert_eq!(fs::read_dir(out.path()).unwrap().count(), 2);
    let (_, stdout) = run(&["--no-plots", "--format", "csv"]);
    let mut lines = stdout.lines();
    let header = lines.next().unwrap();
    assert!(
        header.starts_with("scheme,reached_goal,time_to_goal,outcome,steps,min_clearance_rock_r0,"),
        "{header}"
    );
    let nsb = lines.find(|l| l.starts_with("nsb,")).unwrap();
    assert!(nsb.starts_with("nsb,true,"), "{nsb}");
    assert_eq!(nsb.split(',').count(), header.split(',').count());
    let s = TeamScenario::from_path(&formation_path()).unwrap();
    let steps = simulate(&s, Scheme::Nsb).summary.steps;
    assert!(nsb.contains(&format!(",reached,{steps},")), "{nsb}");
}

#[test]
fn a_bad_team_file_is_refused_with_its_place() {
    let dir = tempfile::tempdir().unwrap();
    let text = fs::read_to_string(formation_path())
        .unwrap()
        .replace("thr = 12.0", "thr = 12.0\npairs = [[0, 7]]");
    let file = dir.path().join("bad.toml");
    fs::write(&file, text).unwrap();
    let line = fs::read_to_string(&file)
        .unwrap()
        .lines()
        .position(|l| l.starts_with("pairs"))
        .unwrap()
        + 1;
    nsb()
        .current_dir(dir.path())
        .args(["run", "bad.toml", "--out", "out"])
        .assert()
        .code(2)
        .stdout(predicate::str::is_empty())
        .stderr(format!(
            "error: bad.toml:{line}:14: tasks[2].pairs[0][1]: robot 7 does not exist: the team \
             has 4 robots (0 to 3)\n"
        ));
    assert!(!dir.path().join("out").exists());
}
