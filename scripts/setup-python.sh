#!/usr/bin/env bash
# Creates the project venv `.venv` with what the Python checks need and
# installs the `nsb` module into it by a PEP 517 build (maturin backend),
# exactly as a user would: `pip install ./crates/nsb-py`. Safe to run again.
set -euo pipefail
cd "$(dirname "$0")/.."

PYTHON="${PYTHON:-python3}"
if [ ! -x .venv/bin/python ]; then
  "$PYTHON" -m venv .venv
fi
.venv/bin/python -m pip install --quiet --upgrade pip
# maturin is the build backend (pip fetches it again for the isolated build);
# having it in the venv too lets developers run `maturin develop`.
.venv/bin/python -m pip install --quiet "maturin>=1.9,<2" "numpy>=1.21" pytest mypy matplotlib
# Reinstall every time: the Rust sources may have changed since the last build.
.venv/bin/python -m pip install --quiet --force-reinstall --no-deps ./crates/nsb-py
