//! The figure of a swarm scenario: every robot's path under every scheme,
//! over the static obstacles and their zones (the window, clipping and
//! obstacle drawing of the one-robot trajectory figure), with the starts,
//! the goals, and the robots that did not arrive circled where they ended.

use plotters::prelude::*;

use nsb_scenario::swarm::{SwarmScenario, SwarmTrace};

use super::Figure;
use super::error::PlotError;
use super::framing::{Framing, beyond_limit, view};
use super::style::scheme_colour;
use super::trajectory::{canvas, equal_axes, legend, nothing, obstacle};
use super::window::Window;

/// The most path points the figure draws over all runs: beyond it, every
/// k-th kept state only (the first and last always), so that a run of
/// thousands of robots stays a figure of a few megabytes.
const MOST_POINTS: usize = 200_000;

/// The stride of the kept states the figure draws (it draws the last too).
fn drawn_frames(traces: &[SwarmTrace]) -> usize {
    let points: usize = traces
        .iter()
        .map(|t| t.positions.len() * t.robots.len())
        .sum();
    points.div_ceil(MOST_POINTS).max(1)
}

/// Renders the figures of a swarm run: `trajectory`.
///
/// # Example
/// ```
/// use nsb_scenario::swarm::{SwarmScenario, simulate};
/// use nsb_cli::plot;
/// let s = SwarmScenario::from_path("../../scenarios/circle-swap.toml".as_ref()).unwrap();
/// let traces = vec![simulate(&s, nsb_core::Scheme::Nsb)];
/// let figs = plot::render_swarm(&s, &traces).unwrap();
/// assert_eq!(figs[0].kind, "trajectory");
/// assert!(figs[0].svg.contains("x [cm]"));
/// ```
pub fn render_swarm(
    scenario: &SwarmScenario,
    traces: &[SwarmTrace],
) -> Result<Vec<Figure>, PlotError> {
    Ok(vec![Figure {
        kind: "trajectory",
        svg: trajectories(scenario, traces)?,
    }])
}

/// Every kept position of every run, and the goals.
fn run_points(scenario: &SwarmScenario, traces: &[SwarmTrace]) -> Vec<(f64, f64)> {
    let mut pts: Vec<(f64, f64)> = scenario.starts().iter().map(|s| (s[0], s[1])).collect();
    for t in traces {
        for frame in &t.positions {
            pts.extend(frame.iter().map(|p| (p[0], p[1])));
        }
    }
    pts
}

fn trajectories(scenario: &SwarmScenario, traces: &[SwarmTrace]) -> Result<String, PlotError> {
    let title = format!(
        "Paths of a swarm of {} robots under each scheme",
        scenario.robots()
    );
    let goals = scenario.goals().iter().map(|g| (g[0], g[1]));
    let window = view(
        run_points(scenario, traces),
        goals,
        scenario.obstacles(),
        |_, _| None,
    );
    let framing = Framing::or_nothing(window, beyond_limit);
    canvas(720, &title, framing, |root, w| {
        draw(root, scenario, traces, w)
    })
}

fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, plotters::coord::Shift>,
    scenario: &SwarmScenario,
    traces: &[SwarmTrace],
    window: Window,
) -> Result<(), PlotError>
where
    DB::ErrorType: 'static,
{
    let caption = format!(
        "scenario `{}`; ● start, × goal, ○ where a robot that did not arrive ended",
        scenario.name
    );
    let (mut chart, window, px_per_unit) = match equal_axes(root, &caption, window)? {
        Ok(drawn) => drawn,
        Err(reason) => return nothing(root, &reason),
    };
    for (j, o) in scenario.obstacles().iter().enumerate() {
        obstacle(&mut chart, &window, px_per_unit, None, j, o)?;
    }
    let stride = drawn_frames(traces);
    for t in traces {
        let colour = scheme_colour(t.scheme);
        let s = &t.summary;
        let last = t.positions.len().saturating_sub(1);
        let frames: Vec<&Vec<[f64; 2]>> = t
            .positions
            .iter()
            .enumerate()
            .filter(|(k, _)| k % stride == 0 || *k == last)
            .map(|(_, f)| f)
            .collect();
        let mut label = Some(format!("{} ({}/{} arrived)", s.scheme, s.reached, s.robots));
        for i in 0..t.robots.len() {
            let path: Vec<(f64, f64)> = frames
                .iter()
                .filter_map(|f| f.get(i).map(|p| (p[0], p[1])))
                .collect();
            for run in window.clip(&path) {
                let anno =
                    chart.draw_series(LineSeries::new(run, colour.mix(0.8).stroke_width(1)))?;
                if let Some(label) = label.take() {
                    anno.label(label).legend(move |(x, y)| {
                        PathElement::new([(x, y), (x + 20, y)], colour.stroke_width(2))
                    });
                }
            }
        }
        for r in t
            .robots
            .iter()
            .filter(|r| r.outcome != nsb_core::sim::Outcome::Reached)
        {
            let end = (r.final_position[0], r.final_position[1]);
            if window.contains(end) {
                chart.draw_series([Circle::new(end, 5, colour.stroke_width(2))])?;
            }
        }
    }
    let inside = |pts: &[[f64; 2]]| -> Vec<(f64, f64)> {
        pts.iter()
            .map(|p| (p[0], p[1]))
            .filter(|&p| window.contains(p))
            .collect()
    };
    let starts = inside(scenario.starts());
    if !starts.is_empty() {
        chart
            .draw_series(starts.iter().map(|&p| Circle::new(p, 3, BLACK.filled())))?
            .label("starts")
            .legend(|(x, y)| Circle::new((x + 10, y), 3, BLACK.filled()));
    }
    let green = RGBColor(0, 100, 0);
    let goals = inside(scenario.goals());
    if !goals.is_empty() {
        chart
            .draw_series(
                goals
                    .iter()
                    .map(|&p| Cross::new(p, 4, green.stroke_width(2))),
            )?
            .label("goals")
            .legend(move |(x, y)| Cross::new((x + 10, y), 4, green.stroke_width(2)));
    }
    legend(&mut chart, &window, &run_points(scenario, traces))
}
