"""Time per simulated second of the FMU in fmpy: Model Exchange with CVode against
co-simulation, each at a tolerance where its error in hull.z (against co-simulation at 1e-10)
is about the same. Medians of 5 alternating runs of 10 s of the bump, with the default
(equal) damping and with unequal bump and rebound damping. Writes
out/bench/model_exchange.json.
    .venv/bin/python bench/model_exchange.py
"""

import json
import pathlib
import time

import numpy as np
from fmpy import simulate_fmu

ROOT = pathlib.Path(__file__).resolve().parent.parent
FMU = str(ROOT / "dist" / "TrackedStation.fmu")
CASES = {"equal damping": {}, "unequal damping": {"hsu.dampingBump": 0.75e5, "hsu.dampingRebound": 3e5}}


def run(fmi_type, rtol, params):
    t0 = time.perf_counter()
    kw = {"record_events": False} if fmi_type == "ModelExchange" else {}
    r = simulate_fmu(FMU, fmi_type=fmi_type, stop_time=10.0, output_interval=1e-3, relative_tolerance=rtol, start_values=params, output=["hull.z"], **kw)
    return time.perf_counter() - t0, r["hull.z"]


def main():
    configs = [("CoSimulation", 1e-6), ("CoSimulation", 1e-8), ("ModelExchange", 1e-6), ("ModelExchange", 1e-8)]
    rows = []
    for case, params in CASES.items():
        _, ref = run("CoSimulation", 1e-10, params)
        times = {c: [] for c in configs}
        errors = {}
        for _ in range(5):
            for c in configs:
                dt, z = run(*c, params)
                times[c].append(dt / 10.0)
                errors[c] = float(np.abs(z - ref).max() / np.abs(ref).max())
        rows += [{"case": case, "interface": c[0], "tolerance": c[1], "s_per_simulated_s": float(np.median(times[c])), "hull_z_error": errors[c]} for c in configs]
    out = ROOT / "out" / "bench"
    out.mkdir(parents=True, exist_ok=True)
    (out / "model_exchange.json").write_text(json.dumps(rows, indent=1))
    for r in rows:
        print(f"{r['case']:15s} {r['interface']:14s} tol {r['tolerance']:.0e}: {r['s_per_simulated_s'] * 1e3:7.2f} ms per simulated s, hull.z error {r['hull_z_error']:.1e}")


if __name__ == "__main__":
    main()
