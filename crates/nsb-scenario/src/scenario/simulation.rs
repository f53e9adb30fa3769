//! `[simulation]`: the time step, the duration limit, the goal tolerance, the
//! stall detector, and the record limit they imply; built into nsb-core's
//! [`Settings`] here, so that what passes is what the core accepts.

use std::ops::Range;

use nsb_core::Param;
use nsb_core::defaults;
use nsb_core::error::Number;
use nsb_core::limits::Bound;
use nsb_core::sim::{Settings, Stall};
use toml::Spanned;

use super::StallSpec;
use super::error::ScenarioError;
use super::limits::Limits;
use super::raw::RawSimulation;
use super::source::Source;

/// What `[simulation]` gives, with its defaults filled in.
pub(super) struct SimulationPart {
    pub settings: Settings<f64>,
    pub stall: Option<StallSpec>,
    /// Where `dt` is written, if it is.
    pub dt_span: Option<Range<usize>>,
    /// Where `duration` is written, else `dt`, else the `[simulation]` header.
    pub length_span: Option<Range<usize>>,
}

/// `simulation.dt` and `simulation.duration`, nsb-core's defaults if not
/// given (a one-robot, team or swarm scenario).
pub(super) fn dt_and_duration(
    src: &Source<'_>,
    dt: &Option<Spanned<f64>>,
    duration: &Option<Spanned<f64>>,
) -> Result<(f64, f64), ScenarioError> {
    let dt = src.or("simulation.dt", dt, Param::TimeStep, defaults::DT)?;
    let duration = src.or(
        "simulation.duration",
        duration,
        Param::Duration,
        defaults::DURATION,
    )?;
    Ok((dt, duration))
}

/// Reads `[simulation]`, if given.
pub(super) fn simulation(
    src: &Source<'_>,
    raw: Option<&Spanned<RawSimulation>>,
) -> Result<SimulationPart, ScenarioError> {
    let Some(table) = raw else {
        let settings = Settings::new(defaults::DT, defaults::GOAL_TOLERANCE, defaults::DURATION)
            .map_err(|e| src.invalid(None, "simulation", e.to_string()))?;
        let stall = default_stall();
        let settings = with_stall(src, settings, &stall, None, &RawSimulation::default())?;
        return Ok(SimulationPart {
            settings,
            stall: Some(stall),
            dt_span: None,
            length_span: None,
        });
    };
    let s = table.get_ref();
    let (dt, duration) = dt_and_duration(src, &s.dt, &s.duration)?;
    let goal_tolerance = src.or(
        "simulation.goal_tolerance",
        &s.goal_tolerance,
        Param::Tolerance,
        defaults::GOAL_TOLERANCE,
    )?;
    let settings = Settings::new(dt, goal_tolerance, duration).map_err(|e| {
        let (key, v) = match e.param() {
            Some(Param::TimeStep) => ("dt", &s.dt),
            Some(Param::Tolerance) => ("goal_tolerance", &s.goal_tolerance),
            _ => ("duration", &s.duration),
        };
        let span = v.as_ref().map(|v| v.span()).or(Some(table.span()));
        src.invalid(span, &format!("simulation.{key}"), e.to_string())
    })?;
    let stall = stall(src, s)?;
    let settings = match &stall {
        Some(spec) => with_stall(src, settings, spec, Some(table.span()), s)?,
        None => settings,
    };
    let dt_span = s.dt.as_ref().map(|v| v.span());
    let length_span = s.duration.as_ref().map(|v| v.span()).or(dt_span.clone());
    Ok(SimulationPart {
        settings,
        stall,
        dt_span,
        length_span: length_span.or(Some(table.span())),
    })
}

fn default_stall() -> StallSpec {
    StallSpec {
        window: defaults::STALL_WINDOW,
        min_displacement: defaults::STALL_MIN_DISPLACEMENT,
    }
}

/// The stall window in steps: `max(1, round(window / dt))`.
fn stall_steps(window: f64, dt: f64) -> usize {
    // Both within their bounds, the ratio is at most 1e18: no saturation.
    ((window / dt).round() as usize).max(1)
}

/// `settings` with the stall detector of `spec`, built by nsb-core's
/// [`Stall::new`] (the window in whole steps, within [`Param::StallWindow`]'s bound).
fn with_stall(
    src: &Source<'_>,
    settings: Settings<f64>,
    spec: &StallSpec,
    table: Option<Range<usize>>,
    s: &RawSimulation,
) -> Result<Settings<f64>, ScenarioError> {
    let steps = stall_steps(spec.window, settings.dt());
    let stall = Stall::new(steps, spec.min_displacement).map_err(|e| {
        let (key, v, note) = match e.param() {
            Some(Param::MinDisplacement) => {
                ("stall_min_displacement", &s.stall_min_displacement, "")
            }
            _ => (
                "stall_window",
                &s.stall_window,
                " (the window in steps: stall_window / dt, rounded)",
            ),
        };
        let span = v.as_ref().map(|v| v.span()).or(table);
        src.invalid(span, &format!("simulation.{key}"), format!("{e}{note}"))
    })?;
    Ok(settings.with_stall(stall))
}

/// The stall window, s: a positive time. nsb-core counts the window in
/// steps ([`Param::StallWindow`]), so the seconds are checked against
/// [`Bound::Positive`] here, in the core's words, and the steps by [`Stall::new`].
fn window(src: &Source<'_>, v: &Option<Spanned<f64>>) -> Result<f64, ScenarioError> {
    let Some(v) = v else {
        return Ok(defaults::STALL_WINDOW);
    };
    let x = *v.get_ref();
    let bound = Bound::Positive;
    let name = Param::StallWindow.name();
    let problem = if !x.is_finite() {
        format!("`{name}` must be a finite number; allowed range: {bound} s")
    } else if !bound.holds(x) {
        format!(
            "`{name}` = {} is out of range; allowed range: {bound} s",
            Number(x)
        )
    } else {
        return Ok(x);
    };
    Err(src.invalid(Some(v.span()), "simulation.stall_window", problem))
}

/// The stall detector: on unless `stall_detection = false`.
fn stall(src: &Source<'_>, s: &RawSimulation) -> Result<Option<StallSpec>, ScenarioError> {
    let window = window(src, &s.stall_window)?;
    let min_displacement = src.or(
        "simulation.stall_min_displacement",
        &s.stall_min_displacement,
        Param::MinDisplacement,
        defaults::STALL_MIN_DISPLACEMENT,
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
    let settings = &sim.settings;
    let steps = (settings.duration() / settings.dt()).ceil();
    // At most 1e18 steps × 65 × 4 (dt and duration within their bounds): finite.
    let records = steps * (tasks + 1) as f64 * schemes as f64;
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
            Number(steps),
            Number(records),
            limits.max_records
        ),
    ))
}
