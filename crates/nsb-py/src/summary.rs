//! A run's results-table row as the Python dict of the command line's
//! summary JSON: serialised by the same serde derive the CLI writes, then
//! parsed by Python's `json`, so the keys, the `null`s and every float's
//! bits are the CLI's.

use pyo3::prelude::*;
use pyo3::types::PyDict;

/// The JSON text of a row (`serde_json::to_string` of it) as a dict.
pub fn summary_dict<'py>(
    py: Python<'py>,
    text: Result<String, serde_json::Error>,
) -> PyResult<Bound<'py, PyDict>> {
    let text = text.map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))?;
    let json = py.import("json")?;
    Ok(json.call_method1("loads", (text,))?.cast_into::<PyDict>()?)
}
