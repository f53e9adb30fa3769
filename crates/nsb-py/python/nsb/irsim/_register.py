"""The ``nsb`` behaviour in IR-SIM's registries (group and per robot)."""

from __future__ import annotations

from typing import Any, Optional

import numpy as np

from ._config import Config
from ._driver import Driver

_KINEMATICS = ("omni", "diff")
_registered = False


class GroupBehavior:
    """IR-SIM's group hook: built once per group, called once per step.

    The parameters are read on the first step, not here: IR-SIM logs an
    exception raised while it builds a behaviour and leaves the robots
    standing, where one raised by a step reaches the caller.
    """

    def __init__(self, members: list[Any], **behavior: Any) -> None:
        self.behavior = behavior
        self.driver: Optional[Driver] = None

    def __call__(self, members: list[Any], **behavior: Any) -> list[np.ndarray]:
        if not members:
            return []
        if self.driver is None:
            config = Config.from_yaml(self.behavior)
            self.driver = Driver(members[0].kinematics, config)
        return self.driver(members)


class RobotBehavior:
    """IR-SIM's per-robot hook. The robots of one world with the same
    kinematics and parameters share one :class:`Driver`: the first robot
    asked in a step has every one's action computed from one snapshot, the
    others get theirs from that."""

    def __init__(self, object_info: Any, **behavior: Any) -> None:
        self.behavior = behavior
        self.config: Optional[Config] = None

    def __call__(self, ego_object: Any, external_objects: Any, **behavior: Any) -> np.ndarray:
        if self.config is None:
            # Read here, not in __init__ (see GroupBehavior).
            self.config = Config.from_yaml(self.behavior)
        env = ego_object._env
        shared = env.__dict__.setdefault("_nsb_irsim", {})
        key = (ego_object.kinematics, self.config)
        entry = shared.get(key)
        count = ego_object._world_param.count
        if entry is None:
            entry = shared[key] = {"driver": Driver(ego_object.kinematics, self.config)}
        served = entry.get("served")
        if entry.get("count") != count or served is None or id(ego_object) in served:
            members = [
                o
                for o in env.objects
                if o.kinematics == ego_object.kinematics
                and o.beh_config.get("name") == "nsb"
                and Config.from_yaml(o.beh_config) == self.config
            ]
            actions = entry["driver"](members)
            entry.update(
                count=count,
                served=set(),
                actions={id(m): a for m, a in zip(members, actions)},
            )
        entry["served"].add(id(ego_object))
        return entry["actions"][id(ego_object)]


def register() -> None:
    """Registers ``nsb`` for omni and diff robots (once; importing
    ``nsb.irsim`` does it)."""
    global _registered
    if _registered:
        return
    from irsim.lib import (  # type: ignore[import-untyped]
        register_behavior_class,
        register_group_behavior_class,
    )

    for kinematics in _KINEMATICS:
        register_group_behavior_class(kinematics, "nsb")(GroupBehavior)
        register_behavior_class(kinematics, "nsb")(RobotBehavior)
    _registered = True
