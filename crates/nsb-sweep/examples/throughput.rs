//! The sweep's speed, for BENCHMARKS.md: runs per second of a sweep file on
//! 1 and 2 threads, the speed-up, and the fraction of the sweep's time spent
//! in simulation steps (`Simulation::step`) against the whole sweep (drawing
//! worlds, reading the prototypes' TOML, building controllers, summaries).
//!
//! `cargo run --release -p nsb-sweep --example throughput [FILE] [WORLDS]`
//! (default: `scenarios/sweep-paper.toml`, its own world count); `make
//! bench-sweep` runs it on the headline sweep.
//!
//! Wall-clock time is what a user waits, but on a machine other work shares
//! it says little; so each figure is also given in CPU time (Linux's
//! `/proc`: the process's user + system time, and the calling thread's
//! run time in ns), which other processes do not inflate.

use std::path::PathBuf;
use std::time::{Duration, Instant};

use nsb_core::sim::Simulation;
use nsb_scenario::robot::PlanarRobot;
use nsb_scenario::scenario::Scenario;
use nsb_sweep::{Control, SweepSpec};

/// Each figure is the best of this many rounds, the rounds interleaved.
const REPEATS: usize = 3;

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
        "one simulation (controller of up to {} tasks, its metrics): {} bytes",
        nsb_scenario::MAX_TASKS,
        std::mem::size_of::<
            Simulation<
                f64,
                nsb_scenario::scenario::PlanarTask,
                PlanarRobot,
                2,
                { nsb_scenario::MAX_TASKS },
            >,
        >()
    );
    println!(
        "{}: {} worlds × {} points × {} schemes = {runs} runs",
        file.display(),
        spec.worlds,
        spec.points(),
        spec.base().schemes().len()
    );

    let timed = |jobs: usize| {
        let (t, cpu) = (Instant::now(), process_cpu());
        let r = spec
            .run(0..spec.worlds, Some(jobs), &Control::new())
            .unwrap_or_else(|e| panic!("{e}"));
        (t.elapsed(), process_cpu() - cpu, r)
    };
    let scenarios = built(&spec);
    let mut best = [Duration::MAX; 6];
    let mut steps = 0;
    for _ in 0..REPEATS {
        let (w1, c1, r1) = timed(1);
        let (w2, c2, r2) = timed(2);
        assert_eq!(r1, r2, "--jobs 1 and 2 differ");
        let (setup, stepping, n) = steps_only(&scenarios);
        for (b, t) in best.iter_mut().zip([w1, c1, w2, c2, setup, stepping]) {
            *b = (*b).min(t);
        }
        steps = n;
    }
    let [w1, c1, w2, c2, setup, stepping] = best;
    let rate = |d: Duration| runs as f64 / d.as_secs_f64();
    let s = |d: Duration| d.as_secs_f64();
    println!(
        "jobs 1: {:.2} s wall, {:.0} runs/s; {:.2} s CPU, {:.0} runs per CPU-s",
        s(w1),
        rate(w1),
        s(c1),
        rate(c1)
    );
    println!(
        "jobs 2: {:.2} s wall, {:.0} runs/s; {:.2} s CPU, {:.0} runs per CPU-s",
        s(w2),
        rate(w2),
        s(c2),
        rate(c2)
    );
    println!(
        "speed-up jobs 2 / jobs 1: {:.2}× wall clock; CPU time of jobs 2 / jobs 1: {:.2}",
        s(w1) / s(w2),
        s(c2) / s(c1)
    );
    println!(
        "steps: {steps} ({:.0} per run), {:.1} ns of CPU each",
        steps as f64 / runs as f64,
        stepping.as_nanos() as f64 / steps as f64
    );
    println!(
        "time in simulation steps: {:.1} % of the jobs-1 sweep's CPU time \
         (re-arming the simulation for each run: {:.1} %)",
        100.0 * s(stepping) / s(c1),
        100.0 * s(setup) / s(c1)
    );
}

/// Every run's scenario, read beforehand.
fn built(spec: &SweepSpec) -> Vec<Scenario> {
    let mut out = Vec::new();
    for k in 0..spec.worlds {
        let world = spec.world(k).unwrap_or_else(|e| panic!("{e}"));
        for p in 0..spec.points() {
            out.push(spec.scenario(&world, p).unwrap_or_else(|e| panic!("{e}")));
        }
    }
    out
}

/// The same runs' steps alone: the CPU time of re-arming a simulation for
/// each run, that of its steps, and the number of steps.
///
/// A sweep re-arms one scratch simulation per thread for every run
/// (`Simulation::reset`), so the steps run here the same way: each batch's
/// controllers are built beforehand (untimed), then the batch is run twice,
/// once re-arming and stepping, once re-arming only; the steps' time is the
/// difference. (Timing each run alone would cost a read of `/proc` per run,
/// a sizeable part of a 35 µs run.)
fn steps_only(scenarios: &[Scenario]) -> (Duration, Duration, u64) {
    let (mut setup, mut stepping, mut steps) = (Duration::ZERO, Duration::ZERO, 0);
    let Some(first) = scenarios.first() else {
        return (setup, stepping, steps);
    };
    let mut sim = Box::new(Simulation::new(
        first.controller(first.schemes()[0]),
        PlanarRobot::for_scenario(first),
        first.settings(),
    ));
    for batch in scenarios.chunks(32) {
        let runs: Vec<_> = batch
            .iter()
            .flat_map(|s| {
                s.schemes()
                    .iter()
                    .map(|&k| (s.controller(k), PlanarRobot::for_scenario(s), s.settings()))
            })
            .collect();
        let begin = thread_cpu();
        for (controller, robot, settings) in &runs {
            sim.reset(controller, *robot, *settings);
            while sim.step().is_some() {}
            steps += sim.summary().steps() as u64;
        }
        let stepped = thread_cpu();
        for (controller, robot, settings) in &runs {
            sim.reset(controller, *robot, *settings);
        }
        let rearmed = thread_cpu();
        setup += rearmed - stepped;
        stepping += (stepped - begin).saturating_sub(rearmed - stepped);
    }
    (setup, stepping, steps)
}

/// This process's user + system CPU time so far (all threads, also those
/// that ended), from `/proc/self/stat`, in clock ticks of 10 ms.
fn process_cpu() -> Duration {
    let stat = std::fs::read_to_string("/proc/self/stat").unwrap_or_default();
    // The fields after the command name (which may hold spaces) in parentheses.
    let after = stat.rsplit_once(')').map_or("", |(_, rest)| rest);
    let ticks: u64 = after
        .split_whitespace()
        .skip(11)
        .take(2)
        .filter_map(|f| f.parse::<u64>().ok())
        .sum();
    Duration::from_millis(ticks * 10)
}

/// The calling thread's time on a CPU so far, in ns (`/proc/thread-self/schedstat`).
fn thread_cpu() -> Duration {
    let stat = std::fs::read_to_string("/proc/thread-self/schedstat").unwrap_or_default();
    let ns = stat
        .split_whitespace()
        .next()
        .and_then(|f| f.parse().ok())
        .unwrap_or(0);
    Duration::from_nanos(ns)
}
