//! Which part of the plane a trajectory figure shows: chosen from what was
//! simulated, so that no input can make it infinite, empty or too fine to draw.
//!
//! The overall view is the bounding box of the runs (every sample, the end
//! points, the start), plus whatever of the goal and of the obstacles'
//! detection zones lies within [`REACH`] of it (or the runs' own size, if
//! larger): a detection zone of radius 10³⁰⁸ adds nothing, one that crosses
//! the runs' neighbourhood adds the part inside it. The zoom view is the part
//! of the runs inside the first obstacle's detection zone, or that zone if no
//! run enters it. A view that still cannot be drawn (the runs themselves lie
//! beyond ±[`axis::LIMIT`] or are not finite) is a [`Framing::Nothing`] with
//! the reason, which the figure prints instead of plotting.

use nsb_scenario::outline::{outline, shifted};
use nsb_scenario::scenario::{ObstacleInfo, Scenario};
use nsb_scenario::trace::Trace;

use super::axis;
use super::window::Window;

/// How far around the runs the goal and the zones are looked for, at least, cm.
pub(crate) const REACH: f64 = 50.0;

/// The view of a trajectory figure.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Framing {
    /// Draw this window.
    Window(Window),
    /// Nothing can be drawn, for this reason.
    Nothing(String),
}

impl Framing {
    /// `window`, else nothing for `reason`.
    pub(crate) fn or_nothing(window: Option<Window>, reason: impl FnOnce() -> String) -> Self {
        match window {
            Some(w) => Framing::Window(w),
            None => Framing::Nothing(reason()),
        }
    }
}

/// Every position of every run, the end points and the start.
fn run_points(scenario: &Scenario, traces: &[Trace]) -> Vec<(f64, f64)> {
    let s = scenario.start();
    let mut pts = vec![(s[0], s[1])];
    for t in traces {
        pts.extend(t.samples.iter().map(|r| (r.position[0], r.position[1])));
        pts.push((t.final_position[0], t.final_position[1]));
    }
    pts
}

pub(crate) fn beyond_limit() -> String {
    format!(
        "no position of the runs is finite and within ±{} cm",
        axis::short(axis::LIMIT)
    )
}

/// The path of obstacle `j`'s centre over the longest run, if it moves.
pub(crate) fn obstacle_path(
    traces: &[Trace],
    j: usize,
    velocity: [f64; 2],
) -> Option<Vec<(f64, f64)>> {
    centre_path(
        traces.iter().map(|t| &t.samples[..]),
        |r| &r.obstacles,
        j,
        velocity,
    )
}

/// The path of obstacle `j`'s centre over the longest of `runs` (each a
/// run's samples, whose obstacle centres `centres` gives), if it moves at
/// `velocity`: what both the one-robot and the team figures draw.
pub(crate) fn centre_path<'a, R: 'a>(
    runs: impl Iterator<Item = &'a [R]>,
    centres: impl Fn(&R) -> &Vec<[f64; 2]>,
    j: usize,
    velocity: [f64; 2],
) -> Option<Vec<(f64, f64)>> {
    if velocity == [0.0, 0.0] {
        return None;
    }
    let longest = runs.max_by_key(|samples| samples.len())?;
    let path: Vec<(f64, f64)> = longest
        .iter()
        .filter_map(|r| centres(r).get(j).map(|c| (c[0], c[1])))
        .collect();
    (path.len() > 1).then_some(path)
}

/// The points of obstacle `o`'s detection zone inside `reach` (over its
/// path, if it moves), with the points where the zone's outline leaves it.
fn zone_near(o: &ObstacleInfo, path: Option<&[(f64, f64)]>, reach: &Window) -> Vec<(f64, f64)> {
    let zone = outline(&o.shape, o.thr);
    let mut pts: Vec<(f64, f64)> = reach.clip(&zone).into_iter().flatten().collect();
    if let Some(path @ [start, ..]) = path {
        for c in path {
            let moved = shifted(&zone, (c.0 - start.0, c.1 - start.1));
            pts.extend(reach.clip(&moved).into_iter().flatten());
        }
    }
    pts
}

/// The overall view: the runs, and the goal and detection zones near them.
pub(crate) fn overall(scenario: &Scenario, traces: &[Trace]) -> Framing {
    let g = scenario.goal();
    let window = view(
        run_points(scenario, traces),
        [(g[0], g[1])],
        scenario.obstacles(),
        |j, o| obstacle_path(traces, j, o.velocity),
    );
    Framing::or_nothing(window, beyond_limit)
}

/// The view of a trajectory figure: the box around `runs` (what the runs
/// drew), with the `targets` and the parts of the obstacles' detection
/// zones (over their centres' paths, `path(j, o)`) within reach of it,
/// padded; `None` if it cannot be drawn. The team's figure chooses its view
/// this way too.
pub(crate) fn view(
    runs: Vec<(f64, f64)>,
    targets: impl IntoIterator<Item = (f64, f64)>,
    obstacles: Vec<ObstacleInfo>,
    path: impl Fn(usize, &ObstacleInfo) -> Option<Vec<(f64, f64)>>,
) -> Option<Window> {
    let runs = Window::around(runs)?;
    let reach = runs.grown(runs.size().max(REACH));
    let mut pts = vec![(runs.x.0, runs.y.0), (runs.x.1, runs.y.1)];
    pts.extend(targets.into_iter().filter(|&p| reach.contains(p)));
    for (j, o) in obstacles.iter().enumerate() {
        pts.extend(zone_near(o, path(j, o).as_deref(), &reach));
    }
    Window::around(pts).and_then(|w| w.padded(0.04, 0.5))
}

/// The zoom on obstacle `index`: the part of the runs inside its detection
/// zone (where the schemes differ), or that zone if no run enters it; `None`
/// if there is no such obstacle.
pub(crate) fn zoom(scenario: &Scenario, traces: &[Trace], index: usize) -> Option<Framing> {
    let o = scenario.obstacles().into_iter().nth(index)?;
    let inside: Vec<(f64, f64)> = traces
        .iter()
        .flat_map(|t| t.samples.iter())
        .filter(|r| r.tasks.get(o.task).is_some_and(|t| t.sigma < o.thr))
        .map(|r| (r.position[0], r.position[1]))
        .filter(|p| axis::in_limit(p.0) && axis::in_limit(p.1))
        .collect();
    if inside.len() < 2 {
        let zone = outline(&o.shape, o.thr);
        let whole = zone
            .iter()
            .all(|p| axis::in_limit(p.0) && axis::in_limit(p.1));
        let window = whole
            .then(|| Window::around(zone))
            .flatten()
            .and_then(|w| w.padded(0.12, 0.5));
        return Some(Framing::or_nothing(window, || {
            format!(
                "no run enters the detection zone of {}, and the zone does not lie \
                 within ±{} cm",
                o.name,
                axis::short(axis::LIMIT)
            )
        }));
    }
    // At least the forbidden zone's radius across (but no more than the runs'
    // neighbourhood), so a run along a line (collinear.toml) still shows the
    // obstacle it stopped at.
    let w = Window::around(inside)?;
    let (cx, cy) = w.centre();
    let half = (0.5 * (o.radius + o.d)).min(w.size().max(REACH));
    let w = Window {
        x: (w.x.0.min(cx - half), w.x.1.max(cx + half)),
        y: (w.y.0.min(cy - half), w.y.1.max(cy + half)),
    };
    Some(Framing::or_nothing(w.padded(0.12, 0.5), beyond_limit))
}
