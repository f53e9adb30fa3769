//! A swarm scenario file as TOML gives it: `[swarm]` with its robots (an
//! explicit list and layout generators) and the engine's options,
//! `[[obstacles]]` (static shapes), `[simulation]` (Δt and duration); every
//! key optional and spanned, unknown keys refused.

use serde::Deserialize;
use toml::Spanned;

use super::super::raw::{RawMeta, RawPoint};

/// A spanned list of spanned tables.
pub(crate) type RawList<T> = Spanned<Vec<Spanned<T>>>;

/// The whole file.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawSwarmFile {
    #[serde(default)]
    pub scenario: Option<Spanned<RawMeta>>,
    #[serde(default)]
    pub swarm: Option<Spanned<RawSwarm>>,
    #[serde(default)]
    pub simulation: Option<Spanned<RawSwarmSimulation>>,
    #[serde(default)]
    pub obstacles: Option<RawList<RawShape>>,
    /// Read only to refuse them with a message saying why.
    #[serde(default)]
    pub robot: Option<Spanned<toml::Value>>,
    #[serde(default)]
    pub team: Option<Spanned<toml::Value>>,
    #[serde(default)]
    pub tasks: Option<Spanned<toml::Value>>,
}

/// `[swarm]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawSwarm {
    // Every robot's, unless its entry gives its own.
    #[serde(default)]
    pub radius: Option<Spanned<f64>>,
    #[serde(default)]
    pub max_speed: Option<Spanned<f64>>,
    // The robots, in this order: the list, then each circle, then each tiling.
    #[serde(default)]
    pub robots: Option<RawList<RawRobot>>,
    #[serde(default)]
    pub circle: Option<RawList<RawCircle>>,
    #[serde(default)]
    pub tiled: Option<RawList<RawTiled>>,
    // The engine's options (`nsb_swarm::SwarmOptions`).
    #[serde(default)]
    pub neighbours: Option<Spanned<i64>>,
    #[serde(default)]
    pub clearance: Option<Spanned<f64>>,
    #[serde(default)]
    pub detection: Option<Spanned<f64>>,
    #[serde(default)]
    pub activation: Option<Spanned<String>>,
    #[serde(default)]
    pub band: Option<Spanned<f64>>,
    #[serde(default)]
    pub gain: Option<Spanned<f64>>,
    #[serde(default)]
    pub escape: Option<Spanned<f64>>,
    #[serde(default)]
    pub reciprocal: Option<Spanned<bool>>,
    #[serde(default)]
    pub inequalities: Option<Spanned<bool>>,
    #[serde(default)]
    pub goal_gain: Option<Spanned<f64>>,
    #[serde(default)]
    pub parked: Option<Spanned<String>>,
    #[serde(default)]
    pub goal_tolerance: Option<Spanned<f64>>,
    #[serde(default)]
    pub speed_limit: Option<Spanned<bool>>,
    #[serde(default)]
    pub stall_window: Option<Spanned<i64>>,
    #[serde(default)]
    pub stall_distance: Option<Spanned<f64>>,
    #[serde(default)]
    pub jitter: Option<Spanned<f64>>,
    #[serde(default)]
    pub model: Option<Spanned<String>>,
    #[serde(default)]
    pub look_ahead: Option<Spanned<f64>>,
    #[serde(default)]
    pub wheel_base: Option<Spanned<f64>>,
    #[serde(default)]
    pub max_wheel_speed: Option<Spanned<f64>>,
    // The outputs: keep one state in `record_every` for the figure.
    #[serde(default)]
    pub record_every: Option<Spanned<i64>>,
}

/// One `[[swarm.robots]]` entry.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawRobot {
    #[serde(default)]
    pub start: Option<RawPoint>,
    #[serde(default)]
    pub goal: Option<RawPoint>,
    #[serde(default)]
    pub radius: Option<Spanned<f64>>,
    #[serde(default)]
    pub max_speed: Option<Spanned<f64>>,
}

/// One `[[swarm.circle]]` entry: a circle swap.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawCircle {
    #[serde(default)]
    pub n: Option<Spanned<i64>>,
    #[serde(default)]
    pub radius: Option<Spanned<f64>>,
    #[serde(default)]
    pub centre: Option<RawPoint>,
}

/// One `[[swarm.tiled]]` entry: copies of a circle swap on a square grid.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawTiled {
    #[serde(default)]
    pub copies: Option<Spanned<i64>>,
    #[serde(default)]
    pub n: Option<Spanned<i64>>,
    #[serde(default)]
    pub radius: Option<Spanned<f64>>,
    #[serde(default)]
    pub spacing: Option<Spanned<f64>>,
}

/// One `[[obstacles]]` entry: a static shape.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawShape {
    #[serde(default)]
    pub shape: Option<Spanned<String>>,
    #[serde(default)]
    pub centre: Option<RawPoint>,
    #[serde(default)]
    pub radius: Option<Spanned<f64>>,
    #[serde(default)]
    pub a: Option<RawPoint>,
    #[serde(default)]
    pub b: Option<RawPoint>,
    #[serde(default)]
    pub vertices: Option<Spanned<Vec<RawPoint>>>,
}

/// `[simulation]` of a swarm: the engine has its own goal tolerance and
/// stall detector (in `[swarm]`).
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawSwarmSimulation {
    #[serde(default)]
    pub dt: Option<Spanned<f64>>,
    #[serde(default)]
    pub duration: Option<Spanned<f64>>,
}
