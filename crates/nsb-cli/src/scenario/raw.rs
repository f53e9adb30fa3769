//! The scenario file as TOML gives it: every key optional and spanned, unknown
//! keys refused. [`super::build`] checks ranges and turns it into a
//! [`Scenario`](super::Scenario); the format is documented in
//! `docs/scenario-format.md`.

use serde::Deserialize;
use toml::Spanned;

/// The whole file.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawFile {
    #[serde(default)]
    pub scenario: Option<Spanned<RawMeta>>,
    #[serde(default)]
    pub robot: Option<Spanned<RawRobot>>,
    #[serde(default)]
    pub simulation: Option<Spanned<RawSimulation>>,
    #[serde(default)]
    pub tasks: Option<Spanned<Vec<Spanned<RawTask>>>>,
}

/// `[scenario]`: name and the schemes to run.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawMeta {
    #[serde(default)]
    pub name: Option<Spanned<String>>,
    #[serde(default)]
    pub description: Option<Spanned<String>>,
    #[serde(default)]
    pub schemes: Option<Spanned<Vec<Spanned<String>>>>,
}

/// `[robot]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawRobot {
    #[serde(default)]
    pub model: Option<Spanned<String>>,
    #[serde(default)]
    pub start: Option<Spanned<[Spanned<f64>; 2]>>,
    #[serde(default)]
    pub speed_limit: Option<Spanned<f64>>,
}

/// `[simulation]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawSimulation {
    #[serde(default)]
    pub dt: Option<Spanned<f64>>,
    #[serde(default)]
    pub duration: Option<Spanned<f64>>,
    #[serde(default)]
    pub goal_tolerance: Option<Spanned<f64>>,
}

/// One `[[tasks]]` entry. Goal and obstacle keys share one struct so that
/// every value keeps its span (serde's tagged enums buffer values and lose
/// them); [`super::build`] refuses keys that do not belong to the `kind`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawTask {
    pub kind: Spanned<String>,
    #[serde(default)]
    pub name: Option<Spanned<String>>,
    // Goal.
    #[serde(default)]
    pub position: Option<Spanned<[Spanned<f64>; 2]>>,
    #[serde(default)]
    pub max_speed: Option<Spanned<f64>>,
    // Obstacle.
    #[serde(default)]
    pub centre: Option<Spanned<[Spanned<f64>; 2]>>,
    #[serde(default)]
    pub radius: Option<Spanned<f64>>,
    #[serde(default)]
    pub d: Option<Spanned<f64>>,
    #[serde(default)]
    pub thr: Option<Spanned<f64>>,
    #[serde(default)]
    pub activation: Option<Spanned<String>>,
    #[serde(default)]
    pub band: Option<Spanned<f64>>,
    #[serde(default)]
    pub reference: Option<Spanned<String>>,
    // Both.
    #[serde(default)]
    pub gain: Option<Spanned<f64>>,
    #[serde(default)]
    pub dead_band: Option<Spanned<f64>>,
    #[serde(default)]
    pub weight: Option<Spanned<f64>>,
}
