"""nsb.sweep's headline sweep (scenarios/sweep-paper.toml) locally on 2 rayon
threads and on a Dask LocalCluster of 2 worker processes (1 thread each):
runs/s of both, and the cluster's time against the local one (issue 13:
within 25 %). The results are checked equal, bit for bit.

    .venv/bin/python benches/python/sweep_dask.py [--worlds N] [--chunk C]
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np
from dask.distributed import Client, LocalCluster

import nsb

ROOT = Path(__file__).resolve().parents[2]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--worlds", type=int, default=10000)
    ap.add_argument("--chunk", type=int, default=2500)
    args = ap.parse_args()
    text = (ROOT / "scenarios" / "sweep-paper.toml").read_text()
    text = text.replace("worlds = 10000", f"worlds = {args.worlds}")
    runs = args.worlds * 3

    t = time.perf_counter()
    local = nsb.sweep(text, jobs=2)
    t_local = time.perf_counter() - t
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with Client(cluster) as client:
            nsb.sweep(text.replace(f"worlds = {args.worlds}", "worlds = 4"), client=client)  # warm the workers
            t = time.perf_counter()
            remote = nsb.sweep(text, client=client, chunk=args.chunk, jobs=1)
            t_dask = time.perf_counter() - t
    for key, col in local.runs.items():
        same = np.array_equal(col, remote.runs[key], equal_nan=col.dtype.kind == "f")
        assert same, f"column {key} differs"
    print(f"{runs} runs ({args.worlds} worlds × 3 schemes)")
    print(f"local, jobs=2:                {t_local:.2f} s, {runs / t_local:.0f} runs/s")
    print(f"Dask LocalCluster, 2 workers: {t_dask:.2f} s, {runs / t_dask:.0f} runs/s (chunks of {args.chunk} worlds)")
    print(f"Dask / local: {t_dask / t_local:.2f}× the time; results equal bit for bit")


if __name__ == "__main__":
    main()
