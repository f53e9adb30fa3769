# One entry point for everything: `make check` is what the README and CI run.
# Each target can also be run alone (e.g. `make test`).

.PHONY: check setup lint test doc embedded paper

CARGO ?= cargo

## Everything CI checks, in order (installs what it needs first).
check: setup lint test doc embedded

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

## nsb-core builds for a Cortex-M4F with no std and no allocator.
embedded:
	$(CARGO) build -p nsb-core --no-default-features --target thumbv7em-none-eabihf --release
