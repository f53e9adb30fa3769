//! A scenario file of any format: one robot (`[robot]`), a team
//! (`[team]`) or a swarm (`[swarm]`), told apart by its tables.

use std::collections::BTreeMap;
use std::path::Path;

use serde::de::IgnoredAny;

use super::read::parse_file;
use super::swarm::SwarmScenario;
use super::team::TeamScenario;
use super::{Limits, Scenario, ScenarioError};

/// A validated scenario of any format.
///
/// # Example
/// ```
/// use nsb_scenario::scenario::AnyScenario;
/// let team = "[team]\nstarts = [[0.0, 0.0], [5.0, 0.0]]\n\
///     [[tasks]]\nkind = \"barycenter\"\nposition = [20.0, 0.0]\n";
/// assert!(matches!(AnyScenario::from_toml_str(team, "<string>"), Ok(AnyScenario::Team(_))));
/// let robot = "[robot]\nstart = [0.0, 0.0]\n[[tasks]]\nkind = \"goal\"\nposition = [20.0, 0.0]\n";
/// assert!(matches!(AnyScenario::from_toml_str(robot, "<string>"), Ok(AnyScenario::Robot(_))));
/// let swarm = "[swarm]\nradius = 0.5\nmax_speed = 1.0\n[[swarm.circle]]\nn = 6\nradius = 5.0\n";
/// assert!(matches!(AnyScenario::from_toml_str(swarm, "<string>"), Ok(AnyScenario::Swarm(_))));
/// ```
#[derive(Clone, Debug, PartialEq)]
pub enum AnyScenario {
    /// A one-robot scenario.
    Robot(Box<Scenario>),
    /// A team scenario.
    Team(Box<TeamScenario>),
    /// A swarm scenario.
    Swarm(Box<SwarmScenario>),
}

impl AnyScenario {
    /// Reads ([`read_text`](super::read_text)) and validates the file at
    /// `path`, within `limits`.
    pub fn from_path_with(path: &Path, limits: &Limits) -> Result<AnyScenario, ScenarioError> {
        parse_file(path, limits, Self::from_toml_str_with)
    }

    /// Parses and validates `text` within the default [`Limits`].
    pub fn from_toml_str(text: &str, origin: &str) -> Result<AnyScenario, ScenarioError> {
        Self::from_toml_str_with(text, origin, &Limits::default())
    }

    /// Parses and validates `text` within `limits`: a team scenario if it
    /// has a `[team]` table, a swarm scenario if it has a `[swarm]` table
    /// (and no `[team]`), else a one-robot scenario (whose reader also
    /// reports text that is not TOML).
    pub fn from_toml_str_with(
        text: &str,
        origin: &str,
        limits: &Limits,
    ) -> Result<AnyScenario, ScenarioError> {
        // Only which top-level keys there are (their values unread); text
        // that is not TOML has none, and the one-robot reader reports it.
        let top: BTreeMap<String, IgnoredAny> = toml::from_str(text).unwrap_or_default();
        if top.contains_key("team") {
            TeamScenario::from_toml_str_with(text, origin, limits)
                .map(|t| AnyScenario::Team(Box::new(t)))
        } else if top.contains_key("swarm") {
            SwarmScenario::from_toml_str_with(text, origin, limits)
                .map(|s| AnyScenario::Swarm(Box::new(s)))
        } else {
            Scenario::from_toml_str_with(text, origin, limits)
                .map(|s| AnyScenario::Robot(Box::new(s)))
        }
    }

    /// The scenario's name.
    pub fn name(&self) -> &str {
        match self {
            AnyScenario::Robot(s) => &s.name,
            AnyScenario::Team(t) => &t.name,
            AnyScenario::Swarm(s) => &s.name,
        }
    }
}
