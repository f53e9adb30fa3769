//! scratch probe
use nsb_swarm::{Swarm, SwarmOptions, layout};
fn env(k: &str) -> Option<f64> {
    std::env::var(k).ok().and_then(|v| v.parse().ok())
}
fn main() {
    let n = env("N").unwrap_or(250.0) as usize;
    let rad = env("R").unwrap_or(200.0);
    let copies_ = env("COPIES").unwrap_or(1.0) as usize;
    let (starts, goals) = layout::tiled_circles(copies_, n, rad, 2.25 * rad);
    let n = n * copies_;
    let mut o = SwarmOptions {
        neighbours: env("K").unwrap_or(10.0) as usize,
        detection: env("THR"),
        clearance: env("D"),
        gain: env("GAIN"),
        ..SwarmOptions::default()
    };
    if let Some(e) = env("ESC") {
        o.escape = if e > 0.0 { Some(e) } else { None };
    }
    o.goal_tolerance = env("TOL");
    let copies = env("COPIES").unwrap_or(1.0) as usize;
    if env("NOLIMIT").is_some() {
        o.speed_limit = false;
    }
    if env("NOSTALL").is_some() {
        o.stall_window = None;
    }
    if let Some(j) = env("JIT") {
        o.jitter = j;
    }
    if env("STRICT").is_some() {
        o.scheme = nsb_core::Scheme::NsbStrict;
    }
    if env("NOLP").is_some() {
        o.inequalities = false;
    }
    let mut s = Swarm::new(&starts, &goals, env("RAD").unwrap_or(1.5), 2.0, 0.25, o).unwrap();
    let every = env("EVERY").unwrap_or(250.0) as usize;
    let max = env("MAX").unwrap_or(6000.0) as usize;
    for k in 0..max {
        if !s.step() {
            break;
        }
        if std::env::var("DUMP").is_ok() && k % every == 0 {
            dump(&s);
        }
        if k % every == 0 {
            let v = s.velocities();
            let mean: f64 = v
                .iter()
                .map(|v| (v[0] * v[0] + v[1] * v[1]).sqrt())
                .sum::<f64>()
                / n as f64;
            let maxv = v
                .iter()
                .map(|v| (v[0] * v[0] + v[1] * v[1]).sqrt())
                .fold(0.0, f64::max);
            let r = s.report();
            println!(
                "k {k} mean |v| {mean:.3} max {maxv:.3} pairs_now {} reached {} stuck {} closest {:?}",
                r.contacts.pairs_now,
                r.reached,
                r.stuck,
                r.contacts.closest.map(|c| (c.gap, c.step))
            );
        }
    }
    println!("{}", s.run(0));
    if std::env::var("STUCK").is_ok() {
        stuck(&s);
    }
}
#[allow(dead_code)]
fn dump(s: &Swarm) {
    println!("{:?} {:?}", s.positions(), s.velocities());
}
#[allow(dead_code)]
pub fn stuck(s: &Swarm) {
    for (i, o) in s.outcomes().iter().enumerate() {
        if *o != nsb_swarm::Outcome::Reached {
            let p = s.positions()[i];
            let g = s.goals()[i];
            let near: Vec<(usize, f64, String)> = (0..s.len())
                .filter(|&j| j != i)
                .map(|j| {
                    let q = s.positions()[j];
                    (
                        j,
                        ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2)).sqrt(),
                        format!("{:?}", s.outcomes()[j]),
                    )
                })
                .filter(|x| x.1 < 8.0)
                .collect();
            println!(
                "robot {i} at {p:?} goal {g:?} dist {:.2} near {near:?}",
                ((p[0] - g[0]).powi(2) + (p[1] - g[1]).powi(2)).sqrt()
            );
        }
    }
}
