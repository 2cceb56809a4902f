#!/usr/bin/env bash
# All benchmarks, one command; results in bench/results/ (JSON, PNG). Close other work first:
# the machine is shared, so every figure is a median, reported with a peer from the same run.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
mkdir -p bench/results
gcc -O2 -shared -fPIC -o bench/results/Trivial.so bench/trivial_fmu/trivial.c
cargo build --release -q -p bench
echo "== native harness (C ABI, dlopen) ==" >&2
./target/release/bench target/release/libtracked_station.so --trivial bench/results/Trivial.so --json bench/results/native.json
echo "== random road: direct sum against the table ==" >&2
cargo run --release -q --example road_cost | tee bench/results/road_cost.txt
echo "== work against precision (FMU, scipy RK45, MuJoCo), outputs every 1 ms ==" >&2
.venv/bin/python bench/work_precision.py --out bench/results
echo "== work against precision, outputs every 10 ms (FMU, scipy RK45) ==" >&2
.venv/bin/python bench/work_precision.py --out bench/results --grid-ms 10 --no-mujoco --name work_precision_10ms
echo "== the FMI floor (fmpy) ==" >&2
.venv/bin/python bench/fmi_floor.py --out bench/results
echo "== design sweep throughput, 1 and 2 workers ==" >&2
for w in 1 2; do
  rm -rf "out/sweep_bench_$w"
  .venv/bin/python sweeps/sweep.py --grid full --workers "$w" --distance 200 --out "out/sweep_bench_$w" > /dev/null
  cp "out/sweep_bench_$w/stats.json" "bench/results/sweep_${w}_workers.json"
  cat "bench/results/sweep_${w}_workers.json"
done
echo "== the vehicle in libcosim against libcosim's floor (unpinned and pinned) ==" >&2
.venv/bin/python bench/vehicle_cosim.py
cp out/bench/vehicle_cosim.json bench/results/vehicle_cosim.json
