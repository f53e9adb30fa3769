//! A unicycle's look-ahead point moved as the command says, one time step
//! at a time.
//!
//! The damper's guarantee and the reciprocal split (see the crate docs) are
//! one-step arguments about the controlled point: `p(k+1) = p(k) + v Δt`
//! with `v` the command the inequality pass chose. nsb-core's
//! [`Unicycle`] maps a point velocity `u` to `v = f·u`, `ω = n·u / b`
//! (the continuous-time inverse, `f` the heading, `n` its left normal) and
//! takes a forward-Euler step of the axle and heading. Over a step of
//! `φ = ω Δt` the point then moves by
//!
//! ```text
//! Δp = (v Δt − b (1 − cos φ)) f + b sin φ n,
//! ```
//!
//! short of `u Δt` by `b (1 − cos φ) ≈ b φ² / 2` backwards and
//! `b (φ − sin φ)` sideways; and where a wheel would pass its limit both
//! are scaled by the same factor, cutting the point's speed along the
//! direction the pass chose. A unicycle giving way sideways turns at up
//! to `φ = 0.5` rad a step (look-ahead 0.5 m, wheel base 2 m, 2 m/s,
//! Δt 0.25 s): 0.25 m/s backwards on a command of 1 m/s, and a command of
//! 2 m/s sideways halved. Its neighbours see it do what it did, not what
//! it planned, so neither the damper's nor the pair's constraint holds,
//! and in a dense crowd the robots chatter at `d` instead of passing.
//!
//! So a unicycle's command is taken as the point's displacement over the
//! step: the body is given the `(v, ω)` whose Euler step moves the point by
//! exactly `u Δt` ([`Drive::command`], the discrete inverse), and the
//! inequality pass looks for `u` only among the displacements the wheels
//! can make ([`Drive::planes`]), so that no limit scales it afterwards.

use nsb_core::nalgebra::Vector2;
use nsb_core::robot::Unicycle;

use crate::halfplane::HalfPlane;

/// A unicycle at one heading, for one step: the discrete inverse of its
/// motion and, with a wheel limit, the wheels' reach as half-planes in the
/// point's velocity, `|f·u| + k |n·u| ≤ W`.
#[derive(Clone, Copy, Debug)]
pub(super) struct Drive {
    /// The heading `f` and its left normal `n`.
    forward: Vector2<f64>,
    left: Vector2<f64>,
    /// The look-ahead `b`.
    look_ahead: f64,
    dt: f64,
    reach: Option<Reach>,
}

/// The wheels' reach: `|f·u| + weight |n·u| ≤ limit`.
#[derive(Clone, Copy, Debug)]
struct Reach {
    /// The weight `k = W Δt / y_m` of the sideways speed, `y_m` the widest
    /// sideways step the wheels make exactly (see [`Drive::of`]).
    weight: f64,
    /// The wheels' ground speed limit `W`.
    limit: f64,
}

impl Drive {
    /// Unicycle `u` over a step `dt`; without a wheel limit (or with one
    /// too small for a finite weight) it has no reach, and the speed disc
    /// alone bounds the command.
    ///
    /// The discrete inverse of a displacement `(x, y)` (along `f`, along
    /// `n`) turns by `φ = asin(y / b)` and drives `s = x + b (1 − cos φ)`;
    /// the wheels run at `(s ± φ L/2) / Δt`. So the displacements within
    /// the limit are those with `|x + c(y)| + φ(y) L/2 ≤ W Δt`, where
    /// `c = b (1 − cos φ)`, and `|x| + g(y) ≤ W Δt` with
    /// `g(y) = c(y) + φ(y) L/2` is among them. `g` is convex with
    /// `g(0) = 0`, so below its chord: `|x| + g(y_m) |y| / y_m ≤ W Δt`
    /// holds for every displacement of the diamond `|x| + W Δt |y| / y_m ≤
    /// W Δt` if `g(y_m) ≤ W Δt`. `y_m = b sin φ_m`, with `φ_m` the root of
    /// `φ L/2 + b φ² / 2 = W Δt` (`1 − cos φ ≤ φ² / 2`), at most 1.5 rad
    /// (below π/2, so that `y_m < b` and the inverse exists).
    pub(super) fn of(u: &Unicycle<f64>, dt: f64) -> Self {
        let (s, c) = u.heading().sin_cos();
        let b = u.look_ahead();
        let reach = u.max_wheel_speed().and_then(|limit| {
            let (half, step) = (0.5 * u.wheel_base(), limit * dt);
            // The root without the cancellation of `(√(h² + 2 b s) − h) / b`
            // (a tiny look-ahead would make it 0).
            let turn = 2.0 * step / (half + (half * half + 2.0 * b * step).sqrt());
            let weight = step / (b * turn.min(1.5).sin());
            weight.is_finite().then_some(Reach { weight, limit })
        });
        Self {
            forward: Vector2::new(c, s),
            left: Vector2::new(-s, c),
            look_ahead: b,
            dt,
            reach,
        }
    }

    /// `v` scaled into the wheels' reach (direction kept, as the wheel limit
    /// scales a command).
    pub(super) fn clip(&self, v: Vector2<f64>) -> Vector2<f64> {
        let Some(Reach { weight, limit }) = self.reach else {
            return v;
        };
        let need = self.forward.dot(&v).abs() + weight * self.left.dot(&v).abs();
        if need > limit { v * (limit / need) } else { v }
    }

    /// The four sides of the reach, `n_j · u ≥ b_j` (none without one):
    /// taken before every damper, so that the pass meets the dampers with
    /// what the wheels do.
    pub(super) fn planes(&self) -> impl Iterator<Item = HalfPlane> + '_ {
        self.reach
            .into_iter()
            .flat_map(move |Reach { weight, limit }| {
                let norm = (1.0 + weight * weight).sqrt();
                [(1.0, 1.0), (1.0, -1.0), (-1.0, 1.0), (-1.0, -1.0)].map(move |(a, s)| HalfPlane {
                    normal: -(self.forward * a + self.left * (s * weight)) / norm,
                    bound: -limit / norm,
                })
            })
    }

    /// The command whose forward-Euler step moves the look-ahead point by
    /// exactly `v dt`: `ω Δt = φ = asin(y / b)` and `v Δt = x + b (1 − cos φ)`
    /// for the displacement `(x, y) = (f·v, n·v) Δt`, given as the point
    /// velocity nsb-core's [`Unicycle`] maps to that `(v, ω)`. Within the
    /// reach the wheels need no scaling. A sideways step of `b` or more
    /// has no inverse (only without a reach: the reach keeps `|y| < b`);
    /// `v` is given as it is then.
    pub(super) fn command(&self, v: Vector2<f64>) -> Vector2<f64> {
        let (b, dt) = (self.look_ahead, self.dt);
        let (x, y) = (self.forward.dot(&v) * dt, self.left.dot(&v) * dt);
        if y.abs() >= b {
            return v;
        }
        let turn = (y / b).asin();
        let drive = x + b * (1.0 - turn.cos());
        self.forward * (drive / dt) + self.left * (b * turn / dt)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nsb_core::prelude::*;

    fn robot(heading: f64) -> Unicycle<f64> {
        Unicycle::with_point_at(Vector2::new(3.0, -1.0), heading, 0.5, 2.0)
            .unwrap()
            .with_max_wheel_speed(2.0)
            .unwrap()
    }

    /// Every velocity of the reach, on its sides and inside, moves the
    /// point by exactly `v Δt` within the wheel limit.
    #[test]
    fn the_point_moves_as_commanded() {
        let dt = 0.25;
        for h in 0..12 {
            let heading = -3.0 + 0.5 * f64::from(h);
            for a in 0..48 {
                let angle = std::f64::consts::TAU * f64::from(a) / 48.0;
                for scale in [0.3, 1.0, 3.0] {
                    let mut r = robot(heading);
                    let drive = Drive::of(&r, dt);
                    let v = drive.clip(Vector2::new(angle.cos(), angle.sin()) * scale);
                    for plane in drive.planes() {
                        assert!(!plane.violated(&v), "{v} outside the reach");
                    }
                    let from = r.position();
                    r.apply(&drive.command(v), dt);
                    let moved = (r.position() - from) / dt;
                    assert!((moved - v).norm() < 1e-12, "{moved} for {v}");
                    let w = r.wheels();
                    assert!(
                        w.left.abs().max(w.right.abs()) <= 2.0 * (1.0 + 1e-12),
                        "{w:?}"
                    );
                }
            }
        }
    }

    /// The sides reach the wheel limit: full speed ahead, and sideways as
    /// far as the bound of [`Drive::of`] lets the point go.
    #[test]
    fn the_reach_is_the_wheels() {
        let dt = 0.25;
        let r = robot(0.0);
        let drive = Drive::of(&r, dt);
        assert!((drive.clip(Vector2::new(5.0, 0.0)) - Vector2::new(2.0, 0.0)).norm() < 1e-12);
        let side = drive.clip(Vector2::new(0.0, 5.0));
        let mut moved = r;
        moved.apply(&drive.command(side), dt);
        let w = moved.wheels();
        // Within 2 % of the limit: the chord of a nearly straight `g`.
        assert!(w.right > 1.96 && w.right <= 2.0, "{w:?}");
    }

    /// A tiny look-ahead on a long axle keeps a finite reach: the root's
    /// textbook form `(√(h² + 2 b s) − h) / b` cancels to 0 there, which
    /// made the weight infinite and the planes' normals NaN.
    #[test]
    fn a_tiny_look_ahead_keeps_a_finite_reach() {
        let r = Unicycle::with_point_at(Vector2::zeros(), 0.3, 1e-9, 20.0)
            .unwrap()
            .with_max_wheel_speed(4e-6)
            .unwrap();
        let drive = Drive::of(&r, 0.25);
        assert!(drive.reach.is_some());
        for plane in drive.planes() {
            assert!(
                plane
                    .normal
                    .iter()
                    .chain([&plane.bound])
                    .all(|x| x.is_finite()),
                "{plane:?}"
            );
        }
        let v = drive.clip(Vector2::new(1.0, 1.0));
        assert!(v.iter().all(|x| x.is_finite()) && v.norm() > 0.0, "{v}");
    }
}
