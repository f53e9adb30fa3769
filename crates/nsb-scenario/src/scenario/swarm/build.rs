//! From the raw TOML to a validated [`SwarmScenario`]: `[scenario]` as in
//! every format, `[swarm]`'s robots and options and `[[obstacles]]` by
//! their own modules, `[simulation]`'s Δt and duration, the limits, then
//! the engine built once (its refusals placed at the key they name) and
//! the checks that need it: robots that start or end overlapping, or inside
//! an obstacle.

use std::ops::Range;

use nsb_core::error::Number;
use nsb_core::nalgebra::Vector2;
use nsb_core::task::Shape;
use nsb_core::{Scheme, defaults};
use nsb_swarm::{Swarm, SwarmError, SwarmOptions};
use toml::Spanned;

use super::super::error::ScenarioError;
use super::super::limits::Limits;
use super::super::meta;
use super::super::simulation::dt_and_duration;
use super::super::source::Source;
use super::raw::{RawSwarm, RawSwarmFile, RawSwarmSimulation};
use super::robots::{self, Robots};
use super::{MAX_ROBOT_STEPS, SwarmScenario, options, shapes, steps};
use crate::PlanarShape;

/// Parses and validates `text`.
pub(super) fn build(
    text: &str,
    origin: &str,
    limits: &Limits,
) -> Result<SwarmScenario, ScenarioError> {
    let src = Source { origin, text };
    let raw: RawSwarmFile =
        toml::from_str(text).map_err(|e| ScenarioError::toml(origin, text, &e))?;
    let other = [
        ("robot", &raw.robot, "its robots in [swarm], not [robot]"),
        ("team", &raw.team, "its robots in [swarm], not [team]"),
        (
            "tasks",
            &raw.tasks,
            "no [[tasks]]: every robot's stack is the engine's (keep-apart, obstacles, goal), tuned in [swarm]; static obstacles are [[obstacles]]",
        ),
    ];
    if let Some((key, Some(v), why)) = other.iter().find(|(_, v, _)| v.is_some()) {
        return Err(src.invalid(Some(v.span()), key, format!("a swarm scenario gives {why}")));
    }
    let meta = meta::meta(&src, raw.scenario.as_ref())?;
    let table = src.required(
        "swarm",
        &raw.swarm,
        None,
        "the [swarm] table with its robots",
    )?;
    let robots = robots::robots(&src, table)?;
    let mut options = options::options(&src, table)?;
    // Tiled copies repeat their first copy's jitter keys; otherwise each
    // robot's key is its index, the engine's default.
    if robots.keys.iter().enumerate().any(|(i, &k)| k != i as u64) {
        options.jitter_keys = Some(robots.keys.clone());
    }
    let shapes = shapes::shapes(&src, raw.obstacles.as_ref())?;
    // Each engine obstacle's `[[obstacles]]` entry (a long outline is several).
    let mut piece_of = Vec::new();
    for (k, shape) in shapes.iter().enumerate() {
        let pieces: Vec<Shape<f64, 2>> = shape.pieces().collect();
        piece_of.extend(std::iter::repeat_n(k, pieces.len()));
        options.obstacles.extend(pieces);
    }
    let (dt, duration, sim_span) = simulation(&src, raw.simulation.as_ref())?;
    let s = table.get_ref();
    let record_every = s
        .record_every
        .as_ref()
        .map(|v| options::count(&src, "swarm.record_every", v, 1, 1_000_000_000))
        .transpose()?
        .unwrap_or(1);
    check_limits(
        &src,
        (robots.starts.len(), meta.schemes.len()),
        (dt, duration, record_every),
        sim_span,
        limits,
    )?;
    check_obstacles(&src, &robots, &shapes)?;
    let at = Spans {
        src: &src,
        swarm: table,
        sim: raw.simulation.as_ref(),
        piece_of: &piece_of,
    };
    let swarm = engine(&at, &robots, &robots.starts, dt, &options)?;
    overlap(&src, &robots, &swarm, "start")?;
    // Goals closer than two bodies can never all be reached: refused as
    // overlapping starts are, by the same count on a swarm started there.
    let at_goals = engine(&at, &robots, &robots.goals, dt, &options)?;
    overlap(&src, &robots, &at_goals, "goal")?;
    Ok(SwarmScenario {
        name: meta.name,
        description: meta.description,
        origin: origin.to_owned(),
        schemes: meta.schemes,
        starts: robots.starts,
        goals: robots.goals,
        radii: robots.radii,
        max_speeds: robots.max_speeds,
        options,
        shapes,
        dt,
        duration,
        record_every,
    })
}

/// `[simulation]`: Δt and the duration (nsb-core's defaults), and where
/// the duration (else Δt, else the table) is written.
fn simulation(
    src: &Source<'_>,
    raw: Option<&Spanned<RawSwarmSimulation>>,
) -> Result<(f64, f64, Option<Range<usize>>), ScenarioError> {
    let Some(table) = raw else {
        return Ok((defaults::DT, defaults::DURATION, None));
    };
    let s = table.get_ref();
    let (dt, duration) = dt_and_duration(src, &s.dt, &s.duration)?;
    let span = s
        .duration
        .as_ref()
        .or(s.dt.as_ref())
        .map(Spanned::span)
        .unwrap_or(table.span());
    Ok((dt, duration, Some(span)))
}

/// Refuses runs that would record more than `limits` allows (one position
/// per robot per kept state, for each scheme) or step more than
/// [`MAX_ROBOT_STEPS`] robots.
fn check_limits(
    src: &Source<'_>,
    (robots, schemes): (usize, usize),
    (dt, duration, every): (f64, f64, usize),
    at: Option<Range<usize>>,
    limits: &Limits,
) -> Result<(), ScenarioError> {
    let steps = steps(duration, dt) as f64;
    let frames = (steps / every as f64).ceil() + 1.0;
    let records = frames * robots as f64 * schemes as f64;
    if records > limits.max_records as f64 {
        return Err(src.invalid(
            at,
            "simulation.duration",
            format!(
                "({} kept states (duration / dt / record_every, and the start) × {robots} robots × {schemes} schemes = {} records, more than the limit of {} (a run keeps them in memory); shorten duration, raise swarm.record_every, or raise the limit (`nsb run/check --max-records N`)",
                Number(frames),
                Number(records),
                limits.max_records
            ),
        ));
    }
    let work = steps * robots as f64 * schemes as f64;
    if work > MAX_ROBOT_STEPS as f64 {
        return Err(src.invalid(
            at,
            "simulation.duration",
            format!(
                "duration / dt = {} steps × {robots} robots × {schemes} schemes = {} robot-steps, more than the {MAX_ROBOT_STEPS} a swarm scenario may ask for; shorten duration or lengthen dt",
                Number(steps),
                Number(work)
            ),
        ));
    }
    Ok(())
}

/// Refuses a robot whose body starts or ends on a static obstacle.
fn check_obstacles(
    src: &Source<'_>,
    r: &Robots,
    obstacles: &[PlanarShape],
) -> Result<(), ScenarioError> {
    for (k, shape) in obstacles.iter().enumerate() {
        for i in 0..r.starts.len() {
            for (what, p) in [("starts", r.starts[i]), ("ends", r.goals[i])] {
                let c = shape.nearest(&Vector2::from(p)).clearance;
                if c < r.radii[i] {
                    let o = r.origin(i);
                    return Err(src.invalid(
                        Some(o.span.clone()),
                        &o.field,
                        format!(
                            "robot {i} {what} on obstacles[{k}]: its centre is {} from the surface, less than its radius {}",
                            Number(c),
                            Number(r.radii[i])
                        ),
                    ));
                }
            }
        }
    }
    Ok(())
}

/// Where the engine's refusals go.
struct Spans<'a> {
    src: &'a Source<'a>,
    swarm: &'a Spanned<RawSwarm>,
    sim: Option<&'a Spanned<RawSwarmSimulation>>,
    /// The `[[obstacles]]` entry of each engine obstacle.
    piece_of: &'a [usize],
}

impl Spans<'_> {
    /// The key of `[swarm]` (or `dt` of `[simulation]`) the engine names.
    fn option(&self, what: &str, problem: String) -> ScenarioError {
        if what == "dt" {
            let span = self
                .sim
                .and_then(|s| s.get_ref().dt.as_ref().map(Spanned::span));
            return self.src.invalid(span, "simulation.dt", problem);
        }
        let s = self.swarm.get_ref();
        let span = match what {
            "clearance" => s.clearance.as_ref().map(Spanned::span),
            "detection" => s.detection.as_ref().map(Spanned::span),
            "gain" => s.gain.as_ref().map(Spanned::span),
            "escape" => s.escape.as_ref().map(Spanned::span),
            "jitter" => s.jitter.as_ref().map(Spanned::span),
            "neighbours" => s.neighbours.as_ref().map(Spanned::span),
            "stall_window" => s.stall_window.as_ref().map(Spanned::span),
            "goal_tolerance" => s.goal_tolerance.as_ref().map(Spanned::span),
            "max_wheel_speed" => s.max_wheel_speed.as_ref().map(Spanned::span),
            _ => None,
        };
        let span = span.unwrap_or(self.swarm.span());
        self.src
            .invalid(Some(span), &format!("swarm.{what}"), problem)
    }
}

/// The engine with its robots at `at`, built as [`SwarmScenario::swarm`]
/// builds it; a refusal placed at the key or robot it names.
fn engine(
    spans: &Spans<'_>,
    r: &Robots,
    at: &[[f64; 2]],
    dt: f64,
    options: &SwarmOptions,
) -> Result<Swarm, ScenarioError> {
    Swarm::new(
        at,
        &r.goals,
        &r.radii,
        &r.max_speeds,
        dt,
        SwarmOptions {
            scheme: Scheme::Nsb,
            ..options.clone()
        },
    )
    .map_err(|e| match e {
        SwarmError::Robot { index, what, error } => {
            let o = r.origin(index);
            spans.src.invalid(
                Some(o.span.clone()),
                &o.field,
                format!("robot {index} ({what}): {error}"),
            )
        }
        SwarmError::Obstacle { index, error } => spans.src.invalid(
            Some(spans.swarm.span()),
            &format!(
                "obstacles[{}]",
                spans.piece_of.get(index).copied().unwrap_or(index)
            ),
            error.to_string(),
        ),
        SwarmError::Core { what, error } => spans.option(what, error.to_string()),
        SwarmError::Option { what, .. } => spans.option(what, e.to_string()),
        other => spans
            .src
            .invalid(Some(spans.swarm.span()), "swarm", other.to_string()),
    })
}

/// Refuses robots whose bodies overlap in `swarm`'s first state (at their
/// starts, or a swarm started at the goals).
fn overlap(src: &Source<'_>, r: &Robots, swarm: &Swarm, what: &str) -> Result<(), ScenarioError> {
    let c = swarm.contacts();
    let Some(p) = c.closest.filter(|p| c.pairs_now > 0 && p.gap < 0.0) else {
        return Ok(());
    };
    let (i, j) = p.robots;
    let o = r.origin(j);
    Err(src.invalid(
        Some(o.span.clone()),
        &o.field,
        format!(
            "robots {i} and {j} {what} {} apart, less than the sum of their radii {}: their bodies overlap (pairs overlapping: {})",
            Number(p.distance),
            Number(p.distance - p.gap),
            c.pairs_now
        ),
    ))
}
