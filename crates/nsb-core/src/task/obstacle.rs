//! Obstacle avoidance, eq. (10)–(15), for a point or a circular obstacle.

use nalgebra::SVector;

use crate::activation::{Approach, ReferenceVelocity, Rule};
use crate::error::{Error, Param, finite_vector, non_negative, positive};
use crate::linalg::Jacobian;
use crate::real::{Real, to_f64, tolerance};
use crate::task::{Context, Measure, Task, TaskOutput};

/// Keep a clearance `d` from an obstacle of centre `p_o` and radius `R` (`R = 0`
/// for the paper's point obstacle).
///
/// - σ1 = ‖p − p_o‖ − R (eq. 10 with `R = 0`), σ1,d = d (eq. 11);
/// - J1 = r̂ᵀ with r̂ = (p − p_o)/‖p − p_o‖ (eq. 12–13);
/// - eq. (14) with the eq. (4) feed-forward of a moving obstacle of velocity u:
///   `v1 = r̂ (λ1 (d − σ1) + r̂·u)`;
/// - its projector is eq. (15), `N1 = I − r̂ r̂ᵀ`.
///
/// When the robot is exactly at the centre r̂ is undefined; the task then takes
/// r̂ opposite to the reference velocity (back the way the robot came) or, if
/// that is zero too, along the first axis. Output stays finite either way.
///
/// # Example
/// ```
/// use nsb_core::prelude::*;
/// use nsb_core::nalgebra::Vector2;
/// let mut o = Obstacle::<f64, 2>::point(Vector2::new(20.0, -5.0), 8.0, 10.0).unwrap()
///     .with_gain(10.0).unwrap();
/// let mut ctx = Context::at(Vector2::new(13.21289, -0.99097));
/// ctx.lower = Vector2::new(4.98602, -0.37395); // the go-to-goal velocity, 5 cm/s
/// let out = o.evaluate(&ctx);
/// assert!(out.is_active());
/// assert!((out.velocity.norm() - 1.173).abs() < 1e-3); // the paper's 1.17 cm/s
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Obstacle<T: Real, const N: usize> {
    centre: SVector<T, N>,
    velocity: SVector<T, N>,
    radius: T,
    desired: T,
    detection: T,
    gain: T,
    rule: Rule<T>,
    reference: ReferenceVelocity,
    was_active: bool,
}

impl<T: Real, const N: usize> Obstacle<T, N> {
    /// A point obstacle at `centre` with desired clearance `d` and detection
    /// distance `thr` (`0 < d < thr`), gain 1, the paper's geometric rule and
    /// the lower-priority reference velocity.
    pub fn point(centre: SVector<T, N>, d: T, thr: T) -> Result<Self, Error> {
        Self::circle(centre, T::zero(), d, thr)
    }

    /// A circular obstacle of `radius ≥ 0`; `d` and `thr` are measured from its surface.
    pub fn circle(centre: SVector<T, N>, radius: T, d: T, thr: T) -> Result<Self, Error> {
        let desired = positive(d, Param::Desired)?;
        let detection = positive(thr, Param::Detection)?;
        if detection <= desired {
            return Err(Error::DetectionWithinDesired {
                desired: to_f64(desired),
                detection: to_f64(detection),
            });
        }
        Ok(Self {
            centre: finite_vector(centre, Param::Position)?,
            velocity: SVector::zeros(),
            radius: non_negative(radius, Param::Radius)?,
            desired,
            detection,
            gain: T::one(),
            rule: Rule::Geometric,
            reference: ReferenceVelocity::LowerPriority,
            was_active: false,
        })
    }

    /// Sets the CLIK gain λ1 (finite, `> 0`; the paper uses 10).
    pub fn with_gain(mut self, gain: T) -> Result<Self, Error> {
        self.gain = positive(gain, Param::Gain)?;
        Ok(self)
    }

    /// Sets the activation rule.
    pub fn with_rule(mut self, rule: Rule<T>) -> Self {
        self.rule = rule;
        self
    }

    /// Sets which velocity the geometric test of eq. (17) uses.
    pub fn with_reference(mut self, reference: ReferenceVelocity) -> Self {
        self.reference = reference;
        self
    }

    /// The obstacle's own velocity u, fed forward as σ̇_d (eq. 4).
    pub fn with_velocity(mut self, velocity: SVector<T, N>) -> Result<Self, Error> {
        self.velocity = finite_vector(velocity, Param::Velocity)?;
        Ok(self)
    }

    /// Moves the obstacle (a moving obstacle tracked by the caller).
    pub fn set_centre(&mut self, centre: SVector<T, N>) -> Result<(), Error> {
        self.centre = finite_vector(centre, Param::Position)?;
        Ok(())
    }

    /// The centre `p_o`.
    pub fn centre(&self) -> SVector<T, N> {
        self.centre
    }

    /// The obstacle velocity u.
    pub fn velocity(&self) -> SVector<T, N> {
        self.velocity
    }

    /// The radius `R`.
    pub fn radius(&self) -> T {
        self.radius
    }

    /// The desired clearance `d`.
    pub fn desired(&self) -> T {
        self.desired
    }

    /// The detection distance `thr`.
    pub fn detection(&self) -> T {
        self.detection
    }

    /// The gain λ1.
    pub fn gain(&self) -> T {
        self.gain
    }

    /// The activation rule.
    pub fn rule(&self) -> Rule<T> {
        self.rule
    }

    /// The reference velocity of the geometric test.
    pub fn reference(&self) -> ReferenceVelocity {
        self.reference
    }
}

impl<T: Real, const N: usize> Task<T, N> for Obstacle<T, N> {
    fn evaluate(&mut self, ctx: &Context<T, N>) -> TaskOutput<T, N> {
        let v_ref = ctx.reference(self.reference);
        let offset = ctx.position - self.centre;
        let distance = offset.norm();
        // Eq. (13); at the centre, fall back to a documented finite direction.
        let r_hat = if distance > tolerance::<T>() {
            offset / distance
        } else {
            let speed = v_ref.norm();
            if speed > tolerance::<T>() {
                -v_ref / speed
            } else {
                let mut e = SVector::zeros();
                e[0] = T::one();
                e
            }
        };
        let approach = Approach::new(
            distance,
            self.radius,
            self.desired,
            self.detection,
            -r_hat.dot(&v_ref),
            v_ref.norm_squared(),
        );
        let activation = self.rule.level(&approach, self.was_active);
        self.was_active = activation > T::zero();
        // Eq. (14) with the feed-forward of eq. (4): v1 = r̂ (λ1 (d − σ1) + r̂·u).
        let rate = self.gain * (self.desired - approach.clearance) + r_hat.dot(&self.velocity);
        TaskOutput {
            velocity: r_hat * rate,
            jacobian: Jacobian::from_row(r_hat),
            activation,
            measure: Measure::Distance(approach),
        }
    }

    fn reset(&mut self) {
        self.was_active = false;
    }
}
