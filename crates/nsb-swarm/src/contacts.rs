//! Collisions, counted and never hidden: pairs whose discs overlap
//! (distance between centres < sum of radii), at every state of a run.

use rayon::prelude::*;

use crate::CHUNK;
use crate::grid::Grid;

/// The closest two robots seen in a run (among pairs closer than the clearance `d`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Closest {
    /// Distance between their centres.
    pub distance: f64,
    /// `distance` minus the sum of their radii: negative is overlap.
    pub gap: f64,
    /// Their indices, the smaller first.
    pub robots: (usize, usize),
    /// The state at which it happened (0 is the start).
    pub step: usize,
}

/// Contact counts of a run so far.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Contacts {
    /// Pairs in contact at the latest state.
    pub pairs_now: usize,
    /// Pairs in contact summed over every state of the run (a pair touching
    /// for three steps counts three).
    pub pair_steps: usize,
    /// The most pairs in contact at one state.
    pub most_pairs: usize,
    /// Robots that have touched another at some state.
    pub robots_touched: usize,
    /// The smallest gap between two robots, if any pair came within reach.
    pub closest: Option<Closest>,
}

/// What one robot sees of the pairs it is the smaller index of.
#[derive(Clone, Copy, Default)]
struct Tally {
    pairs: usize,
    closest: Option<(f64, f64, usize, usize)>,
}

/// The geometry the count reads.
pub(crate) struct Bodies<'a> {
    /// Where the grid indexed each robot (the controlled points).
    pub positions: &'a [[f64; 2]],
    /// The centres of the robots' discs.
    pub centres: &'a [[f64; 2]],
    pub radii: &'a [f64],
    pub present: &'a [bool],
    pub grid: &'a Grid,
    /// How far a disc centre may lie from the indexed point, at most.
    pub offset: f64,
    /// The search radius beyond the two radii.
    pub reach: f64,
    pub largest_radius: f64,
}

impl Contacts {
    /// Adds the state `step` of `bodies`; `touched[i]` records robot i's contacts.
    /// With `parallel`, robots are counted in chunks on rayon's threads.
    pub(crate) fn record(
        &mut self,
        step: usize,
        bodies: &Bodies<'_>,
        touched: &mut [bool],
        parallel: bool,
    ) {
        let count = |(c, chunk): (usize, &mut [bool])| {
            let mut tally = Tally::default();
            for (o, flag) in chunk.iter_mut().enumerate() {
                let i = c * CHUNK + o;
                if bodies.present[i] {
                    *flag |= bodies.tally(i, &mut tally);
                }
            }
            tally
        };
        // Fixed order, exact operations (integer sums, a total order for the
        // minimum): the same total from chunks counted apart or in one loop.
        let add = |mut total: Tally, t: Tally| {
            total.pairs += t.pairs;
            total.closest = nearer(total.closest, t.closest);
            total
        };
        let total = if parallel {
            let tallies: Vec<Tally> = touched
                .par_chunks_mut(CHUNK)
                .enumerate()
                .map(count)
                .collect();
            tallies.into_iter().fold(Tally::default(), add)
        } else {
            touched
                .chunks_mut(CHUNK)
                .enumerate()
                .map(count)
                .fold(Tally::default(), add)
        };
        self.pairs_now = total.pairs;
        self.pair_steps += total.pairs;
        self.most_pairs = self.most_pairs.max(total.pairs);
        self.robots_touched = touched.iter().filter(|t| **t).count();
        if let Some((gap, distance, i, j)) = total.closest
            && self.closest.is_none_or(|c| gap < c.gap)
        {
            self.closest = Some(Closest {
                distance,
                gap,
                robots: (i, j),
                step,
            });
        }
    }
}

fn nearer(
    a: Option<(f64, f64, usize, usize)>,
    b: Option<(f64, f64, usize, usize)>,
) -> Option<(f64, f64, usize, usize)> {
    match (a, b) {
        (Some(x), Some(y)) => Some(if (y.0, y.2, y.3) < (x.0, x.2, x.3) {
            y
        } else {
            x
        }),
        (x, None) => x,
        (None, y) => y,
    }
}

impl Bodies<'_> {
    /// Adds robot i's pairs with larger indices to `tally`; whether i touches anyone.
    fn tally(&self, i: usize, tally: &mut Tally) -> bool {
        let mut touches = false;
        let a = self.centres[i];
        let r = self.radii[i] + self.largest_radius + 2.0 * self.offset + self.reach;
        self.grid.for_each_near(&self.positions[i], r, |j, _| {
            if j == i || !self.present[j] {
                return;
            }
            let b = self.centres[j];
            let d2 = (a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2);
            let within = self.radii[i] + self.radii[j] + self.reach;
            if d2 >= within * within {
                return;
            }
            let distance = d2.sqrt();
            let gap = distance - self.radii[i] - self.radii[j];
            if gap < 0.0 {
                touches = true;
                if j > i {
                    tally.pairs += 1;
                }
            }
            if j > i && gap < self.reach {
                tally.closest = nearer(tally.closest, Some((gap, distance, i, j)));
            }
        });
        touches
    }
}
