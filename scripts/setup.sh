#!/usr/bin/env bash
# Set up a fresh checkout: the pinned Python packages and the trackedstation package (editable)
# in .venv, and the FMUs in dist/.
# Idempotent: packages are reinstalled only when requirements.txt changes.
#   bash scripts/setup.sh            # packages and the FMU
#   bash scripts/setup.sh --no-fmu   # the packages only
set -euo pipefail
cd "$(dirname "$0")/.."

command -v cargo >/dev/null || { echo "setup: a Rust toolchain (cargo) is needed: https://rustup.rs" >&2; exit 1; }
PYTHON=${PYTHON:-python3}
stamp=.venv/.requirements-$(sha256sum requirements.txt | cut -c1-16)
if [ ! -f "$stamp" ]; then
  echo "setup: installing the pinned Python packages into .venv" >&2
  "$PYTHON" -m venv .venv
  .venv/bin/python -m pip install --quiet --disable-pip-version-check -r requirements.txt
  rm -f .venv/.requirements-*
  touch "$stamp"
fi

# the package (python/trackedstation), editable: the command `trackedstation` and the API,
# finding the FMUs in dist/
if ! .venv/bin/python -c "import pathlib, sys, trackedstation; sys.exit(pathlib.Path(trackedstation.__file__).resolve() != pathlib.Path('python/trackedstation/__init__.py').resolve())" 2>/dev/null; then
  echo "setup: installing the trackedstation package into .venv (editable)" >&2
  .venv/bin/python -m pip install --quiet --disable-pip-version-check --no-deps --no-build-isolation -e .
fi

[ "${1:-}" = --no-fmu ] && exit 0
echo "setup: building dist/TrackedStation.fmu" >&2
cargo run --release --quiet -p build_fmu
