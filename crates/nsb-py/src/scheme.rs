//! Scheme names from Python, for every function that takes a `scheme`
//! (`Controller`, `Controller.from_scenario`, `Controller.scheme`, `nsb.simulate`).

use nsb_core::Scheme;
use pyo3::prelude::*;

use crate::error::unknown_scheme;

/// Parses a scheme name: "lcs", "msc", "nsb" or "nsb-strict".
pub fn scheme_from(name: &str) -> PyResult<Scheme> {
    name.parse().map_err(|_| unknown_scheme(name))
}
