//! `[robot]`: the start, the speed limit, the model and the unicycle's keys,
//! built into the [`PlanarRobot`] the simulation drives.

use std::ops::Range;

use nsb_core::nalgebra::Vector2;
use nsb_core::robot::{Holonomic, Unicycle};
use nsb_core::{Param, defaults};
use toml::Spanned;

use super::error::ScenarioError;
use super::raw::RawRobot;
use super::source::Source;
use super::{Model, ModelKind, UnicycleSpec};
use crate::robot::PlanarRobot;

/// What `[robot]` gives.
pub(super) struct RobotPart {
    pub model: Model,
    pub start: [f64; 2],
    /// Where `start` is written, for errors that involve the start.
    pub start_span: Range<usize>,
    pub speed_limit: Option<f64>,
    /// The robot, built by nsb-core's constructors.
    pub robot: PlanarRobot,
}

/// Reads `[robot]`, which is required.
pub(super) fn robot(
    src: &Source<'_>,
    raw: Option<&Spanned<RawRobot>>,
) -> Result<RobotPart, ScenarioError> {
    let robot = src.required("robot", &raw, None, "the [robot] table with start = [x, y]")?;
    let robot_span = Some(robot.span());
    let robot = robot.get_ref();
    let model = model(src, robot)?;
    let start_raw = src.required(
        "robot.start",
        &robot.start,
        robot_span.clone(),
        "the start position [x, y]",
    )?;
    let start = src.point("robot.start", start_raw, Param::State)?;
    let speed_limit = src.optional("robot.speed_limit", &robot.speed_limit, Param::SpeedLimit)?;
    let built = build(model, start).map_err(|e| {
        let (key, span) = match e.param() {
            Some(Param::Heading) => ("heading", robot.heading.as_ref().map(|v| v.span())),
            Some(Param::LookAhead) => ("look_ahead", robot.look_ahead.as_ref().map(|v| v.span())),
            Some(Param::WheelBase) => ("wheel_base", robot.wheel_base.as_ref().map(|v| v.span())),
            Some(Param::MaxWheelSpeed) => (
                "max_wheel_speed",
                robot.max_wheel_speed.as_ref().map(|v| v.span()),
            ),
            _ => ("start", Some(start_raw.span())),
        };
        src.invalid(
            span.or(robot_span.clone()),
            &format!("robot.{key}"),
            e.to_string(),
        )
    })?;
    Ok(RobotPart {
        model,
        start,
        start_span: start_raw.span(),
        speed_limit,
        robot: built,
    })
}

/// The robot of `model` at `start` (for a unicycle: its look-ahead point).
fn build(model: Model, start: [f64; 2]) -> Result<PlanarRobot, nsb_core::Error> {
    let start = Vector2::from(start);
    Ok(match model {
        Model::Holonomic => PlanarRobot::Holonomic(Holonomic::new(start)?),
        Model::Unicycle(u) => {
            let r = Unicycle::with_point_at(start, u.heading, u.look_ahead, u.wheel_base)?;
            PlanarRobot::Unicycle(match u.max_wheel_speed {
                Some(m) => r.with_max_wheel_speed(m)?,
                None => r,
            })
        }
    })
}

/// The model and its own keys.
fn model(src: &Source<'_>, robot: &RawRobot) -> Result<Model, ScenarioError> {
    let kind = match &robot.model {
        None => ModelKind::Holonomic,
        Some(m) => m
            .get_ref()
            .parse()
            .map_err(|e: nsb_core::error::UnknownName| {
                src.invalid(
                    Some(m.span()),
                    "robot.model",
                    e.given(m.get_ref()).to_string(),
                )
            })?,
    };
    match kind {
        ModelKind::Holonomic => holonomic(src, robot),
        ModelKind::Unicycle => unicycle(src, robot).map(Model::Unicycle),
    }
}

/// A holonomic robot: refuses the unicycle's keys.
fn holonomic(src: &Source<'_>, robot: &RawRobot) -> Result<Model, ScenarioError> {
    let unicycle_keys = [
        ("heading", robot.heading.as_ref().map(|v| v.span())),
        ("look_ahead", robot.look_ahead.as_ref().map(|v| v.span())),
        ("wheel_base", robot.wheel_base.as_ref().map(|v| v.span())),
        (
            "max_wheel_speed",
            robot.max_wheel_speed.as_ref().map(|v| v.span()),
        ),
    ];
    if let Some((key, span)) = unicycle_keys.into_iter().find(|(_, s)| s.is_some()) {
        return Err(src.invalid(
            span,
            &format!("robot.{key}"),
            format!(
                "`{key}` applies only to model = \"{}\"",
                ModelKind::Unicycle.name()
            ),
        ));
    }
    Ok(Model::Holonomic)
}

/// A unicycle's heading, look-ahead, wheel base and wheel-speed limit.
fn unicycle(src: &Source<'_>, robot: &RawRobot) -> Result<UnicycleSpec, ScenarioError> {
    let heading = src.or(
        "robot.heading",
        &robot.heading,
        Param::Heading,
        defaults::HEADING,
    )?;
    let b = src.required(
        "robot.look_ahead",
        &robot.look_ahead,
        robot.model.as_ref().map(|m| m.span()),
        "the look-ahead distance b of the controlled point (cm, > 0)",
    )?;
    let look_ahead = src.number("robot.look_ahead", b, Param::LookAhead)?;
    let wheel_base = src.or(
        "robot.wheel_base",
        &robot.wheel_base,
        Param::WheelBase,
        defaults::WHEEL_BASE,
    )?;
    let max_wheel_speed = src.optional(
        "robot.max_wheel_speed",
        &robot.max_wheel_speed,
        Param::MaxWheelSpeed,
    )?;
    Ok(UnicycleSpec {
        heading,
        look_ahead,
        wheel_base,
        max_wheel_speed,
    })
}
