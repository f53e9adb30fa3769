//! The neighbour index: the robots sorted by cell, O(robots) in memory.
//!
//! Cells are squares of a fixed side anchored at the origin, so where the
//! robots are does not matter, only how many there are: tiled copies of a
//! swarm 450 m apart cost per robot what one copy costs. That holds within
//! 2³¹ cells of the origin (±16 000 km with the 7.6 m cells of the RVO2
//! circle, ±64 km with 3 cm ones); beyond, coordinates saturate into the
//! outermost row or column, where every pair is still found but robots far
//! apart share a cell, so the sweep compares more pairs. The robots are
//! kept sorted by cell in row-major order (then by index), in one buffer
//! kept from step to step: a step moves a robot by a fraction of a cell,
//! so the order of the step before is almost right and an insertion sort
//! finishes it in O(n) (a full sort when it would not, or when robots came
//! or went).
//!
//! What the engine asks of it is [`Grid::collect_pairs`]: every pair of
//! robots closer than (about) a cell, each pair once. In row-major order a
//! robot's own cell and the next one of its row follow its entry, and the
//! three cells of the row above are one run further on, whose start only
//! moves forward as the sweep does: no look-up at all, and half of the
//! 3 × 3 block a query per robot would scan. The engine makes cells as wide
//! as the longest reach between two robots (`thr + 2 (largest radius +
//! look-ahead)`, or the contact reach if longer, with margins for
//! rounding: `Swarm::publish_moved`); that one sweep both counts contacts
//! and gives every robot its list of neighbours for the next step
//! ([`crate::neighbours`]).
//!
//! A query (`Grid::for_each_near`, kept for the tests) visits the cells
//! that the square `[p − r, p + r]²` touches: a superset of the robots
//! within `r` of `p`, for any cell size.

use rayon::prelude::*;

/// One indexed robot.
#[derive(Clone, Copy, Debug, Default)]
struct Entry {
    /// Its cell, packed (see [`pack`]): the first sort key.
    cell: u64,
    index: u32,
    /// Where it was indexed: the sweep reads candidates' positions in
    /// cell order, without a jump per candidate.
    point: [f64; 2],
}

impl Entry {
    #[inline]
    fn key(&self) -> (u64, u32) {
        (self.cell, self.index)
    }
}

/// Robots sorted by cell; only the robots passed as `present` are indexed.
#[derive(Clone, Debug, Default)]
pub struct Grid {
    inv_cell: f64,
    /// Sorted by `(cell, index)`.
    entries: Vec<Entry>,
}

/// Cell coordinates are offset by 2³¹ so that truncation (cheaper than
/// `floor`, which baseline x86-64 lacks) is the floor for every position
/// within 2³¹ cells of the origin; beyond, `as` saturates. Both are
/// monotone, all a query's cell range needs to cover its square.
const OFFSET: f64 = 2_147_483_648.0;

/// A cell's coordinates in one word (row in the high half): the next cell
/// of a row is the next word, and sorting words sorts cells row-major.
#[inline]
fn pack(x: u32, y: u32) -> u64 {
    (u64::from(y) << 32) | u64::from(x)
}

/// The squared distance between two entries' points as a robot's gather
/// computes it, bit for bit.
#[inline(always)]
fn d2(e: &Entry, f: &Entry) -> f64 {
    let (dx, dy) = (f.point[0] - e.point[0], f.point[1] - e.point[1]);
    dx * dx + dy * dy
}

/// Entries a block of the parallel re-binning and sort holds.
const BLOCK: usize = 4096;

/// Insertion sort of `e`, whose first `from` entries are sorted, in moves
/// of at most `budget` places in all: the places moved, or `None` past the
/// budget. With `run_sorted`, the entries from `from` on are sorted too, so
/// the first that needs no move ends it (it and all after it are at least
/// the largest before it).
fn insertion_sort(e: &mut [Entry], from: usize, budget: usize, run_sorted: bool) -> Option<usize> {
    let mut moved = 0usize;
    for k in from.max(1)..e.len() {
        let x = e[k];
        let mut j = k;
        while j > 0 && x.key() < e[j - 1].key() {
            e[j] = e[j - 1];
            j -= 1;
        }
        if j == k {
            if run_sorted {
                break;
            }
            continue;
        }
        e[j] = x;
        moved += k - j;
        if moved > budget {
            return None;
        }
    }
    Some(moved)
}

impl Grid {
    /// Bins `positions[i]` for every `i` with `present(i)` in cells of side
    /// `cell > 0`.
    #[cfg(test)]
    pub fn build(
        positions: &[[f64; 2]],
        cell: f64,
        present: impl Fn(usize) -> bool + Sync,
    ) -> Self {
        let mut grid = Self::default();
        grid.rebuild(positions, cell, present, false);
        grid
    }

    /// Re-bins `positions[i]` for every `i` with `present(i)` in cells of
    /// side `cell > 0`, from the order of the previous build. With
    /// `parallel`, in blocks on rayon's threads: each block re-binned and
    /// sorted by insertion on its own (one pass over its entries while they
    /// are in cache), then the few entries out of order across the blocks'
    /// ends inserted. The entries end sorted by their unique keys
    /// `(cell, index)` either way: the same order.
    pub fn rebuild(
        &mut self,
        positions: &[[f64; 2]],
        cell: f64,
        present: impl Fn(usize) -> bool + Sync,
        parallel: bool,
    ) {
        let inv_cell = 1.0 / cell;
        let same = inv_cell.to_bits() == self.inv_cell.to_bits()
            && (0..positions.len()).filter(|&i| present(i)).count() == self.entries.len();
        self.inv_cell = inv_cell;
        // An insertion sort gives up after about 8 moves a robot, where a
        // full sort costs less.
        let budget = 8 * self.entries.len() + 64;
        // A block's robots, all still present, at their new points, sorted:
        // the moves it took, or `None` (then the whole index is built anew).
        let settle = |block: &mut [Entry]| -> Option<usize> {
            for e in block.iter_mut() {
                let i = e.index as usize;
                if i >= positions.len() || !present(i) {
                    return None;
                }
                let p = positions[i];
                e.point = p;
                e.cell = pack(
                    (p[0] * inv_cell + OFFSET) as u32,
                    (p[1] * inv_cell + OFFSET) as u32,
                );
            }
            insertion_sort(block, 1, budget, false)
        };
        let settled = same
            && if parallel {
                let e = &mut self.entries;
                let used = e
                    .par_chunks_mut(BLOCK)
                    .map(settle)
                    .try_reduce(|| 0, |a, b| a.checked_add(b));
                let mut left = used.and_then(|used| budget.checked_sub(used));
                for start in (BLOCK..e.len()).step_by(BLOCK) {
                    let run = (start + BLOCK).min(e.len());
                    left =
                        left.and_then(|l| Some(l - insertion_sort(&mut e[..run], start, l, true)?));
                }
                left.is_some()
            } else {
                settle(&mut self.entries).is_some()
            };
        if !settled {
            self.entries.clear();
            for (i, p) in positions.iter().enumerate() {
                if present(i) {
                    self.entries.push(Entry {
                        cell: self.cell_of(p),
                        index: i as u32,
                        point: *p,
                    });
                }
            }
            self.entries.sort_unstable_by_key(Entry::key);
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

    /// Calls `visit(j, p_j)` once for every indexed robot j (indexed at
    /// `p_j`) in the cells that the square `[p − r, p + r]²` touches (a
    /// superset of those within `r` of `p`), row by row and by index within
    /// a cell.
    #[cfg(test)]
    pub fn for_each_near(&self, p: &[f64; 2], r: f64, mut visit: impl FnMut(usize, &[f64; 2])) {
        let x0 = self.coordinate(p[0] - r);
        let x1 = self.coordinate(p[0] + r);
        let y0 = self.coordinate(p[1] - r);
        let y1 = self.coordinate(p[1] + r);
        for y in u64::from(y0)..u64::from(y1) + 1 {
            let (lo, hi) = ((y << 32) | u64::from(x0), (y << 32) | u64::from(x1));
            let from = self.entries.partition_point(|e| e.cell < lo);
            for e in self.entries[from..].iter().take_while(|e| e.cell <= hi) {
                visit(e.index as usize, &e.point);
            }
        }
    }

    /// The number of indexed robots.
    pub fn len(&self) -> usize {
        self.entries.len()
    }

    /// Calls `visit(i, j, d²)` for each pair [`Grid::collect_pairs`]
    /// collects, in its order, with the squared distance of their points:
    /// the same sweep behind a branch, for the tests.
    #[cfg(test)]
    pub fn for_each_pair(
        &self,
        range: std::ops::Range<usize>,
        r: f64,
        mut visit: impl FnMut(usize, usize, f64),
    ) {
        let r2 = r * r;
        self.sweep(range, |e, f| {
            let d2 = d2(e, f);
            if d2 < r2 {
                visit(e.index as usize, f.index as usize, d2);
            }
        });
    }

    /// Appends to `out` every unordered pair `(i, j)` of indexed robots
    /// whose indexed points are closer than `r ≤ 0.999` cell, of which the
    /// first lies among the entries `range` (in the index's own order): the
    /// pairs of each robot's own cell after it and of the next cell of its
    /// row (the entries right after it), and of the three cells of the next
    /// row. Over all entries, every such pair once.
    ///
    /// Without a branch on each pair's distance: every candidate is written
    /// and dropped again unless the test holds (both steps predictable),
    /// since whether a robot of the next cells is within `r` is a coin toss
    /// the branch predictor loses about half the time.
    // Out of line, as the release profile compiles it: inlined into the
    // contact count's loop (fat LTO, one codegen unit: the Python wheel)
    // its state spills more, 1 % more instructions in the sparse ring.
    #[inline(never)]
    pub fn collect_pairs(&self, range: std::ops::Range<usize>, r: f64, out: &mut Vec<(u32, u32)>) {
        // Into a batch on the stack first: its slot is a mask of a
        // counter kept in a register (no index check, no length to load
        // and store back as a `Vec`'s push and truncate do), handed over
        // whenever it fills.
        const BATCH: usize = 64;
        let r2 = r * r;
        let mut batch = [(0u32, 0u32); BATCH];
        let mut held = 0;
        self.sweep(range, |e, f| {
            batch[held % BATCH] = (e.index, f.index);
            held += usize::from(d2(e, f) < r2);
            if held == BATCH {
                out.extend_from_slice(&batch);
                held = 0;
            }
        });
        out.extend_from_slice(&batch[..held]);
    }

    /// Calls `test(e, f)` for every entry `e` among `range` and every entry
    /// `f` after it in its own and next cell of its row, then in the three
    /// cells of the next row (see [`Grid::collect_pairs`]).
    #[inline(always)]
    fn sweep(&self, range: std::ops::Range<usize>, mut test: impl FnMut(&Entry, &Entry)) {
        let entries = &self.entries[..];
        let n = entries.len();
        // The first entry at or after the next row's run: only moves
        // forward, as the runs do along the sorted entries (so it starts
        // where the first entry of `range` finds it; a first entry in the
        // last row has none above, nor has any entry after it).
        let mut at = match entries.get(range.start) {
            Some(e) if (e.cell >> 32) as u32 != u32::MAX => {
                let (x, y) = (e.cell as u32, (e.cell >> 32) as u32);
                let low = pack(x.saturating_sub(1), y + 1);
                entries.partition_point(|f| f.cell < low)
            }
            _ => n,
        };
        for k in range {
            let e = &entries[k];
            let (x, y) = (e.cell as u32, (e.cell >> 32) as u32);
            // Saturated coordinates (beyond 2³¹ cells) have no cell past
            // them: they all share the last one.
            let row_end = pack(x.saturating_add(1), y);
            let mut j = k + 1;
            while j < n && entries[j].cell <= row_end {
                test(e, &entries[j]);
                j += 1;
            }
            if y == u32::MAX {
                continue;
            }
            let low = pack(x.saturating_sub(1), y + 1);
            let high = pack(x.saturating_add(1), y + 1);
            while at < n && entries[at].cell < low {
                at += 1;
            }
            let mut j = at;
            while j < n && entries[j].cell <= high {
                test(e, &entries[j]);
                j += 1;
            }
        }
    }

    /// Bytes held by the index.
    pub fn bytes(&self) -> usize {
        self.entries.capacity() * std::mem::size_of::<Entry>()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::draws::uniform;
    use proptest::prelude::*;

    /// The robots `for_each_near` visits within `r` of each present robot,
    /// against a brute-force scan; each visited at most once, at its position.
    fn check(p: &[[f64; 2]], cell: f64, r: f64, present: impl Fn(usize) -> bool + Copy + Sync) {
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
            let mut next = uniform(12345);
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

    /// A query radius far beyond the cells (more cells than robots) still
    /// visits every robot within it.
    #[test]
    fn a_huge_radius_still_finds_everyone() {
        let p: Vec<[f64; 2]> = (0..50).map(|i| [i as f64 * 3.0, -(i as f64)]).collect();
        check(&p, 0.5, 400.0, |i| i != 7);
    }

    /// Every pair closer than `r` ≤ 0.999 cell, once, against brute force.
    fn check_pairs(
        p: &[[f64; 2]],
        cell: f64,
        r: f64,
        present: impl Fn(usize) -> bool + Copy + Sync,
    ) {
        let grid = Grid::build(p, cell, present);
        let mut found = Vec::new();
        let (mut visited, mut collected) = (Vec::new(), vec![(7, 7)]);
        let n = grid.len();
        for from in (0..n).step_by(7) {
            grid.for_each_pair(from..(from + 7).min(n), r, |i, j, _| {
                assert_ne!(i, j);
                found.push((i.min(j), i.max(j)));
                visited.push((i as u32, j as u32));
            });
            grid.collect_pairs(from..(from + 7).min(n), r, &mut collected);
        }
        // The engine's branch-free sweep appends the same pairs in the same order.
        assert_eq!(collected[0], (7, 7), "collect_pairs appends");
        assert_eq!(collected[1..], visited[..]);
        let all = found.len();
        found.sort_unstable();
        found.dedup();
        assert_eq!(found.len(), all, "a pair visited twice");
        // The sweep's own test, `d² < r²` with d² as a gather computes it:
        // every pair it reports must pass it, and every pair that passes it
        // must be reported.
        let close = |&(i, j): &(usize, usize)| {
            let (dx, dy) = (p[j][0] - p[i][0], p[j][1] - p[i][1]);
            dx * dx + dy * dy < r * r
        };
        assert!(found.iter().all(close), "a pair beyond r");
        let expected: Vec<(usize, usize)> = (0..p.len())
            .flat_map(|i| (i + 1..p.len()).map(move |j| (i, j)))
            .filter(|&(i, j)| present(i) && present(j))
            .filter(close)
            .collect();
        assert_eq!(found, expected);
    }

    #[test]
    fn finds_every_pair_within_a_cell() {
        let mut next = uniform(99);
        let p: Vec<[f64; 2]> = (0..300)
            .map(|_| [next() * 40.0 - 20.0, next() * 40.0 - 20.0])
            .collect();
        for cell in [0.5, 2.0, 7.0] {
            check_pairs(&p, cell, 0.999 * cell, |i| i % 5 != 1);
            check_pairs(&p, cell, 0.4 * cell, |i| i % 5 != 1);
        }
    }

    /// A rebuild from the previous step's order (the insertion sort) gives
    /// the entries a fresh build gives, also when robots came or went or
    /// moved far (the full sort).
    #[test]
    fn a_rebuild_from_an_old_order_is_a_fresh_build() {
        // Blocks of the parallel sort, and entries that cross their ends.
        let n = 3 * BLOCK + 17;
        let side = (n as f64).sqrt() * 2.0;
        let mut next = uniform(7);
        let mut p: Vec<[f64; 2]> = (0..n).map(|_| [next() * side, next() * side]).collect();
        let mut serial = Grid::build(&p, 2.0, |_| true);
        let mut parallel = serial.clone();
        for (round, jump) in [(0, 0.3), (1, 0.3), (2, 50.0), (3, 0.3), (4, 1.5)] {
            for q in &mut p {
                q[0] += (next() - 0.5) * jump;
                q[1] += (next() - 0.5) * jump;
            }
            let present = |i: usize| round != 1 || i % 9 != 4;
            serial.rebuild(&p, 2.0, present, false);
            parallel.rebuild(&p, 2.0, present, true);
            let fresh = Grid::build(&p, 2.0, present);
            let keys = |g: &Grid| -> Vec<(u64, u32, [u64; 2])> {
                g.entries
                    .iter()
                    .map(|e| (e.cell, e.index, e.point.map(f64::to_bits)))
                    .collect()
            };
            assert_eq!(keys(&serial), keys(&fresh), "round {round}");
            assert_eq!(keys(&parallel), keys(&fresh), "round {round}, in parallel");
        }
    }

    /// The blocks' insertion sorts and the fix-up across their ends sort
    /// any order the budget allows, and give up past it.
    #[test]
    fn insertion_sort_sorts_within_its_budget() {
        let entry = |cell: u64, index: u32| Entry {
            cell,
            index,
            point: [0.0; 2],
        };
        let mut e: Vec<Entry> = [5, 1, 4, 2, 3]
            .iter()
            .map(|&c| entry(c, c as u32))
            .collect();
        assert_eq!(
            insertion_sort(&mut e, 1, 100, false),
            Some(6),
            "one move an inversion"
        );
        assert!(e.windows(2).all(|w| w[0].key() < w[1].key()));
        let mut e: Vec<Entry> = [5, 1, 4, 2, 3].iter().map(|&c| entry(c, 0)).collect();
        assert_eq!(
            insertion_sort(&mut e, 1, 5, false),
            None,
            "6 moves past a budget of 5"
        );
        // Two sorted runs: the second's first two entries go back.
        let mut e: Vec<Entry> = [1, 4, 6, 2, 3, 7, 8].iter().map(|&c| entry(c, 0)).collect();
        assert_eq!(insertion_sort(&mut e, 3, 100, true), Some(4));
        let cells: Vec<u64> = e.iter().map(|e| e.cell).collect();
        assert_eq!(cells, [1, 2, 3, 4, 6, 7, 8]);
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
