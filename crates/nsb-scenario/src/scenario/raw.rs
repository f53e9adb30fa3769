//! The scenario file as TOML gives it: every key optional and spanned, unknown
//! keys refused. [`super::build`] checks ranges and turns it into a
//! [`Scenario`](super::Scenario); the format is documented in
//! `docs/scenario-format.md`.

use serde::Deserialize;
use toml::Spanned;

/// A point `[x, y]`, each coordinate spanned.
pub(crate) type RawPoint = Spanned<[Spanned<f64>; 2]>;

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
    // Unicycle.
    #[serde(default)]
    pub heading: Option<Spanned<f64>>,
    #[serde(default)]
    pub look_ahead: Option<Spanned<f64>>,
    #[serde(default)]
    pub wheel_base: Option<Spanned<f64>>,
    #[serde(default)]
    pub max_wheel_speed: Option<Spanned<f64>>,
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
    #[serde(default)]
    pub stall_detection: Option<Spanned<bool>>,
    #[serde(default)]
    pub stall_window: Option<Spanned<f64>>,
    #[serde(default)]
    pub stall_min_displacement: Option<Spanned<f64>>,
}

/// `escape = { tangential = 2.0 }`: an obstacle's local-minimum remedy.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawEscape {
    #[serde(default)]
    pub tangential: Option<Spanned<f64>>,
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
    #[serde(default)]
    pub shape: Option<Spanned<String>>,
    #[serde(default)]
    pub a: Option<Spanned<[Spanned<f64>; 2]>>,
    #[serde(default)]
    pub b: Option<Spanned<[Spanned<f64>; 2]>>,
    #[serde(default)]
    pub vertices: Option<Spanned<Vec<RawPoint>>>,
    #[serde(default)]
    pub velocity: Option<Spanned<[Spanned<f64>; 2]>>,
    #[serde(default)]
    pub escape: Option<Spanned<RawEscape>>,
    // Wall following.
    #[serde(default)]
    pub obstacle: Option<Spanned<toml::Value>>,
    #[serde(default)]
    pub engage: Option<Spanned<f64>>,
    #[serde(default)]
    pub speed: Option<Spanned<f64>>,
    #[serde(default)]
    pub cone: Option<Spanned<f64>>,
    // Both.
    #[serde(default)]
    pub gain: Option<Spanned<f64>>,
    #[serde(default)]
    pub dead_band: Option<Spanned<f64>>,
    #[serde(default)]
    pub weight: Option<Spanned<f64>>,
}
