//! Each robot's neighbours for the next step: the pairs of indexed points
//! closer than the gather reach, found by the same sweep of the grid that
//! counts contacts (each pair once, see [`Grid::collect_pairs`]), stored as
//! one list per robot (compressed rows), buffers kept between steps (on
//! one thread; the parallel sweep gathers each chunk's pairs first).
//!
//! A robot's gather then reads its list instead of querying 3 × 3 cells:
//! in a sparse swarm most of those look-ups find nothing, and the sweep
//! shares each pair's test between its two robots.
//!
//! [`Grid::collect_pairs`]: crate::grid::Grid::collect_pairs

/// Robot i's neighbours are `list[start[i]..start[i + 1]]`.
///
/// Memory grows with the pairs within the gather reach `thr + 2 (largest
/// radius + look-ahead)`: a few per robot at the default detection gap, but
/// all n²/2 pairs if `thr` spans the whole swarm.
#[derive(Clone, Debug, Default)]
pub(crate) struct Neighbours {
    /// `usize`: the total of all lists (twice the pairs) may pass `u32`.
    start: Vec<usize>,
    list: Vec<u32>,
    /// The pairs of the latest sweep, each once (see [`Neighbours::pairs`]).
    pairs: Vec<(u32, u32)>,
}

impl Neighbours {
    /// The buffer a sweep fills with its pairs (each unordered pair once)
    /// before [`Neighbours::rebuild`]: kept from step to step.
    pub(crate) fn pairs(&mut self) -> &mut Vec<(u32, u32)> {
        &mut self.pairs
    }

    /// The lists of `robots` robots from the pairs in [`Neighbours::pairs`],
    /// in the order of the pairs within each list.
    pub(crate) fn rebuild(&mut self, robots: usize) {
        let pairs = &self.pairs;
        self.start.clear();
        self.start.resize(robots + 1, 0);
        for &(i, j) in pairs {
            self.start[i as usize] += 1;
            self.start[j as usize] += 1;
        }
        // Each list's end, then a scatter from the last pair down that
        // leaves every start at its list's beginning (the pairs' order).
        let mut sum = 0;
        for s in &mut self.start[..robots] {
            sum += *s;
            *s = sum;
        }
        self.start[robots] = sum;
        self.list.resize(sum, 0);
        for &(i, j) in pairs.iter().rev() {
            for (a, b) in [(j, i), (i, j)] {
                let at = &mut self.start[a as usize];
                *at -= 1;
                self.list[*at] = b;
            }
        }
    }

    /// Robot i's neighbours.
    #[inline]
    pub(crate) fn of(&self, i: usize) -> &[u32] {
        match (self.start.get(i), self.start.get(i + 1)) {
            (Some(&a), Some(&z)) => self.list.get(a..z).unwrap_or_default(),
            _ => &[],
        }
    }

    /// Every robot the neighbour of every other: a superset of any reach,
    /// for tests that step robots without a swarm.
    #[cfg(test)]
    pub(crate) fn every_pair(robots: usize) -> Self {
        let mut n = Self {
            pairs: (0..robots as u32)
                .flat_map(|i| (i + 1..robots as u32).map(move |j| (i, j)))
                .collect(),
            ..Self::default()
        };
        n.rebuild(robots);
        n
    }

    /// Bytes held.
    pub(crate) fn bytes(&self) -> usize {
        self.start.capacity() * std::mem::size_of::<usize>()
            + (self.list.capacity() + 2 * self.pairs.capacity()) * std::mem::size_of::<u32>()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lists_hold_both_ends_of_each_pair() {
        let mut n = Neighbours::default();
        n.pairs().extend([(0, 3), (3, 1), (4, 0)]);
        n.rebuild(5);
        assert_eq!(n.of(0), &[3, 4]);
        assert_eq!(n.of(1), &[3]);
        assert_eq!(n.of(2), &[] as &[u32]);
        assert_eq!(n.of(3), &[0, 1]);
        assert_eq!(n.of(4), &[0]);
        assert_eq!(n.of(9), &[] as &[u32]);
        n.pairs().clear();
        n.rebuild(2);
        assert_eq!(n.of(0), &[] as &[u32]);
        let all = Neighbours::every_pair(4);
        assert_eq!(all.of(0), &[1, 2, 3]);
        assert_eq!(all.of(2), &[0, 1, 3]);
    }
}
