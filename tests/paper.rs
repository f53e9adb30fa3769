//! The paper's scenario (section IV) under LCS, MSC and NSB: the figures the
//! paper reports, checked sample by sample.
//!
//! Time convention (see `nsb::sim`): sample `k` is taken at `k·Δt`; the paper
//! prints MATLAB's 1-based index × Δt, i.e. `(k + 1)·Δt`. Both are asserted.
//!
//! Geometry used by the checks (distances, r̂, θ, rng) is recomputed here from
//! the sampled positions and the table's constants, not read back from the
//! library's own metrics, so a wrong metric cannot confirm itself.

use approx::assert_abs_diff_eq;
use nsb::nalgebra::{Matrix2, Vector2};
use nsb::paper;
use nsb::prelude::*;

type V = Vector2<f64>;

/// The section IV table, typed in again from the paper (not from `nsb::paper`).
const OBSTACLE: [f64; 2] = [20.0, -5.0];
const GOAL: [f64; 2] = [40.0, -3.0];
const D: f64 = 8.0;
const THR: f64 = 10.0;
const DT: f64 = 0.05;
const MAX_SPEED: f64 = 5.0;
/// How far one step can carry the robot: Δt · 5 cm/s = 0.25 cm.
const ONE_STEP: f64 = DT * MAX_SPEED;

fn obstacle() -> V {
    V::new(OBSTACLE[0], OBSTACLE[1])
}

/// What one simulated step showed.
#[derive(Clone, Copy, Debug)]
struct Step {
    k: usize,
    position: V,
    command: V,
    /// The avoidance task's output (slot 0).
    avoid: TaskOutput<f64, 2>,
    /// The go-to-goal task's output (slot 1).
    goal: TaskOutput<f64, 2>,
}

impl Step {
    /// ‖p − p_o‖, recomputed from the position.
    fn distance(&self) -> f64 {
        (self.position - obstacle()).norm()
    }

    /// r̂ = (p − p_o)/‖p − p_o‖ (eq. 13).
    fn r_hat(&self) -> V {
        (self.position - obstacle()) / self.distance()
    }

    fn active(&self) -> bool {
        self.avoid.is_active()
    }
}

/// A finished run: every step plus the summary.
struct Run {
    steps: Vec<Step>,
    summary: Summary<f64, 2>,
}

fn record<R: Robot<f64, 2>>(mut sim: Simulation<f64, Builtin<f64, 2>, R, 2, 2>) -> Run {
    let mut steps = Vec::new();
    while let Some(s) = sim.step() {
        let slots = sim.controller().slots();
        steps.push(Step {
            k: s.k,
            position: s.position,
            command: s.command,
            avoid: *slots[0].output(),
            goal: *slots[1].output(),
        });
    }
    Run {
        steps,
        summary: *sim.summary(),
    }
}

fn run(scheme: Scheme) -> Run {
    record(paper::simulation(scheme))
}

fn run_with(scheme: Scheme, rule: Rule<f64>) -> Run {
    record(Simulation::new(
        paper::controller_with(scheme, rule),
        paper::robot(),
        paper::settings(),
    ))
}

/// Number of off→on transitions of the avoidance task.
fn activations(run: &Run) -> usize {
    let mut count = 0;
    let mut was = false;
    for s in &run.steps {
        if s.active() && !was {
            count += 1;
        }
        was = s.active();
    }
    count
}

/// The longest run of consecutive samples inside the forbidden zone.
fn longest_stay(run: &Run) -> usize {
    let (mut best, mut current) = (0, 0);
    for s in &run.steps {
        if s.distance() < D {
            current += 1;
            best = best.max(current);
        } else {
            current = 0;
        }
    }
    best
}

fn saturate_by_hand(v: V, max: f64) -> V {
    if v.norm() > max {
        v * (max / v.norm())
    } else {
        v
    }
}

/// The `paper` module must hold exactly the table: a controller built by hand
/// from the table's numbers gives bit-identical runs for every scheme.
#[test]
fn paper_module_is_the_table() {
    assert_eq!(paper::START, [0.0, 0.0]);
    assert_eq!(paper::GOAL, GOAL);
    assert_eq!(paper::OBSTACLE, OBSTACLE);
    assert_eq!((paper::THR, paper::D), (THR, D));
    assert_eq!((paper::LAMBDA_1, paper::LAMBDA_2), (10.0, 1.0));
    assert_eq!((paper::DT, paper::MAX_SPEED), (DT, MAX_SPEED));

    for scheme in [Scheme::Lcs, Scheme::Msc, Scheme::Nsb] {
        let mut c = Controller::<f64, Builtin<f64, 2>, 2, 2>::new(scheme)
            .with_speed_limit(5.0)
            .unwrap();
        let avoid = Obstacle::point(V::new(20.0, -5.0), 8.0, 10.0)
            .unwrap()
            .with_gain(10.0)
            .unwrap();
        // The LCS dead-band (0.3 cm/s) and the goal tolerance (0.8 cm) are not in
        // the paper's table; they are the library's documented choices.
        c.push_tuned(avoid.into(), Tuning::new(1.0, 0.3).unwrap())
            .unwrap();
        let goal = Goal::new(V::new(40.0, -3.0), 1.0)
            .unwrap()
            .with_max_speed(5.0)
            .unwrap();
        c.push(goal.into()).unwrap();
        let settings = Settings::new(0.05, 0.8, 60.0).unwrap();
        let by_hand = record(Simulation::new(
            c,
            Holonomic::new(V::zeros()).unwrap(),
            settings,
        ));
        let from_module = run(scheme);
        assert_eq!(by_hand.steps.len(), from_module.steps.len(), "{scheme}");
        for (a, b) in by_hand.steps.iter().zip(&from_module.steps) {
            assert_eq!(a.position, b.position, "{scheme} k={}", a.k);
            assert_eq!(a.command, b.command, "{scheme} k={}", a.k);
        }
        assert_eq!(by_hand.summary, from_module.summary, "{scheme}");
    }
}

/// Detection at k = 44 (t = 2.20 s, printed 2.25 s) and the forbidden zone at
/// k = 53 (t = 2.65 s, printed 2.7 s), for the three schemes (they all drive
/// straight to the goal until then).
#[test]
fn first_detection_and_forbidden_samples() {
    for scheme in [Scheme::Lcs, Scheme::Msc, Scheme::Nsb, Scheme::NsbStrict] {
        let run = run(scheme);
        let first_inside = |limit: f64| run.steps.iter().find(|s| s.distance() < limit).unwrap().k;
        assert_eq!(first_inside(THR), 44, "{scheme}: detection");
        assert_eq!(first_inside(D), 53, "{scheme}: forbidden");
        assert_eq!(run.summary.first_detection(), Some(44), "{scheme}");
        assert_eq!(run.summary.first_forbidden(), Some(53), "{scheme}");

        let s = &run.summary;
        assert_abs_diff_eq!(s.time(44), 2.20, epsilon = 1e-12);
        assert_abs_diff_eq!(s.paper_time(44), 2.25, epsilon = 1e-12);
        assert_abs_diff_eq!(s.time(53), 2.65, epsilon = 1e-12);
        assert_abs_diff_eq!(s.paper_time(53), 2.70, epsilon = 1e-12);
        // The sample at 2.20 s is inside, the one before is not.
        assert!(run.steps[43].distance() >= THR && run.steps[52].distance() >= D);
    }
}

/// Fig. 10: NSB's avoidance switches on at the forbidden-zone sample with 1.17 cm/s.
#[test]
fn nsb_first_avoidance_velocity_is_1_17() {
    let run = run(Scheme::Nsb);
    let first = run.steps.iter().find(|s| s.active()).unwrap();
    assert_eq!(first.k, 53);
    let speed = (first.avoid.velocity * first.avoid.activation).norm();
    // Eq. (14) by hand: λ1 (d − ‖r‖).
    assert_abs_diff_eq!(speed, 10.0 * (D - first.distance()), epsilon = 1e-9);
    assert!((speed - 1.17).abs() < 0.005, "speed {speed}");
}

/// NSB: never deeper than one step into the forbidden zone, and while avoidance
/// is active the command is v1 + N1 v2 (eq. 10, 15), whose radial part is v1's:
/// the goal's radial push is removed and the robot slides along the circle.
#[test]
fn nsb_slides_along_the_circle() {
    let run = run(Scheme::Nsb);
    assert!(run.summary.reached_goal());
    for s in &run.steps {
        assert!(
            s.distance() > D - ONE_STEP,
            "k={} depth {}",
            s.k,
            D - s.distance()
        );
    }
    let active: Vec<&Step> = run.steps.iter().filter(|s| s.active()).collect();
    assert!(active.len() > 20, "{} active samples", active.len());
    for s in &active {
        let r = s.r_hat();
        let n1 = Matrix2::identity() - r * r.transpose();
        let expected = saturate_by_hand(s.avoid.velocity + n1 * s.goal.velocity, MAX_SPEED);
        assert_abs_diff_eq!(s.command, expected, epsilon = 1e-9);
        // The radial part is exactly the avoidance task's (no saturation here:
        // |v1 + N1 v2| stays under 5 cm/s in this scenario, checked just below).
        assert!((s.avoid.velocity + n1 * s.goal.velocity).norm() <= MAX_SPEED);
        assert_abs_diff_eq!(r.dot(&s.command), r.dot(&s.avoid.velocity), epsilon = 1e-9);
        // ... and small against the tangential part once sliding (|v1| ≤ λ1·Δt·5).
        assert!(r.dot(&s.command).abs() <= 10.0 * ONE_STEP + 1e-9);
    }
    // Between the first and the last activation the robot stays within one step of
    // the circle σ = d: it slides along it instead of bouncing off.
    let (first, last) = (active[0].k, active[active.len() - 1].k);
    for s in &run.steps[first..=last] {
        assert!(
            (s.distance() - D).abs() < ONE_STEP,
            "k={} σ={}",
            s.k,
            s.distance()
        );
    }
}

/// Fig. 6 vs fig. 7: MSC goes deeper into the forbidden zone and stays inside
/// longer (in total and in one stretch) than NSB.
#[test]
fn msc_goes_deeper_and_stays_longer_than_nsb() {
    let (msc, nsb) = (run(Scheme::Msc), run(Scheme::Nsb));
    let deepest = |r: &Run| {
        r.steps
            .iter()
            .map(Step::distance)
            .fold(f64::INFINITY, f64::min)
    };
    assert!(deepest(&msc) < D - ONE_STEP, "MSC deeper than one step");
    assert!(deepest(&msc) < deepest(&nsb));
    let inside = |r: &Run| r.steps.iter().filter(|s| s.distance() < D).count();
    assert!(
        inside(&msc) > inside(&nsb),
        "{} vs {}",
        inside(&msc),
        inside(&nsb)
    );
    assert!(longest_stay(&msc) > longest_stay(&nsb));
    assert_eq!(msc.summary.forbidden_steps(), inside(&msc));
    assert_eq!(nsb.summary.forbidden_steps(), inside(&nsb));
    assert!(msc.summary.reached_goal());
}

/// Fig. 5b: LCS alternates between its two behaviours along the boundary, and it
/// is the slowest to the goal (paper: LCS 17.95 s, MSC 9.95 s).
#[test]
fn lcs_switches_many_times_and_is_slowest() {
    let lcs = run(Scheme::Lcs);
    #[derive(PartialEq, Clone, Copy, Debug)]
    enum Winner {
        Avoid,
        Goal,
    }
    let mut winners = Vec::new();
    for s in &lcs.steps {
        let avoid = saturate_by_hand(s.avoid.velocity * s.avoid.activation, MAX_SPEED);
        let is_avoid = s.active() && (s.command - avoid).norm() < 1e-12;
        let is_goal = (s.command - s.goal.velocity).norm() < 1e-12;
        assert!(
            is_avoid != is_goal,
            "k={}: the command is exactly one task's output",
            s.k
        );
        winners.push(if is_avoid {
            Winner::Avoid
        } else {
            Winner::Goal
        });
    }
    let switches = winners.windows(2).filter(|w| w[0] != w[1]).count();
    assert!(switches > 10, "{switches} switches");

    let (msc, nsb) = (run(Scheme::Msc), run(Scheme::Nsb));
    for r in [&lcs, &msc, &nsb] {
        assert!(r.summary.reached_goal());
    }
    let t = |r: &Run| r.summary.time_to_goal().unwrap();
    assert!(t(&lcs) > t(&msc) && t(&lcs) > t(&nsb));
    // The goal is first seen reached at sample `steps`; MSC's is the paper's 9.95 s
    // (the 0.8 cm tolerance was chosen for that, see `nsb::paper`).
    assert_abs_diff_eq!(
        msc.summary.paper_time(msc.summary.steps()),
        9.95,
        epsilon = 1e-9
    );
}

/// Fig. 10 chatter: with the geometric rule NSB's avoidance switches on and off
/// repeatedly; hysteresis or a smooth level switch it on once.
#[test]
fn geometric_rule_chatters_hysteresis_and_smooth_do_not() {
    let geometric = run(Scheme::Nsb);
    assert!(activations(&geometric) >= 5, "{}", activations(&geometric));
    for rule in [Rule::hysteresis(0.1).unwrap(), Rule::smooth(0.3).unwrap()] {
        let r = run_with(Scheme::Nsb, rule);
        assert!(activations(&r) <= 2, "{rule:?}: {}", activations(&r));
        assert!(r.summary.reached_goal(), "{rule:?}");
        for s in &r.steps {
            assert!(s.distance() > D - ONE_STEP, "{rule:?} k={}", s.k);
        }
    }
}

/// Fig. 9: once past the obstacle θ > rng, so avoidance stays off while the robot
/// is still inside the detection zone.
///
/// The paper puts the crossing at 4.95 s. With the go-to-goal velocity as v_d
/// this reproduction crosses later: the last activation is at paper time 5.55 s
/// (robot just past the obstacle's apex) and θ > rng from 5.60 s on. What is
/// asserted is the paper's qualitative claim plus its 5.5 s detection statement.
#[test]
fn avoidance_stays_off_once_heading_away() {
    let run = run(Scheme::Nsb);
    let last = run.steps.iter().rev().find(|s| s.active()).unwrap().k;
    let s = &run.summary;
    assert!(
        s.paper_time(last) > 4.95,
        "last activation at {}",
        s.paper_time(last)
    );
    // Still detected at the paper's 5.5 s (k = 109).
    assert!(run.steps[109].distance() < THR);
    let mut detected_after = 0;
    for step in &run.steps[last + 1..] {
        assert!(!step.active(), "k={}", step.k);
        if step.distance() < THR {
            detected_after += 1;
            // θ (eq. 17) between r = p_o − p and v_d = the goal velocity, rng (eq. 18).
            let r = obstacle() - step.position;
            let v = step.goal.velocity;
            let theta = (r.dot(&v) / (r.norm() * v.norm())).acos();
            let rng = (D / r.norm()).min(1.0).asin();
            assert!(theta > rng, "k={} θ={theta} rng={rng}", step.k);
            let a = step.avoid.approach().unwrap();
            assert_abs_diff_eq!(a.theta().unwrap(), theta, epsilon = 1e-9);
            assert_abs_diff_eq!(a.rng(), rng, epsilon = 1e-9);
        }
    }
    assert!(
        detected_after >= 10,
        "{detected_after} detected samples after"
    );
}

/// f32 (Cortex-M4F) and f64 agree on the paper scenario: the same number of
/// steps, the same activation at every step, and positions within 1e-3 cm.
///
/// Tolerance: the measured worst difference is about 4e-5 cm (f32 has ~7
/// significant digits on coordinates of ~40 cm, ≈4e-6 cm per rounding, summed
/// over ~200–360 Euler steps); 1e-3 cm leaves a 25× margin and is still far
/// below anything visible in the paper's figures.
#[test]
fn f32_agrees_with_f64() {
    const TOLERANCE: f64 = 1e-3;
    let rules: [(Rule<f64>, Rule<f32>); 3] = [
        (Rule::Geometric, Rule::Geometric),
        (
            Rule::hysteresis(0.1).unwrap(),
            Rule::hysteresis(0.1).unwrap(),
        ),
        (Rule::smooth(0.3).unwrap(), Rule::smooth(0.3).unwrap()),
    ];
    for scheme in [Scheme::Lcs, Scheme::Msc, Scheme::Nsb, Scheme::NsbStrict] {
        for (r64, r32) in rules {
            let mut a = Simulation::new(
                paper::controller_with(scheme, r64),
                paper::robot(),
                paper::settings(),
            );
            let mut b = Simulation::new(
                paper::controller_with(scheme, r32),
                paper::robot(),
                paper::settings(),
            );
            loop {
                match (a.step(), b.step()) {
                    (Some(x), Some(y)) => {
                        let y64 = V::new(f64::from(y.position.x), f64::from(y.position.y));
                        let diff = (x.position - y64).norm();
                        assert!(diff < TOLERANCE, "{scheme} {r64:?} k={}: {diff} cm", x.k);
                        assert_eq!(x.k, y.k);
                        assert_eq!(
                            a.controller().slots()[0].output().is_active(),
                            b.controller().slots()[0].output().is_active(),
                            "{scheme} {r64:?} k={}",
                            x.k
                        );
                    }
                    (None, None) => break,
                    (x, y) => panic!("{scheme} {r64:?}: one run ended first: {x:?} / {y:?}"),
                }
            }
            let (sa, sb) = (a.summary(), b.summary());
            assert_eq!(sa.steps(), sb.steps(), "{scheme} {r64:?}");
            assert_eq!(sa.first_detection(), sb.first_detection());
            assert_eq!(sa.first_forbidden(), sb.first_forbidden());
            assert!(sa.reached_goal() && sb.reached_goal());
        }
    }
}
