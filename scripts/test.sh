#!/usr/bin/env bash
# All the tests: lint gates (clippy, rustfmt, ruff), Rust (physics, C ABI in process,
# hardening, deterministic fuzzing and the libFuzzer corpus replay, panics, valgrind), the
# cross-platform part when its tools are installed (release build, Rust suites under Wine
# and qemu-user, bit-identity harness: docs/platforms.md) and Python (fmpy, MuJoCo,
# libcosim end to end).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
echo "== lint: cargo fmt --check, cargo clippy -D warnings, ruff ==" >&2
cargo fmt --all --check
cargo clippy --release --workspace --all-targets --quiet -- -D warnings
.venv/bin/ruff check --quiet .
echo "== Rust tests ==" >&2
cargo test --release --workspace
bash scripts/valgrind.sh
if bash scripts/release.sh --have-tools; then
  echo "== cross-platform: release build (linux64, win64, aarch64), Rust suites under Wine and qemu ==" >&2
  bash scripts/release.sh --test
else
  echo "== cross-platform part SKIPPED: its tools are not installed (bash scripts/release.sh --install; .ci/run does) ==" >&2
fi
echo "== Python tests ==" >&2
.venv/bin/python -m pytest -q tests "$@"
