//! `[simulation]`: the time step, the duration limit, the goal tolerance, the
//! stall detector, and the record limit they imply.

use std::ops::Range;

use toml::Spanned;

use super::StallSpec;
use super::error::ScenarioError;
use super::limits::Limits;
use super::raw::RawSimulation;
use super::source::{Bound, Source, short};

/// Default time step Δt, s (the paper's 50 ms).
const DEFAULT_DT: f64 = 0.05;
/// Default duration limit, s.
const DEFAULT_DURATION: f64 = 60.0;
/// Default goal tolerance, cm (our choice for the paper, see `nsb_core::paper`).
const DEFAULT_GOAL_TOLERANCE: f64 = 0.8;
/// Default stall window, s: twenty 50 ms steps.
const DEFAULT_STALL_WINDOW: f64 = 1.0;
/// Default least progress over a stall window, cm: a robot at the paper's
/// 5 cm/s covers 5 cm a second, one held in a local minimum ~0.
const DEFAULT_STALL_MIN_DISPLACEMENT: f64 = 0.05;

/// What `[simulation]` gives, with its defaults filled in.
pub(super) struct SimulationPart {
    pub dt: f64,
    pub duration: f64,
    pub goal_tolerance: f64,
    pub stall: Option<StallSpec>,
    /// Where `dt` is written, if it is.
    pub dt_span: Option<Range<usize>>,
    /// Where `duration` is written, else `dt`, else the `[simulation]` header.
    pub length_span: Option<Range<usize>>,
}

/// Reads `[simulation]`, if given.
pub(super) fn simulation(
    src: &Source<'_>,
    raw: Option<&Spanned<RawSimulation>>,
) -> Result<SimulationPart, ScenarioError> {
    let Some(table) = raw else {
        return Ok(SimulationPart {
            dt: DEFAULT_DT,
            duration: DEFAULT_DURATION,
            goal_tolerance: DEFAULT_GOAL_TOLERANCE,
            stall: Some(default_stall()),
            dt_span: None,
            length_span: None,
        });
    };
    let s = table.get_ref();
    let dt = src.or("simulation.dt", &s.dt, Bound::Positive, DEFAULT_DT)?;
    let duration = src.or(
        "simulation.duration",
        &s.duration,
        Bound::Positive,
        DEFAULT_DURATION,
    )?;
    let goal_tolerance = src.or(
        "simulation.goal_tolerance",
        &s.goal_tolerance,
        Bound::Positive,
        DEFAULT_GOAL_TOLERANCE,
    )?;
    let stall = stall(src, s)?;
    let dt_span = s.dt.as_ref().map(|v| v.span());
    let length_span = s.duration.as_ref().map(|v| v.span()).or(dt_span.clone());
    Ok(SimulationPart {
        dt,
        duration,
        goal_tolerance,
        stall,
        dt_span,
        length_span: length_span.or(Some(table.span())),
    })
}

fn default_stall() -> StallSpec {
    StallSpec {
        window: DEFAULT_STALL_WINDOW,
        min_displacement: DEFAULT_STALL_MIN_DISPLACEMENT,
    }
}

/// The stall detector: on unless `stall_detection = false`.
fn stall(src: &Source<'_>, s: &RawSimulation) -> Result<Option<StallSpec>, ScenarioError> {
    let window = src.or(
        "simulation.stall_window",
        &s.stall_window,
        Bound::Positive,
        DEFAULT_STALL_WINDOW,
    )?;
    let min_displacement = src.or(
        "simulation.stall_min_displacement",
        &s.stall_min_displacement,
        Bound::Positive,
        DEFAULT_STALL_MIN_DISPLACEMENT,
    )?;
    let on = s.stall_detection.as_ref().is_none_or(|b| *b.get_ref());
    if !on {
        let given = s
            .stall_window
            .as_ref()
            .map(|v| ("stall_window", v.span()))
            .or(s
                .stall_min_displacement
                .as_ref()
                .map(|v| ("stall_min_displacement", v.span())));
        if let Some((key, span)) = given {
            return Err(src.invalid(
                Some(span),
                &format!("simulation.{key}"),
                "has no effect with stall_detection = false; remove one of them".into(),
            ));
        }
    }
    Ok(on.then_some(StallSpec {
        window,
        min_displacement,
    }))
}

/// Refuses a scenario whose runs would record more than `limits` allows:
/// ⌈duration / dt⌉ steps × (tasks + 1) values, for each scheme listed.
pub(super) fn check_records(
    src: &Source<'_>,
    sim: &SimulationPart,
    tasks: usize,
    schemes: usize,
    limits: &Limits,
) -> Result<(), ScenarioError> {
    let steps = (sim.duration / sim.dt).ceil();
    let records = steps * (tasks + 1) as f64 * schemes as f64;
    // `records` is at least 2; NaN cannot arise from positive finite inputs.
    if records <= limits.max_records as f64 {
        return Ok(());
    }
    Err(src.invalid(
        sim.length_span.clone(),
        "simulation.duration",
        format!(
            "duration / dt = {} steps × ({tasks} tasks + 1) × {schemes} schemes = {} records, \
             more than the limit of {} (a run keeps every record in memory); shorten \
             duration, lengthen dt, or raise the limit (`nsb run/check --max-records N`)",
            short(steps),
            short(records),
            limits.max_records
        ),
    ))
}
