//! `[[obstacles]]`: the static obstacles of a swarm, each a shape of
//! nsb-core's (circle, segment, polygon, polyline) with the keys of a
//! one-robot obstacle task's geometry; the swarm's `clearance` and
//! `detection` apply to all of them. An outline longer than the engine's
//! capacity goes in as polylines ([`Shape::pieces`]: the same distance
//! outside).

use nsb_core::Param;
use nsb_core::error::UnknownName;
use nsb_core::nalgebra::Vector2;
use nsb_core::task::{OutlineError, Polygon, Polyline, Shape, ShapeKind};
use toml::Spanned;

use super::super::error::ScenarioError;
use super::super::source::Source;
use super::super::task::obstacle::shape_keys;
use super::raw::{RawList, RawShape};
use crate::PlanarShape;

/// The shapes of `[[obstacles]]`, in order.
pub(super) fn shapes(
    src: &Source<'_>,
    raw: Option<&RawList<RawShape>>,
) -> Result<Vec<PlanarShape>, ScenarioError> {
    let Some(list) = raw else {
        return Ok(Vec::new());
    };
    list.get_ref()
        .iter()
        .enumerate()
        .map(|(i, e)| shape(src, &format!("obstacles[{i}]"), e))
        .collect()
}

/// The keys `e` gives, with their spans.
fn given(e: &RawShape) -> Vec<(&'static str, std::ops::Range<usize>)> {
    let mut keys = Vec::new();
    let mut add = |k, s: Option<std::ops::Range<usize>>| {
        if let Some(s) = s {
            keys.push((k, s));
        }
    };
    add("centre", e.centre.as_ref().map(Spanned::span));
    add("radius", e.radius.as_ref().map(Spanned::span));
    add("a", e.a.as_ref().map(Spanned::span));
    add("b", e.b.as_ref().map(Spanned::span));
    add("vertices", e.vertices.as_ref().map(Spanned::span));
    keys
}

/// Entry `e`'s shape: a circle's `radius` is its own, any other shape's
/// inflates it (as an obstacle task's does).
fn shape(
    src: &Source<'_>,
    base: &str,
    e: &Spanned<RawShape>,
) -> Result<PlanarShape, ScenarioError> {
    let shape = geometry(src, base, e)?;
    if shape.kind() == ShapeKind::Circle {
        return Ok(shape);
    }
    let field = format!("{base}.radius");
    let radius = src.or(&field, &e.get_ref().radius, Param::Radius, 0.0)?;
    shape.inflated(radius).map_err(|err| {
        let span = e
            .get_ref()
            .radius
            .as_ref()
            .map(Spanned::span)
            .unwrap_or(e.span());
        src.invalid(Some(span), &field, err.to_string())
    })
}

/// Entry `e`'s geometry, uninflated.
fn geometry(
    src: &Source<'_>,
    base: &str,
    e: &Spanned<RawShape>,
) -> Result<PlanarShape, ScenarioError> {
    let t = e.get_ref();
    let field = |k: &str| format!("{base}.{k}");
    let kind = match &t.shape {
        None => ShapeKind::Circle,
        Some(s) => s.get_ref().parse().map_err(|err: UnknownName| {
            src.invalid(
                Some(s.span()),
                &field("shape"),
                err.given(s.get_ref()).to_string(),
            )
        })?,
    };
    let allowed = shape_keys(kind);
    if let Some((k, span)) = given(t).into_iter().find(|(k, _)| !allowed.contains(k)) {
        return Err(src.invalid(
            Some(span),
            &field(k),
            format!(
                "not a key of a shape \"{}\"; its keys are shape, {}",
                kind.name(),
                allowed.join(", ")
            ),
        ));
    }
    let at = Some(e.span());
    match kind {
        ShapeKind::Circle => {
            let c = src.required(
                &field("centre"),
                &t.centre,
                at,
                "the circle's centre [x, y]",
            )?;
            let c = src.point(&field("centre"), c, Param::Position)?;
            let r = src.or(&field("radius"), &t.radius, Param::Radius, 0.0)?;
            Shape::new_circle(Vector2::from(c), r)
                .map_err(|err| src.invalid(Some(e.span()), &field("centre"), err.to_string()))
        }
        ShapeKind::Segment => {
            let a = src.required(
                &field("a"),
                &t.a,
                at.clone(),
                "the segment's end `a` [x, y]",
            )?;
            let b = src.required(&field("b"), &t.b, at, "the segment's end `b` [x, y]")?;
            let pa = src.point(&field("a"), a, Param::Position)?;
            let pb = src.point(&field("b"), b, Param::Position)?;
            Shape::new_segment(Vector2::from(pa), Vector2::from(pb))
                .map_err(|err| src.invalid(Some(b.span()), &field("b"), err.to_string()))
        }
        ShapeKind::Polygon | ShapeKind::Polyline => {
            let v = src.required(
                &field("vertices"),
                &t.vertices,
                at,
                &format!("the {}'s vertices [[x, y], ...] in order", kind.name()),
            )?;
            let mut points = Vec::with_capacity(v.get_ref().len());
            for (j, p) in v.get_ref().iter().enumerate() {
                points.push(Vector2::from(src.point(
                    &field(&format!("vertices[{j}]")),
                    p,
                    Param::Position,
                )?));
            }
            let invalid = |err: OutlineError| {
                src.invalid(
                    Some(v.span()),
                    &field("vertices"),
                    format!("a {} {err} (got {} vertices)", kind.name(), points.len()),
                )
            };
            Ok(match kind {
                ShapeKind::Polyline => {
                    Shape::Polyline(Polyline::from_vertices(&points).map_err(invalid)?)
                }
                _ => Shape::Polygon(Polygon::from_vertices(&points).map_err(invalid)?),
            })
        }
    }
}
