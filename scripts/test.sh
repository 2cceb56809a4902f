#!/usr/bin/env bash
# All the tests: lint gates (clippy, rustfmt, ruff), Rust (physics, C ABI in process,
# hardening, deterministic fuzzing and the libFuzzer corpus replay, panics, valgrind) and
# Python (fmpy, MuJoCo, libcosim end to end).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
echo "== lint: cargo fmt --check, cargo clippy -D warnings, ruff ==" >&2
cargo fmt --all --check
cargo clippy --release --workspace --all-targets --quiet -- -D warnings
.venv/bin/ruff check --quiet .
echo "== Rust tests ==" >&2
cargo test --release --workspace
cargo test --release --features panic-injection --test panics
bash scripts/valgrind.sh
echo "== Python tests ==" >&2
.venv/bin/python -m pytest -q tests "$@"
