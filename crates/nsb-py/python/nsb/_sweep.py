"""Monte-Carlo sweeps from Python: :func:`sweep` runs a sweep file
(``docs/sweep-format.md``) in Rust, on this machine's cores or in chunks of
worlds on a Dask cluster, and returns its per-run table and summary."""

from __future__ import annotations

import os
from dataclasses import dataclass
from typing import Any, Union

import numpy as np

from . import _nsb

#: Columns of the per-run table, in ``runs.csv``'s order (after the grid's).
_FIXED = ("run", "world", "point")
_STRINGS = ("scheme", "outcome")


@dataclass(frozen=True)
class SweepResult:
    """What :func:`sweep` returns.

    Attributes:
        runs: The per-run table as NumPy columns, named as in ``runs.csv``
            (``run``, ``world``, ``point``, one column per grid field,
            ``scheme``, ``obstacles``, ``redraws``, ``reached_goal``,
            ``time_to_goal``, ``path_length``, ``min_clearance``,
            ``time_in_forbidden``, ``forbidden_entries``,
            ``first_detection_time``, ``first_forbidden_time``, ``steps``,
            ``outcome``, ``switches``); a missing value (``null`` in JSON) is NaN.
        summary: One dict per grid point and scheme, the ``groups`` of
            ``summary.json`` (``success_rate``, ``success_ci95``, ...).
        info: The sweep's ``worlds``, ``points``, ``runs``, ``seed``,
            ``name``, ``schemes`` and ``grid`` (a list of ``(field, values)``).
    """

    runs: dict[str, np.ndarray]
    summary: list[dict[str, Any]]
    info: dict[str, Any]

    def __len__(self) -> int:
        return len(self.runs["run"])

    def to_pandas(self) -> Any:
        """The per-run table as a ``pandas.DataFrame`` (needs pandas).

        Raises:
            ImportError: pandas is not installed.
        """
        import pandas as pd  # type: ignore[import-untyped, unused-ignore]

        return pd.DataFrame(self.runs)


def _source(spec: Union[str, "os.PathLike[str]"]) -> tuple[str, str]:
    """The text and origin of ``spec``: a path (``os.PathLike``, or a ``str``
    without a newline) or the TOML text itself (a ``str`` with newlines)."""
    if isinstance(spec, str) and "\n" in spec:
        return spec, "<string>"
    if isinstance(spec, (str, os.PathLike)):
        path = os.fspath(spec)
        return _nsb._sweep_read(path), path
    raise TypeError(f"spec: expected a path or the TOML text, got {type(spec).__name__}")


def _chunk(text: str, origin: str, start: int, stop: int, jobs: int | None, force: bool) -> dict[str, Any]:
    """Worlds ``start..stop`` run in Rust (the GIL released): what a Dask worker runs."""
    return _nsb._sweep_run(text, origin, start, stop, jobs, force)


def _join(parts: list[dict[str, Any]]) -> dict[str, np.ndarray]:
    """Chunks' columns joined in the order given (chunks in world order)."""
    out: dict[str, np.ndarray] = {}
    for key in parts[0]:
        if key in _STRINGS:
            out[key] = np.array([x for p in parts for x in p[key]], dtype=str)
        else:
            out[key] = np.concatenate([np.asarray(p[key]) for p in parts])
    return out


def sweep(
    spec: Union[str, "os.PathLike[str]"],
    jobs: int | None = None,
    client: Any = None,
    chunk: int = 250,
    force: bool = False,
) -> SweepResult:
    """Runs every (world × grid point × scheme) of a sweep file.

    The runs are the ones ``nsb sweep`` makes, bit for bit: world ``k``
    depends only on the master seed and ``k``, so neither ``jobs`` nor
    ``client`` nor ``chunk`` changes a single value.

    Args:
        spec: The sweep file: a path, or its TOML text (a ``str`` with newlines).
        jobs: Threads per run of Rust (default: every core of the machine it
            runs on; with a ``client``, of each worker).
        client: A ``dask.distributed.Client``: the worlds are split into
            chunks of ``chunk`` worlds, each run in Rust on a worker, and
            joined in world order. ``None`` runs here.
        chunk: Worlds per Dask task (≥ 1).
        force: Run more than the stated limit of runs (1 000 000).

    Returns:
        A :class:`SweepResult`: the per-run columns, the summary and the sweep's shape.

    Raises:
        ScenarioError: The file is invalid; the message is
            "<file>:<line>:<col>: <field>: <problem>".
        OSError: The file cannot be read.
        ValueError: ``jobs`` or ``chunk`` is below 1.
    """
    if jobs is not None and jobs < 1:
        raise ValueError(f"jobs: must be ≥ 1, got {jobs}")
    if chunk < 1:
        raise ValueError(f"chunk: must be ≥ 1, got {chunk}")
    text, origin = _source(spec)
    info = dict(_nsb._sweep_info(text, origin, force))
    worlds = int(info["worlds"])
    if client is None:
        parts = [_chunk(text, origin, 0, worlds, jobs, force)]
    else:
        bounds = [(a, min(a + chunk, worlds)) for a in range(0, worlds, chunk)]
        futures = [client.submit(_chunk, text, origin, a, b, jobs, force, pure=False) for a, b in bounds]
        parts = client.gather(futures)
    runs = _join(parts)
    summary = _nsb._sweep_summary(
        text,
        origin,
        runs["point"].tolist(),
        runs["scheme"].tolist(),
        runs["reached_goal"].tolist(),
        runs["outcome"].tolist(),
        runs["time_to_goal"].tolist(),
        runs["min_clearance"].tolist(),
        runs["forbidden_entries"].tolist(),
        runs["time_in_forbidden"].tolist(),
        runs["switches"].tolist(),
        force,
    )
    return SweepResult(runs=runs, summary=list(summary), info=info)
