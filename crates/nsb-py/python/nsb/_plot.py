"""The paper's figures of a simulated run, drawn with matplotlib.

matplotlib is imported only when :func:`plot` is called, so ``import nsb``
works without it (install it with ``pip install nsb[plot]``).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, Optional, Sequence, Union, cast

import numpy as np

from . import _frame as frame
from ._nsb import Obstacle, Result, TaskTrace
from ._swarm import SwarmRecord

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
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize="small")
    ax.grid(True, alpha=0.3)


def _nothing(ax: Axes, reason: str) -> None:
    """Says in the panel why it shows no data."""
    ax.text(0.5, 0.5, f"Nothing to plot:\n{reason}.", transform=ax.transAxes,
            ha="center", va="center", fontsize="small")


def _speed(v: np.ndarray) -> np.ndarray:
    """Row norms of `v` (n × 2) without overflow where the norm is finite."""
    with np.errstate(over="ignore", invalid="ignore"):
        return np.hypot(v[:, 0], v[:, 1])


def _time_axis(ax: Axes, runs: list[Result]) -> None:
    """The time axis over the sample times an axis can show."""
    t = np.concatenate([np.asarray(r.t, dtype=float) for r in runs])
    t = t[frame.in_limit(t)]
    if len(t):
        limits = frame.padded(float(t.min()), float(t.max()), 0.05, 1e-9)
        if limits is not None:
            ax.set_xlim(*limits)


def _y_axis(ax: Axes, values: list[np.ndarray], lines: list[float]) -> Optional[tuple[float, float]]:
    """Fits the y axis to the curves' `values` and the reference `lines` near
    them (see ``_frame.value_range``); says so in the panel if there are
    values but none can be drawn."""
    limits = frame.value_range(values, lines)
    ax.set_ylim(*(limits or (0.0, 1.0)))
    some = any(np.any(~np.isnan(np.asarray(v, dtype=float))) for v in values)
    if some and not any(frame.in_limit(v).any() for v in values):
        _nothing(ax, f"no value finite and within ±{frame.LIMIT:g}")
    return limits


def _hline(ax: Axes, y: float, limits: Optional[tuple[float, float]], label: str, **style: Any) -> None:
    """A reference line, or only its legend entry if it is off the scale."""
    if limits is not None and limits[0] <= y <= limits[1]:
        ax.axhline(y, label=label, **style)
    else:
        ax.plot([], [], label=f"{label} (off the scale)", **style)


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


def _trajectory_window(runs: list[Result]) -> Optional[frame.Box]:
    """What the trajectory panel shows, as the SVG plots of ``nsb run``: the
    runs' bounding box, plus the goal and whatever of the detection zones lies
    within ``REACH`` of it, padded by 4 %; None if nothing can be drawn."""
    first = runs[0]
    points = [np.asarray(first.scenario.start, dtype=float).reshape(1, 2)]
    for run in runs:
        points += [run.p, np.asarray(run.final_position, dtype=float).reshape(1, 2)]
    box = frame.bounds(np.vstack(points))
    if box is None:
        return None
    reach = frame.grown(box, max(frame.size(box), frame.REACH))
    context = [np.array([[box[0], box[2]], [box[1], box[3]]])]
    goal = first.scenario.goal
    if frame.inside(reach, goal):
        context.append(np.asarray(goal, dtype=float).reshape(1, 2))
    longest = max(runs, key=len)
    for i, t in enumerate(first.tasks):
        o = t.task
        if not isinstance(o, Obstacle):
            continue
        zone = o.outline(o.thr)
        context.append(frame.clip(zone, reach))
        path = longest.tasks[i].centre
        if path is not None and np.any(o.velocity != 0) and len(path):
            with np.errstate(over="ignore", invalid="ignore"):
                for c in path:
                    context.append(frame.clip(zone + (c - path[0]), reach))
    window = frame.bounds(np.vstack(context))
    if window is None:
        return None
    x = frame.padded(window[0], window[1], 0.04, 0.5)
    y = frame.padded(window[2], window[3], 0.04, 0.5)
    if x is None or y is None:
        return None
    return (x[0], x[1], y[0], y[1])


def _trajectory(ax: Axes, runs: list[Result]) -> None:
    """Fig. 5a, 6, 7a: the path, start, goal, and each obstacle's zones.

    Every shape is drawn from ``Obstacle.outline``: the body filled, the
    forbidden zone (σ < d) dashed, the detection zone (σ < thr) dotted; a
    moving obstacle also with its centre's path and its forbidden zone where
    the longest run ended. The window is chosen from the runs (see
    ``_trajectory_window``) and everything is cut to a box around it.
    """
    import matplotlib.patches as mpatches

    window = _trajectory_window(runs)
    if window is None:
        _nothing(ax, f"no position of the runs is finite and within ±{frame.LIMIT:g} cm")
        _finish(ax, "x [cm]", "y [cm]", "Trajectory")
        return
    # Lines reach past the axes (matplotlib clips them exactly) but no farther
    # than one window size, so that pixel coordinates stay small.
    near = frame.grown(window, frame.size(window))
    first = runs[0]
    longest = max(runs, key=len)
    for i, t in enumerate(first.tasks):
        o = t.task
        if not isinstance(o, Obstacle):
            continue
        body = o.outline()
        if o.shape == "segment":
            b = frame.clip(body, near)
            ax.plot(b[:, 0], b[:, 1], color="0.35", lw=3)
        elif o.shape == "polygon" or o.radius > 0:
            filled = frame.fill(body, near)
            if filled is not None:
                ax.add_patch(mpatches.Polygon(filled, closed=True, color="0.6", alpha=0.6))
        forbidden, detection = o.outline(o.d), o.outline(o.thr)
        f, z = frame.clip(forbidden, near), frame.clip(detection, near)
        ax.plot(f[:, 0], f[:, 1], color="tab:red", ls="--", label=f"{t.name}: d = {o.d:g}")
        ax.plot(z[:, 0], z[:, 1], color="tab:orange", ls=":", label=f"{t.name}: thr = {o.thr:g}")
        if o.shape == "circle" and frame.inside(near, o.centre):
            ax.plot(*o.centre, "k+", ms=10)
        path = longest.tasks[i].centre
        if path is not None and np.any(o.velocity != 0) and len(path):
            c = frame.clip(path, near)
            ax.plot(c[:, 0], c[:, 1], color="0.35", ls=":", lw=1.5,
                    label=f"{t.name}: path of its centre")
            with np.errstate(over="ignore", invalid="ignore"):
                end = frame.clip(forbidden + (path[-1] - path[0]), near)
            ax.plot(end[:, 0], end[:, 1], color="tab:red", ls=":", lw=1)
    for run in runs:
        label = run.scheme.upper() + ("" if run.outcome == "reached" else f" ({run.outcome})")
        p = frame.clip(run.p, near)
        ax.plot(p[:, 0], p[:, 1], lw=1.5, label=label)
    for point, style, label in ((first.scenario.start, "ko", "start"), (first.scenario.goal, "k*", "goal")):
        size = 5 if label == "start" else 10
        if frame.inside(near, point):
            ax.plot(*point, style, ms=size, label=label)
        else:
            ax.plot([], [], style, ms=size, label=f"{label} (off the plot)")
    # The window as the data limits, not as fixed view limits: matplotlib
    # then widens one axis to the equal aspect (fixed limits cannot be).
    ax.dataLim.set_points(np.array([[window[0], window[2]], [window[1], window[3]]]))
    ax.margins(0)
    ax.autoscale(True)
    ax.set_aspect("equal", adjustable="datalim")
    _finish(ax, "x [cm]", "y [cm]", "Trajectory")


def _wheels(ax: Axes, runs: list[Result]) -> None:
    """A unicycle's wheel ground speeds, after the wheel limit."""
    values = []
    for run in runs:
        if run.wheels is None:
            raise ValueError("kind: 'wheels' needs a unicycle run (scenario model \"unicycle\")")
        prefix = f"{run.scheme.upper()} " if len(runs) > 1 else ""
        left, right = run.wheels[:, 0], run.wheels[:, 1]
        ax.plot(frame.shown(run.t), frame.shown(left), lw=1.2, label=f"{prefix}left wheel")
        ax.plot(frame.shown(run.t), frame.shown(right), lw=1.2, ls="--",
                label=f"{prefix}right wheel")
        values += [left, right]
    _time_axis(ax, runs)
    _y_axis(ax, values, [])
    _finish(ax, "t [s]", "wheel speed [cm/s]", "Wheel speeds")


def _velocity(ax: Axes, runs: list[Result]) -> None:
    """Fig. 7b: the speed each active task proposes and the commanded speed."""
    values = []
    for run in runs:
        prefix = f"{run.scheme.upper()} " if len(runs) > 1 else ""
        t_axis = frame.shown(run.t)
        for t in run.tasks:
            # An inactive task's proposal is not used: leave a gap there.
            speed = np.where(t.active, _speed(t.velocity), np.nan)
            ax.plot(t_axis, frame.shown(speed), lw=1, label=f"{prefix}{t.name} ‖v_i‖ (active)")
            values.append(speed)
        command = _speed(run.v)
        ax.plot(t_axis, frame.shown(command), lw=2, label=f"{prefix}command ‖v‖")
        values.append(command)
    _time_axis(ax, runs)
    _y_axis(ax, values, [])
    _finish(ax, "t [s]", "speed [cm/s]", "Velocities")


def _distance(ax: Axes, runs: list[Result], task: int | str | None) -> None:
    """Fig. 8: clearance σ1 to the obstacle against time, with d and thr."""
    values = []
    for run in runs:
        t = _obstacle(run, task)
        sigma = t.sigma
        ax.plot(frame.shown(run.t), frame.shown(sigma), lw=1.5,
                label=f"{run.scheme.upper()} σ ({t.name})")
        values.append(sigma)
    o = cast(Obstacle, _obstacle(runs[0], task).task)
    _time_axis(ax, runs)
    limits = _y_axis(ax, values, [o.d, o.thr])
    _hline(ax, o.d, limits, f"d = {o.d:g}", color="tab:red", ls="--")
    _hline(ax, o.thr, limits, f"thr = {o.thr:g}", color="tab:orange", ls=":")
    _finish(ax, "t [s]", "clearance σ [cm]", "Distance to the obstacle")


def _angles(ax: Axes, runs: list[Result], task: int | str | None) -> None:
    """Fig. 9: θ (eq. 17) and rng (eq. 18) against time."""
    values = []
    for run in runs:
        t = _obstacle(run, task)
        prefix = f"{run.scheme.upper()} " if len(runs) > 1 else ""
        # Obstacle traces always carry θ and rng (NaN where θ is undefined).
        theta, rng = cast(np.ndarray, t.theta), cast(np.ndarray, t.rng)
        ax.plot(frame.shown(run.t), frame.shown(theta), lw=1.5, label=f"{prefix}θ")
        ax.plot(frame.shown(run.t), frame.shown(rng), lw=1.5, ls="--", label=f"{prefix}rng")
        values += [theta, rng]
    _time_axis(ax, runs)
    _y_axis(ax, values, [])
    _finish(ax, "t [s]", "angle [rad]", "θ and rng")


def _activation(ax: Axes, runs: list[Result], task: int | str | None) -> None:
    """Fig. 10: the avoidance task's activation and the speed it proposes."""
    values = []
    for run in runs:
        t = _obstacle(run, task)
        prefix = f"{run.scheme.upper()} " if len(runs) > 1 else ""
        speed = np.where(t.active, _speed(t.velocity), 0.0)
        activation = t.activation
        ax.step(frame.shown(run.t), frame.shown(activation), where="post", lw=1.5,
                label=f"{prefix}activation")
        ax.plot(frame.shown(run.t), frame.shown(speed), lw=1,
                label=f"{prefix}‖v_{t.name}‖ when active [cm/s]")
        values += [activation, speed]
    _time_axis(ax, runs)
    _y_axis(ax, values, [])
    _finish(ax, "t [s]", "activation / speed", "Obstacle avoidance activation")


def _swarm(record: SwarmRecord, kind: str, ax: Axes | None) -> Figure:
    """Every robot's path, its goal and where it ended (a disc of its radius)."""
    if kind not in ("all", "trajectory"):
        raise ValueError(f"kind: a swarm record has only the 'trajectory' figure, got {kind!r}")
    plt = _pyplot()
    from matplotlib.collections import EllipseCollection, LineCollection

    if ax is None:
        fig, ax = plt.subplots(figsize=(7, 7), layout="constrained")
    p = record.positions
    paths = np.transpose(p, (1, 0, 2))  # (n, frames, 2)
    ax.add_collection(LineCollection(list(paths), linewidths=0.6, alpha=0.7, label="paths"))
    ax.plot(p[0, :, 0], p[0, :, 1], ".", ms=2, color="0.4", label="starts")
    ax.plot(record.goals[:, 0], record.goals[:, 1], "x", ms=3, color="tab:green", label="goals")
    d = 2 * record.radii
    ax.add_collection(EllipseCollection(d, d, np.zeros_like(d), units="xy", offsets=p[-1],
                                        offset_transform=ax.transData, facecolors="none",
                                        edgecolors="tab:red", linewidths=0.6))
    ax.set_aspect("equal")
    ax.autoscale_view()
    r = record.report
    _finish(ax, "x", "y", f"{r['robots']} robots, {r['reached']} reached, step {record.steps[-1]}, "
                          f"{r['contact_pair_steps']} contact pair-steps")
    return cast("Figure", ax.figure)


def plot(
    result: Results | SwarmRecord,
    kind: str = "all",
    *,
    ax: Axes | None = None,
    task: int | str | None = None,
) -> Figure:
    """Draws one of the paper's figures (or all of them) for a simulated run.

    Args:
        result: An ``nsb.Result`` from :func:`nsb.simulate`, or a sequence of
            them (e.g. one per scheme) to compare on the same axes, or an
            ``nsb.SwarmRecord`` from :func:`nsb.record` (its one figure,
            ``"trajectory"``: every robot's path, goal and final disc).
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

    Any run draws, whatever its numbers: the trajectory shows the runs and
    whatever of the goal and the detection zones lies near them (a zone of
    radius 1e308 adds nothing), each time-series panel a range fitted to its
    values, and values that no axis can show (not finite, or beyond ±1e15)
    are left out, with a note where nothing is left; a reference line far off
    the scale (``thr = 1e308``) appears in the legend only.

    Returns:
        The matplotlib Figure drawn into.

    Raises:
        ValueError: Unknown ``kind``, ``task`` names no obstacle, or
            ``"wheels"`` for a run that is not a unicycle's.
        TypeError: ``result`` is not a Result or a sequence of them.
        ImportError: matplotlib is not installed.
    """
    if isinstance(result, SwarmRecord):
        return _swarm(result, kind, ax)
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
