//! What a robot's step leaves for the swarm, and its publishing into the
//! flat arrays that every robot reads at the next step.
//!
//! Publishing is chunk by chunk ([`CHUNK`] robots, as the steps are), on
//! rayon's threads when the swarm steps on them: each chunk's robots were
//! just stepped by one thread, which has what they left in its caches,
//! and the arrays it writes are what the robots it steps next read. On one
//! thread (the published arrays written by the thread that reads them) the
//! same chunks run in a loop. Every write is a copy of one robot's own
//! state, and the two flags returned are ORs: the same bits either way.

use nsb_core::sim::Outcome;
use rayon::prelude::*;

use crate::CHUNK;
use crate::agent::{Agent, Recipe, same};

/// What a robot's step leaves for the swarm to publish, written by the step
/// itself while the robot's state is still in cache.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Moved {
    pub position: [f64; 2],
    pub centre: [f64; 2],
    pub velocity: [f64; 2],
    pub outcome: Outcome,
}

impl Moved {
    pub(crate) fn of(a: &Agent) -> Self {
        Self {
            position: a.body.position().into(),
            centre: a.body.centre().into(),
            velocity: a.velocity.into(),
            outcome: a.outcome,
        }
    }
}

/// The published arrays of a run of robots, and what their steps left.
pub(crate) struct Published<'a> {
    pub moved: &'a [Moved],
    pub positions: &'a mut [[f64; 2]],
    pub centres: &'a mut [[f64; 2]],
    pub velocities: &'a mut [[f64; 2]],
    pub present: &'a mut [bool],
    pub running: &'a mut [bool],
    pub outcomes: &'a mut [Outcome],
    /// Which robots' published state this publishing changes (see
    /// `World::still`), written if tracked.
    pub changed: &'a mut [bool],
}

impl Published<'_> {
    /// Every robot's published state from what its latest step left;
    /// whether one arrived and whether one is parked.
    pub(crate) fn publish_all(
        self,
        parallel: bool,
        tracked: bool,
        recipe: &Recipe,
    ) -> (bool, bool) {
        if parallel {
            rayon::iter::split(self, Published::halve)
                .map(|run| run.publish(tracked, recipe))
                .reduce(|| (false, false), |a, b| (a.0 | b.0, a.1 | b.1))
        } else {
            self.publish(tracked, recipe)
        }
    }

    /// Two runs at a chunk boundary near the middle, if longer than a chunk.
    fn halve(self) -> (Self, Option<Self>) {
        let n = self.moved.len();
        if n <= CHUNK {
            return (self, None);
        }
        let mid = (n / 2).next_multiple_of(CHUNK).min(n - 1);
        let (moved, moved_) = self.moved.split_at(mid);
        let (positions, positions_) = self.positions.split_at_mut(mid);
        let (centres, centres_) = self.centres.split_at_mut(mid);
        let (velocities, velocities_) = self.velocities.split_at_mut(mid);
        let (present, present_) = self.present.split_at_mut(mid);
        let (running, running_) = self.running.split_at_mut(mid);
        let (outcomes, outcomes_) = self.outcomes.split_at_mut(mid);
        let (changed, changed_) = self.changed.split_at_mut(mid);
        let first = Published {
            moved,
            positions,
            centres,
            velocities,
            present,
            running,
            outcomes,
            changed,
        };
        let second = Published {
            moved: moved_,
            positions: positions_,
            centres: centres_,
            velocities: velocities_,
            present: present_,
            running: running_,
            outcomes: outcomes_,
            changed: changed_,
        };
        (first, Some(second))
    }

    /// This run's robots published; whether one arrived, whether one is parked.
    fn publish(self, tracked: bool, recipe: &Recipe) -> (bool, bool) {
        if tracked {
            // Before the published state is overwritten: what a robot reads
            // of each other (see `World::still`).
            let published = self
                .positions
                .iter()
                .zip(self.velocities.iter())
                .zip(self.outcomes.iter());
            for ((m, ((position, velocity), outcome)), changed) in self
                .moved
                .iter()
                .zip(published)
                .zip(self.changed.iter_mut())
            {
                *changed = if m.outcome == Outcome::Diverged {
                    // Its point stays published, its velocity is zeroed.
                    *outcome != Outcome::Diverged
                } else {
                    m.outcome != *outcome
                        || !same(m.position, *position)
                        || !same(m.velocity, *velocity)
                };
            }
        }
        // One walk over all the arrays together (no index to check).
        let published = self
            .positions
            .iter_mut()
            .zip(self.centres.iter_mut())
            .zip(self.velocities.iter_mut())
            .zip(self.present.iter_mut().zip(self.running.iter_mut()))
            .zip(self.outcomes.iter_mut());
        let (mut arrived, mut parked) = (false, false);
        for (m, ((((position, centre), velocity), (present, running)), outcome)) in
            self.moved.iter().zip(published)
        {
            if m.outcome == Outcome::Diverged {
                // Its last finite state stays published; it is no obstacle any more.
                *present = false;
                *velocity = [0.0; 2];
            } else {
                // Indexed again: a host's `command` may set a diverged
                // robot running from a sensed state, and it must see (and
                // be seen by) its neighbours.
                *present = true;
                *position = m.position;
                *centre = m.centre;
                *velocity = m.velocity;
            }
            arrived |= m.outcome == Outcome::Reached && *outcome != Outcome::Reached;
            parked |= m.outcome == Outcome::Reached;
            *outcome = m.outcome;
            *running = recipe.steps(m.outcome);
        }
        (arrived, parked)
    }
}
