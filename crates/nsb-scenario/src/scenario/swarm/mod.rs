//! Swarm scenarios: `[swarm]` instead of `[robot]` or `[team]`, many planar
//! robots each running its own NSB stack in nsb-swarm's engine (format:
//! `docs/scenario-format.md`, "Swarms").
//!
//! The robots are an explicit list (`[[swarm.robots]]`) and layout
//! generators (`[[swarm.circle]]`, the circle swap; `[[swarm.tiled]]`, copies
//! of it), in that order; static obstacles are `[[obstacles]]` shapes. The
//! engine is built once when the file is read, so that every value passes
//! nsb-swarm's own checks and [`SwarmScenario::swarm`] cannot fail.
//!
//! # Example
//! ```
//! use nsb_scenario::swarm::SwarmScenario;
//! let s = SwarmScenario::from_toml_str(r#"
//!     [swarm]
//!     radius = 0.5
//!     max_speed = 1.0
//!     [[swarm.circle]]
//!     n = 8
//!     radius = 6.0
//!     [[swarm.robots]]
//!     start = [20.0, 0.0]
//!     goal = [30.0, 0.0]
//!     radius = 1.0
//! "#, "<string>").unwrap();
//! assert_eq!(s.robots(), 9);
//! // The explicit list comes first.
//! assert_eq!(s.starts()[0], [20.0, 0.0]);
//! assert_eq!(s.radii()[0], 1.0);
//! assert_eq!(s.max_speeds()[0], 1.0);
//! ```

mod build;
mod options;
mod raw;
mod robots;
mod shapes;

use std::path::Path;

use nsb_core::Scheme;
use nsb_core::task::Obstacle;
use nsb_swarm::{Swarm, SwarmOptions};

use super::read::parse_file;
use super::{Limits, ObstacleInfo, ScenarioError};
use crate::PlanarShape;

/// The most robots a swarm scenario may have (the engine itself holds far
/// more: a scenario's runs are recorded for the outputs).
pub const MAX_SWARM_ROBOTS: usize = 10_000;

/// The most robot-steps (robots × ⌈duration / dt⌉ × schemes) a swarm
/// scenario may ask for: about a minute and a half of stepping at the
/// engine's slowest per-robot cost, so that a typo in `duration` is refused
/// rather than run for hours.
pub const MAX_ROBOT_STEPS: u64 = 100_000_000;

/// A parsed and validated swarm scenario file.
#[derive(Clone, Debug, PartialEq)]
pub struct SwarmScenario {
    /// The scenario's name (`[scenario].name`, else the file stem).
    pub name: String,
    /// `[scenario].description`, empty if not given.
    pub description: String,
    origin: String,
    schemes: Vec<Scheme>,
    starts: Vec<[f64; 2]>,
    goals: Vec<[f64; 2]>,
    radii: Vec<f64>,
    max_speeds: Vec<f64>,
    options: SwarmOptions,
    /// `[[obstacles]]` as written (`options.obstacles` holds their pieces).
    shapes: Vec<PlanarShape>,
    dt: f64,
    duration: f64,
    record_every: usize,
}

impl SwarmScenario {
    /// Reads and validates the swarm scenario file at `path`, within the default [`Limits`].
    pub fn from_path(path: &Path) -> Result<SwarmScenario, ScenarioError> {
        Self::from_path_with(path, &Limits::default())
    }

    /// Reads and validates the swarm scenario file at `path`, within `limits`.
    pub fn from_path_with(path: &Path, limits: &Limits) -> Result<SwarmScenario, ScenarioError> {
        parse_file(path, limits, Self::from_toml_str_with)
    }

    /// Parses and validates a swarm scenario within the default [`Limits`];
    /// `origin` names the source in messages and gives the default name.
    pub fn from_toml_str(text: &str, origin: &str) -> Result<SwarmScenario, ScenarioError> {
        Self::from_toml_str_with(text, origin, &Limits::default())
    }

    /// Parses and validates a swarm scenario within `limits`.
    pub fn from_toml_str_with(
        text: &str,
        origin: &str,
        limits: &Limits,
    ) -> Result<SwarmScenario, ScenarioError> {
        build::build(text, origin, limits)
    }

    /// Where the scenario was read from.
    pub fn origin(&self) -> &str {
        &self.origin
    }

    /// The schemes the file asks to run (default: lcs, msc, nsb).
    pub fn schemes(&self) -> &[Scheme] {
        &self.schemes
    }

    /// How many robots the swarm has.
    pub fn robots(&self) -> usize {
        self.starts.len()
    }

    /// Each robot's start (a unicycle's look-ahead point).
    pub fn starts(&self) -> &[[f64; 2]] {
        &self.starts
    }

    /// Each robot's goal.
    pub fn goals(&self) -> &[[f64; 2]] {
        &self.goals
    }

    /// Each robot's radius.
    pub fn radii(&self) -> &[f64] {
        &self.radii
    }

    /// Each robot's max speed.
    pub fn max_speeds(&self) -> &[f64] {
        &self.max_speeds
    }

    /// The engine's options for `scheme` (static obstacles included).
    pub fn options(&self, scheme: Scheme) -> SwarmOptions {
        SwarmOptions {
            scheme,
            ..self.options.clone()
        }
    }

    /// The clearance `d` kept from neighbours and obstacles, as a gap:
    /// `[swarm].clearance`, else nsb-swarm's default ([`SwarmOptions::gaps`]).
    pub fn clearance(&self) -> f64 {
        self.options.gaps(self.dt, &self.max_speeds).0
    }

    /// The detection gap `thr`: `[swarm].detection`, else nsb-swarm's
    /// default ([`SwarmOptions::gaps`]).
    pub fn detection(&self) -> f64 {
        self.options.gaps(self.dt, &self.max_speeds).1
    }

    /// The static obstacles, for plots: named `obstacles[k]`, with the
    /// swarm's clearance and detection as their `d` and `thr`.
    pub fn obstacles(&self) -> Vec<ObstacleInfo> {
        let (d, thr) = self.options.gaps(self.dt, &self.max_speeds);
        self.shapes
            .iter()
            .enumerate()
            .filter_map(|(k, shape)| {
                let o = Obstacle::new(*shape, d, thr).ok()?;
                Some(ObstacleInfo {
                    name: format!("obstacles[{k}]"),
                    task: k,
                    centre: [o.centre().x, o.centre().y],
                    radius: o.radius(),
                    // As written (the engine holds it in pieces).
                    shape: *shape,
                    velocity: [0.0, 0.0],
                    d,
                    thr,
                })
            })
            .collect()
    }

    /// The time step Δt.
    pub fn dt(&self) -> f64 {
        self.dt
    }

    /// The duration limit.
    pub fn duration(&self) -> f64 {
        self.duration
    }

    /// The most steps of a run: ⌈duration / dt⌉.
    pub fn max_steps(&self) -> usize {
        steps(self.duration, self.dt)
    }

    /// One state in this many is kept for the trajectory figure (the
    /// first and last always are).
    pub fn record_every(&self) -> usize {
        self.record_every
    }

    /// Exactly the swarm the file describes, at its start, for `scheme`.
    ///
    /// # Example
    /// ```
    /// use nsb_scenario::swarm::SwarmScenario;
    /// let s = SwarmScenario::from_path("../../scenarios/circle-swap.toml".as_ref()).unwrap();
    /// let swarm = s.swarm(nsb_core::Scheme::Nsb);
    /// assert_eq!(swarm.len(), s.robots());
    /// assert_eq!(swarm.steps(), 0);
    /// ```
    pub fn swarm(&self, scheme: Scheme) -> Swarm {
        build_swarm(self, scheme).unwrap_or_else(|e| unreachable!("built when read: {e}"))
    }
}

/// ⌈duration / dt⌉, both within their bounds (so at most 1e18).
pub(crate) fn steps(duration: f64, dt: f64) -> usize {
    (duration / dt).ceil() as usize
}

/// The engine for `s` under `scheme`.
fn build_swarm(s: &SwarmScenario, scheme: Scheme) -> Result<Swarm, nsb_swarm::SwarmError> {
    Swarm::new(
        &s.starts,
        &s.goals,
        &s.radii,
        &s.max_speeds,
        s.dt,
        s.options(scheme),
    )
}
