//! `[robot]`: the start, the speed limit, the model and the unicycle's keys.

use std::ops::Range;

use toml::Spanned;

use super::error::ScenarioError;
use super::raw::RawRobot;
use super::source::{Bound, Source};
use super::{Model, UnicycleSpec};

/// Default unicycle wheel base, cm.
const DEFAULT_WHEEL_BASE: f64 = 10.0;

/// What `[robot]` gives.
pub(super) struct RobotPart {
    pub model: Model,
    pub start: [f64; 2],
    /// Where `start` is written, for errors that involve the start.
    pub start_span: Range<usize>,
    pub speed_limit: Option<f64>,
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
        robot_span,
        "the start position [x, y]",
    )?;
    let start = src.point("robot.start", start_raw)?;
    let speed_limit = src.optional("robot.speed_limit", &robot.speed_limit, Bound::Positive)?;
    Ok(RobotPart {
        model,
        start,
        start_span: start_raw.span(),
        speed_limit,
    })
}

/// The model and its own keys.
fn model(src: &Source<'_>, robot: &RawRobot) -> Result<Model, ScenarioError> {
    match robot.model.as_ref().map(|m| m.get_ref().as_str()) {
        None | Some("holonomic") => holonomic(src, robot),
        Some("unicycle") => unicycle(src, robot).map(Model::Unicycle),
        Some(other) => Err(src.invalid(
            robot.model.as_ref().map(|m| m.span()),
            "robot.model",
            format!("unknown robot model `{other}`; expected `holonomic` or `unicycle`"),
        )),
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
            format!("`{key}` applies only to model = \"unicycle\""),
        ));
    }
    Ok(Model::Holonomic)
}

/// A unicycle's heading, look-ahead, wheel base and wheel-speed limit.
fn unicycle(src: &Source<'_>, robot: &RawRobot) -> Result<UnicycleSpec, ScenarioError> {
    let heading = src.or("robot.heading", &robot.heading, Bound::Finite, 0.0)?;
    let b = src.required(
        "robot.look_ahead",
        &robot.look_ahead,
        robot.model.as_ref().map(|m| m.span()),
        "the look-ahead distance b of the controlled point (cm, > 0)",
    )?;
    let look_ahead = src.number("robot.look_ahead", b, Bound::Positive)?;
    let wheel_base = src.or(
        "robot.wheel_base",
        &robot.wheel_base,
        Bound::Positive,
        DEFAULT_WHEEL_BASE,
    )?;
    let max_wheel_speed = src.optional(
        "robot.max_wheel_speed",
        &robot.max_wheel_speed,
        Bound::Positive,
    )?;
    Ok(UnicycleSpec {
        heading,
        look_ahead,
        wheel_base,
        max_wheel_speed,
    })
}
