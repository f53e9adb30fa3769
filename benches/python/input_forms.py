"""What the form of the position costs in ``nsb.Controller.step``.

One controller (the paper's scenario, scheme ``nsb``) steps at one position
given in each form a user may have at hand: a float64 ndarray, an int or
float32 ndarray, a list or tuple of Python floats or ints, a list of NumPy
scalars, and an array-like that is none of these (an ``array.array``, which
nsb hands to NumPy to convert, as it does every form it does not read
itself). The point lies outside the detection zone, where a step is
cheapest, so that the conversion's share is largest. ``np.zeros(2)`` is timed
beside them for scale.

timeit runs ``step(p)`` ``--number`` times per repeat; the repeats take the
forms in turn (so that a slow moment of a shared machine touches all forms
alike) and are short (well within a scheduler time slice), and each form's
figure is the median of its repeats, beside its fastest repeat (the least
disturbed by other processes). The ratio is of the medians, to the fastest
form; the issue's target is every form within 1.2x.

Usage: python benches/python/input_forms.py [--quick] [--json FILE]
"""

from __future__ import annotations

import argparse
import array
import json
import platform
import statistics
import timeit
from pathlib import Path

import numpy as np

import nsb

ROOT = Path(__file__).resolve().parents[1].parent
SCENARIO = ROOT / "scenarios" / "paper.toml"
TARGET_RATIO = 1.2


def forms() -> dict[str, object]:
    """The same position, (1, -2) cm, in each form (outside the detection zone)."""
    return {
        "ndarray float64": np.array([1.0, -2.0]),
        "ndarray int64": np.array([1, -2]),
        "ndarray float32": np.array([1.0, -2.0], dtype=np.float32),
        "list of floats": [1.0, -2.0],
        "list of ints": [1, -2],
        "tuple of floats": (1.0, -2.0),
        "tuple of ints": (1, -2),
        "list of np.float32": list(np.array([1.0, -2.0], dtype=np.float32)),
        "list of np.int64": list(np.array([1, -2])),
        "array.array('d')": array.array("d", [1.0, -2.0]),
    }


def measure(controller: nsb.Controller, number: int, repeat: int) -> list[dict[str, object]]:
    """Median seconds per `controller.step(p)` for each form, and the ratio to the fastest."""
    inputs = forms()
    # Every form must give the same command (the bench would compare different work otherwise).
    expected = controller.step(inputs["ndarray float64"])
    for name, p in inputs.items():
        if not np.array_equal(controller.step(p), expected):
            raise SystemExit(f"{name}: a different command than the float64 array")
    timers = {name: timeit.Timer("step(p)", globals={"step": controller.step, "p": p}) for name, p in inputs.items()}
    timers["np.zeros(2), for scale"] = timeit.Timer("zeros(2)", globals={"zeros": np.zeros})
    runs: dict[str, list[float]] = {name: [] for name in timers}
    for _ in range(repeat):
        for name, timer in timers.items():
            runs[name].append(timer.timeit(number) / number)
    medians = {name: statistics.median(r) for name, r in runs.items()}
    fastest = min(t for name, t in medians.items() if name in inputs)
    return [
        {
            "form": name,
            "seconds": t,
            "fastest_repeat": min(runs[name]),
            "ratio": t / fastest if name in inputs else None,
        }
        for name, t in medians.items()
    ]


def print_table(rows: list[dict[str, object]]) -> None:
    print(f"{'Controller.step(p), form of p':36} {'median':>10} {'/ fastest':>10} {'fastest repeat':>15}")
    for r in rows:
        ratio = "" if r["ratio"] is None else f"{r['ratio']:.2f}x"
        print(f"{r['form']:36} {r['seconds'] * 1e6:>7.3f} µs {ratio:>10} {r['fastest_repeat'] * 1e6:>12.3f} µs")
    worst = max((r for r in rows if r["ratio"] is not None), key=lambda r: r["ratio"])
    print(f"slowest form / fastest: {worst['ratio']:.2f}x ({worst['form']}; target ≤ {TARGET_RATIO}x)")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer repeats (a smoke run)")
    parser.add_argument("--json", type=Path, help="write the figures to this file")
    parser.add_argument("--number", type=int, default=2_000, help="calls per repeat (default 2000)")
    args = parser.parse_args()
    repeat = 3 if args.quick else 201
    controller = nsb.Controller.from_scenario(nsb.Scenario.from_toml(SCENARIO), "nsb")
    rows = measure(controller, args.number, repeat)
    print(f"python {platform.python_version()}, numpy {np.__version__}, nsb {nsb.__version__}")
    print(f"paper scenario, scheme nsb; medians of {repeat} repeats of {args.number} calls")
    print_table(rows)
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps({"repeat": repeat, "number": args.number, "rows": rows}, indent=2))


if __name__ == "__main__":
    main()
