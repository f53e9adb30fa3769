//! How a finished `nsb run` of a mutated file is judged: exit 0 with whole,
//! finite outputs, or exit 2 with a one-line `file:line:col: field: problem`
//! message and nothing written. Anything else is a failure, described.

use std::fs;
use std::path::Path;

use serde_json::{Map, Value};

use crate::svg;

/// What a case that passed came to.
pub enum Verdict {
    /// Exit 2 with a proper message and no output: the message's line and field.
    Refused {
        /// The 1-based line the message points at.
        line: usize,
        /// The field it names.
        field: String,
        /// The whole message.
        message: String,
    },
    /// Exit 0 with whole, finite outputs; the `outcome` of each run.
    Ran(Vec<String>),
}

/// The figures `nsb run` may write, and those it always writes.
const FIGURES: [&str; 7] = [
    "trajectory",
    "zoom",
    "velocity",
    "distance",
    "angles",
    "activation",
    "wheels",
];
/// The figures `nsb run` may write for a team (`[team]`) scenario.
const TEAM_FIGURES: [&str; 4] = [
    "trajectory",
    "formation-error",
    "barycenter-error",
    "distance",
];
/// The figures `nsb run` writes for a swarm (`[swarm]`) scenario.
const SWARM_FIGURES: [&str; 1] = ["trajectory"];
const OUTCOMES: [&str; 4] = ["reached", "stuck", "timed_out", "diverged"];

/// Judges a run of `file` into `out` (which did not exist before) that
/// exited with `code`.
pub fn judge(
    code: Option<i32>,
    stdout: &str,
    stderr: &str,
    file: &Path,
    out: &Path,
) -> Result<Verdict, String> {
    if stderr.contains("panicked") {
        return Err(format!("panic: {}", stderr.trim_end()));
    }
    match code {
        Some(2) => refused(stdout, stderr, file, out),
        Some(0) => ran(stdout, stderr, out).map(Verdict::Ran),
        other => Err(format!("exit {other:?}: {}", stderr.trim_end())),
    }
}

fn refused(stdout: &str, stderr: &str, file: &Path, out: &Path) -> Result<Verdict, String> {
    let bad = |why: &str| Err(format!("exit 2, {why}: {stderr:?}"));
    if !stdout.is_empty() {
        return bad("yet wrote to stdout");
    }
    if out.exists() {
        return bad("yet created the output directory");
    }
    let Some(line) = stderr.strip_suffix('\n').filter(|l| !l.contains('\n')) else {
        return bad("not one line");
    };
    let Some(rest) = line.strip_prefix(&format!("error: {}:", file.display())) else {
        return bad("not `error: FILE:`");
    };
    let mut parts = rest.splitn(3, ": ");
    let place = parts.next().unwrap_or("");
    let (field, problem) = (parts.next().unwrap_or(""), parts.next().unwrap_or(""));
    let mut numbers = place.split(':').map(str::parse::<usize>);
    let lines = fs::read_to_string(file).map_or(0, |t| t.lines().count());
    let line_number = match (numbers.next(), numbers.next(), numbers.next()) {
        (Some(Ok(l)), Some(Ok(c)), None) if (1..=lines + 1).contains(&l) && c >= 1 => l,
        _ => return bad("no line:col within the file"),
    };
    let field_ok = !field.is_empty()
        && field
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || "_-.[]".contains(c));
    if !field_ok || problem.trim().is_empty() {
        return bad("not `line:col: field: problem`");
    }
    // Nothing beside the scenario file: no stray temporary either.
    let dir = file.parent().expect("the case's directory");
    let entries = fs::read_dir(dir).map_or(0, Iterator::count);
    if entries != 1 {
        return bad("yet wrote beside the scenario");
    }
    Ok(Verdict::Refused {
        line: line_number,
        field: field.to_owned(),
        message: stderr.to_owned(),
    })
}

fn ran(stdout: &str, stderr: &str, out: &Path) -> Result<Vec<String>, String> {
    let mut lines: Vec<&str> = stderr.lines().collect();
    let wrote = lines.pop().unwrap_or("");
    if let Some(l) = lines.iter().find(|l| !l.starts_with("warning: ")) {
        return Err(format!(
            "exit 0 with a stderr line that is no warning: {l:?}"
        ));
    }
    let nonfinite = stdout
        .split_whitespace()
        .any(|t| matches!(t.trim_matches(['(', ')', ',']), "NaN" | "inf" | "-inf"));
    if nonfinite {
        return Err(format!("a non-finite number in the table:\n{stdout}"));
    }
    let mut names: Vec<String> = fs::read_dir(out)
        .map_err(|e| format!("exit 0 but no output directory: {e}"))?
        .map(|e| e.map(|e| e.file_name().to_string_lossy().into_owned()))
        .collect::<Result<_, _>>()
        .map_err(|e| e.to_string())?;
    names.sort();
    let expected = format!("wrote {} files to {}", names.len(), out.display());
    if wrote != expected {
        return Err(format!("{wrote:?} but the directory has {names:?}"));
    }
    let Some(json) = names.iter().find(|n| n.ends_with("-summary.json")) else {
        return Err(format!("no summary JSON among {names:?}"));
    };
    let scenario = json.trim_end_matches("-summary.json").to_owned();
    let text = fs::read_to_string(out.join(json)).map_err(|e| e.to_string())?;
    // A team's summary has its own documented fields (docs: "Outputs of
    // `nsb run` on a team").
    let team = text.contains("\"final_barycenter_error\"");
    // A swarm's too ("Outputs of `nsb run` on a swarm").
    let swarm = text.contains("\"makespan\"");
    let outcomes = if team {
        team_summary(&text)
    } else if swarm {
        swarm_summary(&text)
    } else {
        summary(&text)
    }
    .map_err(|e| format!("{json}: {e}"))?;
    let schemes: Vec<String> = outcomes.iter().map(|(s, _)| s.clone()).collect();

    let mut obstacles = false;
    let mut unicycle = false;
    for scheme in &schemes {
        let name = format!("{scenario}-{scheme}.csv");
        let text = fs::read_to_string(out.join(&name)).map_err(|e| format!("{name}: {e}"))?;
        let header = csv(&text).map_err(|e| format!("{name}: {e}"))?;
        obstacles |= header.iter().any(|c| c.ends_with("_theta"));
        unicycle |= header.contains(&"heading");
    }
    let (all_figures, mut required): (&[&str], Vec<&str>) = if team {
        (
            &TEAM_FIGURES,
            vec!["trajectory", "barycenter-error", "distance"],
        )
    } else if swarm {
        (&SWARM_FIGURES, vec!["trajectory"])
    } else {
        (&FIGURES, vec!["trajectory", "velocity"])
    };
    let mut figures = Vec::new();
    for n in &names {
        let known = n == json
            || schemes.iter().any(|s| *n == format!("{scenario}-{s}.csv"))
            || all_figures.iter().any(|f| {
                let ok = *n == format!("{scenario}-{f}.svg");
                if ok {
                    figures.push(*f);
                }
                ok
            });
        if !known {
            return Err(format!("an unexpected file {n:?} in the output"));
        }
    }
    if obstacles {
        required.extend(["distance", "angles", "activation"]);
    }
    if unicycle {
        required.push("wheels");
    }
    if let Some(f) = required.iter().find(|f| !figures.contains(f)) {
        return Err(format!("no {f} figure among {names:?}"));
    }
    for f in figures {
        let name = format!("{scenario}-{f}.svg");
        let text = fs::read_to_string(out.join(&name)).map_err(|e| format!("{name}: {e}"))?;
        svg::check_on_canvas(&name, &text)?;
    }
    Ok(outcomes.into_iter().map(|(_, o)| o).collect())
}

/// Checks a summary JSON: an array of runs, each with exactly the fields
/// `fields` lists for it (each with whether it is as documented), and
/// `reached_goal`, `outcome` and `time_to_goal` agreeing; returns each run's
/// scheme and outcome.
fn runs(
    text: &str,
    fields: impl Fn(&Map<String, Value>) -> Vec<(&'static str, bool)>,
) -> Result<Vec<(String, String)>, String> {
    let value: Value = serde_json::from_str(text).map_err(|e| e.to_string())?;
    let runs = value.as_array().ok_or("not an array")?;
    if runs.is_empty() {
        return Err("no run".into());
    }
    let mut all = Vec::new();
    for run in runs {
        let o = run.as_object().ok_or("a run that is not an object")?;
        let fields = fields(o);
        if let Some((k, _)) = fields.iter().find(|(_, ok)| !ok) {
            return Err(format!("`{k}` missing or not as documented in {run}"));
        }
        if o.len() != fields.len() {
            return Err(format!("undocumented fields in {run}"));
        }
        let text = |k: &str| o.get(k).and_then(Value::as_str).unwrap_or_default();
        let reached = o["reached_goal"].as_bool() == Some(true);
        if reached != (text("outcome") == "reached") || reached != o["time_to_goal"].is_number() {
            return Err(format!(
                "reached_goal, outcome and time_to_goal disagree in {run}"
            ));
        }
        all.push((text("scheme").to_owned(), text("outcome").to_owned()));
    }
    Ok(all)
}

fn finite(v: &Value) -> bool {
    v.as_f64().is_some_and(f64::is_finite)
}

/// The fields every summary has (one robot or a team), checked.
fn common(o: &Map<String, Value>) -> Vec<(&'static str, bool)> {
    let count = |k: &str| o.get(k).and_then(Value::as_u64).is_some();
    let nullable = |k: &str| o.get(k).is_some_and(|v| v.is_null() || finite(v));
    let text = |k: &str| o.get(k).and_then(Value::as_str);
    vec![
        ("scheme", text("scheme").is_some()),
        (
            "reached_goal",
            o.get("reached_goal").is_some_and(Value::is_boolean),
        ),
        ("time_to_goal", nullable("time_to_goal")),
        (
            "outcome",
            text("outcome").is_some_and(|s| OUTCOMES.contains(&s)),
        ),
        ("steps", count("steps")),
        (
            "time_in_forbidden",
            o.get("time_in_forbidden").is_some_and(finite),
        ),
        ("forbidden_entries", count("forbidden_entries")),
    ]
}

/// Checks the summary JSON against its documented fields and types; returns
/// each run's scheme and outcome.
fn summary(text: &str) -> Result<Vec<(String, String)>, String> {
    runs(text, |o| {
        let nullable = |k: &str| o.get(k).is_some_and(|v| v.is_null() || finite(v));
        let mut fields = common(o);
        fields.extend([
            ("path_length", o.get("path_length").is_some_and(finite)),
            (
                "min_clearance",
                o.get("min_clearance")
                    .and_then(Value::as_array)
                    .is_some_and(|a| a.iter().all(finite)),
            ),
            ("first_detection_time", nullable("first_detection_time")),
            ("first_forbidden_time", nullable("first_forbidden_time")),
        ]);
        fields
    })
}

/// [`summary`] for a team: the fields of the docs' team table.
fn team_summary(text: &str) -> Result<Vec<(String, String)>, String> {
    runs(text, |o| {
        let nullable = |k: &str| o.get(k).is_some_and(|v| v.is_null() || finite(v));
        let clearances = o
            .get("min_clearance")
            .and_then(Value::as_array)
            .is_some_and(|a| {
                a.iter()
                    .all(|r| r.as_array().is_some_and(|r| r.iter().all(finite)))
            });
        let mut fields = common(o);
        fields.extend([
            ("min_clearance", clearances),
            (
                "min_robot_distance",
                o.get("min_robot_distance").is_some_and(finite),
            ),
            (
                "collisions",
                o.get("collisions")
                    .is_some_and(|v| v.is_null() || v.is_u64()),
            ),
            ("max_formation_error", nullable("max_formation_error")),
            ("final_formation_error", nullable("final_formation_error")),
            ("final_barycenter_error", nullable("final_barycenter_error")),
        ]);
        fields
    })
}

/// [`summary`] for a swarm: the fields of the docs' swarm table.
fn swarm_summary(text: &str) -> Result<Vec<(String, String)>, String> {
    runs(text, |o| {
        let count = |k: &str| o.get(k).and_then(Value::as_u64).is_some();
        let nullable = |k: &str| o.get(k).is_some_and(|v| v.is_null() || finite(v));
        let nullable_count = |k: &str| o.get(k).is_some_and(|v| v.is_null() || v.is_u64());
        let text = |k: &str| o.get(k).and_then(Value::as_str);
        let pair = o.get("closest_robots").is_some_and(|v| {
            v.is_null()
                || v.as_array()
                    .is_some_and(|a| a.len() == 2 && a.iter().all(Value::is_u64))
        });
        vec![
            ("scheme", text("scheme").is_some()),
            (
                "reached_goal",
                o.get("reached_goal").is_some_and(Value::is_boolean),
            ),
            ("time_to_goal", nullable("time_to_goal")),
            (
                "outcome",
                text("outcome").is_some_and(|s| OUTCOMES.contains(&s)),
            ),
            ("steps", count("steps")),
            ("robots", count("robots")),
            ("reached", count("reached")),
            ("stuck", count("stuck")),
            ("timed_out", count("timed_out")),
            ("diverged", count("diverged")),
            ("makespan", nullable_count("makespan")),
            ("mean_arrival_time", nullable("mean_arrival_time")),
            ("contact_pair_steps", count("contact_pair_steps")),
            ("most_contacts", count("most_contacts")),
            ("robots_touched", count("robots_touched")),
            ("closest_distance", nullable("closest_distance")),
            ("closest_gap", nullable("closest_gap")),
            ("closest_robots", pair),
            ("closest_step", nullable_count("closest_step")),
        ]
    })
}

/// Checks a run's CSV: a header, at least one row, every row as wide as the
/// header, every cell a finite number except the documented empty `theta`
/// (zero reference velocity). Returns the header's columns.
fn csv(text: &str) -> Result<Vec<&str>, String> {
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().ok_or("empty")?.split(',').collect();
    let mut rows = 0;
    for (i, line) in lines.enumerate() {
        let cells: Vec<&str> = line.split(',').collect();
        if cells.len() != header.len() {
            return Err(format!(
                "row {} has {} cells, the header {}",
                i + 1,
                cells.len(),
                header.len()
            ));
        }
        for (cell, column) in cells.iter().zip(&header) {
            // Empty where documented: θ at a zero reference velocity, a
            // team's formation error without a formation, a swarm robot's
            // arrival time when it did not arrive; a swarm robot's outcome
            // is a name.
            let ok = cell.parse::<f64>().is_ok_and(f64::is_finite)
                || (cell.is_empty()
                    && (column.ends_with("_theta")
                        || *column == "formation_error"
                        || *column == "arrival_time"))
                || (*column == "outcome" && OUTCOMES.contains(cell));
            if !ok {
                return Err(format!("row {}: {column} = {cell:?}", i + 1));
            }
        }
        rows += 1;
    }
    if rows == 0 {
        return Err("no rows".into());
    }
    Ok(header)
}

#[cfg(test)]
mod tests {
    use super::*;

    const RUN: &str = r#"[{"scheme": "nsb", "reached_goal": true, "time_to_goal": 9.9,
        "path_length": 41.0, "min_clearance": [7.9], "time_in_forbidden": 0.0,
        "forbidden_entries": 0, "first_detection_time": 1.0,
        "first_forbidden_time": null, "steps": 198, "outcome": "reached"}]"#;

    #[test]
    fn a_summary_as_documented_passes_and_any_departure_fails() {
        assert_eq!(summary(RUN).unwrap(), [("nsb".into(), "reached".into())]);
        for (from, to) in [
            ("\"path_length\": 41.0", "\"path_length\": null"),
            ("[7.9]", "[null]"),
            ("\"steps\": 198", "\"steps\": 1.5"),
            ("\"outcome\": \"reached\"", "\"outcome\": \"stuck\""),
            ("\"time_to_goal\": 9.9", "\"time_to_goal\": null"),
            ("\"steps\": 198", "\"steps\": 198, \"extra\": 1"),
            ("\"forbidden_entries\": 0,", ""),
        ] {
            assert!(summary(&RUN.replace(from, to)).is_err(), "{to}");
        }
        assert!(summary("[]").is_err());
    }

    #[test]
    fn a_team_summary_as_documented_passes_and_any_departure_fails() {
        let run = r#"[{"scheme": "nsb", "reached_goal": true, "time_to_goal": 42.45,
            "outcome": "reached", "steps": 849, "min_clearance": [[6.0, 7.0]],
            "min_robot_distance": 17.5, "collisions": null, "time_in_forbidden": 0.0,
            "forbidden_entries": 0, "max_formation_error": 5.7,
            "final_formation_error": 0.0, "final_barycenter_error": 0.77}]"#;
        assert_eq!(
            team_summary(run).unwrap(),
            [("nsb".into(), "reached".into())]
        );
        for (from, to) in [
            (
                "\"min_robot_distance\": 17.5",
                "\"min_robot_distance\": null",
            ),
            ("[[6.0, 7.0]]", "[[6.0, null]]"),
            ("\"collisions\": null", "\"collisions\": -1"),
            ("\"outcome\": \"reached\"", "\"outcome\": \"stuck\""),
            ("\"steps\": 849", "\"steps\": 849, \"extra\": 1"),
        ] {
            assert!(team_summary(&run.replace(from, to)).is_err(), "{to}");
        }
        // A team CSV may leave the formation error empty, nothing else.
        let head = "t,x0,formation_error\n";
        assert!(csv(&format!("{head}0,1.5,\n")).is_ok());
        assert!(csv(&format!("{head}0,,0.1\n")).is_err());
    }

    #[test]
    fn a_swarm_summary_as_documented_passes_and_any_departure_fails() {
        let run = r#"[{"scheme": "nsb", "reached_goal": true, "time_to_goal": 50.2,
            "outcome": "reached", "steps": 502, "robots": 24, "reached": 24, "stuck": 0,
            "timed_out": 0, "diverged": 0, "makespan": 502, "mean_arrival_time": 46.5,
            "contact_pair_steps": 0, "most_contacts": 0, "robots_touched": 0,
            "closest_distance": 57.6, "closest_gap": 7.6, "closest_robots": [5, 6],
            "closest_step": 257}]"#;
        assert_eq!(
            swarm_summary(run).unwrap(),
            [("nsb".into(), "reached".into())]
        );
        for (from, to) in [
            ("\"makespan\": 502", "\"makespan\": -1"),
            ("[5, 6]", "[5]"),
            ("\"outcome\": \"reached\"", "\"outcome\": \"timed_out\""),
            ("\"steps\": 502", "\"steps\": 502, \"extra\": 1"),
            ("\"closest_gap\": 7.6,", ""),
        ] {
            assert!(swarm_summary(&run.replace(from, to)).is_err(), "{to}");
        }
        // A swarm CSV names outcomes and may leave arrival_time empty.
        let head = "robot,outcome,arrival_time\n";
        assert!(csv(&format!("{head}0,timed_out,\n")).is_ok());
        assert!(csv(&format!("{head}0,lost,\n")).is_err());
        assert!(csv(&format!("{head}0,,1\n")).is_err());
    }

    #[test]
    fn a_csv_cell_is_finite_or_an_empty_theta() {
        let head = "t,x,obstacle_theta,obstacle_rng\n";
        assert!(csv(&format!("{head}0,1.5,,0.2\n")).is_ok());
        for row in [
            "0,NaN,0.1,0.2",
            "0,inf,0.1,0.2",
            "0,,0.1,0.2",
            "0,1,0.1,",
            "0,1,0.1",
        ] {
            assert!(csv(&format!("{head}{row}\n")).is_err(), "{row}");
        }
        assert!(csv(head).is_err(), "no rows");
    }

    #[test]
    fn a_refusal_is_one_located_line_with_nothing_written() {
        let dir = tempfile::tempdir().unwrap();
        let file = dir.path().join("s.toml");
        fs::write(&file, "[robot]\nstart = [nan, 0.0]\n").unwrap();
        let out = dir.path().join("out");
        let message = format!(
            "error: {}:2:10: robot.start[0]: not finite\n",
            file.display()
        );
        let judged = judge(Some(2), "", &message, &file, &out);
        assert!(matches!(judged, Ok(Verdict::Refused { line: 2, .. })));
        let bad = [
            message.replace(":2:10:", ":9:10:"),
            message.replace(": not finite", ""),
            message.replace("robot.start[0]", "robot start"),
            format!("{message}more\n"),
            "thread 'main' panicked at src/main.rs:1:1\n".to_owned(),
        ];
        for m in &bad {
            assert!(judge(Some(2), "", m, &file, &out).is_err(), "{m}");
        }
        assert!(judge(Some(1), "", &message, &file, &out).is_err());
        assert!(judge(None, "", "", &file, &out).is_err());
        fs::create_dir(&out).unwrap();
        assert!(judge(Some(2), "", &message, &file, &out).is_err());
    }
}
