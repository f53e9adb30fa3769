//! The neighbour index: a spatial hash of uniform cells, O(robots) in memory.
//!
//! Cells are squares of a fixed side anchored at the origin, so where the
//! robots are does not matter, only how many there are: tiled copies of a
//! swarm 450 m apart cost per robot what one copy costs. Occupied cells are
//! hashed into a table of about `2n` buckets (Teschner et al.'s spatial
//! hashing; Fibonacci hashing of the packed cell coordinates), and the
//! robots sorted by bucket with a counting sort, O(n) each step, into
//! buffers kept from step to step. Two cells sharing a bucket are told
//! apart by the cell stored with each entry, so a query visits each robot
//! of the cells it asks for exactly once.
//!
//! What the engine asks of it is [`Grid::for_each_pair`]: every pair of
//! robots closer than (about) a cell, each pair once, from a sweep over
//! each robot's own cell and the four cells ahead of it (half of the 3 × 3
//! block a query per robot would look up, and each pair tested once). The
//! engine makes cells as wide as the longest reach between two robots
//! (`thr + 2 (largest radius + look-ahead)`); that one sweep both counts
//! contacts and gives every robot its list of neighbours for the next
//! step ([`crate::neighbours`]). In a sparse swarm most bucket look-ups find
//! nothing, so fewer, wider cells cost less than the finer cells a
//! bounding-box grid can afford.
//!
//! A query (`Grid::for_each_near`, kept for the tests) visits the cells
//! that the square `[p − r, p + r]²` touches: a superset of the robots
//! within `r` of `p`, for any cell size.

/// One indexed robot.
#[derive(Clone, Copy, Debug, Default)]
struct Entry {
    /// Where it was indexed: a query reads candidates' positions in bucket
    /// order, without a jump per candidate.
    point: [f64; 2],
    /// Its cell, packed (see [`pack`]).
    cell: u64,
    index: u32,
}

/// Robots binned by cell; only the robots passed as `present` are indexed.
#[derive(Clone, Debug)]
pub struct Grid {
    inv_cell: f64,
    /// `64 − log2(buckets)`: a bucket is the top bits of the hashed cell.
    shift: u32,
    /// `start[b]..start[b + 1]` are bucket b's entries.
    start: Vec<u32>,
    entries: Vec<Entry>,
    /// Each present robot's cell and bucket, in index order (build scratch).
    scratch: Vec<(u64, u32, u32)>,
}

impl Default for Grid {
    fn default() -> Self {
        Self {
            inv_cell: 1.0,
            shift: 63,
            start: vec![0; 3],
            entries: Vec::new(),
            scratch: Vec::new(),
        }
    }
}

/// Fibonacci hashing's multiplier (2⁶⁴ over the golden ratio).
const GOLDEN: u64 = 0x9e37_79b9_7f4a_7c15;

/// Cell coordinates are offset by 2³¹ so that truncation (cheaper than
/// `floor`, which baseline x86-64 lacks) is the floor for every position
/// within 2³¹ cells of the origin; beyond, `as` saturates. Both are
/// monotone, all a query's cell range needs to cover its square.
const OFFSET: f64 = 2_147_483_648.0;

/// A cell's coordinates in one word (row in the high half): the next cell
/// of a row is the next word.
#[inline]
fn pack(x: u32, y: u32) -> u64 {
    (u64::from(y) << 32) | u64::from(x)
}

impl Grid {
    /// Bins `positions[i]` for every `i` with `present(i)` in cells of side
    /// `cell > 0`.
    #[cfg(test)]
    pub fn build(positions: &[[f64; 2]], cell: f64, present: impl Fn(usize) -> bool) -> Self {
        let mut grid = Self::default();
        grid.rebuild(positions, cell, present);
        grid
    }

    /// Re-bins `positions[i]` for every `i` with `present(i)` in cells of
    /// side `cell > 0`, reusing the buffers of the previous build.
    pub fn rebuild(&mut self, positions: &[[f64; 2]], cell: f64, present: impl Fn(usize) -> bool) {
        self.inv_cell = 1.0 / cell;
        self.scratch.clear();
        for (i, p) in positions.iter().enumerate() {
            if present(i) {
                self.scratch.push((self.cell_of(p), 0, i as u32));
            }
        }
        let count = self.scratch.len();
        let buckets = (2 * count).next_power_of_two().max(2);
        self.shift = 64 - buckets.trailing_zeros();
        self.start.clear();
        self.start.resize(buckets + 1, 0);
        let shift = self.shift;
        for s in &mut self.scratch {
            let b = (s.0.wrapping_mul(GOLDEN) >> shift) as u32;
            s.1 = b;
            self.start[b as usize] += 1;
        }
        // Inclusive prefix sums (each bucket's end), then a scatter from the
        // last robot down that leaves every `start[b]` at its bucket's
        // beginning, with the robots of a bucket in index order.
        let mut sum = 0;
        for s in &mut self.start[..buckets] {
            sum += *s;
            *s = sum;
        }
        self.start[buckets] = sum;
        // Every entry is overwritten below: no need to clear them first.
        self.entries.resize(count, Entry::default());
        for &(cell, b, index) in self.scratch.iter().rev() {
            let at = &mut self.start[b as usize];
            *at -= 1;
            self.entries[*at as usize] = Entry {
                point: positions[index as usize],
                cell,
                index,
            };
        }
    }

    #[inline]
    fn coordinate(&self, x: f64) -> u32 {
        (x * self.inv_cell + OFFSET) as u32
    }

    #[inline]
    fn cell_of(&self, p: &[f64; 2]) -> u64 {
        pack(self.coordinate(p[0]), self.coordinate(p[1]))
    }

    #[inline]
    fn bucket(&self, cell: u64) -> usize {
        (cell.wrapping_mul(GOLDEN) >> self.shift) as usize
    }

    /// The entries of `cell` and of the cells sharing its bucket, through
    /// `start` (`self.start`, whose length `mask + 2` the caller checked
    /// once, so that the two reads need no bounds check of their own).
    #[inline(always)]
    fn candidates<'a>(&'a self, start: &[u32], mask: usize, cell: u64) -> &'a [Entry] {
        let b = self.bucket(cell) & mask;
        let (a, z) = (start[b] as usize, start[b + 1] as usize);
        if a == z {
            return &[];
        }
        self.entries.get(a..z).unwrap_or_default()
    }

    /// Calls `visit(j, p_j)` once for every indexed robot j (indexed at
    /// `p_j`) in the cells that the square `[p − r, p + r]²` touches (a
    /// superset of those within `r` of `p`), cell by cell in row-major order
    /// and by index within a cell. (The engine's robots read the lists of
    /// the pair sweep instead; this is the index's query and its test's.)
    #[cfg(test)]
    pub fn for_each_near(&self, p: &[f64; 2], r: f64, mut visit: impl FnMut(usize, &[f64; 2])) {
        let x0 = self.coordinate(p[0] - r);
        let x1 = self.coordinate(p[0] + r);
        let y0 = self.coordinate(p[1] - r);
        let y1 = self.coordinate(p[1] + r);
        let (nx, ny) = (u64::from(x1 - x0) + 1, u64::from(y1 - y0) + 1);
        if nx * ny > self.entries.len() as u64 {
            // More cells to look up than robots (a radius far beyond the
            // cell): one pass over all of them costs less.
            self.for_each_in_range(x0, x1, y0, y1, visit);
            return;
        }
        let (start, mask) = self.table();
        for y in u64::from(y0)..u64::from(y1) + 1 {
            for x in u64::from(x0)..u64::from(x1) + 1 {
                let cell = (y << 32) | x;
                for e in self.candidates(start, mask, cell) {
                    if e.cell == cell {
                        visit(e.index as usize, &e.point);
                    }
                }
            }
        }
    }

    /// The bucket starts and the mask of a bucket number (`buckets − 1`).
    #[inline(always)]
    fn table(&self) -> (&[u32], usize) {
        let mask = self.start.len().saturating_sub(2);
        (&self.start[..mask + 2], mask)
    }

    /// The number of indexed robots.
    pub fn len(&self) -> usize {
        self.entries.len()
    }

    /// Calls `visit(i, j, d²)` once for every unordered pair of indexed
    /// robots whose indexed points are closer than `r ≤ 0.999` cell (`d` apart),
    /// of which the first lies
    /// among the entries `range` (in the index's own order): the pairs of
    /// each robot's own cell after it, and of the four cells ahead of its
    /// cell (right, and the three of the next row). Over all entries, every
    /// such pair once: half the look-ups and tests of a query per robot.
    #[inline]
    pub fn for_each_pair(
        &self,
        range: std::ops::Range<usize>,
        r: f64,
        mut visit: impl FnMut(usize, usize, f64),
    ) {
        let r2 = r * r;
        // The squared distance as a robot's gather computes it, bit for bit.
        let d2 = |e: &Entry, f: &Entry| {
            let (dx, dy) = (f.point[0] - e.point[0], f.point[1] - e.point[1]);
            dx * dx + dy * dy
        };
        let (start, mask) = self.table();
        for k in range {
            let e = &self.entries[k];
            let i = e.index as usize;
            // The rest of its own bucket: this robot's entry is in it.
            let end = start[(self.bucket(e.cell) & mask) + 1] as usize;
            for f in self.entries.get(k + 1..end).unwrap_or_default() {
                if f.cell == e.cell {
                    let d2 = d2(e, f);
                    if d2 < r2 {
                        visit(i, f.index as usize, d2);
                    }
                }
            }
            // Wrapping at the ends of the u32 range only adds far pairs,
            // which the caller's distance test drops.
            let next_row = e.cell.wrapping_add(1 << 32);
            for cell in [
                e.cell.wrapping_add(1),
                next_row.wrapping_sub(1),
                next_row,
                next_row.wrapping_add(1),
            ] {
                for f in self.candidates(start, mask, cell) {
                    if f.cell == cell {
                        let d2 = d2(e, f);
                        if d2 < r2 {
                            visit(i, f.index as usize, d2);
                        }
                    }
                }
            }
        }
    }

    /// The robots whose cells lie in `[x0, x1] × [y0, y1]`, in that order.
    #[cfg(test)]
    #[cold]
    fn for_each_in_range(
        &self,
        x0: u32,
        x1: u32,
        y0: u32,
        y1: u32,
        mut visit: impl FnMut(usize, &[f64; 2]),
    ) {
        let mut found: Vec<&Entry> = self
            .entries
            .iter()
            .filter(|e| {
                let (x, y) = (e.cell as u32, (e.cell >> 32) as u32);
                (x0..=x1).contains(&x) && (y0..=y1).contains(&y)
            })
            .collect();
        found.sort_unstable_by_key(|e| (e.cell, e.index));
        for e in found {
            visit(e.index as usize, &e.point);
        }
    }

    /// Bytes held by the index.
    pub fn bytes(&self) -> usize {
        use std::mem::size_of;
        self.start.capacity() * size_of::<u32>()
            + self.entries.capacity() * size_of::<Entry>()
            + self.scratch.capacity() * size_of::<(u64, u32, u32)>()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// The robots `for_each_near` visits within `r` of each present robot,
    /// against a brute-force scan; each visited at most once, at its position.
    fn check(p: &[[f64; 2]], cell: f64, r: f64, present: impl Fn(usize) -> bool + Copy) {
        let grid = Grid::build(p, cell, present);
        let mut seen = vec![usize::MAX; p.len()];
        for (i, a) in p.iter().enumerate() {
            let mut found = Vec::new();
            grid.for_each_near(a, r, |j, q| {
                assert!(present(j), "robot {j} is not indexed");
                assert_eq!(*q, p[j]);
                assert_ne!(seen[j], i, "robot {j} visited twice from {i}");
                seen[j] = i;
                let d = ((p[j][0] - a[0]).powi(2) + (p[j][1] - a[1]).powi(2)).sqrt();
                if d < r {
                    found.push(j);
                }
            });
            found.sort_unstable();
            let expected: Vec<usize> = (0..p.len())
                .filter(|&j| present(j))
                .filter(|&j| ((p[j][0] - a[0]).powi(2) + (p[j][1] - a[1]).powi(2)).sqrt() < r)
                .collect();
            assert_eq!(found, expected, "robot {i}");
        }
    }

    /// Every pair within `r` is found, compared with a brute-force scan, for
    /// a dense swarm and a spread-out one, with cells finer and coarser
    /// than the radius.
    #[test]
    fn finds_every_robot_within_the_radius() {
        for (spread, r, cell) in [
            (30.0, 2.0, 2.0),
            (5000.0, 3.0, 3.0),
            (30.0, 2.0, 0.7),
            (30.0, 2.0, 9.0),
        ] {
            let mut seed = 12345u64;
            let mut next = || {
                seed = seed
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                (seed >> 11) as f64 / (1u64 << 53) as f64
            };
            let p: Vec<[f64; 2]> = (0..400)
                .map(|_| [next() * spread - spread / 2.0, next() * spread])
                .collect();
            check(&p, cell, r, |i| i % 7 != 3);
        }
    }

    /// Memory grows with the robots, not with the area they cover.
    #[test]
    fn memory_does_not_grow_with_the_extent() {
        let near: Vec<[f64; 2]> = (0..256)
            .map(|i| [(i % 16) as f64, (i / 16) as f64])
            .collect();
        let far: Vec<[f64; 2]> = near.iter().map(|p| [p[0] * 1e5, p[1] * 1e5]).collect();
        let (a, b) = (
            Grid::build(&near, 1.0, |_| true),
            Grid::build(&far, 1.0, |_| true),
        );
        assert_eq!(a.bytes(), b.bytes());
        assert!(a.bytes() <= 256 * 80, "{} bytes", a.bytes());
    }

    /// A radius far beyond the cells (more cells than robots) takes the
    /// scan of every entry, with the same result.
    #[test]
    fn a_huge_radius_still_finds_everyone() {
        let p: Vec<[f64; 2]> = (0..50).map(|i| [i as f64 * 3.0, -(i as f64)]).collect();
        check(&p, 0.5, 400.0, |i| i != 7);
    }

    /// Every pair closer than `r` ≤ 0.999 cell, once, against brute force.
    fn check_pairs(p: &[[f64; 2]], cell: f64, r: f64, present: impl Fn(usize) -> bool + Copy) {
        let grid = Grid::build(p, cell, present);
        let mut found = Vec::new();
        let n = grid.len();
        for from in (0..n).step_by(7) {
            grid.for_each_pair(from..(from + 7).min(n), r, |i, j, _| {
                assert_ne!(i, j);
                found.push((i.min(j), i.max(j)));
            });
        }
        let all = found.len();
        found.sort_unstable();
        found.dedup();
        assert_eq!(found.len(), all, "a pair visited twice");
        let close = |&(i, j): &(usize, usize)| {
            ((p[j][0] - p[i][0]).powi(2) + (p[j][1] - p[i][1]).powi(2)).sqrt() < r
        };
        let found: Vec<(usize, usize)> = found.into_iter().filter(close).collect();
        let expected: Vec<(usize, usize)> = (0..p.len())
            .flat_map(|i| (i + 1..p.len()).map(move |j| (i, j)))
            .filter(|&(i, j)| present(i) && present(j))
            .filter(close)
            .collect();
        assert_eq!(found, expected);
    }

    #[test]
    fn finds_every_pair_within_a_cell() {
        let mut seed = 99u64;
        let mut next = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        let p: Vec<[f64; 2]> = (0..300)
            .map(|_| [next() * 40.0 - 20.0, next() * 40.0 - 20.0])
            .collect();
        for cell in [0.5, 2.0, 7.0] {
            check_pairs(&p, cell, 0.999 * cell, |i| i % 5 != 1);
            check_pairs(&p, cell, 0.4 * cell, |i| i % 5 != 1);
        }
    }

    proptest! {
        /// Clusters far apart (up to ±1e9, the engine's range), robots not
        /// present, any cell size: the grid finds what brute force finds.
        #[test]
        fn matches_brute_force(
            centres in prop::collection::vec((-1e9f64..1e9, -1e9f64..1e9), 1..5),
            offsets in prop::collection::vec((0usize..5, -20.0f64..20.0, -20.0f64..20.0, any::<bool>()), 1..120),
            cell in 0.3f64..30.0,
            r in 0.1f64..25.0,
        ) {
            let robots: Vec<([f64; 2], bool)> = offsets
                .iter()
                .map(|&(c, dx, dy, here)| {
                    let (x, y) = centres[c % centres.len()];
                    ([x + dx, y + dy], here)
                })
                .collect();
            let p: Vec<[f64; 2]> = robots.iter().map(|r| r.0).collect();
            let present: Vec<bool> = robots.iter().map(|r| r.1).collect();
            check(&p, cell, r, |i| present[i]);
            check_pairs(&p, cell, 0.999 * cell, |i| present[i]);
            check_pairs(&p, cell, r.min(0.999 * cell), |i| present[i]);
        }
    }
}
