//! NumPy in, NumPy out: positions and velocities cross the boundary as
//! float64 arrays, never as per-element Python objects.

use nsb_core::nalgebra::Vector2;
use numpy::{
    AllowTypeChange, PyArray1, PyArrayDescrMethods, PyArrayLikeDyn, PyUntypedArray,
    PyUntypedArrayMethods,
};
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyString};

use crate::error::{invalid, wrong_type};

/// Reads any array-like of real numbers as a float64 array.
///
/// Strings, `None`, complex or object arrays are a `TypeError`: NumPy would
/// cast some of them silently (`None` to NaN, complex to its real part).
fn float_array<'py>(
    obj: &Bound<'py, PyAny>,
    what: &str,
    expected: &str,
) -> PyResult<PyArrayLikeDyn<'py, f64, AllowTypeChange>> {
    if obj.is_none() || obj.is_instance_of::<PyString>() || obj.is_instance_of::<PyBytes>() {
        return Err(wrong_type(what, expected, obj));
    }
    if let Ok(array) = obj.cast::<PyUntypedArray>() {
        let kind = array.dtype().kind();
        if !matches!(kind, b'i' | b'u' | b'f') {
            return Err(pyo3::exceptions::PyTypeError::new_err(format!(
                "{what}: expected {expected}, got an array of dtype {}",
                array.dtype()
            )));
        }
    }
    match obj.extract::<PyArrayLikeDyn<'py, f64, AllowTypeChange>>() {
        Ok(a) => Ok(a),
        Err(_) => Err(wrong_type(what, expected, obj)),
    }
}

fn shape_text(shape: &[usize]) -> String {
    match shape {
        [n] => format!("({n},)"),
        _ => format!(
            "({})",
            shape
                .iter()
                .map(|n| n.to_string())
                .collect::<Vec<_>>()
                .join(", ")
        ),
    }
}

/// A finite planar point from an array-like of shape (2,).
pub fn point(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<Vector2<f64>> {
    let a = float_array(obj, what, "an array-like of 2 numbers")?;
    let view = a.as_array();
    if view.shape() != [2] {
        return Err(invalid(
            what,
            format!(
                "expected shape (2,), got shape {}",
                shape_text(view.shape())
            ),
        ));
    }
    let p = Vector2::new(view[[0]], view[[1]]);
    if !p.iter().all(|x| x.is_finite()) {
        return Err(invalid(
            what,
            format!("must be finite, got [{}, {}]", p.x, p.y),
        ));
    }
    Ok(p)
}

/// An optional point: `None` stays `None`.
pub fn optional_point(
    obj: Option<&Bound<'_, PyAny>>,
    what: &str,
) -> PyResult<Option<Vector2<f64>>> {
    match obj {
        Some(o) if !o.is_none() => point(o, what).map(Some),
        _ => Ok(None),
    }
}

/// A validated (N, 2) array of finite points, still NumPy's memory (no copy
/// for a float64 array), for batch calls that read it with the GIL released.
pub fn points_array<'py>(
    obj: &Bound<'py, PyAny>,
    what: &str,
) -> PyResult<PyArrayLikeDyn<'py, f64, AllowTypeChange>> {
    let a = float_array(obj, what, "an array-like of shape (N, 2)")?;
    let view = a.as_array();
    let shape = view.shape();
    if shape.len() != 2 || shape[1] != 2 {
        return Err(invalid(
            what,
            format!("expected shape (N, 2), got shape {}", shape_text(shape)),
        ));
    }
    // One flat pass (a slice walk for a contiguous array); rows only to name the bad one.
    if !view.iter().all(|x| x.is_finite()) {
        for (i, row) in view.outer_iter().enumerate() {
            if !row.iter().all(|x| x.is_finite()) {
                return Err(invalid(
                    &format!("{what}[{i}]"),
                    format!("must be finite, got [{}, {}]", row[0], row[1]),
                ));
            }
        }
    }
    drop(view);
    Ok(a)
}

/// Finite planar points from an array-like of shape (N, 2), row by row.
pub fn points(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<Vec<Vector2<f64>>> {
    let a = points_array(obj, what)?;
    let view = a.as_array();
    Ok(view
        .outer_iter()
        .map(|row| Vector2::new(row[0], row[1]))
        .collect())
}

/// A planar vector as a new float64 array of shape (2,).
pub fn vector<'py>(py: Python<'py>, v: &Vector2<f64>) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_slice(py, &[v.x, v.y])
}
