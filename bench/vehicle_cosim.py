"""Speed of the 15-FMU vehicle (TrackedVehicle.ssp) in libcosim at 1 ms, against the
engine's own floor measured in the same run: the same system, the same connections and
parameters, made of trivial C FMUs that only store their values (bench/trivial_fmu/store.c,
each given the model description of the FMU it replaces). Unpinned and pinned to one core
(taskset). The fmpy master of `trackedstation.vehicle` is measured too.

    .venv/bin/python bench/vehicle_cosim.py [--runs 5] [--seconds 4] [--response]

Medians of alternating runs; writes out/bench/vehicle_cosim.json. `--response` also measures
how the engine's pinned step time grows with the cost of each station's step: the floor's
system with station twins whose doStep busy-waits 0, 200, 400 or 600 ns.
"""

from __future__ import annotations

import argparse
import json
import pathlib
import re
import statistics
import subprocess
import sys
import time
import zipfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
OUT = ROOT / "out" / "bench" / "vehicle_cosim"


def twin(real: pathlib.Path, so: pathlib.Path, out: pathlib.Path) -> pathlib.Path:
    """`real` with its binary replaced by the storing FMU (model identifier Store)."""
    with zipfile.ZipFile(real) as z:
        md = z.read("modelDescription.xml").decode()
    md = re.sub(r'modelIdentifier="[^"]+"', 'modelIdentifier="Store"', md)
    with zipfile.ZipFile(out, "w") as z:
        z.writestr("modelDescription.xml", md)
        z.write(so, "binaries/linux64/Store.so")
    return out


def build() -> dict:
    from trackedstation import ssp as sspgen

    OUT.mkdir(parents=True, exist_ok=True)
    so = OUT / "Store.so"
    subprocess.run(["gcc", "-O2", "-shared", "-fPIC", "-o", str(so), str(ROOT / "bench" / "trivial_fmu" / "store.c")], check=True)
    real = sspgen.build(OUT / "TrackedVehicle.ssp")
    trivial = OUT / "TrivialVehicle.ssp"
    with zipfile.ZipFile(real) as src, zipfile.ZipFile(trivial, "w") as dst:
        dst.writestr("SystemStructure.ssd", src.read("SystemStructure.ssd"))
        for name, fmu in [("resources/TrackedStation-integers.fmu", sspgen.station_fmu()), ("resources/TrackedHull.fmu", sspgen.hull_fmu())]:
            dst.write(twin(fmu, so, OUT / pathlib.Path(name).name.replace("Tracked", "Store")), name)
    return {"vehicle": real, "trivial": trivial}


SPINS = (0, 200, 400, 600)


def spinning(trivial: pathlib.Path) -> dict:
    """The floor's SSP with station twins whose doStep busy-waits `ns` (SPINS), by ns."""
    from trackedstation import ssp as sspgen

    out = {}
    for ns in SPINS:
        so = OUT / f"Spin{ns}.so"
        subprocess.run(["gcc", "-O2", "-shared", "-fPIC", f"-DSPIN_NS={ns}", "-o", str(so), str(ROOT / "bench" / "trivial_fmu" / "store.c")], check=True)
        path = OUT / f"Spin{ns}Vehicle.ssp"
        with zipfile.ZipFile(trivial) as src, zipfile.ZipFile(path, "w") as dst:
            for item in src.namelist():
                if item == "resources/TrackedStation-integers.fmu":
                    dst.write(twin(sspgen.station_fmu(), so, OUT / f"Spin{ns}Station.fmu"), item)
                else:
                    dst.writestr(item, src.read(item))
        out[ns] = path
    return out


def one(ssp: str, seconds: float) -> float:
    """Wall time of `seconds` of simulation at 1 ms, in libcosim (this process)."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level

    log_output_level(CosimLogLevel.ERROR)
    ex = CosimExecution.from_ssp_file(ssp, step_size=1_000_000)
    n = int(round(seconds * 1000))
    t0 = time.perf_counter()
    assert ex.step(step_count=n)
    return time.perf_counter() - t0


def measure(ssp, seconds, pinned) -> float:
    cmd = [sys.executable, __file__, "--one", str(ssp), "--seconds", str(seconds)]
    if pinned:
        cmd = ["taskset", "-c", "0", *cmd]
    out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
    return float(out.strip().splitlines()[-1])


def master_wall(seconds) -> float:
    from trackedstation import vehicle as V

    title, road, speed, _ = V.CASES["bump"]
    t0 = time.perf_counter()
    V.simulate(V.Vehicle(), road, speed, seconds, 1e-3, record=("hull.z",))
    return time.perf_counter() - t0


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=5, help="alternating runs per configuration (default 5)")
    parser.add_argument("--seconds", type=float, default=4.0, help="simulated seconds per run (default 4: the bump run)")
    parser.add_argument("--response", action="store_true", help="also measure the pinned step time against each station's step cost")
    parser.add_argument("--one", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.one:
        print(one(args.one, args.seconds))
        return
    ssps = build()
    walls = {(s, p): [] for s in ssps for p in (False, True)}
    master = []
    for _ in range(args.runs):
        for (s, p), w in walls.items():
            w.append(measure(ssps[s], args.seconds, p))
        master.append(master_wall(args.seconds))
    result = {"seconds": args.seconds, "step": 1e-3, "runs": args.runs}
    for (s, p), w in walls.items():
        result[f"{s}, {'pinned to one core' if p else 'unpinned'}"] = {"median wall s": statistics.median(w), "real-time factor": args.seconds / statistics.median(w), "walls": w}
    result["fmpy master"] = {"median wall s": statistics.median(master), "real-time factor": args.seconds / statistics.median(master), "walls": master}
    for p in ("unpinned", "pinned to one core"):
        result[f"vehicle / floor, {p}"] = result[f"vehicle, {p}"]["median wall s"] / result[f"trivial, {p}"]["median wall s"]
    steps = args.seconds * 1000
    if args.response:
        spins = spinning(ssps["trivial"])
        walls = {ns: [] for ns in spins}
        for _ in range(args.runs):
            for ns, path in spins.items():
                walls[ns].append(measure(path, args.seconds, True))
        result["response, pinned"] = {f"{ns} ns": {"median wall s": statistics.median(w), "us per step": statistics.median(w) / steps * 1e6, "walls": w} for ns, w in walls.items()}
    (ROOT / "out" / "bench").mkdir(parents=True, exist_ok=True)
    (ROOT / "out" / "bench" / "vehicle_cosim.json").write_text(json.dumps(result, indent=1))
    print("| system | unpinned | pinned to one core |\n|---|---|---|")
    for s in ("trivial", "vehicle"):
        print(f"| {s} | {result[f'{s}, unpinned']['real-time factor']:.3g}× real time | {result[f'{s}, pinned to one core']['real-time factor']:.3g}× |")
    print(f"| fmpy master | {result['fmpy master']['real-time factor']:.3g}× | |")
    print(f"vehicle / floor: {result['vehicle / floor, unpinned']:.3g} unpinned, {result['vehicle / floor, pinned to one core']:.3g} pinned")
    for s_ in ("trivial", "vehicle"):
        print(f"{s_}, pinned: {result[f'{s_}, pinned to one core']['median wall s'] / steps * 1e6:.1f} µs per step")
    if args.response:
        print("| station twin's doStep | pinned, µs per step | / floor |\n|---|---|---|")
        floor = result["trivial, pinned to one core"]["median wall s"]
        for ns, r in result["response, pinned"].items():
            print(f"| {ns} | {r['us per step']:.1f} | {r['median wall s'] / floor:.2f} |")


if __name__ == "__main__":
    main()
