"""nsb.plot draws the paper's figures from a Result; nsb imports without matplotlib."""

from __future__ import annotations

import re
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


# Runs that pass validation with extreme numbers: nsb.plot draws them with
# finite axes chosen from what was simulated, without a warning.

def _variant(name: str, changes: dict[str, str]) -> str:
    """Scenario `name` with each line starting with a key replaced by its value."""
    lines = (ROOT / "scenarios" / f"{name}.toml").read_text().splitlines()
    for start, new in changes.items():
        found = [i for i, line in enumerate(lines) if line.startswith(start)]
        assert found, f"{name}.toml has no line starting with {start!r}"
        lines[found[0]] = new
    return "\n".join(lines)


EXTREME = {
    "thr 1e308": ("collinear", {"thr = ": "thr = 1e308"}),
    "thr 1e9": ("collinear", {"thr = ": "thr = 1e9"}),
    "unicycle thr 1e308": ("unicycle", {"thr = ": "thr = 1e308"}),
    "wall thr 1e308": ("corridor", {"thr = 5.0": "thr = 1e308"}),
    "box to 1e305": ("corridor", {
        "vertices = [[18.0, 5.0]": "vertices = [[18.0, 5.0], [1e305, 5.0], [1e305, 1e305], [18.0, 20.0]]",
    }),
    "start and goal 1e308": ("collinear", {
        "start = ": "start = [1e308, -1e308]", "position = ": "position = [-1e308, 1e308]",
    }),
    "far away 1e9": ("collinear", {
        "start = ": "start = [-1e9, -1e9]", "centre = ": "centre = [-999999980.0, -1e9]",
        "position = ": "position = [-999999960.0, -1e9]",
    }),
    "centre 1e308": ("collinear", {"centre = ": "centre = [1e308, 0.0]"}),
    "centre 1e305": ("collinear", {"centre = ": "centre = [20.0, -1e305]"}),
    "racing obstacle": ("moving", {"velocity = ": "velocity = [0.0, -1e300]"}),
    "huge speeds": ("paper", {"speed_limit = ": "", "max_speed = ": "", "gain = 1.0": "gain = 1e300"}),
}
# Within any range the core may come to enforce (about 1e9): must be accepted.
MUST_RUN = {"thr 1e9", "far away 1e9"}


@pytest.fixture
def hang_guard():
    """Turns a plot that never finishes into a failure (no timing test)."""
    import signal

    def fail(*_: object) -> None:
        raise TimeoutError("nsb.plot did not finish")

    old = signal.signal(signal.SIGALRM, fail)
    signal.alarm(300)
    yield
    signal.alarm(0)
    signal.signal(signal.SIGALRM, old)


def _assert_finite_figure(fig, tmp_path, name: str) -> None:
    import io
    import re

    for ax in fig.axes:
        if not ax.get_visible():
            continue
        for lo, hi in (ax.get_xlim(), ax.get_ylim()):
            assert np.isfinite([lo, hi]).all() and lo < hi and max(abs(lo), abs(hi)) <= 1e15, (
                name, ax.get_title(), lo, hi)
    buf = io.StringIO()
    fig.savefig(buf, format="svg")
    svg = buf.getvalue()
    for d in re.findall(r' d="([^"]*)"', svg):
        assert not re.search(r"nan|inf", d, re.I), (name, d[:200])
    numbers = [float(v) for d in re.findall(r' d="([^"]*)"', svg) for v in re.findall(r"-?\d+\.?\d*(?:e-?\d+)?", d)]
    assert numbers and max(abs(v) for v in numbers) < 1e5, name
    fig.savefig(tmp_path / f"{name}.png", dpi=40)


@pytest.mark.filterwarnings("error")
@pytest.mark.parametrize("case", sorted(EXTREME))
def test_extreme_runs_draw_with_finite_axes(case, tmp_path, hang_guard):
    import matplotlib.pyplot as plt

    name, changes = EXTREME[case]
    try:
        scenario = nsb.Scenario.from_str(_variant(name, changes), f"{name}.toml")
    except nsb.ScenarioError as e:
        # Refused up front is fine too, with the field named (never for MUST_RUN).
        assert case not in MUST_RUN, e
        assert re.match(rf"{name}\.toml:\d+:\d+: \S+: ", str(e)), e
        return
    runs = [nsb.simulate(scenario, k) for k in scenario.schemes]
    _assert_finite_figure(nsb.plot(runs), tmp_path, case)
    fig, ax = plt.subplots()
    nsb.plot(runs, "trajectory", ax=ax)
    _assert_finite_figure(fig, tmp_path, f"{case} trajectory")
    plt.close("all")


def test_a_huge_detection_zone_leaves_the_runs_in_view():
    import matplotlib.pyplot as plt

    # The largest detection distance the core accepts (1e9 cm).
    name, changes = EXTREME["thr 1e9"]
    scenario = nsb.Scenario.from_str(_variant(name, changes))
    runs = [nsb.simulate(scenario, k) for k in scenario.schemes]
    fig = nsb.plot(runs)
    fig.canvas.draw()
    trajectory, distance = fig.axes[0], fig.axes[2]
    (x0, x1), (y0, y1) = trajectory.get_xlim(), trajectory.get_ylim()
    # Start at x = 0 and goal at x = 40 in view, and not much more.
    assert -10 < x0 < 0 and 40 < x1 < 60 and y1 - y0 < 100, (x0, x1, y0, y1)
    labels = distance.get_legend_handles_labels()[1]
    assert "thr = 1e+09 (off the scale)" in labels and "d = 8" in labels
    assert distance.get_ylim()[1] < 100
    plt.close("all")


def test_runs_beyond_the_drawable_range_say_so():
    name, changes = EXTREME["start and goal 1e308"]
    try:
        scenario = nsb.Scenario.from_str(_variant(name, changes))
    except nsb.ScenarioError:
        return  # refused up front: nothing to draw
    fig = nsb.plot(nsb.simulate(scenario), "trajectory")
    texts = [t.get_text() for t in fig.axes[0].texts]
    assert texts == ["Nothing to plot:\nno position of the runs is finite and within ±1e+15 cm."]
