//! The RVO2 "Circle" benchmark under nsb: prints steps until all arrived,
//! collisions, robots never arriving and the closest pair.
//!
//! `cargo run --release -p nsb-swarm --example circle [copies] [max_steps]`

use std::time::Instant;

use nsb_swarm::{Swarm, SwarmOptions, layout};

fn main() {
    let mut args = std::env::args().skip(1);
    let copies: usize = args.next().and_then(|a| a.parse().ok()).unwrap_or(1);
    let max_steps: usize = args.next().and_then(|a| a.parse().ok()).unwrap_or(20_000);
    let (starts, goals) = layout::tiled_circles(copies, 250, 200.0, 450.0);
    // RVO2's 10 neighbours within 15 m (centre to centre) are a detection gap
    // of 15 − 2·1.5 = 12 m here.
    let options = SwarmOptions {
        neighbours: 10,
        detection: Some(15.0 - 3.0),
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
    println!(
        "{:.2} s, {:.3} M agent-steps/s",
        secs,
        (report.steps * starts.len()) as f64 / secs / 1e6
    );
}
