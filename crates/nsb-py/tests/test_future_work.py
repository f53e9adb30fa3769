"""The paper's future work from Python: walls and boxes, the tangential
escape, wall following, moving obstacles, unicycles and the stall detector;
each checked against geometry or the command line, not against itself."""

from __future__ import annotations

import copy
import subprocess

import numpy as np
import pytest

import nsb
from conftest import D, GOAL, LAMBDA_1, MAX_SPEED, OBSTACLE, ROOT, THR
from test_scenario import cli, floats, read_csv, same

SCENARIOS = ROOT / "scenarios"
SQUARE = [(18.0, 5.0), (26.0, 5.0), (26.0, 20.0), (18.0, 20.0)]


def load(name: str) -> nsb.Scenario:
    return nsb.Scenario.from_toml(SCENARIOS / f"{name}.toml")


# Shapes.


def test_segment_clearance_is_the_distance_to_the_closest_point():
    wall = nsb.Obstacle.segment((0, 0), (10, 0), 2.0, 4.0)
    assert wall.shape == "segment"
    assert np.array_equal(wall.vertices, [[0, 0], [10, 0]])
    c = nsb.Controller([wall, nsb.Goal((20, 3))])
    # Beside the middle (closest point (5, 0)) and past the end (closest point (10, 0)).
    for p, sigma in [((5, 3), 3.0), ((13, 4), 5.0)]:
        step = c.step_detailed(p)
        assert step.tasks[0].kind == "obstacle"
        assert step.tasks[0].sigma == pytest.approx(sigma, abs=1e-12)


def test_polygon_is_stored_counter_clockwise_and_measured_outside_and_in():
    clockwise = SQUARE[::-1]
    box = nsb.Obstacle.polygon(clockwise, 3.0, 5.0, gain=10)
    assert box.shape == "polygon"
    v = box.vertices
    area2 = sum(v[i, 0] * v[(i + 1) % 4, 1] - v[(i + 1) % 4, 0] * v[i, 1] for i in range(4))
    assert area2 > 0  # counter-clockwise
    c = nsb.Controller([box, nsb.Goal((40, 0))])
    assert c.step_detailed((22.0, 2.0)).tasks[0].sigma == pytest.approx(3.0)  # below the bottom edge
    assert c.step_detailed((29.0, 24.0)).tasks[0].sigma == pytest.approx(5.0)  # off the corner (26, 20)
    assert c.step_detailed((25.0, 12.0)).tasks[0].sigma == pytest.approx(-1.0)  # inside, 1 from the right edge


def test_outline_is_at_the_offset_distance():
    wall = nsb.Obstacle.segment((0, 0), (10, 0), 2.0, 4.0)
    zone = wall.outline(2.0)
    assert np.array_equal(zone[0], zone[-1])
    # Distance from each outline point to the segment [0, 10] × {0}.
    x = np.clip(zone[:, 0], 0, 10)
    assert np.allclose(np.hypot(zone[:, 0] - x, zone[:, 1]), 2.0, atol=1e-3)
    with pytest.raises(nsb.NsbError, match="offset"):
        wall.outline(-1.0)


@pytest.mark.parametrize(
    "make, match",
    [
        (lambda: nsb.Obstacle.polygon([(0, 0), (4, 0), (0, 4), (4, 4)], 1, 2), "cross or touch"),
        (lambda: nsb.Obstacle.polygon([(0, 0), (4, 0)], 1, 2), "at least 3 vertices"),
        (lambda: nsb.Obstacle.polygon([(0, 0), (4, 0), (np.nan, 1)], 1, 2), r"vertices\[2\]: must be finite"),
        (lambda: nsb.Obstacle.segment((1, 1), (1, 1), 1, 2), "coincide"),
        (lambda: nsb.Obstacle.segment((0, 0), (1, 0), 2, 1), "detection"),
        (lambda: nsb.Obstacle((0, 0), 1, 2, escape={"tangential": -1.0}), "tangential"),
        (lambda: nsb.Obstacle((0, 0), 1, 2, escape={"noise": 1.0}), "unknown remedy"),
        (lambda: nsb.Obstacle((0, 0), 1, 2, escape={}), "give the remedy"),
    ],
)
def test_bad_shapes_and_remedies_are_value_errors(make, match):
    with pytest.raises(ValueError, match=match):
        make()


def test_bad_types_are_type_errors():
    with pytest.raises(TypeError, match="escape"):
        nsb.Obstacle((0, 0), 1, 2, escape=2.0)
    with pytest.raises(TypeError, match="obstacle"):
        nsb.WallFollow(nsb.Goal((0, 0)), 5.0)
    with pytest.raises(TypeError, match="vertices"):
        nsb.Obstacle.polygon("square", 1, 2)


def test_reprs_and_equality():
    box = nsb.Obstacle.polygon(SQUARE, 3.0, 5.0, escape={"tangential": 2.0})
    assert repr(box).startswith("Obstacle.polygon([(18, 5), (26, 5), (26, 20), (18, 20)], d=3, thr=5")
    assert "escape={'tangential': 2}" in repr(box)
    assert box.escape == {"tangential": 2.0}
    assert box == nsb.Obstacle.polygon(SQUARE, 3.0, 5.0, escape={"tangential": 2.0})
    assert repr(nsb.Obstacle.segment((0, 0), (1, 0), 1, 2)).startswith("Obstacle.segment((0, 0), (1, 0)")
    w = nsb.WallFollow(box, 4.0, cone=0.4)
    assert (w.speed, w.engage, w.cone, w.shape) == (4.0, 5.0, 0.4, "polygon")
    assert repr(w) == "WallFollow(<polygon obstacle>, speed=4, engage=5, cone=0.4)"


# The local minimum and its remedies.


def collinear(scheme: str, **kw: object) -> tuple[nsb.Controller, np.ndarray]:
    """Robot, obstacle and goal on the x axis (collinear.toml) in code."""
    o = nsb.Obstacle((20, 0), D, THR, gain=LAMBDA_1, **kw)
    tasks: list = [o, nsb.Goal((40, 0), max_speed=MAX_SPEED)]
    return nsb.Controller(tasks, scheme=scheme, speed_limit=MAX_SPEED), np.zeros(2)


def drive(c: nsb.Controller, p: np.ndarray, steps: int = 600) -> np.ndarray:
    for _ in range(steps):
        p = p + 0.05 * c.step(p)
        c.advance(0.05)
    return p


def test_without_a_remedy_nsb_stops_in_front_of_the_obstacle():
    p = drive(*collinear("nsb"))
    # On the circle σ = d, to within one step at the speed limit.
    assert abs(p[0] - (20 - D)) <= MAX_SPEED * 0.05 and abs(p[1]) < 1e-12


def test_tangential_escape_passes_the_obstacle_in_code():
    p = drive(*collinear("nsb", escape={"tangential": 2.0}))
    assert np.linalg.norm(p - (40, 0)) < 1.0


def test_escape_bias_lies_in_the_avoidance_null_space():
    # On the line, the goal velocity is (5, 0) and r̂ = (−1, 0): the bias is
    # tangential, so r̂·v1 is that of the plain task.
    plain, _ = collinear("nsb")
    biased, _ = collinear("nsb", escape={"tangential": 2.0})
    p = np.array([13.0, 0.0])
    a, b = plain.step_detailed(p).tasks[0], biased.step_detailed(p).tasks[0]
    assert b.velocity[0] == pytest.approx(a.velocity[0], abs=1e-12)
    assert abs(b.velocity[1]) == pytest.approx(2.0)


def test_collinear_scenarios_outcomes():
    for name, outcome in [("collinear", "reached"), ("collinear-wall", "reached"), ("collinear-stuck", "stuck")]:
        s = load(name)
        for scheme in s.schemes:
            r = nsb.simulate(s, scheme)
            assert r.outcome == outcome == r.summary["outcome"], (name, scheme)
            assert r.stuck == (outcome == "stuck")


def test_stall_detector_settings():
    assert load("collinear-stuck").stall == {"window": 1.0, "window_steps": 20, "min_displacement": 0.05}
    off = nsb.Scenario.from_str(
        "[robot]\nstart = [0, 0]\n[simulation]\nstall_detection = false\n"
        "[[tasks]]\nkind = \"goal\"\nposition = [10, 0]\n"
    )
    assert off.stall is None


def test_wall_following_scenario_exposes_its_task():
    s = load("collinear-wall")
    w = s.tasks[1]
    assert isinstance(w, nsb.WallFollow)
    assert (w.speed, w.engage, w.cone, w.shape) == (5.0, 8.5, 0.5, "circle")
    r = nsb.simulate(s, "nsb")
    assert r.tasks[1].kind == "wall_follow"
    assert r.tasks[1].theta is None and r.tasks[1].centre is None
    assert r.tasks[1].active.any()
    # Built in code, the same controller drives the same path.
    c = nsb.Controller(s.tasks, scheme="nsb", speed_limit=s.speed_limit)
    p = s.start.copy()
    for k in range(len(r)):
        assert np.array_equal(p, r.p[k])
        p = p + s.dt * c.step(p)
        c.advance(s.dt)


# Moving obstacles.


def test_advance_moves_a_moving_obstacle():
    o = nsb.Obstacle(OBSTACLE, D, THR, velocity=(1.0, -2.0))
    c = nsb.Controller([o, nsb.Goal(GOAL)])
    before = copy.copy(c)
    c.advance(0.5)
    assert np.array_equal(c.tasks[0].centre, np.add(OBSTACLE, (0.5, -1.0)))
    assert np.array_equal(before.tasks[0].centre, OBSTACLE)
    with pytest.raises(nsb.NsbError, match="dt"):
        c.advance(0.0)


def test_moving_scenario_records_the_obstacle_path():
    s = load("moving")
    o = s.tasks[0]
    r = nsb.simulate(s, "nsb")
    assert r.outcome == "reached"
    centre = r.tasks[0].centre
    assert centre.shape == (len(r), 2)
    assert np.allclose(centre, o.centre + np.outer(r.t, o.velocity), atol=1e-9)


# Unicycle.


def test_unicycle_scenario_heading_and_wheels_within_the_limit():
    s = load("unicycle")
    assert s.model == "unicycle"
    assert s.unicycle == {"heading": 0.0, "look_ahead": 1.0, "wheel_base": 10.0, "max_wheel_speed": 8.0}
    assert load("paper").unicycle is None
    for scheme in s.schemes:
        r = nsb.simulate(s, scheme)
        assert r.outcome == "reached"
        assert r.heading.shape == (len(r),) and r.wheels.shape == (len(r), 2)
        assert np.abs(r.wheels).max() <= 8.0 * (1 + 1e-12)
        assert np.isclose(np.abs(r.wheels).max(), 8.0)  # the limit binds
        assert r.heading[0] == 0.0
    assert nsb.simulate(load("paper"), "nsb").heading is None


@pytest.mark.parametrize("name", ["unicycle", "corridor", "moving", "collinear-wall"])
def test_new_scenarios_bit_identical_to_the_cli_csv(name, tmp_path):
    s = load(name)
    done = subprocess.run(
        [*cli(), "run", str(SCENARIOS / f"{name}.toml"), "--scheme", "nsb", "--out", str(tmp_path), "--no-plots"],
        cwd=ROOT, capture_output=True, text=True, check=False,
    )
    assert done.returncode == 0, done.stderr
    table = read_csv(tmp_path / f"{s.name}-nsb.csv")
    r = nsb.simulate(s, "nsb")
    assert same(floats(table["x"]), r.p[:, 0]) and same(floats(table["y"]), r.p[:, 1])
    if r.heading is not None:
        assert same(floats(table["heading"]), r.heading)
        assert same(floats(table["wheel_left"]), r.wheels[:, 0])
        assert same(floats(table["wheel_right"]), r.wheels[:, 1])
    for task in r.tasks:
        assert same(floats(table[f"{task.name}_sigma"]), task.sigma), task.name
        if f"{task.name}_cx" in table:
            assert same(floats(table[f"{task.name}_cx"]), task.centre[:, 0])
            assert same(floats(table[f"{task.name}_cy"]), task.centre[:, 1])


def test_corridor_top_task_untouched_under_nsb():
    # r̂ from the geometry (the box's closest point), not from the run.
    s = load("corridor")
    r = nsb.simulate(s, "nsb")
    top = r.tasks[0]
    lo, hi = np.min(SQUARE, axis=0), np.max(SQUARE, axis=0)
    checked = 0
    for k in np.nonzero(top.active)[0]:
        if np.linalg.norm(r.v[k]) >= s.speed_limit * (1 - 1e-9):
            continue  # the speed limit scales the whole command
        closest = np.clip(r.p[k], lo, hi)
        n = (r.p[k] - closest) / np.linalg.norm(r.p[k] - closest)
        assert n @ r.v[k] == pytest.approx(n @ top.velocity[k], abs=1e-9)
        checked += 1
    assert checked > 0
    assert r.summary["min_clearance"][0] >= 3.0 - s.speed_limit * s.dt - 1e-9


# Plots.


def test_plot_draws_boxes_walls_paths_and_wheels(tmp_path):
    matplotlib = pytest.importorskip("matplotlib")
    matplotlib.use("Agg")
    corridor = nsb.simulate(load("corridor"), "nsb")
    fig = nsb.plot(corridor, "trajectory")
    ax = fig.axes[0]
    lines = {line.get_label(): line for line in ax.get_lines()}
    assert "wall: d = 3" in lines and "upper_box: thr = 5" in lines
    # The box bodies are polygons with the scenario's vertices.
    bodies = [p.get_xy() for p in ax.patches]
    assert any(np.allclose(b[:4], corridor.tasks[0].task.vertices) for b in bodies)
    fig.savefig(tmp_path / "corridor.png")
    moving = nsb.simulate(load("moving"), "nsb")
    lines = {line.get_label(): line for line in nsb.plot(moving, "trajectory").axes[0].get_lines()}
    path = lines["obstacle: path of its centre"]
    assert np.array_equal(path.get_ydata(), moving.tasks[0].centre[:, 1])
    uni = nsb.simulate(load("unicycle"), "nsb")
    lines = {line.get_label(): line for line in nsb.plot(uni, "wheels").axes[0].get_lines()}
    assert np.array_equal(lines["left wheel"].get_ydata(), uni.wheels[:, 0])
    assert len([a for a in nsb.plot(uni).axes if a.get_visible()]) == 6
    with pytest.raises(ValueError, match="unicycle"):
        nsb.plot(corridor, "wheels")
