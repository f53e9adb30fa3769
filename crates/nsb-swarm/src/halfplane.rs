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
///
/// Seidel's incremental linear program, as RVO2's `linearProgram2` with
/// `directionOpt`: start at full speed along the normal; a taken plane that
/// the point violates has the optimum over the planes up to it on its line
/// (the region is convex and the objective linear), so the point moves to
/// the end of that line's feasible segment furthest along the normal. Each
/// violated plane costs one clip per plane before it, where enumerating
/// every corner cost one per pair (a crowd's squeezed robot calls this about
/// once a step, with four or five planes taken).
fn best_effort(
    h: &HalfPlane,
    taken: &[HalfPlane],
    current: Vector2<f64>,
    max_speed: f64,
) -> Vector2<f64> {
    let mut best = h.normal * max_speed;
    for (j, g) in taken.iter().enumerate() {
        if g.violated(&best) {
            // Empty only by rounding: `current` lies in the region.
            let Some((p, d, lo, hi)) = chord(g, &taken[..j], max_speed) else {
                return current;
            };
            best = p + d * if h.normal.dot(&d) > 0.0 { hi } else { lo };
        }
    }
    // Rounding may leave the point a hair worse than where the robot is.
    if h.normal.dot(&best) > h.normal.dot(&current) {
        best
    } else {
        current
    }
}

/// The part of `h`'s boundary line within the disc and the planes `taken`,
/// as `p + t d` for `t` in `[lo, hi]`; `None` if there is none.
fn chord(
    h: &HalfPlane,
    taken: &[HalfPlane],
    max_speed: f64,
) -> Option<(Vector2<f64>, Vector2<f64>, f64, f64)> {
    let (p, d, mut lo, mut hi) = line_in_disc(h, max_speed)?;
    for g in taken {
        (lo, hi) = clip(g, &p, &d, lo, hi)?;
    }
    Some((p, d, lo, hi))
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
    let (p, d, lo, hi) = chord(h, taken, max_speed)?;
    let t = d.dot(&(preferred - p)).clamp(lo, hi);
    Some(p + d * t)
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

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

    /// The brute force [`best_effort`] replaces: the optimum of a linear
    /// objective over a convex region is its point along the objective's
    /// direction or a corner, an end of some plane's chord within the others.
    fn best_by_corners(
        h: &HalfPlane,
        taken: &[HalfPlane],
        current: Vector2<f64>,
        max_speed: f64,
    ) -> f64 {
        let fits = |w: &Vector2<f64>| {
            w.norm() <= max_speed + 1e-9 && taken.iter().all(|g| g.normal.dot(w) >= g.bound - 1e-9)
        };
        let mut ends = vec![current, h.normal * max_speed];
        for (j, g) in taken.iter().enumerate() {
            let others: Vec<HalfPlane> = taken
                .iter()
                .enumerate()
                .filter(|&(k, _)| k != j)
                .map(|(_, g)| *g)
                .collect();
            if let Some((p, d, lo, hi)) = chord(g, &others, max_speed) {
                ends.extend([p + d * lo, p + d * hi]);
            }
        }
        ends.iter()
            .filter(|w| fits(w))
            .map(|w| h.normal.dot(w))
            .fold(f64::NEG_INFINITY, f64::max)
    }

    proptest! {
        /// Up to twelve planes through or short of a point in the disc (so
        /// the region is never empty, as in `solve`, whose `current` meets
        /// every plane taken): the incremental program lands in the region
        /// and goes as far along the normal as the best corner.
        #[test]
        fn best_effort_is_the_best_corner(
            (fraction, heading) in (0.0f64..1.0, -3.2f64..3.2),
            planes in prop::collection::vec((-3.2f64..3.2, 0.0f64..1.5), 0..12),
            angle in -3.2f64..3.2,
            max_speed in 0.1f64..5.0,
        ) {
            let current = Vector2::new(heading.cos(), heading.sin()) * (fraction * max_speed);
            let taken: Vec<HalfPlane> = planes
                .iter()
                .map(|&(a, slack)| {
                    let normal = Vector2::new(a.cos(), a.sin());
                    HalfPlane { normal, bound: normal.dot(&current) - slack * max_speed }
                })
                .collect();
            let h = plane(angle, 2.0 * max_speed);
            let v = best_effort(&h, &taken, current, max_speed);
            prop_assert!(v.norm() <= max_speed * (1.0 + 1e-9), "{v} outside the disc");
            for g in &taken {
                prop_assert!(g.normal.dot(&v) >= g.bound - 1e-9, "{v} outside {g:?}");
            }
            let best = best_by_corners(&h, &taken, current, max_speed);
            prop_assert!(h.normal.dot(&v) >= best - 1e-9 * max_speed, "{} short of {best}", h.normal.dot(&v));
        }
    }
}
