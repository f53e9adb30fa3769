//! A team scenario file as TOML gives it: `[team]` instead of `[robot]`,
//! the other tables as in a one-robot file (their raw types are shared), every
//! key optional and spanned, unknown keys refused.

use serde::Deserialize;
use toml::Spanned;

use super::super::raw::{RawMeta, RawPoint, RawSimulation, RawTask};

/// The whole file.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawTeamFile {
    #[serde(default)]
    pub scenario: Option<Spanned<RawMeta>>,
    #[serde(default)]
    pub team: Option<Spanned<RawTeam>>,
    /// Read only to refuse it with a message saying why.
    #[serde(default)]
    pub robot: Option<Spanned<toml::Value>>,
    #[serde(default)]
    pub simulation: Option<Spanned<RawSimulation>>,
    #[serde(default)]
    pub tasks: Option<Spanned<Vec<Spanned<RawTask>>>>,
}

/// `[team]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawTeam {
    #[serde(default)]
    pub starts: Option<Spanned<Vec<RawPoint>>>,
    #[serde(default)]
    pub speed_limit: Option<Spanned<f64>>,
    #[serde(default)]
    pub radius: Option<Spanned<f64>>,
    #[serde(default)]
    pub formation_tolerance: Option<Spanned<f64>>,
}
