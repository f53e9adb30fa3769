//! What `nsb run` writes for a swarm scenario: the per-robot CSV of a run
//! and the results table (text, CSV, JSON).
//!
//! Floats use Rust's shortest round-trip form, as in the other CSV files,
//! so that a reader gets back the very bits the run ended with.

use std::fmt::Write;

use nsb_scenario::swarm::{SwarmScenario, SwarmSummary, SwarmTrace};

use super::csv::cell;
use super::table::{fixed, layout, optional, time_decimals};

/// The per-robot CSV header.
pub const HEADER: &str = "robot,start_x,start_y,goal_x,goal_y,radius,max_speed,outcome,\
arrival_time,path_length,final_x,final_y,final_distance";

/// The per-robot CSV of `trace`: one row per robot, in robot order, with
/// its start, goal, radius and max speed, how its run ended, when it
/// arrived (empty if it did not), the length of its path, where it ended
/// and its distance to its goal there.
///
/// # Example
/// ```
/// use nsb_scenario::swarm::{SwarmScenario, simulate};
/// use nsb_cli::output::swarm;
/// let s = SwarmScenario::from_path("../../scenarios/circle-swap.toml".as_ref()).unwrap();
/// let text = swarm::render(&s, &simulate(&s, nsb_core::Scheme::Nsb));
/// let mut lines = text.lines();
/// assert_eq!(lines.next(), Some(swarm::HEADER));
/// assert!(lines.next().unwrap().starts_with("0,600,0,-600,"));
/// assert_eq!(text.lines().count(), 1 + s.robots());
/// ```
pub fn render(scenario: &SwarmScenario, trace: &SwarmTrace) -> String {
    let mut out = String::from(HEADER);
    out.push('\n');
    let dt = scenario.dt();
    for (i, r) in trace.robots.iter().enumerate() {
        let _ = write!(out, "{i}");
        let (s, g) = (scenario.starts()[i], scenario.goals()[i]);
        for x in [
            s[0],
            s[1],
            g[0],
            g[1],
            scenario.radii()[i],
            scenario.max_speeds()[i],
        ] {
            cell(&mut out, x);
        }
        let _ = write!(out, ",{},", r.outcome.name());
        out.push_str(&optional(r.arrival_step.map(|k| k as f64 * dt)));
        let p = r.final_position;
        let to_goal = (p[0] - g[0]).hypot(p[1] - g[1]);
        for x in [r.path_length, p[0], p[1], to_goal] {
            cell(&mut out, x);
        }
        out.push('\n');
    }
    out
}

/// The human-readable table: one row per metric, one column per scheme.
///
/// # Example
/// ```
/// use nsb_scenario::swarm::{SwarmScenario, simulate};
/// use nsb_cli::output::swarm;
/// let s = SwarmScenario::from_path("../../scenarios/circle-swap.toml".as_ref()).unwrap();
/// let traces = vec![simulate(&s, nsb_core::Scheme::Nsb)];
/// let text = swarm::render_table(&s, &traces);
/// assert!(text.contains("arrived"));
/// assert!(text.contains("closest pair: gap"));
/// ```
pub fn render_table(scenario: &SwarmScenario, traces: &[SwarmTrace]) -> String {
    let dt = scenario.dt();
    let dec = time_decimals(dt);
    let mut rows: Vec<(String, Vec<String>)> = Vec::new();
    let mut row = |label: &str, f: &dyn Fn(&SwarmSummary) -> String| {
        rows.push((
            label.to_owned(),
            traces.iter().map(|t| f(&t.summary)).collect(),
        ));
    };
    row("arrived", &|s| format!("{}/{}", s.reached, s.robots));
    row("stuck", &|s| s.stuck.to_string());
    row("timed out", &|s| s.timed_out.to_string());
    row("diverged", &|s| s.diverged.to_string());
    row("collisions (pair-steps)", &|s| {
        s.contact_pair_steps.to_string()
    });
    row("robots touched", &|s| s.robots_touched.to_string());
    row("closest pair: gap [cm]", &|s| fixed(s.closest_gap, 3));
    row("closest pair: robots", &|s| match s.closest_robots {
        Some([i, j]) => format!("{i}, {j}"),
        None => "-".to_owned(),
    });
    row("makespan [steps]", &|s| {
        s.makespan.map_or("-".to_owned(), |m| m.to_string())
    });
    row("makespan [s]", &|s| fixed(s.time_to_goal, dec));
    row("mean arrival [s]", &|s| fixed(s.mean_arrival_time, dec));
    row("steps", &|s| s.steps.to_string());
    let schemes: Vec<&str> = traces.iter().map(|t| t.summary.scheme.as_str()).collect();
    let mut out = layout(&schemes, &rows);
    let _ = writeln!(
        out,
        "\nA swarm of {} robots, each with its own stack, Δt = {dt} s, at most {} steps. A \
         collision is two bodies overlapping (centres closer than the sum of the radii), \
         counted at every state; the closest pair is among those that came within the \
         clearance d (gap: distance less both radii).",
        scenario.robots(),
        scenario.max_steps()
    );
    out
}

/// The table as CSV: one row per scheme, columns named like the JSON
/// fields (`closest_robots` as `closest_robot_a,closest_robot_b`); empty
/// cells for `null`.
pub fn render_csv(summaries: &[SwarmSummary]) -> String {
    let mut out = String::from(
        "scheme,reached_goal,time_to_goal,outcome,steps,robots,reached,stuck,timed_out,\
         diverged,makespan,mean_arrival_time,contact_pair_steps,most_contacts,robots_touched,\
         closest_distance,closest_gap,closest_robot_a,closest_robot_b,closest_step\n",
    );
    let count = |x: Option<usize>| x.map(|x| x.to_string()).unwrap_or_default();
    for s in summaries {
        let _ = writeln!(
            out,
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
            s.scheme,
            s.reached_goal,
            optional(s.time_to_goal),
            s.outcome,
            s.steps,
            s.robots,
            s.reached,
            s.stuck,
            s.timed_out,
            s.diverged,
            count(s.makespan),
            optional(s.mean_arrival_time),
            s.contact_pair_steps,
            s.most_contacts,
            s.robots_touched,
            optional(s.closest_distance),
            optional(s.closest_gap),
            count(s.closest_robots.map(|r| r[0])),
            count(s.closest_robots.map(|r| r[1])),
            count(s.closest_step),
        );
    }
    out
}

/// The table as a pretty-printed JSON array of [`SwarmSummary`] objects.
pub fn render_json(summaries: &[SwarmSummary]) -> String {
    let mut s = serde_json::to_string_pretty(summaries)
        .unwrap_or_else(|e| unreachable!("SwarmSummary serializes: {e}"));
    s.push('\n');
    s
}
