#!/usr/bin/env bash
# The wheel of `scripts/setup-python.sh` (target/dist/wheel/) installs and works
# where there is no Rust: a fresh venv, a PATH without cargo, rustc, rustup
# or maturin, `pip install` of the wheel with its `test` extras (numpy,
# pytest, matplotlib from the package index), then the Python tests against
# the installed module. NSB_CLI (the release `nsb` binary) must be set: the
# tests compare `nsb.simulate` with the command line's CSV.
set -euo pipefail
cd "$(dirname "$0")/.."
: "${NSB_CLI:?set NSB_CLI to the release nsb binary (make python does)}"

wheels=(target/dist/wheel/nsb-*.whl)
if [ "${#wheels[@]}" -ne 1 ] || [ ! -f "${wheels[0]}" ]; then
  echo "check-wheel: expected one wheel in target/dist/wheel/ (run scripts/setup-python.sh)" >&2
  exit 1
fi
wheel="$PWD/${wheels[0]}"

venv="$PWD/target/dist/venv"
rm -rf "$venv"
"${PYTHON:-python3}" -m venv "$venv"
# Only the venv and the system's own directories; no cargo/rustup variables.
no_rust=(env -u CARGO_HOME -u RUSTUP_HOME -u CARGO_TARGET_DIR -u RUSTUP_TOOLCHAIN
  PATH="$venv/bin:/usr/bin:/bin" NSB_CLI="$NSB_CLI")
for tool in cargo rustc rustup maturin; do
  if found=$("${no_rust[@]}" sh -c "command -v $tool"); then
    echo "check-wheel: \`$tool\` is on the clean PATH ($found); the check would prove nothing" >&2
    exit 1
  fi
done

"${no_rust[@]}" python -m pip install --quiet --disable-pip-version-check "$wheel[test]"
# The tests must import the installed wheel, not the sources in python/.
"${no_rust[@]}" python -c '
import sys, nsb
assert nsb.__file__.startswith(sys.prefix), f"nsb imported from {nsb.__file__}, not the venv"
print(f"check-wheel: nsb {nsb.__version__} from {nsb.__file__} (no cargo or rustc on PATH)")'
"${no_rust[@]}" "$venv/bin/pytest" -q -p no:cacheprovider crates/nsb-py/tests
