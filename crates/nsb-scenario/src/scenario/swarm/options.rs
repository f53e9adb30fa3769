//! The engine's options of `[swarm]` ([`SwarmOptions`]): every key left
//! out takes nsb-swarm's default. Values are checked here against their
//! nsb-core parameter; what the engine alone can judge (a gain too high
//! for the damper, `detection ≤ clearance`) is its check when the swarm is
//! built, placed at the key it names.

use nsb_core::Param;
use nsb_core::activation::RuleKind;
use nsb_core::error::UnknownName;
use nsb_swarm::{Model, Parked, SwarmOptions};
use toml::Spanned;

use super::super::error::ScenarioError;
use super::super::model::ModelKind;
use super::super::source::Source;
use super::raw::RawSwarm;

/// A count within `[least, most]`.
pub(super) fn count(
    src: &Source<'_>,
    field: &str,
    v: &Spanned<i64>,
    least: i64,
    most: i64,
) -> Result<usize, ScenarioError> {
    let n = *v.get_ref();
    if n < least || n > most {
        return Err(src.invalid(
            Some(v.span()),
            field,
            format!("{n} is out of range; allowed range: [{least}, {most}]"),
        ));
    }
    Ok(n as usize)
}

/// The options of `raw` (static obstacles apart).
pub(super) fn options(
    src: &Source<'_>,
    raw: &Spanned<RawSwarm>,
) -> Result<SwarmOptions, ScenarioError> {
    let s = raw.get_ref();
    let d = SwarmOptions::default();
    let opt =
        |key: &str, v: &Option<Spanned<f64>>, p: Param| src.optional(&format!("swarm.{key}"), v, p);
    let band = opt("band", &s.band, Param::Band)?;
    let rule = match &s.activation {
        None => d.rule,
        Some(a) => {
            let kind: RuleKind = a.get_ref().parse().map_err(|e: UnknownName| {
                src.invalid(
                    Some(a.span()),
                    "swarm.activation",
                    e.given(a.get_ref()).to_string(),
                )
            })?;
            kind.rule(band).map_err(|e| {
                let span = s.band.as_ref().map(Spanned::span).unwrap_or(a.span());
                src.invalid(Some(span), "swarm.band", e.to_string())
            })?
        }
    };
    if s.activation.is_none()
        && let Some(b) = &s.band
    {
        return Err(src.invalid(
            Some(b.span()),
            "swarm.band",
            format!(
                "the default activation \"{}\" takes no band; give activation = \"hysteresis\" or \"smooth\" with it",
                d.rule.kind().name()
            ),
        ));
    }
    // Numbers without an nsb-core parameter: the engine checks their range
    // (finite ones only reach it: TOML's nan and inf are refused here).
    let plain = |key: &str, v: &Option<Spanned<f64>>| -> Result<Option<f64>, ScenarioError> {
        match v {
            Some(x) if !x.get_ref().is_finite() => Err(src.invalid(
                Some(x.span()),
                &format!("swarm.{key}"),
                format!("`{key}` must be a finite number"),
            )),
            other => Ok(other.as_ref().map(|x| *x.get_ref())),
        }
    };
    let escape = match plain("escape", &s.escape)? {
        None => d.escape,
        Some(e) => (e != 0.0).then_some(e),
    };
    let flag =
        |v: &Option<Spanned<bool>>, default: bool| v.as_ref().map_or(default, |b| *b.get_ref());
    let stall_window = s
        .stall_window
        .as_ref()
        .map(|w| count(src, "swarm.stall_window", w, 1, 1_000_000_000))
        .transpose()?;
    let neighbours = match &s.neighbours {
        Some(k) => count(
            src,
            "swarm.neighbours",
            k,
            0,
            nsb_swarm::MAX_TASKS as i64 - 1,
        )?,
        None => d.neighbours,
    };
    Ok(SwarmOptions {
        neighbours,
        clearance: opt("clearance", &s.clearance, Param::Desired)?,
        detection: opt("detection", &s.detection, Param::Detection)?,
        rule,
        gain: opt("gain", &s.gain, Param::Gain)?,
        escape,
        reciprocal: flag(&s.reciprocal, d.reciprocal),
        inequalities: flag(&s.inequalities, d.inequalities),
        goal_gain: opt("goal_gain", &s.goal_gain, Param::Gain)?,
        parked: parked(src, s)?,
        goal_tolerance: opt("goal_tolerance", &s.goal_tolerance, Param::Tolerance)?,
        speed_limit: flag(&s.speed_limit, d.speed_limit),
        stall_window,
        stall_distance: opt("stall_distance", &s.stall_distance, Param::MinDisplacement)?,
        model: model(src, s)?,
        jitter: plain("jitter", &s.jitter)?.unwrap_or(d.jitter),
        ..d
    })
}

/// `parked` ([`Parked::name`]s).
fn parked(src: &Source<'_>, s: &RawSwarm) -> Result<Parked, ScenarioError> {
    let Some(p) = &s.parked else {
        return Ok(Parked::default());
    };
    p.get_ref().parse().map_err(|unknown: UnknownName| {
        src.invalid(
            Some(p.span()),
            "swarm.parked",
            unknown.given(p.get_ref()).to_string(),
        )
    })
}

/// `model` (nsb-scenario's [`ModelKind`] names) and its parameters.
fn model(src: &Source<'_>, s: &RawSwarm) -> Result<Model, ScenarioError> {
    let kind = match &s.model {
        None => ModelKind::Holonomic,
        Some(m) => m.get_ref().parse().map_err(|e: UnknownName| {
            src.invalid(
                Some(m.span()),
                "swarm.model",
                e.given(m.get_ref()).to_string(),
            )
        })?,
    };
    let wheel = [
        ("look_ahead", &s.look_ahead),
        ("wheel_base", &s.wheel_base),
        ("max_wheel_speed", &s.max_wheel_speed),
    ];
    match kind {
        ModelKind::Holonomic => {
            if let Some((key, Some(v))) = wheel.iter().find(|(_, v)| v.is_some()) {
                return Err(src.invalid(
                    Some(v.span()),
                    &format!("swarm.{key}"),
                    "is for model = \"unicycle\" only".into(),
                ));
            }
            Ok(Model::Holonomic)
        }
        ModelKind::Unicycle => {
            let at = s.model.as_ref().map(Spanned::span);
            let need = |key: &str, v: &Option<Spanned<f64>>, p: Param| {
                let v = src.required(
                    &format!("swarm.{key}"),
                    v,
                    at.clone(),
                    &format!("model = \"unicycle\" needs its {key} (> 0)"),
                )?;
                src.number(&format!("swarm.{key}"), v, p)
            };
            Ok(Model::Unicycle {
                look_ahead: need("look_ahead", &s.look_ahead, Param::LookAhead)?,
                wheel_base: need("wheel_base", &s.wheel_base, Param::WheelBase)?,
                max_wheel_speed: src.optional(
                    "swarm.max_wheel_speed",
                    &s.max_wheel_speed,
                    Param::MaxWheelSpeed,
                )?,
            })
        }
    }
}
