//! What the benches share: the two robot positions of the paper's scenario.
//!
//! Included by each bench with `mod common;` (a `benches/*.rs` file is its own crate).

#![allow(dead_code)] // each bench uses its own subset

use nsb::Real;
use nsb::nalgebra::{SVector, Vector2};
use nsb::real::lit;

/// The start position `[0, 0]` cm: σ1 ≈ 20.6 cm, outside the detection zone
/// (thr = 10 cm), so the obstacle task is off and only the goal acts.
pub fn outside<T: Real>() -> SVector<T, 2> {
    Vector2::new(lit(0.0), lit(0.0))
}

/// A point of the paper's NSB run at sample k = 53 (2.65 s): σ1 ≈ 7.88 cm < d
/// and heading at the obstacle, so the avoidance task is on (eq. 16) and the
/// null-space projection of eq. (15) is taken.
pub fn inside<T: Real>() -> SVector<T, 2> {
    Vector2::new(lit(13.21289), lit(-0.99097))
}
