# One entry point for everything: `make check` is what the README and CI run.
# Each target can also be run alone (e.g. `make test`).

.PHONY: check setup lint deps test swarm fuzz doc crates msrv embedded paper firmware firmware-count

CARGO ?= cargo
# The declared minimum Rust: `rust-version` of the root Cargo.toml.
MSRV := $(shell sed -n 's/^rust-version = "\(.*\)"$$/\1/p' Cargo.toml)

## Everything CI checks, in order (installs what it needs first).
check: setup lint deps test swarm fuzz doc crates msrv embedded firmware bench-test python sdist bench-python-test

## Installs the Rust target and system packages the other targets need (idempotent).
setup:
	bash scripts/setup.sh

## Formatting and clippy with warnings as errors.
lint:
	$(CARGO) fmt --all -- --check
	$(CARGO) clippy --workspace --all-targets -- -D warnings

## The crate graph of ARCHITECTURE.md is cargo's, and the Python module links
## no command-line code (nsb-cli, clap, tempfile, plotters).
deps:
	python3 scripts/check-crate-graph.py

## Unit, integration, property and doc tests of the whole workspace.
test:
	$(CARGO) test --workspace

## The swarm tests that need an optimised build: the 500-robot circle swap
## and the dense unicycle knots (every robot arrives, no contact), skipped
## by the debug `make test`.
swarm:
	$(CARGO) test --release -p nsb-swarm --test circle --test unicycle

## The mutation fuzz (crates/nsb-cli/tests/mutation): every shipped scenario
## with each number set to nan, ±inf, ±1e308, 1e-300, 0, -1, ±1e9, 1e-9, a
## string and a table, each line deleted or duplicated, and cut short; each
## case is `nsb run` (release) plus `nsb check`, and must end in exit 0 with
## finite outputs or exit 2 with a located message and nothing written.
## Prints the case counts per kind.
fuzz:
	$(CARGO) test --release -p nsb-cli --test mutation -- --nocapture

## API docs, warnings as errors.
doc:
	RUSTDOCFLAGS="-D warnings" $(CARGO) doc --workspace --no-deps

## The paper's scenario (the README's first command).
paper:
	$(CARGO) run --release -- run scenarios/paper.toml

## Each crate alone, with its own features, so that the features other members
## of the workspace turn on cannot hide a broken configuration: the default
## features with every target (tests, benches, examples), every other feature
## set the library and binaries (the tests are written for the defaults).
## clippy, not build: linking adds nothing here (`make python` links nsb-cli
## and nsb-py alone), and clippy is `cargo check` plus the lints. nsb-core's
## default is no features; nsb-cli's `cli` implies `plot`, so `cli` alone is
## its default.
CLIPPY_ALONE = $(CARGO) clippy -q
crates:
	$(CLIPPY_ALONE) -p nsb-core --all-targets -- -D warnings
	$(CLIPPY_ALONE) -p nsb-core --features serde -- -D warnings
	$(CLIPPY_ALONE) -p nsb-core --features hw-sqrt -- -D warnings
	$(CLIPPY_ALONE) -p nsb-core --features libm-force -- -D warnings
	$(CLIPPY_ALONE) -p nsb-scenario --all-targets -- -D warnings
	$(CLIPPY_ALONE) -p nsb-cli --all-targets -- -D warnings
	$(CLIPPY_ALONE) -p nsb-cli --no-default-features -- -D warnings
	$(CLIPPY_ALONE) -p nsb-cli --no-default-features --features plot -- -D warnings
	$(CLIPPY_ALONE) -p nsb-sweep --all-targets -- -D warnings
	$(CLIPPY_ALONE) -p nsb-py --all-targets -- -D warnings
	$(CLIPPY_ALONE) -p nsb --all-targets -- -D warnings
	$(CLIPPY_ALONE) -p nsb-firmware-report --all-targets -- -D warnings

## The declared `rust-version` ($(MSRV)) compiles everything: the workspace
## (pyo3 included) and the firmware, its own workspace (installed by `setup`).
msrv:
	$(CARGO) +$(MSRV) check --workspace --all-targets -q
	cd $(FIRMWARE) && $(CARGO) +$(MSRV) check --release -q

## nsb-core builds for a Cortex-M4F with no std and no allocator (also with `serde`).
embedded:
	$(CARGO) build -p nsb-core --no-default-features --target thumbv7em-none-eabihf --release
	$(CARGO) build -p nsb-core --no-default-features --features serde --target thumbv7em-none-eabihf --release

## The Cortex-M4F firmware (examples/firmware, its own workspace): lint, run it
## under QEMU (mps2-an386), then check its output bit for bit against the host.
FIRMWARE := examples/firmware
firmware:
	$(CARGO) fmt --manifest-path $(FIRMWARE)/Cargo.toml -- --check
	cd $(FIRMWARE) && $(CARGO) clippy --release -- -D warnings
	cd $(FIRMWARE) && $(CARGO) clippy --release --no-default-features -- -D warnings
	cd $(FIRMWARE) && $(CARGO) run --release
	$(CARGO) clippy -p nsb-firmware-report --all-targets --features libm-force -- -D warnings
	$(CARGO) test -p nsb-firmware-report --features libm-force --test firmware -- --nocapture

## Flash use and instructions per control step under QEMU, with and without
## `hw-sqrt` (the figures of BENCHMARKS.md; needs llvm-size and llvm-nm).
firmware-count:
	cd $(FIRMWARE) && $(CARGO) build --release \
	  && cp target/thumbv7em-none-eabihf/release/nsb-firmware target/nsb-firmware.elf
	cd $(FIRMWARE) && $(CARGO) build --release --no-default-features \
	  && cp target/thumbv7em-none-eabihf/release/nsb-firmware target/nsb-firmware-libm.elf
	cd $(FIRMWARE) && ./flash-size.sh target/nsb-firmware.elf
	cd $(FIRMWARE) && ./count-instructions.sh target/nsb-firmware.elf
	cd $(FIRMWARE) && ./count-instructions.sh target/nsb-firmware-libm.elf

.PHONY: python sdist

## The Python module: one wheel built by maturin (target/dist/wheel/) and
## installed into `.venv`; then the same wheel in a fresh venv whose PATH has
## no cargo or rustc, with pytest there (against the CLI's CSV, and nsb.Swarm
## against nsb-swarm's `circle` example); then the stub check in `.venv`.
python:
	bash scripts/setup-python.sh
	$(CARGO) build --release -q -p nsb-cli
	$(CARGO) build --release -q -p nsb-swarm --example circle
	NSB_CLI=$(CURDIR)/target/release/nsb NSB_SWARM_CIRCLE=$(CURDIR)/target/release/examples/circle \
	  bash scripts/check-wheel.sh
	.venv/bin/python -m mypy.stubtest nsb

## The sdist has the Rust sources it needs and `pip wheel` builds it (with
## cargo; the registry crates cached, ours compiled from the sdist every
## time). Needs the venv of `make python`.
sdist:
	bash scripts/check-sdist.sh

.PHONY: bench bench-test bench-python-test bench-sweep

## The sweep's speed (BENCHMARKS.md, not part of `check`): runs/s of the
## headline sweep (scenarios/sweep-paper.toml, 10 000 worlds) on 1 and 2
## threads and the share of time in simulation steps; then the same sweep
## from Python locally and on a Dask LocalCluster of 2 workers.
bench-sweep:
	$(CARGO) run --release -q -p nsb-sweep --example throughput
	.venv/bin/python benches/python/sweep_dask.py

## Benchmarks (not part of `check`): criterion, Python vs NumPy, CLI process;
## rewrites the core/Python/CLI section of BENCHMARKS.md and benches/growth.svg.
bench:
	command -v hyperfine >/dev/null || { apt-get update && apt-get install -y hyperfine; }
	bash scripts/setup-python.sh
	.venv/bin/python -m pip install --quiet threadpoolctl pyrvo scipy
	$(CARGO) bench -p nsb --bench '*' -- --noplot
	command -v valgrind >/dev/null || { apt-get update && apt-get install -y valgrind; }
	.venv/bin/python benches/count.py
	$(CARGO) build --release -p nsb-cli
	mkdir -p target/bench
	env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE \
	  .venv/bin/python benches/python/compare.py --json target/bench/python.json
	hyperfine --warmup 5 --runs 50 --export-json target/bench/cli.json \
	  'target/release/nsb run scenarios/paper.toml --scheme all'
	.venv/bin/python benches/report.py
	.venv/bin/python benches/python/swarm_vs_orca.py | tee target/bench/swarm.md
	.venv/bin/python benches/python/swarm_worlds.py | tee target/bench/worlds.md
	.venv/bin/python benches/python/irsim_vs_rvo.py --figure docs/img/irsim-circle50.png | tee target/bench/irsim.md

## Compiles every bench and runs each benchmark once, untimed, so they cannot rot.
bench-test:
	$(CARGO) bench -p nsb --bench '*' -- --test

## The NumPy comparison once, quickly: checks the baseline still agrees with
## nsb (same commands, same trajectories) and that the script runs; the swarm
## race once on small circles (ORCA skipped when pyrvo is not installed, as in
## CI: `make bench` installs it); three random worlds of the worlds bench;
## nsb against IR-SIM's rvo once on the 12-robot circle. Needs the venv of
## `make python`.
bench-python-test:
	.venv/bin/python benches/python/compare.py --quick --n 10000
	.venv/bin/python benches/python/swarm_vs_orca.py --quick
	.venv/bin/python benches/python/swarm_worlds.py --worlds 3
	.venv/bin/python benches/python/irsim_vs_rvo.py --quick
