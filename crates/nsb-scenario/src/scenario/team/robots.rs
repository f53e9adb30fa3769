//! `[team]`: the robots' starts, their speed limit and radius, and the
//! formation tolerance at which a run may end.

use std::ops::Range;

use nsb_core::Param;
use toml::Spanned;

use super::super::error::ScenarioError;
use super::super::source::Source;
use super::raw::RawTeam;
use super::{MAX_ROBOTS, MIN_ROBOTS};

/// What `[team]` gives.
pub(super) struct TeamPart {
    pub starts: Vec<[f64; 2]>,
    /// Where each start is written.
    pub start_spans: Vec<Range<usize>>,
    /// Where the list of starts is written.
    pub starts_span: Range<usize>,
    pub speed_limit: Option<f64>,
    pub radius: Option<f64>,
    pub formation_tolerance: Option<f64>,
}

/// Reads `[team]`, which a team scenario requires.
pub(super) fn team(
    src: &Source<'_>,
    raw: Option<&Spanned<RawTeam>>,
) -> Result<TeamPart, ScenarioError> {
    let table = src.required(
        "team",
        &raw,
        None,
        "the [team] table with starts = [[x, y], ...]",
    )?;
    let t = table.get_ref();
    let starts = src.required(
        "team.starts",
        &t.starts,
        Some(table.span()),
        "the robots' starts [[x, y], ...], one per robot",
    )?;
    let n = starts.get_ref().len();
    if !(MIN_ROBOTS..=MAX_ROBOTS).contains(&n) {
        return Err(src.invalid(
            Some(starts.span()),
            "team.starts",
            format!(
                "{n} starts given; a team has {MIN_ROBOTS} to {MAX_ROBOTS} robots, one start each"
            ),
        ));
    }
    let mut points = Vec::with_capacity(n);
    for (i, p) in starts.get_ref().iter().enumerate() {
        points.push(src.point(&format!("team.starts[{i}]"), p, Param::State)?);
    }
    Ok(TeamPart {
        starts: points,
        start_spans: starts.get_ref().iter().map(|p| p.span()).collect(),
        starts_span: starts.span(),
        speed_limit: src.optional("team.speed_limit", &t.speed_limit, Param::SpeedLimit)?,
        radius: src.optional("team.radius", &t.radius, Param::Radius)?,
        formation_tolerance: src.optional(
            "team.formation_tolerance",
            &t.formation_tolerance,
            Param::Tolerance,
        )?,
    })
}
