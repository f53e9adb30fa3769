"""A goal ranked above other tasks is valid but hides them under NSB: Python
says so with a UserWarning (and never for the shipped scenarios)."""

from __future__ import annotations

import warnings

import pytest

import nsb
from conftest import SINGLE_ROBOT

UPSIDE_DOWN = """
[robot]
start = [0.0, 0.0]

[[tasks]]
kind = "goal"
position = [40.0, -3.0]

[[tasks]]
kind = "obstacle"
centre = [20.0, -5.0]
d = 8.0
thr = 10.0
"""


def test_a_controller_with_a_goal_above_an_obstacle_warns():
    goal, obstacle = nsb.Goal((40, -3)), nsb.Obstacle((20, -5), 8, 10)
    with pytest.warns(UserWarning, match=r"tasks\[0\] has full rank .* the 1 task below it is ignored"):
        nsb.Controller([goal, obstacle])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        nsb.Controller([obstacle, goal])  # the right order: no warning


def test_a_scenario_with_a_goal_above_an_obstacle_warns():
    with pytest.warns(UserWarning, match=r"^w\.toml:6:8: tasks\[0\]: task `goal` has full rank"):
        nsb.Scenario.from_str(UPSIDE_DOWN, "w.toml")


def test_shipped_scenarios_do_not_warn():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        for path in SINGLE_ROBOT:
            nsb.Scenario.from_toml(path)
