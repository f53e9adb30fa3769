//! The `nsb` binary on a swarm scenario (`scenarios/circle-swap.toml`):
//! check, the results table, the per-robot CSV (the library's run bit for
//! bit), the JSON summary, the SVG figure, the CSV table; and a refused
//! swarm file, which writes nothing.

use std::fs;
use std::path::{Path, PathBuf};

use assert_cmd::Command;
use nsb_core::Scheme;
use nsb_scenario::swarm::{SwarmScenario, simulate};
use predicates::prelude::*;

fn circle_swap() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/circle-swap.toml")
}

fn nsb() -> Command {
    Command::cargo_bin("nsb").unwrap()
}

#[test]
fn check_describes_the_swarm() {
    nsb()
        .arg("check")
        .arg(circle_swap())
        .assert()
        .success()
        .stdout(predicate::str::ends_with(
            "circle-swap.toml: ok (swarm scenario `circle-swap`: 24 robots, 1 static obstacle, \
             at most 1200 steps; schemes lcs, msc, nsb)\n",
        ));
}

#[test]
fn run_writes_the_table_the_per_robot_csv_the_summary_and_the_figure() {
    let out = tempfile::tempdir().unwrap();
    let done = nsb()
        .args(["run", "--scheme", "nsb", "--out"])
        .arg(out.path())
        .arg(circle_swap())
        .assert()
        .success()
        .stderr("wrote 3 files to ".to_owned() + &out.path().display().to_string() + "\n");
    let table = String::from_utf8(done.get_output().stdout.clone()).unwrap();
    let row = |label: &str| {
        table
            .lines()
            .find(|l| l.starts_with(label))
            .unwrap_or_else(|| panic!("no `{label}` row in\n{table}"))
            .split_whitespace()
            .last()
            .unwrap()
            .to_owned()
    };
    assert_eq!(row("arrived"), "24/24");
    assert_eq!(row("collisions (pair-steps)"), "0");
    assert_eq!(row("timed out"), "0");

    let s = SwarmScenario::from_path(&circle_swap()).unwrap();
    let run = simulate(&s, Scheme::Nsb);
    let csv = fs::read_to_string(out.path().join("circle-swap-nsb.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let at = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 24);
    for (i, r) in rows.iter().enumerate() {
        let robot = &run.robots[i];
        assert_eq!(r[at("robot")], i.to_string());
        assert_eq!(r[at("outcome")], "reached");
        let x: f64 = r[at("final_x")].parse().unwrap();
        let y: f64 = r[at("final_y")].parse().unwrap();
        assert_eq!(
            [x.to_bits(), y.to_bits()],
            robot.final_position.map(f64::to_bits)
        );
        let arrival: f64 = r[at("arrival_time")].parse().unwrap();
        assert_eq!(arrival, robot.arrival_step.unwrap() as f64 * s.dt());
    }
    let json: serde_json::Value = serde_json::from_str(
        &fs::read_to_string(out.path().join("circle-swap-summary.json")).unwrap(),
    )
    .unwrap();
    assert_eq!(json[0]["makespan"], run.report.makespan.unwrap());
    assert_eq!(json[0]["outcome"], "reached");
    assert_eq!(json[0]["robots"], 24);
    let svg = fs::read_to_string(out.path().join("circle-swap-trajectory.svg")).unwrap();
    assert!(svg.contains("nsb (24/24 arrived)"));
}

#[test]
fn the_csv_table_has_one_row_per_scheme() {
    let out = tempfile::tempdir().unwrap();
    let done = nsb()
        .args(["run", "--no-plots", "--format", "csv", "--out"])
        .arg(out.path())
        .arg(circle_swap())
        .assert()
        .success();
    let text = String::from_utf8(done.get_output().stdout.clone()).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert!(lines[0].starts_with("scheme,reached_goal,time_to_goal,outcome,steps,robots,"));
    assert_eq!(lines.len(), 4);
    let s = SwarmScenario::from_path(&circle_swap()).unwrap();
    for (line, scheme) in lines[1..].iter().zip(s.schemes()) {
        let r = simulate(&s, *scheme).report;
        let time = r
            .makespan
            .map_or(String::new(), |m| (m as f64 * s.dt()).to_string());
        let start = format!(
            "{},{},{time},{},{},24,{},{},{},",
            scheme.name(),
            r.reached == 24,
            if r.reached == 24 {
                "reached"
            } else {
                "timed_out"
            },
            r.steps,
            r.reached,
            r.stuck,
            r.timed_out
        );
        assert!(line.starts_with(&start), "{line} / {start}");
    }
    assert!(lines[1].starts_with("lcs,false,,timed_out,1200,24,0,0,24,"));
}

#[test]
fn a_refused_swarm_file_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("bad.toml");
    fs::write(
        &file,
        "[swarm]\nradius = 1.0\nmax_speed = 1.0\n\n[[swarm.circle]]\nn = 8\nradius = 1.0\n",
    )
    .unwrap();
    let out = dir.path().join("out");
    nsb()
        .arg("run")
        .arg(&file)
        .arg("--out")
        .arg(&out)
        .assert()
        .code(2)
        .stdout("")
        .stderr(predicate::str::contains(
            "bad.toml:5:1: swarm.circle[0]: robots 0 and 1 start",
        ));
    assert!(!out.exists());
}
