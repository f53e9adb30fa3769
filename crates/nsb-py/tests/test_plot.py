"""nsb.plot draws the paper's figures from a Result; nsb imports without matplotlib."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

import nsb
from conftest import PAPER_TOML, ROOT

matplotlib = pytest.importorskip("matplotlib", reason="the plot tests need matplotlib (nsb[plot])")
matplotlib.use("Agg")


@pytest.mark.parametrize("kind", ["trajectory", "velocity", "distance", "angles", "activation"])
def test_each_figure_draws_the_runs_data(runs, kind, tmp_path):
    r = runs["nsb"]
    fig = nsb.plot(r, kind)
    ax = fig.axes[0]
    lines = {line.get_label(): line for line in ax.get_lines()}
    if kind == "trajectory":
        line = lines["NSB"]
        assert np.array_equal(line.get_xdata(), r.p[:, 0]) and np.array_equal(line.get_ydata(), r.p[:, 1])
        # Forbidden (d) and detection (thr) circles around the point obstacle.
        for label, radius in [("obstacle: d = 8", 8.0), ("obstacle: thr = 10", 10.0)]:
            zone = lines[label]
            dist = np.hypot(zone.get_xdata() - 20.0, zone.get_ydata() + 5.0)
            assert np.allclose(dist, radius)
    elif kind == "distance":
        assert np.array_equal(lines["NSB σ (obstacle)"].get_ydata(), r.tasks[0].sigma)
        levels = sorted(float(line.get_ydata()[0]) for name, line in lines.items() if "=" in name)
        assert levels == [8.0, 10.0]
    elif kind == "angles":
        assert np.array_equal(lines["θ"].get_ydata(), r.tasks[0].theta, equal_nan=True)
        assert np.array_equal(lines["rng"].get_ydata(), r.tasks[0].rng)
    elif kind == "velocity":
        assert np.allclose(lines["command ‖v‖"].get_ydata(), np.linalg.norm(r.v, axis=1))
    else:
        assert np.array_equal(lines["activation"].get_ydata(), r.tasks[0].activation)
    fig.savefig(tmp_path / f"{kind}.png")
    assert (tmp_path / f"{kind}.png").stat().st_size > 1000


def test_all_figures_and_comparisons(runs, tmp_path):
    fig = nsb.plot([runs["lcs"], runs["msc"], runs["nsb"]])
    assert len([a for a in fig.axes if a.get_visible()]) == 5
    labels = [line.get_label() for line in fig.axes[0].get_lines()]
    assert {"LCS", "MSC", "NSB"} <= set(labels)
    fig.savefig(tmp_path / "all.png")


def test_into_given_axes_and_bad_arguments(runs):
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots()
    assert nsb.plot(runs["nsb"], "distance", ax=ax) is fig
    with pytest.raises(ValueError, match="unknown figure 'fig11'"):
        nsb.plot(runs["nsb"], "fig11")
    with pytest.raises(ValueError, match="'goal' is a goal, not an obstacle"):
        nsb.plot(runs["nsb"], "angles", task="goal")
    with pytest.raises(ValueError, match="no task named 'wall'"):
        nsb.plot(runs["nsb"], "distance", task="wall")
    with pytest.raises(ValueError, match="pass ax only with one kind"):
        nsb.plot(runs["nsb"], ax=ax)
    with pytest.raises(TypeError):
        nsb.plot([1, 2])  # type: ignore[list-item]


def test_nsb_imports_without_matplotlib():
    code = (
        "import sys; sys.modules['matplotlib'] = None\n"
        "import nsb\n"
        "c = nsb.Controller([nsb.Goal((1, 0))]); assert c.step([0, 0])[0] == 1.0\n"
        "r = nsb.simulate(nsb.Scenario.from_str(open(sys.argv[1]).read()))\n"
        "try:\n"
        "    nsb.plot(r)\n"
        "except ImportError as e:\n"
        "    print(e)\n"
    )
    done = subprocess.run(
        [sys.executable, "-c", code, str(PAPER_TOML)], capture_output=True, text=True, check=True
    )
    assert "pip install 'nsb[plot]'" in done.stdout


def test_the_paper_example_writes_every_figure(tmp_path):
    done = subprocess.run(
        [sys.executable, str(ROOT / "examples" / "paper.py"), "--out", str(tmp_path)],
        capture_output=True, text=True, check=True,
    )
    assert "nsb : 201 steps, goal at 10.05 s" in done.stdout
    assert "lcs : 356 steps" in done.stdout and "msc : 198 steps" in done.stdout
    names = sorted(p.name for p in tmp_path.glob("*.png"))
    assert names == sorted([
        "comparison.png", "fig10-nsb-activation.png", "fig5a-lcs-trajectory.png",
        "fig5b-lcs-zoom.png", "fig6-msc-trajectory.png", "fig7a-nsb-trajectory.png",
        "fig7b-nsb-velocities.png", "fig8-nsb-distance.png", "fig9-nsb-theta-rng.png",
    ])
    assert all((tmp_path / n).stat().st_size > 10_000 for n in names)
