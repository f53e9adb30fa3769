//! The `[sweep]` section as TOML gives it: every key optional and spanned,
//! unknown keys refused; [`super`] checks the values.

use serde::Deserialize;
use toml::Spanned;

/// The sweep part of the file (the scenario part is blanked out).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawFile {
    #[serde(default)]
    pub sweep: Option<Spanned<RawSweep>>,
}

/// A number or a `[min, max]` pair, read as a TOML value so that both
/// forms keep the span.
pub(crate) type RawRange = Spanned<toml::Value>;

/// `[x, y]`.
pub(crate) type RawPoint = Spanned<Vec<Spanned<f64>>>;

/// `[sweep]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawSweep {
    #[serde(default)]
    pub worlds: Option<Spanned<i64>>,
    #[serde(default)]
    pub seed: Option<Spanned<i64>>,
    #[serde(default)]
    pub max_redraws: Option<Spanned<i64>>,
    #[serde(default)]
    pub start: Option<Spanned<RawArea>>,
    #[serde(default)]
    pub goal: Option<Spanned<RawGoal>>,
    #[serde(default)]
    pub obstacles: Option<Spanned<RawObstacles>>,
    #[serde(default)]
    pub grid: Option<Spanned<Vec<Spanned<RawAxis>>>>,
}

/// `[sweep.start]`: a box the start is drawn from.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawArea {
    #[serde(default)]
    pub min: Option<RawPoint>,
    #[serde(default)]
    pub max: Option<RawPoint>,
}

/// `[sweep.goal]`: a box and the least distance from the start.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawGoal {
    #[serde(default)]
    pub min: Option<RawPoint>,
    #[serde(default)]
    pub max: Option<RawPoint>,
    #[serde(default)]
    pub min_separation: Option<Spanned<f64>>,
}

/// `[sweep.obstacles]`: how many circles, where, how large, how fast.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawObstacles {
    #[serde(default)]
    pub count: Option<RawRange>,
    #[serde(default)]
    pub min: Option<RawPoint>,
    #[serde(default)]
    pub max: Option<RawPoint>,
    #[serde(default)]
    pub radius: Option<RawRange>,
    #[serde(default)]
    pub speed: Option<RawRange>,
    #[serde(default)]
    pub keep_out: Option<Spanned<f64>>,
    #[serde(default)]
    pub task: Option<Spanned<toml::Table>>,
}

/// One `[[sweep.grid]]` axis: a field and its values.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawAxis {
    #[serde(default)]
    pub field: Option<Spanned<String>>,
    #[serde(default)]
    pub values: Option<Spanned<Vec<Spanned<f64>>>>,
    #[serde(default)]
    pub from: Option<Spanned<f64>>,
    #[serde(default)]
    pub to: Option<Spanned<f64>>,
    #[serde(default)]
    pub steps: Option<Spanned<i64>>,
}
