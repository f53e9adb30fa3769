//! The circle swap: n robots evenly on a circle, each to the antipodal point.
//! Every robot must arrive and no two may ever touch (NSB, default options).

use nsb_swarm::{Outcome, Swarm, SwarmOptions, layout};

/// Runs the swap and checks the outcome; returns the makespan in steps.
fn swap(n: usize, circle: f64, radius: f64, speed: f64, dt: f64, max_steps: usize) -> usize {
    let (starts, goals) = layout::circle(n, circle, [0.0, 0.0]);
    let mut swarm =
        Swarm::new(&starts, &goals, radius, speed, dt, SwarmOptions::default()).unwrap();
    let report = swarm.run(max_steps);
    let late: Vec<usize> = (0..n)
        .filter(|&i| swarm.outcomes()[i] != Outcome::Reached)
        .collect();
    assert!(late.is_empty(), "{report}; not arrived: {late:?}");
    assert_eq!(report.contacts.pair_steps, 0, "{report}");
    assert_eq!(report.contacts.robots_touched, 0, "{report}");
    let closest = report
        .contacts
        .closest
        .expect("robots come within d of each other");
    assert!(closest.gap > 0.0, "{report}");
    // Nothing is hidden: each robot ends within its tolerance (one step) of its goal.
    for (p, g) in swarm.positions().iter().zip(&goals) {
        assert!(((p[0] - g[0]).powi(2) + (p[1] - g[1]).powi(2)).sqrt() < speed * dt);
    }
    report.makespan.unwrap()
}

#[test]
fn fifty_robots_swap_without_contact() {
    // Start gaps 2π·15/50 − 1 ≈ 0.88 > d = 3 V Δt = 0.3.
    let makespan = swap(50, 15.0, 0.5, 1.0, 0.1, 3000);
    // The straight-line time is 300 steps; the crowd at the centre costs some.
    assert!(makespan < 1500, "{makespan}");
}

/// The RVO2 "Circle" benchmark's robots (radius 1.5, 2 m/s, Δt 0.25 s) on a
/// circle twice as long: 500 robots, start gaps 2π·400/500 − 3 ≈ 2.0 > d = 1.5.
/// About 1 s in release; run with
/// `cargo test --release -p nsb-swarm --test circle -- --include-ignored`.
#[test]
#[cfg_attr(debug_assertions, ignore = "takes minutes unoptimised; run in release")]
fn five_hundred_robots_swap_without_contact() {
    let makespan = swap(500, 400.0, 1.5, 2.0, 0.25, 20_000);
    assert!(makespan < 8000, "{makespan}");
}
