//! The damper's clearance guarantee (`activation` module docs), as a property
//! test (proptest, fixed ChaCha seed, so every run draws the same cases):
//!
//! a holonomic robot under NSB with a [`Rule::Damper`] obstacle task above
//! its goal, starting at `σ ≥ d` from a circle, segment or square that moves
//! at a velocity fed forward to the task, never ends a step closer than `d`
//! (up to rounding) for any `λΔt ≤ 1`; and when the obstacle's velocity
//! changes during each step by up to `E` (the robot sees the velocity of the
//! step before), never closer than `d − E Δt / (λΔt)`: one step of the
//! obstacle's unforeseen travel when `λΔt = 1`.

use nsb_core::activation::Rule;
use nsb_core::nalgebra::Vector2;
use nsb_core::prelude::*;
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, RngSeed};

fn config() -> Config {
    Config {
        cases: 256,
        rng_algorithm: RngAlgorithm::ChaCha,
        rng_seed: RngSeed::Fixed(0x6e73_625f_6461_6d70), // "nsb_damp"
        failure_persistence: None,
        ..Config::default()
    }
}

/// A random scenario: the obstacle, the robot, the goal and the motion.
#[derive(Clone, Debug)]
struct Case {
    shape: usize,
    size: f64,
    desired: f64,
    /// The robot's start: this far beyond `d`, in this direction.
    extra: f64,
    angle: f64,
    goal: (f64, f64),
    speed: f64,
    /// The obstacle's velocity.
    velocity: (f64, f64),
    /// `λΔt`.
    rate: f64,
    dt: f64,
    /// Per-step changes of the obstacle's velocity (unforeseen by the robot).
    kicks: Vec<(f64, f64)>,
}

fn case(unforeseen: f64) -> impl Strategy<Value = Case> {
    (
        0..3usize,
        0.1..3.0_f64,
        0.05..2.0_f64,
        0.0..3.0_f64,
        -3.2..3.2_f64,
        (-20.0..20.0_f64, -20.0..20.0_f64),
        0.1..5.0_f64,
        (-2.0..2.0_f64, -2.0..2.0_f64),
        0.05..=1.0_f64,
        0.01..0.5_f64,
        prop::collection::vec((-1.0..1.0_f64, -1.0..1.0_f64), 120),
    )
        .prop_map(
            move |(shape, size, desired, extra, angle, goal, speed, velocity, rate, dt, kicks)| {
                Case {
                    shape,
                    size,
                    desired,
                    extra,
                    angle,
                    goal,
                    speed,
                    velocity,
                    rate,
                    dt,
                    kicks: kicks
                        .into_iter()
                        .map(|(x, y)| (x * unforeseen, y * unforeseen))
                        .collect(),
                }
            },
        )
}

fn shape(c: &Case) -> Shape<f64, 2> {
    let s = c.size;
    match c.shape {
        0 => Shape::circle(Vector2::zeros(), s).unwrap(),
        1 => Shape::segment(Vector2::new(-s, 0.3 * s), Vector2::new(s, -0.2 * s)).unwrap(),
        _ => {
            let v = [(-s, -s), (s, -s), (s, s), (-s, s)].map(|(x, y)| Vector2::new(x, y));
            Shape::Polygon(Polygon::new(&v).unwrap())
        }
    }
}

/// Runs the case; returns the smallest clearance after a step and the
/// largest unforeseen velocity change.
fn run(c: &Case) -> (f64, f64) {
    let shape = shape(c);
    let gain = c.rate / c.dt;
    let thr = c.desired + 5.0 * (c.speed + 3.0) * c.dt + 1.0;
    let mut u = Vector2::new(c.velocity.0, c.velocity.1);
    let obstacle = Obstacle::new(shape, c.desired, thr)
        .unwrap()
        .with_gain(gain)
        .unwrap()
        .with_rule(Rule::Damper)
        .with_velocity(u)
        .unwrap();
    // The start: `extra` beyond d, found by marching out from the shape.
    let dir = Vector2::new(c.angle.cos(), c.angle.sin());
    let mut p = dir * (c.size + c.desired);
    while shape.nearest(&p).clearance < c.desired + c.extra {
        p += dir * 0.01;
    }
    let mut ctrl = Controller::<f64, Builtin<f64, 2>, 2, 2>::new(Scheme::Nsb);
    ctrl.push(obstacle.into()).unwrap();
    let goal = Goal::new(Vector2::new(c.goal.0, c.goal.1), 1.0 / c.dt).unwrap();
    ctrl.push(goal.with_max_speed(c.speed).unwrap().into())
        .unwrap();
    let mut robot = Holonomic::new(p).unwrap();
    let mut closest = f64::INFINITY;
    let mut largest_kick = 0.0_f64;
    for kick in &c.kicks {
        let v = ctrl.step(&robot.position());
        robot.apply(&v, c.dt);
        // The obstacle moves at u plus what the robot could not foresee.
        let kick = Vector2::new(kick.0, kick.1);
        largest_kick = largest_kick.max(kick.norm());
        let actual = u + kick;
        let Builtin::Obstacle(o) = &mut ctrl.slots_mut()[0].task else {
            unreachable!()
        };
        o.set_centre(o.centre() + actual * c.dt).unwrap();
        o.set_velocity(actual).unwrap();
        u = actual;
        closest = closest.min(o.shape().nearest(&robot.position()).clearance);
    }
    (closest, largest_kick)
}

/// Rounding in σ and in the step, relative to the scenario's scale.
const SLACK: f64 = 1e-9;

proptest! {
    #![proptest_config(config())]

    /// Exact feed-forward: never closer than d.
    #[test]
    fn a_robot_that_starts_outside_d_stays_outside(c in case(0.0)) {
        let (closest, _) = run(&c);
        prop_assert!(closest >= c.desired - SLACK, "closest {closest} < d = {}", c.desired);
    }

    /// A velocity that changes during the step: the loss is bounded by the
    /// unforeseen travel, `E Δt` per step, accumulated as `1/(λΔt)` steps.
    #[test]
    fn an_unforeseen_change_costs_at_most_its_travel(c in case(0.5)) {
        let (closest, kick) = run(&c);
        let bound = c.desired - kick * c.dt / c.rate;
        prop_assert!(closest >= bound - SLACK, "closest {closest} < {bound}");
    }
}

/// The bound is not vacuous: the paper's geometric rule, which acts only once
/// σ < d, lets the robot into the forbidden zone on a case the damper keeps out.
#[test]
fn the_geometric_rule_crosses_d_where_the_damper_does_not() {
    let shape = Shape::circle(Vector2::zeros(), 1.0).unwrap();
    let clearance = |rule: Rule<f64>| {
        let o = Obstacle::new(shape, 1.0, 3.0)
            .unwrap()
            .with_gain(5.0)
            .unwrap()
            .with_rule(rule);
        let mut c = Controller::<f64, Builtin<f64, 2>, 2, 2>::new(Scheme::Nsb);
        c.push(o.into()).unwrap();
        c.push(
            Goal::new(Vector2::new(10.0, 0.1), 5.0)
                .unwrap()
                .with_max_speed(2.0)
                .unwrap()
                .into(),
        )
        .unwrap();
        let mut robot = Holonomic::new(Vector2::new(-6.0, 0.0)).unwrap();
        let mut closest = f64::INFINITY;
        for _ in 0..200 {
            let v = c.step(&robot.position());
            robot.apply(&v, 0.1);
            closest = closest.min(shape.nearest(&robot.position()).clearance);
        }
        closest
    };
    assert!(clearance(Rule::Geometric) < 1.0 - 0.05);
    assert!(clearance(Rule::Damper) >= 1.0 - SLACK);
}
