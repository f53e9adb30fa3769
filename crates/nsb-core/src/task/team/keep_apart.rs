//! Two robots of a team keep their distance.

use nalgebra::{SVector, Vector2};

use crate::activation::{Approach, Rule};
use crate::error::{Error, Param};
use crate::limits::check;
use crate::linalg::Jacobian;
use crate::real::{Real, lit, norm, tolerance};
use crate::task::obstacle::zones;
use crate::task::team::robot_obstacle::embed;
use crate::task::team::{block, robot_index};
use crate::task::{Context, Measure, Task, TaskOutput};

/// Robots `i` and `j` keep at least `d` apart: `σᵢⱼ = ‖pᵢ − pⱼ‖`, `σ_d = d`,
/// with the row `J = [… r̂ᵀ (block i) … −r̂ᵀ (block j) …]`, `r̂ = (pᵢ − pⱼ)/σᵢⱼ`.
///
/// `‖J‖² = 2`, so eq. (6) is `v = Jᵀ λ (d − σᵢⱼ) / 2`: each robot takes half
/// of the correction, in opposite directions. The activation rules are the
/// obstacle task's (eq. 16–18), applied to the pair's relative motion: the
/// reference velocity is `v_ref,i − v_ref,j` and the "obstacle" is robot `j`
/// seen from robot `i`. Where the robots coincide, r̂ is undefined; the task
/// then separates them along the first axis (robot `i` to −x when `i < j`),
/// a deterministic choice that keeps the output finite.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct KeepApart<T: Real, const N: usize> {
    i: usize,
    j: usize,
    desired: T,
    detection: T,
    gain: T,
    rule: Rule<T>,
    was_active: bool,
}

impl<T: Real, const N: usize> KeepApart<T, N> {
    /// Robots `i ≠ j` keep at least `d` apart, the task detecting from `thr > d`.
    pub fn new(i: usize, j: usize, d: T, thr: T) -> Result<Self, Error> {
        let (i, j) = (robot_index::<N>(i)?, robot_index::<N>(j)?);
        if i == j {
            return Err(Error::SameRobot { robot: i });
        }
        let (desired, detection) = zones(d, thr)?;
        Ok(Self {
            i,
            j,
            desired,
            detection,
            gain: lit(crate::defaults::GAIN),
            rule: Rule::Geometric,
            was_active: false,
        })
    }

    /// Sets the CLIK gain λ.
    pub fn with_gain(mut self, gain: T) -> Result<Self, Error> {
        self.gain = check(gain, Param::Gain)?;
        Ok(self)
    }

    /// Sets the activation rule.
    pub fn with_rule(mut self, rule: Rule<T>) -> Self {
        self.rule = rule;
        self
    }

    /// The two robots.
    pub fn robots(&self) -> (usize, usize) {
        (self.i, self.j)
    }

    /// The desired least distance `d`.
    pub fn desired(&self) -> T {
        self.desired
    }

    /// The detection distance `thr`.
    pub fn detection(&self) -> T {
        self.detection
    }
}

impl<T: Real, const N: usize> Task<T, N> for KeepApart<T, N> {
    fn evaluate(&mut self, ctx: &Context<T, N>) -> TaskOutput<T, N> {
        let relative = block(&ctx.position, self.i) - block(&ctx.position, self.j);
        let distance = norm(&relative);
        let r_hat = if distance > tolerance::<T>() {
            relative / distance
        } else {
            let side = if self.i < self.j { -T::one() } else { T::one() };
            Vector2::new(side, T::zero())
        };
        let closing = block(&ctx.lower, self.i) - block(&ctx.lower, self.j);
        let approach = Approach::new(
            distance,
            T::zero(),
            self.desired,
            self.detection,
            -r_hat.dot(&closing),
            closing.norm_squared(),
        );
        let activation = self.rule.level(&approach, self.was_active);
        self.was_active = activation > T::zero();
        let row: SVector<T, N> = embed(&r_hat, self.i) - embed(&r_hat, self.j);
        let rate = self.gain * (self.desired - distance) * lit(0.5);
        TaskOutput {
            velocity: row * rate,
            jacobian: Jacobian::from_row(row),
            activation,
            measure: Measure::Distance(approach),
        }
    }

    fn is_memoryless(&self) -> bool {
        !matches!(self.rule, Rule::Hysteresis { .. })
    }

    fn reset(&mut self) {
        self.was_active = false;
    }
}
