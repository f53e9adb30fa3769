//! One world of `benches/python/swarm_worlds.py` as its unicycle kind runs
//! it (radius 1.5 m, 2 m/s, Δt 0.25 s, 10 neighbours, look-ahead 0.5 m,
//! wheel base 2 m, nsb's defaults otherwise), from a CSV: the step cap on
//! the first line, then `sx,sy,gx,gy` for each robot. Prints the report and
//! the robots not home, each with its point, goal and levels at the end
//! (`neighbour:gap/activation/escape side`: a knot shows as late robots in
//! each other's levels); with a robot's index, that robot's outcome, point,
//! distance to its goal, heading, velocity and levels (`neighbour:gap/
//! activation`) before every step.
//!
//! A world's CSV from the script's generator:
//!
//! ```text
//! import swarm_worlds as sw
//! w = sw.world(56)
//! with open("w56.csv", "w") as f:
//!     print(sw.step_cap(w), file=f)
//!     for s, g in zip(w["starts"], w["goals"]):
//!         print(*map(float, (*s, *g)), sep=",", file=f)
//! ```
//!
//! `cargo run --release -p nsb-swarm --example world FILE [robot]`

use nsb_swarm::{Model, Outcome, Swarm, SwarmOptions};

fn main() {
    let mut args = std::env::args().skip(1);
    let Some(path) = args.next() else {
        eprintln!("world: a world's CSV, please (see the example's docs)");
        std::process::exit(2);
    };
    let trace: Option<usize> = args.next().and_then(|a| a.parse().ok());
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| {
        eprintln!("world: {path}: {e}");
        std::process::exit(2);
    });
    let fail = |line: usize, what: &str| -> ! {
        eprintln!("world: {path}:{line}: {what}");
        std::process::exit(2);
    };
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty());
    let cap: usize = match lines.next() {
        Some((_, l)) => l
            .trim()
            .parse()
            .unwrap_or_else(|_| fail(1, "the step cap, an integer")),
        None => fail(1, "empty: the step cap, then sx,sy,gx,gy for each robot"),
    };
    let (mut starts, mut goals) = (Vec::new(), Vec::new());
    for (k, line) in lines {
        let x: Vec<f64> = line
            .split(',')
            .filter_map(|f| f.trim().parse().ok())
            .collect();
        if x.len() != 4 || line.split(',').count() != 4 {
            fail(k + 1, "sx,sy,gx,gy: four numbers");
        }
        starts.push([x[0], x[1]]);
        goals.push([x[2], x[3]]);
    }
    let options = SwarmOptions {
        neighbours: 10,
        model: Model::Unicycle {
            look_ahead: 0.5,
            wheel_base: 2.0,
            max_wheel_speed: None,
        },
        ..SwarmOptions::default()
    };
    let mut swarm = Swarm::new(&starts, &goals, 1.5, 2.0, 0.25, options).unwrap_or_else(|e| {
        eprintln!("world: {e}");
        std::process::exit(2);
    });
    for k in 0..cap {
        if let Some(i) = trace.filter(|&i| i < swarm.len()) {
            let (p, g, v) = (
                swarm.positions()[i],
                swarm.goals()[i],
                swarm.velocities()[i],
            );
            let levels: Vec<String> = swarm
                .keep_apart(i)
                .unwrap_or(&[])
                .iter()
                .map(|l| format!("{}:{:.2}/{:.0}", l.followed().1, l.gap(), l.activation()))
                .collect();
            println!(
                "{k} {:?} p=({:.3},{:.3}) dg={:.3} h={:.3} v=({:.3},{:.3}) [{}]",
                swarm.outcomes()[i],
                p[0],
                p[1],
                (p[0] - g[0]).hypot(p[1] - g[1]),
                swarm.heading(i).unwrap_or(0.0),
                v[0],
                v[1],
                levels.join(" ")
            );
        }
        if !swarm.step() {
            break;
        }
    }
    // No more steps: the robots still on their way time out.
    let report = swarm.run(0);
    println!("{report}");
    let late: Vec<usize> = (0..swarm.len())
        .filter(|&i| swarm.outcomes()[i] != Outcome::Reached)
        .collect();
    println!("not home: {} {late:?}", late.len());
    // Where each late one ended, and whom it kept apart from.
    for &i in &late {
        let (p, g) = (swarm.positions()[i], swarm.goals()[i]);
        let levels: Vec<String> = swarm
            .keep_apart(i)
            .unwrap_or(&[])
            .iter()
            .map(|l| {
                let side = l
                    .memory()
                    .escape_side
                    .map_or("-".into(), |s| format!("{s:+}"));
                format!(
                    "{}:{:.2}/{:.0}/{side}",
                    l.followed().1,
                    l.gap(),
                    l.activation()
                )
            })
            .collect();
        println!(
            "  {i} p=({:.2},{:.2}) goal=({:.2},{:.2}) [{}]",
            p[0],
            p[1],
            g[0],
            g[1],
            levels.join(" ")
        );
    }
}
