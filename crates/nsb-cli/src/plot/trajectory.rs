//! Trajectories of every scheme over the obstacles, with their forbidden
//! (σ < d) and detection (σ < thr) zones: the paper's figures 5a–7a,
//! overlaid, and a zoom on one obstacle. Both axes use the same scale, so
//! circles look like circles. Walls and boxes are drawn with their zones'
//! outlines offset by d and thr; a moving obstacle also with the path of its
//! centre and its forbidden zone where the first run ended.

use plotters::prelude::*;

use nsb_core::task::Shape;

use super::axis;
use super::error::PlotError;
use super::framing::{Framing, obstacle_path};
use super::style::{CAPTION, DETECTION, FONT, FORBIDDEN, LABEL, TITLE, WIDTH, scheme_colour};
use super::window::Window;
use nsb_scenario::outline::{outline, shifted};
use nsb_scenario::scenario::{ObstacleInfo, Scenario};
use nsb_scenario::trace::Trace;

/// The corner of `window` where the legend hides the fewest of `points`.
pub(crate) fn quietest_corner(window: &Window, points: &[(f64, f64)]) -> SeriesLabelPosition {
    // The legend covers roughly a third of the width and height.
    let (w, h) = (window.x.1 - window.x.0, window.y.1 - window.y.0);
    let corners = [
        (
            SeriesLabelPosition::UpperRight,
            window.x.1 - 0.35 * w,
            window.y.1 - 0.35 * h,
            true,
            true,
        ),
        (
            SeriesLabelPosition::UpperLeft,
            window.x.0 + 0.35 * w,
            window.y.1 - 0.35 * h,
            false,
            true,
        ),
        (
            SeriesLabelPosition::LowerRight,
            window.x.1 - 0.35 * w,
            window.y.0 + 0.35 * h,
            true,
            false,
        ),
        (
            SeriesLabelPosition::LowerLeft,
            window.x.0 + 0.35 * w,
            window.y.0 + 0.35 * h,
            false,
            false,
        ),
    ];
    let mut best = (usize::MAX, SeriesLabelPosition::UpperRight);
    for (pos, x, y, right, upper) in corners {
        let hidden = points
            .iter()
            .filter(|p| window.contains(**p))
            .filter(|p| (p.0 > x) == right && (p.1 > y) == upper)
            .count();
        if hidden < best.0 {
            best = (hidden, pos);
        }
    }
    best.1
}

pub(crate) fn circle(c: [f64; 2], r: f64) -> Vec<(f64, f64)> {
    (0..=180)
        .map(|i| {
            let a = i as f64 * std::f64::consts::TAU / 180.0;
            (c[0] + r * a.cos(), c[1] + r * a.sin())
        })
        .collect()
}

pub(crate) type Chart<'a, DB> = ChartContext<
    'a,
    DB,
    Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
>;

pub(crate) fn build_chart<'a, DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    caption: &str,
    w: Window,
) -> Result<Chart<'a, DB>, PlotError>
where
    DB::ErrorType: 'static,
{
    Ok(ChartBuilder::on(area)
        .caption(caption, (FONT, CAPTION))
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(60)
        .build_cartesian_2d(w.x.0..w.x.1, w.y.0..w.y.1)?)
}

/// Draws the trajectories as `framing` says on a canvas `height` px tall.
pub(crate) fn render(
    scenario: &Scenario,
    traces: &[Trace],
    title: &str,
    framing: Framing,
    height: u32,
) -> Result<String, PlotError> {
    canvas(height, title, framing, |root, w| {
        draw(root, scenario, traces, w)
    })
}

/// A figure `height` px tall titled `title`: `draw` in the window of
/// `framing`, or why nothing can be drawn (the one-robot, team and swarm
/// trajectory figures).
pub(crate) fn canvas(
    height: u32,
    title: &str,
    framing: Framing,
    draw: impl FnOnce(
        &DrawingArea<SVGBackend<'_>, plotters::coord::Shift>,
        Window,
    ) -> Result<(), PlotError>,
) -> Result<String, PlotError> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (WIDTH, height)).into_drawing_area();
        root.fill(&WHITE)?;
        let root = root.titled(title, (FONT, TITLE))?;
        match framing {
            Framing::Window(w) => draw(&root, w)?,
            Framing::Nothing(reason) => nothing(&root, &reason)?,
        }
        root.present()?;
    }
    Ok(svg)
}

/// A chart with both axes to one scale, its window and its pixels per unit.
pub(crate) type Scaled<'a, DB> = (Chart<'a, DB>, Window, f64);

/// A chart on `root` of `window` widened to the plotting area's aspect, so
/// that both axes have one scale, with its mesh drawn; with the window and
/// the pixels per unit. `Err(reason)` if that window cannot be drawn.
pub(crate) fn equal_axes<'a, DB: DrawingBackend>(
    root: &DrawingArea<DB, plotters::coord::Shift>,
    caption: &str,
    window: Window,
) -> Result<Result<Scaled<'a, DB>, String>, PlotError>
where
    DB::ErrorType: 'static,
{
    let build = |w: Window| build_chart(root, caption, w);
    // Measure the plotting area, then widen the window to its aspect.
    let (pw, ph) = {
        let probe = build(window)?;
        let (x, y) = probe.plotting_area().dim_in_pixel();
        (f64::from(x.max(1)), f64::from(y.max(1)))
    };
    let Some(window) = window.with_aspect(pw, ph) else {
        return Ok(Err(format!(
            "the runs span more than ±{} cm at one scale",
            axis::short(axis::LIMIT)
        )));
    };
    let px_per_unit = pw / (window.x.1 - window.x.0);
    let mut chart = build(window)?;
    let (fx, fy) = (
        axis::labeller(window.x.0, window.x.1),
        axis::labeller(window.y.0, window.y.1),
    );
    chart
        .configure_mesh()
        .x_desc("x [cm]")
        .y_desc("y [cm]")
        .x_label_formatter(&fx)
        .y_label_formatter(&fy)
        .axis_desc_style((FONT, LABEL))
        .label_style((FONT, 13))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()?;
    Ok(Ok((chart, window, px_per_unit)))
}

/// Draws the figure in `window`, widened to the plotting area's aspect.
fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, plotters::coord::Shift>,
    scenario: &Scenario,
    traces: &[Trace],
    window: Window,
) -> Result<(), PlotError>
where
    DB::ErrorType: 'static,
{
    {
        let caption = format!("scenario `{}`; both axes to the same scale", scenario.name);
        let (mut chart, window, px_per_unit) = match equal_axes(root, &caption, window)? {
            Ok(drawn) => drawn,
            Err(reason) => return nothing(root, &reason),
        };

        for (i, o) in scenario.obstacles().iter().enumerate() {
            let path = obstacle_path(traces, i, o.velocity);
            obstacle(&mut chart, &window, px_per_unit, path.as_deref(), i, o)?;
        }

        for t in traces {
            let colour = scheme_colour(t.scheme);
            let mut path: Vec<(f64, f64)> = t
                .samples
                .iter()
                .map(|r| (r.position[0], r.position[1]))
                .collect();
            path.push((t.final_position[0], t.final_position[1]));
            let outcome = if t.summary.reached_goal {
                ""
            } else {
                " (goal not reached; ○ = end)"
            };
            let mut label = Some(format!("{}{outcome}", t.summary.scheme));
            run_path(&mut chart, &window, &path, colour, &mut label)?;
        }

        // Where the runs that missed the goal ended (they may overlap on the path).
        for t in traces.iter().filter(|t| !t.summary.reached_goal) {
            let end = (t.final_position[0], t.final_position[1]);
            if window.contains(end) {
                let colour = scheme_colour(t.scheme);
                chart.draw_series([Circle::new(end, 7, colour.stroke_width(2))])?;
            }
        }

        let s = scenario.start();
        if window.contains((s[0], s[1])) {
            chart
                .draw_series([Circle::new((s[0], s[1]), 5, BLACK.filled())])?
                .label("start")
                .legend(|(x, y)| Circle::new((x + 10, y), 4, BLACK.filled()));
        }
        let g = scenario.goal();
        if window.contains((g[0], g[1])) {
            chart
                .draw_series([TriangleMarker::new(
                    (g[0], g[1]),
                    7,
                    RGBColor(0, 100, 0).filled(),
                )])?
                .label("goal")
                .legend(|(x, y)| TriangleMarker::new((x + 10, y), 5, RGBColor(0, 100, 0).filled()));
            for run in window.clip(&circle(g, scenario.goal_tolerance())) {
                chart.draw_series(LineSeries::new(run, RGBColor(0, 100, 0).stroke_width(1)))?;
            }
        }

        let mut drawn: Vec<(f64, f64)> = traces
            .iter()
            .flat_map(|t| t.samples.iter().map(|r| (r.position[0], r.position[1])))
            .collect();
        for o in scenario.obstacles() {
            drawn.extend(outline(&o.shape, o.thr));
        }
        drawn.push((scenario.goal()[0], scenario.goal()[1]));
        drawn.push((scenario.start()[0], scenario.start()[1]));
        legend(&mut chart, &window, &drawn)?;
    }
    Ok(())
}

/// Draws the parts of `path` inside `window` in `colour`; the first part
/// drawn takes `label`, if it is still there, into the legend.
pub(crate) fn run_path<DB: DrawingBackend>(
    chart: &mut Chart<'_, DB>,
    window: &Window,
    path: &[(f64, f64)],
    colour: RGBColor,
    label: &mut Option<String>,
) -> Result<(), PlotError>
where
    DB::ErrorType: 'static,
{
    for run in window.clip(path) {
        let anno = chart.draw_series(LineSeries::new(run, colour.stroke_width(2)))?;
        if let Some(label) = label.take() {
            anno.label(label).legend(move |(x, y)| {
                PathElement::new([(x, y), (x + 20, y)], colour.stroke_width(2))
            });
        }
    }
    Ok(())
}

/// The legend, in the corner of `window` where it hides the fewest of `drawn`.
pub(crate) fn legend<'a, DB: DrawingBackend + 'a>(
    chart: &mut Chart<'a, DB>,
    window: &Window,
    drawn: &[(f64, f64)],
) -> Result<(), PlotError>
where
    DB::ErrorType: 'static,
{
    chart
        .configure_series_labels()
        .position(quietest_corner(window, drawn))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font((FONT, 13))
        .draw()?;
    Ok(())
}

/// The figure without a plot: the title and `reason` (see [`Framing::Nothing`]).
pub(crate) fn nothing<DB: DrawingBackend>(
    root: &DrawingArea<DB, plotters::coord::Shift>,
    reason: &str,
) -> Result<(), PlotError>
where
    DB::ErrorType: 'static,
{
    let (w, h) = root.dim_in_pixel();
    let at = (
        i32::try_from(w / 2).unwrap_or(0),
        i32::try_from(h / 2).unwrap_or(0),
    );
    let style =
        TextStyle::from((FONT, LABEL).into_font()).pos(plotters::style::text_anchor::Pos::new(
            plotters::style::text_anchor::HPos::Center,
            plotters::style::text_anchor::VPos::Center,
        ));
    root.draw(&Text::new(format!("Nothing to plot: {reason}."), at, style))?;
    Ok(())
}

/// Obstacle `o` (the `i`-th): its forbidden zone filled, its detection zone
/// dashed, its body, and for a moving one its centre's `path` and its
/// forbidden zone at the path's end (that of the longest run); all cut to `window`.
pub(crate) fn obstacle<DB: DrawingBackend>(
    chart: &mut Chart<'_, DB>,
    window: &Window,
    px_per_unit: f64,
    path: Option<&[(f64, f64)]>,
    i: usize,
    o: &ObstacleInfo,
) -> Result<(), PlotError>
where
    DB::ErrorType: 'static,
{
    let circle_shape = matches!(o.shape, Shape::Circle { .. });
    let forbidden = outline(&o.shape, o.d);
    let mut anno = None;
    if circle_shape && forbidden.iter().all(|&p| window.contains(p)) {
        // Whole: an SVG <circle> (the axes share one scale), smoother than a
        // polyline on plotters' integer pixel grid.
        let c = (o.centre[0], o.centre[1]);
        let r = ((o.radius + o.d) * px_per_unit).round() as i32;
        chart.draw_series([Circle::new(c, r, FORBIDDEN.mix(0.12).filled())])?;
        anno = Some(chart.draw_series([Circle::new(c, r, FORBIDDEN.stroke_width(1))])?);
    } else {
        if let Some(inside) = window.fill(&forbidden) {
            chart.draw_series([Polygon::new(inside, FORBIDDEN.mix(0.12).filled())])?;
        }
        for run in window.clip(&forbidden) {
            anno = Some(chart.draw_series(LineSeries::new(run, FORBIDDEN.stroke_width(1)))?);
        }
    }
    if let (0, Some(anno)) = (i, anno) {
        anno.label("forbidden zone σ < d").legend(|(x, y)| {
            Rectangle::new([(x, y - 5), (x + 20, y + 5)], FORBIDDEN.mix(0.3).filled())
        });
    }
    let detection = outline(&o.shape, o.thr);
    let mut anno = None;
    for run in window.clip(&detection) {
        anno =
            Some(chart.draw_series(DashedLineSeries::new(run, 6, 4, DETECTION.stroke_width(1)))?);
    }
    if let (0, Some(anno)) = (i, anno) {
        anno.label("detection zone σ < thr")
            .legend(|(x, y)| PathElement::new([(x, y), (x + 8, y)], DETECTION.stroke_width(1)));
    }
    let grey = RGBColor(90, 90, 90);
    // The shape as drawn in the file: an outline's own vertices, without its inflation.
    let body: Vec<(f64, f64)> = match o.shape {
        Shape::Polygon(_) | Shape::Polyline(_) => {
            let mut v: Vec<(f64, f64)> = o.shape.outline().iter().map(|p| (p.x, p.y)).collect();
            if let (Shape::Polygon(_), Some(&first)) = (o.shape, v.first()) {
                v.push(first);
            }
            v
        }
        _ => outline(&o.shape, 0.0),
    };
    match o.shape {
        Shape::Circle { .. } if o.radius > 0.0 && body.iter().all(|&p| window.contains(p)) => {
            let r = (o.radius * px_per_unit).round() as i32;
            chart.draw_series([Circle::new((o.centre[0], o.centre[1]), r, grey.filled())])?;
        }
        Shape::Circle { .. } if o.radius == 0.0 => {}
        Shape::Segment { .. } | Shape::Polyline(_) => {
            for run in window.clip(&body) {
                chart.draw_series(LineSeries::new(run, grey.stroke_width(4)))?;
            }
        }
        _ => {
            if let Some(inside) = window.fill(&body) {
                chart.draw_series([Polygon::new(inside, grey.filled())])?;
            }
        }
    }
    // An inflated outline: its inflated surface (σ = 0), thin.
    if !matches!(o.shape, Shape::Circle { .. }) && o.radius > 0.0 {
        for run in window.clip(&outline(&o.shape, 0.0)) {
            chart.draw_series(LineSeries::new(run, grey.stroke_width(1)))?;
        }
    }
    // A moving obstacle: its centre's path, and its forbidden zone where the
    // longest run ended (dotted).
    if let Some(path) = path {
        for run in window.clip(path) {
            chart.draw_series(DashedLineSeries::new(run, 2, 3, grey.stroke_width(2)))?;
        }
        if let (Some(&first), Some(&last)) = (path.first(), path.last()) {
            let end = shifted(&forbidden, (last.0 - first.0, last.1 - first.1));
            for run in window.clip(&end) {
                chart.draw_series(DashedLineSeries::new(run, 2, 3, FORBIDDEN.stroke_width(1)))?;
            }
            if window.contains(last) {
                chart.draw_series([EmptyElement::at(last)
                    + Text::new(
                        format!("{} at the end", o.name),
                        (6, 4),
                        (FONT, 12).into_font(),
                    )])?;
            }
        }
    }
    if !window.contains((o.centre[0], o.centre[1])) {
        return Ok(());
    }
    if circle_shape && o.radius == 0.0 {
        chart.draw_series([Cross::new(
            (o.centre[0], o.centre[1]),
            5,
            BLACK.stroke_width(2),
        )])?;
    }
    // Beside a circle's bottom; above a wall's or box's highest corner, off
    // the dark body; kept in the window.
    let (label, offset) = match &o.shape {
        Shape::Circle { .. } => ((o.centre[0], o.centre[1] - o.radius), (6, 4)),
        _ => {
            let top = body
                .iter()
                .copied()
                .fold((o.centre[0], f64::NEG_INFINITY), |a, p| {
                    if p.1 > a.1 { p } else { a }
                });
            (top, (2, -16))
        }
    };
    if label.0.is_finite() && label.1.is_finite() {
        let label = window.clamp(label);
        chart.draw_series([
            EmptyElement::at(label) + Text::new(o.name.clone(), offset, (FONT, 12).into_font())
        ])?;
    }
    Ok(())
}
