//! The per-step CSV of a run (one row per step), written from a [`Trace`].
//!
//! Floats use Rust's shortest round-trip formatting (`{}`), so reading the
//! file back gives the very same `f64` values; `θ` is empty where it is
//! undefined (zero reference velocity).

use std::fmt::Write;

use nsb_core::nalgebra::Vector2;

use nsb_scenario::scenario::{Model, Scenario};
use nsb_scenario::trace::Trace;

/// The CSV header for `scenario`: `t,x,y,vx,vy`; for a unicycle
/// `heading,wheel_left,wheel_right`; then for every task
/// `<name>_sigma,<name>_vx,<name>_vy,<name>_active`, plus
/// `<name>_theta,<name>_rng` for obstacles and `<name>_cx,<name>_cy` (its
/// centre at `t`) for moving obstacles.
pub fn header(scenario: &Scenario) -> String {
    let mut h = String::from("t,x,y,vx,vy");
    if matches!(scenario.model(), Model::Unicycle(_)) {
        h.push_str(",heading,wheel_left,wheel_right");
    }
    for t in scenario.tasks() {
        let n = &t.name;
        let _ = write!(h, ",{n}_sigma,{n}_vx,{n}_vy,{n}_active");
        if let Some(o) = t.obstacle() {
            let _ = write!(h, ",{n}_theta,{n}_rng");
            if moving(o) {
                let _ = write!(h, ",{n}_cx,{n}_cy");
            }
        }
    }
    h
}

/// Whether an obstacle moves (and so gets centre columns).
fn moving(o: &nsb_scenario::PlanarObstacle) -> bool {
    o.velocity() != Vector2::zeros()
}

/// Appends `x` in shortest round-trip form; non-finite values (which a valid
/// scenario never produces) become an empty cell rather than `NaN`. The
/// team's CSV writes its cells so too.
pub(crate) fn cell(out: &mut String, x: f64) {
    out.push(',');
    if x.is_finite() {
        let _ = write!(out, "{x}");
    }
}

/// The whole CSV text of `trace`, header first.
///
/// # Example
/// ```
/// use nsb_scenario::{scenario::Scenario, trace::simulate};
/// use nsb_cli::output::csv;
/// let s = Scenario::from_path("../../scenarios/paper.toml".as_ref()).unwrap();
/// let text = csv::render(&s, &simulate(&s, nsb_core::Scheme::Nsb));
/// let mut lines = text.lines();
/// assert!(lines.next().unwrap().starts_with("t,x,y,vx,vy,obstacle_sigma"));
/// assert!(lines.next().unwrap().starts_with("0,0,0,"));
/// ```
pub fn render(scenario: &Scenario, trace: &Trace) -> String {
    // Per task: `None` for non-obstacles, else its index among the
    // obstacles and whether it moves.
    let mut index = 0;
    let obstacle: Vec<Option<(usize, bool)>> = scenario
        .tasks()
        .iter()
        .map(|t| {
            t.obstacle().map(|o| {
                index += 1;
                (index - 1, moving(o))
            })
        })
        .collect();
    let unicycle = matches!(scenario.model(), Model::Unicycle(_));
    let mut out = header(scenario);
    out.push('\n');
    for row in &trace.samples {
        let _ = write!(out, "{}", row.t);
        cell(&mut out, row.position[0]);
        cell(&mut out, row.position[1]);
        cell(&mut out, row.command[0]);
        cell(&mut out, row.command[1]);
        if unicycle {
            cell(&mut out, row.heading.unwrap_or(f64::NAN));
            let [l, r] = row.wheels.unwrap_or([f64::NAN; 2]);
            cell(&mut out, l);
            cell(&mut out, r);
        }
        for (task, &obstacle) in row.tasks.iter().zip(&obstacle) {
            cell(&mut out, task.sigma);
            cell(&mut out, task.velocity[0]);
            cell(&mut out, task.velocity[1]);
            cell(&mut out, task.activation);
            if let Some((j, moves)) = obstacle {
                out.push(',');
                if let Some(th) = task.theta.filter(|x| x.is_finite()) {
                    let _ = write!(out, "{th}");
                }
                out.push(',');
                if let Some(r) = task.rng.filter(|x| x.is_finite()) {
                    let _ = write!(out, "{r}");
                }
                if moves {
                    let [cx, cy] = row.obstacles.get(j).copied().unwrap_or([f64::NAN; 2]);
                    cell(&mut out, cx);
                    cell(&mut out, cy);
                }
            }
        }
        out.push('\n');
    }
    out
}
