//! The sweep's figures: the empirical distribution of time to goal per
//! scheme, and the success rate against each swept field with its Wilson
//! 95 % band.

use nsb_core::Scheme;
use nsb_sweep::{RunRow, SweepSpec, wilson95};
use plotters::prelude::*;

use crate::plot::PlotError;
use crate::plot::style::{FONT, LABEL, TITLE, WIDTH, scheme_colour};

/// One figure of a sweep: `kind` names it (files are `<kind>.svg`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Figure {
    /// `time-to-goal-ecdf` or `success-<field>`.
    pub kind: String,
    /// The SVG document.
    pub svg: String,
}

/// Height of each figure, px.
const HEIGHT: u32 = 560;

/// Every figure of a sweep's `rows`: `time-to-goal-ecdf`, and
/// `success-<field>` for each grid axis with more than one value.
///
/// # Example
/// ```
/// let spec = nsb_sweep::SweepSpec::from_path("../../scenarios/sweep-paper.toml".as_ref(), false).unwrap();
/// let r = spec.run(0..3, Some(1), &nsb_sweep::Control::new()).unwrap();
/// let figs = nsb_cli::sweep::plots::render(&spec, &r.rows).unwrap();
/// assert_eq!(figs[0].kind, "time-to-goal-ecdf");
/// assert!(figs[0].svg.contains("time to goal [s]"));
/// ```
pub fn render(spec: &SweepSpec, rows: &[RunRow]) -> Result<Vec<Figure>, PlotError> {
    let mut out = vec![Figure {
        kind: "time-to-goal-ecdf".into(),
        svg: ecdf(spec, rows)?,
    }];
    for (i, axis) in spec.grid.iter().enumerate() {
        if axis.values.len() > 1 {
            out.push(Figure {
                kind: format!("success-{}", file_part(&axis.field)),
                svg: success(spec, rows, i)?,
            });
        }
    }
    Ok(out)
}

/// A field path as part of a file name: `tasks[0].d` → `tasks0.d`.
fn file_part(field: &str) -> String {
    field.chars().filter(|c| !matches!(c, '[' | ']')).collect()
}

fn legend(c: RGBColor) -> impl Fn((i32, i32)) -> PathElement<(i32, i32)> {
    move |(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], c.stroke_width(3))
}

/// The fraction of a scheme's runs that reached the goal by time t: a step
/// curve that ends at the scheme's success rate.
fn ecdf(spec: &SweepSpec, rows: &[RunRow]) -> Result<String, PlotError> {
    let duration = spec.base().duration();
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (WIDTH, HEIGHT)).into_drawing_area();
        root.fill(&WHITE)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(
                format!("Time to goal over {} worlds (all grid points)", spec.worlds),
                (FONT, TITLE),
            )
            .margin(20)
            .x_label_area_size(50)
            .y_label_area_size(70)
            .build_cartesian_2d(0.0..duration, 0.0..1.0)?;
        chart
            .configure_mesh()
            .x_desc("time to goal [s]")
            .y_desc("fraction of runs at the goal")
            .label_style((FONT, LABEL))
            .draw()?;
        for &scheme in spec.base().schemes() {
            let of: Vec<&RunRow> = rows.iter().filter(|r| r.scheme == scheme).collect();
            let mut times: Vec<f64> = of.iter().filter_map(|r| r.summary.time_to_goal).collect();
            times.sort_by(f64::total_cmp);
            let n = of.len().max(1) as f64;
            // One riser per distinct time (times are multiples of Δt), so a
            // figure of a million runs stays a few thousand points.
            let mut points = vec![(0.0, 0.0)];
            let mut i = 0;
            while i < times.len() {
                let t = times[i];
                let before = i;
                while i < times.len() && times[i] == t {
                    i += 1;
                }
                points.push((t, before as f64 / n));
                points.push((t, i as f64 / n));
            }
            points.push((duration, times.len() as f64 / n));
            let c = scheme_colour(scheme);
            chart
                .draw_series(LineSeries::new(points, c.stroke_width(2)))?
                .label(format!(
                    "{} ({:.1} % reached)",
                    scheme.name(),
                    100.0 * (times.len() as f64 / n)
                ))
                .legend(legend(c));
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::LowerRight)
            .border_style(BLACK)
            .background_style(WHITE.mix(0.9))
            .label_font((FONT, LABEL))
            .draw()?;
        root.present()?;
    }
    Ok(svg)
}

/// Success rate against grid axis `axis` (runs at the other axes' values
/// pooled), a line per scheme with its Wilson 95 % band.
fn success(spec: &SweepSpec, rows: &[RunRow], axis: usize) -> Result<String, PlotError> {
    let values = &spec.grid[axis].values;
    let at: Vec<f64> = (0..spec.points())
        .map(|p| spec.point_values(p)[axis])
        .collect();
    let (lo, hi) = values
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    let pad = if hi > lo { 0.03 * (hi - lo) } else { 1.0 };
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (WIDTH, HEIGHT)).into_drawing_area();
        root.fill(&WHITE)?;
        let field = &spec.grid[axis].field;
        let mut chart = ChartBuilder::on(&root)
            .caption(format!("Success rate against {field}"), (FONT, TITLE))
            .margin(20)
            .x_label_area_size(50)
            .y_label_area_size(70)
            .build_cartesian_2d((lo - pad)..(hi + pad), 0.0..1.0)?;
        chart
            .configure_mesh()
            .x_desc(field.as_str())
            .y_desc("reached the goal (Wilson 95 % band)")
            .label_style((FONT, LABEL))
            .draw()?;
        for &scheme in spec.base().schemes() {
            let curve = rates(rows, scheme, values, &at);
            let c = scheme_colour(scheme);
            let band: Vec<(f64, f64)> = curve
                .iter()
                .map(|&(x, _, [l, _])| (x, l))
                .chain(curve.iter().rev().map(|&(x, _, [_, h])| (x, h)))
                .collect();
            chart.draw_series(std::iter::once(Polygon::new(band, c.mix(0.18).filled())))?;
            chart
                .draw_series(LineSeries::new(
                    curve.iter().map(|&(x, y, _)| (x, y)),
                    c.stroke_width(2),
                ))?
                .label(scheme.name())
                .legend(legend(c));
            chart.draw_series(
                curve
                    .iter()
                    .map(|&(x, y, _)| Circle::new((x, y), 4, c.filled())),
            )?;
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::LowerLeft)
            .border_style(BLACK)
            .background_style(WHITE.mix(0.9))
            .label_font((FONT, LABEL))
            .draw()?;
        root.present()?;
    }
    Ok(svg)
}

/// For each axis value with runs of `scheme` (sorted by value): the value,
/// the success rate and its interval.
fn rates(rows: &[RunRow], scheme: Scheme, values: &[f64], at: &[f64]) -> Vec<(f64, f64, [f64; 2])> {
    let mut sorted: Vec<f64> = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    sorted.dedup();
    sorted
        .into_iter()
        .filter_map(|v| {
            let (n, k) = rows
                .iter()
                .filter(|r| r.scheme == scheme && at[r.point] == v)
                .fold((0, 0), |(n, k), r| {
                    (n + 1, k + usize::from(r.summary.reached_goal))
                });
            (n > 0).then(|| (v, k as f64 / n as f64, wilson95(k, n)))
        })
        .collect()
}
