//! NumPy in, NumPy out: positions and velocities cross the boundary as
//! float64 arrays, never as per-element Python objects; numbers as floats.
//!
//! A single position is read directly from the forms users hold (a list or
//! tuple of two numbers, a 1-D ndarray of two reals): going through a new
//! NumPy array first would double the cost of `Controller.step`. Every other
//! form goes through NumPy, which decides what it accepts, so both ways
//! accept and refuse the same inputs.

use nsb_core::limits::{MAX_MAGNITUDE, in_range};
use nsb_core::nalgebra::Vector2;
use numpy::ndarray::ArrayViewD;
use numpy::{
    AllowTypeChange, Element, PyArray1, PyArrayDescrMethods, PyArrayLikeDyn, PyArrayMethods,
    PyUntypedArray, PyUntypedArrayMethods,
};
use pyo3::buffer::PyBuffer;
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::{PyBytes, PyFloat, PyInt, PyList, PyString, PyTuple, PyType};

use crate::error::{bad_point, invalid, is_overflow, point_overflow, wrong_dtype, wrong_type};

/// A Python real number as a float: the `from_py_with` of every float parameter.
///
/// A number too large for a float (an int ≥ 2**1024), which Python refuses
/// with `OverflowError`, becomes ±inf, the float IEEE 754 rounding gives
/// it, so that the parameter's own check refuses it with the documented
/// `NsbError` that names the parameter ("`gain` must be a finite number").
/// Anything that is not a number stays a `TypeError`.
pub fn real(obj: &Bound<'_, PyAny>) -> PyResult<f64> {
    match obj.extract::<f64>() {
        Err(e) if is_overflow(obj.py(), &e) => {
            if obj.lt(0).unwrap_or(false) {
                Ok(f64::NEG_INFINITY)
            } else {
                Ok(f64::INFINITY)
            }
        }
        read => read,
    }
}

/// [`real`] for an optional parameter: None stays None.
pub fn optional_real(obj: &Bound<'_, PyAny>) -> PyResult<Option<f64>> {
    if obj.is_none() {
        Ok(None)
    } else {
        real(obj).map(Some)
    }
}

/// One item of a list or tuple read directly: a float, an int (`True` is 1,
/// as NumPy reads it) or a NumPy floating or integer scalar; None for
/// anything else, which is left to NumPy.
fn number(item: &Bound<'_, PyAny>) -> Option<f64> {
    if let Ok(f) = item.cast::<PyFloat>() {
        return Some(f.value());
    }
    if item.is_instance_of::<PyInt>() {
        // Most ints fit in i64, whose conversion rounds to nearest as `float()`
        // does, without making a Python float first.
        return match item.extract::<i64>() {
            Ok(i) => Some(i as f64),
            Err(_) => real(item).ok(),
        };
    }
    if is_numpy_real(item) {
        return real(item).ok();
    }
    None
}

/// Whether `item` is a NumPy floating or integer scalar, whose `float()` is
/// the value NumPy's own cast to float64 gives.
fn is_numpy_real(item: &Bound<'_, PyAny>) -> bool {
    // Subclass tests of the type, not `isinstance`: that looks `__class__` up
    // on the item at every miss, which doubled the cost of these items.
    static FLOATING: PyOnceLock<Py<PyType>> = PyOnceLock::new();
    static INTEGER: PyOnceLock<Py<PyType>> = PyOnceLock::new();
    let py = item.py();
    let ty = item.get_type();
    [(&FLOATING, "floating"), (&INTEGER, "integer")]
        .into_iter()
        .any(|(cell, name)| {
            cell.import(py, "numpy", name)
                .and_then(|t| ty.is_subclass(t))
                .unwrap_or(false)
        })
}

/// A real NumPy element type, widened to float64 as NumPy casts it.
trait Widen: Element + Copy {
    fn widen(self) -> f64;
}

macro_rules! widen {
    ($($t:ty),*) => {$(
        impl Widen for $t {
            fn widen(self) -> f64 {
                // Round to nearest for 64-bit integers, as NumPy's C cast does.
                self as f64
            }
        }
    )*};
}
widen!(f64, f32, i64, i32, i16, i8, u64, u32, u16, u8);

/// The two elements of a 1-D array of type `T`.
fn elements<T: Widen>(array: &Bound<'_, PyUntypedArray>) -> Option<[f64; 2]> {
    let a = array.cast::<PyArray1<T>>().ok()?;
    Some([a.get_owned(0)?.widen(), a.get_owned(1)?.widen()])
}

/// The two elements of a 1-D array of shape (2,) and a native real dtype.
fn array_pair(array: &Bound<'_, PyUntypedArray>) -> Option<[f64; 2]> {
    if array.shape() != [2] {
        return None;
    }
    let dtype = array.dtype();
    if dtype.is_native_byteorder() == Some(false) {
        return None;
    }
    match (dtype.kind(), dtype.itemsize()) {
        (b'f', 8) => elements::<f64>(array),
        (b'f', 4) => elements::<f32>(array),
        (b'i', 8) => elements::<i64>(array),
        (b'i', 4) => elements::<i32>(array),
        (b'i', 2) => elements::<i16>(array),
        (b'i', 1) => elements::<i8>(array),
        (b'u', 8) => elements::<u64>(array),
        (b'u', 4) => elements::<u32>(array),
        (b'u', 2) => elements::<u16>(array),
        (b'u', 1) => elements::<u8>(array),
        _ => None,
    }
}

/// A position read without NumPy: a list or tuple of two numbers, or a
/// 1-D ndarray of two reals; None for every other form.
fn pair(obj: &Bound<'_, PyAny>) -> Option<[f64; 2]> {
    if let Ok(list) = obj.cast::<PyList>() {
        if list.len() != 2 {
            return None;
        }
        return Some([
            number(&list.get_item(0).ok()?)?,
            number(&list.get_item(1).ok()?)?,
        ]);
    }
    if let Ok(tuple) = obj.cast::<PyTuple>() {
        if tuple.len() != 2 {
            return None;
        }
        return Some([
            number(&tuple.get_item(0).ok()?)?,
            number(&tuple.get_item(1).ok()?)?,
        ]);
    }
    if let Ok(array) = obj.cast::<PyUntypedArray>() {
        return array_pair(array);
    }
    buffer_pair(obj)
}

/// The two doubles of a 1-D buffer of format `d` (an `array.array('d')`, a
/// `memoryview` of one); None for every other object.
fn buffer_pair(obj: &Bound<'_, PyAny>) -> Option<[f64; 2]> {
    let buffer = PyBuffer::<f64>::get(obj).ok()?;
    if buffer.dimensions() != 1 || buffer.item_count() != 2 {
        return None;
    }
    // A copy of the two items: reading the buffer in place is `unsafe` in pyo3.
    match buffer.to_vec(obj.py()).ok()?.as_slice() {
        &[x, y] => Some([x, y]),
        _ => None,
    }
}

/// Reads any array-like of real numbers as a float64 array.
///
/// Strings, `None`, complex or object arrays are a `TypeError`: NumPy would
/// cast some of them silently (`None` to NaN, complex to its real part). A
/// number too large for a float is an `NsbError`, as infinity is.
pub(crate) fn float_array<'py>(
    obj: &Bound<'py, PyAny>,
    what: &str,
    expected: &str,
) -> PyResult<PyArrayLikeDyn<'py, f64, AllowTypeChange>> {
    if obj.is_none() || obj.is_instance_of::<PyString>() || obj.is_instance_of::<PyBytes>() {
        return Err(wrong_type(what, expected, obj));
    }
    if let Ok(array) = obj.cast::<PyUntypedArray>() {
        let dtype = array.dtype();
        if !matches!(dtype.kind(), b'i' | b'u' | b'f') {
            return Err(wrong_dtype(what, expected, dtype));
        }
    }
    match obj.extract::<PyArrayLikeDyn<'py, f64, AllowTypeChange>>() {
        Ok(a) => Ok(a),
        Err(e) if is_overflow(obj.py(), &e) => Err(point_overflow(what)),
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

/// A position through NumPy: every form [`pair`] does not read. Shape (2,),
/// or a column vector (2, 1) as matrix code (IR-SIM's states) holds it; a
/// row (1, 2) is a batch of one point, refused where one point is expected.
fn array_point(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<[f64; 2]> {
    let a = float_array(obj, what, "an array-like of 2 numbers")?;
    let view = a.as_array();
    match view.shape() {
        [2] => Ok([view[[0]], view[[1]]]),
        [2, 1] => Ok([view[[0, 0]], view[[1, 0]]]),
        other => Err(invalid(
            what,
            format!(
                "expected shape (2,) or (2, 1), got shape {}",
                shape_text(other)
            ),
        )),
    }
}

/// A planar point from an array-like of shape (2,), within the core's range
/// (finite, each coordinate within ±`MAX_MAGNITUDE`), which the core's
/// constructors and `step` would refuse anyway, though without the Python
/// argument's name (and `step` silently, with a zero command).
pub fn point(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<Vector2<f64>> {
    let [x, y] = match pair(obj) {
        Some(p) => p,
        None => array_point(obj, what)?,
    };
    let p = Vector2::new(x, y);
    if !in_range(&p) {
        return Err(bad_point(what, x, y));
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

/// An (N, 2) array of points, still NumPy's memory (no copy for a float64
/// array), for batch calls that read it with the GIL released. Not yet
/// checked to be within range: see [`check_points`].
pub fn points_array<'py>(
    obj: &Bound<'py, PyAny>,
    what: &str,
) -> PyResult<PyArrayLikeDyn<'py, f64, AllowTypeChange>> {
    let a = float_array(obj, what, "an array-like of shape (N, 2)")?;
    let shape = a.shape();
    if shape.len() != 2 || shape[1] != 2 {
        return Err(invalid(
            what,
            format!("expected shape (N, 2), got shape {}", shape_text(shape)),
        ));
    }
    Ok(a)
}

/// Refuses an (N, 2) array with a point [`point`] would refuse, naming its row.
pub fn check_points(view: &ArrayViewD<'_, f64>, what: &str) -> PyResult<()> {
    // One flat pass (a slice walk for a contiguous array); rows only to name
    // the bad one. `x.abs() <= MAX_MAGNITUDE` is false for NaN too.
    if view.iter().all(|x| x.abs() <= MAX_MAGNITUDE) {
        return Ok(());
    }
    for (i, row) in view.outer_iter().enumerate() {
        if !row.iter().all(|x| x.abs() <= MAX_MAGNITUDE) {
            return Err(bad_point(&format!("{what}[{i}]"), row[0], row[1]));
        }
    }
    Ok(())
}

/// Planar points within the core's range from an array-like of shape (N, 2), row by row.
pub fn points(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<Vec<Vector2<f64>>> {
    let a = points_array(obj, what)?;
    let view = a.as_array();
    check_points(&view, what)?;
    Ok(view
        .outer_iter()
        .map(|row| Vector2::new(row[0], row[1]))
        .collect())
}

/// An outline's vertices, one point per row (N, 2) or per column (2, N) as
/// IR-SIM's `vertices` hold them. A (2, 2) array is read by rows (two
/// points `[[x0, y0], [x1, y1]]`); pass `vertices.T` for two columns.
pub fn vertices(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<Vec<Vector2<f64>>> {
    let expected = "an array-like of shape (N, 2) or (2, N)";
    let a = float_array(obj, what, expected)?;
    let view = a.as_array();
    let by_columns = match view.shape() {
        [_, 2] => false,
        [2, _] => true,
        other => {
            return Err(invalid(
                what,
                format!(
                    "expected shape (N, 2) or (2, N), got shape {}",
                    shape_text(other)
                ),
            ));
        }
    };
    let rows = if by_columns { view.t() } else { view.view() };
    check_points(&rows, what)?;
    Ok(rows
        .outer_iter()
        .map(|row| Vector2::new(row[0], row[1]))
        .collect())
}

/// A planar vector as a new float64 array of shape (2,).
pub fn vector<'py>(py: Python<'py>, v: &Vector2<f64>) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_slice(py, &[v.x, v.y])
}
