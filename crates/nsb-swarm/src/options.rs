//! What every robot's stack and body are made of: [`SwarmOptions`] and [`Model`].

use nsb_core::Scheme;
use nsb_core::activation::Rule;
use nsb_core::task::Shape;

/// The most tasks in one robot's controller: its keep-apart and obstacle
/// slots plus the goal. A controller is this wide whatever it holds (about
/// 400 bytes a slot), which is most of a robot's memory.
pub const MAX_TASKS: usize = 12;

/// How a robot moves.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum Model {
    /// A holonomic point robot: `ṗ = v` (forward Euler).
    #[default]
    Holonomic,
    /// A differential-drive robot (nsb-core's [`Unicycle`](nsb_core::robot::Unicycle)),
    /// driven through the point `b = look_ahead` ahead of its axle. Its body
    /// is the disc of its radius around the axle; starts and goals are the
    /// look-ahead point's, and the robot starts facing its goal. Stepped by
    /// the swarm, the point moves by exactly the command times Δt: the
    /// wheels are set for that displacement over nsb-core's Euler step, and
    /// the command is sought among those the wheels make within
    /// `max_wheel_speed` (see the crate docs, "Unicycles move as planned").
    /// Its escape side round a neighbour is chosen from the pair's relative
    /// velocity of the step before, the same for both, so that two
    /// unicycles meeting go round each other rather than slide along
    /// together (the crate docs, "The pair's side"), and one held in a
    /// knot (less than `stall_distance` moved over 200 steps, away from its
    /// goal) reverses its sides, as its partners do (same docs, "Knots").
    Unicycle {
        /// `b > 0`: keep it below the goal tolerance, so that the point can
        /// reach the goal while the body turns.
        look_ahead: f64,
        /// The wheel base (track width) `L > 0`.
        wheel_base: f64,
        /// Each wheel's largest ground speed; `None`: the robot's max speed.
        max_wheel_speed: Option<f64>,
    },
}

impl Model {
    /// The look-ahead `b` (0 for a holonomic robot).
    pub fn look_ahead(&self) -> f64 {
        match *self {
            Model::Holonomic => 0.0,
            Model::Unicycle { look_ahead, .. } => look_ahead,
        }
    }
}

/// What a robot does once it has arrived.
///
/// A robot that stops for good on its goal is an obstacle to everyone who
/// still has to pass it: in random swaps (each robot to another's start)
/// the parked robots wall in the late ones, and robots wait in a local
/// minimum behind a cluster of them until the run times out
/// (`benches/python/swarm_worlds.py`: with `Hold`, 1 random swap of 50, of
/// 20–250 robots, got every robot home; yielding, all 50). A robot that
/// keeps its stack running gives way and comes back, as ORCA's agents do.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Parked {
    /// It keeps stepping its stack (keep-apart above its goal): it gives way
    /// to a neighbour that presses it and returns to its goal, and it takes
    /// its half of every avoidance as a running robot does. Pushed out of
    /// its goal tolerance it is [`Running`](nsb_core::sim::Outcome::Running)
    /// again until it is back, so a run ends only once every robot is home
    /// at the same time, and the makespan is that step.
    #[default]
    Yield,
    /// It stops for good and stays where it arrived, an obstacle the others
    /// avoid in full. A host's robot that does not run
    /// ([`Sensed::active`](crate::Sensed)) is always held.
    Hold,
}

impl Parked {
    /// The name used in scenario files and Python: `"yield"` or `"hold"`.
    pub fn name(self) -> &'static str {
        match self {
            Parked::Yield => "yield",
            Parked::Hold => "hold",
        }
    }
}

/// The mode of a [`Parked::name`], or the names there are.
///
/// # Example
/// ```
/// use nsb_swarm::Parked;
/// assert_eq!("hold".parse(), Ok(Parked::Hold));
/// let err = "stop".parse::<Parked>().unwrap_err();
/// assert_eq!(
///     err.given("stop").to_string(),
///     "unknown parked mode `stop`; expected one of yield, hold"
/// );
/// ```
impl core::str::FromStr for Parked {
    type Err = nsb_core::error::UnknownName;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        [Parked::Yield, Parked::Hold]
            .into_iter()
            .find(|p| p.name() == s)
            .ok_or(nsb_core::error::UnknownName {
                what: "parked mode",
                expected: "yield, hold",
            })
    }
}

/// The recipe of every robot's NSB stack, and the run's bookkeeping.
///
/// Each robot's controller holds, highest priority first, a keep-apart task
/// for each of its nearest neighbours and each static obstacle within
/// `detection` (at most [`MAX_TASKS`] − 1 of them, in the order they came
/// near), then its goal. Distances are gaps: `0` is contact. `None` picks the default named
/// on the field, from the swarm's time step Δt, largest max speed `V` and
/// radii; with Δt, `V` and the radii in one unit system, so are the defaults.
///
/// # Example
/// ```
/// use nsb_swarm::{Model, SwarmOptions};
/// let options = SwarmOptions {
///     neighbours: 8,
///     model: Model::Unicycle { look_ahead: 0.1, wheel_base: 0.5, max_wheel_speed: None },
///     ..SwarmOptions::default()
/// };
/// assert_eq!(options.rule.kind().name(), "damper");
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct SwarmOptions {
    /// How each robot combines its tasks (NSB by default).
    pub scheme: Scheme,
    /// `K`: the most neighbours a robot keeps apart from (its nearest, by gap).
    pub neighbours: usize,
    /// `d`, the clearance kept from neighbours and obstacles, as a gap beyond
    /// contact. `None`: `3 V Δt`, a little more than two robots at full speed
    /// close in one step: the margin for what a crowd takes from the damper's
    /// guarantee (constraints that cannot all hold, see the crate docs).
    pub clearance: Option<f64>,
    /// `thr`, the gap within which a neighbour or an obstacle gets a slot (and
    /// the damper may act). `None`: `d + 3 V Δt`. With `speed_limit`, two
    /// robots close by at most `2 V Δt` in a step, and a level acts in the
    /// step its neighbour is first within `thr` (if it is among the `K`
    /// nearest, see `neighbours`): one outside `thr` is more
    /// than `thr − 2 V Δt` away a step later, so `thr ≥ d + 2 V Δt` keeps
    /// it outside `d`, and the third `V Δt` is margin. Larger costs time
    /// (more neighbours to test and to keep levels for) and changes which
    /// neighbours get a level, and when (`benches/python/swarm_worlds.py`
    /// compares `3` with `6`).
    pub detection: Option<f64>,
    /// When a keep-apart task is active. The default [`Rule::Damper`] keeps
    /// robots outside `d` (see the crate docs); `Rule::Geometric` is the paper's.
    pub rule: Rule<f64>,
    /// λ of the keep-apart tasks (eq. 14). `None`: `1/Δt`, the fastest the
    /// damper allows (`λΔt ≤ 1`): robots close at full speed until one step
    /// from `d`.
    pub gain: Option<f64>,
    /// The tangential escape of each keep-apart task (nsb-core's
    /// [`Escape::Tangential`](nsb_core::task::Escape)), as a fraction of the
    /// robot's max speed; `None`: no escape.
    pub escape: Option<f64>,
    /// The tangential escape of the tasks that keep apart from static
    /// obstacles, as a fraction of max speed; `None`: `escape`. A robot that
    /// keeps its escape side along a long face slides until the goal's pull
    /// back along the face, `|s| V`, balances the faded bias `(1 − |s|) e V`
    /// and stalls there: the larger `e`, the farther it gets (1 takes it
    /// past faces seen at up to 30° from its goal).
    pub obstacle_escape: Option<f64>,
    /// The reciprocal damper: two running robots each take half of their
    /// avoidance (see the crate docs), so neither overreacts to the other's
    /// velocity of the step before; a robot that does not step (held,
    /// stuck, timed out, a host's robot that does not run) is avoided in full.
    /// Off, each robot feeds its neighbours' velocities forward in full
    /// (eq. 4) and pairs oscillate.
    pub reciprocal: bool,
    /// With the damper rule, enforce the keep-apart level as inequalities
    /// after the NSB step (see [`halfplane`](crate::halfplane)): NSB alone
    /// holds only the top active keep-apart task exactly, so a robot squeezed
    /// between neighbours can be pushed into one of them.
    pub inequalities: bool,
    /// Λ of the goal task. `None`: `1/Δt` (a robot within one step of its
    /// goal lands on it).
    pub goal_gain: Option<f64>,
    /// What a robot does once it has arrived: by default it yields (see
    /// [`Parked`]).
    pub parked: Parked,
    /// A robot within this distance of its goal has arrived (and yields or
    /// holds there, see `parked`). `None`: one step of travel,
    /// `V_i Δt` (at least twice a unicycle's look-ahead). Far larger, robots
    /// park off their goals and can wall in a late neighbour's goal.
    pub goal_tolerance: Option<f64>,
    /// Saturates each robot's command at its max speed (the goal task always
    /// is). Off, keep-apart tasks may push a robot faster than that.
    pub speed_limit: bool,
    /// The stall detector's window in steps: a robot on its way that moves
    /// less than `stall_distance` over that many steps, and is not within
    /// `stall_distance` of its goal at the window's end, is stuck, stops
    /// and stays as an obstacle (a window restarts when an arrived robot
    /// sets off again). `None` (the default): no detector, since a robot waiting
    /// its turn in a crowd is not in a local minimum, and stopping it for
    /// good makes it an obstacle that blocks the others.
    pub stall_window: Option<usize>,
    /// See `stall_window`. `None`: the robot's radius.
    pub stall_distance: Option<f64>,
    /// Static obstacles, any nsb-core shape; each robot keeps `d` from them
    /// with its body (the shape inflated by the robot's radius).
    pub obstacles: Vec<Shape<f64, 2>>,
    /// How the robots move.
    pub model: Model,
    /// A deterministic spread of cruising speeds: robot i's goal task is
    /// saturated at `V_i (1 − jitter · h(i))`, `h(i) ∈ [0, 1)` a hash of its
    /// index (or of its key in `jitter_keys`). Breaks the symmetry of the
    /// circle swap, where robots that all arrive together jam in a ring (see
    /// the crate docs). `0`: none.
    pub jitter: f64,
    /// The key `h` hashes for each robot's `jitter`, one per robot in robot
    /// order. `None` (the default): the robot's index. A layout of copies
    /// gives each robot its index within its copy
    /// ([`layout::tiled_keys`](crate::layout::tiled_keys)), so every copy gets
    /// the same spread of speeds and runs as the others.
    pub jitter_keys: Option<Vec<u64>>,
}

impl Default for SwarmOptions {
    fn default() -> Self {
        Self {
            scheme: Scheme::Nsb,
            neighbours: 10,
            clearance: None,
            detection: None,
            rule: Rule::Damper,
            gain: None,
            escape: Some(0.25),
            obstacle_escape: None,
            reciprocal: true,
            inequalities: true,
            goal_gain: None,
            parked: Parked::Yield,
            goal_tolerance: None,
            speed_limit: true,
            stall_window: None,
            stall_distance: None,
            obstacles: Vec::new(),
            model: Model::Holonomic,
            jitter: 0.3,
            jitter_keys: None,
        }
    }
}

impl SwarmOptions {
    /// The gaps `(d, thr)` a swarm with time step `dt` and these
    /// `max_speeds` keeps, defaults filled in: `clearance`, else `3 V Δt`;
    /// `detection`, else `d + 3 V Δt` (`V` the largest max speed). Not
    /// range-checked: [`Swarm::new`](crate::Swarm::new) refuses what is out of range.
    ///
    /// # Example
    /// ```
    /// use nsb_swarm::SwarmOptions;
    /// let (d, thr) = SwarmOptions::default().gaps(0.1, &[1.0, 2.0]);
    /// assert!((d - 0.6).abs() < 1e-12 && (thr - 1.2).abs() < 1e-12);
    /// ```
    pub fn gaps(&self, dt: f64, max_speeds: &[f64]) -> (f64, f64) {
        let fastest = max_speeds.iter().copied().fold(0.0, f64::max);
        let clearance = self.clearance.unwrap_or(3.0 * fastest * dt);
        let detection = self.detection.unwrap_or(clearance + 3.0 * fastest * dt);
        (clearance, detection)
    }
}
