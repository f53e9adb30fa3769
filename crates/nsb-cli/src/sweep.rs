//! What `nsb sweep` writes: one row per run (`runs.csv`), the summary per
//! grid point and scheme (`summary.csv`, `summary.json`, and a text table on
//! stdout) and, with the `plot` feature, its figures ([`plots`]). The
//! command itself (progress, Ctrl-C, `--export`) is in `command`.

#[cfg(feature = "cli")]
pub(crate) mod command;
#[cfg(feature = "plot")]
pub mod plots;

use std::fmt::Write;

use nsb_sweep::{GroupSummary, Results, RunRow, SweepSpec};

use crate::output::table::optional;

/// `runs.csv`: a header, then one row per run in run order. The columns:
/// `run,world,point`, one column per grid field (its value), `scheme`,
/// `obstacles,redraws`, then the single-run summary's fields as `nsb run
/// --format json` names them (`min_clearance` is the smallest over the
/// obstacles, `min_clearances` each obstacle's, `;`-separated, drawn ones
/// first) and `switches`. Floats in shortest round-trip form; empty cells
/// for `null`.
///
/// # Example
/// ```
/// let spec = nsb_sweep::SweepSpec::from_path("../../scenarios/sweep-paper.toml".as_ref(), false).unwrap();
/// let r = spec.run(0..2, Some(1), &nsb_sweep::Control::new()).unwrap();
/// let csv = nsb_cli::sweep::render_runs(&spec, &r.rows);
/// assert!(csv.starts_with("run,world,point,scheme,obstacles,redraws,reached_goal,"));
/// assert_eq!(csv.lines().count(), 1 + 2 * 3);
/// ```
pub fn render_runs(spec: &SweepSpec, rows: &[RunRow]) -> String {
    let mut out = String::from("run,world,point");
    for a in &spec.grid {
        let _ = write!(out, ",{}", a.field);
    }
    out.push_str(
        ",scheme,obstacles,redraws,reached_goal,time_to_goal,path_length,min_clearance,\
         min_clearances,time_in_forbidden,forbidden_entries,first_detection_time,\
         first_forbidden_time,steps,outcome,switches\n",
    );
    let values: Vec<Vec<f64>> = (0..spec.points()).map(|p| spec.point_values(p)).collect();
    for r in rows {
        let s = &r.summary;
        let _ = write!(out, "{},{},{}", r.run, r.world, r.point);
        for v in &values[r.point] {
            let _ = write!(out, ",{}", optional(Some(*v)));
        }
        let each: Vec<String> = s.min_clearance.iter().map(|c| optional(Some(*c))).collect();
        let _ = writeln!(
            out,
            ",{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
            s.scheme,
            r.obstacles,
            r.redraws,
            s.reached_goal,
            optional(s.time_to_goal),
            optional(Some(s.path_length)),
            optional(r.min_clearance()),
            each.join(";"),
            optional(Some(s.time_in_forbidden)),
            s.forbidden_entries,
            optional(s.first_detection_time),
            optional(s.first_forbidden_time),
            s.steps,
            s.outcome,
            r.switches
        );
    }
    out
}

/// `summary.csv`: one row per grid point and scheme, columns named like
/// [`GroupSummary`]'s fields (`success_ci95` as `success_ci95_low,high`),
/// one column per grid field after `point`.
pub fn render_summary_csv(spec: &SweepSpec, groups: &[GroupSummary]) -> String {
    let mut out = String::from("point");
    for a in &spec.grid {
        let _ = write!(out, ",{}", a.field);
    }
    out.push_str(
        ",scheme,runs,reached,success_rate,success_ci95_low,success_ci95_high,stuck_rate,\
         timed_out_rate,diverged_rate,time_to_goal_median,time_to_goal_p90,\
         min_clearance_median,forbidden_rate,time_in_forbidden_mean,switches_mean\n",
    );
    for g in groups {
        let _ = write!(out, "{}", g.point);
        for (_, v) in &g.values {
            let _ = write!(out, ",{}", optional(Some(*v)));
        }
        let f = |x: f64| optional(Some(x));
        let _ = writeln!(
            out,
            ",{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
            g.scheme,
            g.runs,
            g.reached,
            f(g.success_rate),
            f(g.success_ci95[0]),
            f(g.success_ci95[1]),
            f(g.stuck_rate),
            f(g.timed_out_rate),
            f(g.diverged_rate),
            optional(g.time_to_goal_median),
            optional(g.time_to_goal_p90),
            optional(g.min_clearance_median),
            f(g.forbidden_rate),
            f(g.time_in_forbidden_mean),
            f(g.switches_mean)
        );
    }
    out
}

/// `summary.json`: the sweep (file, seed, worlds asked and done, whether it
/// ran to the end, the grid) and `groups`, [`GroupSummary`] objects.
pub fn render_summary_json(spec: &SweepSpec, results: &Results, groups: &[GroupSummary]) -> String {
    let grid: Vec<serde_json::Value> = spec
        .grid
        .iter()
        .map(|a| serde_json::json!({ "field": a.field, "values": a.values }))
        .collect();
    let doc = serde_json::json!({
        "sweep": spec.origin(),
        "scenario": spec.base().name,
        "seed": spec.seed,
        "worlds": spec.worlds,
        "worlds_done": results.worlds.len(),
        "complete": results.complete,
        "runs": results.rows.len(),
        "schemes": spec.base().schemes().iter().map(|k| k.name()).collect::<Vec<_>>(),
        "grid": grid,
        "groups": groups,
    });
    let mut s = serde_json::to_string_pretty(&doc)
        .unwrap_or_else(|e| unreachable!("finite numbers and strings serialize: {e}"));
    s.push('\n');
    s
}

/// The summary as an aligned text table, one line per grid point and scheme.
pub fn render_summary_table(spec: &SweepSpec, groups: &[GroupSummary]) -> String {
    let pct = |x: f64| format!("{:.1}", 100.0 * x);
    let time = |x: Option<f64>| x.map_or_else(|| "-".to_owned(), |t| format!("{t:.2}"));
    let mut rows: Vec<Vec<String>> = vec![
        spec.grid
            .iter()
            .map(|a| a.field.clone())
            .chain(
                [
                    "scheme",
                    "runs",
                    "success %",
                    "95% CI",
                    "stuck %",
                    "timed out %",
                    "t median [s]",
                    "t p90 [s]",
                    "min σ median [cm]",
                    "forbidden %",
                    "forbidden [s]",
                    "switches",
                ]
                .map(String::from),
            )
            .collect(),
    ];
    for g in groups {
        let mut row: Vec<String> = g.values.iter().map(|(_, v)| v.to_string()).collect();
        row.extend([
            g.scheme.clone(),
            g.runs.to_string(),
            pct(g.success_rate),
            format!("{}–{}", pct(g.success_ci95[0]), pct(g.success_ci95[1])),
            pct(g.stuck_rate),
            pct(g.timed_out_rate),
            time(g.time_to_goal_median),
            time(g.time_to_goal_p90),
            g.min_clearance_median
                .map_or_else(|| "-".to_owned(), |c| format!("{c:.2}")),
            pct(g.forbidden_rate),
            format!("{:.2}", g.time_in_forbidden_mean),
            format!("{:.2}", g.switches_mean),
        ]);
        rows.push(row);
    }
    let widths: Vec<usize> = (0..rows[0].len())
        .map(|j| rows.iter().map(|r| r[j].chars().count()).max().unwrap_or(0))
        .collect();
    let mut out = String::new();
    for r in &rows {
        let cells: Vec<String> = r
            .iter()
            .zip(&widths)
            .map(|(c, &w)| format!("{c:>w$}"))
            .collect();
        let _ = writeln!(out, "{}", cells.join("  "));
    }
    out
}
