"""Scenario files and nsb.simulate: the same library as the command line, so
the trajectory is the CLI's CSV bit for bit and the summary its JSON."""

from __future__ import annotations

import csv
import json
import os
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

import nsb
from conftest import PAPER_TOML, ROOT, SINGLE_ROBOT

SCHEMES = ["lcs", "msc", "nsb", "nsb-strict"]


def cli() -> list[str]:
    """The `nsb` command line: $NSB_CLI if set, else built and run by cargo."""
    exe = os.environ.get("NSB_CLI")
    if exe:
        return [exe]
    cargo = shutil.which("cargo")
    assert cargo, "the CLI parity tests need cargo on PATH (or NSB_CLI=path/to/nsb)"
    return [cargo, "run", "--release", "-q", "-p", "nsb-cli", "--"]


@pytest.fixture(scope="module")
def cli_out(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("cli")
    for scheme in SCHEMES:
        done = subprocess.run(
            [*cli(), "run", str(PAPER_TOML), "--scheme", scheme, "--out", str(out),
             "--format", "json", "--no-plots"],
            cwd=ROOT, capture_output=True, text=True, check=False,
        )
        assert done.returncode == 0, done.stderr
        (out / f"{scheme}.json").write_text(done.stdout)
    return out


def read_csv(path: Path) -> dict[str, list[str]]:
    with path.open(newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    return {name: [r[i] for r in body] for i, name in enumerate(header)}


def floats(cells: list[str]) -> np.ndarray:
    # Empty cells are undefined values (θ with a zero reference velocity).
    return np.array([float(c) if c != "" else np.nan for c in cells])


def same(a: np.ndarray, b: np.ndarray) -> bool:
    """Exact equality, NaN matching NaN."""
    return a.shape == b.shape and bool(np.all((a == b) | (np.isnan(a) & np.isnan(b))))


@pytest.mark.parametrize("scheme", SCHEMES)
def test_simulate_is_bit_identical_to_the_cli_csv(paper, runs, cli_out, scheme):
    table = read_csv(cli_out / f"paper-{scheme}.csv")
    r = runs[scheme]
    assert len(table["t"]) == len(r) == r.summary["steps"]
    assert same(floats(table["t"]), r.t)
    assert same(floats(table["x"]), r.p[:, 0])
    assert same(floats(table["y"]), r.p[:, 1])
    assert same(floats(table["vx"]), r.v[:, 0])
    assert same(floats(table["vy"]), r.v[:, 1])
    for task in r.tasks:
        n = task.name
        assert same(floats(table[f"{n}_sigma"]), task.sigma)
        assert same(floats(table[f"{n}_vx"]), task.velocity[:, 0])
        assert same(floats(table[f"{n}_vy"]), task.velocity[:, 1])
        assert same(floats(table[f"{n}_active"]), task.activation)
        if task.kind == "obstacle":
            assert same(floats(table[f"{n}_theta"]), task.theta)
            assert same(floats(table[f"{n}_rng"]), task.rng)


@pytest.mark.parametrize("scheme", SCHEMES)
def test_summary_has_the_cli_json_fields_and_values(runs, cli_out, scheme):
    printed = json.loads((cli_out / f"{scheme}.json").read_text())
    rows = printed if isinstance(printed, list) else printed.get("runs", [printed])
    (row,) = [x for x in rows if x["scheme"] == scheme]
    assert runs[scheme].summary == row
    assert set(row) >= {
        "scheme", "reached_goal", "time_to_goal", "path_length", "min_clearance",
        "time_in_forbidden", "forbidden_entries", "first_detection_time",
        "first_forbidden_time", "steps",
    }


def same_json(a, b) -> bool:
    """Equal values of equal types, as `json.loads` gives them (1 and 1.0 differ)."""
    if isinstance(a, list) and isinstance(b, list):
        return len(a) == len(b) and all(same_json(x, y) for x, y in zip(a, b))
    if isinstance(a, dict) and isinstance(b, dict):
        return list(a) == list(b) and all(same_json(a[k], b[k]) for k in a)
    return type(a) is type(b) and a == b


def cli_summary_rows(path: Path, out: Path) -> list[dict] | None:
    """The rows of `nsb run`'s <name>-summary.json, or None if it refused the file."""
    done = subprocess.run(
        [*cli(), "run", str(path), "--out", str(out), "--no-plots"],
        cwd=ROOT, capture_output=True, text=True, check=False,
    )
    if done.returncode == 2:
        return None
    assert done.returncode == 0, done.stderr
    return json.loads((out / f"{path.stem}-summary.json").read_text())


@pytest.mark.parametrize("name", [p.stem for p in SINGLE_ROBOT])
def test_summary_is_the_cli_summary_json(name, tmp_path):
    # Every shipped scenario, so that stuck and timed-out runs (None for
    # their times) and several obstacles (min_clearance lists) are covered.
    path = ROOT / "scenarios" / f"{name}.toml"
    rows = cli_summary_rows(path, tmp_path)
    assert rows is not None
    scenario = nsb.Scenario.from_toml(path)
    assert [row["scheme"] for row in rows] == scenario.schemes
    for row in rows:
        summary = nsb.simulate(scenario, row["scheme"]).summary
        assert same_json(summary, row), (row["scheme"], summary, row)


def test_summary_of_a_run_whose_metrics_overflow_is_the_cli_summary_json(tmp_path):
    # A huge dt overflows the path length: the JSON holds null there (or the
    # scenario is refused, by both alike).
    path = tmp_path / "huge-dt.toml"
    path.write_text(
        "[scenario]\nschemes = [\"nsb\"]\n[robot]\nstart = [0.0, 0.0]\n"
        "[simulation]\ndt = 1e300\nduration = 1e301\n"
        "[[tasks]]\nkind = \"goal\"\nposition = [40.0, -3.0]\n"
    )
    rows = cli_summary_rows(path, tmp_path)
    if rows is None:
        with pytest.raises(nsb.ScenarioError):
            nsb.Scenario.from_toml(path)
        return
    (row,) = rows
    assert same_json(nsb.simulate(nsb.Scenario.from_toml(path), "nsb").summary, row)


def test_scenario_properties(paper):
    assert paper.name == "paper" and paper.schemes == ["lcs", "msc", "nsb"]
    assert np.array_equal(paper.start, [0.0, 0.0]) and np.array_equal(paper.goal, [40.0, -3.0])
    assert (paper.dt, paper.duration, paper.goal_tolerance, paper.speed_limit) == (0.05, 60.0, 0.8, 5.0)
    assert paper.model == "holonomic" and paper.task_names == ["obstacle", "goal"]
    o, g = paper.tasks
    assert isinstance(o, nsb.Obstacle) and (o.d, o.thr, o.gain, o.dead_band) == (8.0, 10.0, 10.0, 0.3)
    assert isinstance(g, nsb.Goal) and g.max_speed == 5.0
    assert "paper" in repr(paper)


def test_result_arrays(runs):
    r = runs["nsb"]
    n = len(r)
    assert r.scheme == "nsb" and r.scenario.name == "paper"
    assert r.t.shape == (n,) and r.p.shape == (n, 2) and r.v.shape == (n, 2)
    assert np.allclose(r.t, np.arange(n) * 0.05, rtol=0, atol=1e-12)
    # The robot integrates its commands: p[k+1] = p[k] + v[k]·Δt (forward Euler).
    assert np.array_equal(r.p[1:], r.p[:-1] + r.v[:-1] * 0.05)
    assert np.array_equal(r.final_position, r.p[-1] + r.v[-1] * 0.05)
    assert np.linalg.norm(r.final_position - r.scenario.goal) < 0.8
    o, g = r.tasks
    assert (o.name, o.kind, g.name, g.kind) == ("obstacle", "obstacle", "goal", "goal")
    assert o.active.dtype == np.bool_ and o.sigma.shape == (n,) and o.velocity.shape == (n, 2)
    assert g.theta is None and g.rng is None
    assert np.array_equal(g.sigma, np.linalg.norm(r.scenario.goal - r.p, axis=1))
    assert g.active.all()
    # Read-only: a Result cannot drift from its run.
    with pytest.raises(ValueError):
        r.p[0, 0] = 1.0
    # summary is a fresh dict each time, down to its lists.
    r.summary["steps"] = -1
    r.summary["min_clearance"].append(-1.0)
    assert r.summary["steps"] == 201 and len(r.summary["min_clearance"]) == 1


def test_scenario_from_string_with_defaults_runs():
    s = nsb.Scenario.from_str(
        """
        [robot]
        start = [0.0, 0.0]
        [[tasks]]
        kind = "obstacle"
        centre = [20.0, -5.0]
        d = 8.0
        thr = 10.0
        [[tasks]]
        kind = "goal"
        position = [40.0, -3.0]
        """
    )
    assert s.schemes == ["lcs", "msc", "nsb"]
    r = nsb.simulate(s)
    assert r.scheme == "nsb" and len(r) > 0
    assert np.isfinite(r.p).all() and np.isfinite(r.v).all()
