//! The RVO2 "Circle" benchmark under nsb: prints steps until all arrived,
//! collisions, robots never arriving and the closest pair.
//!
//! A fingerprint of the final state (FNV-1a over the positions' bits) tells
//! whether a change to the engine kept every bit of the run.
//!
//! `cargo run --release -p nsb-swarm --example circle [copies|crowd=N] [max_steps] [gap|default]`

use std::time::Instant;

use nsb_swarm::{Swarm, SwarmOptions, layout};

fn main() {
    let mut args = std::env::args().skip(1);
    // `16`: sixteen tiled copies; `crowd=1000`: one circle of 1000 robots
    // as far apart along it as the classic 250 (`layout::crowd`).
    let first = args.next().unwrap_or_else(|| "1".into());
    let max_steps: usize = args.next().and_then(|a| a.parse().ok()).unwrap_or(20_000);
    // RVO2's 10 neighbours within 15 m (centre to centre) are a detection
    // gap of 15 − 2·1.5 = 12 m here (the default, which Python's test of
    // the same run reads); `default` is nsb's own, d + 3 V Δt (3 m).
    let detection: Option<f64> = match args.next().as_deref() {
        Some("default") => None,
        Some(x) => Some(x.parse().unwrap_or(12.0)),
        None => Some(12.0),
    };
    // Tiled copies key the speed jitter by the index within the copy, so
    // each gets the classic circle's spread of speeds (one copy: unchanged).
    let (starts, goals, jitter_keys) = match first.strip_prefix("crowd=") {
        Some(n) => {
            let (s, g) = layout::crowd(
                n.parse().unwrap_or(1000),
                std::f64::consts::TAU * 200.0 / 250.0,
                [0.0, 0.0],
            );
            (s, g, None)
        }
        None => {
            let copies = first.parse().unwrap_or(1);
            let (s, g) = layout::tiled_circles(copies, 250, 200.0, 450.0);
            (s, g, Some(layout::tiled_keys(copies, 250)))
        }
    };
    let options = SwarmOptions {
        neighbours: 10,
        detection,
        jitter_keys,
        ..SwarmOptions::default()
    };
    let mut swarm = match Swarm::new(&starts, &goals, 1.5, 2.0, 0.25, options) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("circle: {e}");
            std::process::exit(2);
        }
    };
    let t = Instant::now();
    let report = swarm.run(max_steps);
    let secs = t.elapsed().as_secs_f64();
    println!("{report}");
    println!("robots never arriving: {}", report.not_arrived());
    let fingerprint = swarm
        .positions_flat()
        .iter()
        .fold(0xcbf2_9ce4_8422_2325_u64, |h, x| {
            (h ^ x.to_bits()).wrapping_mul(0x100_0000_01b3)
        });
    println!("state fingerprint {fingerprint:016x}");
    println!(
        "{:.2} s, {:.3} M agent-steps/s",
        secs,
        (report.steps * starts.len()) as f64 / secs / 1e6
    );
}
