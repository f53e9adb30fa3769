//! The sweep's speed, for BENCHMARKS.md: runs per second of a sweep file on
//! 1 and 2 threads, the speed-up, and the fraction of one thread's time spent
//! in simulation steps (`Simulation::step`) against the whole sweep (drawing
//! worlds, writing and reading their scenario TOML, building controllers,
//! summaries).
//!
//! `cargo run --release -p nsb-sweep --example throughput [FILE] [WORLDS]`
//! (default: `scenarios/sweep-paper.toml`, its own world count); `make
//! bench-sweep` runs it on the headline sweep.

use std::path::PathBuf;
use std::time::{Duration, Instant};

use nsb_core::sim::Simulation;
use nsb_scenario::robot::PlanarRobot;
use nsb_sweep::{Control, SweepSpec};

fn main() {
    let mut args = std::env::args().skip(1);
    let file = args.next().map_or_else(
        || PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/sweep-paper.toml"),
        PathBuf::from,
    );
    let mut spec = match SweepSpec::from_path(&file, true) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(2);
        }
    };
    if let Some(n) = args.next() {
        spec.worlds = n.parse().unwrap_or_else(|_| {
            eprintln!("error: WORLDS `{n}` is not a whole number");
            std::process::exit(2);
        });
    }
    let runs = spec.runs();
    println!(
        "{}: {} worlds × {} points × {} schemes = {runs} runs",
        file.display(),
        spec.worlds,
        spec.points(),
        spec.base().schemes().len()
    );

    // Each figure is the best of `REPEATS` rounds, the rounds interleaved, so
    // that other work on the machine distorts the ratios as little as it can.
    const REPEATS: usize = 3;
    let timed = |jobs: usize| {
        let t = Instant::now();
        let r = spec
            .run(0..spec.worlds, Some(jobs), &Control::new())
            .unwrap_or_else(|e| panic!("{e}"));
        (t.elapsed(), r)
    };
    let (mut one, mut two, mut stepping) = (Duration::MAX, Duration::MAX, Duration::MAX);
    let mut steps = 0;
    for _ in 0..REPEATS {
        let (t1, r1) = timed(1);
        let (t2, r2) = timed(2);
        assert_eq!(r1, r2, "--jobs 1 and 2 differ");
        let (ts, n) = steps_only(&spec);
        (one, two, stepping, steps) = (one.min(t1), two.min(t2), stepping.min(ts), n);
    }
    let rate = |d: Duration| runs as f64 / d.as_secs_f64();
    println!(
        "jobs 1: {:.2} s, {:.0} runs/s",
        one.as_secs_f64(),
        rate(one)
    );
    println!(
        "jobs 2: {:.2} s, {:.0} runs/s",
        two.as_secs_f64(),
        rate(two)
    );
    println!(
        "speed-up jobs 2 / jobs 1: {:.2}×",
        one.as_secs_f64() / two.as_secs_f64()
    );
    println!(
        "steps: {steps} ({:.0} per run), {:.1} ns each",
        steps as f64 / runs as f64,
        stepping.as_nanos() as f64 / steps as f64
    );
    println!(
        "time in simulation steps: {:.1} % of the jobs-1 sweep",
        100.0 * stepping.as_secs_f64() / one.as_secs_f64()
    );
}

/// The time of the same runs' steps alone, every scenario and simulation
/// built beforehand, the clock running inside the step loop only; and the
/// number of steps.
fn steps_only(spec: &SweepSpec) -> (Duration, u64) {
    let mut stepping = Duration::ZERO;
    let mut steps = 0u64;
    for k in 0..spec.worlds {
        let world = spec.world(k).unwrap_or_else(|e| panic!("{e}"));
        for p in 0..spec.points() {
            let s = spec.scenario(&world, p).unwrap_or_else(|e| panic!("{e}"));
            for &scheme in s.schemes() {
                let mut sim = Simulation::new(
                    s.controller(scheme),
                    PlanarRobot::for_scenario(&s),
                    s.settings(),
                );
                let t = Instant::now();
                while sim.step().is_some() {}
                stepping += t.elapsed();
                steps += sim.summary().steps() as u64;
            }
        }
    }
    (stepping, steps)
}
