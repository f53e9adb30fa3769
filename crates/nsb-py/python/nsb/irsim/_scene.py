"""IR-SIM's objects as what an nsb swarm avoids: discs, polygons, segments."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from .._nsb import Obstacle

# nsb-core's polygons: convex, 3 to 8 vertices; anything else is kept apart
# from edge by edge.
_MAX_VERTICES = 8


@dataclass
class Passive:
    """A circular object the swarm does not drive (a robot with another
    behaviour, a moving or static disc): a robot of the swarm that never
    runs, kept apart from in full with its velocity fed forward."""

    obj: Any


@dataclass
class Outline:
    """A polygon, rectangle or linestring: one or more static nsb shapes
    (``indices`` in the swarm's obstacle list), moved each step if it moves."""

    obj: Any
    indices: list[int]
    closed: bool


def vertices(obj: Any) -> np.ndarray:
    """An object's outline as an (n, 2) array (IR-SIM keeps (2, n))."""
    v = np.asarray(obj.vertices, dtype=float)
    if v.ndim == 2 and v.shape[0] == 2 and v.shape[1] != 2:
        v = v.T
    elif v.ndim == 2 and v.shape == (2, 2):
        v = v.T
    return v


def _convex(v: np.ndarray) -> bool:
    d = np.roll(v, -1, axis=0) - v
    cross = d[:, 0] * np.roll(d, -1, axis=0)[:, 1] - d[:, 1] * np.roll(d, -1, axis=0)[:, 0]
    return bool(np.all(cross > 1e-12) or np.all(cross < -1e-12))


def shapes(obj: Any) -> tuple[list[Obstacle], bool]:
    """The nsb shapes that stand for a non-circular object, and whether the
    outline is closed: one convex polygon if it is one (at most 8 vertices),
    else one segment per edge (a robot outside never needs the inside)."""
    v = vertices(obj)
    closed = obj.shape != "linestring"
    if closed and len(v) > 1 and np.allclose(v[0], v[-1]):
        v = v[:-1]
    if closed and 3 <= len(v) <= _MAX_VERTICES and _convex(v):
        return [Obstacle.polygon(v, 1.0, 2.0)], True
    edges = list(zip(v[:-1], v[1:]))
    if closed and len(v) > 2:
        edges.append((v[-1], v[0]))
    return [Obstacle.segment(a, b, 1.0, 2.0) for a, b in edges], closed


def moves(obj: Any) -> bool:
    """Whether an object may move during a run (not static, has kinematics)."""
    return not getattr(obj, "static", False) and obj.kinematics is not None


def world_velocity(obj: Any) -> np.ndarray:
    """An object's world velocity (vx, vy), zero for static ones."""
    if obj.kinematics is None or getattr(obj, "static", False):
        return np.zeros(2)
    return np.asarray(obj.velocity_xy, dtype=float).reshape(-1)[:2]
