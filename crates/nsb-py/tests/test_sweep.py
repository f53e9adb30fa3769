"""nsb.sweep: the command line's runs, the same bits for any number of
threads, and the same bits again from chunks of worlds on a Dask
LocalCluster of two worker processes."""

from __future__ import annotations

import csv
import subprocess

import numpy as np
import pytest

import nsb
from conftest import ROOT
from test_scenario import cli

PAPER = (ROOT / "scenarios" / "sweep-paper.toml").read_text()


def small(worlds: int, extra: str = "") -> str:
    """The shipped sweep with ``worlds`` worlds (tests use tens, not thousands)."""
    text = PAPER.replace("worlds = 10000", f"worlds = {worlds}")
    assert text != PAPER
    return text + extra


def assert_same(a: nsb.SweepResult, b: nsb.SweepResult) -> None:
    """Every column equal, bit for bit (NaN where the other has NaN)."""
    assert a.runs.keys() == b.runs.keys()
    for key, col in a.runs.items():
        other = b.runs[key]
        assert col.dtype == other.dtype, key
        if col.dtype.kind == "f":
            assert np.array_equal(col.view(np.uint64), other.view(np.uint64)), key
        else:
            assert np.array_equal(col, other), key
    assert a.summary == b.summary


def test_columns_and_summary():
    r = nsb.sweep(small(12, '\n[[sweep.grid]]\nfield = "obstacles.gain"\nvalues = [5.0, 10.0]\n'), jobs=2)
    assert len(r) == 12 * 2 * 3
    assert r.info["worlds"] == 12 and r.info["points"] == 2
    assert r.info["grid"] == [("obstacles.gain", [5.0, 10.0])]
    np.testing.assert_array_equal(r.runs["run"], np.arange(72))
    assert r.runs["reached_goal"].dtype == np.bool_
    assert set(r.runs["outcome"]) <= {"reached", "stuck", "timed_out", "diverged"}
    # NaN exactly where the goal was not reached.
    np.testing.assert_array_equal(np.isnan(r.runs["time_to_goal"]), ~r.runs["reached_goal"])
    assert len(r.summary) == 2 * 3
    for g in r.summary:
        of = (r.runs["point"] == g["point"]) & (r.runs["scheme"] == g["scheme"])
        assert g["runs"] == of.sum() == 12
        assert g["reached"] == r.runs["reached_goal"][of].sum()
        assert g["values"] == {"obstacles.gain": [5.0, 10.0][g["point"]]}
        lo, hi = g["success_ci95"]
        assert lo <= g["success_rate"] <= hi
        times = r.runs["time_to_goal"][of & r.runs["reached_goal"]]
        if len(times):
            assert g["time_to_goal_median"] == pytest.approx(np.median(times), rel=1e-12)
            assert g["time_to_goal_p90"] == pytest.approx(np.quantile(times, 0.9), rel=1e-12)


def test_any_thread_count_gives_the_same_bits():
    text = small(10)
    assert_same(nsb.sweep(text, jobs=1), nsb.sweep(text, jobs=2))


def test_runs_are_the_command_lines(tmp_path):
    path = tmp_path / "s.toml"
    path.write_text(small(6))
    subprocess.run([*cli(), "sweep", str(path), "--no-plots", "--out", str(tmp_path / "out")], check=True, capture_output=True)
    with open(tmp_path / "out" / "runs.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    r = nsb.sweep(path)
    assert len(rows) == len(r) == 18
    for i, row in enumerate(rows):
        assert row["scheme"] == r.runs["scheme"][i]
        assert row["outcome"] == r.runs["outcome"][i]
        assert int(row["steps"]) == r.runs["steps"][i]
        for key in ("path_length", "time_in_forbidden", "min_clearance", "time_to_goal"):
            expected = float(row[key]) if row[key] else np.nan
            # The CSV holds shortest round-trip floats: equal text, equal bits.
            assert np.array_equal(expected, r.runs[key][i], equal_nan=True), key


def test_the_headline_sweep_runs_whole():
    """All 10 000 worlds in one call: the split over worlds is deep (it once
    overflowed a worker thread's stack from 80 worlds on, a segfault)."""
    r = nsb.sweep(PAPER, jobs=2)
    assert len(r.runs["run"]) == 30000
    assert {row["runs"] for row in r.summary} == {10000}


def test_to_pandas():
    pd = pytest.importorskip("pandas")
    df = nsb.sweep(small(3)).to_pandas()
    assert isinstance(df, pd.DataFrame)
    assert len(df) == 9 and list(df.columns[:3]) == ["run", "world", "point"]


def test_bad_input_names_the_place():
    bad = small(3).replace("radius = [0.0, 3.0]", "radius = [3.0, 1.0]")
    with pytest.raises(nsb.ScenarioError, match=r"^<string>:49:10: sweep\.obstacles\.radius: min 3 is above max 1"):
        nsb.sweep(bad)
    with pytest.raises(nsb.ScenarioError, match=r"1200000 runs, more than the limit"):
        nsb.sweep(PAPER.replace("worlds = 10000", "worlds = 400000"))
    with pytest.raises(FileNotFoundError):
        nsb.sweep(ROOT / "no-such-sweep.toml")
    with pytest.raises(ValueError, match="jobs: must be ≥ 1"):
        nsb.sweep(small(3), jobs=0)
    with pytest.raises(TypeError):
        nsb.sweep(3)  # type: ignore[arg-type]


def test_dask_local_cluster_gives_the_local_bits():
    distributed = pytest.importorskip("dask.distributed")
    text = small(20)
    local = nsb.sweep(text, jobs=1)
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster, distributed.Client(cluster) as client:
        assert len(client.scheduler_info()["workers"]) == 2
        remote = nsb.sweep(text, client=client, chunk=3, jobs=1)
    assert_same(local, remote)
