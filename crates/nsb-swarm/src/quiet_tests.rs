//! A parked robot at rest is not stepped (see `Agent::park`): a swarm that
//! skips those steps gives, step after step, every bit that a swarm taking
//! each of them in full gives.

use super::*;
use crate::layout;

/// Every published and private bit a later step reads, for comparison.
fn state(s: &Swarm) -> Vec<u64> {
    let mut bits: Vec<u64> = Vec::new();
    for (p, v) in s.positions().iter().zip(s.velocities()) {
        bits.extend(p.iter().chain(v).map(|x| x.to_bits()));
    }
    for (i, o) in s.outcomes().iter().enumerate() {
        bits.push(*o as u64);
        let a = &s.agents[i];
        bits.extend([a.velocity.x, a.velocity.y].map(f64::to_bits));
        for l in a.levels() {
            let (robot, j) = l.followed();
            bits.extend([u64::from(robot), j as u64]);
            let m = l.memory();
            bits.push(u64::from(m.was_active));
            bits.push(m.escape_side.map_or(u64::MAX, f64::to_bits));
            let u = l.velocity();
            bits.extend([l.activation(), l.gap(), u.x, u.y].map(f64::to_bits));
        }
    }
    bits
}

/// A ring whose robots arrive over hundreds of steps, each parked beside
/// two parked neighbours (5 m apart, inside the 3 m detection gap) while the
/// late ones pass: the same run with every step taken in full.
#[test]
fn a_skipped_step_is_the_step() {
    let (starts, goals) = layout::circle(60, 48.0, [3.0, -2.0]);
    let options = SwarmOptions {
        neighbours: 10,
        ..SwarmOptions::default()
    };
    let mut skipping = Swarm::new(&starts, &goals, 1.5, 2.0, 0.25, options.clone()).unwrap();
    let mut full = Swarm::new(&starts, &goals, 1.5, 2.0, 0.25, options).unwrap();
    let mut parked = 0;
    for k in 0..2000 {
        for a in &mut full.agents {
            a.stir();
        }
        parked += skipping
            .outcomes()
            .iter()
            .filter(|o| **o == Outcome::Reached)
            .count();
        let (a, b) = (skipping.step(), full.step());
        assert_eq!(a, b, "step {k}");
        assert!(state(&skipping) == state(&full), "step {k}");
        if !a {
            break;
        }
    }
    assert!(skipping.outcomes().iter().all(|o| *o == Outcome::Reached));
    // The test is not vacuous: most parked robot-steps were skipped, and
    // the swarm stepping in full skipped none.
    let skipped: usize = skipping.agents.iter().map(|a| a.skipped).sum();
    assert_eq!(full.agents.iter().map(|a| a.skipped).sum::<usize>(), 0);
    assert!(
        skipped * 2 > parked && parked > 1000,
        "{skipped} of {parked}"
    );
}

/// A robot changed from outside a step (its goal moved, a static obstacle
/// moved) is stepped in full again, as are the parked robots near it.
#[test]
fn a_robot_changed_from_outside_steps_again() {
    let (starts, goals) = layout::circle(40, 32.0, [0.0, 0.0]);
    let options = SwarmOptions {
        obstacles: vec![Shape::Circle {
            centre: Vector2::new(200.0, 0.0),
            radius: 1.0,
        }],
        ..SwarmOptions::default()
    };
    let mut skipping = Swarm::new(&starts, &goals, 1.5, 2.0, 0.25, options.clone()).unwrap();
    let mut full = Swarm::new(&starts, &goals, 1.5, 2.0, 0.25, options).unwrap();
    let mut k = 0;
    let mut step = |skipping: &mut Swarm, full: &mut Swarm| {
        for a in &mut full.agents {
            a.stir();
        }
        assert_eq!(skipping.step(), full.step(), "step {k}");
        assert!(state(skipping) == state(full), "step {k}");
        k += 1;
    };
    // Until all but one have arrived (the parked ones keep stepping while
    // one runs), some of them at rest.
    while skipping
        .outcomes()
        .iter()
        .filter(|o| **o == Outcome::Running)
        .count()
        > 1
    {
        step(&mut skipping, &mut full);
    }
    for _ in 0..3 {
        step(&mut skipping, &mut full);
    }
    let quiet: Vec<usize> = (0..40).filter(|&i| skipping.agents[i].quiet()).collect();
    assert!(quiet.len() > 10, "{quiet:?}");
    assert!(skipping.agents.iter().any(|a| a.skipped > 0));
    let (parked, beside) = (quiet[0], quiet[quiet.len() / 2]);
    // A parked robot sent elsewhere and an obstacle moved into the ring.
    for s in [&mut skipping, &mut full] {
        let goal = s.goals()[parked];
        s.set_goal(parked, [goal[0] * 0.9, goal[1] * 0.9]).unwrap();
        let at = s.positions()[beside];
        s.move_obstacle(
            0,
            Shape::Circle {
                centre: Vector2::new(at[0] * 1.1, at[1] * 1.1),
                radius: 1.0,
            },
        )
        .unwrap();
    }
    for _ in 0..200 {
        step(&mut skipping, &mut full);
    }
}

/// Robots that `run` times out stop outside a step's publishing: their
/// parked neighbours, which shared the gap with them while they ran, must
/// see them stop (the next step skips no robot).
#[test]
fn robots_timed_out_by_run_are_seen_to_stop() {
    // Robots 0 and 1 parked 0.45 apart (within the detection gap, sharing
    // it), robot 2 on a long way far from them (the swarm steps while they
    // come to rest), robot 3 parked far away.
    let starts = [[0.0, 0.0], [1.45, 0.0], [50.0, 0.0], [-50.0, 0.0]];
    let mut goals = starts;
    goals[2] = [50.0, 100.0];
    let options = SwarmOptions::default();
    let mut skipping = Swarm::new(&starts, &goals, 0.5, 1.0, 0.1, options.clone()).unwrap();
    let mut full = Swarm::new(&starts, &goals, 0.5, 1.0, 0.1, options).unwrap();
    let mut k = 0;
    while !(skipping.agents[0].quiet() && skipping.agents[1].quiet()) {
        assert!(skipping.step() && full.step() && k < 100);
        k += 1;
    }
    // Robot 1 sets off and is timed out at once (robot 2 with it); robot 3
    // sets off so that the swarm steps again.
    for s in [&mut skipping, &mut full] {
        s.set_goal(1, [1.45, 30.0]).unwrap();
        s.run(0);
        s.set_goal(3, [-50.0, 30.0]).unwrap();
    }
    assert_eq!(skipping.outcomes()[1], Outcome::TimedOut);
    assert_eq!(skipping.velocities()[1], [0.0, 0.0]);
    for k in 0..3 {
        for a in &mut full.agents {
            a.stir();
        }
        assert_eq!(skipping.step(), full.step(), "step {k}");
        assert!(state(&skipping) == state(&full), "step {k}");
    }
}
