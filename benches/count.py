"""Instructions per control step, counted by callgrind (``benches/instructions.rs``).

On a shared, noisy machine the criterion medians drift by tens of percent from
run to run; the number of instructions executed does not. For every case the
instructions binary is run once under
``valgrind --tool=callgrind --toggle-collect=<run_steps>``, which counts only
the instructions inside ``run_steps`` (the step loop), and the count is divided
by the steps taken. Writes ``target/bench/instructions.json``.

Usage: python benches/count.py   (from the repository root, by `make bench`)
"""

from __future__ import annotations

import json
import subprocess
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "target" / "bench" / "instructions.json"


def binary() -> str:
    """Builds the instructions bench (bench profile: LTO, one codegen unit) and returns its path."""
    lines = subprocess.run(
        ["cargo", "bench", "-p", "nsb", "--bench", "instructions", "--no-run", "--message-format=json"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=True,
    ).stdout.splitlines()
    for line in lines:
        msg = json.loads(line)
        if msg.get("reason") == "compiler-artifact" and msg["target"]["name"] == "instructions" and msg.get("executable"):
            return msg["executable"]
    raise SystemExit("cargo did not report the instructions bench executable")


def count(exe: str, case: str) -> float:
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "callgrind.out"
        run = subprocess.run(
            [
                "valgrind",
                "--tool=callgrind",
                "--toggle-collect=*run_steps*",
                f"--callgrind-out-file={out}",
                exe,
                case,
            ],
            capture_output=True,
            text=True,
            check=True,
        )
        printed = run.stdout.split()
        if printed[:1] != [case]:
            raise SystemExit(f"instructions bench did not run {case}: {run.stdout!r}")
        steps = int(printed[1])
        totals = [line for line in out.read_text().splitlines() if line.startswith(("summary:", "totals:"))]
        return int(totals[0].split()[1]) / steps


def cases(exe: str) -> list[str]:
    listed = subprocess.run([exe, "--test"], capture_output=True, text=True, check=True).stdout
    return [line.split()[0] for line in listed.splitlines() if line.strip()]


def main() -> None:
    exe = binary()
    result = {case: count(exe, case) for case in cases(exe)}
    OUT.parent.mkdir(parents=True, exist_ok=True)
    OUT.write_text(json.dumps(result, indent=2))
    for case, ir in result.items():
        print(f"{case:32} {ir:8.1f} instructions/step")


if __name__ == "__main__":
    main()
