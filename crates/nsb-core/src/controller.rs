//! The stepping controller: prioritised tasks, one scheme, one command per step.

use heapless::Vec;
use nalgebra::SVector;

use crate::coordination::{Scheme, Tuning, nsb};
use crate::error::{Error, Param};
use crate::limits::{check, in_range};
use crate::linalg::{saturate, saturate_robots, saturate_unpredictable};
use crate::real::Real;
use crate::task::{Context, Task, TaskOutput};

/// A task in the controller, with its scheme settings and its latest output.
#[derive(Clone, Debug)]
pub struct Slot<T: Real, K, const N: usize> {
    /// The task itself; mutable so that obstacles and goals can be moved.
    pub task: K,
    tuning: Tuning<T>,
    output: TaskOutput<T, N>,
}

impl<T: Real, K, const N: usize> Slot<T, K, N> {
    /// The MSC weight and LCS dead-band of this task.
    pub fn tuning(&self) -> &Tuning<T> {
        &self.tuning
    }

    /// What the task contributed at the latest step: its own velocity (eq. 6),
    /// its activation level, its Jacobian and what it measured (σ, θ, rng).
    pub fn output(&self) -> &TaskOutput<T, N> {
        &self.output
    }
}

/// A behaviour-based controller over at most `CAP` tasks of type `K` in an
/// `N`-dimensional configuration space, with no heap allocation.
///
/// Tasks are pushed in priority order, highest first. Each [`Controller::step`]
/// evaluates them from the lowest priority up, so every task sees the velocity
/// the tasks below it propose (the reference of the geometric activation
/// rule, eq. 17), then combines them by the [`Scheme`].
///
/// # Example: the paper's NSB controller (section IV)
/// ```
/// use nsb_core::prelude::*;
/// use nsb_core::nalgebra::Vector2;
///
/// let mut c = Controller::<f64, Builtin<f64, 2>, 2, 2>::new(Scheme::Nsb)
///     .with_speed_limit(5.0).unwrap();
/// c.push(Obstacle::point(Vector2::new(20.0, -5.0), 8.0, 10.0).unwrap()
///     .with_gain(10.0).unwrap().into()).unwrap();
/// c.push(Goal::new(Vector2::new(40.0, -3.0), 1.0).unwrap()
///     .with_max_speed(5.0).unwrap().into()).unwrap();
///
/// let v = c.step(&Vector2::new(0.0, 0.0));
/// assert!((v.norm() - 5.0).abs() < 1e-12);        // far away: straight to the goal
/// assert!(!c.slots()[0].output().is_active());    // avoidance off
/// ```
#[derive(Debug)]
pub struct Controller<T: Real, K, const N: usize, const CAP: usize> {
    scheme: Scheme,
    slots: Vec<Slot<T, K, N>, CAP>,
    speed_limit: Option<T>,
    robot_speed_limit: Option<T>,
    previous: SVector<T, N>,
    /// Inside [`Controller::step_each`]: the step then saturates without a
    /// branch (`linalg::saturate_unpredictable`, the same bits).
    batch: bool,
}

impl<T: Real, K: Clone, const N: usize, const CAP: usize> Clone for Controller<T, K, N, CAP> {
    fn clone(&self) -> Self {
        Self {
            scheme: self.scheme,
            slots: self.slots.clone(),
            speed_limit: self.speed_limit,
            robot_speed_limit: self.robot_speed_limit,
            previous: self.previous,
            batch: false,
        }
    }

    /// Makes `self` a copy of `source` by copying only the tasks in use.
    ///
    /// A controller is `CAP` slots wide whatever it holds, so `clone()` moves
    /// the whole storage (23 KB for 64 planar tasks); resetting a scratch
    /// controller to a template once per robot in a batch (`step_many`) with
    /// `clone_from` costs what its few tasks cost instead.
    ///
    /// # Example
    /// ```
    /// use nsb_core::{paper, Scheme};
    /// use nsb_core::nalgebra::Vector2;
    /// let template = paper::controller::<f64>(Scheme::Nsb);
    /// let mut scratch = template.clone();
    /// for p in [Vector2::new(0.0, 0.0), Vector2::new(13.2, -1.0)] {
    ///     scratch.clone_from(&template); // every robot starts from the template's state
    ///     assert_eq!(scratch.step(&p), template.clone().step(&p));
    /// }
    /// ```
    fn clone_from(&mut self, source: &Self) {
        self.scheme = source.scheme;
        self.speed_limit = source.speed_limit;
        self.robot_speed_limit = source.robot_speed_limit;
        self.previous = source.previous;
        self.slots.truncate(source.slots.len());
        let kept = self.slots.len();
        for (slot, from) in self.slots.iter_mut().zip(&source.slots) {
            slot.clone_from(from);
        }
        for from in &source.slots[kept..] {
            // Cannot fail: both controllers have the same capacity `CAP`.
            let _ = self.slots.push(from.clone());
        }
    }
}

impl<T: Real, K: Task<T, N>, const N: usize, const CAP: usize> Controller<T, K, N, CAP> {
    /// An empty controller; with no tasks it commands zero velocity.
    pub fn new(scheme: Scheme) -> Self {
        Self {
            scheme,
            slots: Vec::new(),
            speed_limit: None,
            robot_speed_limit: None,
            previous: SVector::zeros(),
            batch: false,
        }
    }

    /// Saturates the commanded velocity's norm at `limit`.
    pub fn with_speed_limit(mut self, limit: T) -> Result<Self, Error> {
        self.speed_limit = Some(check(limit, Param::SpeedLimit)?);
        Ok(self)
    }

    /// Adds a task below all current ones, with default [`Tuning`].
    pub fn push(&mut self, task: K) -> Result<(), Error> {
        self.push_tuned(task, Tuning::default())
    }

    /// Adds a task below all current ones, with its MSC weight and LCS dead-band.
    pub fn push_tuned(&mut self, task: K, tuning: Tuning<T>) -> Result<(), Error> {
        self.slots
            .push(Slot {
                task,
                tuning,
                output: TaskOutput::inactive(),
            })
            .map_err(|_| Error::CapacityExceeded { capacity: CAP })
    }

    /// Inserts a task at priority `index` (0 is the highest; an index past the
    /// end appends), with default [`Tuning`]; the tasks from `index` on move
    /// one place down, each with its own state. Between steps, this adds a
    /// task (a neighbour that came close) without rebuilding the controller.
    ///
    /// # Example
    /// ```
    /// use nsb_core::prelude::*;
    /// use nsb_core::nalgebra::Vector2;
    /// let mut c = Controller::<f64, Builtin<f64, 2>, 2, 3>::new(Scheme::Nsb);
    /// c.push(Goal::new(Vector2::new(5.0, 0.0), 1.0).unwrap().into()).unwrap();
    /// let o = Obstacle::point(Vector2::new(2.0, 0.0), 0.5, 1.0).unwrap();
    /// c.insert(0, o.into()).unwrap();
    /// assert!(matches!(c.slots()[0].task, Builtin::Obstacle(_)));
    /// assert!(matches!(c.remove(0), Some(Builtin::Obstacle(_))));
    /// assert_eq!(c.slots().len(), 1);
    /// ```
    pub fn insert(&mut self, index: usize, task: K) -> Result<(), Error> {
        let index = index.min(self.slots.len());
        self.slots
            .insert(
                index,
                Slot {
                    task,
                    tuning: Tuning::default(),
                    output: TaskOutput::inactive(),
                },
            )
            .map_err(|_| Error::CapacityExceeded { capacity: CAP })
    }

    /// Removes the task at priority `index` and returns it (`None` past the
    /// end); the tasks below move one place up, each with its own state.
    pub fn remove(&mut self, index: usize) -> Option<K> {
        (index < self.slots.len()).then(|| self.slots.remove(index).task)
    }

    /// The scheme in use.
    pub fn scheme(&self) -> Scheme {
        self.scheme
    }

    /// Switches scheme; the tasks and their state are kept.
    pub fn set_scheme(&mut self, scheme: Scheme) {
        self.scheme = scheme;
    }

    /// The speed limit, if any.
    pub fn speed_limit(&self) -> Option<T> {
        self.speed_limit
    }

    /// Limits every robot of a team (`N = 2n`, see [`crate::task::team`]) to
    /// `limit` by scaling the *whole* command, `v ← v · min(1, limit / maxᵢ ‖vᵢ‖)`,
    /// rather than clipping robots one by one: a common scale keeps the
    /// command's direction, so every task keeps the share of it that the
    /// priorities gave it (clipping one robot alone would, e.g., move the
    /// barycenter or break a keep-apart). Applied after
    /// [`with_speed_limit`](Controller::with_speed_limit) if both are set.
    ///
    /// # Example
    /// ```
    /// use nsb_core::prelude::*;
    /// use nsb_core::task::team::{Barycenter, Team};
    /// use nsb_core::nalgebra::{Vector2, Vector4};
    /// let mut c = Controller::<f64, Team<f64, 4>, 4, 1>::new(Scheme::Nsb)
    ///     .with_robot_speed_limit(1.0).unwrap();
    /// c.push(Barycenter::new(Vector2::new(10.0, 0.0), 1.0).unwrap().into()).unwrap();
    /// let v = c.step(&Vector4::zeros());
    /// assert!((v - Vector4::new(1.0, 0.0, 1.0, 0.0)).norm() < 1e-12);
    /// ```
    pub fn with_robot_speed_limit(mut self, limit: T) -> Result<Self, Error> {
        crate::task::team::robots::<N>()?;
        self.robot_speed_limit = Some(check(limit, Param::SpeedLimit)?);
        Ok(self)
    }

    /// The per-robot speed limit of a team, if any.
    pub fn robot_speed_limit(&self) -> Option<T> {
        self.robot_speed_limit
    }

    /// The tasks in priority order (highest first), with their latest outputs.
    pub fn slots(&self) -> &[Slot<T, K, N>] {
        &self.slots
    }

    /// Mutable access to the tasks, e.g. to move an obstacle between steps.
    pub fn slots_mut(&mut self) -> &mut [Slot<T, K, N>] {
        &mut self.slots
    }

    /// The velocity commanded at the latest step.
    pub fn last_command(&self) -> SVector<T, N> {
        self.previous
    }

    /// The first task of full rank (see [`Task::is_full_rank`]) that has
    /// tasks below it, with how many: under NSB those tasks are silently
    /// ignored (the full-rank task's null space is `{0}`), which is almost
    /// always a mistake in the priority order. Front ends warn about it.
    ///
    /// # Example
    /// ```
    /// use nsb_core::prelude::*;
    /// use nsb_core::nalgebra::Vector2;
    /// let mut c = Controller::<f64, Builtin<f64, 2>, 2, 2>::new(Scheme::Nsb);
    /// c.push(Goal::new(Vector2::new(40.0, -3.0), 1.0)?.into())?;
    /// c.push(Obstacle::point(Vector2::new(20.0, -5.0), 8.0, 10.0)?.into())?;
    /// assert_eq!(c.shadowed(), Some((0, 1))); // the goal hides the obstacle
    /// # Ok::<(), nsb_core::Error>(())
    /// ```
    pub fn shadowed(&self) -> Option<(usize, usize)> {
        let last = self.slots.len().checked_sub(1)?;
        self.slots[..last]
            .iter()
            .position(|s| s.task.is_full_rank())
            .map(|i| (i, last - i))
    }

    /// Where the highest-priority goal task is now (see [`Task::goal`]), if any.
    pub fn goal(&self) -> Option<SVector<T, N>> {
        self.slots.iter().find_map(|s| s.task.goal())
    }

    /// Whether a step's command depends only on `p` and the tasks'
    /// parameters, not on earlier steps: every task is
    /// [memoryless](Task::is_memoryless). Then stepping the controller at many
    /// points in a row gives each point the command it would get alone.
    ///
    /// # Example
    /// ```
    /// use nsb_core::{paper, Scheme};
    /// use nsb_core::activation::Rule;
    /// assert!(paper::controller::<f64>(Scheme::Nsb).is_memoryless());
    /// let h = paper::controller_with::<f64>(Scheme::Nsb, Rule::hysteresis(0.1).unwrap());
    /// assert!(!h.is_memoryless());
    /// ```
    pub fn is_memoryless(&self) -> bool {
        self.slots.iter().all(|s| s.task.is_memoryless())
    }

    /// Forgets the previous command and every task's state (hysteresis memory).
    pub fn reset(&mut self) {
        self.previous = SVector::zeros();
        for s in &mut self.slots {
            s.task.reset();
            s.output = TaskOutput::inactive();
        }
    }

    /// Lets every task advance its own motion by `dt` (moving obstacles and goals).
    pub fn advance(&mut self, dt: T) {
        for s in &mut self.slots {
            s.task.advance(dt);
        }
    }

    /// One control step at configuration `p`: the commanded velocity.
    ///
    /// Each task's contribution is then in [`Controller::slots`]. A
    /// configuration with an entry that is NaN, infinite or beyond
    /// [`MAX_MAGNITUDE`](crate::limits::MAX_MAGNITUDE) is refused: the command
    /// is zero and every task's output is reset to inactive (no task is
    /// evaluated, so no stale or non-finite output remains). A combined
    /// command that is not finite (a task of your own returned NaN or
    /// overflowed) is replaced by zero as well; the offending output stays
    /// visible in the slots.
    pub fn step(&mut self, p: &SVector<T, N>) -> SVector<T, N> {
        if !in_range(p) {
            for s in &mut self.slots {
                s.output = TaskOutput::inactive();
            }
            self.previous = SVector::zeros();
            return self.previous;
        }
        let scheme = self.scheme;
        // `lower` is a local, not a field of one context the tasks read by
        // address: each task gets its own copy, and the combination's chain
        // stays in registers instead of a store and reload per level.
        let mut lower = SVector::zeros();
        for slot in self.slots.iter_mut().rev() {
            let ctx = Context {
                position: *p,
                lower,
                previous: self.previous,
            };
            slot.output = slot.task.evaluate(&ctx);
            lower = scheme.combine(&slot.output, &slot.tuning, lower);
        }
        let v = match scheme {
            Scheme::NsbStrict => nsb::strict(self.slots.iter().map(|s| &s.output)),
            _ => lower,
        };
        let v = match self.speed_limit {
            // A batch's rows are scattered: whether a row is over the limit
            // is a coin toss for the branch predictor.
            Some(limit) if self.batch => saturate_unpredictable(v, limit),
            Some(limit) => saturate(v, limit),
            None => v,
        };
        let v = match self.robot_speed_limit {
            Some(limit) => saturate_robots(v, limit),
            None => v,
        };
        // A task whose output overflowed or was NaN (a user task's bug, an absurd
        // gain) must not reach the motors: such a command is replaced by zero.
        // `x − x` is +0 for every finite x and NaN for ±∞ and NaN: the test
        // `is_finite` makes, as one vector subtraction and comparison.
        #[allow(clippy::eq_op)]
        let finite = (v - v).iter().all(|d| *d == T::zero());
        // A branch, not a select (`if finite { v } else { 0 }`): the command
        // then need not wait for the test's mask, the last link of the step's
        // dependency chain (NSB inside the zone, f64: ~3 % faster).
        if !finite {
            cold_path();
            self.previous = SVector::zeros();
            return self.previous;
        }
        self.previous = v;
        v
    }

    /// Steps the controller at each of `points` in turn and hands each
    /// command to `sink`: the same commands bit for bit, and the same state
    /// afterwards, as a loop of [`Controller::step`] over the points.
    ///
    /// Faster than that loop for points scattered over a scene (a velocity
    /// field of a [memoryless](Controller::is_memoryless) controller): the
    /// speed limit is then applied without a branch on whether the command
    /// is over it, a branch such points make the processor mispredict.
    ///
    /// # Example
    /// ```
    /// use nsb_core::{paper, Scheme};
    /// use nsb_core::nalgebra::Vector2;
    /// let mut c = paper::controller::<f64>(Scheme::Nsb);
    /// let points = [Vector2::new(0.0, 0.0), Vector2::new(13.21289, -0.99097)];
    /// let mut commands = Vec::new();
    /// c.step_each(points, |v| commands.push(v));
    /// let mut each = paper::controller::<f64>(Scheme::Nsb);
    /// assert_eq!(commands, points.map(|p| each.step(&p)));
    /// assert_eq!(c.last_command(), each.last_command());
    /// ```
    pub fn step_each(
        &mut self,
        points: impl IntoIterator<Item = SVector<T, N>>,
        mut sink: impl FnMut(SVector<T, N>),
    ) {
        // A flag the step reads, not a second copy of its body for the batch:
        // with two callers LLVM outlined the tasks (the batch ran 10 % slower),
        // and forcing them inline cost the single step 4 %.
        self.batch = true;
        for p in points {
            sink(self.step(&p));
        }
        self.batch = false;
    }
}

/// Marks the branch that calls it as rarely taken (`core::hint::cold_path`
/// is stable only from Rust 1.95, after this crate's MSRV).
#[cold]
#[inline(always)]
fn cold_path() {}

#[cfg(test)]
mod tests {
    use nalgebra::Vector2;

    use crate::activation::Rule;
    use crate::coordination::Scheme;
    use crate::paper;
    use crate::task::{Builtin, Goal};

    use super::Controller;

    #[test]
    fn clone_from_gives_what_clone_gives_whatever_the_scratch_held() {
        // A template with state: hysteresis memory and a previous command.
        let mut template =
            paper::controller_with::<f64>(Scheme::Nsb, Rule::hysteresis(0.5).unwrap());
        template.step(&Vector2::new(13.21289, -0.99097));
        assert!(template.slots()[0].output().is_active());
        // A scratch with another scheme, fewer tasks and no speed limit.
        let mut scratch = Controller::<f64, Builtin<f64, 2>, 2, 2>::new(Scheme::Lcs);
        scratch
            .push(Goal::new(Vector2::new(1.0, 1.0), 2.0).unwrap().into())
            .unwrap();
        let p = Vector2::new(13.4, -1.2);
        for _ in 0..2 {
            scratch.clone_from(&template);
            let mut fresh = template.clone();
            assert_eq!(scratch.step(&p), fresh.step(&p));
            assert_eq!(scratch.slots().len(), 2);
            for (a, b) in scratch.slots().iter().zip(fresh.slots()) {
                assert_eq!(a.output(), b.output());
                assert_eq!(a.task, b.task);
            }
        }
        // And down to fewer tasks again.
        let mut one = Controller::<f64, Builtin<f64, 2>, 2, 2>::new(Scheme::Msc);
        one.push(Goal::new(Vector2::new(1.0, 1.0), 2.0).unwrap().into())
            .unwrap();
        scratch.clone_from(&one);
        assert_eq!(scratch.slots().len(), 1);
        assert_eq!(scratch.scheme(), Scheme::Msc);
        assert_eq!(scratch.speed_limit(), None);
        assert_eq!(scratch.step(&p), one.step(&p));
    }

    /// `step_each` is a loop of `step`: the same commands bit for bit, and
    /// the same slots and last command afterwards, with and without memory,
    /// in every scheme, over points in and out of the zone and over the speed
    /// limit, and with a refused point (out of range) inside the batch.
    #[test]
    fn step_each_is_a_loop_of_step() {
        use crate::task::Obstacle;
        let points: [Vector2<f64>; 7] = [
            Vector2::new(13.21289, -0.99097),
            Vector2::new(0.0, 0.0),
            Vector2::new(39.0, -2.5),
            Vector2::new(f64::NAN, 1.0),
            Vector2::new(13.3, -0.65),
            Vector2::new(26.0, -3.0),
            Vector2::new(13.5, -0.35),
        ];
        for scheme in Scheme::ALL {
            for rule in [Rule::Geometric, Rule::hysteresis(0.5).unwrap()] {
                let mut template = Controller::<f64, Builtin<f64, 2>, 2, 2>::new(scheme)
                    .with_speed_limit(5.0)
                    .unwrap();
                let o = Obstacle::point(Vector2::new(20.0, -5.0), 8.0, 10.0).unwrap();
                template
                    .push(o.with_gain(10.0).unwrap().with_rule(rule).into())
                    .unwrap();
                let goal = Goal::new(Vector2::new(40.0, -3.0), 1.0).unwrap();
                template.push(goal.into()).unwrap();
                let mut looped = template.clone();
                let expected: Vec<_> = points.iter().map(|p| looped.step(p)).collect();
                let mut batch = template.clone();
                let mut got = Vec::new();
                batch.step_each(points, |v| got.push(v));
                let bits = |v: &[Vector2<f64>]| -> Vec<u64> {
                    v.iter()
                        .flat_map(|x| x.iter().map(|c| c.to_bits()))
                        .collect()
                };
                assert_eq!(bits(&got), bits(&expected), "{scheme} {rule:?}");
                assert_eq!(batch.last_command(), looped.last_command());
                for (a, b) in batch.slots().iter().zip(looped.slots()) {
                    assert_eq!(a.output(), b.output(), "{scheme} {rule:?}");
                    assert_eq!(a.task, b.task, "{scheme} {rule:?}");
                }
            }
        }
        // An empty batch changes nothing.
        let mut c = paper::controller::<f64>(Scheme::Nsb);
        c.step(&points[0]);
        let before = c.last_command();
        c.step_each([], |_| unreachable!());
        assert_eq!(c.last_command(), before);
    }

    #[test]
    fn a_memoryless_controller_gives_each_point_its_own_command() {
        use crate::activation::ReferenceVelocity;
        use crate::task::{Escape, Obstacle};
        // Points along the paper's path, in and out of the forbidden zone, so
        // that any memory (hysteresis, escape side, previous command) would show.
        let points: [Vector2<f64>; 8] = [
            Vector2::new(13.21289, -0.99097),
            Vector2::new(13.3, -0.65),
            Vector2::new(14.0, 0.5),
            Vector2::new(0.0, 0.0),
            Vector2::new(13.25, -0.75),
            Vector2::new(19.0, 3.01),
            Vector2::new(13.5, -0.35),
            Vector2::new(21.0, 2.999),
        ];
        let rules = [
            Rule::Always,
            Rule::Inside,
            Rule::Geometric,
            Rule::hysteresis(0.5).unwrap(),
            Rule::smooth(0.5).unwrap(),
        ];
        let mut memoryful_differs = false;
        for scheme in Scheme::ALL {
            for rule in rules {
                for reference in [
                    ReferenceVelocity::LowerPriority,
                    ReferenceVelocity::Previous,
                ] {
                    for escape in [Escape::None, Escape::tangential(2.0).unwrap()] {
                        let mut template = Controller::<f64, Builtin<f64, 2>, 2, 2>::new(scheme)
                            .with_speed_limit(5.0)
                            .unwrap();
                        let o = Obstacle::point(Vector2::new(20.0, -5.0), 8.0, 10.0).unwrap();
                        let o = o.with_gain(10.0).unwrap().with_rule(rule);
                        template
                            .push(o.with_reference(reference).with_escape(escape).into())
                            .unwrap();
                        let goal = Goal::new(Vector2::new(40.0, -3.0), 1.0).unwrap();
                        template.push(goal.into()).unwrap();
                        let mut running = template.clone();
                        let same = points
                            .iter()
                            .all(|p| running.step(p) == template.clone().step(p));
                        if template.is_memoryless() {
                            assert!(same, "{scheme} {rule:?} {reference:?} {escape:?}");
                        } else {
                            memoryful_differs |= !same;
                        }
                    }
                }
            }
        }
        // The flag is not vacuous: some controller it calls memoryful does remember.
        assert!(memoryful_differs);
    }
}
