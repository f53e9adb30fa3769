//! The core's error type: small, `Copy`, no `String`, so it works without an allocator.
//!
//! Every parameter a constructor takes is a [`Param`], and every `Param` has
//! its allowed [`Bound`] (see [`crate::limits`]): front ends (the scenario
//! files, Python) print the core's messages and add only *where* the value
//! came from.

use core::fmt;

use crate::activation::RuleKind;
use crate::limits::Bound;

/// A parameter that can be rejected, named as scenario files and Python call it.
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
    /// An obstacle or goal position, or a polygon vertex.
    Position,
    /// A feed-forward velocity (σ̇_d in eq. 4) of a moving obstacle or goal.
    Velocity,
    /// The saturation of a controller's command (the paper's 5 cm/s).
    SpeedLimit,
    /// The saturation of a goal task's velocity.
    MaxSpeed,
    /// The hysteresis or smoothing band of an activation rule.
    Band,
    /// An MSC weight.
    Weight,
    /// An LCS dead-band.
    DeadBand,
    /// The integration time step Δt.
    TimeStep,
    /// The goal tolerance of a simulation.
    Tolerance,
    /// The duration limit of a simulation.
    Duration,
    /// A robot configuration (a start position, or a position to step at).
    State,
    /// A unicycle's initial heading φ.
    Heading,
    /// A unicycle's look-ahead distance `b`.
    LookAhead,
    /// A unicycle's wheel base `L`.
    WheelBase,
    /// A unicycle's wheel-speed limit.
    MaxWheelSpeed,
    /// The largest speed of a tangential escape.
    EscapeSpeed,
    /// The distance within which wall following engages.
    Engage,
    /// The speed along the wall of wall following.
    WallSpeed,
    /// The half-angle of wall following's engagement cone.
    Cone,
    /// The stall detector's window, in steps.
    StallWindow,
    /// The least displacement over a stall window that counts as progress.
    MinDisplacement,
    /// A team's desired spread (a squared length).
    Spread,
    /// A range scan's first beam angle (rad, in the sensor's frame).
    AngleMin,
    /// A range scan's angle between consecutive beams (rad, not 0).
    AngleIncrement,
    /// A range scan's least valid range.
    RangeMin,
    /// A range scan's maximum range: returns at or beyond it are no hit.
    RangeMax,
    /// The distance between consecutive scan points that starts a new cluster.
    Gap,
}

impl Param {
    /// The parameter's name as scenario files and Python use it.
    ///
    /// # Example
    /// ```
    /// use nsb_core::Param;
    /// assert_eq!(Param::Detection.name(), "thr");
    /// assert_eq!(Param::Engage.name(), "engage");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            Param::Gain => "gain",
            Param::Desired => "d",
            Param::Detection => "thr",
            Param::Radius => "radius",
            Param::Position => "position",
            Param::Velocity => "velocity",
            Param::SpeedLimit => "speed_limit",
            Param::MaxSpeed => "max_speed",
            Param::Band => "band",
            Param::Weight => "weight",
            Param::DeadBand => "dead_band",
            Param::TimeStep => "dt",
            Param::Tolerance => "goal_tolerance",
            Param::Duration => "duration",
            Param::State => "state",
            Param::Heading => "heading",
            Param::LookAhead => "look_ahead",
            Param::WheelBase => "wheel_base",
            Param::MaxWheelSpeed => "max_wheel_speed",
            Param::EscapeSpeed => "tangential",
            Param::Engage => "engage",
            Param::WallSpeed => "speed",
            Param::Cone => "cone",
            Param::StallWindow => "stall_window",
            Param::MinDisplacement => "stall_min_displacement",
            Param::Spread => "spread",
            Param::AngleMin => "angle_min",
            Param::AngleIncrement => "angle_increment",
            Param::RangeMin => "range_min",
            Param::RangeMax => "range_max",
            Param::Gap => "gap",
        }
    }

    /// The values the parameter accepts (for vectors: each coordinate).
    ///
    /// # Example
    /// ```
    /// use nsb_core::Param;
    /// assert!(Param::Gain.bound().holds(10.0));
    /// assert!(!Param::Gain.bound().holds(0.0));
    /// assert!(Param::Weight.bound().holds(0.0));
    /// ```
    pub fn bound(self) -> Bound {
        match self {
            Param::Position
            | Param::Velocity
            | Param::State
            | Param::Heading
            | Param::AngleMin
            | Param::AngleIncrement => Bound::Magnitude,
            Param::Radius | Param::Weight | Param::DeadBand | Param::Spread | Param::RangeMin => {
                Bound::NonNegative
            }
            Param::Cone => Bound::Angle,
            Param::StallWindow => Bound::Count,
            _ => Bound::Positive,
        }
    }
}

impl fmt::Display for Param {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Why a parameter or an operation was rejected.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// The value is NaN or infinite.
    NotFinite(Param),
    /// The value is finite but outside the parameter's [`Bound`].
    OutOfRange {
        /// The parameter.
        param: Param,
        /// The value given.
        value: f64,
    },
    /// The detection distance `thr` must exceed the desired clearance `d` (eq. 16).
    DetectionWithinDesired {
        /// The desired clearance `d`.
        desired: f64,
        /// The detection distance `thr`.
        detection: f64,
    },
    /// A segment's two ends are the same point.
    CoincidentEnds,
    /// An activation rule that needs a `band` was given none.
    BandRequired(RuleKind),
    /// A `band` was given to an activation rule that has none.
    BandNotApplicable(RuleKind),
    /// A controller holds at most `capacity` tasks.
    CapacityExceeded {
        /// The controller's capacity.
        capacity: usize,
    },
    /// A team task needs a configuration of planar robots, `N = 2n`.
    NotATeam {
        /// The configuration's dimension `N`.
        dim: usize,
    },
    /// A team task names a robot the team does not have.
    NoSuchRobot {
        /// The index given.
        robot: usize,
        /// How many robots the team has.
        robots: usize,
    },
    /// A task between two robots names the same robot twice.
    SameRobot {
        /// The index given twice.
        robot: usize,
    },
}

impl Error {
    /// The parameter the error is about, if it is about one.
    pub fn param(&self) -> Option<Param> {
        match *self {
            Error::NotFinite(p) | Error::OutOfRange { param: p, .. } => Some(p),
            Error::DetectionWithinDesired { .. } => Some(Param::Detection),
            Error::BandRequired(_) | Error::BandNotApplicable(_) => Some(Param::Band),
            Error::CoincidentEnds
            | Error::CapacityExceeded { .. }
            | Error::NotATeam { .. }
            | Error::NoSuchRobot { .. }
            | Error::SameRobot { .. } => None,
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Error::NotFinite(p) => write!(
                f,
                "`{p}` must be a finite number; allowed range: {}",
                p.bound()
            ),
            Error::OutOfRange { param, value } => write!(
                f,
                "`{param}` = {} is out of range; allowed range: {}",
                Number(value),
                param.bound()
            ),
            Error::DetectionWithinDesired { desired, detection } => write!(
                f,
                "`thr` ({}) must be greater than `d` ({}): the detection zone must contain the forbidden zone",
                Number(detection),
                Number(desired)
            ),
            Error::CoincidentEnds => f.write_str(
                "the segment's ends `a` and `b` coincide; give two distinct points (or a circle of radius 0)",
            ),
            Error::BandRequired(rule) => write!(
                f,
                "activation rule \"{rule}\" needs `band` (how far beyond `d` it reaches); allowed range: {}",
                Param::Band.bound()
            ),
            Error::BandNotApplicable(rule) => write!(
                f,
                "`band` applies only to activation rules \"hysteresis\" and \"smooth\", not \"{rule}\""
            ),
            Error::CapacityExceeded { capacity } => {
                write!(f, "the controller holds at most {capacity} tasks")
            }
            Error::NotATeam { dim } => write!(
                f,
                "a team task needs two coordinates per planar robot (N = 2n ≥ 2), but N = {dim}"
            ),
            Error::NoSuchRobot { robot, robots } => write!(
                f,
                "robot {robot} does not exist: the team has {robots} robots (0 to {})",
                robots.saturating_sub(1)
            ),
            Error::SameRobot { robot } => {
                write!(f, "a pair task needs two different robots, got robot {robot} twice")
            }
        }
    }
}

impl core::error::Error for Error {}

/// A value as a person reads it in a message: plain for everyday magnitudes,
/// in exponent form beyond them (`1e300`, not three hundred digits).
///
/// # Example
/// ```
/// use nsb_core::error::Number;
/// assert_eq!(Number(8.5).to_string(), "8.5");
/// assert_eq!(Number(-1e300).to_string(), "-1e300");
/// assert_eq!(Number(1e-12).to_string(), "1e-12");
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Number(pub f64);

impl fmt::Display for Number {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let x = self.0;
        let magnitude = x.abs();
        if magnitude != 0.0 && !(1e-6..1e15).contains(&magnitude) {
            write!(f, "{x:e}")
        } else {
            write!(f, "{x}")
        }
    }
}

/// The error of parsing a name that none of an enum's values has.
///
/// It holds no copy of the name (the core does not allocate); front ends
/// print the name they were given with [`UnknownName::given`].
///
/// # Example
/// ```
/// use nsb_core::Scheme;
/// let err = "nsbb".parse::<Scheme>().unwrap_err();
/// assert_eq!(
///     err.given("nsbb").to_string(),
///     "unknown scheme `nsbb`; expected one of lcs, msc, nsb, nsb-strict"
/// );
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct UnknownName {
    /// What was being named, e.g. `activation rule`.
    pub what: &'static str,
    /// The accepted names, comma-separated.
    pub expected: &'static str,
}

impl UnknownName {
    /// The message for the name `given`.
    pub fn given<'a>(&self, given: &'a str) -> impl fmt::Display + 'a {
        let UnknownName { what, expected } = *self;
        Given {
            what,
            expected,
            given,
        }
    }
}

struct Given<'a> {
    what: &'static str,
    expected: &'static str,
    given: &'a str,
}

impl fmt::Display for Given<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "unknown {} `{}`; expected one of {}",
            self.what, self.given, self.expected
        )
    }
}

impl fmt::Display for UnknownName {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "unknown {}; expected one of {}",
            self.what, self.expected
        )
    }
}

impl core::error::Error for UnknownName {}
