"""The shipped IR-SIM worlds run headless with the ``nsb`` behaviour, for
omni and diff robots: every robot arrives and IR-SIM records no collision."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

os.environ.setdefault("MPLBACKEND", "Agg")

import irsim  # type: ignore[import-untyped]  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
import yaml  # noqa: E402

import nsb.irsim  # noqa: E402

# Steps allowed per world: several times what nsb takes (see the README's
# table), far below what a stalled robot would need to be noticed.
WORLDS = {
    "circle_10.yaml": 1000,
    "obstacles.yaml": 1500,
    "moving.yaml": 1500,
    "lidar.yaml": 1000,
    "circle_50_diff.yaml": 3000,
}


def variant(name: str, kinematics: str, tmp_path: Path, **behavior: Any) -> str:
    """A shipped world with its robots' kinematics set (omni robots get
    component limits of the diff robots' forward speed) and behaviour
    parameters added."""
    world = yaml.safe_load(Path(nsb.irsim.world(name)).read_text())
    for group in world["robot"]:
        if group["kinematics"]["name"] != kinematics:
            group["kinematics"] = {"name": kinematics}
            v = abs(float(group["vel_max"][0]))
            group["vel_min"] = [-v, -v]
            group["vel_max"] = [v, v]
        key = "group_behavior" if "group_behavior" in group else "behavior"
        group[key] = {**group[key], **behavior}
    path = tmp_path / f"{kinematics}_{name}"
    path.write_text(yaml.safe_dump(world))
    return str(path)


def run(path: str, steps: int) -> tuple[Any, int]:
    env = irsim.make(path, headless=True, log_level="ERROR", seed=1)
    taken = 0
    while taken < steps and not env.done():
        env.step()
        taken += 1
    return env, taken


def outcome(env: Any) -> tuple[int, int, int]:
    robots = env.robot_list
    return len(robots), sum(r.arrive for r in robots), sum(r.collision for r in robots)


def test_every_world_is_tested() -> None:
    assert set(nsb.irsim.worlds()) == set(WORLDS)


@pytest.mark.parametrize("kinematics", ["omni", "diff"])
@pytest.mark.parametrize("name", sorted(WORLDS))
def test_every_robot_arrives_without_collision(name: str, kinematics: str, tmp_path: Path) -> None:
    env, taken = run(variant(name, kinematics, tmp_path), WORLDS[name])
    n, arrived, collided = outcome(env)
    assert collided == 0, f"{name} ({kinematics}): {collided} collided"
    assert arrived == n, f"{name} ({kinematics}): {arrived} of {n} arrived in {taken} steps"
    # Not vacuous: the robots went somewhere.
    assert taken > 50


def test_per_robot_behaviour_shares_one_swarm_and_matches_the_group_hook(tmp_path: Path) -> None:
    group = variant("circle_10.yaml", "diff", tmp_path)
    world = yaml.safe_load(Path(group).read_text())
    world["robot"][0]["behavior"] = world["robot"][0].pop("group_behavior")
    each = tmp_path / "per_robot.yaml"
    each.write_text(yaml.safe_dump(world))
    env_group, steps_group = run(group, 1000)
    env_each, steps_each = run(str(each), 1000)
    assert outcome(env_each) == (12, 12, 0)
    # Every robot's action comes from one snapshot either way.
    assert steps_each == steps_group
    for a, b in zip(env_group.robot_list, env_each.robot_list):
        assert (a.state == b.state).all()
    shared = env_each.__dict__["_nsb_irsim"]
    assert len(shared) == 1
    (entry,) = shared.values()
    assert len(entry["driver"].swarm) == 12


def test_the_default_look_ahead_lets_a_diff_robot_arrive(tmp_path: Path) -> None:
    # One robot, goal threshold 0.15: a look-ahead point driven to the goal
    # puts the axle within b of it; b must be below the threshold.
    world = {
        "world": {"height": 10, "width": 10, "step_time": 0.1},
        "robot": [
            {
                "kinematics": {"name": "diff"},
                "shape": {"name": "circle", "radius": 0.2},
                "state": [1, 1, 0],
                "goal": [8, 3, 0],
                "goal_threshold": 0.15,
                "behavior": {"name": "nsb"},
            }
        ],
    }
    path = tmp_path / "one.yaml"
    path.write_text(yaml.safe_dump(world))
    env, taken = run(str(path), 400)
    assert outcome(env) == (1, 1, 0), taken
    world["robot"][0]["behavior"]["look_ahead"] = 0.2
    path.write_text(yaml.safe_dump(world))
    with pytest.raises(ValueError, match=r"behavior\.look_ahead: 0\.2 .*goal_threshold 0\.15"):
        run(str(path), 1)


def test_an_omni_robot_is_commanded_in_its_body_frame(tmp_path: Path) -> None:
    # Facing +y, goal along +x: a world-frame command would send it up.
    world = {
        "world": {"height": 10, "width": 10, "step_time": 0.1},
        "robot": [
            {
                "kinematics": {"name": "omni"},
                "shape": {"name": "circle", "radius": 0.2},
                "state": [1, 5, 1.5707963],
                "goal": [6, 5, 0],
                "behavior": {"name": "nsb"},
            }
        ],
    }
    path = tmp_path / "omni.yaml"
    path.write_text(yaml.safe_dump(world))
    env, _ = run(str(path), 10)
    x, y = env.robot_list[0].state[:2, 0]
    assert x > 1.5 and abs(y - 5) < 0.05, (x, y)


@pytest.mark.parametrize("kinematics", ["omni", "diff"])
def test_irsim_default_robots_need_no_tuning(kinematics: str, tmp_path: Path) -> None:
    # IR-SIM's defaults: speed limits [1, 1] (a diff robot turns at most
    # 1 rad/s), goal threshold 0.1; nsb's: nothing but the name.
    world = {
        "world": {"height": 10, "width": 10, "step_time": 0.1},
        "robot": [
            {
                "number": 10,
                "distribution": {"name": "circle", "radius": 4.0, "center": [5, 5]},
                "kinematics": {"name": kinematics},
                "shape": [{"name": "circle", "radius": 0.2}],
                "group_behavior": {"name": "nsb"},
            }
        ],
    }
    path = tmp_path / "defaults.yaml"
    path.write_text(yaml.safe_dump(world))
    env, taken = run(str(path), 1000)
    assert outcome(env) == (10, 10, 0), taken


@pytest.mark.parametrize("name", ["circle_10.yaml", "lidar.yaml"])
def test_the_driver_keeps_the_wider_detection_gap(name: str, monkeypatch: pytest.MonkeyPatch) -> None:
    # The engine's own default is d + 3 V Δt; in a simulator the driver
    # passes d + 6 V Δt (both sensing modes), unless the world sets one.
    import nsb.irsim._driver as driver

    seen: list[dict[str, Any]] = []
    original = driver.Swarm

    def recording(*args: Any, **kw: Any) -> Any:
        seen.append({**kw, "max_speed": float(np.max(kw["max_speed"]))})
        return original(*args, **kw)

    recording.pieces = original.pieces  # type: ignore[attr-defined]
    monkeypatch.setattr(driver, "Swarm", recording)
    run(nsb.irsim.world(name), 1)
    assert seen
    for kw in seen:
        v_dt = kw["max_speed"] * kw["dt"]
        assert kw["detection"] == pytest.approx(3.0 * v_dt + 6.0 * v_dt), kw
