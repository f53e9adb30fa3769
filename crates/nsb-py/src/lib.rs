//! Python bindings of nsb: the module `nsb._nsb`, re-exported by the pure
//! Python package `nsb` (see `python/nsb/__init__.py` and `_nsb.pyi`).
//!
//! Every class here is a thin wrapper: it converts Python values to the
//! core's types, calls `nsb-core` (or the scenario library `nsb_scenario`), and
//! converts the result back to NumPy arrays. Every exception is made in
//! [`error`].
//!
//! The modules depend one way: [`error`] ← [`convert`] ← [`task`] ←
//! [`scenario`] ← {[`controller`], [`simulate`]}, and [`scheme`] parses the
//! scheme names of the last two; [`swarm`] wraps the swarm engine
//! (`nsb-swarm`) on [`convert`] and [`task`]; [`team`] and
//! [`swarm_scenario`] read the team and swarm scenario files (their run
//! summaries through [`summary`]); [`tasks`] is the read-only task list;
//! [`sweep`] runs Monte-Carlo sweeps (`nsb-sweep`) for `nsb.sweep`
//! (`python/nsb/_sweep.py`).
#![deny(missing_docs)]

pub mod controller;
pub mod convert;
pub mod error;
pub mod scenario;
pub mod scheme;
pub mod simulate;
pub mod summary;
pub mod swarm;
pub mod swarm_scenario;
pub mod sweep;
pub mod task;
pub mod tasks;
pub mod team;

use pyo3::prelude::*;

/// The extension module `nsb._nsb`.
#[pymodule]
#[pyo3(name = "_nsb")]
fn nsb_module(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("DEFAULTS", defaults(py)?)?;
    m.add("NsbError", py.get_type::<error::NsbError>())?;
    m.add("ScenarioError", py.get_type::<error::ScenarioError>())?;
    m.add_class::<task::PyGoal>()?;
    m.add_class::<task::PyObstacle>()?;
    m.add_class::<task::PyWallFollow>()?;
    m.add_class::<controller::PyController>()?;
    m.add_class::<controller::PyStep>()?;
    m.add_class::<controller::PyTaskStep>()?;
    m.add_class::<scenario::PyScenario>()?;
    m.add_class::<simulate::PyRunResult>()?;
    m.add_class::<simulate::PyTaskTrace>()?;
    m.add_class::<swarm::PySwarm>()?;
    m.add_class::<tasks::PyTasks>()?;
    m.add_class::<team::PyTeamScenario>()?;
    m.add_class::<swarm_scenario::PySwarmScenario>()?;
    m.add_function(wrap_pyfunction!(scenario::load, m)?)?;
    m.add_function(wrap_pyfunction!(simulate::simulate, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::_sweep_read, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::_sweep_info, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::_sweep_run, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::_sweep_summary, m)?)?;
    Ok(())
}

/// nsb-core's defaults (`nsb_core::defaults`) by the keyword names Python
/// uses, so the tests can hold every signature default to them.
fn defaults(py: Python<'_>) -> PyResult<Bound<'_, pyo3::types::PyDict>> {
    use nsb_core::defaults as d;
    let dict = pyo3::types::PyDict::new(py);
    for (name, value) in [
        ("gain", d::GAIN),
        ("weight", d::WEIGHT),
        ("dead_band", d::DEAD_BAND),
        ("cone", d::CONE),
        ("dt", d::DT),
        ("duration", d::DURATION),
        ("goal_tolerance", d::GOAL_TOLERANCE),
    ] {
        dict.set_item(name, value)?;
    }
    Ok(dict)
}
