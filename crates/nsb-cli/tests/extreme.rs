//! Scenarios that pass validation but carry extreme numbers (a detection
//! zone of radius 1e308, a start at -1e308, an obstacle centre at 1e305):
//! `nsb run` ends with exit 0, every plot's coordinates are finite numbers on
//! the canvas, and what can be drawn is drawn.

use std::fs;
use std::path::{Path, PathBuf};
use std::time::Duration;

use assert_cmd::Command;
use nsb_scenario::scenario::Scenario;
use nsb_scenario::trace::{Row, Trace, simulate};

#[path = "common/svg.rs"]
mod svg;
use svg::texts;

fn scenario(name: &str) -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../scenarios")
        .join(format!("{name}.toml"));
    fs::read_to_string(path).unwrap()
}

/// `text` with each `(line start, new line)`: the line beginning with that
/// text replaced (the first such line only); fails if there is none.
fn edit(text: &str, changes: &[(&str, &str)]) -> String {
    let mut lines: Vec<String> = text.lines().map(str::to_owned).collect();
    for (start, new) in changes {
        let line = lines
            .iter_mut()
            .find(|l| l.starts_with(start))
            .unwrap_or_else(|| panic!("no line starting with {start:?}"));
        *line = (*new).to_owned();
    }
    lines.join("\n")
}

/// What `nsb run` made of a scenario: the SVG files by name, or `None` if
/// validation refused it.
type Outcome = Option<Vec<(String, String)>>;

/// Runs `toml` (every scheme, all plots): either exit 0 with plots that pass
/// [`assert_on_canvas`], or exit 2 with a `file:line:col: field: problem`
/// message and nothing written (the core may refuse magnitudes it cannot
/// honour). The timeout only turns a hang into a failure; it is no timing test.
fn run(toml: &str) -> Outcome {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("case.toml");
    fs::write(&file, toml).unwrap();
    let out = dir.path().join("out");
    let done = Command::cargo_bin("nsb")
        .unwrap()
        .arg("run")
        .arg(&file)
        .arg("--out")
        .arg(&out)
        .timeout(Duration::from_secs(300))
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&done.stderr);
    assert!(!stderr.contains("panicked"), "{stderr}");
    match done.status.code() {
        Some(0) => {}
        Some(2) => {
            let prefix = format!("error: {}:", file.display());
            assert!(stderr.starts_with(&prefix), "{stderr}");
            assert!(!out.exists(), "refused, yet wrote {}", out.display());
            return None;
        }
        code => panic!("exit {code:?}: {stderr}"),
    }
    let mut svgs: Vec<(String, String)> = fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "svg"))
        .map(|p: PathBuf| {
            let name = p.file_name().unwrap().to_string_lossy().into_owned();
            (name, fs::read_to_string(&p).unwrap())
        })
        .collect();
    svgs.sort();
    assert!(svgs.len() >= 6, "{svgs:?}");
    for (name, svg) in &svgs {
        assert_on_canvas(name, svg);
    }
    Some(svgs)
}

/// [`run`] for a scenario that must pass validation (its magnitudes are
/// within any limit the core might set, ~1e9).
fn run_valid(toml: &str) -> Vec<(String, String)> {
    run(toml).expect("a valid scenario")
}

fn svg<'a>(svgs: &'a [(String, String)], kind: &str) -> &'a str {
    let suffix = format!("-{kind}.svg");
    &svgs
        .iter()
        .find(|(n, _)| n.ends_with(&suffix))
        .unwrap_or_else(|| panic!("no {kind} figure"))
        .1
}

/// [`svg::check_on_canvas`], as an assertion.
fn assert_on_canvas(name: &str, svg: &str) {
    if let Err(e) = svg::check_on_canvas(name, svg) {
        panic!("{e}");
    }
}

/// A polyline in each scheme's colour (LCS red, MSC blue, NSB green): the paths.
fn draws_the_paths(svg: &str) -> bool {
    ["#D62728", "#1F77B4", "#2CA02C"].iter().all(|c| {
        svg.contains(&format!(
            "<polyline fill=\"none\" opacity=\"1\" stroke=\"{c}\""
        ))
    })
}

#[test]
fn a_huge_detection_zone_leaves_the_runs_in_view() {
    let mut drawn = 0;
    for base in ["collinear", "unicycle"] {
        for thr in ["1e9", "1e305", "1e308"] {
            let text = edit(&scenario(base), &[("thr = ", &format!("thr = {thr}"))]);
            let Some(svgs) = run(&text) else {
                assert_ne!(thr, "1e9", "{base}: thr = 1e9 refused");
                continue;
            };
            drawn += 1;
            let trajectory = svg(&svgs, "trajectory");
            assert!(draws_the_paths(trajectory), "{base} {thr}");
            // The view spans the runs from the start at x = 0 to the goal at x = 40.
            let labels = texts(trajectory);
            assert!(
                labels.contains(&"0.0") && labels.contains(&"40.0"),
                "{base} {thr}: {labels:?}"
            );
            // The distance panel fits the curves and marks thr as off the scale.
            let off = format!("thr = {thr} cm (off the scale)");
            assert!(
                texts(svg(&svgs, "distance")).contains(&off.as_str()),
                "{base} {thr}"
            );
        }
    }
    println!("{drawn} of 6 cases passed validation and were drawn");
}

#[test]
fn huge_zones_of_walls_and_boxes_are_cut_to_the_view() {
    for thr in ["1e9", "1e308"] {
        let text = scenario("corridor").replace("thr = 5.0", &format!("thr = {thr}"));
        if let Some(svgs) = run(&text) {
            assert!(draws_the_paths(svg(&svgs, "trajectory")), "{thr}");
        } else {
            assert_ne!(thr, "1e9");
        }
    }
    // A box and a wall reaching far out of the view.
    for far in ["1e9", "1e305"] {
        let text = edit(
            &scenario("corridor"),
            &[
                (
                    "vertices = [[18.0, 5.0]",
                    &format!(
                        "vertices = [[18.0, 5.0], [{far}, 5.0], [{far}, {far}], [18.0, 20.0]]"
                    ),
                ),
                ("b = [38.0, 8.0]", &format!("b = [38.0, {far}]")),
                ("position = [50.0, 0.0]", "position = [50.0, -30.0]"),
            ],
        );
        if let Some(svgs) = run(&text) {
            assert!(draws_the_paths(svg(&svgs, "trajectory")), "{far}");
        } else {
            assert_ne!(far, "1e9");
        }
    }
}

#[test]
fn runs_beyond_the_drawable_range_say_so_instead_of_plotting() {
    let text = edit(
        &scenario("collinear"),
        &[
            ("start = ", "start = [1e308, -1e308]"),
            ("position = ", "position = [-1e308, 1e308]"),
        ],
    );
    if let Some(svgs) = run(&text) {
        let note = "Nothing to plot: no position of the runs is finite and within ±1e15 cm.";
        assert!(texts(svg(&svgs, "trajectory")).contains(&note));
    }
    // Far out but within the drawable range: drawn where they are.
    let text = edit(
        &scenario("collinear"),
        &[
            ("start = ", "start = [-1e9, -1e9]"),
            ("centre = ", "centre = [-999999980.0, -1e9]"),
            ("position = ", "position = [-999999960.0, -1e9]"),
        ],
    );
    let svgs = run_valid(&text);
    assert!(draws_the_paths(svg(&svgs, "trajectory")));
    assert!(
        texts(svg(&svgs, "trajectory"))
            .iter()
            .any(|t| t.ends_with("e9"))
    );
}

#[test]
fn a_far_obstacle_or_goal_does_not_stretch_the_view() {
    for centre in [
        "[1e308, 0.0]",
        "[1e305, 0.0]",
        "[20.0, -1e305]",
        "[1e9, 0.0]",
    ] {
        let text = edit(
            &scenario("collinear"),
            &[("centre = ", &format!("centre = {centre}"))],
        );
        let Some(svgs) = run(&text) else {
            assert_ne!(centre, "[1e9, 0.0]");
            continue;
        };
        let trajectory = svg(&svgs, "trajectory");
        assert!(draws_the_paths(trajectory), "{centre}");
        assert!(
            texts(trajectory).contains(&"40.0"),
            "{centre}: the goal at x = 40 in view"
        );
    }
    for goal in ["[1e308, -3.0]", "[1e9, -3.0]"] {
        let text = edit(
            &scenario("paper"),
            &[("position = ", &format!("position = {goal}"))],
        );
        if let Some(svgs) = run(&text) {
            assert!(draws_the_paths(svg(&svgs, "trajectory")), "{goal}");
        }
    }
}

#[test]
fn an_obstacle_that_races_away_is_drawn_as_far_as_it_stays_in_view() {
    for v in ["1e300", "1e9"] {
        let text = edit(
            &scenario("moving"),
            &[("velocity = ", &format!("velocity = [0.0, -{v}]"))],
        );
        if let Some(svgs) = run(&text) {
            assert!(draws_the_paths(svg(&svgs, "trajectory")), "{v}");
        }
    }
}

#[test]
fn constant_and_huge_speeds_get_finite_axes() {
    // A far goal and a short run: the commanded speed is a constant 5.
    let text = edit(
        &scenario("paper"),
        &[
            ("position = ", "position = [1e9, 0.0]"),
            ("duration = ", "duration = 1.0"),
        ],
    );
    let svgs = run_valid(&text);
    let labels = texts(svg(&svgs, "velocity"));
    assert!(labels.contains(&"5.0"), "{labels:?}");
    // A goal gain of 1e300 without a speed limit: speeds beyond any axis.
    let text = edit(
        &scenario("paper"),
        &[
            ("speed_limit = ", ""),
            ("max_speed = ", ""),
            ("gain = 1.0", "gain = 1e300"),
        ],
    );
    run(&text);
}

/// The paper's runs, with `f` applied to every sample: values that no valid
/// scenario produces today, but which arithmetic might (the plots may not
/// rely on validation).
fn paper_traces(f: impl Fn(usize, &mut Row)) -> (Scenario, Vec<Trace>) {
    let s = Scenario::from_toml_str(&scenario("paper"), "paper.toml").unwrap();
    let mut traces: Vec<Trace> = s.schemes().iter().map(|&k| simulate(&s, k)).collect();
    for t in &mut traces {
        for (k, row) in t.samples.iter_mut().enumerate() {
            f(k, row);
        }
    }
    (s, traces)
}

fn figures(s: &Scenario, traces: &[Trace]) -> Vec<(String, String)> {
    let figs = nsb_cli::plot::render_all(s, traces).unwrap();
    let figs: Vec<(String, String)> = figs
        .into_iter()
        .map(|f| (format!("paper-{}.svg", f.kind), f.svg))
        .collect();
    for (name, svg) in &figs {
        assert_on_canvas(name, svg);
    }
    figs
}

#[test]
fn positions_that_overflowed_are_left_out_of_the_trajectory() {
    let junk = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 1e308, -f64::MAX];
    let (s, mut traces) = paper_traces(|k, r| {
        if k % 7 == 3 {
            r.position = [junk[k % junk.len()], 0.0];
        }
    });
    traces[0].final_position = [f64::NAN, f64::INFINITY];
    let figs = figures(&s, &traces);
    let trajectory = svg(&figs, "trajectory");
    assert!(draws_the_paths(trajectory));
    assert!(texts(trajectory).contains(&"40.0"));
    // No position left that can be drawn: the view is the start's, no path.
    let (s, traces) = paper_traces(|_, r| r.position = [1e308, f64::NAN]);
    let figs = figures(&s, &traces);
    let trajectory = svg(&figs, "trajectory");
    assert!(!draws_the_paths(trajectory));
    assert!(texts(trajectory).contains(&"start"));
}

#[test]
fn panels_whose_values_cannot_be_drawn_say_so() {
    let (s, traces) = paper_traces(|_, r| {
        r.command = [f64::INFINITY, f64::NAN];
        for task in &mut r.tasks {
            task.sigma = f64::INFINITY;
            task.velocity = [1e308, f64::NAN];
            task.activation = f64::NAN;
            task.theta = Some(f64::NEG_INFINITY);
            task.rng = Some(1e300);
        }
    });
    let figs = figures(&s, &traces);
    for kind in ["velocity", "angles", "activation"] {
        let note = "nothing to plot: no value finite and within ±1e15";
        assert!(texts(svg(&figs, kind)).contains(&note), "{kind}");
    }
    // Times beyond the axis, and samples missing their tasks and obstacles.
    let (s, traces) = paper_traces(|k, r| {
        r.t = 1e300 * k as f64;
        r.tasks.clear();
        r.obstacles.clear();
    });
    figures(&s, &traces);
}
