//! A shape's geometry as an obstacle task (`[[tasks]]`) and a swarm's
//! `[[obstacles]]` entry both write it: `shape` (a circle if not given), a
//! circle's `centre` and `radius`, a segment's ends `a` and `b`, a polygon's
//! or polyline's `vertices`, and the `radius` that inflates any shape but a
//! circle. One parser, so both read the same keys with the same messages.

use std::ops::Range;

use nsb_core::Param;
use nsb_core::error::UnknownName;
use nsb_core::nalgebra::Vector2;
use nsb_core::task::{OutlineError, Polygon, Polyline, Shape, ShapeKind};
use toml::Spanned;

use super::error::ScenarioError;
use super::point::RawPoint;
use super::source::Source;
use crate::PlanarShape;

/// The shape of an entry that gives no `shape` (nsb-core has no default shape).
const DEFAULT_SHAPE: ShapeKind = ShapeKind::Circle;

/// The radius of a circle that gives no `radius`: the paper's point obstacle
/// (`Obstacle::point`; not in `nsb_core::defaults`).
const DEFAULT_RADIUS: f64 = 0.0;

/// The keys of a shape's geometry.
pub(crate) fn shape_keys(kind: ShapeKind) -> &'static [&'static str] {
    match kind {
        ShapeKind::Circle => &["centre", "radius"],
        ShapeKind::Segment => &["a", "b", "radius"],
        ShapeKind::Polygon | ShapeKind::Polyline => &["vertices", "radius"],
    }
}

/// The geometry keys of one entry, as read from the file.
pub(in crate::scenario) struct RawGeometry<'a> {
    pub shape: &'a Option<Spanned<String>>,
    pub centre: &'a Option<RawPoint>,
    pub radius: &'a Option<Spanned<f64>>,
    pub a: &'a Option<RawPoint>,
    pub b: &'a Option<RawPoint>,
    pub vertices: &'a Option<Spanned<Vec<RawPoint>>>,
}

/// Where the entry is: its file, the prefix of its field paths (`tasks[i]`,
/// `obstacles[i]`) and its whole span, for errors about a missing key.
pub(in crate::scenario) struct At<'a> {
    pub src: &'a Source<'a>,
    pub base: &'a str,
    pub span: Option<Range<usize>>,
}

impl At<'_> {
    /// The dotted path of `key` in this entry.
    fn field(&self, key: &str) -> String {
        format!("{}.{key}", self.base)
    }

    /// An error nsb-core gave for `key`'s value, at `written` (where the key
    /// is written), else at the whole entry.
    fn core(&self, key: &str, written: Option<Range<usize>>, e: impl ToString) -> ScenarioError {
        self.src.invalid(
            written.or(self.span.clone()),
            &self.field(key),
            e.to_string(),
        )
    }
}

/// `shape`, a circle if not given.
pub(in crate::scenario) fn kind(
    at: &At<'_>,
    g: &RawGeometry<'_>,
) -> Result<ShapeKind, ScenarioError> {
    let Some(s) = g.shape else {
        return Ok(DEFAULT_SHAPE);
    };
    s.get_ref().parse().map_err(|err: UnknownName| {
        at.src.invalid(
            Some(s.span()),
            &at.field("shape"),
            err.given(s.get_ref()).to_string(),
        )
    })
}

/// The shape of `kind` the entry describes (its keys were checked against
/// [`shape_keys`]): a circle's `radius` is its own, any other shape's
/// inflates it (a segment becomes a two-point polyline), e.g. by the
/// robot's radius.
pub(in crate::scenario) fn shape(
    at: &At<'_>,
    g: &RawGeometry<'_>,
    kind: ShapeKind,
) -> Result<PlanarShape, ScenarioError> {
    let shape = match kind {
        ShapeKind::Circle => return circle(at, g),
        ShapeKind::Segment => segment(at, g)?,
        ShapeKind::Polygon | ShapeKind::Polyline => outline(at, g, kind)?,
    };
    let radius = at
        .src
        .or(&at.field("radius"), g.radius, Param::Radius, 0.0)?;
    let written = g.radius.as_ref().map(Spanned::span);
    shape
        .inflated(radius)
        .map_err(|err| at.core("radius", written, err))
}

fn circle(at: &At<'_>, g: &RawGeometry<'_>) -> Result<PlanarShape, ScenarioError> {
    let src = at.src;
    let centre = src.required(
        &at.field("centre"),
        g.centre,
        at.span.clone(),
        "the obstacle centre [x, y]",
    )?;
    let c = src.point(&at.field("centre"), centre, Param::Position)?;
    let radius = src.or(&at.field("radius"), g.radius, Param::Radius, DEFAULT_RADIUS)?;
    Shape::new_circle(Vector2::from(c), radius).map_err(|err| {
        // The core names the parameter at fault: its error is placed at that key.
        if err.param() == Some(Param::Radius) {
            at.core("radius", g.radius.as_ref().map(Spanned::span), err)
        } else {
            at.core("centre", Some(centre.span()), err)
        }
    })
}

fn segment(at: &At<'_>, g: &RawGeometry<'_>) -> Result<PlanarShape, ScenarioError> {
    let src = at.src;
    let a = src.required(
        &at.field("a"),
        g.a,
        at.span.clone(),
        "the segment's end `a` [x, y]",
    )?;
    let b = src.required(
        &at.field("b"),
        g.b,
        at.span.clone(),
        "the segment's end `b` [x, y]",
    )?;
    let pa = src.point(&at.field("a"), a, Param::Position)?;
    let pb = src.point(&at.field("b"), b, Param::Position)?;
    // Coincident ends are the core's check: its error is placed at `b`.
    Shape::new_segment(Vector2::from(pa), Vector2::from(pb))
        .map_err(|err| at.core("b", Some(b.span()), err))
}

/// `vertices` of a polygon or polyline.
fn outline(
    at: &At<'_>,
    g: &RawGeometry<'_>,
    kind: ShapeKind,
) -> Result<PlanarShape, ScenarioError> {
    let src = at.src;
    let v = src.required(
        &at.field("vertices"),
        g.vertices,
        at.span.clone(),
        &format!("the {}'s vertices [[x, y], ...] in order", kind.name()),
    )?;
    let mut points = Vec::with_capacity(v.get_ref().len());
    for (j, p) in v.get_ref().iter().enumerate() {
        points.push(Vector2::from(src.point(
            &at.field(&format!("vertices[{j}]")),
            p,
            Param::Position,
        )?));
    }
    let invalid = |err: OutlineError| {
        at.core(
            "vertices",
            Some(v.span()),
            format!("a {} {err}", kind.name()),
        )
    };
    Ok(match kind {
        ShapeKind::Polyline => Shape::Polyline(Polyline::from_vertices(&points).map_err(invalid)?),
        _ => Shape::Polygon(Polygon::from_vertices(&points).map_err(invalid)?),
    })
}
