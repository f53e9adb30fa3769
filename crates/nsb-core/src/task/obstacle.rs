//! Obstacle avoidance, eq. (10)–(15), for points, circles, segments, polygons and polylines.

use nalgebra::SVector;

use crate::activation::{Approach, ReferenceVelocity, Rule};
use crate::error::{Error, Param};
use crate::limits::{check, check_vector};
use crate::linalg::Jacobian;
use crate::real::{Real, norm, to_f64, tolerance};
use crate::task::escape::Escape;
use crate::task::outline::{DEFAULT_VERTICES, OutlineError, Polygon, Polyline};
use crate::task::shape::{Nearest, Shape};
use crate::task::{Context, Measure, Task, TaskOutput};

/// Keep a clearance `d` from an obstacle [`Shape`] (a point in the paper).
///
/// - σ1 = distance to the shape's surface (eq. 10: `‖p − p_o‖` for a point),
///   σ1,d = d (eq. 11);
/// - J1 = r̂ᵀ with r̂ the unit vector from the closest point to the robot
///   (eq. 12–13: `(p − p_o)/‖p − p_o‖` for a point);
/// - eq. (14) with the eq. (4) feed-forward of an obstacle moving at u:
///   `v1 = r̂ (λ1 (d − σ1) + r̂·u)`, plus the optional [`Escape`] bias;
/// - its projector is eq. (15), `N1 = I − r̂ r̂ᵀ`.
///
/// Where r̂ is undefined (the robot exactly on a point obstacle or a segment)
/// the task takes r̂ opposite to the reference velocity (back the way the
/// robot came) or, if that is zero too, along the first axis. Output stays
/// finite either way.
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
pub struct Obstacle<T: Real, const N: usize, const V: usize = DEFAULT_VERTICES> {
    shape: Shape<T, N, V>,
    velocity: SVector<T, N>,
    desired: T,
    detection: T,
    gain: T,
    rule: Rule<T>,
    reference: ReferenceVelocity,
    escape: Escape<T>,
    was_active: bool,
    /// The escape side chosen while the robot is in the detection zone.
    escape_side: Option<T>,
}

impl<T: Real, const N: usize> Obstacle<T, N> {
    /// A point obstacle at `centre` (default capacity: see
    /// [`outline`](crate::task::outline)) with desired clearance `d` and detection
    /// distance `thr` (`0 < d < thr`), gain [`defaults::GAIN`](crate::defaults::GAIN), the paper's geometric rule and
    /// the lower-priority reference velocity.
    pub fn point(centre: SVector<T, N>, d: T, thr: T) -> Result<Self, Error> {
        Self::circle(centre, T::zero(), d, thr)
    }

    /// A circular obstacle of `radius ≥ 0`; `d` and `thr` are measured from its surface.
    pub fn circle(centre: SVector<T, N>, radius: T, d: T, thr: T) -> Result<Self, Error> {
        Self::new(Shape::new_circle(centre, radius)?, d, thr)
    }

    /// A wall from `a` to `b`.
    pub fn segment(a: SVector<T, N>, b: SVector<T, N>, d: T, thr: T) -> Result<Self, Error> {
        Self::new(Shape::new_segment(a, b)?, d, thr)
    }
}

impl<T: Real, const N: usize, const V: usize> Obstacle<T, N, V> {
    /// A simple polygon, convex or concave (a box, an L-shaped room).
    pub fn polygon(polygon: Polygon<T, N, V>, d: T, thr: T) -> Result<Self, Error> {
        Self::new(Shape::Polygon(polygon), d, thr)
    }

    /// A polyline (an open chain of walls).
    pub fn polyline(polyline: Polyline<T, N, V>, d: T, thr: T) -> Result<Self, Error> {
        Self::new(Shape::Polyline(polyline), d, thr)
    }

    /// Inflates the shape by `radius ≥ 0` (see [`Shape::inflated`]): give
    /// the robot's own radius here and `d`, `thr` stay clearances between
    /// the two surfaces, for every shape.
    ///
    /// # Example
    /// ```
    /// use nsb_core::prelude::*;
    /// use nsb_core::nalgebra::Vector2;
    /// let square = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)].map(|(x, y)| Vector2::new(x, y));
    /// let o = Obstacle::<f64, 2>::polygon(Polygon::new(&square).unwrap(), 0.1, 0.5).unwrap()
    ///     .inflated(0.2).unwrap();
    /// assert_eq!(o.radius(), 0.2);
    /// let out = o.clone().evaluate(&Context::at(Vector2::new(1.5, 0.5)));
    /// assert!((out.approach().unwrap().clearance - 0.3).abs() < 1e-12);
    /// ```
    pub fn inflated(mut self, radius: T) -> Result<Self, Error> {
        self.shape = self.shape.inflated(radius)?;
        Ok(self)
    }

    /// An obstacle of any `shape`, with the defaults of [`Obstacle::point`].
    pub fn new(shape: Shape<T, N, V>, d: T, thr: T) -> Result<Self, Error> {
        let (desired, detection) = zones(d, thr)?;
        Ok(Self {
            shape,
            velocity: SVector::zeros(),
            desired,
            detection,
            gain: crate::real::lit(crate::defaults::GAIN),
            rule: Rule::Geometric,
            reference: ReferenceVelocity::LowerPriority,
            escape: Escape::None,
            was_active: false,
            escape_side: None,
        })
    }

    /// Sets the CLIK gain λ1 (the paper uses 10).
    pub fn with_gain(mut self, gain: T) -> Result<Self, Error> {
        self.gain = check(gain, Param::Gain)?;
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

    /// Sets the local-minimum remedy.
    pub fn with_escape(mut self, escape: Escape<T>) -> Self {
        self.escape = escape;
        self
    }

    /// The obstacle's own velocity u, fed forward as σ̇_d (eq. 4); the
    /// simulation also moves the shape by it (see [`Task::advance`]).
    pub fn with_velocity(mut self, velocity: SVector<T, N>) -> Result<Self, Error> {
        self.velocity = check_vector(velocity, Param::Velocity)?;
        Ok(self)
    }

    /// Changes the obstacle's velocity u (see [`Obstacle::with_velocity`])
    /// between steps; the task's state (hysteresis, escape side) is kept.
    pub fn set_velocity(&mut self, velocity: SVector<T, N>) -> Result<(), Error> {
        self.velocity = check_vector(velocity, Param::Velocity)?;
        Ok(())
    }

    /// Replaces the obstacle's shape (a neighbour that moved, or grew) between
    /// steps; the task's state (hysteresis, escape side) is kept. Build the
    /// shape with its checked constructors ([`Shape::circle`], [`Shape::segment`]).
    ///
    /// # Example
    /// ```
    /// use nsb_core::prelude::*;
    /// use nsb_core::nalgebra::Vector2;
    /// let mut o = Obstacle::<f64, 2>::point(Vector2::new(0.0, 0.0), 1.0, 2.0).unwrap();
    /// o.set_shape(Shape::circle(Vector2::new(3.0, 4.0), 0.5).unwrap());
    /// assert_eq!((o.centre(), o.radius()), (Vector2::new(3.0, 4.0), 0.5));
    /// ```
    pub fn set_shape(&mut self, shape: Shape<T, N, V>) {
        self.shape = shape;
    }

    /// Moves the obstacle so that its representative point is at `centre`.
    pub fn set_centre(&mut self, centre: SVector<T, N>) -> Result<(), Error> {
        let delta = check_vector(centre, Param::Position)? - self.shape.centre();
        self.shape.translate(&delta);
        Ok(())
    }

    /// The same obstacle with vertex capacity `W` (refused if its outline
    /// has more than `W` vertices); its state is kept.
    pub fn to_capacity<const W: usize>(self) -> Result<Obstacle<T, N, W>, OutlineError> {
        Ok(Obstacle {
            shape: self.shape.to_capacity()?,
            velocity: self.velocity,
            desired: self.desired,
            detection: self.detection,
            gain: self.gain,
            rule: self.rule,
            reference: self.reference,
            escape: self.escape,
            was_active: self.was_active,
            escape_side: self.escape_side,
        })
    }

    /// The shape.
    pub fn shape(&self) -> &Shape<T, N, V> {
        &self.shape
    }

    /// The representative point: the centre `p_o` of a point or circle.
    pub fn centre(&self) -> SVector<T, N> {
        self.shape.centre()
    }

    /// The obstacle velocity u.
    pub fn velocity(&self) -> SVector<T, N> {
        self.velocity
    }

    /// The radius `R` of a circle, an outline's inflation radius, 0 for a segment.
    pub fn radius(&self) -> T {
        self.shape.radius()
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

    /// The local-minimum remedy.
    pub fn escape(&self) -> Escape<T> {
        self.escape
    }
}

/// The desired clearance `d` and the detection distance `thr` of a distance
/// task, each within its bound and `d < thr` (eq. 16: the detection zone
/// contains the forbidden zone).
pub(crate) fn zones<T: Real>(d: T, thr: T) -> Result<(T, T), Error> {
    let desired = check(d, Param::Desired)?;
    let detection = check(thr, Param::Detection)?;
    if detection <= desired {
        return Err(Error::DetectionWithinDesired {
            desired: to_f64(desired),
            detection: to_f64(detection),
        });
    }
    Ok((desired, detection))
}

impl<T: Real, const N: usize, const V: usize> Task<T, N> for Obstacle<T, N, V> {
    fn evaluate(&mut self, ctx: &Context<T, N>) -> TaskOutput<T, N> {
        let near = self.shape.nearest(&ctx.position);
        let mut memory = Memory {
            was_active: self.was_active,
            escape_side: self.escape_side,
        };
        let params = Distance {
            desired: self.desired,
            detection: self.detection,
            gain: self.gain,
            rule: self.rule,
            reference: self.reference,
            escape: self.escape,
        };
        let out = params.evaluate(&near, &self.velocity, &mut memory, ctx);
        self.was_active = memory.was_active;
        self.escape_side = memory.escape_side;
        out
    }

    /// Memoryless unless it keeps hysteresis memory, an escape side, or reads
    /// the previous command.
    fn is_memoryless(&self) -> bool {
        !matches!(self.rule, Rule::Hysteresis { .. })
            && matches!(self.escape, Escape::None)
            && self.reference == ReferenceVelocity::LowerPriority
    }

    fn reset(&mut self) {
        self.was_active = false;
        self.escape_side = None;
    }

    fn advance(&mut self, dt: T) {
        self.shape.translate(&(self.velocity * dt));
    }
}

/// An obstacle task's parameters apart from its shape and velocity (eq.
/// 10–15): what an engine that keeps many distance tasks in compact form (a
/// swarm's neighbours) needs to evaluate one exactly as [`Obstacle`] does.
///
/// # Example
/// ```
/// use nsb_core::prelude::*;
/// use nsb_core::task::{Distance, Memory};
/// use nsb_core::nalgebra::Vector2;
/// let mut o = Obstacle::<f64, 2>::point(Vector2::new(20.0, -5.0), 8.0, 10.0)?.with_gain(10.0)?;
/// let ctx = Context { lower: Vector2::new(5.0, 0.0), ..Context::at(Vector2::new(13.2, -1.0)) };
/// let params = Distance { desired: 8.0, detection: 10.0, gain: 10.0, rule: o.rule(),
///     reference: o.reference(), escape: o.escape() };
/// let near = o.shape().nearest(&ctx.position);
/// let out = params.evaluate(&near, &Vector2::zeros(), &mut Memory::default(), &ctx);
/// assert_eq!(out, o.evaluate(&ctx));
/// # Ok::<(), nsb_core::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Distance<T> {
    /// `d`, the desired clearance (eq. 11).
    pub desired: T,
    /// `thr`, the detection distance.
    pub detection: T,
    /// λ (eq. 14).
    pub gain: T,
    /// When the task is active.
    pub rule: Rule<T>,
    /// Which velocity the activation tests read.
    pub reference: ReferenceVelocity,
    /// The local-minimum remedy.
    pub escape: Escape<T>,
}

/// What a distance task remembers from step to step.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Memory<T> {
    /// Whether it was active at the latest step (the hysteresis rule reads it).
    pub was_active: bool,
    /// The escape side chosen while in the detection zone.
    pub escape_side: Option<T>,
}

impl<T: Real> Distance<T> {
    /// One step of the task at the shape's nearest point `near` (eq. 10–15),
    /// the obstacle moving at `velocity` (fed forward, eq. 4); updates `memory`.
    #[inline]
    pub fn evaluate<const N: usize>(
        &self,
        near: &Nearest<T, N>,
        velocity: &SVector<T, N>,
        memory: &mut Memory<T>,
        ctx: &Context<T, N>,
    ) -> TaskOutput<T, N> {
        let m = self.measure(near, velocity, memory, ctx);
        self.finish(&m, memory)
    }

    /// The first half of [`Distance::evaluate`]: the normal, the approach and
    /// the activation level. An engine whose scheme ignores an inactive
    /// task's velocity (NSB: `N = I`, no contribution) stops here for an
    /// inactive one and only [forgets](Distance::forget) what it must.
    #[inline]
    pub fn measure<const N: usize>(
        &self,
        near: &Nearest<T, N>,
        velocity: &SVector<T, N>,
        memory: &Memory<T>,
        ctx: &Context<T, N>,
    ) -> Measured<T, N> {
        let v_ref = ctx.reference(self.reference);
        // Eq. (13); where it is undefined, a documented finite direction.
        let r_hat = near.normal.unwrap_or_else(|| {
            let speed = norm(&v_ref);
            if speed > tolerance::<T>() {
                -v_ref / speed
            } else {
                let mut e = SVector::zeros();
                e[0] = T::one();
                e
            }
        });
        let (distance, radius) = near.reach;
        let towards = r_hat.dot(velocity);
        let approach = Approach::new(
            distance,
            radius,
            self.desired,
            self.detection,
            -r_hat.dot(&v_ref),
            v_ref.norm_squared(),
        )
        .with_motion(-towards, self.gain);
        let activation = self.rule.level(&approach, memory.was_active);
        Measured {
            r_hat,
            v_ref,
            towards,
            approach,
            activation,
        }
    }

    /// The second half of [`Distance::evaluate`]: the task's velocity (eq. 14
    /// with the feed-forward of eq. 4 and the escape bias) and its memory.
    #[inline(always)]
    pub fn finish<const N: usize>(
        &self,
        m: &Measured<T, N>,
        memory: &mut Memory<T>,
    ) -> TaskOutput<T, N> {
        memory.was_active = m.activation > T::zero();
        // Eq. (14) with the feed-forward of eq. (4): v1 = r̂ (λ1 (d − σ1) + r̂·u).
        let rate = self.gain * (self.desired - m.approach.clearance) + m.towards;
        let (bias, side) = self.escape.bias(&m.r_hat, &m.v_ref, memory.escape_side);
        // Selects, not branches (the same state): whether a robot is in the
        // detection zone is a coin toss for rows scattered over a scene.
        let kept = if memory.was_active {
            side
        } else {
            memory.escape_side
        };
        memory.escape_side = if m.approach.detected() { kept } else { None };
        TaskOutput {
            velocity: m.r_hat * rate + bias,
            jacobian: Jacobian::from_row(m.r_hat),
            activation: m.activation,
            measure: Measure::Distance(m.approach),
        }
    }

    /// What [`Distance::finish`] leaves in `memory` for a measured task that
    /// is inactive, without computing its velocity.
    #[inline]
    pub fn forget<const N: usize>(&self, m: &Measured<T, N>, memory: &mut Memory<T>) {
        memory.was_active = m.activation > T::zero();
        if !m.approach.detected() {
            memory.escape_side = None;
        } else if memory.was_active {
            // Active after all: the side comes from the velocity's computation.
            let (_, side) = self.escape.bias(&m.r_hat, &m.v_ref, memory.escape_side);
            memory.escape_side = side;
        }
    }
}

/// A distance task measured at one step (see [`Distance::measure`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Measured<T, const N: usize> {
    /// r̂, the outward unit normal (eq. 13): the task's Jacobian row.
    pub r_hat: SVector<T, N>,
    /// The reference velocity the tests read.
    pub v_ref: SVector<T, N>,
    /// `r̂·u`, the obstacle's velocity along r̂.
    pub towards: T,
    /// The distance geometry.
    pub approach: Approach<T>,
    /// The activation level.
    pub activation: T,
}
