//! The controller's speed limit: [`saturate`] at a fixed `max`, with the one
//! case it can answer without a square root worked out once, from `max`.

use nalgebra::SVector;

use crate::linalg::saturate;
use crate::real::{Real, sqrt};

/// A norm saturation at `max` that knows which squared norms above `max²`
/// still have the root `max`: `(fl(max²), top]`. For those, [`saturate`]'s
/// factor `max / √‖v‖²` is exactly 1, so `v` comes back unchanged without
/// the square root and the division. That is the common case of a command
/// that is the go-to-goal velocity, itself saturated at the same speed
/// (`‖v‖²` lands a rounding error above `max²` about a third of the time,
/// and its root is `max` in about 60 % of those).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Limit<T> {
    max: T,
    /// The largest `x ≥ fl(max²)` found with `√x = max` (and `fl(max²)` itself
    /// if even its root is not `max`, which leaves the shortcut empty).
    top: T,
}

impl<T: Real> Limit<T> {
    /// The saturation at `max`.
    pub(crate) fn new(max: T) -> Self {
        let square = max * max;
        let mut top = square;
        // `sqrt` is correctly rounded, so monotone: every x in [fl(max²), top]
        // has the root `max` once both ends have it. Steps of at most two ulps
        // may stop early, which only shortens the range.
        if max > T::zero() && square.is_finite() && sqrt(square) == max {
            for _ in 0..8 {
                let next = top + top * T::default_epsilon();
                if next > top && next.is_finite() && sqrt(next) == max {
                    top = next;
                } else {
                    break;
                }
            }
        }
        Self { max, top }
    }

    /// The limit `max`.
    pub(crate) fn max(&self) -> T {
        self.max
    }

    /// `saturate(v, max)`, bit for bit.
    #[inline]
    pub(crate) fn apply<const N: usize>(&self, v: SVector<T, N>) -> SVector<T, N> {
        let n2 = v.norm_squared();
        if n2 > self.max * self.max && n2 <= self.top {
            return v;
        }
        saturate(v, self.max)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector2;

    /// The shortcut gives `saturate`'s bits, around the limit where it acts,
    /// for limits of several magnitudes in both precisions, and it does act.
    #[test]
    fn apply_is_saturate_bit_for_bit() {
        fn check<T: Real>(max: T, hits: &mut usize) {
            let limit = Limit::new(max);
            for k in 0..4000 {
                let angle: T = crate::real::lit(f64::from(k) * 0.618_034);
                let u = Vector2::new(angle.cos(), angle.sin());
                // Saturated at `max` first, as a go-to-goal velocity is: its
                // norm is `max` to rounding. Then a few scales around 1.
                let v = saturate(u * crate::real::lit::<T>(1.0 + f64::from(k % 7)), max);
                for s in [1.0, 1.0 + 1e-12, 1.0 - 1e-12, 0.5, 3.0] {
                    let w = v * crate::real::lit::<T>(s);
                    let n2 = w.norm_squared();
                    *hits += usize::from(n2 > max * max && n2 <= limit.top);
                    assert_eq!(limit.apply(w), saturate(w, max), "{max:?} {w:?}");
                }
            }
            assert_eq!(
                limit.apply(Vector2::new(T::max_value().unwrap(), T::zero())),
                saturate(Vector2::new(T::max_value().unwrap(), T::zero()), max)
            );
        }
        let mut hits = 0;
        for max in [5.0_f64, 1.0, 0.3, 7.77, 1e-3, 12345.678] {
            check(max, &mut hits);
        }
        let mut hits32 = 0;
        for max in [5.0_f32, 1.0, 0.3, 7.77, 1e-3] {
            check(max, &mut hits32);
        }
        assert!(hits > 1000 && hits32 > 500, "{hits} {hits32}");
    }
}
