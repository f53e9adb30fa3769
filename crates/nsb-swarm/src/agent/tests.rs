//! The stack against nsb-core: a robot's command is bit for bit the one an
//! nsb-core `Controller` holding the same tasks gives, step after step (levels
//! added, dropped and kept with their state), under every scheme, several
//! rules and both reference velocities; and the lean measure of a
//! neighbour's circle is `Shape::nearest` + `Distance::measure`, bit for bit.

use nsb_core::activation::{ReferenceVelocity, Rule};
use nsb_core::nalgebra::Vector2;
use nsb_core::prelude::*;
use nsb_core::task::{Distance, Memory};

use super::pass::{measure_circle, sight};
use super::*;
use crate::neighbours::Neighbours;

type Stack = Controller<f64, Builtin<f64, 2>, 2, MAX_TASKS>;

/// A deterministic stream of numbers in `[0, 1)`.
struct Stream(u64);

impl Stream {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

const DT: f64 = 0.1;
const D: f64 = 0.3;
const THR: f64 = 0.9;
const ESCAPE: f64 = 0.25;
const OBSTACLE_ESCAPE: f64 = 0.5;

fn recipe(scheme: Scheme, rule: Rule<f64>, reference: ReferenceVelocity) -> Recipe {
    let prototype = Obstacle::circle(Vector2::zeros(), 0.0, D, THR)
        .unwrap()
        .with_gain(1.0 / DT)
        .unwrap()
        .with_rule(rule)
        .with_reference(reference);
    // The task a neighbour's level steps is the prototype's, field by field.
    let distance = neighbour_task(&prototype);
    assert_eq!(
        distance,
        Distance {
            desired: D,
            detection: THR,
            gain: 1.0 / DT,
            rule,
            reference,
            escape: Escape::None,
        }
    );
    Recipe {
        dt: DT,
        scheme,
        neighbours: 6,
        clearance: D,
        half_clearance: 0.5 * D,
        detection: THR,
        look_ahead: 0.0,
        largest_radius: 0.25,
        distance,
        escape: Some(ESCAPE),
        obstacle_escape: Some(OBSTACLE_ESCAPE),
        reciprocal: true,
        inequalities: true,
        stall_window: None,
        parked: Parked::Yield,
        // nsb-core's escape side, which the controller compared with takes.
        relative_sides: false,
        unknot: None,
        own_motion: true,
    }
}

/// The nsb-core task of a level that is new at this step (fresh memory, as
/// the level's).
fn task_of(
    level: &KeepApart,
    r: &Recipe,
    obstacles: &[Shape<f64, 2>],
    own: f64,
) -> Builtin<f64, 2> {
    let o = &r.distance;
    let task = match level.key() {
        Key::Robot(_) => Obstacle::circle(level.centre, level.radius, o.desired, o.detection)
            .unwrap()
            .with_escape(Escape::Tangential { speed: ESCAPE }),
        Key::Obstacle(s) => Obstacle::new(obstacles[s as usize], D + own, THR + own)
            .unwrap()
            .with_escape(Escape::Tangential {
                speed: OBSTACLE_ESCAPE,
            }),
    };
    task.with_gain(o.gain)
        .unwrap()
        .with_rule(o.rule)
        .with_reference(o.reference)
        .into()
}

/// Brings `stack` (whose keep-apart slots follow `keys`, the goal below them)
/// to the levels the robot used at this step: the ones gone removed, the
/// kept ones moved to where the level holds its neighbour, the new ones
/// inserted above the goal.
fn mirror(
    stack: &mut Stack,
    keys: &mut Vec<Key>,
    levels: &[KeepApart],
    r: &Recipe,
    obstacles: &[Shape<f64, 2>],
    own: f64,
) {
    for at in (0..keys.len()).rev() {
        if !levels.iter().any(|l| l.key() == keys[at]) {
            stack.remove(at);
            keys.remove(at);
        }
    }
    for level in &levels[keys.len()..] {
        stack
            .insert(keys.len(), task_of(level, r, obstacles, own))
            .unwrap();
        keys.push(level.key());
    }
    assert_eq!(
        keys.as_slice(),
        levels.iter().map(|l| l.key()).collect::<Vec<_>>()
    );
    for (slot, level) in stack.slots_mut().iter_mut().zip(levels) {
        if let (Builtin::Obstacle(o), Key::Robot(_)) = (&mut slot.task, level.key()) {
            o.set_shape(Shape::circle(level.centre, level.radius).unwrap());
            o.set_velocity(level.velocity).unwrap();
        }
    }
}

/// Twelve robots swap places across a circle past two static obstacles;
/// every robot's command at every step is its `Controller`'s, bit for bit,
/// and so is every level's activation.
fn swap_matches_the_controller(scheme: Scheme, rule: Rule<f64>, reference: ReferenceVelocity) {
    let r = recipe(scheme, rule, reference);
    let mut stream = Stream(7);
    let n = 12;
    let obstacles = [
        Shape::circle(Vector2::new(0.3, -0.2), 0.3).unwrap(),
        Shape::segment(Vector2::new(-1.0, 1.2), Vector2::new(0.4, 1.0)).unwrap(),
    ];
    let mut agents = Vec::new();
    let mut stacks = Vec::new();
    let mut radii = Vec::new();
    for i in 0..n {
        let angle = std::f64::consts::TAU * i as f64 / n as f64 + 0.05 * stream.next();
        let at = Vector2::new(angle.cos(), angle.sin()) * 2.0;
        let radius = 0.2 + 0.05 * stream.next();
        let max_speed = 1.0;
        let goal = Goal::new(-at, 1.0 / DT)
            .unwrap()
            .with_max_speed(max_speed * (1.0 - 0.3 * stream.next()))
            .unwrap();
        let mut stack = Stack::new(scheme).with_speed_limit(max_speed).unwrap();
        stack.push(goal.into()).unwrap();
        stacks.push((stack, Vec::new()));
        let mut a = Agent::new(
            goal,
            Escape::Tangential {
                speed: ESCAPE * max_speed,
            },
            Some(max_speed),
            Body::Holonomic(Holonomic::new(at).unwrap()),
            max_speed * DT,
            max_speed,
        );
        a.obstacle_escape = Escape::Tangential {
            speed: OBSTACLE_ESCAPE * max_speed,
        };
        agents.push(a);
        radii.push(radius);
    }
    let (mut active, mut levels_seen) = (0, 0);
    for k in 0..80 {
        let positions: Vec<[f64; 2]> = agents.iter().map(|a| a.body.position().into()).collect();
        let velocities: Vec<[f64; 2]> = agents.iter().map(|a| a.velocity.into()).collect();
        let running: Vec<bool> = agents
            .iter()
            .map(|a| a.outcome == Outcome::Running)
            .collect();
        let links = Neighbours::every_pair(positions.len());
        let world = World {
            positions: &positions,
            velocities: &velocities,
            radii: &radii,
            running: &running,
            neighbours: &links,
            obstacles: &obstacles,
            recipe: &r,
            step: k,
            changed: None,
        };
        for (i, (a, (stack, keys))) in agents.iter_mut().zip(&mut stacks).enumerate() {
            if !running[i] {
                continue;
            }
            let p = a.body.position();
            a.step(i, &world);
            mirror(stack, keys, a.levels(), &r, &obstacles, radii[i]);
            let v = stack.step(&p);
            let label = format!("{scheme:?} {rule:?} {reference:?}: robot {i}, step {k}");
            assert_eq!(v.map(f64::to_bits), a.previous.map(f64::to_bits), "{label}");
            for (slot, level) in stack.slots().iter().zip(a.levels()) {
                let out = slot.output();
                assert_eq!(
                    out.activation.to_bits(),
                    level.activation.to_bits(),
                    "{label}"
                );
                active += usize::from(level.activation > 0.0);
                levels_seen += 1;
            }
        }
    }
    // The run exercised what it claims to: levels came and went, some acted.
    assert!(
        levels_seen > 500 && active > 20,
        "{levels_seen} levels, {active} active"
    );
}

#[test]
fn every_scheme_gives_the_controllers_command() {
    for scheme in [Scheme::Nsb, Scheme::NsbStrict, Scheme::Lcs, Scheme::Msc] {
        for reference in [
            ReferenceVelocity::LowerPriority,
            ReferenceVelocity::Previous,
        ] {
            swap_matches_the_controller(scheme, Rule::Damper, reference);
        }
    }
}

#[test]
fn every_rule_gives_the_controllers_command() {
    for rule in [
        Rule::Geometric,
        Rule::hysteresis(0.1).unwrap(),
        Rule::smooth(0.2).unwrap(),
        Rule::Inside,
        Rule::Always,
    ] {
        swap_matches_the_controller(Scheme::Nsb, rule, ReferenceVelocity::LowerPriority);
    }
}

/// The lean measure of a neighbour's circle (the damper's) against the
/// general one, on random geometry, both references and memories; it
/// leaves the other rules to the general path.
#[test]
fn the_lean_circle_measure_is_the_general_one() {
    let mut s = Stream(11);
    let mut v = |scale: f64| Vector2::new((s.next() - 0.5) * scale, (s.next() - 0.5) * scale);
    let rules = [
        Rule::Damper,
        Rule::Geometric,
        Rule::hysteresis(0.1).unwrap(),
        Rule::smooth(0.2).unwrap(),
        Rule::Inside,
        Rule::Always,
    ];
    let mut compared = 0;
    for case in 0..4000 {
        let (centre, radius) = (v(4.0), 0.3 + (v(1.0).x + 0.5));
        let p = if case % 97 == 0 { centre } else { v(4.0) };
        let level = KeepApart {
            code: Key::Robot(1).code(),
            centre,
            radius,
            velocity: v(2.0),
            memory: Memory {
                was_active: case % 2 == 0,
                escape_side: None,
            },
            activation: 0.0,
            gap: 0.0,
        };
        let zone = Zone {
            desired: 0.3,
            detection: 1.5,
        };
        let ctx = Context {
            position: p,
            lower: v(3.0),
            previous: v(3.0),
        };
        let params = Distance {
            desired: zone.desired,
            detection: zone.detection,
            gain: 10.0,
            rule: rules[case % rules.len()],
            reference: if case % 3 == 0 {
                ReferenceVelocity::Previous
            } else {
                ReferenceVelocity::LowerPriority
            },
            escape: Escape::Tangential { speed: 0.5 },
        };
        let near = Shape::<f64, 2>::Circle { centre, radius }.nearest(&p);
        let general = params.measure(&near, &level.velocity, &level.memory, &ctx);
        match measure_circle(&params, zone, &level, sight(&level, &p), &ctx) {
            Some(lean) => {
                assert_eq!(format!("{lean:?}"), format!("{general:?}"), "case {case}");
                compared += 1;
            }
            // Only under another rule or where r̂ is undefined, which the
            // general path handles.
            None => assert!(
                params.rule != Rule::Damper || near.normal.is_none(),
                "case {case}"
            ),
        }
    }
    assert!(compared > 600, "{compared}");
}

/// The arrival test's bound on squares gives the square root's answer,
/// at the bound and around it and anywhere else.
#[test]
fn the_squared_arrival_bound_is_the_roots() {
    let mut s = Stream(5);
    for case in 0..2000 {
        let t = match case {
            0 => 0.5,
            1 => 1e-300,
            2 => 1e150,
            _ => (s.next() * 40.0 - 20.0).exp2(),
        };
        let x = below_root(t);
        assert!(x.sqrt() >= t && x.next_down().sqrt() < t, "t {t}");
        let mut y = x;
        for _ in 0..40 {
            y = y.next_down();
        }
        for _ in 0..80 {
            // A squared distance is never below zero.
            if y >= 0.0 {
                assert_eq!(y.sqrt() < t, y < x, "t {t}, y {y}");
            }
            y = y.next_up();
        }
        let z = s.next() * 4.0 * t * t;
        assert_eq!(z.sqrt() < t, z < x, "t {t}, z {z}");
    }
    for y in [f64::NAN, f64::INFINITY, 0.0] {
        assert_eq!(y.sqrt() < 0.5, y < below_root(0.5));
    }
}
