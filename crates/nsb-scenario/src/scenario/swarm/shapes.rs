//! `[[obstacles]]`: the static obstacles of a swarm, each a shape of
//! nsb-core's (circle, segment, polygon, polyline) with the keys of a
//! one-robot obstacle task's geometry; the swarm's `clearance` and
//! `detection` apply to all of them. An outline longer than the engine's
//! capacity goes in as polylines ([`nsb_core::task::Shape::pieces`]: the same distance
//! outside).

use toml::Spanned;

use super::super::error::ScenarioError;
use super::super::shape::{self as geometry, At, RawGeometry, shape_keys};
use super::super::source::Source;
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

/// Entry `e`'s shape, parsed as an obstacle task's is; the keys it gives
/// are refused here with the swarm's own message (`[[obstacles]]` has no
/// task keys to tell apart).
fn shape(
    src: &Source<'_>,
    base: &str,
    e: &Spanned<RawShape>,
) -> Result<PlanarShape, ScenarioError> {
    let t = e.get_ref();
    let at = At {
        src,
        base,
        span: Some(e.span()),
    };
    let g = RawGeometry {
        shape: &t.shape,
        centre: &t.centre,
        radius: &t.radius,
        a: &t.a,
        b: &t.b,
        vertices: &t.vertices,
    };
    let kind = geometry::kind(&at, &g)?;
    let allowed = shape_keys(kind);
    if let Some((k, span)) = given(t).into_iter().find(|(k, _)| !allowed.contains(k)) {
        return Err(src.invalid(
            Some(span),
            &format!("{base}.{k}"),
            format!(
                "not a key of a shape \"{}\"; its keys are shape, {}",
                kind.name(),
                allowed.join(", ")
            ),
        ));
    }
    geometry::shape(&at, &g, kind)
}
