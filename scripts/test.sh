#!/usr/bin/env bash
# All the tests: Rust (physics, C ABI in process) and Python (fmpy, libcosim end to end).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cargo test --release --workspace
.venv/bin/python -m pytest -q tests "$@"
