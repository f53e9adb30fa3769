"""The pieces of ``nsb.irsim`` on their own: the YAML parameters, the diff
command's limits, the omni frame, point obstacles from a lidar scan, and
`nsb.Swarm.command` (the simulator owns the states)."""

from __future__ import annotations

import math
from types import SimpleNamespace
from typing import Any

import numpy as np
import pytest

import nsb
from nsb.irsim import Config, scan_points
from nsb.irsim._driver import diff_action, omni_action


def limited(lo: list[float], hi: list[float], theta: float = 0.0) -> Any:
    return SimpleNamespace(
        get_vel_range=lambda: (np.c_[lo], np.c_[hi]),
        state=np.c_[[0.0, 0.0, theta]],
    )


def test_yaml_parameters_are_read_and_checked() -> None:
    c = Config.from_yaml(
        {"name": "nsb", "scheme": "lcs", "clearance": 0.4, "neighbours": 6, "rule": "geometric"}
    )
    assert (c.scheme, c.clearance, c.neighbours, c.rule) == ("lcs", 0.4, 6, "geometric")
    kw = c.swarm_options()
    assert kw["scheme"] == "lcs" and kw["activation"] == "geometric" and kw["clearance"] == 0.4
    assert "detection" not in kw  # left to the engine's default
    # Given V and Δt, the simulator's wider margin: d + 6 V Δt.
    assert c.swarm_options(2.0, 0.1)["detection"] == pytest.approx(0.4 + 6 * 2.0 * 0.1)
    assert Config.from_yaml({}).swarm_options(1.0, 0.1)["detection"] == pytest.approx(0.3 + 0.6)
    assert Config.from_yaml({"detection": 2.0}).swarm_options(1.0, 0.1)["detection"] == 2.0
    for bad, message in [
        ({"clearence": 0.3}, r"behavior\.clearence: unknown parameter"),
        ({"scheme": "apf"}, r"behavior\.scheme: 'apf' is not one of"),
        ({"clearance": -1}, r"behavior\.clearance: must be > 0, got -1"),
        ({"detection": "far"}, r"behavior\.detection: expected a number"),
        ({"gain": float("nan")}, r"behavior\.gain: must be finite"),
        ({"neighbours": 2.5}, r"behavior\.neighbours: expected a whole number"),
        ({"sensing": "sonar"}, r"behavior\.sensing: 'sonar' is not one of"),
        ({"reciprocal": "yes"}, r"behavior\.reciprocal: expected true or false"),
    ]:
        with pytest.raises(ValueError, match=message):
            Config.from_yaml({"name": "nsb", **bad})


def test_a_value_the_engine_refuses_names_the_swarm_argument() -> None:
    c = Config.from_yaml({"gain": 50.0})
    with pytest.raises(nsb.NsbError, match="gain"):
        nsb.Swarm([[0, 0]], [[1, 0]], radius=0.2, max_speed=1.0, dt=0.1, **c.swarm_options())


def test_diff_commands_are_clipped_at_each_limit_apart() -> None:
    # A sideways command: the turn rate saturates, the forward speed stays.
    robot = limited([-1.0, -3.0], [1.0, 3.0])
    assert diff_action(robot, 0.6, 16.0).ravel().tolist() == [0.6, 3.0]
    assert diff_action(robot, -2.0, -0.5).ravel().tolist() == [-1.0, -0.5]
    # Scaling both by one factor would have left 0.6 · 3/16 ≈ 0.11 forward.


def test_omni_commands_are_rotated_into_the_body_frame() -> None:
    facing_up = limited([-1.0, -1.0], [1.0, 1.0], theta=math.pi / 2)
    body = omni_action(facing_up, 0.8, 0.0).ravel()
    assert body == pytest.approx([0.0, -0.8], abs=1e-12)


def lidar(ranges: list[float], angle_range: float = 2 * math.pi, range_max: float = 5.0) -> Any:
    n = len(ranges)
    inc = angle_range / n if angle_range >= 2 * math.pi else angle_range / (n - 1)
    scan = {
        "ranges": np.array(ranges, dtype=float),
        "angle_min": -angle_range / 2,
        "angle_increment": inc,
        "range_max": range_max,
        "valid": np.ones(n, bool),
    }
    return SimpleNamespace(get_scan=lambda: scan, state=np.c_[[0.0, 0.0, 0.0]])


def test_a_wall_is_one_point_at_its_nearest_return() -> None:
    # 180 beams over ±90°, a wall x = 2 in front: one cluster, nearest at (2, 0).
    angles = np.linspace(-math.pi / 2, math.pi / 2, 181)[1:-1]
    ranges = [min(2.0 / math.cos(a), 5.0) for a in angles]
    points = scan_points(lidar(ranges, angle_range=math.pi * 179 / 180), 8, 0.4)
    assert len(points) == 1
    assert points[0] == pytest.approx([2.0, 0.0], abs=0.02)


def test_a_corner_and_two_robots_are_separate_points_nearest_first() -> None:
    n = 360
    a = -math.pi + 2 * math.pi * np.arange(n) / n
    ranges = np.full(n, 5.0)  # max range: no return
    # A corner of walls x = 3, y = 3 (beams between 0° and 90°), contiguous.
    corner = (a > 0) & (a < math.pi / 2)
    ranges[corner] = np.minimum(3 / np.abs(np.cos(a[corner])), 3 / np.abs(np.sin(a[corner])))
    ranges[corner] = np.minimum(ranges[corner], 4.9)
    # Two robots behind, at 180° ± 20°, 1 and 1.5 away.
    for centre, r in [(math.pi - 0.35, 1.0), (-math.pi + 0.35, 1.5)]:
        hit = np.abs(np.angle(np.exp(1j * (a - centre)))) < 0.1
        ranges[hit] = r
    points = scan_points(lidar(list(ranges)), 8, 0.4)
    assert len(points) == 3
    assert np.hypot(*points[0]) == pytest.approx(1.0)
    assert np.hypot(*points[1]) == pytest.approx(1.5)
    assert np.hypot(*points[2]) == pytest.approx(3.0, abs=0.05)
    # At most K, the nearest.
    assert len(scan_points(lidar(list(ranges)), 2, 0.4)) == 2


def test_max_range_nan_and_inf_returns_are_no_obstacles() -> None:
    ranges = [5.0, float("nan"), float("inf"), 5.0, 1.0, 5.0, -float("inf"), 5.0]
    points = scan_points(lidar(ranges), 8, 0.4)
    assert len(points) == 1
    assert np.hypot(*points[0]) == pytest.approx(1.0)
    assert scan_points(lidar([5.0] * 8), 8, 0.4) == []


def test_swarm_command_takes_the_hosts_states_and_keeps_task_state() -> None:
    s = nsb.Swarm([[0, 0], [4, 0]], [[4, 0], [0, 0]], radius=0.2, max_speed=1.0, dt=0.1)
    free = s.command([[0, 0], [4, 0]])
    assert free.shape == (2, 2) and free[0, 0] > 0.5 and free[1, 0] < -0.5
    near = s.command([[1.6, 0.0], [2.4, 0.0]], velocities=[[1.0, 0.0], [-1.0, 0.0]])
    assert near[0, 0] < free[0, 0]
    still = s.command([[1.6, 0.0], [2.4, 0.0]], active=[True, False])
    assert still[1].tolist() == [0.0, 0.0]
    assert s.steps == 3


def test_swarm_command_errors_name_the_argument() -> None:
    u = nsb.Swarm(
        [[0, 0]], [[4, 0]], radius=0.2, max_speed=1.0, dt=0.1,
        model="unicycle", look_ahead=0.05, wheel_base=0.3,
    )
    with pytest.raises(nsb.NsbError, match="headings"):
        u.command([[0, 0]])
    with pytest.raises(nsb.NsbError, match=r"positions"):
        u.command([[0, 0], [1, 1]], headings=[0.0, 0.0])
    with pytest.raises(nsb.NsbError, match=r"headings\[0\]|headings"):
        u.command([[0, 0]], headings=[float("nan")])
    v, w = u.command([[0, 0]], headings=[math.pi / 2])[0]
    assert abs(w) > 1.0  # the goal is to its right: it turns
    with pytest.raises(nsb.NsbError, match="obstacle"):
        u.move_obstacle(0, nsb.Obstacle((1, 1), 1.0, 2.0))
