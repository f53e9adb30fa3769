#!/usr/bin/env bash
# Installs what `make check` needs on a fresh machine. Safe to run again.
set -euo pipefail
cd "$(dirname "$0")/.."

if ! rustup target list --installed | grep -qx thumbv7em-none-eabihf; then
  rustup target add thumbv7em-none-eabihf
fi
for c in rustfmt clippy; do
  rustup component list --installed | grep -q "^$c" || rustup component add "$c"
done
# The declared minimum Rust (`make msrv`): the `rust-version` of the root
# Cargo.toml, with the Cortex-M4F target for the firmware's check.
msrv="$(sed -n 's/^rust-version = "\(.*\)"$/\1/p' Cargo.toml)"
if ! rustup toolchain list | grep -q "^$msrv-"; then
  rustup toolchain install "$msrv" --profile minimal
fi
if ! rustup target list --installed --toolchain "$msrv" | grep -qx thumbv7em-none-eabihf; then
  rustup target add --toolchain "$msrv" thumbv7em-none-eabihf
fi
# QEMU runs the Cortex-M4F firmware (`make firmware`).
if ! command -v qemu-system-arm >/dev/null; then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y --no-install-recommends qemu-system-arm
fi
