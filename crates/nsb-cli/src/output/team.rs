//! What `nsb run` writes for a team scenario: the per-step CSV of a run and
//! the results table (text, CSV, JSON).
//!
//! Floats use Rust's shortest round-trip form, as in the one-robot CSV;
//! a value that is not finite is an empty cell.

use std::fmt::Write;

use nsb_scenario::team::{TeamScenario, TeamSummary, TeamTask, TeamTrace};

use super::csv::cell;
use super::table::{fixed, optional};

/// Whether a task gets a `_sigma` column: the barycenter's and the
/// formation's values are the `barycenter_error` and `formation_error` columns.
fn has_sigma(task: &TeamTask) -> bool {
    !matches!(
        task,
        TeamTask::Barycenter { .. } | TeamTask::Formation { .. }
    )
}

/// The CSV header: `t`; for each robot `i` (from 0) `x<i>,y<i>,vx<i>,vy<i>`;
/// `barycenter_error,formation_error`; then for each task of the
/// controller `<task>_active`, preceded by `<task>_sigma` for the obstacle,
/// keep-apart and spread tasks.
///
/// # Example
/// ```
/// use nsb_scenario::team::TeamScenario;
/// use nsb_cli::output::team;
/// let s = TeamScenario::from_path("../../scenarios/formation.toml".as_ref()).unwrap();
/// let h = team::header(&s);
/// assert!(h.starts_with("t,x0,y0,vx0,vy0,x1,"));
/// assert!(h.contains(",barycenter_error,formation_error,rock_r0_sigma,rock_r0_active,"));
/// ```
pub fn header(scenario: &TeamScenario) -> String {
    let mut h = String::from("t");
    for i in 0..scenario.robots() {
        let _ = write!(h, ",x{i},y{i},vx{i},vy{i}");
    }
    h.push_str(",barycenter_error,formation_error");
    for m in scenario.members() {
        if has_sigma(&m.task) {
            let _ = write!(h, ",{}_sigma", m.name);
        }
        let _ = write!(h, ",{}_active", m.name);
    }
    h
}

/// The whole CSV text of `trace`, header first, one row per step.
pub fn render(scenario: &TeamScenario, trace: &TeamTrace) -> String {
    let sigma: Vec<bool> = scenario
        .members()
        .iter()
        .map(|m| has_sigma(&m.task))
        .collect();
    let mut out = header(scenario);
    out.push('\n');
    for row in &trace.samples {
        let _ = write!(out, "{}", row.t);
        for (p, v) in row.positions.iter().zip(&row.commands) {
            cell(&mut out, p[0]);
            cell(&mut out, p[1]);
            cell(&mut out, v[0]);
            cell(&mut out, v[1]);
        }
        cell(&mut out, row.barycenter_error);
        cell(&mut out, row.formation_error.unwrap_or(f64::NAN));
        for (task, &with_sigma) in row.tasks.iter().zip(&sigma) {
            if with_sigma {
                cell(&mut out, task.sigma);
            }
            cell(&mut out, task.activation);
        }
        out.push('\n');
    }
    out
}

/// The smallest of `values` and the index where it is, if any is finite.
fn least(values: &[f64]) -> Option<(usize, f64)> {
    values
        .iter()
        .copied()
        .enumerate()
        .filter(|(_, v)| v.is_finite())
        .min_by(|a, b| a.1.total_cmp(&b.1))
}

/// The human-readable table: one row per metric, one column per scheme.
/// Per obstacle, the smallest clearance of any robot and which robot it was
/// (every robot's is in the JSON).
///
/// # Example
/// ```
/// use nsb_scenario::team::{TeamScenario, simulate};
/// use nsb_cli::output::team;
/// let s = TeamScenario::from_path("../../scenarios/formation.toml".as_ref()).unwrap();
/// let traces: Vec<_> = s.schemes().iter().map(|&k| simulate(&s, k)).collect();
/// let text = team::render_table(&s, &traces);
/// assert!(text.contains("min clearance rock [cm]"));
/// assert!(text.contains("max formation error [cm]"));
/// ```
pub fn render_table(scenario: &TeamScenario, traces: &[TeamTrace]) -> String {
    let dt = scenario.dt();
    let dec = super::table::time_decimals(dt);
    let mut rows: Vec<(String, Vec<String>)> = Vec::new();
    let mut row = |label: &str, f: &dyn Fn(&TeamSummary) -> String| {
        rows.push((
            label.to_owned(),
            traces.iter().map(|t| f(&t.summary)).collect(),
        ));
    };
    row("reached goal", &|s| {
        if s.reached_goal { "yes" } else { "no" }.to_owned()
    });
    row("outcome", &|s| s.outcome.replace('_', " "));
    row("time to goal [s]", &|s| fixed(s.time_to_goal, dec));
    for (k, o) in scenario.obstacles().iter().enumerate() {
        row(&format!("min clearance {} [cm]", o.name), &|s| match s
            .min_clearance
            .get(k)
            .and_then(|c| least(c))
        {
            Some((robot, c)) => format!("{c:.3} (robot {robot})"),
            None => "-".to_owned(),
        });
    }
    row("min robot distance [cm]", &|s| {
        fixed(Some(s.min_robot_distance), 3)
    });
    if scenario.radius().is_some() {
        row("collisions", &|s| {
            s.collisions.map_or("-".to_owned(), |c| c.to_string())
        });
    }
    row("time in forbidden zone [s]", &|s| {
        fixed(Some(s.time_in_forbidden), dec)
    });
    row("forbidden-zone entries", &|s| {
        s.forbidden_entries.to_string()
    });
    if scenario.formation_member().is_some() {
        row("max formation error [cm]", &|s| {
            fixed(s.max_formation_error, 3)
        });
        row("final formation error [cm]", &|s| {
            fixed(s.final_formation_error, 3)
        });
    }
    row("final barycenter error [cm]", &|s| {
        fixed(Some(s.final_barycenter_error), 3)
    });
    row("steps", &|s| s.steps.to_string());
    let schemes: Vec<&str> = traces.iter().map(|t| t.summary.scheme.as_str()).collect();
    let mut out = super::table::layout(&schemes, &rows);
    let _ = writeln!(
        out,
        "\nA team of {} robots; times are sample times k·Δt (Δt = {dt} s). Formation error \
         ‖σ̃_f‖ and barycenter error ‖σ̃_b‖ in cm; the run ends when both are within \
         tolerance ({} and {} cm).",
        scenario.robots(),
        scenario.formation_tolerance(),
        scenario.goal_tolerance()
    );
    out
}

/// The table as CSV: one row per scheme, columns named like the JSON
/// fields, `min_clearance` split into `min_clearance_<obstacle>_r<i>`;
/// empty cells for `null` and for values that are not finite.
pub fn render_csv(scenario: &TeamScenario, summaries: &[TeamSummary]) -> String {
    let mut out = String::from("scheme,reached_goal,time_to_goal,outcome,steps");
    for o in scenario.obstacles() {
        for i in 0..scenario.robots() {
            let _ = write!(out, ",min_clearance_{}_r{i}", o.name);
        }
    }
    out.push_str(
        ",min_robot_distance,collisions,time_in_forbidden,forbidden_entries,\
         max_formation_error,final_formation_error,final_barycenter_error\n",
    );
    for s in summaries {
        let _ = write!(
            out,
            "{},{},{},{},{}",
            s.scheme,
            s.reached_goal,
            optional(s.time_to_goal),
            s.outcome,
            s.steps
        );
        for c in s.min_clearance.iter().flatten() {
            let _ = write!(out, ",{}", optional(Some(*c)));
        }
        let _ = writeln!(
            out,
            ",{},{},{},{},{},{},{}",
            optional(Some(s.min_robot_distance)),
            s.collisions.map(|c| c.to_string()).unwrap_or_default(),
            optional(Some(s.time_in_forbidden)),
            s.forbidden_entries,
            optional(s.max_formation_error),
            optional(s.final_formation_error),
            optional(Some(s.final_barycenter_error))
        );
    }
    out
}

/// The table as a pretty-printed JSON array of [`TeamSummary`] objects.
pub fn render_json(summaries: &[TeamSummary]) -> String {
    // Plain structs of numbers, strings and bools; serde_json writes a
    // number that is not finite as `null`.
    let mut s = serde_json::to_string_pretty(summaries)
        .unwrap_or_else(|e| unreachable!("TeamSummary serializes: {e}"));
    s.push('\n');
    s
}
