//! The three ways of combining behaviours the paper compares (section I):
//! competitive LCS, cooperative MSC, and NSB (eq. 8–10) with its strict variant.
//!
//! Each scheme is a small pure function of the tasks' outputs; the
//! [`Controller`](crate::Controller) picks one by the value of [`Scheme`].

pub mod lcs;
pub mod msc;
pub mod nsb;

use crate::error::{Error, Param};
use crate::limits::check;
use crate::real::Real;

/// How the controller combines its prioritised tasks.
///
/// # Example
/// ```
/// use nsb_core::Scheme;
/// let s: Scheme = "nsb-strict".parse().unwrap();
/// assert_eq!(s, Scheme::NsbStrict);
/// assert_eq!(s.name(), "nsb-strict");
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum Scheme {
    /// Layered Control System (Brooks' subsumption, fig. 1): the highest-priority
    /// task whose output is not null wins. See [`lcs`].
    Lcs,
    /// Motor Schema Control (Arkin, fig. 2): the weighted sum of the active
    /// tasks' velocities. See [`msc`].
    Msc,
    /// NSB, eq. (8)/(10): `v = v1 + N1 (v2 + N2 (v3 + …))`. See [`nsb::nested`].
    #[default]
    Nsb,
    /// NSB with augmented projectors: each task is projected onto the null
    /// space of all higher tasks together. See [`nsb::strict`].
    NsbStrict,
}

crate::names::names!(Scheme, "scheme", [
    Lcs => "lcs",
    Msc => "msc",
    Nsb => "nsb",
    NsbStrict => "nsb-strict",
]);

impl Scheme {
    /// One level of the scheme, from the lowest priority up: task output
    /// `out` (with its `tuning`) over `below`, what the tasks below it
    /// propose. The strict NSB combines level by level as NSB does here; its
    /// command is [`nsb::strict`] over all outputs once they are known.
    ///
    /// # Example
    /// ```
    /// use nsb_core::prelude::*;
    /// use nsb_core::nalgebra::Vector2;
    /// let mut avoid = TaskOutput::<f64, 2>::inactive();
    /// avoid.activation = 1.0;
    /// avoid.jacobian = Jacobian::from_row(Vector2::new(1.0, 0.0));
    /// avoid.velocity = Vector2::new(0.5, 0.0);
    /// let below = Vector2::new(-3.0, 4.0);
    /// assert_eq!(Scheme::Nsb.combine(&avoid, &Tuning::default(), below), Vector2::new(0.5, 4.0));
    /// assert_eq!(Scheme::Lcs.combine(&avoid, &Tuning::default(), below), Vector2::new(0.5, 0.0));
    /// ```
    #[inline]
    pub fn combine<T: Real, const N: usize>(
        self,
        out: &crate::task::TaskOutput<T, N>,
        tuning: &Tuning<T>,
        below: nalgebra::SVector<T, N>,
    ) -> nalgebra::SVector<T, N> {
        match self {
            Scheme::Lcs => lcs::subsume(out, tuning, below),
            Scheme::Msc => msc::blend(out, tuning, below),
            Scheme::Nsb | Scheme::NsbStrict => nsb::nested(out, below),
        }
    }
}

/// Per-task settings of the schemes that need them.
///
/// # Example
/// ```
/// use nsb_core::Tuning;
/// let t = Tuning::new(1.0_f64, 0.3).unwrap(); // MSC weight 1, LCS dead-band 0.3 cm/s
/// assert_eq!(t.dead_band(), 0.3);
/// assert!(Tuning::new(1.0_f64, -1.0).is_err());
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Tuning<T> {
    weight: T,
    dead_band: T,
}

impl<T: Real> Tuning<T> {
    /// An MSC `weight` (≥ 0) and an LCS `dead_band` (≥ 0, a speed).
    pub fn new(weight: T, dead_band: T) -> Result<Self, Error> {
        Ok(Self {
            weight: check(weight, Param::Weight)?,
            dead_band: check(dead_band, Param::DeadBand)?,
        })
    }

    /// The MSC weight (fig. 2's supervisor gain).
    pub fn weight(&self) -> T {
        self.weight
    }

    /// Below this speed the task's output counts as null for LCS.
    pub fn dead_band(&self) -> T {
        self.dead_band
    }
}

impl<T: Real> Default for Tuning<T> {
    /// Weight [`defaults::WEIGHT`](crate::defaults::WEIGHT), dead-band
    /// [`defaults::DEAD_BAND`](crate::defaults::DEAD_BAND).
    fn default() -> Self {
        Self {
            weight: crate::real::lit(crate::defaults::WEIGHT),
            dead_band: crate::real::lit(crate::defaults::DEAD_BAND),
        }
    }
}
