//! When a distance task (obstacle avoidance) is active: the paper's geometric
//! rule (eq. 16–18) and its variants.
//!
//! All rules look at one [`Approach`]: the robot's distance to the obstacle, the
//! desired clearance `d`, the detection distance `thr` and the reference
//! velocity `v_d` of eq. (17). The paper (text after eq. 16) expects the
//! avoidance task to give a non-null velocity only when `σ1 < d`; the rules
//! below make that explicit, so that `σ1 < d` is part of every rule but
//! [`Rule::Always`] and [`Rule::Damper`].
//!
//! # Clearance: a reaction distance, or a guarantee
//!
//! Under the paper's rule the task acts only once `σ1 < d`: `d` is where the
//! robot *starts* to react, so it always ends up a little inside it (one step
//! of travel and more, fig. 8), and `thr` has no effect once `thr > d`. Where
//! the robot must never come closer than `d` (robots among robots, people),
//! use [`Rule::Damper`], the velocity damper of Faverjon & Tournassoud (1987):
//! from `σ1 < thr` on, the task is active exactly when the velocity of the
//! lower-priority tasks `v_d` would close the clearance faster than
//! `λ (σ1 − d)`,
//!
//! ```text
//! active  ⇔  σ1 < thr  ∧  r̂·(v_d − u) < λ (d − σ1)
//! ```
//!
//! with r̂ the outward normal (obstacle to robot) and `u` the obstacle's
//! velocity. Active on top of an NSB stack, the task enforces
//! `J1 v = r̂·v = λ (d − σ1) + r̂·u` (eq. 14 with the feed-forward of eq. 4),
//! so `σ̇1 = λ (d − σ1)`; inactive, the lower tasks already satisfy
//! `σ̇1 ≥ λ (d − σ1)`. Either way, after one forward-Euler step of Δt, since
//! the distance to a convex shape is a convex function of the robot's
//! position relative to the shape (`σ1(p + δ) ≥ σ1(p) + r̂·δ`),
//!
//! ```text
//! σ1(k+1) − d  ≥  (1 − λΔt) (σ1(k) − d)
//! ```
//!
//! so a robot that starts at `σ1 ≥ d` stays there for every `λΔt ≤ 1`, and one
//! that starts inside is pushed out at rate λ. What the bound needs: the task
//! is the highest active one (NSB keeps the top task exact; a lower one may be
//! disturbed by those above it), the command is not clipped by a speed limit
//! that shortens its `r̂` part, and the obstacle moves at the `u` fed forward.
//! An obstacle that changes velocity by `Δu` during the step costs at most
//! `|Δu| Δt` per step (one step of its unforeseen travel; with `λΔt = 1` that
//! loss does not accumulate). `tests/clearance.rs` checks all of this on
//! random geometry.

use crate::error::{Error, Param};
use crate::limits::check;
use crate::names::names;
use crate::real::{Real, lit, sqrt};

/// Which velocity `v_d` the geometric test of eq. (17) compares with `r`.
///
/// The paper's figures 8–10 are reproduced with [`ReferenceVelocity::LowerPriority`]:
/// for its two tasks that is the go-to-goal velocity of eq. (22).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum ReferenceVelocity {
    /// The velocity that the lower-priority tasks propose at this step, composed
    /// by the nested rule of eq. (8) (LCS and MSC compose it by their own rule).
    #[default]
    LowerPriority,
    /// The velocity commanded at the previous step (zero at the first step).
    Previous,
}

names!(ReferenceVelocity, "reference velocity", [
    LowerPriority => "lower_priority",
    Previous => "previous",
]);

/// Which activation [`Rule`], without its parameters: what a scenario file or
/// Python names with `activation = "..."`.
///
/// # Example
/// ```
/// use nsb_core::activation::{Rule, RuleKind};
/// let kind: RuleKind = "hysteresis".parse().unwrap();
/// assert_eq!(kind.rule(Some(0.5_f64)), Rule::hysteresis(0.5));
/// assert!(kind.rule::<f64>(None).is_err()); // a hysteresis needs its band
/// assert_eq!(Rule::<f64>::Geometric.kind().name(), "geometric");
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum RuleKind {
    /// [`Rule::Always`].
    Always,
    /// [`Rule::Inside`].
    Inside,
    /// [`Rule::Geometric`].
    Geometric,
    /// [`Rule::Hysteresis`].
    Hysteresis,
    /// [`Rule::Smooth`].
    Smooth,
    /// [`Rule::Damper`].
    Damper,
}

names!(RuleKind, "activation rule", [
    Always => "always",
    Inside => "inside",
    Geometric => "geometric",
    Hysteresis => "hysteresis",
    Smooth => "smooth",
    Damper => "damper",
]);

impl RuleKind {
    /// Whether the rule takes a `band`.
    pub fn needs_band(self) -> bool {
        matches!(self, RuleKind::Hysteresis | RuleKind::Smooth)
    }

    /// The rule of this kind with `band`, which exactly the rules that
    /// [need one](RuleKind::needs_band) must be given.
    pub fn rule<T: Real>(self, band: Option<T>) -> Result<Rule<T>, Error> {
        match (self, band) {
            (RuleKind::Always, None) => Ok(Rule::Always),
            (RuleKind::Inside, None) => Ok(Rule::Inside),
            (RuleKind::Geometric, None) => Ok(Rule::Geometric),
            (RuleKind::Damper, None) => Ok(Rule::Damper),
            (RuleKind::Hysteresis, Some(b)) => Rule::hysteresis(b),
            (RuleKind::Smooth, Some(b)) => Rule::smooth(b),
            (kind, Some(_)) => Err(Error::BandNotApplicable(kind)),
            (kind, None) => Err(Error::BandRequired(kind)),
        }
    }
}

/// When an obstacle task is active.
///
/// # Example
/// ```
/// use nsb_core::activation::{Approach, Rule};
/// // The paper's situation at t = 2.65 s: σ1 = 7.88 < d, heading at the obstacle.
/// let a = Approach::new(7.88_f64, 0.0, 8.0, 10.0, 4.0, 25.0);
/// assert_eq!(Rule::Geometric.level(&a, false), 1.0);
/// // Inside the forbidden zone but moving away: θ > rng, so off.
/// let away = Approach::new(7.88_f64, 0.0, 8.0, 10.0, -4.0, 25.0);
/// assert_eq!(Rule::Geometric.level(&away, false), 0.0);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum Rule<T> {
    /// Always active: the CLIK task keeps `σ = d` from both sides.
    Always,
    /// Active while inside the forbidden zone, `σ < d`, wherever the robot heads.
    Inside,
    /// Eq. (16): `‖r‖ < thr ∧ θ < rng`, and (text after eq. 16) `σ < d`.
    ///
    /// Hard switching: the robot chatters across `σ = d` (fig. 8 and 10).
    #[default]
    Geometric,
    /// [`Rule::Geometric`] to switch on; once on, it stays on while `θ < rng`
    /// and `σ < d + band`, so the small outward drift of each tangential step no
    /// longer switches it off. Removes the chattering of fig. 10.
    Hysteresis {
        /// How far beyond `d` the task stays on once active (same unit as `d`).
        band: T,
    },
    /// The level falls smoothly from 1 at `σ ≤ d` to 0 at `σ ≥ d + band`
    /// (a C¹ smoothstep, in the spirit of Simetti & Casalino's iCAT), gated by
    /// `‖r‖ < thr ∧ θ < rng`. Between 0 and 1 the projector is only partly
    /// applied, so strict priority holds only where the level is 0 or 1.
    Smooth {
        /// Width of the transition beyond `d` (same unit as `d`).
        band: T,
    },
    /// The velocity damper (see the [module docs](self)): active while
    /// `σ1 < thr` and the reference velocity would close the clearance faster
    /// than `λ (σ1 − d)`, net of the obstacle's own velocity u. On top of an
    /// NSB stack it keeps a robot that starts outside `d` outside it for
    /// `λΔt ≤ 1`, and `thr` is where it starts acting.
    ///
    /// # Example
    /// ```
    /// use nsb_core::activation::{Approach, Rule};
    /// // 2 beyond d = 1, closing at 3 with λ = 1: faster than λ(σ − d) = 2, on.
    /// let a = Approach::new(3.0_f64, 0.0, 1.0, 5.0, 3.0, 9.0).with_motion(0.0, 1.0);
    /// assert_eq!(Rule::Damper.level(&a, false), 1.0);
    /// // The obstacle recedes at 1.5: the gap closes at 1.5 only, off.
    /// let receding = Approach::new(3.0_f64, 0.0, 1.0, 5.0, 3.0, 9.0).with_motion(1.5, 1.0);
    /// assert_eq!(Rule::Damper.level(&receding, false), 0.0);
    /// ```
    Damper,
}

impl<T: Real> Rule<T> {
    /// [`Rule::Hysteresis`] with a validated band (see [`Param::bound`]).
    pub fn hysteresis(band: T) -> Result<Self, Error> {
        Ok(Rule::Hysteresis {
            band: check(band, Param::Band)?,
        })
    }

    /// [`Rule::Smooth`] with a validated band (see [`Param::bound`]).
    pub fn smooth(band: T) -> Result<Self, Error> {
        Ok(Rule::Smooth {
            band: check(band, Param::Band)?,
        })
    }

    /// The rule's kind (its name).
    pub fn kind(&self) -> RuleKind {
        match self {
            Rule::Always => RuleKind::Always,
            Rule::Inside => RuleKind::Inside,
            Rule::Geometric => RuleKind::Geometric,
            Rule::Hysteresis { .. } => RuleKind::Hysteresis,
            Rule::Smooth { .. } => RuleKind::Smooth,
            Rule::Damper => RuleKind::Damper,
        }
    }

    /// The band of a hysteresis or smooth rule.
    pub fn band(&self) -> Option<T> {
        match *self {
            Rule::Hysteresis { band } | Rule::Smooth { band } => Some(band),
            _ => None,
        }
    }

    /// The activation level in `[0, 1]` for `approach`; `was_active` is whether
    /// the task was active at the previous step (only [`Rule::Hysteresis`] reads it).
    #[inline]
    pub fn level(&self, a: &Approach<T>, was_active: bool) -> T {
        let on = |b: bool| if b { T::one() } else { T::zero() };
        match *self {
            Rule::Always => T::one(),
            Rule::Inside => on(a.forbidden()),
            // `&`, not `&&`: pure comparisons, so the same answer, without a
            // branch per test that rows scattered over the scene mispredict.
            Rule::Geometric => on(a.eq16() & a.forbidden()),
            Rule::Damper => on(a.detected() && a.too_fast()),
            Rule::Hysteresis { band } => {
                let stays = was_active && a.heading_in() && a.clearance < a.desired + band;
                on(stays || (a.eq16() && a.forbidden()))
            }
            Rule::Smooth { band } => {
                if !a.eq16() {
                    return T::zero();
                }
                let x = (a.desired + band - a.clearance) / band;
                let x = x.clamp(T::zero(), T::one());
                x * x * (lit::<T>(3.0) - lit::<T>(2.0) * x)
            }
        }
    }
}

/// The geometry of eq. (16)–(18) at one step, for one obstacle.
///
/// Stores what the tests need without trigonometry; [`Approach::theta`] and
/// [`Approach::rng`] compute the angles of fig. 9 on demand.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Approach<T> {
    /// `‖r‖`: distance from the robot to the obstacle's centre.
    pub distance: T,
    /// `σ1`: distance to the obstacle's surface (`‖r‖ − R`; eq. 10 for a point).
    pub clearance: T,
    /// `d`: the desired (minimum) clearance, eq. (11).
    pub desired: T,
    /// `thr`: the detection distance.
    pub detection: T,
    /// `r̂_o · v_d`, where `r̂_o` is the unit vector from the robot towards the obstacle.
    pub along: T,
    /// `‖v_d‖²`.
    pub speed_squared: T,
    /// `(R + d) / ‖r‖`: the sine of `rng` before the real part of eq. (18) is taken.
    pub tangent_ratio: T,
    /// `r̂_o · (v_d − u)`: how fast the reference velocity closes σ1, net of
    /// the obstacle's own velocity u (`along` for an obstacle at rest).
    pub closing: T,
    /// `λ`, the task's gain: [`Rule::Damper`] lets σ1 close at `λ (σ1 − d)` at most
    /// (0 unless given by [`Approach::with_motion`]).
    pub gain: T,
}

impl<T: Real> Approach<T> {
    /// The approach of a robot at `distance` from the centre of an obstacle of
    /// `radius`, with desired clearance `desired` and detection distance
    /// `detection`, for a reference velocity `v_d` of squared norm
    /// `speed_squared` whose component towards the obstacle is `along`.
    pub fn new(
        distance: T,
        radius: T,
        desired: T,
        detection: T,
        along: T,
        speed_squared: T,
    ) -> Self {
        let reach = radius + desired;
        let tangent_ratio = if distance > reach {
            reach / distance
        } else {
            T::one()
        };
        Self {
            distance,
            clearance: distance - radius,
            desired,
            detection,
            along,
            speed_squared,
            tangent_ratio,
            closing: along,
            gain: T::zero(),
        }
    }

    /// The same approach of an obstacle moving at a velocity `u` whose
    /// component along `r̂_o` (robot to obstacle), `r̂_o · u`, is
    /// `obstacle_along` (positive: it recedes), for a task of gain `gain` (λ).
    pub fn with_motion(mut self, obstacle_along: T, gain: T) -> Self {
        self.closing = self.along - obstacle_along;
        self.gain = gain;
        self
    }

    /// The damper's test: the reference velocity closes σ1 faster than
    /// `λ (σ1 − d)`, i.e. `r̂·(v_d − u) < λ (d − σ1)` with r̂ = −r̂_o.
    pub fn too_fast(&self) -> bool {
        self.closing > self.gain * (self.clearance - self.desired)
    }

    /// `σ1 < thr`: inside the detection zone (first part of eq. 16).
    pub fn detected(&self) -> bool {
        self.clearance < self.detection
    }

    /// `σ1 < d`: inside the forbidden zone.
    pub fn forbidden(&self) -> bool {
        self.clearance < self.desired
    }

    /// `θ < rng` (second part of eq. 16), decided without trigonometry:
    /// `cos θ > cos rng` with both angles in `[0, π]`, squared with signs kept.
    /// A zero reference velocity heads nowhere, so this is `false` then.
    pub fn heading_in(&self) -> bool {
        // Every test evaluated and combined by `&` (see `Rule::level`); a NaN
        // fails the comparisons here as it failed the final one before.
        let cos_rng_sq = T::one() - self.tangent_ratio * self.tangent_ratio;
        (self.along > T::zero())
            & (self.speed_squared > T::zero())
            & (self.along * self.along > self.speed_squared * cos_rng_sq)
    }

    /// Eq. (16): `‖r‖ < thr ∧ θ < rng`.
    pub fn eq16(&self) -> bool {
        self.detected() & self.heading_in()
    }

    /// Eq. (17): `θ = acos(r·v_d / (‖r‖‖v_d‖))`, or `None` when `v_d = 0`.
    pub fn theta(&self) -> Option<T> {
        if self.speed_squared <= T::zero() {
            return None;
        }
        let c = self.along / sqrt(self.speed_squared);
        Some(c.clamp(-T::one(), T::one()).acos())
    }

    /// Eq. (18): `rng = Re[asin(d/‖r‖)]`, which is `π/2` inside the circle of radius `d`.
    pub fn rng(&self) -> T {
        self.tangent_ratio.asin()
    }
}

#[cfg(test)]
mod tests {
    use super::{Approach, Rule};

    /// The tests of eq. (16) hold without their early exits: a velocity
    /// away from the obstacle, a zero one or a NaN heads nowhere, and the
    /// geometric rule needs every part (detected, heading in, forbidden).
    #[test]
    fn heading_in_and_the_geometric_rule_at_their_edges() {
        let at = |along: f64, speed2: f64| Approach::new(7.0, 0.0, 8.0, 10.0, along, speed2);
        assert!(at(4.0, 25.0).heading_in());
        assert!(!at(0.0, 25.0).heading_in());
        assert!(!at(-4.0, 25.0).heading_in());
        assert!(!at(0.0, 0.0).heading_in());
        assert!(!at(4.0, 0.0).heading_in());
        assert!(!at(f64::NAN, 25.0).heading_in());
        assert!(!at(4.0, f64::NAN).heading_in());
        // Outside the cone: at ‖r‖ = 9.5 > d, cos rng = √(1 − (8/9.5)²) ≈ 0.54.
        let outside = |along: f64| Approach::new(9.5, 0.0, 8.0, 10.0, along, 1.0);
        assert!(outside(0.6).heading_in() && !outside(0.5).heading_in());
        assert_eq!(Rule::Geometric.level(&at(4.0, 25.0), false), 1.0);
        // Heading in but not forbidden (σ = 9 ≥ d), or not detected (σ = 11).
        let far = |distance: f64| Approach::new(distance, 0.0, 8.0, 10.0, 5.0, 25.0);
        assert_eq!(Rule::Geometric.level(&far(9.0), false), 0.0);
        assert_eq!(Rule::Geometric.level(&far(11.0), false), 0.0);
        assert_eq!(Rule::Geometric.level(&at(-4.0, 25.0), false), 0.0);
    }
}
