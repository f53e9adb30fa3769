//! Trajectories of every scheme over the obstacles, with their forbidden
//! (σ < d) and detection (σ < thr) zones: the paper's figures 5a–7a,
//! overlaid, and a zoom on one obstacle. Both axes use the same scale, so
//! circles look like circles. Walls and boxes are drawn with their zones'
//! outlines offset by d and thr; a moving obstacle also with the path of its
//! centre and its forbidden zone where the first run ended.

use plotters::prelude::*;

use nsb_core::task::Shape;

use super::error::PlotError;
use super::style::{CAPTION, DETECTION, FONT, FORBIDDEN, LABEL, TITLE, WIDTH, scheme_colour};
use nsb_scenario::outline::{outline, shifted};
use nsb_scenario::scenario::Scenario;
use nsb_scenario::trace::Trace;

/// A rectangle of the plane.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Window {
    pub x: (f64, f64),
    pub y: (f64, f64),
}

impl Window {
    fn around(points: impl IntoIterator<Item = (f64, f64)>) -> Self {
        let mut w = Window {
            x: (f64::INFINITY, f64::NEG_INFINITY),
            y: (f64::INFINITY, f64::NEG_INFINITY),
        };
        for (x, y) in points {
            if x.is_finite() && y.is_finite() {
                w.x = (w.x.0.min(x), w.x.1.max(x));
                w.y = (w.y.0.min(y), w.y.1.max(y));
            }
        }
        w
    }

    fn padded(self, frac: f64) -> Self {
        let px = ((self.x.1 - self.x.0) * frac).max(0.5);
        let py = ((self.y.1 - self.y.0) * frac).max(0.5);
        Window {
            x: (self.x.0 - px, self.x.1 + px),
            y: (self.y.0 - py, self.y.1 + py),
        }
    }

    /// Grows the shorter side so that the window has the pixel aspect `w/h`.
    fn with_aspect(self, w: f64, h: f64) -> Self {
        let (dx, dy) = (self.x.1 - self.x.0, self.y.1 - self.y.0);
        let (cx, cy) = ((self.x.0 + self.x.1) / 2.0, (self.y.0 + self.y.1) / 2.0);
        if dx / dy > w / h {
            let dy = dx * h / w;
            Window {
                x: self.x,
                y: (cy - dy / 2.0, cy + dy / 2.0),
            }
        } else {
            let dx = dy * w / h;
            Window {
                x: (cx - dx / 2.0, cx + dx / 2.0),
                y: self.y,
            }
        }
    }
}

impl Window {
    fn contains(&self, p: (f64, f64)) -> bool {
        (self.x.0..=self.x.1).contains(&p.0) && (self.y.0..=self.y.1).contains(&p.1)
    }

    /// The runs of `path` inside the window: plotters does not clip lines to
    /// the plotting area, so a zoom must drop what lies outside.
    fn clip(&self, path: &[(f64, f64)]) -> Vec<Vec<(f64, f64)>> {
        let mut out: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
        for &p in path {
            if self.contains(p) {
                if let Some(last) = out.last_mut() {
                    last.push(p);
                }
            } else if out.last().is_some_and(|l| !l.is_empty()) {
                out.push(Vec::new());
            }
        }
        out.retain(|r| r.len() > 1);
        out
    }
}

/// The corner of `window` where the legend hides the fewest of `points`.
fn quietest_corner(window: &Window, points: &[(f64, f64)]) -> SeriesLabelPosition {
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

impl Window {
    /// `polygon ∩ window`, near enough for a convex polygon: clamping it to
    /// the rectangle is exact except where it leaves past a corner.
    fn clamp(&self, polygon: &[(f64, f64)]) -> Vec<(f64, f64)> {
        polygon
            .iter()
            .map(|&(x, y)| (x.clamp(self.x.0, self.x.1), y.clamp(self.y.0, self.y.1)))
            .collect()
    }
}

fn circle(c: [f64; 2], r: f64) -> Vec<(f64, f64)> {
    (0..=180)
        .map(|i| {
            let a = i as f64 * std::f64::consts::TAU / 180.0;
            (c[0] + r * a.cos(), c[1] + r * a.sin())
        })
        .collect()
}

/// The path of obstacle `j`'s centre over the longest run, if it moves.
fn obstacle_path(traces: &[Trace], j: usize, velocity: [f64; 2]) -> Option<Vec<(f64, f64)>> {
    if velocity == [0.0, 0.0] {
        return None;
    }
    let longest = traces.iter().max_by_key(|t| t.samples.len())?;
    let path: Vec<(f64, f64)> = longest
        .samples
        .iter()
        .filter_map(|r| r.obstacles.get(j).map(|c| (c[0], c[1])))
        .collect();
    (path.len() > 1).then_some(path)
}

/// The window showing the start, the goal, every trajectory and every detection zone.
pub(crate) fn overall_window(scenario: &Scenario, traces: &[Trace]) -> Window {
    let mut pts: Vec<(f64, f64)> = vec![
        (scenario.start()[0], scenario.start()[1]),
        (scenario.goal()[0], scenario.goal()[1]),
    ];
    for (j, o) in scenario.obstacles().iter().enumerate() {
        let zone = outline(&o.shape, o.thr);
        pts.extend(&zone);
        if let Some(path) = obstacle_path(traces, j, o.velocity) {
            let start = path[0];
            for c in &path {
                pts.extend(shifted(&zone, (c.0 - start.0, c.1 - start.1)));
            }
        }
    }
    for t in traces {
        pts.extend(t.samples.iter().map(|r| (r.position[0], r.position[1])));
        pts.push((t.final_position[0], t.final_position[1]));
    }
    Window::around(pts).padded(0.04)
}

/// The window around the part of the runs inside obstacle `index`'s detection
/// zone (where the schemes differ), or around that zone if no run enters it.
pub(crate) fn zoom_window(scenario: &Scenario, traces: &[Trace], index: usize) -> Option<Window> {
    let o = scenario.obstacles().into_iter().nth(index)?;
    let inside: Vec<(f64, f64)> = traces
        .iter()
        .flat_map(|t| t.samples.iter())
        .filter(|r| r.tasks.get(o.task).is_some_and(|t| t.sigma < o.thr))
        .map(|r| (r.position[0], r.position[1]))
        .collect();
    if inside.len() < 2 {
        return Some(Window::around(outline(&o.shape, o.thr)).padded(0.12));
    }
    // At least the forbidden zone's radius across, so a run along a line
    // (collinear.toml) still shows the obstacle it stopped at.
    let w = Window::around(inside);
    let (cx, cy) = ((w.x.0 + w.x.1) / 2.0, (w.y.0 + w.y.1) / 2.0);
    let half = 0.5 * (o.radius + o.d);
    let w = Window {
        x: (w.x.0.min(cx - half), w.x.1.max(cx + half)),
        y: (w.y.0.min(cy - half), w.y.1.max(cy + half)),
    };
    Some(w.padded(0.12))
}

type Chart<'a, DB> = ChartContext<
    'a,
    DB,
    Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
>;

fn build_chart<'a, DB: DrawingBackend>(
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

/// Draws the trajectories in `window` on a canvas `height` px tall.
pub(crate) fn render(
    scenario: &Scenario,
    traces: &[Trace],
    title: &str,
    window: Window,
    height: u32,
) -> Result<String, PlotError> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (WIDTH, height)).into_drawing_area();
        root.fill(&WHITE)?;
        let root = root.titled(title, (FONT, TITLE))?;
        let caption = format!("scenario `{}`; both axes to the same scale", scenario.name);
        let build = |w: Window| build_chart(&root, &caption, w);
        // Measure the plotting area, then widen the window to its aspect.
        let (pw, ph) = {
            let probe = build(window)?;
            let (x, y) = probe.plotting_area().dim_in_pixel();
            (f64::from(x.max(1)), f64::from(y.max(1)))
        };
        let window = window.with_aspect(pw, ph);
        let px_per_unit = pw / (window.x.1 - window.x.0);
        let mut chart = build(window)?;
        chart
            .configure_mesh()
            .x_desc("x [cm]")
            .y_desc("y [cm]")
            .axis_desc_style((FONT, LABEL))
            .label_style((FONT, 13))
            .light_line_style(RGBColor(235, 235, 235))
            .draw()?;

        for (i, o) in scenario.obstacles().iter().enumerate() {
            let circle_shape = matches!(o.shape, Shape::Circle { .. });
            let forbidden = outline(&o.shape, o.d);
            let mut anno = None;
            if circle_shape && forbidden.iter().all(|&p| window.contains(p)) {
                // Whole: an SVG <circle> (the axes share one scale), smoother
                // than a polyline on plotters' integer pixel grid.
                let c = (o.centre[0], o.centre[1]);
                let r = ((o.radius + o.d) * px_per_unit).round() as i32;
                chart.draw_series([Circle::new(c, r, FORBIDDEN.mix(0.12).filled())])?;
                anno = Some(chart.draw_series([Circle::new(c, r, FORBIDDEN.stroke_width(1))])?);
            } else {
                let clamped = window.clamp(&forbidden);
                chart.draw_series([Polygon::new(clamped, FORBIDDEN.mix(0.12).filled())])?;
                for run in window.clip(&forbidden) {
                    anno =
                        Some(chart.draw_series(LineSeries::new(run, FORBIDDEN.stroke_width(1)))?);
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
                anno = Some(chart.draw_series(DashedLineSeries::new(
                    run,
                    6,
                    4,
                    DETECTION.stroke_width(1),
                ))?);
            }
            if let (0, Some(anno)) = (i, anno) {
                anno.label("detection zone σ < thr").legend(|(x, y)| {
                    PathElement::new([(x, y), (x + 8, y)], DETECTION.stroke_width(1))
                });
            }
            let grey = RGBColor(90, 90, 90);
            match o.shape {
                Shape::Circle { .. } => {
                    let body = outline(&o.shape, 0.0);
                    if o.radius > 0.0 && body.iter().all(|&p| window.contains(p)) {
                        let r = (o.radius * px_per_unit).round() as i32;
                        chart.draw_series([Circle::new(
                            (o.centre[0], o.centre[1]),
                            r,
                            grey.filled(),
                        )])?;
                    } else if o.radius > 0.0 && body.iter().any(|&p| window.contains(p)) {
                        chart.draw_series([Polygon::new(window.clamp(&body), grey.filled())])?;
                    }
                }
                Shape::Segment { .. } => {
                    for run in window.clip(&outline(&o.shape, 0.0)) {
                        chart.draw_series(LineSeries::new(run, grey.stroke_width(4)))?;
                    }
                }
                Shape::Polygon(_) => {
                    let body = outline(&o.shape, 0.0);
                    if body.iter().any(|&p| window.contains(p)) {
                        chart.draw_series([Polygon::new(window.clamp(&body), grey.filled())])?;
                    }
                }
            }
            // A moving obstacle: its centre's path, and its forbidden zone
            // where the longest run ended (dotted).
            if let Some(path) = obstacle_path(traces, i, o.velocity) {
                for run in window.clip(&path) {
                    chart.draw_series(DashedLineSeries::new(run, 2, 3, grey.stroke_width(2)))?;
                }
                let (first, last) = (path[0], path[path.len() - 1]);
                let end = shifted(&forbidden, (last.0 - first.0, last.1 - first.1));
                for run in window.clip(&end) {
                    chart.draw_series(DashedLineSeries::new(
                        run,
                        2,
                        3,
                        FORBIDDEN.stroke_width(1),
                    ))?;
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
            if !window.contains((o.centre[0], o.centre[1])) {
                continue;
            }
            if circle_shape && o.radius == 0.0 {
                chart.draw_series([Cross::new(
                    (o.centre[0], o.centre[1]),
                    5,
                    BLACK.stroke_width(2),
                )])?;
            }
            // Beside a circle's bottom; above a wall's or box's highest
            // corner, off the dark body.
            let (label, offset) = match &o.shape {
                Shape::Circle { .. } => ((o.centre[0], o.centre[1] - o.radius), (6, 4)),
                _ => {
                    let top = outline(&o.shape, 0.0).into_iter().fold(
                        (f64::NAN, f64::NEG_INFINITY),
                        |a, p| if p.1 > a.1 { p } else { a },
                    );
                    (top, (2, -16))
                }
            };
            chart
                .draw_series([EmptyElement::at(label)
                    + Text::new(o.name.clone(), offset, (FONT, 12).into_font())])?;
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
            let mut labelled = false;
            for run in window.clip(&path) {
                let anno = chart.draw_series(LineSeries::new(run, colour.stroke_width(2)))?;
                if !labelled {
                    anno.label(format!("{}{outcome}", t.summary.scheme))
                        .legend(move |(x, y)| {
                            PathElement::new([(x, y), (x + 20, y)], colour.stroke_width(2))
                        });
                    labelled = true;
                }
            }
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
            chart.draw_series(LineSeries::new(
                circle(g, scenario.goal_tolerance()),
                RGBColor(0, 100, 0).stroke_width(1),
            ))?;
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
        chart
            .configure_series_labels()
            .position(quietest_corner(&window, &drawn))
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font((FONT, 13))
            .draw()?;
        root.present()?;
    }
    Ok(svg)
}
