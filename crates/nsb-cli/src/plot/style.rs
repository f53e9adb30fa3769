//! Colours, sizes and fonts shared by every figure.
//!
//! Text is emitted as SVG `<text>` elements naming the generic `sans-serif`
//! family, so no font file is needed to write the plots and any browser or
//! SVG renderer draws them with its own default font.

use nsb_core::Scheme;
use plotters::style::RGBColor;

/// Canvas width of every figure, px.
pub(crate) const WIDTH: u32 = 960;
/// The font family named in the SVG.
pub(crate) const FONT: &str = "sans-serif";
/// Figure title size, px.
pub(crate) const TITLE: u32 = 22;
/// Panel caption size, px.
pub(crate) const CAPTION: u32 = 17;
/// Axis description and legend size, px.
pub(crate) const LABEL: u32 = 15;

/// The colour of a scheme's trajectory and curves.
pub(crate) fn scheme_colour(scheme: Scheme) -> RGBColor {
    match scheme {
        Scheme::Lcs => RGBColor(214, 39, 40),
        Scheme::Msc => RGBColor(31, 119, 180),
        Scheme::Nsb => RGBColor(44, 160, 44),
        _ => RGBColor(148, 103, 189),
    }
}

/// The colour of the `i`-th task or obstacle in per-task plots.
pub(crate) fn task_colour(i: usize) -> RGBColor {
    const PALETTE: [RGBColor; 8] = [
        RGBColor(214, 39, 40),
        RGBColor(31, 119, 180),
        RGBColor(255, 127, 14),
        RGBColor(148, 103, 189),
        RGBColor(140, 86, 75),
        RGBColor(227, 119, 194),
        RGBColor(23, 190, 207),
        RGBColor(188, 189, 34),
    ];
    PALETTE[i % PALETTE.len()]
}

/// The commanded velocity's colour.
pub(crate) const COMMAND: RGBColor = RGBColor(0, 0, 0);
/// The forbidden zone (σ < d) and the `d` line.
pub(crate) const FORBIDDEN: RGBColor = RGBColor(220, 60, 60);
/// The detection zone (σ < thr) and the `thr` line.
pub(crate) const DETECTION: RGBColor = RGBColor(110, 110, 110);
