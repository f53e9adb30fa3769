"""A swarm run as an animation: GIF (matplotlib's Pillow writer) or MP4 (ffmpeg)."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from ._swarm import SwarmRecord

# The writer matplotlib saves each format with.
WRITERS = {".gif": "pillow", ".mp4": "ffmpeg"}


def writer_available(suffix: str) -> bool:
    """Whether matplotlib can write animations of ``suffix`` (``".gif"`` or ``".mp4"``) here.

    False if matplotlib is not installed, or lacks the writer (Pillow for GIF,
    the ``ffmpeg`` program for MP4).
    """
    name = WRITERS.get(suffix.lower())
    if name is None:
        return False
    try:
        from matplotlib import animation
    except ImportError:
        return False
    return bool(animation.writers.is_available(name))


def animate(
    record: SwarmRecord,
    path: str | os.PathLike[str],
    *,
    fps: int = 20,
    dpi: int = 80,
    size: float = 5.0,
) -> Path:
    """Writes the robots of a recorded swarm run moving, one frame per kept state.

    Each robot is a disc of its radius at its position, its goal a cross;
    the view holds every kept position and goal at one scale.

    Args:
        record: A :class:`SwarmRecord` from :func:`nsb.record` (keep fewer
            states, ``every=k``, for a shorter file).
        path: The file to write: ``.gif`` (matplotlib's Pillow writer) or
            ``.mp4`` (matplotlib's ffmpeg writer, which needs the ``ffmpeg``
            program).
        fps: Frames per second (≥ 1).
        dpi: Resolution of each frame (≥ 1).
        size: The figure's side, in inches (> 0).

    Returns:
        The path written.

    Raises:
        ValueError: ``path`` ends in neither ``.gif`` nor ``.mp4``, or a
            number is out of range.
        RuntimeError: matplotlib has no writer for the format here (see
            :func:`writer_available`).
        ImportError: matplotlib is not installed.
    """
    out = Path(path)
    suffix = out.suffix.lower()
    if suffix not in WRITERS:
        raise ValueError(f"path: {out.name!r} must end in .gif or .mp4")
    if fps < 1 or dpi < 1 or not size > 0:
        raise ValueError(f"fps and dpi must be ≥ 1 and size > 0, got {fps}, {dpi}, {size}")
    from ._plot import _pyplot

    plt = _pyplot()
    from matplotlib import animation
    from matplotlib.collections import EllipseCollection

    if not animation.writers.is_available(WRITERS[suffix]):
        need = "Pillow (pip install pillow)" if suffix == ".gif" else "the ffmpeg program"
        raise RuntimeError(f"matplotlib cannot write {suffix} here: its {WRITERS[suffix]!r} writer needs {need}")
    p = record.positions
    finite = p[np.isfinite(p).all(axis=2)]
    points = np.concatenate([finite.reshape(-1, 2), record.goals])
    reach = float(np.max(record.radii, initial=0.0))
    lo, hi = points.min(axis=0) - reach, points.max(axis=0) + reach
    pad = 0.03 * float(max(hi - lo)) + 1e-9
    fig, ax = plt.subplots(figsize=(size, size), layout="constrained")
    ax.set_xlim(lo[0] - pad, hi[0] + pad)
    ax.set_ylim(lo[1] - pad, hi[1] + pad)
    ax.set_aspect("equal")
    ax.plot(record.goals[:, 0], record.goals[:, 1], "x", ms=3, color="tab:green")
    d = 2 * record.radii
    discs = EllipseCollection(d, d, np.zeros_like(d), units="xy", offsets=p[0],
                              offset_transform=ax.transData, facecolors="tab:blue",
                              edgecolors="k", linewidths=0.3, alpha=0.8)
    ax.add_collection(discs)
    title = ax.set_title("")

    def frame(k: int) -> tuple:
        discs.set_offsets(p[k])
        title.set_text(f"{len(d)} robots, step {record.steps[k]}")
        return discs, title

    movie = animation.FuncAnimation(fig, frame, frames=len(p), blit=False)
    try:
        movie.save(out, writer=WRITERS[suffix], fps=fps, dpi=dpi)
    finally:
        plt.close(fig)
    return out
