"""Shared fixtures: the repository's paper scenario and the paper's controller
built in code from the parameter table (section IV), independently of the file."""

from __future__ import annotations

from pathlib import Path

import pytest

import nsb

ROOT = Path(__file__).resolve().parents[3]
PAPER_TOML = ROOT / "scenarios" / "paper.toml"


def _has_table(path: Path, table: str) -> bool:
    return any(line.strip() == f"[{table}]" for line in path.read_text().splitlines())


# Sweep files (`sweep-*.toml`, docs/sweep-format.md) are nsb.sweep's.
SHIPPED = sorted(p for p in (ROOT / "scenarios").glob("*.toml") if not p.name.startswith("sweep-"))
# The shipped scenarios of each kind: one robot, a team (`[team]`), a swarm (`[swarm]`).
TEAMS = [p for p in SHIPPED if _has_table(p, "team")]
SWARMS = [p for p in SHIPPED if _has_table(p, "swarm")]
SINGLE_ROBOT = [p for p in SHIPPED if p not in TEAMS and p not in SWARMS]

# The paper's parameter table (section IV), plus the two open choices the
# project made (goal tolerance 0.8 cm, LCS dead-band 0.3 cm/s; see paper.toml).
START = (0.0, 0.0)
GOAL = (40.0, -3.0)
OBSTACLE = (20.0, -5.0)
D, THR, LAMBDA_1, LAMBDA_2 = 8.0, 10.0, 10.0, 1.0
DT, MAX_SPEED, TOLERANCE = 0.05, 5.0, 0.8
LCS_DEAD_BAND = 0.3


def paper_controller(scheme: str = "nsb", **obstacle: object) -> nsb.Controller:
    """The paper's controller, built in code; `obstacle` overrides Obstacle options."""
    options: dict = {"gain": LAMBDA_1, "dead_band": LCS_DEAD_BAND, **obstacle}
    return nsb.Controller(
        [
            nsb.Obstacle(OBSTACLE, D, THR, **options),
            nsb.Goal(GOAL, LAMBDA_2, max_speed=MAX_SPEED),
        ],
        scheme=scheme,
        speed_limit=MAX_SPEED,
    )


@pytest.fixture(scope="session")
def paper() -> nsb.Scenario:
    return nsb.Scenario.from_toml(PAPER_TOML)


@pytest.fixture(scope="session")
def runs(paper: nsb.Scenario) -> dict[str, nsb.Result]:
    return {s: nsb.simulate(paper, s) for s in ("lcs", "msc", "nsb", "nsb-strict")}
