//! The time series of a team run, one line per scheme: the formation error
//! ‖σ̃_f‖, the barycenter error ‖σ̃_b‖, and the distances the stack keeps
//! (each obstacle's least clearance over the robots, the least distance
//! between two robots).

use nsb_scenario::team::{TeamRow, TeamScenario, TeamTask, TeamTrace};

use super::axis;
use super::error::PlotError;
use super::figures::{TIME, clearance_lines, last_time};
use super::panels::{HLine, Panel, Series, render};
use super::style::{DETECTION, FORBIDDEN, scheme_colour};

/// The last sample time that the time axis can show.
fn t_end(traces: &[TeamTrace]) -> f64 {
    last_time(traces.iter().flat_map(|t| t.samples.iter().map(|r| r.t)))
}

/// One line per scheme of `f` over the samples.
fn per_scheme(traces: &[TeamTrace], f: impl Fn(&TeamRow) -> Option<f64>) -> Vec<Series> {
    traces
        .iter()
        .map(|t| {
            Series::new(
                t.summary.scheme.clone(),
                scheme_colour(t.scheme),
                t.samples.iter().map(|r| f(r).map(|y| (r.t, y))).collect(),
            )
        })
        .collect()
}

/// One panel with one line per scheme.
fn single(
    title: &str,
    caption: String,
    y_label: &str,
    series: Vec<Series>,
    hlines: Vec<HLine>,
    traces: &[TeamTrace],
) -> Result<String, PlotError> {
    let panel = Panel {
        caption,
        y_label: y_label.into(),
        series,
        hlines,
        y_range: None,
    };
    render(title, TIME, t_end(traces), &[panel])
}

/// The formation error ‖σ̃_f‖ over time, with the formation tolerance.
pub(crate) fn formation_error(
    scenario: &TeamScenario,
    traces: &[TeamTrace],
) -> Result<String, PlotError> {
    let tolerance = scenario.formation_tolerance();
    single(
        "Formation error over time",
        "‖σ̃_f‖ = ‖s − σ_f‖: how far the robots are from their places in the shape".into(),
        "‖σ̃_f‖ [cm]",
        per_scheme(traces, |r| r.formation_error),
        vec![HLine {
            label: format!("formation_tolerance = {} cm", axis::short(tolerance)),
            colour: DETECTION,
            y: tolerance,
        }],
        traces,
    )
}

/// The barycenter error ‖σ̃_b‖ over time, with the goal tolerance.
pub(crate) fn barycenter_error(
    scenario: &TeamScenario,
    traces: &[TeamTrace],
) -> Result<String, PlotError> {
    let tolerance = scenario.goal_tolerance();
    single(
        "Barycenter error over time",
        "‖σ̃_b‖ = ‖σ_b,d − σ_b‖: the barycenter's distance to its goal".into(),
        "‖σ̃_b‖ [cm]",
        per_scheme(traces, |r| Some(r.barycenter_error)),
        vec![HLine {
            label: format!("goal_tolerance = {} cm", axis::short(tolerance)),
            colour: DETECTION,
            y: tolerance,
        }],
        traces,
    )
}

/// The smallest value of `members`' σ at a sample.
fn least(r: &TeamRow, members: &[usize]) -> Option<f64> {
    members
        .iter()
        .filter_map(|&m| r.tasks.get(m).map(|t| t.sigma))
        .filter(|s| s.is_finite())
        .reduce(f64::min)
}

/// One panel per obstacle entry (the least clearance over the robots, with
/// `d` and `thr`), and one of the least distance between two robots (with
/// the keep-apart `d` and twice the robots' radius).
pub(crate) fn distances(
    scenario: &TeamScenario,
    traces: &[TeamTrace],
) -> Result<String, PlotError> {
    let mut panels = Vec::new();
    for o in scenario.obstacles() {
        let members: Vec<usize> = scenario.entries()[o.task].members.clone().collect();
        let series: Vec<Series> =
            per_scheme(traces, |r| least(r, &members).filter(|&s| s <= 2.5 * o.thr));
        panels.push(Panel {
            caption: format!(
                "least clearance σ of any robot to {} (from its surface; drawn up to 2.5·thr)",
                o.name
            ),
            y_label: "σ [cm]".into(),
            series,
            hlines: clearance_lines(o.d, o.thr),
            y_range: None,
        });
    }
    let mut hlines: Vec<HLine> = Vec::new();
    for m in scenario.members() {
        if let TeamTask::KeepApart { d, .. } = m.task
            && !hlines.iter().any(|h| h.y == d)
        {
            hlines.push(HLine {
                label: format!("keep-apart d = {} cm", axis::short(d)),
                colour: FORBIDDEN,
                y: d,
            });
        }
    }
    if let Some(r) = scenario.radius() {
        hlines.push(HLine {
            label: format!("2 × radius = {} cm (contact)", axis::short(2.0 * r)),
            colour: DETECTION,
            y: 2.0 * r,
        });
    }
    panels.push(Panel {
        caption: "least distance between two robots".into(),
        y_label: "distance [cm]".into(),
        series: per_scheme(traces, |r| robot_distance(&r.positions)),
        hlines,
        y_range: None,
    });
    render(
        "Distances the team keeps over time",
        TIME,
        t_end(traces),
        &panels,
    )
}

/// The least distance between two of `positions`.
fn robot_distance(positions: &[[f64; 2]]) -> Option<f64> {
    let mut least: Option<f64> = None;
    for (i, a) in positions.iter().enumerate() {
        for b in &positions[i + 1..] {
            let d = (a[0] - b[0]).hypot(a[1] - b[1]);
            if d.is_finite() {
                least = Some(least.map_or(d, |l| l.min(d)));
            }
        }
    }
    least
}
