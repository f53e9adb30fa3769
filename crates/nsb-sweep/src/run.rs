//! Running a sweep: every (world × grid point × scheme), worlds in parallel
//! with rayon, rows in run-index order, so the rows are the same bits for
//! any thread count and any order in which runs finish.

use std::ops::Range;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};

use nsb_core::Scheme;
use nsb_scenario::robot::PlanarRobot;
use nsb_scenario::scenario::{Scenario, ScenarioError};
use nsb_scenario::summary::RunSummary;
use rayon::prelude::*;

use crate::reuse::{self, PlanarSimulation, Prototypes};
use crate::spec::SweepSpec;
use crate::world::World;

/// Each sweep thread's stack: 16 MiB, eight times rayon's default.
const STACK_BYTES: usize = 16 << 20;

/// One run's row: where it sits in the sweep and the single-run summary
/// (`nsb run --format json`'s fields), plus the activation switches.
#[derive(Clone, Debug, PartialEq)]
pub struct RunRow {
    /// The run's index: `(world · points + point) · schemes + scheme`.
    pub run: u64,
    /// The world index `k`.
    pub world: usize,
    /// The grid point index (the first axis varies slowest).
    pub point: usize,
    /// The scheme.
    pub scheme: Scheme,
    /// How many obstacles the world's scenario has (drawn and base).
    pub obstacles: usize,
    /// How many refused draws preceded the world's.
    pub redraws: usize,
    /// The run's summary, exactly as `nsb run` gives it for the exported world.
    pub summary: RunSummary,
    /// How many times any obstacle task switched on or off (summed over
    /// obstacles): fig. 10's chattering.
    pub switches: usize,
}

impl RunRow {
    /// The smallest clearance to any obstacle, `None` without obstacles.
    pub fn min_clearance(&self) -> Option<f64> {
        self.summary.min_clearance.iter().copied().reduce(f64::min)
    }
}

/// Stopping a sweep from another thread, and how far it got.
#[derive(Debug, Default)]
pub struct Control {
    cancel: AtomicBool,
    done: AtomicU64,
}

impl Control {
    /// A control that has not been cancelled.
    pub fn new() -> Self {
        Self::default()
    }

    /// Asks the sweep to stop: worlds not begun are skipped, worlds under
    /// way finish, so every world in the results is complete.
    pub fn cancel(&self) {
        self.cancel.store(true, Ordering::Relaxed);
    }

    /// Whether [`Control::cancel`] was called.
    pub fn cancelled(&self) -> bool {
        self.cancel.load(Ordering::Relaxed)
    }

    /// Runs finished so far.
    pub fn done(&self) -> u64 {
        self.done.load(Ordering::Relaxed)
    }
}

/// What a sweep (or a chunk of its worlds) produced.
#[derive(Clone, Debug, PartialEq)]
pub struct Results {
    /// The rows, by run index.
    pub rows: Vec<RunRow>,
    /// The worlds whose runs are all in `rows`, in order.
    pub worlds: Vec<usize>,
    /// Whether every world asked for ran (false after [`Control::cancel`]).
    pub complete: bool,
}

/// Runs `scenario` under `scheme` without recording it: the summary and the
/// activation switches.
///
/// # Example
/// ```
/// use nsb_scenario::{scenario::Scenario, trace::simulate};
/// use nsb_core::Scheme;
/// let s = Scenario::from_path("../../scenarios/paper.toml".as_ref()).unwrap();
/// let (summary, switches) = nsb_sweep::run_one(&s, Scheme::Lcs);
/// let trace = simulate(&s, Scheme::Lcs);
/// assert_eq!(summary, trace.summary);
/// assert_eq!(switches, trace.activation_switches(0));
/// ```
pub fn run_one(scenario: &Scenario, scheme: Scheme) -> (RunSummary, usize) {
    let robot = PlanarRobot::for_scenario(scenario);
    let controller = scenario.controller(scheme);
    reuse::rearmed(&controller, robot, scenario.settings(), |sim| {
        run_on(scenario, scheme, sim)
    })
}

/// Runs `sim` (armed for `scenario` under `scheme`, or for another world
/// of the same shape: see `reuse`) to its end.
#[inline(always)]
fn run_on(scenario: &Scenario, scheme: Scheme, sim: &mut PlanarSimulation) -> (RunSummary, usize) {
    let slots: Vec<usize> = scenario.obstacles().iter().map(|o| o.task).collect();
    let mut on = vec![false; slots.len()];
    let mut switches = 0;
    let mut first = true;
    while sim.step().is_some() {
        let outputs = sim.controller().slots();
        for (was, &i) in on.iter_mut().zip(&slots) {
            let now = outputs[i].output().activation > 0.0;
            if !first && now != *was {
                switches += 1;
            }
            *was = now;
        }
        first = false;
    }
    (RunSummary::new(scenario, scheme, sim.summary()), switches)
}

impl SweepSpec {
    /// The index of run (world `k`, point `p`, scheme number `s`).
    pub fn run_index(&self, k: usize, p: usize, s: usize) -> u64 {
        let schemes = self.base.schemes().len() as u64;
        (k as u64 * self.points() as u64 + p as u64) * schemes + s as u64
    }

    /// Runs every world in `worlds` on `jobs` threads (`None`: all cores),
    /// counting runs in `control` and stopping when it is cancelled.
    ///
    /// Errors: a world that cannot be drawn or whose scenario is refused
    /// (the first such world in index order), or a thread pool that
    /// cannot be started.
    pub fn run(
        &self,
        worlds: Range<usize>,
        jobs: Option<usize>,
        control: &Control,
    ) -> Result<Results, ScenarioError> {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(jobs.unwrap_or(0))
            // Room for a run's simulation (~86 kB) on top of the split's frames
            // whatever the optimiser inlines (reserved, not committed, memory).
            .stack_size(STACK_BYTES)
            .build()
            .map_err(|e| self.sweep_error(format!("cannot start {jobs:?} threads: {e}")))?;
        let per_world: Vec<Option<Result<Vec<RunRow>, ScenarioError>>> = pool.install(|| {
            let prototypes = Prototypes::new(self);
            worlds
                .clone()
                .into_par_iter()
                .with_max_len(1)
                .map(|k| (!control.cancelled()).then(|| self.run_world(k, &prototypes, control)))
                .collect()
        });
        let mut results = Results {
            rows: Vec::new(),
            worlds: Vec::new(),
            complete: true,
        };
        for (k, r) in worlds.zip(per_world) {
            match r {
                Some(rows) => {
                    results.rows.extend(rows?);
                    results.worlds.push(k);
                }
                None => results.complete = false,
            }
        }
        Ok(results)
    }

    /// Every run of world `k`.
    // Never inlined: its locals (controllers of ~1 KiB tasks, ~86 kB in all)
    // would otherwise be part of every frame of rayon's recursive split, one
    // per level, and overflow a worker's 2 MiB stack (seen from the Python
    // wheel's LTO build at 80 worlds); here they are on the stack once.
    #[inline(never)]
    fn run_world(
        &self,
        k: usize,
        prototypes: &Prototypes,
        control: &Control,
    ) -> Result<Vec<RunRow>, ScenarioError> {
        let world = self.world(k)?;
        let mut rows = Vec::with_capacity(self.points() * self.base.schemes().len());
        for p in 0..self.points() {
            if let Some(prototype) = prototypes.for_world(self, &world, p)
                && let Some(placed) = reuse::place(self, &prototype.scenario, &world)
            {
                let proto = &prototype.scenario;
                let mut point = Vec::with_capacity(proto.schemes().len());
                for (s, (&scheme, built)) in proto
                    .schemes()
                    .iter()
                    .zip(&prototype.controllers)
                    .enumerate()
                {
                    let run = reuse::rearmed(built, placed.robot, proto.settings(), |sim| {
                        placed
                            .apply(sim.controller_mut())
                            .then(|| run_on(proto, scheme, sim))
                    });
                    let Some((summary, switches)) = run else {
                        break;
                    };
                    point.push(self.row(&world, p, s, scheme, summary, switches));
                }
                if point.len() == proto.schemes().len() {
                    control
                        .done
                        .fetch_add(point.len() as u64, Ordering::Relaxed);
                    rows.extend(point);
                    continue;
                }
            }
            let scenario: Scenario = self.scenario(&world, p).map_err(|e| {
                self.sweep_error(format!(
                    "world {k}, grid point {p}: {}: {} (`nsb sweep --export {k}` writes it)",
                    e.field(),
                    e.problem()
                ))
            })?;
            for (s, &scheme) in scenario.schemes().iter().enumerate() {
                let (summary, switches) = run_one(&scenario, scheme);
                rows.push(self.row(&world, p, s, scheme, summary, switches));
                control.done.fetch_add(1, Ordering::Relaxed);
            }
        }
        Ok(rows)
    }

    fn row(
        &self,
        world: &World,
        p: usize,
        s: usize,
        scheme: Scheme,
        summary: RunSummary,
        switches: usize,
    ) -> RunRow {
        RunRow {
            run: self.run_index(world.index, p, s),
            world: world.index,
            point: p,
            scheme,
            obstacles: summary.min_clearance.len(),
            redraws: world.redraws,
            summary,
            switches,
        }
    }
}
