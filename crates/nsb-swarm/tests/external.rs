//! The swarm driven by an external simulator (`Swarm::command`): the host
//! owns the states, the robots' tasks keep theirs.

use nsb_core::nalgebra::Vector2;
use nsb_core::task::Shape;
use nsb_swarm::{
    Command, Model, Sensed, Swarm, SwarmError, SwarmOptions, layout, unlimited_unicycle,
};

fn distance(a: [f64; 2], b: [f64; 2]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt()
}

/// A host that integrates holonomic robots by forward Euler, stops each one
/// within `tolerance` of its goal and counts contacts between discs.
/// Returns (arrived, contact steps, steps).
fn host_holonomic(
    s: &mut Swarm,
    goals: &[[f64; 2]],
    tolerance: f64,
    steps: usize,
) -> (usize, usize, usize) {
    let n = goals.len();
    let radius = s.radii()[0];
    let mut p: Vec<[f64; 2]> = s.positions().to_vec();
    let mut v = vec![[0.0; 2]; n];
    let mut active = vec![true; n];
    let mut contacts = 0;
    for k in 0..steps {
        if !active.iter().any(|a| *a) {
            return (n, contacts, k);
        }
        let sensed = Sensed {
            positions: &p,
            velocities: Some(&v),
            active: Some(&active),
            ..Sensed::default()
        };
        let c = s.command(&sensed).unwrap();
        for i in 0..n {
            v[i] = c[i].velocity;
            p[i][0] += v[i][0] * s.dt();
            p[i][1] += v[i][1] * s.dt();
            if active[i] && distance(p[i], goals[i]) < tolerance {
                active[i] = false;
                v[i] = [0.0; 2];
            }
        }
        for i in 0..n {
            for j in i + 1..n {
                if distance(p[i], p[j]) < 2.0 * radius {
                    contacts += 1;
                }
            }
        }
    }
    (active.iter().filter(|a| !**a).count(), contacts, steps)
}

#[test]
fn a_host_driven_circle_swap_arrives_without_contact() {
    let (starts, goals) = layout::circle(16, 5.0, [0.0, 0.0]);
    let mut s = Swarm::new(&starts, &goals, 0.2, 1.0, 0.1, SwarmOptions::default()).unwrap();
    let (arrived, contacts, steps) = host_holonomic(&mut s, &goals, 0.15, 1500);
    assert_eq!(arrived, 16, "after {steps} steps");
    assert_eq!(contacts, 0);
}

#[test]
fn host_driven_and_internal_runs_agree() {
    // The host integrates exactly as the engine does: the same trajectories
    // up to the rounding of reading a velocity back off a step.
    let starts = [[0.0, 0.0], [6.0, 0.3]];
    let goals = [[6.0, 0.0], [0.0, 0.3]];
    let o = SwarmOptions {
        goal_tolerance: Some(1e-3),
        ..SwarmOptions::default()
    };
    let mut inside = Swarm::new(&starts, &goals, 0.5, 1.0, 0.1, o.clone()).unwrap();
    let mut outside = Swarm::new(&starts, &goals, 0.5, 1.0, 0.1, o).unwrap();
    let mut p = starts.to_vec();
    for _ in 0..40 {
        inside.step();
        let c = outside
            .command(&Sensed {
                positions: &p,
                ..Sensed::default()
            })
            .unwrap();
        for i in 0..2 {
            p[i][0] += c[i].velocity[0] * 0.1;
            p[i][1] += c[i].velocity[1] * 0.1;
        }
    }
    let moved = distance(inside.positions()[0], starts[0]);
    assert!(moved > 2.0, "{moved}");
    for (i, q) in p.iter().enumerate() {
        assert!(distance(inside.positions()[i], *q) < 1e-9, "robot {i}");
    }
}

#[test]
fn an_inactive_robot_gets_no_command_and_is_kept_apart_from_with_its_velocity() {
    // Robot 1 is a moving obstacle the host drives towards robot 0.
    let starts = [[0.0, 0.0], [2.0, 0.0]];
    let goals = [[5.0, 0.0], [2.0, 0.0]];
    let mut s = Swarm::new(&starts, &goals, 0.2, 1.0, 0.1, SwarmOptions::default()).unwrap();
    let p = [[0.0, 0.0], [0.75, 0.0]];
    let still = s
        .command(&Sensed {
            positions: &p,
            velocities: Some(&[[0.0, 0.0], [0.0, 0.0]]),
            active: Some(&[true, false]),
            ..Sensed::default()
        })
        .unwrap();
    assert_eq!(still[1], Command::default());
    let mut t = Swarm::new(&starts, &goals, 0.2, 1.0, 0.1, SwarmOptions::default()).unwrap();
    let coming = t
        .command(&Sensed {
            positions: &p,
            velocities: Some(&[[0.0, 0.0], [-1.0, 0.0]]),
            active: Some(&[true, false]),
            ..Sensed::default()
        })
        .unwrap();
    // Towards the goal while it stands, backing off once it comes on.
    assert!(still[0].velocity[0] > 0.0, "{:?}", still[0]);
    assert!(coming[0].velocity[0] < 0.0, "{:?}", coming[0]);
}

#[test]
fn a_moving_obstacle_pushes_the_robot_and_its_slot_keeps_following_it() {
    let at = |x: f64| Shape::Circle {
        centre: Vector2::new(x, 0.0),
        radius: 0.3,
    };
    let o = SwarmOptions {
        obstacles: vec![at(3.0)],
        ..SwarmOptions::default()
    };
    let mut s = Swarm::new(&[[0.0, 0.0]], &[[0.0, 0.0001]], 0.2, 1.0, 0.1, o).unwrap();
    let mut p = vec![[0.0, 0.0]];
    let mut x = 1.0;
    for _ in 0..10 {
        s.move_obstacle(0, at(x)).unwrap();
        let c = s
            .command(&Sensed {
                positions: &p,
                ..Sensed::default()
            })
            .unwrap();
        p[0][0] += c[0].velocity[0] * 0.1;
        p[0][1] += c[0].velocity[1] * 0.1;
        x -= 0.1;
        assert_eq!(s.followed(0), vec![(false, 0)]);
    }
    // Gap between the disc of 0.2 and the circle of 0.3 kept open.
    assert!(x - p[0][0] > 0.5, "robot at {:?}, obstacle at {x}", p[0]);
    assert!(p[0][0] < -0.3, "{:?}", p[0]);
}

#[test]
fn a_unicycle_command_is_the_look_ahead_models_inverse() {
    let model = unlimited_unicycle(0.05, 0.3, 1.0);
    let o = SwarmOptions {
        model,
        ..SwarmOptions::default()
    };
    // Its goal straight to its left: a sideways command, a pure turn.
    let mut s = Swarm::new(&[[0.05, 0.0]], &[[0.0, 5.0]], 0.2, 1.0, 0.1, o).unwrap();
    assert_eq!(s.unicycle_look_ahead(), Some(0.05));
    let c = s
        .command(&Sensed {
            positions: &[[0.0, 0.0]],
            headings: Some(&[0.0]),
            ..Sensed::default()
        })
        .unwrap()[0];
    let (v, w) = (c.velocity[0], c.velocity[1]);
    assert!(v.abs() < 0.05 && w > 0.5, "{c:?}");
    assert!(c.forward.abs() < 0.05, "{c:?}");
    // ω = u_y / b and v = u_x with u towards the goal, (−0.05, 5) from the
    // point: (v, b ω) is parallel to it, whatever the speed.
    assert!(
        (0.05 * c.turn_rate / c.forward - 5.0 / -0.05).abs() < 1e-6,
        "{c:?}"
    );
    // Clipped apart: the turn saturates, the forward speed is kept.
    let (fv, fw) = Command {
        velocity: [0.6, 0.8],
        forward: 0.6,
        turn_rate: 16.0,
    }
    .clipped(-1.0, 1.0, 2.0);
    assert_eq!((fv, fw), (0.6, 2.0));
}

#[test]
fn wrong_input_names_the_argument_and_leaves_the_swarm_as_it_was() {
    let o = SwarmOptions {
        model: Model::Unicycle {
            look_ahead: 0.05,
            wheel_base: 0.3,
            max_wheel_speed: None,
        },
        ..SwarmOptions::default()
    };
    let mut s = Swarm::new(
        &[[0.0, 0.0], [1.0, 0.0]],
        &[[3.0, 0.0], [4.0, 0.0]],
        0.2,
        1.0,
        0.1,
        o,
    )
    .unwrap();
    let before = s.positions().to_vec();
    let p = [[0.0, 0.0], [1.0, 0.0]];
    let missing = s.command(&Sensed {
        positions: &p,
        ..Sensed::default()
    });
    assert_eq!(
        missing.unwrap_err(),
        SwarmError::Length {
            what: "headings",
            expected: 2,
            got: 0
        }
    );
    let short = s.command(&Sensed {
        positions: &p[..1],
        headings: Some(&[0.0, 0.0]),
        ..Sensed::default()
    });
    assert!(matches!(
        short,
        Err(SwarmError::Length {
            what: "positions",
            ..
        })
    ));
    let nan = s.command(&Sensed {
        positions: &[[0.0, 0.0], [f64::NAN, 0.0]],
        headings: Some(&[0.0, 0.0]),
        ..Sensed::default()
    });
    let err = nan.unwrap_err();
    assert!(
        matches!(
            err,
            SwarmError::Robot {
                index: 1,
                what: "positions",
                ..
            }
        ),
        "{err}"
    );
    assert!(err.to_string().starts_with("robot 1, `positions`"), "{err}");
    let heading = s.command(&Sensed {
        positions: &p,
        headings: Some(&[0.0, f64::INFINITY]),
        ..Sensed::default()
    });
    assert!(matches!(
        heading,
        Err(SwarmError::Robot {
            index: 1,
            what: "headings",
            ..
        })
    ));
    assert_eq!(s.positions(), &before[..]);
    assert_eq!(s.steps(), 0);
    let none = s.move_obstacle(
        0,
        Shape::Circle {
            centre: Vector2::zeros(),
            radius: 1.0,
        },
    );
    assert!(matches!(
        none,
        Err(SwarmError::Length {
            what: "obstacles",
            ..
        })
    ));
}

/// A host-driven run of 80 unicycles (two work chunks) in a pool of `threads`.
fn fingerprint(threads: usize) -> Vec<u64> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    pool.install(|| {
        let (starts, goals) = layout::tiled_circles(2, 40, 8.0, 20.0);
        let o = SwarmOptions {
            model: unlimited_unicycle(0.05, 0.3, 1.0),
            ..SwarmOptions::default()
        };
        let mut s = Swarm::new(&starts, &goals, 0.4, 1.0, 0.1, o).unwrap();
        let n = starts.len();
        let mut p: Vec<[f64; 2]> = s.centres().to_vec();
        let mut h: Vec<f64> = (0..n).map(|i| s.heading(i).unwrap()).collect();
        let mut bits = Vec::new();
        for _ in 0..120 {
            let c = s
                .command(&Sensed {
                    positions: &p,
                    headings: Some(&h),
                    ..Sensed::default()
                })
                .unwrap();
            for i in 0..n {
                let (v, w) = c[i].clipped(-1.0, 1.0, 3.0);
                p[i][0] += v * h[i].cos() * 0.1;
                p[i][1] += v * h[i].sin() * 0.1;
                h[i] += w * 0.1;
                bits.extend([v.to_bits(), w.to_bits()]);
            }
        }
        bits
    })
}

#[test]
fn one_and_two_threads_agree_bit_for_bit_when_a_host_drives() {
    let one = fingerprint(1);
    assert!(one.iter().any(|b| f64::from_bits(*b) != 0.0));
    assert!(one == fingerprint(2));
}

#[test]
fn a_larger_obstacle_escape_takes_a_robot_past_a_long_face() {
    // A wall 6 long across the way, the goal straight behind its middle: the
    // robot picks a side and slides along the face. With the default escape
    // (0.25 V) the faded bias meets the goal's pull back along the face at
    // |s| = 0.2, about 1 from the middle and far from the wall's end: it
    // stalls there. With 1, only at |s| = 0.5, past the end.
    let wall = Shape::Segment {
        a: Vector2::new(2.0, -3.0),
        b: Vector2::new(2.0, 3.0),
    };
    let run = |obstacle_escape| {
        let o = SwarmOptions {
            obstacles: vec![wall],
            obstacle_escape,
            ..SwarmOptions::default()
        };
        let mut s = Swarm::new(&[[0.0, 0.0]], &[[6.0, 0.0]], 0.2, 1.0, 0.1, o).unwrap();
        s.run(600).reached
    };
    assert_eq!(run(Some(1.0)), 1);
    assert_eq!(run(None), 0);
}
