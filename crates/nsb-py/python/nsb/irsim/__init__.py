"""nsb as an IR-SIM behaviour: ``import nsb.irsim`` registers ``nsb``.

``pip install 'nsb[irsim]'`` brings IR-SIM (2.12). After ``import nsb.irsim``
a world YAML can give robots of ``omni`` or ``diff`` kinematics either

- ``group_behavior: {name: 'nsb', ...}`` (IR-SIM's group hook: one call
  steps the whole group), or
- ``behavior: {name: 'nsb', ...}`` (per robot: the robots with the same
  kinematics and parameters still share one swarm, stepped once a step),

with the parameters of :class:`Config` (``scheme``, ``clearance``,
``detection``, ``gain``, ``escape``, ``rule``, ``neighbours``, ``sensing``,
...), all in the world's units. One :class:`nsb.Swarm` steps every robot of
the group; each keeps apart from the other robots (their velocities fed
forward, both radii counted), from IR-SIM's obstacles of every shape
(circles, polygons and rectangles, linestrings; moving or not), or, with
``sensing: 'lidar'``, only from what its own lidar returns.

Example:
    >>> import irsim, nsb.irsim
    >>> env = irsim.make(nsb.irsim.world("circle_10_diff.yaml"), headless=True,
    ...                  log_level="ERROR")  # doctest: +SKIP
    >>> while not env.done():  # doctest: +SKIP
    ...     env.step()
"""

from __future__ import annotations

from pathlib import Path
from ._config import Config
from ._driver import Driver, scan_points
from ._register import register

__all__ = ["Config", "Driver", "register", "scan_points", "world", "worlds"]

_WORLDS = Path(__file__).parent / "worlds"


def world(name: str) -> str:
    """The path of a world shipped with nsb (see :func:`worlds`).

    Raises:
        ValueError: No shipped world has that name.
    """
    path = _WORLDS / name
    if not path.is_file():
        raise ValueError(f"world {name!r}: not shipped; expected one of {', '.join(worlds())}")
    return str(path)


def worlds() -> list[str]:
    """The names of the IR-SIM worlds shipped with nsb."""
    return sorted(p.name for p in _WORLDS.glob("*.yaml"))


register()

