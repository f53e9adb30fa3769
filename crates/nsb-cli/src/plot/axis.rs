//! Axis ranges plotters can draw, and their tick labels.
//!
//! plotters asserts on a NaN bound, loops while computing key points when a
//! range's width overflows, and its labels cannot tell apart ticks that
//! differ in the 10th significant digit. So every range handed to it passes
//! [`drawable`]: finite bounds within ±[`LIMIT`], a positive width of at
//! least [`REL`] times the larger bound. Values outside a range are not drawn
//! (the figures say so); nothing is ever scaled to fit.

use plotters::data::float::FloatPrettyPrinter;

/// Largest magnitude drawn on any axis (cm, s, cm/s...): far beyond any
/// sensible scenario, small enough that widths and tick arithmetic cannot
/// overflow and labels stay short.
pub(crate) const LIMIT: f64 = 1e15;

/// Smallest width of a range relative to its larger bound: 4500 distinct
/// `f64` values across the axis at worst, enough for any pixel grid.
pub(crate) const REL: f64 = 1e-12;

/// Whether `lo..hi` can be handed to plotters (see the module docs).
pub(crate) fn drawable(lo: f64, hi: f64) -> bool {
    let scale = lo.abs().max(hi.abs());
    lo.is_finite() && hi.is_finite() && scale <= LIMIT && hi - lo > REL * scale
}

/// Whether `v` is a value an axis can show.
pub(crate) fn in_limit(v: f64) -> bool {
    v.is_finite() && v.abs() <= LIMIT
}

/// `lo..hi` widened about its middle, if needed, to `least` and to the least
/// width [`drawable`] at its magnitude, then clamped to ±[`LIMIT`]; `None`
/// if even that is not drawable (a bound not finite, the middle beyond the
/// limit).
pub(crate) fn widened(lo: f64, hi: f64, least: f64) -> Option<(f64, f64)> {
    if !(lo.is_finite() && hi.is_finite() && lo <= hi) {
        return None;
    }
    let mid = lo / 2.0 + hi / 2.0;
    if mid.abs() > LIMIT {
        return None;
    }
    // Four times the relative floor, so that the range still passes
    // `drawable` after rounding.
    let floor = least.max(4.0 * REL * mid.abs());
    let (lo, hi) = if hi - lo < floor {
        (mid - floor / 2.0, mid + floor / 2.0)
    } else {
        (lo, hi)
    };
    let (lo, hi) = (lo.max(-LIMIT), hi.min(LIMIT));
    drawable(lo, hi).then_some((lo, hi))
}

/// `v` for a label or legend: Rust's shortest form, or scientific notation
/// from 10⁷ up and below 10⁻⁴ (`thr = 1e308`, not 309 digits).
pub(crate) fn short(v: f64) -> String {
    let a = v.abs();
    if a != 0.0 && !(1e-4..1e7).contains(&a) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// Tick labels for an axis spanning `lo..hi`: plotters' own format (at most
/// five decimals) for magnitudes below 10⁷; above, scientific notation with
/// as many digits as the tick spacing needs (plotters would print every
/// digit of 10¹⁴ and round away what tells the ticks apart).
pub(crate) fn labeller(lo: f64, hi: f64) -> impl Fn(&f64) -> String {
    // Ticks are about a tenth of the width apart.
    let step = (hi - lo) / 10.0;
    move |&v| {
        if v.abs() < 1e7 {
            return FloatPrettyPrinter {
                allow_scientific: false,
                min_decimal: 1,
                max_decimal: 5,
            }
            .print(v);
        }
        let digits = (v.abs() / step).log10().ceil().clamp(1.0, 16.0) as usize;
        scientific(v, digits)
    }
}

/// `v` as `m.mmm…e±x` with at most `digits` decimals, trailing zeros dropped
/// (but one decimal kept, like plotters' `10.0`).
fn scientific(v: f64, digits: usize) -> String {
    let s = format!("{v:.digits$e}");
    let Some((mantissa, exponent)) = s.split_once('e') else {
        return s;
    };
    let mut m = mantissa.trim_end_matches('0').to_owned();
    if m.ends_with('.') {
        m.push('0');
    }
    format!("{m}e{exponent}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_finite_bounded_well_conditioned_ranges_are_drawable() {
        assert!(drawable(0.0, 1.0));
        assert!(drawable(-LIMIT, LIMIT));
        assert!(!drawable(0.0, 0.0));
        assert!(!drawable(1.0, 0.0));
        assert!(!drawable(f64::NAN, 1.0));
        assert!(!drawable(0.0, f64::INFINITY));
        assert!(!drawable(-f64::MAX, f64::MAX));
        assert!(!drawable(1e300, 1e300 + 1e290));
        // Representable but not distinguishable on a pixel grid.
        assert!(!drawable(1e12, 1e12 + 1e-3));
    }

    #[test]
    fn widening_makes_a_point_drawable_or_refuses() {
        assert_eq!(widened(5.0, 5.0, 1.0), Some((4.5, 5.5)));
        assert_eq!(widened(0.0, 10.0, 1.0), Some((0.0, 10.0)));
        let (lo, hi) = widened(1e14, 1e14, 0.0).unwrap();
        assert!(drawable(lo, hi) && lo < 1e14 && hi > 1e14);
        assert_eq!(widened(1e300, 1e300, 1.0), None);
        assert_eq!(widened(f64::NAN, 1.0, 1.0), None);
        // Clamped at the limit, still drawable.
        let (lo, hi) = widened(-LIMIT, LIMIT, 1.0).unwrap();
        assert_eq!((lo, hi), (-LIMIT, LIMIT));
    }

    #[test]
    fn labels_tell_close_ticks_apart() {
        let f = labeller(0.0, 40.0);
        assert_eq!(f(&10.0), "10.0");
        assert_eq!(f(&2.5), "2.5");
        let f = labeller(1e9, 1e9 + 10.0);
        assert_eq!(f(&1e9), "1.0e9");
        assert_eq!(f(&(1e9 + 1.0)), "1.000000001e9");
        assert_eq!(labeller(0.0, 1e15)(&5e14), "5.0e14");
        assert_eq!(short(8.0), "8");
        assert_eq!(short(0.25), "0.25");
        assert_eq!(short(1e308), "1e308");
        assert_eq!(short(-2.5e-300), "-2.5e-300");
    }
}
