"""The Controller API: stepping, per-task detail, batches, state, copies."""

from __future__ import annotations

import copy
import threading

import numpy as np
import pytest

import nsb
from conftest import GOAL, OBSTACLE, D, THR, paper_controller

# A point where the paper's NSB avoidance is active (its t = 2.7 s, our k = 53).
NEAR = np.array([13.21289, -0.99097])


def test_step_returns_a_float64_array_of_shape_2():
    c = paper_controller()
    v = c.step([0, 0])  # ints and lists are accepted
    assert isinstance(v, np.ndarray) and v.shape == (2,) and v.dtype == np.float64
    # Far from the obstacle: straight to the goal at 5 cm/s.
    expected = np.array(GOAL) / np.linalg.norm(GOAL) * 5.0
    assert np.allclose(v, expected, rtol=0, atol=1e-12)
    assert np.array_equal(c.last_command, v)


def test_step_detailed_reports_each_task():
    c = paper_controller()
    s = c.step_detailed(NEAR)
    assert isinstance(s, nsb.Step)
    obstacle, goal = s.tasks
    assert (obstacle.kind, goal.kind) == ("obstacle", "goal")
    assert obstacle.active and obstacle.activation == 1.0
    assert obstacle.sigma == pytest.approx(np.linalg.norm(NEAR - np.array(OBSTACLE)))
    assert obstacle.sigma < D
    assert np.linalg.norm(obstacle.velocity) == pytest.approx(1.173, abs=5e-4)
    # Inside the circle of radius d, rng = π/2 (eq. 18); θ < rng: heading in.
    assert obstacle.rng == pytest.approx(np.pi / 2)
    assert obstacle.theta is not None and obstacle.theta < obstacle.rng
    assert goal.theta is None and goal.rng is None
    assert goal.sigma == pytest.approx(np.linalg.norm(np.array(GOAL) - NEAR))
    # NSB (eq. 8): v = v1 + N1 v2, N1 = I − r̂ r̂ᵀ.
    r = (NEAR - np.array(OBSTACLE)) / np.linalg.norm(NEAR - np.array(OBSTACLE))
    n1 = np.eye(2) - np.outer(r, r)
    assert np.allclose(s.command, obstacle.velocity + n1 @ goal.velocity, rtol=0, atol=1e-12)
    # step_detailed advances the controller exactly like step.
    c2 = paper_controller()
    assert np.array_equal(c2.step(NEAR), s.command)


def test_schemes_combine_differently():
    out = {s: paper_controller(s).step_detailed(NEAR) for s in ("lcs", "msc", "nsb", "nsb-strict")}
    v1, v2 = out["msc"].tasks[0].velocity, out["msc"].tasks[1].velocity
    # MSC: weighted sum (weights 1), then saturated at 5 cm/s.
    msc = v1 + v2
    msc = msc * min(1.0, 5.0 / np.linalg.norm(msc))
    assert np.allclose(out["msc"].command, msc, rtol=0, atol=1e-12)
    # LCS: the active avoidance (above its 0.3 cm/s dead-band) subsumes go-to-goal.
    assert np.allclose(out["lcs"].command, v1, rtol=0, atol=1e-12)
    # Two tasks: strict and nested NSB agree.
    assert np.allclose(out["nsb"].command, out["nsb-strict"].command, rtol=0, atol=1e-12)


def test_properties_and_scheme_setter():
    c = paper_controller("lcs")
    assert c.scheme == "lcs" and c.speed_limit == 5.0 and len(c) == 2
    c.scheme = "msc"
    assert c.scheme == "msc"
    o, g = c.tasks
    assert isinstance(o, nsb.Obstacle) and isinstance(g, nsb.Goal)
    assert np.array_equal(o.centre, OBSTACLE) and (o.d, o.thr, o.gain) == (D, THR, 10.0)
    assert (o.activation, o.band, o.reference, o.dead_band) == ("geometric", None, "lower_priority", 0.3)
    assert np.array_equal(g.target, GOAL) and g.max_speed == 5.0
    assert "Controller" in repr(c) and "Obstacle((20, -5)" in repr(o)


def test_tasks_compare_by_value():
    assert nsb.Goal((1, 2), 3.0) == nsb.Goal([1.0, 2.0], gain=3)
    assert nsb.Goal((1, 2)) != nsb.Goal((1, 2), dead_band=0.1)
    assert nsb.Obstacle((0, 0), 1, 2) != nsb.Obstacle((0, 0), 1, 2, activation="inside")
    assert nsb.Obstacle((0, 0), 1, 2) != nsb.Goal((0, 0))


def test_from_scenario_builds_the_files_controller(paper):
    a = nsb.Controller.from_scenario(paper, "nsb")
    c = paper_controller("nsb")
    assert a.tasks == c.tasks == paper.tasks
    assert (a.scheme, a.speed_limit) == ("nsb", paper.speed_limit)
    for p in ([0, 0], NEAR, [25.0, -12.0], [39.5, -3.1]):
        assert np.array_equal(a.step(p), c.step(p))
    with pytest.raises(TypeError):
        nsb.Controller.from_scenario(str(paper.origin))  # type: ignore[arg-type]


def grid(n: int = 41) -> np.ndarray:
    xs, ys = np.meshgrid(np.linspace(0, 40, n), np.linspace(-15, 10, n))
    return np.column_stack([xs.ravel(), ys.ravel()])


@pytest.mark.parametrize("scheme", ["lcs", "msc", "nsb", "nsb-strict"])
def test_step_many_equals_a_loop_of_step(scheme):
    points = grid()
    c = paper_controller(scheme)
    V = c.step_many(points)
    assert V.shape == points.shape and V.dtype == np.float64
    loop = np.array([c.step(p) for p in points])
    assert np.array_equal(V, loop)


def test_step_many_leaves_the_controller_untouched():
    c = paper_controller()
    c.step(NEAR)
    before = c.last_command.copy()
    c.step_many(grid(5))
    assert np.array_equal(c.last_command, before)


def test_step_many_of_a_stateful_controller_steps_each_row_from_the_current_state():
    # "previous" reference + hysteresis: each row sees the same previous command
    # and hysteresis memory, i.e. a copy of the controller taking one step.
    c = paper_controller(activation="hysteresis", band=0.5, reference="previous")
    for p in ([0, 0], [10, -1], NEAR):
        c.step(p)
    points = grid(15)
    V = c.step_many(points)
    one_step_copies = np.array([copy.copy(c).step(p) for p in points])
    assert np.array_equal(V, one_step_copies)
    # ... which differs from a fresh controller: the state matters.
    fresh = paper_controller(activation="hysteresis", band=0.5, reference="previous")
    assert not np.array_equal(V, fresh.step_many(points))


def test_step_many_accepts_an_empty_batch_and_non_contiguous_input():
    c = paper_controller()
    assert c.step_many(np.zeros((0, 2))).shape == (0, 2)
    points = grid(9)
    wide = np.zeros((len(points), 4))
    wide[:, ::2] = points  # a strided view
    assert np.array_equal(c.step_many(wide[:, ::2]), c.step_many(points))
    as_f32 = points.astype(np.float32)
    assert np.array_equal(c.step_many(as_f32), c.step_many(as_f32.astype(np.float64)))
    # A broadcast view (stride 0) reads its one row for each of its rows.
    row = np.array([[13.0, -1.0]])
    assert np.array_equal(c.step_many(np.broadcast_to(row, (5, 2))), c.step_many(np.repeat(row, 5, axis=0)))


def test_step_many_from_several_threads_gives_the_same_answer():
    c = paper_controller()
    points = grid(61)
    expected = c.step_many(points)
    results: list[np.ndarray] = []

    def work() -> None:
        results.append(c.step_many(points))

    threads = [threading.Thread(target=work) for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert len(results) == 4 and all(np.array_equal(r, expected) for r in results)


def test_copy_and_reset():
    c = paper_controller(activation="hysteresis", band=0.5)
    c.step(NEAR)
    d = copy.deepcopy(c)
    assert np.array_equal(d.last_command, c.last_command)
    d.step([0, 0])
    assert not np.array_equal(d.last_command, c.last_command)  # independent
    c.reset()
    assert np.array_equal(c.last_command, [0.0, 0.0])


def test_hysteresis_keeps_avoidance_on_just_outside_d():
    # Just outside d, heading in: the geometric rule is off (σ ≥ d), the
    # hysteresis rule stays on if it was on at the previous step.
    outside = np.array(OBSTACLE) + np.array([-(D + 0.2), 0.0])
    geo = paper_controller()
    hys = paper_controller(activation="hysteresis", band=0.5)
    for c in (geo, hys):
        c.step(np.array(OBSTACLE) + np.array([-(D - 0.1), 0.0]))  # inside: on
    assert not geo.step_detailed(outside).tasks[0].active
    assert hys.step_detailed(outside).tasks[0].active


def test_always_rule_and_empty_controller():
    c = nsb.Controller([nsb.Obstacle((0, 0), 1, 2, activation="always")], scheme="nsb")
    s = c.step_detailed([3.0, 0.0])
    assert s.tasks[0].active
    assert np.allclose(s.command, [-2.0, 0.0])  # λ (d − σ) r̂ = 1·(1 − 3)·x̂
    assert np.array_equal(nsb.Controller([]).step([1, 2]), [0.0, 0.0])


def test_version_and_exports():
    assert isinstance(nsb.__version__, str) and nsb.__version__.count(".") == 2
    for name in nsb.__all__:
        assert hasattr(nsb, name), name
    assert issubclass(nsb.NsbError, ValueError) and issubclass(nsb.ScenarioError, nsb.NsbError)


def test_assigning_to_the_task_list_raises_and_names_what_works(paper):
    c = nsb.Controller.from_scenario(paper, "nsb")
    o, g = c.tasks
    moved = nsb.Obstacle((21.0, -5.0), 8.0, 10.0, gain=10.0)
    with pytest.raises(TypeError, match=r"read-only snapshot.*nsb\.Controller\(\[x, \*c\.tasks\[1:\]\]"):
        c.tasks[0] = moved
    with pytest.raises(TypeError, match="read-only snapshot"):
        del c.tasks[0]
    with pytest.raises(TypeError, match="read-only snapshot"):
        paper.tasks[1] = moved
    # Nothing changed, and the spelling the message gives does what was meant.
    assert c.tasks == [o, g] and c.tasks[0] == o and c.tasks[-1] == g
    assert c.tasks[1:] == (g,) and len(c.tasks) == 2 and g in c.tasks
    d = nsb.Controller([moved, *c.tasks[1:]], scheme=c.scheme, speed_limit=c.speed_limit)
    assert d.tasks == [moved, g] and d.tasks != c.tasks
    assert not np.array_equal(d.step([15.0, -4.0]), c.step([15.0, -4.0]))
