//! The keep-apart level as inequalities, in priority order: the velocity
//! closest to the NSB command that satisfies the damper half-planes
//! `n_j · v ≥ b_j` within the speed disc `|v| ≤ V`, highest priority first.
//!
//! NSB's projection (eq. 8) enforces one active distance task exactly; with
//! several, a level's projection can undo the one below it (two neighbours on
//! either side squeeze a robot between nearly opposite normals). The damper
//! constraints are half-planes in velocity space, so the exact answer is a
//! tiny linear-constraint problem in the plane, solved incrementally (Seidel;
//! as RVO2's `linearProgram2` solves its ORCA lines): the current velocity is
//! kept while it satisfies the next constraint, else moved to the best point
//! on that constraint's line within the constraints already taken. A
//! constraint that cannot be met together with the ones above it is relaxed
//! (left out), so higher priorities hold, as in NSB: the hierarchy of
//! inequality tasks of Kanoun, Lamiraux & Wieber (2011), in two dimensions.

use nsb_core::nalgebra::Vector2;

/// One damper half-plane: `normal · v ≥ bound`, `normal` a unit vector.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct HalfPlane {
    pub normal: Vector2<f64>,
    pub bound: f64,
}

impl HalfPlane {
    /// Whether `v` lies outside the half-plane (beyond the solver's tolerance).
    #[inline]
    pub(crate) fn violated(&self, v: &Vector2<f64>) -> bool {
        self.normal.dot(v) < self.bound - EPS
    }
}

const EPS: f64 = 1e-12;

/// The most half-planes [`solve`] takes (two per keep-apart level: the
/// contact guard and the damper; four sides of a unicycle's wheel reach);
/// any beyond are left out.
pub(crate) const MAX_PLANES: usize = 2 * crate::options::MAX_TASKS + 4;

/// `preferred` clipped to the speed disc `|v| ≤ max_speed`: where [`solve`] starts.
#[inline]
pub(crate) fn into_disc(preferred: Vector2<f64>, max_speed: f64) -> Vector2<f64> {
    if preferred.norm_squared() > max_speed * max_speed {
        preferred * (max_speed / preferred.norm())
    } else {
        preferred
    }
}

/// The velocity closest to `preferred` (clipped to the disc) that satisfies
/// `planes` in order; a plane that cannot hold with those before it is met
/// as nearly as they allow (its deficit minimised), and that level is then
/// kept for the planes after it: its bound in `planes` becomes the one met.
pub(crate) fn solve(
    preferred: Vector2<f64>,
    planes: &mut [HalfPlane],
    max_speed: f64,
) -> Vector2<f64> {
    let mut v = into_disc(preferred, max_speed);
    for count in 0..planes.len().min(MAX_PLANES) {
        let (taken, rest) = planes.split_at_mut(count);
        let h = &mut rest[0];
        if h.violated(&v) {
            match on_line(h, taken, preferred, max_speed) {
                Some(w) => v = w,
                None => {
                    v = best_effort(h, taken, v, max_speed);
                    h.bound = h.normal.dot(&v);
                }
            }
        }
    }
    v
}

/// The velocity within the disc and `taken` that goes furthest along
/// `h.normal` (`current` satisfies `taken` and is the fallback): the robot
/// leaves an overlap as fast as the constraints above it let it.
fn best_effort(
    h: &HalfPlane,
    taken: &[HalfPlane],
    current: Vector2<f64>,
    max_speed: f64,
) -> Vector2<f64> {
    let fits = |w: &Vector2<f64>| taken.iter().all(|g| g.normal.dot(w) >= g.bound - 1e-9);
    let mut best = current;
    let mut consider = |w: Vector2<f64>| {
        if h.normal.dot(&w) > h.normal.dot(&best) && fits(&w) {
            best = w;
        }
    };
    consider(h.normal * max_speed);
    // Otherwise the optimum is a corner: an end of some taken line's feasible segment.
    for (j, g) in taken.iter().enumerate() {
        if let Some((a, b)) = segment(g, &taken[..j], &taken[j + 1..], max_speed) {
            consider(a);
            consider(b);
        }
    }
    best
}

/// The part of `h`'s boundary line within the disc and the `others`, as its two ends.
fn segment(
    h: &HalfPlane,
    before: &[HalfPlane],
    after: &[HalfPlane],
    max_speed: f64,
) -> Option<(Vector2<f64>, Vector2<f64>)> {
    let (p, d, mut lo, mut hi) = line_in_disc(h, max_speed)?;
    // Two loops, not a chain: the same clips in the same order, without the
    // chain's test per plane (this is the inner loop of a crowd's pass).
    for g in before {
        (lo, hi) = clip(g, &p, &d, lo, hi)?;
    }
    for g in after {
        (lo, hi) = clip(g, &p, &d, lo, hi)?;
    }
    Some((p + d * lo, p + d * hi))
}

/// The line `h.normal · v = h.bound` as `p + t d` and its range of `t` within the disc.
fn line_in_disc(h: &HalfPlane, max_speed: f64) -> Option<(Vector2<f64>, Vector2<f64>, f64, f64)> {
    let p = h.normal * h.bound;
    let d = Vector2::new(-h.normal.y, h.normal.x);
    let pd = p.dot(&d);
    let disc = pd * pd - p.norm_squared() + max_speed * max_speed;
    if disc < 0.0 {
        return None;
    }
    let root = disc.sqrt();
    Some((p, d, -pd - root, -pd + root))
}

/// The range `[lo, hi]` of `t` narrowed to where `p + t d` satisfies `g`.
fn clip(g: &HalfPlane, p: &Vector2<f64>, d: &Vector2<f64>, lo: f64, hi: f64) -> Option<(f64, f64)> {
    let slope = g.normal.dot(d);
    let need = g.bound - g.normal.dot(p);
    if slope.abs() <= EPS {
        return (need <= EPS).then_some((lo, hi));
    }
    let t = need / slope;
    let (lo, hi) = if slope > 0.0 {
        (lo.max(t), hi)
    } else {
        (lo, hi.min(t))
    };
    (lo <= hi).then_some((lo, hi))
}

/// The point of `h`'s boundary line closest to `preferred`, within the disc
/// and the planes `taken`; `None` if there is none.
fn on_line(
    h: &HalfPlane,
    taken: &[HalfPlane],
    preferred: Vector2<f64>,
    max_speed: f64,
) -> Option<Vector2<f64>> {
    let (p, d, mut lo, mut hi) = line_in_disc(h, max_speed)?;
    for g in taken {
        (lo, hi) = clip(g, &p, &d, lo, hi)?;
    }
    let t = d.dot(&(preferred - p)).clamp(lo, hi);
    Some(p + d * t)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn plane(angle: f64, bound: f64) -> HalfPlane {
        HalfPlane {
            normal: Vector2::new(angle.cos(), angle.sin()),
            bound,
        }
    }

    /// A robot squeezed between two neighbours whose normals are nearly
    /// opposite (the ring of the circle swap) gets the one velocity that
    /// satisfies both, where sequential projections zig-zag.
    #[test]
    fn squeeze_is_solved_exactly() {
        let eps = 0.0125;
        let planes = [plane(eps, -0.01), plane(std::f64::consts::PI - eps, -0.01)];
        let v = solve(Vector2::new(0.0, -2.0), &mut planes.clone(), 2.0);
        for h in &planes {
            assert!(h.normal.dot(&v) >= h.bound - 1e-9, "{v}");
        }
        assert!(v.norm() <= 2.0 + 1e-12);
        // The best such velocity: the vertex, straight down at 0.01 / sin(eps).
        assert!(
            (v - Vector2::new(0.0, -0.01 / eps.sin())).norm() < 1e-9,
            "{v}"
        );
    }

    /// A plane that cannot hold with the ones above it is met as nearly as
    /// they allow (here: the robot stays on the first plane's line, as far
    /// along the second's normal as the disc lets it); the rest hold.
    #[test]
    fn lower_priority_gives_way() {
        let planes = [plane(0.0, 1.0), plane(2.5, 1.5), plane(1.5, -3.0)];
        let v = solve(Vector2::new(-1.0, 0.0), &mut planes.clone(), 2.0);
        assert!(v.x >= 1.0 - 1e-12, "{v}");
        let best = Vector2::new(1.0, 3.0_f64.sqrt());
        assert!((v - best).norm() < 1e-9, "{v}");
        assert!(planes[2].normal.dot(&v) >= -3.0);
        // Infeasible on its own: flee at full speed along its normal.
        let v = solve(Vector2::new(0.0, 0.0), &mut [plane(0.0, 5.0)], 2.0);
        assert!((v - Vector2::new(2.0, 0.0)).norm() < 1e-12);
        // Unconstrained: the preferred velocity, clipped to the disc.
        let v = solve(Vector2::new(3.0, 4.0), &mut [], 1.0);
        assert!((v - Vector2::new(0.6, 0.8)).norm() < 1e-15, "{v}");
    }
}
