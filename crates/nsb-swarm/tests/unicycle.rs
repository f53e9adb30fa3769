//! Unicycles whose look-ahead point moves as the command says: the wheels
//! set for the step's displacement and the command sought within their
//! reach (see `src/agent/drive.rs`).

use nsb_swarm::{Model, Outcome, Sensed, Swarm, SwarmOptions};

/// The unicycles of `benches/python/swarm_worlds.py`: look-ahead 0.5 m,
/// wheel base 2 m, each wheel at most the robot's max speed.
fn unicycles() -> SwarmOptions {
    SwarmOptions {
        neighbours: 10,
        model: Model::Unicycle {
            look_ahead: 0.5,
            wheel_base: 2.0,
            max_wheel_speed: None,
        },
        ..SwarmOptions::default()
    }
}

/// A robot facing east whose goal is due north turns towards it, and its
/// point goes straight there while it turns: before, the Euler step of a
/// turn of up to 0.5 rad took the point back along the heading by
/// `b (1 − cos φ)` (6 cm a step) and the wheel limit halved the sideways
/// speed, so the point bent off the line and a neighbour saw it do
/// something other than what its damper had planned.
#[test]
fn a_turning_unicycle_moves_its_point_along_the_command() {
    let (start, goal) = ([0.0, 0.0], [0.0, 20.0]);
    let o = unicycles();
    // A robot starts facing its goal: east, then given the one due north.
    let mut s = Swarm::new(&[start], &[[20.0, 0.0]], 1.5, 2.0, 0.25, o).unwrap();
    s.set_goal(0, goal).unwrap();
    let x = start[0];
    for k in 0..12 {
        s.step();
        let p = s.positions()[0];
        assert!(
            (p[0] - x).abs() < 1e-9,
            "step {k}: the point left x = {x}: {p:?}"
        );
    }
    assert!(s.positions()[0][1] > 1.0, "{:?}", s.positions()[0]);
}

/// A host's step (`Swarm::command`, whose commands are the look-ahead
/// model's continuous-time ones) leaves the swarm's own steps exact after it.
#[test]
fn the_swarm_steps_exactly_again_after_a_host_command() {
    let o = unicycles();
    let mut s = Swarm::new(&[[0.0, 0.0]], &[[0.0, 20.0]], 1.5, 2.0, 0.25, o).unwrap();
    // Sensed facing east, the point 0.5 m ahead of the axle.
    let sensed = Sensed {
        positions: &[[-0.5, 0.0]],
        headings: Some(&[0.0]),
        ..Sensed::default()
    };
    let c = s.command(&sensed).unwrap()[0];
    assert!(c.turn_rate > 1.0, "a turn towards the goal: {c:?}");
    // From where the host's step left it, the point goes straight to its
    // goal while it keeps turning.
    let (from, goal) = (s.positions()[0], [0.0, 20.0]);
    let (gx, gy) = (goal[0] - from[0], goal[1] - from[1]);
    for k in 0..8 {
        s.step();
        let p = s.positions()[0];
        let off = ((p[0] - from[0]) * gy - (p[1] - from[1]) * gx) / gx.hypot(gy);
        assert!(
            off.abs() < 1e-9,
            "step {k}: {off} off the line to the goal: {p:?}"
        );
    }
}

/// Dense random swaps of 20 unicycles (45 m² each, starts 6 m apart, each
/// to another's start): every robot home within 1 500 steps, no contact,
/// in each of four draws. Before, robots giving way in the crowd did not do
/// what they planned (the test above) and pairs chattered at the
/// clearance: the last robot of the first draw came home at step 2 529.
/// (Which step exactly is chaotic: a change in the last bit of one
/// command moves it by hundreds of steps either way, so the cap leaves
/// room.)
#[test]
fn dense_unicycle_swaps_get_home() {
    all_home(20, 45.0, 11..15, 1500);
}

/// Forty dense swaps of 40 unicycles (58 m² each, near the most that
/// starts 6 m apart leave room for): every robot home within 3 000 steps,
/// no contact, in every draw. Each level takes its escape side from the
/// pair's relative velocity of the step before, the same for both robots
/// of a pair; from the reference velocity relative to the neighbour's
/// (before), the pairs of a jam could disagree, and draws 9 and 32 left
/// one and three robots out at the cap.
#[test]
fn the_pairs_of_a_jam_pick_the_same_side() {
    all_home(40, 58.0, 1..41, 3000);
}

/// Forty swaps of 80 unicycles as dense: the same, where a few knots of
/// three or more robots formed whatever sides the pairs took, and held
/// (three draws with robots out at the cap with the pairs' sides alone).
/// A robot that moves less than its radius over a window of 200 steps, away
/// from its goal, reverses its escape sides, and so do its partners, held
/// as long: the knot turns the other way round and comes undone.
#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "a minute unoptimised; `make swarm` runs it in release"
)]
fn knots_come_undone() {
    all_home(80, 58.0, 1..41, 3000);
}

/// Every robot of each draw's [`swap`] home within `cap` steps, no contact.
fn all_home(n: usize, area: f64, seeds: std::ops::Range<u64>, cap: usize) {
    for seed in seeds {
        let (starts, goals) = swap(n, area, seed);
        let mut s = Swarm::new(&starts, &goals, 1.5, 2.0, 0.25, unicycles()).unwrap();
        let report = s.run(cap);
        assert!(
            s.outcomes().iter().all(|o| *o == Outcome::Reached),
            "seed {seed}: {report}"
        );
        assert_eq!(report.contacts.pair_steps, 0, "seed {seed}: {report}");
    }
}

/// `n` starts uniform in a square of `n · area`, pairwise 6 m apart
/// (rejection sampling, SplitMix64 from `seed`), and a random permutation
/// of them as the goals.
fn swap(n: usize, area: f64, seed: u64) -> (Vec<[f64; 2]>, Vec<[f64; 2]>) {
    let mut state = seed;
    let mut next = move || {
        state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = state;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    };
    let side = (n as f64 * area).sqrt();
    let mut starts: Vec<[f64; 2]> = Vec::new();
    while starts.len() < n {
        let q = [next() * side, next() * side];
        if starts
            .iter()
            .all(|p| (p[0] - q[0]).hypot(p[1] - q[1]) >= 6.0)
        {
            starts.push(q);
        }
    }
    let mut order: Vec<usize> = (0..n).collect();
    for i in (1..n).rev() {
        let j = (next() * (i + 1) as f64) as usize;
        order.swap(i, j);
    }
    let goals = order.iter().map(|&j| starts[j]).collect();
    (starts, goals)
}

/// Two unicycles head-on whose goals lie off their line on the same side
/// (south: one's right, the other's left) go round each other: each
/// takes its escape side from the pair's relative velocity of the step
/// before, so both pick the same side of their own normals, and both are
/// home by step 100 (91, as with the side from the reference velocity
/// relative to the other's, the rule before). By the ground velocity alone each turned towards its
/// own goal, the same way over the ground: the pair slid south side by
/// side, face to face, until the goals' pull back balanced the escapes,
/// and passed only at step 118; with parked robots on either side to
/// stop the slide, that was a knot for good (`swarm_worlds.py`'s world
/// 17: two robots 1.5 m apart for the last 1 200 of 3 060 steps).
#[test]
fn head_on_unicycles_pick_the_same_side_and_pass() {
    let starts = [[0.0, 0.0], [30.0, 0.0]];
    let goals = [[30.0, -1.0], [0.0, -1.0]];
    let mut s = Swarm::new(&starts, &goals, 1.5, 2.0, 0.25, unicycles()).unwrap();
    let side = |s: &Swarm, i: usize| {
        s.keep_apart(i)
            .unwrap()
            .iter()
            .find(|l| l.followed() == (true, 1 - i))
            .and_then(|l| l.memory().escape_side)
    };
    let mut both = 0;
    for _ in 0..100 {
        if !s.step() {
            break;
        }
        if let (Some(a), Some(b)) = (side(&s, 0), side(&s, 1)) {
            assert_eq!(a, b, "opposite sides: the pair slides along together");
            both += 1;
        }
    }
    assert!(both > 0, "the pair never escaped round each other");
    assert!(
        s.outcomes().iter().all(|o| *o == Outcome::Reached),
        "{}",
        s.report()
    );
}
