//! `nsb.Tasks`: the tasks of a controller or a scenario as a read-only
//! snapshot. Assigning to it would change a copy and leave the controller
//! as it was, so it refuses, saying what to write instead.

use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyList, PyTuple};

/// What `c.tasks[i] = x` should be written as instead.
const HOW: &str = "Controller.tasks is a read-only snapshot of the tasks (changing it would \
    change a copy, not the controller); build a controller with the tasks you want instead, \
    e.g. `nsb.Controller([x, *c.tasks[1:]], scheme=c.scheme, speed_limit=c.speed_limit)` \
    to replace task 0 by x (the tasks' state, such as hysteresis, starts afresh)";

/// The tasks of a controller or a scenario in priority order (highest
/// first): a read-only sequence of `nsb.Goal`, `nsb.Obstacle` and
/// `nsb.WallFollow`, taken when it was read. It indexes, slices, iterates
/// and compares equal to a list or tuple of the same tasks; item
/// assignment and deletion raise `TypeError`, naming what works.
#[pyclass(name = "Tasks", module = "nsb", frozen, sequence)]
pub struct PyTasks {
    items: Py<PyTuple>,
}

impl PyTasks {
    /// A snapshot of `items`.
    pub fn new(py: Python<'_>, items: Vec<Py<PyAny>>) -> PyResult<Self> {
        Ok(Self {
            items: PyTuple::new(py, items)?.unbind(),
        })
    }
}

#[pymethods]
impl PyTasks {
    fn __len__(&self, py: Python<'_>) -> usize {
        self.items.bind(py).len()
    }

    /// A task (an int index) or a tuple of them (a slice).
    fn __getitem__<'py>(
        &self,
        py: Python<'py>,
        index: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.items.bind(py).as_any().get_item(index)
    }

    fn __setitem__(&self, _index: &Bound<'_, PyAny>, _value: &Bound<'_, PyAny>) -> PyResult<()> {
        Err(PyTypeError::new_err(HOW))
    }

    fn __delitem__(&self, _index: &Bound<'_, PyAny>) -> PyResult<()> {
        Err(PyTypeError::new_err(HOW))
    }

    fn __iter__<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        Ok(self.items.bind(py).as_any().try_iter()?.into_any())
    }

    fn __contains__(&self, py: Python<'_>, x: &Bound<'_, PyAny>) -> PyResult<bool> {
        self.items.bind(py).contains(x)
    }

    /// Equal to another `Tasks`, a list or a tuple of the same tasks in order.
    fn __eq__(&self, py: Python<'_>, other: &Bound<'_, PyAny>) -> PyResult<bool> {
        let mine = self.items.bind(py);
        if let Ok(t) = other.cast::<PyTasks>() {
            return mine.as_any().eq(t.get().items.bind(py));
        }
        if other.cast::<PyList>().is_ok() || other.cast::<PyTuple>().is_ok() {
            let theirs = PyTuple::new(py, other.try_iter()?.collect::<PyResult<Vec<_>>>()?)?;
            return mine.as_any().eq(theirs);
        }
        Ok(false)
    }

    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        let list = PyList::new(py, self.items.bind(py).iter())?;
        Ok(format!("Tasks({})", list.repr()?))
    }
}
