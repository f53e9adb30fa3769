"""Swarms side by side in one process: nsb.Swarm, ORCA (RVO2 through pyrvo)
and a plain vectorised NumPy push-away controller, on RVO2's "Circle".

The classic Circle: 250 agents on a 200 m circle, each to the antipodal
point, Δt 0.25 s, neighbour distance 15 m, at most 10 neighbours, time
horizons 10 s, radius 1.5 m, max speed 2 m/s, preferred velocity the unit
vector to the goal (shortened within one step of it). For scaling, tiled
copies of it 450 m apart (they never interact: the same work per agent).

Timed: only the stepping calls (agent-steps per second over the first 500
steps, when no robot has arrived yet, and over the whole run, in which nsb's
parked robots cost almost nothing while ORCA's still compute) (``Swarm.step``, ``RVOSimulator.do_step``,
the NumPy controller's step); pyrvo's per-agent Python calls (preferred
velocities in, positions out) are not charged to it. Each contestant runs
twice from the same start: once counted, once timed with nothing of this
script's between the steps (the count's k-d tree over every state would
evict the caches between two steps; the last column is the median rate of
the counted run, for comparison), and both runs must end in the same state.
Counted by this script
in the same way for every contestant, at every state: collisions (pairs
closer than the sum of radii, 3 m: pair-steps and robots ever touched), the
closest pair, steps until all arrived (nsb: its own goal tolerance, one step
of travel; ORCA and NumPy: within the radius of the goal, as RVO2's example)
and robots never arriving within the step cap.

Needs pyrvo (``pip install pyrvo``; without it ORCA is skipped with a
message) and scipy for the collision count's k-d tree (without it, all
pairs: fine for ``--quick`` only). ``make bench`` installs both.

For one big crowd (``--crowd``): a single circle swap whose radius grows with
the number of agents, so that neighbours start as far apart as in the classic.
Two nsb settings: its default detection gap (``thr = d + 3 V Δt``, 3 m) and
RVO2's neighbour distance (a 12 m gap). The ratio rows divide each nsb rate by
ORCA's measured in the same process, and give nsb's makespan over ORCA's
and its stepping time until all arrived over ORCA's (the time each took to
get every agent home: the whole-run rate's ratio divided by the makespan's).

The largest tilings (``--capped-copies``, by default 64 and 256 copies:
16 000 and 64 000 agents) run only their first ``--capped-steps`` steps
(500), when every agent runs: their rows give the rates and the contacts
of those steps, not a makespan (``—``).

A last table splits the first layout's run (the classic 250) into windows of
``--phases`` steps (250; 0: none): each contestant's median step there, and
nsb's over ORCA's, to show which phase of the swap the whole-run ratio comes from.

On one thread (``--threads 1``, the default) the process, and so both
contestants, is pinned to one CPU ("one core" literally; ``--no-pin``: not).
Unpinned on a 2-vCPU VM, the classic 250's median step was bimodal from run
to run (nsb over ORCA 8.4×, 11.5×, 11.2× in three runs; pinned, 11.8×,
11.9×, 11.8×), as was the Rust ``circle 1 400 default`` (5.9–11.0 M
robot-steps/s over 16 runs unpinned, 7.8–9.7 M over 16 pinned). Pinning
does not shield a run from the host's other tenants: one pinned run later
gave 8.6×, with ORCA's own rate 17 % below the runs before it.

Usage: python benches/python/swarm_vs_orca.py [--quick] [--copies 1 4 16] [--capped-copies 64 256]
       [--capped-steps 500] [--crowd 1000] [--max-steps N] [--phases STEPS]
"""

from __future__ import annotations

import argparse
import math
import os
import platform
import statistics
import sys
import time

import numpy as np

import nsb

try:
    from scipy.spatial import cKDTree
except ImportError:  # all pairs instead: fine for --quick's small circles
    cKDTree = None

try:
    import pyrvo
except ImportError:  # reported in main()
    pyrvo = None

DT, NEIGHBOUR_DIST, MAX_NEIGHBOURS, HORIZON = 0.25, 15.0, 10, 10.0
RADIUS, MAX_SPEED, CIRCLE, SPACING = 1.5, 2.0, 200.0, 450.0
BUSY_STEPS = 500


def tiled_circles(copies: int, n: int, radius: float, spacing: float):
    """As nsb_swarm::layout::tiled_circles: copies of the circle swap on a
    square grid; with each robot's index within its copy (nsb's jitter keys,
    as nsb_swarm::layout::tiled_keys, so every copy gets the classic circle's
    spread of speeds)."""
    side = math.ceil(math.sqrt(copies))
    starts, goals = [], []
    for c in range(copies):
        cx, cy = (c % side) * spacing, (c // side) * spacing
        for i in range(n):
            a = math.tau * i / n
            starts.append([cx + radius * math.cos(a), cy + radius * math.sin(a)])
            b = a + math.tau / 2
            goals.append([cx + radius * math.cos(b), cy + radius * math.sin(b)])
    return np.array(starts), np.array(goals), np.tile(np.arange(n), copies)


def preferred(p: np.ndarray, goals: np.ndarray) -> np.ndarray:
    """RVO2's preferred velocity: the unit vector to the goal, shortened within one step."""
    to_goal = goals - p
    dist = np.linalg.norm(to_goal, axis=1, keepdims=True)
    scale = np.where(dist > 1.0, 1.0 / np.maximum(dist, 1e-300), 1.0)
    return to_goal * scale


class Tally:
    """Collisions and the closest pair, counted at every state."""

    def __init__(self, n: int) -> None:
        self.pair_steps = 0
        self.touched = np.zeros(n, dtype=bool)
        self.closest = math.inf

    def record(self, p: np.ndarray) -> None:
        if cKDTree is None:
            self.record_all_pairs(p)
            return
        tree = cKDTree(p)
        d, _ = tree.query(p, k=2)
        self.closest = min(self.closest, float(d[:, 1].min()))
        pairs = tree.query_pairs(np.nextafter(2 * RADIUS, 0.0), output_type="ndarray")
        self.pair_steps += len(pairs)
        self.touched[pairs.ravel()] = True

    def record_all_pairs(self, p: np.ndarray) -> None:
        dist = np.sqrt(((p[:, None, :] - p[None, :, :]) ** 2).sum(axis=2))
        np.fill_diagonal(dist, math.inf)
        self.closest = min(self.closest, float(dist.min()))
        close = dist < 2 * RADIUS
        self.pair_steps += int(close.sum()) // 2
        self.touched |= close.any(axis=1)


class NsbSwarm:
    """nsb with its default detection gap, thr = d + 3 V Δt (3 m here): the
    damper cannot act beyond d + 2V/λ (2.5 m), so farther neighbours only
    cost time."""

    name = "nsb.Swarm"
    detection: dict = {}

    def __init__(self, starts, goals, threads, keys=None):
        self.s = nsb.Swarm(
            starts,
            goals,
            radius=RADIUS,
            max_speed=MAX_SPEED,
            dt=DT,
            neighbours=MAX_NEIGHBOURS,
            threads=threads,
            jitter_keys=keys,
            **self.detection,
        )

    def step(self) -> float:
        t = time.perf_counter()
        self.s.step()
        return time.perf_counter() - t

    def positions(self) -> np.ndarray:
        return self.s.positions

    def arrived(self) -> np.ndarray:
        return np.array([o == "reached" for o in self.s.outcomes])


class NsbSwarmRvo2(NsbSwarm):
    """nsb with RVO2's 10 neighbours within 15 m centre to centre: a
    detection gap of 15 − 2·1.5 m (the setting of earlier tables)."""

    name = "nsb.Swarm, thr 12 m"
    detection = {"detection": NEIGHBOUR_DIST - 2 * RADIUS}


class Orca:
    name = "ORCA (pyrvo)"

    def __init__(self, starts, goals, threads, keys=None):
        self.sim = pyrvo.RVOSimulator()
        self.sim.set_time_step(DT)
        self.sim.set_agent_defaults(
            NEIGHBOUR_DIST, MAX_NEIGHBOURS, HORIZON, HORIZON, RADIUS, MAX_SPEED
        )
        for p in starts:
            self.sim.add_agent((float(p[0]), float(p[1])))
        self.goals = goals
        self.p = starts.copy()

    def step(self) -> float:
        sim = self.sim
        for i, v in enumerate(preferred(self.p, self.goals).tolist()):
            sim.set_agent_pref_velocity(i, (v[0], v[1]))
        t = time.perf_counter()
        sim.do_step()
        elapsed = time.perf_counter() - t
        self.p = np.array([sim.get_agent_position(i).to_tuple() for i in range(len(self.p))])
        return elapsed

    def positions(self) -> np.ndarray:
        return self.p

    def arrived(self) -> np.ndarray:
        return np.linalg.norm(self.p - self.goals, axis=1) < RADIUS


class PushAway:
    """Plain vectorised NumPy: the preferred velocity plus a push away from
    every agent within reach, saturated at max speed (all pairs, in chunks)."""

    name = "NumPy push-away"
    REACH = 2 * RADIUS + 3.0

    def __init__(self, starts, goals, threads, keys=None):
        self.p = starts.copy()
        self.goals = goals

    def step(self) -> float:
        t = time.perf_counter()
        p = self.p
        v = preferred(p, self.goals) * MAX_SPEED
        push = np.zeros_like(p)
        for lo in range(0, len(p), 512):
            d = p[lo : lo + 512, None, :] - p[None, :, :]
            dist = np.sqrt((d**2).sum(axis=2))
            w = np.clip((self.REACH - dist) / self.REACH, 0.0, None)
            w[dist == 0.0] = 0.0
            push[lo : lo + 512] = (d * (w / np.maximum(dist, 1e-12))[:, :, None]).sum(axis=1)
        v = v + 2.0 * MAX_SPEED * push
        speed = np.linalg.norm(v, axis=1, keepdims=True)
        v *= np.minimum(1.0, MAX_SPEED / np.maximum(speed, 1e-300))
        self.p = p + v * DT
        return time.perf_counter() - t

    def positions(self) -> np.ndarray:
        return self.p

    def arrived(self) -> np.ndarray:
        return np.linalg.norm(self.p - self.goals, axis=1) < RADIUS


def crowd(n: int, per_circle: int, circle: float):
    """As nsb_swarm::layout::crowd: one circle swap of n agents, as far apart
    along it as per_circle agents on a circle of radius `circle`."""
    return tiled_circles(1, n, circle * n / per_circle, SPACING)


def race(kind, layout, max_steps: int, threads):
    """Two runs of the same contestant from the same start: a counted run
    (collisions, closest pair and arrivals at every state, which sets the
    number of steps) and a timed run of that many steps with nothing of this
    script's between them. Both trajectories must end in the same state."""
    starts, goals, keys = layout
    n = len(starts)
    c = kind(starts, goals, threads, keys)
    tally = Tally(n)
    tally.record(c.positions())
    counted, steps, makespan = [], 0, None
    for k in range(1, max_steps + 1):
        counted.append(c.step())
        steps = k
        tally.record(c.positions())
        if c.arrived().all():
            makespan = k
            break
    # Timed apart: the count's k-d tree over every state evicts the caches
    # between two steps, which ORCA's own per-agent calls do anyway but
    # nsb's step does not need (at 16 000 agents it halved nsb's median
    # rate and left ORCA's as it was: the "with the count" column).
    timed = kind(starts, goals, threads, keys)
    seconds = [timed.step() for _ in range(steps)]
    if not np.array_equal(timed.positions(), c.positions()):
        raise SystemExit(f"{c.name}: the timed run did not end where the counted one did")
    total = sum(seconds)
    # While every robot is still running (none can arrive before step 800 on
    # the 200 m circle): the cost of a step with no parked robots in it.
    busy = seconds[:BUSY_STEPS]
    return {
        "contestant": c.name,
        "robots": n,
        "rate": n * steps / total,
        "busy_rate": n * len(busy) / sum(busy),
        "median_step_us": statistics.median(seconds) * 1e6,
        # The median step while all run: what a step costs when this process
        # has the core (a loaded machine preempts it; means absorb that).
        "busy_median_rate": n / statistics.median(busy),
        "counted_median_rate": n / statistics.median(counted[:BUSY_STEPS]),
        "steps": steps,
        "makespan": makespan,
        # The timed run's stepping, all of it: with a makespan, the time
        # the contestant took to get every agent home.
        "total": total,
        "never": int((~c.arrived()).sum()),
        "pair_steps": tally.pair_steps,
        "touched": int(tally.touched.sum()),
        "closest": tally.closest,
        "seconds": seconds,
    }


def phase_table(rows, window: int) -> None:
    """Where the ratio comes from: each contestant's median step over
    windows of `window` steps of one layout, as agent-steps/s, and nsb's
    over ORCA's (the sparse ring, the rings' meeting in the middle, the
    ring parting, robots parking). A run that has ended shows —."""
    by = {r["contestant"]: r for r in rows}
    orca_name = Orca.name
    names = [k.name for k in (NsbSwarm, NsbSwarmRvo2, Orca) if k.name in by]
    if not names:
        return
    n = by[names[0]]["robots"]
    longest = max(len(by[c]["seconds"]) for c in names)
    print()
    print(f"Median step by phase ({n} robots, windows of {window} steps), agent-steps/s:")
    print()
    ratios = [c for c in names if c != orca_name and orca_name in by]
    print("| steps | " + " | ".join(names) + "".join(f" | {c} / ORCA" for c in ratios) + " |")
    print("|" + " --- |" * (1 + len(names) + len(ratios)))
    for start in range(0, longest, window):
        rate = {}
        for c in names:
            part = by[c]["seconds"][start : start + window]
            rate[c] = n / statistics.median(part) if part else None
        cells = [f"{rate[c] / 1e6:.3f} M" if rate[c] else "—" for c in names]
        orca = rate.get(orca_name)
        cells += [f"{rate[c] / orca:.2f}×" if rate[c] and orca else "—" for c in ratios]
        print(f"| {start + 1}–{min(start + window, longest)} | " + " | ".join(cells) + " |")


def pin_to_one_core() -> str:
    """Pins this process to the last CPU it may run on, before any thread
    starts (every later thread inherits it); says where, for the header."""
    if not hasattr(os, "sched_setaffinity"):
        return "not pinned (no sched_setaffinity on this platform)"
    cpu = max(os.sched_getaffinity(0))
    os.sched_setaffinity(0, {cpu})
    return f"pinned to CPU {cpu}"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="small circles, few steps: checks the script runs")
    ap.add_argument("--copies", type=int, nargs="+", default=[1, 4, 16], help="tiled copies of the circle")
    ap.add_argument(
        "--capped-copies",
        type=int,
        nargs="*",
        default=[64, 256],
        help="tiled copies run only for the first --capped-steps steps (16 000 and 64 000 agents: the rate, not the makespan)",
    )
    ap.add_argument("--capped-steps", type=int, default=BUSY_STEPS)
    ap.add_argument("--crowd", type=int, nargs="*", default=[1000], help="agents on one big circle (as far apart as in the classic)")
    ap.add_argument("--max-steps", type=int, default=10000)
    ap.add_argument("--numpy-max-robots", type=int, default=250, help="skip the all-pairs NumPy controller beyond")
    ap.add_argument("--threads", type=int, default=1, help="nsb.Swarm's threads (default 1: one core)")
    ap.add_argument(
        "--pin",
        action=argparse.BooleanOptionalAction,
        default=None,
        help="pin the process to one CPU (default: on one thread)",
    )
    ap.add_argument(
        "--phases",
        type=int,
        default=250,
        help="window (steps) of the by-phase table of the first layout, printed at the end; 0: none",
    )
    args = ap.parse_args()
    per_circle, circle, copies, max_steps = 250, CIRCLE, args.copies, args.max_steps
    crowds = args.crowd
    if args.quick:
        # 40 agents on a 40 m circle (gaps of 3.3 m at the start) cross within the cap.
        per_circle, circle, copies, max_steps, crowds = 40, 40.0, [1, 2], 600, [60]
        args.capped_copies, args.capped_steps = [3], 50
    pin = args.pin if args.pin is not None else args.threads == 1
    where = pin_to_one_core() if pin else "not pinned"
    kinds = [NsbSwarm, NsbSwarmRvo2, Orca, PushAway]
    if pyrvo is None:
        print("pyrvo is not installed (pip install pyrvo): ORCA skipped", file=sys.stderr)
        kinds.remove(Orca)
    print(
        f"Python {platform.python_version()}, NumPy {np.__version__}, nsb {nsb.__version__}, "
        f"pyrvo {'missing' if pyrvo is None else 'present'}; nsb threads {args.threads}, {where}; "
        f"{per_circle} agents on a {circle:g} m circle, cap {max_steps} steps"
    )
    print(f"load average at the start: {' '.join(f'{x:.1f}' for x in os.getloadavg())}")
    header = (
        f"| robots | contestant | agent-steps/s, median step of the first {BUSY_STEPS} "
        f"| agent-steps/s, first {BUSY_STEPS} steps | agent-steps/s, whole run "
        "| median step | all arrived at | stepping until all arrived | never arrived "
        "| collision pair-steps | robots touched | closest pair "
        f"| agent-steps/s, median step of the first {BUSY_STEPS}, with the count between steps |"
    )
    print(header)
    print("|" + " --- |" * 13)
    layouts = [(f"{k * per_circle}", tiled_circles(k, per_circle, circle, SPACING), max_steps) for k in copies]
    layouts += [
        (f"{k * per_circle} (first {args.capped_steps} steps)", tiled_circles(k, per_circle, circle, SPACING), args.capped_steps)
        for k in args.capped_copies
    ]
    layouts += [(f"{n} crowd", crowd(n, per_circle, circle), max_steps) for n in crowds]
    first_rows = None
    for label, layout, cap in layouts:
        rows = []
        first_rows = rows if first_rows is None else first_rows
        for kind in kinds:
            if kind is PushAway and len(layout[0]) > args.numpy_max_robots:
                continue
            r = race(kind, layout, cap, args.threads)
            rows.append(r)
            took = f"{r['total']:.2f} s" if r["makespan"] else "—"
            print(
                f"| {label} | {r['contestant']} | {r['busy_median_rate'] / 1e6:.3f} M "
                f"| {r['busy_rate'] / 1e6:.3f} M | {r['rate'] / 1e6:.3f} M | "
                f"{r['median_step_us']:.0f} µs | {r['makespan'] or '—'} | "
                f"{took} | "
                f"{r['never'] if cap == max_steps else '—'} | "
                f"{r['pair_steps']} | {r['touched']} | {r['closest']:.4f} m "
                f"| {r['counted_median_rate'] / 1e6:.3f} M |",
                flush=True,
            )
        by = {r["contestant"]: r for r in rows}
        if Orca.name in by:
            orca = by[Orca.name]
            for kind in (NsbSwarm, NsbSwarmRvo2):
                nsb_r = by[kind.name]
                both = nsb_r["makespan"] and orca["makespan"]
                span = f"{nsb_r['makespan'] / orca['makespan']:.2f}×" if both else "—"
                took = f"{nsb_r['total'] / orca['total']:.3f}×" if both else "—"
                print(
                    f"|   | {kind.name} / ORCA | {nsb_r['busy_median_rate'] / orca['busy_median_rate']:.2f}× "
                    f"| {nsb_r['busy_rate'] / orca['busy_rate']:.2f}× "
                    f"| {nsb_r['rate'] / orca['rate']:.2f}× | | {span} | {took} | | | | "
                    f"| {nsb_r['counted_median_rate'] / orca['counted_median_rate']:.2f}× |",
                    flush=True,
                )
    if args.phases > 0 and first_rows:
        phase_table(first_rows, args.phases)
    return 0


if __name__ == "__main__":
    sys.exit(main())
