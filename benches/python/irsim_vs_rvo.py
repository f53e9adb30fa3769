"""nsb against IR-SIM's own behaviours, in IR-SIM, in one process.

Each shipped world of ``nsb.irsim`` (its diff robots) is run headless two
ways: with the ``nsb`` group behaviour and with IR-SIM's per-robot ``rvo``
(the pure-Python sampling RVO of ``irsim/lib/behavior/behavior_methods.py``,
with the parameters of IR-SIM's 50-robot example: vxmax 1, acce 1.5,
factor 1.5).
Counted by IR-SIM: robots arrived and collided (``collision_mode: stop``
freezes a robot that touches anything) and the steps until ``env.done()``
or the cap. Timed: only the behaviour calls (``time.perf_counter`` around
each), as time per robot-step: their total over steps × robots.

Usage: python benches/python/irsim_vs_rvo.py [--quick] [--max-steps N] [--figure PATH]
"""

from __future__ import annotations

import argparse
import os
import platform
import time
from pathlib import Path
from typing import Any, Callable

os.environ.setdefault("MPLBACKEND", "Agg")

import irsim  # noqa: E402
import numpy as np  # noqa: E402
import yaml  # noqa: E402
from irsim.lib.behavior import behavior_registry as registry  # noqa: E402

import nsb.irsim  # noqa: E402
from nsb.irsim import _driver  # noqa: E402

RVO = {"name": "rvo", "vxmax": 1.0, "vymax": 1.0, "acce": 1.5, "factor": 1.5}
WORLDS = ["circle_10.yaml", "obstacles.yaml", "moving.yaml", "circle_50_diff.yaml"]


class Clock:
    """Total seconds spent in the wrapped calls."""

    def __init__(self) -> None:
        self.seconds = 0.0

    def wrap(self, f: Callable[..., Any]) -> Callable[..., Any]:
        def timed(*args: Any, **kwargs: Any) -> Any:
            t = time.perf_counter()
            try:
                return f(*args, **kwargs)
            finally:
                self.seconds += time.perf_counter() - t

        return timed


CLOCK = Clock()


def instrument() -> None:
    """Times nsb's driver and IR-SIM's rvo functions."""
    _driver.Driver.__call__ = CLOCK.wrap(_driver.Driver.__call__)  # type: ignore[method-assign]
    import irsim.lib.behavior.behavior_methods  # noqa: F401  (fills the registry)

    for key in [("diff", "rvo"), ("omni", "rvo")]:
        registry.behaviors_map[key] = CLOCK.wrap(registry.behaviors_map[key])


def world_with(name: str, behaviour: str, out: Path) -> Path:
    """A shipped world with its robots driven by ``behaviour``."""
    world = yaml.safe_load(Path(nsb.irsim.world(name)).read_text())
    for group in world["robot"]:
        own = group.pop("group_behavior", None) or group.pop("behavior", None) or {}
        if behaviour == "nsb":
            group["group_behavior"] = own
        else:
            group["behavior"] = RVO
    path = out / f"{behaviour}_{name}"
    path.write_text(yaml.safe_dump(world))
    return path


def run(path: Path, max_steps: int) -> dict[str, Any]:
    env = irsim.make(str(path), headless=True, log_level="ERROR", seed=1)
    CLOCK.seconds = 0.0
    steps = 0
    while steps < max_steps and not env.done():
        env.step()
        steps += 1
    robots = env.robot_list
    n = len(robots)
    return {
        "robots": n,
        "arrived": sum(bool(r.arrive) for r in robots),
        "collided": sum(bool(r.collision) for r in robots),
        "steps": steps,
        "us_per_robot_step": 1e6 * CLOCK.seconds / max(steps * n, 1),
        "env": env,
    }


def figure(env_nsb: Any, env_rvo: Any, path: str) -> None:
    """The 50-robot circle's paths, nsb beside rvo."""
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(10, 5), sharex=True, sharey=True)
    for ax, env, title in [(axes[0], env_nsb, "nsb"), (axes[1], env_rvo, "IR-SIM rvo")]:
        for r in env.robot_list:
            t = np.array([np.asarray(s).reshape(-1)[:2] for s in r.trajectory])
            ax.plot(t[:, 0], t[:, 1], lw=0.6)
            colour = "red" if r.collision else ("green" if r.arrive else "blue")
            ax.add_patch(plt.Circle(r.state[:2, 0], r.radius * 2, color=colour))
        arrived = sum(bool(r.arrive) for r in env.robot_list)
        collided = sum(bool(r.collision) for r in env.robot_list)
        ax.set_title(f"{title}: {arrived} arrived, {collided} collided")
        ax.set_aspect("equal")
        ax.set_xlim(3, 47)
        ax.set_ylim(3, 47)
    fig.suptitle("IR-SIM's 50-robot circle (diff, radius 0.2, Δt 0.1); final discs drawn ×2")
    fig.tight_layout()
    fig.savefig(path, dpi=72)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--quick", action="store_true", help="circle_10 only, 400 steps")
    parser.add_argument("--max-steps", type=int, default=3000)
    parser.add_argument("--figure", help="save the 50-robot paths here (PNG)")
    args = parser.parse_args()
    instrument()
    worlds = ["circle_10.yaml"] if args.quick else WORLDS
    max_steps = 400 if args.quick else args.max_steps
    behaviours = ["nsb", "rvo"]
    out = Path(os.environ.get("TMPDIR", "/tmp")) / "nsb-irsim-bench"
    out.mkdir(parents=True, exist_ok=True)
    print(f"IR-SIM {irsim.__version__}, nsb {nsb.__version__}, Python {platform.python_version()}")
    print()
    print("| world | behaviour | arrived | collided | steps | behaviour µs per robot-step |")
    print("|---|---|---:|---:|---:|---:|")
    kept: dict[str, Any] = {}
    speed: dict[str, dict[str, float]] = {}
    for name in worlds:
        for b in behaviours:
            r = run(world_with(name, b, out), max_steps)
            speed.setdefault(name, {})[b] = r["us_per_robot_step"]
            if name == "circle_50_diff.yaml":
                kept[b] = r["env"]
            print(
                f"| {name.removesuffix('.yaml')} | {b} | {r['arrived']}/{r['robots']} | "
                f"{r['collided']} | {r['steps']} | {r['us_per_robot_step']:.1f} |"
            )
    print()
    for name, s in speed.items():
        if "nsb" in s and "rvo" in s and s["nsb"] > 0:
            print(f"{name}: nsb {s['rvo'] / s['nsb']:.0f}× faster than rvo per robot-step")
    if args.figure and "nsb" in kept and "rvo" in kept:
        figure(kept["nsb"], kept["rvo"], args.figure)
        print(f"figure: {args.figure}")


if __name__ == "__main__":
    main()
