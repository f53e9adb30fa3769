"""IR-SIM's objects as what an nsb swarm avoids: discs, polygons, segments."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from .._nsb import Obstacle


@dataclass
class Passive:
    """A circular object the swarm does not drive (a robot with another
    behaviour, a moving or static disc): a robot of the swarm that never
    runs, kept apart from in full with its velocity fed forward."""

    obj: Any


@dataclass
class Outline:
    """A polygon, rectangle or linestring: one nsb obstacle, which the swarm
    may hold as several pieces (``indices``), moved each step if it moves."""

    obj: Any
    indices: list[int]


def vertices(obj: Any) -> np.ndarray:
    """An object's outline as an (n, 2) array (IR-SIM keeps (2, n))."""
    v = np.asarray(obj.vertices, dtype=float)
    if v.ndim == 2 and v.shape[0] == 2:
        v = v.T
    return v


def shape(obj: Any) -> Obstacle:
    """The nsb obstacle for a non-circular object: a polygon (convex or not)
    for IR-SIM's polygons and rectangles, a polyline for a linestring. One
    task, so one escape side, per object (a larger one is cut into pieces,
    see ``nsb.Swarm.pieces``)."""
    v = vertices(obj)
    if obj.shape == "linestring":
        return Obstacle.polyline(v, 1.0, 2.0)
    if len(v) > 3 and np.allclose(v[0], v[-1]):
        v = v[:-1]
    return Obstacle.polygon(v, 1.0, 2.0)


def moves(obj: Any) -> bool:
    """Whether an object may move during a run (not static, has kinematics)."""
    return not getattr(obj, "static", False) and obj.kinematics is not None


def world_velocity(obj: Any) -> np.ndarray:
    """An object's world velocity (vx, vy), zero for static ones."""
    if obj.kinematics is None or getattr(obj, "static", False):
        return np.zeros(2)
    return np.asarray(obj.velocity_xy, dtype=float).reshape(-1)[:2]
