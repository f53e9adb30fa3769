//! The core's error type: small, `Copy`, no `String`, so it works without an allocator.

use core::fmt;

/// A parameter that can be rejected, named so that messages can point at it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Param {
    /// A CLIK gain λ or Λ (eq. 4).
    Gain,
    /// The desired clearance `d` of an obstacle task (eq. 11).
    Desired,
    /// The detection distance `thr` (eq. 16).
    Detection,
    /// An obstacle radius `R`.
    Radius,
    /// An obstacle or goal position.
    Position,
    /// A feed-forward velocity (σ̇_d in eq. 4).
    Velocity,
    /// A speed limit (the paper's 5 cm/s saturation).
    SpeedLimit,
    /// The hysteresis or smoothing band of an activation rule.
    Band,
    /// An MSC weight.
    Weight,
    /// An LCS dead-band.
    DeadBand,
    /// A damping factor μ of the damped pseudo-inverse.
    Damping,
    /// The integration time step Δt.
    TimeStep,
    /// The goal tolerance of a simulation.
    Tolerance,
    /// The duration limit of a simulation.
    Duration,
    /// A robot configuration.
    State,
}

impl Param {
    /// The parameter's name as used in docs and scenario files.
    pub fn name(self) -> &'static str {
        match self {
            Param::Gain => "gain",
            Param::Desired => "d",
            Param::Detection => "thr",
            Param::Radius => "radius",
            Param::Position => "position",
            Param::Velocity => "velocity",
            Param::SpeedLimit => "speed_limit",
            Param::Band => "band",
            Param::Weight => "weight",
            Param::DeadBand => "dead_band",
            Param::Damping => "damping",
            Param::TimeStep => "dt",
            Param::Tolerance => "goal_tolerance",
            Param::Duration => "duration",
            Param::State => "state",
        }
    }
}

/// Why a parameter or an operation was rejected.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// The value is NaN or infinite.
    NotFinite(Param),
    /// The value must be strictly positive.
    NotPositive(Param),
    /// The value must be zero or positive.
    Negative(Param),
    /// The detection distance `thr` must exceed the desired clearance `d` (eq. 16).
    DetectionWithinDesired {
        /// The desired clearance `d`.
        desired: f64,
        /// The detection distance `thr`.
        detection: f64,
    },
    /// A controller holds at most `capacity` tasks.
    CapacityExceeded {
        /// The controller's capacity.
        capacity: usize,
    },
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::NotFinite(p) => write!(f, "`{}` must be a finite number", p.name()),
            Error::NotPositive(p) => write!(f, "`{}` must be greater than zero", p.name()),
            Error::Negative(p) => write!(f, "`{}` must not be negative", p.name()),
            Error::DetectionWithinDesired { desired, detection } => write!(
                f,
                "`thr` ({detection}) must be greater than `d` ({desired}): the detection zone must contain the forbidden zone"
            ),
            Error::CapacityExceeded { capacity } => {
                write!(f, "the controller holds at most {capacity} tasks")
            }
        }
    }
}

impl core::error::Error for Error {}

/// Checks that `x` is finite and strictly positive.
pub(crate) fn positive<T: crate::Real>(x: T, what: Param) -> Result<T, Error> {
    finite(x, what)?;
    if x > T::zero() {
        Ok(x)
    } else {
        Err(Error::NotPositive(what))
    }
}

/// Checks that `x` is finite and not negative.
pub(crate) fn non_negative<T: crate::Real>(x: T, what: Param) -> Result<T, Error> {
    finite(x, what)?;
    if x >= T::zero() {
        Ok(x)
    } else {
        Err(Error::Negative(what))
    }
}

/// Checks that `x` is finite.
pub(crate) fn finite<T: crate::Real>(x: T, what: Param) -> Result<T, Error> {
    if x.is_finite() {
        Ok(x)
    } else {
        Err(Error::NotFinite(what))
    }
}

/// Checks that every entry of `v` is finite.
pub(crate) fn finite_vector<T: crate::Real, const N: usize>(
    v: nalgebra::SVector<T, N>,
    what: Param,
) -> Result<nalgebra::SVector<T, N>, Error> {
    if v.iter().all(|x| x.is_finite()) {
        Ok(v)
    } else {
        Err(Error::NotFinite(what))
    }
}
