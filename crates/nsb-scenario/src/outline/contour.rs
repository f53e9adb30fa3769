//! The outline of a zone `σ < offset` around a concave shape, traced on a
//! grid (marching squares): the convex hull of discs that serves convex
//! shapes would fill a concave one's notches.

use std::collections::HashMap;

use nsb_core::nalgebra::Vector2;

use crate::PlanarShape;

/// Cells along the longer side of the traced box.
const CELLS: usize = 240;

/// A grid edge: the cell corner it starts at and whether it runs along x.
type Edge = (usize, usize, bool);

/// The longest closed curve where `σ = offset` around `shape`, closed
/// (first point repeated); empty if there is none.
pub(super) fn contour(shape: &PlanarShape, offset: f64) -> Vec<(f64, f64)> {
    let reach = offset + shape.radius();
    let v = shape.outline();
    let (mut lo, mut hi) = (
        Vector2::new(f64::INFINITY, f64::INFINITY),
        Vector2::new(f64::NEG_INFINITY, f64::NEG_INFINITY),
    );
    for p in v {
        lo = lo.inf(p);
        hi = hi.sup(p);
    }
    let margin = reach * 1.2 + (hi - lo).max() * 0.02 + f64::EPSILON;
    let (lo, hi) = (lo.add_scalar(-margin), hi.add_scalar(margin));
    let h = (hi - lo).max() / CELLS as f64;
    if !(h.is_finite() && h > 0.0) {
        return Vec::new();
    }
    let (nx, ny) = (
        ((hi.x - lo.x) / h).ceil() as usize + 1,
        ((hi.y - lo.y) / h).ceil() as usize + 1,
    );
    let at = |i: usize, j: usize| Vector2::new(lo.x + i as f64 * h, lo.y + j as f64 * h);
    let f: Vec<f64> = (0..ny)
        .flat_map(|j| (0..nx).map(move |i| (i, j)))
        .map(|(i, j)| shape.nearest(&at(i, j)).clearance - offset)
        .collect();
    let value = |i: usize, j: usize| f[j * nx + i];
    // Where the zero crossing lies on an edge (linear between its ends).
    let point = |(i, j, along_x): Edge| {
        let (a, b) = if along_x {
            ((i, j), (i + 1, j))
        } else {
            ((i, j), (i, j + 1))
        };
        let (fa, fb) = (value(a.0, a.1), value(b.0, b.1));
        let t = if fa == fb {
            0.5
        } else {
            (fa / (fa - fb)).clamp(0.0, 1.0)
        };
        let p = at(a.0, a.1) + (at(b.0, b.1) - at(a.0, a.1)) * t;
        (p.x, p.y)
    };
    let mut next: HashMap<Edge, Vec<Edge>> = HashMap::new();
    let mut link = |a: Edge, b: Edge| {
        next.entry(a).or_default().push(b);
        next.entry(b).or_default().push(a);
    };
    for j in 0..ny - 1 {
        for i in 0..nx - 1 {
            let inside = |i, j| value(i, j) < 0.0;
            let case = (inside(i, j) as u8)
                | (inside(i + 1, j) as u8) << 1
                | (inside(i + 1, j + 1) as u8) << 2
                | (inside(i, j + 1) as u8) << 3;
            let (s, e, n, w) = (
                (i, j, true),
                (i + 1, j, false),
                (i, j + 1, true),
                (i, j, false),
            );
            let centre =
                (value(i, j) + value(i + 1, j) + value(i + 1, j + 1) + value(i, j + 1)) < 0.0;
            match case {
                1 | 14 => link(w, s),
                2 | 13 => link(s, e),
                3 | 12 => link(w, e),
                4 | 11 => link(e, n),
                6 | 9 => link(s, n),
                7 | 8 => link(w, n),
                5 | 10 => {
                    // A saddle: the centre's side decides which corners join.
                    if (case == 5) == centre {
                        link(w, n);
                        link(s, e);
                    } else {
                        link(w, s);
                        link(e, n);
                    }
                }
                _ => {}
            }
        }
    }
    // Walk each loop; keep the longest.
    let mut seen = std::collections::HashSet::new();
    let mut best: Vec<Edge> = Vec::new();
    let mut starts: Vec<Edge> = next.keys().copied().collect();
    starts.sort_unstable();
    for start in starts {
        if !seen.insert(start) {
            continue;
        }
        let mut chain = vec![start];
        let (mut prev, mut cur) = (start, start);
        while let Some(&step) = next[&cur]
            .iter()
            .find(|&&e| e != prev && !seen.contains(&e))
        {
            seen.insert(step);
            chain.push(step);
            (prev, cur) = (cur, step);
        }
        if chain.len() > best.len() {
            best = chain;
        }
    }
    let mut out: Vec<(f64, f64)> = best.into_iter().map(point).collect();
    if let Some(&first) = out.first() {
        out.push(first);
    }
    out
}
