"""The forms a position may take: every one is read as NumPy reads it.

Lists and tuples of numbers and 1-D arrays of two reals are read without
making an array first (a fast path); the rest go through NumPy. Either way the
position must be the float64 values NumPy's own conversion gives.
"""

from __future__ import annotations

import array
import collections
import fractions

import numpy as np
import pytest

import nsb
from conftest import paper_controller

# Inside the detection zone, where the command depends on every bit of the position.
X, Y = 13.25, -1.5
Point = collections.namedtuple("Point", "x y")


class Sequence(list):
    pass


FORMS = [
    [X, Y],
    (X, Y),
    [13, -1],
    (13, -1),
    [np.float64(X), Y],
    [np.float32(X), np.float32(Y)],
    [np.int64(13), np.int8(-1)],
    [np.uint64(13), 2],
    [True, 2],
    Point(X, Y),
    Sequence([X, Y]),
    np.array([X, Y]),
    np.array([X, Y], dtype=np.float32),
    np.array([X, Y], dtype=np.float16),
    np.array([X, Y], dtype=">f8"),
    np.array([13, -1], dtype=">i4"),
    np.array([X, 9.0, Y])[::2],
    np.array([Y, X])[::-1],
    np.array([[X, Y]])[0],
    array.array("d", [X, Y]),
    memoryview(array.array("d", [X, Y])),
    [fractions.Fraction(53, 4), -1.5],
    range(13, -2, -14),
]
INT_DTYPES = ["i1", "i2", "i4", "i8", "u1", "u2", "u4", "u8"]


def expected(p) -> np.ndarray:
    """The command for NumPy's own conversion of `p` to float64."""
    return paper_controller().step(np.asarray(p, dtype=np.float64))


@pytest.mark.parametrize("p", FORMS, ids=lambda p: f"{type(p).__name__}-{p!r}"[:60])
def test_every_form_gives_numpys_float64_values(p):
    c = paper_controller()
    assert np.array_equal(c.step(p), expected(p))
    assert np.array_equal(c.step_detailed(p).command, expected(p))


@pytest.mark.parametrize("dtype", INT_DTYPES)
def test_integer_arrays_of_every_width(dtype):
    p = np.array([13, 2], dtype=dtype)
    assert np.array_equal(paper_controller().step(p), expected(p))


def refusal(p) -> str:
    with pytest.raises(nsb.NsbError) as e:
        paper_controller().step(p)
    return str(e.value)


@pytest.mark.parametrize(
    "p",
    [
        [2**53 + 1, -1],  # rounds to 2**53, as float() does
        (-(2**70) - 1, 3),  # beyond int64
        np.array([2**63 - 1, 3], dtype=np.int64),
        np.array([2**64 - 1, 3], dtype=np.uint64),
    ],
    ids=["2**53+1", "-(2**70)-1", "int64 max", "uint64 max"],
)
def test_large_integers_round_as_numpy_casts_them(p):
    # Beyond the core's range, so refused; the message shows the values read.
    assert refusal(p) == refusal(np.asarray(p, dtype=np.float64))
    assert refusal([2**53 + 1, -1]).startswith("p: [9.007199254740992e15, -1] is out of range")


def test_a_list_reads_its_items_when_stepped():
    c = paper_controller()
    p = [X, Y]
    first = c.step(p)
    p[0] = 30.0
    assert not np.array_equal(c.step(p), first)
    assert np.array_equal(c.step(p), expected([30.0, Y]))
