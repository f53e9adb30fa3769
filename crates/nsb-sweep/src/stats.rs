//! The summary of a sweep: one row per (grid point, scheme) with the
//! success rate and its Wilson 95 % interval, the other outcomes' rates,
//! and the distributions of time to goal and clearance.

use nsb_core::Scheme;
use nsb_core::sim::Outcome;
use serde::Serialize;

use crate::run::RunRow;
use crate::spec::SweepSpec;

/// z of a two-sided 95 % interval.
const Z95: f64 = 1.959_963_984_540_054;

/// One (grid point, scheme) of the summary. Statistics over no runs (a
/// median time to goal when none reached it) are `None`, never NaN.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct GroupSummary {
    /// The grid point.
    pub point: usize,
    /// The grid's values at the point, as `(field, value)`.
    pub values: Vec<(String, f64)>,
    /// The scheme's name.
    pub scheme: String,
    /// Runs in the group.
    pub runs: usize,
    /// Runs that reached the goal.
    pub reached: usize,
    /// The fraction that reached it.
    pub success_rate: f64,
    /// Its Wilson score 95 % interval `[low, high]`.
    pub success_ci95: [f64; 2],
    /// The fraction that ended `stuck` (the stall detector).
    pub stuck_rate: f64,
    /// The fraction that ended `timed_out`.
    pub timed_out_rate: f64,
    /// The fraction that ended `diverged`.
    pub diverged_rate: f64,
    /// Median time to goal of the runs that reached it, s.
    pub time_to_goal_median: Option<f64>,
    /// 90th percentile of the same, s.
    pub time_to_goal_p90: Option<f64>,
    /// Median over runs of the smallest clearance to any obstacle, cm.
    pub min_clearance_median: Option<f64>,
    /// The fraction of runs that entered a forbidden zone.
    pub forbidden_rate: f64,
    /// Mean time in a forbidden zone per run, s.
    pub time_in_forbidden_mean: f64,
    /// Mean activation switches per run.
    pub switches_mean: f64,
}

/// The Wilson score interval of `k` successes in `n > 0` trials at 95 %.
///
/// # Example
/// ```
/// let [lo, hi] = nsb_sweep::wilson95(8, 10);
/// assert!((lo - 0.4902).abs() < 1e-4 && (hi - 0.9433).abs() < 1e-4);
/// assert_eq!(nsb_sweep::wilson95(0, 5)[0], 0.0);
/// ```
pub fn wilson95(k: usize, n: usize) -> [f64; 2] {
    let n = n as f64;
    let p = k as f64 / n;
    let z2 = Z95 * Z95;
    let denom = 1.0 + z2 / n;
    let centre = (p + z2 / (2.0 * n)) / denom;
    let half = Z95 * (p * (1.0 - p) / n + z2 / (4.0 * n * n)).sqrt() / denom;
    [(centre - half).max(0.0), (centre + half).min(1.0)]
}

/// The `q` quantile of `sorted` (ascending) by linear interpolation between
/// order statistics (Hyndman and Fan's type 7, NumPy's default); `None` if empty.
///
/// # Example
/// ```
/// assert_eq!(nsb_sweep::quantile(&[1.0, 2.0, 3.0, 4.0], 0.5), Some(2.5));
/// assert_eq!(nsb_sweep::quantile(&[1.0, 2.0, 3.0, 4.0], 0.9), Some(3.7));
/// assert_eq!(nsb_sweep::quantile(&[], 0.5), None);
/// ```
pub fn quantile(sorted: &[f64], q: f64) -> Option<f64> {
    let last = sorted.len().checked_sub(1)?;
    let h = last as f64 * q;
    let lo = h.floor() as usize;
    let hi = (lo + 1).min(last);
    Some(sorted[lo] + (h - lo as f64) * (sorted[hi] - sorted[lo]))
}

fn sorted(mut v: Vec<f64>) -> Vec<f64> {
    v.sort_by(f64::total_cmp);
    v
}

/// What the summary reads of one run: a [`RunRow`] (see [`Record::of`]),
/// or the same columns coming back from elsewhere (Python's chunks of worlds).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Record {
    /// The grid point.
    pub point: usize,
    /// The scheme.
    pub scheme: Scheme,
    /// Whether the run reached the goal.
    pub reached: bool,
    /// How it ended: `reached`, `stuck`, `timed_out` or `diverged`.
    pub outcome: Outcome,
    /// Its time to goal, s.
    pub time_to_goal: Option<f64>,
    /// Its smallest clearance to any obstacle, cm.
    pub min_clearance: Option<f64>,
    /// Whether it entered a forbidden zone.
    pub entered_forbidden: bool,
    /// Its time in a forbidden zone, s.
    pub time_in_forbidden: f64,
    /// Its activation switches.
    pub switches: usize,
}

impl Record {
    /// The record of `row`.
    pub fn of(row: &RunRow) -> Self {
        let s = &row.summary;
        Self {
            point: row.point,
            scheme: row.scheme,
            reached: s.reached_goal,
            outcome: s.outcome.parse().unwrap_or(Outcome::Running),
            time_to_goal: s.time_to_goal,
            min_clearance: row.min_clearance(),
            entered_forbidden: s.forbidden_entries > 0,
            time_in_forbidden: s.time_in_forbidden,
            switches: row.switches,
        }
    }
}

impl SweepSpec {
    /// The summary of `rows` (any subset of the sweep's runs, e.g. those
    /// of an interrupted sweep): see [`SweepSpec::summarize_records`].
    pub fn summarize(&self, rows: &[RunRow]) -> Vec<GroupSummary> {
        let records: Vec<Record> = rows.iter().map(Record::of).collect();
        self.summarize_records(&records)
    }

    /// A row per grid point and scheme that has runs, points in order,
    /// schemes in the file's order.
    pub fn summarize_records(&self, rows: &[Record]) -> Vec<GroupSummary> {
        let schemes = self.base.schemes();
        let mut groups: Vec<Vec<&Record>> = vec![Vec::new(); self.points() * schemes.len()];
        for r in rows {
            let s = schemes.iter().position(|&k| k == r.scheme).unwrap_or(0);
            if let Some(g) = groups.get_mut(r.point * schemes.len() + s) {
                g.push(r);
            }
        }
        groups
            .iter()
            .enumerate()
            .filter(|(_, g)| !g.is_empty())
            .map(|(i, g)| {
                let point = i / schemes.len();
                let n = g.len();
                let rate = |f: &dyn Fn(&Record) -> bool| {
                    g.iter().filter(|r| f(r)).count() as f64 / n as f64
                };
                let mean =
                    |f: &dyn Fn(&Record) -> f64| g.iter().map(|r| f(r)).sum::<f64>() / n as f64;
                let reached = g.iter().filter(|r| r.reached).count();
                let times = sorted(g.iter().filter_map(|r| r.time_to_goal).collect());
                let clearances = sorted(g.iter().filter_map(|r| r.min_clearance).collect());
                GroupSummary {
                    point,
                    values: self
                        .grid
                        .iter()
                        .map(|a| a.field.clone())
                        .zip(self.point_values(point))
                        .collect(),
                    scheme: schemes[i % schemes.len()].name().to_owned(),
                    runs: n,
                    reached,
                    success_rate: reached as f64 / n as f64,
                    success_ci95: wilson95(reached, n),
                    stuck_rate: rate(&|r| r.outcome == Outcome::Stuck),
                    timed_out_rate: rate(&|r| r.outcome == Outcome::TimedOut),
                    diverged_rate: rate(&|r| r.outcome == Outcome::Diverged),
                    time_to_goal_median: quantile(&times, 0.5),
                    time_to_goal_p90: quantile(&times, 0.9),
                    min_clearance_median: quantile(&clearances, 0.5),
                    forbidden_rate: rate(&|r| r.entered_forbidden),
                    time_in_forbidden_mean: mean(&|r| r.time_in_forbidden),
                    switches_mean: mean(&|r| r.switches as f64),
                }
            })
            .collect()
    }
}
