//! 100 000 robots in memory and stepping: 400 copies of the RVO2 circle
//! (250 robots each, 450 m apart). Prints the memory (the swarm's own count
//! and the process's peak resident size) and robot-steps per second on 1 and
//! 2 threads over a window of steps from the start (the rings are still
//! sparse then; the `circle` example and the criterion bench see the crowd).
//!
//! `cargo run --release -p nsb-swarm --example big [robots] [steps]`

use std::time::Instant;

use nsb_swarm::{Swarm, SwarmOptions, layout};

/// The process's peak resident set size in MB (Linux), if readable.
fn peak_mb() -> Option<f64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kb: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb / 1024.0)
}

fn main() {
    let mut args = std::env::args().skip(1);
    let robots: usize = args.next().and_then(|a| a.parse().ok()).unwrap_or(100_000);
    let steps: usize = args.next().and_then(|a| a.parse().ok()).unwrap_or(100);
    let copies = robots.div_ceil(250);
    let (starts, goals) = layout::tiled_circles(copies, 250, 200.0, 450.0);
    let t = Instant::now();
    // At most 10 neighbours within nsb's default detection gap, as in the
    // `circle` example and the criterion bench.
    let options = SwarmOptions {
        neighbours: 10,
        jitter_keys: Some(layout::tiled_keys(copies, 250)),
        ..SwarmOptions::default()
    };
    let swarm = match Swarm::new(&starts, &goals, 1.5, 2.0, 0.25, options) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("big: {e}");
            std::process::exit(2);
        }
    };
    println!(
        "{} robots built in {:.2} s: {:.0} MB held by the swarm ({} B a robot); peak RSS {:.0} MB",
        swarm.len(),
        t.elapsed().as_secs_f64(),
        swarm.bytes() as f64 / 1e6,
        swarm.bytes() / swarm.len(),
        peak_mb().unwrap_or(f64::NAN)
    );
    for threads in [1usize, 2] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("pool");
        let mut s = swarm.clone();
        let t = Instant::now();
        pool.install(|| {
            for _ in 0..steps {
                s.step();
            }
        });
        let secs = t.elapsed().as_secs_f64();
        println!(
            "{threads} thread(s): {steps} steps in {secs:.2} s, {:.2} M robot-steps/s; {}",
            (s.len() * steps) as f64 / secs / 1e6,
            s.report()
        );
    }
    println!(
        "peak RSS {:.0} MB (two swarms alive)",
        peak_mb().unwrap_or(f64::NAN)
    );
}
