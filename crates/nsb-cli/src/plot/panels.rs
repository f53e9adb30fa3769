//! A figure of stacked time-series panels sharing one time axis: the layout
//! of the paper's figures 7b–10.

use plotters::prelude::*;

use super::axis;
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

/// The values of a panel's curves that an axis can show.
fn values(panel: &Panel) -> impl Iterator<Item = f64> + '_ {
    panel
        .series
        .iter()
        .flat_map(|s| s.points.iter().flatten())
        .filter(|p| axis::in_limit(p.0) && axis::in_limit(p.1))
        .map(|p| p.1)
}

/// The panel's y range: its fixed range if that can be drawn, else fitted
/// to its curves and to those reference lines within ten times the curves'
/// scale of them (a `thr` of 10³⁰⁸ is marked off the scale instead; only to
/// the lines if no value of the curves can be drawn), with headroom for the
/// legend; `None` if there is nothing to fit.
fn y_range(panel: &Panel) -> Option<(f64, f64)> {
    if let Some((lo, hi)) = panel.y_range.filter(|r| axis::drawable(r.0, r.1)) {
        return Some((lo, hi));
    }
    let bounds = |ys: &mut dyn Iterator<Item = f64>| {
        ys.fold(None, |r, y| match r {
            None => Some((y, y)),
            Some((lo, hi)) => Some((y.min(lo), y.max(hi))),
        })
    };
    let lines = || {
        panel
            .hlines
            .iter()
            .map(|h| h.y)
            .filter(|&y| axis::in_limit(y))
    };
    let (lo, hi) = bounds(&mut values(panel)).or_else(|| bounds(&mut lines()))?;
    let scale = (hi - lo).max(lo.abs()).max(hi.abs()).max(1e-3);
    let (lo, hi) = lines()
        .filter(|&y| y >= lo - 10.0 * scale && y <= hi + 10.0 * scale)
        .fold((lo, hi), |(lo, hi), y| (lo.min(y), hi.max(y)));
    // Never narrower than a millionth of the values, so that a constant
    // 10¹⁴ still gets an axis.
    let pad = ((hi - lo) * 0.05)
        .max(1e-3)
        .max(1e-6 * lo.abs().max(hi.abs()));
    // Headroom at the top for the legend, about 16 px per entry.
    let entries = (panel.series.len() + panel.hlines.len()) as f64;
    let (lo, hi) = (
        (lo - pad).max(-axis::LIMIT),
        (hi + pad * (1.0 + 1.8 * entries)).min(axis::LIMIT),
    );
    axis::drawable(lo, hi).then_some((lo, hi))
}

/// The unbroken runs of a series within `y` (plotters does not clip lines to
/// the plotting area, so points outside the range break the line instead).
fn runs(points: &[Option<(f64, f64)>], y: (f64, f64)) -> Vec<Vec<(f64, f64)>> {
    let mut out = vec![Vec::new()];
    for p in points {
        match p {
            Some(p) if axis::in_limit(p.0) && (y.0..=y.1).contains(&p.1) => {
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
    let (y0, y1) = y_range(panel).unwrap_or((0.0, 1.0));
    let t_end = t_end.max(1e-9);
    let mut chart = ChartBuilder::on(area)
        .caption(&panel.caption, (FONT, CAPTION))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(65)
        .build_cartesian_2d(0.0..t_end, y0..y1)?;
    let (fx, fy) = (axis::labeller(0.0, t_end), axis::labeller(y0, y1));
    chart
        .configure_mesh()
        .x_desc(x_label)
        .y_desc(&panel.y_label)
        .x_label_formatter(&fx)
        .y_label_formatter(&fy)
        .axis_desc_style((FONT, LABEL))
        .label_style((FONT, 13))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()?;
    // Values there are, but none of them can be drawn: say so.
    let some = panel
        .series
        .iter()
        .any(|s| s.points.iter().any(Option::is_some));
    if some && values(panel).next().is_none() {
        let note = format!(
            "nothing to plot: no value finite and within ±{}",
            axis::short(axis::LIMIT)
        );
        chart.draw_series([EmptyElement::at((t_end / 2.0, y0 / 2.0 + y1 / 2.0))
            + Text::new(note, (-150, 0), (FONT, LABEL).into_font())])?;
    }
    for h in &panel.hlines {
        let style = h.colour.stroke_width(1);
        // Off the scale: in the legend only, saying so.
        let (line, label) = if (y0..=y1).contains(&h.y) {
            (vec![(0.0, h.y), (t_end, h.y)], h.label.clone())
        } else {
            (Vec::new(), format!("{} (off the scale)", h.label))
        };
        chart
            .draw_series(DashedLineSeries::new(line, 8, 5, style))?
            .label(label)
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
    use super::*;

    fn panel(ys: &[f64], lines: &[f64], fixed: Option<(f64, f64)>) -> Panel {
        let points = ys.iter().enumerate().map(|(i, &y)| Some((i as f64, y)));
        Panel {
            caption: String::new(),
            y_label: String::new(),
            series: vec![Series::new("s", RED, points.collect())],
            hlines: lines
                .iter()
                .map(|&y| HLine {
                    label: String::new(),
                    colour: RED,
                    y,
                })
                .collect(),
            y_range: fixed,
        }
    }

    fn range(ys: &[f64], lines: &[f64], fixed: Option<(f64, f64)>) -> Option<(f64, f64)> {
        let r = y_range(&panel(ys, lines, fixed));
        if let Some((lo, hi)) = r {
            assert!(axis::drawable(lo, hi), "{ys:?} {lines:?}: {lo}..{hi}");
        }
        r
    }

    #[test]
    fn constant_values_get_a_range_around_them() {
        for c in [0.0, 5.0, -3.0, 1e-300, 1e14, -1e14] {
            let (lo, hi) = range(&[c, c, c], &[], None).unwrap();
            assert!(lo < c && c < hi, "{c}: {lo}..{hi}");
        }
    }

    #[test]
    fn values_that_cannot_be_drawn_are_left_out_of_the_fit() {
        let (lo, hi) = range(&[1.0, f64::NAN, 2.0, f64::INFINITY, 1e300], &[], None).unwrap();
        assert!(lo < 1.0 && hi > 2.0 && hi < 3.0, "{lo}..{hi}");
        assert_eq!(range(&[f64::NAN, 1e308], &[], None), None);
        // Only the reference lines left: the range shows them.
        let (lo, hi) = range(&[f64::NAN, 1e308], &[8.0, 10.0], None).unwrap();
        assert!(lo < 8.0 && hi > 10.0, "{lo}..{hi}");
    }

    #[test]
    fn a_far_reference_line_does_not_squash_the_curves() {
        let (lo, hi) = range(&[0.0, 20.0], &[8.0, 1e308], None).unwrap();
        assert!(lo < 0.0 && hi > 20.0 && hi < 100.0, "{lo}..{hi}");
        let (_, hi) = range(&[0.0, 20.0], &[8.0, 1e9], None).unwrap();
        assert!(hi < 1e3, "{hi}");
        let (_, hi) = range(&[0.0, 20.0], &[-8.0, 8.0, 100.0], None).unwrap();
        assert!(hi > 100.0, "{hi}");
    }

    #[test]
    fn a_fixed_range_that_cannot_be_drawn_is_fitted_instead() {
        assert_eq!(range(&[1.0], &[], Some((0.0, 4.2))), Some((0.0, 4.2)));
        for fixed in [
            (0.0, f64::INFINITY),
            (0.0, 3.6e15),
            (f64::NAN, 1.0),
            (1.0, 1.0),
        ] {
            let (lo, hi) = range(&[1.0, 2.0], &[], Some(fixed)).unwrap();
            assert!(lo < 1.0 && hi > 2.0 && hi < 10.0, "{fixed:?}: {lo}..{hi}");
        }
    }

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
