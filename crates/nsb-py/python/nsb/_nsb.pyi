# Type stubs of the Rust extension module `nsb._nsb` (checked by `mypy.stubtest nsb`).
import os
from typing import Any, Iterator, Literal, NoReturn, Sequence, final, overload

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = [
    "Controller",
    "Goal",
    "NsbError",
    "Obstacle",
    "Result",
    "Scenario",
    "ScenarioError",
    "Step",
    "Swarm",
    "SwarmScenario",
    "TaskStep",
    "Tasks",
    "TeamScenario",
    "TaskTrace",
    "WallFollow",
    "DEFAULTS",
    "__version__",
    "load",
    "simulate",
    "_sweep_read",
    "_sweep_info",
    "_sweep_run",
    "_sweep_summary",
]

__version__: str
DEFAULTS: dict[str, float]

_SchemeName = Literal["lcs", "msc", "nsb", "nsb-strict"]
_ActivationName = Literal["always", "inside", "geometric", "hysteresis", "smooth", "damper"]
_ReferenceName = Literal["lower_priority", "previous"]
_ShapeName = Literal["circle", "segment", "polygon", "polyline"]
_KindName = Literal["goal", "obstacle", "wall_follow"]
_OutcomeName = Literal["reached", "stuck", "timed_out"]
_RobotOutcomeName = Literal["running", "reached", "stuck", "timed_out", "diverged"]

class NsbError(ValueError): ...
class ScenarioError(NsbError): ...

@final
class Goal:
    def __new__(
        cls,
        target: ArrayLike,
        gain: float = 1.0,
        *,
        max_speed: float | None = None,
        velocity: ArrayLike | None = None,
        weight: float = 1.0,
        dead_band: float = 0.0,
    ) -> Goal: ...
    @property
    def target(self) -> NDArray[np.float64]: ...
    @property
    def gain(self) -> float: ...
    @property
    def max_speed(self) -> float | None: ...
    @property
    def velocity(self) -> NDArray[np.float64]: ...
    @property
    def weight(self) -> float: ...
    @property
    def dead_band(self) -> float: ...

@final
class Obstacle:
    def __new__(
        cls,
        centre: ArrayLike,
        d: float,
        thr: float,
        *,
        radius: float = 0.0,
        gain: float = 1.0,
        activation: _ActivationName = "geometric",
        band: float | None = None,
        reference: _ReferenceName = "lower_priority",
        velocity: ArrayLike | None = None,
        escape: dict[str, float] | None = None,
        weight: float = 1.0,
        dead_band: float = 0.0,
    ) -> Obstacle: ...
    @staticmethod
    def segment(
        a: ArrayLike,
        b: ArrayLike,
        d: float,
        thr: float,
        *,
        radius: float = 0.0,
        gain: float = 1.0,
        activation: _ActivationName = "geometric",
        band: float | None = None,
        reference: _ReferenceName = "lower_priority",
        velocity: ArrayLike | None = None,
        escape: dict[str, float] | None = None,
        weight: float = 1.0,
        dead_band: float = 0.0,
    ) -> Obstacle: ...
    @staticmethod
    def polygon(
        vertices: ArrayLike,
        d: float,
        thr: float,
        *,
        radius: float = 0.0,
        gain: float = 1.0,
        activation: _ActivationName = "geometric",
        band: float | None = None,
        reference: _ReferenceName = "lower_priority",
        velocity: ArrayLike | None = None,
        escape: dict[str, float] | None = None,
        weight: float = 1.0,
        dead_band: float = 0.0,
    ) -> Obstacle: ...
    @staticmethod
    def polyline(
        vertices: ArrayLike,
        d: float,
        thr: float,
        *,
        radius: float = 0.0,
        gain: float = 1.0,
        activation: _ActivationName = "geometric",
        band: float | None = None,
        reference: _ReferenceName = "lower_priority",
        velocity: ArrayLike | None = None,
        escape: dict[str, float] | None = None,
        weight: float = 1.0,
        dead_band: float = 0.0,
    ) -> Obstacle: ...
    @staticmethod
    def from_scan(
        ranges: ArrayLike,
        angle_min: float,
        angle_increment: float,
        range_max: float,
        position: ArrayLike,
        d: float,
        thr: float,
        *,
        heading: float = 0.0,
        k: int = 8,
        gap: float | None = None,
        range_min: float = 0.0,
        radius: float = 0.0,
        gain: float = 1.0,
        activation: _ActivationName = "geometric",
        band: float | None = None,
        reference: _ReferenceName = "lower_priority",
        escape: dict[str, float] | None = None,
        weight: float = 1.0,
        dead_band: float = 0.0,
    ) -> list[Obstacle]: ...
    @property
    def shape(self) -> _ShapeName: ...
    @property
    def vertices(self) -> NDArray[np.float64]: ...
    def outline(self, offset: float = 0.0) -> NDArray[np.float64]: ...
    @property
    def escape(self) -> dict[str, float] | None: ...
    @property
    def centre(self) -> NDArray[np.float64]: ...
    @property
    def d(self) -> float: ...
    @property
    def thr(self) -> float: ...
    @property
    def radius(self) -> float: ...
    @property
    def gain(self) -> float: ...
    @property
    def activation(self) -> _ActivationName: ...
    @property
    def band(self) -> float | None: ...
    @property
    def reference(self) -> _ReferenceName: ...
    @property
    def velocity(self) -> NDArray[np.float64]: ...
    @property
    def weight(self) -> float: ...
    @property
    def dead_band(self) -> float: ...

@final
class WallFollow:
    def __new__(
        cls,
        obstacle: Obstacle,
        speed: float,
        *,
        engage: float | None = None,
        cone: float = 0.5,
        weight: float = 1.0,
        dead_band: float = 0.0,
    ) -> WallFollow: ...
    @property
    def speed(self) -> float: ...
    @property
    def engage(self) -> float: ...
    @property
    def cone(self) -> float: ...
    @property
    def shape(self) -> _ShapeName: ...
    @property
    def vertices(self) -> NDArray[np.float64]: ...
    @property
    def velocity(self) -> NDArray[np.float64]: ...
    @property
    def weight(self) -> float: ...
    @property
    def dead_band(self) -> float: ...

_Task = Goal | Obstacle | WallFollow

@final
class TaskStep:
    @property
    def kind(self) -> _KindName: ...
    @property
    def velocity(self) -> NDArray[np.float64]: ...
    @property
    def active(self) -> bool: ...
    @property
    def activation(self) -> float: ...
    @property
    def sigma(self) -> float: ...
    @property
    def theta(self) -> float | None: ...
    @property
    def rng(self) -> float | None: ...

@final
class Step:
    @property
    def command(self) -> NDArray[np.float64]: ...
    @property
    def tasks(self) -> list[TaskStep]: ...

@final
class Controller:
    def __new__(
        cls,
        tasks: Sequence[_Task],
        scheme: _SchemeName = "nsb",
        speed_limit: float | None = None,
    ) -> Controller: ...
    @staticmethod
    def from_scenario(scenario: Scenario, scheme: _SchemeName = "nsb") -> Controller: ...
    def step(self, p: ArrayLike) -> NDArray[np.float64]: ...
    def step_detailed(self, p: ArrayLike) -> Step: ...
    def step_many(self, points: ArrayLike) -> NDArray[np.float64]: ...
    def advance(self, dt: float) -> None: ...
    def reset(self) -> None: ...
    @property
    def scheme(self) -> _SchemeName: ...
    @scheme.setter
    def scheme(self, scheme: _SchemeName) -> None: ...
    @property
    def speed_limit(self) -> float | None: ...
    @property
    def tasks(self) -> Tasks: ...
    @property
    def last_command(self) -> NDArray[np.float64]: ...
    def __len__(self) -> int: ...
    def __copy__(self) -> Controller: ...
    def __deepcopy__(self, _memo: dict[int, Any]) -> Controller: ...

@final
class Scenario:
    @staticmethod
    def from_toml(path: str | os.PathLike[str]) -> Scenario: ...
    @staticmethod
    def from_str(text: str, origin: str = "<string>") -> Scenario: ...
    @property
    def name(self) -> str: ...
    @property
    def description(self) -> str: ...
    @property
    def origin(self) -> str: ...
    @property
    def schemes(self) -> list[_SchemeName]: ...
    @property
    def model(self) -> Literal["holonomic", "unicycle"]: ...
    @property
    def unicycle(self) -> dict[str, float | None] | None: ...
    @property
    def stall(self) -> dict[str, float] | None: ...
    @property
    def start(self) -> NDArray[np.float64]: ...
    @property
    def goal(self) -> NDArray[np.float64]: ...
    @property
    def speed_limit(self) -> float | None: ...
    @property
    def dt(self) -> float: ...
    @property
    def duration(self) -> float: ...
    @property
    def goal_tolerance(self) -> float: ...
    @property
    def tasks(self) -> Tasks: ...
    @property
    def task_names(self) -> list[str]: ...

@final
class Tasks:
    def __len__(self) -> int: ...
    @overload
    def __getitem__(self, key: int, /) -> _Task: ...
    @overload
    def __getitem__(self, key: slice, /) -> tuple[_Task, ...]: ...
    def __setitem__(self, key: Any, value: Any, /) -> NoReturn: ...
    def __delitem__(self, key: Any, /) -> NoReturn: ...
    def __iter__(self) -> Iterator[_Task]: ...
    def __contains__(self, key: object, /) -> bool: ...
    def __eq__(self, value: object, /) -> bool: ...

@final
class TeamScenario:
    @staticmethod
    def from_toml(path: str | os.PathLike[str]) -> TeamScenario: ...
    @staticmethod
    def from_str(text: str, origin: str = "<string>") -> TeamScenario: ...
    @property
    def name(self) -> str: ...
    @property
    def origin(self) -> str: ...
    @property
    def schemes(self) -> list[_SchemeName]: ...
    @property
    def robots(self) -> int: ...
    @property
    def starts(self) -> NDArray[np.float64]: ...
    @property
    def goal(self) -> NDArray[np.float64]: ...
    @property
    def dt(self) -> float: ...
    @property
    def duration(self) -> float: ...
    @property
    def task_names(self) -> list[str]: ...
    def simulate(self, scheme: _SchemeName) -> dict[str, Any]: ...

@final
class SwarmScenario:
    @staticmethod
    def from_toml(path: str | os.PathLike[str]) -> SwarmScenario: ...
    @staticmethod
    def from_str(text: str, origin: str = "<string>") -> SwarmScenario: ...
    @property
    def name(self) -> str: ...
    @property
    def origin(self) -> str: ...
    @property
    def schemes(self) -> list[_SchemeName]: ...
    @property
    def robots(self) -> int: ...
    @property
    def starts(self) -> NDArray[np.float64]: ...
    @property
    def goals(self) -> NDArray[np.float64]: ...
    @property
    def radii(self) -> NDArray[np.float64]: ...
    @property
    def max_speeds(self) -> NDArray[np.float64]: ...
    @property
    def dt(self) -> float: ...
    @property
    def duration(self) -> float: ...
    @property
    def max_steps(self) -> int: ...
    @property
    def clearance(self) -> float: ...

def load(path: str | os.PathLike[str]) -> Scenario | TeamScenario | SwarmScenario: ...

@final
class TaskTrace:
    @property
    def name(self) -> str: ...
    @property
    def kind(self) -> _KindName: ...
    @property
    def task(self) -> _Task: ...
    @property
    def sigma(self) -> NDArray[np.float64]: ...
    @property
    def velocity(self) -> NDArray[np.float64]: ...
    @property
    def activation(self) -> NDArray[np.float64]: ...
    @property
    def active(self) -> NDArray[np.bool_]: ...
    @property
    def theta(self) -> NDArray[np.float64] | None: ...
    @property
    def rng(self) -> NDArray[np.float64] | None: ...
    @property
    def centre(self) -> NDArray[np.float64] | None: ...

@final
class Result:
    @property
    def scheme(self) -> _SchemeName: ...
    @property
    def scenario(self) -> Scenario: ...
    @property
    def t(self) -> NDArray[np.float64]: ...
    @property
    def p(self) -> NDArray[np.float64]: ...
    @property
    def v(self) -> NDArray[np.float64]: ...
    @property
    def final_position(self) -> NDArray[np.float64]: ...
    @property
    def outcome(self) -> _OutcomeName: ...
    @property
    def stuck(self) -> bool: ...
    @property
    def heading(self) -> NDArray[np.float64] | None: ...
    @property
    def wheels(self) -> NDArray[np.float64] | None: ...
    @property
    def tasks(self) -> list[TaskTrace]: ...
    @property
    def summary(self) -> dict[str, Any]: ...
    def __len__(self) -> int: ...

def simulate(scenario: Scenario, scheme: _SchemeName = "nsb") -> Result: ...

# `nsb.sweep`'s Rust side (python/nsb/_sweep.py).
def _sweep_read(path: str | os.PathLike[str]) -> str: ...
def _sweep_info(text: str, origin: str, force: bool = False) -> dict[str, Any]: ...
def _sweep_run(
    text: str, origin: str, start: int, stop: int, jobs: int | None = None, force: bool = False
) -> dict[str, Any]: ...
def _sweep_summary(
    text: str,
    origin: str,
    point: Sequence[int],
    scheme: Sequence[str],
    reached_goal: Sequence[bool],
    outcome: Sequence[str],
    time_to_goal: Sequence[float],
    min_clearance: Sequence[float],
    forbidden_entries: Sequence[int],
    time_in_forbidden: Sequence[float],
    switches: Sequence[int],
    force: bool = False,
) -> list[dict[str, Any]]: ...

@final
class Swarm:
    def __new__(
        cls,
        starts: ArrayLike,
        goals: ArrayLike,
        *,
        radius: float | ArrayLike,
        max_speed: float | ArrayLike,
        dt: float,
        scheme: _SchemeName = "nsb",
        neighbours: int | None = None,
        clearance: float | None = None,
        detection: float | None = None,
        activation: _ActivationName = "damper",
        band: float | None = None,
        gain: float | None = None,
        escape: float | None = None,
        obstacle_escape: float | None = None,
        reciprocal: bool | None = None,
        inequalities: bool | None = None,
        goal_gain: float | None = None,
        parked: Literal["yield", "hold"] = "yield",
        goal_tolerance: float | None = None,
        speed_limit: bool | None = None,
        stall_window: int | None = None,
        stall_distance: float | None = None,
        jitter: float | None = None,
        jitter_keys: Sequence[int] | NDArray[np.integer[Any]] | None = None,
        obstacles: Sequence[Obstacle] | None = None,
        model: Literal["holonomic", "unicycle"] = "holonomic",
        look_ahead: float | None = None,
        wheel_base: float | None = None,
        max_wheel_speed: float | None = None,
        threads: int | None = None,
    ) -> Swarm: ...
    def step(self) -> bool: ...
    def run(self, max_steps: int) -> dict[str, Any]: ...
    def set_goal(self, i: int, goal: ArrayLike) -> None: ...
    def command(
        self,
        positions: ArrayLike,
        headings: ArrayLike | None = None,
        velocities: ArrayLike | None = None,
        active: Sequence[bool] | None = None,
    ) -> NDArray[np.float64]: ...
    def move_obstacle(self, i: int, obstacle: Obstacle) -> None: ...
    @staticmethod
    def pieces(obstacle: Obstacle) -> int: ...
    @staticmethod
    def gaps(
        dt: float,
        max_speed: float,
        clearance: float | None = None,
        detection: float | None = None,
    ) -> tuple[float, float]: ...
    @property
    def report(self) -> dict[str, Any]: ...
    @property
    def positions(self) -> NDArray[np.float64]: ...
    @property
    def velocities(self) -> NDArray[np.float64]: ...
    @property
    def goals(self) -> NDArray[np.float64]: ...
    @property
    def radii(self) -> NDArray[np.float64]: ...
    @property
    def outcomes(self) -> list[_RobotOutcomeName]: ...
    @property
    def steps(self) -> int: ...
    @property
    def dt(self) -> float: ...
    @property
    def threads(self) -> int | None: ...
    def __len__(self) -> int: ...
    @staticmethod
    def from_scenario(
        scenario: SwarmScenario | str | os.PathLike[str],
        scheme: _SchemeName | None = None,
        threads: int | None = None,
    ) -> Swarm: ...
