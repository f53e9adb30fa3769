//! `nsb.sweep`'s Rust side (`python/nsb/_sweep.py` is the rest): a sweep
//! file read and validated, a range of its worlds run with the GIL released
//! (the per-run table as NumPy columns), and the summary of such columns,
//! joined from any number of chunks.

use std::path::PathBuf;

use nsb_core::Scheme;
use nsb_core::sim::Outcome;
use nsb_scenario::scenario::read_text;
use nsb_sweep::{Control, GroupSummary, Record, RunRow, SweepSpec};
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use crate::error::{invalid, scenario as scenario_error, scenario_file};
use crate::scheme::scheme_from;

/// The sweep file `text`, validated (the GIL released).
fn spec(py: Python<'_>, text: &str, origin: &str, force: bool) -> PyResult<SweepSpec> {
    py.detach(|| SweepSpec::from_toml_str(text, origin, force))
        .map_err(scenario_error)
}

/// The text of the sweep file at `path`, read as `nsb sweep` reads it.
#[pyfunction]
pub fn _sweep_read(path: PathBuf) -> PyResult<String> {
    read_text(&path).map_err(|e| scenario_file(&e))
}

/// The sweep's shape: `worlds`, `points`, `runs`, `seed`, `schemes` and
/// `grid` (a list of `(field, values)`).
#[pyfunction]
#[pyo3(signature = (text, origin, force = false))]
pub fn _sweep_info<'py>(
    py: Python<'py>,
    text: &str,
    origin: &str,
    force: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let s = spec(py, text, origin, force)?;
    let d = PyDict::new(py);
    d.set_item("worlds", s.worlds)?;
    d.set_item("points", s.points())?;
    d.set_item("runs", s.runs())?;
    d.set_item("seed", s.seed)?;
    d.set_item("name", &s.base().name)?;
    let schemes: Vec<&str> = s.base().schemes().iter().map(|k| k.name()).collect();
    d.set_item("schemes", schemes)?;
    let grid: Vec<(String, Vec<f64>)> = s
        .grid
        .iter()
        .map(|a| (a.field.clone(), a.values.clone()))
        .collect();
    d.set_item("grid", grid)?;
    Ok(d)
}

fn column<'py, T: numpy::Element>(
    py: Python<'py>,
    rows: &[RunRow],
    f: impl Fn(&RunRow) -> T,
) -> Bound<'py, PyArray1<T>> {
    PyArray1::from_vec(py, rows.iter().map(f).collect())
}

/// Runs worlds `start..stop` on `jobs` threads (default: every core) with
/// the GIL released; the runs as columns named as in `runs.csv` (`null` is
/// NaN), with `scheme` and `outcome` as lists of str.
#[pyfunction]
#[pyo3(signature = (text, origin, start, stop, jobs = None, force = false))]
pub fn _sweep_run<'py>(
    py: Python<'py>,
    text: &str,
    origin: &str,
    start: usize,
    stop: usize,
    jobs: Option<usize>,
    force: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let s = spec(py, text, origin, force)?;
    if start > stop || stop > s.worlds {
        return Err(invalid(
            "sweep",
            format!(
                "worlds {start}..{stop} are not within the sweep's 0..{}",
                s.worlds
            ),
        ));
    }
    if jobs == Some(0) {
        return Err(invalid("sweep: jobs", "must be ≥ 1, got 0"));
    }
    let rows = py
        .detach(|| s.run(start..stop, jobs, &Control::new()))
        .map_err(scenario_error)?
        .rows;
    let nan = |x: Option<f64>| x.unwrap_or(f64::NAN);
    let d = PyDict::new(py);
    d.set_item("run", column(py, &rows, |r| r.run))?;
    d.set_item("world", column(py, &rows, |r| r.world as i64))?;
    d.set_item("point", column(py, &rows, |r| r.point as i64))?;
    let values: Vec<Vec<f64>> = (0..s.points()).map(|p| s.point_values(p)).collect();
    for (i, a) in s.grid.iter().enumerate() {
        d.set_item(&a.field, column(py, &rows, |r| values[r.point][i]))?;
    }
    let names: Vec<&str> = rows.iter().map(|r| r.scheme.name()).collect();
    d.set_item("scheme", PyList::new(py, names)?)?;
    d.set_item("obstacles", column(py, &rows, |r| r.obstacles as i64))?;
    d.set_item("redraws", column(py, &rows, |r| r.redraws as i64))?;
    d.set_item(
        "reached_goal",
        column(py, &rows, |r| r.summary.reached_goal),
    )?;
    d.set_item(
        "time_to_goal",
        column(py, &rows, |r| nan(r.summary.time_to_goal)),
    )?;
    d.set_item("path_length", column(py, &rows, |r| r.summary.path_length))?;
    d.set_item(
        "min_clearance",
        column(py, &rows, |r| nan(r.min_clearance())),
    )?;
    d.set_item(
        "time_in_forbidden",
        column(py, &rows, |r| r.summary.time_in_forbidden),
    )?;
    d.set_item(
        "forbidden_entries",
        column(py, &rows, |r| r.summary.forbidden_entries as i64),
    )?;
    d.set_item(
        "first_detection_time",
        column(py, &rows, |r| nan(r.summary.first_detection_time)),
    )?;
    d.set_item(
        "first_forbidden_time",
        column(py, &rows, |r| nan(r.summary.first_forbidden_time)),
    )?;
    d.set_item("steps", column(py, &rows, |r| r.summary.steps as i64))?;
    let outcomes: Vec<&str> = rows.iter().map(|r| r.summary.outcome).collect();
    d.set_item("outcome", PyList::new(py, outcomes)?)?;
    d.set_item("switches", column(py, &rows, |r| r.switches as i64))?;
    Ok(d)
}

fn group<'py>(py: Python<'py>, g: &GroupSummary) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("point", g.point)?;
    d.set_item(
        "values",
        PyDict::from_sequence(&PyList::new(py, &g.values)?.into_any())?,
    )?;
    d.set_item("scheme", &g.scheme)?;
    d.set_item("runs", g.runs)?;
    d.set_item("reached", g.reached)?;
    d.set_item("success_rate", g.success_rate)?;
    d.set_item("success_ci95", (g.success_ci95[0], g.success_ci95[1]))?;
    d.set_item("stuck_rate", g.stuck_rate)?;
    d.set_item("timed_out_rate", g.timed_out_rate)?;
    d.set_item("diverged_rate", g.diverged_rate)?;
    d.set_item("time_to_goal_median", g.time_to_goal_median)?;
    d.set_item("time_to_goal_p90", g.time_to_goal_p90)?;
    d.set_item("min_clearance_median", g.min_clearance_median)?;
    d.set_item("forbidden_rate", g.forbidden_rate)?;
    d.set_item("time_in_forbidden_mean", g.time_in_forbidden_mean)?;
    d.set_item("switches_mean", g.switches_mean)?;
    Ok(d)
}

/// The summary (`summary.json`'s groups, as dicts) of the runs whose
/// columns are given, as `_sweep_run` returns them (joined in any order).
#[pyfunction]
#[pyo3(signature = (text, origin, point, scheme, reached_goal, outcome, time_to_goal, min_clearance, forbidden_entries, time_in_forbidden, switches, force = false))]
#[allow(clippy::too_many_arguments)]
pub fn _sweep_summary<'py>(
    py: Python<'py>,
    text: &str,
    origin: &str,
    point: Vec<i64>,
    scheme: Vec<String>,
    reached_goal: Vec<bool>,
    outcome: Vec<String>,
    time_to_goal: Vec<f64>,
    min_clearance: Vec<f64>,
    forbidden_entries: Vec<i64>,
    time_in_forbidden: Vec<f64>,
    switches: Vec<i64>,
    force: bool,
) -> PyResult<Bound<'py, PyList>> {
    let s = spec(py, text, origin, force)?;
    let n = point.len();
    let lengths = [
        scheme.len(),
        reached_goal.len(),
        outcome.len(),
        time_to_goal.len(),
        min_clearance.len(),
        forbidden_entries.len(),
        time_in_forbidden.len(),
        switches.len(),
    ];
    if lengths.iter().any(|&l| l != n) {
        return Err(invalid(
            "sweep summary",
            format!("columns of different lengths: {n} and {lengths:?}"),
        ));
    }
    let finite = |x: f64| x.is_finite().then_some(x);
    let records = (0..n)
        .map(|i| {
            let scheme: Scheme = scheme_from(&scheme[i])?;
            let outcome: Outcome = outcome[i]
                .parse()
                .map_err(|e| invalid("sweep summary: outcome", e))?;
            Ok(Record {
                point: usize::try_from(point[i])
                    .map_err(|_| invalid("sweep summary: point", point[i]))?,
                scheme,
                reached: reached_goal[i],
                outcome,
                time_to_goal: finite(time_to_goal[i]),
                min_clearance: finite(min_clearance[i]),
                entered_forbidden: forbidden_entries[i] > 0,
                time_in_forbidden: time_in_forbidden[i],
                switches: usize::try_from(switches[i]).unwrap_or(0),
            })
        })
        .collect::<PyResult<Vec<Record>>>()?;
    let groups = py.detach(|| s.summarize_records(&records));
    let list = PyList::empty(py);
    for g in &groups {
        list.append(group(py, g)?)?;
    }
    Ok(list)
}
