//! The time-series figures of the paper, for every scheme of a scenario:
//! velocities (fig. 7b), distance to the obstacles (fig. 8), θ and rng
//! (fig. 9) and activation (fig. 10).

use super::axis;
use super::error::PlotError;
use super::panels::{HLine, Panel, Series, render};
use super::style::{COMMAND, DETECTION, FORBIDDEN, scheme_colour, task_colour};
use nsb_scenario::scenario::Scenario;
use nsb_scenario::trace::{Row, TaskRow, Trace};

/// The time axis description (of the team's figures too).
pub(super) const TIME: &str = "time t [s]";

/// The last of the sample times `times` that the time axis can show.
pub(super) fn last_time(times: impl IntoIterator<Item = f64>) -> f64 {
    times
        .into_iter()
        .filter(|&t| axis::in_limit(t))
        .fold(0.0, f64::max)
}

/// The last sample time that the time axis can show.
fn t_end(traces: &[Trace]) -> f64 {
    last_time(traces.iter().flat_map(|t| t.samples.iter().map(|r| r.t)))
}

/// The lines at an obstacle's `d` (forbidden below) and `thr` (detection).
pub(super) fn clearance_lines(d: f64, thr: f64) -> Vec<HLine> {
    vec![
        HLine {
            label: format!("d = {} cm", axis::short(d)),
            colour: FORBIDDEN,
            y: d,
        },
        HLine {
            label: format!("thr = {} cm", axis::short(thr)),
            colour: DETECTION,
            y: thr,
        },
    ]
}

/// Task `i`'s row of a sample, if there is one.
fn task_row(r: &Row, i: usize) -> Option<&TaskRow> {
    r.tasks.get(i)
}

fn curve(trace: &Trace, f: impl Fn(&Row) -> Option<f64>) -> Vec<Option<(f64, f64)>> {
    trace
        .samples
        .iter()
        .map(|r| f(r).map(|y| (r.t, y)))
        .collect()
}

fn norm(v: [f64; 2]) -> f64 {
    v[0].hypot(v[1])
}

/// Fig. 7b: each task's velocity norm while it is active, `level · ‖v_i‖`
/// (an inactive obstacle task contributes nothing, as in the paper's figure),
/// and the commanded ‖v‖, one panel per scheme.
pub(crate) fn velocities(scenario: &Scenario, traces: &[Trace]) -> Result<String, PlotError> {
    let panels: Vec<Panel> = traces
        .iter()
        .map(|t| {
            let mut series: Vec<Series> = scenario
                .tasks()
                .iter()
                .enumerate()
                .map(|(i, task)| {
                    Series::new(
                        format!("‖v {}‖ (task {}), while active", task.name, i + 1),
                        task_colour(i),
                        curve(t, |r| {
                            task_row(r, i).map(|k| k.activation * norm(k.velocity))
                        }),
                    )
                })
                .collect();
            series.push(
                Series::new(
                    "‖v‖ commanded",
                    COMMAND,
                    curve(t, |r| Some(norm(r.command))),
                )
                .thin(),
            );
            Panel {
                caption: format!("{}: task and commanded velocities", t.summary.scheme),
                y_label: "speed [cm/s]".into(),
                series,
                hlines: Vec::new(),
                y_range: None,
            }
        })
        .collect();
    render(
        "Velocity norms over time (cf. fig. 7b)",
        TIME,
        t_end(traces),
        &panels,
    )
}

/// Fig. 8: clearance σ to each obstacle for every scheme, with `d` and `thr` marked.
pub(crate) fn distances(scenario: &Scenario, traces: &[Trace]) -> Result<String, PlotError> {
    let panels: Vec<Panel> = scenario
        .obstacles()
        .iter()
        .map(|o| {
            let series: Vec<Series> = traces
                .iter()
                .map(|t| {
                    Series::new(
                        t.summary.scheme.clone(),
                        scheme_colour(t.scheme),
                        curve(t, |r| {
                            task_row(r, o.task)
                                .map(|k| k.sigma)
                                .filter(|&s| s <= 2.5 * o.thr)
                        }),
                    )
                })
                .collect();
            // Near d and thr is where the schemes differ (fig. 8): curves stop
            // at 2.5·thr, and the legend sits in the headroom above. Fitted
            // to the curves instead where 3.6·thr would squash them (a thr
            // ten times beyond every σ and d) or cannot be drawn.
            let top = series
                .iter()
                .flat_map(|s| s.points.iter().flatten().map(|p| p.1))
                .filter(|&y| axis::in_limit(y))
                .fold(o.d, f64::max);
            let fixed = 3.6 * o.thr;
            Panel {
                caption: format!(
                    "distance σ to {} (from its surface; drawn up to 2.5·thr)",
                    o.name
                ),
                y_label: "σ [cm]".into(),
                series,
                hlines: clearance_lines(o.d, o.thr),
                y_range: (fixed <= 10.0 * top).then_some((0.0, fixed)),
            }
        })
        .collect();
    render(
        "Distance to the obstacles (cf. fig. 8)",
        TIME,
        t_end(traces),
        &panels,
    )
}

/// Fig. 9: θ (eq. 17) and rng (eq. 18) of each obstacle, one panel per scheme.
pub(crate) fn angles(scenario: &Scenario, traces: &[Trace]) -> Result<String, PlotError> {
    let obstacles = scenario.obstacles();
    let panels: Vec<Panel> = traces
        .iter()
        .map(|t| {
            let mut series = Vec::new();
            for (j, o) in obstacles.iter().enumerate() {
                let c = task_colour(j);
                series.push(Series::new(
                    format!("θ {}", o.name),
                    c,
                    curve(t, |r| task_row(r, o.task).and_then(|k| k.theta)),
                ));
                series.push(
                    Series::new(
                        format!("rng {}", o.name),
                        c,
                        curve(t, |r| task_row(r, o.task).and_then(|k| k.rng)),
                    )
                    .dashed(),
                );
            }
            Panel {
                caption: format!(
                    "{}: θ (angle between r and v_d) and rng; active needs θ < rng",
                    t.summary.scheme
                ),
                y_label: "angle [rad]".into(),
                series,
                hlines: Vec::new(),
                y_range: Some((0.0, 4.2)),
            }
        })
        .collect();
    render(
        "θ and rng over time (cf. fig. 9)",
        TIME,
        t_end(traces),
        &panels,
    )
}

/// Fig. 10: each obstacle task's activation level, one panel per scheme.
pub(crate) fn activation(scenario: &Scenario, traces: &[Trace]) -> Result<String, PlotError> {
    let obstacles = scenario.obstacles();
    let panels: Vec<Panel> = traces
        .iter()
        .map(|t| {
            let series = obstacles
                .iter()
                .enumerate()
                .map(|(j, o)| {
                    // Hold each level for its sample period: a staircase.
                    let mut pts = Vec::with_capacity(2 * t.samples.len());
                    for w in t.samples.windows(2) {
                        let a = task_row(&w[0], o.task).map(|k| k.activation);
                        pts.push(a.map(|a| (w[0].t, a)));
                        pts.push(a.map(|a| (w[1].t, a)));
                    }
                    if let Some(last) = t.samples.last() {
                        pts.push(task_row(last, o.task).map(|k| (last.t, k.activation)));
                    }
                    let switches = t.activation_switches(o.task);
                    Series::new(
                        format!("{} ({switches} switches)", o.name),
                        task_colour(j),
                        pts,
                    )
                })
                .collect();
            Panel {
                caption: format!("{}: obstacle activation (1 on, 0 off)", t.summary.scheme),
                y_label: "activation level [-]".into(),
                series,
                hlines: Vec::new(),
                y_range: Some((-0.05, 1.25)),
            }
        })
        .collect();
    render(
        "Activation over time (cf. fig. 10)",
        TIME,
        t_end(traces),
        &panels,
    )
}

/// A unicycle's wheel speeds (left and right, after the limit), one panel
/// per scheme, with the limit `±max_wheel_speed` marked.
pub(crate) fn wheels(traces: &[Trace], max_wheel_speed: Option<f64>) -> Result<String, PlotError> {
    let panels: Vec<Panel> = traces
        .iter()
        .map(|t| {
            let wheel = |i: usize| curve(t, move |r| r.wheels.map(|w| w[i]));
            let hlines = max_wheel_speed
                .map(|m| {
                    [m, -m]
                        .into_iter()
                        .map(|y| HLine {
                            label: format!("limit {} cm/s", axis::short(y)),
                            colour: FORBIDDEN,
                            y,
                        })
                        .collect()
                })
                .unwrap_or_default();
            Panel {
                caption: format!("{}: wheel ground speeds", t.summary.scheme),
                y_label: "speed [cm/s]".into(),
                series: vec![
                    Series::new("left wheel", task_colour(1), wheel(0)),
                    Series::new("right wheel", task_colour(2), wheel(1)).dashed(),
                ],
                hlines,
                y_range: None,
            }
        })
        .collect();
    render(
        "Wheel speeds of the differential-drive robot",
        TIME,
        t_end(traces),
        &panels,
    )
}
