//! A step's candidates for the levels: the nearest neighbours and
//! obstacles in reach, sorted by gap, then key.

use super::LEVELS;

/// A neighbour or obstacle in reach this step, with its gap (0 is contact).
#[derive(Clone, Copy, Debug)]
pub(super) struct Candidate {
    pub(super) gap: f64,
    /// Its [`Key::code`](super::Key::code).
    pub(super) code: u64,
    /// A neighbour's centre distance `‖p_j − p_i‖`, the gather's square
    /// root, which its level's `follow` reads again (0 for an obstacle).
    pub(super) distance: f64,
}

/// `a` comes before `b`: by gap, then key (a total order: gaps are finite).
#[inline]
fn before(a: &Candidate, b: &Candidate) -> bool {
    a.gap < b.gap || (a.gap == b.gap && a.code < b.code)
}

/// A step's neighbours and obstacles in reach, nearest first.
pub(super) type Near = heapless::Vec<Candidate, LEVELS>;

/// The K nearest candidates so far, sorted by [`before`]: a crowd offers
/// dozens within reach, most of them farther than the K-th, which costs one
/// comparison; a nearer one is put in place by one insertion-sort pass.
pub(super) struct Nearest<'a> {
    pub(super) cap: usize,
    pub(super) items: &'a mut Near,
}

impl Nearest<'_> {
    #[inline]
    pub(super) fn offer(&mut self, c: Candidate) {
        if self.items.len() >= self.cap {
            match self.items.last() {
                Some(last) if before(&c, last) => {
                    self.items.pop();
                }
                _ => return,
            }
        }
        if self.items.push(c).is_err() {
            return;
        }
        let items = &mut self.items[..];
        let mut at = items.len() - 1;
        while at > 0 && before(&c, &items[at - 1]) {
            items[at] = items[at - 1];
            at -= 1;
        }
        items[at] = c;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Whatever the order they are offered in, the kept candidates are the
    /// `cap` first of all of them sorted by gap, then key; a cap raised
    /// midway (the obstacles join the K nearest neighbours) keeps up to it.
    #[test]
    fn keeps_the_nearest_in_order() {
        let mut next = crate::draws::lcg(7);
        let mut draw = move || next() >> 33;
        for round in 0..300 {
            let (k, more) = (1 + round % LEVELS, (round / 7) % 9);
            // Few distinct gaps, so that ties by key are common.
            let all: Vec<Candidate> = (0..k + more + round % 5)
                .map(|n| Candidate {
                    gap: (draw() % 6) as f64 * 0.5 - 1.0,
                    code: if n % 3 == 2 {
                        1 << 32 | n as u64
                    } else {
                        draw() % 50
                    },
                    distance: 0.0,
                })
                .collect();
            let split = all.len() / 2;
            let mut near = Near::new();
            let mut found = Nearest {
                cap: k,
                items: &mut near,
            };
            for &c in &all[..split] {
                found.offer(c);
            }
            found.cap = LEVELS;
            for &c in &all[split..] {
                found.offer(c);
            }
            let mut first: Vec<Candidate> = all[..split].to_vec();
            first.sort_by(|a, b| a.gap.total_cmp(&b.gap).then(a.code.cmp(&b.code)));
            first.truncate(k);
            first.extend_from_slice(&all[split..]);
            first.sort_by(|a, b| a.gap.total_cmp(&b.gap).then(a.code.cmp(&b.code)));
            first.truncate(LEVELS);
            let key = |c: &Candidate| (c.gap.to_bits(), c.code);
            assert_eq!(
                near.iter().map(key).collect::<Vec<_>>(),
                first.iter().map(key).collect::<Vec<_>>(),
                "round {round}"
            );
        }
    }
}
