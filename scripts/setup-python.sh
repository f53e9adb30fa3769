#!/usr/bin/env bash
# Creates the project venv `.venv` with what the Python checks need, builds
# the `nsb` wheel once with maturin (into target/dist/wheel/, with the `wheel`
# profile of crates/nsb-py/pyproject.toml) and installs that wheel into
# `.venv`. `scripts/check-wheel.sh` installs the same file into a venv
# without Rust. Safe to run again.
set -euo pipefail
cd "$(dirname "$0")/.."

PYTHON="${PYTHON:-python3}"
if [ ! -x .venv/bin/python ]; then
  "$PYTHON" -m venv .venv
fi
.venv/bin/python -m pip install --quiet --upgrade pip
# maturin builds the wheel here; `maturin develop` works from this venv too.
# ir-sim: nsb.irsim's tests; dask[distributed] and pandas: nsb.sweep on a
# LocalCluster and SweepResult.to_pandas (tests/test_sweep.py).
.venv/bin/python -m pip install --quiet "maturin>=1.9,<2" "numpy>=1.21" pytest mypy matplotlib \
  "ir-sim>=2.12,<2.13" "dask[distributed]>=2023.1" pandas
# Rebuilt every time (cargo makes it cheap when nothing changed): the Rust
# sources may have changed since the last build. No `--release`: it would
# override the `wheel` profile (LTO) with plain `release`.
rm -rf target/dist/wheel
.venv/bin/maturin build --quiet -m crates/nsb-py/Cargo.toml -i .venv/bin/python --out target/dist/wheel
.venv/bin/python -m pip install --quiet --force-reinstall --no-deps target/dist/wheel/nsb-*.whl
