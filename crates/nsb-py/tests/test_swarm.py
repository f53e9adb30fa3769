"""nsb.Swarm: shapes, errors, the circle swap, and the same bits as the Rust engine."""

from __future__ import annotations

import math
import os
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

import nsb

ROOT = Path(__file__).resolve().parents[3]


def circle(n: int, radius: float, centre: tuple[float, float] = (0.0, 0.0)):
    """n robots evenly on a circle, each to the antipodal point, computed as
    nsb_swarm::layout::circle does (`math`'s libm cos/sin, same operations)."""
    angles = [math.tau * i / n for i in range(n)]

    def at(a: float) -> list[float]:
        return [centre[0] + radius * math.cos(a), centre[1] + radius * math.sin(a)]

    starts = np.array([at(a) for a in angles])
    goals = np.array([at(a + math.tau / 2) for a in angles])
    return starts, goals


def small(**kw) -> nsb.Swarm:
    starts, goals = circle(6, 5.0)
    args = {"radius": 0.3, "max_speed": 1.0, "dt": 0.1, **kw}
    return nsb.Swarm(starts, goals, **args)


def test_shapes_and_types():
    s = small()
    assert len(s) == 6
    for a in (s.positions, s.velocities, s.goals):
        assert a.shape == (6, 2) and a.dtype == np.float64
    assert s.radii.shape == (6,)
    assert s.outcomes == ["running"] * 6
    assert s.steps == 0 and s.dt == 0.1 and s.threads is None
    starts, goals = circle(6, 5.0)
    assert np.array_equal(s.positions, starts)
    assert np.array_equal(s.goals, goals)
    assert not s.velocities.any()
    assert s.step() is True
    assert s.steps == 1
    moved = s.positions - starts
    # One Euler step of the published velocity, within max speed.
    np.testing.assert_allclose(moved, s.velocities * 0.1, rtol=0, atol=1e-12)
    assert (np.linalg.norm(s.velocities, axis=1) <= 1.0 + 1e-12).all()


def test_positions_are_read_only_copies():
    s = small()
    p = s.positions
    with pytest.raises(ValueError):
        p[0, 0] = 1.0
    s.step()
    # A copy: the array taken before the step still holds the start.
    assert not np.array_equal(p, s.positions)


def test_per_robot_radius_and_speed():
    starts, goals = circle(3, 4.0)
    s = nsb.Swarm(starts, goals, radius=[0.2, 0.3, 0.4], max_speed=np.array([1, 2, 3]), dt=0.1)
    assert s.radii.tolist() == [0.2, 0.3, 0.4]


def test_two_robots_head_on_report():
    s = nsb.Swarm([[0, 0], [10, 0]], [[10, 0], [0, 0]], radius=0.5, max_speed=1.0, dt=0.1)
    r = s.run(1000)
    assert s.outcomes == ["reached", "reached"]
    assert r["robots"] == 2 and r["reached"] == 2 and r["not_arrived"] == 0
    assert r["makespan"] is not None and r["makespan"] <= r["steps"] < 1000
    assert r["contact_pair_steps"] == 0 and r["robots_touched"] == 0
    assert r == s.report
    assert s.step() is False  # nothing left to move


def test_timed_out_when_the_run_is_cut():
    s = small()
    r = s.run(3)
    assert r["steps"] == 3 and r["timed_out"] == 6 and r["makespan"] is None
    assert s.outcomes == ["timed_out"] * 6


def test_circle_swap_20_all_arrive_without_contact():
    starts, goals = circle(20, 10.0)
    s = nsb.Swarm(starts, goals, radius=0.5, max_speed=1.0, dt=0.1)
    r = s.run(5000)
    assert s.outcomes == ["reached"] * 20, r
    assert r["contact_pair_steps"] == 0 and r["robots_touched"] == 0
    np.testing.assert_allclose(s.positions, goals, atol=0.1 + 1e-9)
    # Never closer than the sum of radii, and the report says which pair came closest.
    c = r["closest"]
    assert c is not None and c["distance"] >= 1.0 and c["gap"] == pytest.approx(c["distance"] - 1.0)
    i, j = c["robots"]
    assert 0 <= i < j < 20


def _trajectory(**kw) -> tuple[np.ndarray, dict]:
    starts, goals = circle(150, 20.0)
    s = nsb.Swarm(starts, goals, radius=0.5, max_speed=1.0, dt=0.1, **kw)
    record = []
    for _ in range(300):
        s.step()
        record.append(s.positions)
    return np.stack(record), s.run(2000)


def test_same_bits_for_one_and_two_threads_and_run_to_run():
    one, r1 = _trajectory(threads=1)
    two, r2 = _trajectory(threads=2)
    again, r3 = _trajectory()
    # Bit for bit (150 robots: three work chunks, so two threads split them).
    assert one.tobytes() == two.tobytes() == again.tobytes()
    assert r1 == r2 == r3


def test_jitter_keys_make_shifted_copies_alike():
    # Two 20-robot circle swaps 64 apart, every coordinate in [2048, 4096)
    # (evenly spaced doubles, so the shift is exact): keyed by the index
    # within the copy they run alike bit for bit; keyed by index they do not.
    n = 20
    a = 2 * np.pi * np.arange(n) / n
    ring = 4.0 * np.column_stack([np.cos(a), np.sin(a)])
    starts = np.vstack([ring + [2560.0, 2560.0], ring + [2624.0, 2560.0]])
    goals = np.vstack([-ring + [2560.0, 2560.0], -ring + [2624.0, 2560.0]])

    def run(keys):
        s = nsb.Swarm(starts, goals, radius=0.4, max_speed=1.0, dt=0.1, jitter_keys=keys)
        for _ in range(200):
            s.step()
        p = s.positions
        assert np.abs(p[:n] - starts[:n]).max() > 1.0  # they moved
        return np.array_equal(p[n:] - [64.0, 0.0], p[:n])

    assert run(np.tile(np.arange(n), 2))
    assert not run(None)
    assert not run(list(range(2 * n)))


def test_set_goal_keeps_running():
    s = nsb.Swarm([[0, 0]], [[5, 0]], radius=0.5, max_speed=1.0, dt=0.1)
    s.set_goal(0, (0, 3))
    s.run(500)
    np.testing.assert_allclose(s.positions[0], [0, 3], atol=0.1 + 1e-9)
    with pytest.raises(nsb.NsbError, match=r"no robot 4; the swarm has 1"):
        s.set_goal(4, (0, 0))
    with pytest.raises(nsb.NsbError, match=r"Swarm: robot: must be ≥ 0, got -1"):
        s.set_goal(-1, (0, 0))
    with pytest.raises(nsb.NsbError, match=r"goal: must be finite"):
        s.set_goal(0, (math.nan, 0))
    with pytest.raises(nsb.NsbError, match=r"Swarm: max_steps: must be ≥ 0, got -5"):
        s.run(-5)


def test_obstacle_is_kept_clear():
    wall = nsb.Obstacle.segment((5, -3), (5, 3), d=1.0, thr=2.0)
    s = nsb.Swarm([[0, 0]], [[10, 0]], radius=0.5, max_speed=1.0, dt=0.1, obstacles=[wall])
    xs = []
    for _ in range(400):
        s.step()
        p = s.positions[0]
        xs.append(p)
    # Its body never crosses the wall's line while beside it.
    beside = [p for p in xs if abs(p[1]) < 3]
    assert all(abs(p[0] - 5) > 0.5 for p in beside)


def test_unicycle():
    s = nsb.Swarm(
        [[0, 0], [10, 0]],
        [[10, 0], [0, 0]],
        radius=0.5,
        max_speed=1.0,
        dt=0.1,
        model="unicycle",
        look_ahead=0.05,
        wheel_base=0.4,
    )
    r = s.run(3000)
    assert r["reached"] == 2 and r["robots_touched"] == 0


@pytest.mark.parametrize(
    ("kw", "message"),
    [
        ({"goals": [[1.0, 0.0]]}, r"Swarm: goals: has 1 entries; expected 2"),
        ({"radius": [0.5, 0.5, 0.5]}, r"Swarm: radius: has 3 entries; expected 2"),
        ({"radius": [0.5, -1.0]}, r"Swarm: radius\[1\] \(robot 1\)"),
        ({"max_speed": [1.0, math.nan]}, r"Swarm: max_speed\[1\] \(robot 1\)"),
        ({"radius": -0.5}, r"Swarm: radius\[0\] \(robot 0\)"),
        ({"starts": [[0.0, 0.0], [math.inf, 0.0]]}, r"starts\[1\]: must be finite"),
        ({"goals": [[0.0, 0.0], [1.0, math.nan]]}, r"goals\[1\]: must be finite"),
        ({"starts": [0.0, 0.0]}, r"starts: expected shape \(N, 2\)"),
        ({"dt": -1.0}, r"Swarm: dt"),
        ({"neighbours": 12}, r"Swarm: neighbours.*at most 11"),
        ({"neighbours": -1}, r"Swarm: neighbours: must be ≥ 0"),
        ({"threads": 0}, r"Swarm: threads: must be ≥ 1"),
        ({"jitter": 2.0}, r"Swarm: jitter.*\[0, 1\]"),
        ({"jitter_keys": [0, 1, 2]}, r"Swarm: jitter_keys: has 3 entries; expected 2"),
        ({"gain": 100.0}, r"Swarm: gain.*at most 1/dt"),
        ({"scheme": "fast"}, r"scheme: unknown scheme"),
        ({"activation": "sometimes"}, r"Swarm: activation"),
        ({"model": "tank"}, r"Swarm: model: unknown model"),
        ({"model": "unicycle"}, r"Swarm: look_ahead: model=\"unicycle\" needs it"),
        ({"look_ahead": 0.1}, r"Swarm: model: look_ahead"),
        ({"parked": "stop"}, r"Swarm: parked: unknown parked mode `stop`; expected one of yield, hold"),
        ({"radius": [[0.5, 0.5]]}, r"Swarm: radius: expected a float or shape \(n,\)"),
    ],
)
def test_errors_name_the_argument(kw, message):
    args = {
        "starts": [[0.0, 0.0], [5.0, 0.0]],
        "goals": [[5.0, 0.0], [0.0, 0.0]],
        "radius": 0.5,
        "max_speed": 1.0,
        "dt": 0.1,
        **kw,
    }
    starts, goals = args.pop("starts"), args.pop("goals")
    with pytest.raises(nsb.NsbError, match=message):
        nsb.Swarm(starts, goals, **args)


def test_gaps_are_the_constructors_defaults():
    # d = 3 V Δt and thr = d + 3 V Δt with V the fastest robot's speed.
    d, thr = nsb.Swarm.gaps(0.25, 2.0)
    assert d == pytest.approx(1.5) and thr == pytest.approx(3.0)
    assert nsb.Swarm.gaps(0.1, 1.0, clearance=0.5) == pytest.approx((0.5, 0.8))
    assert nsb.Swarm.gaps(0.1, 1.0, detection=4.0) == pytest.approx((0.3, 4.0))
    for kw, message in [
        ({"dt": 0.0}, r"Swarm.gaps: dt: 0 must be finite and positive"),
        ({"max_speed": -1.0}, r"Swarm.gaps: max_speed: -1 must be finite and not negative"),
        ({"clearance": math.nan}, r"Swarm.gaps: clearance: NaN must be finite"),
        ({"detection": math.inf}, r"Swarm.gaps: detection: inf must be finite"),
    ]:
        args = {"dt": 0.1, "max_speed": 1.0, **kw}
        with pytest.raises(ValueError, match=message):
            nsb.Swarm.gaps(**args)


def test_wrong_types():
    with pytest.raises(TypeError, match="obstacles"):
        small(obstacles=[1, 2])
    with pytest.raises(TypeError, match="starts"):
        nsb.Swarm("abc", [[0, 0]], radius=0.5, max_speed=1.0, dt=0.1)
    with pytest.raises(TypeError, match="parked"):
        small(parked=1)


def _pass_a_parked_robot(**kw) -> tuple[np.ndarray, nsb.Swarm]:
    """Robot A parked on its goal at the origin, robot B from (-10, 0) to
    (10, 0) straight through it: A's position at every step until both are
    home, and the swarm."""
    s = nsb.Swarm(
        [[0.0, 0.0], [-10.0, 0.0]], [[0.0, 0.0], [10.0, 0.0]], radius=0.5, max_speed=1.0, dt=0.1, **kw
    )
    assert s.outcomes == ["reached", "running"]
    a = [s.positions[0]]
    for _ in range(1000):
        running = s.step()
        a.append(s.positions[0])
        # "reached" says where A is: pushed out of its goal tolerance
        # (max_speed·dt = 0.1) it is on its way again until it is back.
        home = np.linalg.norm(s.positions[0]) < 0.1
        assert s.outcomes[0] == ("reached" if home else "running"), (s.positions[0], s.outcomes)
        if not running:
            break
    assert s.outcomes == ["reached", "reached"], s.outcomes
    return np.array(a), s


def test_a_parked_robot_yields_and_returns():
    a, s = _pass_a_parked_robot(parked="yield")
    off = np.linalg.norm(a, axis=1)
    # It gives way by more than its goal tolerance (max_speed·dt = 0.1) ...
    assert off.max() > 0.3, off.max()
    # ... comes back within it, and the two never touch.
    assert off[-1] <= 0.1, a[-1]
    assert s.report["contact_pair_steps"] == 0 and s.report["robots_touched"] == 0
    # "yield" is the default.
    b, _ = _pass_a_parked_robot()
    assert np.array_equal(a, b)


def test_a_held_robot_never_moves():
    a, s = _pass_a_parked_robot(parked="hold")
    assert (a == 0.0).all(), a[np.abs(a).sum(axis=1).argmax()]
    assert s.report["robots_touched"] == 0


def _rust_circle_report() -> str:
    """nsb-swarm's `circle` example (RVO2's Circle, 250 robots, detection gap 12 m): $NSB_SWARM_CIRCLE if set, else cargo."""
    exe = os.environ.get("NSB_SWARM_CIRCLE")
    if exe:
        cmd = [exe]
    else:
        cargo = shutil.which("cargo")
        assert cargo, "this test needs cargo on PATH (or NSB_SWARM_CIRCLE=path/to/circle)"
        cmd = [cargo, "run", "-q", "--release", "-p", "nsb-swarm", "--example", "circle", "--"]
    out = subprocess.run(cmd + ["1", "20000", "12"], cwd=ROOT, capture_output=True, text=True, check=True)
    return out.stdout


def test_rvo2_circle_matches_the_rust_engine():
    rust = _rust_circle_report()
    m = re.search(
        r"(\d+) robots, (\d+) steps: (\d+) reached.*all arrived at step (\d+); "
        r"contacts: (\d+) pair-steps, (\d+) robots touched; "
        r"closest pair ([\d.]+) apart \(gap ([-\d.]+)\) at step (\d+)",
        rust,
    )
    assert m, rust
    robots, steps, reached, makespan, pair_steps, touched, dist, gap, at = m.groups()
    # The example's set-up: RVO2's Circle, detection gap 15 − 2·1.5 m.
    starts, goals = circle(250, 200.0)
    s = nsb.Swarm(starts, goals, radius=1.5, max_speed=2.0, dt=0.25, neighbours=10, detection=12.0)
    r = s.run(20000)
    assert (r["robots"], r["steps"], r["reached"]) == (int(robots), int(steps), int(reached))
    assert r["makespan"] == int(makespan)
    assert (r["contact_pair_steps"], r["robots_touched"]) == (int(pair_steps), int(touched))
    c = r["closest"]
    assert f"{c['distance']:.3f}" == dist and f"{c['gap']:.3f}" == gap and c["step"] == int(at)


def test_record_samples_every_k_steps_and_ends_the_run():
    starts, goals = circle(8, 6.0)
    rec = nsb.record(nsb.Swarm(starts, goals, radius=0.3, max_speed=1.0, dt=0.1), 1000, every=10)
    ref = nsb.Swarm(starts, goals, radius=0.3, max_speed=1.0, dt=0.1)
    report = ref.run(1000)
    assert rec.report == report
    last = report["steps"]
    assert rec.steps[0] == 0 and rec.steps[-1] == last
    assert (np.diff(rec.steps)[:-1] == 10).all() and 0 < rec.steps[-1] - rec.steps[-2] <= 10
    assert rec.positions.shape == (len(rec.steps), 8, 2)
    assert np.array_equal(rec.positions[0], starts)
    assert np.array_equal(rec.positions[-1], ref.positions)
    assert rec.outcomes == ["reached"] * 8
    # The same run as one that is not recorded, at a sampled step too.
    mid = nsb.Swarm(starts, goals, radius=0.3, max_speed=1.0, dt=0.1)
    for _ in range(20):
        mid.step()
    assert np.array_equal(rec.positions[2], mid.positions)
    with pytest.raises(ValueError, match="every"):
        nsb.record(ref, 10, every=0)


def test_plot_of_a_swarm_record():
    matplotlib = pytest.importorskip("matplotlib")
    matplotlib.use("Agg")
    starts, goals = circle(8, 6.0)
    rec = nsb.record(nsb.Swarm(starts, goals, radius=0.3, max_speed=1.0, dt=0.1), 1000, every=5)
    fig = nsb.plot(rec)
    ax = fig.axes[0]
    paths = ax.collections[0].get_segments()
    assert len(paths) == 8 and np.array_equal(paths[3], rec.positions[:, 3, :])
    lines = {line.get_label(): line for line in ax.get_lines()}
    assert np.array_equal(lines["goals"].get_xdata(), goals[:, 0])
    assert "8 robots, 8 reached" in ax.get_title()
    with pytest.raises(ValueError, match="only the 'trajectory' figure"):
        nsb.plot(rec, "velocity")
