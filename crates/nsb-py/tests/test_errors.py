"""Bad input raises ValueError (nsb.NsbError) or TypeError with a message that
names the argument and the problem; never PanicException, never NaN out."""

from __future__ import annotations

import numpy as np
import pytest

import nsb
from conftest import PAPER_TOML, paper_controller


@pytest.mark.parametrize(
    ("p", "message"),
    [
        ([1.0, 2.0, 3.0], r"^p: expected shape \(2,\), got shape \(3,\)$"),
        ([[1.0, 2.0]], r"^p: expected shape \(2,\), got shape \(1, 2\)$"),
        (np.float64(1.0), r"^p: expected shape \(2,\), got shape \(\)$"),
        ([np.nan, 0.0], r"^p: must be finite, got \[NaN, 0\]$"),
        ([0.0, np.inf], r"^p: must be finite, got \[0, inf\]$"),
    ],
)
def test_step_refuses_bad_positions(p, message):
    c = paper_controller()
    with pytest.raises(nsb.NsbError, match=message):
        c.step(p)
    with pytest.raises(ValueError, match=message):
        c.step_detailed(p)
    assert np.array_equal(c.last_command, [0.0, 0.0])  # nothing was stepped


@pytest.mark.parametrize("p", ["ab", None, {"x": 1}, np.array([1 + 1j, 2]), np.array(["a", "b"])])
def test_step_refuses_wrong_types(p):
    with pytest.raises(TypeError, match=r"^p: expected an array-like of 2 numbers, got "):
        paper_controller().step(p)


@pytest.mark.parametrize(
    ("P", "error", "message"),
    [
        (np.zeros(4), nsb.NsbError, r"^P: expected shape \(N, 2\), got shape \(4,\)$"),
        (np.zeros((3, 3)), nsb.NsbError, r"^P: expected shape \(N, 2\), got shape \(3, 3\)$"),
        (np.zeros((2, 2, 2)), nsb.NsbError, r"^P: expected shape \(N, 2\), got shape \(2, 2, 2\)$"),
        ([[0, 0], [1, np.nan]], nsb.NsbError, r"^P\[1\]: must be finite, got \[1, NaN\]$"),
        ("xy", TypeError, r"^P: expected an array-like of shape \(N, 2\), got str$"),
        ([[0, 0], [1]], TypeError, r"^P: expected an array-like of shape \(N, 2\), got list$"),
    ],
)
def test_step_many_refuses_bad_batches(P, error, message):
    with pytest.raises(error, match=message):
        paper_controller().step_many(P)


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


@pytest.mark.parametrize(
    ("make", "message"),
    [
        (lambda: nsb.Obstacle((0, 0), 8, 5), r"^Obstacle: `thr` \(5\) must be greater than `d` \(8\)"),
        (lambda: nsb.Obstacle((0, 0), -1, 5), r"^Obstacle: `d` must be greater than zero$"),
        (lambda: nsb.Obstacle((0, 0), 1, 2, radius=-1), r"^Obstacle: `radius` must not be negative$"),
        (lambda: nsb.Obstacle((0, 0), 1, 2, gain=np.nan), r"^Obstacle: `gain` must be a finite number$"),
        (lambda: nsb.Obstacle((0, 0), 1, 2, activation="hysteresis"), r'^Obstacle: activation "hysteresis" needs a `band`'),
        (lambda: nsb.Obstacle((0, 0), 1, 2, band=0.5), r'^Obstacle: activation "geometric" takes no `band`'),
        (lambda: nsb.Obstacle((0, 0), 1, 2, activation="smooth", band=0), r"^Obstacle: `band` must be greater than zero$"),
        (lambda: nsb.Obstacle((0, 0), 1, 2, activation="sometimes"), r'^Obstacle: unknown activation rule "sometimes": expected one of "always"'),
        (lambda: nsb.Obstacle((0, 0), 1, 2, reference="next"), r'^Obstacle: unknown reference "next"'),
        (lambda: nsb.Obstacle((0, np.inf), 1, 2), r"^Obstacle: centre: must be finite, got \[0, inf\]$"),
        (lambda: nsb.Goal((0, 0), 0), r"^Goal: `gain` must be greater than zero$"),
        (lambda: nsb.Goal((0, 0), max_speed=-5), r"^Goal: `speed_limit` must be greater than zero$"),
        (lambda: nsb.Goal((0, 0), weight=-1), r"^Goal: `weight` must not be negative$"),
        (lambda: nsb.Goal((0, 0), dead_band=-1), r"^Goal: `dead_band` must not be negative$"),
        (lambda: nsb.Goal([1, 2, 3]), r"^Goal: target: expected shape \(2,\), got shape \(3,\)$"),
        (lambda: nsb.Controller([], speed_limit=0), r"^Controller: `speed_limit` must be greater than zero$"),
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
