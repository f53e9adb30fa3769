//! The results table of a scenario's runs, as text, CSV or JSON.

use std::fmt::Write;

use nsb_scenario::scenario::Scenario;
use nsb_scenario::summary::RunSummary;
use nsb_scenario::trace::Trace;

/// Decimals that show every multiple of `dt` exactly (2 for 50 ms, at most 6).
pub(crate) fn time_decimals(dt: f64) -> usize {
    (0..=6)
        .find(|&d| {
            let scaled = dt * 10f64.powi(d as i32);
            (scaled - scaled.round()).abs() < 1e-9
        })
        .unwrap_or(6)
        .max(2)
}

/// The human-readable table: one row per metric, one column per scheme,
/// times followed by the paper's convention in parentheses.
///
/// # Example
/// ```
/// use nsb_scenario::{scenario::Scenario, trace::simulate};
/// use nsb_cli::output::table;
/// let s = Scenario::from_path("../../scenarios/paper.toml".as_ref()).unwrap();
/// let traces: Vec<_> = s.schemes().iter().map(|&k| simulate(&s, k)).collect();
/// let text = table::render(&s, &traces);
/// assert!(text.contains("time to goal [s]"));
/// assert!(text.contains("9.90 (9.95)")); // MSC
/// ```
pub fn render(scenario: &Scenario, traces: &[Trace]) -> String {
    let dt = scenario.dt();
    let dec = time_decimals(dt);
    let time = |t: Option<f64>| match t.filter(|t| t.is_finite()) {
        Some(t) => format!("{t:.dec$} ({:.dec$})", RunSummary::paper_time(t, dt)),
        None => "-".to_owned(),
    };
    // A metric that overflowed (which a valid scenario should not produce) is
    // shown as missing, not as `NaN` ([`fixed`]).
    let obstacles = scenario.obstacles();
    let mut rows: Vec<(String, Vec<String>)> = Vec::new();
    let mut row = |label: &str, f: &dyn Fn(&Trace) -> String| {
        rows.push((label.to_owned(), traces.iter().map(f).collect()));
    };
    row("reached goal", &|t| {
        if t.summary.reached_goal {
            "yes".into()
        } else {
            "no".into()
        }
    });
    row("outcome", &|t| t.summary.outcome.replace('_', " "));
    row("time to goal [s]", &|t| time(t.summary.time_to_goal));
    row("path length [cm]", &|t| {
        fixed(Some(t.summary.path_length), 3)
    });
    for (i, o) in obstacles.iter().enumerate() {
        let label = format!("min clearance {} [cm]", o.name);
        row(&label, &|t| {
            fixed(t.summary.min_clearance.get(i).copied(), 3)
        });
    }
    row("time in forbidden zone [s]", &|t| {
        fixed(Some(t.summary.time_in_forbidden), dec)
    });
    row("forbidden-zone entries", &|t| {
        t.summary.forbidden_entries.to_string()
    });
    row("first detection [s]", &|t| {
        time(t.summary.first_detection_time)
    });
    row("first forbidden [s]", &|t| {
        time(t.summary.first_forbidden_time)
    });
    for o in &obstacles {
        let label = format!("first avoidance speed {} [cm/s]", o.name);
        row(&label, &|t| fixed(t.first_avoidance_speed(o.task), 3));
    }
    for o in &obstacles {
        let label = format!("activation switches {}", o.name);
        row(&label, &|t| t.activation_switches(o.task).to_string());
    }
    row("steps", &|t| t.summary.steps.to_string());

    let schemes: Vec<&str> = traces.iter().map(|t| t.summary.scheme.as_str()).collect();
    let mut out = layout(&schemes, &rows);
    let _ = writeln!(
        out,
        "\nTimes are sample times k·Δt (Δt = {dt} s); in parentheses the paper's \
         convention (k+1)·Δt (MATLAB's 1-based sample index)."
    );
    out
}

/// The aligned text of a results table: a header of `schemes`, then each
/// row's label and one value per scheme, right-aligned in its column.
pub(crate) fn layout(schemes: &[&str], rows: &[(String, Vec<String>)]) -> String {
    let label_w = rows
        .iter()
        .map(|(l, _)| l.chars().count())
        .max()
        .unwrap_or(0);
    let col_w: Vec<usize> = schemes
        .iter()
        .enumerate()
        .map(|(j, scheme)| {
            rows.iter()
                .filter_map(|(_, v)| v.get(j).map(|c| c.chars().count()))
                .chain([scheme.len()])
                .max()
                .unwrap_or(0)
        })
        .collect();
    let mut out = String::new();
    let _ = write!(out, "{:label_w$}", "");
    for (scheme, w) in schemes.iter().zip(&col_w) {
        let _ = write!(out, "  {scheme:>w$}");
    }
    out.push('\n');
    for (label, values) in rows {
        let _ = write!(out, "{label:label_w$}");
        for (v, w) in values.iter().zip(&col_w) {
            let _ = write!(out, "  {v:>w$}");
        }
        out.push('\n');
    }
    out
}

/// A table cell: `x` with `dec` decimals, or `-` if it is missing or not
/// finite (every results table).
pub(crate) fn fixed(x: Option<f64>, dec: usize) -> String {
    match x.filter(|x| x.is_finite()) {
        Some(x) => format!("{x:.dec$}"),
        None => "-".to_owned(),
    }
}

/// A results-CSV cell: empty for `None` (JSON's `null`) and for anything not
/// finite; the team's table writes its cells so too.
pub(crate) fn optional(x: Option<f64>) -> String {
    x.filter(|x| x.is_finite())
        .map(|x| x.to_string())
        .unwrap_or_default()
}

/// The table as CSV: one row per scheme, columns named like the JSON fields,
/// `min_clearance` split into `min_clearance_<obstacle>`; empty cells for
/// `null` (and for a value that is not finite).
pub fn render_csv(scenario: &Scenario, summaries: &[RunSummary]) -> String {
    let mut out = String::from("scheme,reached_goal,time_to_goal,path_length");
    for o in scenario.obstacles() {
        let _ = write!(out, ",min_clearance_{}", o.name);
    }
    out.push_str(
        ",time_in_forbidden,forbidden_entries,first_detection_time,first_forbidden_time,steps,outcome\n",
    );
    for s in summaries {
        let _ = write!(
            out,
            "{},{},{},{}",
            s.scheme,
            s.reached_goal,
            optional(s.time_to_goal),
            optional(Some(s.path_length))
        );
        for &c in &s.min_clearance {
            let _ = write!(out, ",{}", optional(Some(c)));
        }
        let _ = writeln!(
            out,
            ",{},{},{},{},{},{}",
            optional(Some(s.time_in_forbidden)),
            s.forbidden_entries,
            optional(s.first_detection_time),
            optional(s.first_forbidden_time),
            s.steps,
            s.outcome
        );
    }
    out
}

/// The table as a pretty-printed JSON array of [`RunSummary`] objects.
pub fn render_json(summaries: &[RunSummary]) -> String {
    // Serializing plain structs of finite numbers, strings and bools cannot fail.
    let mut s = serde_json::to_string_pretty(summaries)
        .unwrap_or_else(|e| unreachable!("RunSummary serializes: {e}"));
    s.push('\n');
    s
}
