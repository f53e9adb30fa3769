//! The rectangle of the plane a trajectory figure shows, and the clipping of
//! lines and filled zones to it.
//!
//! plotters neither clips lines to the plotting area nor copes with points
//! far outside it (a dashed line a billion pixels long is a billion dashes),
//! so everything drawn is first cut to the window here. The arithmetic is
//! written so that it cannot overflow for any finite input: differences are
//! taken of halves and points interpolated as `a(1 − t) + bt`, then clamped
//! into the window.

use super::axis;

/// A rectangle of the plane whose axes plotters can draw ([`axis::drawable`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Window {
    pub x: (f64, f64),
    pub y: (f64, f64),
}

type Point = (f64, f64);

impl Window {
    /// The bounding box of the points that an axis can show (finite, within
    /// ±[`axis::LIMIT`]), or `None` if there is none. Not yet drawable: a
    /// single point has no width; see [`Window::padded`].
    pub(crate) fn around(points: impl IntoIterator<Item = Point>) -> Option<Self> {
        let mut w: Option<Window> = None;
        for (x, y) in points {
            if !(axis::in_limit(x) && axis::in_limit(y)) {
                continue;
            }
            w = Some(match w {
                None => Window {
                    x: (x, x),
                    y: (y, y),
                },
                Some(w) => Window {
                    x: (w.x.0.min(x), w.x.1.max(x)),
                    y: (w.y.0.min(y), w.y.1.max(y)),
                },
            });
        }
        w
    }

    /// Grown on every side by `frac` of its size, and by at least `least`;
    /// `None` if the result cannot be drawn (see [`axis::widened`]).
    pub(crate) fn padded(self, frac: f64, least: f64) -> Option<Self> {
        let pad = |(lo, hi): (f64, f64)| {
            let p = ((hi - lo) * frac).max(least);
            axis::widened(lo - p, hi + p, 0.0)
        };
        Some(Window {
            x: pad(self.x)?,
            y: pad(self.y)?,
        })
    }

    /// Grown by `by` on every side, clamped to ±[`axis::LIMIT`] (a region to
    /// look for things in, not necessarily drawable).
    pub(crate) fn grown(self, by: f64) -> Self {
        let grow = |(lo, hi): (f64, f64)| ((lo - by).max(-axis::LIMIT), (hi + by).min(axis::LIMIT));
        Window {
            x: grow(self.x),
            y: grow(self.y),
        }
    }

    /// The larger of the width and the height.
    pub(crate) fn size(&self) -> f64 {
        (self.x.1 - self.x.0).max(self.y.1 - self.y.0)
    }

    /// The centre.
    pub(crate) fn centre(&self) -> Point {
        (
            self.x.0 / 2.0 + self.x.1 / 2.0,
            self.y.0 / 2.0 + self.y.1 / 2.0,
        )
    }

    /// Whether both axes can be drawn.
    pub(crate) fn drawable(&self) -> bool {
        axis::drawable(self.x.0, self.x.1) && axis::drawable(self.y.0, self.y.1)
    }

    /// The shorter side grown so that the window has the pixel aspect `w/h`;
    /// `None` if that is not drawable (it would pass ±[`axis::LIMIT`]).
    pub(crate) fn with_aspect(self, w: f64, h: f64) -> Option<Self> {
        let (dx, dy) = (self.x.1 - self.x.0, self.y.1 - self.y.0);
        let (cx, cy) = self.centre();
        let out = if dx / dy > w / h {
            let dy = dx * h / w;
            Window {
                x: self.x,
                y: (cy - dy / 2.0, cy + dy / 2.0),
            }
        } else {
            let dx = dy * w / h;
            Window {
                x: (cx - dx / 2.0, cx + dx / 2.0),
                y: self.y,
            }
        };
        out.drawable().then_some(out)
    }

    /// Whether `p` lies in the window (borders included).
    pub(crate) fn contains(&self, p: Point) -> bool {
        (self.x.0..=self.x.1).contains(&p.0) && (self.y.0..=self.y.1).contains(&p.1)
    }

    /// The point of the window nearest to `p`.
    pub(crate) fn clamp(&self, p: Point) -> Point {
        (p.0.clamp(self.x.0, self.x.1), p.1.clamp(self.y.0, self.y.1))
    }

    /// The part of segment `p`–`q` inside the window (Liang–Barsky), its ends
    /// exactly `p` and `q` where those are inside; `None` if it misses the
    /// window or an end is not finite.
    fn clip_segment(&self, p: Point, q: Point) -> Option<(Point, Point)> {
        if !(p.0.is_finite() && p.1.is_finite() && q.0.is_finite() && q.1.is_finite()) {
            return None;
        }
        // Where the segment enters and leaves: the parameter, and the border
        // crossed there (axis, value), which the point is then put on exactly
        // (t alone is too coarse for a segment from −10³⁰⁸ to 10³⁰⁸).
        let (mut enter, mut leave) = ((0.0f64, None), (1.0f64, None));
        for (axis, a, b, lo, hi) in [
            (0, p.0, q.0, self.x.0, self.x.1),
            (1, p.1, q.1, self.y.0, self.y.1),
        ] {
            // Halves throughout: q − p may overflow, q/2 − p/2 cannot.
            let d = b / 2.0 - a / 2.0;
            if d == 0.0 {
                if a < lo || a > hi {
                    return None;
                }
                continue;
            }
            let (t_lo, t_hi) = ((lo / 2.0 - a / 2.0) / d, (hi / 2.0 - a / 2.0) / d);
            let ((t_in, b_in), (t_out, b_out)) = if d > 0.0 {
                ((t_lo, lo), (t_hi, hi))
            } else {
                ((t_hi, hi), (t_lo, lo))
            };
            if t_in > enter.0 {
                enter = (t_in, Some((axis, b_in)));
            }
            if t_out < leave.0 {
                leave = (t_out, Some((axis, b_out)));
            }
            if enter.0 > leave.0 || enter.0.is_nan() || leave.0.is_nan() {
                return None;
            }
        }
        let at = |(t, border): (f64, Option<(usize, f64)>)| {
            let Some((axis, bound)) = border else {
                return if t <= 0.0 { p } else { q };
            };
            let mut r = (p.0 * (1.0 - t) + q.0 * t, p.1 * (1.0 - t) + q.1 * t);
            if axis == 0 {
                r.0 = bound;
            } else {
                r.1 = bound;
            }
            self.clamp(r)
        };
        Some((at(enter), at(leave)))
    }

    /// The runs of the polyline `path` inside the window, cut where it
    /// leaves; a path wholly inside comes back unchanged, as one run.
    pub(crate) fn clip(&self, path: &[Point]) -> Vec<Vec<Point>> {
        let mut out: Vec<Vec<Point>> = Vec::new();
        for pair in path.windows(2) {
            let Some((a, b)) = self.clip_segment(pair[0], pair[1]) else {
                continue;
            };
            match out.last_mut() {
                Some(run) if run.last() == Some(&a) => run.push(b),
                _ => out.push(vec![a, b]),
            }
        }
        // A zone touching the border at one point leaves a run of one point.
        out.retain(|run| run.first().is_some_and(|&a| run.iter().any(|&p| p != a)));
        out
    }

    /// `polygon ∩ window` (Sutherland–Hodgman: exact for a convex polygon,
    /// a polygon covering the same area otherwise); a polygon wholly inside
    /// comes back unchanged. Non-finite vertices are left out. `None` if
    /// nothing of it is inside.
    pub(crate) fn fill(&self, polygon: &[Point]) -> Option<Vec<Point>> {
        let mut poly: Vec<Point> = polygon
            .iter()
            .copied()
            .filter(|p| p.0.is_finite() && p.1.is_finite())
            .collect();
        if poly.iter().all(|&p| self.contains(p)) {
            return (poly.len() >= 3).then_some(poly);
        }
        // One window edge at a time: (coordinate index, bound, keep the side above).
        let edges = [
            (0, self.x.0, true),
            (0, self.x.1, false),
            (1, self.y.0, true),
            (1, self.y.1, false),
        ];
        for (axis, bound, above) in edges {
            let coord = |p: &Point| if axis == 0 { p.0 } else { p.1 };
            let inside = |p: &Point| {
                if above {
                    coord(p) >= bound
                } else {
                    coord(p) <= bound
                }
            };
            let crossing = |p: Point, q: Point| {
                let (a, b) = (coord(&p), coord(&q));
                let t = ((bound / 2.0 - a / 2.0) / (b / 2.0 - a / 2.0)).clamp(0.0, 1.0);
                let t = if t.is_nan() { 0.0 } else { t };
                let mut r = (p.0 * (1.0 - t) + q.0 * t, p.1 * (1.0 - t) + q.1 * t);
                if axis == 0 {
                    r.0 = bound;
                } else {
                    r.1 = bound;
                }
                r
            };
            let mut next = Vec::with_capacity(poly.len() + 4);
            for (i, &q) in poly.iter().enumerate() {
                let p = poly[(i + poly.len() - 1) % poly.len()];
                match (inside(&p), inside(&q)) {
                    (true, true) => next.push(q),
                    (true, false) => next.push(crossing(p, q)),
                    (false, true) => {
                        next.push(crossing(p, q));
                        next.push(q);
                    }
                    (false, false) => {}
                }
            }
            poly = next;
            if poly.is_empty() {
                return None;
            }
        }
        let poly: Vec<Point> = poly.into_iter().map(|p| self.clamp(p)).collect();
        (poly.len() >= 3).then_some(poly)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const UNIT: Window = Window {
        x: (0.0, 1.0),
        y: (0.0, 1.0),
    };

    #[test]
    fn a_path_inside_is_kept_whole() {
        let path = [(0.1, 0.1), (0.5, 0.2), (0.5, 0.2), (0.9, 0.9)];
        assert_eq!(UNIT.clip(&path), vec![path.to_vec()]);
    }

    #[test]
    fn a_path_is_cut_at_the_border_where_it_leaves() {
        let path = [(0.5, 0.5), (1.5, 0.5), (1.5, 0.8), (0.5, 0.8)];
        assert_eq!(
            UNIT.clip(&path),
            vec![vec![(0.5, 0.5), (1.0, 0.5)], vec![(1.0, 0.8), (0.5, 0.8)]]
        );
        // Through the window from far outside, with ends near f64::MAX.
        let far = [(-f64::MAX, 0.5), (f64::MAX, 0.5)];
        assert_eq!(UNIT.clip(&far), vec![vec![(0.0, 0.5), (1.0, 0.5)]]);
        assert!(UNIT.clip(&[(2.0, 2.0), (3.0, 3.0)]).is_empty());
        assert!(UNIT.clip(&[(0.5, 0.5), (f64::NAN, 0.5)]).is_empty());
        assert!(UNIT.clip(&[(0.5, 0.5), (f64::INFINITY, 0.5)]).is_empty());
    }

    #[test]
    fn a_filled_zone_is_cut_to_the_window() {
        let inside = [(0.1, 0.1), (0.9, 0.1), (0.5, 0.9)];
        assert_eq!(UNIT.fill(&inside), Some(inside.to_vec()));
        // A huge square around the window is the window.
        let m = 1e308;
        let around = [(-m, -m), (m, -m), (m, m), (-m, m)];
        let mut got = UNIT.fill(&around).unwrap();
        got.sort_by(|a, b| a.partial_cmp(b).unwrap());
        assert_eq!(got, vec![(0.0, 0.0), (0.0, 1.0), (1.0, 0.0), (1.0, 1.0)]);
        // A half plane's worth: the right half of the window.
        let right = [(0.5, -10.0), (10.0, -10.0), (10.0, 10.0), (0.5, 10.0)];
        let got = UNIT.fill(&right).unwrap();
        assert!(
            got.iter().all(|p| p.0 >= 0.5 && UNIT.contains(*p)),
            "{got:?}"
        );
        assert_eq!(UNIT.fill(&[(2.0, 2.0), (3.0, 2.0), (3.0, 3.0)]), None);
    }

    #[test]
    fn windows_that_cannot_be_drawn_are_refused() {
        let w = Window::around([(5.0, 5.0)]).unwrap();
        assert_eq!(
            w.padded(0.04, 0.5),
            Some(Window {
                x: (4.5, 5.5),
                y: (4.5, 5.5)
            })
        );
        assert_eq!(Window::around([(1e300, 0.0), (f64::NAN, 1.0)]), None);
        let near_limit = Window::around([(-axis::LIMIT, 0.0), (axis::LIMIT, 1.0)]).unwrap();
        let padded = near_limit.padded(0.04, 0.5).unwrap();
        assert_eq!(padded.x, (-axis::LIMIT, axis::LIMIT));
        // Widening the short side to the aspect would pass the limit.
        assert_eq!(padded.with_aspect(1.0, 2.0), None);
    }
}
