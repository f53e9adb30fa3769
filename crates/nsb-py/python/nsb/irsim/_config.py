"""The behaviour's parameters from a world YAML's ``behavior:`` mapping."""

from __future__ import annotations

import math
from dataclasses import dataclass, fields
from typing import Any, Optional

from .._nsb import Swarm

# Keys IR-SIM itself reads from a behaviour mapping: accepted, not ours.
_IRSIM_KEYS = {"name", "target_roles"}

_SCHEMES = ("nsb", "nsb-strict", "lcs", "msc")
_SENSING = ("objects", "lidar")


@dataclass(frozen=True)
class Config:
    """Everything the ``nsb`` behaviour takes from ``behavior: {name: 'nsb', ...}``.

    Distances and speeds are in the world's own units (nsb assumes none);
    ``None`` picks the swarm engine's default, derived from the world's step
    time Δt and the robots' max speed V, so the defaults scale with the world:
    clearance ``3 V Δt``, gains ``1/Δt``; detection ``clearance + 6 V Δt``,
    wider than the engine's own ``d + 3 V Δt``: the simulator owns the
    states, its robots move by its kinematics rather than exactly by their
    commands, and the others are sensed, so a neighbour may close on a robot
    faster than the engine's one step of margin assumes.

    Attributes:
        scheme: How each robot combines its tasks: "nsb", "nsb-strict",
            "lcs" or "msc".
        clearance: d, the gap kept beyond contact from robots and obstacles.
        detection: thr, the gap within which something gets a task.
        gain: λ of the keep-apart tasks (at most 1/Δt with the damper rule).
        goal_gain: Λ of the goal task.
        escape: Tangential escape speed as a fraction of max speed, from
            other robots; 0: none. None: 0.25.
        obstacle_escape: The same from obstacles: 1 by default, so that a
            robot whose goal lies behind a long face gets past it (with less,
            it stalls where the goal's pull back along the face balances the
            escape; see nsb_swarm::SwarmOptions::obstacle_escape).
        rule: The keep-apart activation rule: "damper" (default),
            "geometric" (the paper's), "hysteresis", ...
        band: The band of the "hysteresis" and "smooth" rules.
        neighbours: K, the most robots each keeps apart from (≤ 11).
        reciprocal: Two running robots each take half of their avoidance.
        inequalities: Enforce the keep-apart level as half-planes.
        jitter: Deterministic spread of cruising speeds, in [0, 1].
        max_speed: Cruising speed cap; None: the robot's own speed limit
            (an omni robot's smaller component limit).
        look_ahead: A diff robot's look-ahead b; None: a third of its goal
            threshold (at most half its radius), so that the point on the
            goal puts the robot within the threshold.
        sensing: "objects" (IR-SIM's objects, every shape) or "lidar" (only
            what each robot's lidar returns).
        lidar_points: With "lidar": the most scan points kept as obstacles,
            the nearest return of each of this many equal sectors.
        threads: Threads to step with; None: one per core.
    """

    scheme: str = "nsb"
    clearance: Optional[float] = None
    detection: Optional[float] = None
    gain: Optional[float] = None
    goal_gain: Optional[float] = None
    escape: Optional[float] = None
    obstacle_escape: float = 1.0
    rule: str = "damper"
    band: Optional[float] = None
    neighbours: Optional[int] = None
    reciprocal: Optional[bool] = None
    inequalities: Optional[bool] = None
    jitter: Optional[float] = None
    max_speed: Optional[float] = None
    look_ahead: Optional[float] = None
    sensing: str = "objects"
    lidar_points: int = 8
    threads: Optional[int] = None

    @classmethod
    def from_yaml(cls, behavior: dict[str, Any]) -> "Config":
        """The configuration from a ``behavior`` mapping, each value checked.

        Raises:
            ValueError: An unknown key, or a value of the wrong type or out
                of range, named as ``behavior.<key>``.
        """
        known = {f.name for f in fields(cls)}
        values: dict[str, Any] = {}
        for key, value in behavior.items():
            if key in _IRSIM_KEYS:
                continue
            if key not in known:
                raise ValueError(
                    f"behavior.{key}: unknown parameter of the 'nsb' behaviour; "
                    f"expected one of {', '.join(sorted(known))}"
                )
            values[key] = _checked(key, value)
        return cls(**values)

    def swarm_options(self, fastest: Optional[float] = None, dt: Optional[float] = None) -> dict[str, Any]:
        """The keyword arguments of :class:`nsb.Swarm` this configuration sets;
        given the fastest robot's speed and the step time, also the detection
        gap when it is left at ``None`` (``clearance + 6 V Δt``)."""
        kw: dict[str, Any] = {"scheme": self.scheme, "activation": self.rule}
        if self.detection is None and fastest is not None and dt is not None:
            # The engine's clearance (its own default if None), and three
            # more steps of margin on it than the engine's own detection gap.
            clearance, _ = Swarm.gaps(dt, fastest, clearance=self.clearance)
            kw["detection"] = clearance + 6.0 * fastest * dt
        for key in (
            "clearance",
            "detection",
            "gain",
            "goal_gain",
            "escape",
            "obstacle_escape",
            "band",
            "neighbours",
            "reciprocal",
            "inequalities",
            "jitter",
            "threads",
        ):
            value = getattr(self, key)
            if value is not None:
                kw[key] = value
        return kw


def _checked(key: str, value: Any) -> Any:
    where = f"behavior.{key}"
    if key == "scheme":
        if value not in _SCHEMES:
            raise ValueError(f"{where}: {value!r} is not one of {', '.join(_SCHEMES)}")
        return value
    if key == "sensing":
        if value not in _SENSING:
            raise ValueError(f"{where}: {value!r} is not one of {', '.join(_SENSING)}")
        return value
    if key == "rule":
        if not isinstance(value, str):
            raise ValueError(f"{where}: expected a rule name, got {value!r}")
        return value
    if key in ("reciprocal", "inequalities"):
        if not isinstance(value, bool):
            raise ValueError(f"{where}: expected true or false, got {value!r}")
        return value
    if key in ("neighbours", "lidar_points", "threads"):
        least = 0 if key == "neighbours" else 1
        if isinstance(value, bool) or not isinstance(value, int) or value < least:
            raise ValueError(f"{where}: expected a whole number ≥ {least}, got {value!r}")
        return value
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ValueError(f"{where}: expected a number, got {value!r}")
    value = float(value)
    if not math.isfinite(value):
        raise ValueError(f"{where}: must be finite, got {value}")
    if key in ("escape", "obstacle_escape", "jitter"):
        if value < 0:
            raise ValueError(f"{where}: must be ≥ 0, got {value}")
    elif value <= 0:
        raise ValueError(f"{where}: must be > 0, got {value}")
    return value
