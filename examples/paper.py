"""Reproduces the paper's figures 5-10 from Python with nsb.plot.

Runs the paper's scenario (scenarios/paper.toml, section IV of Acosta Gil,
Hincapié Reyes & Acosta Amaya 2011) under LCS, MSC and NSB, prints each run's
summary and writes one PNG per figure:

    python examples/paper.py [--out out/python]

Needs `pip install ./crates/nsb-py[plot]` (or `make python`, then
`.venv/bin/python examples/paper.py`).
"""

from __future__ import annotations

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # files only, no window

import nsb  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=ROOT / "out" / "python", help="output directory")
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)

    scenario = nsb.Scenario.from_toml(ROOT / "scenarios" / "paper.toml")
    runs = {scheme: nsb.simulate(scenario, scheme) for scheme in ("lcs", "msc", "nsb")}
    for scheme, run in runs.items():
        s = run.summary
        print(
            f"{scheme:4}: {s['steps']} steps, goal at {s['time_to_goal']:.2f} s, "
            f"min clearance {s['min_clearance'][0]:.3f} cm, "
            f"{s['time_in_forbidden']:.2f} s in the forbidden zone ({s['forbidden_entries']} entries)"
        )

    figures = {
        "fig5a-lcs-trajectory": (runs["lcs"], "trajectory"),
        "fig6-msc-trajectory": (runs["msc"], "trajectory"),
        "fig7a-nsb-trajectory": (runs["nsb"], "trajectory"),
        "fig7b-nsb-velocities": (runs["nsb"], "velocity"),
        "fig8-nsb-distance": (runs["nsb"], "distance"),
        "fig9-nsb-theta-rng": (runs["nsb"], "angles"),
        "fig10-nsb-activation": (runs["nsb"], "activation"),
    }
    written = []
    for name, (run, kind) in figures.items():
        fig = nsb.plot(run, kind)
        fig.axes[0].set_title(f"{fig.axes[0].get_title()} ({run.scheme.upper()})")
        written.append(args.out / f"{name}.png")
        fig.savefig(written[-1], dpi=120)

    # Fig. 5b: zoom on the forbidden zone, where LCS goes in and out.
    fig = nsb.plot(runs["lcs"], "trajectory")
    ax = fig.axes[0]
    ax.set_adjustable("box")  # keep the aspect, honour the limits
    ax.set_xlim(13, 19)
    ax.set_ylim(-1.5, 3.5)
    ax.set_title("Trajectory, zoom on the forbidden zone (LCS)")
    written.append(args.out / "fig5b-lcs-zoom.png")
    fig.savefig(written[-1], dpi=120)

    # All three schemes on one page.
    fig = nsb.plot(list(runs.values()))
    written.append(args.out / "comparison.png")
    fig.savefig(written[-1], dpi=100)

    for path in written:
        print(f"wrote {path.relative_to(ROOT) if path.is_relative_to(ROOT) else path}")


if __name__ == "__main__":
    main()
