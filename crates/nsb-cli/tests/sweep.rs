//! `nsb sweep`: the files it writes, the same bytes for any `--jobs`, an
//! exported world that `nsb run` reproduces, Ctrl-C, and bad input refused
//! with exit 2, `file:line:col: field`, and nothing written.

use std::fs;
use std::path::{Path, PathBuf};

use assert_cmd::Command;
use predicates::prelude::*;

const PAPER: &str = include_str!("../../../scenarios/sweep-paper.toml");

/// The shipped sweep with `worlds` worlds, written to `dir/s.toml`.
fn sweep_file(dir: &Path, worlds: usize, extra: &str) -> PathBuf {
    let text = PAPER.replace("worlds = 10000", &format!("worlds = {worlds}")) + extra;
    let file = dir.join("s.toml");
    fs::write(&file, text).unwrap();
    file
}

fn nsb() -> Command {
    Command::cargo_bin("nsb").unwrap()
}

fn read(path: PathBuf) -> String {
    fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// A CSV as rows of cells, the header first.
fn csv(text: &str) -> Vec<Vec<String>> {
    text.lines()
        .map(|l| l.split(',').map(str::to_owned).collect())
        .collect()
}

#[test]
fn a_sweep_writes_runs_summary_and_figures() {
    let dir = tempfile::tempdir().unwrap();
    let file = sweep_file(
        dir.path(),
        8,
        "\n[[sweep.grid]]\nfield = \"obstacles.gain\"\nvalues = [5.0, 10.0]\n",
    );
    let out = dir.path().join("out");
    nsb()
        .arg("sweep")
        .arg(&file)
        .arg("--out")
        .arg(&out)
        .assert()
        .success()
        .stdout(predicate::str::contains("success %"))
        .stderr(predicate::str::contains("48 runs in"));
    let mut names: Vec<String> = fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect();
    names.sort();
    assert_eq!(
        names,
        [
            "runs.csv",
            "success-obstacles.gain.svg",
            "summary.csv",
            "summary.json",
            "time-to-goal-ecdf.svg"
        ]
    );
    let runs = csv(&read(out.join("runs.csv")));
    assert_eq!(runs.len(), 1 + 8 * 2 * 3);
    let col = |name: &str| runs[0].iter().position(|h| h == name).unwrap();
    let (gain, scheme, reached) = (col("obstacles.gain"), col("scheme"), col("reached_goal"));
    // summary.csv's counts are those of runs.csv's rows.
    let summary = csv(&read(out.join("summary.csv")));
    assert_eq!(summary.len(), 1 + 2 * 3);
    let s_col = |name: &str| summary[0].iter().position(|h| h == name).unwrap();
    for g in &summary[1..] {
        let of: Vec<&Vec<String>> = runs[1..]
            .iter()
            .filter(|r| r[gain] == g[s_col("obstacles.gain")] && r[scheme] == g[s_col("scheme")])
            .collect();
        assert_eq!(of.len().to_string(), g[s_col("runs")]);
        let k = of.iter().filter(|r| r[reached] == "true").count();
        assert_eq!(k.to_string(), g[s_col("reached")]);
    }
    let json: serde_json::Value = serde_json::from_str(&read(out.join("summary.json"))).unwrap();
    assert_eq!(json["complete"], true);
    assert_eq!(json["worlds_done"], 8);
    assert_eq!(json["groups"].as_array().unwrap().len(), 6);
    assert!(!read(out.join("runs.csv")).contains("NaN"));
    // A second run says it overwrites.
    nsb()
        .arg("sweep")
        .arg(&file)
        .arg("--out")
        .arg(&out)
        .arg("--no-plots")
        .assert()
        .success()
        .stderr(predicate::str::contains("they are overwritten"));
}

#[test]
fn any_number_of_jobs_writes_the_same_bytes() {
    let dir = tempfile::tempdir().unwrap();
    let file = sweep_file(dir.path(), 10, "");
    let outputs: Vec<Vec<String>> = ["1", "2", "3"]
        .iter()
        .map(|jobs| {
            let out = dir.path().join(format!("out{jobs}"));
            nsb()
                .arg("sweep")
                .arg(&file)
                .args(["--jobs", jobs, "--no-plots", "--out"])
                .arg(&out)
                .assert()
                .success();
            ["runs.csv", "summary.csv", "summary.json"]
                .iter()
                .map(|f| read(out.join(f)))
                .collect()
        })
        .collect();
    assert_eq!(outputs[0], outputs[1]);
    assert_eq!(outputs[0], outputs[2]);
}

#[test]
fn nsb_run_reproduces_an_exported_world() {
    let dir = tempfile::tempdir().unwrap();
    let file = sweep_file(dir.path(), 6, "");
    let out = dir.path().join("out");
    nsb()
        .arg("sweep")
        .arg(&file)
        .args(["--no-plots", "--out"])
        .arg(&out)
        .assert()
        .success();
    let runs = csv(&read(out.join("runs.csv")));
    let col = |name: &str| runs[0].iter().position(|h| h == name).unwrap();
    let worlds = dir.path().join("worlds");
    let listed = nsb()
        .arg("sweep")
        .arg(&file)
        .args(["--export", "4", "--out"])
        .arg(&worlds)
        .assert()
        .success();
    let exported = worlds.join("sweep-paper-world4.toml");
    assert_eq!(
        String::from_utf8(listed.get_output().stdout.clone()).unwrap(),
        format!("{}\n", exported.display())
    );
    // `nsb run`'s CSV table writes floats as runs.csv does (shortest
    // round-trip), so equal cells are equal numbers.
    let single = nsb()
        .arg("run")
        .arg(&exported)
        .args(["--format", "csv", "--no-plots", "--out"])
        .arg(dir.path().join("single"))
        .assert()
        .success();
    let table = csv(&String::from_utf8(single.get_output().stdout.clone()).unwrap());
    let rows: Vec<&Vec<String>> = runs[1..]
        .iter()
        .filter(|r| r[col("world")] == "4")
        .collect();
    assert_eq!(rows.len(), 3);
    assert_eq!(table.len(), 1 + 3);
    for (row, summary) in rows.iter().zip(&table[1..]) {
        let mut clearances = Vec::new();
        for (name, cell) in table[0].iter().zip(summary) {
            if name.starts_with("min_clearance_") {
                clearances.push(cell.as_str());
            } else {
                assert_eq!(&row[col(name)], cell, "{name}");
            }
        }
        assert!(!clearances.is_empty());
        assert_eq!(row[col("min_clearances")], clearances.join(";"));
    }
}

#[cfg(unix)]
#[test]
fn ctrl_c_keeps_the_complete_worlds() {
    let dir = tempfile::tempdir().unwrap();
    // Far more worlds than run before the signal arrives.
    let file = sweep_file(dir.path(), 300_000, "");
    let out = dir.path().join("out");
    let child = std::process::Command::new(assert_cmd::cargo::cargo_bin("nsb"))
        .arg("sweep")
        .arg(&file)
        .args(["--force", "--no-plots", "--jobs", "2", "--out"])
        .arg(&out)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(std::time::Duration::from_millis(1500));
    let sent = std::process::Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(sent.success());
    let output = child.wait_with_output().unwrap();
    let stderr = String::from_utf8(output.stderr).unwrap();
    assert_eq!(output.status.code(), Some(130), "{stderr}");
    assert!(stderr.contains("interrupted:"), "{stderr}");
    let json: serde_json::Value = serde_json::from_str(&read(out.join("summary.json"))).unwrap();
    assert_eq!(json["complete"], false);
    let done = json["worlds_done"].as_u64().unwrap();
    assert!(done > 0 && done < 300_000, "{done}");
    let runs = read(out.join("runs.csv"));
    assert_eq!(runs.lines().count() as u64, 1 + done * 3);
}

/// Runs `nsb sweep` on `text` (as `bad.toml`) with `args` and checks it
/// exits 2 with one line holding every fragment, writing nothing.
fn refuses(text: &str, args: &[&str], fragments: &[&str]) {
    let dir = tempfile::tempdir().unwrap();
    fs::write(dir.path().join("bad.toml"), text).unwrap();
    let out = dir.path().join("out");
    let assert = nsb()
        .current_dir(dir.path())
        .args(["sweep", "bad.toml", "--out"])
        .arg(&out)
        .args(args)
        .assert()
        .code(2)
        .stdout(predicate::str::is_empty());
    let stderr = String::from_utf8(assert.get_output().stderr.clone()).unwrap();
    assert!(stderr.starts_with("error: "), "{stderr}");
    assert_eq!(stderr.lines().count(), 1, "not one line: {stderr}");
    for f in fragments {
        assert!(stderr.contains(f), "missing `{f}` in: {stderr}");
    }
    assert!(!out.exists(), "wrote output for bad input");
}

fn paper_with(from: &str, to: &str) -> String {
    assert!(PAPER.contains(from), "{from}");
    PAPER.replacen(from, to, 1)
}

#[test]
fn bad_sweep_sections_are_refused_naming_the_field() {
    refuses(
        &paper_with("radius = [0.0, 3.0]", "radius = [3.0, 0.0]"),
        &[],
        &["bad.toml:49:10: sweep.obstacles.radius: min 3 is above max 0: an empty range"],
    );
    refuses(
        &paper_with("min = [35.0, -8.0]", "min = [46.0, -8.0]"),
        &[],
        &["bad.toml:42:7: sweep.goal.max[0]: max 45 is below min 46"],
    );
    refuses(
        &paper_with("count = [1, 3]", "count = [-2, 3]"),
        &[],
        &["bad.toml:46:9: sweep.obstacles.count: -2 is negative"],
    );
    refuses(
        &paper_with("count = [1, 3]", "count = [1.5, 3]"),
        &[],
        &["sweep.obstacles.count: expected whole numbers"],
    );
    refuses(
        &paper_with("worlds = 10000", "worlds = -5"),
        &[],
        &["bad.toml:33:10: sweep.worlds: -5 is out of range; allowed range: [1, "],
    );
    refuses(
        &paper_with("seed = 2008", "seed = -1"),
        &[],
        &["bad.toml:34:8: sweep.seed: -1 is out of range"],
    );
    refuses(
        &paper_with("seed = 2008", "seed = 99999999999999999999"),
        &[],
        &["bad.toml:34:8: sweep.seed:"],
    );
    refuses(
        &paper_with(
            "[sweep.start]\nmin",
            "[sweep.start]\nmiddle = [0.0, 0.0]\nmin",
        ),
        &[],
        &["bad.toml:37:1: sweep.start.middle: unknown field `middle`"],
    );
    refuses(
        &paper_with("worlds = 10000", "worlds = = 3"),
        &[],
        &["bad.toml:33:10: sweep.worlds: "],
    );
    refuses(
        &paper_with(
            "[sweep.obstacles.task]",
            "[sweep.obstacles.task]\ncentre = [1.0, 2.0]",
        ),
        &[],
        &["sweep.obstacles.task.centre: set by the sweep"],
    );
    refuses(
        &PAPER
            .replace("[sweep]", "[sweep]\nmax_redraws = 3")
            .replace("keep_out = 10.0", "keep_out = 900.0"),
        &[],
        &["sweep: world 0: no possible draw in 4 tries"],
    );
}

#[test]
fn bad_grids_and_run_counts_are_refused() {
    let grid = |axis: &str| PAPER.to_owned() + "\n[[sweep.grid]]\n" + axis;
    refuses(
        &grid("field = \"obstacles.d\"\nvalues = [8.0, 12.0]\n"),
        &[],
        &[
            "bad.toml:64:16: sweep.grid[0]: obstacles.d = 12 makes world 0 invalid",
            "thr",
        ],
    );
    refuses(
        &grid("field = \"robot.wings\"\nvalues = [1.0]\n"),
        &[],
        &[
            "sweep.grid[0]: robot.wings = 1 makes world 0 invalid",
            "unknown field `wings`",
        ],
    );
    refuses(
        &grid("field = \"speed\"\nvalues = [1.0]\n"),
        &[],
        &["bad.toml:63:9: sweep.grid[0].field: `speed` is not a field path"],
    );
    refuses(
        &grid("field = \"simulation.dt\"\nfrom = 0.1\nto = 0.1\nsteps = 2\n"),
        &[],
        &["sweep.grid[0].to: 0.1 is not above from = 0.1: an empty range"],
    );
    refuses(
        &grid("field = \"simulation.dt\"\nfrom = 0.01\nto = 0.1\nsteps = -3\n"),
        &[],
        &["sweep.grid[0].steps: -3 is out of range"],
    );
    // 10 000 worlds × 40 points × 3 schemes: past the limit without --force.
    refuses(
        &grid("field = \"obstacles.gain\"\nfrom = 1.0\nto = 40.0\nsteps = 40\n"),
        &[],
        &[
            "sweep.worlds: 10000 worlds × 40 grid points × 3 schemes = 1200000 runs, more than the limit of 1000000; pass --force",
        ],
    );
    // The base scenario's own errors keep their place in the sweep file.
    refuses(
        &paper_with("speed_limit = 5.0 ", "speed_limit = -5.0"),
        &[],
        &["bad.toml:16:15: robot.speed_limit: `speed_limit` = -5 is out of range"],
    );
    refuses(
        PAPER.split("[sweep]").next().unwrap(),
        &[],
        &["bad.toml:1:1: sweep: missing: a sweep file needs a [sweep] table"],
    );
    refuses(
        PAPER,
        &["--export", "10000"],
        &["--export 10000: the sweep has 10000 worlds (0 to 9999)"],
    );
    nsb()
        .args(["sweep", "x.toml", "--jobs", "0"])
        .assert()
        .code(2)
        .stderr(predicate::str::contains(
            "invalid value '0' for '--jobs <N>'",
        ));
}
