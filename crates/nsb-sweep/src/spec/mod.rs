//! The sweep file: a base scenario plus a `[sweep]` section (format:
//! `docs/sweep-format.md`), read and validated into a [`SweepSpec`].
//!
//! The file is split before anything reads it (`split.rs`): the base
//! scenario goes to nsb-scenario's reader unchanged, the `[sweep]` tables to
//! this module; both see the file's own lines and columns, so every error
//! is `file:line:col: field: problem` of the file.

mod check;
mod grid;
mod raw;

use std::ops::Range;
use std::path::Path;

use nsb_core::Param;
use nsb_core::task::TaskKind;
use nsb_scenario::scenario::{AnyScenario, Scenario, ScenarioError, read_text};
use toml::Spanned;

pub use check::Area;
pub use grid::{Axis, Target};

use crate::split::split;
use check::Source;
use raw::{RawFile, RawObstacles, RawSweep};

/// The most runs (worlds × grid points × schemes) a sweep may have unless
/// forced (`nsb sweep --force`, `nsb.sweep(..., force=True)`): a million,
/// some minutes on a laptop for paper-sized runs.
pub const MAX_RUNS: u64 = 1_000_000;

/// The most worlds a sweep may draw.
pub const MAX_WORLDS: i64 = 100_000_000;

/// How many times a world is drawn again when a draw is impossible, unless
/// `[sweep].max_redraws` says otherwise.
pub const DEFAULT_MAX_REDRAWS: i64 = 1000;

/// Keys of `[sweep.obstacles.task]` that the sweep itself sets.
const DRAWN_KEYS: &[&str] = &[
    "kind", "name", "centre", "radius", "velocity", "shape", "a", "b", "vertices",
];

/// `[sweep.goal]`: where the goal is drawn.
#[derive(Clone, Debug, PartialEq)]
pub struct GoalDraw {
    /// The box the goal is drawn from.
    pub area: Area,
    /// The least distance from the start, cm.
    pub min_separation: f64,
}

/// `[sweep.obstacles]`: the random circular obstacles of every world.
#[derive(Clone, Debug, PartialEq)]
pub struct ObstacleDraw {
    /// How many, at least and at most.
    pub count: [u32; 2],
    /// The box their centres are drawn from.
    pub area: Area,
    /// Their radius range, cm (`[r, r]` for a fixed radius).
    pub radius: [f64; 2],
    /// Their speed range, cm/s, in a uniformly drawn direction; `None`: fixed obstacles.
    pub speed: Option<[f64; 2]>,
    /// The least clearance of the start and the goal from every obstacle's surface, cm.
    pub keep_out: f64,
    /// The keys every drawn obstacle task has (`d`, `thr`, `gain`, ...).
    pub task: toml::Table,
}

/// A validated sweep file.
#[derive(Clone, Debug)]
pub struct SweepSpec {
    pub(crate) origin: String,
    pub(crate) sweep_text: String,
    pub(crate) sweep_span: Range<usize>,
    pub(crate) base: Scenario,
    pub(crate) base_doc: toml::Table,
    pub(crate) goal_task: usize,
    /// How many worlds.
    pub worlds: usize,
    /// The master seed: world `k` is drawn from stream `k` of ChaCha8 seeded with it.
    pub seed: u64,
    /// How many times an impossible world is drawn again before the sweep is refused.
    pub max_redraws: usize,
    /// Where starts are drawn (`None`: the base scenario's start).
    pub start: Option<Area>,
    /// Where goals are drawn (`None`: the base scenario's goal).
    pub goal: Option<GoalDraw>,
    /// The random obstacles (`None`: only the base scenario's tasks).
    pub obstacles: Option<ObstacleDraw>,
    /// The parameter grid: every combination of the axes' values is one point.
    pub grid: Vec<Axis>,
}

impl SweepSpec {
    /// Reads and validates the sweep file at `path`; with `force`, past [`MAX_RUNS`].
    pub fn from_path(path: &Path, force: bool) -> Result<SweepSpec, ScenarioError> {
        let text = read_text(path)?;
        Self::from_toml_str(&text, &path.display().to_string(), force)
    }

    /// Validates the sweep file `text`; `origin` names it in messages and
    /// gives the base scenario's default name.
    pub fn from_toml_str(
        text: &str,
        origin: &str,
        force: bool,
    ) -> Result<SweepSpec, ScenarioError> {
        let parts = split(text);
        let src = Source {
            origin,
            text: &parts.sweep,
        };
        if !parts.has_sweep {
            return Err(src.invalid(
                None,
                "sweep",
                "missing: a sweep file needs a [sweep] table (docs/sweep-format.md); \
                 `nsb run` runs plain scenarios",
            ));
        }
        let raw: RawFile = toml::from_str(&parts.sweep)
            .map_err(|e| ScenarioError::toml(origin, &parts.sweep, &e))?;
        let sweep = raw
            .sweep
            .ok_or_else(|| src.invalid(None, "sweep", "missing: a [sweep] table is required"))?;
        let sweep_span = sweep.span();
        let base = match AnyScenario::from_toml_str(&parts.scenario, origin)? {
            AnyScenario::Robot(s) => *s,
            AnyScenario::Team(_) | AnyScenario::Swarm(_) => {
                return Err(src.invalid(
                    Some(sweep_span),
                    "sweep",
                    "sweeps run one-robot scenarios; a [team] or [swarm] base is not supported yet",
                ));
            }
        };
        let base_doc: toml::Table = toml::from_str(&parts.scenario)
            .map_err(|e| ScenarioError::toml(origin, &parts.scenario, &e))?;
        let goal_task = base
            .tasks()
            .iter()
            .position(|t| t.kind() == TaskKind::Goal)
            .unwrap_or_else(|| unreachable!("a valid scenario has one goal"));
        let mut spec = read_sweep(&src, sweep.into_inner(), sweep_span.clone(), &base)?;
        spec.base = base;
        spec.base_doc = base_doc;
        spec.goal_task = goal_task;
        spec.origin = origin.to_owned();
        spec.sweep_text = parts.sweep.clone();
        spec.check_runs(&src, force)?;
        spec.check_grid(&src)?;
        Ok(spec)
    }

    /// The base scenario (the file without `[sweep]`).
    pub fn base(&self) -> &Scenario {
        &self.base
    }

    /// The file the sweep came from.
    pub fn origin(&self) -> &str {
        &self.origin
    }

    /// How many grid points (1 without a grid).
    pub fn points(&self) -> usize {
        self.grid.iter().map(|a| a.values.len()).product()
    }

    /// The value of every grid axis at point `p`; the first axis varies slowest.
    pub fn point_values(&self, p: usize) -> Vec<f64> {
        let mut rest = p;
        let mut values = vec![0.0; self.grid.len()];
        for (i, axis) in self.grid.iter().enumerate().rev() {
            values[i] = axis.values[rest % axis.values.len()];
            rest /= axis.values.len();
        }
        values
    }

    /// How many runs: worlds × points × schemes.
    pub fn runs(&self) -> u64 {
        self.worlds as u64 * self.points() as u64 * self.base.schemes().len() as u64
    }

    /// An error about the sweep as a whole (a world that cannot be drawn),
    /// at the `[sweep]` table.
    pub(crate) fn sweep_error(&self, problem: String) -> ScenarioError {
        Source {
            origin: &self.origin,
            text: &self.sweep_text,
        }
        .invalid(Some(self.sweep_span.clone()), "sweep", problem)
    }

    fn check_runs(&self, src: &Source<'_>, force: bool) -> Result<(), ScenarioError> {
        let runs = self.runs();
        if runs > MAX_RUNS && !force {
            return Err(src.invalid(
                Some(self.sweep_span.clone()),
                "sweep.worlds",
                format!(
                    "{} worlds × {} grid points × {} schemes = {runs} runs, more than the limit \
                     of {MAX_RUNS}; pass --force (Python: force=True) to run them anyway",
                    self.worlds,
                    self.points(),
                    self.base.schemes().len()
                ),
            ));
        }
        Ok(())
    }

    /// Every grid value gives a valid scenario for world 0: each axis's
    /// values with the other axes at their first value.
    fn check_grid(&self, src: &Source<'_>) -> Result<(), ScenarioError> {
        let world = self.world(0)?;
        let first: Vec<f64> = self.grid.iter().map(|a| a.values[0]).collect();
        for (i, axis) in self.grid.iter().enumerate() {
            for (j, &v) in axis.values.iter().enumerate() {
                let mut values = first.clone();
                values[i] = v;
                if let Err(e) = self.compose(&world, &values) {
                    return Err(src.invalid(
                        Some(axis.spans[j].clone()),
                        &format!("sweep.grid[{i}]"),
                        format!(
                            "{} = {v} makes world 0 invalid: {}: {}",
                            axis.field,
                            e.field(),
                            e.problem()
                        ),
                    ));
                }
            }
        }
        if self.grid.is_empty() {
            self.compose(&world, &[]).map_err(|e| {
                self.sweep_error(format!(
                    "world 0 is not a valid scenario: {}: {}",
                    e.field(),
                    e.problem()
                ))
            })?;
        }
        Ok(())
    }
}

fn read_sweep(
    src: &Source<'_>,
    raw: RawSweep,
    span: Range<usize>,
    base: &Scenario,
) -> Result<SweepSpec, ScenarioError> {
    let worlds = src.count(
        src.required(&raw.worlds, "sweep.worlds", Some(span.clone()))?,
        "sweep.worlds",
        1,
        MAX_WORLDS,
    )?;
    let seed = match &raw.seed {
        Some(s) => src.count(s, "sweep.seed", 0, i64::MAX)?,
        None => 0,
    };
    let max_redraws = match &raw.max_redraws {
        Some(s) => src.count(s, "sweep.max_redraws", 0, 1_000_000)?,
        None => DEFAULT_MAX_REDRAWS,
    };
    let start = raw
        .start
        .map(|a| src.area(&a.get_ref().min, &a.get_ref().max, "sweep.start", a.span()))
        .transpose()?;
    let goal = raw
        .goal
        .map(|g| -> Result<GoalDraw, ScenarioError> {
            let r = g.get_ref();
            Ok(GoalDraw {
                area: src.area(&r.min, &r.max, "sweep.goal", g.span())?,
                min_separation: match &r.min_separation {
                    Some(v) => src.number(v, "sweep.goal.min_separation", Param::Radius)?,
                    None => 0.0,
                },
            })
        })
        .transpose()?;
    let obstacles = raw.obstacles.map(|o| read_obstacles(src, o)).transpose()?;
    let grid = match &raw.grid {
        Some(axes) => axes
            .get_ref()
            .iter()
            .enumerate()
            .map(|(i, a)| grid::read_axis(src, a, i, base, obstacles.is_some()))
            .collect::<Result<Vec<_>, _>>()?,
        None => Vec::new(),
    };
    Ok(SweepSpec {
        origin: String::new(),
        sweep_text: String::new(),
        sweep_span: span,
        base: base.clone(),
        base_doc: toml::Table::new(),
        goal_task: 0,
        worlds: worlds as usize,
        seed: seed as u64,
        max_redraws: max_redraws as usize,
        start,
        goal,
        obstacles,
        grid,
    })
}

fn read_obstacles(
    src: &Source<'_>,
    o: Spanned<RawObstacles>,
) -> Result<ObstacleDraw, ScenarioError> {
    let span = o.span();
    let r = o.into_inner();
    let count = src.range(
        src.required(&r.count, "sweep.obstacles.count", Some(span.clone()))?,
        "sweep.obstacles.count",
        None,
    )?;
    let count_span = r.count.as_ref().map(|c| c.span());
    if count.iter().any(|c| c.fract() != 0.0 || *c > 60.0) {
        return Err(src.invalid(
            count_span,
            "sweep.obstacles.count",
            "expected whole numbers in [0, 60] (a scenario holds at most 64 tasks)",
        ));
    }
    let task = r.task.map(|t| (t.span(), t.into_inner()));
    if let Some((tspan, table)) = &task
        && let Some(key) = table.keys().find(|k| DRAWN_KEYS.contains(&k.as_str()))
    {
        return Err(src.invalid(
            Some(tspan.clone()),
            &format!("sweep.obstacles.task.{key}"),
            "set by the sweep for each drawn obstacle (a circle); give its range in \
             [sweep.obstacles]",
        ));
    }
    Ok(ObstacleDraw {
        count: [count[0] as u32, count[1] as u32],
        area: src.area(&r.min, &r.max, "sweep.obstacles", span)?,
        radius: match &r.radius {
            Some(v) => src.range(v, "sweep.obstacles.radius", Some(Param::Radius))?,
            None => [0.0, 0.0],
        },
        speed: r
            .speed
            .as_ref()
            .map(|v| src.range(v, "sweep.obstacles.speed", Some(Param::Velocity)))
            .transpose()?,
        keep_out: match &r.keep_out {
            Some(v) => src.number(v, "sweep.obstacles.keep_out", Param::Radius)?,
            None => 0.0,
        },
        task: task.map(|(_, t)| t).unwrap_or_default(),
    })
}
