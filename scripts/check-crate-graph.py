#!/usr/bin/env python3
"""Checks the crate graph two ways (`make deps`; standard library only):

1. The graph in ARCHITECTURE.md (the fenced block after the
   `<!-- crate-graph -->` marker, one `crate -> dep, dep` line per workspace
   crate) is exactly what `cargo tree --workspace --depth 1 -e normal` says:
   every workspace crate and its direct normal dependencies, no more, no less.
2. The Python module links no front-end code: `cargo tree -p nsb-py -e normal`
   (the whole tree) has none of FORBIDDEN_IN_PY.

Exits 1 with every difference listed, so a changed dependency names the line
of ARCHITECTURE.md to update.
"""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DOC = ROOT / "ARCHITECTURE.md"
MARKER = "<!-- crate-graph -->"
# The command line and what only it needs: the wheel must not link them.
FORBIDDEN_IN_PY = {"nsb-cli", "clap", "tempfile", "plotters"}

# `cargo tree --prefix depth` lines: "<depth><name> v<version> ...".
TREE_LINE = re.compile(r"^(\d+)(\S+) v\S+")


def cargo_tree(*args: str) -> list[tuple[int, str]]:
    """(depth, crate name) for each line of `cargo tree --prefix depth ARGS`."""
    out = subprocess.run(
        ["cargo", "tree", "--prefix", "depth", *args],
        cwd=ROOT,
        check=True,
        capture_output=True,
        text=True,
    ).stdout
    rows = []
    for line in out.splitlines():
        m = TREE_LINE.match(line)
        if m:
            rows.append((int(m.group(1)), m.group(2)))
        elif line.strip():
            sys.exit(f"check-crate-graph: cannot read this `cargo tree` line: {line!r}")
    return rows


def actual_graph() -> dict[str, set[str]]:
    """Each workspace crate's direct normal dependencies (default features)."""
    graph: dict[str, set[str]] = {}
    current = None
    # --no-dedupe: otherwise a crate already shown lists no dependencies.
    for depth, name in cargo_tree("--workspace", "--depth", "1", "-e", "normal", "--no-dedupe"):
        if depth == 0:
            current = name
            graph[current] = set()
        elif current is not None:
            graph[current].add(name)
    return graph


def documented_graph() -> dict[str, set[str]]:
    """The `crate -> deps` lines of the marked block in ARCHITECTURE.md."""
    lines = DOC.read_text(encoding="utf-8").splitlines()
    try:
        start = lines.index(MARKER) + 1
    except ValueError:
        sys.exit(f"{DOC.name}: no `{MARKER}` line before the crate graph")
    if start >= len(lines) or not lines[start].startswith("```"):
        sys.exit(f"{DOC.name}:{start + 1}: a fenced block must follow `{MARKER}`")
    graph: dict[str, set[str]] = {}
    for i, line in enumerate(lines[start + 1 :], start + 2):
        if line.startswith("```"):
            return graph
        if not line.strip():
            continue
        crate, arrow, deps = line.partition("->")
        crate = crate.strip()
        if not arrow or not crate:
            sys.exit(f"{DOC.name}:{i}: expected `crate -> dep, dep`, got {line!r}")
        if crate in graph:
            sys.exit(f"{DOC.name}:{i}: `{crate}` is listed twice")
        graph[crate] = {d.strip() for d in deps.split(",") if d.strip()}
    sys.exit(f"{DOC.name}: the crate graph's fenced block is not closed")


def main() -> int:
    problems = []
    doc, real = documented_graph(), actual_graph()
    for crate in sorted(real.keys() - doc.keys()):
        problems.append(f"{DOC.name}: workspace crate `{crate}` is missing from the graph")
    for crate in sorted(doc.keys() - real.keys()):
        problems.append(f"{DOC.name}: `{crate}` is not a workspace crate")
    for crate in sorted(doc.keys() & real.keys()):
        missing, extra = real[crate] - doc[crate], doc[crate] - real[crate]
        if missing:
            problems.append(f"{DOC.name}: `{crate}` also depends on {', '.join(sorted(missing))}")
        if extra:
            problems.append(f"{DOC.name}: `{crate}` does not depend on {', '.join(sorted(extra))}")

    linked = {name for _, name in cargo_tree("-p", "nsb-py", "-e", "normal")}
    for name in sorted(linked & FORBIDDEN_IN_PY):
        problems.append(f"nsb-py links `{name}` (cargo tree -p nsb-py -e normal -i {name})")

    for p in problems:
        print(p, file=sys.stderr)
    if problems:
        return 1
    print(
        f"crate graph: {len(real)} crates as in {DOC.name}; "
        f"nsb-py links none of {', '.join(sorted(FORBIDDEN_IN_PY))} ({len(linked)} crates)"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
