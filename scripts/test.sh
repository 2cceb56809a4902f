#!/usr/bin/env bash
# All the tests: Rust (physics, C ABI in process, panics, valgrind) and Python (fmpy, MuJoCo,
# libcosim end to end).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cargo test --release --workspace
cargo test --release --features panic-injection --test panics
bash scripts/valgrind.sh
.venv/bin/python -m pytest -q tests "$@"
