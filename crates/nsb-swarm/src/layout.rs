//! Starts and goals of the classic swarm tests.

use std::f64::consts::TAU;

/// `n` robots evenly on a circle of `radius` around `centre`, each going to
/// the antipodal point: the circle swap (RVO2's "Circle" benchmark).
///
/// # Example
/// ```
/// let (starts, goals) = nsb_swarm::layout::circle(4, 10.0, [0.0, 0.0]);
/// assert_eq!(starts[0], [10.0, 0.0]);
/// assert!((goals[0][0] + 10.0).abs() < 1e-12 && goals[0][1].abs() < 1e-12);
/// ```
pub fn circle(n: usize, radius: f64, centre: [f64; 2]) -> (Vec<[f64; 2]>, Vec<[f64; 2]>) {
    let at = |a: f64| [centre[0] + radius * a.cos(), centre[1] + radius * a.sin()];
    let angles = (0..n).map(|i| TAU * i as f64 / n as f64);
    let starts = angles.clone().map(at).collect();
    let goals = angles.map(|a| at(a + TAU / 2.0)).collect();
    (starts, goals)
}

/// `copies` circle swaps of `n` robots each, on a square grid of centres
/// `spacing` apart (far enough, and they never interact): the same work per
/// robot at any scale. Robot `c · n + k` is robot k of copy c.
///
/// By default the copies start alike but do not run alike: the engine's
/// speed [`jitter`](crate::SwarmOptions::jitter) hashes the global index, so
/// each copy gets its own spread of cruising speeds (its own makespan, its
/// own closest pair). With [`tiled_keys`] as the
/// [`jitter_keys`](crate::SwarmOptions::jitter_keys) every copy runs as the
/// classic circle of `n`.
///
/// # Example
/// ```
/// let (starts, _) = nsb_swarm::layout::tiled_circles(4, 250, 200.0, 450.0);
/// assert_eq!(starts.len(), 1000);
/// ```
pub fn tiled_circles(
    copies: usize,
    n: usize,
    radius: f64,
    spacing: f64,
) -> (Vec<[f64; 2]>, Vec<[f64; 2]>) {
    let side = (copies as f64).sqrt().ceil() as usize;
    let mut starts = Vec::with_capacity(copies * n);
    let mut goals = Vec::with_capacity(copies * n);
    for c in 0..copies {
        let centre = [(c % side) as f64 * spacing, (c / side) as f64 * spacing];
        let (s, g) = circle(n, radius, centre);
        starts.extend(s);
        goals.extend(g);
    }
    (starts, goals)
}

/// The [`jitter_keys`](crate::SwarmOptions::jitter_keys) of
/// [`tiled_circles`]`(copies, n, …)`: each robot's index within its copy, so
/// robot k of every copy cruises at the speed of robot k of one circle.
///
/// # Example
/// ```
/// assert_eq!(nsb_swarm::layout::tiled_keys(2, 3), [0, 1, 2, 0, 1, 2]);
/// ```
pub fn tiled_keys(copies: usize, n: usize) -> Vec<u64> {
    (0..copies).flat_map(|_| 0..n as u64).collect()
}

/// `n` robots on one circle swap whose circumference grows with `n`, each
/// `spacing` from the next along it (radius `n · spacing / 2π`), around
/// `centre`: one big crowd with neighbours as far apart as in a small
/// circle of the same spacing. RVO2's Circle (250 robots, radius 200 m) has a
/// spacing of `2π · 200 / 250 ≈ 5.03` m.
///
/// # Example
/// ```
/// use std::f64::consts::TAU;
/// let spacing = TAU * 200.0 / 250.0;
/// let (starts, goals) = nsb_swarm::layout::crowd(1000, spacing, [0.0, 0.0]);
/// assert_eq!(starts.len(), 1000);
/// assert!((starts[0][0] - 800.0).abs() < 1e-9); // four times the classic radius
/// assert!((goals[0][0] + 800.0).abs() < 1e-9);
/// ```
pub fn crowd(n: usize, spacing: f64, centre: [f64; 2]) -> (Vec<[f64; 2]>, Vec<[f64; 2]>) {
    circle(n, n as f64 * spacing / TAU, centre)
}
