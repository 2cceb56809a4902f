"""The full vehicle in standard co-simulation engines against the project's fmpy master:
error tables against the communication step, and where stability ends.

    python -m trackedstation.engines [--quick] [--out out/vehicle] [--docs]

Runs, on the 0.1 m bump at 8 m/s and the class D road at 10 m/s (`trackedstation.vehicle.CASES`):

- libcosim (libcosimpy), loading `TrackedVehicle.ssp` (`trackedstation.ssp`) with its fixed-step
  algorithm: with the affine interface at coupling.order 2 and 1, and with the stations'
  plain loads;
- fmpy's SSP support (`fmpy.ssp.simulation.simulate_ssp`) on the same file;
- the fmpy master of `trackedstation.vehicle` at the same steps, at order 2 and 1.

The reference is the second-order fmpy master at 0.25 and 0.125 ms, extrapolated
(Richardson: (4·r(h/2) − r(h))/3). Errors are the largest deviation over the run divided by
the reference's peak, for the bounce and pitch at the CG and the driver's vertical
acceleration; for libcosim, which reads the hull right after each step, the driver's
acceleration is the hull's prediction `driver.a`, and in parentheses `driver.aStepStart`
(exact, one step late) compared at its own time. Stability is scanned at long steps for the
default vehicle, and for a light hull (40 kg per station, less than the 171 kg each
station's arm and wheel add at that hull's static state, where the arms rest on their
rebound stops), where the coupling without the interface stops being stable.

Writes `engines.json` and `engines.md` (the tables) to `--out`; `--docs` also puts the
tables into docs/vehicle.md between its `engines:begin` and `engines:end` markers.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import pathlib
import time

import numpy as np

from trackedstation import ssp as sspgen
from trackedstation import vehicle as V
from trackedstation import _checks, _fmus

STEPS = [1e-3, 2.5e-3, 5e-3, 1e-2, 2e-2]
SIGNALS = ["z", "pitch", "acc"]


@dataclasses.dataclass
class Run:
    t: np.ndarray
    z: np.ndarray
    pitch: np.ndarray
    acc: np.ndarray
    wall: float
    failed: str = ""
    # libcosim: the hull's driver.aStepStart, exact and one step late, at its own time
    acc_start: np.ndarray | None = None
    t_start: np.ndarray | None = None
    # OMSimulator: what it printed (its warnings and errors)
    log: str = ""
    # the hull's roll (rad, the left side up), where the engine reports it
    roll: np.ndarray | None = None


def master(vehicle, road, h, t_end=None, order=2) -> Run:
    title, params, speed, t_case = V.CASES[road]
    t0 = time.perf_counter()
    rows = V.simulate(vehicle, params, speed, t_end or t_case, h, record=("hull.z",), order=order)
    wall = time.perf_counter() - t0
    t = np.array([r["t"] for r in rows])
    acc = np.array([r["driver_acc"] for r in rows])
    if order == 1:
        # the acceleration of a row is the one held over its step: that of the step's start
        acc = np.interp(t, t - h, acc)
    return Run(t, np.array([r["z"] for r in rows]), np.array([r["phi"] for r in rows]), acc, wall)


def reference(vehicle, road, t_end=None) -> Run:
    """Richardson extrapolation of the second-order master from 0.25 and 0.125 ms:
    (4·r(h/2) − r(h))/3."""
    a, b = master(vehicle, road, 2.5e-4, t_end), master(vehicle, road, 1.25e-4, t_end)
    fine = {s: np.interp(a.t, b.t, getattr(b, s)) for s in SIGNALS}
    return Run(a.t, *((4 * fine[s] - getattr(a, s)) / 3 for s in SIGNALS), a.wall + b.wall)


def check_libcosim_step(h, t_end):
    """libcosim's step is a whole number of nanoseconds, and the run a whole number of steps."""
    h = _checks.real("h", h, unit="s", positive=True)
    t_end = _checks.real("t_end", t_end, unit="s", positive=True)
    if not h >= 1e-9:
        raise ValueError(f"h = {h:g} s: libcosim's step is a whole number of nanoseconds, at least 1e-9 s")
    _checks.points(0.0, t_end, h, "the libcosim run")
    return h, t_end


def libcosim(ssp_path, h, t_end) -> Run:
    h, t_end = check_libcosim_step(h, t_end)
    _checks.require("libcosimpy", "trackedstation.engines.libcosim")
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.ERROR)
    ex = CosimExecution.from_ssp_file(str(ssp_path), step_size=int(round(h * 1e9)))
    idx = {i.name.decode(): i.index for i in ex.slave_infos()}
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    refs = {v.name.decode(): v.reference for v in ex.slave_variables(idx[sspgen.HULL])}
    vrs = [refs[n] for n in ("hull.z", "hull.pitch", "driver.a", "driver.aStepStart", "hull.roll")]
    out, failed = [], ""
    t0 = time.perf_counter()
    for n in range(int(round(t_end / h))):
        if not ex.step(1):
            failed = f"libcosim step failed at t = {n * h:g} s"
            break
        out.append([(n + 1) * h, *obs.last_real_values(idx[sspgen.HULL], vrs)])
    wall = time.perf_counter() - t0
    o = np.array(out).reshape(-1, 6)
    return Run(o[:, 0], o[:, 1], o[:, 2], o[:, 3], wall, failed, acc_start=o[:, 4], t_start=o[:, 0] - h, roll=o[:, 5])


def fmpy_ssp(ssp_path, h, t_end) -> Run:
    """fmpy's SSP simulation. It applies no ParameterBindings of the file itself (only a
    ParameterSet passed in), so the file's are passed; its rows carry each step's start time
    with the values after the step."""
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import Parameter, ParameterSet, read_ssd

    ssd = read_ssd(str(ssp_path))
    params = [Parameter(name=f"{c.name}.{p.name}", type=p.type, value=p.value) for c in ssd.system.elements for ps in c.parameterBindings[0].parameterValues for p in ps.parameters]
    t0 = time.perf_counter()
    r = simulate_ssp(str(ssp_path), stop_time=t_end - 0.5 * h, step_size=h, parameter_set=ParameterSet(parameters=params))
    wall = time.perf_counter() - t0
    hull = sspgen.HULL
    return Run(r["time"] + h, r[f"{hull}.hull.z"], r[f"{hull}.hull.pitch"], r[f"{hull}.driver.a"], wall)


def omsimulator_command() -> str | None:
    """OMSimulator's command line: $OMSIMULATOR, the checkout's own build
    (`bash scripts/build_omsimulator.sh`), or on the PATH; None where there is none."""
    import os
    import shutil

    candidates = [os.environ.get("OMSIMULATOR")]
    if _fmus.CHECKOUT is not None:
        candidates.append(str(_fmus.CHECKOUT / ".omsimulator" / "install" / "bin" / "OMSimulator"))
    candidates.append(shutil.which("OMSimulator"))
    return next((c for c in candidates if c and pathlib.Path(c).is_file()), None)


def omsimulator_pythonpath() -> str | None:
    """Where OMSimulator's Python binding is: $OMSIMULATOR_PYTHONPATH, or beside its command
    line's library (lib/<triplet>/OMSimulator)."""
    import os

    if os.environ.get("OMSIMULATOR_PYTHONPATH"):
        return os.environ["OMSIMULATOR_PYTHONPATH"]
    command = omsimulator_command()
    if command is None:
        return None
    lib = pathlib.Path(command).resolve().parent.parent / "lib"
    found = sorted(lib.glob("*/OMSimulator/__init__.py"))
    return str(found[0].parent.parent) if found else None


def omsimulator(ssp_path, t_end, tolerance=1e-6, workdir=None) -> Run:
    """OpenModelica's OMSimulator on the SSP, through its command line, at the step the SSD
    proposes in its vendor annotation (`ssp.build(step=...)`). The command line sets its own
    stop time (1 s) and tolerance (1e-4) unless given, whatever the file says, so both are
    passed: the SSD's stop time and the fmpy master's tolerance. Its result file has a row
    before and after each step's events at the step's end: the last is taken."""
    import csv
    import subprocess
    import tempfile

    command = omsimulator_command()
    if command is None:
        raise _checks.MissingExtra("OMSimulator is not installed: bash scripts/build_omsimulator.sh builds it from its sources (or set OMSIMULATOR)")
    ssp_path = pathlib.Path(ssp_path).resolve()
    with tempfile.TemporaryDirectory(dir=workdir) as tmp:
        result = pathlib.Path(tmp) / "result.csv"
        t0 = time.perf_counter()
        p = subprocess.run(
            [command, str(ssp_path), f"--stopTime={t_end!r}", f"--tolerance={tolerance!r}", f"--resultFile={result}", f"--tempDir={tmp}"],
            cwd=tmp,
            capture_output=True,
            text=True,
            timeout=3600,
        )
        wall = time.perf_counter() - t0
        log = p.stdout + p.stderr
        # OMSimulator exits with 0 after errors it only logs (a parameter it could not set): a
        # run with any is a failed run
        errors = [line for line in log.splitlines() if line.startswith("error:")]
        if p.returncode != 0 or not result.exists() or errors:
            return Run(np.zeros(0), np.zeros(0), np.zeros(0), np.zeros(0), wall, failed=f"OMSimulator exited with {p.returncode}: {chr(10).join(errors[:5]) or log.strip()[-2000:]}", log=log)
        with result.open() as fh:
            reader = csv.reader(fh)
            head = next(reader)
            want = ["time", *(f"{sspgen.HULL}.{n}" for n in ("hull.z", "hull.pitch", "driver.a", "hull.roll"))]
            cols = [next(i for i, h in enumerate(head) if h == w or h.endswith("." + w)) for w in want]
            rows = np.array([[float(row[c]) for c in cols] for row in reader])
    t = rows[:, 0]
    last = np.r_[t[1:] != t[:-1], True] & (t > 0)
    return Run(t[last], rows[last, 1], rows[last, 2], rows[last, 3], wall, log=log, roll=rows[last, 4])


def errors(run: Run, ref: Run) -> dict:
    if run.failed or not all(np.isfinite(getattr(run, s)).all() for s in SIGNALS) or np.abs(run.z).max() > 1.0:
        return {s: None for s in SIGNALS} | {"stable": False, "note": run.failed or "diverged"}
    out = {"stable": True}
    for s in SIGNALS:
        r = np.interp(run.t, ref.t, getattr(ref, s))
        out[s] = float(np.abs(getattr(run, s) - r).max() / np.abs(getattr(ref, s)).max())
    if run.acc_start is not None:
        keep = run.t_start >= ref.t[0]
        r = np.interp(run.t_start[keep], ref.t, ref.acc)
        out["acc_start"] = float(np.abs(run.acc_start[keep] - r).max() / np.abs(ref.acc).max())
    return out


def stability(run: Run) -> dict:
    """Bounded (with the peak bounce) or diverged (with when): |z| > 1 m, a non-finite value
    or a failed step."""
    bad = ~np.isfinite(run.z) | (np.abs(np.nan_to_num(run.z, nan=1e9)) > 1.0)
    if run.failed or bad.any():
        t = run.t[np.argmax(bad)] if bad.any() else run.t[-1] if len(run.t) else 0.0
        return {"stable": False, "at": float(t)}
    return {"stable": True, "peak_z": float(np.abs(run.z).max())}


def stability_table(scan) -> str:
    s = "\n**Where stability ends** (libcosim; a run diverges when |bounce| exceeds 1 m or a step fails)\n\n| case | h | outcome |\n|---|---|---|\n"
    for name, rows in scan.items():
        for h, e in rows.items():
            outcome = f"bounded, peak bounce {1e3 * e['peak_z']:.3g} mm" if e["stable"] else f"diverges (at t = {e['at']:.3g} s)"
            s += f"| {name} | {h * 1e3:g} ms | {outcome} |\n"
    return s


def percent(x):
    return "diverges" if x is None else f"{100 * x:.2g} %"


def table(title, rows) -> str:
    s = f"\n**{title}** (error / reference peak: bounce, pitch, driver's acceleration)\n\n| h | " + " | ".join(rows) + " |\n|---|" + "---|" * len(rows) + "\n"
    steps = sorted({h for r in rows.values() for h in r})
    for h in steps:
        cells = []
        for r in rows.values():
            e = r.get(h)
            if e is None:
                cells.append("")
            elif not e["stable"]:
                cells.append("diverges")
            else:
                cell = " / ".join(percent(e[s]) for s in SIGNALS)
                cells.append(cell + (f" ({percent(e['acc_start'])})" if "acc_start" in e else ""))
        s += f"| {h * 1e3:g} ms | " + " | ".join(cells) + " |\n"
    return s


def main(argv=None):
    from trackedstation.cli import HelpFormatter

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0], formatter_class=HelpFormatter)
    parser.add_argument("--quick", action="store_true", help="the bump only, steps 1, 2 and 5 ms (a smoke run)")
    parser.add_argument("--out", default="out/vehicle", help="folder for engines.json and engines.md")
    parser.add_argument("--docs", action="store_true", help="also write the tables into docs/vehicle.md (tracked, in a checkout)")
    args = parser.parse_args(argv)
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    roads = ["bump"] if args.quick else ["bump", "random"]
    steps = STEPS[:3] if args.quick else STEPS
    results, md = {}, ""
    for road in roads:
        t_end = V.CASES[road][3]
        veh = V.Vehicle()
        ref = reference(veh, road)
        ssps = {
            "libcosim, order 2": sspgen.build(out / f"TrackedVehicle_{road}.ssp", veh, road, True, 2),
            "libcosim, order 1": sspgen.build(out / f"TrackedVehicle_{road}_order1.ssp", veh, road, True, 1),
            "libcosim, plain loads, order 2": sspgen.build(out / f"TrackedVehicle_{road}_plain.ssp", veh, road, False, 2),
        }
        rows = {name: {} for name in [*ssps, "fmpy SSP, order 2", "fmpy master, order 2", "fmpy master, order 1"]}
        for h in steps:
            for name, path in ssps.items():
                rows[name][h] = errors(libcosim(path, h, t_end), ref)
            if h <= 5e-3:
                rows["fmpy SSP, order 2"][h] = errors(fmpy_ssp(ssps["libcosim, order 2"], h, t_end), ref)
            for order in (2, 1):
                rows[f"fmpy master, order {order}"][h] = errors(master(veh, road, h, order=order), ref)
            print(road, h, {k: v.get(h) for k, v in rows.items()}, flush=True)
        results[road] = {k: {str(h): e for h, e in v.items()} for k, v in rows.items()}
        md += table(V.CASES[road][0], rows)
    # where stability ends: the default vehicle at long steps, and a hull lighter than the
    # stations' added mass
    light = V.Vehicle(hull_mass=14 * 40.0, cg_x="balanced")
    scan = {}
    cases = [("default vehicle, bump (4 s)", V.Vehicle(), 4.0, [5e-2, 1e-1, 2e-1]), ("560 kg hull, bump (1 s)", light, 1.0, [1e-3, 5e-3, 2e-2, 5e-2])]
    for label, veh, t_end, hs in cases:
        for interface, order in ((True, 2), (True, 1), (False, 2)):
            name = f"{label}, {'affine interface' if interface else 'plain loads'}, order {order}"
            path = sspgen.build(out / f"scan_{interface}_{order}.ssp", veh, "bump", interface, order)
            scan[name] = {h: stability(libcosim(path, h, t_end)) for h in hs}
            print(name, scan[name], flush=True)
    results["stability"] = {k: {str(h): e for h, e in v.items()} for k, v in scan.items()}
    md += stability_table(scan)
    (out / "engines.json").write_text(json.dumps(results, indent=1))
    (out / "engines.md").write_text(md)
    print(md)
    if args.docs:
        doc = _fmus.docs_folder() / "vehicle.md"
        text = doc.read_text()
        a, b = text.index("<!-- engines:begin -->"), text.index("<!-- engines:end -->")
        doc.write_text(text[: a + len("<!-- engines:begin -->")] + "\n" + md + "\n" + text[b:])
        print(f"updated {doc}")


if __name__ == "__main__":
    main()
