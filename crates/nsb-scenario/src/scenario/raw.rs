//! The scenario file as TOML gives it: every key optional and spanned, unknown
//! keys refused. [`super::build`] checks ranges and turns it into a
//! [`Scenario`](super::Scenario); the format is documented in
//! `docs/scenario-format.md`.

use std::ops::Range;

use serde::Deserialize;
use toml::Spanned;

pub(crate) use super::point::{Point, RawPoint};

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
    pub start: Option<RawPoint>,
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
    /// `[robot.lidar]`: the obstacles seen through a simulated range scan.
    #[serde(default)]
    pub lidar: Option<Spanned<RawLidar>>,
}

/// `[robot.lidar]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawLidar {
    #[serde(default)]
    pub beams: Option<Spanned<i64>>,
    #[serde(default)]
    pub range_max: Option<Spanned<f64>>,
    #[serde(default)]
    pub fov: Option<Spanned<f64>>,
    #[serde(default)]
    pub k: Option<Spanned<i64>>,
    #[serde(default)]
    pub gap: Option<Spanned<f64>>,
}

/// `[simulation]`.
#[derive(Debug, Default, Deserialize)]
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

/// Declares [`RawTask`] from the list of its optional keys, and from the same
/// list [`RawTask::given_keys`] and [`RawTask::KEYS`]: a key added to the
/// struct is one the builder's per-kind check sees, so a kind cannot
/// silently accept a key it does not read.
macro_rules! raw_task {
    ($($key:ident: $ty:ty,)*) => {
        /// One `[[tasks]]` entry. Goal and obstacle keys share one struct so that
        /// every value keeps its span (serde's tagged enums buffer values and lose
        /// them); [`super::task`] refuses keys that do not belong to the `kind`.
        #[derive(Debug, Deserialize)]
        #[serde(deny_unknown_fields)]
        pub(crate) struct RawTask {
            pub kind: Spanned<String>,
            $(
                #[serde(default)]
                pub $key: Option<Spanned<$ty>>,
            )*
        }

        impl RawTask {
            /// Every optional key of a task entry, in declaration order.
            #[cfg(test)]
            pub(crate) const KEYS: &[&str] = &[$(stringify!($key)),*];

            /// The optional keys this entry gives, with their spans, in
            /// declaration order.
            pub(crate) fn given_keys(&self) -> Vec<(&'static str, Range<usize>)> {
                let mut keys = Vec::new();
                $(
                    if let Some(v) = &self.$key {
                        keys.push((stringify!($key), v.span()));
                    }
                )*
                keys
            }
        }
    };
}

raw_task! {
    // Every kind.
    name: String,
    // Goal.
    position: Point,
    max_speed: f64,
    // Obstacle.
    centre: Point,
    radius: f64,
    d: f64,
    thr: f64,
    activation: String,
    band: f64,
    reference: String,
    shape: String,
    a: Point,
    b: Point,
    vertices: Vec<RawPoint>,
    velocity: Point,
    escape: RawEscape,
    // Wall following.
    obstacle: toml::Value,
    engage: f64,
    speed: f64,
    cone: f64,
    // Goal and obstacle.
    gain: f64,
    // Teams (`scenario::team`): a formation's shape, the robot pairs that
    // keep apart, a desired spread.
    offsets: Vec<RawPoint>,
    pairs: Vec<Spanned<Vec<Spanned<i64>>>>,
    spread: f64,
    // Every kind: the LCS dead-band and the MSC weight.
    dead_band: f64,
    weight: f64,
}
