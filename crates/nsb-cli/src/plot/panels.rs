//! A figure of stacked time-series panels sharing one time axis: the layout
//! of the paper's figures 7b–10.

use plotters::prelude::*;

use super::error::PlotError;
use super::style::{CAPTION, FONT, LABEL, TITLE, WIDTH};

/// One curve. `None` points break the line (e.g. θ where it is undefined).
pub(crate) struct Series {
    pub label: String,
    pub colour: RGBColor,
    pub dashed: bool,
    pub thin: bool,
    pub points: Vec<Option<(f64, f64)>>,
}

impl Series {
    pub(crate) fn new(
        label: impl Into<String>,
        colour: RGBColor,
        points: Vec<Option<(f64, f64)>>,
    ) -> Self {
        Self {
            label: label.into(),
            colour,
            dashed: false,
            thin: false,
            points,
        }
    }

    pub(crate) fn dashed(mut self) -> Self {
        self.dashed = true;
        self
    }

    pub(crate) fn thin(mut self) -> Self {
        self.thin = true;
        self
    }
}

/// A horizontal reference line across a panel (`d`, `thr`).
pub(crate) struct HLine {
    pub label: String,
    pub colour: RGBColor,
    pub y: f64,
}

/// One panel: a caption, a y axis and its curves.
pub(crate) struct Panel {
    pub caption: String,
    pub y_label: String,
    pub series: Vec<Series>,
    pub hlines: Vec<HLine>,
    /// Fixed y range; `None` fits the data (and the reference lines).
    pub y_range: Option<(f64, f64)>,
}

/// Height of one panel, px.
const PANEL_HEIGHT: u32 = 330;

/// Draws `panels` stacked under `title` and returns the SVG text.
pub(crate) fn render(
    title: &str,
    x_label: &str,
    t_end: f64,
    panels: &[Panel],
) -> Result<String, PlotError> {
    let height = 50 + PANEL_HEIGHT * panels.len().max(1) as u32;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (WIDTH, height)).into_drawing_area();
        root.fill(&WHITE)?;
        let root = root.titled(title, (FONT, TITLE))?;
        let areas = root.split_evenly((panels.len().max(1), 1));
        for (panel, area) in panels.iter().zip(&areas) {
            draw_panel(area, panel, x_label, t_end)?;
        }
        root.present()?;
    }
    Ok(svg)
}

fn y_bounds(panel: &Panel) -> (f64, f64) {
    if let Some(r) = panel.y_range {
        return r;
    }
    let ys = panel
        .series
        .iter()
        .flat_map(|s| s.points.iter().flatten().map(|p| p.1))
        .chain(panel.hlines.iter().map(|h| h.y))
        .filter(|y| y.is_finite());
    let (lo, hi) = ys.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), y| {
        (lo.min(y), hi.max(y))
    });
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    let pad = ((hi - lo) * 0.05).max(1e-3);
    // Headroom at the top for the legend, about 16 px per entry.
    let entries = (panel.series.len() + panel.hlines.len()) as f64;
    (lo - pad, hi + pad * (1.0 + 1.8 * entries))
}

/// The unbroken runs of a series within `y` (plotters does not clip lines to
/// the plotting area, so points outside the range break the line instead).
fn runs(points: &[Option<(f64, f64)>], y: (f64, f64)) -> Vec<Vec<(f64, f64)>> {
    let mut out = vec![Vec::new()];
    for p in points {
        match p {
            Some(p) if p.0.is_finite() && (y.0..=y.1).contains(&p.1) => {
                if let Some(last) = out.last_mut() {
                    last.push(*p);
                }
            }
            _ => {
                if out.last().is_some_and(|l| !l.is_empty()) {
                    out.push(Vec::new());
                }
            }
        }
    }
    out.retain(|r| !r.is_empty());
    out
}

fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    panel: &Panel,
    x_label: &str,
    t_end: f64,
) -> Result<(), PlotError>
where
    DB::ErrorType: 'static,
{
    let (y0, y1) = y_bounds(panel);
    let mut chart = ChartBuilder::on(area)
        .caption(&panel.caption, (FONT, CAPTION))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(65)
        .build_cartesian_2d(0.0..t_end.max(1e-9), y0..y1)?;
    chart
        .configure_mesh()
        .x_desc(x_label)
        .y_desc(&panel.y_label)
        .axis_desc_style((FONT, LABEL))
        .label_style((FONT, 13))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()?;
    for h in &panel.hlines {
        let style = h.colour.stroke_width(1);
        chart
            .draw_series(DashedLineSeries::new(
                [(0.0, h.y), (t_end, h.y)],
                8,
                5,
                style,
            ))?
            .label(&h.label)
            .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], style));
    }
    for s in &panel.series {
        let style = s.colour.stroke_width(if s.thin { 1 } else { 2 });
        let mut labelled = false;
        for run in runs(&s.points, (y0, y1)) {
            let anno = if s.dashed {
                chart.draw_series(DashedLineSeries::new(run, 6, 4, style))?
            } else {
                chart.draw_series(LineSeries::new(run, style))?
            };
            if !labelled {
                let dashed = s.dashed;
                anno.label(&s.label).legend(move |(x, y)| {
                    if dashed {
                        PathElement::new([(x, y), (x + 8, y)], style)
                    } else {
                        PathElement::new([(x, y), (x + 20, y)], style)
                    }
                });
                labelled = true;
            }
        }
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font((FONT, 13))
        .draw()?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::runs;

    #[test]
    fn gaps_split_a_series() {
        let pts = [
            Some((0.0, 1.0)),
            Some((1.0, 2.0)),
            None,
            None,
            Some((3.0, 1.0)),
        ];
        let all = (f64::NEG_INFINITY, f64::INFINITY);
        assert_eq!(
            runs(&pts, all),
            vec![vec![(0.0, 1.0), (1.0, 2.0)], vec![(3.0, 1.0)]]
        );
        // Points outside the y range break the line too.
        assert_eq!(
            runs(&pts, (0.0, 1.5)),
            vec![vec![(0.0, 1.0)], vec![(3.0, 1.0)]]
        );
    }
}
