//! The three ways of combining behaviours the paper compares (section I):
//! competitive LCS, cooperative MSC, and NSB (eq. 8–10) with its strict variant.
//!
//! Each scheme is a small pure function of the tasks' outputs; the
//! [`Controller`](crate::Controller) picks one by the value of [`Scheme`].

pub mod lcs;
pub mod msc;
pub mod nsb;

use crate::error::{Error, Param, non_negative};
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

impl Scheme {
    /// Every scheme, in the order the paper presents them (strict NSB last).
    pub const ALL: [Scheme; 4] = [Scheme::Lcs, Scheme::Msc, Scheme::Nsb, Scheme::NsbStrict];

    /// The scheme's name: `lcs`, `msc`, `nsb` or `nsb-strict`.
    pub fn name(self) -> &'static str {
        match self {
            Scheme::Lcs => "lcs",
            Scheme::Msc => "msc",
            Scheme::Nsb => "nsb",
            Scheme::NsbStrict => "nsb-strict",
        }
    }
}

impl core::fmt::Display for Scheme {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(self.name())
    }
}

/// The error of parsing an unknown scheme name.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct UnknownScheme;

impl core::fmt::Display for UnknownScheme {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str("unknown scheme: expected one of lcs, msc, nsb, nsb-strict")
    }
}

impl core::error::Error for UnknownScheme {}

impl core::str::FromStr for Scheme {
    type Err = UnknownScheme;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Scheme::ALL
            .into_iter()
            .find(|x| x.name() == s || (s == "nsb_strict" && *x == Scheme::NsbStrict))
            .ok_or(UnknownScheme)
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
            weight: non_negative(weight, Param::Weight)?,
            dead_band: non_negative(dead_band, Param::DeadBand)?,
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
    /// Weight 1, no dead-band.
    fn default() -> Self {
        Self {
            weight: T::one(),
            dead_band: T::zero(),
        }
    }
}
