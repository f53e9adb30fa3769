"""The paper's facts (section IV), checked again from Python.

Sample k is at t = k·Δt; the paper prints (k + 1)·Δt, so its 2.25 s is our
2.20 s (k = 44) and its 2.7 s our 2.65 s (k = 53).
"""

from __future__ import annotations

import numpy as np
import pytest

import nsb
from conftest import DT, GOAL, MAX_SPEED, OBSTACLE, START, THR, D, TOLERANCE, paper_controller


def euler_run(c: nsb.Controller, max_steps: int = 1200) -> tuple[np.ndarray, np.ndarray]:
    """Drives the holonomic robot p' = v by forward Euler with `Controller.step`
    alone, written here in Python: positions and commands, one row per step."""
    p = np.array(START)
    ps, vs = [], []
    for _ in range(max_steps):
        if np.linalg.norm(np.array(GOAL) - p) < TOLERANCE:
            break
        v = c.step(p)
        ps.append(p)
        vs.append(v)
        p = p + v * DT
    return np.array(ps), np.array(vs)


def first(mask: np.ndarray) -> int:
    return int(np.argmax(mask)) if mask.any() else -1


@pytest.mark.parametrize("scheme", ["lcs", "msc", "nsb"])
def test_detection_at_k44_and_forbidden_at_k53(runs, scheme):
    r = runs[scheme]
    o = r.tasks[0]
    assert first(o.sigma < THR) == 44
    assert first(o.sigma < D) == 53
    assert r.summary["first_detection_time"] == pytest.approx(2.20)
    assert r.summary["first_forbidden_time"] == pytest.approx(2.65)
    assert r.t[44] == pytest.approx(2.20)


def test_first_nsb_avoidance_velocity_is_1_17_cm_s(runs):
    o = runs["nsb"].tasks[0]
    k = first(o.active)
    assert k == 53  # t = 2.65 s, the paper's 2.7 s
    assert np.linalg.norm(o.velocity[k]) == pytest.approx(1.173, abs=5e-4)
    # Eq. (16) held: heading at the obstacle (θ < rng) inside the forbidden zone.
    assert o.theta[k] < o.rng[k]
    assert o.sigma[k] < D


def test_step_counts_and_lcs_slowest(runs):
    steps = {s: runs[s].summary["steps"] for s in ("lcs", "msc", "nsb")}
    assert steps == {"lcs": 356, "msc": 198, "nsb": 201}
    times = {s: runs[s].summary["time_to_goal"] for s in steps}
    assert max(times, key=times.get) == "lcs"
    assert all(runs[s].summary["reached_goal"] for s in steps)


def test_msc_goes_deeper_into_the_forbidden_zone_than_nsb(runs):
    msc = runs["msc"].summary["min_clearance"][0]
    nsb_ = runs["nsb"].summary["min_clearance"][0]
    assert msc < nsb_ < D
    assert np.min(runs["msc"].tasks[0].sigma) == msc


def test_nsb_avoidance_is_off_when_heading_away(runs):
    # Once θ > rng for good (the robot moves away from the obstacle, the
    # paper's fig. 9 from 4.95 s; here from about 5.6 s), avoidance stays off
    # although the robot is still inside the detection zone (fig. 8, 10).
    r = runs["nsb"]
    o = r.tasks[0]
    heading_in = o.theta < o.rng
    k = int(np.flatnonzero(heading_in)[-1]) + 1
    assert 53 < k < len(r)
    assert not o.active[k:].any()
    assert (o.sigma[k:] < THR).any()


def test_commands_are_saturated_at_5_cm_s(runs):
    for r in runs.values():
        assert np.linalg.norm(r.v, axis=1).max() <= MAX_SPEED * (1 + 1e-12)


@pytest.mark.parametrize("scheme", ["lcs", "msc", "nsb", "nsb-strict"])
def test_a_python_euler_loop_over_step_reproduces_simulate(runs, scheme):
    # The controller built in code from the parameter table, stepped by a loop
    # written here, gives exactly the trajectory of the scenario file's run.
    ps, vs = euler_run(paper_controller(scheme))
    r = runs[scheme]
    assert ps.shape == r.p.shape
    assert np.array_equal(ps, r.p)
    assert np.array_equal(vs, r.v)


def test_the_detection_circle_is_where_the_paper_puts_it(runs):
    # Independent geometry: distance from the positions to p_o.
    r = runs["nsb"]
    dist = np.linalg.norm(r.p - np.array(OBSTACLE), axis=1)
    assert np.allclose(dist, r.tasks[0].sigma, rtol=0, atol=1e-12)
    assert first(dist < THR) == 44
