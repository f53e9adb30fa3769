"""Shapes as users draw them: concave polygons, polylines, long outlines,
an inflation radius, the array layouts NumPy and IR-SIM hand over, and
obstacles from a range scan. Expected values are worked out by hand."""

from __future__ import annotations

import math

import numpy as np
import pytest

import nsb

L = [(0, 0), (2, 0), (2, 1), (1, 1), (1, 2), (0, 2)]
U = [(0, 0), (3, 0), (3, 3), (2, 3), (2, 1), (1, 1), (1, 3), (0, 3)]


def sigma(obstacle: nsb.Obstacle, p) -> float:
    c = nsb.Controller([obstacle, nsb.Goal((50, 50))])
    return c.step_detailed(p).tasks[0].sigma


def test_a_concave_l_is_measured_to_its_nearest_edge():
    o = nsb.Obstacle.polygon(L, 0.1, 0.5)
    assert o.shape == "polygon"
    assert sigma(o, (1.5, 1.3)) == pytest.approx(0.3)  # in the crook, above the foot
    assert sigma(o, (0.9, 0.9)) == pytest.approx(-math.sqrt(0.02))  # inside, off the reflex corner


def test_a_robot_in_a_u_notch_is_pushed_away_from_the_nearer_arm():
    o = nsb.Obstacle.polygon(U, 0.5, 1.0, gain=1.0)
    c = nsb.Controller([o, nsb.Goal((-5.0, 2.0))])  # the goal lies through the left arm
    step = c.step_detailed((1.2, 2.0))
    assert step.tasks[0].sigma == pytest.approx(0.2)
    assert step.tasks[0].activation == 1.0
    # The nearer arm is the left one (x = 1): the command points away from it.
    assert step.command[0] > 0


def test_polylines_have_no_inside():
    wall = nsb.Obstacle.polyline([(1, 3), (1, 1), (2, 1), (2, 3)], 0.1, 0.5)
    assert wall.shape == "polyline"
    assert np.array_equal(wall.vertices, [[1, 3], [1, 1], [2, 1], [2, 3]])
    assert sigma(wall, (1.5, 2.0)) == pytest.approx(0.5)  # between the arms: outside
    assert sigma(wall, (1.5, 0.5)) == pytest.approx(0.5)
    assert "Obstacle.polyline([(1, 3)" in repr(wall).replace(".0", "")


def test_radius_inflates_every_shape():
    r = 0.25
    shapes = [
        (nsb.Obstacle.segment((0, -1), (0, 1), 0.1, 0.5), nsb.Obstacle.segment((0, -1), (0, 1), 0.1, 0.5, radius=r)),
        (nsb.Obstacle.polygon(L, 0.1, 0.5), nsb.Obstacle.polygon(L, 0.1, 0.5, radius=r)),
        (nsb.Obstacle.polyline(L, 0.1, 0.5), nsb.Obstacle.polyline(L, 0.1, 0.5, radius=r)),
    ]
    for plain, fat in shapes:
        assert fat.radius == r
        assert sigma(fat, (5.0, 0.5)) == pytest.approx(sigma(plain, (5.0, 0.5)) - r)
    with pytest.raises(nsb.NsbError, match="radius"):
        nsb.Obstacle.polygon(L, 0.1, 0.5, radius=-1.0)


def circle(n: int, r: float = 1.0) -> np.ndarray:
    a = np.arange(n) * 2 * np.pi / n
    return np.stack([r * np.cos(a), r * np.sin(a)], axis=1)


def test_a_64_point_circle_outline_fits_and_65_do_not():
    o = nsb.Obstacle.polygon(circle(64), 0.1, 0.5)
    assert len(o.vertices) == 64
    assert sigma(o, (3.0, 0.0)) == pytest.approx(2.0)
    with pytest.raises(ValueError, match="a polygon holds at most 64 vertices, got 65$"):
        nsb.Obstacle.polygon(circle(65), 0.1, 0.5)


def test_vertices_by_rows_or_by_columns_as_irsim_gives_them():
    rows = np.array(L, dtype=float)
    by_rows = nsb.Obstacle.polygon(rows, 0.1, 0.5)
    by_columns = nsb.Obstacle.polygon(rows.T, 0.1, 0.5)
    assert np.array_equal(by_rows.vertices, by_columns.vertices)
    # (2, 2) is read by rows: the segment from (0, 1) to (2, 3).
    two = nsb.Obstacle.polyline([[0, 1], [2, 3]], 0.1, 0.5)
    assert np.array_equal(two.vertices, [[0, 1], [2, 3]])


@pytest.mark.parametrize(
    "vertices, match",
    [
        (np.zeros((3, 3)), r"expected shape \(N, 2\) or \(2, N\), got shape \(3, 3\)"),
        ([1.0, 2.0, 3.0], r"expected shape \(N, 2\) or \(2, N\), got shape \(3,\)"),
        (np.zeros((2, 2, 2)), r"got shape \(2, 2, 2\)"),
        ([(0, 0), (1, 0), (1, 0), (0, 1)], "a polygon has vertices 1 and 2 at the same point"),
        ("abc", "array-like"),
    ],
)
def test_bad_vertex_arrays_are_value_errors_naming_the_argument(vertices, match):
    with pytest.raises((ValueError, TypeError), match=match):
        nsb.Obstacle.polygon(vertices, 0.1, 0.5)
    with pytest.raises((ValueError, TypeError), match="Obstacle.polygon: vertices"):
        nsb.Obstacle.polygon(vertices, 0.1, 0.5)


def test_column_vectors_are_points():
    c = nsb.Controller([nsb.Goal((1.0, 0.0))])
    assert np.array_equal(c.step(np.array([[0.0], [0.0]])), c.step((0.0, 0.0)))
    assert nsb.Obstacle(np.array([[1.0], [2.0]]), 1, 2).centre.tolist() == [1.0, 2.0]
    with pytest.raises(nsb.NsbError, match=r"expected shape \(2,\) or \(2, 1\), got shape \(1, 2\)"):
        c.step(np.array([[0.0, 0.0]]))


def scan_of_wall(n: int = 360, y: float = 3.0, range_max: float = 10.0) -> np.ndarray:
    """A full-turn scan from the origin of the wall y = `y` (by hand)."""
    a = -np.pi + np.arange(n) * 2 * np.pi / n
    with np.errstate(divide="ignore"):
        r = np.where(np.sin(a) > 1e-9, y / np.sin(a), np.inf)
    return np.where(r < range_max, r, range_max)


def test_obstacles_from_a_scan_of_a_wall_and_a_disc():
    ranges = scan_of_wall()
    ranges[0:5] = np.nan  # dropouts are ignored
    obs = nsb.Obstacle.from_scan(ranges, -np.pi, 2 * np.pi / 360, 10.0, (1.0, 1.0), 0.5, 1.0, radius=0.2)
    assert len(obs) == 1
    assert obs[0].centre == pytest.approx([1.0, 4.0])
    assert obs[0].radius == 0.2 and obs[0].d == 0.5
    # Beam 180 (angle 0) hits a disc 2 ahead: two clusters, the disc first.
    ranges[180] = 2.0
    obs = nsb.Obstacle.from_scan(ranges, -np.pi, 2 * np.pi / 360, 10.0, (0.0, 0.0), 0.5, 1.0, k=4)
    assert np.allclose([o.centre for o in obs], [[2.0, 0.0], [0.0, 3.0]])
    assert len(nsb.Obstacle.from_scan(ranges, -np.pi, 2 * np.pi / 360, 10.0, (0, 0), 0.5, 1.0, k=1)) == 1
    assert nsb.Obstacle.from_scan(np.full(360, 10.0), -np.pi, 0.01, 10.0, (0, 0), 0.5, 1.0) == []


@pytest.mark.parametrize(
    "kwargs, match",
    [
        ({"angle_increment": 0.0}, "angle_increment"),
        ({"range_max": -1.0}, "range_max"),
        ({"k": 0}, "k: must be at least 1"),
        ({"ranges": np.zeros((2, 2))}, "1-D"),
        ({"range_min": 20.0}, "range_min"),
    ],
)
def test_bad_scans_are_value_errors(kwargs, match):
    args = {"ranges": [1.0, 2.0], "angle_min": 0.0, "angle_increment": 0.1, "range_max": 10.0, "position": (0, 0), "d": 0.5, "thr": 1.0}
    args.update(kwargs)
    with pytest.raises(ValueError, match=match):
        nsb.Obstacle.from_scan(**args)
