//! The figures of a team scenario: every robot's trajectory for every
//! scheme over the obstacles and their zones (the window, clipping and
//! obstacle drawing of the one-robot trajectory figure), and the
//! formation-error, barycenter-error and distance time series
//! ([`super::team_figures`]).

use plotters::prelude::*;

use nsb_scenario::scenario::ObstacleInfo;
use nsb_scenario::team::{TeamScenario, TeamTrace};

use super::error::PlotError;
use super::framing::{Framing, beyond_limit, centre_path, view};
use super::style::scheme_colour;
use super::trajectory::{canvas, circle, equal_axes, legend, nothing, obstacle, run_path};
use super::window::Window;
use super::{Figure, team_figures};

/// Renders every figure of a team run: `trajectory`, `formation-error`
/// (with a formation task), `barycenter-error` and `distance`.
///
/// # Example
/// ```
/// use nsb_scenario::team::{TeamScenario, simulate};
/// use nsb_cli::plot;
/// let s = TeamScenario::from_path("../../scenarios/formation.toml".as_ref()).unwrap();
/// let traces: Vec<_> = s.schemes().iter().map(|&k| simulate(&s, k)).collect();
/// let figs = plot::render_team(&s, &traces).unwrap();
/// let kinds: Vec<_> = figs.iter().map(|f| f.kind).collect();
/// assert_eq!(kinds, ["trajectory", "formation-error", "barycenter-error", "distance"]);
/// ```
pub fn render_team(
    scenario: &TeamScenario,
    traces: &[TeamTrace],
) -> Result<Vec<Figure>, PlotError> {
    let mut out = vec![Figure {
        kind: "trajectory",
        svg: trajectories(scenario, traces)?,
    }];
    if scenario.formation_member().is_some() {
        out.push(Figure {
            kind: "formation-error",
            svg: team_figures::formation_error(scenario, traces)?,
        });
    }
    out.push(Figure {
        kind: "barycenter-error",
        svg: team_figures::barycenter_error(scenario, traces)?,
    });
    out.push(Figure {
        kind: "distance",
        svg: team_figures::distances(scenario, traces)?,
    });
    Ok(out)
}

/// The path of obstacle entry `j`'s centre over the longest run, if it moves.
fn obstacle_path(traces: &[TeamTrace], j: usize, o: &ObstacleInfo) -> Option<Vec<(f64, f64)>> {
    centre_path(
        traces.iter().map(|t| &t.samples[..]),
        |r| &r.obstacles,
        j,
        o.velocity,
    )
}

/// Where each robot is when the team has arrived: the goal plus its offset
/// in the shape (for a fixed goal and a formation).
fn places(scenario: &TeamScenario) -> Vec<(f64, f64)> {
    let g = scenario.goal();
    match (scenario.shape(), scenario.goal_velocity()) {
        (Some(shape), [0.0, 0.0]) => shape.iter().map(|s| (g[0] + s[0], g[1] + s[1])).collect(),
        _ => Vec::new(),
    }
}

/// Every robot's positions over every run, its end, and the starts.
fn run_points(scenario: &TeamScenario, traces: &[TeamTrace]) -> Vec<(f64, f64)> {
    let mut pts: Vec<(f64, f64)> = scenario.starts().iter().map(|s| (s[0], s[1])).collect();
    for t in traces {
        for r in &t.samples {
            pts.extend(r.positions.iter().map(|p| (p[0], p[1])));
        }
        pts.extend(t.final_positions.iter().map(|p| (p[0], p[1])));
    }
    pts
}

/// The view: the runs, and the goal, the robots' places there and the
/// detection zones near them (as the one-robot figure chooses its view).
fn window(scenario: &TeamScenario, traces: &[TeamTrace]) -> Option<Window> {
    let g = scenario.goal();
    view(
        run_points(scenario, traces),
        places(scenario).into_iter().chain([(g[0], g[1])]),
        scenario.obstacles(),
        |j, o| obstacle_path(traces, j, o),
    )
}

/// The trajectories of every robot under every scheme.
fn trajectories(scenario: &TeamScenario, traces: &[TeamTrace]) -> Result<String, PlotError> {
    let title = format!(
        "Trajectories of a team of {} robots under each scheme",
        scenario.robots()
    );
    let framing = Framing::or_nothing(window(scenario, traces), beyond_limit);
    canvas(620, &title, framing, |root, w| {
        draw(root, scenario, traces, w)
    })
}

/// `points` closed into a polygon's outline.
fn closed(points: &[[f64; 2]]) -> Vec<(f64, f64)> {
    let mut out: Vec<(f64, f64)> = points.iter().map(|p| (p[0], p[1])).collect();
    if let Some(&first) = out.first() {
        out.push(first);
    }
    out
}

fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, plotters::coord::Shift>,
    scenario: &TeamScenario,
    traces: &[TeamTrace],
    window: Window,
) -> Result<(), PlotError>
where
    DB::ErrorType: 'static,
{
    let caption = format!(
        "scenario `{}`; solid: robots, dashed: barycenter, thin: formation at the end",
        scenario.name
    );
    let (mut chart, window, px_per_unit) = match equal_axes(root, &caption, window)? {
        Ok(drawn) => drawn,
        Err(reason) => return nothing(root, &reason),
    };
    for (j, o) in scenario.obstacles().iter().enumerate() {
        let path = obstacle_path(traces, j, o);
        obstacle(&mut chart, &window, px_per_unit, path.as_deref(), j, o)?;
    }
    // The shape at the start, in black.
    for run in window.clip(&closed(scenario.starts())) {
        chart.draw_series(LineSeries::new(run, BLACK.mix(0.5).stroke_width(1)))?;
    }
    for t in traces {
        let colour = scheme_colour(t.scheme);
        let robots = t.final_positions.len();
        let outcome = if t.summary.reached_goal {
            String::new()
        } else {
            format!(" ({}; ○ = end)", t.summary.outcome.replace('_', " "))
        };
        let mut label = Some(format!("{}{outcome}", t.summary.scheme));
        for i in 0..robots {
            let mut path: Vec<(f64, f64)> = t
                .samples
                .iter()
                .filter_map(|r| r.positions.get(i).map(|p| (p[0], p[1])))
                .collect();
            path.push((t.final_positions[i][0], t.final_positions[i][1]));
            run_path(&mut chart, &window, &path, colour, &mut label)?;
        }
        let n = robots.max(1) as f64;
        let mut barycenter: Vec<(f64, f64)> = t
            .samples
            .iter()
            .map(|r| &r.positions)
            .chain([&t.final_positions])
            .map(|ps| {
                let (x, y) = ps.iter().fold((0.0, 0.0), |a, p| (a.0 + p[0], a.1 + p[1]));
                (x / n, y / n)
            })
            .collect();
        barycenter.dedup();
        for run in window.clip(&barycenter) {
            chart.draw_series(DashedLineSeries::new(run, 6, 4, colour.stroke_width(1)))?;
        }
        for run in window.clip(&closed(&t.final_positions)) {
            chart.draw_series(LineSeries::new(run, colour.mix(0.7).stroke_width(1)))?;
        }
        if !t.summary.reached_goal {
            for p in &t.final_positions {
                let end = (p[0], p[1]);
                if window.contains(end) {
                    chart.draw_series([Circle::new(end, 6, colour.stroke_width(2))])?;
                }
            }
        }
    }
    let starts: Vec<(f64, f64)> = scenario
        .starts()
        .iter()
        .map(|s| (s[0], s[1]))
        .filter(|&p| window.contains(p))
        .collect();
    if !starts.is_empty() {
        chart
            .draw_series(starts.iter().map(|&p| Circle::new(p, 4, BLACK.filled())))?
            .label("starts")
            .legend(|(x, y)| Circle::new((x + 10, y), 4, BLACK.filled()));
    }
    let green = RGBColor(0, 100, 0);
    let g = scenario.goal();
    if window.contains((g[0], g[1])) {
        chart
            .draw_series([TriangleMarker::new((g[0], g[1]), 7, green.filled())])?
            .label("barycenter goal")
            .legend(move |(x, y)| TriangleMarker::new((x + 10, y), 5, green.filled()));
        for run in window.clip(&circle(g, scenario.goal_tolerance())) {
            chart.draw_series(LineSeries::new(run, green.stroke_width(1)))?;
        }
    }
    let places: Vec<(f64, f64)> = places(scenario)
        .into_iter()
        .filter(|&p| window.contains(p))
        .collect();
    if !places.is_empty() {
        chart
            .draw_series(
                places
                    .iter()
                    .map(|&p| Cross::new(p, 5, green.stroke_width(2))),
            )?
            .label("places at the goal")
            .legend(move |(x, y)| Cross::new((x + 10, y), 4, green.stroke_width(2)));
    }
    let mut drawn = run_points(scenario, traces);
    drawn.push((g[0], g[1]));
    legend(&mut chart, &window, &drawn)
}
