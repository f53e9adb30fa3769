//! The neighbour index: a uniform grid over the robots' bounding box.
//!
//! A query visits the cells that the square `[p − r, p + r]²` touches, a
//! superset of the robots within `r` of `p`, for any cell size. Cells a third
//! of the search radius wide make that square's cells cover
//! `(2r + r/3)²` on average instead of the `(3r)²` of cells as wide as the
//! radius: 40 % fewer candidates to test. The grid is rebuilt each step by a
//! counting sort (O(n), robots in index order within a cell, so every query
//! visits candidates in an order fixed by the state alone). Its size is
//! capped at about `16n` cells (64 bytes a robot): a sparse swarm gets larger
//! cells, which is still correct, just slower, and never a memory blow-up.

/// Robots binned by cell; only the robots passed as `present` are indexed.
#[derive(Clone, Debug, Default)]
pub struct Grid {
    origin: [f64; 2],
    inv_cell: f64,
    nx: usize,
    ny: usize,
    /// `start[c]..start[c + 1]` are cell c's entries in `items`.
    start: Vec<u32>,
    items: Vec<u32>,
    /// `points[e]` is where robot `items[e]` was indexed: a query reads the
    /// candidates' positions in cell order, without a jump per candidate.
    points: Vec<[f64; 2]>,
}

impl Grid {
    /// Bins `positions[i]` for every `i` with `present(i)`, in cells of side at
    /// least `min_cell > 0`. Positions must be finite for present robots.
    pub fn build(positions: &[[f64; 2]], min_cell: f64, present: impl Fn(usize) -> bool) -> Self {
        let mut lo = [f64::INFINITY; 2];
        let mut hi = [f64::NEG_INFINITY; 2];
        let mut count = 0usize;
        for (i, p) in positions.iter().enumerate() {
            if present(i) {
                count += 1;
                for a in 0..2 {
                    lo[a] = lo[a].min(p[a]);
                    hi[a] = hi[a].max(p[a]);
                }
            }
        }
        if count == 0 {
            return Self {
                start: vec![0, 0],
                nx: 1,
                ny: 1,
                inv_cell: 1.0 / min_cell,
                ..Self::default()
            };
        }
        let span = [(hi[0] - lo[0]).max(0.0), (hi[1] - lo[1]).max(0.0)];
        // At most ≈ 16n cells: enlarge the cell until the grid fits.
        let budget = (16 * count).max(16) as f64;
        let mut cell = min_cell;
        let cells = |c: f64| ((span[0] / c).floor() + 1.0) * ((span[1] / c).floor() + 1.0);
        if cells(cell) > budget {
            cell = ((span[0] + cell) * (span[1] + cell) / budget)
                .sqrt()
                .max(min_cell);
            while cells(cell) > budget {
                cell *= 1.25;
            }
        }
        let nx = (span[0] / cell) as usize + 1;
        let ny = (span[1] / cell) as usize + 1;
        let mut grid = Self {
            origin: lo,
            inv_cell: 1.0 / cell,
            nx,
            ny,
            start: vec![0; nx * ny + 1],
            items: vec![0; count],
            points: vec![[0.0; 2]; count],
        };
        for (i, p) in positions.iter().enumerate() {
            if present(i) {
                let c = grid.cell_of(p);
                grid.start[c + 1] += 1;
            }
        }
        for c in 0..nx * ny {
            grid.start[c + 1] += grid.start[c];
        }
        let mut fill = grid.start.clone();
        for (i, p) in positions.iter().enumerate() {
            if present(i) {
                let c = grid.cell_of(p);
                grid.items[fill[c] as usize] = i as u32;
                grid.points[fill[c] as usize] = *p;
                fill[c] += 1;
            }
        }
        grid
    }

    #[inline]
    fn coordinate(&self, x: f64, axis: usize, n: usize) -> usize {
        // Truncation is the floor for the positive values that are kept (and
        // `as` maps NaN to 0): no call to `floor`, which baseline x86-64 lacks.
        let c = ((x - self.origin[axis]) * self.inv_cell) as isize;
        if c <= 0 { 0 } else { (c as usize).min(n - 1) }
    }

    fn cell_of(&self, p: &[f64; 2]) -> usize {
        self.coordinate(p[1], 1, self.ny) * self.nx + self.coordinate(p[0], 0, self.nx)
    }

    /// Calls `visit(j, p_j)` for every indexed robot j (indexed at `p_j`) in
    /// the cells that the square `[p − r, p + r]²` touches (a superset of
    /// those within `r` of `p`), cell by cell in row-major order and by index
    /// within a cell.
    #[inline]
    pub fn for_each_near(&self, p: &[f64; 2], r: f64, mut visit: impl FnMut(usize, &[f64; 2])) {
        let x0 = self.coordinate(p[0] - r, 0, self.nx);
        let x1 = self.coordinate(p[0] + r, 0, self.nx);
        let y0 = self.coordinate(p[1] - r, 1, self.ny);
        let y1 = self.coordinate(p[1] + r, 1, self.ny);
        for y in y0..=y1 {
            let row = y * self.nx;
            let (a, b) = (
                self.start[row + x0] as usize,
                self.start[row + x1 + 1] as usize,
            );
            for (&j, q) in self.items[a..b].iter().zip(&self.points[a..b]) {
                visit(j as usize, q);
            }
        }
    }

    /// The number of cells.
    #[cfg(test)]
    pub fn cells(&self) -> usize {
        self.nx * self.ny
    }

    /// Bytes held by the index.
    pub fn bytes(&self) -> usize {
        (self.start.capacity() + self.items.capacity()) * std::mem::size_of::<u32>()
            + self.points.capacity() * std::mem::size_of::<[f64; 2]>()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every pair within `r` is found, compared with a brute-force scan, for
    /// a spread-out swarm that hits the cell cap and a dense one that does not.
    #[test]
    fn finds_every_robot_within_the_radius() {
        for (spread, r) in [(30.0, 2.0), (5000.0, 3.0)] {
            let mut seed = 12345u64;
            let mut next = || {
                seed = seed
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                (seed >> 11) as f64 / (1u64 << 53) as f64
            };
            let p: Vec<[f64; 2]> = (0..400)
                .map(|_| [next() * spread, next() * spread])
                .collect();
            let grid = Grid::build(&p, r, |i| i % 7 != 3);
            assert!(grid.cells() <= 16 * 400);
            for (i, a) in p.iter().enumerate() {
                let mut found = Vec::new();
                grid.for_each_near(a, r, |j, q| {
                    assert_eq!(*q, p[j]);
                    let d = ((p[j][0] - a[0]).powi(2) + (p[j][1] - a[1]).powi(2)).sqrt();
                    if d < r {
                        found.push(j);
                    }
                });
                found.sort_unstable();
                let expected: Vec<usize> = (0..p.len())
                    .filter(|&j| j % 7 != 3)
                    .filter(|&j| ((p[j][0] - a[0]).powi(2) + (p[j][1] - a[1]).powi(2)).sqrt() < r)
                    .collect();
                assert_eq!(found, expected, "robot {i}");
            }
        }
    }
}
