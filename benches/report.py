"""Writes the benchmark section of BENCHMARKS.md and the growth plot from one `make bench` run.

Reads what that run left behind:
- criterion's estimates, ``target/criterion/<group>/<bench>/[<param>/]new/{benchmark,estimates}.json``
  (the median is ``estimates.json``'s ``median.point_estimate``, in ns);
- ``target/bench/python.json`` from ``benches/python/compare.py --json`` (with the
  position forms of ``benches/python/input_forms.py``);
- ``target/bench/cli.json`` from hyperfine's ``--export-json``;
- ``target/bench/instructions.json`` from ``benches/count.py`` (callgrind);

and replaces only the text between the ``<!-- bench:begin -->`` and
``<!-- bench:end -->`` markers of BENCHMARKS.md (other sections, such as the
firmware's, are left alone), creating the file or the markers if absent.

Usage: python benches/report.py   (from the repository root, by `make bench`)
"""

from __future__ import annotations

import json
import os
import platform
import subprocess
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
CRITERION = ROOT / "target" / "criterion"
OUT = ROOT / "target" / "bench"
REPORT = ROOT / "BENCHMARKS.md"
PLOT = ROOT / "benches" / "growth.svg"
BEGIN, END = "<!-- bench:begin -->", "<!-- bench:end -->"
SCHEMES = ["lcs", "msc", "nsb", "nsb-strict"]
COUNTS = [1, 2, 4, 8, 16, 32]

# The targets (measured, never asserted).
TARGET_NSB_NS = 30.0
# Issue #11: the single-robot step of its swarms, NSB with avoidance on (f64).
TARGET_NSB_INSIDE_NS = 20.0
TARGET_STRICT_RATIO = 2.0
TARGET_PY_STEP_S = 1e-6
TARGET_PY_VS_NUMPY = 20.0
TARGET_MANY_RATE = 20e6
# Issue #11: `step_many` on one core.
TARGET_MANY_RATE_ONE_CORE = 30e6
TARGET_MANY_VS_NUMPY = 5.0
TARGET_CLI_S = 0.050
TARGET_FORM_RATIO = 1.2


def criterion_medians() -> tuple[dict[str, float], dict[str, float]]:
    """Median time in ns of every criterion benchmark, keyed ``group/function[/param]``,
    and the fastest of its samples (per iteration): the least disturbed by other load."""
    medians, fastest = {}, {}
    for estimates in CRITERION.glob("**/new/estimates.json"):
        meta = json.loads((estimates.parent / "benchmark.json").read_text())
        key = "/".join(
            part for part in (meta["group_id"], meta.get("function_id"), meta.get("value_str")) if part
        )
        medians[key] = json.loads(estimates.read_text())["median"]["point_estimate"]
        sample = json.loads((estimates.parent / "sample.json").read_text())
        fastest[key] = min(t / i for t, i in zip(sample["times"], sample["iters"]))
    return medians, fastest


def command(*args: str) -> str:
    try:
        return subprocess.run(args, capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "?"


def machine() -> list[str]:
    model = next(
        (line.split(":", 1)[1].strip() for line in command("lscpu").splitlines() if line.startswith("Model name")),
        "?",
    )
    return [
        f"- CPU: {model}, `nproc` = {command('nproc')} (a shared virtual machine: absolute times drift"
        " from run to run by ±20 % or more; the ratios below are taken within one run)",
        f"- {command('rustc', '--version')}, bench profile `lto = true, codegen-units = 1`",
        f"- {platform.system()} {platform.release()}, Python {platform.python_version()}",
    ]


def ns(x: float) -> str:
    return f"{x:.1f} ns" if x < 1000 else f"{x / 1000:.2f} µs"


def seconds(x: float) -> str:
    for unit, scale in (("s", 1.0), ("ms", 1e-3), ("µs", 1e-6)):
        if x >= scale:
            return f"{x / scale:.3g} {unit}"
    return f"{x * 1e9:.3g} ns"


def verdict(ok: bool, text: str) -> str:
    return f"{'met' if ok else '**missed**'}: {text}"


def step_table(m: dict[str, float], fast: dict[str, float], ir: dict[str, float]) -> list[str]:
    lines = [
        "| scheme | f64 outside | f64 inside | f32 outside | f32 inside |",
        "| --- | ---: | ---: | ---: | ---: |",
    ]
    for s in SCHEMES:
        cells = []
        for ty in ("f64", "f32"):
            for w in ("outside", "inside"):
                key = f"step/{s}_{ty}/{w}"
                extra = [f"fastest {ns(fast[key])}"] + ([f"{ir[key]:.0f} instr."] if key in ir else [])
                cells.append(f"{ns(m[key])} ({', '.join(extra)})")
        lines.append(f"| {s} | " + " | ".join(cells) + " |")
    return lines


def blocks_table(m: dict[str, float]) -> list[str]:
    lines = ["| block | median |", "| --- | ---: |"]
    for key in sorted(k for k in m if k.split("/")[0] in ("linalg", "task", "combine", "batch")):
        lines.append(f"| `{key}` | {ns(m[key])} |")
    return lines


def slope(ys: list[float]) -> float:
    """Least-squares slope over all counts: the cost of one more task."""
    mx, my = sum(COUNTS) / len(COUNTS), sum(ys) / len(ys)
    return sum((x - mx) * (y - my) for x, y in zip(COUNTS, ys)) / sum((x - mx) ** 2 for x in COUNTS)


def growth(m: dict[str, float], ir: dict[str, float]) -> tuple[list[str], dict[str, float]]:
    lines = [
        "| obstacle tasks (+ goal) | " + " | ".join(str(n) for n in COUNTS) + " | per added task |",
        "| --- | " + " | ".join("---:" for _ in COUNTS) + " | ---: |",
    ]
    slopes = {}
    for s in ("nsb", "nsb-strict"):
        ys = [m[f"growth_{s}/{n}"] for n in COUNTS]
        slopes[s] = slope(ys)
        lines.append(f"| {s}, time | " + " | ".join(ns(y) for y in ys) + f" | {ns(slopes[s])} |")
        if all(f"growth_{s}/{n}" in ir for n in COUNTS):
            counts = [ir[f"growth_{s}/{n}"] for n in COUNTS]
            lines.append(
                f"| {s}, instructions | " + " | ".join(f"{c:.0f}" for c in counts) + f" | {slope(counts):.0f} |"
            )
    return lines, slopes


def plot_growth(m: dict[str, float]) -> None:
    fig, ax = plt.subplots(figsize=(6.4, 4.0))
    for s, marker in (("nsb", "o"), ("nsb-strict", "s")):
        ax.plot(COUNTS, [m[f"growth_{s}/{n}"] for n in COUNTS], marker=marker, label=s)
    ax.set_xlabel("obstacle tasks (each active) + 1 goal task")
    ax.set_ylabel("one control step, median (ns)")
    ax.set_title("Cost of one step vs number of tasks (f64)")
    ax.set_xticks(COUNTS)
    ax.set_ylim(bottom=0)
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(PLOT, metadata={"Date": None})
    plt.close(fig)


def python_section(py: dict) -> tuple[list[str], list[str]]:
    rows = py["rows"]
    lines = [
        f"Python {py['python']}, NumPy {py['numpy']} ({py['blas']}); scheme `{py['scheme']}`,"
        f" medians of {py['repeat']} timeit repeats. The baseline agrees with nsb to"
        f" {max(v for k, v in py['agreement'].items() if not k.startswith('steps')):.1g} (max |difference|"
        " of the commands at every state of nsb's trajectory, over the N robots, and of the trajectories),"
        " for all four schemes.",
        "",
        "| what | nsb | NumPy | NumPy / nsb |",
        "| --- | ---: | ---: | ---: |",
    ]
    for r in rows:
        lines.append(f"| {r['what']} | {seconds(r['nsb_s'])} | {seconds(r['numpy_s'])} | {r['numpy_s'] / r['nsb_s']:.1f}× |")
    many = next(r for r in rows if r["what"].startswith("step_many"))
    rate, base_rate = many["count"] / many["nsb_s"], many["count"] / many["numpy_s"]
    threads = py.get("step_many_threads")
    best = py.get("step_many_best_s")
    on = f" on {threads} thread{'s' if threads != 1 else ''}" if threads else ""
    best_rate = f"fastest repeat {many['count'] / best / 1e6:.1f} M/s" if best else ""
    fastest = f" ({best_rate})" if best else ""
    lines += [
        "",
        f"`step_many`{on}: nsb {rate / 1e6:.1f} M robot-steps/s{fastest},"
        f" vectorised NumPy {base_rate / 1e6:.1f} M robot-steps/s.",
    ]
    step_in = next(r for r in rows if r["what"].startswith("step, one robot (inside)"))
    step_out = next(r for r in rows if r["what"].startswith("step, one robot (outside)"))
    worst = max(step_in["nsb_s"], step_out["nsb_s"])
    least = min(r["numpy_s"] / r["nsb_s"] for r in (step_in, step_out))
    targets = [
        verdict(worst <= TARGET_PY_STEP_S, f"`Controller.step` ≤ 1 µs (slower case {seconds(worst)})"),
        verdict(least >= TARGET_PY_VS_NUMPY, f"`Controller.step` ≥ 20× NumPy one-step ({least:.1f}×)"),
        verdict(rate >= TARGET_MANY_RATE, f"`step_many` ≥ 20 M robot-steps/s ({rate / 1e6:.1f} M/s)"),
    ]
    if threads == 1:
        targets.append(
            verdict(
                rate >= TARGET_MANY_RATE_ONE_CORE,
                f"issue #11: `step_many` ≥ 30 M robot-steps/s on one core (median {rate / 1e6:.1f} M/s"
                + (f", {best_rate})" if best else ")"),
            )
        )
    targets += [
        verdict(
            many["numpy_s"] / many["nsb_s"] >= TARGET_MANY_VS_NUMPY,
            f"`step_many` ≥ 5× vectorised NumPy at N = {many['count']} ({many['numpy_s'] / many['nsb_s']:.2f}×)",
        ),
    ]
    forms = py.get("input_forms")
    if forms:
        timed = [f for f in forms if f["ratio"] is not None]
        worst = max(timed, key=lambda f: f["ratio"])
        lines += [
            "",
            "`Controller.step` with the position in each form (`benches/python/input_forms.py`,"
            " outside the detection zone; the repeats take the forms in turn):",
            "",
            "| form of the position | median | / fastest |",
            "| --- | ---: | ---: |",
        ]
        for f in forms:
            ratio = "" if f["ratio"] is None else f"{f['ratio']:.2f}×"
            lines.append(f"| {f['form']} | {seconds(f['seconds'])} | {ratio} |")
        targets.append(
            verdict(
                worst["ratio"] <= TARGET_FORM_RATIO,
                f"every form of the position within 20 % of the fastest (slowest: {worst['form']}, {worst['ratio']:.2f}×)",
            )
        )
    return lines, targets


def cli_section(cli: dict) -> tuple[list[str], list[str]]:
    r = cli["results"][0]
    lines = [
        f"`{r['command']}`, hyperfine, {len(r['times'])} runs: median {seconds(r['median'])},"
        f" mean {seconds(r['mean'])} ± {seconds(r['stddev'])}, min {seconds(r['min'])}.",
    ]
    return lines, [verdict(r["median"] < TARGET_CLI_S, f"CLI process < 50 ms ({seconds(r['median'])})")]


def main() -> None:
    m, fast = criterion_medians()
    plot_growth(m)
    nsb_worst = max(m["step/nsb_f64/outside"], m["step/nsb_f64/inside"])
    strict_ratio = max(m[f"step/nsb-strict_f64/{w}"] / m[f"step/nsb_f64/{w}"] for w in ("outside", "inside"))
    ir_file = OUT / "instructions.json"
    ir = json.loads(ir_file.read_text()) if ir_file.exists() else {}
    growth_lines, slopes = growth(m, ir)
    nsb_fast = max(fast["step/nsb_f64/outside"], fast["step/nsb_f64/inside"])
    targets = [
        verdict(
            nsb_worst <= TARGET_NSB_NS,
            f"NSB step f64 ≤ 30 ns (median of the slower case {ns(nsb_worst)}; its fastest sample {ns(nsb_fast)})",
        ),
        verdict(
            m["step/nsb_f64/inside"] <= TARGET_NSB_INSIDE_NS,
            f"issue #11: NSB step f64 with avoidance on ≤ 20 ns (median {ns(m['step/nsb_f64/inside'])};"
            f" its fastest sample {ns(fast['step/nsb_f64/inside'])})",
        ),
        verdict(strict_ratio <= TARGET_STRICT_RATIO, f"strict NSB ≤ 2× NSB ({strict_ratio:.2f}× in the worse case)"),
    ]
    body = [
        BEGIN,
        "<!-- Written by `make bench` (benches/report.py): edits between these markers are overwritten. -->",
        "## Core, Python and command line",
        "",
        "Regenerate everything below with `make bench` (about 12 minutes on 2 cores). It runs:",
        "",
        "```sh",
        "cargo bench -p nsb --bench '*' -- --noplot                # criterion: benches/{step,blocks,growth,simulation}.rs",
        ".venv/bin/python benches/count.py                          # callgrind: instructions per step",
        "env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE \\",
        "  .venv/bin/python benches/python/compare.py --json target/bench/python.json",
        "hyperfine --warmup 5 --runs 50 --export-json target/bench/cli.json \\",
        "  'target/release/nsb run scenarios/paper.toml --scheme all'",
        ".venv/bin/python benches/report.py                         # this section and benches/growth.svg",
        "```",
        "",
        "### Machine",
        "",
        *machine(),
        "",
        "### Targets",
        "",
    ]
    py_lines, py_targets = ([], [])
    cli_lines, cli_targets = ([], [])
    if (OUT / "python.json").exists():
        py_lines, py_targets = python_section(json.loads((OUT / "python.json").read_text()))
    if (OUT / "cli.json").exists():
        cli_lines, cli_targets = cli_section(json.loads((OUT / "cli.json").read_text()))
    ratio_32 = {s: m[f"growth_{s}/32"] / m[f"growth_{s}/1"] for s in slopes}
    targets.append(
        f"growth: {ns(slopes['nsb'])} per added task for NSB, {ns(slopes['nsb-strict'])} for strict NSB"
        f" (32 tasks / 1 task: {ratio_32['nsb']:.1f}× and {ratio_32['nsb-strict']:.1f}×; see the table and plot)"
    )
    body += [f"- {t}" for t in targets + py_targets + cli_targets]
    body += [
        "",
        "### One control step of the paper's scenario (criterion medians)",
        "",
        "Outside: the start [0, 0] (σ1 ≈ 20.6 cm, avoidance off). Inside: sample k = 53 of the NSB run"
        " (σ1 ≈ 7.88 cm < d, heading in: avoidance on, eq. 15 projection taken)."
        " In brackets: the fastest of criterion's 100 samples (the one least disturbed by the other"
        " processes on this shared machine), and the instructions per step counted by callgrind"
        " (`benches/count.py`), which do not drift with the machine's load.",
        "",
        *step_table(m, fast, ir),
        "",
        f"Strict NSB / NSB (f64): outside {m['step/nsb-strict_f64/outside'] / m['step/nsb_f64/outside']:.2f}×,"
        f" inside {m['step/nsb-strict_f64/inside'] / m['step/nsb_f64/inside']:.2f}×.",
        "",
        "### Building blocks (f64)",
        "",
        *blocks_table(m),
        "",
        "### Cost vs number of tasks (f64, every obstacle active)",
        "",
        *growth_lines,
        "",
        "![one step vs number of tasks](benches/growth.svg)",
        "",
        "### Whole simulation of the paper's scenario (f64)",
        "",
        "| scheme | steps | run | per step |",
        "| --- | ---: | ---: | ---: |",
    ]
    steps = json.loads((OUT / "python.json").read_text())["agreement"] if (OUT / "python.json").exists() else {}
    for s in SCHEMES:
        t = m[f"simulation/{s}"]
        n = steps.get(f"steps_{s}")
        body.append(f"| {s} | {n or '?'} | {ns(t)} | {ns(t / n) if n else '?'} |")
    if py_lines:
        body += ["", "### Python: nsb against plain NumPy (one process)", "", *py_lines]
    if cli_lines:
        body += ["", "### Command line, whole process", "", *cli_lines]
    body.append(END)
    section = "\n".join(body)

    text = REPORT.read_text() if REPORT.exists() else "# Benchmarks\n"
    if BEGIN in text and END in text:
        head, rest = text.split(BEGIN, 1)
        _, tail = rest.split(END, 1)
        text = head + section + tail
    else:
        text = text.rstrip("\n") + "\n\n" + section + "\n"
    REPORT.write_text(text)
    print(f"wrote {REPORT.relative_to(ROOT)} and {PLOT.relative_to(ROOT)}")


if __name__ == "__main__":
    os.chdir(ROOT)
    main()
