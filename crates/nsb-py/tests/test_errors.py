"""Bad input raises ValueError (nsb.NsbError) or TypeError with a message that
names the argument and the problem; never PanicException, never NaN out."""

from __future__ import annotations

import math

import numpy as np
import pytest

import nsb
from conftest import PAPER_TOML, paper_controller


@pytest.mark.parametrize(
    ("p", "message"),
    [
        ([1.0, 2.0, 3.0], r"^p: expected shape \(2,\) or \(2, 1\), got shape \(3,\)$"),
        ([[1.0, 2.0]], r"^p: expected shape \(2,\) or \(2, 1\), got shape \(1, 2\)$"),
        (np.float64(1.0), r"^p: expected shape \(2,\) or \(2, 1\), got shape \(\)$"),
        ([np.nan, 0.0], r"^p: must be finite, got \[NaN, 0\]; allowed range: \[-1e9, 1e9\]$"),
        ([0.0, np.inf], r"^p: must be finite, got \[0, inf\]; allowed range: \[-1e9, 1e9\]$"),
        ((2e9, 0.0), r"^p: \[2000000000, 0\] is out of range; allowed range: \[-1e9, 1e9\]$"),
        (np.array([0.0, -1e300]), r"^p: \[0, -1e300\] is out of range; allowed range: \[-1e9, 1e9\]$"),
    ],
)
def test_step_refuses_bad_positions(p, message):
    c = paper_controller()
    with pytest.raises(nsb.NsbError, match=message):
        c.step(p)
    with pytest.raises(ValueError, match=message):
        c.step_detailed(p)
    assert np.array_equal(c.last_command, [0.0, 0.0])  # nothing was stepped


@pytest.mark.parametrize(
    "p",
    [
        "ab", None, {"x": 1}, np.array([1 + 1j, 2]), np.array(["a", "b"]), np.array([True, False]),
        # Lists and tuples NumPy refuses are refused as before they were read directly.
        [1 + 1j, 2.0], (1.0, "x"), [np.array([1.0]), 2.0], [1.0, [2.0]],
    ],
)
def test_step_refuses_wrong_types(p):
    with pytest.raises(TypeError, match=r"^p: expected an array-like of 2 numbers, got "):
        paper_controller().step(p)


@pytest.mark.parametrize(
    ("points", "error", "message"),
    [
        (np.zeros(4), nsb.NsbError, r"^points: expected shape \(N, 2\), got shape \(4,\)$"),
        (np.zeros((3, 3)), nsb.NsbError, r"^points: expected shape \(N, 2\), got shape \(3, 3\)$"),
        (np.zeros((2, 2, 2)), nsb.NsbError, r"^points: expected shape \(N, 2\), got shape \(2, 2, 2\)$"),
        ([[0, 0], [1, np.nan]], nsb.NsbError, r"^points\[1\]: must be finite, got \[1, NaN\]; allowed range: \[-1e9, 1e9\]$"),
        (np.array([[0, 0], [0, 0], [-2e9, 1]]), nsb.NsbError, r"^points\[2\]: \[-2000000000, 1\] is out of range; allowed range: \[-1e9, 1e9\]$"),
        ("xy", TypeError, r"^points: expected an array-like of shape \(N, 2\), got str$"),
        ([[0, 0], [1]], TypeError, r"^points: expected an array-like of shape \(N, 2\), got list$"),
        (np.zeros((2, 2), dtype=complex), TypeError, r"^points: expected an array-like of shape \(N, 2\), got an array of dtype complex128$"),
    ],
)
def test_step_many_refuses_bad_batches(points, error, message):
    with pytest.raises(error, match=message):
        paper_controller().step_many(points)


def test_step_many_takes_points_by_keyword_too():
    c = paper_controller()
    grid = np.array([[0.0, 0.0], [13.0, -1.0]])
    assert np.array_equal(c.step_many(points=grid), c.step_many(grid))
    with pytest.raises(TypeError):
        c.step_many(P=grid)  # type: ignore[call-arg]


@pytest.mark.parametrize("rows", [10**13, 10**17])
def test_step_many_whose_result_cannot_be_allocated_raises_memory_error(rows):
    # A broadcast view costs 16 bytes however many rows it has; its result
    # would need 16 bytes per row: 160 TB and 1.6 EB, more than any address
    # space (so the outcome does not depend on the machine or its overcommit).
    huge = np.broadcast_to(np.zeros(2), (rows, 2))
    c = paper_controller()
    with pytest.raises(MemoryError, match=rf"^points: cannot allocate the result, {rows} rows of 2 floats \({16 * rows} bytes\)$"):
        c.step_many(huge)
    # The interpreter and the controller carry on.
    assert c.step_many(huge[:3]).shape == (3, 2)


def test_unknown_scheme_everywhere(paper):
    msg = r'^scheme: unknown scheme "fast": expected one of "lcs", "msc", "nsb", "nsb-strict"$'
    with pytest.raises(nsb.NsbError, match=msg):
        nsb.Controller([], scheme="fast")
    with pytest.raises(nsb.NsbError, match=msg):
        nsb.simulate(paper, "fast")
    with pytest.raises(nsb.NsbError, match=msg):
        nsb.Controller.from_scenario(paper, "fast")
    c = paper_controller()
    with pytest.raises(nsb.NsbError, match=msg):
        c.scheme = "fast"
    assert c.scheme == "nsb"
    with pytest.raises(TypeError):
        nsb.Controller([], scheme=3)  # type: ignore[arg-type]


# The core's own messages for every parameter are in test_constructor_errors.py.
@pytest.mark.parametrize(
    ("make", "message"),
    [
        (lambda: nsb.Obstacle((0, np.inf), 1, 2), r"^Obstacle: centre: must be finite, got \[0, inf\]; allowed range: \[-1e9, 1e9\]$"),
        (lambda: nsb.Goal([1, 2, 3]), r"^Goal: target: expected shape \(2,\) or \(2, 1\), got shape \(3,\)$"),
        (lambda: nsb.Controller([nsb.Goal((0, 0))] * 65), r"^tasks: a controller holds at most 64 tasks$"),
    ],
)
def test_bad_parameters(make, message):
    with pytest.raises(nsb.NsbError, match=message):
        make()


def test_wrong_task_types():
    with pytest.raises(TypeError, match=r"^tasks\[1\]: expected nsb.Goal, nsb.Obstacle or nsb.WallFollow, got dict$"):
        nsb.Controller([nsb.Goal((0, 0)), {"kind": "goal"}])
    with pytest.raises(TypeError, match=r"^tasks: expected a sequence of nsb.Goal, nsb.Obstacle and nsb.WallFollow, got int$"):
        nsb.Controller(3)  # type: ignore[arg-type]
    with pytest.raises(TypeError):
        nsb.Obstacle((0, 0), "8", 10)  # type: ignore[arg-type]


MINIMAL = """[scenario]
schemes = ["nsb"]
[robot]
start = [0.0, 0.0]
[simulation]
dt = 0.05
[[tasks]]
kind = "obstacle"
centre = [20.0, -5.0]
d = 8.0
thr = 10.0
[[tasks]]
kind = "goal"
position = [40.0, -3.0]
"""

BAD_TOML = [
    # (replace this, by that, expected message)
    ("dt = 0.05", "dt = -1.0", r"^bad\.toml:6:6: simulation\.dt: "),
    ("[robot]", "[robot", r"^bad\.toml:3:\d+: "),
    ("thr = 10.0", "thr = 5.0", r"^bad\.toml:11:7: tasks\[0\]\.thr: "),
    ('["nsb"]', '["nsb", "fast"]', r"^bad\.toml:2:\d+: scenario\.schemes"),
    ("d = 8.0", 'd = "8"', r"^bad\.toml:10:5: tasks\[0\]\.d: "),
]


def test_the_minimal_scenario_is_valid():
    assert nsb.Scenario.from_str(MINIMAL).schemes == ["nsb"]


@pytest.mark.parametrize(("old", "new", "message"), BAD_TOML)
def test_bad_scenarios_raise_scenario_error_with_file_line_column(old, new, message, tmp_path):
    assert MINIMAL.count(old) == 1
    text = MINIMAL.replace(old, new)
    with pytest.raises(nsb.ScenarioError, match=message):
        nsb.Scenario.from_str(text, origin="bad.toml")
    path = tmp_path / "bad.toml"
    path.write_text(text)
    with pytest.raises(ValueError, match=str(path).replace(".", r"\.") + r":\d+:\d+: "):
        nsb.Scenario.from_toml(path)


def test_missing_file_is_file_not_found(tmp_path):
    missing = tmp_path / "nope.toml"
    with pytest.raises(FileNotFoundError) as e:
        nsb.Scenario.from_toml(missing)
    assert e.value.filename == str(missing)
    with pytest.raises(TypeError):
        nsb.Scenario.from_toml(42)  # type: ignore[arg-type]


def test_scenario_accepts_str_and_pathlike():
    a = nsb.Scenario.from_toml(str(PAPER_TOML))
    b = nsb.Scenario.from_toml(PAPER_TOML)
    c = nsb.Scenario.from_str(PAPER_TOML.read_text())
    assert a.name == b.name == c.name == "paper"
    assert c.origin == "<string>"


def test_simulate_refuses_a_non_scenario():
    with pytest.raises(TypeError):
        nsb.simulate("scenarios/paper.toml")  # type: ignore[arg-type]


# Numbers too large for a float: Python refuses float(10**400) with
# OverflowError; nsb refuses them as it refuses inf, with the NsbError of the
# parameter.

HUGE = [10**400, -(10**400), 2**1024]


def obstacle(**options):
    return nsb.Obstacle((0, 0), 1, 2, **options)


TRIANGLE = [(0, 0), (1, 0), (0, 1)]

# (what takes the number, how it names the parameter in its message)
FLOAT_PARAMETERS = [
    (lambda v: nsb.Goal((0, 0), v), "Goal: `gain`"),
    (lambda v: nsb.Goal((0, 0), max_speed=v), "Goal: `max_speed`"),
    (lambda v: nsb.Goal((0, 0), weight=v), "Goal: `weight`"),
    (lambda v: nsb.Goal((0, 0), dead_band=v), "Goal: `dead_band`"),
    (lambda v: nsb.Obstacle((0, 0), v, 2), "Obstacle: `d`"),
    (lambda v: nsb.Obstacle((0, 0), 1, v), "Obstacle: `thr`"),
    (lambda v: obstacle(radius=v), "Obstacle: `radius`"),
    (lambda v: obstacle(gain=v), "Obstacle: `gain`"),
    (lambda v: obstacle(activation="smooth", band=v), "Obstacle: `band`"),
    (lambda v: obstacle(weight=v), "Obstacle: `weight`"),
    (lambda v: obstacle(dead_band=v), "Obstacle: `dead_band`"),
    (lambda v: obstacle(escape={"tangential": v}), 'Obstacle: escape["tangential"]: `tangential`'),
    (lambda v: nsb.Obstacle.segment((0, 0), (1, 0), v, 2), "Obstacle: `d`"),
    (lambda v: nsb.Obstacle.segment((0, 0), (1, 0), 1, v), "Obstacle: `thr`"),
    (lambda v: nsb.Obstacle.segment((0, 0), (1, 0), 1, 2, gain=v), "Obstacle: `gain`"),
    (lambda v: nsb.Obstacle.segment((0, 0), (1, 0), 1, 2, weight=v), "Obstacle: `weight`"),
    (lambda v: nsb.Obstacle.polygon(TRIANGLE, v, 2), "Obstacle: `d`"),
    (lambda v: nsb.Obstacle.polygon(TRIANGLE, 1, v), "Obstacle: `thr`"),
    (lambda v: nsb.Obstacle.polygon(TRIANGLE, 1, 2, activation="hysteresis", band=v), "Obstacle: `band`"),
    (lambda v: nsb.Obstacle.polygon(TRIANGLE, 1, 2, dead_band=v), "Obstacle: `dead_band`"),
    (lambda v: nsb.WallFollow(obstacle(), v), "WallFollow: `speed`"),
    (lambda v: nsb.WallFollow(obstacle(), 1, engage=v), "WallFollow: `engage`"),
    (lambda v: nsb.WallFollow(obstacle(), 1, cone=v), "WallFollow: `cone`"),
    (lambda v: nsb.WallFollow(obstacle(), 1, weight=v), "WallFollow: `weight`"),
    (lambda v: nsb.WallFollow(obstacle(), 1, dead_band=v), "WallFollow: `dead_band`"),
    (lambda v: nsb.Controller([], speed_limit=v), "Controller: `speed_limit`"),
    (lambda v: obstacle().outline(v), "Obstacle.outline: offset"),
    (lambda v: nsb.Controller([]).advance(v), "dt"),
]

def message(make, value) -> str:
    with pytest.raises(nsb.NsbError) as e:
        make(value)
    return str(e.value)


@pytest.mark.parametrize(("make", "name"), FLOAT_PARAMETERS, ids=[n for _, n in FLOAT_PARAMETERS])
def test_a_number_too_large_for_a_float_is_refused_as_infinity_is(make, name):
    for huge in HUGE:
        infinity = math.inf if huge > 0 else -math.inf
        assert message(make, huge) == message(make, infinity), huge
    assert "finite" in message(make, math.inf) or "must be in" in message(make, math.inf)


@pytest.mark.parametrize(("make", "name"), FLOAT_PARAMETERS, ids=[n for _, n in FLOAT_PARAMETERS])
def test_a_non_finite_number_names_its_parameter(make, name):
    for value in (math.inf, -math.inf, math.nan, 10**400):
        assert message(make, value).startswith(name), value


@pytest.mark.parametrize(
    ("make", "text"),
    [
        (lambda: paper_controller().step([10**400, 0]), r"^p: must be finite, got \[inf, 0\]; allowed range: \[-1e9, 1e9\]$"),
        (lambda: paper_controller().step((0.0, -(10**400))), r"^p: must be finite, got \[0, -inf\]; allowed range: \[-1e9, 1e9\]$"),
        (lambda: paper_controller().step_detailed([10**400, 0]), r"^p: must be finite, got \[inf, 0\]; allowed range: \[-1e9, 1e9\]$"),
        (lambda: paper_controller().step([10**400, 0, 0]), r"^p: must be finite, got a number too large for a float; allowed range: \[-1e9, 1e9\]$"),
        (lambda: paper_controller().step_many([[0, 0], [10**400, 0]]), r"^points: must be finite, got a number too large for a float; allowed range: \[-1e9, 1e9\]$"),
        (lambda: nsb.Goal((10**400, 0)), r"^Goal: target: must be finite, got \[inf, 0\]; allowed range: \[-1e9, 1e9\]$"),
        (lambda: nsb.Goal((0, 0), velocity=(0, 10**400)), r"^Goal: velocity: must be finite, got \[0, inf\]; allowed range: \[-1e9, 1e9\]$"),
        (lambda: nsb.Obstacle((0, 10**400), 1, 2), r"^Obstacle: centre: must be finite, got \[0, inf\]; allowed range: \[-1e9, 1e9\]$"),
        (lambda: obstacle(velocity=[10**400, 1]), r"^Obstacle: velocity: must be finite, got \[inf, 1\]; allowed range: \[-1e9, 1e9\]$"),
        (lambda: nsb.Obstacle.segment((0, 0), (10**400, 0), 1, 2), r"^Obstacle.segment: b: must be finite, got \[inf, 0\]; allowed range: \[-1e9, 1e9\]$"),
        (lambda: nsb.Obstacle.polygon([(0, 0), (10**400, 0), (0, 1)], 1, 2), r"^Obstacle.polygon: vertices: must be finite, got a number too large for a float; allowed range: \[-1e9, 1e9\]$"),
    ],
)
def test_positions_too_large_for_a_float_are_refused(make, text):
    with pytest.raises(nsb.NsbError, match=text):
        make()
