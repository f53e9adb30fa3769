//! Obstacles from what a robot senses: at most K obstacle points from a
//! planar range scan (a 2-D lidar, as ROS's `LaserScan` and IR-SIM give it),
//! without allocation.
//!
//! # The rule
//! 1. A beam's return `r` counts if it is finite, positive,
//!    `range_min ≤ r` and `r < range_max` (NaN, ±∞, max-range "no hit" and
//!    short readings are ignored). Beam `i` points at
//!    `heading + angle_min + i · angle_increment`.
//! 2. The counted returns, in beam order, form clusters: a return whose hit
//!    point is farther than `gap + r·sin Δθ / sin(λ − Δθ)` from the previous
//!    counted return's (range `r`, `Δθ = |angle_increment|`) starts a new
//!    cluster (ignored beams in between neither split nor join). The second
//!    term is the adaptive breakpoint of Borges & Aldon (2004) with
//!    `λ = 10°`: the spacing of consecutive hits on a surface seen at 10°
//!    from grazing, so that a wall stays one cluster far along it (it is 0
//!    for scans coarser than λ). A scan
//!    that goes all the way round (`|angle_increment| · beams ≥ 2π`) joins its
//!    last cluster to its first when they are within `gap` across the seam.
//! 3. Each cluster gives one point: its nearest return (the lowest beam on a
//!    tie). The K nearest of those points are kept, nearest first (lowest
//!    beam on a tie), K the length of the caller's buffer.
//!
//! So a wall gives one point (its foot, where the robot is nearest), a corner
//! one, two robots side by side two, as long as `gap` is below the space
//! between them; give `gap` about the robots' diameter.
//!
//! # Example
//! ```
//! use nsb_core::scan::{Scan, ScanPoint};
//! use nsb_core::nalgebra::Vector2;
//! // Three beams at -90°, 0°, 90°: a hit ahead, nothing on the sides.
//! let ranges = [f64::INFINITY, 2.0, 10.0];
//! let scan = Scan::new(-core::f64::consts::FRAC_PI_2, core::f64::consts::FRAC_PI_2, &ranges, 10.0).unwrap();
//! let mut out = [ScanPoint::default(); 4];
//! let points = scan.obstacle_points(&Vector2::new(1.0, 1.0), 0.0, 0.5, &mut out).unwrap();
//! assert_eq!(points.len(), 1);
//! assert!((points[0].point - Vector2::new(3.0, 1.0)).norm() < 1e-12);
//! ```

use nalgebra::Vector2;

use crate::error::{Error, Param};
use crate::limits::check;
use crate::real::{Real, lit, to_f64};

/// A planar range scan: beam angles in the sensor's frame, one range per beam.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Scan<'a, T: Real> {
    angle_min: T,
    angle_increment: T,
    ranges: &'a [T],
    range_min: T,
    range_max: T,
}

/// One obstacle point chosen from a scan.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ScanPoint<T: Real> {
    /// Where the beam hit, in the frame of the pose given.
    pub point: Vector2<T>,
    /// The range measured.
    pub range: T,
    /// The beam's index in `ranges`.
    pub beam: usize,
}

impl<T: Real> Default for ScanPoint<T> {
    fn default() -> Self {
        Self {
            point: Vector2::zeros(),
            range: T::zero(),
            beam: 0,
        }
    }
}

impl<'a, T: Real> Scan<'a, T> {
    /// A scan with beams from `angle_min` every `angle_increment` (rad, ≠ 0,
    /// negative for clockwise), `ranges` one per beam, and `range_max > 0`;
    /// `range_min` 0.
    pub fn new(
        angle_min: T,
        angle_increment: T,
        ranges: &'a [T],
        range_max: T,
    ) -> Result<Self, Error> {
        let angle_increment = check(angle_increment, Param::AngleIncrement)?;
        if angle_increment == T::zero() {
            return Err(Error::OutOfRange {
                param: Param::AngleIncrement,
                value: 0.0,
            });
        }
        Ok(Self {
            angle_min: check(angle_min, Param::AngleMin)?,
            angle_increment,
            ranges,
            range_min: T::zero(),
            range_max: check(range_max, Param::RangeMax)?,
        })
    }

    /// Ignores returns shorter than `range_min` (`0 ≤ range_min < range_max`).
    pub fn with_range_min(mut self, range_min: T) -> Result<Self, Error> {
        let range_min = check(range_min, Param::RangeMin)?;
        if range_min >= self.range_max {
            return Err(Error::OutOfRange {
                param: Param::RangeMin,
                value: to_f64(range_min),
            });
        }
        self.range_min = range_min;
        Ok(self)
    }

    /// Whether beam `i`'s return counts (rule 1 of the [module docs](self)).
    fn counts(&self, r: T) -> bool {
        r.is_finite() && r > T::zero() && r >= self.range_min && r < self.range_max
    }

    /// The obstacle points of the scan seen from a sensor at `position` with
    /// `heading` (rad), clusters split at `gap > 0`: at most `out.len()`,
    /// nearest first (the rule of the [module docs](self)). The points are in
    /// the frame of `position`.
    pub fn obstacle_points<'o>(
        &self,
        position: &Vector2<T>,
        heading: T,
        gap: T,
        out: &'o mut [ScanPoint<T>],
    ) -> Result<&'o [ScanPoint<T>], Error> {
        let gap = check(gap, Param::Gap)?;
        let heading = check(heading, Param::Heading)?;
        let hit = |beam: usize, range: T| {
            let a = heading + self.angle_min + self.angle_increment * lit::<T>(beam as f64);
            ScanPoint {
                point: position + Vector2::new(a.cos(), a.sin()) * range,
                range,
                beam,
            }
        };
        let mut kept = Kept { out, len: 0 };
        let step = self.angle_increment.abs();
        let lambda = lit::<T>(10.0_f64.to_radians());
        let spread = if step < lambda {
            step.sin() / (lambda - step).sin()
        } else {
            T::zero()
        };
        // The first cluster waits until the end: a full turn may join the last to it.
        let mut first: Option<ScanPoint<T>> = None;
        let mut current: Option<ScanPoint<T>> = None;
        let mut last: Option<ScanPoint<T>> = None;
        let mut first_done = false;
        for (beam, &range) in self.ranges.iter().enumerate() {
            if !self.counts(range) {
                continue;
            }
            let p = hit(beam, range);
            let split = last.is_some_and(|q| (p.point - q.point).norm() > gap + q.range * spread);
            if let Some(c) = current.filter(|_| split) {
                if first_done {
                    kept.offer(c);
                } else {
                    first = Some(c);
                    first_done = true;
                }
                current = None;
            }
            current = Some(match current {
                Some(c) if c.range <= p.range => c,
                _ => p,
            });
            last = Some(p);
        }
        let turn = self.angle_increment.abs() * lit::<T>(self.ranges.len() as f64);
        let full = turn >= T::two_pi() - self.angle_increment.abs() * lit(0.5);
        match (first, current) {
            (Some(f), Some(c)) => {
                let first_point = self
                    .ranges
                    .iter()
                    .enumerate()
                    .find(|&(_, &r)| self.counts(r))
                    .map(|(b, &r)| hit(b, r));
                let seam = last
                    .zip(first_point)
                    .is_some_and(|(l, f)| (l.point - f.point).norm() <= gap + l.range * spread);
                if full && seam {
                    kept.offer(if c.range < f.range { c } else { f });
                } else {
                    kept.offer(f);
                    kept.offer(c);
                }
            }
            (None, Some(c)) => kept.offer(c),
            (Some(f), None) => kept.offer(f),
            (None, None) => {}
        }
        Ok(&kept.out[..kept.len])
    }
}

/// The K nearest points so far, sorted (insertion: K is small).
struct Kept<'o, T: Real> {
    out: &'o mut [ScanPoint<T>],
    len: usize,
}

impl<T: Real> Kept<'_, T> {
    fn offer(&mut self, p: ScanPoint<T>) {
        let before = |q: &ScanPoint<T>| (q.range, q.beam) < (p.range, p.beam);
        let at = self.out[..self.len]
            .iter()
            .take_while(|q| before(q))
            .count();
        if at >= self.out.len() {
            return;
        }
        let end = (self.len + 1).min(self.out.len());
        self.out.copy_within(at..end - 1, at + 1);
        self.out[at] = p;
        self.len = end;
    }
}
