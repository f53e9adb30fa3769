"""One nsb swarm stepping every robot that shares the behaviour.

The simulator owns the states: each step the driver hands IR-SIM's states
to :meth:`nsb.Swarm.command` and turns the commands into IR-SIM actions.
The swarm is built once (on the first step, when every object exists) and
kept, so each robot's tasks keep their state from step to step.
"""

from __future__ import annotations

from typing import Any, Optional

import numpy as np

from .._nsb import Obstacle, Swarm
from . import _scene
from ._config import Config

# With no wheel limit of its own in IR-SIM, the look-ahead model's command
# is handed over exact: the swarm's wheel limit is set above anything a
# command within max speed needs (see nsb_swarm::unlimited_unicycle).
_WHEEL_BASE = 0.3


def speed_limit(obj: Any) -> float:
    """The fastest an object can go in every direction: a diff robot's
    forward limit, an omni robot's smaller component limit."""
    vmax = np.asarray(obj.vel_max, dtype=float).reshape(-1)
    if obj.kinematics == "omni":
        return float(min(vmax[0], vmax[1]))
    return float(vmax[0])


def look_ahead(members: list[Any], config: Config) -> float:
    """The look-ahead b of diff robots: given, else a third of the smallest
    goal threshold (the point on the goal then puts the robot well within
    it, so IR-SIM sees it arrive) and at most half the smallest radius."""
    threshold = min(float(getattr(m, "goal_threshold", 0.1)) for m in members)
    if config.look_ahead is not None:
        if config.look_ahead >= threshold:
            raise ValueError(
                f"behavior.look_ahead: {config.look_ahead:g} is not below the robots' "
                f"goal_threshold {threshold:g}: a diff robot drives the point b ahead "
                "of its axle to the goal, and would stop b from it, never arriving"
            )
        return config.look_ahead
    radius = min(float(m.radius) for m in members)
    return min(threshold / 3.0, radius / 2.0)


def diff_action(obj: Any, v: float, w: float) -> np.ndarray:
    """(v, ω) each clipped at its own limit (see nsb_swarm::Command::clipped:
    scaling both at the turn limit stalls sideways motion)."""
    lo, hi = obj.get_vel_range()
    v = min(max(v, float(lo[0, 0])), float(hi[0, 0]))
    w = min(max(w, float(lo[1, 0])), float(hi[1, 0]))
    return np.array([[v], [w]])


def omni_action(obj: Any, vx: float, vy: float) -> np.ndarray:
    """A world velocity in the omni robot's body frame (IR-SIM 2.12
    commands omni robots in their own frame), within its limits."""
    theta = float(obj.state[2, 0])
    c, s = np.cos(theta), np.sin(theta)
    body = np.array([vx * c + vy * s, -vx * s + vy * c])
    lo, hi = (np.asarray(x, dtype=float).reshape(-1) for x in obj.get_vel_range())
    return np.clip(body, lo[:2], hi[:2]).reshape(2, 1)


def _goal(obj: Any) -> Optional[np.ndarray]:
    g = obj.goal
    if g is None:
        return None
    return np.asarray(g, dtype=float).reshape(-1)[:2]


def _done(obj: Any) -> bool:
    return bool(obj.arrive or obj.collision or getattr(obj, "stop_flag", False))


class Driver:
    """Drives ``members`` (same kinematics, one configuration) with one
    :class:`nsb.Swarm`; every other object is something they avoid.

    Args:
        kinematics: "omni" or "diff".
        config: The behaviour's parameters.
    """

    def __init__(self, kinematics: str, config: Config) -> None:
        if kinematics not in ("omni", "diff"):
            raise ValueError(
                f"behavior nsb: kinematics {kinematics!r} is not supported (omni or diff)"
            )
        self.kinematics = kinematics
        self.config = config
        self.swarm: Optional[Swarm] = None
        self._members: list[Any] = []
        self._passive: list[Any] = []
        self._outlines: list[_scene.Outline] = []
        self._goals: list[Optional[np.ndarray]] = []
        self._b = 0.0
        self._lidar: Optional[list[Swarm]] = None
        self._last: list[list[Optional[np.ndarray]]] = []

    # -- building -----------------------------------------------------------

    def _build(self, members: list[Any]) -> None:
        if self.config.sensing == "lidar":
            self._build_lidar(members)
            return
        ids = {id(m) for m in members}
        everything = [members[0], *members[0].external_objects]
        others = [o for o in everything if id(o) not in ids]
        self._members = list(members)
        self._passive = [o for o in others if o.shape == "circle"]
        shapes: list[Obstacle] = []
        self._outlines = []
        taken = 0
        for o in others:
            if o.shape == "circle" or o.vertices is None:
                continue
            outline = _scene.shape(o)
            pieces = Swarm.pieces(outline)
            self._outlines.append(_scene.Outline(o, list(range(taken, taken + pieces))))
            shapes.append(outline)
            taken += pieces
        robots = self._members + self._passive
        self._b = look_ahead(members, self.config) if self.kinematics == "diff" else 0.0
        starts = np.array([self._point(o) for o in robots]).reshape(-1, 2)
        self._goals = [_goal(m) for m in members]
        goals = [g if g is not None else starts[i] for i, g in enumerate(self._goals)]
        goals += [starts[len(members) + j] for j in range(len(self._passive))]
        radius = np.array([float(o.radius) for o in robots])
        speeds = [self._max_speed(m) for m in members]
        speeds += [max(float(o.max_speed), 1e-3) for o in self._passive]
        kw = self.config.swarm_options(max(speeds), float(members[0]._world_param.step_time))
        if self.kinematics == "diff":
            top = max(speeds)
            kw.update(
                model="unicycle",
                look_ahead=self._b,
                wheel_base=_WHEEL_BASE,
                max_wheel_speed=2.0 * top * (1.0 + _WHEEL_BASE / (2.0 * self._b)),
            )
        self.swarm = Swarm(
            starts,
            np.array(goals).reshape(-1, 2),
            radius=radius,
            max_speed=np.array(speeds),
            dt=float(members[0]._world_param.step_time),
            obstacles=shapes,
            **kw,
        )

    def _max_speed(self, m: Any) -> float:
        limit = speed_limit(m)
        if self.config.max_speed is not None:
            return min(self.config.max_speed, limit)
        return limit

    def _point(self, o: Any) -> np.ndarray:
        """An object's controlled point: the centre, or b ahead of a diff robot's axle."""
        s = np.asarray(o.state, dtype=float).reshape(-1)
        if self._b == 0.0:
            return s[:2]
        return s[:2] + self._b * np.array([np.cos(s[2]), np.sin(s[2])])

    # -- stepping -------------------------------------------------------------

    def __call__(self, members: list[Any]) -> list[np.ndarray]:
        """One action per member, from one snapshot of the world."""
        if not members:
            return []
        built = self.swarm is not None or self._lidar is not None
        if not built or len(members) != len(self._members):
            self._build(members)
        if self._lidar is not None:
            return self._step_lidar(members)
        assert self.swarm is not None
        self._members = list(members)
        robots = self._members + self._passive
        states = np.hstack([o.state[:3] for o in robots]).T.astype(float)
        velocities = self._point_velocities(robots, states)
        active = [not _done(m) and self._goals[i] is not None for i, m in enumerate(members)]
        active += [False] * len(self._passive)
        for i, m in enumerate(members):
            g = _goal(m)
            last = self._goals[i]
            if g is not None and (last is None or g[0] != last[0] or g[1] != last[1]):
                self.swarm.set_goal(i, g)
                self._goals[i] = g
                active[i] = not _done(m)
        for outline in self._outlines:
            if _scene.moves(outline.obj):
                self.swarm.move_obstacle(outline.indices[0], _scene.shape(outline.obj))
        commands = self.swarm.command(
            states[:, :2],
            headings=states[:, 2] if self.kinematics == "diff" else None,
            velocities=velocities,
            active=active,
        )
        return self._actions(members, commands, active)

    def _point_velocities(self, robots: list[Any], states: np.ndarray) -> np.ndarray:
        """The world velocity of each object's controlled point: a diff
        object's `v f + b ω f⊥` (f its heading), an omni object's body-frame
        velocity turned into the world frame, zero for a static one."""
        out = np.zeros((len(robots), 2))
        c, s = np.cos(states[:, 2]), np.sin(states[:, 2])
        for i, o in enumerate(robots):
            if o.kinematics is None or getattr(o, "static", False):
                continue
            v = o.velocity
            if o.kinematics == "diff":
                forward, turn = float(v[0, 0]), float(v[1, 0])
                out[i, 0] = forward * c[i] - self._b * turn * s[i]
                out[i, 1] = forward * s[i] + self._b * turn * c[i]
            else:
                out[i] = _scene.world_velocity(o)
        return out

    def _actions(self, members: list[Any], commands: np.ndarray, active: list[bool]) -> list[np.ndarray]:
        """IR-SIM's action for each member (zero for one that does not run)."""
        out = []
        for i, m in enumerate(members):
            if not active[i]:
                out.append(np.zeros((2, 1)))
            elif self.kinematics == "diff":
                out.append(diff_action(m, float(commands[i, 0]), float(commands[i, 1])))
            else:
                out.append(omni_action(m, float(commands[i, 0]), float(commands[i, 1])))
        return out

    # -- lidar only -----------------------------------------------------------

    def _build_lidar(self, members: list[Any]) -> None:
        """One single-robot swarm per member, whose obstacles are the
        ``lidar_points`` nearest returns of its own scan (one per sector)."""
        self._members = list(members)
        self._b = look_ahead(members, self.config) if self.kinematics == "diff" else 0.0
        self._goals = [_goal(m) for m in members]
        self._lidar = []
        k = self.config.lidar_points
        self._last = [[None] * k for _ in members]
        for i, m in enumerate(members):
            if m.lidar is None:
                raise ValueError(
                    f"behavior.sensing: 'lidar' needs a lidar on every robot; {m.name} has none"
                )
            start = self._point(m)
            own = self._goals[i]
            goal = own if own is not None else start
            speed = self._max_speed(m)
            extra = self.config.swarm_options(speed, float(m._world_param.step_time))
            if self.kinematics == "diff":
                extra.update(
                    model="unicycle",
                    look_ahead=self._b,
                    wheel_base=_WHEEL_BASE,
                    max_wheel_speed=2.0 * speed * (1.0 + _WHEEL_BASE / (2.0 * self._b)),
                )
            parked = [Obstacle(self._parked(m, s), 1.0, 2.0) for s in range(k)]
            self._lidar.append(
                Swarm(
                    [start],
                    [goal],
                    radius=float(m.radius),
                    max_speed=speed,
                    dt=float(m._world_param.step_time),
                    obstacles=parked,
                    **extra,
                )
            )

    def _assign(self, i: int, points: list[np.ndarray]) -> list[Optional[np.ndarray]]:
        """Each point to the slot that held the nearest point last step (so
        a task keeps following the same object, with its escape side), the
        rest to free slots."""
        k = self.config.lidar_points
        last = self._last[i]
        slots: list[Optional[np.ndarray]] = [None] * k
        for p in points:
            free = [s for s in range(k) if slots[s] is None]
            held = [s for s in free if last[s] is not None]
            if held:
                s = min(held, key=lambda s: float(np.hypot(*(last[s] - p))))
                if np.hypot(*(last[s] - p)) < 0.5:
                    slots[s] = p
                    continue
            spare = [s for s in free if last[s] is None] or free
            slots[spare[0]] = p
        self._last[i] = slots
        return slots

    def _parked(self, m: Any, sector: int) -> np.ndarray:
        """Where an unused scan point waits: far beyond any detection distance."""
        s = np.asarray(m.state, dtype=float).reshape(-1)
        return s[:2] + np.array([1e4 + 10.0 * sector, 1e4])

    def _step_lidar(self, members: list[Any]) -> list[np.ndarray]:
        assert self._lidar is not None
        out = []
        k = self.config.lidar_points
        for i, m in enumerate(members):
            swarm = self._lidar[i]
            g = _goal(m)
            last = self._goals[i]
            if g is not None and (last is None or g[0] != last[0] or g[1] != last[1]):
                swarm.set_goal(0, g)
                self._goals[i] = g
            active = not _done(m) and self._goals[i] is not None
            gap = 2.0 * float(m.radius) + (self.config.clearance or 0.0)
            slots = self._assign(i, scan_points(m.lidar, k, gap))
            for s, at in enumerate(slots):
                if at is None:
                    at = self._parked(m, s)
                swarm.move_obstacle(s, Obstacle(at, 1.0, 2.0))
            state = np.asarray(m.state, dtype=float).reshape(-1)
            c = swarm.command(
                state[None, :2],
                headings=state[None, 2] if self.kinematics == "diff" else None,
                velocities=self._point_velocities([m], state[None, :3]),
                active=[active],
            )
            out.extend(self._actions([m], c, [active]))
        return out


def scan_points(lidar: Any, most: int, gap: float) -> list[np.ndarray]:
    """Point obstacles from an IR-SIM lidar's scan, in world coordinates: the
    nearest return of each cluster, the ``most`` nearest clusters, nearest
    first (``nsb.Obstacle.from_scan``, nsb-core's rule: NaN, infinite and
    max-range returns are no obstacle; ``gap`` separates clusters). Beams
    IR-SIM marks invalid are ignored. One point per cluster gives one task,
    and one escape side, per object seen."""
    scan = lidar.get_scan()
    ranges = np.asarray(scan["ranges"], dtype=float).copy()
    if len(ranges) == 0:
        return []
    valid = scan.get("valid")
    if valid is not None:
        ranges[~np.asarray(valid, dtype=bool)] = np.nan
    pose = np.asarray(lidar.state, dtype=float).reshape(-1)
    found = Obstacle.from_scan(
        ranges,
        float(scan["angle_min"]),
        float(scan["angle_increment"]),
        float(scan["range_max"]),
        pose[:2],
        1.0,
        2.0,
        heading=float(pose[2]),
        k=most,
        gap=gap,
        range_min=float(scan.get("range_min", 0.0)),
    )
    return [np.asarray(o.centre, dtype=float) for o in found]
