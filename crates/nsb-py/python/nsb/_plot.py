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

KINDS = ("trajectory", "velocity", "distance", "angles", "activation", "wheels")

Results = Union[Result, Sequence[Result]]


def _finish(ax: Axes, xlabel: str, ylabel: str, title: str) -> None:
    """Labels, title, legend and grid: the same finish for every panel."""
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.legend(fontsize="small")
    ax.grid(True, alpha=0.3)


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
    """Fig. 5a, 6, 7a: the path, start, goal, and each obstacle's zones.

    Every shape is drawn from ``Obstacle.outline``: the body filled, the
    forbidden zone (σ < d) dashed, the detection zone (σ < thr) dotted; a
    moving obstacle also with its centre's path and its forbidden zone where
    the longest run ended.
    """
    import matplotlib.patches as mpatches

    first = runs[0]
    longest = max(runs, key=len)
    for i, t in enumerate(first.tasks):
        o = t.task
        if not isinstance(o, Obstacle):
            continue
        body = o.outline()
        if o.shape == "segment":
            ax.plot(body[:, 0], body[:, 1], color="0.35", lw=3)
        elif o.shape == "polygon" or o.radius > 0:
            ax.add_patch(mpatches.Polygon(body, closed=True, color="0.6", alpha=0.6))
        forbidden, detection = o.outline(o.d), o.outline(o.thr)
        ax.plot(forbidden[:, 0], forbidden[:, 1], color="tab:red", ls="--",
                label=f"{t.name}: d = {o.d:g}")
        ax.plot(detection[:, 0], detection[:, 1], color="tab:orange", ls=":",
                label=f"{t.name}: thr = {o.thr:g}")
        if o.shape == "circle":
            ax.plot(*o.centre, "k+", ms=10)
        path = longest.tasks[i].centre
        if path is not None and np.any(o.velocity != 0):
            ax.plot(path[:, 0], path[:, 1], color="0.35", ls=":", lw=1.5,
                    label=f"{t.name}: path of its centre")
            end = forbidden + (path[-1] - path[0])
            ax.plot(end[:, 0], end[:, 1], color="tab:red", ls=":", lw=1)
    for run in runs:
        label = run.scheme.upper() + ("" if run.outcome == "reached" else f" ({run.outcome})")
        ax.plot(run.p[:, 0], run.p[:, 1], lw=1.5, label=label)
    start, goal = first.scenario.start, first.scenario.goal
    ax.plot(*start, "ko", ms=5, label="start")
    ax.plot(*goal, "k*", ms=10, label="goal")
    ax.set_aspect("equal", adjustable="datalim")
    _finish(ax, "x [cm]", "y [cm]", "Trajectory")


def _wheels(ax: Axes, runs: list[Result]) -> None:
    """A unicycle's wheel ground speeds, after the wheel limit."""
    for run in runs:
        if run.wheels is None:
            raise ValueError("kind: 'wheels' needs a unicycle run (scenario model \"unicycle\")")
        prefix = f"{run.scheme.upper()} " if len(runs) > 1 else ""
        ax.plot(run.t, run.wheels[:, 0], lw=1.2, label=f"{prefix}left wheel")
        ax.plot(run.t, run.wheels[:, 1], lw=1.2, ls="--", label=f"{prefix}right wheel")
    _finish(ax, "t [s]", "wheel speed [cm/s]", "Wheel speeds")


def _velocity(ax: Axes, runs: list[Result]) -> None:
    """Fig. 7b: the speed each active task proposes and the commanded speed."""
    for run in runs:
        prefix = f"{run.scheme.upper()} " if len(runs) > 1 else ""
        for t in run.tasks:
            # An inactive task's proposal is not used: leave a gap there.
            speed = np.where(t.active, np.linalg.norm(t.velocity, axis=1), np.nan)
            ax.plot(run.t, speed, lw=1, label=f"{prefix}{t.name} ‖v_i‖ (active)")
        ax.plot(run.t, np.linalg.norm(run.v, axis=1), lw=2, label=f"{prefix}command ‖v‖")
    _finish(ax, "t [s]", "speed [cm/s]", "Velocities")


def _distance(ax: Axes, runs: list[Result], task: int | str | None) -> None:
    """Fig. 8: clearance σ1 to the obstacle against time, with d and thr."""
    for run in runs:
        t = _obstacle(run, task)
        ax.plot(run.t, t.sigma, lw=1.5, label=f"{run.scheme.upper()} σ ({t.name})")
    o = cast(Obstacle, _obstacle(runs[0], task).task)
    ax.axhline(o.d, color="tab:red", ls="--", label=f"d = {o.d:g}")
    ax.axhline(o.thr, color="tab:orange", ls=":", label=f"thr = {o.thr:g}")
    _finish(ax, "t [s]", "clearance σ [cm]", "Distance to the obstacle")


def _angles(ax: Axes, runs: list[Result], task: int | str | None) -> None:
    """Fig. 9: θ (eq. 17) and rng (eq. 18) against time."""
    for run in runs:
        t = _obstacle(run, task)
        prefix = f"{run.scheme.upper()} " if len(runs) > 1 else ""
        # Obstacle traces always carry θ and rng (NaN where θ is undefined).
        ax.plot(run.t, cast(np.ndarray, t.theta), lw=1.5, label=f"{prefix}θ")
        ax.plot(run.t, cast(np.ndarray, t.rng), lw=1.5, ls="--", label=f"{prefix}rng")
    _finish(ax, "t [s]", "angle [rad]", "θ and rng")


def _activation(ax: Axes, runs: list[Result], task: int | str | None) -> None:
    """Fig. 10: the avoidance task's activation and the speed it proposes."""
    for run in runs:
        t = _obstacle(run, task)
        prefix = f"{run.scheme.upper()} " if len(runs) > 1 else ""
        speed = np.where(t.active, np.linalg.norm(t.velocity, axis=1), 0.0)
        ax.step(run.t, t.activation, where="post", lw=1.5, label=f"{prefix}activation")
        ax.plot(run.t, speed, lw=1, label=f"{prefix}‖v_{t.name}‖ when active [cm/s]")
    _finish(ax, "t [s]", "activation / speed", "Obstacle avoidance activation")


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
            θ and rng), ``"activation"`` (fig. 10), ``"wheels"`` (a
            unicycle's wheel speeds), or ``"all"`` (the five figures of the
            paper as panels of one figure, plus the wheel speeds for a
            unicycle). Walls and boxes are drawn with their zones as outlines
            offset by ``d`` and ``thr``, moving obstacles with their paths.
        ax: The matplotlib Axes to draw into; a new figure if None. Not
            allowed with ``kind="all"``.
        task: The obstacle task (index or name) for the distance, angles and
            activation figures; the first obstacle if None.

    Returns:
        The matplotlib Figure drawn into.

    Raises:
        ValueError: Unknown ``kind``, ``task`` names no obstacle, or
            ``"wheels"`` for a run that is not a unicycle's.
        TypeError: ``result`` is not a Result or a sequence of them.
        ImportError: matplotlib is not installed.
    """
    if kind != "all" and kind not in KINDS:
        raise ValueError(f"kind: unknown figure {kind!r}; expected 'all' or one of {', '.join(KINDS)}")
    runs = _as_list(result)
    if kind in ("distance", "angles", "activation"):
        for run in runs:
            _obstacle(run, task)  # refuse a bad `task` before drawing anything
    if kind == "wheels" and any(r.wheels is None for r in runs):
        raise ValueError("kind: 'wheels' needs a unicycle run (scenario model \"unicycle\")")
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
        if all(r.wheels is not None for r in runs):
            _wheels(flat[5], runs)
        else:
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
        "wheels": lambda: _wheels(ax, runs),
    }
    draw[kind]()
    return cast("Figure", ax.figure)
