//! The paper's scenario (section IV parameter table), ready to run.
//!
//! | parameter | value |
//! | --- | --- |
//! | start | [0, 0] cm |
//! | goal `p_g` | [40, −3] cm |
//! | obstacle `p_o` | [20, −5] cm |
//! | `thr` | 10 cm |
//! | `d` | 8 cm |
//! | λ1 | 10 |
//! | Λ2 | I |
//! | Δt | 50 ms |
//! | saturation | 5 cm/s |
//!
//! The paper leaves three choices open; the values here are ours:
//! - goal tolerance [`GOAL_TOLERANCE`] = 0.8 cm: the distance at which the run
//!   ends, chosen so that MSC arrives at sample 198 (9.90 s, printed by the
//!   paper as 9.95 s with its one-step offset, see [`crate::sim`]);
//! - the LCS dead-band [`LCS_DEAD_BAND`] = 0.3 cm/s on the avoidance output
//!   (LCS then arrives at 17.80 s; the paper prints 17.95 s);
//! - the geometric test uses the go-to-goal velocity
//!   ([`ReferenceVelocity::LowerPriority`](crate::activation::ReferenceVelocity)).
//!
//! # Example
//! ```
//! use nsb_core::{paper, Scheme};
//! let s = paper::run::<f64>(Scheme::Msc);
//! assert!(s.reached_goal());
//! assert_eq!(s.steps(), 198);
//! ```

use nalgebra::{SVector, Vector2};

use crate::activation::Rule;
use crate::controller::Controller;
use crate::coordination::{Scheme, Tuning};
use crate::real::{Real, lit};
use crate::robot::Holonomic;
use crate::sim::{Settings, Simulation, Summary};
use crate::task::{Builtin, Goal, Obstacle};

/// Start position, cm.
pub const START: [f64; 2] = [0.0, 0.0];
/// Goal position `p_g`, cm.
pub const GOAL: [f64; 2] = [40.0, -3.0];
/// Obstacle position `p_o`, cm.
pub const OBSTACLE: [f64; 2] = [20.0, -5.0];
/// Detection distance `thr`, cm.
pub const THR: f64 = 10.0;
/// Desired (minimum) clearance `d`, cm.
pub const D: f64 = 8.0;
/// CLIK gain of obstacle avoidance, λ1.
pub const LAMBDA_1: f64 = 10.0;
/// CLIK gain of move-to-goal, Λ2 = λ2 I.
pub const LAMBDA_2: f64 = 1.0;
/// Time step Δt, s.
pub const DT: f64 = 0.05;
/// Velocity saturation, cm/s.
pub const MAX_SPEED: f64 = 5.0;
/// Goal tolerance, cm (our choice; see the module docs).
pub const GOAL_TOLERANCE: f64 = 0.8;
/// LCS dead-band of the avoidance output, cm/s (our choice; see the module docs).
pub const LCS_DEAD_BAND: f64 = 0.3;
/// Duration limit of a run, s.
pub const DURATION: f64 = 60.0;

/// The planar controller type of the paper: two built-in tasks.
pub type PaperController<T> = Controller<T, Builtin<T, 2>, 2, 2>;

fn v2<T: Real>(x: [f64; 2]) -> SVector<T, 2> {
    Vector2::new(lit(x[0]), lit(x[1]))
}

/// The paper's controller for `scheme`, with its obstacle activation `rule`
/// (the paper's is [`Rule::Geometric`]).
pub fn controller_with<T: Real>(scheme: Scheme, rule: Rule<T>) -> PaperController<T> {
    // Every value below is a valid constant, so construction cannot fail.
    let build = || -> Result<PaperController<T>, crate::Error> {
        let mut c = Controller::new(scheme).with_speed_limit(lit(MAX_SPEED))?;
        let obstacle = Obstacle::point(v2(OBSTACLE), lit(D), lit(THR))?
            .with_gain(lit(LAMBDA_1))?
            .with_rule(rule);
        c.push_tuned(obstacle.into(), Tuning::new(T::one(), lit(LCS_DEAD_BAND))?)?;
        let goal = Goal::new(v2(GOAL), lit(LAMBDA_2))?.with_max_speed(lit(MAX_SPEED))?;
        c.push(goal.into())?;
        Ok(c)
    };
    match build() {
        Ok(c) => c,
        Err(_) => unreachable!("the paper's constants are valid"),
    }
}

/// The paper's controller for `scheme` with the geometric activation rule.
pub fn controller<T: Real>(scheme: Scheme) -> PaperController<T> {
    controller_with(scheme, Rule::Geometric)
}

/// The paper's simulation settings (Δt, goal tolerance, duration limit).
pub fn settings<T: Real>() -> Settings<T> {
    match Settings::new(lit(DT), lit(GOAL_TOLERANCE), lit(DURATION)) {
        Ok(s) => s,
        Err(_) => unreachable!("the paper's constants are valid"),
    }
}

/// The paper's robot at its start position.
pub fn robot<T: Real>() -> Holonomic<T, 2> {
    match Holonomic::new(v2(START)) {
        Ok(r) => r,
        Err(_) => unreachable!("the paper's constants are valid"),
    }
}

/// A ready-to-step simulation of the paper's scenario under `scheme`.
pub fn simulation<T: Real>(scheme: Scheme) -> Simulation<T, Builtin<T, 2>, Holonomic<T, 2>, 2, 2> {
    Simulation::new(controller(scheme), robot(), settings())
}

/// Runs the paper's scenario under `scheme` to the end.
pub fn run<T: Real>(scheme: Scheme) -> Summary<T, 2> {
    simulation(scheme).run()
}
