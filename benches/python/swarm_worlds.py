"""Random worlds: how often every robot gets home, against ORCA.

The circle swap is one world; users ask about thousands. This script draws
random worlds from a seed and runs each with several contestants, one
thread per world and the worlds spread over this machine's cores:

- ``nsb``: ``nsb.Swarm`` with its defaults (arrived robots yield, detection
  gap ``thr = d + 3 V Δt``);
- ``nsb, parked hold``: arrived robots stop for good (``parked="hold"``);
- ``nsb, thr d + 6 V Δt``: a detection gap twice as wide;
- ``ORCA (pyrvo)``: RVO2 with its Circle example's parameters (neighbour
  distance 15 m, 10 neighbours, horizons 10 s), holonomic worlds only.

Per contestant and kind of world it reports the worlds where every robot
was home at the end, the robots that were not, the collision pair-steps
(centres closer than the sum of radii: the engine's count for nsb, this
script's for ORCA, the same test), the closest pair, the makespan and the
stepping time. Home at the end: nsb's outcome ``reached`` (within one step
of travel, 0.5 m, or twice the look-ahead, 1 m, for the unicycles, at the
end: a parked robot pushed farther is on its way again); ORCA within its radius (1.5 m) at the end, as RVO2's example.

Worlds (RVO2's robots: radius 1.5 m, 2 m/s, Δt 0.25 s, 10 neighbours):

- ``circle``: 20–400 robots evenly on a circle (5–12 m apart along it,
  start angles jittered), each to the antipodal point: the symmetric case;
- ``swap``: 20–250 robots at random points of a square (50–200 m² each),
  each to another robot's start (a random permutation);
- ``unicycle``: a ``swap`` world of differential-drive robots (look-ahead
  0.5 m, wheel base 2 m).

Every world can be finished: starts (so goals) are at least ``2 r + d +
0.5`` m apart (5 m; a unicycle's ``r`` grown by its look-ahead, which its
tasks keep apart: 6 m), since nsb keeps ``d`` (1.5 m) between bodies and
two robots whose goals are closer than ``2 r + d`` cannot both stay home.

``python benches/python/swarm_worlds.py [--worlds 150] [--seed 1] [--jobs N] [--no-orca]``
"""

from __future__ import annotations

import argparse
import concurrent.futures
import math
import os
import statistics
import time
from typing import Any, Callable

import numpy as np

import nsb

try:
    import pyrvo
except ImportError:  # reported in main()
    pyrvo = None

try:
    from scipy.spatial import cKDTree
except ImportError:
    cKDTree = None

RADIUS, SPEED, DT, LOOK_AHEAD = 1.5, 2.0, 0.25, 0.5
CLEARANCE = 3 * SPEED * DT  # nsb's default d
KINDS = ("circle", "swap", "unicycle")


def _spread_points(rng: np.random.Generator, n: int, side: float, apart: float) -> np.ndarray:
    """``n`` random points of a ``side`` square, pairwise at least ``apart``
    (rejection sampling; the square grows if it is too full)."""
    points: list[np.ndarray] = []
    while len(points) < n:
        for _ in range(200 * n):
            q = rng.uniform(0.0, side, 2)
            if all(np.hypot(*(q - p)) >= apart for p in points):
                points.append(q)
                if len(points) == n:
                    break
        else:
            side *= 1.1
            points = []
    return np.array(points)


def world(seed: int) -> dict[str, Any]:
    """World ``seed``: its kind, starts and goals, drawn from ``seed`` alone."""
    rng = np.random.default_rng(seed)
    kind = KINDS[seed % 3]
    if kind == "circle":
        n = int(rng.integers(20, 401))
        radius = n * rng.uniform(5.0, 12.0) / math.tau
        angles = np.arange(n) * math.tau / n + rng.normal(0.0, 0.1 / n, n)
        starts = radius * np.column_stack([np.cos(angles), np.sin(angles)])
        goals = -starts
    else:
        n = int(rng.integers(20, 251))
        side = math.sqrt(n * rng.uniform(50.0, 200.0))
        body = RADIUS + (LOOK_AHEAD if kind == "unicycle" else 0.0)
        starts = _spread_points(rng, n, side, 2 * body + CLEARANCE + 0.5)
        goals = starts[rng.permutation(n)]
    return {"kind": kind, "starts": starts, "goals": goals}


def step_cap(w: dict[str, Any]) -> int:
    """Four times the longest straight path in steps, plus 2 000."""
    longest = float(np.max(np.hypot(*(w["goals"] - w["starts"]).T)))
    return int(4 * longest / (SPEED * DT)) + 2000


class Tally:
    """Collision pair-steps and the closest pair, over every state."""

    def __init__(self) -> None:
        self.pair_steps = 0
        self.closest = math.inf

    def record(self, p: np.ndarray) -> None:
        if cKDTree is not None:
            tree = cKDTree(p)
            d, _ = tree.query(p, k=2)
            self.closest = min(self.closest, float(d[:, 1].min()))
            self.pair_steps += len(tree.query_pairs(np.nextafter(2 * RADIUS, 0.0), output_type="ndarray"))
            return
        dist = np.sqrt(((p[:, None, :] - p[None, :, :]) ** 2).sum(axis=2))
        np.fill_diagonal(dist, math.inf)
        self.closest = min(self.closest, float(dist.min()))
        self.pair_steps += int((dist < 2 * RADIUS).sum()) // 2


def run_nsb(w: dict[str, Any], **options: Any) -> dict[str, Any]:
    """One world under ``nsb.Swarm`` (one thread), counted by the engine."""
    model = {"model": "unicycle", "look_ahead": LOOK_AHEAD, "wheel_base": 2.0} if w["kind"] == "unicycle" else {}
    swarm = nsb.Swarm(
        w["starts"], w["goals"], radius=RADIUS, max_speed=SPEED, dt=DT, neighbours=10, threads=1, **model, **options
    )
    t = time.perf_counter()
    report = swarm.run(step_cap(w))
    seconds = time.perf_counter() - t
    closest = report["closest"]
    return {
        "not_arrived": report["not_arrived"],
        "pair_steps": report["contact_pair_steps"],
        # Recorded only within the clearance; farther, no pair came closer.
        "closest": closest["distance"] if closest else math.nan,
        "makespan": report["makespan"],
        "seconds": seconds,
    }


def run_orca(w: dict[str, Any]) -> dict[str, Any] | None:
    """One world under RVO2's ORCA, counted by this script (``None``: no
    unicycles in ORCA)."""
    if w["kind"] == "unicycle" or pyrvo is None:
        return None
    starts, goals = w["starts"], w["goals"]
    sim = pyrvo.RVOSimulator()
    sim.set_time_step(DT)
    sim.set_agent_defaults(15.0, 10, 10.0, 10.0, RADIUS, SPEED)
    for p in starts:
        sim.add_agent((float(p[0]), float(p[1])))
    p, tally, seconds, makespan = starts.copy(), Tally(), 0.0, None
    tally.record(p)
    for k in range(1, step_cap(w) + 1):
        # RVO2's Circle example: the unit vector to the goal, shortened within 1 m.
        to_goal = goals - p
        dist = np.linalg.norm(to_goal, axis=1, keepdims=True)
        pref = to_goal * np.where(dist > 1.0, 1.0 / np.maximum(dist, 1e-300), 1.0)
        for i, v in enumerate(pref.tolist()):
            sim.set_agent_pref_velocity(i, (v[0], v[1]))
        t = time.perf_counter()
        sim.do_step()
        seconds += time.perf_counter() - t
        p = np.array([sim.get_agent_position(i).to_tuple() for i in range(len(p))])
        tally.record(p)
        if (np.linalg.norm(p - goals, axis=1) < RADIUS).all():
            makespan = k
            break
    return {
        "not_arrived": int((np.linalg.norm(p - goals, axis=1) >= RADIUS).sum()),
        "pair_steps": tally.pair_steps,
        "closest": tally.closest,
        "makespan": makespan,
        "seconds": seconds,
    }


def d_plus(k: float) -> float:
    """The gap ``d + k V Δt`` with nsb's default ``d = 3 V Δt``."""
    return CLEARANCE + k * SPEED * DT


CONTESTANTS: dict[str, Callable[[dict[str, Any]], dict[str, Any] | None]] = {
    "nsb": lambda w: run_nsb(w),
    "nsb, parked hold": lambda w: run_nsb(w, parked="hold"),
    "nsb, thr d + 6 V Δt": lambda w: run_nsb(w, detection=d_plus(6.0)),
    "ORCA (pyrvo)": run_orca,
}


def run(seed: int, contestant: str) -> dict[str, Any] | None:
    """World ``seed`` under ``contestant``, with the world's kind and size."""
    w = world(seed)
    row = CONTESTANTS[contestant](w)
    if row is None:
        return None
    return {"seed": seed, "contestant": contestant, "kind": w["kind"], "robots": len(w["starts"]), **row}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--worlds", type=int, default=150)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--no-orca", action="store_true", help="nsb's contestants only")
    args = parser.parse_args()
    names = [c for c in CONTESTANTS if not (c.startswith("ORCA") and (args.no_orca or pyrvo is None))]
    seeds = range(args.seed, args.seed + args.worlds)
    jobs = [(s, c) for s in seeds for c in names]
    with concurrent.futures.ProcessPoolExecutor(args.jobs) as pool:
        rows = [r for r in pool.map(run, *zip(*jobs)) if r is not None]
    print(
        f"{args.worlds} worlds (seeds {args.seed}–{args.seed + args.worlds - 1}); nsb {nsb.__version__}, "
        f"pyrvo {'present' if pyrvo else 'missing'}; one thread a world, {args.jobs} at once\n"
    )
    print(
        "| kind | contestant | worlds | every robot home at the end | robots not home | collision pair-steps "
        "| closest pair (m) | makespan, median of the worlds all came home in | stepping time, s |"
    )
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for kind in (*KINDS, "all"):
        for c in names:
            part = [r for r in rows if r["contestant"] == c and kind in ("all", r["kind"])]
            if not part:
                continue
            done = [r["makespan"] for r in part if r["makespan"] is not None]
            closest = [r["closest"] for r in part if not math.isnan(r["closest"])]
            print(
                f"| {kind} | {c} | {len(part)} | {len(done)} | {sum(r['not_arrived'] for r in part)} "
                f"| {sum(r['pair_steps'] for r in part)} | {min(closest, default=math.nan):.3f} "
                f"| {statistics.median(done) if done else '—'} | {sum(r['seconds'] for r in part):.1f} |"
            )
    if pyrvo is None and not args.no_orca:
        print("\npyrvo is not installed (pip install pyrvo): ORCA was not run.")


if __name__ == "__main__":
    main()
