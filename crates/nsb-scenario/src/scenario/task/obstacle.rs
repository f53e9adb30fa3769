//! `kind = "obstacle"` (eq. 10–18): its shape, clearances, activation rule,
//! reference velocity, motion and local-minimum remedy.

use nsb_core::activation::{ReferenceVelocity, Rule};
use nsb_core::nalgebra::Vector2;
use nsb_core::task::{Builtin, Escape, Obstacle, Polygon, Shape};
use toml::Spanned;

use super::super::error::ScenarioError;
use super::super::raw::RawEscape;
use super::super::source::Bound;
use super::entry::Entry;

/// The keys every obstacle reads besides [`super::entry::EVERY_KIND`]; each
/// shape adds its own ([`ShapeKind::keys`]).
pub(crate) const KEYS: &[&str] = &[
    "shape",
    "d",
    "thr",
    "activation",
    "band",
    "reference",
    "velocity",
    "escape",
    "gain",
];

/// The obstacle shapes a scenario file can describe.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum ShapeKind {
    Circle,
    Segment,
    Polygon,
}

impl ShapeKind {
    /// Every shape, for tests.
    #[cfg(test)]
    pub(crate) const ALL: [ShapeKind; 3] =
        [ShapeKind::Circle, ShapeKind::Segment, ShapeKind::Polygon];

    /// The shape scenario files name `name`.
    fn named(name: &str) -> Option<Self> {
        match name {
            "circle" => Some(ShapeKind::Circle),
            "segment" => Some(ShapeKind::Segment),
            "polygon" => Some(ShapeKind::Polygon),
            _ => None,
        }
    }

    /// The keys of this shape's geometry.
    pub(crate) fn keys(self) -> &'static [&'static str] {
        match self {
            ShapeKind::Circle => &["centre", "radius"],
            ShapeKind::Segment => &["a", "b"],
            ShapeKind::Polygon => &["vertices"],
        }
    }

    fn what(self) -> &'static str {
        match self {
            ShapeKind::Circle => "an obstacle of shape \"circle\"",
            ShapeKind::Segment => "an obstacle of shape \"segment\"",
            ShapeKind::Polygon => "an obstacle of shape \"polygon\"",
        }
    }
}

/// An obstacle task.
pub(super) fn obstacle(e: &Entry<'_>) -> Result<Builtin<f64, 2>, ScenarioError> {
    let (src, t) = (e.src, e.raw);
    let kind = shape_kind(e)?;
    let allowed: Vec<&str> = KEYS.iter().chain(kind.keys()).copied().collect();
    e.only(kind.what(), &allowed)?;
    let shape = match kind {
        ShapeKind::Circle => circle(e)?,
        ShapeKind::Segment => segment(e)?,
        ShapeKind::Polygon => polygon(e)?,
    };
    let (d, thr) = clearances(e)?;
    let gain = src.or(&e.field("gain"), &t.gain, Bound::Positive, 1.0)?;
    let band = src.optional(&e.field("band"), &t.band, Bound::Positive)?;
    let rule = rule(e, band)?;
    let reference = reference(e)?;
    let velocity = match &t.velocity {
        Some(v) => src.point(&e.field("velocity"), v)?,
        None => [0.0, 0.0],
    };
    let escape = match &t.escape {
        None => Escape::None,
        Some(esc) => escape(e, esc)?,
    };
    let o = Obstacle::new(shape, d, thr)
        .map_err(|err| e.core("d", err))?
        .with_gain(gain)
        .map_err(|err| e.core("gain", err))?
        .with_velocity(Vector2::from(velocity))
        .map_err(|err| e.core("velocity", err))?
        .with_rule(rule)
        .with_reference(reference)
        .with_escape(escape);
    Ok(o.into())
}

/// `shape`, `circle` if not given.
fn shape_kind(e: &Entry<'_>) -> Result<ShapeKind, ScenarioError> {
    let name = e
        .raw
        .shape
        .as_ref()
        .map_or("circle", |s| s.get_ref().as_str());
    ShapeKind::named(name).ok_or_else(|| {
        e.src.invalid(
            e.raw.shape.as_ref().map(|s| s.span()),
            &e.field("shape"),
            format!(
                "unknown obstacle shape `{name}`; expected \"circle\", \"segment\" or \"polygon\""
            ),
        )
    })
}

fn circle(e: &Entry<'_>) -> Result<Shape<f64, 2>, ScenarioError> {
    let (src, t) = (e.src, e.raw);
    let centre = src.required(
        &e.field("centre"),
        &t.centre,
        e.span.clone(),
        "the obstacle centre [x, y]",
    )?;
    let centre = src.point(&e.field("centre"), centre)?;
    let radius = src.or(&e.field("radius"), &t.radius, Bound::NonNegative, 0.0)?;
    Shape::circle(Vector2::from(centre), radius).map_err(|err| e.core("radius", err))
}

fn segment(e: &Entry<'_>) -> Result<Shape<f64, 2>, ScenarioError> {
    let (src, t) = (e.src, e.raw);
    let a_raw = src.required(
        &e.field("a"),
        &t.a,
        e.span.clone(),
        "the segment's end `a` [x, y]",
    )?;
    let b_raw = src.required(
        &e.field("b"),
        &t.b,
        e.span.clone(),
        "the segment's end `b` [x, y]",
    )?;
    let a = src.point(&e.field("a"), a_raw)?;
    let b = src.point(&e.field("b"), b_raw)?;
    if a == b {
        return Err(src.invalid(
            Some(b_raw.span()),
            &e.field("b"),
            format!(
                "the segment's ends coincide at {a:?}; give two distinct points \
                 (or a circle of radius 0)"
            ),
        ));
    }
    Shape::segment(Vector2::from(a), Vector2::from(b)).map_err(|err| e.core("a", err))
}

fn polygon(e: &Entry<'_>) -> Result<Shape<f64, 2>, ScenarioError> {
    let src = e.src;
    let v_raw = src.required(
        &e.field("vertices"),
        &e.raw.vertices,
        e.span.clone(),
        "the polygon's vertices [[x, y], ...] in order",
    )?;
    let mut vertices = Vec::with_capacity(v_raw.get_ref().len());
    for (j, v) in v_raw.get_ref().iter().enumerate() {
        vertices.push(Vector2::from(
            src.point(&e.field(&format!("vertices[{j}]")), v)?,
        ));
    }
    let polygon = Polygon::new(&vertices).map_err(|err| {
        src.invalid(
            Some(v_raw.span()),
            &e.field("vertices"),
            format!("{err} (got {} vertices)", vertices.len()),
        )
    })?;
    Ok(Shape::Polygon(polygon))
}

/// The desired clearance `d` and the detection distance `thr > d`.
fn clearances(e: &Entry<'_>) -> Result<(f64, f64), ScenarioError> {
    let (src, t) = (e.src, e.raw);
    let d_raw = src.required(
        &e.field("d"),
        &t.d,
        e.span.clone(),
        "the desired clearance `d`",
    )?;
    let d = src.number(&e.field("d"), d_raw, Bound::Positive)?;
    let thr_raw = src.required(
        &e.field("thr"),
        &t.thr,
        e.span.clone(),
        "the detection distance `thr`",
    )?;
    let thr = src.number(&e.field("thr"), thr_raw, Bound::Positive)?;
    if thr <= d {
        return Err(src.invalid(
            Some(thr_raw.span()),
            &e.field("thr"),
            format!(
                "thr = {thr} must be greater than d = {d} (the detection zone must contain \
                 the forbidden zone); allowed range: ({d}, ∞)"
            ),
        ));
    }
    Ok((d, thr))
}

/// The activation rule; `band` is required by exactly the hysteresis and
/// smooth rules.
fn rule(e: &Entry<'_>, band: Option<f64>) -> Result<Rule<f64>, ScenarioError> {
    let src = e.src;
    let (name, span) = match &e.raw.activation {
        None => ("geometric", None),
        Some(a) => (a.get_ref().as_str(), Some(a.span())),
    };
    let needs_band = matches!(name, "hysteresis" | "smooth");
    let band_span = e.raw.band.as_ref().map(|b| b.span());
    match (needs_band, band) {
        (true, None) => {
            return Err(src.invalid(
                span,
                &e.field("band"),
                format!("missing: activation \"{name}\" needs `band` (same unit as d), allowed range (0, ∞)"),
            ));
        }
        (false, Some(_)) if matches!(name, "always" | "inside" | "geometric") => {
            return Err(src.invalid(
                band_span,
                &e.field("band"),
                format!(
                    "`band` applies only to activation \"hysteresis\" or \"smooth\", not \"{name}\""
                ),
            ));
        }
        _ => {}
    }
    let band_err =
        |err: nsb_core::Error| src.invalid(band_span.clone(), &e.field("band"), err.to_string());
    rule_named(name, band.unwrap_or(1.0))
        .ok_or_else(|| {
            src.invalid(
                span.clone(),
                &e.field("activation"),
                format!(
                    "unknown activation rule `{name}`; expected one of always, inside, geometric, hysteresis, smooth"
                ),
            )
        })?
        .map_err(band_err)
}

/// The activation rule scenario files name `name`, with its `band` (`None`
/// for an unknown name, an error for a band the rule refuses).
fn rule_named(name: &str, band: f64) -> Option<Result<Rule<f64>, nsb_core::Error>> {
    Some(match name {
        "always" => Ok(Rule::Always),
        "inside" => Ok(Rule::Inside),
        "geometric" => Ok(Rule::Geometric),
        "hysteresis" => Rule::hysteresis(band),
        "smooth" => Rule::smooth(band),
        _ => return None,
    })
}

/// The reference velocity of eq. (17), `lower_priority` if not given.
fn reference(e: &Entry<'_>) -> Result<ReferenceVelocity, ScenarioError> {
    let Some(r) = &e.raw.reference else {
        return Ok(ReferenceVelocity::LowerPriority);
    };
    reference_named(r.get_ref()).ok_or_else(|| {
        e.src.invalid(
            Some(r.span()),
            &e.field("reference"),
            format!(
                "unknown reference velocity `{}`; expected `lower_priority` or `previous`",
                r.get_ref()
            ),
        )
    })
}

/// The reference velocity scenario files name `name`.
fn reference_named(name: &str) -> Option<ReferenceVelocity> {
    match name {
        "lower_priority" => Some(ReferenceVelocity::LowerPriority),
        "previous" => Some(ReferenceVelocity::Previous),
        _ => None,
    }
}

/// `escape = { tangential = speed }`.
fn escape(e: &Entry<'_>, esc: &Spanned<RawEscape>) -> Result<Escape<f64>, ScenarioError> {
    let src = e.src;
    match &esc.get_ref().tangential {
        Some(speed) => {
            let field = e.field("escape.tangential");
            let speed = src.number(&field, speed, Bound::Positive)?;
            Escape::tangential(speed)
                .map_err(|err| src.invalid(Some(esc.span()), &field, err.to_string()))
        }
        None => Err(src.invalid(
            Some(esc.span()),
            &e.field("escape"),
            "give the remedy, e.g. escape = { tangential = 2.0 } (bias speed, cm/s, > 0)".into(),
        )),
    }
}
