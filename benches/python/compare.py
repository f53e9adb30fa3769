"""nsb from Python against the plain-NumPy baseline, in one process.

Checks first that both compute the same thing (the baseline's commands agree
with nsb's along nsb's own trajectory, and for the batch of N robots), then
times, with timeit's repeat and the median of the repeats:

- one step for one robot: ``nsb.Controller.step`` vs ``numpy_nsb.step``;
- one step for N robots: ``nsb.Controller.step_many`` vs ``numpy_nsb.step_many``;
- a whole run of the paper's scenario: ``nsb.simulate`` vs ``numpy_nsb.simulate``;
- ``nsb.Controller.step`` with the position in each form a user may hold
  (``input_forms.py``, which also runs alone).

Prints a table and, with ``--json FILE``, writes the figures for the report.

Usage: python benches/python/compare.py [--quick] [--json out/bench/python.json]
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import sys
import timeit
from pathlib import Path

import numpy as np

# One core for nsb, as issue #11's `step_many` target is stated (from 32 768
# rows on `step_many` would otherwise split the batch over every core); set
# RAYON_NUM_THREADS to measure more. Read by rayon when nsb first uses it.
os.environ.setdefault("RAYON_NUM_THREADS", "1")

import nsb  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
import input_forms  # noqa: E402
import numpy_nsb as base  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
SCENARIO = ROOT / "scenarios" / "paper.toml"
SCHEME = "nsb"


def median_seconds(stmt, number: int, repeat: int) -> float:
    """Median over ``repeat`` runs of the time of one call, each run ``number`` calls."""
    return median_and_best(stmt, number, repeat)[0]


def median_and_best(stmt, number: int, repeat: int) -> tuple[float, float]:
    """The median and the fastest of ``repeat`` runs, as the time of one call (each run
    ``number`` calls); the fastest is the run least disturbed by other load."""
    runs = timeit.repeat(stmt, number=number, repeat=repeat)
    return statistics.median(runs) / number, min(runs) / number


def check_same_scenario(scenario: nsb.Scenario) -> None:
    """The baseline's constants are the scenario file's (so both run one scenario)."""
    obstacle, goal = scenario.tasks
    pairs = [
        ("start", scenario.start, base.START),
        ("goal", goal.target, base.GOAL),
        ("obstacle centre", obstacle.centre, base.OBSTACLE),
        ("thr", obstacle.thr, base.THR),
        ("d", obstacle.d, base.D),
        ("lambda1", obstacle.gain, base.LAMBDA_1),
        ("lambda2", goal.gain, base.LAMBDA_2),
        ("dt", scenario.dt, base.DT),
        ("goal max speed", goal.max_speed, base.MAX_SPEED),
        ("speed limit", scenario.speed_limit, base.MAX_SPEED),
        ("goal tolerance", scenario.goal_tolerance, base.GOAL_TOLERANCE),
        ("LCS dead band", obstacle.dead_band, base.LCS_DEAD_BAND),
    ]
    for name, ours, theirs in pairs:
        if not np.array_equal(np.asarray(ours), np.asarray(theirs)):
            raise SystemExit(f"baseline differs from {SCENARIO} in {name}: {theirs} vs {ours}")
    if obstacle.activation != "geometric" or obstacle.reference != "lower_priority":
        raise SystemExit(f"{SCENARIO}: the baseline implements the geometric rule on the lower-priority velocity")


def check_agreement(scenario: nsb.Scenario, P: np.ndarray) -> dict[str, float]:
    """Largest differences between the baseline and nsb; exits if they disagree."""
    worst = {}
    for scheme in ("lcs", "msc", "nsb", "nsb-strict"):
        result = nsb.simulate(scenario, scheme)
        # One step at each state of nsb's trajectory: robust to chattering at sigma = d.
        one = max(np.abs(base.step(p, scheme) - v).max() for p, v in zip(result.p, result.v))
        controller = nsb.Controller.from_scenario(scenario, scheme)
        many = np.abs(base.step_many(P, scheme) - controller.step_many(P)).max()
        ps, _ = base.simulate(scheme)
        if len(ps) != len(result.p):
            raise SystemExit(f"{scheme}: baseline run takes {len(ps)} steps, nsb {len(result.p)}")
        run = np.abs(ps - result.p).max()
        for name, value in (("step", one), ("step_many", many), ("trajectory", run)):
            if not value <= 1e-9:
                raise SystemExit(f"{scheme}: baseline and nsb disagree ({name}: max |diff| = {value:.3g})")
            worst[name] = max(worst.get(name, 0.0), float(value))
        worst[f"steps_{scheme}"] = len(result.p)
    return worst


def blas_info() -> str:
    try:
        from threadpoolctl import threadpool_info
    except ImportError:
        return "threadpoolctl not installed"
    return "; ".join(
        f"{i.get('internal_api')} {i.get('version')} {i.get('architecture')} threads={i.get('num_threads')}"
        for i in threadpool_info()
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer repeats (a smoke run)")
    parser.add_argument("--json", type=Path, help="write the figures to this file")
    parser.add_argument("--n", type=int, default=100_000, help="robots for step_many (default 100000)")
    args = parser.parse_args()
    repeat = 3 if args.quick else 15

    scenario = nsb.Scenario.from_toml(SCENARIO)
    check_same_scenario(scenario)
    rng = np.random.default_rng(5)
    # Robots scattered over the scenario: about a tenth inside the detection zone.
    P = np.column_stack([rng.uniform(0.0, 40.0, args.n), rng.uniform(-15.0, 5.0, args.n)])
    agreement = check_agreement(scenario, P)

    controller = nsb.Controller.from_scenario(scenario, SCHEME)
    p_out = np.array([0.0, 0.0])  # outside the detection zone
    p_in = np.array([13.21289, -0.99097])  # sample k = 53: sigma = 7.88 < d, heading in
    assert not controller.step_detailed(p_out).tasks[0].active
    assert controller.step_detailed(p_in).tasks[0].active
    controller.reset()

    rows = []  # (what, nsb seconds, numpy seconds, unit count)
    for where, p in (("outside", p_out), ("inside", p_in)):
        ours = median_seconds(lambda: controller.step(p), 20_000, repeat)
        theirs = median_seconds(lambda: base.step(p, SCHEME), 2_000, repeat)
        rows.append((f"step, one robot ({where})", ours, theirs, 1))
    ours, many_best = median_and_best(lambda: controller.step_many(P), 3, repeat)
    theirs = median_seconds(lambda: base.step_many(P, SCHEME), 3, repeat)
    rows.append((f"step_many, N = {args.n}", ours, theirs, args.n))
    steps = agreement[f"steps_{SCHEME}"]
    ours = median_seconds(lambda: nsb.simulate(scenario, SCHEME), 200, repeat)
    theirs = median_seconds(lambda: base.simulate(SCHEME), 5, repeat)
    rows.append((f"simulate, paper scenario ({steps} steps)", ours, theirs, steps))
    forms = input_forms.measure(controller, 2_000, 201 if repeat > 3 else 3)

    print(f"python {platform.python_version()}, numpy {np.__version__}, nsb {nsb.__version__}")
    print(f"BLAS: {blas_info()}")
    print(f"OPENBLAS_CORETYPE={os.environ.get('OPENBLAS_CORETYPE', '')!r}")
    print("agreement with nsb (max |diff|): " + ", ".join(f"{k} {v:.2g}" for k, v in agreement.items() if not k.startswith("steps")))
    print(f"scheme {SCHEME}, medians of {repeat} repeats")
    print(f"{'what':44} {'nsb':>12} {'numpy':>12} {'numpy/nsb':>10}")
    for what, ours, theirs, count in rows:
        print(f"{what:44} {fmt(ours):>12} {fmt(theirs):>12} {theirs / ours:>9.1f}x")
    many = rows[2]
    threads = os.environ["RAYON_NUM_THREADS"]
    print(
        f"step_many: nsb {many[3] / many[1] / 1e6:.1f} M robot-steps/s (fastest repeat {many[3] / many_best / 1e6:.1f} M/s,"
        f" RAYON_NUM_THREADS={threads}), numpy {many[3] / many[2] / 1e6:.1f} M robot-steps/s"
    )
    input_forms.print_table(forms)

    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(
            json.dumps(
                {
                    "python": platform.python_version(),
                    "numpy": np.__version__,
                    "blas": blas_info(),
                    "repeat": repeat,
                    "scheme": SCHEME,
                    "agreement": agreement,
                    "rows": [
                        {"what": w, "nsb_s": o, "numpy_s": t, "count": c} for w, o, t, c in rows
                    ],
                    "input_forms": forms,
                    "step_many_best_s": many_best,
                    "step_many_threads": int(threads),
                },
                indent=2,
            )
        )


def fmt(seconds: float) -> str:
    for unit, scale in (("s", 1.0), ("ms", 1e-3), ("µs", 1e-6), ("ns", 1e-9)):
        if seconds >= scale:
            return f"{seconds / scale:.3g} {unit}"
    return f"{seconds / 1e-9:.3g} ns"


if __name__ == "__main__":
    main()
