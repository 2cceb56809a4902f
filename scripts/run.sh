#!/usr/bin/env bash
# The main job: build the FMU and simulate its default experiment (0–10 s, 1 ms steps),
# writing out/default_experiment.csv and out/default_experiment.png.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
.venv/bin/trackedstation run "$@"
