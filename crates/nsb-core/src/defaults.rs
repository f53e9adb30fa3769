//! The default of every optional parameter, in one place: the scenario
//! format, Python's keyword defaults and the core's own constructors read them
//! here. Units are the paper's (cm, s) where a default has one; scale them
//! with your unit (see [`crate::limits`] for the ranges).

/// Time step Δt, s: the paper's 50 ms.
pub const DT: f64 = crate::paper::DT;
/// Duration limit of a run, s.
pub const DURATION: f64 = crate::paper::DURATION;
/// Distance to the goal at which a run ends (our choice for the paper, see [`crate::paper`]).
pub const GOAL_TOLERANCE: f64 = crate::paper::GOAL_TOLERANCE;
/// CLIK gain of a task (the paper's Λ2 = I).
pub const GAIN: f64 = 1.0;
/// MSC weight of a task.
pub const WEIGHT: f64 = 1.0;
/// LCS dead-band of a task: none.
pub const DEAD_BAND: f64 = 0.0;
/// Stall detector window, s: twenty 50 ms steps.
pub const STALL_WINDOW: f64 = 1.0;
/// Least progress over a stall window, cm: a robot at the paper's 5 cm/s
/// covers 5 cm a second, one held in a local minimum next to nothing.
pub const STALL_MIN_DISPLACEMENT: f64 = 0.05;
/// Initial heading of a unicycle, rad (facing +x).
pub const HEADING: f64 = 0.0;
/// Wheel base (track width) of a unicycle, cm.
pub const WHEEL_BASE: f64 = 10.0;
/// Half-angle of wall following's engagement cone, rad.
pub const CONE: f64 = 0.5;
