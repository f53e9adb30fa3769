#!/usr/bin/env bash
# The Python module's source distribution: `maturin sdist`, then its file list
# (every tracked source of nsb-core, nsb-scenario, nsb-sweep and nsb-py, the Python
# package, Cargo.lock; nothing of nsb-cli), then `pip wheel` of it: a PEP 517
# build from the unpacked sdist alone, with cargo. Its target directory is its
# own and kept between runs for the registry crates (compiled once, about a
# minute on 2 cores); the sdist's own crates are cleaned first and compiled
# every time from its sources (maturin gives every file the same old mtime,
# so cargo would otherwise take a stale build for fresh). Needs the `.venv`
# of scripts/setup-python.sh (for maturin).
set -euo pipefail
cd "$(dirname "$0")/.."

out=target/dist/sdist
rm -rf "$out"
.venv/bin/maturin sdist -m crates/nsb-py/Cargo.toml --out "$out"
sdists=("$out"/nsb-*.tar.gz)
sdist="${sdists[0]}"
prefix="$(basename "$sdist" .tar.gz)/"

listed="$(tar -tzf "$sdist" | sed "s|^$prefix||")"
missing=0
for f in $(git ls-files crates/nsb-core crates/nsb-scenario crates/nsb-sweep crates/nsb-py \
  | grep -E '^crates/[^/]+/(src/|python/|Cargo\.toml$|README\.md$|pyproject\.toml$)') \
  Cargo.toml Cargo.lock; do
  # maturin puts pyproject.toml and the Python package at the sdist's root.
  case "$f" in
    crates/nsb-py/pyproject.toml) f=pyproject.toml ;;
    crates/nsb-py/python/*) f="${f#crates/nsb-py/}" ;;
  esac
  if ! grep -qxF "$f" <<<"$listed"; then
    echo "check-sdist: $sdist lacks $f" >&2
    missing=1
  fi
done
if grep -q '^crates/nsb-cli/' <<<"$listed"; then
  echo "check-sdist: $sdist contains nsb-cli, which the module does not build from" >&2
  missing=1
fi
[ "$missing" -eq 0 ]
echo "check-sdist: $sdist has the sources ($(wc -l <<<"$listed") files)"

# Not under $out, which is emptied above.
cache="$PWD/target/dist/sdist-target"
cargo clean --quiet --target-dir "$cache" --profile wheel -p nsb-core -p nsb-scenario -p nsb-sweep -p nsb-py
CARGO_TARGET_DIR="$cache" .venv/bin/python -m pip wheel --quiet \
  --no-deps --no-cache-dir --disable-pip-version-check -w "$out" "$sdist"
ls "$out"/nsb-*.whl >/dev/null
echo "check-sdist: pip wheel of the sdist built $(basename "$out"/nsb-*.whl)"
