//! The paper's future work (section V): local minima, non-point obstacles,
//! non-holonomic robots and moving obstacles.

use approx::assert_relative_eq;
use nsb::nalgebra::Vector2;
use nsb::prelude::*;
use nsb::sim::Outcome;

type Planar = Controller<f64, Builtin<f64, 2>, 2, 4>;

fn v(x: f64, y: f64) -> Vector2<f64> {
    Vector2::new(x, y)
}

/// Start, obstacle and goal on one line: the local minimum of the paper's conclusion.
fn collinear(scheme: Scheme, escape: Escape<f64>, wall_follow: bool) -> Summary<f64, 4> {
    let mut c = Planar::new(scheme).with_speed_limit(5.0).unwrap();
    let obstacle = Obstacle::point(v(20.0, 0.0), 8.0, 10.0)
        .unwrap()
        .with_gain(10.0)
        .unwrap();
    c.push(obstacle.with_escape(escape).into()).unwrap();
    if wall_follow {
        let shape = Shape::circle(v(20.0, 0.0), 0.0).unwrap();
        c.push(WallFollow::new(shape, 8.5, 5.0, 0.5).unwrap().into())
            .unwrap();
    }
    to_the_goal_at_40_0(c)
}

/// Adds the goal at [40, 0] below `c`'s tasks and runs from the origin, with
/// the stall detector on.
fn to_the_goal_at_40_0(mut c: Planar) -> Summary<f64, 4> {
    let goal = Goal::new(v(40.0, 0.0), 1.0)
        .unwrap()
        .with_max_speed(5.0)
        .unwrap();
    c.push(goal.into()).unwrap();
    let settings = Settings::new(0.05, 0.8, 60.0)
        .unwrap()
        .with_stall(Stall::new(20, 0.05).unwrap());
    Simulation::new(c, Holonomic::new(v(0.0, 0.0)).unwrap(), settings).run()
}

#[test]
fn collinear_nsb_without_remedy_is_reported_stuck() {
    let s = collinear(Scheme::Nsb, Escape::None, false);
    assert_eq!(s.outcome(), Outcome::Stuck);
    assert!(
        s.steps() < 400,
        "the stall detector ends the run early ({} steps)",
        s.steps()
    );
}

#[test]
fn collinear_reaches_the_goal_with_tangential_escape() {
    for scheme in [Scheme::Nsb, Scheme::NsbStrict] {
        let s = collinear(scheme, Escape::tangential(2.0).unwrap(), false);
        assert_eq!(s.outcome(), Outcome::Reached, "{scheme}: {s:?}");
        assert!(
            s.min_clearance(0).unwrap() >= 8.0 - 0.25 - 1e-9,
            "{scheme}: {s:?}"
        );
    }
}

#[test]
fn collinear_reaches_the_goal_with_wall_following() {
    let s = collinear(Scheme::Nsb, Escape::None, true);
    assert_eq!(s.outcome(), Outcome::Reached);
    assert!(s.min_clearance(0).unwrap() >= 8.0 - 0.25 - 1e-9);
}

/// σ1 of an obstacle at `p` (its clearance), by evaluating the task.
fn clearance(o: &Obstacle<f64, 2>, p: Vector2<f64>) -> f64 {
    let mut o = *o;
    o.evaluate(&Context::at(p)).approach().unwrap().clearance
}

fn shapes() -> Vec<Obstacle<f64, 2>> {
    let square =
        Polygon::<f64, 2>::new(&[v(0.0, 0.0), v(4.0, 0.0), v(4.0, 3.0), v(0.0, 3.0)]).unwrap();
    let triangle = Polygon::new(&[v(10.0, 0.0), v(8.0, 5.0), v(6.0, 0.5)]).unwrap();
    vec![
        Obstacle::circle(v(1.0, 2.0), 1.5, 1.0, 2.0).unwrap(),
        Obstacle::segment(v(-2.0, -1.0), v(3.0, 2.0), 1.0, 2.0).unwrap(),
        Obstacle::polygon(square, 1.0, 2.0).unwrap(),
        Obstacle::polygon(triangle, 1.0, 2.0).unwrap(),
    ]
}

#[test]
fn jacobian_is_the_gradient_of_the_clearance() {
    // Central differences on a grid around each shape, skipping points within
    // h of a kink (the medial axis inside a polygon, the shape itself).
    let h = 1e-6;
    let mut checked = 0;
    for o in shapes() {
        for i in -12..=24 {
            for j in -12..=16 {
                let p = v(i as f64 * 0.5 + 0.13, j as f64 * 0.5 + 0.07);
                let mut task = o;
                let out = task.evaluate(&Context::at(p));
                let numeric = v(
                    (clearance(&o, p + v(h, 0.0)) - clearance(&o, p - v(h, 0.0))) / (2.0 * h),
                    (clearance(&o, p + v(0.0, h)) - clearance(&o, p - v(0.0, h))) / (2.0 * h),
                );
                // Skip kinks: where the one-sided differences disagree.
                let fwd = (clearance(&o, p + v(h, 0.0)) - clearance(&o, p)) / h;
                let bwd = (clearance(&o, p) - clearance(&o, p - v(h, 0.0))) / h;
                if (fwd - bwd).abs() > 1e-4 {
                    continue;
                }
                let analytic = out.jacobian.row(0);
                assert!(
                    (analytic - numeric).norm() < 1e-5,
                    "{:?} at {p:?}: J = {analytic:?}, finite differences {numeric:?}",
                    o.shape()
                );
                checked += 1;
            }
        }
    }
    assert!(checked > 3000, "only {checked} points checked");
}

#[test]
fn closest_points_of_a_box() {
    let square =
        Polygon::<f64, 2>::new(&[v(0.0, 0.0), v(4.0, 0.0), v(4.0, 3.0), v(0.0, 3.0)]).unwrap();
    let s = Shape::Polygon(square);
    // Beside an edge, at a corner, and inside (nearest edge: the bottom one).
    let n = s.nearest(&v(2.0, -2.0));
    assert_relative_eq!(n.point, v(2.0, 0.0));
    assert_relative_eq!(n.clearance, 2.0);
    let n = s.nearest(&v(7.0, 7.0));
    assert_relative_eq!(n.point, v(4.0, 3.0));
    assert_relative_eq!(n.clearance, 5.0);
    assert_relative_eq!(n.normal.unwrap(), v(0.6, 0.8));
    let n = s.nearest(&v(2.0, 0.5));
    assert_relative_eq!(n.clearance, -0.5);
    assert_relative_eq!(n.normal.unwrap(), v(0.0, -1.0));
    assert_relative_eq!(n.point, v(2.0, 0.0));
    // Concave is fine; self-intersecting or degenerate vertex lists are refused.
    let concave = [v(0.0, 0.0), v(2.0, 0.0), v(1.0, 0.2), v(1.0, 2.0)];
    assert!(Polygon::<f64, 2>::new(&concave).is_ok());
    let bowtie = [v(0.0, 0.0), v(2.0, 0.0), v(0.0, 2.0), v(2.0, 2.0)];
    assert!(Polygon::<f64, 2>::new(&bowtie).is_err());
    assert!(Polygon::<f64, 2>::new(&[v(0.0, 0.0), v(1.0, 0.0), v(2.0, 0.0)]).is_err());
    assert!(Polygon::<f64, 2>::new(&[v(0.0, 0.0), v(1.0, 0.0)]).is_err());
    assert!(Polygon::<f64, 2>::new(&[v(0.0, 0.0), v(1.0, f64::NAN), v(2.0, 1.0)]).is_err());
}

#[test]
fn normal_turns_smoothly_around_a_corner() {
    // Walk around the box's corner at a constant distance: r̂ must rotate
    // continuously, never jump from one edge's normal to the other's.
    let square =
        Polygon::<f64, 2>::new(&[v(0.0, 0.0), v(4.0, 0.0), v(4.0, 3.0), v(0.0, 3.0)]).unwrap();
    let s = Shape::Polygon(square);
    let mut last = s.nearest(&v(5.0, 1.0)).normal.unwrap();
    for k in 0..=200 {
        let y = 1.0 + 4.0 * k as f64 / 200.0; // x = 5 from y = 1 (beside the edge) to y = 5 (past the corner)
        let n = s.nearest(&v(5.0, y)).normal.unwrap();
        assert!(
            n.dot(&last) > 0.999,
            "r̂ jumped at y = {y}: {last:?} → {n:?}"
        );
        last = n;
    }
}

#[test]
fn nsb_keeps_the_top_task_untouched_for_walls_and_boxes() {
    for o in shapes() {
        for (i, p) in [
            v(-1.0, 5.0),
            v(5.5, 1.0),
            v(2.0, 3.8),
            v(4.6, 3.7),
            v(9.0, 2.0),
        ]
        .into_iter()
        .enumerate()
        {
            let mut c = Planar::new(Scheme::Nsb);
            let obstacle = o.with_gain(3.0).unwrap().with_rule(Rule::Always);
            c.push(obstacle.into()).unwrap();
            c.push(Goal::new(v(30.0, -20.0 + i as f64), 1.0).unwrap().into())
                .unwrap();
            let cmd = c.step(&p);
            let top = c.slots()[0].output();
            let j = top.jacobian;
            assert_relative_eq!(j.apply(&cmd)[0], j.apply(&top.velocity)[0], epsilon = 1e-9);
        }
    }
}

#[test]
fn corridor_nsb_passes_a_gap_without_touching_the_boxes() {
    // Two boxes with a 10 cm gap, a wall behind them off to the side.
    let left = Polygon::new(&[v(18.0, 5.0), v(26.0, 5.0), v(26.0, 20.0), v(18.0, 20.0)]).unwrap();
    let right =
        Polygon::new(&[v(18.0, -20.0), v(26.0, -20.0), v(26.0, -5.0), v(18.0, -5.0)]).unwrap();
    let mut c = Controller::<f64, Builtin<f64, 2>, 2, 4>::new(Scheme::Nsb)
        .with_speed_limit(5.0)
        .unwrap();
    for b in [left, right] {
        c.push(
            Obstacle::polygon(b, 3.0, 5.0)
                .unwrap()
                .with_gain(10.0)
                .unwrap()
                .into(),
        )
        .unwrap();
    }
    c.push(
        Goal::new(v(45.0, 2.0), 1.0)
            .unwrap()
            .with_max_speed(5.0)
            .unwrap()
            .into(),
    )
    .unwrap();
    let settings = Settings::new(0.05, 0.8, 60.0).unwrap();
    let s = Simulation::new(c, Holonomic::new(v(0.0, 8.0)).unwrap(), settings).run();
    assert!(s.reached_goal(), "{s:?}");
    for i in 0..2 {
        assert!(s.min_clearance(i).unwrap() > 0.0, "touched box {i}: {s:?}");
    }
}

mod unicycle {
    use super::*;
    use nsb::robot::Unicycle;
    use proptest::prelude::*;

    fn robot(heading: f64) -> Unicycle<f64> {
        Unicycle::new(v(1.0, -2.0), heading, 2.0, 10.0)
            .unwrap()
            .with_max_wheel_speed(6.0)
            .unwrap()
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 512, ..ProptestConfig::default() })]

        #[test]
        fn wheel_limits_hold_and_keep_the_direction(
            heading in -3.2..3.2f64, ux in -50.0..50.0f64, uy in -50.0..50.0f64,
        ) {
            let r = robot(heading);
            let w = r.wheels_for(&v(ux, uy));
            prop_assert!(w.left.abs() <= 6.0 + 1e-12 && w.right.abs() <= 6.0 + 1e-12);
            // The look-ahead point moves along u, only slower: R(φ)[v, bω] ∥ u.
            let (s, c) = heading.sin_cos();
            let point = v(c * w.forward - s * 2.0 * w.turn_rate, s * w.forward + c * 2.0 * w.turn_rate);
            let u = v(ux, uy);
            prop_assert!((point.x * u.y - point.y * u.x).abs() <= 1e-9 * (1.0 + u.norm_squared()));
            prop_assert!(point.dot(&u) >= 0.0);
            prop_assert!(point.norm() <= u.norm() + 1e-9);
        }
    }

    #[test]
    fn small_commands_pass_unscaled() {
        let r = robot(0.3);
        let u = v(0.5, 0.2);
        let w = r.wheels_for(&u);
        let (s, c) = 0.3f64.sin_cos();
        let point = v(
            c * w.forward - s * 2.0 * w.turn_rate,
            s * w.forward + c * 2.0 * w.turn_rate,
        );
        assert_relative_eq!(point, u, epsilon = 1e-12);
    }

    #[test]
    fn the_paper_scenario_with_a_differential_drive_robot() {
        let c = nsb::paper::controller::<f64>(Scheme::Nsb);
        let r = Unicycle::with_point_at(v(0.0, 0.0), 0.0, 1.0, 10.0)
            .unwrap()
            .with_max_wheel_speed(8.0)
            .unwrap();
        let mut sim = Simulation::new(c, r, nsb::paper::settings());
        let mut worst = 0.0f64;
        while sim.step().is_some() {
            let w = sim.robot().wheels();
            worst = worst.max(w.left.abs()).max(w.right.abs());
        }
        let s = sim.summary();
        assert!(s.reached_goal(), "{s:?}");
        assert!(worst <= 8.0 + 1e-12, "a wheel ran at {worst}");
        assert!(s.min_clearance(0).unwrap() >= 8.0 - 0.25 - 1e-9, "{s:?}");
    }
}

#[test]
fn moving_obstacle_feed_forward_keeps_the_clearance() {
    // An obstacle drifts towards a robot holding station at the goal: with the
    // eq. (4) feed-forward σ̇_d the clearance error stays smaller than without.
    let run = |feed_forward: bool| {
        let mut c = Planar::new(Scheme::Nsb);
        let u = v(-1.0, 0.0);
        let mut o = Obstacle::point(v(14.0, 0.0), 8.0, 10.0)
            .unwrap()
            .with_gain(2.0)
            .unwrap();
        o = o.with_rule(Rule::Inside).with_velocity(u).unwrap();
        let task: Builtin<f64, 2> = o.into();
        c.push(task).unwrap();
        c.push(Goal::new(v(0.0, 0.0), 1.0).unwrap().into()).unwrap();
        let mut p = v(0.0, 0.0);
        let mut worst: f64 = 0.0;
        for _ in 0..200 {
            let cmd = c.step(&p);
            let out = c.slots()[0].output();
            if let Some(a) = out.approach()
                && a.clearance < 8.0
            {
                worst = worst.max(8.0 - a.clearance);
            }
            let cmd = if feed_forward {
                cmd
            } else {
                // Remove the feed-forward part r̂ (r̂·u) to compare.
                let r = out.jacobian.row(0);
                if out.is_active() {
                    cmd - r * r.dot(&u)
                } else {
                    cmd
                }
            };
            p += cmd * 0.05;
            c.advance(0.05);
        }
        worst
    };
    let with = run(true);
    let without = run(false);
    assert!(
        with < 0.5 * without,
        "with feed-forward {with}, without {without}"
    );
}

#[test]
fn tangential_escape_keeps_its_side_at_a_flat_wall() {
    // A wall across the line from start to goal, the goal straight behind its
    // middle: the goal line is crossed at the wall's middle, where the
    // escape's own side would flip every step; the obstacle keeps the side it
    // chose, so the robot slides to the wall's end and around it.
    let mut c = Planar::new(Scheme::Nsb).with_speed_limit(5.0).unwrap();
    let wall = Obstacle::segment(v(20.0, -6.0), v(20.0, 6.0), 3.0, 5.0).unwrap();
    let wall = wall
        .with_gain(10.0)
        .unwrap()
        .with_escape(Escape::tangential(3.0).unwrap());
    c.push(wall.into()).unwrap();
    let s = to_the_goal_at_40_0(c);
    assert_eq!(s.outcome(), Outcome::Reached, "{s:?}");
    assert!(s.min_clearance(0).unwrap() >= 3.0 - 0.25 - 1e-9, "{s:?}");
}

/// A moving goal has one source of truth: the run ends when the robot is
/// within tolerance of where the goal task's target is *now*, not of where it
/// started (a robot passing the start point does not end the run).
#[test]
fn a_moving_goal_ends_the_run_where_it_is_now() {
    let start_goal = v(20.0, 0.0);
    let goal = Goal::new(start_goal, 1.0)
        .unwrap()
        .with_max_speed(5.0)
        .unwrap()
        .with_target_velocity(v(0.0, 1.5))
        .unwrap();
    let mut c = Planar::new(Scheme::Nsb).with_speed_limit(5.0).unwrap();
    c.push(goal.into()).unwrap();
    let settings = Settings::new(0.05, 0.8, 60.0).unwrap();
    let mut sim = Simulation::new(c, Holonomic::new(v(0.0, 0.0)).unwrap(), settings);
    let mut closest_to_start_goal = f64::INFINITY;
    while let Some(s) = sim.step() {
        closest_to_start_goal = closest_to_start_goal.min((s.position - start_goal).norm());
    }
    assert!(sim.summary().reached_goal(), "{:?}", sim.summary());
    let end = sim.robot().position();
    let goal_now = sim.controller().goal().unwrap();
    assert!((end - goal_now).norm() < 0.8, "{end} vs {goal_now}");
    // The goal moved on by 1.5 cm/s for the whole run, and the robot never
    // came near where it started.
    let t = sim.summary().time(sim.summary().steps());
    assert_relative_eq!(goal_now.y, 1.5 * t, epsilon = 1e-9);
    assert!(goal_now.y > 5.0, "{goal_now}");
    assert!(closest_to_start_goal > 2.0, "{closest_to_start_goal}");
}
