"""The paper's figures of a simulated run, drawn with matplotlib.

matplotlib is imported only when :func:`plot` is called, so ``import nsb``
works without it (install it with ``pip install nsb[plot]``).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, Sequence, Union, cast

import numpy as np

from ._nsb import Obstacle, Result, TaskTrace

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

KINDS = ("trajectory", "velocity", "distance", "angles", "activation")

Results = Union[Result, Sequence[Result]]


def _pyplot() -> Any:
    try:
        import matplotlib.pyplot as plt
    except ImportError as e:  # pragma: no cover - exercised only without matplotlib
        raise ImportError(
            "nsb.plot needs matplotlib: pip install 'nsb[plot]' (or pip install matplotlib)"
        ) from e
    return plt


def _as_list(result: Results) -> list[Result]:
    if isinstance(result, Result):
        return [result]
    runs = list(result)
    if not runs or not all(isinstance(r, Result) for r in runs):
        raise TypeError("result: expected an nsb.Result or a non-empty sequence of them")
    return runs


def _obstacle(run: Result, task: int | str | None) -> TaskTrace:
    """The obstacle task `task` (index or name) of `run`; default the first."""
    tasks = run.tasks
    if task is None:
        for t in tasks:
            if t.kind == "obstacle":
                return t
        raise ValueError("task: the run has no obstacle task to plot")
    if isinstance(task, str):
        names = [t.name for t in tasks]
        if task not in names:
            raise ValueError(f"task: no task named {task!r}; the tasks are {names}")
        chosen = tasks[names.index(task)]
    else:
        if not -len(tasks) <= task < len(tasks):
            raise ValueError(f"task: index {task} out of range for {len(tasks)} tasks")
        chosen = tasks[task]
    if chosen.kind != "obstacle":
        raise ValueError(f"task: {chosen.name!r} is a {chosen.kind}, not an obstacle")
    return chosen


def _trajectory(ax: Axes, runs: list[Result]) -> None:
    """Fig. 5a, 6, 7a: the path, start, goal, and each obstacle's zones."""
    import matplotlib.patches as mpatches

    first = runs[0]
    for t in first.tasks:
        o = t.task
        if not isinstance(o, Obstacle):
            continue
        c = (float(o.centre[0]), float(o.centre[1]))
        if o.radius > 0:
            ax.add_patch(mpatches.Circle(c, o.radius, color="0.6", alpha=0.6))
        ax.add_patch(
            mpatches.Circle(c, o.radius + o.d, fill=False, color="tab:red", ls="--",
                            label=f"{t.name}: d = {o.d:g}")
        )
        ax.add_patch(
            mpatches.Circle(c, o.radius + o.thr, fill=False, color="tab:orange", ls=":",
                            label=f"{t.name}: thr = {o.thr:g}")
        )
        ax.plot(*c, "k+", ms=10)
    for run in runs:
        ax.plot(run.p[:, 0], run.p[:, 1], lw=1.5, label=run.scheme.upper())
    start, goal = first.scenario.start, first.scenario.goal
    ax.plot(*start, "ko", ms=5, label="start")
    ax.plot(*goal, "k*", ms=10, label="goal")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [cm]")
    ax.set_ylabel("y [cm]")
    ax.set_title("Trajectory")
    ax.legend(fontsize="small")
    ax.grid(True, alpha=0.3)


def _velocity(ax: Axes, runs: list[Result]) -> None:
    """Fig. 7b: the speed each active task proposes and the commanded speed."""
    for run in runs:
        prefix = f"{run.scheme.upper()} " if len(runs) > 1 else ""
        for t in run.tasks:
            # An inactive task's proposal is not used: leave a gap there.
            speed = np.where(t.active, np.linalg.norm(t.velocity, axis=1), np.nan)
            ax.plot(run.t, speed, lw=1, label=f"{prefix}{t.name} ‖v_i‖ (active)")
        ax.plot(run.t, np.linalg.norm(run.v, axis=1), lw=2, label=f"{prefix}command ‖v‖")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("speed [cm/s]")
    ax.set_title("Velocities")
    ax.legend(fontsize="small")
    ax.grid(True, alpha=0.3)


def _distance(ax: Axes, runs: list[Result], task: int | str | None) -> None:
    """Fig. 8: clearance σ1 to the obstacle against time, with d and thr."""
    for run in runs:
        t = _obstacle(run, task)
        ax.plot(run.t, t.sigma, lw=1.5, label=f"{run.scheme.upper()} σ ({t.name})")
    o = cast(Obstacle, _obstacle(runs[0], task).task)
    ax.axhline(o.d, color="tab:red", ls="--", label=f"d = {o.d:g}")
    ax.axhline(o.thr, color="tab:orange", ls=":", label=f"thr = {o.thr:g}")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("clearance σ [cm]")
    ax.set_title("Distance to the obstacle")
    ax.legend(fontsize="small")
    ax.grid(True, alpha=0.3)


def _angles(ax: Axes, runs: list[Result], task: int | str | None) -> None:
    """Fig. 9: θ (eq. 17) and rng (eq. 18) against time."""
    for run in runs:
        t = _obstacle(run, task)
        prefix = f"{run.scheme.upper()} " if len(runs) > 1 else ""
        # Obstacle traces always carry θ and rng (NaN where θ is undefined).
        ax.plot(run.t, cast(np.ndarray, t.theta), lw=1.5, label=f"{prefix}θ")
        ax.plot(run.t, cast(np.ndarray, t.rng), lw=1.5, ls="--", label=f"{prefix}rng")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("angle [rad]")
    ax.set_title("θ and rng")
    ax.legend(fontsize="small")
    ax.grid(True, alpha=0.3)


def _activation(ax: Axes, runs: list[Result], task: int | str | None) -> None:
    """Fig. 10: the avoidance task's activation and the speed it proposes."""
    for run in runs:
        t = _obstacle(run, task)
        prefix = f"{run.scheme.upper()} " if len(runs) > 1 else ""
        speed = np.where(t.active, np.linalg.norm(t.velocity, axis=1), 0.0)
        ax.step(run.t, t.activation, where="post", lw=1.5, label=f"{prefix}activation")
        ax.plot(run.t, speed, lw=1, label=f"{prefix}‖v_{t.name}‖ when active [cm/s]")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("activation / speed")
    ax.set_title("Obstacle avoidance activation")
    ax.legend(fontsize="small")
    ax.grid(True, alpha=0.3)


def plot(
    result: Results,
    kind: str = "all",
    *,
    ax: Axes | None = None,
    task: int | str | None = None,
) -> Figure:
    """Draws one of the paper's figures (or all of them) for a simulated run.

    Args:
        result: An ``nsb.Result`` from :func:`nsb.simulate`, or a sequence of
            them (e.g. one per scheme) to compare on the same axes.
        kind: Which figure: ``"trajectory"`` (the paper's fig. 5a, 6, 7a:
            path with the forbidden circle of radius ``d`` and the detection
            circle of radius ``thr``), ``"velocity"`` (fig. 7b), ``"distance"``
            (fig. 8: clearance with ``d`` and ``thr``), ``"angles"`` (fig. 9:
            θ and rng), ``"activation"`` (fig. 10), or ``"all"`` (the five
            as panels of one figure).
        ax: The matplotlib Axes to draw into; a new figure if None. Not
            allowed with ``kind="all"``.
        task: The obstacle task (index or name) for the distance, angles and
            activation figures; the first obstacle if None.

    Returns:
        The matplotlib Figure drawn into.

    Raises:
        ValueError: Unknown ``kind``, or ``task`` names no obstacle.
        TypeError: ``result`` is not a Result or a sequence of them.
        ImportError: matplotlib is not installed.
    """
    if kind != "all" and kind not in KINDS:
        raise ValueError(f"kind: unknown figure {kind!r}; expected 'all' or one of {', '.join(KINDS)}")
    runs = _as_list(result)
    if kind in ("distance", "angles", "activation"):
        for run in runs:
            _obstacle(run, task)  # refuse a bad `task` before drawing anything
    plt = _pyplot()
    if kind == "all":
        if ax is not None:
            raise ValueError("ax: kind='all' draws its own figure; pass ax only with one kind")
        fig, axes = plt.subplots(2, 3, figsize=(15, 8.5), layout="constrained")
        flat = list(axes.flat)
        _trajectory(flat[0], runs)
        _velocity(flat[1], runs)
        has_obstacle = any(t.kind == "obstacle" for t in runs[0].tasks)
        if has_obstacle:
            _distance(flat[2], runs, task)
            _angles(flat[3], runs, task)
            _activation(flat[4], runs, task)
        else:
            for a in flat[2:5]:
                a.set_visible(False)
        flat[5].set_visible(False)
        names = ", ".join(r.scheme.upper() for r in runs)
        fig.suptitle(f"{runs[0].scenario.name}: {names}")
        return fig
    if ax is None:
        fig, ax = plt.subplots(figsize=(7, 5), layout="constrained")
    draw = {
        "trajectory": lambda: _trajectory(ax, runs),
        "velocity": lambda: _velocity(ax, runs),
        "distance": lambda: _distance(ax, runs, task),
        "angles": lambda: _angles(ax, runs, task),
        "activation": lambda: _activation(ax, runs, task),
    }
    draw[kind]()
    return cast("Figure", ax.figure)
