# One entry point for everything: `make check` is what the README and CI run.
# Each target can also be run alone (e.g. `make test`).

.PHONY: check setup lint test doc embedded paper firmware firmware-count

CARGO ?= cargo

## Everything CI checks, in order (installs what it needs first).
check: setup lint test doc embedded firmware bench-test python bench-python-test

## Installs the Rust target and system packages the other targets need (idempotent).
setup:
	bash scripts/setup.sh

## Formatting and clippy with warnings as errors.
lint:
	$(CARGO) fmt --all -- --check
	$(CARGO) clippy --workspace --all-targets -- -D warnings

## Unit, integration, property and doc tests of the whole workspace.
test:
	$(CARGO) test --workspace

## API docs, warnings as errors.
doc:
	RUSTDOCFLAGS="-D warnings" $(CARGO) doc --workspace --no-deps

## The paper's scenario (the README's first command).
paper:
	$(CARGO) run --release -- run scenarios/paper.toml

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

.PHONY: python

## The Python module: `.venv` with `pip install ./crates/nsb-py` (a PEP 517
## build, maturin backend), then pytest (against the CLI's CSV too) and the
## stub check.
python:
	bash scripts/setup-python.sh
	$(CARGO) build --release -q -p nsb-cli
	NSB_CLI=$(CURDIR)/target/release/nsb .venv/bin/python -m pytest crates/nsb-py/tests -q
	.venv/bin/python -m mypy.stubtest nsb

.PHONY: bench bench-test bench-python-test

## Benchmarks (not part of `check`): criterion, Python vs NumPy, CLI process;
## rewrites the core/Python/CLI section of BENCHMARKS.md and benches/growth.svg.
bench:
	command -v hyperfine >/dev/null || { apt-get update && apt-get install -y hyperfine; }
	bash scripts/setup-python.sh
	.venv/bin/python -m pip install --quiet threadpoolctl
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

## Compiles every bench and runs each benchmark once, untimed, so they cannot rot.
bench-test:
	$(CARGO) bench -p nsb --bench '*' -- --test

## The NumPy comparison once, quickly: checks the baseline still agrees with
## nsb (same commands, same trajectories) and that the script runs. Needs the
## venv of `make python`.
bench-python-test:
	.venv/bin/python benches/python/compare.py --quick --n 10000
