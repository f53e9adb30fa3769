//! The control loop never touches the heap: a counting global allocator sees
//! zero allocations over 10 000 control steps for every scheme, for the
//! paper's controller, for a bigger one (8 obstacles of every shape and
//! activation rule, wall following) and for `Simulation::step` with the
//! holonomic and the unicycle robot.
//!
//! The test harness allocates on its own threads (output capture, result
//! reporting), so only allocations made on the measuring thread while its
//! thread-local flag is up are counted.
#![allow(unsafe_code)] // a `GlobalAlloc` impl is unsafe by definition

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicUsize, Ordering};

use nsb::nalgebra::Vector2;
use nsb::paper;
use nsb::prelude::*;

/// Wraps the system allocator and counts the calls made while measuring.
struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

thread_local! {
    // `const` initialisation: reading the flag never allocates itself.
    static MEASURING: Cell<bool> = const { Cell::new(false) };
}

fn note() {
    // `try_with`: during thread teardown the slot may be gone; then we are not measuring.
    if MEASURING.try_with(Cell::get).unwrap_or(false) {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
    }
}

// SAFETY: every call is forwarded unchanged to `System`, which upholds the contract.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        note();
        // SAFETY: same layout contract as the caller's.
        unsafe { System.alloc(layout) }
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        note();
        // SAFETY: as above.
        unsafe { System.alloc_zeroed(layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        note();
        // SAFETY: `ptr` was allocated by `System` through this wrapper with `layout`.
        unsafe { System.realloc(ptr, layout, new_size) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: `ptr` was allocated by `System` through this wrapper with `layout`.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Allocations made on this thread while `f` runs.
fn allocations_in<R>(f: impl FnOnce() -> R) -> (usize, R) {
    ALLOCATIONS.store(0, Ordering::SeqCst);
    MEASURING.with(|m| m.set(true));
    let result = f();
    MEASURING.with(|m| m.set(false));
    (ALLOCATIONS.load(Ordering::SeqCst), result)
}

const STEPS: usize = 10_000;

/// A deterministic sweep of positions that crosses every zone of the paper's
/// obstacle (outside, detection, forbidden, the centre itself) and the goal.
fn sweep(i: usize) -> Vector2<f64> {
    let t = i as f64 * 0.013;
    let radius = 12.0 * (1.0 + (t * 0.7).sin()) * 0.5 + 0.0; // 0 ..= 12 cm
    Vector2::new(20.0 + radius * t.cos(), -5.0 + radius * (1.3 * t).sin())
}

/// The paper's controller under `scheme` with `rule`, stepped `STEPS` times.
fn paper_steps(scheme: Scheme, rule: Rule<f64>) -> Vector2<f64> {
    let mut c = paper::controller_with(scheme, rule);
    let mut acc = Vector2::zeros();
    for i in 0..STEPS {
        acc += c.step(&sweep(i));
    }
    acc
}

/// Eight obstacles (circles, segments, convex polygons; every activation rule,
/// both reference velocities, some with the tangential escape), a wall-following
/// task and a goal.
type Big = Controller<f64, Builtin<f64, 2>, 2, 10>;

fn big_controller(scheme: Scheme) -> Big {
    let rules = [
        Rule::Geometric,
        Rule::Inside,
        Rule::Always,
        Rule::hysteresis(0.5).unwrap(),
        Rule::smooth(0.5).unwrap(),
        Rule::Geometric,
        Rule::hysteresis(0.2).unwrap(),
        Rule::smooth(1.0).unwrap(),
    ];
    let mut c = Big::new(scheme).with_speed_limit(5.0).unwrap();
    for (i, rule) in rules.into_iter().enumerate() {
        let angle = i as f64 * std::f64::consts::TAU / 8.0;
        let centre = Vector2::new(20.0 + 8.0 * angle.cos(), -5.0 + 8.0 * angle.sin());
        let reference = if i % 2 == 0 {
            ReferenceVelocity::LowerPriority
        } else {
            ReferenceVelocity::Previous
        };
        let o = match i % 3 {
            0 => Obstacle::circle(centre, 1.0 + 0.25 * i as f64, 2.0, 4.0),
            1 => Obstacle::segment(centre, centre + Vector2::new(1.5, -1.0), 2.0, 4.0),
            _ => {
                let square = [
                    centre + Vector2::new(-1.0, -1.0),
                    centre + Vector2::new(1.0, -1.0),
                    centre + Vector2::new(1.0, 1.0),
                    centre + Vector2::new(-1.0, 1.0),
                ];
                Obstacle::polygon(Polygon::new(&square).unwrap(), 2.0, 4.0)
            }
        }
        .unwrap()
        .with_gain(10.0)
        .unwrap()
        .with_rule(rule)
        .with_reference(reference);
        let o = if i % 4 == 1 {
            o.with_escape(Escape::tangential(2.0).unwrap())
        } else {
            o
        };
        c.push_tuned(o.into(), Tuning::new(1.0, 0.3).unwrap())
            .unwrap();
    }
    let wall = WallFollow::new(
        Shape::circle(Vector2::new(20.0, -5.0), 3.0).unwrap(),
        6.0,
        3.0,
        0.5,
    )
    .unwrap();
    c.push(wall.into()).unwrap();
    let goal = Goal::new(Vector2::new(40.0, -3.0), 1.0)
        .unwrap()
        .with_max_speed(5.0)
        .unwrap();
    c.push(goal.into()).unwrap();
    c
}

fn big_steps(scheme: Scheme) -> Vector2<f64> {
    let mut c = big_controller(scheme);
    let mut acc = Vector2::zeros();
    for i in 0..STEPS {
        acc += c.step(&sweep(i));
    }
    acc
}

/// Whole simulations (construction included), restarted until `STEPS` steps ran.
fn simulation_steps(scheme: Scheme) -> usize {
    let mut done = 0;
    while done < STEPS {
        let mut sim = paper::simulation::<f64>(scheme);
        while done < STEPS && sim.step().is_some() {
            done += 1;
        }
    }
    done
}

/// One simulation of 10 000 steps: robot, obstacle and goal on one line, the
/// local minimum the paper's conclusions mention, so the robot never arrives.
fn stuck_simulation(scheme: Scheme) -> (usize, bool) {
    let mut c = big_controller(scheme);
    c.slots_mut()[9].task = Goal::new(Vector2::new(60.0, -5.0), 1.0)
        .unwrap()
        .with_max_speed(5.0)
        .unwrap()
        .into();
    let settings = Settings::new(0.05, 0.8, 0.05 * STEPS as f64).unwrap();
    let robot = Holonomic::new(Vector2::new(0.0, -5.0)).unwrap();
    let mut sim = Simulation::new(c, robot, settings);
    let mut n = 0;
    while sim.step().is_some() {
        n += 1;
    }
    (n, sim.summary().reached_goal())
}

/// The unicycle (non-holonomic) robot driven by the big controller, with stall
/// detection on, restarted until `STEPS` steps ran.
fn unicycle_steps(scheme: Scheme) -> usize {
    let mut done = 0;
    while done < STEPS {
        let robot = Unicycle::with_point_at(Vector2::new(0.0, 0.0), 0.3, 2.0, 10.0)
            .unwrap()
            .with_max_wheel_speed(6.0)
            .unwrap();
        let settings = Settings::new(0.05, 0.8, 60.0)
            .unwrap()
            .with_stall(Stall::new(40, 0.05).unwrap());
        let mut sim = Simulation::new(big_controller(scheme), robot, settings);
        while done < STEPS && sim.step().is_some() {
            done += 1;
        }
    }
    done
}

#[test]
fn control_steps_never_allocate() {
    // The counter works: an allocation on the measuring thread is seen.
    let (n, b) = allocations_in(|| Box::new(std::hint::black_box(1_u64)));
    assert!(n >= 1, "the counting allocator missed a Box");
    drop(b);

    let rules = [
        Rule::Geometric,
        Rule::hysteresis(0.1).unwrap(),
        Rule::smooth(0.3).unwrap(),
    ];
    for scheme in Scheme::ALL {
        for rule in rules {
            let (n, v) = allocations_in(|| paper_steps(scheme, rule));
            assert_eq!(n, 0, "paper controller, {scheme}, {rule:?}");
            assert!(v.iter().all(|x| x.is_finite()));
        }

        let (n, v) = allocations_in(|| big_steps(scheme));
        assert_eq!(n, 0, "8-obstacle controller, {scheme}");
        assert!(v.iter().all(|x| x.is_finite()));

        let (n, done) = allocations_in(|| simulation_steps(scheme));
        assert_eq!(n, 0, "Simulation::step, {scheme}");
        assert_eq!(done, STEPS);

        let (n, done) = allocations_in(|| unicycle_steps(scheme));
        assert_eq!(n, 0, "unicycle Simulation::step, {scheme}");
        assert_eq!(done, STEPS);

        let (n, (steps, reached)) = allocations_in(|| stuck_simulation(scheme));
        assert_eq!(n, 0, "10 000-step simulation, {scheme}");
        assert_eq!(steps, STEPS, "{scheme}: reached={reached}");
    }
}
