//! The engine's bookkeeping: contacts counted, outcomes, obstacles, errors.

use nsb_core::nalgebra::Vector2;
use nsb_core::task::Shape;
use nsb_swarm::{Model, Outcome, Parked, Swarm, SwarmError, SwarmOptions, layout};

fn distance(a: [f64; 2], b: [f64; 2]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt()
}

/// A swarm with the default options but what arrived robots do.
fn parked_swarm(
    parked: Parked,
    starts: &[[f64; 2]],
    goals: &[[f64; 2]],
    radius: f64,
    max_speed: f64,
    dt: f64,
) -> Swarm {
    let options = SwarmOptions {
        parked,
        ..SwarmOptions::default()
    };
    Swarm::new(starts, goals, radius, max_speed, dt, options).unwrap()
}

#[test]
fn robots_that_start_in_contact_are_counted_and_pushed_apart() {
    // Centres 0.6 apart, radii 0.5: overlapping by 0.4 from the start.
    let starts = [[0.0, 0.0], [0.6, 0.0]];
    let goals = [[-1.0, 5.0], [1.6, 5.0]];
    let mut s = Swarm::new(&starts, &goals, 0.5, 1.0, 0.1, SwarmOptions::default()).unwrap();
    assert_eq!(s.contacts().pairs_now, 1);
    assert_eq!(s.contacts().robots_touched, 2);
    let closest = s.contacts().closest.unwrap();
    assert_eq!(closest.robots, (0, 1));
    assert!((closest.gap + 0.4).abs() < 1e-12);
    let report = s.run(500);
    assert_eq!(report.reached, 2, "{report}");
    assert_eq!(s.contacts().pairs_now, 0);
    // Counted for every state they overlapped, never hidden.
    assert!(report.contacts.pair_steps >= 1);
    assert_eq!(report.contacts.robots_touched, 2);
}

#[test]
fn an_arrived_robot_holds_or_gives_way_as_told() {
    // Robot 0 starts on its goal, in the middle of robot 1's straight path.
    let starts = [[0.0, 0.0], [-5.0, 0.0]];
    let goals = [[0.0, 0.0], [5.0, 0.0]];
    for parked in [Parked::Hold, Parked::Yield] {
        let mut s = parked_swarm(parked, &starts, &goals, 0.5, 1.0, 0.1);
        assert_eq!(s.outcomes()[0], Outcome::Reached);
        let mut farthest = 0.0_f64;
        while s.step() {
            farthest = farthest.max(distance(s.positions()[0], goals[0]));
        }
        let report = s.report();
        assert_eq!(report.reached, 2, "{parked:?}: {report}");
        assert_eq!(report.contacts.robots_touched, 0, "{parked:?}: {report}");
        // Closest pairs are recorded once within d (0.3 here) of contact.
        assert!(report.contacts.closest.is_none_or(|c| c.gap > 0.0));
        match parked {
            Parked::Hold => assert_eq!(farthest, 0.0),
            // It stepped aside for robot 1, and its goal task brought it back.
            Parked::Yield => {
                assert!(farthest > 0.1, "{farthest}");
                let back = distance(s.positions()[0], goals[0]);
                assert!(back < farthest / 2.0, "{back} of {farthest}");
            }
        }
    }
}

#[test]
fn parked_robots_that_give_way_let_a_walled_in_robot_out() {
    // Robot 0 sets off from inside a cup of ten parked robots (on their
    // goals, 1.39 m apart on an arc of radius 4 that opens away from its
    // goal: gaps of 0.39 between bodies of 0.5, outside the clearance of
    // 0.3 but too narrow to pass): a local minimum while they hold, a way
    // out once they yield.
    let mut starts = vec![[0.0, 0.0]];
    let mut goals = vec![[12.0, 0.0]];
    for k in 0..10 {
        let a = (-90.0 + 20.0 * f64::from(k)).to_radians();
        starts.push([4.0 * a.cos(), 4.0 * a.sin()]);
        goals.push(starts[k as usize + 1]);
    }
    for parked in [Parked::Hold, Parked::Yield] {
        let mut s = parked_swarm(parked, &starts, &goals, 0.5, 1.0, 0.1);
        let report = s.run(3000);
        assert_eq!(report.contacts.robots_touched, 0, "{parked:?}: {report}");
        let robot0 = s.outcomes()[0];
        match parked {
            Parked::Hold => assert_eq!(robot0, Outcome::TimedOut, "{report}"),
            // And the cup closes again behind it: all home at the end.
            Parked::Yield => assert_eq!(report.reached, 11, "{report}"),
        }
    }
}

#[test]
fn each_slot_follows_its_neighbour_and_keeps_its_state() {
    // Two robots head-on: robot 0's single keep-apart slot follows robot 1
    // throughout, and the tangential escape's side it chose stays chosen.
    let mut s = Swarm::new(
        &[[0.0, 0.0], [6.0, 0.0]],
        &[[6.0, 0.0], [0.0, 0.0]],
        0.5,
        1.0,
        0.1,
        SwarmOptions::default(),
    )
    .unwrap();
    let mut sides = Vec::new();
    for _ in 0..1000 {
        if !s.step() {
            break;
        }
        if s.followed(0) == [(true, 1)] {
            let levels = s.keep_apart(0).unwrap();
            assert_eq!(levels.len(), 1);
            assert_eq!(levels[0].followed(), (true, 1));
            sides.push(levels[0].memory().escape_side);
        }
    }
    assert_eq!(s.report().reached, 2);
    let chosen: Vec<f64> = sides.iter().flatten().copied().collect();
    assert!(chosen.len() > 5, "{sides:?}");
    assert!(chosen.windows(2).all(|w| w[0] == w[1]), "{sides:?}");
}

#[test]
fn unicycles_swap_without_contact() {
    let (starts, goals) = layout::circle(12, 6.0, [0.0, 0.0]);
    let options = SwarmOptions {
        model: Model::Unicycle {
            look_ahead: 0.04,
            wheel_base: 0.3,
            max_wheel_speed: None,
        },
        ..SwarmOptions::default()
    };
    let mut s = Swarm::new(&starts, &goals, 0.4, 1.0, 0.1, options).unwrap();
    let report = s.run(3000);
    assert_eq!(report.reached, 12, "{report}");
    assert_eq!(report.contacts.robots_touched, 0, "{report}");
    assert!(s.heading(0).is_some());
    // Its disc is centred on the axle, b behind the controlled point.
    assert!((distance(s.centres()[0], s.positions()[0]) - 0.04).abs() < 1e-9);
}

#[test]
fn static_obstacles_are_kept_clear_of_with_the_body() {
    // A wall and a disc between the robots and their goals (the disc dead
    // ahead: the tangential escape takes the robot round it).
    let wall = Shape::segment(Vector2::new(-2.0, 3.0), Vector2::new(2.0, 3.0)).unwrap();
    let disc = Shape::circle(Vector2::new(6.0, 3.0), 1.0).unwrap();
    let options = SwarmOptions {
        obstacles: vec![wall, disc],
        ..SwarmOptions::default()
    };
    let starts = [[0.0, 0.0], [6.0, 0.0]];
    let goals = [[3.0, 6.0], [6.0, 6.0]];
    let mut s = Swarm::new(&starts, &goals, 0.5, 1.0, 0.1, options).unwrap();
    let mut closest = f64::INFINITY;
    for _ in 0..1000 {
        if !s.step() {
            break;
        }
        for p in s.positions() {
            for shape in [wall, disc] {
                closest = closest.min(shape.nearest(&Vector2::from(*p)).clearance);
            }
        }
    }
    assert_eq!(s.report().reached, 2, "{}", s.report());
    // The body (radius 0.5) never touched either obstacle.
    assert!(closest > 0.5, "{closest}");
}

/// A parked robot pushed off its goal by a passing neighbour is not stuck:
/// within `stall_distance` of its goal it is never judged, and its window
/// restarts when it sets off (measured from where it stood before it
/// arrived, here its start and goal, the few centimetres it was pushed
/// read as a stall).
#[test]
fn a_robot_pushed_off_its_goal_is_not_stuck() {
    let starts = [[0.0, 0.0], [-10.0, 0.0]];
    let goals = [[0.0, 0.0], [10.0, 0.0]];
    // (outcomes at the end, steps, whether robot 0 was ever on its way)
    let run = |stall_window| {
        let options = SwarmOptions {
            stall_window,
            ..SwarmOptions::default()
        };
        let mut s = Swarm::new(&starts, &goals, 0.5, 1.0, 0.1, options).unwrap();
        let mut left = false;
        while s.step() && s.steps() < 2000 {
            left |= s.outcomes()[0] == Outcome::Running;
        }
        (s.outcomes().to_vec(), s.steps(), left)
    };
    let (outcomes, steps, left) = run(Some(20));
    assert!(left, "robot 0 was never pushed off its goal");
    assert_eq!(outcomes, [Outcome::Reached; 2], "step {steps}");
    // The detector judged nothing else: the run without it is the same.
    assert_eq!(run(None), (outcomes, steps, left));
}

#[test]
fn the_stall_detector_stops_a_robot_in_a_local_minimum() {
    // Goal straight behind a long wall, no escape: NSB alone stalls (the paper's
    // local minimum); without the detector the robot would time out instead.
    let wall = Shape::segment(Vector2::new(-20.0, 3.0), Vector2::new(20.0, 3.0)).unwrap();
    let options = SwarmOptions {
        obstacles: vec![wall],
        escape: None,
        stall_window: Some(50),
        ..SwarmOptions::default()
    };
    let mut s = Swarm::new(&[[0.0, 0.0]], &[[0.0, 6.0]], 0.5, 1.0, 0.1, options.clone()).unwrap();
    let report = s.run(2000);
    assert_eq!(s.outcomes()[0], Outcome::Stuck, "{report}");
    assert!(report.steps < 200);
    let free = SwarmOptions {
        stall_window: None,
        ..options
    };
    let mut s = Swarm::new(&[[0.0, 0.0]], &[[0.0, 6.0]], 0.5, 1.0, 0.1, free).unwrap();
    assert_eq!(s.run(300).timed_out, 1);
    assert_eq!(s.outcomes()[0], Outcome::TimedOut);
}

#[test]
fn a_moved_goal_is_followed() {
    let mut s = Swarm::new(
        &[[0.0, 0.0]],
        &[[1.0, 0.0]],
        0.2,
        1.0,
        0.1,
        SwarmOptions::default(),
    )
    .unwrap();
    s.run(100);
    assert_eq!(s.outcomes()[0], Outcome::Reached);
    let mut s = Swarm::new(
        &[[0.0, 0.0]],
        &[[1.0, 0.0]],
        0.2,
        1.0,
        0.1,
        SwarmOptions::default(),
    )
    .unwrap();
    for _ in 0..5 {
        s.step();
    }
    s.set_goal(0, [0.0, 3.0]).unwrap();
    s.run(200);
    assert!(distance(s.positions()[0], [0.0, 3.0]) < 0.1);
}

#[test]
fn bad_input_names_the_robot_and_the_argument() {
    let o = SwarmOptions::default;
    let starts = [[0.0, 0.0], [1.0, 0.0]];
    let err = Swarm::new(&starts, &starts, &vec![0.5, -1.0], 1.0, 0.1, o()).unwrap_err();
    assert!(
        matches!(
            err,
            SwarmError::Robot {
                index: 1,
                what: "radii",
                ..
            }
        ),
        "{err}"
    );
    assert!(
        err.to_string()
            .starts_with("robot 1, `radii`: `radius` = -1 is out of range"),
        "{err}"
    );
    let err = Swarm::new(&starts, &starts, 0.5, &vec![1.0], 0.1, o()).unwrap_err();
    assert_eq!(
        err.to_string(),
        "`max_speeds` has 1 entries; expected 2 (one per robot)"
    );
    let err = Swarm::new(&[[f64::NAN, 0.0]], &[[0.0, 0.0]], 0.5, 1.0, 0.1, o()).unwrap_err();
    assert!(
        err.to_string()
            .starts_with("robot 0, `starts`: `state` must be a finite number"),
        "{err}"
    );
    let too_many = SwarmOptions {
        neighbours: 12,
        ..o()
    };
    let err = Swarm::new(&starts, &starts, 0.5, 1.0, 0.1, too_many).unwrap_err();
    assert_eq!(
        err.to_string(),
        "`neighbours` = 12 is out of range; it must be at most 11 (MAX_TASKS − 1)"
    );
    let fast = SwarmOptions {
        gain: Some(20.0),
        ..o()
    };
    let err = Swarm::new(&starts, &starts, 0.5, 1.0, 0.1, fast).unwrap_err();
    assert!(
        err.to_string().starts_with("`gain` = 20 is out of range"),
        "{err}"
    );
    let nan_disc = SwarmOptions {
        obstacles: vec![Shape::Circle {
            centre: Vector2::new(f64::NAN, 0.0),
            radius: 1.0,
        }],
        ..o()
    };
    let err = Swarm::new(&starts, &starts, 0.5, 1.0, 0.1, nan_disc).unwrap_err();
    assert!(
        err.to_string()
            .starts_with("`obstacles[0]`: `position` must be a finite number"),
        "{err}"
    );
    let mut s = Swarm::new(&starts, &starts, 0.5, 1.0, 0.1, o()).unwrap();
    let err = s.set_goal(2, [0.0, 0.0]).unwrap_err();
    assert_eq!(err.to_string(), "there is no robot 2; the swarm has 2");
    let err = Swarm::new(&starts, &starts, 0.5, 1.0, 0.0, o()).unwrap_err();
    assert!(
        err.to_string()
            .starts_with("`dt`: `dt` = 0 is out of range"),
        "{err}"
    );
}

#[test]
fn the_paper_rule_runs_too_and_is_told_apart() {
    // The geometric rule acts only inside d: no guarantee, but no panic and honest counts.
    let (starts, goals) = layout::circle(20, 8.0, [0.0, 0.0]);
    let options = SwarmOptions {
        rule: nsb_core::activation::Rule::Geometric,
        ..SwarmOptions::default()
    };
    let mut s = Swarm::new(&starts, &goals, 0.4, 1.0, 0.1, options).unwrap();
    let report = s.run(2000);
    assert_eq!(report.robots, 20);
    assert_eq!(report.reached + report.timed_out + report.stuck, 20);
}

#[test]
fn robots_that_start_inside_the_clearance_but_apart_never_touch() {
    // d = 3 V Δt = 0.3 by default. Inside d the damper asks for more than
    // the speed gives when neighbours press from both sides (a packed ring);
    // the contact guard, taken before the dampers, still lets no pair touch.
    // A ring packed inside d jams (robots time out, as the crate docs say of
    // rings that arrive together), so arrival is asserted for the pair only.
    for gap in [0.01, 0.1, 0.25] {
        let pair = (
            vec![[0.0, 0.0], [1.0 + gap, 0.0]],
            vec![[6.0, 0.0], [-5.0, 0.0]],
        );
        let ring = layout::crowd(40, 1.0 + gap, [0.0, 0.0]);
        for (starts, goals) in [pair, ring] {
            let mut s =
                Swarm::new(&starts, &goals, 0.5, 1.0, 0.1, SwarmOptions::default()).unwrap();
            let first = s.contacts().closest.unwrap().gap;
            // (A ring's chord is a little shorter than its arc.)
            assert!(first > 0.0 && first < gap + 1e-9, "{first}");
            // The pair arrives in under 100 steps; the ring has jammed by 600.
            let report = s.run(600);
            if starts.len() == 2 {
                assert_eq!(report.reached, 2, "gap {gap}: {report}");
            }
            assert_eq!(report.contacts.pair_steps, 0, "gap {gap}: {report}");
            assert!(
                report.contacts.closest.unwrap().gap > 0.0,
                "gap {gap}: {report}"
            );
        }
    }
}

#[test]
fn a_grid_of_robots_swaps_through_those_already_home() {
    // 64 robots (radius 1.5) 6 m apart on an 8 × 8 grid, robot (i, j) to
    // (j, i): the 8 on the diagonal start on their goals, in everyone's
    // way, and robots arrive in the others' paths. Holding, most are walled
    // in; yielding, every robot gets home without a contact.
    let at = |i: usize, j: usize| [6.0 * i as f64, 6.0 * j as f64];
    let (mut starts, mut goals) = (Vec::new(), Vec::new());
    for i in 0..8 {
        for j in 0..8 {
            starts.push(at(i, j));
            goals.push(at(j, i));
        }
    }
    for parked in [Parked::Hold, Parked::Yield] {
        let mut s = parked_swarm(parked, &starts, &goals, 1.5, 2.0, 0.25);
        let report = s.run(1500);
        assert_eq!(report.contacts.pair_steps, 0, "{parked:?}: {report}");
        match parked {
            Parked::Hold => assert!(report.not_arrived() > 20, "{report}"),
            // All home at the end, not only arrived once: the robots that
            // gave way came back (the tolerance is one step of travel).
            Parked::Yield => {
                assert_eq!(report.reached, 64, "{report}");
                let farthest = (0..64)
                    .map(|r| distance(s.positions()[r], goals[r]))
                    .fold(0.0, f64::max);
                assert!(farthest < 2.0 * 0.25, "{farthest}");
            }
        }
    }
}
