"""A swarm's run recorded every few steps, for :func:`nsb.plot`."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from ._nsb import Swarm


@dataclass(frozen=True)
class SwarmRecord:
    """Positions of a :class:`Swarm` sampled during a run (from :func:`record`).

    Attributes:
        steps: The step of each sample (0 is the start), shape (frames,).
        positions: Every robot's position at each sample, shape (frames, n, 2).
        goals: The goals, shape (n, 2).
        radii: The radii, shape (n,).
        outcomes: Each robot's outcome at the end.
        report: The run's report (the dict of :meth:`Swarm.run`).
    """

    steps: np.ndarray
    positions: np.ndarray
    goals: np.ndarray
    radii: np.ndarray
    outcomes: list[str]
    report: dict[str, Any]


def record(swarm: Swarm, max_steps: int, every: int = 1) -> SwarmRecord:
    """Runs ``swarm`` as :meth:`Swarm.run` does, keeping its positions every ``every`` steps.

    The last state is always kept. The swarm is stepped in Rust between
    samples; only the samples cross into Python.

    Args:
        swarm: The swarm, at any step.
        max_steps: The most steps to take (≥ 0); robots still running then are timed out.
        every: Keep one state in ``every`` (≥ 1).

    Returns:
        A :class:`SwarmRecord`.

    Raises:
        ValueError: ``max_steps`` < 0 or ``every`` < 1.
    """
    if max_steps < 0:
        raise ValueError(f"max_steps: must be ≥ 0, got {max_steps}")
    if every < 1:
        raise ValueError(f"every: must be ≥ 1, got {every}")
    steps, frames = [swarm.steps], [swarm.positions]
    taken = 0
    while taken < max_steps:
        # `run` would end the run (time robots out): step one at a time.
        moved = swarm.step()
        if not moved:
            break
        taken += 1
        if taken % every == 0:
            steps.append(swarm.steps)
            frames.append(swarm.positions)
    report = swarm.run(0)
    if steps[-1] != swarm.steps:
        steps.append(swarm.steps)
        frames.append(swarm.positions)
    return SwarmRecord(
        steps=np.array(steps),
        positions=np.stack(frames),
        goals=swarm.goals,
        radii=swarm.radii,
        outcomes=[str(o) for o in swarm.outcomes],
        report=report,
    )
