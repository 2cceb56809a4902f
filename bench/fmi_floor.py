"""The FMI floor: the cost of a communication step driven from fmpy's low-level API
(doStep, then getReal of one output), for a trivial C FMU and for TrackedStation, in the same
run; and the share of TrackedStation's step spent inside fmi2DoStep (native harness).

    .venv/bin/python bench/fmi_floor.py [--out bench/results]
"""

import argparse
import json
import pathlib
import shutil
import subprocess
import tempfile
import time
import zipfile

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

ROOT = pathlib.Path(__file__).resolve().parent.parent
N = 20_000
H = 1e-3


def build_trivial(work: pathlib.Path) -> str:
    src = ROOT / "bench" / "trivial_fmu"
    so = work / "Trivial.so"
    subprocess.run(["gcc", "-O2", "-shared", "-fPIC", "-o", str(so), str(src / "trivial.c")], check=True)
    fmu = work / "Trivial.fmu"
    with zipfile.ZipFile(fmu, "w") as z:
        z.write(src / "modelDescription.xml", "modelDescription.xml")
        z.write(so, "binaries/linux64/Trivial.so")
    return str(fmu)


def per_step(fmu_path, output, read_outputs=True, reps=5):
    md = read_model_description(fmu_path)
    vr = [next(v.valueReference for v in md.modelVariables if v.name == output)]
    unzipdir = extract(fmu_path)
    times = []
    for _ in range(reps):
        fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=md.coSimulation.modelIdentifier, instanceName="floor")
        fmu.instantiate()
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        t = 0.0
        t0 = time.perf_counter()
        for _ in range(N):
            fmu.doStep(currentCommunicationPoint=t, communicationStepSize=H)
            t += H
            if read_outputs:
                fmu.getReal(vr)
        times.append((time.perf_counter() - t0) / N)
        fmu.terminate()
        fmu.freeInstance()
    shutil.rmtree(unzipdir, ignore_errors=True)
    return float(np.median(times))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=str(ROOT / "bench" / "results"))
    args = parser.parse_args()
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    work = pathlib.Path(tempfile.mkdtemp())
    trivial = build_trivial(work)
    ours = str(ROOT / "dist" / "TrackedStation.fmu")
    r = {}
    # alternate the two FMUs so that machine noise hits both alike
    for _ in range(3):
        for name, path, output in [("trivial", trivial, "time"), ("tracked_station", ours, "hull.z")]:
            r.setdefault(name, []).append(per_step(path, output, reps=3))
            r.setdefault(name + "_doStep_only", []).append(per_step(path, output, read_outputs=False, reps=3))
    res = {k: float(np.median(v)) for k, v in r.items()}
    native = json.loads((out / "native.json").read_text()) if (out / "native.json").exists() else None
    if native:
        ns = next(x["ns_per_step"] for x in native["runs"] if x["scenario"] == "bump")
        res["native_ns_per_doStep_bump"] = ns
        res["share_inside_doStep"] = ns * 1e-9 / res["tracked_station"]
    (out / "fmi_floor.json").write_text(json.dumps(res, indent=2) + "\n")
    print(f"fmpy low-level, doStep + getReal(1): trivial C FMU {res['trivial'] * 1e6:.2f} µs, TrackedStation {res['tracked_station'] * 1e6:.2f} µs per step (ratio {res['tracked_station'] / res['trivial']:.2f})")
    print(f"fmpy low-level, doStep only:         trivial C FMU {res['trivial_doStep_only'] * 1e6:.2f} µs, TrackedStation {res['tracked_station_doStep_only'] * 1e6:.2f} µs per step")
    if native:
        print(f"native fmi2DoStep (bump): {res['native_ns_per_doStep_bump']:.0f} ns = {100 * res['share_inside_doStep']:.0f}% of the fmpy-driven step")


if __name__ == "__main__":
    main()
