//! From the raw TOML to a validated [`TeamScenario`]: `[scenario]` and
//! `[simulation]` read as in a one-robot file, `[team]` and the team's
//! tasks by their own modules, then the checks that involve several parts,
//! and the controller built once with nsb-core's constructors for the
//! team's size, so that what passes is what the core accepts.

use nsb_core::{Param, Scheme};

use super::super::error::ScenarioError;
use super::super::limits::Limits;
use super::super::meta;
use super::super::simulation;
use super::super::source::Source;
use super::super::task::{RawList, entry};
use super::raw::RawTeamFile;
use super::robots::{self, TeamPart};
use super::{TeamMember, TeamScenario, TeamTaskKind, check, tasks};
use crate::team::controller;
use crate::team::size::with_team_size;

/// Parses and validates `text`.
pub(super) fn build(
    text: &str,
    origin: &str,
    limits: &Limits,
) -> Result<TeamScenario, ScenarioError> {
    let src = Source { origin, text };
    let raw: RawTeamFile =
        toml::from_str(text).map_err(|e| ScenarioError::toml(origin, text, &e))?;
    if let Some(robot) = &raw.robot {
        return Err(src.invalid(
            Some(robot.span()),
            "robot",
            "a team scenario gives its robots in [team], not [robot]; a file has one of \
             the two tables"
                .into(),
        ));
    }
    let meta = meta::meta(&src, raw.scenario.as_ref())?;
    let team = robots::team(&src, raw.team.as_ref())?;
    let sim = simulation::simulation(&src, raw.simulation.as_ref())?;
    let list = tasks::list(&src, raw.tasks.as_ref())?;
    let (entries, members) = tasks::tasks(&src, list, team.starts.len())?;
    simulation::check_records(&src, &sim, members.len(), meta.schemes.len(), limits)?;
    let (barycenter, formation) = check::roles(&src, list, &entries)?;
    let formation_tolerance = team.formation_tolerance.unwrap_or(sim.settings.tolerance());
    check::starts(&src, &team, &entries, &members)?;
    let goal = check::Goal {
        barycenter,
        formation,
        entries: &entries,
        members: &members,
        tolerance: sim.settings.tolerance(),
        formation_tolerance,
    };
    check::goal(&src, list, &team, &goal)?;
    check::steps(&src, list, &members, &sim, team.speed_limit.is_some())?;
    let limit_span = raw
        .team
        .as_ref()
        .and_then(|t| t.get_ref().speed_limit.as_ref().map(|v| v.span()));
    controller(&src, limit_span, list, &team, &members)?;
    Ok(TeamScenario {
        name: meta.name,
        description: meta.description,
        origin: origin.to_owned(),
        schemes: meta.schemes,
        starts: team.starts,
        speed_limit: team.speed_limit,
        radius: team.radius,
        formation_tolerance,
        settings: sim.settings,
        stall: sim.stall,
        entries,
        members,
        barycenter,
        formation,
    })
}

/// Builds the controller once for the team's size, so that
/// [`TeamScenario::controller`] cannot fail; a refusal is placed at the
/// entry of the task refused, at the key of the parameter named.
fn controller(
    src: &Source<'_>,
    speed_limit_span: Option<std::ops::Range<usize>>,
    list: &RawList,
    team: &TeamPart,
    members: &[TeamMember],
) -> Result<(), ScenarioError> {
    let built = with_team_size!(team.starts.len(), N => {
        controller::build::<N>(Scheme::Nsb, team.speed_limit, members).map(|_| ())
    });
    let Err((member, e)) = built else {
        return Ok(());
    };
    let Some(m) = member.and_then(|i| members.get(i)) else {
        return Err(src.invalid(speed_limit_span, "team.speed_limit", e.to_string()));
    };
    let entry = entry(src, list, m.entry);
    let kind = entry.raw.kind.get_ref().parse::<TeamTaskKind>().ok();
    let keys: &[(Param, &str)] = &[
        (Param::Desired, "d"),
        (Param::Detection, "thr"),
        (Param::Gain, "gain"),
        (Param::Position, "position"),
        (Param::Velocity, "velocity"),
        (Param::MaxSpeed, "max_speed"),
        (Param::Spread, "spread"),
    ];
    let fallback = match kind {
        Some(TeamTaskKind::KeepApart) => "pairs",
        Some(TeamTaskKind::Formation) => "offsets",
        _ => "kind",
    };
    Err(entry.core_of(keys, fallback, e))
}
