#!/usr/bin/env bash
# All benchmarks, one command; results in out/bench/ (JSON, PNG). Close other work first: the
# machine is shared, so every figure is a median, reported with a peer from the same run.
#   bash bench/run.sh            # results in out/bench/
#   bash bench/run.sh --record   # also copy them into bench/results/, the record the docs quote
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
R=out/bench
mkdir -p "$R"
gcc -O2 -shared -fPIC -o "$R/Trivial.so" bench/trivial_fmu/trivial.c
cargo build --release -q -p bench
echo "== native harness (C ABI, dlopen) ==" >&2
./target/release/bench target/release/libtracked_station.so --trivial "$R/Trivial.so" --json "$R/native.json"
echo "== random road: direct sum against the table ==" >&2
cargo run --release -q --example road_cost | tee "$R/road_cost.txt"
echo "== work against precision (FMU, scipy RK45, MuJoCo), outputs every 1 ms ==" >&2
.venv/bin/python bench/work_precision.py --out "$R"
echo "== work against precision, outputs every 10 ms (FMU, scipy RK45) ==" >&2
.venv/bin/python bench/work_precision.py --out "$R" --grid-ms 10 --no-mujoco --name work_precision_10ms
echo "== the FMI floor (fmpy) ==" >&2
.venv/bin/python bench/fmi_floor.py --out "$R"
echo "== design sweep throughput, 1 and 2 workers ==" >&2
for w in 1 2; do
  rm -rf "out/sweep_bench_$w"
  .venv/bin/trackedstation sweep --grid full --workers "$w" --distance 200 --out "out/sweep_bench_$w" > /dev/null
  cp "out/sweep_bench_$w/stats.json" "$R/sweep_${w}_workers.json"
  cat "$R/sweep_${w}_workers.json"
done
echo "== the vehicle in libcosim against libcosim's floor (unpinned and pinned) ==" >&2
.venv/bin/python bench/vehicle_cosim.py
echo "== the vehicle's work against precision (libcosim at both coupling orders, pinned and unpinned, the fmpy master) ==" >&2
.venv/bin/python bench/vehicle_work_precision.py --out "$R"
if [ "${1:-}" = --record ]; then
  mkdir -p bench/results
  for f in native.json road_cost.txt work_precision.json work_precision.png work_precision_10ms.json work_precision_10ms.png fmi_floor.json sweep_1_workers.json sweep_2_workers.json vehicle_cosim.json vehicle_work_precision.json vehicle_work_precision.png; do
    [ -f "$R/$f" ] && cp "$R/$f" bench/results/
  done
  echo "bench: copied into bench/results/" >&2
fi
