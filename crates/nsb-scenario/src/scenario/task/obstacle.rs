//! `kind = "obstacle"` (eq. 10–18): its shape, clearances, activation rule,
//! reference velocity, motion and local-minimum remedy.

use nsb_core::activation::{ReferenceVelocity, Rule};
use nsb_core::error::UnknownName;
use nsb_core::nalgebra::Vector2;
use nsb_core::task::{Escape, Obstacle};
use nsb_core::{Error, Param, defaults};
use toml::Spanned;

use super::super::error::ScenarioError;
use super::super::raw::RawEscape;
pub(crate) use super::super::shape::shape_keys;
use super::super::shape::{self, At, RawGeometry};
use super::entry::Entry;

/// The keys every obstacle reads besides [`super::entry::EVERY_KIND`]; each
/// shape adds its own ([`shape_keys`]).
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

/// An obstacle task.
pub(in crate::scenario) fn obstacle(e: &Entry<'_>) -> Result<crate::PlanarTask, ScenarioError> {
    let (src, t) = (e.src, e.raw);
    let at = At {
        src,
        base: &e.base,
        span: e.span.clone(),
    };
    let g = RawGeometry {
        shape: &t.shape,
        centre: &t.centre,
        radius: &t.radius,
        a: &t.a,
        b: &t.b,
        vertices: &t.vertices,
    };
    let kind = shape::kind(&at, &g)?;
    let allowed: Vec<&str> = KEYS.iter().chain(shape_keys(kind)).copied().collect();
    e.only(
        &format!("an obstacle of shape \"{}\"", kind.name()),
        &allowed,
    )?;
    let shape = shape::shape(&at, &g, kind)?;
    let Clearance { d, thr, gain, rule } = clearance(e, "the desired clearance `d`")?;
    let reference = reference(e)?;
    let velocity = match &t.velocity {
        Some(v) => src.point(&e.field("velocity"), v, Param::Velocity)?,
        None => [0.0, 0.0],
    };
    let escape = match &t.escape {
        None => Escape::None,
        Some(esc) => escape(e, esc)?,
    };
    // `thr > d` is the core's check (eq. 16): its error is placed at `thr`.
    let keys = [(Param::Desired, "d"), (Param::Detection, "thr")];
    let o = Obstacle::new(shape, d, thr)
        .map_err(|err| e.core_of(&keys, "thr", err))?
        .with_gain(gain)
        .map_err(|err| e.core("gain", err))?
        .with_velocity(Vector2::from(velocity))
        .map_err(|err| e.core("velocity", err))?
        .with_rule(rule)
        .with_reference(reference)
        .with_escape(escape);
    Ok(o.into())
}

/// What an obstacle and a team's keep-apart read alike: the distances
/// `d < thr` (eq. 16), the gain and the activation rule.
pub(in crate::scenario) struct Clearance {
    pub d: f64,
    pub thr: f64,
    pub gain: f64,
    pub rule: Rule<f64>,
}

/// `d`, `thr`, `gain`, `activation` and `band`; `d_means` names `d` in the
/// message if it is missing.
pub(in crate::scenario) fn clearance(
    e: &Entry<'_>,
    d_means: &str,
) -> Result<Clearance, ScenarioError> {
    let (src, t) = (e.src, e.raw);
    let d = number(e, "d", &t.d, Param::Desired, d_means)?;
    let thr = number(
        e,
        "thr",
        &t.thr,
        Param::Detection,
        "the detection distance `thr`",
    )?;
    let gain = src.or(&e.field("gain"), &t.gain, Param::Gain, defaults::GAIN)?;
    let band = src.optional(&e.field("band"), &t.band, Param::Band)?;
    let rule = rule(e, band)?;
    Ok(Clearance { d, thr, gain, rule })
}

/// A required number of the obstacle, within the bound of `param`.
fn number(
    e: &Entry<'_>,
    key: &str,
    v: &Option<Spanned<f64>>,
    param: Param,
    what: &str,
) -> Result<f64, ScenarioError> {
    let raw = e.src.required(&e.field(key), v, e.span.clone(), what)?;
    e.src.number(&e.field(key), raw, param)
}

/// The activation rule, `geometric` (the core's default) if not given;
/// `band` is required by exactly the rules that take one, as the core's
/// [`RuleKind::rule`](nsb_core::activation::RuleKind::rule) decides.
fn rule(e: &Entry<'_>, band: Option<f64>) -> Result<Rule<f64>, ScenarioError> {
    let src = e.src;
    let kind = match &e.raw.activation {
        None => Rule::<f64>::default().kind(),
        Some(a) => a.get_ref().parse().map_err(|err: UnknownName| {
            src.invalid(
                Some(a.span()),
                &e.field("activation"),
                err.given(a.get_ref()).to_string(),
            )
        })?,
    };
    kind.rule(band).map_err(|err| {
        // A missing band is the activation's fault, a band too many the band's.
        let span = match err {
            Error::BandRequired(_) => e.span_of("activation"),
            _ => e.span_of("band"),
        };
        src.invalid(span, &e.field("band"), err.to_string())
    })
}

/// The reference velocity of eq. (17), `lower_priority` if not given.
fn reference(e: &Entry<'_>) -> Result<ReferenceVelocity, ScenarioError> {
    let Some(r) = &e.raw.reference else {
        return Ok(ReferenceVelocity::default());
    };
    r.get_ref().parse().map_err(|err: UnknownName| {
        e.src.invalid(
            Some(r.span()),
            &e.field("reference"),
            err.given(r.get_ref()).to_string(),
        )
    })
}

/// `escape = { tangential = speed }`.
fn escape(e: &Entry<'_>, esc: &Spanned<RawEscape>) -> Result<Escape<f64>, ScenarioError> {
    let src = e.src;
    match &esc.get_ref().tangential {
        Some(speed) => {
            let field = e.field("escape.tangential");
            let speed = src.number(&field, speed, Param::EscapeSpeed)?;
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
