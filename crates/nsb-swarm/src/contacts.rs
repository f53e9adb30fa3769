//! Collisions, counted and never hidden: pairs whose discs overlap
//! (distance between centres < sum of radii), at every state of a run.

use rayon::prelude::*;

use crate::CHUNK;
use crate::grid::Grid;
use crate::neighbours::Neighbours;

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

/// What one chunk of the index sees of its pairs.
#[derive(Clone, Default)]
struct Tally {
    pairs: usize,
    closest: Option<(f64, f64, usize, usize)>,
    /// Robots in contact (rare: allocates only then).
    touching: Vec<u32>,
}

/// The geometry the count reads.
pub(crate) struct Bodies<'a> {
    /// The centres of the robots' discs.
    pub centres: &'a [[f64; 2]],
    pub radii: &'a [f64],
    /// The index of the robots present, over the controlled points, with
    /// cells at least `2 (largest_radius + offset) + reach` wide (see
    /// [`Grid::collect_pairs`]).
    pub grid: &'a Grid,
    /// The search radius beyond the two radii.
    pub reach: f64,
    /// The pairs of points closer than this (below `0.999` cell) become
    /// each other's neighbours: at least as far as two indexed points may
    /// be apart for their discs to come within `reach`, so every pair in
    /// reach is a link.
    pub link_within: f64,
}

impl Contacts {
    /// Adds the state `step` of `bodies`; `touched[i]` records robot i's contacts.
    /// With `parallel`, robots are counted in chunks on rayon's threads.
    /// The same sweep of the grid gives `links` every robot's neighbours.
    pub(crate) fn record(
        &mut self,
        step: usize,
        bodies: &Bodies<'_>,
        touched: &mut [bool],
        links: &mut Neighbours,
        parallel: bool,
    ) {
        let n = bodies.grid.len();
        // Chunk c's pairs into `links` (the pairs within
        // `Bodies::link_within`), its contacts into the tally: every link
        // is tested, as that test is exact and every pair in reach is a
        // link (see `Bodies::link_within`): a filter on the points'
        // distance first would be a branch as likely taken as not.
        let count = |c: usize, links: &mut Vec<(u32, u32)>| {
            let mut tally = Tally::default();
            let from = links.len();
            bodies.grid.collect_pairs(
                c * CHUNK..((c + 1) * CHUNK).min(n),
                bodies.link_within,
                links,
            );
            for &(i, j) in &links[from..] {
                bodies.tally(i as usize, j as usize, &mut tally);
            }
            tally
        };
        // Fixed order, exact operations (integer sums, a total order for the
        // minimum): the same total from chunks counted apart or in one loop.
        let add = |mut total: Tally, t: Tally| {
            total.pairs += t.pairs;
            total.closest = nearer(total.closest, t.closest);
            total.touching.extend(t.touching);
            total
        };
        let chunks = n.div_ceil(CHUNK);
        let mut total = Tally::default();
        if parallel {
            let tallies: Vec<(Tally, Vec<(u32, u32)>)> = (0..chunks)
                .into_par_iter()
                .map(|c| {
                    let mut pairs = Vec::new();
                    (count(c, &mut pairs), pairs)
                })
                .collect();
            let pairs = links.pairs();
            pairs.clear();
            for (t, p) in tallies {
                pairs.extend(p);
                total = add(total, t);
            }
        } else {
            let pairs = links.pairs();
            pairs.clear();
            for c in 0..chunks {
                total = add(total, count(c, pairs));
            }
        }
        links.rebuild(touched.len());
        self.pairs_now = total.pairs;
        self.pair_steps += total.pairs;
        self.most_pairs = self.most_pairs.max(total.pairs);
        for i in total.touching {
            let flag = &mut touched[i as usize];
            self.robots_touched += usize::from(!*flag);
            *flag = true;
        }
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
    /// Adds the pair `{a, b}` to `tally` if their discs are within `reach`.
    #[inline]
    fn tally(&self, a: usize, b: usize, tally: &mut Tally) {
        let (i, j) = (a.min(b), a.max(b));
        let (p, q) = (self.centres[i], self.centres[j]);
        let d2 = (p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2);
        let within = self.radii[i] + self.radii[j] + self.reach;
        if d2 >= within * within {
            return;
        }
        let distance = d2.sqrt();
        // Each robot's own test, in its own order of the two radii (the
        // last bit of a gap of 0 can depend on it).
        let gap = distance - self.radii[i] - self.radii[j];
        if gap < 0.0 {
            tally.pairs += 1;
            tally.touching.push(i as u32);
        }
        if distance - self.radii[j] - self.radii[i] < 0.0 {
            tally.touching.push(j as u32);
        }
        if gap < self.reach {
            tally.closest = nearer(tally.closest, Some((gap, distance, i, j)));
        }
    }
}
