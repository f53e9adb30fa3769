"""Team and swarm scenario files from Python: read by the same library as the
command line, so a team run is the CLI's CSV and summary bit for bit, and a
swarm built from its file runs to the CLI's per-robot CSV and summary."""

from __future__ import annotations

import csv
import json
import subprocess
from pathlib import Path

import numpy as np
import pytest

import nsb
from conftest import ROOT, SHIPPED, SINGLE_ROBOT, SWARMS, TEAMS
from test_scenario import cli

FORMATION = ROOT / "scenarios" / "formation.toml"
CIRCLE_SWAP = ROOT / "scenarios" / "circle-swap.toml"


def run_cli(path: Path, scheme: str, out: Path) -> list[dict]:
    """`nsb run path --scheme scheme` into `out`; its summary rows."""
    done = subprocess.run(
        [*cli(), "run", str(path), "--scheme", scheme, "--out", str(out), "--no-plots"],
        cwd=ROOT, capture_output=True, text=True, check=False,
    )
    assert done.returncode == 0, done.stderr
    name = path.stem
    return json.loads((out / f"{name}-summary.json").read_text())


def columns(path: Path) -> dict[str, list[str]]:
    with path.open(newline="") as f:
        rows = list(csv.reader(f))
    return {name: [r[i] for r in rows[1:]] for i, name in enumerate(rows[0])}


def floats(cells: list[str]) -> np.ndarray:
    return np.array([float(c) if c != "" else np.nan for c in cells])


def test_load_reads_every_kind_of_shipped_file():
    kinds = {p: type(nsb.load(p)) for p in SHIPPED}
    assert {kinds[p] for p in TEAMS} == {nsb.TeamScenario}
    assert {kinds[p] for p in SWARMS} == {nsb.SwarmScenario}
    assert {kinds[p] for p in SINGLE_ROBOT} == {nsb.Scenario}
    assert TEAMS and SWARMS


@pytest.mark.parametrize(("path", "cls"), [(FORMATION, "nsb.TeamScenario"), (CIRCLE_SWAP, "nsb.SwarmScenario")])
def test_the_one_robot_reader_names_the_class_for_other_kinds(path, cls):
    with pytest.raises(nsb.ScenarioError, match=rf"{cls}\.from_toml\(path\)"):
        nsb.Scenario.from_toml(path)
    with pytest.raises(nsb.ScenarioError, match=cls):
        nsb.Scenario.from_str(path.read_text(), origin=str(path))


def test_an_invalid_team_or_swarm_file_is_refused_in_its_own_words():
    with pytest.raises(nsb.ScenarioError, match=r"^s\.toml:1:1: swarm: no robots"):
        nsb.SwarmScenario.from_str("[swarm]\nradius = 1.0\n", origin="s.toml")
    with pytest.raises(nsb.ScenarioError, match=r"t\.toml:\d+:\d+: team\.starts"):
        nsb.TeamScenario.from_str("[team]\nstarts = [[0.0, 0.0]]\n", origin="t.toml")


@pytest.mark.parametrize("scheme", ["lcs", "nsb"])
def test_a_team_run_is_the_cli_csv_and_summary_bit_for_bit(scheme, tmp_path):
    s = nsb.TeamScenario.from_toml(FORMATION)
    rows = run_cli(FORMATION, scheme, tmp_path)
    r = s.simulate(scheme)
    assert r["summary"] == rows[0]
    table = columns(tmp_path / f"formation-{scheme}.csv")
    assert np.array_equal(floats(table["t"]), r["t"])
    for i in range(s.robots):
        for axis, c in enumerate("xy"):
            assert np.array_equal(floats(table[f"{c}{i}"]), r["positions"][:, i, axis])
            assert np.array_equal(floats(table[f"v{c}{i}"]), r["commands"][:, i, axis])
    assert np.array_equal(floats(table["barycenter_error"]), r["barycenter_error"])
    assert np.array_equal(floats(table["formation_error"]), r["formation_error"])
    assert r["positions"].shape == (len(r["t"]), s.robots, 2)
    assert s.task_names[0] == "rock_r0"


@pytest.mark.parametrize("scheme", ["lcs", "nsb"])
def test_a_swarm_from_its_file_runs_to_the_cli_results_bit_for_bit(scheme, tmp_path):
    s = nsb.SwarmScenario.from_toml(CIRCLE_SWAP)
    rows = run_cli(CIRCLE_SWAP, scheme, tmp_path)
    swarm = nsb.Swarm.from_scenario(CIRCLE_SWAP, scheme)
    assert len(swarm) == s.robots == 24
    report = swarm.run(s.max_steps)
    cli_row = rows[0]
    for key in ("steps", "reached", "stuck", "timed_out", "diverged", "makespan",
                "contact_pair_steps", "robots_touched"):
        assert report[key] == cli_row[key], key
    closest = report["closest"]
    assert closest["distance"] == cli_row["closest_distance"]
    assert list(closest["robots"]) == cli_row["closest_robots"]
    table = columns(tmp_path / f"circle-swap-{scheme}.csv")
    assert np.array_equal(floats(table["final_x"]), swarm.positions[:, 0])
    assert np.array_equal(floats(table["final_y"]), swarm.positions[:, 1])
    assert table["outcome"] == swarm.outcomes
    assert np.array_equal(floats(table["start_x"]), s.starts[:, 0])
    assert np.array_equal(floats(table["radius"]), s.radii)


def test_a_swarm_scenario_and_its_path_build_the_same_swarm():
    s = nsb.SwarmScenario.from_toml(CIRCLE_SWAP)
    a = nsb.Swarm.from_scenario(s, "nsb", threads=1)
    b = nsb.Swarm.from_scenario(str(CIRCLE_SWAP), "nsb", threads=2)
    for _ in range(50):
        a.step()
        b.step()
    assert np.array_equal(a.positions, b.positions)
    assert a.threads == 1 and b.threads == 2
    assert np.array_equal(a.goals, s.goals)


def test_a_swarm_scenario_of_several_schemes_needs_the_scheme_named():
    with pytest.raises(nsb.NsbError, match=r"lists 3 schemes \(lcs, msc, nsb\)"):
        nsb.Swarm.from_scenario(CIRCLE_SWAP)
    one = nsb.SwarmScenario.from_str(
        '[scenario]\nschemes = ["msc"]\n[swarm]\nradius = 0.5\nmax_speed = 1.0\n'
        "[[swarm.circle]]\nn = 4\nradius = 5.0\n"
    )
    assert one.schemes == ["msc"] and len(nsb.Swarm.from_scenario(one)) == 4
    with pytest.raises(TypeError, match="scenario"):
        nsb.Swarm.from_scenario(3)
