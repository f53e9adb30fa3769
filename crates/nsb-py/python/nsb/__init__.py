"""nsb: Null-Space-based Behavioural control for mobile robots, from Python.

The Rust core (``nsb-core``) and scenario library (``nsb-scenario``) behind a thin
NumPy interface:

- :class:`Goal`, :class:`Obstacle` (points, circles, walls, boxes; moving or
  not), :class:`WallFollow`: the built-in tasks (eq. 10-22 of the paper);
- :class:`Controller`: prioritised tasks combined by ``"nsb"``, ``"nsb-strict"``,
  ``"lcs"`` or ``"msc"``; ``step``, ``step_detailed``, ``step_many``;
- :class:`Scenario`, :class:`TeamScenario`, :class:`SwarmScenario`: the TOML
  scenario files of the ``nsb`` command line (:func:`load` reads any kind);
- :func:`simulate`: one closed-loop run as NumPy arrays (:class:`Result`);
- :class:`Swarm`: thousands of robots, one NSB stack each, stepped in Rust
  (``Swarm.from_scenario(path)`` for a swarm scenario file);
- :func:`sweep`: Monte-Carlo sweeps over random worlds and parameter grids,
  on every core or a Dask cluster (``pip install nsb[dask]``);
- :func:`plot`: the paper's figures with matplotlib (``pip install nsb[plot]``),
  and a swarm's paths from :func:`record`; :func:`animate` the swarm moving
  (GIF, or MP4 with ffmpeg).

Example:
    >>> import nsb
    >>> c = nsb.Controller(
    ...     [nsb.Obstacle((20, -5), d=8, thr=10, gain=10), nsb.Goal((40, -3), max_speed=5)],
    ...     scheme="nsb", speed_limit=5)
    >>> c.step([0.0, 0.0]).round(3)
    array([ 4.986, -0.374])
"""

from ._nsb import (
    DEFAULTS,
    Controller,
    Goal,
    NsbError,
    Obstacle,
    Result,
    Scenario,
    ScenarioError,
    Step,
    Swarm,
    SwarmScenario,
    TaskStep,
    Tasks,
    TeamScenario,
    TaskTrace,
    WallFollow,
    __version__,
    load,
    simulate,
)
from ._animate import animate
from ._plot import plot
from ._swarm import SwarmRecord, record
from ._sweep import SweepResult, sweep

__all__ = [
    "DEFAULTS",
    "Controller",
    "Goal",
    "NsbError",
    "Obstacle",
    "Result",
    "Scenario",
    "ScenarioError",
    "Step",
    "Swarm",
    "SwarmRecord",
    "SwarmScenario",
    "SweepResult",
    "TaskStep",
    "Tasks",
    "TeamScenario",
    "TaskTrace",
    "WallFollow",
    "__version__",
    "animate",
    "load",
    "plot",
    "record",
    "simulate",
    "sweep",
]
