//! A step's candidates for the levels: the nearest neighbours and
//! obstacles in reach, sorted by gap, then key.

use super::LEVELS;

/// A neighbour or obstacle in reach this step, with its gap (0 is contact).
#[derive(Clone, Copy, Debug)]
pub(super) struct Candidate {
    pub(super) gap: f64,
    /// Its [`Key::code`](super::Key::code).
    pub(super) code: u64,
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

/// Inserts `c` into `list` (sorted by [`before`]), keeping at most [`LEVELS`].
pub(super) fn insert_sorted(list: &mut Near, c: Candidate) {
    let at = list
        .iter()
        .position(|x| before(&c, x))
        .unwrap_or(list.len());
    if at >= LEVELS {
        return;
    }
    if list.is_full() {
        list.pop();
    }
    let _ = list.insert(at, c);
}
